//! A triangle mesh: parry's mesh (for bounds, the upper surface and the tests' reference cast)
//! and the closed-form ball sweep of `sweep.rs`, both in the file's coordinates, with the segment
//! moved into the mesh's frame and scale.

use super::*;

/// A mesh as the engine queries it: parry's triangle mesh with its BVH, and the largest distance
/// of a vertex from the file's origin.
#[derive(Debug)]
pub struct ParryMesh {
    pub(super) trimesh: TriMesh,
    /// The same triangles for the closed-form ball sweep (`sweep.rs`).
    pub(super) sweep: crate::sweep::SweepMesh,
    pub(super) bound: f64,
    /// The same mesh with its pseudo-normals, which tell a point inside from one outside; `None`
    /// when parry finds the mesh not closed and consistently oriented (a point is then never
    /// inside it, only near its faces).
    pub(super) oriented: Option<TriMesh>,
}

impl ParryMesh {
    /// The BVH of a loaded mesh, built once per mesh (`None` if parry refuses the triangles).
    pub fn of(data: &seqasub_lang::tree::MeshData) -> Option<Arc<ParryMesh>> {
        let built = data.derived(|d| {
            let vertices: Vec<Point> = d.vertices.iter().map(|v| point(*v)).collect();
            let bound = d.vertices.iter().map(|v| norm(*v)).fold(0.0, f64::max);
            let sweep = crate::sweep::SweepMesh::new(&d.vertices, &d.triangles);
            TriMesh::new(vertices.clone(), d.triangles.clone()).ok().map(|trimesh| {
                // The pseudo-normals tell inside from outside only when the faces wind outwards
                // (a positive enclosed volume); a mesh wound the other way is turned for them.
                let outwards = signed_volume(&d.vertices, &d.triangles) >= 0.0;
                let turned: Vec<[u32; 3]> = d.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect();
                let oriented = if outwards {
                    Some(trimesh.clone())
                } else {
                    TriMesh::new(vertices, turned).ok()
                };
                let oriented = oriented.and_then(|mut m| m.set_flags(TriMeshFlags::ORIENTED).ok().map(|()| m));
                Arc::new(ParryMesh {
                    trimesh,
                    sweep,
                    bound,
                    oriented,
                })
            })
        })?;
        (*built).clone()
    }

    /// The number of triangles.
    pub fn triangles(&self) -> usize {
        self.trimesh.indices().len()
    }

    /// parry's mesh, in the file's coordinates.
    pub fn trimesh(&self) -> &TriMesh {
        &self.trimesh
    }
}

/// Ball against mesh: the segment and the ball moved into the mesh's frame and scaled to the
/// file's units, swept in closed form through the shared hierarchy (`sweep.rs`).
pub(super) fn mesh_cast(frame: &Frame, mesh: &ParryMesh, scale: f64, radius: f64, s: &Segment) -> Option<f64> {
    let o = frame.local_point([s.start.x, s.start.y, s.start.z]).map(|v| v / scale);
    let d = frame.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    let t = mesh.sweep.cast(o, d, radius / scale, s.max_length / scale)?;
    Some(t * scale)
}

/// `mesh_cast` by parry's shape cast against its triangle mesh (the reference).
pub(super) fn mesh_cast_parry(frame: &Frame, mesh: &ParryMesh, scale: f64, radius: f64, s: &Segment) -> Option<f64> {
    let o = frame.local_point([s.start.x, s.start.y, s.start.z]).map(|v| v / scale);
    let d = frame.local_vector([s.direction.x, s.direction.y, s.direction.z]);
    let ball = Ball::new(radius / scale);
    let options = ShapeCastOptions::with_max_time_of_impact(s.max_length / scale);
    match cast_shapes(
        &Pose::translation(o[0], o[1], o[2]),
        &Vector::new(d[0], d[1], d[2]),
        &ball,
        &Pose::identity(),
        &Vector::zeros(),
        &mesh.trimesh,
        options,
    ) {
        Ok(Some(hit)) => Some((hit.time_of_impact * scale).max(0.0)),
        _ => None,
    }
}

