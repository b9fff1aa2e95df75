//! A ball swept along a segment against a triangle mesh, in closed form: the ball's centre is a ray
//! against each triangle grown by the radius (its face offset both ways, three edge cylinders and
//! three vertex spheres), with the triangles in a bounding-volume hierarchy built once per mesh.
//! parry's shape cast (GJK on each triangle) answers the same question and is the reference in
//! `tests/geometry.rs`; this is about ten times faster on the bracket.

/// A triangle, with what the sweep needs precomputed.
#[derive(Clone, Copy, Debug)]
struct Tri {
    a: [f64; 3],
    b: [f64; 3],
    c: [f64; 3],
    /// The unit normal (zero for a triangle with no area).
    n: [f64; 3],
    /// Its bounding box, for a cheap rejection before the sweep.
    low: [f64; 3],
    high: [f64; 3],
}

/// A node of the hierarchy: a box and either two children or a run of triangles.
#[derive(Clone, Copy, Debug)]
struct Node {
    low: [f64; 3],
    high: [f64; 3],
    /// Leaves: `first..first + count` in `order`; inner nodes: `count == 0`, children `first` and
    /// `first + 1`.
    first: u32,
    count: u32,
}

/// The triangles of a mesh in a bounding-volume hierarchy.
#[derive(Clone, Debug)]
pub struct SweepMesh {
    tris: Vec<Tri>,
    nodes: Vec<Node>,
}

const LEAF: usize = 4;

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
                Tri { a, b, c, n, low, high }
            })
            .collect();
        let mut order: Vec<u32> = (0..tris.len() as u32).collect();
        let mut nodes = vec![Node {
            low: [0.0; 3],
            high: [0.0; 3],
            first: 0,
            count: 0,
        }];
        // Build top-down with an explicit stack: (node index, range of `order`).
        let mut stack = vec![(0usize, 0usize, order.len())];
        while let Some((node, start, end)) = stack.pop() {
            let (low, high) = bounds(&tris, &order[start..end]);
            nodes[node].low = low;
            nodes[node].high = high;
            if end - start <= LEAF {
                nodes[node].first = start as u32;
                nodes[node].count = (end - start) as u32;
                continue;
            }
            let axis = (0..3)
                .max_by(|&i, &j| (high[i] - low[i]).total_cmp(&(high[j] - low[j])))
                .unwrap_or(0);
            let centre = |i: &u32| {
                let t = &tris[*i as usize];
                t.a[axis] + t.b[axis] + t.c[axis]
            };
            order[start..end].sort_by(|x, y| centre(x).total_cmp(&centre(y)));
            let mid = start + (end - start) / 2;
            let left = nodes.len();
            nodes.push(nodes[node]);
            nodes.push(nodes[node]);
            nodes[node].first = left as u32;
            nodes[node].count = 0;
            stack.push((left, start, mid));
            stack.push((left + 1, mid, end));
        }
        // Leaves index `order`; store the triangles in that order so a leaf is a slice.
        let tris = order.iter().map(|&i| tris[i as usize]).collect();
        SweepMesh { tris, nodes }
    }

    /// The first distance along the unit `d` from `o`, at most `max`, at which a ball of `radius`
    /// touches a triangle (0 if it touches one at the start).
    pub fn cast(&self, o: [f64; 3], d: [f64; 3], radius: f64, max: f64) -> Option<f64> {
        let inv = d.map(|v| if v != 0.0 { 1.0 / v } else { f64::INFINITY });
        let mut best = max;
        let mut found = false;
        // A fixed stack: the tree is at most 2 log2(n) + 2 deep (median splits), far below 128.
        let mut stack = [(0usize, 0.0f64); 128];
        let mut top = 0usize;
        let push = |stack: &mut [(usize, f64); 128], top: &mut usize, item: (usize, f64)| {
            if *top < stack.len() {
                stack[*top] = item;
                *top += 1;
            }
        };
        match self.nodes.first().and_then(|root| slab(root, o, inv, radius, best)) {
            Some(enter) => push(&mut stack, &mut top, (0, enter)),
            None => return None,
        }
        while top > 0 {
            top -= 1;
            let (index, enter) = stack[top];
            let Some(node) = self.nodes.get(index) else { continue };
            // Once a touch is found, a node the ray enters no earlier cannot hold an earlier one
            // (to within 1e-12 of the file's unit: neighbours in the plane of the touched
            // triangle enter at the touch itself).
            if enter > best || (found && enter >= best - 1e-12) {
                continue;
            }
            if node.count == 0 {
                // Nearer child last, so that it is searched first and `best` prunes the other.
                let (a, b) = (node.first as usize, node.first as usize + 1);
                let ta = self.nodes.get(a).and_then(|n| slab(n, o, inv, radius, best));
                let tb = self.nodes.get(b).and_then(|n| slab(n, o, inv, radius, best));
                match (ta, tb) {
                    (Some(ta), Some(tb)) if ta <= tb => {
                        push(&mut stack, &mut top, (b, tb));
                        push(&mut stack, &mut top, (a, ta));
                    }
                    (Some(ta), Some(tb)) => {
                        push(&mut stack, &mut top, (a, ta));
                        push(&mut stack, &mut top, (b, tb));
                    }
                    (Some(ta), None) => push(&mut stack, &mut top, (a, ta)),
                    (None, Some(tb)) => push(&mut stack, &mut top, (b, tb)),
                    (None, None) => {}
                }
                continue;
            }
            let (first, count) = (node.first as usize, node.count as usize);
            for tri in self.tris.iter().skip(first).take(count) {
                let near = Node {
                    low: tri.low,
                    high: tri.high,
                    first: 0,
                    count: 0,
                };
                if slab(&near, o, inv, radius, best).is_none() {
                    continue;
                }
                if let Some(t) = sweep_triangle(tri, o, d, radius, if found { best - 1e-12 } else { best })
                    && t <= best
                {
                    best = t;
                    found = true;
                }
            }
        }
        found.then_some(best)
    }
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

