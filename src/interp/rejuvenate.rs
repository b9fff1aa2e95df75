//! Assimilating observations: adaptive tempering with resample-move, and the checks that the
//! belief still explains the history.
//!
//! - **Tempering.** An observation's likelihood is raised to a power in stages: each stage takes
//!   the largest step that keeps the effective sample size at the file's threshold (`resample when
//!   ess < F`), found by bisection, however small it has to be. Only the stage cap
//!   (`MAX_TEMPER_STAGES`) or the work budget (`MAX_ANNEAL_SWEEPS`) can force a larger step, and
//!   the `assimilated` event then says `truncated`.
//! - **Resample-move.** After each stage the set is resampled systematically and every particle
//!   takes Metropolis steps whose target is the exact (tempered) posterior: the truncated prior
//!   times the likelihood of every observation so far. Each step proposes, at random, either a
//!   random walk `N(x, s^2 Sigma)` (`s` adapted to the acceptance rate, at most the file's
//!   `jitter`) or an independent draw from `N(m, k^2 Sigma)` (`k = INDEPENDENT_WIDTH`), with `m` and
//!   `Sigma` the weighted mean and covariance of the set before resampling: the tempered
//!   posterior's Gaussian fit. The independent draws restore the spread of parameters the data do
//!   not inform; the random walk explores what the fit misses. Sweeps go on until every particle
//!   has moved once on average and at least half the particles are distinct (at least
//!   `MOVE_SWEEPS`, at most `MAX_SWEEPS`).
//! - **Evidence.** Every stage's normaliser is accumulated into the log marginal likelihood of the
//!   history under the set (`log_evidence`), an estimate of `ln p(observations)` that falls when
//!   the set has lost a mode.
//! - **Re-filtering** (`Interpreter::recover`). When an observation surprises the set (its
//!   posterior-predictive tail is below `RECOVERY_TAIL`), leaves fewer than `MIN_DISTINCT` of the
//!   particles distinct, or some observation of the history is explained by less than
//!   `CONSISTENT_MASS` of the weight, a fresh set is drawn from the prior and annealed into the
//!   history before the observation, the observation's tail is measured again under it, and the
//!   observation is assimilated. The set with the larger evidence is kept.

use super::{Assimilation, Interpreter, RunError};
use crate::belief::cholesky;
use crate::seed::{SplitMix, derive_seed};
use crate::world::{Shared, World};
use nalgebra::DMatrix;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use seqasub_lang::tree::TaskTree;

/// Metropolis sweeps after each resampling, at least.
pub const MOVE_SWEEPS: usize = 3;
/// At most this many sweeps after one resampling, however few particles moved.
pub const MAX_SWEEPS: usize = 30;
/// The narrowest random-walk proposal, as a fraction of the file's jitter.
pub const MIN_SCALE: f64 = 0.02;
/// The most tempering stages one assimilation is split into; the last takes what remains.
pub const MAX_TEMPER_STAGES: usize = 100;
/// The work budget of one assimilation, in Metropolis sweeps (each evaluates every particle
/// against the history once); once spent, the next stage takes what remains. A budget in work
/// rather than wall-clock time keeps a run a function of its seed.
pub const MAX_ANNEAL_SWEEPS: usize = 600;
/// Bisection steps for a tempering stage's power (precision: 2^-40 of what remains).
pub const BISECTIONS: usize = 40;
/// The most evaluations of the effective sample size the secant search that brackets a stage's
/// power (`largest_step`) takes before the bisection.
pub const MAX_SECANT_STEPS: usize = 40;
/// An observation whose posterior-predictive tail is below this raises a doubt: the next stop
/// on a threshold takes a second opinion (`Assimilation::second_opinion`).
pub const DOUBT_TAIL: f64 = 0.05;
/// So does an assimilation that leaves fewer distinct particles than this fraction.
pub const DOUBT_DISTINCT: f64 = 0.5;
/// The early rejection's margin, relative to the bound: far above the rounding of a sum of a
/// history's terms, far below any difference a decision turns on.
pub const EARLY_MARGIN: f64 = 1e-9;
/// The fraction of Metropolis proposals drawn independently from the set's Gaussian fit.
pub const INDEPENDENT_FRACTION: f64 = 0.5;
/// The independent proposals' spread, as a multiple of the fit's standard deviations.
pub const INDEPENDENT_WIDTH: f64 = 1.25;
/// With discrete parameters, the share of the other moves that propose another value of one of
/// them (`switch_value`) instead of a random-walk step.
pub const SWITCH_FRACTION: f64 = 0.3;
/// An observation whose posterior-predictive tail probability under the set is below this is
/// re-filtered from the prior. Under a right model and a sound set about one observation in a
/// hundred is; the re-filtering then only replaces the set by an equivalent one.
pub const RECOVERY_TAIL: f64 = 1e-2;
/// A set with fewer distinct particles than this fraction after an assimilation is re-filtered.
pub const MIN_DISTINCT: f64 = 0.1;
/// An observation is explained by the belief when at least this much of its weight predicts it
/// within `EXPLAINED_SIGMA` sigma (or predicts its kind, event or none).
pub const CONSISTENT_MASS: f64 = 0.05;

/// What one assimilation did (the `assimilated` and `recovery` events carry it).
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct Annealed {
    /// Tempering stages.
    pub stages: usize,
    /// Stages followed by a resampling.
    pub resamplings: usize,
    /// The lowest effective sample size after a stage's reweighting (the set's size if none).
    pub lowest_ess: f64,
    /// Metropolis sweeps in all.
    pub sweeps: usize,
    /// Fraction of Metropolis proposals accepted.
    pub acceptance: f64,
    /// Distinct particles at the end.
    pub distinct: usize,
    /// Whether the stage cap or the work budget forced the last stage.
    pub truncated: bool,
    /// The log marginal likelihood the stages added.
    pub log_evidence: f64,
}

/// The (tempered) posterior the Metropolis moves target, borrowed from the interpreter so that
/// threads can share it: truncated prior times the likelihood of every observation so far.
pub(super) struct Posterior<'a> {
    tree: &'a seqasub_lang::tree::TaskTree,
    /// The tree's hulls and mesh BVHs, built once for every proposal's world.
    shared: Shared,
    history: &'a [super::Executed],
    temper_from: usize,
    temper_last: f64,
    prior_mean: &'a [f64],
    /// The prior's precision, row-major.
    prior_precision: Vec<f64>,
    bounds: &'a [Option<(f64, f64)>],
    /// Each discrete parameter and the logarithms of its values' prior probabilities.
    discrete: Vec<(usize, Vec<f64>)>,
}

