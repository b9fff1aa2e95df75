//! Where a solid stands: its frame (an origin and a rotation by intrinsic roll, pitch and yaw),
//! shared by every solid kind, with the changes between the world's coordinates and its own.

use super::*;

/// A solid's frame: where its own origin is, and the rotation from its axes to the world's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The rotation, row-major: `world = rot * local + origin`.
    pub(super) rot: [[f64; 3]; 3],
    pub(super) origin: [f64; 3],
    /// Roll and pitch are 0: the solid only yaws, its top faces stay horizontal.
    pub(super) upright: bool,
}

impl Frame {
    /// The frame at `origin` turned by intrinsic z-y'-x'' angles `[roll, pitch, yaw]`:
    /// `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub fn new(origin: [f64; 3], [roll, pitch, yaw]: [f64; 3]) -> Frame {
        let (sy, cy) = if yaw == 0.0 { (0.0, 1.0) } else { yaw.sin_cos() };
        let (sp, cp) = if pitch == 0.0 { (0.0, 1.0) } else { pitch.sin_cos() };
        let (sr, cr) = if roll == 0.0 { (0.0, 1.0) } else { roll.sin_cos() };
        Frame {
            rot: [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ],
            origin,
            upright: roll == 0.0 && pitch == 0.0,
        }
    }

    /// The frame `inner`, whose origin and rotation are given in this frame, in the world: a
    /// solid standing in a `frame` of the file.
    pub fn then(&self, inner: &Frame) -> Frame {
        let (a, b) = (&self.rot, &inner.rot);
        let mut rot = [[0.0; 3]; 3];
        for (i, row) in rot.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
            }
        }
        Frame {
            rot,
            origin: self.to_world(inner.origin),
            upright: self.upright && inner.upright,
        }
    }

    /// The rotation matrix (world from local).
    pub fn rotation(&self) -> [[f64; 3]; 3] {
        self.rot
    }

    /// The frame's origin in the world.
    pub fn origin(&self) -> [f64; 3] {
        self.origin
    }

    /// The frame as a parry pose.
    pub fn pose(&self) -> Pose {
        let r = &self.rot;
        let m = Matrix3::new(
            r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
        );
        let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m));
        Pose::from_parts(
            Translation3::new(self.origin[0], self.origin[1], self.origin[2]),
            rotation,
        )
    }

    /// A point in the frame, in the world.
    #[inline]
    pub fn to_world(&self, p: [f64; 3]) -> [f64; 3] {
        let r = &self.rot;
        [
            self.origin[0] + r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2],
            self.origin[1] + r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2],
            self.origin[2] + r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2],
        ]
    }

    /// A world point in the frame.
    #[inline]
    pub(super) fn local_point(&self, p: [f64; 3]) -> [f64; 3] {
        self.local_vector([p[0] - self.origin[0], p[1] - self.origin[1], p[2] - self.origin[2]])
    }

    /// A world direction in the frame.
    #[inline]
    pub(super) fn local_vector(&self, d: [f64; 3]) -> [f64; 3] {
        let r = &self.rot;
        if self.upright {
            // A turn about the vertical only: (cos, sin) in the first column.
            let (c, s) = (r[0][0], r[1][0]);
            return [c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]];
        }
        [
            r[0][0] * d[0] + r[1][0] * d[1] + r[2][0] * d[2],
            r[0][1] * d[0] + r[1][1] * d[1] + r[2][1] * d[2],
            r[0][2] * d[0] + r[1][2] * d[1] + r[2][2] * d[2],
        ]
    }
}
