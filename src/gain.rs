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
//! action; it is the reference of the tests. `information_gain` (and `Prepared::gain`, which shares
//! the whole belief's statistics between the candidates of one selection) groups the particles
//! that predict an event into cells of `GROUP` sigma on the prediction axis (a counting sort,
//! `O(N)`), each cell one set of weighted sufficient statistics at its weighted mean prediction;
//! groups the outcomes into bins of `BIN` sigma (weight: the bin's total, point: its weighted mean);
//! and evaluates each bin's posterior from the groups within `WINDOW` sigma (the Gaussian term of
//! the others is below 2e-8 of its peak, far below the misfire term), with a tabulated kernel. The
//! cost per action is thus `O(N)` plus (outcome bins) x (groups in a window) x k^2. At every
//! selection of whole runs of the shipped problems it is within 0.012 nats of the exact value,
//! and within 1.5 % for gains of at least 0.5 nats (`tests/gain_accuracy.rs`; measured 0.0089
//! nats and 1.2 %); a gain of a few hundredths of a nat may be off by most of itself.

use crate::belief::gaussian_entropy;
use crate::dispatch::avx2_or_baseline;
use nalgebra::DMatrix;
use std::borrow::Cow;

/// Half-width, in sigma, of the window of particles whose Gaussian term is evaluated.
pub const WINDOW: f64 = 6.0;
/// Width of an outcome bin, in sigma.
pub const BIN: f64 = 1.0;
/// Width of a particle group (the particles whose predictions fall in one cell this wide share one
/// kernel value), in sigma.
pub const GROUP: f64 = 1.0 / 4.0;
/// Steps per sigma of the tabulated Gaussian kernel (linear interpolation in between).
const KERNEL_STEPS: f64 = 64.0;

/// `exp(-z^2 / 2)` at `z = i / KERNEL_STEPS` for `|z| <= WINDOW` (and one step beyond), once.
fn kernel_table() -> &'static [f64] {
    use std::sync::OnceLock;
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let n = (WINDOW * KERNEL_STEPS) as usize + 2;
        (0..n)
            .map(|i| (-0.5 * (i as f64 / KERNEL_STEPS).powi(2)).exp())
            .collect()
    })
}

/// `exp(-z^2 / 2)`, interpolated linearly in the table.
#[inline(always)]
fn kernel(table: &[f64], z: f64) -> f64 {
    let x = z.abs() * KERNEL_STEPS;
    // Through `i64`: one conversion instruction on baseline x86-64 where `usize` takes a
    // branch on the sign bit; `x` is never negative, and NaN goes to 0 either way.
    let i = x as i64 as usize;
    match (table.get(i), table.get(i + 1)) {
        (Some(a), Some(b)) => {
            let f = x - i as f64;
            a + (b - a) * f
        }
        _ => (-0.5 * z * z).exp(),
    }
}

/// `post += sum over groups lo..hi of scale * kernel((outcome - mean) / sigma) * stats`, with the
/// statistics' width `S` known to the compiler (the common parameter counts), or any width.
#[allow(clippy::too_many_arguments)]
fn window_sum<const S: usize>(
    post: &mut [f64],
    stats: &[f64],
    means: &[f64],
    range: std::ops::Range<usize>,
    outcome: f64,
    sigma: f64,
    scale: f64,
    table: &[f64],
) {
    let inv = 1.0 / sigma;
    if S == 0 {
        let width = post.len();
        for g in range {
            let c = scale * kernel(table, (outcome - means[g]) * inv);
            for (p, v) in post.iter_mut().zip(&stats[g * width..(g + 1) * width]) {
                *p += c * v;
            }
        }
        return;
    }
    let Ok(acc) = <&mut [f64; S]>::try_from(&mut post[..]) else {
        return;
    };
    let mut local = *acc;
    // The kernel's values of a run of groups first, then their sums: the same operations in the
    // same order, but the table's lookups no longer wait on the sums nor the sums on them.
    let mut weights = [0.0; WINDOW_RUN];
    let mut start = range.start;
    while start < range.end {
        let end = (start + WINDOW_RUN).min(range.end);
        for (c, mean) in weights.iter_mut().zip(&means[start..end]) {
            *c = scale * kernel(table, (outcome - mean) * inv);
        }
        for (g, &c) in (start..end).zip(&weights) {
            if let Ok(v) = <&[f64; S]>::try_from(&stats[g * S..(g + 1) * S]) {
                for t in 0..S {
                    local[t] += c * v[t];
                }
            }
        }
        start = end;
    }
    *acc = local;
}

/// Groups whose kernel values `window_sum` computes ahead of their sums.
const WINDOW_RUN: usize = 32;

/// The sensor of one action: noise, miss probability and the segment's length.
#[derive(Clone, Copy, Debug)]
pub struct Sensor {
    pub sigma: f64,
    pub miss: f64,
    pub max_length: f64,
}

impl Sensor {
    /// The probe's sensor for a motion of at most `max_length`.
    pub fn new(probe: &seqasub_lang::tree::Probe, max_length: f64) -> Sensor {
        Sensor {
            sigma: probe.noise,
            miss: probe.miss,
            max_length,
        }
    }

