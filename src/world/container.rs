//! Containers (`box bin { .. wall 3 mm }`, `cylinder mug { .. wall 3 mm }`): a solid open at its
//! top, its own +z face, made of solids the engine already touches exactly. A box container is
//! five boxes (a bottom and four walls); a cylinder container is a bottom disc (a cylinder) and a
//! side of `CYLINDER_WALL_SEGMENTS` flat segments (boxes) whose outer faces touch the circle of its
//! radius, so that its outer surface lies at most `1 / cos(pi / 24) - 1` (0.86 %) of the radius
//! outside the true cylinder's, and its inner surface as much inside the inner circle. A wall that
//! is not positive, or that would fill the solid (at least half a box's width or length, its
//! height; a cylinder's radius or height), leaves no container in that particle's world.

use super::*;
use seqasub_lang::tree::CYLINDER_WALL_SEGMENTS;

/// The part of a solid's frame at `offset` in it, turned by `yaw` about its z axis.
fn part(frame: &Frame, offset: [f64; 3], yaw: f64) -> Frame {
    frame.then(&Frame::new(offset, [0.0, 0.0, yaw]))
}

/// A box container's five boxes, in the box's frame of half extents `half`, walls `t` thick.
pub(super) fn box_parts(frame: &Frame, half: [f64; 3], t: f64) -> impl Iterator<Item = Solid> + use<> {
    let [hx, hy, hz] = half;
    let fits = t.is_finite() && t > 0.0 && t < hx && t < hy && t < 2.0 * hz;
    let h = t / 2.0;
    // The walls stand on the bottom, from `-hz + t` to the rim at `hz`.
    let wall_half = hz - h;
    let parts = [
        ([0.0, 0.0, -hz + h], [hx, hy, h]),
        ([-hx + h, 0.0, h], [h, hy, wall_half]),
        ([hx - h, 0.0, h], [h, hy, wall_half]),
        ([0.0, -hy + h, h], [hx - t, h, wall_half]),
        ([0.0, hy - h, h], [hx - t, h, wall_half]),
    ];
    let frame = *frame;
    parts
        .into_iter()
        .filter(move |_| fits)
        .map(move |(offset, half)| Solid::Box {
            frame: part(&frame, offset, 0.0),
            half,
        })
}

/// A cylinder container's bottom disc and side segments, in the cylinder's frame of radius `r`
/// and half height `hz`, walls `t` thick.
pub(super) fn cylinder_parts(frame: &Frame, r: f64, hz: f64, t: f64) -> impl Iterator<Item = Solid> + use<> {
    let fits = t.is_finite() && t > 0.0 && t < r && t < 2.0 * hz;
    let h = t / 2.0;
    let n = CYLINDER_WALL_SEGMENTS;
    let step = std::f64::consts::TAU / n as f64;
    // Each segment: `t` deep radially, as wide as the side of the regular n-gon around the
    // circle of radius `r`, standing on the bottom up to the rim.
    let width = r * (step / 2.0).tan();
    let frame = *frame;
    let bottom = std::iter::once(Solid::Cylinder {
        frame: part(&frame, [0.0, 0.0, -hz + h], 0.0),
        radius: r,
        half_height: h,
    });
    let side = (0..n).map(move |k| {
        let angle = k as f64 * step;
        let at = r - h;
        Solid::Box {
            frame: part(&frame, [at * angle.cos(), at * angle.sin(), h], angle),
            half: [h, width, hz - h],
        }
    });
    bottom.chain(side).filter(move |_| fits)
}

#[cfg(test)]
mod tests {
    use super::*;
    use seqasub_lang::tree::Guard;

    const SOURCE: &str = "
world {
  param x ~ normal(0 m, 1 cm)
  box bin { center [x, 0, 0.5 m]  size [20 cm, 10 cm, 8 cm]  wall 5 mm }
  cylinder cup { center [x + 50 cm, 0, 0.5 m]  radius 4 cm  height 10 cm  wall 3 mm  yaw 10 deg }
}
probe { ball 1 cm noise 1 mm home [0, 0, 1.3 m] }
root task T {
  localizes x
  actions 2 { start at [0, 0, 1 m]  move down until contact within 1 m }
  until budget 1
  goal reach [0, 0, 1 m]
}
";

    /// Where a ball of radius 1 cm moving from `start` along `direction` first touches.
    fn touch(world: &World, start: [f64; 3], direction: [f64; 3]) -> Option<f64> {
        let s = Segment {
            start: point(start),
            direction: Vector::new(direction[0], direction[1], direction[2]).normalize(),
            max_length: 1.0,
            guard: Guard::Contact,
        };
        world.observe(0.01, &s).map(|o| o.distance)
    }

    fn close(found: Option<f64>, expected: f64, tolerance: f64) {
        let d = found.expect("a contact");
        assert!(
            (d - expected).abs() <= tolerance,
            "touched after {d}, expected {expected}"
        );
    }

