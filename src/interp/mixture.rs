//! A Gaussian mixture fitted to the weighted particles: the Metropolis moves' independent
//! proposal, and the mode census of a run's report.
//!
//! - **Clusters.** The particles are whitened by the set's own covariance (plus the entropy
//!   resolution, so that a localised parameter does not divide by zero) and split into at most
//!   `MAX_COMPONENTS` clusters by weighted k-means: the first centre is the heaviest particle,
//!   each next one the particle farthest from the centres so far (among those that carry weight),
//!   then `LLOYD_ITERATIONS` rounds of assigning and re-centring. Farthest-point seeding gives a
//!   small separated mode a centre of its own however few particles it holds, which is what lets
//!   the moves keep it. Everything is a sum in particle order: the same bits on any thread count.
//! - **Components.** Each cluster's weighted mean and covariance, its covariance shrunk towards a
//!   quarter of the set's (with the weight of `d + 1` particles) so that a cluster of one or two
//!   particles still proposes a spread.
//! - **Proposal.** A component is chosen with probability half its weight plus half of uniform
//!   (every mode, however light, is proposed into), then a draw from `N(mean, k^2 Sigma)` with
//!   `k = INDEPENDENT_WIDTH`. `log_density` is the mixture's density, for the Hastings correction.
//! - **Census** (`modes`). The clusters are merged, the closest pair first and each merged pair
//!   with the moments of both, while the closest pair's centres are within `SEPARATED_SIGMA` of
//!   their pooled spread along the line between them; the modes are the groups left holding more
//!   than `MODE_MASS` of the weight. Two modes of equal spread count apart once their centres are
//!   more than 5.7 of their std apart; the pieces k-means cuts one mode into, or a curved ridge,
//!   stay one.

use super::rejuvenate::{propose, row_major, triangular_norm};
use crate::belief::{Belief, cholesky};
use nalgebra::DMatrix;

/// The most components a fit has.
pub const MAX_COMPONENTS: usize = 4;
/// At most this many particles (a regular subsample of the set) are clustered.
pub const MAX_FIT_PARTICLES: usize = 4096;
/// Rounds of k-means after the seeding.
pub const LLOYD_ITERATIONS: usize = 4;
/// A particle carries weight for the seeding when its weight is at least this fraction of the
/// mean weight.
pub const SEED_WEIGHT: f64 = 0.1;
/// Two clusters are one mode when their centres are within this many of their pooled standard
/// deviations along the line between them.
pub const SEPARATED_SIGMA: f64 = 4.0;
/// A component whose log density term is this far below the largest adds less than 1e-16 of
/// it, and is left out of the sum.
pub const NEGLIGIBLE: f64 = 37.0;
/// A mode counts in the census when it holds more than this share of the weight.
pub const MODE_MASS: f64 = 0.01;

/// One component: `N(mean, Sigma)`, `Sigma = L L^T`.
#[derive(Clone, Debug)]
struct Component {
    weight: f64,
    mean: Vec<f64>,
    /// `L`, row-major.
    l: Vec<f64>,
    /// `L^-1`, row-major.
    l_inv: Vec<f64>,
    /// `-sum ln L_aa`: the log of the density's normaliser, up to the constant all share.
    log_norm: f64,
    /// The Cholesky factor of the cluster's own covariance (with the resolution), row-major: the
    /// census's spread.
    spread: Vec<f64>,
    /// The log of the probability the proposal picks this component.
    log_choice: f64,
    /// The cumulative choice probability up to and including this component.
    cumulative: f64,
}

/// A Gaussian mixture over the parameters (see the module's documentation).
#[derive(Clone, Debug)]
pub struct Mixture {
    dim: usize,
    width: f64,
    components: Vec<Component>,
}

