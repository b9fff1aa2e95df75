//! Transfers between guarded motions, planned to keep the probe's clearance in (nearly) every
//! sampled particle's world: straight, hopped or lifted over all of them ([`TransferPlanner`]);
//! the check of a touch's start against the same worlds; and the collision check the simulator
//! runs on the truth.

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

/// How a transfer is flown: straight, or lifted to a height; either after first backing out along
/// the last motion (part of the way, or to where it started).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TransferPlan {
    /// The height the transfer crosses at (m); `None`: straight.
    pub lift: Option<f64>,
    /// Where the probe backs out to first, along the last motion.
    pub retreat: Option<[f64; 3]>,
}

/// The waypoints of a transfer from `from` to `to`: after backing out to `retreat`, if any,
/// straight on, or up to height `lift`, across at it, and down.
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

/// The unguarded straight motion from `a` to `b` (`None` when they are the same point).
fn between(a: [f64; 3], b: [f64; 3]) -> Option<Segment> {
    let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let length = norm(d);
    (length > EPSILON).then(|| Segment {
        start: point(a),
        direction: Vector::new(d[0] / length, d[1] / length, d[2] / length),
        max_length: length,
        guard: Guard::Contact,
    })
}

impl WorldRef<'_> {
    /// Whether a ball of `ball` at `p` overlaps a solid or dips below the floor.
    fn overlaps_ball(&self, p: [f64; 3], ball: f64) -> bool {
        self.floor.is_some_and(|f| p[2] - ball < f) || self.solids.iter().any(|s| s.overlaps_ball(p, ball))
    }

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

/// The safety of a planned transfer and of the start it leads to: the weighted shares of the
/// sampled particles' worlds in which each fails the clearance.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Risk {
    /// The share in which the start lies inside a solid, or within the clearance of one.
    pub start: f64,
    /// The share in which the transfer's path comes within the clearance of a solid.
    pub transfer: f64,
}

impl Risk {
    /// Both shares are at most `TRANSFER_RISK`: the motion may be offered.
    pub fn is_safe(&self) -> bool {
        self.start <= TRANSFER_RISK && self.transfer <= TRANSFER_RISK
    }
}

/// Plans transfers against the belief, and checks the starts they lead to. A path keeps the
/// probe's clearance from every solid in the sampled worlds that the probe's own motion does not
/// contradict (`possible`), but near its ends, where the probe leaves a surface or lands on one:
/// there it may only not run into one (deeper than the press and the noise allow). The shortest
/// of straight, a hop of twice the clearance, or lifted above every sampled world, that holds in
/// all but `TRANSFER_RISK` of the weight.
pub struct TransferPlanner<'w> {
    worlds: Worlds<'w>,
    /// The sampled particles, as indices into `worlds`, and their weights.
    picked: Vec<usize>,
    weights: Vec<f64>,
    radius: f64,
    tolerance: f64,
    clearance: f64,
    /// The ball a sampled world must hold clear of its solids along the probe's last motions for
    /// the probe to have got where it is (`possible`).
    evidence: f64,
    /// The highest point of any solid (or the floor) in any sampled world.
    ceiling: f64,
    /// The box that holds every solid of every sampled world, and the highest floor.
    bounds: ([f64; 3], [f64; 3]),
    floor: f64,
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

/// One piece of a path to check, with the ball it is checked with.
struct Piece {
    from: [f64; 3],
    to: [f64; 3],
    ball: f64,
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
        let mut floor = f64::NEG_INFINITY;
        let (mut low, mut high) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for &k in &picked {
            let w = worlds.get(k);
            for solid in w.solids {
                ceiling = ceiling.max(solid.top());
                let (a, b) = solid.aabb();
                for i in 0..3 {
                    low[i] = low[i].min(a[i]);
                    high[i] = high[i].max(b[i]);
                }
            }
            if let Some(f) = w.floor {
                ceiling = ceiling.max(f);
                floor = floor.max(f);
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
            clearance: tree.probe.clearance,
            evidence: (tree.probe.radius - tree.probe.press - 3.0 * tree.probe.noise).max(EVIDENCE_BALL),
            ceiling,
            bounds: (low, high),
            floor,
        }
    }

