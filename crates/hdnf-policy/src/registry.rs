//! Every deployer by name: the built-in ones of `hdnf-core` and the learned policies this crate
//! ships. The policies are loaded (and made runnable) once per process, the first time a
//! deployer is looked up; `hdnf serve` does that at start-up. Reading a policy from a file is
//! the CLI's (the service reads no file a request names).
//!
//! `NAME@init` is a shipped policy's untrained twin ([`crate::SHIPPED_UNTRAINED`]), loaded the
//! first time it is asked for; [`names`] does not list the twins (see [`untrained_names`]).

use std::sync::{Arc, OnceLock};

use crate::{LearnedDeployer, Policy};
use hdnf_core::deploy::{self, Deployer};

static POLICIES: OnceLock<Result<Vec<Arc<Policy>>, String>> = OnceLock::new();
static UNTRAINED: OnceLock<Result<Vec<Arc<Policy>>, String>> = OnceLock::new();

/// The shipped policies' untrained twins, loaded once, each named `NAME@init`.
pub fn untrained() -> Result<&'static [Arc<Policy>], &'static str> {
    let load = || {
        crate::SHIPPED_UNTRAINED
            .iter()
            .map(|(name, bytes)| {
                Policy::from_bytes(&format!("{name}{}", crate::UNTRAINED_SUFFIX), bytes)
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())
    };
    match UNTRAINED.get_or_init(load) {
        Ok(v) => Ok(v),
        Err(e) => Err(e),
    }
}

/// The names of the untrained twins (`hdnf@init`, ...).
pub fn untrained_names() -> Vec<String> {
    crate::SHIPPED_UNTRAINED
        .iter()
        .map(|(n, _)| format!("{n}{}", crate::UNTRAINED_SUFFIX))
        .collect()
}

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
    if name.ends_with(crate::UNTRAINED_SUFFIX) {
        let p = untrained().ok()?.iter().find(|p| p.name() == name)?;
        return Some(Box::new(LearnedDeployer::new(p.clone())));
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
