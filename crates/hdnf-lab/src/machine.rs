//! The machine an experiment ran on, written beside its CSVs (`machine.json`), so that a reader
//! can tell machines apart: the CPU model, the SIMD features it offers, and the kernels the
//! learned policies ran with (`hdnf_policy::kernels`).

use std::path::Path;

use serde::Serialize;

/// What `machine.json` holds.
#[derive(Debug, Clone, Serialize)]
pub struct Machine {
    /// The CPU's model name (`/proc/cpuinfo`), or `unknown`.
    pub cpu_model: String,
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

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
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
    Machine {
        cpu_model: cpu_model(),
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
