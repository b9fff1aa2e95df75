//! The world of one particle (or of the truth): the tree's shapes evaluated at a parameter vector,
//! posed in full 6-DoF, and the observation a guarded motion would produce in it. The simulator
//! and the predictions call the same functions here, so they cannot disagree.
//!
//! `until contact`: the probe ball is cast along the segment against every solid and the floor;
//! the observation is the distance travelled at first touch. Boxes (faces, edges and corners),
//! cylinders, capsules and spheres have closed forms (a touch on a cylinder's rim is left to
//! parry); convex hulls use parry's shape cast;
//! meshes the closed-form sweep of `sweep.rs` through a hierarchy shared by every particle, with
//! the segment moved into the mesh's frame and scale (a mesh is a surface: a ball inside a closed
//! mesh touches nothing until it reaches a wall).
//!
//! `until release`: the probe slides on the surface it stands on. That support is the highest
//! solid surface under the ball and not above the ball's top (so a particle whose table is a few
//! millimetres higher or lower than the probe still slides on it). "Under the ball" is under its
//! centre, or, for the flat top of an upright box or cylinder and for a sphere, within the ball's
//! radius of the outline: a ball that touched an edge rests on it. The ball is carried at that
//! surface, and the slide ends at the first of:
//! - **released**: the support ends, i.e. the support solid's upper surface under the centre falls
//!   more than [`SUPPORT_DROP`] below where the slide started (for a flat top: the centre leaves
//!   its outline, at once if it starts outside moving away; in closed form for boxes, cylinders
//!   and spheres, by bisection on parry's ray cast for tilted boxes and cylinders and for hulls,
//!   in steps of at most 2 mm then bisection for meshes);
//! - **blocked**: the ball, cast along the motion from just above its support, touches any solid
//!   (another object, or a rising part of the support itself).
//!
//! A slide over no solid releases at once (distance 0), except on the floor, where it slides until
//! it is blocked. Moving from one solid onto a neighbour of the same height is a release.
//!
//! Transfers between motions (`TransferPlanner`) fly straight when the path is clear in (nearly)
//! every particle's world, else over all of them; `WorldRef::transfer_collision` is the check the
//! planner runs on the particles and the simulator on the truth.
//!
//! The files: this one holds a world (`World`, `WorldRef`: the observation of a guarded motion,
//! the slide's support and what blocks it) and builds it from the tree's shapes; `solid.rs` the
//! posed solid and its queries, dispatched to one file per kind (`cuboid.rs`, `cylinder.rs`,
//! `sphere.rs`, `convex.rs`, `mesh.rs`); `frame.rs` the placement every kind shares; `set.rs` many
//! particles' worlds for the prediction loops; `transfer.rs` the transfer planner.

use crate::math::{EPSILON, Point, Pose, Vector, point};
use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion};
use parry3d_f64::query::{Ray, RayCast, ShapeCastOptions, cast_shapes};
use parry3d_f64::shape::{
    Ball, Capsule, ConvexPolyhedron, Cuboid, Cylinder, Shape as ParryShape, TriMesh, TriMeshFlags,
};
use seqasub_lang::tree::{Guard, Shape, TaskTree, eval_vec};
use std::sync::Arc;

mod capsule;
mod container;
mod convex;
mod cuboid;
mod cylinder;
mod drawing;
mod frame;
mod mesh;
mod set;
mod solid;
mod sphere;
mod transfer;

pub use drawing::ShapeKey;
pub use frame::Frame;
pub use mesh::ParryMesh;
pub use set::{Shared, WorldSet};
use solid::Grown;
pub use solid::Solid;
pub use transfer::{
    Risk, TRANSFER_RISK, TransferPlan, TransferPlanner, transfer_length, transfer_path, transfer_tolerance,
};

use convex::hull;
use cuboid::{cast_box, exit_rectangle, exit_rounded_rectangle};
use cylinder::cast_cylinder;
use mesh::{mesh_cast, mesh_cast_parry};
use solid::{Cast, exit_disc, norm, ring};
use sphere::cast_sphere;

/// How far a slide's support surface may fall below where the slide started before the support
/// has ended (m). Flat tops never fall; this only matters for tilted or curved surfaces.
/// How far a slide's support surface may fall below where the slide started before the support
/// has ended (m). Flat tops never fall; this only matters for tilted or curved surfaces.
pub const SUPPORT_DROP: f64 = 1e-3;

