//! The belief over world parameters: a weighted particle set with weights kept in log space.
//!
//! - Drawn from the prior (a multivariate normal from the tree's covariance, truncated to the bounds by
//!   rejection; a particle still outside after `MAX_REJECTIONS` draws is clamped to the bounds; a
//!   parameter with a uniform prior is drawn uniformly over its bounds).
//! - Normalised with log-sum-exp, so no weight underflows to a NaN.
//! - Resampled systematically when the effective sample size falls below the file's fraction; the
//!   interpreter then regularises the set with Metropolis moves (`interp::rejuvenate`).
//! - Entropy of any subset: the Gaussian approximation `1/2 log((2 pi e)^k det(Sigma_P + R))`, with
//!   `R = diag(r^2)` and `r` one hundredth of each parameter's prior standard deviation, so that a
//!   localised parameter cannot drive it to minus infinity.

use nalgebra::{DMatrix, DVector};
use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};
use seqasub_lang::tree::{Constraint, Expr, TaskTree};

/// Draws per particle before a truncated prior sample is clamped to its bounds.
pub const MAX_REJECTIONS: usize = 1000;
/// How many prior draws loading makes to check a file's constraints (`where ...`)...
pub const CONSTRAINT_DRAWS: usize = 10_000;
/// ... and the fraction of them that must hold every constraint: below it, the truncated prior is
/// too small a part of the prior to draw by rejection (a file is refused rather than clamped).
pub const MIN_ADMISSIBLE_FRACTION: f64 = 0.01;
/// The entropy regulariser as a fraction of each parameter's prior standard deviation.
pub const RESOLUTION_FRACTION: f64 = 0.01;

#[derive(Clone, Debug, PartialEq)]
pub struct Belief {
    pub dim: usize,
    /// Row-major: particle `i` is `particles[i * dim..(i + 1) * dim]`.
    pub particles: Vec<f64>,
    /// Normalised log-weights (log-sum-exp is zero).
    pub log_weights: Vec<f64>,
    /// `exp(log_weights)`, summing to one.
    pub weights: Vec<f64>,
    pub bounds: Vec<Option<(f64, f64)>>,
    /// Per-parameter entropy resolution `r`.
    pub resolution: Vec<f64>,
    /// Which parameters have a uniform prior (drawn uniformly over their bounds).
    pub uniform: Vec<bool>,
    /// The world's constraints (`where ...`), to which the prior is truncated with the bounds.
    pub constraints: Vec<Constraint>,
    /// Each discrete parameter's prior probabilities (`categorical(..)`), empty for a continuous
    /// one: its value is the index of one of them.
    pub categories: Vec<Vec<f64>>,
}

/// The Cholesky factor of a covariance, with a small ridge if it is only semi-definite.
pub fn cholesky(cov: &DMatrix<f64>) -> DMatrix<f64> {
    let n = cov.nrows();
    let scale = (0..n).map(|i| cov[(i, i)].abs()).fold(0.0, f64::max).max(1e-300);
    let mut ridge = 0.0;
    for _ in 0..12 {
        let m = cov + DMatrix::identity(n, n) * ridge;
        if let Some(c) = nalgebra::linalg::Cholesky::new(m) {
            return c.l();
        }
        ridge = if ridge == 0.0 { scale * 1e-12 } else { ridge * 100.0 };
    }
    DMatrix::from_diagonal(&DVector::from_iterator(n, (0..n).map(|i| cov[(i, i)].max(0.0).sqrt())))
}

/// The index that `u` (uniform in `[0, 1)`) picks from probabilities adding up to one.
pub fn categorical_draw(probabilities: &[f64], u: f64) -> usize {
    let mut cumulative = 0.0;
    for (i, p) in probabilities.iter().enumerate() {
        cumulative += p;
        if u < cumulative {
            return i;
        }
    }
    probabilities.len().saturating_sub(1)
}

fn in_bounds(bounds: &[Option<(f64, f64)>], constraints: &[Constraint], x: &[f64]) -> bool {
    bounds
        .iter()
        .zip(x)
        .all(|(b, v)| b.is_none_or(|(lo, hi)| *v >= lo && *v <= hi))
        && constraints.iter().all(|c| c.holds(x))
}

