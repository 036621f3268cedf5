//! Which body axis a shape's axis lies along: both importers keep a link on its robot's axes, so a
//! geom or inertial frame may only swap or flip them.

use glam::{DMat3, DQuat, DVec3};

/// How close to an axis a direction or a rotation's column must be (relative).
pub(crate) const AXIS_TOLERANCE: f64 = 1e-9;

/// `direction` lies along the x axis (either way).
pub(crate) fn along_x(direction: DVec3) -> bool {
    let length = direction.length();
    length > 0.0 && (direction.y.abs() + direction.z.abs()) <= AXIS_TOLERANCE * length
}

/// The sizes along the body's axes of a geom turned by `rotation`, if it only swaps or flips the
/// axes.
pub(crate) fn permuted(size: [f64; 3], rotation: DQuat) -> Option<DVec3> {
    let matrix = DMat3::from_quat(rotation.normalize());
    let mut sides = [f64::NAN; 3];
    for (j, column) in [matrix.x_axis, matrix.y_axis, matrix.z_axis].iter().enumerate() {
        let k = (0..3).find(|&k| (column[k].abs() - 1.0).abs() <= AXIS_TOLERANCE)?;
        sides[k] = size[j];
    }
    sides.iter().all(|s| !s.is_nan()).then(|| DVec3::from_array(sides))
}