/// How far above its support a sliding ball is cast to find what blocks it (m).
const SLIDE_LIFT: f64 = 1e-7;

/// A blocked slide's outcome, as one number: its distance plus this offset. Released outcomes and
/// contact distances are at most `MAX_COORDINATE` times a few, so the two kinds never mix in the
/// likelihood or the gain (a particle predicting the other kind is weighed as one predicting an
/// event far away). Distances keep a resolution of about 1 nm.
pub const BLOCKED_OFFSET: f64 = 4e6;

/// What a guarded motion observes in one world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// The distance along the motion at which the guard fired (m).
    pub distance: f64,
    /// A slide that ran into something (rather than losing its support).
    pub blocked: bool,
}

impl Outcome {
    /// The event as one number, for the likelihood and the gain (`BLOCKED_OFFSET`).
    #[inline]
    pub fn value(self) -> f64 {
        if self.blocked {
            self.distance + BLOCKED_OFFSET
        } else {
            self.distance
        }
    }
}

/// An outcome as one number (`Outcome::value`, `INFINITY` for none) back to the distance travelled:
/// `None` for no event.
#[inline]
pub fn travelled(value: f64) -> Option<f64> {
    if !value.is_finite() {
        None
    } else if value >= BLOCKED_OFFSET / 2.0 {
        Some(value - BLOCKED_OFFSET)
    } else {
        Some(value)
    }
}

#[derive(Clone, Debug, Default)]
pub struct World {
    pub solids: Vec<Solid>,
    /// The floor's height, if the world has one (the highest if several).
    pub floor: Option<f64>,
    /// How its sensor moves the events the geometry gives.
    pub shift: Shift,
}

/// How the sensor moves the event the geometry gives: the probe's release physics and offsets
/// (`probe { press .. release offset .. contact offset .. }`) in one world.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Shift {
    /// How far past its support's outline a pressed ball still touches it, across the outline
    /// (`Probe::release_reach`): a slide releases where the centre leaves the outline grown by
    /// this much and the release offset, `(reach + release) / cos(angle)` along a motion that
    /// crosses an edge at an angle.
    pub reach: f64,
    /// The release offset: it grows the outline with the reach (across the edge); a negative
    /// sum is taken along the motion instead, from the edge.
    pub release: f64,
    /// The contact offset: a touch fires when the ball is this much deeper, normal to the
    /// surface (the ball shrunk by it, `contact / cos(angle)` along an oblique approach); a
    /// blocked slide's distance gains it along the motion.
    pub contact: f64,
    /// How high above its support a pressed ball's centre slides (its radius less the press):
    /// where a solid without a closed form is grown, the ball keeps touching it while its centre
    /// is within `hypot(reach + release, depth)` of it.
    pub depth: f64,
}

impl Shift {
    /// Whether the sensor reports the geometry's events as they are (no reach, no offsets).
    #[inline]
    pub fn is_none(&self) -> bool {
        self.reach == 0.0 && self.release == 0.0 && self.contact == 0.0
    }

    /// The shifts of the world of `params`.
    pub fn of(tree: &TaskTree, params: &[f64]) -> Shift {
        let probe = &tree.probe;
        Shift {
            reach: probe.release_reach(),
            release: probe.release_offset.eval(params),
            contact: probe.contact_offset.eval(params),
            depth: probe.radius - probe.press,
        }
    }
}

/// A world's solids and floor, borrowed: one particle's world in a `World` or a `WorldSet`.
#[derive(Clone, Copy, Debug)]
pub struct WorldRef<'w> {
    pub solids: &'w [Solid],
    pub floor: Option<f64>,
    pub shift: Shift,
}