    /// The sensor of one motion: its task's noise and miss probability where it gives them
    /// (`sensor { .. }`), else the probe's.
    pub fn of(probe: &seqasub_lang::tree::Probe, motion: &crate::motion::Motion) -> Sensor {
        Sensor {
            sigma: motion.noise.unwrap_or(probe.noise),
            miss: motion.miss.unwrap_or(probe.miss),
            max_length: motion.max_length,
        }
    }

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

impl Sensor {
    /// How surprising `observed` is under the belief's posterior predictive (the particles'
    /// `predicted` observations, with their `weights`), as a tail probability in [0, 1]: the
    /// smaller of two. Its kind (the guard fired, or not): `min(1, 2 P(kind))`. Its distance,
    /// when it fired: `2 min(F(y), 1 - F(y))`, with `F` the predictive distribution of the
    /// distance given that the guard fires. Each particle's part is this sensor's: a Gaussian of
    /// `sigma` about its prediction with probability `1 - miss` (no event with `miss`); a
    /// particle that predicts no event fires uniformly along the motion with probability `miss`.
    /// The particles are a sample of the belief, thin in its tails: each particle's Gaussian is
    /// widened by a kernel bandwidth `h = 1.06 s n^(-1/5)` (Silverman's rule, `s` the weighted
    /// spread of the particles' distances, `n` their effective number), so that an observation in
    /// the belief's tail is not taken for one beyond every particle. Under a model that is right,
    /// `P(tail <= a)` is about `a` (at most `2a`).
    pub fn tail_probability(&self, observed: f64, predicted: &[f64], weights: &[f64]) -> f64 {
        let m = self.miss;
        let (mut mass, mut sum, mut square) = (0.0, 0.0, 0.0);
        for (p, w) in predicted.iter().zip(weights) {
            if p.is_finite() {
                mass += w;
                sum += w * p;
                square += w * w;
            }
        }
        let sigma = if mass > 0.0 {
            let mean = sum / mass;
            let var = predicted
                .iter()
                .zip(weights)
                .filter(|(p, _)| p.is_finite())
                .map(|(p, w)| w * (p - mean) * (p - mean))
                .sum::<f64>()
                / mass;
            let n = mass * mass / square.max(f64::MIN_POSITIVE);
            let h = 1.06 * var.max(0.0).sqrt() * n.powf(-0.2);
            (self.sigma * self.sigma + h * h).sqrt()
        } else {
            self.sigma
        };
        let (mut below, mut fired, mut total) = (0.0, 0.0, 0.0);
        for (p, w) in predicted.iter().zip(weights) {
            total += w;
            if p.is_finite() {
                fired += w * (1.0 - m);
                if observed.is_finite() {
                    below += w * (1.0 - m) * normal_cdf((observed - p) / sigma);
                }
            } else {
                fired += w * m;
                if observed.is_finite() {
                    below += w * m * (observed / self.max_length).clamp(0.0, 1.0);
                }
            }
        }
        if total.is_nan() || total <= 0.0 {
            return 1.0;
        }
        let tail = if observed.is_finite() {
            let kind = 2.0 * fired / total;
            let value = if fired > 0.0 {
                let f = below / fired;
                2.0 * f.min(1.0 - f)
            } else {
                0.0
            };
            kind.min(value)
        } else {
            2.0 * (total - fired) / total
        };
        tail.clamp(0.0, 1.0)
    }
}

/// `P(Z <= z)` of a standard normal, accurate in the far tails (through `erfc`).
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

/// Fisher's combination of independent tail probabilities: `X = -2 sum ln p_k` is chi-squared
/// with `2n` degrees of freedom when every `p_k` is uniform; returns `(X, P(chi2_2n >= X))`. The
/// upper tail of an even-degree chi-squared is `exp(-X/2) sum_{k<n} (X/2)^k / k!`, summed in log
/// space. A `p_k` of 0 counts as `f64::MIN_POSITIVE`. No probabilities: `(0, 1)`.
pub fn fisher_combined(tails: &[f64]) -> (f64, f64) {
    let n = tails.len();
    if n == 0 {
        return (0.0, 1.0);
    }
    let x: f64 = tails.iter().map(|p| -2.0 * p.clamp(f64::MIN_POSITIVE, 1.0).ln()).sum();
    let half = x / 2.0;
    // log of (X/2)^k / k! for k = 0..n, then log-sum-exp.
    let mut terms = Vec::with_capacity(n);
    let mut log_term = 0.0;
    for k in 0..n {
        if k > 0 {
            log_term += if half > 0.0 { half.ln() } else { f64::NEG_INFINITY } - (k as f64).ln();
        }
        terms.push(log_term);
    }
    let max = terms.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let sum: f64 = terms.iter().map(|t| (t - max).exp()).sum();
    let p = (-half + max + sum.ln()).exp();
    (x, p.clamp(0.0, 1.0))
}

/// Weighted sufficient statistics of a particle subset, flat: `[sum w, sum w x (k), sum w x x^T
/// (lower triangle, k (k + 1) / 2)]`. Flat slices, so that thousands of groups need no allocation.
const fn stride(k: usize) -> usize {
    1 + k + k * (k + 1) / 2
}

/// A cell's row in the grouping's dense pass: the statistics (`stride(k)` lanes) and the weighted
/// sum of the predictions, padded to a multiple of four lanes (one 256-bit vector each).
const fn row_width(k: usize) -> usize {
    (stride(k) + 1).next_multiple_of(4)
}

/// The largest parameter count whose dense pass has its lanes fixed at compile time.
const LANES_K: usize = 5;

/// The dense pass's lanes. Lane `j` of a row adds `a[ia[j]] * b[ib[j]]`, where
/// `a = [w, w x_0, .., w x_{k-1}]` and `b = [1, x_0, .., x_{k-1}, p, 0]`: each statistic is the very
/// product `stats_add_any` adds (a factor of 1 is exact), with the prediction's `w p` and the
/// padding's `w 0` after them. The lanes run `w x_a`, then `w x_a x_a`, then `w x_a x_b` for
/// `b < a`, then `w` and `w p`, so that four neighbouring lanes take their factors from few
/// places. `order[s]` is the lane of statistic `s` in `stats_add_any`'s layout; the prediction's
/// lane is `order[stride(k)]`.
struct Lanes<const W: usize> {
    ia: [usize; W],
    ib: [usize; W],
    order: [usize; W],
}

impl<const W: usize> Lanes<W> {
    const fn of(k: usize) -> Lanes<W> {
        assert!(W == row_width(k));
        let mut lanes = Lanes {
            ia: [0; W],
            ib: [k + 2; W],
            order: [0; W],
        };
        fill_lanes(k, &mut lanes.ia, &mut lanes.ib, &mut lanes.order);
        lanes
    }
}

/// `Lanes` of any parameter count, built at run time.
struct LaneTables {
    ia: Vec<usize>,
    ib: Vec<usize>,
    order: Vec<usize>,
}

impl LaneTables {
    fn of(k: usize) -> LaneTables {
        let row = row_width(k);
        let mut t = LaneTables {
            ia: vec![0; row],
            ib: vec![k + 2; row],
            order: vec![0; row],
        };
        fill_lanes(k, &mut t.ia, &mut t.ib, &mut t.order);
        t
    }