    /// How to fly the transfer from `from` to `to`, given where the last motion started
    /// (`retreat`), and its risk. `lands` says that `to` lies on a surface (a slide's start, or
    /// one where the probe touched); the probe is taken to rest on one at `from`. The shortest of the
    /// straight path, the hop and the lifted paths (the last backing out along the last motion
    /// first: a probe under an overhang cannot rise straight up) whose risk is at most
    /// `TRANSFER_RISK`; when none is, the one of least risk.
    pub fn plan(
        &self,
        from: [f64; 3],
        to: [f64; 3],
        retreat: Option<[f64; 3]>,
        lands: bool,
        possible: &[bool],
    ) -> (TransferPlan, f64) {
        let straight = TransferPlan::default();
        let low = from[2].min(to[2]) - (self.radius + self.clearance);
        if !self.ceiling.is_finite() || low > self.ceiling {
            return (straight, 0.0);
        }
        let mut options = vec![straight];
        if self.clearance > 0.0 {
            options.push(TransferPlan {
                lift: Some(from[2].max(to[2]) + 2.0 * self.clearance),
                retreat: None,
            });
        }
        let height = self.ceiling + self.radius + TRANSFER_CLEARANCE.max(2.0 * self.clearance);
        options.push(TransferPlan {
            lift: Some(height.max(from[2]).max(to[2])),
            retreat: None,
        });
        if let Some(r) = retreat.filter(|r| distance3(*r, from) > EPSILON) {
            // Backed off from the surface the last motion ended on, by twice the clearance along
            // it, before a hop or a lift; or all the way back to where it started.
            let back = distance3(r, from).min(2.0 * self.clearance);
            let u = [0, 1, 2].map(|k| (r[k] - from[k]) / distance3(r, from));
            let off = [0, 1, 2].map(|k| from[k] + u[k] * back);
            if back > EPSILON && back < distance3(r, from) {
                options.push(TransferPlan {
                    lift: Some(off[2].max(to[2]) + 2.0 * self.clearance),
                    retreat: Some(off),
                });
                options.push(TransferPlan {
                    lift: Some(height.max(off[2]).max(to[2])),
                    retreat: Some(off),
                });
            }
            // All the way back, then straight on: the way the probe came, when the start is
            // where the last motion started (slides from one contact).
            options.push(TransferPlan {
                lift: None,
                retreat: Some(r),
            });
            options.push(TransferPlan {
                lift: Some(height.max(r[2]).max(to[2])),
                retreat: Some(r),
            });
        }
        // In order of length (a stable sort: the order above on a tie), the first safe one; else
        // the least risky (the shorter on a tie). Risks are computed in that order, until one
        // is safe.
        let mut by_length: Vec<(f64, TransferPlan)> = options
            .into_iter()
            .map(|plan| (transfer_length(from, to, plan), plan))
            .collect();
        by_length.sort_by(|a, b| a.0.total_cmp(&b.0));
        let risk = |plan: TransferPlan, cap| {
            self.risk(
                &transfer_path(from, to, plan),
                plan.retreat.is_some(),
                lands,
                possible,
                cap,
            )
        };
        let mut scored: Vec<(f64, f64, TransferPlan)> = Vec::with_capacity(by_length.len());
        for &(length, plan) in &by_length {
            match risk(plan, Some(TRANSFER_RISK)) {
                Some(r) if r <= TRANSFER_RISK => return (plan, r),
                Some(r) => scored.push((r, length, plan)),
                // Past the cap: its exact risk only if nothing is safe.
                None => scored.push((f64::NAN, length, plan)),
            }
        }
        for s in &mut scored {
            if s.0.is_nan() {
                s.0 = risk(s.2, None).unwrap_or(1.0);
            }
        }
        let least = scored
            .iter()
            .fold(None::<&(f64, f64, TransferPlan)>, |best, s| match best {
                Some(b) if b.0 <= s.0 => Some(b),
                _ => Some(s),
            });
        least.map_or((straight, 1.0), |&(risk, _, plan)| (plan, risk))
    }

    /// The weighted share of the `possible` sampled worlds in which a ball at `start` lies inside
    /// a solid or within the clearance of one (or of the floor). A start that `rests` on a surface
    /// (a slide's, or one where the probe touched) is held only to lie in no solid, deeper than
    /// the press and the noise allow.
    pub fn start_risk(&self, start: [f64; 3], rests: bool, possible: &[bool]) -> f64 {
        let ball = if rests {
            self.evidence
        } else {
            self.radius + self.clearance
        };
        if !self.near(start, ball) {
            return 0.0;
        }
        self.share(possible, |w| w.overlaps_ball(start, ball))
    }