/// Whether `local` lies inside the outward-wound `shape`: the first face a ray from it meets is
/// met from behind (the ray leaves the solid there). The ray's direction is one no mesh is
/// likely aligned with, so that it does not graze an edge.
fn inside(shape: &TriMesh, local: Point) -> bool {
    use parry3d_f64::query::RayCast;
    let ray = parry3d_f64::query::Ray::new(local, Vector::new(0.3141, 0.2718, 0.9096).normalize());
    shape
        .cast_local_ray_and_get_normal(&ray, f64::MAX, false)
        .is_some_and(|hit| shape.is_backface(hit.feature))
}

/// Six times the volume the triangles enclose, signed: positive when they wind outwards
/// (counter-clockwise seen from outside).
fn signed_volume(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> f64 {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertices.get(i as usize).copied().unwrap_or([0.0; 3]));
            a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])
        })
        .sum()
}

/// Whether a ball of `radius` centred at `p` (in the world) overlaps the mesh: it comes within
/// `radius` of a face, or its centre lies inside a closed, consistently oriented mesh. Outside
/// the mesh's box grown by the radius it does not; within the radius of a face, parry's
/// projection bounded by the radius answers; a centre farther from every face is inside when a
/// ray up from it leaves the solid through the first face it meets (parry's pseudo-normal test
/// called points 3-7 mm off the bracket's end face inside).
pub(super) fn overlaps(frame: &Frame, mesh: &ParryMesh, scale: f64, p: [f64; 3], radius: f64) -> bool {
    use parry3d_f64::query::PointQuery;
    let local = point(frame.local_point(p).map(|v| v / scale));
    let r = radius / scale;
    let aabb = mesh.trimesh.local_aabb();
    if (0..3).any(|k| local[k] < aabb.mins[k] - r || local[k] > aabb.maxs[k] + r) {
        return false;
    }
    let near = |shape: &TriMesh| {
        shape
            .project_local_point_with_max_dist(&local, true, r)
            .map(|proj| proj.is_inside || (proj.point - local).norm() < r)
    };
    match &mesh.oriented {
        Some(shape) => near(shape).unwrap_or_else(|| inside(shape, local)),
        None => near(&mesh.trimesh).unwrap_or(false),
    }
}

/// The mesh's bounding box in the world: its local box's corners, posed and scaled.
pub(super) fn aabb(frame: &Frame, mesh: &ParryMesh, scale: f64) -> ([f64; 3], [f64; 3]) {
    let local = mesh.trimesh.local_aabb();
    let (mut low, mut high) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for corner in local.vertices() {
        let p = frame.to_world([corner.x * scale, corner.y * scale, corner.z * scale]);
        for k in 0..3 {
            low[k] = low[k].min(p[k]);
            high[k] = high[k].max(p[k]);
        }
    }
    (low, high)
}

/// The mesh's vertices, in the world.
pub(super) fn outline_points(frame: &Frame, mesh: &ParryMesh, scale: f64) -> Vec<[f64; 3]> {
    mesh.trimesh
        .vertices()
        .iter()
        .map(|p| frame.to_world([p.x * scale, p.y * scale, p.z * scale]))
        .collect()
}

/// The height of the mesh's upper surface at `(x, y)`: a ray cast down from above its highest
/// point `top`.
pub(super) fn top_at(frame: &Frame, mesh: &ParryMesh, scale: f64, top: f64, x: f64, y: f64) -> Option<f64> {
    let origin = [x, y, top + 1.0];
    let o = frame.local_point(origin);
    let d = frame.local_vector([0.0, 0.0, -1.0]);
    let ray = Ray::new(point(o.map(|v| v / scale)), Vector::new(d[0], d[1], d[2]));
    let t = mesh.trimesh.cast_local_ray(&ray, f64::MAX, false)?;
    Some(origin[2] - t * scale)
}
