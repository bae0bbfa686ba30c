//! Deployers by name, and for the CLI only, a learned policy read from an `.onnx` file
//! (docs/LEARNED.md has its contract): the service reads no file that a request names.

use std::sync::{Arc, Mutex};

use hdnf_core::deploy::Deployer;
use hdnf_policy::registry;
use hdnf_policy::{LearnedDeployer, Policy};

/// Policies loaded from files, by path, once each.
static FILES: Mutex<Vec<(String, Arc<Policy>)>> = Mutex::new(Vec::new());

/// The deployer called `name`, or, for a name ending in `.onnx`, the policy in that file,
/// loaded and made runnable once per process. The error is one line.
pub fn deployer_or_file(name: &str) -> Result<Box<dyn Deployer>, String> {
    if !name.ends_with(".onnx") {
        return registry::deployer(name).ok_or_else(|| {
            format!(
                "unknown deployer `{name}`; known: {}, or a path to an .onnx policy",
                registry::known()
            )
        });
    }
    let mut files = FILES
        .lock()
        .map_err(|_| "the policy cache is poisoned".to_string())?;
    if let Some((_, p)) = files.iter().find(|(n, _)| n == name) {
        return Ok(Box::new(LearnedDeployer::new(p.clone())));
    }
    // One line, whatever the loader says (the CLI prints an input error on one line).
    let one_line = |m: String| m.split_whitespace().collect::<Vec<_>>().join(" ");
    let bytes = std::fs::read(name).map_err(|e| one_line(format!("cannot read {name}: {e}")))?;
    let p =
        Arc::new(Policy::from_bytes(name, &bytes).map_err(|e| one_line(format!("{name}: {e}")))?);
    files.push((name.to_string(), p.clone()));
    Ok(Box::new(LearnedDeployer::new(p)))
}
