//! The `labriform` morphology's own parameters, through the path the scene loader takes
//! (`Morphology::build` on the raw `params: (...)` block): what a block builds, the defaults of
//! what it leaves out, and every refusal at its field. The expected numbers are worked by hand
//! from the block's values (the derivations beside them); the block is the whole text here, so a
//! location is its line and column in [`ROWER`].

use super::Labriform;
use glam::DVec3;
use nekton_core::gait::PdGains;
use nekton_core::{DragLaw, JointKind, LinkSpec};
use nekton_hydro::Shape;
use nekton_hydro::drag::QuadraticDrag;
use nekton_hydro::fin::{BladeFin, CoefficientLaw};
use nekton_scene::testing::{ParamsBlock, edit};
use std::f64::consts::PI;

/// Paper 002's rower (`scenes/p002_labriform_rower.ron`) with its required fields only: no
/// `yaw_damping`, `buoyancy_offset`, `thickness`, `cupped` or `strips`, and no servo integral or
/// speed limit. Its fin is 1e-3 m^2 rather than the paper's 8.31e-4 m^2, so that its chord is
/// 1e-3 / 0.05 = 0.02 m and its aspect ratio 2.5, an entry of Patton's table. Its fields are at
/// column 5 of lines 2 (`body`), 3 (`fin`) and 4 (`servo`).
const ROWER: &str = "(
    body: (length: 0.185, width: 0.06, mass: 0.65, axial_cd: 0.2, normal_cd: 1.0),
    fin: (span: 0.05, area: 1.0e-3, mass: 0.00282, mount: (0.04, 0.03, 0.0), law: Labriform),
    servo: (stiffness: 2.0, damping: 0.02, max_torque: 0.353),
)";

/// The rower's blocks, built as the scene loader builds them.
const BLOCK: ParamsBlock<'static> = ParamsBlock::new(&Labriform, "rower");

/// `got` within `relative` of `want`.
fn assert_close(got: f64, want: f64, relative: f64, what: &str) {
    assert!((got - want).abs() <= relative * want.abs(), "{what}: got {got}, expected {want}");
}

fn assert_vec_close(got: DVec3, want: DVec3, what: &str) {
    let tolerance = 1e-9 * want.abs().max_element();
    assert!((got - want).abs().max_element() <= tolerance, "{what}: got {got}, expected {want}");
}

/// The link's one drag law, quadratic.
fn quadratic(link: &LinkSpec) -> QuadraticDrag {
    match link.drag.as_slice() {
        [DragLaw::Quadratic(drag)] => *drag,
        other => panic!("expected one quadratic drag law on {}, got {other:?}", link.name),
    }
}

/// The link's blade-element fin.
fn fin(link: &LinkSpec) -> &BladeFin {
    link.fin.as_ref().unwrap_or_else(|| panic!("{} has a fin", link.name))
}

