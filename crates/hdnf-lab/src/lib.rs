//! # hdnf-lab: research tooling over the HDNF pipeline
//!
//! What a researcher runs on many scenarios at once, kept out of the service:
//! - [`compare`]: `plan` over configurations × seeds × deployers × interference modes, as a
//!   Markdown table of means and a CSV of every run (`hdnf compare`);
//! - [`experiment`]: the paper's Section V evaluations, each into a directory of CSV, figures
//!   and a Markdown summary (`hdnf experiment`, docs/REPRODUCTION.md);
//! - [`training`]: the learned deployers' training figures, from their logs;
//! - [`machine`]: the `machine.json` written beside every CSV (CPU, SIMD, policy kernels);
//! - [`parallel`]: the one thread pool the batches run on;
//! - [`stats`]: the summary statistics the tables print.
//!
//! Every fallible function returns [`LabError`]; the CLI exits 2 on [`LabError::Input`].

pub mod compare;
mod error;
pub mod experiment;
pub mod machine;
pub mod parallel;
pub mod remote;
pub mod stats;
pub mod training;

pub use error::LabError;
