//! The world of one particle (or of the truth): the tree's shapes evaluated at a parameter vector,
//! posed in full 6-DoF, and the observation a guarded motion would produce in it. The simulator
//! and the predictions call the same functions here, so they cannot disagree.
//!
//! `until contact`: the probe ball is cast along the segment against every solid and the floor;
//! the observation is the distance travelled at first touch. Boxes (faces, edges and corners),
//! cylinders and spheres have closed forms (a touch on a cylinder's rim is left to parry); convex
//! hulls use parry's shape cast;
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

use crate::math::{EPSILON, Point, Pose, Vector, point};
use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion};
use parry3d_f64::query::{Ray, RayCast, ShapeCastOptions, cast_shapes};
use parry3d_f64::shape::{Ball, ConvexPolyhedron, Cuboid, Cylinder, Shape as ParryShape, TriMesh};
use seqasub_lang::tree::{Guard, Shape, TaskTree, eval_vec};
use std::sync::Arc;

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

/// A solid's frame: where its own origin is, and the rotation from its axes to the world's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The rotation, row-major: `world = rot * local + origin`.
    rot: [[f64; 3]; 3],
    origin: [f64; 3],
    /// Roll and pitch are 0: the solid only yaws, its top faces stay horizontal.
    upright: bool,
}

impl Frame {
    /// The frame at `origin` turned by intrinsic z-y'-x'' angles `[roll, pitch, yaw]`:
    /// `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub fn new(origin: [f64; 3], [roll, pitch, yaw]: [f64; 3]) -> Frame {
        let (sy, cy) = if yaw == 0.0 { (0.0, 1.0) } else { yaw.sin_cos() };
        let (sp, cp) = if pitch == 0.0 { (0.0, 1.0) } else { pitch.sin_cos() };
        let (sr, cr) = if roll == 0.0 { (0.0, 1.0) } else { roll.sin_cos() };
        Frame {
            rot: [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ],
            origin,
            upright: roll == 0.0 && pitch == 0.0,
        }
    }

    /// The rotation matrix (world from local).
    pub fn rotation(&self) -> [[f64; 3]; 3] {
        self.rot
    }

    /// The frame's origin in the world.
    pub fn origin(&self) -> [f64; 3] {
        self.origin
    }

    /// The frame as a parry pose.
    pub fn pose(&self) -> Pose {
        let r = &self.rot;
        let m = Matrix3::new(
            r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
        );
        let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m));
        Pose::from_parts(
            Translation3::new(self.origin[0], self.origin[1], self.origin[2]),
            rotation,
        )
    }

    /// A point in the frame, in the world.
    #[inline]
    pub fn to_world(&self, p: [f64; 3]) -> [f64; 3] {
        let r = &self.rot;
        [
            self.origin[0] + r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2],
            self.origin[1] + r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2],
            self.origin[2] + r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2],
        ]
    }

    /// A world point in the frame.
    #[inline]
    fn local_point(&self, p: [f64; 3]) -> [f64; 3] {
        self.local_vector([p[0] - self.origin[0], p[1] - self.origin[1], p[2] - self.origin[2]])
    }

    /// A world direction in the frame.
    #[inline]
    fn local_vector(&self, d: [f64; 3]) -> [f64; 3] {
        let r = &self.rot;
        if self.upright {
            // A turn about the vertical only: (cos, sin) in the first column.
            let (c, s) = (r[0][0], r[1][0]);
            return [c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]];
        }
        [
            r[0][0] * d[0] + r[1][0] * d[1] + r[2][0] * d[2],
            r[0][1] * d[0] + r[1][1] * d[1] + r[2][1] * d[2],
            r[0][2] * d[0] + r[1][2] * d[1] + r[2][2] * d[2],
        ]
    }
}

/// One solid of a world, posed.
#[derive(Clone, Debug)]
pub enum Solid {
    /// A box with half extents along its frame's axes, centred on the frame's origin.
    Box {
        /// Its frame.
        frame: Frame,
        /// Half its extents.
        half: [f64; 3],
    },
    /// A capped cylinder along its frame's z axis, centred on the frame's origin.
    Cylinder {
        /// Its frame.
        frame: Frame,
        /// The radius.
        radius: f64,
        /// Half the height.
        half_height: f64,
    },
    /// A sphere.
    Sphere {
        /// The centre.
        centre: [f64; 3],
        /// The radius.
        radius: f64,
    },
    /// A convex hull, in its frame (shared by every particle whose hull is the same).
    Convex {
        /// Its frame.
        frame: Frame,
        /// The hull in the frame.
        hull: Arc<ConvexPolyhedron>,
        /// The largest distance of a hull point from the frame's origin.
        bound: f64,
    },
    /// A triangle mesh in its frame, scaled (its BVH shared by every particle).
    Mesh {
        /// Its frame.
        frame: Frame,
        /// The mesh in the file's coordinates.
        mesh: Arc<ParryMesh>,
        /// The file's unit in metres.
        scale: f64,
    },
}

/// A mesh as the engine queries it: parry's triangle mesh with its BVH, and the largest distance
/// of a vertex from the file's origin.
#[derive(Debug)]
pub struct ParryMesh {
    trimesh: TriMesh,
    /// The same triangles for the closed-form ball sweep (`sweep.rs`).
    sweep: crate::sweep::SweepMesh,
    bound: f64,
}

impl ParryMesh {
    /// The BVH of a loaded mesh, built once per mesh (`None` if parry refuses the triangles).
    pub fn of(data: &seqasub_lang::tree::MeshData) -> Option<Arc<ParryMesh>> {
        let built = data.derived(|d| {
            let vertices: Vec<Point> = d.vertices.iter().map(|v| point(*v)).collect();
            let bound = d.vertices.iter().map(|v| norm(*v)).fold(0.0, f64::max);
            let sweep = crate::sweep::SweepMesh::new(&d.vertices, &d.triangles);
            TriMesh::new(vertices, d.triangles.clone())
                .ok()
                .map(|trimesh| Arc::new(ParryMesh { trimesh, sweep, bound }))
        })?;
        (*built).clone()
    }