    /// Adds a particle (weight `w`, parameters `x`, prediction `p`) to a row; `a` and `b` are
    /// buffers of `k + 3`.
    fn add(&self, row: &mut [f64], a: &mut [f64], b: &mut [f64], w: f64, x: &[f64], p: f64) {
        lane_factors(a, b, w, x, p);
        for (v, (&i, &j)) in row.iter_mut().zip(self.ia.iter().zip(&self.ib)) {
            *v += a[i] * b[j];
        }
    }
}

/// A particle's factors of `Lanes`: `a = [w, w x_0, .., w x_{k-1}]`, `b = [1, x_0, .., x_{k-1}, p,
/// 0]` (`a` and `b` at least `k + 3` long).
#[inline(always)]
fn lane_factors(a: &mut [f64], b: &mut [f64], w: f64, x: &[f64], p: f64) {
    let k = x.len();
    a[0] = w;
    b[0] = 1.0;
    for j in 0..k {
        a[1 + j] = w * x[j];
        b[1 + j] = x[j];
    }
    b[k + 1] = p;
    b[k + 2] = 0.0;
}

/// The lanes of `Lanes`, into tables of `row_width(k)` (`ib` filled with `k + 2`, the padding's).
const fn fill_lanes(k: usize, ia: &mut [usize], ib: &mut [usize], order: &mut [usize]) {
    let mut lane = 0;
    // `w x_a`
    let mut a = 0;
    while a < k {
        (ia[lane], ib[lane], order[1 + a]) = (1 + a, 0, lane);
        lane += 1;
        a += 1;
    }
    // `w x_a x_a`, then `w x_a x_b` for `b < a` (statistic `1 + k + a (a + 1) / 2 + b`)
    let mut a = 0;
    while a < k {
        (ia[lane], ib[lane], order[1 + k + a * (a + 1) / 2 + a]) = (1 + a, 1 + a, lane);
        lane += 1;
        a += 1;
    }
    let mut a = 1;
    while a < k {
        let mut b = 0;
        while b < a {
            (ia[lane], ib[lane], order[1 + k + a * (a + 1) / 2 + b]) = (1 + a, 1 + b, lane);
            lane += 1;
            b += 1;
        }
        a += 1;
    }
    (ia[lane], ib[lane], order[0]) = (0, 0, lane);
    (ia[lane + 1], ib[lane + 1], order[stride(k)]) = (0, k + 1, lane + 1);
}

/// `order` of `Lanes`: the lane of each statistic of `stats_add_any`'s layout, then the
/// prediction's.
fn row_order(k: usize) -> Cow<'static, [usize]> {
    match k {
        1 => Cow::Borrowed(const { &Lanes::<{ row_width(1) }>::of(1).order }),
        2 => Cow::Borrowed(const { &Lanes::<{ row_width(2) }>::of(2).order }),
        3 => Cow::Borrowed(const { &Lanes::<{ row_width(3) }>::of(3).order }),
        4 => Cow::Borrowed(const { &Lanes::<{ row_width(4) }>::of(4).order }),
        5 => Cow::Borrowed(const { &Lanes::<{ row_width(5) }>::of(5).order }),
        _ => Cow::Owned(LaneTables::of(k).order),
    }
}

#[inline]
fn stats_add(stats: &mut [f64], k: usize, scale: f64, x: &[f64]) {
    match k {
        1 => stats_add_k::<1>(stats, scale, x),
        2 => stats_add_k::<2>(stats, scale, x),
        3 => stats_add_k::<3>(stats, scale, x),
        4 => stats_add_k::<4>(stats, scale, x),
        5 => stats_add_k::<5>(stats, scale, x),
        _ => stats_add_any(stats, k, scale, x),
    }
}

/// `stats_add` with the parameter count a constant, so that the inlined loops are unrolled.
#[inline(always)]
fn stats_add_k<const K: usize>(stats: &mut [f64], scale: f64, x: &[f64]) {
    stats_add_any(stats, K, scale, x)
}

