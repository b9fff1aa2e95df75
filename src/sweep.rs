//! A ball swept along a segment against a triangle mesh, in closed form: the ball's centre is a ray
//! against each triangle grown by the radius (its face offset both ways, three edge cylinders and
//! three vertex spheres), with the triangles in a bounding-volume hierarchy built once per mesh.
//! parry's shape cast (GJK on each triangle) answers the same question and is the reference in
//! `tests/geometry.rs`; every triangle swept alone is the reference of the hierarchy (the tests
//! below).
//!
//! The hierarchy is built top-down by binned surface-area splits. The traversal is front to back:
//! of a node's two children the one the ray enters first, and on a tie (the boxes of coplanar
//! faces, entered together) the one the ball's centre line crosses, else the one centred nearer it. Faces are
//! swept as they come; a triangle's edges and vertices wait until the faces have lowered the first
//! touch, behind which most of them then lie.
//!
//! A leaf's (at most four) triangles are also stored lane by lane (`Pack`): one branch-free pass
//! tests the cheap part of their face sweeps (and their boxes, for a ray that moves along every
//! axis), then each triangle's decision is taken, in order, from the pass's flags under the bound
//! as it then is. These are the same operations and decisions as each triangle swept alone
//! (`sweep_face`, kept as the tests' reference; they compare the two bit for bit), with the
//! traversal of a ray along every axis compiled for AVX2 too (`crate::dispatch`).

/// A triangle, with what the sweep needs precomputed.
#[derive(Clone, Copy, Debug)]
struct Tri {
    a: [f64; 3],
    b: [f64; 3],
    c: [f64; 3],
    /// The unit normal (zero for a triangle with no area, which is then `flat`).
    n: [f64; 3],
    flat: bool,
    /// Its bounding box, for a cheap rejection before the sweep.
    low: [f64; 3],
    high: [f64; 3],
    /// The edges from `a` and their products, for the test of a point in the face.
    ab: [f64; 3],
    ac: [f64; 3],
    gram: [f64; 3],
    det: f64,
}

/// A child of an inner node: another inner node (`count == 0`, the node `first`) or a leaf of
/// `count` triangles, the pack `first` (whose triangles are `tris[pack.first..pack.first + count]`).
#[derive(Clone, Copy, Debug)]
struct Child {
    first: u32,
    count: u32,
}

/// An inner node of the hierarchy: its two children and their boxes, axis by axis side by side, so
/// that one visit reads one node and tests both boxes together.
#[derive(Clone, Copy, Debug)]
struct Node {
    /// `bounds[k][0]` the children's low sides on axis `k`, `bounds[k][1]` their high sides.
    bounds: [[[f64; 2]; 2]; 3],
    child: [Child; 2],
}

/// The triangles of a leaf side by side, lane by lane (a leaf of fewer than `LEAF` repeats its
/// first triangle in the lanes it does not use), so that one pass tests all of them: their boxes
/// and the cheap part of their sweeps, with the same operations as one triangle's (`Ray::enter`,
/// `sweep_face`).
#[derive(Clone, Debug)]
struct Pack {
    /// The leaf's first triangle in `SweepMesh::tris`.
    first: usize,
    low: [[f64; LEAF]; 3],
    high: [[f64; LEAF]; 3],
    a: [[f64; LEAF]; 3],
    n: [[f64; LEAF]; 3],
    ab: [[f64; LEAF]; 3],
    ac: [[f64; LEAF]; 3],
    gram: [[f64; LEAF]; 3],
    det: [f64; LEAF],
    flat: [bool; LEAF],
}

/// What a pack's pass found for each lane, before the current bound is applied (`Lanes::face`).
struct Lanes {
    /// The entry into the triangle's grown box and the exit from it (not yet bounded by `best`).
    enter: [f64; LEAF],
    exit: [f64; LEAF],
    /// Farther than the radius from the plane (`far`), and then not moving towards it (`away`).
    far: [bool; LEAF],
    away: [bool; LEAF],
    /// Where the ray first comes within the radius of the plane (for a `far` lane).
    approach: [f64; LEAF],
    /// The ball starts within the radius of the plane (or the triangle has no area): its closest
    /// point is checked first.
    near_plane: [bool; LEAF],
    /// The ray meets the face offset by the radius at `time`, inside the triangle.
    hit: [bool; LEAF],
    time: [f64; LEAF],
}

/// The triangles of a mesh in a bounding-volume hierarchy.
#[derive(Clone, Debug)]
pub struct SweepMesh {
    tris: Vec<Tri>,
    /// One per leaf; a leaf child's `first` is its pack.
    packs: Vec<Pack>,
    nodes: Vec<Node>,
    /// The whole mesh's box, and the root (a leaf for a mesh of at most `LEAF` triangles).
    low: [f64; 3],
    high: [f64; 3],
    root: Child,
}

/// The most triangles in a leaf.
const LEAF: usize = 4;

/// The traversal's stack on the thread's stack: one entry per level at most (the tree is at most
/// `SAH_DEPTH` + log2(n / LEAF) + 1 deep); entries beyond these go to the heap.
const STACK: usize = 32;

/// The triangles whose edges and vertices wait for the faces; more are swept at once.
const WAIT: usize = 16;

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn add_scaled(a: [f64; 3], d: [f64; 3], t: f64) -> [f64; 3] {
    [a[0] + d[0] * t, a[1] + d[1] * t, a[2] + d[2] * t]
}

