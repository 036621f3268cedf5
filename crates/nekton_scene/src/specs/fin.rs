//! A blade-element fin as written in a scene, and the fin it builds.

use crate::checker::{Checker, Vec3Spec};
use crate::error::SceneError;
use nekton_core::rules;
use serde::Deserialize;

/// A blade-element fin on a link, as written in a scene.
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FinSpec {
    /// Outline.
    pub planform: PlanformSpec,
    /// Root point in the link's frame, relative to its centre of mass, m.
    #[serde(default)]
    pub root: Vec3Spec,
    /// Span direction, link frame.
    pub span_axis: Vec3Spec,
    /// Normal of the fin's plane, link frame (perpendicular to the span).
    pub normal: Vec3Spec,
    /// Coefficient law.
    pub law: LawSpec,
    /// Strips along the span (default 10).
    #[serde(default = "ten")]
    pub strips: usize,
}

fn ten() -> usize {
    10
}

/// A fin's outline.
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum PlanformSpec {
    /// `Rectangle(span: .., chord: ..)`, m.
    Rectangle {
        /// Span, m.
        span: f64,
        /// Chord, m.
        chord: f64,
    },
    /// `Trapezoid(span: .., root_chord: .., tip_chord: ..)`, m.
    Trapezoid {
        /// Span, m.
        span: f64,
        /// Root chord, m.
        root_chord: f64,
        /// Tip chord, m.
        tip_chord: f64,
    },
    /// `Polygon(points: [(s, c), ...])`: along the span from the root, along the chord, m.
    Polygon {
        /// Vertices.
        points: Vec<(f64, f64)>,
    },
}

/// A fin's coefficient law.
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum LawSpec {
    /// `FlatPlate(cn_max: .., cd0: ..)`.
    FlatPlate {
        /// Peak normal-force coefficient.
        cn_max: f64,
        /// Drag at zero incidence.
        #[serde(default)]
        cd0: f64,
    },
    /// `ThinAirfoil(aspect_ratio: .., cd0: .., oswald: .., stall_deg: .., cn_max: ..)`.
    ThinAirfoil {
        /// Aspect ratio.
        aspect_ratio: f64,
        /// Drag at zero lift.
        cd0: f64,
        /// Oswald efficiency (default 0.9).
        #[serde(default = "oswald")]
        oswald: f64,
        /// Stall angle, degrees.
        stall_deg: f64,
        /// Past stall: the plate law's peak normal-force coefficient.
        cn_max: f64,
    },
    /// Paper 002's law read as Deng's normal/tangential fit.
    Labriform,
    /// Paper 002's eq. 21 as printed (for comparison only).
    LabriformAsPrinted,
    /// `Table(rows: [(alpha_deg, C_L, C_D), ...])`, alpha increasing.
    Table {
        /// Rows.
        rows: Vec<(f64, f64, f64)>,
    },
    /// `Sided(front: LAW, back: LAW)`: one law where the water meets the face the fin's `normal`
    /// points out of, another where it meets the other face (a cupped fin).
    Sided {
        /// Where the water meets the front face.
        front: Box<LawSpec>,
        /// Where it meets the back face.
        back: Box<LawSpec>,
    },
    /// `Scaled(law: LAW, factor: ..)`: a law's lift and drag coefficients times `factor`.
    Scaled {
        /// The law.
        law: Box<LawSpec>,
        /// The factor, at least 0.
        factor: f64,
    },
}

fn oswald() -> f64 {
    0.9
}

/// The blade-element fin of a link, checked: a positive finite outline with an area, unit span
/// and normal axes at right angles, at least one strip, a table increasing in angle.
pub fn build_fin(spec: &FinSpec, c: &Checker<'_>) -> Result<nekton_hydro::fin::BladeFin, SceneError> {
    use nekton_hydro::fin::{BladeFin, Planform};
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
            c.rule("fin.planform", rules::count(points.len(), 3, rules::MAX_POLYGON_POINTS, "polygon points"))?;
            if points.iter().any(|p| !(p.0.is_finite() && p.1.is_finite())) {
                return Err(c.error("fin", "expected a polygon of finite points"));
            }
            Planform::Polygon(points.clone())
        }
    };
    c.rule("fin.strips", rules::strips(spec.strips))?;
    let area = planform.area(spec.strips.max(100));
    if area.is_nan() || area <= 1e-12 {
        return Err(c.error("fin", format!("the fin has zero area ({area} m^2): expected a positive span and chord")));
    }
    let span_axis = c.unit_vec("fin", spec.span_axis)?;
    let normal = c.unit_vec("fin", spec.normal)?;
    if span_axis.dot(normal).abs() > 1e-6 {
        return Err(c.error("fin", "expected the fin's normal at right angles to its span axis"));
    }
    let law = build_law(&spec.law, c)?;
    Ok(BladeFin::new(&planform, c.finite_vec("fin", spec.root)?, span_axis, normal, law, spec.strips))
}

/// A fin's coefficient law, checked (errors at the field `fin`).
fn build_law(spec: &LawSpec, c: &Checker<'_>) -> Result<nekton_hydro::fin::CoefficientLaw, SceneError> {
    use nekton_hydro::fin::CoefficientLaw;
    Ok(match spec {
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
        LawSpec::Sided { front, back } => {
            CoefficientLaw::Sided { front: Box::new(build_law(front, c)?), back: Box::new(build_law(back, c)?) }
        }
        LawSpec::Scaled { law, factor } => {
            CoefficientLaw::Scaled { law: Box::new(build_law(law, c)?), factor: c.non_negative("fin", *factor)? }
        }
    })
}