#[inline(always)]
fn stats_add_any(stats: &mut [f64], k: usize, scale: f64, x: &[f64]) {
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

/// Parameter counts up to this have their entropies computed on the stack.
const STACK_K: usize = 8;

fn stats_entropy(stats: &[f64], k: usize, resolution: &[f64]) -> f64 {
    match k {
        1 => stats_entropy_k::<1>(stats, k, resolution),
        2 => stats_entropy_k::<2>(stats, k, resolution),
        3 => stats_entropy_k::<3>(stats, k, resolution),
        4 => stats_entropy_k::<4>(stats, k, resolution),
        5 => stats_entropy_k::<5>(stats, k, resolution),
        _ => stats_entropy_k::<0>(stats, k, resolution),
    }
}

/// `stats_entropy` with the parameter count `K` a constant where it is one of the common ones
/// (0: read `k`), so that its loops are unrolled; the same arithmetic in the same order.
#[inline(always)]
fn stats_entropy_k<const K: usize>(stats: &[f64], k: usize, resolution: &[f64]) -> f64 {
    let k = if K == 0 { k } else { K };
    let w = stats[0];
    if k == 0 {
        return 0.0;
    }
    if k > STACK_K || w <= 0.0 {
        return stats_entropy_matrix(stats, k, resolution);
    }
    // `1/2 log((2 pi e)^k det(cov + diag(r^2)))` by an in-place Cholesky factorisation, as
    // `gaussian_entropy` computes it, without allocating.
    let mut mean = [0.0; STACK_K];
    for a in 0..k {
        mean[a] = stats[1 + a] / w;
    }
    let q = &stats[1 + k..];
    let mut m = [0.0; STACK_K * STACK_K];
    let mut t = 0;
    for a in 0..k {
        for b in 0..=a {
            let v = q[t] / w - mean[a] * mean[b];
            m[a * STACK_K + b] = if a == b {
                v.max(0.0) + resolution[a] * resolution[a]
            } else {
                v
            };
            t += 1;
        }
    }
    // The determinant as a product of the factor's squared diagonal, one logarithm at the end (the
    // diagonal is at least the resolution squared, so k <= 8 factors stay far from underflow).
    let mut det = 1.0;
    for a in 0..k {
        let mut d = m[a * STACK_K + a];
        for c in 0..a {
            d -= m[a * STACK_K + c] * m[a * STACK_K + c];
        }
        if d <= 0.0 || !d.is_finite() {
            return stats_entropy_matrix(stats, k, resolution);
        }
        let l = d.sqrt();
        m[a * STACK_K + a] = l;
        det *= d;
        for b in a + 1..k {
            let mut v = m[b * STACK_K + a];
            for c in 0..a {
                v -= m[b * STACK_K + c] * m[a * STACK_K + c];
            }
            m[b * STACK_K + a] = v / l;
        }
    }
    if !(det > 0.0 && det.is_finite()) {
        return stats_entropy_matrix(stats, k, resolution);
    }
    0.5 * (k as f64 * (2.0 * std::f64::consts::PI * std::f64::consts::E).ln() + det.ln())
}

/// `stats_entropy` through nalgebra: any `k`, and the cases the stack version hands over.
fn stats_entropy_matrix(stats: &[f64], k: usize, resolution: &[f64]) -> f64 {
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

/// `x.floor() as i64` without a call into libm (baseline x86-64 has no rounding instruction).
fn floor(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

/// The most cells the dense pass numbers (`i32`).
const I32_CELLS: f64 = 2_147_483_647.0;

/// `2^52`: from here on every `f64` is an integer.
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// `x.floor()` with neither a call into libm nor a branch, so that loops of it vectorise on
/// baseline x86-64: `x + 2^52 - 2^52` rounds `x` to an integer, which is then stepped down if it
/// came out above `x`. Every `f64` from `2^52` on is an integer already.
#[inline(always)]
fn floor_f64(x: f64) -> f64 {
    let big = TWO_52.copysign(x);
    let r = (x + big) - big;
    let r = if r > x { r - 1.0 } else { r };
    if x.abs() < TWO_52 { r } else { x }
}

/// The least and greatest finite prediction, and how many there are (the events).
fn extent(predicted: &[f64]) -> (f64, f64, usize) {
    avx2_or_baseline!(extent_avx2(predicted), extent_in(predicted))
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn extent_avx2(predicted: &[f64]) -> (f64, f64, usize) {
    extent_in(predicted)
}

/// `extent`, four lanes at a time.
#[inline(always)]
fn extent_in(predicted: &[f64]) -> (f64, f64, usize) {
    let (mut lo, mut hi, mut count) = ([f64::INFINITY; 4], [f64::NEG_INFINITY; 4], [0u64; 4]);
    let mut lanes = |j: usize, p: f64| {
        let finite = p.is_finite();
        lo[j] = lo[j].min(if finite { p } else { f64::INFINITY });
        hi[j] = hi[j].max(if finite { p } else { f64::NEG_INFINITY });
        count[j] += u64::from(finite);
    };
    let mut chunks = predicted.chunks_exact(4);
    for chunk in &mut chunks {
        for (j, &p) in chunk.iter().enumerate() {
            lanes(j, p);
        }
    }
    for (j, &p) in chunks.remainder().iter().enumerate() {
        lanes(j, p);
    }
    let lo = lo.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = hi.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo, hi, count.iter().sum::<u64>() as usize)
}

/// Each prediction's cell `floor(p / cell) - min` (from 0 to below `2^31`), -1 for no event.
/// The integer is read off the bits of `c + 1.5 2^52`, which lies in `[2^52, 2^53)` (where the
/// unit is 1) and whose low 32 bits are thus `c` in two's complement, for any integer `c` in
/// `i32` (where a conversion `as i32` would not vectorise).
fn offsets(predicted: &[f64], cell: f64, min: f64, keys: &mut [i32]) {
    avx2_or_baseline!(
        offsets_avx2(predicted, cell, min, keys),
        offsets_in(predicted, cell, min, keys)
    )
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn offsets_avx2(predicted: &[f64], cell: f64, min: f64, keys: &mut [i32]) {
    offsets_in(predicted, cell, min, keys)
}

#[inline(always)]
fn offsets_in(predicted: &[f64], cell: f64, min: f64, keys: &mut [i32]) {
    for (key, &p) in keys.iter_mut().zip(predicted) {
        let c = if p.is_finite() { floor_f64(p / cell) - min } else { -1.0 };
        *key = (c + 1.5 * TWO_52).to_bits() as u32 as i32;
    }
}

/// The particles with an event, grouped into cells of `GROUP` sigma on the prediction axis, in
/// order of prediction: each group's sufficient statistics (flat, one row of `row_width(k)`
/// lanes a group, laid out as `Lanes` says: `row_order(k)` finds a statistic), its weighted mean
/// prediction, and the statistics of all of them (one row). Accumulated cell by cell in one
/// pass, `O(N + cells)`; by a sort of the cell keys when the predictions spread over far more
/// cells than there are particles.
struct Groups {
    stats: Vec<f64>,
    means: Vec<f64>,
    events: Vec<f64>,
    /// How many particles predict an event.
    count: usize,
    /// `sum_i w_i f(p_i)` over every particle, in index order (`weighted`).
    weighted: f64,
}

/// `sum_i w_i f(p_i)` in index order, as `Iterator::sum` adds (from -0).
fn weighted(weights: &[f64], predicted: &[f64], f: &impl Fn(f64) -> f64) -> f64 {
    predicted.iter().zip(weights).map(|(&p, &w)| w * f(p)).sum()
}

/// A thread's buffers for `groups`, kept between candidates (no allocation per candidate).
#[derive(Default)]
struct Scratch {
    /// Each prediction's cell, counted from the first (-1: no event).
    keys: Vec<i32>,
    /// `row_width(k)` a cell, from the first lane aligned to 32 bytes.
    cells: Vec<f64>,
    occupied: Vec<bool>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

/// `groups_in` in the thread's buffers; `f` as `Groups::weighted` takes it.
fn groups<F: Fn(f64) -> f64>(weights: &[f64], values: &[f64], k: usize, predicted: &[f64], cell: f64, f: &F) -> Groups {
    SCRATCH.with(|scratch| match scratch.try_borrow_mut() {
        Ok(mut scratch) => groups_in(&mut scratch, weights, values, k, predicted, cell, f),
        Err(_) => groups_in(&mut Scratch::default(), weights, values, k, predicted, cell, f),
    })
}

fn groups_in<F: Fn(f64) -> f64>(
    scratch: &mut Scratch,
    weights: &[f64],
    values: &[f64],
    k: usize,
    predicted: &[f64],
    cell: f64,
    f: &F,
) -> Groups {
    let width_of = stride(k);
    let (lo, hi, count) = extent(predicted);
    let mut out = Groups {
        stats: Vec::new(),
        means: Vec::new(),
        events: vec![0.0; row_width(k)],
        count,
        weighted: 0.0,
    };
    if count == 0 {
        out.weighted = weighted(weights, predicted, f);
        return out;
    }
    // The first and last cells: a prediction's cell `floor(p / cell)` is monotone in `p`.
    let (a, b) = (floor_f64(lo / cell), floor_f64(hi / cell));
    let (min, max) = (a.min(b), a.max(b));
    // Few cells (and their numbers exact): every particle into its cell in index order
    // (sequential reads), then the occupied cells in order.
    if max - min < ((2 * count + 256) as f64).min(I32_CELLS) && min.abs() < TWO_52 && max.abs() < TWO_52 {
        let range = (max - min) as usize + 1;
        let Scratch { keys, cells, occupied } = scratch;
        keys.resize(predicted.len(), 0);
        offsets(predicted, cell, min, keys);
        // The buffers are all zeros between calls (the cells used are cleared below, not the
        // whole range: predictions spread over up to 2 count + 256 cells).
        let row = row_width(k);
        // Rows start on 32 bytes, so that no 256-bit store of a row splits a cache line.
        if cells.len() < range * row + 3 {
            cells.resize(range * row + 3, 0.0);
        }
        let cells = match cells.as_ptr().align_offset(32) {
            offset if offset <= 3 => &mut cells[offset..],
            _ => &mut cells[..],
        };
        if occupied.len() < range {
            occupied.resize(range, false);
        }
        let dense = Dense {
            weights,
            values,
            predicted,
            keys,
            f,
        };
        out.weighted = dense.accumulate(k, cells, occupied);
        let order = row_order(k);
        let occupied_cells = occupied[..range].iter().filter(|o| **o).count();
        out.means.reserve(occupied_cells);
        out.stats.reserve(occupied_cells * row);
        for c in 0..range {
            if !occupied[c] {
                continue;
            }
            let cell_row = &mut cells[c * row..(c + 1) * row];
            let w = cell_row[order[0]];
            out.means.push(if w > 0.0 {
                cell_row[order[width_of]] / w
            } else {
                (min + c as f64) * cell + 0.5 * cell
            });
            out.stats.extend_from_slice(cell_row);
            stats_add_scaled(&mut out.events, 1.0, cell_row);
            cell_row.iter_mut().for_each(|v| *v = 0.0);
            occupied[c] = false;
        }
        return out;
    }
    // Predictions spread over far more cells than there are particles: sort the keys.
    sorted(weights, values, k, predicted, cell, &mut out);
    out.weighted = weighted(weights, predicted, f);
    out
}

/// `groups_in`'s grouping by a sort of the cell keys, into `out` (its `events` zero): the same
/// groups, in the same rows, as the dense pass.
fn sorted(weights: &[f64], values: &[f64], k: usize, predicted: &[f64], cell: f64, out: &mut Groups) {
    let (tables, row) = (LaneTables::of(k), row_width(k));
    let (w_lane, p_lane) = (tables.order[0], tables.order[stride(k)]);
    let (mut a, mut b) = (vec![0.0; k + 3], vec![0.0; k + 3]);
    let mut keyed: Vec<(i64, u32)> = predicted
        .iter()
        .enumerate()
        .filter(|(_, p)| p.is_finite())
        .map(|(i, p)| (floor(p / cell), i as u32))
        .collect();
    keyed.sort_unstable();
    let mut start = 0usize;
    while start < keyed.len() {
        let c = keyed[start].0;
        let offset = out.stats.len();
        out.stats.resize(offset + row, 0.0);
        let mut end = start;
        while end < keyed.len() && keyed[end].0 == c {
            let i = keyed[end].1 as usize;
            if let Some(x) = values.get(i * k..(i + 1) * k) {
                tables.add(&mut out.stats[offset..], &mut a, &mut b, weights[i], x, predicted[i]);
            }
            end += 1;
        }
        let group = &out.stats[offset..offset + row];
        let w = group[w_lane];
        out.means.push(if w > 0.0 {
            group[p_lane] / w
        } else {
            c as f64 * cell + 0.5 * cell
        });
        stats_add_scaled(&mut out.events, 1.0, group);
        start = end;
    }
}

/// The dense pass of `groups_in`: every particle with an event into its cell, in index order,
/// and `Groups::weighted` over every particle on the way (its adds wait on each other, which the
/// pass's stores hide).
struct Dense<'a, F> {
    weights: &'a [f64],
    values: &'a [f64],
    predicted: &'a [f64],
    keys: &'a [i32],
    f: &'a F,
}

impl<F: Fn(f64) -> f64> Dense<'_, F> {
    /// Every particle with an event into its cell's row (`row_width(k)` lanes, laid out as
    /// `Lanes` says), in index order; returns `Groups::weighted`. With AVX2 the rows are added
    /// four lanes to an instruction: the same products and sums in the same order, so the same
    /// bits (the tests `the_dense_pass_gives_the_same_bits_with_and_without_avx2` and
    /// `the_groups_are_the_bits_of_stats_add_cell_by_cell`).
    fn accumulate(&self, k: usize, cells: &mut [f64], occupied: &mut [bool]) -> f64 {
        match k {
            1 => self.dispatch::<1, { row_width(1) }>(cells, occupied),
            2 => self.dispatch::<2, { row_width(2) }>(cells, occupied),
            3 => self.dispatch::<3, { row_width(3) }>(cells, occupied),
            4 => self.dispatch::<4, { row_width(4) }>(cells, occupied),
            5 => self.dispatch::<5, { row_width(5) }>(cells, occupied),
            _ => self.accumulate_any(k, cells, occupied),
        }
    }

    fn dispatch<const K: usize, const W: usize>(&self, cells: &mut [f64], occupied: &mut [bool]) -> f64 {
        const { assert!(K <= LANES_K) };
        avx2_or_baseline!(
            self.accumulate_avx2::<K, W>(cells, occupied),
            self.accumulate_k::<K, W>(cells, occupied)
        )
    }

    /// The pass with `K` and the row's width `W` constants, so that the lanes' loops unroll.
    #[inline(always)]
    fn accumulate_k<const K: usize, const W: usize>(&self, cells: &mut [f64], occupied: &mut [bool]) -> f64 {
        let lanes = const { Lanes::<W>::of(K) };
        let mut sum = -0.0;
        for (i, (&p, &c)) in self.predicted.iter().zip(self.keys).enumerate() {
            let w = self.weights.get(i).copied().unwrap_or(0.0);
            sum += w * (self.f)(p);
            if c >= 0 {
                let c = c as usize;
                if let (Some(cell), Some(x)) = (cells.get_mut(c * W..(c + 1) * W), self.values.get(i * K..(i + 1) * K))
                {
                    let (mut a, mut b) = ([0.0; LANES_K + 3], [0.0; LANES_K + 3]);
                    lane_factors(&mut a, &mut b, w, x, p);
                    for j in 0..W {
                        cell[j] += a[lanes.ia[j]] * b[lanes.ib[j]];
                    }
                }
                if let Some(o) = occupied.get_mut(c) {
                    *o = true;
                }
            }
        }
        sum
    }

    /// `accumulate_k` compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    fn accumulate_avx2<const K: usize, const W: usize>(&self, cells: &mut [f64], occupied: &mut [bool]) -> f64 {
        self.accumulate_k::<K, W>(cells, occupied)
    }

    /// Any parameter count, with the lanes' tables built at run time.
    #[inline(never)]
    fn accumulate_any(&self, k: usize, cells: &mut [f64], occupied: &mut [bool]) -> f64 {
        let (tables, row) = (LaneTables::of(k), row_width(k));
        let (mut a, mut b) = (vec![0.0; k + 3], vec![0.0; k + 3]);
        let mut sum = -0.0;
        for (i, (&p, &c)) in self.predicted.iter().zip(self.keys).enumerate() {
            let w = self.weights.get(i).copied().unwrap_or(0.0);
            sum += w * (self.f)(p);
            if c >= 0 {
                let c = c as usize;
                if let (Some(cell), Some(x)) = (
                    cells.get_mut(c * row..(c + 1) * row),
                    self.values.get(i * k..(i + 1) * k),
                ) {
                    tables.add(cell, &mut a, &mut b, w, x, p);
                }
                if let Some(o) = occupied.get_mut(c) {
                    *o = true;
                }
            }
        }
        sum
    }
}

/// What every candidate of one selection shares: the statistics and entropy of the whole belief.
pub struct Prepared<'b> {
    pub weights: &'b [f64],
    pub values: &'b [f64],
    pub k: usize,
    pub resolution: &'b [f64],
    /// The whole belief's statistics, in rows' lanes (`Lanes`).
    all: Vec<f64>,
    prior: f64,
}

impl<'b> Prepared<'b> {
    pub fn new(weights: &'b [f64], values: &'b [f64], k: usize, resolution: &'b [f64]) -> Prepared<'b> {
        let mut flat = vec![0.0; stride(k)];
        for (i, w) in weights.iter().enumerate() {
            stats_add(&mut flat, k, *w, &values[i * k..(i + 1) * k]);
        }
        let prior = stats_entropy(&flat, k, resolution);
        let mut all = vec![0.0; row_width(k)];
        for (&lane, v) in row_order(k).iter().zip(&flat) {
            all[lane] = *v;
        }
        Prepared {
            weights,
            values,
            k,
            resolution,
            all,
            prior,
        }
    }

    /// The information gain of one candidate (`information_gain`).
    pub fn gain(&self, predicted: &[f64], sensor: &Sensor) -> f64 {
        gain_prepared(self, predicted, sensor, &|_| 0.0).0
    }

    /// The information gain of one candidate, and `sum_i w_i f(p_i)` over its predictions in
    /// index order (the bits of `Iterator::sum` over `w * f(p)`), taken in the same pass.
    pub fn gain_and_weighted(&self, predicted: &[f64], sensor: &Sensor, f: impl Fn(f64) -> f64) -> (f64, f64) {
        gain_prepared(self, predicted, sensor, &f)
    }
}

/// Information gain by binned outcomes and windowed, grouped posteriors: linear in the particle
/// count.
pub fn information_gain(
    weights: &[f64],
    values: &[f64],
    k: usize,
    resolution: &[f64],
    predicted: &[f64],
    sensor: &Sensor,
) -> f64 {
    Prepared::new(weights, values, k, resolution).gain(predicted, sensor)
}

fn gain_prepared<F: Fn(f64) -> f64>(prepared: &Prepared<'_>, predicted: &[f64], sensor: &Sensor, f: &F) -> (f64, f64) {
    let Prepared {
        weights,
        values,
        k,
        resolution,
        ..
    } = *prepared;
    let row = row_width(k);
    let order = row_order(k);
    let w_lane = order[0];
    let prior = prepared.prior;
    let sigma = sensor.sigma;
    let Groups {
        stats,
        means,
        events,
        count,
        weighted,
    } = groups(weights, values, k, predicted, GROUP * sigma, f);
    // The particles without an event: all of them but those with one.
    let none: Vec<f64> = if count == predicted.len() {
        vec![0.0; row]
    } else if count == 0 {
        prepared.all.clone()
    } else {
        prepared.all.iter().zip(&events).map(|(a, e)| a - e).collect()
    };
    let group = |g: usize| &stats[g * row..(g + 1) * row];
    // A row's statistics in `stats_add_any`'s layout, for the entropy.
    let mut flat = vec![0.0; stride(k)];
    let mut entropy = |post: &[f64]| {
        for (v, &lane) in flat.iter_mut().zip(order.iter()) {
            *v = post[lane];
        }
        stats_entropy(&flat, k, resolution)
    };
    let table = kernel_table();
    let m = sensor.miss;
    let norm = 1.0 / (sigma * (2.0 * std::f64::consts::PI).sqrt());
    let mut expected = 0.0;
    let mut post = vec![0.0; row];
    // Outcome bins: cells of `BIN` sigma over the groups' mean predictions.
    let width = BIN * sigma;
    let bins: Vec<i64> = means.iter().map(|&p| floor(p / width)).collect();
    let (mut lo, mut hi) = (0usize, 0usize);
    let mut start = 0usize;
    while start < means.len() {
        let b = bins[start];
        let mut end = start;
        let (mut w_bin, mut o_bin) = (0.0, 0.0);
        while end < means.len() && bins[end] == b {
            let w = group(end)[w_lane];
            w_bin += w;
            o_bin += w * means[end];
            end += 1;
        }
        start = end;
        if w_bin <= 0.0 {
            continue;
        }
        let outcome = o_bin / w_bin;
        while lo < means.len() && means[lo] < outcome - WINDOW * sigma {
            lo += 1;
        }
        hi = hi.max(lo);
        while hi < means.len() && means[hi] <= outcome + WINDOW * sigma {
            hi += 1;
        }
        post.iter_mut().for_each(|v| *v = 0.0);
        let scale = (1.0 - m) * norm;
        match row {
            // k = 1, 2, 3, 4, 5
            4 => window_sum::<4>(&mut post, &stats, &means, lo..hi, outcome, sigma, scale, table),
            8 => window_sum::<8>(&mut post, &stats, &means, lo..hi, outcome, sigma, scale, table),
            12 => window_sum::<12>(&mut post, &stats, &means, lo..hi, outcome, sigma, scale, table),
            16 => window_sum::<16>(&mut post, &stats, &means, lo..hi, outcome, sigma, scale, table),
            24 => window_sum::<24>(&mut post, &stats, &means, lo..hi, outcome, sigma, scale, table),
            _ => window_sum::<0>(&mut post, &stats, &means, lo..hi, outcome, sigma, scale, table),
        }
        stats_add_scaled(&mut post, m / sensor.max_length, &none);
        expected += w_bin * entropy(&post);
    }
    if none[w_lane] > 0.0 {
        post.iter_mut().for_each(|v| *v = 0.0);
        stats_add_scaled(&mut post, 1.0 - m, &none);
        stats_add_scaled(&mut post, m, &events);
        expected += none[w_lane] * entropy(&post);
    }
    ((prior - expected).max(0.0), weighted)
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

#[cfg(test)]
mod consistency_tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_distr::{Distribution, StandardNormal};

    fn gauss(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
        StandardNormal.sample(rng)
    }

    #[test]
    fn fisher_of_one_probability_is_itself_and_of_two_the_closed_form() {
        for p in [1.0, 0.5, 0.01, 1e-9] {
            let (_, combined) = fisher_combined(&[p]);
            assert!((combined - p).abs() <= 1e-12 * p.max(1e-300) + 1e-15, "{p}: {combined}");
        }
        // Two: P(chi2_4 >= x) = exp(-x/2) (1 + x/2), x = -2 ln(p1 p2).
        let (x, combined) = fisher_combined(&[0.2, 0.03]);
        let expected = (-x / 2.0).exp() * (1.0 + x / 2.0);
        assert!((combined - expected).abs() < 1e-12, "{combined} against {expected}");
        assert_eq!(fisher_combined(&[]), (0.0, 1.0));
        // Sixty observations all at 0.5 are not implausible; ten at 1e-4 are.
        assert!(fisher_combined(&[0.5; 60]).1 > 0.5);
        assert!(fisher_combined(&[1e-4; 10]).1 < 1e-20);
    }

    /// Observations drawn from the predictive the tail is computed under: its distribution is
    /// near uniform (a tail below 0.05 about one time in twenty, below 0.01 about one in a
    /// hundred), and an observation 6 sigma off a tight belief is very surprising.
    #[test]
    fn tails_of_a_right_model_are_uniform_and_of_a_wrong_one_small() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let sensor = Sensor {
            sigma: 0.002,
            miss: 0.01,
            max_length: 1.0,
        };
        let (mut below_05, mut below_01, n) = (0, 0, 4000);
        for _ in 0..n {
            // A belief: 200 particles predicting a contact around 0.4 m (spread 5 mm), a tenth no event.
            let predicted: Vec<f64> = (0..200)
                .map(|i| {
                    if i % 10 == 0 {
                        f64::INFINITY
                    } else {
                        0.4 + 0.005 * gauss(&mut rng)
                    }
                })
                .collect();
            let weights = vec![1.0 / 200.0; 200];
            // The truth is one of the particles; the sensor's noise and misses as modelled.
            let truth = predicted[rng.random_range(0..200)];
            let observed = match (truth.is_finite(), rng.random::<f64>() < sensor.miss) {
                (true, false) => truth + sensor.sigma * gauss(&mut rng),
                (true, true) => f64::INFINITY,
                (false, false) => f64::INFINITY,
                (false, true) => rng.random_range(0.0..1.0),
            };
            let tail = sensor.tail_probability(observed, &predicted, &weights);
            assert!((0.0..=1.0).contains(&tail));
            below_05 += usize::from(tail < 0.05);
            below_01 += usize::from(tail < 0.01);
        }
        let (f05, f01) = (below_05 as f64 / n as f64, below_01 as f64 / n as f64);
        assert!((0.03..=0.08).contains(&f05), "P(tail < 0.05) = {f05}");
        assert!(f01 <= 0.02, "P(tail < 0.01) = {f01}");
        // A tight belief at 0.4 m and an observation 12 mm (6 sigma) off.
        let predicted = vec![0.4; 100];
        let weights = vec![0.01; 100];
        let tail = sensor.tail_probability(0.412, &predicted, &weights);
        assert!(tail < 1e-8, "{tail}");
        // No event where every particle predicts one: as surprising as a miss.
        let tail = sensor.tail_probability(f64::INFINITY, &predicted, &weights);
        assert!((tail - 0.02).abs() < 1e-12, "{tail}");
    }
}

#[cfg(test)]
mod dense_tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn same(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    #[test]
    fn floor_without_libm_is_the_floor() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            1.5,
            -1.5,
            2.5,
            -2.5,
            1e-300,
            -1e-300,
            0.999_999_999_999_999_9,
            -0.999_999_999_999_999_9,
            TWO_52 - 0.5,
            -(TWO_52 - 0.5),
            TWO_52,
            -TWO_52,
            TWO_52 + 1.0,
            -(TWO_52 + 1.0),
            2.0 * TWO_52 + 2.0,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN,
        ];
        for _ in 0..20_000 {
            let scale = 10f64.powi(rng.random_range(-3..17));
            xs.push(rng.random_range(-1.0..1.0) * scale);
            let n = rng.random_range(-1_000_000i64..1_000_000) as f64;
            xs.extend([n, n + 0.5, n - f64::EPSILON * n.abs()]);
        }
        for x in xs {
            // Equal as numbers: a negative zero may come out positive, which no cell number minds.
            assert_eq!(floor_f64(x), x.floor(), "{x:e}");
        }
        assert!(floor_f64(f64::NAN).is_nan());
    }

    /// Particles predicting around `centre` with a spread, a share of them no event, some of
    /// them the same prediction (copies after resampling), some weightless.
    fn belief(rng: &mut rand_chacha::ChaCha8Rng, n: usize, k: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let weights: Vec<f64> = (0..n)
            .map(|i| if i % 37 == 0 { 0.0 } else { rng.random_range(0.0..1.0) })
            .collect();
        let values: Vec<f64> = (0..n * k).map(|_| rng.random_range(-0.05..0.05)).collect();
        let centre = rng.random_range(-0.5..0.8);
        let mut predicted: Vec<f64> = Vec::with_capacity(n);
        for i in 0..n {
            predicted.push(match i % 9 {
                0 => f64::INFINITY,
                1 if i > 0 => predicted[i - 1],
                2 => f64::NAN,
                _ => centre + rng.random_range(-0.02..0.02),
            });
        }
        (weights, values, predicted)
    }

    /// The groups by `stats_add`, one cell at a time in index order: the reference.
    fn reference(
        weights: &[f64],
        values: &[f64],
        k: usize,
        predicted: &[f64],
        cell: f64,
    ) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let mut keyed: Vec<(i64, usize)> = (0..predicted.len())
            .filter(|&i| predicted[i].is_finite())
            .map(|i| (floor(predicted[i] / cell), i))
            .collect();
        keyed.sort();
        let (mut stats, mut means, mut events) = (Vec::new(), Vec::new(), vec![0.0; stride(k)]);
        for run in keyed.chunk_by(|a, b| a.0 == b.0) {
            let mut group = vec![0.0; stride(k)];
            let mut sum = 0.0;
            for &(_, i) in run {
                stats_add(&mut group, k, weights[i], &values[i * k..(i + 1) * k]);
                sum += weights[i] * predicted[i];
            }
            means.push(if group[0] > 0.0 {
                sum / group[0]
            } else {
                run[0].0 as f64 * cell + 0.5 * cell
            });
            stats_add_scaled(&mut events, 1.0, &group);
            stats.extend(group);
        }
        (stats, means, events)
    }

    /// A grouping's rows in `stats_add_any`'s layout.
    fn flat(rows: &[f64], k: usize) -> Vec<f64> {
        let order = row_order(k);
        rows.chunks(row_width(k))
            .flat_map(|row| order[..stride(k)].iter().map(|&lane| row[lane]))
            .collect()
    }

    #[test]
    fn the_groups_are_the_bits_of_stats_add_cell_by_cell() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut scratch = Scratch::default();
        let (mut dense_cases, mut sorted_cases) = (0, 0);
        for case in 0..160 {
            let k = 1 + case % 7;
            let n = rng.random_range(1..3000);
            let (weights, values, mut predicted) = belief(&mut rng, n, k);
            if case % 4 == 3 {
                // Spread far wider than there are particles: the sort's path.
                predicted.iter_mut().for_each(|p| *p *= 1e3);
            }
            let cell = GROUP * rng.random_range(0.0005..0.004);
            let (stats, means, events) = reference(&weights, &values, k, &predicted, cell);
            let mut spread = Groups {
                stats: Vec::new(),
                means: Vec::new(),
                events: vec![0.0; row_width(k)],
                count: 0,
                weighted: 0.0,
            };
            sorted(&weights, &values, k, &predicted, cell, &mut spread);
            let none = vec![f64::INFINITY; n];
            let nothing = groups_in(&mut scratch, &weights, &values, k, &none, cell, &|_| 2.0);
            let all: f64 = weights.iter().map(|w| w * 2.0).sum();
            assert_eq!(nothing.weighted.to_bits(), all.to_bits(), "case {case}: no event");
            let f = |p: f64| if p.is_finite() { p - 0.25 } else { 1.5 };
            let groups = groups_in(&mut scratch, &weights, &values, k, &predicted, cell, &f);
            let expected: f64 = predicted.iter().zip(&weights).map(|(&p, &w)| w * f(p)).sum();
            assert_eq!(
                groups.weighted.to_bits(),
                expected.to_bits(),
                "case {case}: the weighted sum"
            );
            let dense = groups.stats.len() == spread.stats.len() && case % 4 != 3;
            dense_cases += usize::from(dense);
            sorted_cases += usize::from(case % 4 == 3);
            for (path, g) in [("groups_in", &groups), ("sorted", &spread)] {
                assert!(
                    same(&flat(&g.stats, k), &stats),
                    "case {case} (k = {k}, n = {n}), {path}: statistics"
                );
                assert!(same(&g.means, &means), "case {case}, {path}: means");
                assert!(same(&flat(&g.events, k), &events), "case {case}, {path}: events");
            }
            let events = predicted.iter().filter(|p| p.is_finite()).count();
            assert_eq!(groups.count, events, "case {case}: count");
        }
        assert!(
            dense_cases >= 100 && sorted_cases >= 30,
            "{dense_cases} dense, {sorted_cases} sorted"
        );
        // The buffers are left all zeros: a second grouping of other data is unaffected.
        let (weights, values, predicted) = belief(&mut rng, 500, 4);
        let again = groups_in(&mut scratch, &weights, &values, 4, &predicted, 0.0005, &|_| 0.0);
        let fresh = groups_in(
            &mut Scratch::default(),
            &weights,
            &values,
            4,
            &predicted,
            0.0005,
            &|_| 0.0,
        );
        assert!(same(&again.stats, &fresh.stats) && same(&again.means, &fresh.means));
    }

    /// Where the CPU has AVX2, each kernel compiled for it gives the bits of the same kernel
    /// compiled for baseline x86-64 (elsewhere only the baseline runs, and this has nothing to
    /// compare).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_dense_pass_gives_the_same_bits_with_and_without_avx2() {
        if !crate::dispatch::avx2_to_compare() {
            return;
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
        fn both<const K: usize, const W: usize>(
            dense: &Dense<'_, impl Fn(f64) -> f64>,
            range: usize,
        ) -> (Vec<f64>, Vec<f64>) {
            let (mut plain, mut avx) = (vec![0.0; range * W], vec![0.0; range * W]);
            let (mut o1, mut o2) = (vec![false; range], vec![false; range]);
            let sum = dense.accumulate_k::<K, W>(&mut plain, &mut o1);
            // SAFETY: the CPU has AVX2 (checked above).
            #[allow(unsafe_code)]
            let sum2 = unsafe { dense.accumulate_avx2::<K, W>(&mut avx, &mut o2) };
            assert_eq!(o1, o2);
            assert_eq!(sum.to_bits(), sum2.to_bits());
            (plain, avx)
        }
        for case in 0..40 {
            let k = 1 + case % 5;
            let n = rng.random_range(1..2000);
            let (weights, values, predicted) = belief(&mut rng, n, k);
            let cell = 0.0005;
            let (lo, hi, count) = extent_in(&predicted);
            // SAFETY: the CPU has AVX2 (checked above).
            #[allow(unsafe_code)]
            let (lo2, hi2, count2) = unsafe { extent_avx2(&predicted) };
            assert_eq!(
                (lo.to_bits(), hi.to_bits(), count),
                (lo2.to_bits(), hi2.to_bits(), count2)
            );
            let min = floor_f64(lo / cell);
            let (mut keys, mut keys2) = (vec![0; n], vec![0; n]);
            offsets_in(&predicted, cell, min, &mut keys);
            // SAFETY: the CPU has AVX2 (checked above).
            #[allow(unsafe_code)]
            unsafe {
                offsets_avx2(&predicted, cell, min, &mut keys2)
            };
            assert_eq!(keys, keys2, "case {case}: cells");
            for (key, p) in keys.iter().zip(&predicted) {
                let cell_of = if p.is_finite() {
                    floor(p / cell) - min as i64
                } else {
                    -1
                };
                assert_eq!(*key as i64, cell_of, "case {case}: the cell of {p}");
            }
            let range = 1 + keys.iter().copied().max().unwrap_or(0).max(0) as usize;
            let f = |p: f64| if p.is_finite() { p } else { 0.5 };
            let dense = Dense {
                weights: &weights,
                values: &values,
                predicted: &predicted,
                keys: &keys,
                f: &f,
            };
            let (plain, avx) = match k {
                1 => both::<1, { row_width(1) }>(&dense, range),
                2 => both::<2, { row_width(2) }>(&dense, range),
                3 => both::<3, { row_width(3) }>(&dense, range),
                4 => both::<4, { row_width(4) }>(&dense, range),
                _ => both::<5, { row_width(5) }>(&dense, range),
            };
            assert!(same(&plain, &avx), "case {case} (k = {k}): rows");
            assert!(
                count > 0 && plain.iter().any(|v| *v != 0.0),
                "case {case}: something was added"
            );
        }
    }
}
