//! The geometric simulator: the true world built with parry from `--truth`; each motion reports the
//! guard's distance plus Gaussian noise of the motion's sigma (its task's `sensor { noise .. }`, else
//! the probe's; clamped to the segment), and leaves the
//! probe where it stopped. A transfer that runs into the true world (deeper than
//! `world::transfer_tolerance`) is a collision: the observation says where (`Observation::collision`)
//! and the simulator goes on as if the probe had passed. It does not simulate misfires. The noise of step `k` comes from its own
//! stream (`noise_seed`, `k`), so a step's observation does not depend on how many steps this
//! simulator instance has served: a run resumed from its log meets the same noise.

use super::{Backend, BackendError, GoalReport, Observation, Trajectory};
use crate::motion::{Collision, Leg};
use crate::world::World;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use seqasub_lang::tree::Guard;

/// The geometric simulator of a known truth (see the module's documentation).
pub struct Simulator {
    world: World,
    radius: f64,
    noise: f64,
    noise_seed: u64,
    /// How deep a transfer may graze a surface (`world::transfer_tolerance`).
    tolerance: f64,
}

impl Simulator {
    /// The world of `truth` (one value per parameter of `tree`), its sensor noise drawn from
    /// `noise_seed`'s per-step streams.
    pub fn new(tree: &seqasub_lang::tree::TaskTree, truth: &[f64], noise_seed: u64) -> Simulator {
        Simulator {
            world: World::new(tree, truth),
            radius: tree.probe.radius,
            noise: tree.probe.noise,
            noise_seed,
            tolerance: crate::world::transfer_tolerance(tree.probe.radius, tree.probe.noise),
        }
    }
}

impl Backend for Simulator {
    fn name(&self) -> &str {
        "sim"
    }

    fn execute(&mut self, step: usize, t: &Trajectory) -> Result<Observation, BackendError> {
        let mut rng = ChaCha8Rng::seed_from_u64(crate::seed::derive_seed(self.noise_seed, step as u64));
        let path = t.transfer_path();
        // A transfer that runs into the truth is counted, not stopped: the simulator goes on as
        // if the probe had passed, so that a run shows every collision it would have had.
        let collision = self
            .world
            .view()
            .transfer_collision(self.radius, self.tolerance, &path)
            .map(|(leg, at)| Collision {
                leg: Leg::of(leg, path.len(), t.retreat.is_some()),
                at,
            });
        let segment = t.motion().segment();
        let truth = self.world.observe(self.radius, &segment);
        // The motion's own noise when its task gives one (`sensor { noise .. }`).
        let normal = Normal::new(0.0, t.noise.unwrap_or(self.noise))
            .map_err(|e| BackendError::Other(format!("sensor noise: {e}")))?;
        let (fired, distance, travelled, blocked) = match truth {
            Some(e) => {
                let noisy = (e.distance + normal.sample(&mut rng)).clamp(0.0, t.max_length);
                // A guard that fires late on a touch cannot take the ball into the solid: it
                // stops where it touched (a late release is real travel past the edge).
                let released = segment.guard == Guard::Release && !e.blocked;
                let travelled = match self.world.geometry(self.radius, &segment) {
                    Some(g) if !released => e.distance.min(g.distance),
                    _ => e.distance,
                };
                (true, Some(noisy), travelled, e.blocked)
            }
            None => (false, None, t.max_length, false),
        };
        let end = t.point_at(travelled);
        Ok(Observation {
            fired,
            distance,
            end,
            force: None,
            blocked,
            collision,
            ..Observation::default()
        })
    }

    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        Ok(GoalReport { reached: target })
    }
}
