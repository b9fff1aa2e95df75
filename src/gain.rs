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
//! `sigma / 4` (weight: the bin's total, point: its weighted mean) and evaluates each bin's posterior
//! from the particles within `WINDOW` sigma (the Gaussian term of the others is below 1e-7 of
//! its peak), grouped: particles whose predictions lie within `sigma / 32` of each other share one
//! kernel value, at their weighted mean prediction, and enter as one set of sufficient statistics.
//! The cost per action is thus at most (outcome bins) x (groups in a window) x k^2, whatever N. It is within 1 % (or 1e-3 nats) of the exact value on the shipped
//! problems (tested).

use crate::belief::gaussian_entropy;
use nalgebra::DMatrix;

/// Half-width, in sigma, of the window of particles whose Gaussian term is evaluated.
pub const WINDOW: f64 = 6.0;
/// Width of an outcome bin, in sigma.
pub const BIN: f64 = 0.25;
/// Width of a particle group (particles whose predictions are this close share one kernel value), in sigma.
pub const GROUP: f64 = 1.0 / 32.0;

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

/// Weighted sufficient statistics of a particle subset: `sum w`, `sum w x`, `sum w x x^T`.
#[derive(Clone, Debug)]
struct Stats {
    w: f64,
    s: Vec<f64>,
    q: Vec<f64>,
}

impl Stats {
    fn zero(k: usize) -> Stats {
        Stats {
            w: 0.0,
            s: vec![0.0; k],
            q: vec![0.0; k * k],
        }
    }

    fn add(&mut self, scale: f64, x: &[f64]) {
        let k = self.s.len();
        self.w += scale;
        for a in 0..k {
            self.s[a] += scale * x[a];
            for b in 0..=a {
                self.q[a * k + b] += scale * x[a] * x[b];
            }
        }
    }

    fn add_stats(&mut self, scale: f64, other: &Stats) {
        self.w += scale * other.w;
        for (a, b) in self.s.iter_mut().zip(&other.s) {
            *a += scale * b;
        }
        for (a, b) in self.q.iter_mut().zip(&other.q) {
            *a += scale * b;
        }
    }

    fn entropy(&self, resolution: &[f64]) -> f64 {
        let k = self.s.len();
        if self.w <= 0.0 {
            return gaussian_entropy(&DMatrix::zeros(k, k), resolution);
        }
        let mean: Vec<f64> = self.s.iter().map(|s| s / self.w).collect();
        let cov = DMatrix::from_fn(k, k, |a, b| {
            let (a, b) = if a >= b { (a, b) } else { (b, a) };
            (self.q[a * k + b] / self.w - mean[a] * mean[b]).max(if a == b { 0.0 } else { f64::NEG_INFINITY })
        });
        gaussian_entropy(&cov, resolution)
    }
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
    let mut all = Stats::zero(k);
    for (i, w) in weights.iter().enumerate() {
        all.add(*w, &values[i * k..(i + 1) * k]);
    }
    all.entropy(resolution)
}

/// Information gain by binned outcomes and windowed posteriors: near-linear in the particle count.
pub fn information_gain(
    weights: &[f64],
    values: &[f64],
    k: usize,
    resolution: &[f64],
    predicted: &[f64],
    sensor: &Sensor,
) -> f64 {
    let n = weights.len();
    let mut all = Stats::zero(k);
    let mut none = Stats::zero(k);
    let mut order: Vec<usize> = Vec::with_capacity(n);
    for i in 0..n {
        let x = &values[i * k..(i + 1) * k];
        all.add(weights[i], x);
        if predicted[i].is_finite() {
            order.push(i);
        } else {
            none.add(weights[i], x);
        }
    }
    let prior = all.entropy(resolution);
    order.sort_by(|&a, &b| predicted[a].total_cmp(&predicted[b]).then(a.cmp(&b)));
    // Particle groups: runs of the sorted events within `GROUP` sigma, each with its statistics and
    // its weighted mean prediction.
    let group_width = GROUP * sensor.sigma;
    let mut groups: Vec<(f64, Stats)> = Vec::new();
    let mut events = Stats::zero(k);
    let mut start = 0usize;
    while start < order.len() {
        let first = predicted[order[start]];
        let mut stats = Stats::zero(k);
        let mut mean = 0.0;
        let mut end = start;
        while end < order.len() && predicted[order[end]] < first + group_width {
            let i = order[end];
            stats.add(weights[i], &values[i * k..(i + 1) * k]);
            mean += weights[i] * predicted[i];
            end += 1;
        }
        let mean = if stats.w > 0.0 { mean / stats.w } else { first };
        events.add_stats(1.0, &stats);
        groups.push((mean, stats));
        start = end;
    }
    let m = sensor.miss;
    let norm = 1.0 / (sensor.sigma * (2.0 * std::f64::consts::PI).sqrt());
    let mut expected = 0.0;
    // Outcome bins over the groups.
    let width = BIN * sensor.sigma;
    let (mut lo, mut hi) = (0usize, 0usize);
    let mut start = 0usize;
    while start < groups.len() {
        let first = groups[start].0;
        let mut end = start;
        let (mut w_bin, mut o_bin) = (0.0, 0.0);
        while end < groups.len() && groups[end].0 < first + width {
            w_bin += groups[end].1.w;
            o_bin += groups[end].1.w * groups[end].0;
            end += 1;
        }
        start = end;
        if w_bin <= 0.0 {
            continue;
        }
        let outcome = o_bin / w_bin;
        while lo < groups.len() && groups[lo].0 < outcome - WINDOW * sensor.sigma {
            lo += 1;
        }
        hi = hi.max(lo);
        while hi < groups.len() && groups[hi].0 <= outcome + WINDOW * sensor.sigma {
            hi += 1;
        }
        let mut post = Stats::zero(k);
        for (mean, stats) in &groups[lo..hi] {
            let z = (outcome - mean) / sensor.sigma;
            post.add_stats((1.0 - m) * norm * (-0.5 * z * z).exp(), stats);
        }
        post.add_stats(m / sensor.max_length, &none);
        expected += w_bin * post.entropy(resolution);
    }
    if none.w > 0.0 {
        let mut post = Stats::zero(k);
        post.add_stats(1.0 - m, &none);
        post.add_stats(m, &events);
        expected += none.w * post.entropy(resolution);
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
        let mut post = Stats::zero(k);
        for i in 0..n {
            post.add(
                weights[i] * sensor.likelihood(predicted[j], predicted[i]),
                &values[i * k..(i + 1) * k],
            );
        }
        expected += weights[j] * post.entropy(resolution);
    }
    prior - expected
}