    /// The number of triangles.
    pub fn triangles(&self) -> usize {
        self.trimesh.indices().len()
    }

    /// parry's mesh, in the file's coordinates.
    pub fn trimesh(&self) -> &TriMesh {
        &self.trimesh
    }
}

/// A ball cast's answer from a closed form.
enum Cast {
    Hit(f64),
    Miss,
    /// The first touch is on a cylinder's rim: the closed form leaves it to parry.
    Parry,
}

impl Solid {
    /// A box centred at `centre` with half extents `half`, turned by `[roll, pitch, yaw]`.
    pub fn cuboid(centre: [f64; 3], half: [f64; 3], angles: [f64; 3]) -> Solid {
        Solid::Box {
            frame: Frame::new(centre, angles),
            half,
        }
    }

    /// A bounding sphere: its centre and radius.
    fn bounding_sphere(&self) -> ([f64; 3], f64) {
        match self {
            Solid::Box { frame, half } => (frame.origin, norm(*half)),
            Solid::Cylinder {
                frame,
                radius,
                half_height,
            } => (frame.origin, (radius * radius + half_height * half_height).sqrt()),
            Solid::Sphere { centre, radius } => (*centre, *radius),
            Solid::Convex { frame, bound, .. } => (frame.origin, *bound),
            Solid::Mesh { frame, mesh, scale } => (frame.origin, mesh.bound * scale),
        }
    }