impl WorldRef<'_> {
    /// What the guarded motion observes, or `None` if the segment ends first.
    #[inline]
    pub fn observe(&self, radius: f64, segment: &Segment) -> Option<Outcome> {
        let Shift {
            reach,
            release,
            contact,
            depth,
        } = self.shift;
        if self.shift.is_none() {
            return self.geometry(radius, segment);
        }
        // The outline grows by the reach and the release offset; a negative sum, and a blocked
        // slide's contact offset, shift the event along the motion.
        let grow = reach + release;
        let along = |blocked: bool| match (segment.guard, blocked) {
            (Guard::Release, false) => grow.min(0.0),
            (Guard::Release, true) => contact,
            (Guard::Contact, _) if radius - contact > EPSILON => 0.0,
            // An offset as large as the ball: along the motion.
            (Guard::Contact, _) => contact,
        };
        // An event the sensor reports earlier than the geometry may lie past the motion's end:
        // look that much farther, then keep what the shifted event leaves within the motion.
        let early = along(false).min(along(true)).min(0.0);
        let longer = Segment {
            max_length: segment.max_length - early,
            ..*segment
        };
        let outcome = match longer.guard {
            Guard::Contact if radius - contact > EPSILON => {
                self.contact(radius - contact, &longer).map(|distance| Outcome {
                    distance,
                    blocked: false,
                })?
            }
            Guard::Contact => self.geometry(radius, &longer)?,
            Guard::Release => self.slide(radius, grow.max(0.0), depth, &longer)?,
        };
        let released = segment.guard == Guard::Release && !outcome.blocked;
        let distance = (outcome.distance + along(outcome.blocked)).max(0.0);
        let within = if released {
            distance < segment.max_length
        } else {
            distance <= segment.max_length
        };
        within.then_some(Outcome { distance, ..outcome })
    }

    /// The event of the guarded motion in the geometry alone, before the sensor's shifts.
    #[inline]
    pub fn geometry(&self, radius: f64, segment: &Segment) -> Option<Outcome> {
        match segment.guard {
            Guard::Contact => self.contact(radius, segment).map(|distance| Outcome {
                distance,
                blocked: false,
            }),
            Guard::Release => self.slide(radius, 0.0, radius, segment),
        }
    }

    /// The observation as one number (`Outcome::value`; `INFINITY` for none): what the likelihood
    /// and the gain compare.
    #[inline]
    pub fn predict(&self, radius: f64, segment: &Segment) -> f64 {
        self.observe(radius, segment).map_or(f64::INFINITY, Outcome::value)
    }

    /// The first touch of the ball moving along `s` on any solid or the floor.
    pub fn contact(&self, radius: f64, s: &Segment) -> Option<f64> {
        let mut best: Option<f64> = None;
        for solid in self.solids {
            if let Some(t) = solid.contact(radius, s)
                && best.is_none_or(|d| t < d)
            {
                best = Some(t);
            }
        }
        self.floor_contact(radius, s, best)
    }

    /// The ball cast against every solid with parry alone (the reference of the closed forms).
    pub fn contact_parry(&self, radius: f64, s: &Segment) -> Option<f64> {
        let mut best: Option<f64> = None;
        for solid in self.solids {
            if let Some(t) = solid.contact_parry(radius, s)
                && best.is_none_or(|d| t < d)
            {
                best = Some(t);
            }
        }
        self.floor_contact(radius, s, best)
    }

    fn floor_contact(&self, radius: f64, s: &Segment, mut best: Option<f64>) -> Option<f64> {
        if let Some(h) = self.floor {
            let gap = s.start.z - radius - h;
            let t = if gap <= EPSILON {
                Some(0.0)
            } else if s.direction.z < -EPSILON {
                Some(gap / -s.direction.z)
            } else {
                None
            };
            if let Some(t) = t
                && t <= s.max_length
                && best.is_none_or(|d| t < d)
            {
                best = Some(t);
            }
        }
        best
    }

    /// `until release` (module documentation). `reach`: how far past the support's outline the
    /// (pressed) ball still touches it; `depth`: how high above the support its centre slides
    /// (`Shift::depth`).
    #[inline]
    fn slide(&self, radius: f64, reach: f64, depth: f64, s: &Segment) -> Option<Outcome> {
        if let [Solid::Box { frame, half }] = self.solids
            && frame.upright
            && s.direction.z == 0.0
        {
            return self.slide_on_one_box(frame, half, radius, reach, depth, s);
        }
        self.slide_general(radius, reach, depth, s)
    }

    /// `slide` in a world of one upright box, the paper's (the same answer as the general path,
    /// with as few branches as the hot loop allows: whether the box supports the probe is a coin
    /// toss across particles).
    #[inline]
    fn slide_on_one_box(
        &self,
        frame: &Frame,
        half: &[f64; 3],
        radius: f64,
        reach: f64,
        depth: f64,
        s: &Segment,
    ) -> Option<Outcome> {
        let l = frame.local_point([s.start.x, s.start.y, frame.origin[2]]);
        let top = frame.origin[2] + half[2];
        let supported =
            (top <= s.start.z + radius) & (l[0].abs() <= half[0] + radius) & (l[1].abs() <= half[1] + radius);
        if !supported {
            return self.slide_general(radius, reach, depth, s);
        }
        let (dx, dy) = (s.direction.x, s.direction.y);
        if (dx * dx + dy * dy).sqrt() <= EPSILON {
            return None;
        }
        let exit = exit_rounded_rectangle(half, reach, &l, &frame.local_vector([dx, dy, 0.0]));
        (exit < s.max_length).then(|| Outcome {
            distance: exit.max(0.0),
            blocked: false,
        })
    }

    fn slide_general(&self, radius: f64, reach: f64, depth: f64, s: &Segment) -> Option<Outcome> {
        let (dx, dy) = (s.direction.x, s.direction.y);
        let speed = (dx * dx + dy * dy).sqrt();
        let Some((support, level)) = self.support(radius, s) else {
            return match self.floor {
                Some(h) if rests_on(h, radius, s) => self.blocked(radius, s, h),
                _ => Some(Outcome {
                    distance: 0.0,
                    blocked: false,
                }),
            };
        };
        let blocked = self.blocked(radius, s, level);
        let released = if speed <= EPSILON {
            f64::INFINITY
        } else {
            let grown = Grown {
                reach,
                depth,
                support: level,
            };
            support.support_exit(s.start.x, s.start.y, dx, dy, level - SUPPORT_DROP, grown, s.max_length)
        };
        match blocked {
            Some(b) if b.distance <= released => Some(b),
            _ => (released < s.max_length).then(|| Outcome {
                distance: released.max(0.0),
                blocked: false,
            }),
        }
    }

    /// The support of a slide: the solid with the highest upper surface under the ball (its
    /// centre, or within its radius of a flat top's outline: resting on the edge) that is not
    /// above the ball's top, and that surface's height.
    fn support(&self, radius: f64, s: &Segment) -> Option<(&Solid, f64)> {
        let ceiling = s.start.z + radius;
        let mut best: Option<(&Solid, f64)> = None;
        for solid in self.solids {
            if let Some(top) = solid.top_at(s.start.x, s.start.y, radius)
                && top <= ceiling
                && best.is_none_or(|(_, b)| top > b)
            {
                best = Some((solid, top));
            }
        }
        best
    }

    /// What blocks a slide carried at `level` (its support's height): the ball cast along the
    /// motion from just above it against every solid.
    fn blocked(&self, radius: f64, s: &Segment, level: f64) -> Option<Outcome> {
        let lifted = Segment {
            start: point([s.start.x, s.start.y, level + radius + SLIDE_LIFT]),
            ..*s
        };
        let mut best: Option<f64> = None;
        for solid in self.solids {
            if let Some(t) = solid.contact(radius, &lifted)
                && best.is_none_or(|d| t < d)
            {
                best = Some(t);
            }
        }
        best.map(|distance| Outcome {
            distance,
            blocked: true,
        })
    }
}

