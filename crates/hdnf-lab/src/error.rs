//! The lab's one error type.

use std::path::PathBuf;

/// Why a lab run failed.
#[derive(Debug, thiserror::Error)]
pub enum LabError {
    /// Bad input: one line naming the flag or file (the CLI exits 2 with it).
    #[error("{0}")]
    Input(String),
    /// A plan of the batch failed.
    #[error("{0}")]
    Plan(String),
    /// A figure could not be drawn.
    #[error("figure: {0}")]
    Plot(#[from] hdnf_plot::PlotError),
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

/// Writes `text` to `path`, naming the file on failure.
pub(crate) fn write(path: &std::path::Path, text: &str) -> Result<(), LabError> {
    std::fs::write(path, text).map_err(|source| LabError::Write {
        path: path.to_path_buf(),
        source,
    })
}