/// The weighted mean and covariance of the particles `members` (weights `w`), or `None` when
/// they carry no weight. Sums in member order.
fn moments(belief: &Belief, members: &[usize], w: &[f64]) -> Option<(f64, Vec<f64>, DMatrix<f64>)> {
    let d = belief.dim;
    let total: f64 = members.iter().map(|&i| w[i]).sum();
    if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let mut mean = vec![0.0; d];
    for &i in members {
        for (m, v) in mean.iter_mut().zip(belief.particle(i)) {
            *m += w[i] * v;
        }
    }
    mean.iter_mut().for_each(|m| *m /= total);
    // The lower triangle, row by row.
    let mut lower = vec![0.0; d * (d + 1) / 2];
    let done = match d {
        1 => lower_k::<1>(belief, members, w, &mean, &mut lower),
        2 => lower_k::<2>(belief, members, w, &mean, &mut lower),
        3 => lower_k::<3>(belief, members, w, &mean, &mut lower),
        4 => lower_k::<4>(belief, members, w, &mean, &mut lower),
        5 => lower_k::<5>(belief, members, w, &mean, &mut lower),
        6 => lower_k::<6>(belief, members, w, &mean, &mut lower),
        7 => lower_k::<7>(belief, members, w, &mean, &mut lower),
        8 => lower_k::<8>(belief, members, w, &mean, &mut lower),
        _ => false,
    };
    if !done {
        let mut centred = vec![0.0; d];
        for &i in members {
            for ((c, x), m) in centred.iter_mut().zip(belief.particle(i)).zip(&mean) {
                *c = x - m;
            }
            let mut k = 0;
            for a in 0..d {
                let wa = w[i] * centred[a];
                for (slot, cb) in lower[k..k + a + 1].iter_mut().zip(&centred[..=a]) {
                    *slot += wa * cb;
                }
                k += a + 1;
            }
        }
    }
    let mut cov = DMatrix::zeros(d, d);
    let mut k = 0;
    for a in 0..d {
        for b in 0..=a {
            cov[(a, b)] = lower[k] / total;
            cov[(b, a)] = cov[(a, b)];
            k += 1;
        }
    }
    Some((total, mean, cov))
}

/// The weighted sums of `(x - mean)_a (x - mean)_b`, `b <= a`, row by row into `lower`, with
/// the parameter count `D` a constant (the same operations in the same order as the loop over
/// any count). False when the slices are not `D` long.
#[inline(always)]
fn lower_k<const D: usize>(belief: &Belief, members: &[usize], w: &[f64], mean: &[f64], lower: &mut [f64]) -> bool {
    let (Ok(mean), true) = (<&[f64; D]>::try_from(mean), lower.len() == D * (D + 1) / 2) else {
        return false;
    };
    let mut acc = [[0.0f64; D]; D];
    for &i in members {
        let Ok(x) = <&[f64; D]>::try_from(belief.particle(i)) else {
            return false;
        };
        let mut c = [0.0f64; D];
        for a in 0..D {
            c[a] = x[a] - mean[a];
        }
        for a in 0..D {
            let wa = w[i] * c[a];
            for b in 0..=a {
                acc[a][b] += wa * c[b];
            }
        }
    }
    let mut k = 0;
    for a in 0..D {
        for b in 0..=a {
            lower[k] = acc[a][b];
            k += 1;
        }
    }
    true
}

/// The index of the centre (row-major, `D` wide) nearest `y`, the first of equals: the
/// distances summed in order, as the loop over any count sums them. `None` when `y` is not `D`
/// long.
#[inline(always)]
fn nearest_k<const D: usize>(y: &[f64], centres: &[f64]) -> Option<usize> {
    let y: &[f64; D] = y.try_into().ok()?;
    let (rows, _) = centres.as_chunks::<D>();
    let mut best = (0usize, f64::INFINITY);
    for (c, centre) in rows.iter().enumerate() {
        let mut dist = 0.0;
        for a in 0..D {
            let t = y[a] - centre[a];
            dist += t * t;
        }
        if dist < best.1 {
            best = (c, dist);
        }
    }
    Some(best.0)
}

/// A fitted cluster: its particles' weight, the effective number of them, mean and covariance.
struct Cluster {
    weight: f64,
    count: f64,
    mean: Vec<f64>,
    cov: DMatrix<f64>,
}