    /// The solid's bounding box in the world: its lowest and highest corners.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        let aabb = match self {
            Solid::Sphere { centre, radius } => {
                return (
                    [centre[0] - radius, centre[1] - radius, centre[2] - radius],
                    [centre[0] + radius, centre[1] + radius, centre[2] + radius],
                );
            }
            Solid::Mesh { frame, mesh, scale } => {
                let local = mesh.trimesh.local_aabb();
                let (mut low, mut high) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
                for corner in local.vertices() {
                    let p = frame.to_world([corner.x * scale, corner.y * scale, corner.z * scale]);
                    for k in 0..3 {
                        low[k] = low[k].min(p[k]);
                        high[k] = high[k].max(p[k]);
                    }
                }
                return (low, high);
            }
            _ => self.with_parry(|shape| shape.compute_aabb(&self.pose())),
        };
        (
            [aabb.mins.x, aabb.mins.y, aabb.mins.z],
            [aabb.maxs.x, aabb.maxs.y, aabb.maxs.z],
        )
    }

    /// The solid's outline projected on two world axes (`[0, 1]`: from above; `[0, 2]`: from the
    /// side, along y), as a closed polygon: the convex hull of its projected points, so a concave
    /// mesh is drawn by its hull.
    pub fn outline_on(&self, axes: [usize; 2]) -> Vec<[f64; 2]> {
        let ring = |k: usize| {
            let a = k as f64 * std::f64::consts::TAU / 32.0;
            (a.cos(), a.sin())
        };
        let points: Vec<[f64; 3]> = match self {
            Solid::Sphere { centre, radius } => {
                // A circle in the plane of the two axes.
                return (0..32)
                    .map(|k| {
                        let (c, s) = ring(k);
                        [centre[axes[0]] + radius * c, centre[axes[1]] + radius * s]
                    })
                    .collect();
            }
            Solid::Cylinder {
                frame,
                radius,
                half_height,
            } => (0..32)
                .flat_map(|k| {
                    let (c, s) = ring(k);
                    [-half_height, *half_height].map(|z| frame.to_world([radius * c, radius * s, z]))
                })
                .collect(),
            Solid::Box { frame, half } => {
                let mut v = Vec::with_capacity(8);
                for sx in [-1.0, 1.0] {
                    for sy in [-1.0, 1.0] {
                        for sz in [-1.0, 1.0] {
                            v.push(frame.to_world([sx * half[0], sy * half[1], sz * half[2]]));
                        }
                    }
                }
                v
            }
            Solid::Convex { frame, hull, .. } => {
                hull.points().iter().map(|p| frame.to_world([p.x, p.y, p.z])).collect()
            }
            Solid::Mesh { frame, mesh, scale } => mesh
                .trimesh
                .vertices()
                .iter()
                .map(|p| frame.to_world([p.x * scale, p.y * scale, p.z * scale]))
                .collect(),
        };
        convex_hull_2d(points.iter().map(|p| [p[axes[0]], p[axes[1]]]).collect())
    }

    /// The solid's pose for parry.
    fn pose(&self) -> Pose {
        match self {
            Solid::Box { frame, .. } | Solid::Convex { frame, .. } | Solid::Mesh { frame, .. } => frame.pose(),
            // parry's cylinder has its axis along its local y: a quarter turn about x maps it to z.
            Solid::Cylinder { frame, .. } => {
                frame.pose() * UnitQuaternion::from_axis_angle(&Vector::x_axis(), std::f64::consts::FRAC_PI_2)
            }
            Solid::Sphere { centre, .. } => Pose::translation(centre[0], centre[1], centre[2]),
        }
    }

    /// `f` of the solid as a parry shape, in its `pose` (no copy of a hull).
    fn with_parry<R>(&self, f: impl FnOnce(&dyn ParryShape) -> R) -> R {
        match self {
            Solid::Box { half, .. } => f(&Cuboid::new(Vector::new(half[0], half[1], half[2]))),
            Solid::Cylinder {
                radius, half_height, ..
            } => f(&Cylinder::new(*half_height, *radius)),
            Solid::Sphere { radius, .. } => f(&Ball::new(*radius)),
            Solid::Convex { hull, .. } => f(&**hull),
            // Not reached: every query of a mesh has its own arm, in its frame and scale
            // (`mesh_cast`, `top_at`, `aabb`); this is the file's geometry, unscaled.
            Solid::Mesh { mesh, .. } => f(&mesh.trimesh),
        }
    }

    /// Where the ball of `radius` moving along `s` first touches this solid, if within the segment.
    #[inline]
    pub fn contact(&self, radius: f64, s: &Segment) -> Option<f64> {
        let (c, r) = self.bounding_sphere();
        if !segment_near_sphere(s, c, r + radius) {
            return None;
        }
        let cast = match self {
            Solid::Box { frame, half } => cast_box(frame, half, radius, s),
            Solid::Cylinder {
                frame,
                radius: cr,
                half_height,
            } => cast_cylinder(frame, *cr, *half_height, radius, s),
            Solid::Sphere { centre, radius: sr } => cast_sphere(*centre, *sr + radius, s),
            Solid::Convex { .. } => Cast::Parry,
            Solid::Mesh { frame, mesh, scale } => return mesh_cast(frame, mesh, *scale, radius, s),
        };
        match cast {
            Cast::Hit(t) => (t <= s.max_length).then_some(t),
            Cast::Miss => None,
            Cast::Parry => self.contact_parry(radius, s),
        }
    }

    /// The ball cast against this solid with parry alone (the reference of the closed forms).
    pub fn contact_parry(&self, radius: f64, s: &Segment) -> Option<f64> {
        if let Solid::Mesh { frame, mesh, scale } = self {
            return mesh_cast_parry(frame, mesh, *scale, radius, s);
        }
        let ball = Ball::new(radius);
        let ball_pose = Pose::translation(s.start.x, s.start.y, s.start.z);
        let options = ShapeCastOptions::with_max_time_of_impact(s.max_length);
        let pose = self.pose();
        self.with_parry(|shape| {
            match cast_shapes(&ball_pose, &s.direction, &ball, &pose, &Vector::zeros(), shape, options) {
                Ok(Some(hit)) => Some(hit.time_of_impact.max(0.0)),
                _ => None,
            }
        })
    }

    /// The height of the solid's upper surface on the vertical line through `(x, y)`, if the line
    /// meets the solid. A flat top (of an upright box or cylinder) or a sphere counts within
    /// `reach` of its outline too: a ball of that radius whose centre is there rests on its edge.
    fn top_at(&self, x: f64, y: f64, reach: f64) -> Option<f64> {
        match self {
            Solid::Box { frame, half } if frame.upright => {
                let l = frame.local_point([x, y, frame.origin[2]]);
                (l[0].abs() <= half[0] + reach && l[1].abs() <= half[1] + reach).then_some(frame.origin[2] + half[2])
            }
            Solid::Cylinder {
                frame,
                radius,
                half_height,
            } if frame.upright => {
                let (dx, dy) = (x - frame.origin[0], y - frame.origin[1]);
                let r = radius + reach;
                (dx * dx + dy * dy <= r * r).then_some(frame.origin[2] + half_height)
            }
            Solid::Sphere { centre, radius } => {
                let (dx, dy) = (x - centre[0], y - centre[1]);
                let r = radius + reach;
                let q = radius * radius - dx * dx - dy * dy;
                (dx * dx + dy * dy <= r * r).then(|| centre[2] + q.max(0.0).sqrt())
            }
            Solid::Mesh { frame, mesh, scale } => {
                let (_, high) = self.aabb();
                let origin = [x, y, high[2] + 1.0];
                let o = frame.local_point(origin);
                let d = frame.local_vector([0.0, 0.0, -1.0]);
                let ray = Ray::new(point(o.map(|v| v / scale)), Vector::new(d[0], d[1], d[2]));
                let t = mesh.trimesh.cast_local_ray(&ray, f64::MAX, false)?;
                Some(origin[2] - t * scale)
            }
            _ => {
                let (_, high) = self.aabb();
                let origin = point([x, y, high[2] + 1.0]);
                let ray = Ray::new(origin, -Vector::z());
                let pose = self.pose();
                let t = self.with_parry(|shape| shape.cast_ray(&pose, &ray, f64::MAX, true))?;
                Some(origin.z - t)
            }
        }
    }

    /// How far a path from `(x, y)` along the horizontal part `(dx, dy)` of a motion goes, in the
    /// motion's distance, before this solid's upper surface under it falls below `level` (the
    /// path starts where it is at or above), looking no farther than `limit`. With `reach`, the
    /// outline of that surface grown by `reach` across it (a pressed ball's release): exact for
    /// flat tops and spheres; on other solids `reach` is added along the motion, as if the edge
    /// were crossed square.
    fn support_exit(&self, x: f64, y: f64, dx: f64, dy: f64, level: f64, reach: f64, limit: f64) -> f64 {
        match self {
            Solid::Box { frame, half } if frame.upright => {
                let o = frame.local_point([x, y, frame.origin[2]]);
                let d = frame.local_vector([dx, dy, 0.0]);
                exit_rounded_rectangle(half, reach, &o, &d)
            }
            Solid::Cylinder { frame, radius, .. } if frame.upright => {
                exit_disc(x - frame.origin[0], y - frame.origin[1], dx, dy, *radius + reach)
            }
            Solid::Sphere { centre, radius } => {
                let h = (level - centre[2]).max(0.0);
                let r2 = radius * radius - h * h;
                if r2 < 0.0 {
                    return 0.0;
                }
                exit_disc(x - centre[0], y - centre[1], dx, dy, r2.sqrt() + reach)
            }
            _ if reach > 0.0 => {
                let speed = (dx * dx + dy * dy).sqrt();
                self.support_exit(x, y, dx, dy, level, 0.0, limit) + reach / speed.max(EPSILON)
            }
            _ => {
                // The upper surface of a convex solid is concave along a line: the part at or
                // above `level` is one interval, which the path leaves once. Bisection on it. A
                // mesh's may not be: it is first walked in steps of at most 2 mm (a gap narrower
                // than that may be stepped over), then bisected in the step where it ends.
                let above = |t: f64| self.top_at(x + t * dx, y + t * dy, 0.0).is_some_and(|z| z >= level);
                let (c, r) = self.bounding_sphere();
                let speed = (dx * dx + dy * dy).sqrt();
                let far = (((x - c[0]).powi(2) + (y - c[1]).powi(2)).sqrt() + r) / speed;
                let mut hi = far.min(limit);
                let mut lo = 0.0;
                if matches!(self, Solid::Mesh { .. }) {
                    let steps = ((hi * speed / 2e-3).ceil() as usize).clamp(1, 4096);
                    let step = hi / steps as f64;
                    match (1..=steps).map(|k| k as f64 * step).find(|&t| !above(t)) {
                        Some(t) => {
                            lo = t - step;
                            hi = t;
                        }
                        None => return if hi >= limit { f64::INFINITY } else { hi },
                    }
                } else if above(hi) {
                    return if hi >= limit { f64::INFINITY } else { hi };
                }
                while hi - lo > 1e-7 {
                    let mid = 0.5 * (lo + hi);
                    if above(mid) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                lo
            }
        }
    }
}

