//! A capsule: the points within its radius of a segment along its frame's z axis (a cylinder with
//! a hemisphere on each end). The ball's first contact is in closed form: the centre's ray against
//! the capsule grown by the ball's radius, which is a capsule again (its side a cylinder, its ends
//! spheres). Its upper surface and where a slide leaves it are the general path's (parry's ray
//! cast, bisection), like a tilted cylinder's.

use super::*;

/// The radius of the sphere round a capsule's centre that holds it.
#[inline]
pub(super) fn bounding_radius(radius: f64, half_length: f64) -> f64 {
    half_length + radius
}

/// Ball against capsule: the first entry of the centre's ray into the points within
/// `radius + ball` of the axis segment `z` in `[-half_length, half_length]` (local frame).
#[inline]
pub(super) fn cast(frame: &Frame, radius: f64, half_length: f64, ball: f64, s: &Segment) -> Cast {
    let o = frame.local_point([s.start.x, s.start.y, s.start.z]);
    let d = frame.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    let grown = radius + ball;
    // Already touching: the centre is within `grown` of the axis segment.
    let nearest = o[2].clamp(-half_length, half_length);
    if o[0] * o[0] + o[1] * o[1] + (o[2] - nearest).powi(2) <= grown * grown {
        return Cast::Hit(0.0);
    }
    let mut best: Option<f64> = None;
    let mut take = |t: f64| {
        if t >= 0.0 && best.is_none_or(|b| t < b) {
            best = Some(t);
        }
    };
    // The side: the infinite cylinder round the axis, where the entry lies between the ends.
    let a = d[0] * d[0] + d[1] * d[1];
    if a >= 1e-30 {
        let b = o[0] * d[0] + o[1] * d[1];
        let c = o[0] * o[0] + o[1] * o[1] - grown * grown;
        let disc = b * b - a * c;
        if disc >= 0.0 {
            let t = (-b - disc.sqrt()) / a;
            if (o[2] + t * d[2]).abs() <= half_length {
                take(t);
            }
        }
    }
    // The ends: the spheres round the two end points of the axis.
    for end in [-half_length, half_length] {
        let m = [o[0], o[1], o[2] - end];
        let b = m[0] * d[0] + m[1] * d[1] + m[2] * d[2];
        let c = m[0] * m[0] + m[1] * m[1] + m[2] * m[2] - grown * grown;
        let disc = b * b - c;
        if b < 0.0 && disc >= 0.0 {
            take(-b - disc.sqrt());
        }
    }
    match best {
        Some(t) => Cast::Hit(t),
        None => Cast::Miss,
    }
}

/// Points round both end spheres in the plane of two world axes: the capsule's outline there is
/// the hull of the two discs its ends project to.
pub(super) fn outline_points(frame: &Frame, radius: f64, half_length: f64, axes: [usize; 2]) -> Vec<[f64; 3]> {
    let mut points = Vec::with_capacity(64);
    for end in [-half_length, half_length] {
        let centre = frame.to_world([0.0, 0.0, end]);
        for k in 0..32 {
            let (c, s) = ring(k);
            let mut p = centre;
            p[axes[0]] += radius * c;
            p[axes[1]] += radius * s;
            points.push(p);
        }
    }
    points
}
