//! Transfers between guarded motions: straight when the path is clear in (nearly) every sampled
//! particle's world, else lifted over all of them ([`TransferPlanner`]); and the collision check
//! the planner runs on the particles and the simulator on the truth.

use super::*;

/// How much higher than the highest solid any particle believes in a lifted transfer flies the
/// ball's lowest point (m).
pub const TRANSFER_CLEARANCE: f64 = 0.02;

/// The largest weighted fraction of the sampled particles in whose world a straight transfer may
/// touch something and still be flown straight.
pub const TRANSFER_RISK: f64 = 0.001;

/// How many particles a transfer is checked against (a deterministic stride through the belief).
const TRANSFER_SAMPLE: usize = 1024;

/// How deep a transfer may graze a surface before it counts as touching it (m): three sensor
/// sigmas, at most half the ball's radius. A probe resting where it touched a surface, moving
/// along it, does not run into it in the worlds of particles a few sigmas off.
pub fn transfer_tolerance(radius: f64, noise: f64) -> f64 {
    (3.0 * noise).min(radius / 2.0)
}

/// How a transfer is flown: straight, or lifted to a height (first backing out along the last
/// motion, to where it started, when the probe is under something).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TransferPlan {
    /// The height the transfer crosses at (m); `None`: straight.
    pub lift: Option<f64>,
    /// Where the probe backs out to first (the last motion's start).
    pub retreat: Option<[f64; 3]>,
}

/// The waypoints of a transfer from `from` to `to`: straight, or (after backing out to `retreat`)
/// up to height `lift`, across at it, and down.
pub fn transfer_path(from: [f64; 3], to: [f64; 3], plan: TransferPlan) -> Vec<[f64; 3]> {
    let mut path = vec![from];
    let origin = match plan.retreat {
        Some(r) => {
            path.push(r);
            r
        }
        None => from,
    };
    if let Some(h) = plan.lift {
        path.push([origin[0], origin[1], h]);
        path.push([to[0], to[1], h]);
    }
    path.push(to);
    path
}

/// The length of a transfer's path (m).
pub fn transfer_length(from: [f64; 3], to: [f64; 3], plan: TransferPlan) -> f64 {
    transfer_path(from, to, plan)
        .windows(2)
        .map(|w| norm([w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]]))
        .sum()
}

impl WorldRef<'_> {
    /// Where a transfer along `path` first runs into a solid or the floor of this world (deeper
    /// than `tolerance`): the leg's index and the ball's centre there.
    pub fn transfer_collision(&self, radius: f64, tolerance: f64, path: &[[f64; 3]]) -> Option<(usize, [f64; 3])> {
        let ball = radius - tolerance;
        for (leg, w) in path.windows(2).enumerate() {
            let d = [w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]];
            let length = norm(d);
            if length <= EPSILON {
                continue;
            }
            let s = Segment {
                start: point(w[0]),
                direction: Vector::new(d[0] / length, d[1] / length, d[2] / length),
                max_length: length,
                guard: Guard::Contact,
            };
            if let Some(t) = self.contact(ball, &s) {
                return Some((leg, [0, 1, 2].map(|k| w[0][k] + d[k] / length * t)));
            }
        }
        None
    }
}

/// Plans transfers against the belief: straight when the segment is clear in (nearly) every
/// particle's world, otherwise lifted above every particle's world.
pub struct TransferPlanner<'w> {
    worlds: Worlds<'w>,
    /// The sampled particles, as indices into `worlds`, and their weights.
    picked: Vec<usize>,
    weights: Vec<f64>,
    radius: f64,
    tolerance: f64,
    /// The highest point of any solid (or the floor) in any sampled world.
    ceiling: f64,
}

/// The worlds a planner samples: its own, or those a caller has built already.
enum Worlds<'w> {
    Owned(Box<WorldSet>),
    Borrowed(&'w WorldSet),
}

impl Worlds<'_> {
    fn get(&self, i: usize) -> WorldRef<'_> {
        match self {
            Worlds::Owned(set) => set.get(i),
            Worlds::Borrowed(set) => set.get(i),
        }
    }
}

