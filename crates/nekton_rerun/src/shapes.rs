//! Static geometry: each link's shape (the one its force models use) and the pool.

use crate::paths;
use glam::{DVec3, Quat, Vec3};
use nekton_core::PoolSpec;
use nekton_core::hydro::Shape;
use nekton_core::hydro::fin::BladeFin;
use rerun::components::FillMode;
use rerun::{
    Boxes3D, Capsules3D, Color, Cylinders3D, Ellipsoids3D, LineStrips3D, Quaternion, RecordingStream,
    RecordingStreamResult,
};

/// Colour of the pool's floor: translucent tile blue.
const POOL_COLOR: [u8; 4] = [120, 170, 210, 60];
/// Colour of the edges of the walls and the lid.
const POOL_EDGE_COLOR: [u8; 4] = [90, 140, 190, 220];

/// rerun draws capsules and cylinders along +z; ours lie along body x: a quarter turn about y.
fn z_to_x() -> Quaternion {
    Quaternion::from_xyzw(Quat::from_rotation_y(std::f32::consts::FRAC_PI_2).to_array())
}

fn f32x3(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

/// Logs a link's shape (static, in the link's frame: centred on its centre of mass).
pub(crate) fn log_link_shape(
    rec: &RecordingStream,
    robot: &str,
    link: &str,
    shape: &Shape,
    color: Color,
) -> RecordingStreamResult<()> {
    let path = paths::shape(robot, link);
    match *shape {
        Shape::Sphere { radius } => rec.log_static(
            path,
            &Ellipsoids3D::from_radii([radius as f32]).with_colors([color]).with_fill_mode(FillMode::Solid),
        ),
        Shape::Ellipsoid { semi_axes } => rec.log_static(
            path,
            &Ellipsoids3D::from_half_sizes([f32x3(semi_axes)]).with_colors([color]).with_fill_mode(FillMode::Solid),
        ),
        Shape::Box { half_extents } => rec.log_static(
            path,
            &Boxes3D::from_half_sizes([f32x3(half_extents)]).with_colors([color]).with_fill_mode(FillMode::Solid),
        ),
        Shape::Cylinder { radius, length } => rec.log_static(
            path,
            &Cylinders3D::from_lengths_and_radii([length as f32], [radius as f32])
                .with_quaternions([z_to_x()])
                .with_colors([color])
                .with_fill_mode(FillMode::Solid),
        ),
        Shape::Capsule { radius, length } => {
            // rerun's capsule runs from its translation along +z for `length` between the centres
            // of its end caps.
            let straight = (length - 2.0 * radius).max(0.0) as f32;
            rec.log_static(
                path,
                &Capsules3D::from_lengths_and_radii([straight], [radius as f32])
                    .with_translations([Vec3::new(-0.5 * straight, 0.0, 0.0).to_array()])
                    .with_quaternions([z_to_x()])
                    .with_colors([color])
                    .with_fill_mode(FillMode::Solid),
            )
        }
        Shape::Plate { chord, span, thickness } => rec.log_static(
            path,
            &Boxes3D::from_half_sizes([f32x3(DVec3::new(chord, thickness, span) * 0.5)])
                .with_colors([color])
                .with_fill_mode(FillMode::Solid),
        ),
    }
}

/// Logs a blade-element fin as the outline of each of its strips (static, link frame): the
/// planform exactly as the fin model cuts it, each strip `width` along the span and
/// `area / width` along the chord about its centre.
pub(crate) fn log_fin(
    rec: &RecordingStream,
    robot: &str,
    link: &str,
    fin: &BladeFin,
    color: Color,
) -> RecordingStreamResult<()> {
    let chord_axis = fin.normal.cross(fin.span_axis);
    let outlines: Vec<Vec<[f32; 3]>> = fin
        .strips
        .iter()
        .map(|strip| {
            let half_span = fin.span_axis * (0.5 * strip.width);
            let half_chord = chord_axis * (0.5 * strip.area / strip.width);
            [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)]
                .into_iter()
                .map(|(a, b)| f32x3(strip.centre + half_span * a + half_chord * b))
                .collect()
        })
        .collect();
    rec.log_static(paths::fin(robot, link), &LineStrips3D::new(outlines).with_colors([color]))
}

/// Logs the pool's floor, walls and lid (static, world frame).
pub(crate) fn log_pool(rec: &RecordingStream, pool: &PoolSpec) -> RecordingStreamResult<()> {
    let walls = usize::from(pool.walls) * 4;
    for (k, (half, centre)) in pool.boxes().into_iter().enumerate() {
        let name = match k {
            0 => "floor".to_owned(),
            k if k <= walls => format!("wall_{k}"),
            _ => "lid".to_owned(),
        };
        // The floor solid; walls and lid as edges only, so that they neither hide the robots nor
        // catch the mouse in front of them.
        let (fill, [r, g, b, a]) =
            if k == 0 { (FillMode::Solid, POOL_COLOR) } else { (FillMode::MajorWireframe, POOL_EDGE_COLOR) };
        rec.log_static(
            format!("world/pool/{name}"),
            &Boxes3D::from_centers_and_half_sizes([f32x3(centre)], [f32x3(half)])
                .with_colors([Color::from_unmultiplied_rgba(r, g, b, a)])
                .with_fill_mode(fill),
        )?;
    }
    Ok(())
}