impl Posterior<'_> {
    /// Log prior density (up to a constant); minus infinity outside the bounds or where a
    /// constraint (`where ...`) fails.
    fn log_prior(&self, x: &[f64]) -> f64 {
        if self.tree.violated(x).is_some() {
            return f64::NEG_INFINITY;
        }
        // -1/2 d^T P d without allocating (one call per Metropolis proposal), the precision read
        // row by row from a flat copy; with the parameter count a constant for the common counts,
        // so that the loops unroll (the same operations in the same order).
        let (p, m, bounds) = (&self.prior_precision[..], self.prior_mean, self.bounds);
        let continuous = match x.len() {
            1 => log_prior_k::<1>(p, m, bounds, x),
            2 => log_prior_k::<2>(p, m, bounds, x),
            3 => log_prior_k::<3>(p, m, bounds, x),
            4 => log_prior_k::<4>(p, m, bounds, x),
            5 => log_prior_k::<5>(p, m, bounds, x),
            6 => log_prior_k::<6>(p, m, bounds, x),
            7 => log_prior_k::<7>(p, m, bounds, x),
            8 => log_prior_k::<8>(p, m, bounds, x),
            _ => None,
        }
        .unwrap_or_else(|| log_prior_any(p, m, bounds, x));
        // A discrete parameter's term is the log of its value's probability (its row of the
        // precision is zero); a value that is not one of its indices is impossible.
        self.discrete.iter().fold(continuous, |sum, (i, logs)| {
            match x
                .get(*i)
                .filter(|v| v.fract() == 0.0 && **v >= 0.0)
                .and_then(|v| logs.get(*v as usize))
            {
                Some(l) => sum + l,
                None => f64::NEG_INFINITY,
            }
        })
    }

    /// The exponent of step `k` of the history.
    fn weight(&self, k: usize) -> f64 {
        if k >= self.temper_from { self.temper_last } else { 1.0 }
    }

    /// The same sum from each step's known prediction.
    fn log_history_known(&self, predicted: impl Fn(usize) -> f64) -> f64 {
        self.history
            .iter()
            .enumerate()
            .map(|(k, e)| self.weight(k) * e.log_likelihood_of(predicted(k)))
            .sum()
    }

    /// The target's log density at a parameter vector not yet observed (its predictions are
    /// left in `predicted`), or `None` once it is sure to be at most `floor`: the newest step is
    /// observed first, and the evaluation stops as soon as the terms so far plus every other
    /// step's largest possible term (`Executed::log_most`) fall below `floor` (with a margin far
    /// above rounding). A value it returns is the full sum's, to the bit; it returns `None` only
    /// where that sum is below `floor`, so a Metropolis decision `target > floor` is the same
    /// either way, and only the work differs.
    fn log_target_above(&self, x: &[f64], world: &mut World, predicted: &mut [f64], floor: f64) -> Option<f64> {
        let prior = self.log_prior(x);
        if !prior.is_finite() {
            return Some(prior);
        }
        world.rebuild_with(self.tree, x, &self.shared);
        let radius = self.tree.probe.radius;
        // The bound: the prior, the steps observed, the others at their most.
        let mut bound = prior
            + self
                .history
                .iter()
                .enumerate()
                .map(|(k, e)| self.weight(k) * e.log_most)
                .sum::<f64>();
        for k in (0..self.history.len()).rev() {
            let e = &self.history[k];
            predicted[k] = world.predict(radius, &e.segment);
            let w = self.weight(k);
            bound += w * e.log_likelihood_of(predicted[k]) - w * e.log_most;
            if bound + EARLY_MARGIN * (1.0 + bound.abs()) < floor {
                return None;
            }
        }
        Some(prior + self.log_history_known(|k| predicted[k]))
    }

    /// The same for a particle whose predictions of the history are known: the same sum in the
    /// same order, so the same bits.
    fn log_target_known(&self, x: &[f64], predicted: impl Fn(usize) -> f64) -> f64 {
        let prior = self.log_prior(x);
        if prior.is_finite() {
            prior + self.log_history_known(predicted)
        } else {
            prior
        }
    }
}

/// Propose another value for a discrete parameter whose prior probabilities are `prior`: value
/// `w` other than the current `v` with probability `p_w / (1 - p_v)` (`u` uniform in `[0, 1)`),
/// written into `value`. Returns the Hastings correction `ln q(v | w) - ln q(w | v)`, that is
/// `ln(p_v / (1 - p_w)) - ln(p_w / (1 - p_v))`; 0 (and `value` unchanged) when there is no other
/// value or `v` is not one of them.
pub(super) fn switch_value(prior: &[f64], value: &mut f64, u: f64) -> f64 {
    let v = *value;
    if !(v >= 0.0 && v.fract() == 0.0 && (v as usize) < prior.len()) || prior.len() < 2 {
        return 0.0;
    }
    let v = v as usize;
    let others = 1.0 - prior[v];
    if others <= 0.0 {
        return 0.0;
    }
    let target = u * others;
    let mut cumulative = 0.0;
    let mut chosen = None;
    for (w, p) in prior.iter().enumerate().filter(|&(w, _)| w != v) {
        cumulative += p;
        chosen = Some(w);
        if target < cumulative {
            break;
        }
    }
    let Some(w) = chosen else { return 0.0 };
    *value = w as f64;
    (prior[v] / (1.0 - prior[w])).ln() - (prior[w] / others).ln()
}

/// A matrix's entries row by row (the flat layout the unrolled functions read).
pub(super) fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    let columns = m.ncols();
    (0..m.len()).map(|i| m[(i / columns, i % columns)]).collect()
}

/// A row-major `D x D` matrix as rows, or `None` when `m` is not `D * D` long.
#[inline(always)]
fn square<const D: usize>(m: &[f64]) -> Option<&[[f64; D]; D]> {
    let (rows, rest) = m.as_chunks::<D>();
    if !rest.is_empty() {
        return None;
    }
    rows.try_into().ok()
}

/// `out = centre + width L z` for a lower-triangular `L`, row-major in `l`: each row's sum
/// `sum_{b <= a} L_ab z_b` in order from -0 (as `Iterator::sum` adds), with the parameter count a
/// constant for the common counts.
pub(super) fn propose(l: &[f64], centre: &[f64], width: f64, z: &[f64], out: &mut [f64]) {
    let done = match out.len() {
        1 => propose_k::<1>(l, centre, width, z, out),
        2 => propose_k::<2>(l, centre, width, z, out),
        3 => propose_k::<3>(l, centre, width, z, out),
        4 => propose_k::<4>(l, centre, width, z, out),
        5 => propose_k::<5>(l, centre, width, z, out),
        6 => propose_k::<6>(l, centre, width, z, out),
        7 => propose_k::<7>(l, centre, width, z, out),
        8 => propose_k::<8>(l, centre, width, z, out),
        _ => false,
    };
    if !done {
        propose_any(l, centre, width, z, out);
    }
}

fn propose_any(l: &[f64], centre: &[f64], width: f64, z: &[f64], out: &mut [f64]) {
    let d = out.len();
    for a in 0..d {
        out[a] = centre[a] + width * (0..=a).map(|b| l[a * d + b] * z[b]).sum::<f64>();
    }
}

/// `propose_any` with the parameter count `D` a constant; false (and `out` untouched) when the
/// slices are not `D` (and `D x D`) long.
#[inline(always)]
fn propose_k<const D: usize>(l: &[f64], centre: &[f64], width: f64, z: &[f64], out: &mut [f64]) -> bool {
    let (Ok(centre), Ok(z), Ok(out)) = (
        <&[f64; D]>::try_from(centre),
        <&[f64; D]>::try_from(z),
        <&mut [f64; D]>::try_from(out),
    ) else {
        return false;
    };
    let Some(rows) = square::<D>(l) else {
        return false;
    };
    for a in 0..D {
        let mut sum = -0.0;
        for b in 0..=a {
            sum += rows[a][b] * z[b];
        }
        out[a] = centre[a] + width * sum;
    }
    true
}

