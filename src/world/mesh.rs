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
            TriMesh::new(vertices, d.triangles.clone()).ok().map(|trimesh| {
                let mut oriented = trimesh.clone();
                let oriented = oriented.set_flags(TriMeshFlags::ORIENTED).ok().map(|()| oriented);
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

/// The distance from `p` (in the world) to the mesh, 0 inside it when its orientation tells.
pub(super) fn distance(frame: &Frame, mesh: &ParryMesh, scale: f64, p: [f64; 3]) -> f64 {
    use parry3d_f64::query::PointQuery;
    let local = point(frame.local_point(p).map(|v| v / scale));
    let shape = mesh.oriented.as_ref().unwrap_or(&mesh.trimesh);
    shape.distance_to_local_point(&local, true) * scale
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
