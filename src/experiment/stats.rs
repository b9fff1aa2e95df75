//! Means with 95% confidence intervals.

/// Two-sided 97.5% quantiles of Student's t for 1..=30 degrees of freedom.
const T975: [f64; 30] = [
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
    2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042,
];

/// The 97.5% quantile of Student's t with `df` degrees of freedom (normal beyond 30, with the
/// first-order correction).
pub fn t975(df: usize) -> f64 {
    match df {
        0 => f64::NAN,
        1..=30 => T975[df - 1],
        _ => 1.959964 + 2.372 / df as f64,
    }
}

/// Mean and half-width of its 95% confidence interval; the half-width is 0 for one value.
pub fn mean_ci(values: &[f64]) -> Option<(f64, f64)> {
    let n = values.len();
    if n == 0 {
        return None;
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    if n == 1 {
        return Some((mean, 0.0));
    }
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    Some((mean, t975(n - 1) * (var / n as f64).sqrt()))
}

/// `mean ± half` with the half-width to two significant digits and the mean to the same decimals
/// (three significant digits when the half-width is zero).
pub fn format_ci(mean: f64, half: f64) -> String {
    let magnitude = |v: f64| {
        if v > 0.0 && v.is_finite() {
            v.log10().floor() as i32
        } else {
            0
        }
    };
    let decimals = if half > 0.0 {
        1 - magnitude(half)
    } else {
        2 - magnitude(mean.abs())
    };
    let d = decimals.clamp(0, 6) as usize;
    format!("{mean:.d$} ± {half:.d$}")
}

/// Wilson's 95% interval of a proportion `k / n`.
pub fn wilson(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let z: f64 = 1.959964;
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
    let half = z / (1.0 + z * z / n) * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The median of the finite values, `None` when there are none.
pub fn median(values: &[f64]) -> Option<f64> {
    quantile(values, 0.5)
}

/// The `q` quantile of the finite values (linear between order statistics).
pub fn quantile(values: &[f64], q: f64) -> Option<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let at = q * (v.len() - 1) as f64;
    let (lo, hi) = (at.floor() as usize, at.ceil() as usize);
    Some(v[lo] + (v[hi] - v[lo]) * (at - lo as f64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_match_hand_computed_values() {
        let (mean, half) = mean_ci(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!(mean, 2.5);
        // s = sqrt(5/3), t(3) = 3.182: 3.182 * sqrt(5/3) / 2 = 2.054
        assert!((half - 2.054).abs() < 1e-3, "{half}");
        let (lo, hi) = wilson(10, 20);
        assert!((lo - 0.299).abs() < 1e-3 && (hi - 0.701).abs() < 1e-3, "{lo} {hi}");
        assert_eq!(wilson(20, 20).1, 1.0);
        assert_eq!(format_ci(5.05, 0.105), "5.05 ± 0.10");
        assert_eq!(format_ci(0.0123, 0.0004), "0.01230 ± 0.00040");
        assert_eq!(format_ci(5.0, 0.0), "5.00 ± 0.00");
        assert_eq!(format_ci(120.1, 31.6), "120 ± 32");
    }

    #[test]
    fn quantiles_interpolate_and_skip_what_is_not_finite() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
        assert_eq!(median(&[f64::NAN, 5.0]), Some(5.0));
        assert_eq!(median(&[f64::NAN]), None);
        assert_eq!(quantile(&[0.0, 10.0], 0.9), Some(9.0));
    }
}
