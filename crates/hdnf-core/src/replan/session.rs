//! A recorded re-plan session: the browser test's moves of stations, in metres, as
//! `HDNF_REPLAN_SESSION=path node tests/browser/run.mjs` writes them, for the re-plan
//! benchmarks to replay on the same plan (`benches/replan_session_5000m.json` is committed).

use serde::{Deserialize, Serialize};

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

/// One step of a [`RecordedSession::replay`]: its fastest time over the rounds, and the legs it
/// re-planned.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepTime {
    /// The fastest time of the step, ms.
    pub ms: f64,
    /// Legs the step re-planned.
    pub legs: usize,
}

/// The side of the heatmap slice the page draws after each re-plan, cells (`SLICE_N` in
/// web/src/planView.ts).
pub const SLICE_CELLS: usize = 100;

impl RecordedSession {
    /// The re-plan benchmark's replay (natively, on node and in Chromium): the moves, `rounds`
    /// times (at least once), each round on a fresh re-planner from `fresh`, every step timed
    /// by `now_ms` as the page times a re-plan: the step, `after` with its result (the page's
    /// module serialises it), then the heatmap slice ([`SLICE_CELLS`] per side at
    /// `slice_alt_m`). Each step's time is the fastest of the rounds: the machine's noise only
    /// ever adds.
    ///
    /// ```
    /// use hdnf_core::replan::{RecordedSession, Replanner};
    /// let s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec { area_m: 3000.0, tasks: 6, max_bs: 4, seed: 0 });
    /// let routes: Vec<Vec<u64>> = vec![s.tasks.iter().map(|t| t.id).collect()];
    /// let bs = [[600.0, 600.0, 100.0]];
    /// let session: RecordedSession = serde_json::from_str(
    ///     r#"{"slice_alt_m": 100, "moves": [{"kind": "drag", "move": {"i": 0, "x": 700, "y": 600, "h": 100}}, {"kind": "end", "move": null}]}"#,
    /// ).unwrap();
    /// let mut t = 0.0;
    /// let times = session.replay(2, &mut || Replanner::new(&s, &bs, &routes), &mut |_| {}, &mut || { t += 1.0; t })?;
    /// assert_eq!(times.len(), 2);
    /// assert!(times.iter().all(|x| x.ms == 1.0)); // each step read the clock twice
    /// # Ok::<(), hdnf_core::replan::ReplanError>(())
    /// ```
    pub fn replay(
        &self,
        rounds: usize,
        fresh: &mut dyn FnMut() -> Result<Replanner, ReplanError>,
        after: &mut dyn FnMut(&Replanned),
        now_ms: &mut dyn FnMut() -> f64,
    ) -> Result<Vec<StepTime>, ReplanError> {
        let mut best = vec![
            StepTime {
                ms: f64::INFINITY,
                legs: 0
            };
            self.moves.len()
        ];
        for _ in 0..rounds.max(1) {
            let mut r = fresh()?;
            r.sinr_slice_db(self.slice_alt_m, SLICE_CELLS);
            for (step, best) in self.moves.iter().zip(best.iter_mut()) {
                let t0 = now_ms();
                let out = step.apply(&mut r)?;
                best.legs = out.stats.legs_replanned;
                after(out);
                std::hint::black_box(r.sinr_slice_db(self.slice_alt_m, SLICE_CELLS));
                best.ms = best.ms.min(now_ms() - t0);
            }
        }
        Ok(best)
    }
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
