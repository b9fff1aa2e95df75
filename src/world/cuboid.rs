//! A box: the ball's first contact in closed form (its faces pushed out by the ball's radius,
//! a cylinder round each edge and a sphere round each corner), and where a slide leaves its top:
//! the outline, or the outline rounded by a pressed ball's reach.

use super::*;

/// Ball against box in closed form: the ray of the ball's centre against the box grown by the
/// radius (a rounded box: its faces pushed out by the radius, a cylinder round each edge and a
/// sphere round each corner).
#[inline]
pub(super) fn cast_box(frame: &Frame, h: &[f64; 3], radius: f64, s: &Segment) -> Cast {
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
pub(super) fn rounded_edges_and_corners(h: &[f64; 3], r: f64, o: [f64; 3], d: [f64; 3]) -> Option<f64> {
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

/// Where a horizontal path from `o` along `d` (in the box's frame) leaves its outline.
#[inline]
pub(super) fn exit_rectangle(half: &[f64; 3], o: &[f64; 3], d: &[f64; 3]) -> f64 {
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
pub(super) fn exit_rounded_rectangle(half: &[f64; 3], reach: f64, o: &[f64; 3], d: &[f64; 3]) -> f64 {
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

/// The box's eight corners, in the world.
pub(super) fn outline_points(frame: &Frame, half: &[f64; 3]) -> Vec<[f64; 3]> {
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

/// The height of an upright box's top at `(x, y)`, within `reach` of its outline.
#[inline]
pub(super) fn top_at(frame: &Frame, half: &[f64; 3], x: f64, y: f64, reach: f64) -> Option<f64> {
    let l = frame.local_point([x, y, frame.origin[2]]);
    (l[0].abs() <= half[0] + reach && l[1].abs() <= half[1] + reach).then_some(frame.origin[2] + half[2])
}

/// Where a slide from `(x, y)` along `(dx, dy)` leaves an upright box's top, grown by `reach`.
#[inline]
pub(super) fn support_exit(frame: &Frame, half: &[f64; 3], x: f64, y: f64, dx: f64, dy: f64, reach: f64) -> f64 {
    let o = frame.local_point([x, y, frame.origin[2]]);
    let d = frame.local_vector([dx, dy, 0.0]);
    exit_rounded_rectangle(half, reach, &o, &d)
}
