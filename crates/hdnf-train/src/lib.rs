//! # hdnf-train: training the learned deployers
//!
//! The parts of Algorithm 2 (3D-CASB-MATD3 with PER, paper §IV-B2) that do not depend on the
//! network library, each a plain data structure or function with its own tests:
//!
//! - [`per`]: prioritised experience replay on a sum-tree (Schaul et al. 2016): max-priority
//!   insertion, stratified sampling with `P(i) = p_i^α / Σ p^α`, importance weights
//!   `(N·P(i))^−β / max_j (N·P(j))^−β` with β annealed to 1; `α = 0` is uniform replay (the
//!   `hdnf_no_per` ablation).
//! - [`td3`]: the TD3 target `y = r + γ(1 − done)·min(Q1', Q2')(s', clip(π'(s') + clip(ε, −c, c)))`,
//!   the delayed-update schedule and the soft update `θ' ← τθ + (1 − τ)θ'`, on flat parameter
//!   slices, so that the tensor code only has to call them.
//!
//! The environment the policies act in is `hdnf_core::env`; training and inference share it.
//!
//! Why our own sum-tree: the replay buffer is a few dozen lines, and the crates that offer one
//! bring a whole RL framework (and its tensor library) with them.

pub mod per;
pub mod td3;
