//! The machine an experiment ran on, written beside its CSVs (`machine.json`), so that a reader
//! can tell machines apart: the CPU model and its family, model and stepping numbers (a virtual
//! machine may give every generation the same model name), the SIMD features it offers, and the
//! kernels the learned policies ran with (`hdnf_policy::kernels`).

use std::path::Path;

use serde::Serialize;

/// What `machine.json` holds.
#[derive(Debug, Clone, Serialize)]
pub struct Machine {
    /// The CPU's model name (`/proc/cpuinfo`), or `unknown`.
    pub cpu_model: String,
    /// The CPU's vendor, family, model and stepping (`/proc/cpuinfo`, x86), such as
    /// `AuthenticAMD family 23 model 1 stepping 2`, or `unknown`.
    pub cpu_id: String,
    /// The target architecture (`x86_64`, `aarch64`, …).
    pub arch: &'static str,
    /// Logical cores available to the process.
    pub cores: usize,
    /// The SIMD features the CPU offers, of those the inference libraries dispatch on.
    pub simd: Vec<&'static str>,
    /// The policies' kernels and the instruction sets tract uses with them.
    pub policy_kernels: String,
    /// The `hdnf` version.
    pub hdnf_version: &'static str,
}

/// The value of the first `key : value` line of a `/proc/cpuinfo` text whose key is `key`.
fn cpuinfo_field<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    text.lines().find_map(|l| {
        let (k, v) = l.split_once(':')?;
        (k.trim() == key).then_some(v.trim())
    })
}

/// The vendor, family, model and stepping of the first CPU of a `/proc/cpuinfo` text.
fn cpu_id_of(text: &str) -> Option<String> {
    let f = |k| cpuinfo_field(text, k);
    Some(format!(
        "{} family {} model {} stepping {}",
        f("vendor_id")?,
        f("cpu family")?,
        f("model")?,
        f("stepping")?
    ))
}

#[cfg(target_arch = "x86_64")]
fn simd() -> Vec<&'static str> {
    use std::arch::is_x86_feature_detected as has;
    let all: [(&'static str, bool); 11] = [
        ("sse2", has!("sse2")),
        ("sse4.1", has!("sse4.1")),
        ("sse4.2", has!("sse4.2")),
        ("avx", has!("avx")),
        ("avx2", has!("avx2")),
        ("fma", has!("fma")),
        ("f16c", has!("f16c")),
        ("avx512f", has!("avx512f")),
        ("avx512bw", has!("avx512bw")),
        ("avx512vl", has!("avx512vl")),
        ("avx512vnni", has!("avx512vnni")),
    ];
    all.into_iter()
        .filter(|(_, on)| *on)
        .map(|(n, _)| n)
        .collect()
}

#[cfg(target_arch = "aarch64")]
fn simd() -> Vec<&'static str> {
    use std::arch::is_aarch64_feature_detected as has;
    let all: [(&'static str, bool); 4] = [
        ("neon", has!("neon")),
        ("fp16", has!("fp16")),
        ("dotprod", has!("dotprod")),
        ("sve2", has!("sve2")),
    ];
    all.into_iter()
        .filter(|(_, on)| *on)
        .map(|(n, _)| n)
        .collect()
}

#[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
fn simd() -> Vec<&'static str> {
    Vec::new()
}

/// This machine.
pub fn this() -> Machine {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    Machine {
        cpu_model: cpuinfo_field(&cpuinfo, "model name")
            .unwrap_or("unknown")
            .to_string(),
        cpu_id: cpu_id_of(&cpuinfo).unwrap_or_else(|| "unknown".into()),
        arch: std::env::consts::ARCH,
        cores: std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
        simd: simd(),
        policy_kernels: hdnf_policy::kernels::describe(),
        hdnf_version: env!("CARGO_PKG_VERSION"),
    }
}

/// Writes [`this`] as pretty JSON to `path`.
pub fn write(path: &Path) -> std::io::Result<()> {
    let text = serde_json::to_string_pretty(&this()).map_err(std::io::Error::other)?;
    std::fs::write(path, text + "\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    const CPUINFO: &str = "processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 23\n\
                           model\t\t: 1\nmodel name\t: AMD EPYC\nstepping\t: 2\n\
                           processor\t: 1\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\n";

    #[test]
    fn the_cpu_is_named_by_its_first_model_name_and_its_numbers() {
        assert_eq!(cpuinfo_field(CPUINFO, "model name"), Some("AMD EPYC"));
        // "model" is its own key, not the start of "model name".
        assert_eq!(cpuinfo_field(CPUINFO, "model"), Some("1"));
        assert_eq!(
            cpu_id_of(CPUINFO).as_deref(),
            Some("AuthenticAMD family 23 model 1 stepping 2")
        );
        assert_eq!(cpu_id_of("model name\t: ARM\n"), None);
    }
}
