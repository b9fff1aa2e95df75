//! The world of one particle (or of the truth): the tree's shapes evaluated at a parameter vector,
//! as parry shapes, and the observation a guarded motion would produce in it.
//!
//! `until contact`: the probe ball is cast along the segment against every box and the floor; the
//! observation is the distance travelled at first touch. `until release`: the probe slides on the top
//! face of the box under its start (the highest whose footprint contains the start), and the
//! observation is the distance at which its centre leaves that face's outline, in closed form (none if it stays on within the motion; yawed boxes
//! included). A probe that starts over no box has nothing to slide on and releases at once
//! (distance 0); one on the floor never releases. Motions blocked by other shapes while sliding are
//! not modelled.

use crate::math::{EPSILON, Point, Pose, Vector, point};
use crate::tree::{Guard, Shape, TaskTree, eval_vec};
use parry3d_f64::query::{Ray, RayCast, ShapeCastOptions, cast_shapes};
use parry3d_f64::shape::{Ball, Cuboid};

/// A box of the world, posed (boxes turn about the vertical only).
#[derive(Clone, Debug)]
pub struct WorldBox {
    /// Height of the top face.
    pub top: f64,
    /// The centre, the half extents, the yaw and its cosine and sine: 80 bytes, read for every
    /// particle and candidate (parry's pose and cuboid are made from them when needed).
    centre: [f64; 3],
    half: [f64; 3],
    yaw: f64,
    cos: f64,
    sin: f64,
}

impl WorldBox {
    pub fn new(centre: [f64; 3], half: [f64; 3], yaw: f64) -> WorldBox {
        let (sin, cos) = if yaw == 0.0 { (0.0, 1.0) } else { yaw.sin_cos() };
        WorldBox {
            top: centre[2] + half[2],
            centre,
            half,
            yaw,
            cos,
            sin,
        }
    }

    /// The box's pose, for parry.
    pub fn pose(&self) -> Pose {
        let translation = Vector::new(self.centre[0], self.centre[1], self.centre[2]);
        Pose::new(translation, Vector::z() * self.yaw)
    }

    /// The box as a parry shape, centred on its pose.
    pub fn cuboid(&self) -> Cuboid {
        Cuboid::new(Vector::new(self.half[0], self.half[1], self.half[2]))
    }

    pub fn half_extents(&self) -> [f64; 3] {
        self.half
    }

    /// A point given in the box's frame, in the world's.
    pub fn to_world(&self, p: [f64; 3]) -> [f64; 3] {
        [
            self.centre[0] + self.cos * p[0] - self.sin * p[1],
            self.centre[1] + self.sin * p[0] + self.cos * p[1],
            self.centre[2] + p[2],
        ]
    }

    /// A point in the box's frame.
    #[inline]
    fn local_point(&self, p: [f64; 3]) -> [f64; 3] {
        let (x, y) = (p[0] - self.centre[0], p[1] - self.centre[1]);
        [
            self.cos * x + self.sin * y,
            -self.sin * x + self.cos * y,
            p[2] - self.centre[2],
        ]
    }

    /// A direction in the box's frame.
    #[inline]
    fn local_vector(&self, d: [f64; 3]) -> [f64; 3] {
        [
            self.cos * d[0] + self.sin * d[1],
            -self.sin * d[0] + self.cos * d[1],
            d[2],
        ]
    }
}

#[derive(Clone, Debug, Default)]
pub struct World {
    pub boxes: Vec<WorldBox>,
    /// The floor's height, if the world has one (the highest if several).
    pub floor: Option<f64>,
}

/// A world's boxes and floor, borrowed: one particle's world in a `World` or a `WorldSet`.
#[derive(Clone, Copy, Debug)]
pub struct WorldRef<'w> {
    pub boxes: &'w [WorldBox],
    pub floor: Option<f64>,
}