/// `sum_a r_a^2` for `r = M (x - mean)`, `M` lower-triangular and row-major in `m`: each `r_a`
/// summed over `b <= a` in order, then the squares in order, with the parameter count a constant
/// for the common counts.
pub(super) fn triangular_norm(m: &[f64], mean: &[f64], x: &[f64]) -> f64 {
    match x.len() {
        1 => triangular_norm_k::<1>(m, mean, x),
        2 => triangular_norm_k::<2>(m, mean, x),
        3 => triangular_norm_k::<3>(m, mean, x),
        4 => triangular_norm_k::<4>(m, mean, x),
        5 => triangular_norm_k::<5>(m, mean, x),
        6 => triangular_norm_k::<6>(m, mean, x),
        7 => triangular_norm_k::<7>(m, mean, x),
        8 => triangular_norm_k::<8>(m, mean, x),
        _ => None,
    }
    .unwrap_or_else(|| triangular_norm_any(m, mean, x))
}

fn triangular_norm_any(m: &[f64], mean: &[f64], x: &[f64]) -> f64 {
    let d = x.len();
    let mut q = 0.0;
    for a in 0..d {
        let mut r = 0.0;
        for b in 0..=a {
            r += m[a * d + b] * (x[b] - mean[b]);
        }
        q += r * r;
    }
    q
}

/// `triangular_norm_any` with the parameter count `D` a constant; `None` when the slices are not
/// `D` (and `D x D`) long.
#[inline(always)]
fn triangular_norm_k<const D: usize>(m: &[f64], mean: &[f64], x: &[f64]) -> Option<f64> {
    let x: &[f64; D] = x.try_into().ok()?;
    let mean: &[f64; D] = mean.try_into().ok()?;
    let rows = square::<D>(m)?;
    let mut q = 0.0;
    for a in 0..D {
        let mut r = 0.0;
        for b in 0..=a {
            r += rows[a][b] * (x[b] - mean[b]);
        }
        q += r * r;
    }
    Some(q)
}

/// The prior's log density up to a constant, `-1/2 (x - mean)^T P (x - mean)`, or minus infinity
/// outside the bounds.
fn log_prior_any(precision: &[f64], mean: &[f64], bounds: &[Option<(f64, f64)>], x: &[f64]) -> f64 {
    let inside = bounds
        .iter()
        .zip(x)
        .all(|(b, v)| b.is_none_or(|(lo, hi)| *v >= lo && *v <= hi));
    if !inside {
        return f64::NEG_INFINITY;
    }
    -0.5 * quadratic_any(precision, mean, x)
}

/// `log_prior_any` with the parameter count `D` a constant; `None` when the slices are not `D`
/// (and `D x D`) long.
#[inline(always)]
fn log_prior_k<const D: usize>(
    precision: &[f64],
    mean: &[f64],
    bounds: &[Option<(f64, f64)>],
    x: &[f64],
) -> Option<f64> {
    let bounds: &[Option<(f64, f64)>; D] = bounds.try_into().ok()?;
    let v: &[f64; D] = x.try_into().ok()?;
    for a in 0..D {
        if let Some((lo, hi)) = bounds[a]
            && !(v[a] >= lo && v[a] <= hi)
        {
            return Some(f64::NEG_INFINITY);
        }
    }
    Some(-0.5 * quadratic_k::<D>(precision, mean, x)?)
}

/// `d^T P d` for `d = x - mean`, `P` row-major in `precision`: each row's sum `sum_b P_ab d_b` in
/// order, then `sum_a d_a row_a` in order.
fn quadratic_any(precision: &[f64], mean: &[f64], x: &[f64]) -> f64 {
    let n = x.len();
    let mut quadratic = 0.0;
    for (a, row_of) in precision.chunks_exact(n.max(1)).enumerate().take(n) {
        let da = x[a] - mean[a];
        let mut row = 0.0;
        for (b, p) in row_of.iter().enumerate() {
            row += p * (x[b] - mean[b]);
        }
        quadratic += da * row;
    }
    quadratic
}

/// `quadratic_any` with the parameter count `D` a constant: the same operations in the same
/// order. `None` when the slices are not `D` long (and `D x D`).
#[inline(always)]
fn quadratic_k<const D: usize>(precision: &[f64], mean: &[f64], x: &[f64]) -> Option<f64> {
    let x: &[f64; D] = x.try_into().ok()?;
    let mean: &[f64; D] = mean.try_into().ok()?;
    let rows = square::<D>(precision)?;
    let mut quadratic = 0.0;
    for a in 0..D {
        let da = x[a] - mean[a];
        let mut row = 0.0;
        for b in 0..D {
            row += rows[a][b] * (x[b] - mean[b]);
        }
        quadratic += da * row;
    }
    Some(quadratic)
}

/// What a re-filtering did (`Assimilation::recover`): its event for the log, and what the
/// interpreter's accounts keep of it.
struct Recovered {
    event: crate::log::Event,
    reason: String,
    kept: bool,
    explained_after: bool,
    /// The last observation's tail under the fresh set.
    tail: f64,
}

/// The filter: tempering, Metropolis moves and re-filtering of the belief against its history.
/// Each method takes the tree and, where it draws, the planner's stream; none emits an event:
/// what they did comes back (`Annealed`, `Moves`, `Replaced`) for the interpreter to log.
impl Assimilation {
    fn posterior<'t>(&'t self, tree: &'t TaskTree) -> Posterior<'t> {
        let a = self;
        Posterior {
            tree,
            shared: Shared::new(tree),
            history: &a.history[..a.horizon],
            temper_from: a.temper_from,
            temper_last: a.temper_last,
            prior_mean: &a.prior_mean,
            prior_precision: row_major(&a.prior_precision),
            bounds: &a.belief.bounds,
            discrete: a
                .belief
                .discrete()
                .into_iter()
                .map(|i| (i, a.belief.categories[i].iter().map(|p| p.ln()).collect()))
                .collect(),
        }
    }

    /// Complete the cache of predictions (`Assimilation::predicted`) for the current set up to
    /// step `upto` of the history: every particle observes the steps the cache lacks.
    fn fill_predictions(&mut self, tree: &TaskTree, upto: usize) {
        use rayon::prelude::*;
        let a = self;
        let have = a.predicted.len();
        if have >= upto {
            return;
        }
        let (tree, belief) = (tree, &a.belief);
        let steps = &a.history[have..upto];
        let radius = tree.probe.radius;
        let shared = Shared::new(tree);
        let rows: Vec<Vec<f64>> = (0..belief.len())
            .into_par_iter()
            .map_init(World::default, |world, i| {
                world.rebuild_with(tree, belief.particle(i), &shared);
                steps.iter().map(|e| world.predict(radius, &e.segment)).collect()
            })
            .collect();
        for j in 0..upto - have {
            a.predicted.push(rows.iter().map(|r| r[j]).collect());
        }
    }

    /// Per particle, the log-likelihood of the history from `temper_from` to the horizon.
    pub(super) fn tempered_log_likelihood(&mut self, tree: &TaskTree) -> Vec<f64> {
        self.fill_predictions(tree, self.horizon);
        let a = self;
        let history = &a.history[a.temper_from..a.horizon];
        let columns = &a.predicted[a.temper_from..a.horizon];
        (0..a.belief.len())
            .map(|i| {
                history
                    .iter()
                    .zip(columns)
                    .map(|(e, c)| e.log_likelihood_of(c[i]))
                    .sum()
            })
            .collect()
    }