    /// Contacts with the containers' parts by the closed forms agree with parry's shape casts on
    /// the same poses, over random motions into, across and beside them.
    #[test]
    fn container_contacts_agree_with_parry() {
        use rand::{RngExt, SeedableRng};
        let tree = seqasub_lang::compile(SOURCE).expect("compiles");
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(36);
        let (mut hits, mut compared) = (0, 0);
        for _ in 0..3000 {
            let x = rng.random_range(-0.02..0.02);
            let world = World::new(&tree, &[x]);
            let centre = if rng.random::<bool>() {
                [x, 0.0, 0.5]
            } else {
                [x + 0.5, 0.0, 0.5]
            };
            let start = [
                centre[0] + rng.random_range(-0.2..0.2),
                centre[1] + rng.random_range(-0.15..0.15),
                centre[2] + rng.random_range(-0.02..0.2),
            ];
            let target = [
                centre[0] + rng.random_range(-0.12..0.12),
                centre[1] + rng.random_range(-0.08..0.08),
                centre[2] + rng.random_range(-0.06..0.06),
            ];
            let d = Vector::new(target[0] - start[0], target[1] - start[1], target[2] - start[2]);
            if d.norm() < 1e-3 {
                continue;
            }
            let s = Segment {
                start: point(start),
                direction: d.normalize(),
                max_length: 0.5,
                guard: Guard::Contact,
            };
            let (ours, parry) = (world.view().contact(0.01, &s), world.contact_parry(0.01, &s));
            compared += 1;
            match (ours, parry) {
                (Some(a), Some(b)) => {
                    hits += 1;
                    assert!(
                        (a - b).abs() < 1e-6,
                        "{start:?} towards {target:?}: {a} against parry's {b}"
                    );
                }
                (None, None) => {}
                other => panic!("{start:?} towards {target:?}: {other:?}"),
            }
        }
        assert!(hits > compared / 2, "{hits} of {compared} motions touched");
    }

    /// The containers' surfaces where their geometry puts them: the bottom inside, the rim, the
    /// inner and the outer faces of the walls (the cylinder's within its segments' 0.86 % of the
    /// radius), and nothing inside but the bottom.
    #[test]
    fn a_container_is_open_at_its_top_with_walls_and_a_bottom() {
        let tree = seqasub_lang::compile(SOURCE).expect("compiles");
        let x = 0.004;
        let world = World::new(&tree, &[x]);
        assert_eq!(world.solids.len(), 5 + 1 + CYLINDER_WALL_SEGMENTS);
        let (bottom, top) = (0.46, 0.54);
        // Down into the box: onto the bottom's top, 5 mm above the outside's bottom.
        close(
            touch(&world, [x + 0.03, 0.01, 1.0], [0.0, 0.0, -1.0]),
            1.0 - (bottom + 0.005 + 0.01),
            1e-9,
        );
        // Down onto the rim of the +x wall.
        close(
            touch(&world, [x + 0.0975, 0.0, 1.0], [0.0, 0.0, -1.0]),
            1.0 - (top + 0.01),
            1e-9,
        );
        // From inside towards +x at mid-height: the wall's inner face, 5 mm in.
        close(touch(&world, [x, 0.0, 0.5], [1.0, 0.0, 0.0]), 0.1 - 0.005 - 0.01, 1e-9);
        // From inside towards -y: the -y wall's inner face.
        close(
            touch(&world, [x, 0.0, 0.5], [0.0, -1.0, 0.0]),
            0.05 - 0.005 - 0.01,
            1e-9,
        );
        // From outside towards -x: the outer face.
        close(
            touch(&world, [x + 0.3, 0.0, 0.5], [-1.0, 0.0, 0.0]),
            0.3 - 0.1 - 0.01,
            1e-9,
        );
        // Just over the rim, across the open top: nothing.
        assert_eq!(touch(&world, [x, -0.2, 0.555], [0.0, 1.0, 0.0]), None);

        let c = [x + 0.5, 0.0, 0.5];
        let (r, t) = (0.04, 0.003);
        let slack = r * (1.0 / (std::f64::consts::PI / 24.0).cos() - 1.0);
        // Down into the cup: its bottom, 3 mm up.
        close(
            touch(&world, [c[0] + 0.01, 0.0, 1.0], [0.0, 0.0, -1.0]),
            1.0 - (0.45 + t + 0.01),
            1e-9,
        );
        // From its axis outwards in any direction: the inner surface, within the segments' slack.
        for k in 0..12 {
            let angle = k as f64 * 0.53;
            let d = touch(&world, c, [angle.cos(), angle.sin(), 0.0]);
            close(d, r - t - 0.01, slack);
        }
        // From outside towards the axis: the outer surface.
        for k in 0..12 {
            let angle = k as f64 * 0.53;
            let start = [c[0] + 0.2 * angle.cos(), 0.2 * angle.sin(), 0.5];
            close(
                touch(&world, start, [-angle.cos(), -angle.sin(), 0.0]),
                0.2 - r - 0.01,
                slack,
            );
        }
        // A wall as thick as the box is wide leaves no container in that world.
        let thick = seqasub_lang::compile(&SOURCE.replace("wall 5 mm", "wall 5 mm + x * 2")).expect("compiles");
        let thick_world = World::new(&thick, &[0.05]);
        assert_eq!(thick_world.solids.len(), 1 + CYLINDER_WALL_SEGMENTS);
    }
}