impl Solid {
    /// The highest point of the solid.
    pub fn top(&self) -> f64 {
        self.aabb().1[2]
    }
}

/// Ball against mesh: the segment and the ball moved into the mesh's frame and scaled to the
/// file's units, swept in closed form through the shared hierarchy (`sweep.rs`).
fn mesh_cast(frame: &Frame, mesh: &ParryMesh, scale: f64, radius: f64, s: &Segment) -> Option<f64> {
    let o = frame.local_point([s.start.x, s.start.y, s.start.z]).map(|v| v / scale);
    let d = frame.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    let t = mesh.sweep.cast(o, d, radius / scale, s.max_length / scale)?;
    Some(t * scale)
}

/// `mesh_cast` by parry's shape cast against its triangle mesh (the reference).
fn mesh_cast_parry(frame: &Frame, mesh: &ParryMesh, scale: f64, radius: f64, s: &Segment) -> Option<f64> {
    let o = frame.local_point([s.start.x, s.start.y, s.start.z]).map(|v| v / scale);
    let d = frame.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    let ball = Ball::new(radius / scale);
    let options = ShapeCastOptions::with_max_time_of_impact(s.max_length / scale);
    match cast_shapes(
        &Pose::translation(o[0], o[1], o[2]),
        &Vector::new(d[0], d[1], d[2]),
        &ball,
        &Pose::identity(),
        &Vector::zeros(),
        &mesh.trimesh,
        options,
    ) {
        Ok(Some(hit)) => Some((hit.time_of_impact * scale).max(0.0)),
        _ => None,
    }
}