impl Belief {
    /// `n` particles from the tree's prior, equally weighted.
    pub fn from_prior(tree: &TaskTree, n: usize, rng: &mut impl RngExt) -> Belief {
        let dim = tree.params.len();
        let mean: Vec<f64> = tree.params.iter().map(|p| p.mean).collect();
        let cov = DMatrix::from_fn(dim, dim, |i, j| tree.covariance[i][j]);
        let bounds: Vec<_> = tree.params.iter().map(|p| p.bounds).collect();
        let mut belief = Belief {
            dim,
            particles: Vec::with_capacity(n * dim),
            log_weights: vec![-(n as f64).ln(); n],
            weights: vec![1.0 / n as f64; n],
            bounds,
            resolution: resolution(tree),
            uniform: tree.params.iter().map(|p| p.uniform).collect(),
            constraints: tree.constraints.clone(),
            categories: tree
                .params
                .iter()
                .map(|p| p.categories.iter().map(|c| c.probability).collect())
                .collect(),
        };
        let l = cholesky(&cov);
        for _ in 0..n {
            let x = belief.draw_truncated(&mean, &l, rng);
            belief.particles.extend_from_slice(&x);
        }
        // A draw clamped to the bounds after `MAX_REJECTIONS` may still violate a constraint
        // (loading checks that at least `MIN_ADMISSIBLE_FRACTION` of prior draws hold, so this is
        // rare): it takes the place of an admissible draw instead.
        if !belief.constraints.is_empty() {
            let admissible: Vec<usize> = (0..n).filter(|&i| belief.in_bounds(belief.particle(i))).collect();
            if !admissible.is_empty() && admissible.len() < n {
                for i in 0..n {
                    if !belief.in_bounds(belief.particle(i)) {
                        let from = admissible[i % admissible.len()];
                        belief.particles.copy_within(from * dim..(from + 1) * dim, i * dim);
                    }
                }
            }
        }
        belief
    }

    /// One draw of `mean + L z` within the bounds.
    pub fn draw_truncated(&self, mean: &[f64], l: &DMatrix<f64>, rng: &mut impl RngExt) -> Vec<f64> {
        let dim = mean.len();
        let mut x = vec![0.0; dim];
        for _ in 0..MAX_REJECTIONS {
            let z: Vec<f64> = (0..dim).map(|_| StandardNormal.sample(rng)).collect();
            for i in 0..dim {
                x[i] = mean[i] + (0..=i).map(|j| l[(i, j)] * z[j]).sum::<f64>();
            }
            // A uniform parameter (uncorrelated, its bounds its support) replaces its normal draw.
            for i in 0..dim {
                if self.uniform.get(i).copied().unwrap_or(false)
                    && let Some((lo, hi)) = self.bounds[i]
                {
                    x[i] = rng.random_range(lo..hi);
                }
            }
            // A discrete parameter (uncorrelated) draws one of its values by their probabilities.
            for (i, probabilities) in self.categories.iter().enumerate() {
                if !probabilities.is_empty() && i < dim {
                    x[i] = categorical_draw(probabilities, rng.random()) as f64;
                }
            }
            if in_bounds(&self.bounds, &self.constraints, &x) {
                return x;
            }
        }
        for (v, b) in x.iter_mut().zip(&self.bounds) {
            if let Some((lo, hi)) = b {
                *v = v.clamp(*lo, *hi);
            }
        }
        x
    }

    pub fn len(&self) -> usize {
        self.log_weights.len()
    }

    /// The discrete parameters (`categorical(..)`), in order.
    pub fn discrete(&self) -> Vec<usize> {
        (0..self.dim)
            .filter(|&i| self.categories.get(i).is_some_and(|c| !c.is_empty()))
            .collect()
    }

    /// The posterior probability of each value of discrete parameter `param` (empty for a
    /// continuous one).
    pub fn probabilities(&self, param: usize) -> Vec<f64> {
        let k = self.categories.get(param).map_or(0, Vec::len);
        let mut out = vec![0.0; k];
        for (i, w) in self.weights.iter().enumerate() {
            let v = self.particle(i)[param];
            if v >= 0.0 && (v as usize) < k {
                out[v as usize] += w;
            }
        }
        out
    }

