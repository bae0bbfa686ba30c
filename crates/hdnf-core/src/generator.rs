//! The seeded scenario generator (SPEC §7).
//!
//! ```
//! let a = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec { area_m: 3000.0, tasks: 30, max_bs: 15, seed: 0 });
//! let b = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec { area_m: 3000.0, tasks: 30, max_bs: 15, seed: 0 });
//! assert_eq!(a, b);
//! assert!(a.validate().is_ok());
//! ```

use crate::scenario::{Ecsn, Scenario, Task};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What to generate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenSpec {
    /// Side of the square area, m.
    pub area_m: f64,
    /// Number of tasks.
    pub tasks: usize,
    /// `ecsn.max_bs`.
    pub max_bs: usize,
    /// Seed.
    pub seed: u64,
}

impl GenSpec {
    /// The spec for an area of side `area_m` with the paper's defaults: 30 tasks, `max_bs`
    /// paired with the area ([`paired_max_bs`]), seed 0.
    pub fn paper(area_m: f64) -> GenSpec {
        GenSpec {
            area_m,
            tasks: 30,
            max_bs: paired_max_bs(area_m),
            seed: 0,
        }
    }

    /// Checks the limits of `scenario::limits`: every offending field, by its name (`area_m`,
    /// `tasks`, `max_bs`).
    ///
    /// ```
    /// use hdnf_core::generator::GenSpec;
    /// assert!(GenSpec::paper(5000.0).validate().is_ok());
    /// let e = GenSpec { tasks: 0, ..GenSpec::paper(3000.0) }.validate().unwrap_err();
    /// assert_eq!((e[0].path.as_str(), e[0].message.as_str()), ("tasks", "0 is outside [1, 200]"));
    /// ```
    pub fn validate(&self) -> Result<(), Vec<crate::scenario::FieldError>> {
        use crate::scenario::{FieldError, limits};
        let mut errors = Vec::new();
        if !(self.area_m.is_finite() && (1.0..=limits::MAX_AREA_M).contains(&self.area_m)) {
            errors.push(FieldError {
                path: "area_m".into(),
                message: format!("{} is outside [1, {}]", self.area_m, limits::MAX_AREA_M),
            });
        }
        if !(1..=limits::MAX_TASKS).contains(&self.tasks) {
            errors.push(FieldError {
                path: "tasks".into(),
                message: format!("{} is outside [1, {}]", self.tasks, limits::MAX_TASKS),
            });
        }
        if self.max_bs > limits::MAX_BS {
            errors.push(FieldError {
                path: "max_bs".into(),
                message: format!("{} is outside [0, {}]", self.max_bs, limits::MAX_BS),
            });
        }
        if self.seed > limits::MAX_INTEGER {
            errors.push(FieldError {
                path: "seed".into(),
                message: format!("{} is above {}", self.seed, limits::MAX_INTEGER),
            });
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }
}

/// The paper's five configurations: (area side in m, `max_bs`).
pub const PAPER_CONFIGS: [(f64, usize); 5] = [
    (3000.0, 15),
    (3500.0, 20),
    (4000.0, 25),
    (4500.0, 30),
    (5000.0, 35),
];

/// The area sides of [`PAPER_CONFIGS`], m.
pub const PAPER_CONFIGS_AREAS_M: [f64; 5] = {
    let mut a = [0.0; 5];
    let mut i = 0;
    while i < 5 {
        a[i] = PAPER_CONFIGS[i].0;
        i += 1;
    }
    a
};

/// `max_bs` paired with an area side by the paper (15 at 3000 m … 35 at 5000 m), interpolated
/// linearly and clamped outside that range.
pub fn paired_max_bs(area_m: f64) -> usize {
    let x = ((area_m - 3000.0) / 500.0).clamp(0.0, 4.0);
    (15.0 + 5.0 * x).round() as usize
}

/// A scenario with `n` tasks uniform in the area, payload U[0.5, 1.5] kg, windows
/// `a ~ U[0, 900]`, `b = a + U[1800, 2700]` s, the depot at (200, 100, 0) and Table I elsewhere.
/// Deterministic per seed (ChaCha8).
pub fn generate(g: &GenSpec) -> Scenario {
    let mut rng = ChaCha8Rng::seed_from_u64(g.seed);
    let tasks = (0..g.tasks)
        .map(|i| {
            let x = rng.random_range(0.0..g.area_m);
            let y = rng.random_range(0.0..g.area_m);
            let payload_kg = rng.random_range(0.5..1.5);
            let a = rng.random_range(0.0..900.0);
            let b = a + rng.random_range(1800.0..2700.0);
            Task {
                id: i as u64,
                pos_m: [x, y],
                pos_deg: None,
                payload_kg,
                window_s: [a, b],
            }
        })
        .collect();
    Scenario {
        area_m: [g.area_m, g.area_m],
        depot_m: [200.0_f64.min(g.area_m), 100.0_f64.min(g.area_m), 0.0],
        depot_deg: None,
        tasks,
        fleet: Default::default(),
        ecsn: Ecsn {
            max_bs: g.max_bs,
            ..Default::default()
        },
        radio: Default::default(),
        sampling: Default::default(),
        weights: Default::default(),
        seed: g.seed,
        geo_origin: None,
        area_polygon_m: None,
        area_polygon_deg: None,
        no_fly: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairing() {
        assert_eq!(
            PAPER_CONFIGS.map(|(a, _)| paired_max_bs(a)),
            PAPER_CONFIGS.map(|(_, m)| m)
        );
    }

    #[test]
    fn ranges() {
        let s = generate(&GenSpec {
            area_m: 4000.0,
            tasks: 200,
            max_bs: 25,
            seed: 7,
        });
        for t in &s.tasks {
            assert!((0.5..1.5).contains(&t.payload_kg));
            assert!((0.0..900.0).contains(&t.window_s[0]));
            let w = t.window_s[1] - t.window_s[0];
            assert!((1800.0..2700.0).contains(&w));
        }
        assert_ne!(
            s.tasks,
            generate(&GenSpec {
                area_m: 4000.0,
                tasks: 200,
                max_bs: 25,
                seed: 8
            })
            .tasks
        );
    }
}