/// Whether the segment passes within `reach` of `centre` (a cheap rejection before a cast).
#[inline]
fn segment_near_sphere(s: &Segment, centre: [f64; 3], reach: f64) -> bool {
    let o = [s.start.x - centre[0], s.start.y - centre[1], s.start.z - centre[2]];
    let d = [s.direction.x, s.direction.y, s.direction.z];
    let t = (-(o[0] * d[0] + o[1] * d[1] + o[2] * d[2])).min(s.max_length).max(0.0);
    let q = [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
    q[0] * q[0] + q[1] * q[1] + q[2] * q[2] <= reach * reach * (1.0 + 1e-9) + 1e-12
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// Ball against box in closed form: the ray of the ball's centre against the box grown by the
/// radius (a rounded box: its faces pushed out by the radius, a cylinder round each edge and a
/// sphere round each corner).
#[inline]
fn cast_box(frame: &Frame, h: &[f64; 3], radius: f64, s: &Segment) -> Cast {
    let o = frame.local_point([s.start.x, s.start.y, s.start.z]);
    let d = frame.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    // Already touching: the distance from the centre to the box is at most the radius.
    let outside = [
        (o[0].abs() - h[0]).max(0.0),
        (o[1].abs() - h[1]).max(0.0),
        (o[2].abs() - h[2]).max(0.0),
    ];
    if outside[0] * outside[0] + outside[1] * outside[1] + outside[2] * outside[2] <= radius * radius {
        return Cast::Hit(0.0);
    }
    let grown = [h[0] + radius, h[1] + radius, h[2] + radius];
    let (mut enter, mut exit) = (0.0f64, s.max_length);
    for a in 0..3 {
        if d[a].abs() < 1e-15 {
            if o[a].abs() > grown[a] {
                return Cast::Miss;
            }
        } else {
            let t1 = (-grown[a] - o[a]) / d[a];
            let t2 = (grown[a] - o[a]) / d[a];
            enter = enter.max(t1.min(t2));
            exit = exit.min(t1.max(t2));
        }
    }
    if enter > exit {
        return Cast::Miss;
    }
    let hit = [o[0] + enter * d[0], o[1] + enter * d[1], o[2] + enter * d[2]];
    let beyond = (0..3).filter(|&a| hit[a].abs() > h[a] + 1e-12).count();
    if beyond <= 1 {
        return Cast::Hit(enter);
    }
    // The grown box's corner region: inside it the rounded box's surface is its edge cylinders and
    // corner spheres, so the first touch is the first of those.
    match rounded_edges_and_corners(h, radius, o, d) {
        Some(t) => Cast::Hit(t),
        None => Cast::Miss,
    }
}

/// The first entry of the ray `o + t d` (`d` a unit vector, `o` outside) into the cylinders of
/// radius `r` round the box's twelve edges (within the edges' length) and the spheres round its
/// eight corners.
fn rounded_edges_and_corners(h: &[f64; 3], r: f64, o: [f64; 3], d: [f64; 3]) -> Option<f64> {
    let mut best: Option<f64> = None;
    let mut take = |t: f64| {
        if t >= 0.0 && best.is_none_or(|b| t < b) {
            best = Some(t);
        }
    };
    for along in 0..3 {
        let (a, b) = ((along + 1) % 3, (along + 2) % 3);
        let aa = d[a] * d[a] + d[b] * d[b];
        if aa < 1e-30 {
            // Parallel to these edges: it meets their ends' spheres first.
            continue;
        }
        for (sa, sb) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            let (pa, pb) = (o[a] - sa * h[a], o[b] - sb * h[b]);
            let bb = pa * d[a] + pb * d[b];
            let cc = pa * pa + pb * pb - r * r;
            let disc = bb * bb - aa * cc;
            if disc < 0.0 {
                continue;
            }
            let t = (-bb - disc.sqrt()) / aa;
            if (o[along] + t * d[along]).abs() <= h[along] {
                take(t);
            }
        }
    }
    for corner in 0..8 {
        let c = [0, 1, 2].map(|k| if corner >> k & 1 == 1 { h[k] } else { -h[k] });
        let m = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
        let bb = m[0] * d[0] + m[1] * d[1] + m[2] * d[2];
        let cc = m[0] * m[0] + m[1] * m[1] + m[2] * m[2] - r * r;
        let disc = bb * bb - cc;
        if disc >= 0.0 {
            take(-bb - disc.sqrt());
        }
    }
    best
}

/// Ball against capped cylinder in closed form: the centre's ray against the cylinder grown by the
/// radius (a taller, wider cylinder). Exact on the side and the caps; a touch on a rim is left to
/// parry.
#[inline]
fn cast_cylinder(frame: &Frame, cr: f64, hh: f64, radius: f64, s: &Segment) -> Cast {
    let o = frame.local_point([s.start.x, s.start.y, s.start.z]);
    let d = frame.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    let rho = (o[0] * o[0] + o[1] * o[1]).sqrt();
    let (radial, axial) = ((rho - cr).max(0.0), (o[2].abs() - hh).max(0.0));
    if radial * radial + axial * axial <= radius * radius {
        return Cast::Hit(0.0);
    }
    let (gr, gh) = (cr + radius, hh + radius);
    // Entry into the grown cylinder: the later of the side's and the slab's entries.
    let (mut enter, mut exit) = (0.0f64, s.max_length);
    let a = d[0] * d[0] + d[1] * d[1];
    if a < 1e-30 {
        if rho > gr {
            return Cast::Miss;
        }
    } else {
        let b = o[0] * d[0] + o[1] * d[1];
        let c = o[0] * o[0] + o[1] * o[1] - gr * gr;
        let disc = b * b - a * c;
        if disc < 0.0 {
            return Cast::Miss;
        }
        let root = disc.sqrt();
        enter = enter.max((-b - root) / a);
        exit = exit.min((-b + root) / a);
    }
    if d[2].abs() < 1e-15 {
        if o[2].abs() > gh {
            return Cast::Miss;
        }
    } else {
        let t1 = (-gh - o[2]) / d[2];
        let t2 = (gh - o[2]) / d[2];
        enter = enter.max(t1.min(t2));
        exit = exit.min(t1.max(t2));
    }
    if enter > exit {
        return Cast::Miss;
    }
    let hit = [o[0] + enter * d[0], o[1] + enter * d[1], o[2] + enter * d[2]];
    let on_side = hit[2].abs() <= hh + 1e-12;
    let on_cap = (hit[0] * hit[0] + hit[1] * hit[1]).sqrt() <= cr + 1e-12;
    if on_side || on_cap {
        Cast::Hit(enter)
    } else {
        Cast::Parry
    }
}

/// Ball against sphere: the centre's ray against the sphere of the summed radii.
#[inline]
fn cast_sphere(c: [f64; 3], reach: f64, s: &Segment) -> Cast {
    let o = [s.start.x - c[0], s.start.y - c[1], s.start.z - c[2]];
    let d = [s.direction.x, s.direction.y, s.direction.z];
    let cc = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - reach * reach;
    if cc <= 0.0 {
        return Cast::Hit(0.0);
    }
    let b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
    let disc = b * b - cc;
    if b >= 0.0 || disc < 0.0 {
        return Cast::Miss;
    }
    Cast::Hit(-b - disc.sqrt())
}

/// Where a horizontal path from `o` along `d` (in the box's frame) leaves its outline.
#[inline]
fn exit_rectangle(half: &[f64; 3], o: &[f64; 3], d: &[f64; 3]) -> f64 {
    let mut exit = f64::INFINITY;
    for a in 0..2 {
        let side = if d[a] > 0.0 { half[a] } else { -half[a] };
        let t = (side - o[a]) / d[a];
        exit = if d[a].abs() > 1e-15 { exit.min(t) } else { exit };
    }
    exit
}

/// Where a path from `o` along `d` (in a box's frame, from inside) leaves the box's top outline
/// grown by `reach`: a rectangle with its corners rounded to `reach` (the points within `reach`
/// of the rectangle). Past the grown rectangle's side, the exit is there; past one of its corner
/// squares, it is on that corner's arc.
#[inline]
fn exit_rounded_rectangle(half: &[f64; 3], reach: f64, o: &[f64; 3], d: &[f64; 3]) -> f64 {
    if reach <= 0.0 {
        return exit_rectangle(half, o, d);
    }
    let grown = [half[0] + reach, half[1] + reach, half[2]];
    let t = exit_rectangle(&grown, o, d);
    if !t.is_finite() {
        return t;
    }
    let p = [o[0] + t * d[0], o[1] + t * d[1]];
    if p[0].abs() <= half[0] || p[1].abs() <= half[1] {
        return t;
    }
    let corner = [half[0].copysign(p[0]), half[1].copysign(p[1])];
    let arc = exit_disc(o[0] - corner[0], o[1] - corner[1], d[0], d[1], reach);
    if arc > 0.0 { arc.min(t) } else { t }
}

/// Where a path from `(x, y)` along `(dx, dy)` (relative to a disc's centre) leaves the disc.
#[inline]
fn exit_disc(x: f64, y: f64, dx: f64, dy: f64, r: f64) -> f64 {
    let a = dx * dx + dy * dy;
    if a < 1e-30 {
        return f64::INFINITY;
    }
    let b = x * dx + y * dy;
    let c = x * x + y * y - r * r;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return 0.0;
    }
    ((-b + disc.sqrt()) / a).max(0.0)
}