/// Whether a slide without a support starts with the ball resting on a floor at `h` (its slide is
/// then a cast along the floor; otherwise it is released at once).
#[inline]
fn rests_on(h: f64, radius: f64, s: &Segment) -> bool {
    (s.start.z - radius - h).abs() <= 1e-3
}

/// A guarded straight motion, after the transfer to its start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub start: Point,
    /// Unit direction.
    pub direction: Vector,
    pub max_length: f64,
    pub guard: Guard,
}

/// The tree's frames in the world for one parameter vector, each composed with the frame it
/// stands in (earlier in the list); `None` for one whose fields, or its parent's, are not finite.
fn placed_frames(tree: &TaskTree, params: &[f64]) -> Vec<Option<Frame>> {
    let mut out: Vec<Option<Frame>> = Vec::with_capacity(tree.frames.len());
    for f in &tree.frames {
        let (c, a) = (eval_vec(&f.center, params), f.rotation.eval(params));
        let own = (c.iter().chain(&a).all(|v| v.is_finite())).then(|| Frame::new(c, a));
        let placed = match f.parent {
            None => own,
            Some(p) => match (out.get(p).copied().flatten(), own) {
                (Some(parent), Some(own)) => Some(parent.then(&own)),
                _ => None,
            },
        };
        out.push(placed);
    }
    out
}