/// The smaller of two numbers that are never NaN (a plain compare, cheaper than `f64::min`).
#[inline(always)]
fn lesser(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

/// Where a ray meets the two sides `low` and `high` of a slab across one axis, from its origin
/// moved towards each side by the radius (`Ray::from_low`, `Ray::from_high`), with the
/// reciprocal `inv` of its direction there: of the two distances the lesser is where it enters
/// and the greater where it leaves (a ray moves towards the nearer side first).
#[inline(always)]
fn slab(low: f64, high: f64, from_low: f64, from_high: f64, inv: f64) -> (f64, f64) {
    let a = (low - from_low) * inv;
    let b = (high - from_high) * inv;
    (lesser(a, b), greater(a, b))
}

/// The larger of two numbers that are never NaN.
#[inline(always)]
fn greater(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// Where a child goes: its parent node and which of its two children it is.
type Slot = (usize, usize);

impl SweepMesh {
    /// The hierarchy of these triangles (indices into `vertices`, checked by the caller).
    pub fn new(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> SweepMesh {
        let tris: Vec<Tri> = triangles
            .iter()
            .map(|t| {
                let (a, b, c) = (
                    vertices[t[0] as usize],
                    vertices[t[1] as usize],
                    vertices[t[2] as usize],
                );
                let n = cross(sub(b, a), sub(c, a));
                let len = dot(n, n).sqrt();
                let n = if len > 0.0 { n.map(|v| v / len) } else { [0.0; 3] };
                let low = [0, 1, 2].map(|k| a[k].min(b[k]).min(c[k]));
                let high = [0, 1, 2].map(|k| a[k].max(b[k]).max(c[k]));
                let (ab, ac) = (sub(b, a), sub(c, a));
                let gram = [dot(ab, ab), dot(ab, ac), dot(ac, ac)];
                Tri {
                    a,
                    b,
                    c,
                    n,
                    flat: n == [0.0; 3],
                    low,
                    high,
                    ab,
                    ac,
                    gram,
                    det: gram[0] * gram[2] - gram[1] * gram[1],
                }
            })
            .collect();
        let mut order: Vec<u32> = (0..tris.len() as u32).collect();
        let (low, high) = bounds(&tris, &order);
        let mut nodes: Vec<Node> = Vec::new();
        let mut root = Child { first: 0, count: 0 };
        // Top-down with an explicit stack: (range of `order`, the parent's slot for it).
        let mut stack: Vec<(usize, usize, usize, Option<Slot>)> = vec![(0, order.len(), 0, None)];
        while let Some((start, end, depth, slot)) = stack.pop() {
            let (lo, hi) = bounds(&tris, &order[start..end]);
            let child = if end - start <= LEAF {
                Child {
                    first: start as u32,
                    count: (end - start) as u32,
                }
            } else {
                let mid = start + split(&tris, &mut order[start..end], lo, hi, depth);
                let index = nodes.len();
                nodes.push(Node {
                    bounds: [[[0.0; 2]; 2]; 3],
                    child: [Child { first: 0, count: 0 }; 2],
                });
                stack.push((mid, end, depth + 1, Some((index, 1))));
                stack.push((start, mid, depth + 1, Some((index, 0))));
                Child {
                    first: index as u32,
                    count: 0,
                }
            };
            match slot {
                Some((parent, side)) => {
                    let node = &mut nodes[parent];
                    for k in 0..3 {
                        node.bounds[k][0][side] = lo[k];
                        node.bounds[k][1][side] = hi[k];
                    }
                    node.child[side] = child;
                }
                None => root = child,
            }
        }
        // Leaves index `order`; store the triangles in that order so a leaf is a slice.
        let tris: Vec<Tri> = order.iter().map(|&i| tris[i as usize]).collect();
        // Each leaf's triangles packed, the leaf then naming its pack.
        let mut packs = Vec::new();
        let mut pack = |leaf: &mut Child| {
            if leaf.count > 0 {
                packs.push(Pack::of(&tris, leaf.first as usize, leaf.count as usize));
                leaf.first = (packs.len() - 1) as u32;
            }
        };
        pack(&mut root);
        for node in &mut nodes {
            for child in &mut node.child {
                pack(child);
            }
        }
        SweepMesh {
            tris,
            packs,
            nodes,
            low,
            high,
            root,
        }
    }

    /// The first distance along the unit `d` from `o`, at most `max`, at which a ball of `radius`
    /// touches a triangle (0 if it touches one at the start).
    pub fn cast(&self, o: [f64; 3], d: [f64; 3], radius: f64, max: f64) -> Option<f64> {
        self.cast_with::<STACK>(o, d, radius, max)
    }

    /// `cast` with `S` entries of stack before the heap (a parameter so that the tests reach the
    /// heap).
    fn cast_with<const S: usize>(&self, o: [f64; 3], d: [f64; 3], radius: f64, max: f64) -> Option<f64> {
        let ray = Ray::new(o, d, radius);
        if ray.any_parallel {
            self.traverse::<S, true>(&ray, radius, max)
        } else {
            crate::dispatch::avx2_or_baseline!(
                self.traverse_avx2::<S>(&ray, radius, max),
                self.traverse::<S, false>(&ray, radius, max)
            )
        }
    }

    /// `traverse` of a ray that moves along every axis, compiled for AVX2: the same operations,
    /// a pack's four lanes to an instruction.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    fn traverse_avx2<const S: usize>(&self, ray: &Ray, radius: f64, max: f64) -> Option<f64> {
        self.traverse::<S, false>(ray, radius, max)
    }

    /// `cast_with` for a ray whose box tests take the build `P` (see [`Ray`]).
    #[inline(always)]
    fn traverse<const S: usize, const P: bool>(&self, ray: &Ray, radius: f64, max: f64) -> Option<f64> {
        let (o, d) = (ray.o, ray.d);
        let mut best = max;
        let mut found = false;
        let mut stack = [(Child { first: 0, count: 0 }, 0.0f64); S];
        let mut top = 0usize;
        let mut spill = Vec::new();
        let mut wait = [(0usize, 0.0f64); WAIT];
        let mut waiting = 0usize;
        let mut next = ray
            .enter::<P>(self.low, self.high, best)
            .map(|enter| (self.root, enter));
        loop {
            let (child, enter) = match next.take() {
                Some(item) => item,
                None if !spill.is_empty() => match spill.pop() {
                    Some(item) => item,
                    None => break,
                },
                None if top > 0 => {
                    top -= 1;
                    stack[top]
                }
                None => break,
            };
            // Once a touch is found, a box the ray enters no earlier cannot hold an earlier one
            // (to within 1e-12 of the file's unit: neighbours in the plane of the touched
            // triangle enter at the touch itself).
            if enter > best || (found && enter >= best - 1e-12) {
                continue;
            }
            if child.count == 0 {
                let Some(node) = self.nodes.get(child.first as usize) else {
                    continue;
                };
                let [ta, tb] = ray.enter_both::<P>(node, best);
                // The nearer child next, the other on the stack, so that `best` prunes it.
                // On a tie (coplanar faces, whose boxes the ray enters together) the child more
                // likely to hold the touch (`nearer_first`).
                let (near, far) = if ta < tb || (ta == tb && ray.nearer_first::<P>(node)) {
                    ((node.child[0], ta), (node.child[1], tb))
                } else {
                    ((node.child[1], tb), (node.child[0], ta))
                };
                if far.1.is_finite() {
                    if top < S {
                        stack[top] = far;
                        top += 1;
                    } else {
                        spill.push(far);
                    }
                }
                if near.1.is_finite() {
                    next = Some(near);
                }
                continue;
            }
            let Some(pack) = self.packs.get(child.first as usize) else {
                continue;
            };
            let count = (child.count as usize).min(LEAF);
            let lanes = pack.lanes(ray, radius);
            for lane in 0..count {
                let index = pack.first + lane;
                let Some(tri) = self.tris.get(index) else {
                    continue;
                };
                // The box test under the bound as it now is: from the pass for a ray along every
                // axis, one triangle at a time for a ray parallel to an axis (see `Pack::lanes`).
                let enter = if P {
                    ray.enter::<P>(tri.low, tri.high, best)
                } else {
                    lanes.enters(lane, best)
                };
                let Some(enter) = enter else {
                    continue;
                };
                let before = if found { best - 1e-12 } else { best };
                match lanes.face(lane, tri, o, radius, enter, before) {
                    Face::Miss => {}
                    Face::Hit(t) => {
                        if t <= best {
                            best = t;
                            found = true;
                        }
                    }
                    // The edges and vertices later, once the faces have lowered `best`: most
                    // are then behind it.
                    Face::Boundary(lower) if waiting < WAIT => {
                        wait[waiting] = (index, lower);
                        waiting += 1;
                    }
                    Face::Boundary(_) => {
                        if let Some(t) = sweep_boundary(tri, o, d, radius)
                            && t <= best
                        {
                            best = t;
                            found = true;
                        }
                    }
                }
            }
        }
        for &(index, lower) in &wait[..waiting] {
            if lower > best || (found && lower >= best - 1e-12) {
                continue;
            }
            if let Some(tri) = self.tris.get(index)
                && let Some(t) = sweep_boundary(tri, o, d, radius)
                && t <= best
            {
                best = t;
                found = true;
            }
        }
        found.then_some(best)
    }
}

impl Pack {
    /// The `count` (1 to `LEAF`) triangles from `first`, the first repeated in the lanes left over.
    fn of(tris: &[Tri], first: usize, count: usize) -> Pack {
        let lane = |l: usize| &tris[first + if l < count { l } else { 0 }];
        let column = |f: &dyn Fn(&Tri) -> [f64; 3]| [0, 1, 2].map(|k| std::array::from_fn(|l| f(lane(l))[k]));
        Pack {
            first,
            low: column(&|t| t.low),
            high: column(&|t| t.high),
            a: column(&|t| t.a),
            n: column(&|t| t.n),
            ab: column(&|t| t.ab),
            ac: column(&|t| t.ac),
            gram: column(&|t| t.gram),
            det: std::array::from_fn(|l| lane(l).det),
            flat: std::array::from_fn(|l| lane(l).flat),
        }
    }

    /// The pass over the lanes: `Ray::enter` without the bound (for a ray along every axis), and
    /// `sweep_face`'s tests that depend on neither the bound nor the entry, lane by lane with the
    /// same operations (no branch: each test's outcome is kept as a flag). A ray parallel to an
    /// axis takes its box tests one triangle at a time instead (`Ray::enter::<true>`, whose early
    /// return rejects most triangles at a slab): the pass testing those slabs too made a repeated
    /// touch along -z 1.5 times slower (`touch_the_mesh_by_the_sweep`, 99 ns -> 150 ns).
    #[inline(always)]
    fn lanes(&self, ray: &Ray, r: f64) -> Lanes {
        let (o, d) = (ray.o, ray.d);
        let mut enter = [0.0f64; LEAF];
        let mut exit = [f64::INFINITY; LEAF];
        for k in 0..3 {
            for l in 0..LEAF {
                let (near, far) = slab(
                    self.low[k][l],
                    self.high[k][l],
                    ray.from_low[k],
                    ray.from_high[k],
                    ray.inv[k],
                );
                enter[l] = greater(enter[l], near);
                exit[l] = lesser(exit[l], far);
            }
        }
        let mut out = Lanes {
            enter,
            exit,
            far: [false; LEAF],
            away: [false; LEAF],
            approach: [0.0; LEAF],
            near_plane: [false; LEAF],
            hit: [false; LEAF],
            time: [0.0; LEAF],
        };
        for l in 0..LEAF {
            let col = |v: &[[f64; LEAF]; 3]| [v[0][l], v[1][l], v[2][l]];
            let (a, n, ab, ac) = (col(&self.a), col(&self.n), col(&self.ab), col(&self.ac));
            let [d00, d01, d11] = col(&self.gram);
            let (s0, dn) = (dot(sub(o, a), n), dot(d, n));
            let flat = self.flat[l];
            let far = !flat & (s0.abs() > r);
            out.far[l] = far;
            out.away[l] = far & (s0 * dn >= 0.0);
            out.approach[l] = (s0.abs() - r) / dn.abs();
            out.near_plane[l] = (s0.abs() <= r) | flat;
            // The face offset by r towards the ray's side, and whether the ray meets it inside
            // the triangle (`inside`).
            let side = s0.signum();
            let time = (side * r - s0) / dn;
            let on_plane = add_scaled(add_scaled(o, d, time), n, -side * r);
            let v2 = sub(on_plane, a);
            let (d20, d21) = (dot(v2, ab), dot(v2, ac));
            let denom = self.det[l];
            let v = (d11 * d20 - d01 * d21) / denom;
            let w = (d00 * d21 - d01 * d20) / denom;
            let slack = 1e-12;
            let inside = (denom > 0.0) & (v >= -slack) & (w >= -slack) & (v + w <= 1.0 + slack);
            out.hit[l] = !flat & (s0 * dn < 0.0) & (time >= 0.0) & inside;
            out.time[l] = time;
        }
        out
    }
}

impl Lanes {
    /// `Ray::enter` of the lane's triangle under the bound `best` as it now is.
    #[inline(always)]
    fn enters(&self, l: usize, best: f64) -> Option<f64> {
        (self.enter[l] <= lesser(self.exit[l], best)).then_some(self.enter[l])
    }

    /// What the ball's centre ray does with the lane's triangle `t`, grown by `r`, whose grown box it
    /// enters at `enter`: its offset face, and what bounds a touch of its edges and vertices,
    /// unless it cannot touch before `before` (`sweep_face`'s decisions, in its order, from the
    /// pass's flags).
    #[inline(always)]
    fn face(&self, l: usize, t: &Tri, o: [f64; 3], r: f64, enter: f64, before: f64) -> Face {
        if self.away[l] {
            return Face::Miss;
        }
        let lower = if self.far[l] {
            greater(enter, self.approach[l])
        } else {
            enter
        };
        if lower >= before {
            return Face::Miss;
        }
        if self.near_plane[l] {
            let q = closest_point(t, o);
            let gap = sub(o, q);
            if dot(gap, gap) <= r * r {
                return Face::Hit(0.0);
            }
        }
        if self.hit[l] {
            Face::Hit(self.time[l])
        } else {
            Face::Boundary(lower)
        }
    }
}

/// Bins of the surface-area split.
const BINS: usize = 16;

/// Below this depth splits follow the surface-area heuristic, deeper ones the median (so that the
/// tree stays at most this deep plus log2 of the triangles).
const SAH_DEPTH: usize = 32;

/// The bin of a centre `c` among `BINS` from `cmin`, `scale` bins per unit.
fn bin_of(c: f64, cmin: f64, scale: f64) -> usize {
    (((c - cmin) * scale) as usize).min(BINS - 1)
}

/// Reorders a node's triangles (more than `LEAF`, with bounds `lo`, `hi`) into its two children's
/// and says how many the first has. The split is along the axis and between the bins of the
/// triangles' centres that minimise the children's surface areas weighted by their triangle
/// counts: that keeps the two triangles of one square of a face together, where a median can part
/// them and leave the children overlapping. Below `SAH_DEPTH`, or with every centre in one place,
/// the median along the widest axis.
fn split(tris: &[Tri], order: &mut [u32], lo: [f64; 3], hi: [f64; 3], depth: usize) -> usize {
    let centre = |i: u32, axis: usize| {
        let t = &tris[i as usize];
        t.a[axis] + t.b[axis] + t.c[axis]
    };
    let area = |l: [f64; 3], h: [f64; 3]| {
        let e = [0, 1, 2].map(|k| (h[k] - l[k]).max(0.0));
        e[0] * e[1] + e[1] * e[2] + e[2] * e[0]
    };
    let mut best: Option<(f64, usize, f64, f64, usize)> = None;
    for axis in 0..3 {
        if depth >= SAH_DEPTH {
            break;
        }
        let (mut cmin, mut cmax) = (f64::INFINITY, f64::NEG_INFINITY);
        for &i in order.iter() {
            cmin = cmin.min(centre(i, axis));
            cmax = cmax.max(centre(i, axis));
        }
        if cmax.partial_cmp(&cmin) != Some(std::cmp::Ordering::Greater) {
            continue;
        }
        let scale = BINS as f64 / (cmax - cmin);
        let bin = |c: f64| bin_of(c, cmin, scale);
        let mut counts = [0usize; BINS];
        let mut boxes = [([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]); BINS];
        for &i in order.iter() {
            let b = bin(centre(i, axis));
            counts[b] += 1;
            let t = &tris[i as usize];
            for k in 0..3 {
                boxes[b].0[k] = boxes[b].0[k].min(t.low[k]);
                boxes[b].1[k] = boxes[b].1[k].max(t.high[k]);
            }
        }
        let merge = |x: ([f64; 3], [f64; 3]), y: ([f64; 3], [f64; 3])| {
            (
                [0, 1, 2].map(|k| x.0[k].min(y.0[k])),
                [0, 1, 2].map(|k| x.1[k].max(y.1[k])),
            )
        };
        let empty = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        let mut right = [(empty, 0usize); BINS];
        let mut acc = (empty, 0usize);
        for b in (1..BINS).rev() {
            acc = (merge(acc.0, boxes[b]), acc.1 + counts[b]);
            right[b] = acc;
        }
        let mut left = (empty, 0usize);
        for b in 0..BINS - 1 {
            left = (merge(left.0, boxes[b]), left.1 + counts[b]);
            let (r, nr) = right[b + 1];
            if left.1 == 0 || nr == 0 {
                continue;
            }
            let cost = area(left.0.0, left.0.1) * left.1 as f64 + area(r.0, r.1) * nr as f64;
            if best.is_none_or(|(c, ..)| cost < c) {
                best = Some((cost, axis, cmin, scale, b));
            }
        }
    }
    if let Some((_, axis, cmin, scale, b)) = best {
        let bin = |c: f64| bin_of(c, cmin, scale);
        let (first, second): (Vec<u32>, Vec<u32>) = order.iter().partition(|&&i| bin(centre(i, axis)) <= b);
        let n = first.len();
        order[..n].copy_from_slice(&first);
        order[n..].copy_from_slice(&second);
        return n;
    }
    let axis = (0..3)
        .max_by(|&i, &j| (hi[i] - lo[i]).total_cmp(&(hi[j] - lo[j])))
        .unwrap_or(0);
    order.sort_by(|&x, &y| centre(x, axis).total_cmp(&centre(y, axis)));
    order.len() / 2
}

fn bounds(tris: &[Tri], order: &[u32]) -> ([f64; 3], [f64; 3]) {
    let (mut low, mut high) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for &i in order {
        let t = &tris[i as usize];
        for p in [t.a, t.b, t.c] {
            for k in 0..3 {
                low[k] = low[k].min(p[k]);
                high[k] = high[k].max(p[k]);
            }
        }
    }
    (low, high)
}

/// A ray and the ball's radius, with what the box tests need precomputed: where the sides of a
/// box are for the ball's centre (the ray's origin moved by the radius, so that the boxes need not
/// grow).
///
/// The box tests come in two builds, chosen once per cast: `P = false` for a ray that moves along
/// every axis, with no branch (of the two sides of a slab the ray meets the nearer first, so the
/// entry is the lesser of the two distances and the exit the greater: the same numbers as picking
/// the entry side by `near`); `P = true` for a ray parallel to some axis, which tests that slab by
/// position instead.
struct Ray {
    o: [f64; 3],
    d: [f64; 3],
    inv: [f64; 3],
    /// The origin moved by the radius towards a box's low sides (`o + r`: the ball's centre meets
    /// `low - r` where the origin shifted so meets `low`) and towards its high sides (`o - r`).
    from_low: [f64; 3],
    from_high: [f64; 3],
    /// The axes the ray does not move along (or so little that `1 / d` overflows): the ray is in
    /// such a slab when `from_low >= low` and `from_high <= high`.
    parallel: [bool; 3],
    any_parallel: bool,
}

impl Ray {
    fn new(o: [f64; 3], d: [f64; 3], radius: f64) -> Ray {
        let inv = d.map(|v| 1.0 / v);
        let parallel = inv.map(|v| !v.is_finite());
        let inv = [0, 1, 2].map(|k| if parallel[k] { 0.0 } else { inv[k] });
        Ray {
            o,
            d,
            inv,
            from_low: o.map(|v| v + radius),
            from_high: o.map(|v| v - radius),
            parallel,
            any_parallel: parallel.contains(&true),
        }
    }

    /// Where the segment `[0, best]` enters the box grown by the radius, if it meets it.
    #[inline(always)]
    fn enter<const P: bool>(&self, low: [f64; 3], high: [f64; 3], best: f64) -> Option<f64> {
        let (mut enter, mut exit) = (0.0f64, best);
        for k in 0..3 {
            if P && self.parallel[k] {
                if self.from_low[k] < low[k] || self.from_high[k] > high[k] {
                    return None;
                }
                continue;
            }
            let (near, far) = slab(low[k], high[k], self.from_low[k], self.from_high[k], self.inv[k]);
            enter = greater(enter, near);
            exit = lesser(exit, far);
        }
        (enter <= exit).then_some(enter)
    }

    /// Of two children the ray enters together, whether the first more likely holds the touch:
    /// the ball's centre line crosses its box and not the other's (the box itself, not grown by
    /// the radius), or, as a last resort, its box is centred no farther from that line.
    #[inline(always)]
    fn nearer_first<const P: bool>(&self, node: &Node) -> bool {
        let [a, b] = self.enter_both_from::<P>(node, self.o, self.o, f64::INFINITY);
        if a.is_finite() != b.is_finite() {
            return a.is_finite();
        }
        let far = |side: usize| {
            let b = &node.bounds;
            let v = [
                0.5 * (b[0][0][side] + b[0][1][side]) - self.o[0],
                0.5 * (b[1][0][side] + b[1][1][side]) - self.o[1],
                0.5 * (b[2][0][side] + b[2][1][side]) - self.o[2],
            ];
            let along = dot(v, self.d);
            dot(v, v) - along * along
        };
        far(0) <= far(1)
    }

    /// `enter` for both children of a node, infinity for a child it misses.
    #[inline(always)]
    fn enter_both<const P: bool>(&self, node: &Node, best: f64) -> [f64; 2] {
        self.enter_both_from::<P>(node, self.from_low, self.from_high, best)
    }

    /// `enter_both` for the ray's origin shifted to `from_low` towards the boxes' low sides and
    /// to `from_high` towards their high sides.
    #[inline(always)]
    fn enter_both_from<const P: bool>(
        &self,
        node: &Node,
        from_low: [f64; 3],
        from_high: [f64; 3],
        best: f64,
    ) -> [f64; 2] {
        let (mut enter, mut exit) = ([0.0f64; 2], [best; 2]);
        for k in 0..3 {
            let sides = &node.bounds[k];
            if P && self.parallel[k] {
                for side in 0..2 {
                    if from_low[k] < sides[0][side] || from_high[k] > sides[1][side] {
                        exit[side] = f64::NEG_INFINITY;
                    }
                }
                continue;
            }
            for side in 0..2 {
                let (near, far) = slab(sides[0][side], sides[1][side], from_low[k], from_high[k], self.inv[k]);
                enter[side] = greater(enter[side], near);
                exit[side] = lesser(exit[side], far);
            }
        }
        [
            if enter[0] <= exit[0] { enter[0] } else { f64::INFINITY },
            if enter[1] <= exit[1] { enter[1] } else { f64::INFINITY },
        ]
    }
}

/// The closest point of a triangle to `p` (Ericson, Real-Time Collision Detection, 5.1.5).
fn closest_point(t: &Tri, p: [f64; 3]) -> [f64; 3] {
    let (a, b, c) = (t.a, t.b, t.c);
    let (ab, ac, ap) = (sub(b, a), sub(c, a), sub(p, a));
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return add_scaled(a, ab, v);
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return add_scaled(a, ac, w);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return add_scaled(b, sub(c, b), w);
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    add_scaled(add_scaled(a, ab, v), ac, w)
}

/// The smallest non-negative root of `a t^2 + 2 b t + c = 0` (`a > 0`), the entry of a ray into a
/// quadric it starts outside of.
#[inline]
fn entry(a: f64, b: f64, c: f64) -> Option<f64> {
    let disc = b * b - a * c;
    if disc < 0.0 || a <= 0.0 {
        return None;
    }
    let t = (-b - disc.sqrt()) / a;
    (t >= 0.0).then_some(t)
}

/// What the cheap part of a triangle's sweep found.
enum Face {
    /// No touch before the bound.
    Miss,
    /// A touch at the start or on the face, the triangle's first.
    Hit(f64),
    /// Perhaps a touch of an edge or a vertex, not before this distance.
    Boundary(f64),
}

/// The ball's centre ray against one triangle grown by `r`: its offset face, and what bounds a touch
/// of its edges and vertices (which the ray's entry into the triangle's grown box, `enter`, also
/// bounds), unless it cannot touch before `before`.
#[cfg(test)]
fn sweep_face(t: &Tri, o: [f64; 3], d: [f64; 3], r: f64, enter: f64, before: f64) -> Face {
    let (s0, dn) = (dot(sub(o, t.a), t.n), dot(d, t.n));
    let flat = t.flat;
    let mut lower = enter;
    if !flat && s0.abs() > r {
        // Farther than r from the plane: it touches nothing before the ray comes within r of the
        // plane, which it never does moving away from it.
        if s0 * dn >= 0.0 {
            return Face::Miss;
        }
        lower = greater(lower, (s0.abs() - r) / dn.abs());
    }
    if lower >= before {
        return Face::Miss;
    }
    if s0.abs() <= r || flat {
        let q = closest_point(t, o);
        let gap = sub(o, q);
        if dot(gap, gap) <= r * r {
            return Face::Hit(0.0);
        }
    }
    // The face, offset by r towards the ray's side.
    if !flat && s0 * dn < 0.0 {
        let side = s0.signum();
        let time = (side * r - s0) / dn;
        if time >= 0.0 {
            let on_plane = add_scaled(add_scaled(o, d, time), t.n, -side * r);
            if inside(t, on_plane) {
                // The face region's touch is the first: an edge or vertex touch before it would be
                // of the grown triangle's boundary, which lies behind the face's offset plane.
                return Face::Hit(time);
            }
        }
    }
    Face::Boundary(lower)
}

/// The ball's centre ray against a triangle's edges and vertices grown by `r`.
fn sweep_boundary(t: &Tri, o: [f64; 3], d: [f64; 3], r: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    let mut take = |x: Option<f64>| {
        if let Some(x) = x
            && best.is_none_or(|b| x < b)
        {
            best = Some(x);
        }
    };
    // Edges: infinite cylinders of radius r, the touch within the edge's length.
    for (p0, p1) in [(t.a, t.b), (t.b, t.c), (t.c, t.a)] {
        let e = sub(p1, p0);
        let ee = dot(e, e);
        if ee <= 0.0 {
            continue;
        }
        let m = sub(o, p0);
        let (md, me, de) = (dot(m, d), dot(m, e), dot(d, e));
        let a = ee - de * de;
        let b = ee * md - me * de;
        let c = ee * (dot(m, m) - r * r) - me * me;
        if let Some(time) = entry(a, b, c) {
            let along = (me + time * de) / ee;
            if (0.0..=1.0).contains(&along) {
                take(Some(time));
            }
        }
    }
    // Vertices: spheres of radius r.
    for p in [t.a, t.b, t.c] {
        let m = sub(o, p);
        take(entry(1.0, dot(m, d), dot(m, m) - r * r));
    }
    best
}

/// Whether a point of the triangle's plane lies in the triangle (barycentric, with a little slack).
#[cfg(test)]
fn inside(t: &Tri, p: [f64; 3]) -> bool {
    let v2 = sub(p, t.a);
    let ([d00, d01, d11], d20, d21) = (t.gram, dot(v2, t.ab), dot(v2, t.ac));
    let denom = t.det;
    if denom <= 0.0 {
        return false;
    }
    let v = (d11 * d20 - d01 * d21) / denom;
    let w = (d00 * d21 - d01 * d20) / denom;
    let slack = 1e-12;
    v >= -slack && w >= -slack && v + w <= 1.0 + slack
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seed::SplitMix;

    fn uniform(rng: &mut SplitMix, low: f64, high: f64) -> f64 {
        let bits = match rand::TryRng::try_next_u64(rng) {
            Ok(bits) => bits,
            Err(never) => match never {},
        };
        low + (high - low) * (bits >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Every triangle swept on its own, no hierarchy and no pruning.
    fn brute_force(mesh: &SweepMesh, o: [f64; 3], d: [f64; 3], r: f64, max: f64) -> Option<f64> {
        let ray = Ray::new(o, d, r);
        mesh.tris
            .iter()
            .filter_map(|t| {
                let enter = ray.enter::<true>(t.low, t.high, max)?;
                match sweep_face(t, o, d, r, enter, f64::INFINITY) {
                    Face::Miss => None,
                    Face::Hit(x) => Some(x),
                    Face::Boundary(_) => sweep_boundary(t, o, d, r),
                }
            })
            .filter(|&x| x <= max)
            .min_by(f64::total_cmp)
    }

    /// A grid of coplanar squares (two triangles each) at two heights, and random triangles: the
    /// ties of the first and the clutter of the second.
    fn scene(rng: &mut SplitMix) -> SweepMesh {
        let (mut vertices, mut triangles) = (Vec::new(), Vec::new());
        for (z, n) in [(0.0, 12u32), (3.0, 5)] {
            let base = vertices.len() as u32;
            for i in 0..=n {
                for j in 0..=n {
                    vertices.push([f64::from(i), f64::from(j), z]);
                }
            }
            for i in 0..n {
                for j in 0..n {
                    let v = base + i * (n + 1) + j;
                    triangles.push([v, v + n + 1, v + n + 2]);
                    triangles.push([v, v + n + 2, v + 1]);
                }
            }
        }
        // A triangle with no area (its vertices on one line).
        let base = vertices.len() as u32;
        vertices.extend([[4.0, 4.0, 1.0], [6.0, 5.0, 1.5], [8.0, 6.0, 2.0]]);
        triangles.push([base, base + 1, base + 2]);
        for _ in 0..60 {
            let base = vertices.len() as u32;
            let c = [
                uniform(rng, 0.0, 12.0),
                uniform(rng, 0.0, 12.0),
                uniform(rng, -2.0, 6.0),
            ];
            for _ in 0..3 {
                vertices.push([0, 1, 2].map(|k| c[k] + uniform(rng, -1.5, 1.5)));
            }
            triangles.push([base, base + 1, base + 2]);
        }
        SweepMesh::new(&vertices, &triangles)
    }

    /// The hierarchy finds the first touch of every triangle swept alone, on any ray (along the
    /// axes too, where the box tests take their other branch), with its stack on the thread's stack
    /// or spilled to the heap.
    #[test]
    fn the_hierarchy_finds_what_every_triangle_alone_finds() {
        let mut rng = SplitMix(7);
        let mesh = scene(&mut rng);
        let axes = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0, 1.0]];
        let mut touches = 0;
        for case in 0..4000 {
            let o = [
                uniform(&mut rng, -2.0, 14.0),
                uniform(&mut rng, -2.0, 14.0),
                uniform(&mut rng, -3.0, 8.0),
            ];
            let d = if case % 4 == 0 {
                // Exactly on a grid line or a square's edge now and then.
                axes[case / 4 % axes.len()]
            } else {
                let v = [0, 1, 2].map(|_| uniform(&mut rng, -1.0, 1.0));
                let len = dot(v, v).sqrt();
                v.map(|x| x / len)
            };
            let o = if case % 8 == 0 { o.map(f64::round) } else { o };
            let (r, max) = (uniform(&mut rng, 0.05, 1.5), uniform(&mut rng, 1.0, 20.0));
            let expected = brute_force(&mesh, o, d, r, max);
            for found in [mesh.cast(o, d, r, max), mesh.cast_with::<1>(o, d, r, max)] {
                match (found, expected) {
                    (Some(a), Some(b)) => assert!((a - b).abs() < 1e-9, "case {case}: {a} vs {b}"),
                    (None, None) => {}
                    (a, b) => panic!("case {case}: {a:?} vs {b:?} from {o:?} along {d:?}, r {r}"),
                }
            }
            touches += usize::from(expected.is_some());
        }
        // The rays are not all misses.
        assert!(touches > 1000, "{touches} touches");
    }

    /// The leaves of the hierarchy (each a pack and its triangle count).
    fn leaves(mesh: &SweepMesh) -> Vec<Child> {
        let mut all: Vec<Child> = mesh.nodes.iter().flat_map(|n| n.child).collect();
        all.push(mesh.root);
        all.retain(|c| c.count > 0);
        all
    }

    /// A random unit direction with no zero component, and a ray's origin that is now and then
    /// within the radius of the grids' planes (z = 0 and z = 3), where the closest point decides,
    /// or aimed from above at a point within 1e-9 of a grid line of z = 0, where the slack of the
    /// test of a point in a triangle decides.
    fn ray(rng: &mut SplitMix, case: usize) -> ([f64; 3], [f64; 3], f64) {
        let v = [0, 1, 2].map(|_| uniform(rng, -1.0, 1.0));
        let len = dot(v, v).sqrt();
        let mut d = v.map(|x| x / len);
        let r = uniform(rng, 0.05, 1.5);
        let z = match case % 4 {
            0 => uniform(rng, -0.5 * r, 0.5 * r),
            1 => 3.0 + uniform(rng, -0.5 * r, 0.5 * r),
            2 => uniform(rng, -3.0, 8.0),
            _ => {
                // The ball's centre reaches r above (x, y) on a line x = i, a line y = j or a
                // diagonal of the squares.
                d[2] = -d[2].abs();
                let (i, j, f) = (
                    uniform(rng, 0.0, 12.0).floor(),
                    uniform(rng, 0.0, 12.0).floor(),
                    uniform(rng, 0.0, 1.0),
                );
                let off = uniform(rng, -1e-9, 1e-9);
                let (x, y) = match case / 4 % 3 {
                    0 => (i + off, j + f),
                    1 => (i + f, j + off),
                    _ => (i + f + off, j + f),
                };
                let back = uniform(rng, 0.5, 4.0);
                return ([x - d[0] * back, y - d[1] * back, r - d[2] * back], d, r);
            }
        };
        ([uniform(rng, -2.0, 14.0), uniform(rng, -2.0, 14.0), z], d, r)
    }

    /// A pack's pass decides, lane by lane, what each of its triangles decides alone (the box
    /// test under the current bound, then `sweep_face`), to the bit, for any bound; rays parallel
    /// to an axis take their box test one triangle at a time and the pass's face decisions.
    #[test]
    fn the_packed_leaves_decide_as_each_triangle_alone() {
        let mut rng = SplitMix(11);
        let mesh = scene(&mut rng);
        let axes = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0, 1.0]];
        let (mut hits, mut near, mut boundaries, mut parallel) = (0, 0, 0, 0);
        for case in 0..4000 {
            let (o, d, r) = ray(&mut rng, case);
            let d = if case % 5 == 0 { axes[case / 5 % axes.len()] } else { d };
            let ray = Ray::new(o, d, r);
            let best = uniform(&mut rng, 0.0, 20.0);
            let before = if case % 2 == 0 { best - 1e-12 } else { best };
            for leaf in leaves(&mesh) {
                let pack = &mesh.packs[leaf.first as usize];
                let lanes = pack.lanes(&ray, r);
                for lane in 0..leaf.count as usize {
                    let tri = &mesh.tris[pack.first + lane];
                    let alone = ray.enter::<true>(tri.low, tri.high, best);
                    if !ray.any_parallel {
                        assert_eq!(
                            alone.map(f64::to_bits),
                            lanes.enters(lane, best).map(f64::to_bits),
                            "case {case}: the box"
                        );
                    }
                    let Some(enter) = alone else {
                        continue;
                    };
                    near += usize::from(lanes.near_plane[lane]);
                    parallel += usize::from(ray.any_parallel);
                    match (
                        sweep_face(tri, o, d, r, enter, before),
                        lanes.face(lane, tri, o, r, enter, before),
                    ) {
                        (Face::Miss, Face::Miss) => {}
                        (Face::Hit(a), Face::Hit(b)) => {
                            assert_eq!(a.to_bits(), b.to_bits(), "case {case}: the hit");
                            hits += 1;
                        }
                        (Face::Boundary(a), Face::Boundary(b)) => {
                            assert_eq!(a.to_bits(), b.to_bits(), "case {case}: the bound");
                            boundaries += 1;
                        }
                        _ => panic!("case {case}: a triangle alone and in its pack decide differently"),
                    }
                }
            }
        }
        // Every branch is taken.
        assert!(
            hits > 100 && near > 100 && boundaries > 100 && parallel > 100,
            "{hits} {near} {boundaries} {parallel}"
        );
    }

    /// Where the CPU has AVX2, the traversal compiled for it gives the bits of the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_traversal_gives_the_same_bits_with_and_without_avx2() {
        if !crate::dispatch::avx2_to_compare() {
            return;
        }
        let mut rng = SplitMix(12);
        let mesh = scene(&mut rng);
        let mut touches = 0;
        for case in 0..4000 {
            let (o, d, r) = ray(&mut rng, case);
            let ray = Ray::new(o, d, r);
            let max = uniform(&mut rng, 1.0, 20.0);
            let plain = mesh.traverse::<STACK, false>(&ray, r, max);
            // SAFETY: the CPU has AVX2 (checked above).
            #[allow(unsafe_code)]
            let avx = unsafe { mesh.traverse_avx2::<STACK>(&ray, r, max) };
            assert_eq!(plain.map(f64::to_bits), avx.map(f64::to_bits), "case {case}");
            touches += usize::from(plain.is_some());
        }
        assert!(touches > 1000, "{touches} touches");
    }
}