/// Where the segment `[0, best]` of the ray enters the node's box grown by `radius`, if it meets it.
#[inline]
fn slab(node: &Node, o: [f64; 3], inv: [f64; 3], radius: f64, best: f64) -> Option<f64> {
    let (mut enter, mut exit) = (0.0f64, best);
    for k in 0..3 {
        let (lo, hi) = (node.low[k] - radius, node.high[k] + radius);
        if inv[k].is_infinite() {
            if o[k] < lo || o[k] > hi {
                return None;
            }
            continue;
        }
        let (t1, t2) = ((lo - o[k]) * inv[k], (hi - o[k]) * inv[k]);
        enter = enter.max(t1.min(t2));
        exit = exit.min(t1.max(t2));
    }
    (enter <= exit).then_some(enter)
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

/// The ball's centre ray against one triangle grown by `r`, unless it cannot touch before
/// `before`.
fn sweep_triangle(t: &Tri, o: [f64; 3], d: [f64; 3], r: f64, before: f64) -> Option<f64> {
    let (s0, dn) = (dot(sub(o, t.a), t.n), dot(d, t.n));
    if t.n != [0.0; 3] && s0.abs() > r {
        // Farther than r from the plane: it touches nothing before the ray comes within r of the
        // plane, which it never does moving away from it.
        if s0 * dn >= 0.0 || (s0.abs() - r) / dn.abs() >= before {
            return None;
        }
    }
    if s0.abs() <= r || t.n == [0.0; 3] {
        let q = closest_point(t, o);
        let gap = sub(o, q);
        if dot(gap, gap) <= r * r {
            return Some(0.0);
        }
    }
    let mut best: Option<f64> = None;
    let mut take = |x: Option<f64>| {
        if let Some(x) = x
            && best.is_none_or(|b| x < b)
        {
            best = Some(x);
        }
    };
    // The face, offset by r towards the ray's side.
    if t.n != [0.0; 3] && s0 * dn < 0.0 {
        let side = s0.signum();
        let time = (side * r - s0) / dn;
        if time >= 0.0 {
            let on_plane = add_scaled(add_scaled(o, d, time), t.n, -side * r);
            if inside(t, on_plane) {
                // The face region's touch is the first: an edge or vertex touch before it would be
                // of the grown triangle's boundary, which lies behind the face's offset plane.
                return Some(time);
            }
        }
    }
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
fn inside(t: &Tri, p: [f64; 3]) -> bool {
    let (v0, v1, v2) = (sub(t.b, t.a), sub(t.c, t.a), sub(p, t.a));
    let (d00, d01, d11, d20, d21) = (dot(v0, v0), dot(v0, v1), dot(v1, v1), dot(v2, v0), dot(v2, v1));
    let denom = d00 * d11 - d01 * d01;
    if denom <= 0.0 {
        return false;
    }
    let v = (d11 * d20 - d01 * d21) / denom;
    let w = (d00 * d21 - d01 * d20) / denom;
    let slack = 1e-12;
    v >= -slack && w >= -slack && v + w <= 1.0 + slack
}