    /// Anneal the belief into the history from `from` to `to` (its log-likelihood per particle
    /// given): raise that likelihood to the largest power that keeps the effective sample size at
    /// the file's threshold, resample-move against the tempered posterior, and repeat until the
    /// power reaches one. See the module's documentation for what bounds it.
    fn anneal(
        &mut self,
        tree: &TaskTree,
        rng: &mut ChaCha8Rng,
        from: usize,
        to: usize,
        mut log_likelihood: Vec<f64>,
    ) -> Result<Annealed, RunError> {
        let n = self.belief.len();
        let threshold = tree.belief.resample_ess * n as f64;
        self.temper_from = from;
        self.horizon = to;
        let mut done = Annealed {
            lowest_ess: n as f64,
            distinct: n,
            ..Annealed::default()
        };
        let (mut accepted, mut proposed) = (0usize, 0usize);
        let mut lambda = 0.0;
        while lambda < 1.0 {
            done.stages += 1;
            let remaining = 1.0 - lambda;
            let out_of_work = done.stages >= MAX_TEMPER_STAGES || done.sweeps >= MAX_ANNEAL_SWEEPS;
            let log_weights = &self.belief.log_weights;
            let ess_remaining = ess_after(log_weights, &log_likelihood, remaining);
            let delta = if ess_remaining >= threshold {
                remaining
            } else if out_of_work {
                done.truncated = true;
                remaining
            } else {
                let ess_now = self.belief.ess();
                largest_step(
                    log_weights,
                    ess_now,
                    &log_likelihood,
                    remaining,
                    threshold,
                    ess_remaining,
                )
                .0
            };
            let scaled: Vec<f64> = log_likelihood.iter().map(|l| delta * l).collect();
            done.log_evidence += self.belief.update(&scaled);
            let ess = self.belief.ess();
            done.lowest_ess = done.lowest_ess.min(ess);
            lambda = if delta >= remaining { 1.0 } else { lambda + delta };
            self.temper_last = lambda;
            if lambda < 1.0 || ess < threshold {
                let budget = MAX_ANNEAL_SWEEPS.saturating_sub(done.sweeps).max(1);
                let moved = self.rejuvenate(tree, rng, budget)?;
                done.resamplings += 1;
                done.sweeps += moved.sweeps;
                done.distinct = moved.distinct;
                accepted += moved.accepted;
                proposed += moved.proposed;
                if lambda < 1.0 {
                    log_likelihood = self.tempered_log_likelihood(tree);
                }
            }
        }
        done.acceptance = if proposed > 0 {
            accepted as f64 / proposed as f64
        } else {
            0.0
        };
        let a = self;
        a.temper_last = 1.0;
        a.temper_from = to;
        a.horizon = a.history.len();
        Ok(done)
    }

    /// Swap in a fresh set drawn from the prior and anneal it into `history[..to]` all at once.
    /// Returns the set it replaced, with its predictions, and what the annealing did.
    fn refilter(&mut self, tree: &TaskTree, rng: &mut ChaCha8Rng, to: usize) -> Result<(Replaced, Annealed), RunError> {
        let n = self.belief.len();
        let fresh = crate::belief::Belief::from_prior(tree, n, rng);
        let old = Replaced {
            belief: std::mem::replace(&mut self.belief, fresh),
            predicted: std::mem::take(&mut self.predicted),
        };
        self.proposal_scale = tree.belief.jitter;
        if to == 0 {
            return Ok((old, Annealed::default()));
        }
        self.temper_from = 0;
        self.horizon = to;
        let log_likelihood = self.tempered_log_likelihood(tree);
        let done = self.anneal(tree, rng, 0, to, log_likelihood)?;
        Ok((old, done))
    }

    /// The posterior-predictive tail of the last observation under the current set.
    fn tail_of_last(&mut self, tree: &TaskTree) -> f64 {
        let len = self.history.len();
        self.fill_predictions(tree, len);
        let a = self;
        let (Some(e), Some(predicted)) = (a.history.last(), a.predicted.get(len.wrapping_sub(1))) else {
            return 1.0;
        };
        e.sensor.tail_probability(e.observed, predicted, &a.belief.weights)
    }

    /// The first step of the history that less than `CONSISTENT_MASS` of the belief explains.
    pub(super) fn unexplained_step(&mut self, tree: &TaskTree) -> Option<usize> {
        let len = self.history.len();
        self.fill_predictions(tree, len);
        let a = self;
        // Each step's mass, summed in particle order (the same on any thread count).
        let mass: Vec<f64> = a
            .history
            .iter()
            .zip(&a.predicted)
            .map(|(e, column)| {
                let mut mass = 0.0;
                for (p, w) in column.iter().zip(&a.belief.weights) {
                    if super::explains(&[*p], e.observed, e.sensor.sigma) {
                        mass += w;
                    }
                }
                mass
            })
            .collect();
        mass.iter().position(|m| *m < CONSISTENT_MASS).map(|k| k + 1)
    }