/// Weighted k-means of the set in whitened coordinates (see the module's documentation).
fn clusters(belief: &Belief, max_components: usize) -> (Option<DMatrix<f64>>, Vec<Cluster>) {
    let (n, d) = (belief.len(), belief.dim);
    if n == 0 || d == 0 {
        return (None, Vec::new());
    }
    let w = &belief.weights;
    let all: Vec<usize> = (0..n).collect();
    let Some((_, mean, global)) = moments(belief, &all, w) else {
        return (None, Vec::new());
    };
    let mut cov = global.clone();
    for a in 0..d {
        cov[(a, a)] += belief.resolution[a].powi(2);
    }
    let l = cholesky(&cov);
    let l_inv = row_major(&l.clone().try_inverse().unwrap_or_else(|| DMatrix::zeros(d, d)));
    // The particles clustered: every one, or a regular subsample of a large set, whitened
    // (`L^-1 (x - m)`), row-major.
    let stride = n.div_ceil(MAX_FIT_PARTICLES).max(1);
    let picked: Vec<usize> = (0..n).step_by(stride).collect();
    let m = picked.len();
    let mut whitened = vec![0.0; m * d];
    for (j, &i) in picked.iter().enumerate() {
        let x = belief.particle(i);
        for a in 0..d {
            let mut r = 0.0;
            for b in 0..=a {
                r += l_inv[a * d + b] * (x[b] - mean[b]);
            }
            whitened[j * d + a] = r;
        }
    }
    let row = |j: usize| &whitened[j * d..(j + 1) * d];
    let distance = |y: &[f64], c: &[f64]| -> f64 { y.iter().zip(c).map(|(a, b)| (a - b) * (a - b)).sum() };
    let mean_weight = picked.iter().map(|&i| w[i]).sum::<f64>() / m as f64;
    let seedable: Vec<usize> = (0..m).filter(|&j| w[picked[j]] >= SEED_WEIGHT * mean_weight).collect();
    let Some(&first) = seedable
        .iter()
        .max_by(|&&a, &&b| w[picked[a]].total_cmp(&w[picked[b]]).then(b.cmp(&a)))
    else {
        return (Some(global), Vec::new());
    };
    // Centres, row-major.
    let mut centres: Vec<f64> = row(first).to_vec();
    let mut nearest: Vec<f64> = whitened.chunks_exact(d).map(|y| distance(y, row(first))).collect();
    while centres.len() < max_components * d {
        // The farthest seedable particle; ties to the lower index.
        let mut best: Option<(usize, f64)> = None;
        for &j in &seedable {
            if best.is_none_or(|(_, far)| nearest[j] > far) {
                best = Some((j, nearest[j]));
            }
        }
        let Some((chosen, far)) = best else { break };
        if far.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            break;
        }
        let c = row(chosen).to_vec();
        for (near, y) in nearest.iter_mut().zip(whitened.chunks_exact(d)) {
            *near = near.min(distance(y, &c));
        }
        centres.extend_from_slice(&c);
    }
    let k = centres.len() / d;
    let mut assignment = vec![usize::MAX; m];
    for round in 0..=LLOYD_ITERATIONS {
        let mut changed = false;
        for (slot, y) in assignment.iter_mut().zip(whitened.chunks_exact(d)) {
            let best = match d {
                1 => nearest_k::<1>(y, &centres),
                2 => nearest_k::<2>(y, &centres),
                3 => nearest_k::<3>(y, &centres),
                4 => nearest_k::<4>(y, &centres),
                5 => nearest_k::<5>(y, &centres),
                6 => nearest_k::<6>(y, &centres),
                7 => nearest_k::<7>(y, &centres),
                8 => nearest_k::<8>(y, &centres),
                _ => None,
            }
            .unwrap_or_else(|| {
                let mut best = (0usize, f64::INFINITY);
                for (c, centre) in centres.chunks_exact(d).enumerate() {
                    let dist = distance(y, centre);
                    if dist < best.1 {
                        best = (c, dist);
                    }
                }
                best.0
            });
            changed |= *slot != best;
            *slot = best;
        }
        if round == LLOYD_ITERATIONS || !changed {
            break;
        }
        let mut sums = vec![0.0; k * d];
        let mut totals = vec![0.0; k];
        for ((&c, y), &i) in assignment.iter().zip(whitened.chunks_exact(d)).zip(&picked) {
            let wj = w[i];
            for (s, v) in sums[c * d..(c + 1) * d].iter_mut().zip(y) {
                *s += wj * v;
            }
            totals[c] += wj;
        }
        for ((centre, sum), total) in centres.chunks_exact_mut(d).zip(sums.chunks_exact(d)).zip(&totals) {
            if *total > 0.0 {
                for (x, s) in centre.iter_mut().zip(sum) {
                    *x = s / total;
                }
            }
        }
    }
    let mut out = Vec::new();
    for c in 0..k {
        let members: Vec<usize> = (0..m).filter(|&j| assignment[j] == c).map(|j| picked[j]).collect();
        let Some((weight, mean, cov)) = moments(belief, &members, w) else {
            continue;
        };
        let square: f64 = members.iter().map(|&i| w[i] * w[i]).sum();
        out.push(Cluster {
            weight,
            count: if square > 0.0 { weight * weight / square } else { 0.0 },
            mean,
            cov,
        });
    }
    let total: f64 = out.iter().map(|c| c.weight).sum();
    if total > 0.0 {
        out.iter_mut().for_each(|c| c.weight /= total);
    }
    (Some(global), out)
}