impl World {
    /// Build the world for one parameter vector. Shapes whose sizes come out non-positive or not
    /// finite for this vector are left out (the particle's world has no such solid).
    pub fn new(tree: &TaskTree, params: &[f64]) -> World {
        let mut world = World::default();
        world.rebuild(tree, params);
        world
    }

    /// `World::new` in place, reusing this world's storage (the Metropolis moves build one world
    /// per proposal).
    pub fn rebuild(&mut self, tree: &TaskTree, params: &[f64]) {
        let hulls = if tree
            .shapes
            .iter()
            .any(|s| matches!(s, Shape::Convex { .. } | Shape::Mesh { .. }))
        {
            Shared::new(tree)
        } else {
            Shared::default()
        };
        self.rebuild_with(tree, params, &hulls);
    }

    /// `rebuild` with the tree's shared geometry built once by the caller (`Shared::new`), for
    /// loops that rebuild a world per particle or per proposal.
    pub fn rebuild_with(&mut self, tree: &TaskTree, params: &[f64], hulls: &Shared) {
        let world = self;
        world.solids.clear();
        world.floor = None;
        world.shift = Shift::of(tree, params);
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        // The file's frames in the world (none where a field is not finite); a solid standing in
        // one is placed by it, the others as they are.
        let frames = placed_frames(tree, params);
        let place = |shape: &Shape, own: Frame| match shape.frame() {
            None => Some(own),
            Some(k) => frames.get(k).copied().flatten().map(|f| f.then(&own)),
        };
        for (index, shape) in tree.shapes.iter().enumerate() {
            if !tree.conditions.is_empty() && !tree.exists(index, params) {
                continue;
            }
            let solid = match shape {
                Shape::Floor { height, .. } => {
                    let h = height.eval(params);
                    if h.is_finite() {
                        world.floor = Some(world.floor.map_or(h, |f: f64| f.max(h)));
                    }
                    continue;
                }
                Shape::Box {
                    center,
                    size,
                    rotation,
                    wall,
                    ..
                } => {
                    let (c, s, a) = (eval_vec(center, params), eval_vec(size, params), rotation.eval(params));
                    if !(finite(&c) && finite(&s) && finite(&a)) || s.iter().any(|v| *v <= 0.0) {
                        continue;
                    }
                    let Some(frame) = place(shape, Frame::new(c, a)) else {
                        continue;
                    };
                    let half = [s[0] / 2.0, s[1] / 2.0, s[2] / 2.0];
                    if let Some(wall) = wall {
                        world
                            .solids
                            .extend(container::box_parts(&frame, half, wall.eval(params)));
                        continue;
                    }
                    Solid::Box { frame, half }
                }
                Shape::Cylinder {
                    center,
                    radius,
                    height,
                    rotation,
                    wall,
                    ..
                } => {
                    let (c, a) = (eval_vec(center, params), rotation.eval(params));
                    let (r, h) = (radius.eval(params), height.eval(params));
                    if !(finite(&c) && finite(&a) && finite(&[r, h])) || r <= 0.0 || h <= 0.0 {
                        continue;
                    }
                    let Some(frame) = place(shape, Frame::new(c, a)) else {
                        continue;
                    };
                    if let Some(wall) = wall {
                        world
                            .solids
                            .extend(container::cylinder_parts(&frame, r, h / 2.0, wall.eval(params)));
                        continue;
                    }
                    Solid::Cylinder {
                        frame,
                        radius: r,
                        half_height: h / 2.0,
                    }
                }
                Shape::Capsule {
                    center,
                    radius,
                    length,
                    rotation,
                    ..
                } => {
                    let (c, a) = (eval_vec(center, params), rotation.eval(params));
                    let (r, l) = (radius.eval(params), length.eval(params));
                    if !(finite(&c) && finite(&a) && finite(&[r, l])) || r <= 0.0 || l <= 0.0 {
                        continue;
                    }
                    let Some(frame) = place(shape, Frame::new(c, a)) else {
                        continue;
                    };
                    Solid::Capsule {
                        frame,
                        radius: r,
                        half_length: l / 2.0,
                    }
                }
                Shape::Sphere { center, radius, .. } => {
                    let (c, r) = (eval_vec(center, params), radius.eval(params));
                    if !(finite(&c) && r.is_finite()) || r <= 0.0 {
                        continue;
                    }
                    let Some(frame) = place(shape, Frame::new(c, [0.0; 3])) else {
                        continue;
                    };
                    Solid::Sphere {
                        centre: frame.origin(),
                        radius: r,
                    }
                }
                Shape::Convex {
                    center,
                    points,
                    rotation,
                    ..
                } => {
                    let (c, a) = (eval_vec(center, params), rotation.eval(params));
                    if !(finite(&c) && finite(&a)) {
                        continue;
                    }
                    let shared = hulls.hulls.get(index).cloned().flatten();
                    let Some((hull, bound)) = shared.or_else(|| {
                        let evaluated: Vec<[f64; 3]> = points.iter().map(|p| eval_vec(p, params)).collect();
                        hull(&evaluated)
                    }) else {
                        continue;
                    };
                    let Some(frame) = place(shape, Frame::new(c, a)) else {
                        continue;
                    };
                    Solid::Convex { frame, hull, bound }
                }
                Shape::Mesh {
                    center,
                    scale,
                    rotation,
                    ..
                } => {
                    let (c, a, k) = (eval_vec(center, params), rotation.eval(params), scale.eval(params));
                    let Some(mesh) = hulls.meshes.get(index).cloned().flatten() else {
                        continue;
                    };
                    if !(finite(&c) && finite(&a) && k.is_finite()) || k <= 0.0 {
                        continue;
                    }
                    let Some(frame) = place(shape, Frame::new(c, a)) else {
                        continue;
                    };
                    Solid::Mesh { frame, mesh, scale: k }
                }
            };
            world.solids.push(solid);
        }
    }

