//! Nekton's validation cases as a library (docs/validation.md): each [`Case`] runs its shipped
//! scenes (built in) through the engine and returns its [`Check`]s, each a simulated number
//! against a literal from the case's source, held to the case's band. `nekton validate` runs them
//! all and writes a Markdown report; the integration tests run the same cases and assert that
//! every check passes. Every case of docs/validation.md is here (A1-A9, B1-B5, C1-C6).
//!
mod cases;
mod check;
mod report;
mod run;

pub use check::{Band, Check};
pub use report::markdown;

use nekton_scene::Registry;
use thiserror::Error;

/// Why a case could not give its checks.
#[derive(Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum ValidateError {
    /// A case named a scene that is not built in.
    #[error("no built-in scene {path}")]
    NoScene {
        /// The scene's path.
        path: &'static str,
    },
    /// A scene did not read or build.
    #[error("{path}: {message}")]
    Scene {
        /// The scene's path.
        path: &'static str,
        /// The loader's or the engine's message.
        message: String,
    },
    /// A run diverged.
    #[error("{path} diverged: {message}")]
    Diverged {
        /// The scene's path.
        path: &'static str,
        /// The divergence.
        message: String,
    },
    /// Something the case reads is not in the scene.
    #[error("the case needs {what}")]
    Missing {
        /// What.
        what: String,
    },
}

impl ValidateError {
    fn scene(path: &'static str, error: &dyn std::fmt::Display) -> Self {
        Self::Scene { path, message: error.to_string() }
    }
}

/// One entry of the validation table: its cases, source, scenes and how to run it.
pub struct Case {
    /// The case ids it gives checks for (`A1`; `C1, B1, B2` when one run serves several).
    pub ids: &'static str,
    /// What it is.
    pub title: &'static str,
    /// Where the expected values come from.
    pub source: &'static str,
    /// The scenes it runs.
    pub scenes: &'static str,
    /// Runs it.
    run: fn(&Registry) -> Result<Vec<Check>, ValidateError>,
}

impl Case {
    /// Each case id it gives checks for.
    pub fn each_id(&self) -> impl Iterator<Item = &'static str> {
        self.ids.split(", ")
    }

    /// Runs the case's scenes and returns its checks.
    ///
    /// # Errors
    /// A scene that does not read or build, a run that diverges, or a quantity the scene lacks.
    pub fn run(&self, registry: &Registry) -> Result<Vec<Check>, ValidateError> {
        (self.run)(registry)
    }
}

/// Every case the library runs, in docs/validation.md's order.
#[must_use]
pub fn cases() -> Vec<Case> {
    use cases::{closed_form as a, lighthill as l, papers as p, rower, sealion};
    let case = |ids, title, source, scenes, run| Case { ids, title, source, scenes, run };
    vec![
        case(
            "A1",
            "released spheres: the added-mass acceleration",
            "Lamb (1932), the sphere's added mass; Newton's second law",
            "scenes/a1_sphere_release.ron",
            a::a1,
        ),
        case(
            "A2",
            "falling sphere with quadratic drag",
            "the closed-form quadratic-drag fall (physics sections 1.1, 2.2)",
            "scenes/a2_falling_sphere.ron",
            a::a2,
        ),
        case(
            "A3",
            "pendulum in water",
            "the pendulum with buoyancy and quadratic damping (physics sections 1.1, 2.2, 5)",
            "scenes/a3_pendulum.ron",
            a::a3,
        ),
        case(
            "A4",
            "Lamb's k-factors",
            "Lamb (1932); Lamb (1918), the published table",
            "scenes/a4_lamb_factors.ron",
            a::a4,
        ),
        case(
            "A5",
            "spheroid added-mass matrix, two routes",
            "Lamb (1932); Tuckerman (1925) and MuJoCo's documentation for the integrals",
            "scenes/a5_spheroid_added_mass.ron",
            a::a5,
        ),
        case(
            "A6",
            "the labriform robot's body",
            "paper 002, Table II and eqs. 24-35",
            "scenes/a6_labriform_body.ron",
            a::a6,
        ),
        case(
            "A7",
            "roll period of a cylinder",
            "hydrostatics (physics section 5); Newman (1977), the cylinder's added mass",
            "scenes/a7_cylinder_roll.ron",
            a::a7,
        ),
        case("A8", "light flat plate", "physics section 2.8; Newton's second law", "scenes/a8_light_plate.ron", a::a8),
        case(
            "A9",
            "Lighthill's thrust on a towed body, prescribed and on a towing rig",
            "Lighthill (1960), small-amplitude thrust and efficiency; Lighthill (1971)",
            "scenes/a9_lighthill_towed.ron, scenes/a9_lighthill_towed_rig.ron",
            l::a9,
        ),
        case(
            "C1, B1, B2",
            "paper 000's fish against tail-beat frequency",
            "paper 000, Table 3; St and A/L bands of swimming fish",
            "scenes/p000_three_link_fish.ron",
            p::c1_b1_b2,
        ),
        case(
            "C2",
            "rigid-body fitting errs less than curve fitting",
            "paper 000, Table 4",
            "scenes/p000_three_link_fish.ron",
            p::c2,
        ),
        case("C3, B3", "paper 002's rower", "paper 002, Table III", "scenes/p002_labriform_rower.ron", rower::c3_b3),
        case(
            "B4",
            "carangiform is the cheaper",
            "paper 003, section 3",
            "scenes/p003_anguilliform.ron, scenes/p003_carangiform.ron",
            p::b4,
        ),
        case(
            "B5",
            "a smooth gait switch",
            "paper 003, section 3; physics section 7.9",
            "scenes/p003_combined.ron",
            p::b5,
        ),
        case(
            "C4, C5",
            "SEAMOUR's characteristic stroke, without and with pelvis actuation",
            "paper 004, Table II and section 3.2",
            "scenes/p004_sealion.ron, scenes/p004_sealion_pelvis.ron",
            sealion::c4_c5,
        ),
        case(
            "C6",
            "SEAMOUR's head and pelvis manoeuvres",
            "paper 004, sections 3.10-3.11",
            "scenes/p004_sealion_pitch_manoeuvre.ron, scenes/p004_sealion_yaw_manoeuvre.ron",
            sealion::c6,
        ),
    ]
}
