//! Assimilating observations: adaptive tempering with resample-move, and the check that the belief
//! still explains the history.
//!
//! After systematic resampling every particle takes Metropolis steps whose target is the exact
//! (tempered) posterior, the truncated prior times the likelihood of every observation so far, and
//! whose proposal is `N(0, s^2 Sigma)`: `Sigma` the weighted covariance before resampling, `s` adapted
//! to the acceptance rate (starting at and never above the file's `jitter`). The moves are the
//! regularisation: they spread copies of the same parent apart, but being accepted or rejected
//! against the whole history they never leave the posterior.

use super::{Interpreter, RunError};
use crate::belief::cholesky;
use crate::log::Event;
use crate::seed::{SplitMix, derive_seed};
use crate::world::{Shared, World};
use nalgebra::DMatrix;
use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};

/// Metropolis sweeps after each resampling.
pub const MOVE_SWEEPS: usize = 3;
/// At most this many sweeps, however few particles moved.
pub const MAX_SWEEPS: usize = 15;
/// The narrowest proposal, as a fraction of the file's jitter.
pub const MIN_SCALE: f64 = 0.02;
/// The most tempering stages one observation is split into.
pub const MAX_TEMPER_STAGES: usize = 12;
/// Bisection steps for a tempering stage's power (precision: 2^-16 of what remains).
pub const BISECTIONS: usize = 16;
/// The smallest tempering step, as a fraction of what remains.
pub const MIN_TEMPER_STEP: f64 = 0.05;
/// A tempering stage whose effective sample size falls below this fraction of the particles
/// proposes its moves from the covariance before the stage.
pub const DEGENERATE_ESS: f64 = 0.02;
/// An observation is explained by the belief when at least this much of its weight predicts it
/// within `EXPLAINED_SIGMA` sigma (or predicts its kind, event or none).
pub const CONSISTENT_MASS: f64 = 0.05;

/// The (tempered) posterior the Metropolis moves target, borrowed from the interpreter so that
/// threads can share it: truncated prior times the likelihood of every observation so far.
pub(super) struct Posterior<'a> {
    tree: &'a crate::tree::TaskTree,
    /// The tree's hulls and mesh BVHs, built once for every proposal's world.
    shared: Shared,
    history: &'a [super::Executed],
    temper_from: usize,
    temper_last: f64,
    prior_mean: &'a [f64],
    prior_precision: &'a DMatrix<f64>,
    bounds: &'a [Option<(f64, f64)>],
}

impl Posterior<'_> {
    /// Log prior density (up to a constant); minus infinity outside the bounds.
    fn log_prior(&self, x: &[f64]) -> f64 {
        let inside = self
            .bounds
            .iter()
            .zip(x)
            .all(|(b, v)| b.is_none_or(|(lo, hi)| *v >= lo && *v <= hi));
        if !inside {
            return f64::NEG_INFINITY;
        }
        // -1/2 d^T P d without allocating (one call per Metropolis proposal).
        let n = x.len();
        let mut quadratic = 0.0;
        for a in 0..n {
            let da = x[a] - self.prior_mean[a];
            let mut row = 0.0;
            for b in 0..n {
                row += self.prior_precision[(a, b)] * (x[b] - self.prior_mean[b]);
            }
            quadratic += da * row;
        }
        -0.5 * quadratic
    }

    /// Log-likelihood of every observation so far for one parameter vector (the history from
    /// `temper_from` on raised to `temper_last`).
    fn log_history(&self, x: &[f64], world: &mut World) -> f64 {
        world.rebuild_with(self.tree, x, &self.shared);
        let world = &*world;
        self.history
            .iter()
            .enumerate()
            .map(|(k, e)| {
                let weight = if k >= self.temper_from { self.temper_last } else { 1.0 };
                weight * e.log_likelihood(&self.tree.probe, world)
            })
            .sum()
    }

    fn log_target(&self, x: &[f64], world: &mut World) -> f64 {
        let prior = self.log_prior(x);
        if prior.is_finite() {
            prior + self.log_history(x, world)
        } else {
            prior
        }
    }
}

