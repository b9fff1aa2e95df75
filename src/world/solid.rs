//! One posed solid ([`Solid`]) and the queries every kind answers: its bounds and outline, where
//! a ball moving along a segment first touches it, the height of its upper surface under a point,
//! and where a slide on that surface leaves it. Each kind's closed forms live in a file of its own
//! (`cuboid.rs`, `cylinder.rs`, `sphere.rs`, `convex.rs`, `mesh.rs`); this file dispatches to them
//! and holds what they share (the bounding-sphere rejection, a disc's exit, the bisection on the
//! upper surface that serves tilted and curved solids, a 2-D hull for outlines).

use super::*;

/// How far past a hit parry reports the ball must overlap the solid for the hit to count
/// (`Solid::contact_parry_confirmed`): 10 um, a motion meeting a face at more than 1e-4 rad.
const CONFIRM: f64 = 1e-5;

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
    /// A capsule along its frame's z axis, centred on the frame's origin.
    Capsule {
        /// Its frame.
        frame: Frame,
        /// The radius of its side and ends.
        radius: f64,
        /// Half the distance between its ends' centres.
        half_length: f64,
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

/// A ball cast's answer from a closed form.
pub(super) enum Cast {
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
            } => (frame.origin, cylinder::bounding_radius(*radius, *half_height)),
            Solid::Capsule {
                frame,
                radius,
                half_length,
            } => (frame.origin, capsule::bounding_radius(*radius, *half_length)),
            Solid::Sphere { centre, radius } => (*centre, *radius),
            Solid::Convex { frame, bound, .. } => (frame.origin, *bound),
            Solid::Mesh { frame, mesh, scale } => (frame.origin, mesh.bound * scale),
        }
    }

    /// The solid's bounding box in the world: its lowest and highest corners.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        let aabb = match self {
            Solid::Sphere { centre, radius } => return sphere::aabb(*centre, *radius),
            Solid::Mesh { frame, mesh, scale } => return mesh::aabb(frame, mesh, *scale),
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
        let points: Vec<[f64; 3]> = match self {
            Solid::Sphere { centre, radius } => return sphere::outline_on(*centre, *radius, axes),
            Solid::Cylinder {
                frame,
                radius,
                half_height,
            } => cylinder::outline_points(frame, *radius, *half_height),
            Solid::Box { frame, half } => cuboid::outline_points(frame, half),
            Solid::Capsule {
                frame,
                radius,
                half_length,
            } => capsule::outline_points(frame, *radius, *half_length, axes),
            Solid::Convex { frame, hull, .. } => convex::outline_points(frame, hull),
            Solid::Mesh { frame, mesh, scale } => mesh::outline_points(frame, mesh, *scale),
        };
        convex_hull_2d(points.iter().map(|p| [p[axes[0]], p[axes[1]]]).collect())
    }

    /// The solid's pose for parry.
    pub(super) fn pose(&self) -> Pose {
        match self {
            Solid::Box { frame, .. }
            | Solid::Capsule { frame, .. }
            | Solid::Convex { frame, .. }
            | Solid::Mesh { frame, .. } => frame.pose(),
            // parry's cylinder has its axis along its local y: a quarter turn about x maps it to z.
            Solid::Cylinder { frame, .. } => {
                frame.pose() * UnitQuaternion::from_axis_angle(&Vector::x_axis(), std::f64::consts::FRAC_PI_2)
            }
            Solid::Sphere { centre, .. } => Pose::translation(centre[0], centre[1], centre[2]),
        }
    }

    /// `f` of the solid as a parry shape, in its `pose` (no copy of a hull).
    pub(super) fn with_parry<R>(&self, f: impl FnOnce(&dyn ParryShape) -> R) -> R {
        match self {
            Solid::Box { half, .. } => f(&Cuboid::new(Vector::new(half[0], half[1], half[2]))),
            Solid::Cylinder {
                radius, half_height, ..
            } => f(&Cylinder::new(*half_height, *radius)),
            Solid::Capsule {
                radius, half_length, ..
            } => f(&Capsule::new_z(*half_length, *radius)),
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
            Solid::Capsule {
                frame,
                radius: cr,
                half_length,
            } => capsule::cast(frame, *cr, *half_length, radius, s),
            Solid::Sphere { centre, radius: sr } => cast_sphere(*centre, *sr + radius, s),
            Solid::Convex { .. } => Cast::Parry,
            Solid::Mesh { frame, mesh, scale } => return mesh_cast(frame, mesh, *scale, radius, s),
        };
        match cast {
            Cast::Hit(t) => (t <= s.max_length).then_some(t),
            Cast::Miss => None,
            Cast::Parry => self.contact_parry_confirmed(radius, s),
        }
    }

    /// parry's cast with every hit confirmed. A ball gliding parallel to a face within parry's
    /// tolerance of it (about 1e-7 m: a slide's blocking cast runs that close over its support)
    /// may be reported touching it where it never does. A hit counts when the ball, `CONFIRM`
    /// farther along, would overlap the solid; otherwise the cast goes on from there, at most
    /// four times (then the last hit counts: a spurious stop rather than a missed contact).
    fn contact_parry_confirmed(&self, radius: f64, s: &Segment) -> Option<f64> {
        let mut from = 0.0;
        let mut last = None;
        for _ in 0..4 {
            let rest = Segment {
                start: s.start + s.direction * from,
                max_length: s.max_length - from,
                ..*s
            };
            let t = from + self.contact_parry(radius, &rest)?;
            let ahead = s.start + s.direction * (t + CONFIRM);
            if self.overlaps_ball([ahead.x, ahead.y, ahead.z], radius) {
                return Some(t);
            }
            last = Some(t);
            from = t + CONFIRM;
            if from > s.max_length {
                return None;
            }
        }
        last
    }

    /// Whether a ball of `radius` centred at `p` overlaps this solid (touching counts; a centre
    /// inside the solid does too). Closed forms for spheres, parry's point query for the rest; a
    /// mesh's inside is told by its faces' orientation (`mesh::overlaps`).
    pub fn overlaps_ball(&self, p: [f64; 3], radius: f64) -> bool {
        let (c, r) = self.bounding_sphere();
        let d = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
        if norm(d) > r + radius {
            return false;
        }
        let distance = match self {
            Solid::Sphere { radius: s, .. } => (norm(d) - s).max(0.0),
            Solid::Mesh { frame, mesh, scale } => return mesh::overlaps(frame, mesh, *scale, p, radius),
            _ => {
                let pose = self.pose();
                self.with_parry(|shape| shape.distance_to_point(&pose, &point(p), true))
            }
        };
        distance < radius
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
    pub(super) fn top_at(&self, x: f64, y: f64, reach: f64) -> Option<f64> {
        match self {
            Solid::Box { frame, half } if frame.upright => cuboid::top_at(frame, half, x, y, reach),
            Solid::Cylinder {
                frame,
                radius,
                half_height,
            } if frame.upright => cylinder::top_at(frame, *radius, *half_height, x, y, reach),
            Solid::Sphere { centre, radius } => sphere::top_at(*centre, *radius, x, y, reach),
            Solid::Mesh { frame, mesh, scale } => mesh::top_at(frame, mesh, *scale, self.aabb().1[2], x, y),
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
    /// path starts where it is at or above), looking no farther than `limit`. With a `grown`
    /// reach, the outline of that surface grown by it across the edge (a pressed ball's release,
    /// and the release offset): closed forms for flat tops and spheres; on other solids, where
    /// the ball's centre, sliding `grown.depth` above the support, gets farther than
    /// `hypot(reach, depth)` from the solid (the same point on a flat top's edge).
    pub(super) fn support_exit(&self, x: f64, y: f64, dx: f64, dy: f64, level: f64, grown: Grown, limit: f64) -> f64 {
        let reach = grown.reach;
        match self {
            Solid::Box { frame, half } if frame.upright => cuboid::support_exit(frame, half, x, y, dx, dy, reach),
            Solid::Cylinder { frame, radius, .. } if frame.upright => {
                cylinder::support_exit(frame, *radius, x, y, dx, dy, reach)
            }
            Solid::Sphere { centre, radius } => sphere::support_exit(*centre, *radius, x, y, dx, dy, level, reach),
            _ if reach > 0.0 => {
                let edge = self.support_exit(x, y, dx, dy, level, Grown::NONE, limit);
                if !edge.is_finite() {
                    return edge;
                }
                // Past the edge, the centre's distance to the solid grows (convex solids: it is
                // convex along the line); bisect for where it passes hypot(reach, depth).
                let z = grown.support + grown.depth;
                let touches = |t: f64| self.overlaps_ball([x + t * dx, y + t * dy, z], grown.reach.hypot(grown.depth));
                let speed = (dx * dx + dy * dy).sqrt().max(EPSILON);
                let (mut lo, mut step) = (edge, reach / speed);
                let mut hi = edge + step;
                let mut k = 0;
                while touches(hi) && k < 32 {
                    lo = hi;
                    step *= 2.0;
                    hi += step;
                    k += 1;
                }
                for _ in 0..48 {
                    if hi - lo <= 1e-9 {
                        break;
                    }
                    let mid = 0.5 * (lo + hi);
                    if touches(mid) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                hi.min(limit.max(edge))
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

/// How far a support's outline is grown for a release (`Solid::support_exit`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Grown {
    /// Across the edge (m).
    pub reach: f64,
    /// How high above the support the ball's centre slides (m).
    pub depth: f64,
    /// The support's height (m).
    pub support: f64,
}

impl Grown {
    /// Not grown.
    pub const NONE: Grown = Grown {
        reach: 0.0,
        depth: 0.0,
        support: 0.0,
    };
}

impl Solid {
    /// The highest point of the solid.
    pub fn top(&self) -> f64 {
        self.aabb().1[2]
    }
}

/// Whether the segment passes within `reach` of `centre` (a cheap rejection before a cast).
#[inline]
pub(super) fn segment_near_sphere(s: &Segment, centre: [f64; 3], reach: f64) -> bool {
    let o = [s.start.x - centre[0], s.start.y - centre[1], s.start.z - centre[2]];
    let d = [s.direction.x, s.direction.y, s.direction.z];
    let t = (-(o[0] * d[0] + o[1] * d[1] + o[2] * d[2])).min(s.max_length).max(0.0);
    let q = [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
    q[0] * q[0] + q[1] * q[1] + q[2] * q[2] <= reach * reach * (1.0 + 1e-9) + 1e-12
}

pub(super) fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// Where a path from `(x, y)` along `(dx, dy)` (relative to a disc's centre) leaves the disc.
#[inline]
pub(super) fn exit_disc(x: f64, y: f64, dx: f64, dy: f64, r: f64) -> f64 {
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
pub(super) fn convex_hull_2d(mut p: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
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

/// The `k`-th of 32 points round the unit circle: `(cos, sin)`, for round solids' outlines.
pub(super) fn ring(k: usize) -> (f64, f64) {
    let a = k as f64 * std::f64::consts::TAU / 32.0;
    (a.cos(), a.sin())
}
