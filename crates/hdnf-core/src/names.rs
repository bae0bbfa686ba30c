//! The names of the domain's enums, as JSON, the CLI and the reports write them: one table per
//! enum gives `as_str`, `ALL`, [`std::str::FromStr`], [`std::fmt::Display`] and, with the
//! `clap` feature, `clap::ValueEnum`, so that no shell parses them by hand. Other crates name
//! their enums with [`parse`] over their own table.
//!
//! ```
//! use hdnf_core::scenario::Interference;
//! assert_eq!("co_channel".parse::<Interference>(), Ok(Interference::CoChannel));
//! assert_eq!(Interference::Orthogonal.to_string(), "orthogonal");
//! let e = "loud".parse::<Interference>().unwrap_err();
//! assert_eq!(e.to_string(), "unknown value `loud` (orthogonal, co_channel)");
//! ```

/// A name that no variant has.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown value `{given}` ({known})")]
pub struct UnknownName {
    /// What was given.
    pub given: String,
    /// The names there are, comma-separated.
    pub known: String,
}

/// The variant of `all` called `s`.
///
/// ```
/// #[derive(Debug, Clone, Copy, PartialEq)]
/// enum Side { Left, Right }
/// let name = |s: Side| match s { Side::Left => "left", Side::Right => "right" };
/// assert_eq!(hdnf_core::names::parse("right", &[Side::Left, Side::Right], name), Ok(Side::Right));
/// assert!(hdnf_core::names::parse("up", &[Side::Left, Side::Right], name).is_err());
/// ```
pub fn parse<T: Copy>(
    s: &str,
    all: &[T],
    name: impl Fn(T) -> &'static str,
) -> Result<T, UnknownName> {
    all.iter()
        .copied()
        .find(|&v| name(v) == s)
        .ok_or_else(|| UnknownName {
            given: s.to_string(),
            known: all.iter().map(|&v| name(v)).collect::<Vec<_>>().join(", "),
        })
}

/// Implements the names of a unit enum from a table `Variant => "name"`.
macro_rules! named_enum {
    ($ty:ident { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every variant, in declaration order.
            pub const ALL: &'static [$ty] = &[$($ty::$variant),+];

            /// Its name.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::names::UnknownName;

            fn from_str(s: &str) -> Result<$ty, $crate::names::UnknownName> {
                $crate::names::parse(s, Self::ALL, Self::as_str)
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        $crate::names::named_enum_clap!($ty);
    };
}
pub(crate) use named_enum;

/// `clap::ValueEnum` for a `named_enum!` (with the `clap` feature).
#[cfg(feature = "clap")]
macro_rules! named_enum_clap {
    ($ty:ident) => {
        impl ::clap::ValueEnum for $ty {
            fn value_variants<'a>() -> &'a [Self] {
                Self::ALL
            }

            fn to_possible_value(&self) -> Option<::clap::builder::PossibleValue> {
                Some(::clap::builder::PossibleValue::new(self.as_str()))
            }
        }
    };
}

/// Without the `clap` feature, nothing.
#[cfg(not(feature = "clap"))]
macro_rules! named_enum_clap {
    ($ty:ident) => {};
}
pub(crate) use named_enum_clap;
