//! The training loop of Algorithm 2 for the five learned deployers, with checkpoints and resume.
//!
//! One episode: a scenario is drawn from the SPEC §7 generator (the area size and `max_bs` drawn
//! from the paper's five configurations, 30 tasks, a training seed ≥ 10 000 so that the
//! evaluation seeds are never seen), the agents act for `T_step` steps with Gaussian exploration
//! noise, and after every environment step the learner takes one update from the replay buffer.

use std::path::Path;

use candle_core::{Device, Tensor};
use hdnf_core::env::{Env, EnvConfig};
use hdnf_core::generator::{GenSpec, generate};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::net::{Actor, ActorSpec, Adam, Critic, CriticSpec, Params, soft_update, tensor3};
use crate::per::{PerConfig, PrioritizedReplay};
use crate::td3::{self, Td3Config};

/// What went wrong.
mod config;
mod layout;
mod log;
mod run;
mod trainer;
mod validation;

pub use config::*;
use layout::*;
pub use log::*;
pub use run::*;
pub use trainer::*;
pub use validation::*;

/// What went wrong.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    /// A tensor operation failed.
    #[error("tensor: {0}")]
    Tensor(#[from] candle_core::Error),
    /// Reading or writing a checkpoint failed.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// A checkpoint does not match this run.
    #[error("checkpoint: {0}")]
    Checkpoint(String),
    /// A validation plan failed.
    #[error("validation: {0}")]
    Validation(String),
    /// An episode's start could not be computed (Stage One or `greedy3d` failed).
    #[error("episode start (seed {seed}): {message}")]
    Start {
        /// The scenario's seed.
        seed: u64,
        /// What failed.
        message: String,
    },
    /// The deployer name is not a learned one.
    #[error("unknown learned deployer {0:?} (one of: {list})", list = LEARNED.join(", "))]
    UnknownDeployer(String),
}