    /// The weighted share of the sampled worlds in which `path` comes within the clearance of a
    /// solid away from its ends, or runs into one near them (`lands`: `to` lies on a surface).
    /// With a `cap`, `None` as soon as the share is sure to exceed it.
    fn risk(&self, path: &[[f64; 3]], retreats: bool, lands: bool, possible: &[bool], cap: Option<f64>) -> Option<f64> {
        // No transfer: the probe is at the start already.
        if path.windows(2).all(|w| distance3(w[0], w[1]) <= EPSILON) {
            return Some(0.0);
        }
        let pieces = self.pieces(path, retreats, lands);
        // No piece comes near any sampled world's solids or floor: no world to ask.
        if pieces.iter().all(|p| !self.crosses(p.from, p.to, p.ball)) {
            return Some(0.0);
        }
        // What lies higher than a ball's radius above every sampled world's highest point meets
        // nothing: each piece is cut to the rest (the crossing of a lifted path, most of its
        // lift and its descent).
        let pieces: Vec<Piece> = pieces.into_iter().filter_map(|p| self.below_ceiling(p)).collect();
        // Where a piece starts, its ball is checked for overlap only where it could begin one
        // the piece before did not cast through: at the path's start, and where the ball grows.
        let starts_anew: Vec<bool> = (0..pieces.len())
            .map(|i| i == 0 || pieces[i].ball > pieces[i - 1].ball)
            .collect();
        self.share_capped(possible, cap, |w| {
            pieces.iter().zip(&starts_anew).any(|(p, &anew)| {
                (anew && w.overlaps_ball(p.from, p.ball))
                    || between(p.from, p.to).is_some_and(|s| w.contact(p.ball, &s).is_some())
            })
        })
    }