impl WorldRef<'_> {
    /// The distance along the segment at which the guard fires, or `None` if the segment ends first.
    pub fn observe(&self, radius: f64, segment: &Segment) -> Option<f64> {
        match segment.guard {
            Guard::Contact => self.contact(radius, segment),
            Guard::Release => self.release(radius, segment),
        }
    }

    fn contact(&self, radius: f64, s: &Segment) -> Option<f64> {
        let mut best: Option<f64> = None;
        for b in self.boxes {
            let hit = match cast_ball_box_closed_form(b, radius, s) {
                Cast::Hit(t) => Some(t),
                Cast::Miss => None,
                Cast::EdgeOrCorner => cast_ball_box_parry(b, radius, s),
            };
            if let Some(t) = hit
                && best.is_none_or(|d| t < d)
            {
                best = Some(t);
            }
        }
        self.floor_contact(radius, s, best)
    }

    /// The ball cast against every box with parry alone (the reference of the closed form).
    pub fn contact_parry(&self, radius: f64, s: &Segment) -> Option<f64> {
        let mut best: Option<f64> = None;
        for b in self.boxes {
            if let Some(t) = cast_ball_box_parry(b, radius, s)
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

    fn release(&self, radius: f64, s: &Segment) -> Option<f64> {
        if let [b] = self.boxes {
            return self.release_one(b, radius, s);
        }
        let b = match self.support(radius, s) {
            Ok(b) => b,
            Err(unsupported) => return unsupported,
        };
        // Where the probe centre's horizontal path leaves the box's outline.
        let horizontal = Vector::new(s.direction.x, s.direction.y, 0.0);
        let speed = horizontal.norm();
        if speed <= EPSILON {
            return None;
        }
        let exit = exit_closed_form(b, &s.start, &horizontal)?;
        (exit < s.max_length).then_some(exit.max(0.0))
    }

    /// `release` in a world of one box, with as few unpredictable branches as the hot loop allows:
    /// whether the box supports the probe is a coin toss across particles. (Measured with `cargo
    /// bench --bench kernels -- predict`: 100 slides for 10 000 particles in 7.5 ms, 8.7 ms
    /// through the general path.)
    #[inline]
    fn release_one(&self, b: &WorldBox, radius: f64, s: &Segment) -> Option<f64> {
        let local = b.local_point([s.start.x, s.start.y, b.centre[2]]);
        let supported = (b.top <= s.start.z + radius) & (local[0].abs() <= b.half[0]) & (local[1].abs() <= b.half[1]);
        let exit = exit_local(b, &local, &b.local_vector([s.direction.x, s.direction.y, 0.0]));
        if supported {
            let moving = s.direction.x * s.direction.x + s.direction.y * s.direction.y > EPSILON * EPSILON;
            return (moving && exit < s.max_length).then_some(exit.max(0.0));
        }
        self.unsupported(radius, s)
    }

    /// The supporting box of a slide: the highest top whose footprint contains the start, at or
    /// below the probe; else what the slide observes without one (`unsupported`).
    fn support(&self, radius: f64, s: &Segment) -> Result<&WorldBox, Option<f64>> {
        self.boxes
            .iter()
            .filter(|b| b.top <= s.start.z + radius && footprint_contains(b, &s.start))
            .max_by(|a, b| a.top.total_cmp(&b.top))
            .ok_or_else(|| self.unsupported(radius, s))
    }

    /// A slide over no box: on the floor it slides forever; over nothing it releases at once.
    fn unsupported(&self, radius: f64, s: &Segment) -> Option<f64> {
        match self.floor {
            Some(h) if (s.start.z - radius - h).abs() <= 1e-3 => None,
            _ => Some(0.0),
        }
    }

    /// `release` with parry's ray cast for the exit (the reference of the closed form).
    pub fn release_parry(&self, radius: f64, s: &Segment) -> Option<f64> {
        let b = match self.support(radius, s) {
            Ok(b) => b,
            Err(unsupported) => return unsupported,
        };
        let horizontal = Vector::new(s.direction.x, s.direction.y, 0.0);
        if horizontal.norm() <= EPSILON {
            return None;
        }
        let origin = point([s.start.x, s.start.y, b.centre[2]]);
        let ray = Ray::new(origin, horizontal);
        // From inside a hollow cuboid parry clamps an exit beyond the limit to the limit itself.
        let exit = b.cuboid().cast_ray(&b.pose(), &ray, s.max_length, false)?;
        (exit < s.max_length).then_some(exit.max(0.0))
    }
}

/// The worlds of many particles in one contiguous allocation, for the prediction loops (one pass
/// over memory per candidate, no pointer to chase per particle).
#[derive(Clone, Debug, Default)]
pub struct WorldSet {
    boxes: Vec<WorldBox>,
    /// Particle `i`'s boxes are `boxes[starts[i]..starts[i + 1]]`.
    starts: Vec<usize>,
    floors: Vec<Option<f64>>,
}

impl WorldSet {
    /// The worlds of `n` parameter vectors, `params(i)` the `i`-th.
    pub fn new<'p>(tree: &TaskTree, n: usize, params: impl Fn(usize) -> &'p [f64]) -> WorldSet {
        let mut set = WorldSet {
            boxes: Vec::with_capacity(n),
            starts: Vec::with_capacity(n + 1),
            floors: Vec::with_capacity(n),
        };
        let mut scratch = World::default();
        set.starts.push(0);
        for i in 0..n {
            scratch.rebuild(tree, params(i));
            set.boxes.extend_from_slice(&scratch.boxes);
            set.starts.push(set.boxes.len());
            set.floors.push(scratch.floor);
        }
        set
    }

    /// How many worlds.
    pub fn len(&self) -> usize {
        self.floors.len()
    }

    /// Particle `i`'s world.
    #[inline]
    pub fn get(&self, i: usize) -> WorldRef<'_> {
        WorldRef {
            boxes: &self.boxes[self.starts[i]..self.starts[i + 1]],
            floor: self.floors[i],
        }
    }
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
    /// finite for this vector are left out (the particle's world has no such box).
    pub fn new(tree: &TaskTree, params: &[f64]) -> World {
        let mut world = World::default();
        world.rebuild(tree, params);
        world
    }

    /// `World::new` in place, reusing this world's storage (the Metropolis moves build one world
    /// per proposal).
    pub fn rebuild(&mut self, tree: &TaskTree, params: &[f64]) {
        let world = self;
        world.boxes.clear();
        world.floor = None;
        for shape in &tree.shapes {
            match shape {
                Shape::Box { center, size, yaw, .. } => {
                    let c = eval_vec(center, params);
                    let s = eval_vec(size, params);
                    let yaw = yaw.eval(params);
                    let finite = c.iter().chain(&s).all(|v| v.is_finite()) && yaw.is_finite();
                    if !finite || s.iter().any(|v| *v <= 0.0) {
                        continue;
                    }
                    world
                        .boxes
                        .push(WorldBox::new(c, [s[0] / 2.0, s[1] / 2.0, s[2] / 2.0], yaw));
                }
                Shape::Floor { height, .. } => {
                    let h = height.eval(params);
                    if h.is_finite() {
                        world.floor = Some(world.floor.map_or(h, |f: f64| f.max(h)));
                    }
                }
            }
        }
    }

    /// This world as a view (what observations are computed on).
    pub fn view(&self) -> WorldRef<'_> {
        WorldRef {
            boxes: &self.boxes,
            floor: self.floor,
        }
    }

    /// The distance along the segment at which the guard fires, or `None` if the segment ends first.
    pub fn observe(&self, radius: f64, segment: &Segment) -> Option<f64> {
        self.view().observe(radius, segment)
    }

    /// The ball cast against every box with parry alone (the reference of the closed form).
    pub fn contact_parry(&self, radius: f64, s: &Segment) -> Option<f64> {
        self.view().contact_parry(radius, s)
    }

    /// `release` with parry's ray cast for the exit (the reference of the closed form).
    pub fn release_parry(&self, radius: f64, s: &Segment) -> Option<f64> {
        self.view().release_parry(radius, s)
    }
}

