//! The C2 field of one deployment, computed once and handed on: the channel, the backhaul
//! (adjacency, λ2, C_conn, which stations reach the depot, SPEC §4), the C2 sources the A* and
//! the simulation use (SPEC §11), and the received power of the depot and every station at
//! the coverage samples (SPEC §5). A plan builds one for its final deployment and routes,
//! simulates and evaluates on it; the re-planner keeps one up to date as stations move.
//!
//! ```
//! use hdnf_core::{c2::C2Field, coverage, plan::example_scenario};
//! let s = example_scenario();
//! let bs = [[500.0, 400.0, 100.0], [1000.0, 800.0, 120.0]];
//! let field = C2Field::new(&s, &bs);
//! assert_eq!(field.sources()[0], s.depot_m); // the depot first
//! assert_eq!(field.evaluation(&s), coverage::evaluate(&s, &bs));
//! ```

use std::cell::Cell;

use crate::backhaul::{self, Backhaul};
use crate::channel::Channel;
use crate::coverage::{self, Evaluation, PowerTable};
use crate::scenario::Scenario;

thread_local! {
    static BUILT: Cell<usize> = const { Cell::new(0) };
}

/// How many fields this thread has built (for the test that a plan builds one).
pub fn built_on_this_thread() -> usize {
    BUILT.with(Cell::get)
}

/// The C2 field of a deployment.
#[derive(Debug, Clone)]
pub struct C2Field {
    channel: Channel,
    bs: Vec<[f64; 3]>,
    backhaul: Backhaul,
    sources: Vec<[f64; 3]>,
    powers: PowerTable,
}

impl C2Field {
    /// The field of the stations `bs` (as given: clamping is the deployer's).
    pub fn new(s: &Scenario, bs: &[[f64; 3]]) -> C2Field {
        BUILT.with(|b| b.set(b.get() + 1));
        let channel = Channel::new(s);
        let backhaul = backhaul::analyse(s, &channel, bs);
        let sources = backhaul::c2_sources_of(s, bs, &backhaul);
        let powers = PowerTable::new(s, &channel, &coverage::samples(s), bs);
        C2Field {
            channel,
            bs: bs.to_vec(),
            backhaul,
            sources,
            powers,
        }
    }

    /// Moves station `i` to `q`: the backhaul and the sources again, the station's powers only.
    pub fn move_station(&mut self, s: &Scenario, i: usize, q: [f64; 3]) {
        let Some(at) = self.bs.get_mut(i) else { return };
        *at = q;
        self.backhaul = backhaul::analyse(s, &self.channel, &self.bs);
        self.sources = backhaul::c2_sources_of(s, &self.bs, &self.backhaul);
        self.powers.set_station(&self.channel, i, q);
    }

    /// The channel.
    pub fn channel(&self) -> &Channel {
        &self.channel
    }

    /// The stations.
    pub fn stations(&self) -> &[[f64; 3]] {
        &self.bs
    }

    /// The backhaul analysis.
    pub fn backhaul(&self) -> &Backhaul {
        &self.backhaul
    }

    /// The C2 sources: the depot first, then the stations that relay C2 (with
    /// `radio.c2_end_to_end`, those the backhaul joins to the depot).
    pub fn sources(&self) -> &[[f64; 3]] {
        &self.sources
    }

    /// The link-level coverage metrics (SPEC §5, every station counted): what
    /// [`coverage::evaluate`] gives.
    pub fn evaluation(&self, s: &Scenario) -> Evaluation {
        coverage::from_sinr(
            s,
            self.powers.sinr_db(&self.channel),
            self.backhaul.lambda2,
            self.backhaul.c_conn,
        )
    }
}
