//! A solid as triangles to draw (the viewer's 3D scene): its surface in its own frame, once per
//! distinct shape, and the placement that puts it in the world. The triangles are parry's
//! (`to_trimesh`), so what is drawn is the shape the contact queries use; a mesh is its file's
//! triangles, scaled by the placement.

use super::*;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder};

/// Segments around a cylinder's, a capsule's or a sphere's axis.
const ROUND: u32 = 32;
/// Rings along a sphere's or a capsule's end's meridian.
const RINGS: u32 = 12;

/// Which solids share their own-frame triangles: equal keys, equal triangles.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ShapeKey {
    /// A box, a cylinder, a capsule or a sphere: its kind and its dimensions' bits.
    Primitive(u8, [u64; 3]),
    /// A hull or a mesh: the address of the data every solid of that hull or mesh shares.
    Shared(usize),
}

/// Triangles in a solid's own frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Surface {
    /// The vertices.
    pub vertices: Vec<[f64; 3]>,
    /// Each triangle's vertices, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

impl Solid {
    /// The key of the solid's own-frame triangles ([`Solid::surface`]).
    pub fn shape_key(&self) -> ShapeKey {
        let bits = |a: f64, b: f64, c: f64| [a.to_bits(), b.to_bits(), c.to_bits()];
        match self {
            Solid::Box { half, .. } => ShapeKey::Primitive(0, bits(half[0], half[1], half[2])),
            Solid::Cylinder {
                radius, half_height, ..
            } => ShapeKey::Primitive(1, bits(*radius, *half_height, 0.0)),
            Solid::Capsule {
                radius, half_length, ..
            } => ShapeKey::Primitive(2, bits(*radius, *half_length, 0.0)),
            Solid::Sphere { radius, .. } => ShapeKey::Primitive(3, bits(*radius, 0.0, 0.0)),
            Solid::Convex { hull, .. } => ShapeKey::Shared(Arc::as_ptr(hull) as usize),
            Solid::Mesh { mesh, .. } => ShapeKey::Shared(Arc::as_ptr(mesh) as usize),
        }
    }

    /// The solid's surface in its own frame: parry's triangulation of the shape its contact
    /// queries use (a cylinder's and a capsule's axis along z), a mesh's file triangles unscaled.
    pub fn surface(&self) -> Surface {
        let (points, triangles) = match self {
            Solid::Box { half, .. } => Cuboid::new(Vector::new(half[0], half[1], half[2])).to_trimesh(),
            Solid::Cylinder {
                radius, half_height, ..
            } => {
                // parry's cylinder stands along its y: a quarter turn about x takes y to z.
                let (points, triangles) = Cylinder::new(*half_height, *radius).to_trimesh(ROUND);
                let turned = points.iter().map(|p| Point::new(p.x, -p.z, p.y)).collect();
                (turned, triangles)
            }
            Solid::Capsule {
                radius, half_length, ..
            } => Capsule::new_z(*half_length, *radius).to_trimesh(ROUND, RINGS),
            Solid::Sphere { radius, .. } => Ball::new(*radius).to_trimesh(ROUND, RINGS),
            Solid::Convex { hull, .. } => hull.to_trimesh(),
            Solid::Mesh { mesh, .. } => (mesh.trimesh.vertices().to_vec(), mesh.trimesh.indices().to_vec()),
        };
        Surface {
            vertices: points.iter().map(|p| [p.x, p.y, p.z]).collect(),
            triangles,
        }
    }

    /// Where [`Solid::surface`] goes in the world: `world = A local + b`, as the rows
    /// `[A | b]` (a mesh's scale is in `A`).
    pub fn placement(&self) -> [[f64; 4]; 3] {
        let (frame, scale) = match self {
            Solid::Sphere { centre, .. } => {
                return [
                    [1.0, 0.0, 0.0, centre[0]],
                    [0.0, 1.0, 0.0, centre[1]],
                    [0.0, 0.0, 1.0, centre[2]],
                ];
            }
            Solid::Mesh { frame, scale, .. } => (frame, *scale),
            Solid::Box { frame, .. }
            | Solid::Cylinder { frame, .. }
            | Solid::Capsule { frame, .. }
            | Solid::Convex { frame, .. } => (frame, 1.0),
        };
        let r = frame.rotation();
        let o = frame.origin();
        std::array::from_fn(|i| [r[i][0] * scale, r[i][1] * scale, r[i][2] * scale, o[i]])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn placed(solid: &Solid, p: [f64; 3]) -> [f64; 3] {
        let a = solid.placement();
        std::array::from_fn(|i| a[i][0] * p[0] + a[i][1] * p[1] + a[i][2] * p[2] + a[i][3])
    }

    /// Every vertex drawn lies on the surface parry's queries see (within 1 um), for a turned
    /// box, a tilted cylinder, a capsule and a sphere.
    #[test]
    fn drawn_vertices_lie_on_the_solid_parry_queries() {
        let frame = Frame::new([0.1, -0.2, 0.3], [0.3, -0.4, 1.1]);
        let solids = [
            Solid::Box {
                frame,
                half: [0.05, 0.02, 0.01],
            },
            Solid::Cylinder {
                frame,
                radius: 0.03,
                half_height: 0.07,
            },
            Solid::Capsule {
                frame,
                radius: 0.02,
                half_length: 0.05,
            },
            Solid::Sphere {
                centre: [0.2, 0.1, 0.0],
                radius: 0.04,
            },
        ];
        for solid in &solids {
            let surface = solid.surface();
            assert!(surface.triangles.len() >= 12, "{solid:?}");
            for v in &surface.vertices {
                let p = placed(solid, *v);
                // The nearest point of the surface (inside or out) is the vertex itself.
                let q = solid.with_parry(|shape| shape.project_point(&solid.pose(), &point(p), false).point);
                let gap = ((q.x - p[0]).powi(2) + (q.y - p[1]).powi(2) + (q.z - p[2]).powi(2)).sqrt();
                assert!(gap < 1e-6, "{solid:?}: vertex {p:?} is {gap} m off its surface");
            }
            let mut keys = vec![solid.shape_key(), solid.clone().shape_key()];
            keys.dedup();
            assert_eq!(keys.len(), 1);
        }
    }
}
