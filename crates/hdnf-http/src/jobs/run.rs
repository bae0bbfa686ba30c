//! What a job is, for both backends: the checks of a request, the deployers it may name, and
//! one run of its plan with its events, its time limit and its stops.

use std::time::{Duration, Instant};

use hdnf_core::deploy::Deployer;
use hdnf_core::plan::{self, PlanError, PlanEvent};

use super::JobError;
use crate::model::PlanRequest;
use crate::problem::{ApiError, FieldProblem};

/// How one run of a plan ended.
pub(crate) enum Outcome {
    /// The plan, serialised.
    Done(Vec<u8>),
    /// The plan failed (why).
    Failed(String),
    /// Cancelled by the client, or stopped by the time limit (why).
    Cancelled(String),
    /// Stopped by a shutdown, or because this worker's claim on the job was lost: the job is
    /// not over, and runs again.
    Interrupted,
}

/// Runs a job's plan: every plan event goes to `emit`; the plan stops within about a second
/// once `timeout` has passed, `cancelled()` (the client's cancel) or `interrupted()` (a
/// shutdown, a lost lease) turns true.
pub(crate) fn execute(
    id: &str,
    req: &PlanRequest,
    timeout: Duration,
    emit: &mut dyn FnMut(&str, serde_json::Value),
    cancelled: &(dyn Fn() -> bool + Sync),
    interrupted: &(dyn Fn() -> bool + Sync),
) -> Outcome {
    let Some(dep) = deployer(&req.options.deployer) else {
        return Outcome::Failed(format!("unknown deployer {}", req.options.deployer));
    };
    let deadline = Instant::now() + timeout;
    let mut observer = |ev: PlanEvent| -> bool {
        let data = serde_json::to_value(&ev).unwrap_or(serde_json::Value::Null);
        emit(ev.name(), data);
        !(Instant::now() > deadline || cancelled() || interrupted())
    };
    // Asked inside the long stages too (Stage One's search, every A* leg), so that a time
    // limit or a cancel stops a plan within about a second whatever stage it is in.
    let stop = || Instant::now() > deadline || cancelled() || interrupted();
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        plan::plan_until(
            &req.scenario,
            dep.as_ref(),
            &req.options.plan_options(),
            &mut observer,
            &stop,
        )
    }));
    match outcome {
        Ok(Ok(result)) => match serde_json::to_vec(&result) {
            Ok(bytes) => {
                tracing::info!(
                    job = id,
                    ms = result.timings_ms.total,
                    success = result.metrics.success_rate,
                    "plan done"
                );
                Outcome::Done(bytes)
            }
            Err(e) => Outcome::Failed(format!("cannot serialise the result: {e}")),
        },
        Ok(Err(PlanError::Cancelled))
        | Ok(Err(PlanError::Deploy(hdnf_core::deploy::DeployError::Cancelled))) => {
            if interrupted() && !cancelled() {
                tracing::warn!(job = id, "plan interrupted; the job stays queued");
                Outcome::Interrupted
            } else if Instant::now() > deadline {
                let secs = timeout.as_secs_f64();
                Outcome::Cancelled(format!("stopped by the time limit of {secs} s"))
            } else {
                Outcome::Cancelled("cancelled by the client".into())
            }
        }
        Ok(Err(e)) => Outcome::Failed(e.to_string()),
        Err(_) => {
            tracing::error!(job = id, "plan panicked");
            Outcome::Failed("internal error while planning".into())
        }
    }
}

/// A deployer by name.
pub fn deployer(name: &str) -> Option<Box<dyn Deployer>> {
    if name == POISON_DEPLOYER && std::env::var_os(POISON_ENV).is_some_and(|v| v == "1") {
        return Some(Box::new(Poison));
    }
    hdnf_policy::registry::deployer(name)
}

/// The name of the test-only deployer that aborts the process (a poison job), known only when
/// the service was started with [`POISON_ENV`]` = 1`: the crash tests prove with it that such a
/// job fails for good after [`super::MAX_ATTEMPTS`] runs instead of crashing every start.
pub const POISON_DEPLOYER: &str = "test_abort_process";

/// The environment variable that makes [`POISON_DEPLOYER`] known.
pub const POISON_ENV: &str = "HDNF_TEST_POISON_DEPLOYER";

struct Poison;

impl Deployer for Poison {
    fn name(&self) -> &str {
        POISON_DEPLOYER
    }

    fn deploy(
        &self,
        _ctx: &hdnf_core::deploy::DeployContext<'_>,
        _snapshot: &mut hdnf_core::deploy::SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, hdnf_core::deploy::DeployError> {
        tracing::error!("the test-only deployer {POISON_DEPLOYER} aborts the process");
        std::process::abort()
    }
}

/// Checks what the scenario's own validation does not: the options, with pointers.
pub fn check_request(req: &PlanRequest) -> Result<(), JobError> {
    let mut errors = Vec::new();
    if let Err(e) = req.scenario.validate()
        && let ApiError::Invalid(f) = ApiError::from_input(e, "scenario")
    {
        errors.extend(f);
    }
    let o = &req.options;
    if deployer(&o.deployer).is_none() {
        errors.push(FieldProblem {
            pointer: "/options/deployer".into(),
            detail: format!(
                "unknown deployer `{}`; known: {}",
                o.deployer,
                hdnf_policy::registry::known()
            ),
        });
    }
    if let Err(e) = o.plan_options().validate() {
        errors.extend(
            e.iter()
                .map(|f| crate::problem::field_problem(f, "options")),
        );
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(JobError::Invalid(errors))
    }
}
