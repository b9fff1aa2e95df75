//! Resample-move: after systematic resampling, every particle takes `MOVE_SWEEPS` Metropolis steps
//! whose target is the exact posterior (truncated prior times the likelihood of every observation
//! so far) and whose proposal is `N(0, h^2 Sigma)`: `Sigma` is the weighted covariance before
//! resampling and `h` the file's `jitter`. The moves are the regularisation: they spread copies of
//! the same parent apart (the jitter of a regularised particle filter) but, being accepted or
//! rejected against the whole history, they never leave the posterior, so the set keeps its
//! diversity without drifting away from the data.

use super::{Interpreter, RunError};
use crate::belief::cholesky;
use crate::gain::Sensor;
use crate::log::Event;
use crate::world::World;
use nalgebra::{DMatrix, DVector};
use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};

/// Metropolis sweeps after each resampling.
pub const MOVE_SWEEPS: usize = 5;
/// Sweeps after an unexplained observation (see `Interpreter::recover`).
pub const RECOVERY_SWEEPS: usize = 20;
/// How much wider the proposals of the first half of a recovery's sweeps are.
pub const RECOVERY_SCALE: f64 = 4.0;

impl Interpreter<'_, '_> {
    /// Log prior density (up to a constant); minus infinity outside the bounds.
    fn log_prior(&self, x: &[f64]) -> f64 {
        if !self.belief.in_bounds(x) {
            return f64::NEG_INFINITY;
        }
        let d = DVector::from_iterator(x.len(), x.iter().zip(&self.prior_mean).map(|(a, m)| a - m));
        -0.5 * (d.transpose() * &self.prior_precision * &d)[(0, 0)]
    }

    /// Log-likelihood of every observation so far for one parameter vector.
    pub(super) fn log_history(&self, x: &[f64]) -> f64 {
        let world = World::new(self.tree, x);
        let radius = self.tree.probe.radius;
        self.history
            .iter()
            .map(|e| {
                let p = world.observe(radius, &e.segment).unwrap_or(f64::INFINITY);
                let sensor = Sensor {
                    sigma: self.tree.probe.noise,
                    miss: self.tree.probe.miss,
                    max_length: e.segment.max_length,
                };
                sensor.log_likelihood(e.observed, p)
            })
            .sum()
    }

    /// Systematic resampling, then Metropolis moves against the full posterior.
    pub(super) fn rejuvenate(&mut self, sweeps: usize) -> Result<(), RunError> {
        self.rejuvenate_scaled(sweeps, 1.0)
    }

    /// As `rejuvenate`, the first half of the sweeps with proposals `wide` times wider.
    pub(super) fn rejuvenate_scaled(&mut self, sweeps: usize, wide: f64) -> Result<(), RunError> {
        let ess = self.belief.ess();
        let d = self.belief.dim;
        let all: Vec<usize> = (0..d).collect();
        let h = self.tree.belief.jitter;
        let mut cov = self.belief.covariance(&all) * (h * h);
        for i in 0..d {
            cov[(i, i)] += (self.belief.resolution[i] * h).powi(2);
        }
        let l: DMatrix<f64> = cholesky(&cov);
        let l_wide = &l * wide;
        self.belief.resample_systematic(&mut self.rng);
        let n = self.belief.len();
        let mut accepted = 0usize;
        if h > 0.0 && sweeps > 0 {
            let mut log_target: Vec<f64> = (0..n)
                .map(|i| self.log_prior(self.belief.particle(i)) + self.log_history(self.belief.particle(i)))
                .collect();
            for sweep in 0..sweeps {
                let l = if wide != 1.0 && sweep < sweeps / 2 { &l_wide } else { &l };
                for i in 0..n {
                    let z: Vec<f64> = (0..d).map(|_| StandardNormal.sample(&mut self.rng)).collect();
                    let x = self.belief.particle(i);
                    let proposal: Vec<f64> = (0..d)
                        .map(|a| x[a] + (0..=a).map(|b| l[(a, b)] * z[b]).sum::<f64>())
                        .collect();
                    let u: f64 = self.rng.random();
                    let prior = self.log_prior(&proposal);
                    if !prior.is_finite() {
                        continue;
                    }
                    let target = prior + self.log_history(&proposal);
                    if u.ln() < target - log_target[i] {
                        self.belief.particles[i * d..(i + 1) * d].copy_from_slice(&proposal);
                        log_target[i] = target;
                        accepted += 1;
                    }
                }
            }
        }
        self.resamplings += 1;
        let acceptance = if sweeps > 0 && h > 0.0 {
            accepted as f64 / (n * sweeps) as f64
        } else {
            0.0
        };
        self.emit(Event::Resampled {
            step: self.step,
            ess_before: ess,
            acceptance,
        })
    }
}
