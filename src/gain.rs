//! The observation model and information gain (eq. 12).
//!
//! Observation model for a guarded motion whose guard, in some particle's world, would fire at
//! distance `p` (or never, `None`): with probability `1 - m` the sensor reports `p` plus Gaussian
//! noise (or `None`); with probability `m` (the file's `miss`) it misfires: a predicted event is
//! reported as `None`, a predicted `None` as an event at a uniform distance along the segment
//! (density `m / L`). A reported distance is thus explained only by particles that predict it
//! within a few sigma: an earlier version also let any distance be a misfire (a uniform floor), and
//! the belief then settled on worlds that explained two edges away as misfires.
//!
//! Information gain `H(Phi) - E_o[H(Phi | o)]` uses the particles' own predicted observations as the
//! quadrature points of the expectation. `information_gain_exact` does exactly that, `O(N^2)` per
//! action; it is the reference of the tests. `information_gain` groups the outcomes into bins of
//! `sigma / 2` (weight: the bin's total, point: its weighted mean) and evaluates each bin's posterior
//! from the particles within `WINDOW` sigma (the Gaussian term of the others is below 1e-7 of
//! its peak), grouped: particles whose predictions lie within `sigma / 16` of each other share one
//! kernel value (tabulated, interpolated), at their weighted mean prediction, and enter as one set
//! of sufficient statistics.
//! The cost per action is thus at most (outcome bins) x (groups in a window) x k^2, whatever N. It is within 1 % (or 1e-3 nats) of the exact value on the shipped
//! problems (tested).

use crate::belief::gaussian_entropy;
use nalgebra::DMatrix;

/// Half-width, in sigma, of the window of particles whose Gaussian term is evaluated.
pub const WINDOW: f64 = 6.0;
/// Width of an outcome bin, in sigma.
pub const BIN: f64 = 0.5;
/// Width of a particle group (particles whose predictions are this close share one kernel value), in sigma.
pub const GROUP: f64 = 1.0 / 16.0;
/// Steps per sigma of the tabulated Gaussian kernel (linear interpolation in between).
const KERNEL_STEPS: f64 = 64.0;

/// `exp(-z^2 / 2)` for `|z| <= WINDOW`, tabulated once.
fn kernel(z: f64) -> f64 {
    use std::sync::OnceLock;
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let n = (WINDOW * KERNEL_STEPS) as usize + 2;
        (0..n)
            .map(|i| (-0.5 * (i as f64 / KERNEL_STEPS).powi(2)).exp())
            .collect()
    });
    let x = z.abs() * KERNEL_STEPS;
    let i = x as usize;
    if i + 1 >= table.len() {
        return (-0.5 * z * z).exp();
    }
    let f = x - i as f64;
    table[i] * (1.0 - f) + table[i + 1] * f
}

/// The sensor of one action: noise, miss probability and the segment's length.
#[derive(Clone, Copy, Debug)]
pub struct Sensor {
    pub sigma: f64,
    pub miss: f64,
    pub max_length: f64,
}

impl Sensor {
    /// `p(observed | predicted)`; `f64::INFINITY` stands for "no event" on either side.
    pub fn likelihood(&self, observed: f64, predicted: f64) -> f64 {
        let m = self.miss;
        match (observed.is_finite(), predicted.is_finite()) {
            (true, true) => {
                let z = (observed - predicted) / self.sigma;
                (1.0 - m) * (-0.5 * z * z).exp() / (self.sigma * (2.0 * std::f64::consts::PI).sqrt())
            }
            (false, true) => m,
            (true, false) => m / self.max_length,
            (false, false) => 1.0 - m,
        }
    }

    pub fn log_likelihood(&self, observed: f64, predicted: f64) -> f64 {
        match (observed.is_finite(), predicted.is_finite()) {
            (true, true) => {
                let z = (observed - predicted) / self.sigma;
                (1.0 - self.miss).ln() - 0.5 * z * z - (self.sigma * (2.0 * std::f64::consts::PI).sqrt()).ln()
            }
            _ => self.likelihood(observed, predicted).ln(),
        }
    }
}

/// Weighted sufficient statistics of a particle subset, flat: `[sum w, sum w x (k), sum w x x^T
/// (lower triangle, k (k + 1) / 2)]`. Flat slices, so that thousands of groups need no allocation.
fn stride(k: usize) -> usize {
    1 + k + k * (k + 1) / 2
}

fn stats_add(stats: &mut [f64], k: usize, scale: f64, x: &[f64]) {
    stats[0] += scale;
    let (s, q) = stats[1..].split_at_mut(k);
    let mut t = 0;
    for a in 0..k {
        let sx = scale * x[a];
        s[a] += sx;
        for b in 0..=a {
            q[t] += sx * x[b];
            t += 1;
        }
    }
}

fn stats_add_scaled(stats: &mut [f64], scale: f64, other: &[f64]) {
    for (a, b) in stats.iter_mut().zip(other) {
        *a += scale * b;
    }
}

fn stats_entropy(stats: &[f64], k: usize, resolution: &[f64]) -> f64 {
    let w = stats[0];
    if w <= 0.0 {
        return gaussian_entropy(&DMatrix::zeros(k, k), resolution);
    }
    let mean: Vec<f64> = stats[1..1 + k].iter().map(|s| s / w).collect();
    let q = &stats[1 + k..];
    let mut cov = DMatrix::zeros(k, k);
    let mut t = 0;
    for a in 0..k {
        for b in 0..=a {
            let v = q[t] / w - mean[a] * mean[b];
            cov[(a, b)] = if a == b { v.max(0.0) } else { v };
            cov[(b, a)] = cov[(a, b)];
            t += 1;
        }
    }
    gaussian_entropy(&cov, resolution)
}

