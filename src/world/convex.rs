//! A convex hull: built once from its points (shared by every particle whose points are known
//! numbers); its contacts are parry's shape cast and its upper surface parry's ray cast.

use super::*;

/// The hull of points and its bound, or `None` if it has no volume.
pub(super) fn hull(points: &[[f64; 3]]) -> Option<(Arc<ConvexPolyhedron>, f64)> {
    if points.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    let pts: Vec<Point> = points.iter().map(|p| point(*p)).collect();
    let hull = ConvexPolyhedron::from_convex_hull(&pts)?;
    let bound = points.iter().map(|p| norm(*p)).fold(0.0, f64::max);
    Some((Arc::new(hull), bound))
}

/// The hull's points, in the world.
pub(super) fn outline_points(frame: &Frame, hull: &ConvexPolyhedron) -> Vec<[f64; 3]> {
    hull.points().iter().map(|p| frame.to_world([p.x, p.y, p.z])).collect()
}
