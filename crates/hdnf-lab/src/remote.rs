//! Plans run by a planning service (`hdnf serve`, docs/SERVICE.md) instead of in this process:
//! a sweep's plans become jobs, spread over every replica behind the service's address, and come
//! back as the same results (the service runs the same pipeline on the same scenario).

use std::time::{Duration, Instant};

use hdnf_core::plan::{PlanOptions, PlanResult};
use hdnf_core::scenario::Scenario;
use serde_json::{Value, json};

/// The longest a plan may take on the service, queue included, s.
const PLAN_TIMEOUT_S: u64 = 600;

/// A planning service.
#[derive(Clone)]
pub struct Remote {
    base: String,
    token: Option<String>,
    agent: ureq::Agent,
}

impl Remote {
    /// The service at `base` (`http://host:port`), with its bearer token if it asks for one.
    pub fn new(base: &str, token: Option<String>) -> Result<Remote, String> {
        let base = base.trim_end_matches('/').to_string();
        if !base.starts_with("http://") {
            return Err(format!(
                "{base:?}: a plain http:// address is expected (this client has no TLS)"
            ));
        }
        let agent: ureq::Agent = ureq::Agent::config_builder()
            .http_status_as_error(false)
            .timeout_global(Some(Duration::from_secs(60)))
            .build()
            .into();
        Ok(Remote { base, token, agent })
    }

    fn call(&self, method: &str, path: &str, body: Option<&Value>) -> Result<(u16, Value), String> {
        let url = format!("{}{path}", self.base);
        let auth = self.token.as_ref().map(|t| format!("Bearer {t}"));
        let resp = match (method, body) {
            ("POST", Some(b)) => {
                let mut r = self.agent.post(&url);
                if let Some(a) = &auth {
                    r = r.header("authorization", a);
                }
                r.send_json(b)
            }
            _ => {
                let mut r = self.agent.get(&url);
                if let Some(a) = &auth {
                    r = r.header("authorization", a);
                }
                r.call()
            }
        }
        .map_err(|e| format!("{method} {url}: {e}"))?;
        let status = resp.status().as_u16();
        let text = resp
            .into_body()
            .read_to_string()
            .map_err(|e| format!("{method} {url}: {e}"))?;
        let v = serde_json::from_str(&text).unwrap_or(Value::String(text));
        Ok((status, v))
    }

    /// Plans `s` with the deployer `name` on the service, and waits for the result.
    pub fn plan(&self, s: &Scenario, name: &str, o: &PlanOptions) -> Result<PlanResult, String> {
        let body = json!({
            "scenario": s,
            "options": {
                "deployer": name,
                "strict": o.strict,
                "local_search": o.local_search,
                "energy_reserve": o.energy_reserve,
                "max_replans": o.max_replans,
                "prune": o.prune.as_str(),
            },
        });
        let t0 = Instant::now();
        let limit = Duration::from_secs(PLAN_TIMEOUT_S);
        let id = loop {
            let (status, v) = self.call("POST", "/api/v1/jobs", Some(&body))?;
            match status {
                202 => break v["id"].as_str().unwrap_or_default().to_string(),
                // A full queue: wait as the service says, then submit again.
                429 if t0.elapsed() < limit => std::thread::sleep(Duration::from_millis(500)),
                _ => {
                    return Err(format!(
                        "the service refused the plan ({status}): {}",
                        v["detail"]
                    ));
                }
            }
        };
        let mut wait = Duration::from_millis(50);
        loop {
            let (status, v) = self.call("GET", &format!("/api/v1/jobs/{id}"), None)?;
            if status != 200 {
                return Err(format!("job {id}: {status} {}", v["detail"]));
            }
            match v["status"].as_str() {
                Some("done") => break,
                Some("failed") | Some("cancelled") => {
                    return Err(format!("job {id} {}: {}", v["status"], v["error"]));
                }
                _ if t0.elapsed() > limit => {
                    return Err(format!("job {id} did not finish within {PLAN_TIMEOUT_S} s"));
                }
                _ => std::thread::sleep(wait),
            }
            wait = (wait * 2).min(Duration::from_millis(500));
        }
        let (status, v) = self.call("GET", &format!("/api/v1/jobs/{id}/result"), None)?;
        if status != 200 {
            return Err(format!("job {id}: result {status} {}", v["detail"]));
        }
        serde_json::from_value(v).map_err(|e| format!("job {id}: the result does not parse: {e}"))
    }
}