    /// Systematic resampling, then Metropolis sweeps against the tempered posterior (see the
    /// module's documentation), at most `budget` of them.
    fn rejuvenate(&mut self, tree: &TaskTree, rng: &mut ChaCha8Rng, budget: usize) -> Result<Moves, RunError> {
        let d = self.belief.dim;
        let all: Vec<usize> = (0..d).collect();
        let h = tree.belief.jitter;
        // The Gaussian fit of the weighted set, before resampling: the random walk's shape.
        let mut cov = self.belief.covariance(&all);
        for i in 0..d {
            cov[(i, i)] += self.belief.resolution[i].powi(2);
        }
        let l: DMatrix<f64> = cholesky(&cov);
        let l_flat = row_major(&l);
        // The mixture fitted to it: the independent proposal. With discrete parameters it is
        // fitted to the continuous ones (`kept`), and an independent draw keeps the particle's
        // values: its density, and so its Hastings correction, is the continuous part's alone.
        let discrete = self.belief.discrete();
        let view = self.belief.continuous_view();
        let mixture = super::mixture::Mixture::fit(view.as_ref().map_or(&self.belief, |v| &v.0), INDEPENDENT_WIDTH);
        let kept: Option<Vec<usize>> = view.map(|v| v.1);
        // The moves need every particle's predictions of the history to the horizon; steps past it
        // (while re-filtering) would go stale as particles move.
        let horizon = self.horizon;
        self.predicted.truncate(horizon);
        self.fill_predictions(tree, horizon);
        let parents = self.belief.resample_systematic(rng);
        for column in &mut self.predicted {
            *column = parents.iter().map(|&p| column[p]).collect();
        }
        let n = self.belief.len();
        let mut done = Moves {
            distinct: distinct_particles(&parents, &vec![false; n]),
            ..Moves::default()
        };
        if h <= 0.0 || budget == 0 {
            return Ok(done);
        }
        use rayon::prelude::*;
        // The independent proposal's log density up to a constant.
        let log_fit = |x: &[f64]| -> f64 {
            match &kept {
                None => mixture.log_density(x),
                Some(kept) => {
                    let part: Vec<f64> = kept.iter().map(|&k| x[k]).collect();
                    mixture.log_density(&part)
                }
            }
        };
        let mut current: Vec<(f64, f64)> = {
            let posterior = self.posterior(tree);
            let particles = &self.belief.particles;
            let columns = &self.predicted;
            (0..n)
                .into_par_iter()
                .map(|i| {
                    let x = &particles[i * d..(i + 1) * d];
                    (posterior.log_target_known(x, |k| columns[k][i]), log_fit(x))
                })
                .collect()
        };
        let mut moved = vec![false; n];
        loop {
            let scale = self.proposal_scale;
            // Every particle's proposal comes from its own stream of this sweep's seed, so the
            // moves can run in parallel and still give the same set on any thread count.
            let sweep_seed: u64 = rng.random();
            // Each particle's proposal, its predictions of the history and its outcome, written
            // into buffers of the sweep (no allocation per particle).
            let horizon = self.horizon;
            let (dd, hh) = (d.max(1), horizon.max(1));
            let mut proposals = vec![0.0; n * dd];
            let mut predictions = vec![0.0; n * hh];
            let mut outcomes: Vec<Outcome> = vec![Outcome::default(); n];
            {
                let posterior = self.posterior(tree);
                let particles = &self.belief.particles;
                let (current, l, mixture, log_fit) = (&current, &l_flat, &mixture, &log_fit);
                let (discrete, kept, categories) = (&discrete, &kept, &self.belief.categories);
                outcomes
                    .par_iter_mut()
                    .zip(proposals.par_chunks_mut(dd))
                    .zip(predictions.par_chunks_mut(hh))
                    .enumerate()
                    .for_each_init(
                        || (World::default(), Vec::with_capacity(d)),
                        |(world, z), (i, ((out, proposal), predicted))| {
                            let mut rng = SplitMix(derive_seed(sweep_seed, i as u64));
                            let independent = rng.random::<f64>() < INDEPENDENT_FRACTION;
                            let switch = !discrete.is_empty() && !independent && rng.random::<f64>() < SWITCH_FRACTION;
                            z.clear();
                            z.extend((0..d).map(|_| -> f64 { StandardNormal.sample(&mut rng) }));
                            let x = &particles[i * d..(i + 1) * d];
                            let proposal = &mut proposal[..d];
                            // A switch's Hastings correction, ln q(x | x') - ln q(x' | x).
                            let mut switched = 0.0;
                            if independent {
                                match kept {
                                    None => mixture.draw(rng.random(), z, proposal),
                                    Some(kept) => {
                                        let mut part = vec![0.0; kept.len()];
                                        mixture.draw(rng.random(), &z[..kept.len()], &mut part);
                                        proposal.copy_from_slice(x);
                                        for (k, v) in kept.iter().zip(part) {
                                            proposal[*k] = v;
                                        }
                                    }
                                }
                            } else if switch {
                                proposal.copy_from_slice(x);
                                let which =
                                    discrete[(rng.random::<f64>() * discrete.len() as f64) as usize % discrete.len()];
                                switched = switch_value(&categories[which], &mut proposal[which], rng.random());
                            } else {
                                propose(l, x, scale, z, proposal);
                                // The walk moves the continuous parameters; the values stay.
                                for &k in discrete.iter() {
                                    proposal[k] = x[k];
                                }
                            }
                            let u: f64 = rng.random();
                            // The independent draw's Hastings correction: q(x) / q(x'). A random
                            // walk's proposal needs its density only once it is accepted; a
                            // switch leaves the continuous part, and so its density, as it was.
                            let mut fit = if independent { log_fit(proposal) } else { 0.0 };
                            let correction = if independent {
                                current[i].1 - fit
                            } else if switch {
                                fit = current[i].1;
                                switched
                            } else {
                                0.0
                            };
                            // Accepted when the target exceeds this; a proposal sure to fall
                            // short is rejected before the rest of its history is observed.
                            let floor = u.ln() + current[i].0 - correction;
                            let target = posterior
                                .log_target_above(proposal, world, &mut predicted[..horizon], floor)
                                .unwrap_or(f64::NEG_INFINITY);
                            let accepted = target.is_finite() && u.ln() < target - current[i].0 + correction;
                            if accepted && !independent && !switch {
                                fit = log_fit(proposal);
                            }
                            *out = Outcome {
                                independent,
                                switch,
                                accepted,
                                target,
                                fit,
                            };
                        },
                    );
            }
            let mut walk = (0usize, 0usize);
            let mut accepted_here = 0usize;
            for (i, out) in outcomes.iter().enumerate() {
                let walked = !out.independent && !out.switch;
                if walked {
                    walk.1 += 1;
                }
                if out.accepted {
                    self.belief.particles[i * d..(i + 1) * d].copy_from_slice(&proposals[i * dd..i * dd + d]);
                    for (k, column) in self.predicted.iter_mut().enumerate() {
                        column[i] = predictions[i * hh + k];
                    }
                    current[i] = (out.target, out.fit);
                    accepted_here += 1;
                    moved[i] = true;
                    if walked {
                        walk.0 += 1;
                    }
                }
            }
            done.proposed += n;
            done.accepted += accepted_here;
            done.sweeps += 1;
            // Keep the random walk's acceptance near a quarter: narrower after a poor sweep, wider
            // after an easy one.
            if walk.1 > 0 {
                let rate = walk.0 as f64 / walk.1 as f64;
                if rate < 0.15 {
                    self.proposal_scale = (self.proposal_scale * 0.6).max(MIN_SCALE * h);
                } else if rate > 0.4 {
                    self.proposal_scale = (self.proposal_scale * 1.5).min(h);
                }
            }
            done.distinct = distinct_particles(&parents, &moved);
            let enough = done.sweeps >= MOVE_SWEEPS && done.distinct * 2 >= n && done.accepted >= n;
            if enough || done.sweeps >= MAX_SWEEPS || done.sweeps >= budget {
                break;
            }
        }
        Ok(done)
    }

    /// Re-filtering: draw a fresh set from the prior, anneal it into the history before the last
    /// observation, measure that observation's tail under it, then assimilate the observation.
    /// The fresh set replaces the old when its log evidence of the history is larger. A run
    /// re-filters at most once per step. Returns the last observation's tail under the fresh set
    /// when it was kept.
    fn recover(
        &mut self,
        tree: &TaskTree,
        rng: &mut ChaCha8Rng,
        step: usize,
        reason: String,
    ) -> Result<Option<Recovered>, RunError> {
        if self.recovered_at == Some(step) {
            return Ok(None);
        }
        self.recovered_at = Some(step);
        self.doubt.get_or_insert_with(|| format!("step {step} was re-filtered"));
        let last = self.history.len().saturating_sub(1);
        let old_evidence = self.log_evidence;
        let old_scale = self.proposal_scale;
        let (old_belief, before) = self.refilter(tree, rng, last)?;
        // The last observation, as the filter would have met it with this set.
        let tail = self.tail_of_last(tree);
        self.temper_from = last;
        self.horizon = last + 1;
        let log_likelihood = self.tempered_log_likelihood(tree);
        let after = self.anneal(tree, rng, last, last + 1, log_likelihood)?;
        let evidence = before.log_evidence + after.log_evidence;
        let explained_after = self.unexplained_step(tree).is_none();
        // Keep the fresh set when it explains the history better; the old one otherwise (both
        // are estimates of the same posterior when neither lost a mode).
        let kept = evidence > old_evidence || !evidence.is_finite() && !old_evidence.is_finite();
        if kept {
            self.log_evidence = evidence;
        } else {
            self.belief = old_belief.belief;
            self.predicted = old_belief.predicted;
            self.proposal_scale = old_scale;
        }
        let event = crate::log::Event::Recovery {
            step,
            reason: reason.clone(),
            explained_after,
            kept,
            evidence_before: finite_or_null(old_evidence),
            evidence_after: finite_or_null(evidence),
            tail_after: tail,
            stages: before.stages + after.stages,
            sweeps: before.sweeps + after.sweeps,
        };
        Ok(Some(Recovered {
            event,
            reason,
            kept,
            explained_after,
            tail,
        }))
    }

