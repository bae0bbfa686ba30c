//! # hdnf-train: training the learned deployers
//!
//! Algorithm 2 of the paper (3D-CASB-MATD3 with PER, §IV-B2) and the learned baselines, on
//! candle's CPU backend (CUDA behind the `cuda` feature), exported to ONNX for `hdnf-policy`:
//!
//! - [`per`]: prioritised experience replay on a sum-tree (Schaul et al. 2016): max-priority
//!   insertion, stratified sampling with `P(i) = p_i^α / Σ p^α`, importance weights
//!   `(N·P(i))^−β / max_j (N·P(j))^−β` with β annealed to 1; `α = 0` is uniform replay (the
//!   `hdnf_no_per` ablation).
//! - [`td3`]: the TD3 target `y = r + γ(1 − done)·min(Q1', Q2')(s', clip(π'(s') + clip(ε, −c, c)))`,
//!   the delayed-update schedule and the soft update `θ' ← τθ + (1 − τ)θ'`, on plain numbers.
//! - [`net`]: the actor (shared backbone and role-aware heads) and the pooled centralised
//!   critics, with Adam and the soft update on candle tensors.
//! - [`ops`]: a bias add and a sum over one dimension with candle's floats, without its slow
//!   strided reduction.
//! - [`train`]: the episode loop, checkpoints and resume.
//! - [`onnx`]: the export to an ONNX `ModelProto` (opset 13) through `tract_onnx::pb`.
//!
//! The environment the policies act in is `hdnf_core::env`; training and inference share it.
//!
//! Why our own sum-tree and Adam: the replay buffer is a few dozen lines, and the crates that
//! offer one bring a whole RL framework with them; `candle-nn`'s optimisers keep their moments
//! private, so a checkpoint could not restore them and resume would not be exact.

pub mod net;
pub mod onnx;
pub mod ops;
pub mod per;
pub mod td3;
pub mod train;
