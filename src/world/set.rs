//! Many particles' worlds in one allocation ([`WorldSet`]) for the prediction loops, the geometry
//! every world of a tree shares ([`Shared`]: hulls and meshes' hierarchies, built once), and the
//! columns of upright boxes whose slides are predicted with no branch on a world's numbers.

use super::*;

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
    pub(super) hulls: Vec<Option<(Arc<ConvexPolyhedron>, f64)>>,
    /// Each mesh shape's BVH (`None` for other shapes, or a mesh not loaded).
    pub(super) meshes: Vec<Option<Arc<ParryMesh>>>,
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

#[cfg(test)]
mod tests {
    use super::*;

    /// `WorldSet::predict_into` reads slides in worlds of one upright box from its columns: the
    /// same bits as each world's own `predict`, on the probe's table top, off it, resting on the
    /// floor, barely moving, and with the sensor's shifts (which take the general path).
    #[test]
    fn the_boxes_columns_predict_what_each_world_does() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut columns_used = 0;
        for (file, text) in [
            ("peg_in_hole", include_str!("../../hierarchies/peg_in_hole.hier")),
            ("yawed_box", include_str!("../../hierarchies/yawed_box.hier")),
            (
                "peg_in_hole_sensor",
                include_str!("../../hierarchies/peg_in_hole_sensor.hier"),
            ),
            ("hand_table", include_str!("../../hierarchies/hand_table.hier")),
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