/// Where a horizontal motion from a point inside a box's outline leaves it: the first of the
/// outline's sides its path crosses, in the box's frame (`t` in units of the motion, whose
/// horizontal part is `horizontal`).
fn exit_closed_form(b: &WorldBox, start: &Point, horizontal: &Vector) -> Option<f64> {
    let origin = b.local_point([start.x, start.y, b.centre[2]]);
    let d = b.local_vector([horizontal.x, horizontal.y, 0.0]);
    let exit = exit_local(b, &origin, &d);
    exit.is_finite().then_some(exit)
}

/// The exit of a horizontal motion, in the box's frame: the first outline side its path crosses
/// from `origin` along `d` (infinite when `d` has no horizontal part).
#[inline]
fn exit_local(b: &WorldBox, origin: &[f64; 3], d: &[f64; 3]) -> f64 {
    let mut exit = f64::INFINITY;
    for a in 0..2 {
        let side = if d[a] > 0.0 { b.half[a] } else { -b.half[a] };
        let t = (side - origin[a]) / d[a];
        exit = if d[a].abs() > 1e-15 { exit.min(t) } else { exit };
    }
    exit
}

enum Cast {
    Hit(f64),
    Miss,
    /// The first touch is on an edge or a corner: the closed form leaves those to parry.
    EdgeOrCorner,
}

