//! A recorded re-plan session: the browser test's moves of stations, in metres, as
//! `HDNF_REPLAN_SESSION=path node tests/browser/run.mjs` writes them, for the re-plan
//! benchmarks to replay on the same plan (`benches/replan_session_5000m.json` is committed).

use serde::Deserialize;

use super::{ReplanError, Replanned, Replanner};

/// A session: the deployer the page planned with, the heatmap slice's altitude, and the moves.
#[derive(Debug, Clone, Deserialize)]
pub struct RecordedSession {
    /// The deployer the page planned with before the moves, so that a replay moves the same
    /// stations; sessions recorded before the field existed were `greedy3d`'s.
    #[serde(default = "greedy3d")]
    pub deployer: String,
    /// The altitude of the heatmap slice the page draws after each move, m.
    pub slice_alt_m: f64,
    /// The moves, in order.
    pub moves: Vec<RecordedStep>,
}

fn greedy3d() -> String {
    "greedy3d".into()
}

/// One step of a session, as the page made it.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "RawStep")]
pub enum RecordedStep {
    /// [`Replanner::drag_station`].
    Drag {
        /// The station.
        index: usize,
        /// Where to, m.
        to: [f64; 3],
    },
    /// [`Replanner::move_station`] (the wheel over a station, a typed position).
    Move {
        /// The station.
        index: usize,
        /// Where to, m.
        to: [f64; 3],
    },
    /// [`Replanner::end_drag`].
    End,
}

/// A step as the file has it: `{"kind": …, "move": {"i", "x", "y", "h"} | null, …}`.
#[derive(Deserialize)]
struct RawStep {
    kind: String,
    #[serde(rename = "move")]
    mv: Option<RawMove>,
}

#[derive(Deserialize)]
struct RawMove {
    i: usize,
    x: f64,
    y: f64,
    h: f64,
}

impl TryFrom<RawStep> for RecordedStep {
    type Error = String;

    fn try_from(raw: RawStep) -> Result<Self, String> {
        match (raw.kind.as_str(), raw.mv) {
            ("end", _) => Ok(RecordedStep::End),
            ("drag", Some(m)) => Ok(RecordedStep::Drag {
                index: m.i,
                to: [m.x, m.y, m.h],
            }),
            (_, Some(m)) => Ok(RecordedStep::Move {
                index: m.i,
                to: [m.x, m.y, m.h],
            }),
            (kind, None) => Err(format!("a step of kind {kind:?} without a move")),
        }
    }
}

impl RecordedStep {
    /// The station the step moves (none for the end of a drag).
    pub fn station(&self) -> Option<usize> {
        match *self {
            RecordedStep::Drag { index, .. } | RecordedStep::Move { index, .. } => Some(index),
            RecordedStep::End => None,
        }
    }

    /// The step's name in the file: `drag`, `move` or `end`.
    pub fn kind(&self) -> &'static str {
        match self {
            RecordedStep::Drag { .. } => "drag",
            RecordedStep::Move { .. } => "move",
            RecordedStep::End => "end",
        }
    }

    /// Makes the step on `r`, as the page does.
    ///
    /// ```
    /// use hdnf_core::replan::RecordedSession;
    /// let s: RecordedSession = serde_json::from_str(
    ///     r#"{"slice_alt_m": 100, "moves": [{"kind": "drag", "move": {"i": 0, "x": 1, "y": 2, "h": 90}}, {"kind": "end", "move": null}]}"#,
    /// ).unwrap();
    /// assert_eq!(s.deployer, "greedy3d");
    /// assert_eq!(s.moves[0].station(), Some(0));
    /// assert_eq!(s.moves[1].kind(), "end");
    /// assert!(serde_json::from_str::<RecordedSession>(r#"{"slice_alt_m": 100, "moves": [{"kind": "drag"}]}"#).is_err());
    /// ```
    pub fn apply<'r>(&self, r: &'r mut Replanner) -> Result<&'r Replanned, ReplanError> {
        match *self {
            RecordedStep::Drag { index, to } => r.drag_station(index, to),
            RecordedStep::Move { index, to } => r.move_station(index, to),
            RecordedStep::End => Ok(r.end_drag()),
        }
    }
}
