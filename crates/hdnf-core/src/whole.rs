//! Whole numbers as JSON may write them: `7` or `7.0`. JSON has one number type, and JSON
//! Schema counts `7.0` as an integer, so the fields that the OpenAPI document types as integers
//! accept both; `7.5`, a negative number, one past the type's range, or one written with a
//! fraction from 2^53 on (where a float no longer holds every whole number) is refused by name.
//!
//! ```
//! #[derive(serde::Deserialize)]
//! struct T {
//!     #[serde(deserialize_with = "hdnf_core::whole::u64")]
//!     id: u64,
//! }
//! let t: T = serde_json::from_str(r#"{"id": 7.0}"#).unwrap();
//! assert_eq!(t.id, 7);
//! assert!(serde_json::from_str::<T>(r#"{"id": 7.5}"#).is_err());
//! ```

use serde::Deserializer;
use serde::de::{Error, Unexpected, Visitor};

struct Whole(u64);

impl Visitor<'_> for Whole {
    type Value = u64;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "a whole number in [0, {}]", self.0)
    }

    fn visit_u64<E: Error>(self, v: u64) -> Result<u64, E> {
        if v <= self.0 {
            Ok(v)
        } else {
            Err(E::invalid_value(Unexpected::Unsigned(v), &self))
        }
    }

    fn visit_i64<E: Error>(self, v: i64) -> Result<u64, E> {
        match u64::try_from(v) {
            Ok(v) => self.visit_u64(v),
            Err(_) => Err(E::invalid_value(Unexpected::Signed(v), &self)),
        }
    }

    fn visit_f64<E: Error>(self, v: f64) -> Result<u64, E> {
        // Below 2^53 a float is the whole number it was written as; from 2^53 on it may not be
        // (`9007199254740993.0` reads as ...992), so such a number must be written without a
        // fraction.
        if v.fract() == 0.0 && (0.0..9_007_199_254_740_992.0).contains(&v) {
            self.visit_u64(v as u64)
        } else {
            Err(E::invalid_value(Unexpected::Float(v), &self))
        }
    }
}

/// A `u64` from `7` or `7.0`.
pub fn u64<'de, D: Deserializer<'de>>(d: D) -> Result<u64, D::Error> {
    d.deserialize_u64(Whole(u64::MAX))
}

/// A `usize` from `7` or `7.0`.
pub fn usize<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
    d.deserialize_u64(Whole(usize::MAX as u64))
        .map(|v| v as usize)
}
