//! The one place where the domain reads the wall clock: the stage timings that a plan reports
//! (`PlanResult::timings_ms`). They are measured, never decided on: no branch of a plan reads a
//! [`Clock`] (scripts/check-invariants.sh refuses a clock anywhere else in the domain crates).
//! On wasm32 there is no `Instant`, and every timing reads 0.

pub(crate) struct Clock {
    #[cfg(not(target_arch = "wasm32"))]
    start: std::time::Instant,
}

impl Clock {
    pub(crate) fn new() -> Clock {
        Clock {
            #[cfg(not(target_arch = "wasm32"))]
            start: std::time::Instant::now(),
        }
    }
    pub(crate) fn ms(&self) -> f64 {
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.start.elapsed().as_secs_f64() * 1e3
        }
        #[cfg(target_arch = "wasm32")]
        {
            0.0
        }
    }
}