impl<'w> TransferPlanner<'w> {
    /// The planner for the particles `params(i)` of weights `weights` (at most
    /// `TRANSFER_SAMPLE` of them, by a stride through the belief).
    pub fn new<'p>(tree: &TaskTree, weights: &[f64], params: impl Fn(usize) -> &'p [f64]) -> TransferPlanner<'w> {
        let picked = sample_stride(weights.len());
        let worlds = WorldSet::new(tree, picked.len(), |k| params(picked[k]));
        let weights = picked.iter().map(|&i| weights[i]).collect();
        TransferPlanner::with(
            tree,
            Worlds::Owned(Box::new(worlds)),
            (0..picked.len()).collect(),
            weights,
        )
    }

    /// The planner over worlds already built for every particle (`worlds.get(i)` the world of the
    /// particle of weight `weights[i]`): the same particles and plans as `new`, without building
    /// their worlds again.
    pub fn over(tree: &TaskTree, worlds: &'w WorldSet, weights: &[f64]) -> TransferPlanner<'w> {
        let picked = sample_stride(weights.len().min(worlds.len()));
        let weights = picked.iter().map(|&i| weights[i]).collect();
        TransferPlanner::with(tree, Worlds::Borrowed(worlds), picked, weights)
    }

    fn with(tree: &TaskTree, worlds: Worlds<'w>, picked: Vec<usize>, weights: Vec<f64>) -> TransferPlanner<'w> {
        let mut ceiling = f64::NEG_INFINITY;
        for &k in &picked {
            let w = worlds.get(k);
            for solid in w.solids {
                ceiling = ceiling.max(solid.top());
            }
            if let Some(f) = w.floor {
                ceiling = ceiling.max(f);
            }
        }
        TransferPlanner {
            worlds,
            picked,
            weights,
            radius: tree.probe.radius,
            // Half the tolerance the truth is held to: a path planned clear of the particles'
            // worlds keeps that margin from each of them.
            tolerance: transfer_tolerance(tree.probe.radius, tree.probe.noise) / 2.0,
            ceiling,
        }
    }

    /// How to fly the transfer from `from` to `to`, given where the last motion started
    /// (`retreat`). Straight when it touches something in at most `TRANSFER_RISK` of the sampled
    /// particles' worlds (by weight); else lifted above every sampled world, backing out along the
    /// last motion first when that touches fewer of them (a probe under an overhang cannot rise
    /// straight up); straight again if neither lifted path touches fewer worlds than it.
    pub fn plan(&self, from: [f64; 3], to: [f64; 3], retreat: Option<[f64; 3]>) -> TransferPlan {
        let low = from[2].min(to[2]) - (self.radius - self.tolerance);
        let straight = TransferPlan::default();
        if !self.ceiling.is_finite() || low > self.ceiling {
            return straight;
        }
        let mut best = (self.risk(&transfer_path(from, to, straight)), straight);
        if best.0 <= TRANSFER_RISK {
            return straight;
        }
        let height = self.ceiling + self.radius + TRANSFER_CLEARANCE;
        let lifted = TransferPlan {
            lift: Some(height.max(from[2]).max(to[2])),
            retreat: None,
        };
        let mut options = vec![lifted];
        if let Some(r) = retreat.filter(|r| *r != from) {
            options.push(TransferPlan {
                lift: Some(height.max(r[2]).max(to[2])),
                retreat: Some(r),
            });
        }
        for plan in options {
            let risk = self.risk(&transfer_path(from, to, plan));
            if risk < best.0 {
                best = (risk, plan);
            }
        }
        best.1
    }

    /// The weighted fraction of the sampled worlds in which a transfer along `path` touches
    /// something.
    fn risk(&self, path: &[[f64; 3]]) -> f64 {
        let total: f64 = self.weights.iter().sum();
        let touched: f64 = self
            .picked
            .iter()
            .zip(&self.weights)
            .filter(|&(&k, _)| {
                self.worlds
                    .get(k)
                    .transfer_collision(self.radius, self.tolerance, path)
                    .is_some()
            })
            .map(|(_, w)| w)
            .sum();
        if total > 0.0 { touched / total } else { 0.0 }
    }
}

/// The particles a transfer planner samples from `n`: at most `TRANSFER_SAMPLE`, by a stride.
pub(super) fn sample_stride(n: usize) -> Vec<usize> {
    (0..n).step_by(n.div_ceil(TRANSFER_SAMPLE).max(1)).collect()
}
