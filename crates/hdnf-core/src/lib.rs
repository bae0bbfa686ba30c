//! # hdnf-core: the HDNF domain
//!
//! The model and algorithms of the Heterogeneous Dual-Network Framework: the scenario, the
//! channel, the backhaul graph, the multi-layer C2 service model, the deployers of the UAV base
//! stations, the communication-aware route planner (over `hdnf-astar`'s search), the mission
//! simulation and the whole planning pipeline (Stage One's tours come from `hdnf-vrp`). It does no IO and knows nothing of HTTP,
//! WASM or ONNX; see `ARCHITECTURE.md`.
//!
//! Frames and units: local ENU metres, z up, ground at z = 0; times in seconds from mission
//! start; units are in the field names.

pub mod airspace;
pub mod backhaul;
pub mod c2;
pub mod channel;
mod clock;
pub mod coverage;
pub mod deploy;
pub mod env;
pub mod generator;
pub mod georef;
pub mod names;
mod par;
pub mod plan;
pub mod replan;
pub mod route;
pub mod scenario;
pub mod sim;
pub mod whole;
