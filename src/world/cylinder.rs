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