    /// A second opinion before a task stops on its thresholds: a set re-filtered from the prior
    /// into the whole history, independently of the sequential filter, is merged with the current
    /// set, each in proportion to its evidence, and the merged set is resampled and moved. Both
    /// target the same posterior, so the merge changes little when neither lost a mode; when the
    /// sequential filter lost one that the fresh set holds (or the other way round), the merged
    /// set holds both and its spread says so. Asked at most once per observation.
    fn second_opinion(
        &mut self,
        tree: &TaskTree,
        rng: &mut ChaCha8Rng,
        step: usize,
        task: &str,
    ) -> Result<Option<crate::log::Event>, RunError> {
        let len = self.history.len();
        if len == 0 || self.second_opinion_at == Some(len) {
            return Ok(None);
        }
        let Some(doubt) = self.doubt.take() else {
            return Ok(None);
        };
        self.second_opinion_at = Some(len);
        let all: Vec<usize> = (0..self.belief.dim).collect();
        let old_evidence = self.log_evidence;
        self.fill_predictions(tree, len);
        let (
            Replaced {
                belief: old,
                predicted: old_predicted,
            },
            done,
        ) = self.refilter(tree, rng, len)?;
        self.fill_predictions(tree, len);
        let fresh_evidence = done.log_evidence;
        let std_before = old.std();
        let fresh_std = self.belief.std();
        let mean_gap = {
            let (a, b) = (old.mean(), self.belief.mean());
            all.iter()
                .map(|&k| (a[k] - b[k]).abs() / (std_before[k].hypot(fresh_std[k])).max(1e-300))
                .fold(0.0, f64::max)
        };
        // Each set's weight in the merge is its evidence; a set that explains nothing gets none.
        let (lo, lf) = (
            if old_evidence.is_finite() {
                old_evidence
            } else {
                f64::NEG_INFINITY
            },
            if fresh_evidence.is_finite() {
                fresh_evidence
            } else {
                f64::NEG_INFINITY
            },
        );
        let top = lo.max(lf);
        let share = if !top.is_finite() {
            0.5
        } else {
            let (a, b) = ((lo - top).exp(), (lf - top).exp());
            b / (a + b)
        };
        let n = old.len();
        let mut merged = old;
        let fresh = std::mem::replace(&mut self.belief, merged.clone());
        merged.particles.extend_from_slice(&fresh.particles);
        let (wo, wf) = (
            (1.0 - share).max(f64::MIN_POSITIVE).ln(),
            share.max(f64::MIN_POSITIVE).ln(),
        );
        let mut log_weights: Vec<f64> = merged.log_weights.iter().map(|w| w + wo).collect();
        log_weights.extend(fresh.log_weights.iter().map(|w| w + wf));
        merged.log_weights = log_weights;
        merged.normalise();
        let parents = merged.resample_systematic_to(n, rng);
        self.belief = merged;
        // The merged set's predictions: the old set's, then the fresh one's, as resampled.
        let fresh_predicted = std::mem::take(&mut self.predicted);
        self.predicted = old_predicted
            .iter()
            .zip(&fresh_predicted)
            .map(|(o, f)| {
                parents
                    .iter()
                    .map(|&p| if p < o.len() { o[p] } else { f[p - o.len()] })
                    .collect()
            })
            .collect();
        self.log_evidence = if top.is_finite() {
            top + ((lo - top).exp() + (lf - top).exp()).ln() - std::f64::consts::LN_2
        } else {
            f64::NEG_INFINITY
        };
        self.temper_from = len;
        self.horizon = len;
        let moved = self.rejuvenate(tree, rng, MAX_SWEEPS)?;
        let std_after = self.belief.std();
        Ok(Some(crate::log::Event::SecondOpinion {
            step,
            task: task.to_string(),
            reason: doubt,
            share,
            mean_gap,
            evidence_before: finite_or_null(old_evidence),
            evidence_after: finite_or_null(fresh_evidence),
            std_before,
            mean: self.belief.mean(),
            std_after,
            stages: done.stages,
            sweeps: done.sweeps + moved.sweeps,
        }))
    }
}

impl Interpreter<'_, '_> {
    /// Assimilate the last observation (already in the history), whose posterior-predictive tail
    /// under the belief before it was `tail`; re-filter from the prior when the set cannot be
    /// trusted with it (see the module's documentation). Returns the observation's tail under the
    /// set kept when the re-filtered one was kept.
    pub(super) fn assimilate(&mut self, log_likelihood: Vec<f64>, tail: f64) -> Result<Option<f64>, RunError> {
        let last = self.assimilation.history.len().saturating_sub(1);
        let done = self
            .assimilation
            .anneal(self.tree, &mut self.rng, last, last + 1, log_likelihood)?;
        self.assimilation.log_evidence += done.log_evidence;
        let n = self.assimilation.belief.len();
        let unexplained = self.assimilation.unexplained_step(self.tree);
        let a = &mut self.assimilation;
        if a.doubt.is_none() {
            a.doubt = if done.truncated {
                Some("an assimilation was truncated".to_string())
            } else if tail < DOUBT_TAIL {
                Some(format!("an observation's tail probability was {tail:.1e}"))
            } else if (done.distinct as f64) < DOUBT_DISTINCT * n as f64 {
                Some(format!("only {} of {n} particles were distinct", done.distinct))
            } else {
                None
            };
        }
        let reason = if tail < RECOVERY_TAIL {
            Some(format!("the observation was surprising (tail probability {tail:.1e})"))
        } else if (done.distinct as f64) < MIN_DISTINCT * n as f64 {
            Some(format!(
                "only {} of {n} particles were distinct after it",
                done.distinct
            ))
        } else {
            unexplained.map(|k| format!("the belief no longer explained the observation of step {k}"))
        };
        self.emit_assimilated(&done)?;
        match reason {
            Some(reason) => self.recover(reason),
            None => Ok(None),
        }
    }

    fn emit_assimilated(&mut self, done: &Annealed) -> Result<(), RunError> {
        if done.resamplings == 0 {
            return Ok(());
        }
        self.ledger.resamplings += 1;
        self.emit(crate::log::Event::Assimilated {
            step: self.ledger.step,
            stages: done.stages,
            lowest_ess: done.lowest_ess,
            sweeps: done.sweeps,
            acceptance: done.acceptance,
            distinct: done.distinct,
            truncated: done.truncated,
        })
    }

    /// A re-filtering (`Assimilation::recover`), counted and logged. Returns the last
    /// observation's tail under the fresh set when it was kept.
    fn recover(&mut self, reason: String) -> Result<Option<f64>, RunError> {
        let step = self.ledger.step;
        let Some(done) = self.assimilation.recover(self.tree, &mut self.rng, step, reason)? else {
            return Ok(None);
        };
        self.ledger.recoveries += 1;
        if done.kept {
            self.ledger.recovered.push((step, done.reason, done.explained_after));
        }
        self.emit(done.event)?;
        Ok(done.kept.then_some(done.tail))
    }

    /// The second opinion (`Assimilation::second_opinion`), logged.
    pub(super) fn second_opinion(&mut self, task: &str) -> Result<(), RunError> {
        let step = self.ledger.step;
        match self.assimilation.second_opinion(self.tree, &mut self.rng, step, task)? {
            Some(event) => self.emit(event),
            None => Ok(()),
        }
    }
}