#[test]
fn paper_002s_block_builds_the_body_and_two_fins_on_shoulder_servos() {
    let body = BLOCK.built(ROWER);
    let names: Vec<&str> = body.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["body", "fin_left", "fin_right"]);
    let masses: Vec<f64> = body.links.iter().map(|l| l.mass).collect();
    assert_eq!(masses, [0.65, 0.00282, 0.00282]);

    // The body: a prolate spheroid of semi-axes L/2 = 0.0925 m and W/2 = 0.03 m, neutral
    // (0.65 kg / 1000 kg/m^3, not the 0.349 kg its spheroid displaces).
    let hull = &body.links[0];
    assert_eq!(hull.shape, Shape::Ellipsoid { semi_axes: DVec3::new(0.0925, 0.03, 0.03) });
    assert_close(hull.volume, 6.5e-4, 1e-12, "body volume");
    // Its solid inertia m/5 (b^2 + b^2, a^2 + b^2, a^2 + b^2) = 0.13 (0.0018, 0.00945625, ...).
    assert_vec_close(hull.inertia, DVec3::new(2.34e-4, 1.2293125e-3, 1.2293125e-3), "body inertia");
    // Paper 002's added mass: Lamb's factors for b/a = 0.03/0.0925 (k1 = 0.11745, k2 = 0.80978,
    // k' = 0.48022, docs/validation.md A6) on the body's own mass, 0.65 kg, and I_z, 1.2293125e-3
    // kg m^2: 0.076344 kg along x, 0.52636 kg across, 5.9035e-4 kg m^2 about y and z.
    let added = hull.added_mass;
    assert_close(added.translational.x, 0.076344, 1e-4, "added mass along x");
    assert_close(added.translational.y, 0.52636, 1e-4, "added mass along y");
    assert_close(added.translational.z, 0.52636, 1e-4, "added mass along z");
    assert_eq!(added.rotational.x, 0.0);
    assert_close(added.rotational.z, 5.9035e-4, 1e-4, "added inertia about z");
    assert_eq!(hull.added_mass_basis, "Lamb's prolate-spheroid factors on the body's own mass and I_z (paper 002)");
    // Quadratic drag, 1/2 rho C_D A on the spheroid's projected areas pi (b^2, a b, a b) =
    // pi (9e-4, 2.775e-3, 2.775e-3) m^2: 500 (0.2, 1.0, 1.0) pi (...) kg/m.
    let drag = quadratic(hull);
    assert_vec_close(drag.linear, DVec3::new(0.09 * PI, 1.3875 * PI, 1.3875 * PI), "body drag");

    // Each fin: a vertical plate 2 mm thick (x), its 0.05 m span out of the side (y), its chord
    // 0.02 m vertical (z), neutral.
    for (index, side) in [(1, 1.0), (2, -1.0)] {
        let plate = &body.links[index];
        assert!(matches!(plate.shape, Shape::Box { .. }), "{}", plate.name);
        assert_vec_close(plate.shape.half_extents(), DVec3::new(0.001, 0.025, 0.01), &plate.name);
        assert_close(plate.volume, 2.82e-6, 1e-12, &plate.name);
        // Plate added mass along its normal (x): k pi rho chord^2 span / 4 with Patton's k = 0.801
        // at span/chord = 2.5: 0.801 pi 1000 0.02^2 0.05 / 4 = 0.004005 pi kg.
        assert_close(plate.added_mass.translational.x, 0.004005 * PI, 1e-9, &plate.name);
        assert_eq!((plate.added_mass.translational.y, plate.added_mass.translational.z), (0.0, 0.0));
        let blades = fin(plate);
        assert_eq!((blades.normal, blades.span_axis), (DVec3::X, DVec3::new(0.0, side, 0.0)), "{}", plate.name);
        let area: f64 = blades.strips.iter().map(|s| s.area).sum();
        assert_close(area, 1.0e-3, 1e-9, "the strips cover the fin's area");
    }

    // Two shoulders in the joint order left, right (a mirrored gait turns the right one the other
    // way), about the body's vertical axis, from the mount (y mirrored) to the fin's root, half a
    // span (0.025 m) from its centre towards the body.
    let joints: Vec<(&str, usize, usize)> = body.joints.iter().map(|j| (j.name.as_str(), j.parent, j.child)).collect();
    assert_eq!(joints, [("shoulder_left", 0, 1), ("shoulder_right", 0, 2)]);
    let servo = PdGains {
        stiffness: 2.0,
        damping: 0.02,
        max_torque: 0.353,
        integral: 0.0,
        no_load_speed: None,
        rotor_inertia: 0.0,
        deadband: 0.0,
    };
    for (joint, side) in body.joints.iter().zip([1.0, -1.0]) {
        assert_eq!(joint.kind, JointKind::Revolute { axis: DVec3::Z }, "{}", joint.name);
        assert_vec_close(joint.parent_anchor, DVec3::new(0.04, side * 0.03, 0.0), &joint.name);
        assert_vec_close(joint.child_anchor, DVec3::new(0.0, -side * 0.025, 0.0), &joint.name);
        assert_eq!(joint.servo, Some(servo), "{}", joint.name);
    }
}

#[test]
fn what_the_block_leaves_out_takes_its_documented_default() {
    let body = BLOCK.built(ROWER);
    let hull = &body.links[0];
    // `yaw_damping`: 0, no yaw moment.
    assert_eq!(quadratic(hull).angular, DVec3::ZERO);
    // `buoyancy_offset`: 0.
    assert!(body.links.iter().all(|l| l.buoyancy_offset == DVec3::ZERO));
    for plate in &body.links[1..] {
        // `thickness`: 2 mm (a half-thickness of 1 mm along the fin's normal).
        assert_eq!(plate.shape.half_extents().x, 0.001, "{}", plate.name);
        // `strips`: 10; `cupped`: none, the law as written.
        assert_eq!(fin(plate).strips.len(), 10, "{}", plate.name);
        assert_eq!(fin(plate).law, CoefficientLaw::Labriform, "{}", plate.name);
    }
    // The servo's optional fields: no integral term, no speed limit, no rotor inertia, no deadband.
    for joint in &body.joints {
        let servo = joint.servo.expect("a shoulder is servoed");
        assert_eq!((servo.integral, servo.no_load_speed), (0.0, None), "{}", joint.name);
        assert_eq!((servo.rotor_inertia, servo.deadband), (0.0, 0.0), "{}", joint.name);
    }
}