impl Mixture {
    /// The mixture fitted to the weighted set, each component's spread multiplied by `width`.
    pub fn fit(belief: &Belief, width: f64) -> Mixture {
        let d = belief.dim;
        let (global, found) = clusters(belief, MAX_COMPONENTS);
        let k = found.len().max(1) as f64;
        let shrink = (d + 1) as f64;
        let mut components = Vec::with_capacity(found.len());
        let mut cumulative = 0.0;
        for c in &found {
            let mut own = c.cov.clone();
            for a in 0..d {
                own[(a, a)] += belief.resolution[a].powi(2);
            }
            let spread = row_major(&cholesky(&own));
            let mut cov = c.cov.clone();
            if let Some(g) = &global {
                cov = (cov * c.count + g * (0.25 * shrink)) / (c.count + shrink);
            }
            for a in 0..d {
                cov[(a, a)] += belief.resolution[a].powi(2);
            }
            let l = cholesky(&cov);
            let l_inv = l.clone().try_inverse().unwrap_or_else(|| DMatrix::zeros(d, d));
            let choice = 0.5 * c.weight + 0.5 / k;
            cumulative += choice;
            components.push(Component {
                weight: c.weight,
                mean: c.mean.clone(),
                log_norm: -(0..d).map(|a| l[(a, a)].ln()).sum::<f64>(),
                l: row_major(&l),
                spread,
                l_inv: row_major(&l_inv),
                log_choice: choice.ln(),
                cumulative,
            });
        }
        Mixture {
            dim: d,
            width,
            components,
        }
    }

    /// A draw: the component `u` (uniform in `[0, 1)`) picks, then `mean + width L z`.
    pub fn draw(&self, u: f64, z: &[f64], out: &mut [f64]) {
        let Some(last) = self.components.last() else {
            return;
        };
        let target = u * last.cumulative;
        let c = self.components.iter().find(|c| target < c.cumulative).unwrap_or(last);
        propose(&c.l, &c.mean, self.width, z, out);
    }

    /// The proposal's log density at `x`, up to a constant: the components' terms in order,
    /// those more than `NEGLIGIBLE` below the largest left out of the sum.
    pub fn log_density(&self, x: &[f64]) -> f64 {
        let scale = -0.5 / (self.width * self.width);
        let mut terms = [f64::NEG_INFINITY; MAX_COMPONENTS];
        let mut top = f64::NEG_INFINITY;
        for (t, c) in terms.iter_mut().zip(&self.components) {
            let norm = triangular_norm(&c.l_inv, &c.mean, x);
            *t = c.log_choice + c.log_norm + scale * norm;
            top = top.max(*t);
        }
        if !top.is_finite() {
            return top;
        }
        // exp(0) and ln(1) are exact: the largest term, and a sum that is that term alone, skip
        // the calls (the same bits).
        let sum: f64 = terms
            .iter()
            .filter(|t| **t > top - NEGLIGIBLE)
            .map(|t| if *t == top { 1.0 } else { (t - top).exp() })
            .sum();
        if sum == 1.0 { top + 0.0 } else { top + sum.ln() }
    }
}

/// The mode census of a set that may hold discrete parameters: `modes` over the continuous
/// parameters of `of` (every continuous one when `of` names none), plus, for each discrete
/// parameter of `of`, one more mode for every value past the first that holds more than
/// `MODE_MASS` of the weight (a belief split between two kinds of object has two modes).
pub fn census(belief: &Belief, of: &[usize]) -> usize {
    let Some((view, kept)) = belief.continuous_view() else {
        return modes(belief, of);
    };
    let of: Vec<usize> = if of.is_empty() {
        (0..belief.dim).collect()
    } else {
        of.to_vec()
    };
    let continuous: Vec<usize> = of.iter().filter_map(|p| kept.iter().position(|k| k == p)).collect();
    let split: usize = of
        .iter()
        .filter(|p| !kept.contains(p))
        .map(|&p| {
            let held = belief.probabilities(p).iter().filter(|&&q| q > MODE_MASS).count();
            held.saturating_sub(1)
        })
        .sum();
    let continuous_modes = if continuous.is_empty() || view.dim == 0 {
        1
    } else {
        modes(&view, &continuous)
    };
    continuous_modes + split
}

