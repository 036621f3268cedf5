//! A body's geom as a Nekton link: its shape along the link's x axis, its centre in the body's
//! frame, and the body's mass and principal inertia (from the geom's density or mass, as MuJoCo's
//! `inertiafromgeom`, or from the body's `<inertial>`).

use super::prepass::BodyPlace;
use crate::axes::{AXIS_TOLERANCE, along_x, permuted};
use crate::error::{ImportError, Place};
use glam::{DQuat, DVec3};
use mjcf_rs::body::{Body, Geom, GeomType, InertiaSpec};
use mjcf_rs::compiler::{Compiler, InertiaFromGeom};
use nekton_hydro::Shape;

/// MuJoCo's default geom density, kg/m^3.
const DEFAULT_DENSITY: f64 = 1000.0;

/// What a body becomes as a link.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LinkGeometry {
    /// The geom's shape, along the link's x for a capsule or cylinder.
    pub shape: Shape,
    /// The link's centre of mass in the body's frame, m (the geom's centre).
    pub centre: DVec3,
    /// Mass, kg.
    pub mass: f64,
    /// Principal inertia about the centre of mass, body axes, kg m^2.
    pub inertia: DVec3,
    /// Where the mass came from, for `nekton inspect`.
    pub mass_from: String,
}

/// The link `body` becomes: one geom (its shape), the mass from it or from `<inertial>`.
pub(crate) fn link_geometry(body: &Body, place: &BodyPlace, compiler: &Compiler) -> Result<LinkGeometry, ImportError> {
    let geom = match (body.geoms.as_slice(), place.geoms.as_slice()) {
        ([geom], [_]) => geom,
        ([], _) => return Err(ImportError::at(&place.place, "expected one <geom> in the body (its shape), got none")),
        (geoms, _) => {
            return Err(ImportError::at(
                place.geoms.get(1).map_or(&place.place, |g| &g.place),
                format!(
                    "expected one <geom> per body (a link has one shape), got {}: bodies of several geoms are not \
                     imported yet",
                    geoms.len()
                ),
            ));
        }
    };
    let geom_place = &place.geoms[0].place;
    let (shape, centre) = shape_in_body(geom, geom_place)?;
    let use_inertial = match compiler.inertia_from_geom {
        InertiaFromGeom::True => false,
        InertiaFromGeom::False => true,
        InertiaFromGeom::Auto => body.inertial.is_some(),
    };
    let (mass, inertia, mass_from) = if use_inertial {
        let Some(inertial) = &body.inertial else {
            return Err(ImportError::at(
                &place.place,
                "expected an <inertial> (the compiler's inertiafromgeom=\"false\" takes no mass from geoms)",
            ));
        };
        let inertial_place = place.inertial.as_ref().unwrap_or(&place.place);
        let inertia = principal(&inertial.inertia, inertial.pose.rotation, inertial_place)?;
        let offset = inertial.pose.translation - centre;
        if offset.length() > AXIS_TOLERANCE * (1.0 + centre.length()) {
            return Err(ImportError::at(
                inertial_place,
                format!(
                    "the centre of mass ({}, {}, {}) is off the geom's centre ({}, {}, {}): a link's shape sits at its \
                     centre of mass, and bodies whose geom is elsewhere are not imported yet",
                    inertial.pose.translation.x,
                    inertial.pose.translation.y,
                    inertial.pose.translation.z,
                    centre.x,
                    centre.y,
                    centre.z
                ),
            ));
        }
        (inertial.mass, inertia, format!("{inertial_place}"))
    } else {
        let (mass, how) = match geom.mass {
            Some(mass) => (mass, "its mass".to_owned()),
            None => {
                let density = geom.density.unwrap_or(DEFAULT_DENSITY);
                (density * shape.volume(), format!("density {density} kg/m^3"))
            }
        };
        (mass, shape.solid_inertia(mass), format!("{geom_place} ({how})"))
    };
    if !(mass.is_finite() && mass > 0.0) {
        return Err(ImportError::at(
            &place.place,
            format!("expected a positive mass, got {mass} kg (from {mass_from}): a moving body needs one"),
        ));
    }
    if !(inertia.is_finite() && inertia.min_element() > 0.0) {
        return Err(ImportError::at(
            &place.place,
            format!("expected positive principal moments, got ({}, {}, {}) kg m^2", inertia.x, inertia.y, inertia.z),
        ));
    }
    Ok(LinkGeometry { shape, centre, mass, inertia, mass_from })
}

