//! Hydrodynamic coefficients from the scene's specs: added-mass matrices (with a line saying on
//! what basis they were taken, for `nekton inspect`) and drag laws for the scene's water.

use crate::error::SceneError;
use crate::values::{AddedMassBasis, AddedMassSpec, Checker, DragSpec, Vec3Spec};
use glam::DVec3;
use nekton_core::DragLaw;
use nekton_hydro::added_mass::{self, LambFactors};
use nekton_hydro::drag::{DragStrip, QuadraticDrag, SlenderDrag};
use nekton_hydro::{AddedMassMatrices, Shape};

/// What `Auto` means for each shape.
fn auto_basis(shape: &Shape) -> &'static str {
    match shape {
        Shape::Sphere { .. } => "sphere, 1/2 rho V",
        Shape::Ellipsoid { .. } => "general-ellipsoid integrals on the displaced water",
        Shape::Box { .. } | Shape::Capsule { .. } => "general-ellipsoid integrals on the enclosing ellipsoid",
        Shape::Cylinder { .. } => "long-cylinder strip theory",
        Shape::Plate { .. } => "flat-plate strip theory, k from the aspect ratio (Brennen 1982)",
    }
}

impl AddedMassSpec {
    /// The added-mass matrices of a link with this spec, and the basis they were taken on.
    pub fn build(
        &self,
        c: &Checker<'_>,
        shape: &Shape,
        rho: f64,
        mass: f64,
        inertia: DVec3,
    ) -> Result<(AddedMassMatrices, String), SceneError> {
        Ok(match *self {
            AddedMassSpec::Auto => (added_mass::for_shape(rho, shape), auto_basis(shape).to_owned()),
            AddedMassSpec::Off => (AddedMassMatrices::ZERO, "none".to_owned()),
            AddedMassSpec::Lamb { basis } => {
                let r = shape.enclosing_ellipsoid();
                if (r.y - r.z).abs() > 1e-9 * r.y || r.x <= r.y {
                    return Err(c.error(
                        "added_mass",
                        format!(
                            "Lamb's factors need a prolate spheroid (x semi-axis > y = z), got semi-axes {:?}",
                            r.to_array()
                        ),
                    ));
                }
                match basis {
                    AddedMassBasis::DisplacedWater => (
                        added_mass::prolate_spheroid(rho, r.x, r.y),
                        "Lamb's prolate-spheroid factors on the displaced water".to_owned(),
                    ),
                    AddedMassBasis::BodyMass => (
                        LambFactors::prolate_spheroid(r.x, r.y).on_basis(mass, inertia.z),
                        "Lamb's prolate-spheroid factors on the link's own mass and I_z (paper 002)".to_owned(),
                    ),
                }
            }
            AddedMassSpec::Ellipsoid => (
                added_mass::ellipsoid(rho, shape.enclosing_ellipsoid()),
                "general-ellipsoid integrals on the displaced water".to_owned(),
            ),
            AddedMassSpec::Plate { k } => {
                let Shape::Plate { chord, span, .. } = *shape else {
                    return Err(c.error("added_mass", "plate added mass needs a Plate shape"));
                };
                let k = match k {
                    Some(k) => c.positive("added_mass.k", k)?,
                    None => added_mass::rectangular_plate_factor(span / chord),
                };
                (added_mass::flat_plate(rho, chord, span, k), format!("flat-plate strip theory, k = {k:.4}"))
            }
            AddedMassSpec::Lateral { depth, width } => {
                for (i, v) in [depth.0, depth.1, width.0, width.1].into_iter().enumerate() {
                    if !(v.is_finite() && v >= 0.0) {
                        return Err(
                            c.error("added_mass", format!("expected depths and widths >= 0, got {v} (entry {i})"))
                        );
                    }
                }
                (
                    nekton_hydro::reactive::lateral_strip_added_mass(rho, shape.length(), depth, width),
                    format!(
                        "Lighthill's lateral added mass, depth {} -> {} m, width {} -> {} m",
                        depth.0, depth.1, width.0, width.1
                    ),
                )
            }
            AddedMassSpec::Explicit { translational, rotational } => {
                let t = c.finite_vec("added_mass.translational", translational)?;
                let r = c.finite_vec("added_mass.rotational", rotational)?;
                if t.min_element() < 0.0 || r.min_element() < 0.0 {
                    return Err(c.error("added_mass", "expected added-mass diagonals >= 0"));
                }
                (AddedMassMatrices { translational: t, rotational: r }, "given in the scene".to_owned())
            }
        })
    }
}

/// The drag laws of a link, with their coefficients for water of density `rho`.
pub fn drag_laws(specs: &[DragSpec], c: &Checker<'_>, shape: &Shape, rho: f64) -> Result<Vec<DragLaw>, SceneError> {
    specs.iter().enumerate().map(|(i, d)| drag_law(d, c, i, shape, rho)).collect()
}