/// The mode census of a weighted set over the parameters `of` (every one when empty): the
/// clusters of its mixture (`Mixture::fit`), each with its own weight, mean and covariance, are
/// merged pair by pair, the closest pair first, while the closest pair's centres are within
/// `SEPARATED_SIGMA` of their pooled standard deviation along the line between them (over
/// `of`); a merged pair has the moments of the two together. The modes are the groups left that
/// hold more than `MODE_MASS` of the weight.
pub fn modes(belief: &Belief, of: &[usize]) -> usize {
    let mixture = Mixture::fit(belief, 1.0);
    let of: Vec<usize> = if of.is_empty() {
        (0..belief.dim).collect()
    } else {
        of.to_vec()
    };
    let d = mixture.dim;
    // Groups: weight, mean and covariance over `of`.
    let mut groups: Vec<(f64, Vec<f64>, DMatrix<f64>)> = mixture
        .components
        .iter()
        .map(|c| {
            let cov = DMatrix::from_fn(of.len(), of.len(), |a, b| {
                (0..d)
                    .map(|col| c.spread[of[a] * d + col] * c.spread[of[b] * d + col])
                    .sum::<f64>()
            });
            (c.weight, of.iter().map(|&p| c.mean[p]).collect(), cov)
        })
        .collect();
    // How far apart two groups are: their centres' distance over their pooled standard
    // deviation along the line between them.
    let apart = |a: &(f64, Vec<f64>, DMatrix<f64>), b: &(f64, Vec<f64>, DMatrix<f64>)| -> f64 {
        let delta: Vec<f64> = a.1.iter().zip(&b.1).map(|(x, y)| y - x).collect();
        let length = delta.iter().map(|v| v * v).sum::<f64>().sqrt();
        if length.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return 0.0;
        }
        let along = |cov: &DMatrix<f64>| -> f64 {
            let mut total = 0.0;
            for (i, di) in delta.iter().enumerate() {
                for (j, dj) in delta.iter().enumerate() {
                    total += di * cov[(i, j)] * dj;
                }
            }
            total / (length * length)
        };
        let pooled = (along(&a.2) + along(&b.2)).max(0.0).sqrt();
        if pooled > 0.0 { length / pooled } else { f64::INFINITY }
    };
    while groups.len() > 1 {
        let mut closest: Option<(usize, usize, f64)> = None;
        for i in 0..groups.len() {
            for j in i + 1..groups.len() {
                let r = apart(&groups[i], &groups[j]);
                if closest.is_none_or(|(_, _, best)| r < best) {
                    closest = Some((i, j, r));
                }
            }
        }
        let Some((i, j, r)) = closest else { break };
        if r > SEPARATED_SIGMA {
            break;
        }
        let (wb, mb, cb) = groups.remove(j);
        let (wa, ma, ca) = &groups[i];
        let w = wa + wb;
        if w.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            continue;
        }
        let mean: Vec<f64> = ma.iter().zip(&mb).map(|(x, y)| (wa * x + wb * y) / w).collect();
        let m = mean.len();
        let cov = DMatrix::from_fn(m, m, |p, q| {
            (wa * (ca[(p, q)] + (ma[p] - mean[p]) * (ma[q] - mean[q]))
                + wb * (cb[(p, q)] + (mb[p] - mean[p]) * (mb[q] - mean[q])))
                / w
        });
        groups[i] = (w, mean, cov);
    }
    groups.iter().filter(|g| g.0 > MODE_MASS).count().max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_distr::{Distribution, StandardNormal};

    /// A belief of `n` equally weighted particles drawn by `draw`.
    fn belief(n: usize, d: usize, mut draw: impl FnMut(usize) -> Vec<f64>) -> Belief {
        let mut particles = Vec::with_capacity(n * d);
        for i in 0..n {
            particles.extend(draw(i));
        }
        let mut b = Belief {
            dim: d,
            particles,
            log_weights: vec![-(n as f64).ln(); n],
            weights: vec![1.0 / n as f64; n],
            bounds: vec![None; d],
            resolution: vec![1e-4; d],
            uniform: vec![false; d],
            constraints: Vec::new(),
            categories: Vec::new(),
        };
        b.normalise();
        b
    }

    fn normal(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
        StandardNormal.sample(rng)
    }

    #[test]
    fn the_census_counts_separated_modes_and_not_the_pieces_of_one() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        // One Gaussian in three dimensions: one mode, however k-means cuts it.
        let one = belief(2000, 3, |_| (0..3).map(|_| normal(&mut rng)).collect());
        assert_eq!(modes(&one, &[]), 1);
        // A curved ridge (a banana): one mode.
        let banana = belief(2000, 2, |_| {
            let t: f64 = rng.random_range(-2.0..2.0);
            vec![t, t * t + 0.05 * normal(&mut rng)]
        });
        assert_eq!(modes(&banana, &[]), 1);
        // 93 % and 7 % of the weight, 12 of their std apart along the third parameter: two modes
        // over it and over every parameter, one over the first two.
        let two = belief(2000, 3, |i| {
            let shift = if i % 100 < 7 { 12.0 } else { 0.0 };
            vec![normal(&mut rng), normal(&mut rng), shift + normal(&mut rng)]
        });
        assert_eq!(modes(&two, &[]), 2);
        assert_eq!(modes(&two, &[2]), 2);
        assert_eq!(modes(&two, &[0, 1]), 1);
        // A mode with less than 1 % of the weight does not count.
        let light = belief(2000, 1, |i| vec![if i % 200 == 0 { 50.0 } else { normal(&mut rng) }]);
        assert_eq!(modes(&light, &[]), 1);
    }

    /// The proposal's density is the mixture's: against a brute-force sum over the components,
    /// up to the constant, and the draws pick each component as often as its choice says.
    #[test]
    fn the_proposal_density_is_the_mixture_it_draws_from() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let two = belief(1500, 2, |i| {
            let shift = if i % 4 == 0 { 8.0 } else { 0.0 };
            vec![shift + normal(&mut rng), 0.5 * normal(&mut rng)]
        });
        let fit = Mixture::fit(&two, 1.25);
        let brute = |x: &[f64]| -> f64 {
            fit.components
                .iter()
                .map(|c| {
                    let l = DMatrix::from_row_slice(2, 2, &c.l) * 1.25;
                    let cov = &l * l.transpose();
                    let inv = cov.clone().try_inverse().expect("a covariance");
                    let v = nalgebra::DVector::from_iterator(2, (0..2).map(|a| x[a] - c.mean[a]));
                    let q = (v.transpose() * inv * &v)[(0, 0)];
                    c.log_choice.exp() * (-0.5 * q).exp() / cov.determinant().sqrt()
                })
                .sum::<f64>()
                .ln()
        };
        let points = [[0.0, 0.0], [8.0, 0.3], [4.0, -0.5], [-2.0, 1.0]];
        for p in &points {
            let (a, b) = (
                fit.log_density(p) - fit.log_density(&points[0]),
                brute(p) - brute(&points[0]),
            );
            assert!((a - b).abs() < 1e-9, "{p:?}: {a} against {b}");
        }
        // Draws: the share that lands near x = 8 is the choice probability of that mode.
        let near: f64 = fit
            .components
            .iter()
            .filter(|c| c.mean[0] > 4.0)
            .map(|c| c.log_choice.exp())
            .sum::<f64>()
            / fit.components.iter().map(|c| c.log_choice.exp()).sum::<f64>();
        let mut out = [0.0; 2];
        let draws = 20_000;
        let mut landed = 0;
        for _ in 0..draws {
            let z = [normal(&mut rng), normal(&mut rng)];
            fit.draw(rng.random(), &z, &mut out);
            if out[0] > 4.0 {
                landed += 1;
            }
        }
        let share = landed as f64 / draws as f64;
        assert!(
            (share - near).abs() < 0.03,
            "{share} of the draws near 8, the choice {near}"
        );
        let k = fit.components.len() as f64;
        for c in &fit.components {
            assert!(
                c.log_choice.exp() >= 0.5 / k - 1e-12,
                "every component is proposed into"
            );
        }
    }
}