/// The task's parameters of every particle, centred on the weighted mean (row-major, `k` columns).
pub fn centred_values(weights: &[f64], particles: &[f64], dim: usize, params: &[usize]) -> Vec<f64> {
    let k = params.len();
    let n = weights.len();
    let mut mean = vec![0.0; k];
    for i in 0..n {
        for (a, &p) in params.iter().enumerate() {
            mean[a] += weights[i] * particles[i * dim + p];
        }
    }
    let mut out = Vec::with_capacity(n * k);
    for i in 0..n {
        for (a, &p) in params.iter().enumerate() {
            out.push(particles[i * dim + p] - mean[a]);
        }
    }
    out
}

/// Prior entropy of the centred values.
pub fn entropy_of(weights: &[f64], values: &[f64], k: usize, resolution: &[f64]) -> f64 {
    let mut all = vec![0.0; stride(k)];
    for (i, w) in weights.iter().enumerate() {
        stats_add(&mut all, k, *w, &values[i * k..(i + 1) * k]);
    }
    stats_entropy(&all, k, resolution)
}

/// Information gain by binned outcomes and windowed, grouped posteriors: near-linear in the
/// particle count.
pub fn information_gain(
    weights: &[f64],
    values: &[f64],
    k: usize,
    resolution: &[f64],
    predicted: &[f64],
    sensor: &Sensor,
) -> f64 {
    let n = weights.len();
    let width_of = stride(k);
    let mut all = vec![0.0; width_of];
    let mut none = vec![0.0; width_of];
    let mut order: Vec<(f64, u32)> = Vec::with_capacity(n);
    for i in 0..n {
        let x = &values[i * k..(i + 1) * k];
        stats_add(&mut all, k, weights[i], x);
        if predicted[i].is_finite() {
            order.push((predicted[i], i as u32));
        } else {
            stats_add(&mut none, k, weights[i], x);
        }
    }
    let prior = stats_entropy(&all, k, resolution);
    order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    // Particle groups: runs of the sorted events within `GROUP` sigma, each with its statistics and
    // its weighted mean prediction.
    let group_width = GROUP * sensor.sigma;
    let mut means: Vec<f64> = Vec::new();
    let mut groups: Vec<f64> = Vec::new();
    let mut events = vec![0.0; width_of];
    let mut start = 0usize;
    while start < order.len() {
        let first = order[start].0;
        let offset = groups.len();
        groups.resize(offset + width_of, 0.0);
        let mut mean = 0.0;
        let mut end = start;
        while end < order.len() && order[end].0 < first + group_width {
            let (p, i) = (order[end].0, order[end].1 as usize);
            stats_add(&mut groups[offset..], k, weights[i], &values[i * k..(i + 1) * k]);
            mean += weights[i] * p;
            end += 1;
        }
        let w = groups[offset];
        means.push(if w > 0.0 { mean / w } else { first });
        stats_add_scaled(&mut events, 1.0, &groups[offset..offset + width_of]);
        start = end;
    }
    let group = |g: usize| &groups[g * width_of..(g + 1) * width_of];
    let m = sensor.miss;
    let norm = 1.0 / (sensor.sigma * (2.0 * std::f64::consts::PI).sqrt());
    let mut expected = 0.0;
    let mut post = vec![0.0; width_of];
    // Outcome bins over the groups.
    let width = BIN * sensor.sigma;
    let (mut lo, mut hi) = (0usize, 0usize);
    let mut start = 0usize;
    while start < means.len() {
        let first = means[start];
        let mut end = start;
        let (mut w_bin, mut o_bin) = (0.0, 0.0);
        while end < means.len() && means[end] < first + width {
            let w = group(end)[0];
            w_bin += w;
            o_bin += w * means[end];
            end += 1;
        }
        start = end;
        if w_bin <= 0.0 {
            continue;
        }
        let outcome = o_bin / w_bin;
        while lo < means.len() && means[lo] < outcome - WINDOW * sensor.sigma {
            lo += 1;
        }
        hi = hi.max(lo);
        while hi < means.len() && means[hi] <= outcome + WINDOW * sensor.sigma {
            hi += 1;
        }
        post.iter_mut().for_each(|v| *v = 0.0);
        for g in lo..hi {
            let z = (outcome - means[g]) / sensor.sigma;
            stats_add_scaled(&mut post, (1.0 - m) * norm * kernel(z), group(g));
        }
        stats_add_scaled(&mut post, m / sensor.max_length, &none);
        expected += w_bin * stats_entropy(&post, k, resolution);
    }
    if none[0] > 0.0 {
        post.iter_mut().for_each(|v| *v = 0.0);
        stats_add_scaled(&mut post, 1.0 - m, &none);
        stats_add_scaled(&mut post, m, &events);
        expected += none[0] * stats_entropy(&post, k, resolution);
    }
    (prior - expected).max(0.0)
}

/// The exact `O(N^2)` information gain: every particle's prediction is an outcome. Reference only.
pub fn information_gain_exact(
    weights: &[f64],
    values: &[f64],
    k: usize,
    resolution: &[f64],
    predicted: &[f64],
    sensor: &Sensor,
) -> f64 {
    let n = weights.len();
    let prior = entropy_of(weights, values, k, resolution);
    let mut expected = 0.0;
    for j in 0..n {
        if weights[j] <= 0.0 {
            continue;
        }
        let mut post = vec![0.0; stride(k)];
        for i in 0..n {
            stats_add(
                &mut post,
                k,
                weights[i] * sensor.likelihood(predicted[j], predicted[i]),
                &values[i * k..(i + 1) * k],
            );
        }
        expected += weights[j] * stats_entropy(&post, k, resolution);
    }
    prior - expected
}
