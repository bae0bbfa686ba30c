//! The summary statistics of the lab's tables.

/// The `p`-quantile of sorted `xs` (linear interpolation); NaN for none. In f64: the tables
/// print what plotters' `Quartiles` (f32) would round.
///
/// ```
/// assert_eq!(hdnf_lab::stats::quantile(&[1.0, 2.0, 3.0, 4.0], 0.5), 2.5);
/// ```
pub fn quantile(xs: &[f64], p: f64) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    let h = p * (xs.len() - 1) as f64;
    let (i, f) = (h.floor() as usize, h.fract());
    xs[i] + (xs[(i + 1).min(xs.len() - 1)] - xs[i]) * f
}

/// The mean of `xs`; NaN for none.
pub fn mean(xs: impl IntoIterator<Item = f64>) -> f64 {
    let (n, sum) = xs
        .into_iter()
        .fold((0usize, 0.0), |(n, s), x| (n + 1, s + x));
    if n == 0 { f64::NAN } else { sum / n as f64 }
}