/// The largest power `delta` in `(0, remaining)` whose reweighting `exp(delta * l)` keeps the
/// effective sample size at `threshold`, when the whole of `remaining` would not
/// (`ess_remaining`; `ess_now` is the set's before it): `BISECTIONS` bisections of `[0, remaining]`, each keeping the half whose
/// lower end keeps the threshold. When even the smallest power tried does not (weights a few
/// particles dominate at any power), the smallest tried.
///
/// The bisection's answer, with fewer evaluations: a secant search (the Illinois variant of
/// regula falsi on `ln ESS - ln threshold`, superlinear on this smooth curve) first brackets
/// the crossing to within half the bisection's last step, each of its points evaluated
/// exactly; the bisection then reads its decisions off the bracket, below it the threshold
/// holds and above it it does not, and evaluates only the points inside it. The effective
/// sample size falls as the power grows (after a resampling, when the weights are equal, it
/// provably does), so the decisions are the bisection's own and so is the answer. Returns
/// the power and how many times the effective sample size was evaluated.
fn largest_step(
    log_weights: &[f64],
    ess_now: f64,
    log_likelihood: &[f64],
    remaining: f64,
    threshold: f64,
    ess_remaining: f64,
) -> (f64, usize) {
    let mut evaluations = 0;
    // The bracket: `a` keeps the threshold (or is 0), `b` does not.
    let (mut a, mut b) = (0.0, remaining);
    if ess_now >= threshold && ess_remaining > 0.0 {
        let target = threshold.ln();
        let (mut g_a, mut g_b) = (ess_now.ln() - target, ess_remaining.ln() - target);
        let mut side = 0i8;
        let tolerance = remaining * 2f64.powi(-(BISECTIONS as i32) - 1);
        while b - a > tolerance && evaluations < MAX_SECANT_STEPS {
            let width = b - a;
            let mut mid = if g_a > g_b && g_a.is_finite() && g_b.is_finite() {
                a + width * (g_a / (g_a - g_b))
            } else {
                a + 0.5 * width
            };
            mid = mid.clamp(a + 1e-3 * width, b - 1e-3 * width);
            let ess = ess_after(log_weights, log_likelihood, mid);
            evaluations += 1;
            let g = ess.ln() - target;
            if ess >= threshold {
                a = mid;
                g_a = g;
                if side == 1 {
                    g_b *= 0.5;
                }
                side = 1;
            } else {
                b = mid;
                g_b = g;
                if side == -1 {
                    g_a *= 0.5;
                }
                side = -1;
            }
        }
    }
    let (mut lo, mut hi) = (0.0, remaining);
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        let keeps = if a > 0.0 && mid <= a {
            true
        } else if mid >= b {
            false
        } else {
            evaluations += 1;
            ess_after(log_weights, log_likelihood, mid) >= threshold
        };
        if keeps { lo = mid } else { hi = mid }
    }
    (if lo > 0.0 { lo } else { hi }, evaluations)
}

/// The effective sample size if the weights were multiplied by `exp(delta * l)`.
fn ess_after(log_weights: &[f64], log_likelihood: &[f64], delta: f64) -> f64 {
    let logs = || log_weights.iter().zip(log_likelihood).map(move |(w, l)| w + delta * l);
    let max = logs().fold(f64::NEG_INFINITY, f64::max);
    if !max.is_finite() {
        return 1.0;
    }
    let (mut s1, mut s2) = (0.0, 0.0);
    for l in logs() {
        let e = (l - max).exp();
        s1 += e;
        s2 += e * e;
    }
    if s2 > 0.0 { s1 * s1 / s2 } else { 1.0 }
}

/// What one Metropolis proposal came to.
#[derive(Clone, Copy, Debug, Default)]
struct Outcome {
    independent: bool,
    /// A switch of a discrete parameter's value (`switch_value`), not a random-walk step.
    switch: bool,
    accepted: bool,
    target: f64,
    fit: f64,
}

/// A set swapped out by a re-filtering, with its predictions of the history.
pub(super) struct Replaced {
    belief: crate::belief::Belief,
    predicted: Vec<Vec<f64>>,
}

/// What one resample-move did.
#[derive(Clone, Debug, Default)]
struct Moves {
    sweeps: usize,
    accepted: usize,
    proposed: usize,
    distinct: usize,
}