    /// The set over its continuous parameters only (`None` when it has no discrete one), and
    /// which parameter each of its dimensions is: what the Gaussian fits (the independent
    /// proposal, the mode census) read, a value's index being no coordinate.
    pub fn continuous_view(&self) -> Option<(Belief, Vec<usize>)> {
        let discrete = self.discrete();
        if discrete.is_empty() {
            return None;
        }
        let kept: Vec<usize> = (0..self.dim).filter(|i| !discrete.contains(i)).collect();
        let d = kept.len();
        let mut particles = Vec::with_capacity(self.len() * d);
        for i in 0..self.len() {
            let p = self.particle(i);
            particles.extend(kept.iter().map(|&k| p[k]));
        }
        let pick = |v: &[Option<(f64, f64)>]| kept.iter().map(|&k| v[k]).collect();
        let view = Belief {
            dim: d,
            particles,
            log_weights: self.log_weights.clone(),
            weights: self.weights.clone(),
            bounds: pick(&self.bounds),
            resolution: kept.iter().map(|&k| self.resolution[k]).collect(),
            uniform: kept
                .iter()
                .map(|&k| self.uniform.get(k).copied().unwrap_or(false))
                .collect(),
            constraints: Vec::new(),
            categories: vec![Vec::new(); d],
        };
        Some((view, kept))
    }

    pub fn is_empty(&self) -> bool {
        self.log_weights.is_empty()
    }

    pub fn particle(&self, i: usize) -> &[f64] {
        &self.particles[i * self.dim..(i + 1) * self.dim]
    }

    /// Add per-particle log-likelihoods and renormalise. Returns the log of the normaliser,
    /// `ln sum_i w_i exp(l_i)`: the log marginal likelihood of the update under the set (minus
    /// infinity when no particle can explain it).
    pub fn update(&mut self, log_likelihood: &[f64]) -> f64 {
        for (w, l) in self.log_weights.iter_mut().zip(log_likelihood) {
            *w += l;
        }
        self.normalise()
    }