#[test]
fn the_optional_parameters_written_out_replace_their_defaults() {
    // Paper 002's own values (scenes/p002_labriform_rower.ron), a 4 mm fin and 20 strips.
    let text = edit(ROWER, "normal_cd: 1.0)", "normal_cd: 1.0, yaw_damping: 1.52e-3, buoyancy_offset: 0.005)");
    let text = edit(
        &text,
        "law: Labriform)",
        "law: Labriform, thickness: 0.004, cupped: (power: 1.214, recovery: 0.325), strips: 20)",
    );
    let text = edit(&text, "max_torque: 0.353)", "max_torque: 0.353, integral: 2.0, no_load_speed: 6.98)");
    let body = BLOCK.built(&text);
    // Paper 002's yaw moment M_D = -C_M r |r| about the body's z, C_M = 1.52e-3 kg m^2.
    assert_eq!(quadratic(&body.links[0]).angular, DVec3::new(0.0, 0.0, 1.52e-3));
    // The centre of buoyancy 5 mm above the body's centre of mass; the fins' at theirs.
    assert_eq!(body.links[0].buoyancy_offset, DVec3::new(0.0, 0.0, 0.005));
    assert!(body.links[1..].iter().all(|l| l.buoyancy_offset == DVec3::ZERO));
    // The cupped fin: the law times `power` where the water meets its back (concave) face, which
    // leads in the power stroke, times `recovery` on its front (convex) face.
    let cupped = CoefficientLaw::Sided {
        front: Box::new(CoefficientLaw::Scaled { law: Box::new(CoefficientLaw::Labriform), factor: 0.325 }),
        back: Box::new(CoefficientLaw::Scaled { law: Box::new(CoefficientLaw::Labriform), factor: 1.214 }),
    };
    for plate in &body.links[1..] {
        assert_eq!(plate.shape.half_extents().x, 0.002, "{}", plate.name);
        assert_eq!(fin(plate).strips.len(), 20, "{}", plate.name);
        assert_eq!(fin(plate).law, cupped, "{}", plate.name);
    }
    for joint in &body.joints {
        let servo = joint.servo.expect("a shoulder is servoed");
        assert_eq!((servo.integral, servo.no_load_speed), (2.0, Some(6.98)), "{}", joint.name);
    }
}

#[test]
fn each_law_is_the_fins_coefficient_law() {
    for (law, expected) in [
        ("LabriformAsPrinted", CoefficientLaw::LabriformAsPrinted),
        // A flat plate of C_N,max 2 (a 2D plate) and C_D0 0.02.
        ("FlatPlate", CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 }),
    ] {
        let body = BLOCK.built(&edit(ROWER, "law: Labriform", &format!("law: {law}")));
        assert!(body.links[1..].iter().all(|plate| fin(plate).law == expected), "{law}");
    }
}