impl Interpreter<'_, '_> {
    fn posterior(&self) -> Posterior<'_> {
        Posterior {
            tree: self.tree,
            shared: Shared::new(self.tree),
            history: &self.assimilation.history,
            temper_from: self.assimilation.temper_from,
            temper_last: self.assimilation.temper_last,
            prior_mean: &self.assimilation.prior_mean,
            prior_precision: &self.assimilation.prior_precision,
            bounds: &self.assimilation.belief.bounds,
        }
    }

    /// Per particle, the log-likelihood of the history from `temper_from` on.
    pub(super) fn tempered_log_likelihood(&self) -> Vec<f64> {
        use rayon::prelude::*;
        let (tree, history) = (self.tree, &self.assimilation.history[self.assimilation.temper_from..]);
        let belief = &self.assimilation.belief;
        let shared = Shared::new(tree);
        (0..belief.len())
            .into_par_iter()
            .map_init(World::default, |world, i| {
                world.rebuild_with(tree, belief.particle(i), &shared);
                history.iter().map(|e| e.log_likelihood(&tree.probe, world)).sum()
            })
            .collect()
    }

    /// Anneal the belief into the history from `from` on (its log-likelihood per particle given):
    /// raise that likelihood to the largest power that keeps the effective sample size at the
    /// file's threshold, resample-move against the tempered posterior, and repeat until the power
    /// reaches one (at most `MAX_TEMPER_STAGES` stages). A sharp observation thus never collapses
    /// the set onto a few particles in one step.
    pub(super) fn anneal(&mut self, from: usize, mut log_likelihood: Vec<f64>) -> Result<(), RunError> {
        let threshold = self.tree.belief.resample_ess * self.assimilation.belief.len() as f64;
        self.assimilation.temper_from = from;
        let mut lambda = 0.0;
        let mut stage = 0;
        while lambda < 1.0 {
            stage += 1;
            let remaining = 1.0 - lambda;
            let delta = if stage >= MAX_TEMPER_STAGES || self.ess_after(&log_likelihood, remaining) >= threshold {
                remaining
            } else {
                let (mut lo, mut hi) = (0.0, remaining);
                for _ in 0..BISECTIONS {
                    let mid = 0.5 * (lo + hi);
                    if self.ess_after(&log_likelihood, mid) >= threshold {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                lo.max(MIN_TEMPER_STEP * remaining).min(remaining)
            };
            let scaled: Vec<f64> = log_likelihood.iter().map(|l| delta * l).collect();
            let all: Vec<usize> = (0..self.assimilation.belief.dim).collect();
            let spread_before = self.assimilation.belief.covariance(&all);
            self.assimilation.belief.update(&scaled);
            // A stage that leaves very few particles with weight (an observation far sharper than
            // the belief) would shrink the proposal to those few: propose from the spread before it.
            let degenerate = self.assimilation.belief.ess() < DEGENERATE_ESS * self.assimilation.belief.len() as f64;
            self.assimilation.proposal_spread = degenerate.then_some(spread_before);
            lambda = if delta >= remaining { 1.0 } else { lambda + delta };
            self.assimilation.temper_last = lambda;
            if lambda < 1.0 || self.assimilation.belief.ess() < threshold {
                self.rejuvenate(MOVE_SWEEPS)?;
                if lambda < 1.0 {
                    log_likelihood = self.tempered_log_likelihood();
                }
            }
        }
        self.assimilation.temper_last = 1.0;
        self.assimilation.temper_from = self.assimilation.history.len();
        Ok(())
    }

    /// Assimilate the last observation (already in the history), then check that the belief
    /// still explains every observation; if one is explained by less than `CONSISTENT_MASS` of
    /// the weight, the run recovers (`Interpreter::recover`).
    pub(super) fn assimilate(&mut self, log_likelihood: Vec<f64>) -> Result<(), RunError> {
        let last = self.assimilation.history.len().saturating_sub(1);
        self.anneal(last, log_likelihood)?;
        if let Some(step) = self.unexplained_step() {
            self.recover(step)?;
        }
        Ok(())
    }

    /// The first step of the history that less than `CONSISTENT_MASS` of the belief explains.
    pub(super) fn unexplained_step(&self) -> Option<usize> {
        use rayon::prelude::*;
        let radius = self.tree.probe.radius;
        let (tree, history, belief) = (self.tree, &self.assimilation.history, &self.assimilation.belief);
        // Per particle, which observations it explains (in parallel); then the masses, summed in
        // particle order so that they do not depend on the thread count.
        let shared = Shared::new(tree);
        let explained: Vec<Vec<bool>> = (0..belief.len())
            .into_par_iter()
            .map_init(World::default, |world, i| {
                world.rebuild_with(tree, belief.particle(i), &shared);
                history
                    .iter()
                    .map(|e| {
                        let p = world.predict(radius, &e.segment);
                        super::explains(&[p], e.observed, e.sensor.sigma)
                    })
                    .collect()
            })
            .collect();
        let mut mass = vec![0.0; history.len()];
        for (i, flags) in explained.iter().enumerate() {
            for (k, &f) in flags.iter().enumerate() {
                if f {
                    mass[k] += belief.weights[i];
                }
            }
        }
        mass.iter().position(|m| *m < CONSISTENT_MASS).map(|k| k + 1)
    }

    /// The effective sample size if the weights were multiplied by `exp(delta * l)`.
    fn ess_after(&self, log_likelihood: &[f64], delta: f64) -> f64 {
        let logs = || {
            self.assimilation
                .belief
                .log_weights
                .iter()
                .zip(log_likelihood)
                .map(move |(w, l)| w + delta * l)
        };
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

    /// Systematic resampling, then Metropolis moves against the full posterior.
    pub(super) fn rejuvenate(&mut self, sweeps: usize) -> Result<(), RunError> {
        let ess = self.assimilation.belief.ess();
        let d = self.assimilation.belief.dim;
        let all: Vec<usize> = (0..d).collect();
        let h = self.tree.belief.jitter;
        let mut cov = self
            .assimilation
            .proposal_spread
            .take()
            .unwrap_or_else(|| self.assimilation.belief.covariance(&all));
        for i in 0..d {
            cov[(i, i)] += self.assimilation.belief.resolution[i].powi(2);
        }
        let l: DMatrix<f64> = cholesky(&cov);
        let parents = self.assimilation.belief.resample_systematic(&mut self.rng);
        let n = self.assimilation.belief.len();
        let mut accepted = 0usize;
        let mut proposed = 0usize;
        let mut moved = vec![false; n];
        if h > 0.0 && sweeps > 0 {
            use rayon::prelude::*;
            let mut log_target: Vec<f64> = {
                let posterior = self.posterior();
                let particles = &self.assimilation.belief.particles;
                (0..n)
                    .into_par_iter()
                    .map_init(World::default, |world, i| {
                        posterior.log_target(&particles[i * d..(i + 1) * d], world)
                    })
                    .collect()
            };
            let mut sweep = 0;
            loop {
                let scale = self.assimilation.proposal_scale;
                // Every particle's proposal comes from its own stream of this sweep's seed, so the
                // moves can run in parallel and still give the same set on any thread count.
                let sweep_seed: u64 = self.rng.random();
                let moves: Vec<Option<(Vec<f64>, f64)>> = {
                    let posterior = self.posterior();
                    let particles = &self.assimilation.belief.particles;
                    let current = &log_target;
                    let l = &l;
                    (0..n)
                        .into_par_iter()
                        .map_init(World::default, |world, i| {
                            let mut rng = SplitMix(derive_seed(sweep_seed, i as u64));
                            let z: Vec<f64> = (0..d).map(|_| StandardNormal.sample(&mut rng)).collect();
                            let x = &particles[i * d..(i + 1) * d];
                            let proposal: Vec<f64> = (0..d)
                                .map(|a| x[a] + scale * (0..=a).map(|b| l[(a, b)] * z[b]).sum::<f64>())
                                .collect();
                            let u: f64 = rng.random();
                            let target = posterior.log_target(&proposal, world);
                            (target.is_finite() && u.ln() < target - current[i]).then_some((proposal, target))
                        })
                        .collect()
                };
                proposed += n;
                let mut accepted_here = 0usize;
                for (i, m) in moves.into_iter().enumerate() {
                    if let Some((proposal, target)) = m {
                        self.assimilation.belief.particles[i * d..(i + 1) * d].copy_from_slice(&proposal);
                        log_target[i] = target;
                        accepted_here += 1;
                        moved[i] = true;
                    }
                }
                accepted += accepted_here;
                sweep += 1;
                // Keep the acceptance rate near a quarter: narrower after a poor sweep, wider after an easy one.
                let rate = accepted_here as f64 / n as f64;
                if rate < 0.15 {
                    self.assimilation.proposal_scale = (self.assimilation.proposal_scale * 0.6).max(MIN_SCALE * h);
                } else if rate > 0.4 {
                    self.assimilation.proposal_scale = (self.assimilation.proposal_scale * 1.5).min(h);
                }
                let distinct = distinct_particles(&parents, &moved);
                if sweep >= MAX_SWEEPS || (sweep >= sweeps && distinct * 2 >= n) {
                    break;
                }
            }
        }
        self.ledger.resamplings += 1;
        let acceptance = if proposed > 0 {
            accepted as f64 / proposed as f64
        } else {
            0.0
        };
        self.emit(Event::Resampled {
            step: self.ledger.step,
            ess_before: ess,
            acceptance,
        })
    }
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
