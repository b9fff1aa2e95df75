//! A capped cylinder: the ball's first contact in closed form on its side and caps (a touch on a
//! rim is left to parry, `Cast::Parry`).

use super::*;

/// Ball against capped cylinder in closed form: the centre's ray against the cylinder grown by the
/// radius (a taller, wider cylinder). Exact on the side and the caps; a touch on a rim is left to
/// parry.
#[inline]
pub(super) fn cast_cylinder(frame: &Frame, cr: f64, hh: f64, radius: f64, s: &Segment) -> Cast {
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

/// The radius of the sphere round a cylinder's centre that holds it.
#[inline]
pub(super) fn bounding_radius(radius: f64, half_height: f64) -> f64 {
    (radius * radius + half_height * half_height).sqrt()
}

/// Points round both rims, in the world.
pub(super) fn outline_points(frame: &Frame, radius: f64, half_height: f64) -> Vec<[f64; 3]> {
    (0..32)
        .flat_map(|k| {
            let (c, s) = ring(k);
            [-half_height, half_height].map(|z| frame.to_world([radius * c, radius * s, z]))
        })
        .collect()
}

/// The height of an upright cylinder's top at `(x, y)`, within `reach` of its rim.
#[inline]
pub(super) fn top_at(frame: &Frame, radius: f64, half_height: f64, x: f64, y: f64, reach: f64) -> Option<f64> {
    let (dx, dy) = (x - frame.origin[0], y - frame.origin[1]);
    let r = radius + reach;
    (dx * dx + dy * dy <= r * r).then_some(frame.origin[2] + half_height)
}

/// Where a slide leaves an upright cylinder's top, grown by `reach`.
#[inline]
pub(super) fn support_exit(frame: &Frame, radius: f64, x: f64, y: f64, dx: f64, dy: f64, reach: f64) -> f64 {
    exit_disc(x - frame.origin[0], y - frame.origin[1], dx, dy, radius + reach)
}
