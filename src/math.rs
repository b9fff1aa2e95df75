//! One vocabulary for geometry: points, vectors and poses are nalgebra's (the types parry 0.25 is
//! built on), in metres and radians. Conversions to other libraries happen here only.

pub type Point = nalgebra::Point3<f64>;
pub type Vector = nalgebra::Vector3<f64>;
pub type Pose = nalgebra::Isometry3<f64>;

/// Geometric tolerance (m): contacts within this distance of a surface count as touching it.
pub const EPSILON: f64 = 1e-9;

pub fn point(p: [f64; 3]) -> Point {
    Point::new(p[0], p[1], p[2])
}

pub fn vector(v: [f64; 3]) -> Vector {
    Vector::new(v[0], v[1], v[2])
}
