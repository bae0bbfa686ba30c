//! The HDNF service: plans as jobs over HTTP (axum), results and mission recordings, with a
//! store so that no accepted job is lost: embedded (redb) for one process, or PostgreSQL
//! (feature `postgres`) for replicas. `app(state)` builds the whole router; the
//! `hdnf` binary (`server/`) runs it (`hdnf serve`).

pub mod api;
pub mod jobs;
pub mod metrics;
pub mod model;
pub mod openapi;
#[cfg(feature = "postgres")]
pub mod pg;
pub mod problem;
pub mod recording;
pub mod store;

pub use api::{Access, AppState, app, app_with};