#[test]
fn every_body_and_fin_parameter_is_checked_at_its_field() {
    for (from, to, field, line, expected) in [
        ("length: 0.185", "length: 0.0", "body.length", 2, "expected a positive finite number, got 0"),
        ("width: 0.06", "width: NaN", "body.width", 2, "expected a positive finite number, got NaN"),
        ("mass: 0.65", "mass: -0.65", "body.mass", 2, "expected a positive finite number, got -0.65"),
        ("axial_cd: 0.2", "axial_cd: inf", "body.axial_cd", 2, "expected a positive finite number, got inf"),
        ("normal_cd: 1.0", "normal_cd: 0.0", "body.normal_cd", 2, "expected a positive finite number, got 0"),
        (
            "normal_cd: 1.0",
            "normal_cd: 1.0, buoyancy_offset: NaN",
            "body.buoyancy_offset",
            2,
            "expected a finite number, got NaN",
        ),
        // As wide as long: a sphere, not the prolate spheroid whose factors Lamb gives.
        (
            "width: 0.06",
            "width: 0.185",
            "body.width",
            2,
            "expected a width below the length 0.185 m (a prolate spheroid), got 0.185 m",
        ),
        // 30 km long: a semi-axis of 15 km, beyond the 10 km rapier's f32 resolves.
        ("length: 0.185", "length: 3.0e4", "body", 2, "expected at most 10000 m in size"),
        // 1 km long and 6 cm wide: half-extents 500 m and 0.03 m, 16 667 times.
        ("length: 0.185", "length: 1000.0", "body", 2, "longest half-extent is at most 10000 times its shortest"),
        ("span: 0.05", "span: 0.0", "fin.span", 3, "expected a positive finite number, got 0"),
        ("area: 1.0e-3", "area: NaN", "fin.area", 3, "expected a positive finite number, got NaN"),
        ("mass: 0.00282", "mass: -1.0", "fin.mass", 3, "expected a positive finite number, got -1"),
        ("law: Labriform", "law: Labriform, thickness: 0.0", "fin.thickness", 3, "expected a positive finite number"),
        ("mount: (0.04, 0.03", "mount: (0.04, 2.0e4", "fin.mount", 3, "expected a point within 10000 m of the origin"),
        // Too few strips (limits.rs has too many).
        ("law: Labriform", "law: Labriform, strips: 0", "fin.strips", 3, "expected 1 to 1000 strips, got 0"),
        (
            "law: Labriform",
            "law: Labriform, cupped: (power: 2.0e3, recovery: 0.325)",
            "fin.cupped.power",
            3,
            "expected at most 1000",
        ),
        (
            "law: Labriform",
            "law: Labriform, cupped: (power: 1.214, recovery: NaN)",
            "fin.cupped.recovery",
            3,
            "expected a finite number >= 0, got NaN",
        ),
        ("damping: 0.02", "damping: -0.02", "servo.damping", 4, "expected a finite number >= 0, got -0.02"),
        (
            "max_torque: 0.353",
            "max_torque: 0.353, no_load_speed: 0.0",
            "servo.no_load_speed",
            4,
            "expected a positive finite number, got 0",
        ),
        ("max_torque: 0.353", "max_torque: 0.353, deadband: 2.0", "servo.deadband", 4, "rad in size"),
    ] {
        let (at_line, col, got, message) = BLOCK.refusal(&edit(ROWER, from, to));
        assert_eq!(got, format!("robots[rower].params.{field}"));
        assert_eq!((at_line, col), (line, 5), "{field}: at the block's field");
        assert!(message.contains(expected), "{field}: {message}");
    }
}

#[test]
fn every_refused_parameter_is_reported_at_once_the_servos_too() {
    // The servo's gains are checked with the rest: a block with a bad body mass and a bad servo
    // shows both.
    let text = edit(ROWER, "mass: 0.65", "mass: 0.0");
    let text = edit(&text, "area: 1.0e-3", "area: NaN");
    let text = edit(&text, "max_torque: 0.353", "max_torque: 0.0");
    let fields: Vec<(usize, String)> =
        BLOCK.refusals(&text).into_iter().map(|(line, _, field, _)| (line, field)).collect();
    assert_eq!(
        fields,
        [
            (2, "robots[rower].params.body.mass".to_owned()),
            (3, "robots[rower].params.fin.area".to_owned()),
            (4, "robots[rower].params.servo.max_torque".to_owned()),
        ]
    );
}

#[test]
fn what_ron_cannot_read_is_located_in_the_block() {
    // A law the fin does not know: at its name, the known ones listed.
    let (line, col, message) = BLOCK.unreadable(&edit(ROWER, "law: Labriform", "law: Paddle"));
    assert_eq!((line, col), (3, 83));
    assert!(message.contains("`Paddle`") && message.contains("`LabriformAsPrinted`"), "{message}");
    // A field the body does not have.
    let (line, col, message) = BLOCK.unreadable(&edit(ROWER, "normal_cd: 1.0)", "normal_cd: 1.0, colour: 1.0)"));
    assert_eq!((line, col), (2, 83));
    assert!(message.contains("Unexpected field named `colour`") && message.contains("`yaw_damping`"), "{message}");
    // A count written as a string: at the value.
    let (line, col, message) = BLOCK.unreadable(&edit(ROWER, "law: Labriform)", "law: Labriform, strips: \"ten\")"));
    assert_eq!((line, col), (3, 102));
    assert!(message.contains("Expected integer"), "{message}");
    // A required field left out.
    let (_, _, message) = BLOCK.unreadable(&edit(ROWER, ", law: Labriform", ""));
    assert!(message.contains("Unexpected missing field named `law`"), "{message}");
}
