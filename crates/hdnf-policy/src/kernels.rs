//! Which matrix kernels tract runs the policies with, fixed once per process.
//!
//! tract picks its kernels (matrix products, `tanh`, sums) by the instruction sets the CPU
//! offers, once, the first time it needs one. Different kernels add the same products in a
//! different order, so the same policy gives actions that differ in the last bits on an
//! AVX-512 CPU and on an AVX2-only one. An action moves a station, and a moved station moves
//! the next observation, so a deployment, and the plan's metrics, can differ between machines.
//!
//! [`Kernels::Portable`], the default, restricts tract to the instruction sets every CPU of the
//! architecture has (on x86-64: SSE2, with tract's generic kernels, written in plain Rust), by
//! tract's own knob, `TRACT_CPU_ISA`, set programmatically before tract probes the CPU. The
//! plan of a policy is then the same on every x86-64 CPU. [`Kernels::Native`] lets tract pick
//! for the CPU (and `TRACT_CPU_ISA` in the environment edit what it sees, to emulate another
//! CPU); it is kept for measurements, and plans made with it say so.
//!
//! ```
//! use hdnf_policy::kernels::{self, Kernels};
//! assert_eq!(kernels::in_force(), Kernels::Portable);
//! assert!(kernels::describe().starts_with("portable"));
//! ```

use std::sync::OnceLock;

use tract_onnx::prelude::tract_linalg::isa::{self, Isa};
use tract_onnx::prelude::tract_linalg::knobs::TRACT_CPU_ISA;

/// How tract picks the kernels that run a policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kernels {
    /// Only the instruction sets every CPU of the architecture has: the same actions, bit for
    /// bit, on every x86-64 CPU. The default.
    Portable,
    /// What tract picks for this CPU (AVX2 and FMA, AVX-512, ...), as `TRACT_CPU_ISA` edits it.
    /// The actions differ in the last bits from one CPU class to another.
    Native,
}

impl Kernels {
    /// Both, the default first.
    pub const ALL: &'static [Kernels] = &[Kernels::Portable, Kernels::Native];

    /// The name `HDNF_POLICY_KERNELS` and the reports use.
    pub fn name(self) -> &'static str {
        match self {
            Kernels::Portable => "portable",
            Kernels::Native => "native",
        }
    }
}

impl std::str::FromStr for Kernels {
    type Err = hdnf_core::names::UnknownName;

    fn from_str(s: &str) -> Result<Kernels, Self::Err> {
        hdnf_core::names::parse(s, Kernels::ALL, Kernels::name)
    }
}

static IN_FORCE: OnceLock<Kernels> = OnceLock::new();

/// Why a selection could not be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum KernelError {
    /// Another selection was fixed first (selections are once per process).
    #[error("the policy kernels are already {0}, and cannot become {1} in this process")]
    AlreadySelected(&'static str, &'static str),
    /// tract probed the CPU before the selection, so its kernels are not the portable ones.
    #[error("tract chose its kernels ({0}) before the portable selection was made")]
    ProbedFirst(String),
}

/// The instruction sets tract may use, as a `TRACT_CPU_ISA` edit: every feature of this
/// architecture removed, so only its baseline is left.
fn portable_edit(arch: isa::Arch) -> String {
    Isa::ALL
        .into_iter()
        .filter(|i| i.arch() == arch && !i.is_arch())
        .map(|i| format!("-{}", i.name()))
        .collect::<Vec<_>>()
        .join(",")
}

/// Fixes the kernels for this process. Call it before any policy is loaded; a second call
/// with the same selection is a no-op, with another an error.
pub fn select(k: Kernels) -> Result<Kernels, KernelError> {
    let fixed = *IN_FORCE.get_or_init(|| {
        // A build for an architecture tract has no kernel tree for runs the generic
        // kernels anyway.
        if let Some(arch) = isa::Arch::ALL.into_iter().find(|a| a.is_native())
            && k == Kernels::Portable
        {
            TRACT_CPU_ISA.set(Some(portable_edit(arch)));
        }
        k
    });
    if fixed != k {
        return Err(KernelError::AlreadySelected(fixed.name(), k.name()));
    }
    check()?;
    Ok(fixed)
}

/// The selection in force, [`Kernels::Portable`] if none was made yet (this fixes it).
pub fn in_force() -> Kernels {
    match IN_FORCE.get() {
        Some(k) => *k,
        None => match select(Kernels::Portable) {
            Ok(k) => k,
            Err(_) => IN_FORCE.get().copied().unwrap_or(Kernels::Portable),
        },
    }
}

/// Checks that the selection holds: with [`Kernels::Portable`], tract's view of the CPU must
/// be its architecture's baseline.
pub fn check() -> Result<(), KernelError> {
    let set = isa::native();
    if IN_FORCE.get() == Some(&Kernels::Portable) && set.level() != 0 {
        return Err(KernelError::ProbedFirst(format!("{set:?}")));
    }
    Ok(())
}

/// One line for reports and CSV sidecars: the selection and the instruction sets tract uses,
/// as `portable (tract ISA x86_64, sse2)`.
pub fn describe() -> String {
    let k = in_force();
    let set = isa::native();
    format!("{} (tract ISA {set:?}, {})", k.name(), set.nickname())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn portable_is_the_baseline_and_fixed_once() {
        assert_eq!(select(Kernels::Portable), Ok(Kernels::Portable));
        assert_eq!(isa::native().level(), 0, "{:?}", isa::native());
        assert_eq!(
            select(Kernels::Native),
            Err(KernelError::AlreadySelected("portable", "native"))
        );
        assert_eq!(in_force(), Kernels::Portable);
        assert!(
            describe().starts_with("portable (tract ISA "),
            "{}",
            describe()
        );
    }

    #[test]
    fn names_parse_back() {
        for k in [Kernels::Portable, Kernels::Native] {
            assert_eq!(k.name().parse::<Kernels>(), Ok(k));
        }
        assert!("fast".parse::<Kernels>().is_err());
    }
}
