//! Every deployer by name: the built-in ones of `hdnf-core` and the learned policies that
//! `hdnf-policy` ships. The policies are loaded (and made runnable) once per process, the first
//! time a deployer is looked up; `hdnf serve` does that at start-up.

use std::sync::{Arc, OnceLock};

use hdnf_core::deploy::{self, Deployer};
use hdnf_policy::{LearnedDeployer, Policy};

static POLICIES: OnceLock<Result<Vec<Arc<Policy>>, String>> = OnceLock::new();

/// The shipped policies, loaded once (or why they could not be).
pub fn policies() -> Result<&'static [Arc<Policy>], &'static str> {
    match POLICIES.get_or_init(|| hdnf_policy::shipped().map_err(|e| e.to_string())) {
        Ok(v) => Ok(v),
        Err(e) => Err(e),
    }
}

/// The deployer called `name`.
pub fn deployer(name: &str) -> Option<Box<dyn Deployer>> {
    if let Some(d) = deploy::builtin(name) {
        return Some(d);
    }
    let p = policies().ok()?.iter().find(|p| p.name() == name)?;
    Some(Box::new(LearnedDeployer::new(p.clone())))
}

/// Policies loaded from files by [`deployer_or_file`], by path, once each.
static FILES: std::sync::Mutex<Vec<(String, Arc<Policy>)>> = std::sync::Mutex::new(Vec::new());

/// The deployer called `name`, or, for a name ending in `.onnx`, the policy in that file
/// (docs/LEARNED.md has its contract), loaded and made runnable once per process. For the CLI
/// only: the server never reads files a request names.
pub fn deployer_or_file(name: &str) -> Result<Box<dyn Deployer>, String> {
    if !name.ends_with(".onnx") {
        return deployer(name).ok_or_else(|| format!("unknown deployer `{name}`; known: {}, or a path to an .onnx policy", known()));
    }
    let mut files = FILES.lock().map_err(|_| "the policy cache is poisoned".to_string())?;
    if let Some((_, p)) = files.iter().find(|(n, _)| n == name) {
        return Ok(Box::new(LearnedDeployer::new(p.clone())));
    }
    // One line, whatever the loader says (the CLI prints an input error on one line).
    let one_line = |m: String| m.split_whitespace().collect::<Vec<_>>().join(" ");
    let bytes = std::fs::read(name).map_err(|e| one_line(format!("cannot read {name}: {e}")))?;
    let p = Arc::new(Policy::from_bytes(name, &bytes).map_err(|e| one_line(format!("{name}: {e}")))?);
    files.push((name.to_string(), p.clone()));
    Ok(Box::new(LearnedDeployer::new(p)))
}

/// Every deployer name, built-in first, with its kind (`builtin` or `policy`).
pub fn names() -> Vec<(String, &'static str)> {
    let mut v: Vec<(String, &'static str)> = deploy::BUILTIN.iter().map(|n| (n.to_string(), "builtin")).collect();
    if let Ok(ps) = policies() {
        v.extend(ps.iter().map(|p| (p.name().to_string(), "policy")));
    }
    v
}

/// The names, comma-separated (for error messages).
pub fn known() -> String {
    names().into_iter().map(|(n, _)| n).collect::<Vec<_>>().join(", ")
}