    /// `path` cut into the pieces to check, with the ball grown by the clearance: all of it but
    /// its first leg when it `retreats` (back along the last motion, which the probe has just
    /// swept), the twice the clearance after that (where the probe leaves the surface the last
    /// motion may have left it on) and, when it `lands`, its last twice the clearance (a start
    /// where the probe touched). Those are checked with the ball of `possible`'s test (the probe may rest on a
    /// surface there as deep as the press and the noise allow). With no clearance, all of it with
    /// the ball less half the truth's tolerance.
    fn pieces(&self, path: &[[f64; 3]], retreats: bool, lands: bool) -> Vec<Piece> {
        let narrow = self.radius - self.tolerance;
        if self.clearance <= 0.0 {
            return path
                .windows(2)
                .map(|w| Piece {
                    from: w[0],
                    to: w[1],
                    ball: narrow,
                })
                .collect();
        }
        let (narrow, wide) = (self.evidence, self.radius + self.clearance);
        let total: f64 = path.windows(2).map(|w| distance3(w[0], w[1])).sum();
        let near = 2.0 * self.clearance;
        let first = if retreats && path.len() > 1 {
            distance3(path[0], path[1])
        } else {
            0.0
        };
        let a = (first + near).min(total);
        let b = if lands { (total - near).max(a) } else { total };
        let mut pieces = Vec::new();
        let mut at = 0.0;
        for w in path.windows(2) {
            let length = distance3(w[0], w[1]);
            let point_at = |t: f64| {
                let f = if length > 0.0 {
                    ((t - at) / length).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                [0, 1, 2].map(|k| w[0][k] + (w[1][k] - w[0][k]) * f)
            };
            // The cuts of this leg at arc lengths a and b.
            let mut cuts = vec![at];
            for c in [a, b] {
                if c > at && c < at + length {
                    cuts.push(c);
                }
            }
            cuts.push(at + length);
            for c in cuts.windows(2) {
                let mid = 0.5 * (c[0] + c[1]);
                pieces.push(Piece {
                    from: point_at(c[0]),
                    to: point_at(c[1]),
                    ball: if mid > a && mid < b { wide } else { narrow },
                });
            }
            at += length;
        }
        pieces
    }

    /// Whether a ball of `ball` at `p` may touch a solid or the floor of some sampled world: it
    /// is within the box that holds them all, or below the highest floor.
    fn near(&self, p: [f64; 3], ball: f64) -> bool {
        let (low, high) = self.bounds;
        (0..3).all(|i| p[i] + ball >= low[i] && p[i] - ball <= high[i]) || p[2] - ball < self.floor
    }

    /// Which sampled worlds the probe's motions do not contradict: it is at `probe`, having
    /// moved along the straight paths `swept` (start, end). In a world it contradicts, it would be
    /// inside a solid where it is, or would have run through one on one of those paths, deeper
    /// than the press and three times the noise allow. Risks are shares of the others.
    pub fn possible(&self, probe: [f64; 3], swept: &[([f64; 3], [f64; 3])]) -> Vec<bool> {
        let ball = self.evidence;
        let segments: Vec<Segment> = swept
            .iter()
            .filter(|(a, b)| self.crosses(*a, *b, ball))
            .filter_map(|&(a, b)| between(a, b))
            .collect();
        if !self.near(probe, ball) && segments.is_empty() {
            return vec![true; self.picked.len()];
        }
        self.picked
            .iter()
            .map(|&k| {
                let w = self.worlds.get(k);
                !w.overlaps_ball(probe, ball) && !segments.iter().any(|s| w.contact(ball, s).is_some())
            })
            .collect()
    }

    /// The part of `p` whose ball may reach below the ceiling, if any.
    fn below_ceiling(&self, p: Piece) -> Option<Piece> {
        let top = self.ceiling + p.ball;
        let (za, zb) = (p.from[2], p.to[2]);
        if za <= top && zb <= top {
            return Some(p);
        }
        if za > top && zb > top {
            return None;
        }
        // One end above: cut where the centre is at `top`.
        let t = (top - za) / (zb - za);
        let cut = [0, 1, 2].map(|k| p.from[k] + (p.to[k] - p.from[k]) * t);
        Some(if za > top {
            Piece { from: cut, ..p }
        } else {
            Piece { to: cut, ..p }
        })
    }

    /// Whether the segment `a`-`b`, grown by `ball`, may cross the box that holds every sampled
    /// world's solids (a slab test), or dips below the highest floor.
    fn crosses(&self, a: [f64; 3], b: [f64; 3], ball: f64) -> bool {
        a[2].min(b[2]) - ball < self.floor || meets_box(a, b, ball, self.bounds)
    }

    /// The weighted share of the `possible` sampled worlds for which `f` holds.
    fn share(&self, possible: &[bool], f: impl Fn(WorldRef<'_>) -> bool) -> f64 {
        self.share_capped(possible, None, f).unwrap_or(1.0)
    }

    /// `share`, or with a `cap`, `None` once the worlds for which `f` holds are sure to weigh
    /// more than it (the share's bits are the same when it is computed).
    fn share_capped(&self, possible: &[bool], cap: Option<f64>, f: impl Fn(WorldRef<'_>) -> bool) -> Option<f64> {
        let total: f64 = self
            .weights
            .iter()
            .zip(possible)
            .filter(|(_, p)| **p)
            .map(|(w, _)| w)
            .sum();
        // A margin, so that a share the division would put at the cap is computed, not cut.
        let limit = cap.map(|c| c * total * (1.0 + 1e-9));
        let mut hit = -0.0;
        for ((&k, &w), &p) in self.picked.iter().zip(&self.weights).zip(possible) {
            if p && f(self.worlds.get(k)) {
                hit += w;
                if limit.is_some_and(|l| hit > l) {
                    return None;
                }
            }
        }
        // `+ 0.0`: an empty sum is -0.
        Some(if total > 0.0 { hit / total + 0.0 } else { 0.0 })
    }
}

/// Whether the segment `a`-`b`, grown by `ball`, meets the box `low`-`high` (a slab test).
fn meets_box(a: [f64; 3], b: [f64; 3], ball: f64, (low, high): ([f64; 3], [f64; 3])) -> bool {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for i in 0..3 {
        let d = b[i] - a[i];
        let (lo, hi) = (low[i] - ball, high[i] + ball);
        if d.abs() <= EPSILON {
            if a[i] < lo || a[i] > hi {
                return false;
            }
        } else {
            let (u, v) = ((lo - a[i]) / d, (hi - a[i]) / d);
            t0 = t0.max(u.min(v));
            t1 = t1.min(u.max(v));
        }
    }
    t0 <= t1
}

/// The least ball of `TransferPlanner::possible`'s test (m).
const EVIDENCE_BALL: f64 = 1e-4;

fn distance3(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([b[0] - a[0], b[1] - a[1], b[2] - a[2]])
}

/// The particles a transfer planner samples from `n`: at most `TRANSFER_SAMPLE`, by a stride.
pub(super) fn sample_stride(n: usize) -> Vec<usize> {
    (0..n).step_by(n.div_ceil(TRANSFER_SAMPLE).max(1)).collect()
}