    /// This world as a view (what observations are computed on).
    pub fn view(&self) -> WorldRef<'_> {
        WorldRef {
            solids: &self.solids,
            floor: self.floor,
            shift: self.shift,
        }
    }

    /// What the guarded motion observes, or `None` if the segment ends first.
    pub fn observe(&self, radius: f64, segment: &Segment) -> Option<Outcome> {
        self.view().observe(radius, segment)
    }

    /// The observation as one number (`WorldRef::predict`).
    pub fn predict(&self, radius: f64, segment: &Segment) -> f64 {
        self.view().predict(radius, segment)
    }

    /// The event in the geometry alone (`WorldRef::geometry`).
    pub fn geometry(&self, radius: f64, segment: &Segment) -> Option<Outcome> {
        self.view().geometry(radius, segment)
    }

    /// The ball cast against every solid with parry alone (the reference of the closed forms).
    pub fn contact_parry(&self, radius: f64, s: &Segment) -> Option<f64> {
        self.view().contact_parry(radius, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use seqasub_lang::tree::Guard;

    /// The closed form of a pressed ball's release from a box top against bisection on the
    /// distance to the rectangle (the definition: contact while the centre is within `reach` of
    /// the top's outline), over paths from inside in every direction, corners included.
    #[test]
    fn the_rounded_rectangle_exit_is_where_the_centre_gets_reach_away_from_the_outline() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..20_000 {
            let half: [f64; 3] = [rng.random_range(0.05..0.8), rng.random_range(0.05..0.8), 0.02];
            let reach = if rng.random::<f64>() < 0.1 {
                0.0
            } else {
                rng.random_range(0.0..0.02)
            };
            let o: [f64; 3] = [
                rng.random_range(-half[0]..half[0]),
                rng.random_range(-half[1]..half[1]),
                0.0,
            ];
            // Now and then exactly towards a corner, or along an axis.
            let heading: f64 = match rng.random_range(0..10) {
                0 => (half[1] - o[1]).atan2(half[0] - o[0]),
                1 => std::f64::consts::FRAC_PI_2 * f64::from(rng.random_range(0..4)),
                _ => rng.random_range(0.0..std::f64::consts::TAU),
            };
            let d = [heading.cos(), heading.sin(), 0.0];
            let within = |t: f64| {
                let ex = ((o[0] + t * d[0]).abs() - half[0]).max(0.0);
                let ey = ((o[1] + t * d[1]).abs() - half[1]).max(0.0);
                (ex * ex + ey * ey).sqrt() <= reach
            };
            let (mut lo, mut hi) = (0.0, 4.0);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if within(mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let exit = exit_rounded_rectangle(&half, reach, &o, &d);
            assert!(
                (exit - lo).abs() < 1e-9,
                "half {half:?} reach {reach} from {o:?} heading {heading}: {exit} against {lo}"
            );
        }
    }

    fn table(z: f64, yaw: f64) -> World {
        World {
            solids: vec![Solid::cuboid([0.0, 0.0, z - 0.02], [0.4, 0.6, 0.02], [0.0, 0.0, yaw])],
            floor: Some(0.0),
            shift: Shift::default(),
        }
    }

    fn distance(w: &World, s: &Segment) -> Option<f64> {
        w.observe(0.01, s).map(|e| e.distance)
    }

    #[test]
    fn downward_contact_on_a_table_top() {
        let w = table(0.7, 0.0);
        let s = Segment {
            start: point([0.1, 0.0, 1.2]),
            direction: -Vector::z(),
            max_length: 1.2,
            guard: Guard::Contact,
        };
        let d = distance(&w, &s).expect("hits");
        assert!((d - 0.49).abs() < 1e-6, "{d}");
    }

    #[test]
    fn downward_contact_beside_the_table_finds_the_floor() {
        let w = table(0.7, 0.0);
        let s = Segment {
            start: point([1.0, 0.0, 1.2]),
            direction: -Vector::z(),
            max_length: 1.5,
            guard: Guard::Contact,
        };
        assert!((distance(&w, &s).expect("floor") - 1.19).abs() < 1e-9);
        let short = Segment { max_length: 0.5, ..s };
        assert_eq!(w.observe(0.01, &short), None);
    }

    /// Solids standing in frames (`box part in tray`, a frame in a frame) are placed by the
    /// frames' poses composed as nalgebra composes isometries.
    #[test]
    fn a_solid_in_a_frame_has_the_pose_nalgebra_composes() {
        use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
        let tree = seqasub_lang::compile(include_str!("../../tests/data/ok/frames.hier")).expect("compiles");
        let deg = std::f64::consts::PI / 180.0;
        let iso = |t: [f64; 3], [r, p, y]: [f64; 3]| {
            Isometry3::from_parts(
                Translation3::new(t[0], t[1], t[2]),
                UnitQuaternion::from_euler_angles(r, p, y),
            )
        };
        for [x, u, t] in [[0.0, 0.0, 0.0], [0.013, -0.007, 0.3], [-0.02, 0.015, -1.2]] {
            let world = World::new(&tree, &[x, u, t]);
            let tray = iso([x, 0.0, 0.76], [5.0 * deg, -3.0 * deg, 10.0 * deg]);
            let corner = tray * iso([0.12, 0.08, 0.01], [0.0, 0.0, 45.0 * deg]);
            let expected = [
                tray * iso([0.0, 0.0, -0.005], [0.0; 3]),
                tray * iso([u, 0.0, 0.01], [0.0, 0.0, t]),
            ];
            assert_eq!(world.solids.len(), 3);
            for (solid, want) in world.solids.iter().zip(&expected) {
                let Solid::Box { frame, .. } = solid else {
                    panic!("a box, found {solid:?}");
                };
                let m = want.rotation.to_rotation_matrix();
                let (r, o) = (frame.rotation(), frame.origin());
                for i in 0..3 {
                    assert!(
                        (o[i] - want.translation.vector[i]).abs() < 1e-12,
                        "{o:?} against {want}"
                    );
                    for j in 0..3 {
                        assert!((r[i][j] - m[(i, j)]).abs() < 1e-12, "{r:?} against {m}");
                    }
                }
            }
            let Solid::Sphere { centre, .. } = &world.solids[2] else {
                panic!("a sphere");
            };
            let want = corner * Point3::new(0.0, 0.0, 0.01);
            assert!(
                (0..3).all(|i| (centre[i] - want[i]).abs() < 1e-12),
                "{centre:?} against {want}"
            );
        }
    }

    #[test]
    fn the_frame_is_nalgebras_roll_pitch_yaw() {
        for (roll, pitch, yaw) in [(0.3, -0.2, 1.1), (0.0, 0.0, -2.0), (1.4, 0.7, 0.0), (-3.0, 1.5, 2.5)] {
            let f = Frame::new([0.1, 0.2, 0.3], [roll, pitch, yaw]);
            let reference = Rotation3::from_euler_angles(roll, pitch, yaw);
            let r = f.rotation();
            for i in 0..3 {
                for j in 0..3 {
                    assert!((r[i][j] - reference[(i, j)]).abs() < 1e-12);
                }
            }
            let p = [0.3, -0.5, 0.9];
            let back = f.local_point(f.to_world(p));
            assert!((0..3).all(|k| (back[k] - p[k]).abs() < 1e-12));
        }
    }

    #[test]
    fn release_at_the_edge_of_an_axis_aligned_and_a_yawed_table() {
        let s = Segment {
            start: point([0.1, 0.0, 0.71]),
            direction: Vector::x(),
            max_length: 1.5,
            guard: Guard::Release,
        };
        assert!((distance(&table(0.7, 0.0), &s).expect("edge") - 0.3).abs() < 1e-9);
        // Rotated by 90 degrees, the half extent along x is 0.6.
        let yawed = table(0.7, std::f64::consts::FRAC_PI_2);
        assert!((distance(&yawed, &s).expect("edge") - 0.5).abs() < 1e-9);
        let off = Segment {
            start: point([2.0, 0.0, 0.71]),
            ..s
        };
        assert_eq!(distance(&table(0.7, 0.0), &off), Some(0.0));
    }

    #[test]
    fn a_slide_on_a_lower_box_is_blocked_by_the_upper_one() {
        // A 20 cm high upper box on a 1 m lower one; the ball (1 cm) slides on the lower top
        // towards the upper box's side at x = -0.1.
        let w = World {
            solids: vec![
                Solid::cuboid([0.0, 0.0, 0.5], [0.5, 0.5, 0.5], [0.0; 3]),
                Solid::cuboid([0.0, 0.0, 1.1], [0.1, 0.1, 0.1], [0.0; 3]),
            ],
            floor: Some(0.0),
            shift: Default::default(),
        };
        let s = Segment {
            start: point([-0.4, 0.0, 1.01]),
            direction: Vector::x(),
            max_length: 1.0,
            guard: Guard::Release,
        };
        let e = w.observe(0.01, &s).expect("blocked");
        assert!(e.blocked);
        assert!((e.distance - 0.29).abs() < 1e-6, "{e:?}");
        // Away from it, it releases at the lower box's edge.
        let away = Segment {
            direction: -Vector::x(),
            ..s
        };
        let e = w.observe(0.01, &away).expect("released");
        assert!(!e.blocked && (e.distance - 0.1).abs() < 1e-9, "{e:?}");
        // On the upper box, it releases at the upper box's edge, not the lower one's.
        let top = Segment {
            start: point([0.09, 0.0, 1.21]),
            ..s
        };
        let e = w.observe(0.01, &top).expect("released");
        assert!(!e.blocked && (e.distance - 0.01).abs() < 1e-9, "{e:?}");
    }

    #[test]
    fn a_slide_on_a_cylinder_top_releases_at_its_rim() {
        let w = World {
            solids: vec![Solid::Cylinder {
                frame: Frame::new([0.0, 0.0, 0.05], [0.0; 3]),
                radius: 0.04,
                half_height: 0.05,
            }],
            floor: Some(0.0),
            shift: Shift::default(),
        };
        let s = Segment {
            start: point([0.0, 0.0, 0.11]),
            direction: Vector::y(),
            max_length: 1.0,
            guard: Guard::Release,
        };
        let e = w.observe(0.01, &s).expect("released");
        assert!(!e.blocked && (e.distance - 0.04).abs() < 1e-9, "{e:?}");
    }

    #[test]
    fn outcomes_round_trip_through_one_number() {
        for e in [
            Outcome {
                distance: 0.25,
                blocked: true,
            },
            Outcome {
                distance: 0.0,
                blocked: false,
            },
        ] {
            assert!((travelled(e.value()).expect("an event") - e.distance).abs() < 1e-9);
        }
        assert_eq!(travelled(f64::INFINITY), None);
    }
}
