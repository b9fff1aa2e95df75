//! A sphere: the ball's first contact in closed form (the centre's ray against the sphere of the
//! summed radii).

use super::*;

/// Ball against sphere: the centre's ray against the sphere of the summed radii.
#[inline]
pub(super) fn cast_sphere(c: [f64; 3], reach: f64, s: &Segment) -> Cast {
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