/// A log evidence for the log: `None` for minus infinity (no particle explained the history).
fn finite_or_null(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// How many particles differ after resampling and moves: every moved one, plus one per parent
/// among the unmoved.
fn distinct_particles(parents: &[usize], moved: &[bool]) -> usize {
    let mut unmoved: Vec<usize> = parents
        .iter()
        .zip(moved)
        .filter(|(_, m)| !**m)
        .map(|(p, _)| *p)
        .collect();
    unmoved.dedup();
    moved.iter().filter(|m| **m).count() + unmoved.len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// The switch proposal keeps the prior of a discrete parameter: a Metropolis chain whose
    /// target is the prior alone (no observation), moving only by `switch_value` and accepting
    /// with its correction, visits each value as often as its probability says, for uneven priors
    /// of two to four values. Without the correction the chain would visit the rare values too
    /// often (with three or more; with two the proposal is symmetric): the test also runs that
    /// chain and finds it off, so that it can fail.
    #[test]
    fn the_switch_and_its_correction_keep_the_prior() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(36);
        for prior in [vec![0.8, 0.2], vec![0.6, 0.3, 0.1], vec![0.5, 0.25, 0.15, 0.1]] {
            let run = |corrected: bool, rng: &mut rand_chacha::ChaCha8Rng| {
                let mut counts = vec![0usize; prior.len()];
                let mut v = 0.0;
                let steps = 200_000;
                for _ in 0..steps {
                    let mut w = v;
                    let correction = switch_value(&prior, &mut w, rng.random());
                    assert_ne!(w, v, "a switch proposes another value");
                    let ratio = (prior[w as usize] / prior[v as usize]).ln() + if corrected { correction } else { 0.0 };
                    if rng.random::<f64>().ln() < ratio {
                        v = w;
                    }
                    counts[v as usize] += 1;
                }
                counts.iter().map(|&c| c as f64 / steps as f64).collect::<Vec<f64>>()
            };
            let kept = run(true, &mut rng);
            for (f, p) in kept.iter().zip(&prior) {
                assert!((f - p).abs() < 0.01, "prior {prior:?}: frequencies {kept:?}");
            }
            if prior.len() == 2 {
                // Two values: the other is proposed for sure either way, and the correction is 0.
                continue;
            }
            let uncorrected = run(false, &mut rng);
            let off = uncorrected
                .iter()
                .zip(&prior)
                .map(|(f, p)| (f - p).abs())
                .fold(0.0, f64::max);
            assert!(
                off > 0.03,
                "prior {prior:?}: the uncorrected chain too ({uncorrected:?})"
            );
        }
        // Nothing to switch to, or a value that is not an index: unchanged, no correction.
        let mut v = 0.0;
        assert_eq!(switch_value(&[1.0], &mut v, 0.5), 0.0);
        let mut v = 2.5;
        assert_eq!((switch_value(&[0.5, 0.5], &mut v, 0.5), v), (0.0, 2.5));
    }

    /// The proposal `centre + width L z` and the fit's norm with the parameter count a constant
    /// are the bits of the loops over any count (negative zeros included).
    #[test]
    fn the_unrolled_proposal_and_fit_are_the_bits_of_the_loops() {
        use rand::RngExt;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(55);
        for case in 0..800 {
            let d = 1 + case % 9;
            let mut l: Vec<f64> = (0..d * d).map(|_| rng.random_range(-2.0..2.0)).collect();
            if case % 7 == 0 {
                // A row of zeros and a negative zero: the sums' signs of zero must agree too.
                l[..d].iter_mut().for_each(|v| *v = -0.0);
            }
            let centre: Vec<f64> = (0..d).map(|_| rng.random_range(-1.0..1.0)).collect();
            let z: Vec<f64> = (0..d).map(|_| rng.random_range(-3.0..3.0)).collect();
            let width = rng.random_range(0.01..2.0);
            let (mut fast, mut plain) = (vec![0.0; d], vec![0.0; d]);
            propose(&l, &centre, width, &z, &mut fast);
            propose_any(&l, &centre, width, &z, &mut plain);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&fast), bits(&plain), "case {case} (d = {d}): proposal");
            let x: Vec<f64> = (0..d).map(|_| rng.random_range(-1.0..1.0)).collect();
            assert_eq!(
                triangular_norm(&l, &centre, &x).to_bits(),
                triangular_norm_any(&l, &centre, &x).to_bits(),
                "case {case} (d = {d}): norm"
            );
        }
        let mut out = [7.0; 2];
        assert!(!propose_k::<2>(&[1.0; 3], &[0.0; 2], 1.0, &[1.0; 2], &mut out));
        assert_eq!(out, [7.0; 2]);
        assert_eq!(triangular_norm_k::<2>(&[1.0; 4], &[0.0; 3], &[1.0; 2]), None);
    }

    /// The prior's quadratic form with the parameter count a constant is the bits of the loop
    /// over any count, for every count it is compiled for; slices of the wrong length fall back.
    #[test]
    fn the_unrolled_quadratic_form_is_the_bits_of_the_loop() {
        use rand::RngExt;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
        for case in 0..800 {
            let d = 1 + case % 8;
            let x: Vec<f64> = (0..d).map(|_| rng.random_range(-2.0..2.0)).collect();
            let mean: Vec<f64> = (0..d).map(|_| rng.random_range(-2.0..2.0)).collect();
            let precision: Vec<f64> = (0..d * d).map(|_| rng.random_range(-50.0..50.0)).collect();
            let expected = quadratic_any(&precision, &mean, &x);
            let unrolled = match d {
                1 => quadratic_k::<1>(&precision, &mean, &x),
                2 => quadratic_k::<2>(&precision, &mean, &x),
                3 => quadratic_k::<3>(&precision, &mean, &x),
                4 => quadratic_k::<4>(&precision, &mean, &x),
                5 => quadratic_k::<5>(&precision, &mean, &x),
                6 => quadratic_k::<6>(&precision, &mean, &x),
                7 => quadratic_k::<7>(&precision, &mean, &x),
                _ => quadratic_k::<8>(&precision, &mean, &x),
            };
            assert_eq!(
                unrolled.map(f64::to_bits),
                Some(expected.to_bits()),
                "case {case} (d = {d})"
            );
        }
        for case in 0..800 {
            let d = 1 + case % 8;
            let x: Vec<f64> = (0..d)
                .map(|a| {
                    if case % 13 == 0 && a == 0 {
                        f64::NAN
                    } else {
                        rng.random_range(-2.0..2.0)
                    }
                })
                .collect();
            let mean: Vec<f64> = (0..d).map(|_| rng.random_range(-2.0..2.0)).collect();
            let precision: Vec<f64> = (0..d * d).map(|_| rng.random_range(-50.0..50.0)).collect();
            let bounds: Vec<Option<(f64, f64)>> = (0..d)
                .map(|_| {
                    let lo = rng.random_range(-3.0..1.0);
                    (rng.random_range(0.0..1.0) < 0.6).then_some((lo, lo + rng.random_range(0.5..3.0)))
                })
                .collect();
            let expected = log_prior_any(&precision, &mean, &bounds, &x);
            let unrolled = match d {
                1 => log_prior_k::<1>(&precision, &mean, &bounds, &x),
                2 => log_prior_k::<2>(&precision, &mean, &bounds, &x),
                3 => log_prior_k::<3>(&precision, &mean, &bounds, &x),
                4 => log_prior_k::<4>(&precision, &mean, &bounds, &x),
                5 => log_prior_k::<5>(&precision, &mean, &bounds, &x),
                6 => log_prior_k::<6>(&precision, &mean, &bounds, &x),
                7 => log_prior_k::<7>(&precision, &mean, &bounds, &x),
                _ => log_prior_k::<8>(&precision, &mean, &bounds, &x),
            };
            assert_eq!(
                unrolled.map(f64::to_bits),
                Some(expected.to_bits()),
                "case {case}: log prior"
            );
        }
        assert_eq!(quadratic_k::<2>(&[1.0; 4], &[0.0; 3], &[1.0; 2]), None);
        assert_eq!(quadratic_k::<2>(&[1.0; 5], &[0.0; 2], &[1.0; 2]), None);
        assert_eq!(quadratic_k::<2>(&[1.0; 4], &[0.0; 2], &[1.0; 2]), Some(4.0));
    }

    /// The search of `largest_step` against the plain bisection it replaces: the same power, to
    /// the bit, on sets with equal and with unequal weights and observations of every strength,
    /// in far fewer evaluations.
    #[test]
    fn the_bracketed_search_finds_the_bisections_power() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let (mut searched, mut cases) = (0usize, 0usize);
        for case in 0..800 {
            let n = [50, 300, 1000][case % 3];
            let equal = case % 2 == 0;
            let raw: Vec<f64> = (0..n)
                .map(|_| if equal { 0.0 } else { -2.0 * rng.random::<f64>() })
                .collect();
            let top = raw.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let total: f64 = raw.iter().map(|w| (w - top).exp()).sum();
            let log_weights: Vec<f64> = raw.iter().map(|w| w - top - total.ln()).collect();
            let weights: Vec<f64> = log_weights.iter().map(|w| w.exp()).collect();
            let ess_now = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
            // A Gaussian observation of a spread of predictions: strengths from barely to very
            // informative.
            let scale = 10f64.powf(4.0 * rng.random::<f64>() - 1.0);
            let centre: f64 = StandardNormal.sample(&mut rng);
            let log_likelihood: Vec<f64> = (0..n)
                .map(|_| {
                    let z: f64 = StandardNormal.sample(&mut rng);
                    -0.5 * scale * (z - centre) * (z - centre)
                })
                .collect();
            let remaining = [1.0, 0.37, 1e-3][case % 3];
            let threshold = 0.5 * n as f64;
            let ess_remaining = ess_after(&log_weights, &log_likelihood, remaining);
            if ess_remaining >= threshold {
                continue;
            }
            let (mut lo, mut hi) = (0.0, remaining);
            for _ in 0..BISECTIONS {
                let mid = 0.5 * (lo + hi);
                if ess_after(&log_weights, &log_likelihood, mid) >= threshold {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            let bisected = if lo > 0.0 { lo } else { hi };
            let (found, evaluations) = largest_step(
                &log_weights,
                ess_now,
                &log_likelihood,
                remaining,
                threshold,
                ess_remaining,
            );
            assert_eq!(
                found.to_bits(),
                bisected.to_bits(),
                "case {case}: {found} against {bisected}"
            );
            searched += evaluations;
            cases += 1;
        }
        assert!(cases > 250, "{cases} cases needed a search");
        eprintln!(
            "{cases} searches, {:.1} evaluations each",
            searched as f64 / cases as f64
        );
        let mean = searched as f64 / cases as f64;
        assert!(
            mean < 20.0,
            "{mean} evaluations a search, against the bisection's {BISECTIONS}"
        );
    }
}
