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

/// The sphere's bounding box: its lowest and highest corners.
pub(super) fn aabb(centre: [f64; 3], radius: f64) -> ([f64; 3], [f64; 3]) {
    (
        [centre[0] - radius, centre[1] - radius, centre[2] - radius],
        [centre[0] + radius, centre[1] + radius, centre[2] + radius],
    )
}

/// The sphere's outline on two world axes: a circle in their plane.
pub(super) fn outline_on(centre: [f64; 3], radius: f64, axes: [usize; 2]) -> Vec<[f64; 2]> {
    (0..32)
        .map(|k| {
            let (c, s) = ring(k);
            [centre[axes[0]] + radius * c, centre[axes[1]] + radius * s]
        })
        .collect()
}

/// The height of the sphere's upper surface at `(x, y)`; within `reach` of its outline, its top
/// edge there (a ball resting on it).
#[inline]
pub(super) fn top_at(centre: [f64; 3], radius: f64, x: f64, y: f64, reach: f64) -> Option<f64> {
    let (dx, dy) = (x - centre[0], y - centre[1]);
    let r = radius + reach;
    let q = radius * radius - dx * dx - dy * dy;
    (dx * dx + dy * dy <= r * r).then(|| centre[2] + q.max(0.0).sqrt())
}

/// Where a slide carried at `level` leaves the sphere: the circle it cuts at that height, grown by
/// `reach`.
#[inline]
pub(super) fn support_exit(
    centre: [f64; 3],
    radius: f64,
    x: f64,
    y: f64,
    dx: f64,
    dy: f64,
    level: f64,
    reach: f64,
) -> f64 {
    let h = (level - centre[2]).max(0.0);
    let r2 = radius * radius - h * h;
    if r2 < 0.0 {
        return 0.0;
    }
    exit_disc(x - centre[0], y - centre[1], dx, dy, r2.sqrt() + reach)
}
