//! Every deployer by name: the built-in ones of `hdnf-core` and the learned policies this crate
//! ships. The policies are loaded (and made runnable) once per process, the first time a
//! deployer is looked up; `hdnf serve` does that at start-up. Reading a policy from a file is
//! the CLI's (the service reads no file a request names).

use std::sync::{Arc, OnceLock};

use crate::{LearnedDeployer, Policy};
use hdnf_core::deploy::{self, Deployer};

static POLICIES: OnceLock<Result<Vec<Arc<Policy>>, String>> = OnceLock::new();

/// The shipped policies, loaded once (or why they could not be).
pub fn policies() -> Result<&'static [Arc<Policy>], &'static str> {
    match POLICIES.get_or_init(|| crate::shipped().map_err(|e| e.to_string())) {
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

/// Every deployer name, built-in first, with its kind (`builtin` or `policy`).
pub fn names() -> Vec<(String, &'static str)> {
    let mut v: Vec<(String, &'static str)> = deploy::BUILTIN
        .iter()
        .map(|n| (n.to_string(), "builtin"))
        .collect();
    if let Ok(ps) = policies() {
        v.extend(ps.iter().map(|p| (p.name().to_string(), "policy")));
    }
    v
}

/// The names, comma-separated (for error messages).
pub fn known() -> String {
    names()
        .into_iter()
        .map(|(n, _)| n)
        .collect::<Vec<_>>()
        .join(", ")
}