/// The convex hull of 2-D points, counter-clockwise (Andrew's monotone chain).
fn convex_hull_2d(mut p: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let points: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in points {
            while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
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
    /// this much, `reach / cos(angle)` along a motion that crosses an edge at an angle.
    pub reach: f64,
    /// Added to a release's distance along the motion: the release offset.
    pub release: f64,
    /// Added to a contact's distance (a touch, or a slide blocked by a solid).
    pub contact: f64,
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
        } = self.shift;
        if self.shift.is_none() {
            return self.geometry(radius, segment);
        }
        // An event the sensor reports earlier than the geometry may lie past the motion's end:
        // look that much farther, then keep what the shifted event leaves within the motion.
        let early = release.min(contact).min(0.0);
        let longer = Segment {
            max_length: segment.max_length - early,
            ..*segment
        };
        let outcome = match longer.guard {
            Guard::Contact => self.geometry(radius, &longer)?,
            Guard::Release => self.slide(radius, reach, &longer)?,
        };
        let released = segment.guard == Guard::Release && !outcome.blocked;
        let distance = (outcome.distance + if released { release } else { contact }).max(0.0);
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
            Guard::Release => self.slide(radius, 0.0, segment),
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
    /// (pressed) ball still touches it.
    #[inline]
    fn slide(&self, radius: f64, reach: f64, s: &Segment) -> Option<Outcome> {
        if let [Solid::Box { frame, half }] = self.solids
            && frame.upright
            && s.direction.z == 0.0
        {
            return self.slide_on_one_box(frame, half, radius, reach, s);
        }
        self.slide_general(radius, reach, s)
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
        s: &Segment,
    ) -> Option<Outcome> {
        let l = frame.local_point([s.start.x, s.start.y, frame.origin[2]]);
        let top = frame.origin[2] + half[2];
        let supported =
            (top <= s.start.z + radius) & (l[0].abs() <= half[0] + radius) & (l[1].abs() <= half[1] + radius);
        if !supported {
            return self.slide_general(radius, reach, s);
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

    fn slide_general(&self, radius: f64, reach: f64, s: &Segment) -> Option<Outcome> {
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
            support.support_exit(s.start.x, s.start.y, dx, dy, level - SUPPORT_DROP, reach, s.max_length)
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

/// The worlds of many particles in one contiguous allocation, for the prediction loops (one pass
/// over memory per candidate, no pointer to chase per particle).
#[derive(Clone, Debug, Default)]
pub struct WorldSet {
    solids: Vec<Solid>,
    /// Particle `i`'s solids are `solids[starts[i]..starts[i + 1]]`.
    starts: Vec<usize>,
    floors: Vec<Option<f64>>,
    shifts: Vec<Shift>,
    /// When every world is one upright box, the boxes in columns (`UprightBoxes`).
    boxes: Option<UprightBoxes>,
}

/// Whether a slide without a support starts with the ball resting on a floor at `h` (its slide is
/// then a cast along the floor; otherwise it is released at once).
#[inline]
fn rests_on(h: f64, radius: f64, s: &Segment) -> bool {
    (s.start.z - radius - h).abs() <= 1e-3
}

/// Every world's one upright box in columns (structure of arrays): the paper's world, whose
/// slides `WorldSet::predict_into` takes in closed form from eight numbers a world, read in
/// sequence, instead of from its `Solid`. The arithmetic is `WorldRef::slide_on_one_box`'s, in
/// the same order, so the predictions are the same bits.
#[derive(Clone, Debug, Default)]
struct UprightBoxes {
    origin: [Vec<f64>; 3],
    /// The frame's turn about the vertical: `rot[0][0]` and `rot[1][0]`.
    cos: Vec<f64>,
    sin: Vec<f64>,
    half: [Vec<f64>; 3],
    /// `WorldSet::floors` as plain numbers, NaN for none (no branch on the option in the loop).
    floor: Vec<f64>,
    /// `WorldSet::shifts` as one flag: whether the sensor is shifted (the general path then).
    shifted: Vec<bool>,
}

impl UprightBoxes {
    fn of(set: &WorldSet) -> Option<UprightBoxes> {
        let mut b = UprightBoxes::default();
        for (i, w) in set.starts.windows(2).enumerate() {
            let [Solid::Box { frame, half }] = &set.solids[w[0]..w[1]] else {
                return None;
            };
            b.floor.push(set.floors[i].unwrap_or(f64::NAN));
            b.shifted.push(!set.shifts[i].is_none());
            if !frame.upright {
                return None;
            }
            for a in 0..3 {
                b.origin[a].push(frame.origin[a]);
                b.half[a].push(half[a]);
            }
            b.cos.push(frame.rot[0][0]);
            b.sin.push(frame.rot[1][0]);
        }
        Some(b)
    }

    /// `slide_on_one_box` without its sensor reach, of worlds `first..first + out.len()` into
    /// `out` (`Outcome::value`, `INFINITY` for none), in its arithmetic and order but with no
    /// branch on a world's numbers (the loop is vectorised): an unsupported slide is released at
    /// once (0).
    /// A world whose slide needs the general path (a shifted sensor, or a probe resting on its
    /// floor beside the box) gets NaN; returns whether there is one.
    fn slides(&self, first: usize, radius: f64, s: &Segment, moving: bool, out: &mut [f64]) -> bool {
        crate::dispatch::avx2_or_baseline!(
            self.slides_avx2(first, radius, s, moving, out),
            self.slides_in(first, radius, s, moving, out)
        )
    }

    /// `slides` compiled for AVX2: the same operations, four worlds to an instruction.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    fn slides_avx2(&self, first: usize, radius: f64, s: &Segment, moving: bool, out: &mut [f64]) -> bool {
        self.slides_in(first, radius, s, moving, out)
    }

    #[inline(always)]
    fn slides_in(&self, first: usize, radius: f64, s: &Segment, moving: bool, out: &mut [f64]) -> bool {
        let n = out.len();
        let range = first..first + n;
        let (ox, oy, oz) = (
            &self.origin[0][range.clone()],
            &self.origin[1][range.clone()],
            &self.origin[2][range.clone()],
        );
        let (hx, hy, hz) = (
            &self.half[0][range.clone()],
            &self.half[1][range.clone()],
            &self.half[2][range.clone()],
        );
        let (cos, sin) = (&self.cos[range.clone()], &self.sin[range.clone()]);
        let (floor, shifted) = (&self.floor[range.clone()], &self.shifted[range]);
        let (vx, vy) = (s.direction.x, s.direction.y);
        let ceiling = s.start.z + radius;
        let mut general = false;
        for j in 0..n {
            let (c, sn) = (cos[j], sin[j]);
            let d = [s.start.x - ox[j], s.start.y - oy[j]];
            let l = [c * d[0] + sn * d[1], -sn * d[0] + c * d[1]];
            let half = [hx[j], hy[j]];
            let top = oz[j] + hz[j];
            let supported = (top <= ceiling) & (l[0].abs() <= half[0] + radius) & (l[1].abs() <= half[1] + radius);
            let local = [c * vx + sn * vy, -sn * vx + c * vy];
            let exit = exit_rectangle(&[half[0], half[1], 0.0], &[l[0], l[1], 0.0], &[local[0], local[1], 0.0]);
            let on_top = if !moving {
                f64::INFINITY
            } else if exit < s.max_length {
                exit.max(0.0)
            } else {
                f64::INFINITY
            };
            let rests = rests_on(floor[j], radius, s);
            let special = shifted[j] | (!supported & rests);
            general |= special;
            out[j] = if special {
                f64::NAN
            } else if supported {
                on_top
            } else {
                0.0
            };
        }
        general
    }
}

impl WorldSet {
    /// The worlds of `n` parameter vectors, `params(i)` the `i`-th.
    pub fn new<'p>(tree: &TaskTree, n: usize, params: impl Fn(usize) -> &'p [f64]) -> WorldSet {
        let mut set = WorldSet {
            solids: Vec::with_capacity(n),
            starts: Vec::with_capacity(n + 1),
            floors: Vec::with_capacity(n),
            shifts: Vec::with_capacity(n),
            boxes: None,
        };
        let hulls = Shared::new(tree);
        let mut scratch = World::default();
        set.starts.push(0);
        for i in 0..n {
            scratch.rebuild_with(tree, params(i), &hulls);
            set.solids.extend_from_slice(&scratch.solids);
            set.starts.push(set.solids.len());
            set.floors.push(scratch.floor);
            set.shifts.push(scratch.shift);
        }
        set.boxes = UprightBoxes::of(&set);
        set
    }

    /// Every world's observation of the segment as one number (`WorldRef::predict`), in order.
    pub fn predict(&self, radius: f64, segment: &Segment) -> Vec<f64> {
        let mut out = vec![0.0; self.len()];
        self.predict_into(radius, segment, 0, &mut out);
        out
    }

    /// The observations of worlds `first..first + out.len()` (`WorldRef::predict`) into `out`.
    /// A horizontal slide in worlds of one upright box and no sensor shift is read from the
    /// boxes' columns (`UprightBoxes`); anything else from each world.
    pub fn predict_into(&self, radius: f64, segment: &Segment, first: usize, out: &mut [f64]) {
        let plain_slide = segment.guard == Guard::Release && segment.direction.z == 0.0;
        match &self.boxes {
            Some(boxes) if plain_slide => {
                // Whether the slide moves at all (`slide_on_one_box`'s test), once a segment.
                let (dx, dy) = (segment.direction.x, segment.direction.y);
                let moving = (dx * dx + dy * dy).sqrt() > EPSILON;
                // Not on the box (`slide_general` without a support): released at once, unless
                // the probe rests on the floor, whose slide is a cast; those, and worlds with a
                // shifted sensor, are marked NaN and observed one by one.
                if boxes.slides(first, radius, segment, moving, out) {
                    for (i, slot) in (first..).zip(out.iter_mut()) {
                        if slot.is_nan() {
                            *slot = self.get(i).predict(radius, segment);
                        }
                    }
                }
            }
            _ => {
                for (i, slot) in (first..).zip(out.iter_mut()) {
                    *slot = self.get(i).predict(radius, segment);
                }
            }
        }
    }

    /// How many worlds.
    pub fn len(&self) -> usize {
        self.floors.len()
    }

    /// Whether there are no worlds.
    pub fn is_empty(&self) -> bool {
        self.floors.is_empty()
    }

    /// Particle `i`'s world.
    #[inline]
    pub fn get(&self, i: usize) -> WorldRef<'_> {
        WorldRef {
            solids: &self.solids[self.starts[i]..self.starts[i + 1]],
            floor: self.floors[i],
            shift: self.shifts[i],
        }
    }
}

/// What every world of a tree shares, built once: the hulls of its convex shapes whose points are
/// known numbers (`None` for one whose points depend on the parameters) and its meshes' BVHs.
#[derive(Clone, Debug, Default)]
pub struct Shared {
    hulls: Vec<Option<(Arc<ConvexPolyhedron>, f64)>>,
    /// Each mesh shape's BVH (`None` for other shapes, or a mesh not loaded).
    meshes: Vec<Option<Arc<ParryMesh>>>,
}

impl Shared {
    /// The shared hulls and meshes of a tree.
    pub fn new(tree: &TaskTree) -> Shared {
        let meshes = tree
            .shapes
            .iter()
            .map(|shape| match shape {
                Shape::Mesh { file, .. } => file.mesh.as_deref().and_then(ParryMesh::of),
                _ => None,
            })
            .collect();
        let hulls = tree
            .shapes
            .iter()
            .map(|shape| match shape {
                Shape::Convex { points, .. } => {
                    let known: Option<Vec<[f64; 3]>> = points
                        .iter()
                        .map(|p| {
                            let v = eval_vec(p, &[]);
                            p.iter()
                                .all(|e| matches!(e, seqasub_lang::tree::Expr::Const(_)))
                                .then_some(v)
                        })
                        .collect();
                    known.and_then(|k| hull(&k))
                }
                _ => None,
            })
            .collect();
        Shared { hulls, meshes }
    }
}

/// The hull of points and its bound, or `None` if it has no volume.
fn hull(points: &[[f64; 3]]) -> Option<(Arc<ConvexPolyhedron>, f64)> {
    if points.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    let pts: Vec<Point> = points.iter().map(|p| point(*p)).collect();
    let hull = ConvexPolyhedron::from_convex_hull(&pts)?;
    let bound = points.iter().map(|p| norm(*p)).fold(0.0, f64::max);
    Some((Arc::new(hull), bound))
}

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
fn sample_stride(n: usize) -> Vec<usize> {
    (0..n).step_by(n.div_ceil(TRANSFER_SAMPLE).max(1)).collect()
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
        for (index, shape) in tree.shapes.iter().enumerate() {
            let solid = match shape {
                Shape::Floor { height, .. } => {
                    let h = height.eval(params);
                    if h.is_finite() {
                        world.floor = Some(world.floor.map_or(h, |f: f64| f.max(h)));
                    }
                    continue;
                }
                Shape::Box {
                    center, size, rotation, ..
                } => {
                    let (c, s, a) = (eval_vec(center, params), eval_vec(size, params), rotation.eval(params));
                    if !(finite(&c) && finite(&s) && finite(&a)) || s.iter().any(|v| *v <= 0.0) {
                        continue;
                    }
                    Solid::cuboid(c, [s[0] / 2.0, s[1] / 2.0, s[2] / 2.0], a)
                }
                Shape::Cylinder {
                    center,
                    radius,
                    height,
                    rotation,
                    ..
                } => {
                    let (c, a) = (eval_vec(center, params), rotation.eval(params));
                    let (r, h) = (radius.eval(params), height.eval(params));
                    if !(finite(&c) && finite(&a) && finite(&[r, h])) || r <= 0.0 || h <= 0.0 {
                        continue;
                    }
                    Solid::Cylinder {
                        frame: Frame::new(c, a),
                        radius: r,
                        half_height: h / 2.0,
                    }
                }
                Shape::Sphere { center, radius, .. } => {
                    let (c, r) = (eval_vec(center, params), radius.eval(params));
                    if !(finite(&c) && r.is_finite()) || r <= 0.0 {
                        continue;
                    }
                    Solid::Sphere { centre: c, radius: r }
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
                    Solid::Convex {
                        frame: Frame::new(c, a),
                        hull,
                        bound,
                    }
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
                    Solid::Mesh {
                        frame: Frame::new(c, a),
                        mesh,
                        scale: k,
                    }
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

    /// `WorldSet::predict_into` reads slides in worlds of one upright box from its columns: the
    /// same bits as each world's own `predict`, on the probe's table top, off it, resting on the
    /// floor, barely moving, and with the sensor's shifts (which take the general path).
    #[test]
    fn the_boxes_columns_predict_what_each_world_does() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut columns_used = 0;
        for (file, text) in [
            ("peg_in_hole", include_str!("../hierarchies/peg_in_hole.hier")),
            ("yawed_box", include_str!("../hierarchies/yawed_box.hier")),
            (
                "peg_in_hole_sensor",
                include_str!("../hierarchies/peg_in_hole_sensor.hier"),
            ),
            ("hand_table", include_str!("../hierarchies/hand_table.hier")),
        ] {
            let tree = seqasub_lang::compile(text).expect("it compiles");
            let belief = crate::belief::Belief::from_prior(&tree, 400, &mut rng);
            let worlds = WorldSet::new(&tree, belief.len(), |i| belief.particle(i));
            columns_used += usize::from(worlds.boxes.is_some());
            let radius = tree.probe.radius;
            for case in 0..60 {
                let top = World::new(&tree, belief.particle(0))
                    .solids
                    .first()
                    .map_or(0.7, |s| s.aabb().1[2]);
                let z = match case % 4 {
                    0 => top + radius,
                    1 => top + radius + 0.05,
                    2 => radius,
                    _ => top + radius + rng.random_range(-0.05..0.05),
                };
                let heading: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                let speed = if case % 15 == 0 { 1e-13 } else { 1.0 };
                let segment = Segment {
                    start: point([rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3), z]),
                    direction: Vector::new(speed * heading.cos(), speed * heading.sin(), 0.0),
                    max_length: rng.random_range(0.05..1.5),
                    guard: Guard::Release,
                };
                let mut fast = vec![0.0; worlds.len()];
                worlds.predict_into(radius, &segment, 0, &mut fast);
                // A block that starts inside the set reads the same worlds' columns.
                let mut block = vec![0.0; 50];
                worlds.predict_into(radius, &segment, 7, &mut block);
                let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
                assert!(
                    same(&block, &fast[7..57]),
                    "{file} case {case}: the block of worlds 7..57"
                );
                // The loop compiled for baseline x86-64 marks the same worlds and gives the
                // same bits as the one `slides` dispatches to (AVX2 where the CPU has it).
                if let Some(boxes) = &worlds.boxes {
                    let (dx, dy) = (segment.direction.x, segment.direction.y);
                    let moving = (dx * dx + dy * dy).sqrt() > EPSILON;
                    let (mut plain, mut dispatched) = (vec![0.0; worlds.len()], vec![0.0; worlds.len()]);
                    let general = boxes.slides_in(0, radius, &segment, moving, &mut plain);
                    assert_eq!(general, boxes.slides(0, radius, &segment, moving, &mut dispatched));
                    assert!(
                        same(&plain, &dispatched),
                        "{file} case {case}: slides_in against slides"
                    );
                }
                for (i, f) in fast.iter().enumerate() {
                    let each = worlds.get(i).predict(radius, &segment);
                    assert_eq!(
                        f.to_bits(),
                        each.to_bits(),
                        "{file} case {case} world {i}: {f} against {each}"
                    );
                }
            }
        }
        assert!(columns_used >= 2, "the columns were built for {columns_used} files");
    }
}