/// Ball against box by parry's shape cast.
fn cast_ball_box_parry(b: &WorldBox, radius: f64, s: &Segment) -> Option<f64> {
    let (pose, cuboid) = (b.pose(), b.cuboid());
    let ball = Ball::new(radius);
    let ball_pose = Pose::translation(s.start.x, s.start.y, s.start.z);
    let options = ShapeCastOptions::with_max_time_of_impact(s.max_length);
    match cast_shapes(
        &ball_pose,
        &s.direction,
        &ball,
        &pose,
        &Vector::zeros(),
        &cuboid,
        options,
    ) {
        Ok(Some(hit)) => Some(hit.time_of_impact.max(0.0)),
        _ => None,
    }
}

/// Ball against box in closed form: the ray of the ball's centre against the box grown by the
/// radius. Exact when the first touch is on a face (the common case: a probe coming down on a table);
/// an edge or corner touch is reported as such, for parry to resolve.
fn cast_ball_box_closed_form(b: &WorldBox, radius: f64, s: &Segment) -> Cast {
    let o = b.local_point([s.start.x, s.start.y, s.start.z]);
    let d = b.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    let h = b.half;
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
        Cast::Hit(enter)
    } else {
        Cast::EdgeOrCorner
    }
}

/// Whether the point's horizontal projection lies inside the box's yawed outline.
fn footprint_contains(b: &WorldBox, p: &Point) -> bool {
    let local = b.local_point([p.x, p.y, b.centre[2]]);
    local[0].abs() <= b.half[0] && local[1].abs() <= b.half[1]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::Guard;

    fn table(z: f64, yaw: f64) -> World {
        World {
            boxes: vec![WorldBox::new([0.0, 0.0, z - 0.02], [0.4, 0.6, 0.02], yaw)],
            floor: Some(0.0),
        }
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
        let d = w.observe(0.01, &s).expect("hits");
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
        assert!((w.observe(0.01, &s).expect("floor") - 1.19).abs() < 1e-9);
        let short = Segment { max_length: 0.5, ..s };
        assert_eq!(w.observe(0.01, &short), None);
    }

    #[test]
    fn closed_form_release_matches_parry() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for _ in 0..2000 {
            let w = table(rng.random_range(0.3..1.0), rng.random_range(-3.2..3.2));
            let heading: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let s = Segment {
                start: point([
                    rng.random_range(-0.7..0.7),
                    rng.random_range(-0.7..0.7),
                    w.boxes[0].top + 0.01,
                ]),
                direction: Vector::new(heading.cos(), heading.sin(), 0.0),
                max_length: rng.random_range(0.05..1.5),
                guard: Guard::Release,
            };
            let (fast, slow) = (w.observe(0.01, &s), w.release_parry(0.01, &s));
            match (fast, slow) {
                (Some(a), Some(b)) => assert!((a - b).abs() < 1e-9, "{a} vs {b}"),
                (a, b) => assert_eq!(a, b, "{s:?} {:?}", w.boxes[0]),
            }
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
        assert!((table(0.7, 0.0).observe(0.01, &s).expect("edge") - 0.3).abs() < 1e-9);
        // Rotated by 90 degrees, the half extent along x is 0.6.
        let yawed = table(0.7, std::f64::consts::FRAC_PI_2);
        assert!((yawed.observe(0.01, &s).expect("edge") - 0.5).abs() < 1e-9);
        let off = Segment {
            start: point([2.0, 0.0, 0.71]),
            ..s
        };
        assert_eq!(table(0.7, 0.0).observe(0.01, &off), Some(0.0));
    }
}