fn drag_law(spec: &DragSpec, c: &Checker<'_>, i: usize, shape: &Shape, rho: f64) -> Result<DragLaw, SceneError> {
    let key = format!("drag[{i}]");
    let non_negative_vec = |v: Vec3Spec, what: &str| -> Result<DVec3, SceneError> {
        let d = c.finite_vec(&key, v)?;
        if d.min_element() < 0.0 {
            return Err(c.error(&key, format!("expected {what} >= 0, got {v:?}")));
        }
        Ok(d)
    };
    Ok(match spec {
        DragSpec::Quadratic { cd, area, angular } => {
            let cd = non_negative_vec(*cd, "drag coefficients")?;
            let area = match area {
                Some(a) => non_negative_vec(*a, "areas")?,
                None => shape.projected_areas(),
            };
            let mut q = QuadraticDrag::from_coefficients(rho, cd, area);
            q.angular = non_negative_vec(*angular, "rotational coefficients")?;
            DragLaw::Quadratic(q)
        }
        DragSpec::Lumped { tangential, normal } => DragLaw::Quadratic(QuadraticDrag::lumped(
            c.non_negative(&key, *tangential)?,
            c.non_negative(&key, *normal)?,
        )),
        DragSpec::Slender { c_f, c_d } => {
            let h = shape.half_extents();
            DragLaw::Slender(SlenderDrag::for_link(
                rho,
                h.x,
                h.y,
                h.z,
                c.non_negative(&key, *c_f)?,
                c.non_negative(&key, *c_d)?,
            ))
        }
        DragSpec::Strips { strips } => {
            let mut out = Vec::with_capacity(strips.len());
            for s in strips {
                let centre = c.finite_vec(&key, s.centre)?;
                let coefficients =
                    0.5 * rho * non_negative_vec(s.cd, "drag coefficients")? * non_negative_vec(s.area, "areas")?;
                out.push(DragStrip { centre, coefficients });
            }
            DragLaw::Strips(out)
        }
        DragSpec::Stokes { radius } => DragLaw::Stokes(c.positive(&key, *radius)?),
    })
}

/// The blade-element fin of a link, checked: a positive finite outline with an area, unit span
/// and normal axes at right angles, at least one strip, a table increasing in angle.
pub fn build_fin(spec: &crate::values::FinSpec, c: &Checker<'_>) -> Result<nekton_hydro::fin::BladeFin, SceneError> {
    use crate::values::{LawSpec, PlanformSpec};
    use nekton_hydro::fin::{BladeFin, CoefficientLaw, Planform};
    let planform = match &spec.planform {
        PlanformSpec::Rectangle { span, chord } => {
            Planform::Rectangle { span: c.positive("fin", *span)?, chord: c.positive("fin", *chord)? }
        }
        PlanformSpec::Trapezoid { span, root_chord, tip_chord } => Planform::Trapezoid {
            span: c.positive("fin", *span)?,
            root_chord: c.non_negative("fin", *root_chord)?,
            tip_chord: c.non_negative("fin", *tip_chord)?,
        },
        PlanformSpec::Polygon { points } => {
            if points.len() < 3 || points.iter().any(|p| !(p.0.is_finite() && p.1.is_finite())) {
                return Err(c.error("fin", "expected a polygon of at least three finite points"));
            }
            Planform::Polygon(points.clone())
        }
    };
    if spec.strips == 0 {
        return Err(c.error("fin", "expected at least one strip"));
    }
    let area = planform.area(spec.strips.max(100));
    if area.is_nan() || area <= 1e-12 {
        return Err(c.error("fin", format!("the fin has zero area ({area} m^2): expected a positive span and chord")));
    }
    let span_axis = c.unit_vec("fin", spec.span_axis)?;
    let normal = c.unit_vec("fin", spec.normal)?;
    if span_axis.dot(normal).abs() > 1e-6 {
        return Err(c.error("fin", "expected the fin's normal at right angles to its span axis"));
    }
    let law = match &spec.law {
        LawSpec::FlatPlate { cn_max, cd0 } => {
            CoefficientLaw::FlatPlate { cn_max: c.positive("fin", *cn_max)?, cd0: c.non_negative("fin", *cd0)? }
        }
        LawSpec::ThinAirfoil { aspect_ratio, cd0, oswald, stall_deg, cn_max } => CoefficientLaw::ThinAirfoil {
            aspect_ratio: c.positive("fin", *aspect_ratio)?,
            cd0: c.non_negative("fin", *cd0)?,
            oswald: c.positive("fin", *oswald)?,
            stall: c.positive("fin", *stall_deg)?.to_radians(),
            cn_max: c.positive("fin", *cn_max)?,
        },
        LawSpec::Labriform => CoefficientLaw::Labriform,
        LawSpec::LabriformAsPrinted => CoefficientLaw::LabriformAsPrinted,
        LawSpec::Table { rows } => {
            if rows.is_empty()
                || rows.windows(2).any(|w| w[1].0 <= w[0].0)
                || rows.iter().any(|r| !r.1.is_finite() || !r.2.is_finite())
            {
                return Err(c.error("fin", "expected a table of finite rows strictly increasing in angle"));
            }
            CoefficientLaw::Table(rows.iter().map(|r| (r.0.to_radians(), r.1, r.2)).collect())
        }
    };
    Ok(BladeFin::new(&planform, c.finite_vec("fin", spec.root)?, span_axis, normal, law, spec.strips))
}