    /// Log-sum-exp normalisation; returns the log-sum-exp it removed. Non-finite log-weights (which
    /// no likelihood here produces) are treated as impossible; if every weight is impossible the
    /// set falls back to uniform (and the result is minus infinity).
    pub fn normalise(&mut self) -> f64 {
        let max = self
            .log_weights
            .iter()
            .copied()
            .filter(|w| w.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        let lse = if !max.is_finite() {
            let uniform = -(self.len() as f64).ln();
            self.log_weights.iter_mut().for_each(|w| *w = uniform);
            f64::NEG_INFINITY
        } else {
            let sum: f64 = self
                .log_weights
                .iter()
                .filter(|w| w.is_finite())
                .map(|w| (w - max).exp())
                .sum();
            let lse = max + sum.ln();
            for w in &mut self.log_weights {
                *w = if w.is_finite() { *w - lse } else { f64::NEG_INFINITY };
            }
            lse
        };
        self.weights = self.log_weights.iter().map(|w| w.exp()).collect();
        lse
    }

    /// Effective sample size `1 / sum w^2`, in `[1, N]`.
    pub fn ess(&self) -> f64 {
        let s: f64 = self.weights.iter().map(|w| w * w).sum();
        if s > 0.0 {
            (1.0 / s).clamp(1.0, self.len() as f64)
        } else {
            1.0
        }
    }

    pub fn mean(&self) -> Vec<f64> {
        let mut m = vec![0.0; self.dim];
        for (i, w) in self.weights.iter().enumerate() {
            for (k, v) in self.particle(i).iter().enumerate() {
                m[k] += w * v;
            }
        }
        m
    }

    /// The posterior mean of an expression of the parameters (`estimate(..)`): its weighted mean
    /// over the particles.
    pub fn estimate(&self, e: &Expr) -> f64 {
        self.weights
            .iter()
            .enumerate()
            .map(|(i, w)| w * e.eval(self.particle(i)))
            .sum()
    }

    /// The posterior standard deviation of an expression of the parameters (`std(EXPR)`): its
    /// weighted spread over the particles, about its weighted mean.
    pub fn std_of(&self, e: &Expr) -> f64 {
        let values: Vec<f64> = (0..self.len()).map(|i| e.eval(self.particle(i))).collect();
        let mean: f64 = self.weights.iter().zip(&values).map(|(w, v)| w * v).sum();
        let variance: f64 = self
            .weights
            .iter()
            .zip(&values)
            .map(|(w, v)| w * (v - mean) * (v - mean))
            .sum();
        variance.max(0.0).sqrt()
    }

    /// Weighted covariance of the listed parameters.
    pub fn covariance(&self, params: &[usize]) -> DMatrix<f64> {
        let mean = self.mean();
        let k = params.len();
        let mut c = DMatrix::zeros(k, k);
        let done = match k {
            1 => self.lower_sums::<1>(params, &mean, &mut c),
            2 => self.lower_sums::<2>(params, &mean, &mut c),
            3 => self.lower_sums::<3>(params, &mean, &mut c),
            4 => self.lower_sums::<4>(params, &mean, &mut c),
            5 => self.lower_sums::<5>(params, &mean, &mut c),
            6 => self.lower_sums::<6>(params, &mean, &mut c),
            _ => false,
        };
        if !done {
            self.lower_sums_any(params, &mean, &mut c);
        }
        for a in 0..k {
            for b in 0..a {
                c[(b, a)] = c[(a, b)];
            }
        }
        c
    }

    /// The lower triangle of `covariance`'s sums, added into `c`: each entry `sum_i (w_i d_a) d_b`
    /// in particle order.
    fn lower_sums_any(&self, params: &[usize], mean: &[f64], c: &mut DMatrix<f64>) {
        let k = params.len();
        for (i, w) in self.weights.iter().enumerate() {
            let p = self.particle(i);
            for a in 0..k {
                let da = p[params[a]] - mean[params[a]];
                for b in 0..=a {
                    c[(a, b)] += w * da * (p[params[b]] - mean[params[b]]);
                }
            }
        }
    }

    /// The lower triangle of `covariance`'s sums with the parameter count `K` a constant, kept in
    /// registers: each entry `sum_i (w_i d_a) d_b` in particle order, as the loop over any count
    /// adds it (`d` the particle's deviation from the mean, taken once). False (and `c` untouched)
    /// when a parameter index is out of range.
    #[inline(always)]
    fn lower_sums<const K: usize>(&self, params: &[usize], mean: &[f64], c: &mut DMatrix<f64>) -> bool {
        let Ok(params) = <&[usize; K]>::try_from(params) else {
            return false;
        };
        if params.iter().any(|&p| p >= self.dim || p >= mean.len()) {
            return false;
        }
        let mut sums = [[0.0; K]; K];
        for (i, w) in self.weights.iter().enumerate() {
            let p = self.particle(i);
            let mut d = [0.0; K];
            for a in 0..K {
                d[a] = p[params[a]] - mean[params[a]];
            }
            for a in 0..K {
                for b in 0..=a {
                    sums[a][b] += w * d[a] * d[b];
                }
            }
        }
        for a in 0..K {
            for b in 0..=a {
                c[(a, b)] = sums[a][b];
            }
        }
        true
    }

    pub fn std(&self) -> Vec<f64> {
        let all: Vec<usize> = (0..self.dim).collect();
        let c = self.covariance(&all);
        (0..self.dim).map(|i| c[(i, i)].max(0.0).sqrt()).collect()
    }

    /// Gaussian-approximation entropy (nats) of the listed parameters.
    pub fn entropy(&self, params: &[usize]) -> f64 {
        gaussian_entropy(
            &self.covariance(params),
            &params.iter().map(|&p| self.resolution[p]).collect::<Vec<_>>(),
        )
    }

    /// Systematic resampling: the indices of the chosen parents, then equal weights.
    pub fn resample_systematic(&mut self, rng: &mut impl RngExt) -> Vec<usize> {
        self.resample_systematic_to(self.len(), rng)
    }

    /// Systematic resampling into `n` particles (the indices of the chosen parents), then equal
    /// weights.
    pub fn resample_systematic_to(&mut self, n: usize, rng: &mut impl RngExt) -> Vec<usize> {
        let parents = self.len();
        let u0: f64 = rng.random::<f64>() / n as f64;
        let mut cumulative = 0.0;
        let mut j = 0;
        let mut chosen = Vec::with_capacity(n);
        for i in 0..n {
            let u = u0 + i as f64 / n as f64;
            while j + 1 < parents && cumulative + self.weights[j] < u {
                cumulative += self.weights[j];
                j += 1;
            }
            chosen.push(j);
        }
        let mut next = Vec::with_capacity(self.particles.len());
        for &c in &chosen {
            next.extend_from_slice(self.particle(c));
        }
        self.particles = next;
        self.log_weights = vec![-(n as f64).ln(); n];
        self.weights = vec![1.0 / n as f64; n];
        chosen
    }

    /// Whether a parameter vector lies within the prior's bounds and meets its constraints.
    pub fn in_bounds(&self, x: &[f64]) -> bool {
        in_bounds(&self.bounds, &self.constraints, x)
    }
}

/// `1/2 log((2 pi e)^k det(cov + diag(r^2)))`.
pub fn gaussian_entropy(cov: &DMatrix<f64>, resolution: &[f64]) -> f64 {
    let k = cov.nrows();
    if k == 0 {
        return 0.0;
    }
    let mut m = cov.clone();
    for i in 0..k {
        m[(i, i)] += resolution[i] * resolution[i];
    }
    let log_det = match nalgebra::linalg::Cholesky::new(m.clone()) {
        Some(c) => 2.0 * c.l().diagonal().iter().map(|d| d.ln()).sum::<f64>(),
        None => (0..k).map(|i| (resolution[i] * resolution[i]).max(1e-300).ln()).sum(),
    };
    0.5 * (k as f64 * (2.0 * std::f64::consts::PI * std::f64::consts::E).ln() + log_det)
}

/// Every parameter's entropy resolution `r`: `RESOLUTION_FRACTION` of its prior standard
/// deviation. The one place the formula lives (the experiment's uncertainty reduction uses it too).
pub fn resolution(tree: &TaskTree) -> Vec<f64> {
    tree.params.iter().map(|p| p.std * RESOLUTION_FRACTION).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// The covariance with the parameter count a constant is the bits of the loop over any
    /// count, for every count and for parameter lists in any order, with repeats.
    #[test]
    fn the_unrolled_covariance_is_the_bits_of_the_loop() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(34);
        for case in 0..120 {
            let dim = 1 + case % 8;
            let n = rng.random_range(1..400);
            let weights: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..1.0)).collect();
            let belief = Belief {
                dim,
                particles: (0..n * dim).map(|_| rng.random_range(-3.0..3.0)).collect(),
                log_weights: weights.iter().map(|w| w.ln()).collect(),
                weights,
                bounds: vec![None; dim],
                resolution: vec![1e-3; dim],
                uniform: vec![false; dim],
                constraints: Vec::new(),
                categories: Vec::new(),
            };
            let k = 1 + rng.random_range(0..dim.min(7));
            let params: Vec<usize> = (0..k).map(|_| rng.random_range(0..dim)).collect();
            let mean = belief.mean();
            let mut expected = DMatrix::zeros(k, k);
            belief.lower_sums_any(&params, &mean, &mut expected);
            for a in 0..k {
                for b in 0..a {
                    expected[(b, a)] = expected[(a, b)];
                }
            }
            let got = belief.covariance(&params);
            let bits = |m: &DMatrix<f64>| m.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(&got),
                bits(&expected),
                "case {case} (dim {dim}, params {params:?})"
            );
        }
    }

    /// `std(EXPR)` of a linear expression is what the covariance gives it:
    /// `var(a z + b h) = a^2 var z + 2 a b cov(z, h) + b^2 var h`.
    #[test]
    fn the_spread_of_a_linear_expression_is_the_covariance_s() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(36);
        for _ in 0..50 {
            let n = rng.random_range(2..300);
            let weights: Vec<f64> = (0..n).map(|_| rng.random_range(0.01..1.0)).collect();
            let total: f64 = weights.iter().sum();
            let weights: Vec<f64> = weights.iter().map(|w| w / total).collect();
            let belief = Belief {
                dim: 2,
                particles: (0..2 * n).map(|_| rng.random_range(-3.0..3.0)).collect(),
                log_weights: weights.iter().map(|w| w.ln()).collect(),
                weights,
                bounds: vec![None; 2],
                resolution: vec![1e-3; 2],
                uniform: vec![false; 2],
                constraints: Vec::new(),
                categories: Vec::new(),
            };
            let (a, b) = (rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
            let e = Expr::Add(
                Box::new(Expr::Mul(Box::new(Expr::Const(a)), Box::new(Expr::Param(0)))),
                Box::new(Expr::Mul(Box::new(Expr::Const(b)), Box::new(Expr::Param(1)))),
            );
            let c = belief.covariance(&[0, 1]);
            let expected = (a * a * c[(0, 0)] + 2.0 * a * b * c[(0, 1)] + b * b * c[(1, 1)]).sqrt();
            let got = belief.std_of(&e);
            assert!(
                (got - expected).abs() <= 1e-9 * (1.0 + expected),
                "{got} against {expected}"
            );
        }
    }
}