/// The geom's shape as Nekton's (along x) and its centre in the body's frame.
fn shape_in_body(geom: &Geom, here: &Place) -> Result<(Shape, DVec3), ImportError> {
    let size = geom.size;
    for (i, s) in size.iter().enumerate() {
        if !s.is_finite() || *s < 0.0 {
            return Err(ImportError::at(here, format!("`size`[{i}]: expected a finite size >= 0, got {s}")));
        }
    }
    let positive = |value: f64, what: &str| {
        if value > 0.0 { Ok(value) } else { Err(ImportError::at(here, format!("expected {what} > 0, got {value}"))) }
    };
    let long = matches!(geom.type_, GeomType::Capsule | GeomType::Cylinder);
    let (centre, rotation, half_length) = match geom.fromto {
        Some(ends) if long => {
            let (a, b) = (DVec3::new(ends[0], ends[1], ends[2]), DVec3::new(ends[3], ends[4], ends[5]));
            let axis = b - a;
            if !along_x(axis) {
                return Err(ImportError::at(
                    here,
                    format!(
                        "`fromto` runs along ({}, {}, {}): a link's capsule or cylinder lies along its body's x axis, \
                         and other directions are not imported yet",
                        axis.x, axis.y, axis.z
                    ),
                ));
            }
            (0.5 * (a + b), None, 0.5 * axis.length())
        }
        Some(_) => return Err(ImportError::at(here, "`fromto` is read on a capsule or a cylinder only")),
        None => (geom.pose.translation, Some(geom.pose.rotation), size[1]),
    };
    let shape = match geom.type_ {
        GeomType::Sphere => Shape::Sphere { radius: positive(size[0], "the radius")? },
        GeomType::Capsule | GeomType::Cylinder => {
            if let Some(rotation) = rotation
                && !along_x(rotation * DVec3::Z)
            {
                return Err(ImportError::at(
                    here,
                    "the geom's axis (its frame's z) is not along the body's x: a link's capsule or cylinder lies \
                     along x (write it with `fromto` along x, or rotate it onto x); other directions are not imported \
                     yet",
                ));
            }
            let radius = positive(size[0], "the radius")?;
            let half = positive(half_length, "the half-length")?;
            if geom.type_ == GeomType::Capsule {
                Shape::Capsule { radius, length: 2.0 * (half + radius) }
            } else {
                Shape::Cylinder { radius, length: 2.0 * half }
            }
        }
        GeomType::Ellipsoid | GeomType::Box => {
            let sides = permuted(size, rotation.unwrap_or(DQuat::IDENTITY)).ok_or_else(|| {
                ImportError::at(
                    here,
                    "the geom is turned off the body's axes: a link's box or ellipsoid keeps them, and turned geoms \
                     are not imported yet",
                )
            })?;
            for (i, s) in sides.to_array().iter().enumerate() {
                positive(*s, &format!("`size`[{i}]"))?;
            }
            if geom.type_ == GeomType::Box {
                Shape::Box { half_extents: sides }
            } else {
                Shape::Ellipsoid { semi_axes: sides }
            }
        }
        GeomType::Mesh => {
            return Err(ImportError::at(
                here,
                "mesh geoms are not imported yet: give the body a primitive geom (sphere, capsule, ellipsoid, \
                 cylinder, box) of the mesh's size",
            ));
        }
        other => return Err(ImportError::at(here, format!("a {other:?} geom cannot be a robot's link"))),
    };
    Ok((shape, centre))
}

/// The principal moments of an `<inertial>`, on the body's axes.
fn principal(inertia: &InertiaSpec, rotation: DQuat, here: &Place) -> Result<DVec3, ImportError> {
    let diagonal = match *inertia {
        InertiaSpec::Diagonal(d) => d,
        InertiaSpec::Full([xx, yy, zz, xy, xz, yz]) => {
            let scale = xx.abs().max(yy.abs()).max(zz.abs());
            if [xy, xz, yz].iter().any(|p| p.abs() > AXIS_TOLERANCE * scale) {
                return Err(ImportError::at(
                    here,
                    "`fullinertia` has products of inertia: a link's principal axes are its body's, and others are not \
                     imported yet",
                ));
            }
            [xx, yy, zz]
        }
    };
    permuted(diagonal, rotation).ok_or_else(|| {
        ImportError::at(
            here,
            "the inertial frame is turned off the body's axes: turned inertial frames are not imported yet",
        )
    })
}
