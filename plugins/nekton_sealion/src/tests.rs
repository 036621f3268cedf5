//! The `sealion` morphology's own parameters, through the path the scene loader takes
//! (`Morphology::build` on the raw `params: (...)` block): what a block builds, the defaults of
//! what it leaves out, and every refusal at its field. The expected numbers are worked by hand
//! from the block's values (the derivations beside them); the block is the whole text here, so a
//! location is its line and column in [`SEAL`].

use super::Sealion;
use glam::DVec3;
use nekton_core::gait::PdGains;
use nekton_core::{DragLaw, JointKind, LinkSpec};
use nekton_hydro::Shape;
use nekton_hydro::drag::DragStrip;
use nekton_hydro::fin::{BladeFin, CoefficientLaw};
use nekton_scene::RobotBody;
use nekton_scene::testing::{ParamsBlock, edit};
use std::f64::consts::PI;

/// Paper 004's SEAMOUR (`scenes/p004_sealion.ron`) with its required fields only: no
/// `buoyancy_offset`, and no segment's `added_mass`, `strips` or `heave_drag_scale`, no flipper's
/// `segmented`. Its fields are at column 5 of lines 2 (`main_body`), 3 (`head`), 4 (`pelvis`), 5
/// (`foreflipper`), 7 (`hind_flipper`), 9 (`flipper_servo`) and 10 (`neck_servo`).
const SEAL: &str = "(
    main_body: (semi_axes: (0.25, 0.125, 0.125), mass: 6.08, cd: (0.2, 0.0, 0.0)),
    head: (semi_axes: (0.11, 0.09, 0.08), mass: 2.33, cd: (0.0, 0.0, 0.0)),
    pelvis: (semi_axes: (0.11, 0.10, 0.075), mass: 1.79, cd: (0.0, 0.0, 0.0)),
    foreflipper: (length: 0.27, chord: 0.07, thickness: 0.022, mass: 0.20, added_mass: 0.99,
                  cd_normal: 1.28, cd_plane: 0.08, mount: (0.1, 0.115, -0.03)),
    hind_flipper: (length: 0.185, chord: 0.08, thickness: 0.015, mass: 0.14, added_mass: 0.725,
                   cd_normal: 1.28, cd_plane: 0.08, mount: (-0.11, 0.05, 0.0)),
    flipper_servo: (stiffness: 20.0, damping: 0.5, max_torque: 10.0),
    neck_servo: (stiffness: 100.0, damping: 5.0, max_torque: 20.0),
)";

/// The flow-tank rig's two-segment foreflipper (`tests/scenes/sealion_flow_tank.ron`).
const SEGMENTED: &str =
    "segmented: (upper_length: 0.09, upper_mass: 0.072, hinge_stiffness: 5.73e-4, hinge_damping: 1.719)";

/// The servos of [`SEAL`], their optional fields at their defaults (`ServoSpec`: no integral
/// term, no speed limit, no rotor inertia, no deadband).
const FLIPPER_SERVO: PdGains = PdGains {
    stiffness: 20.0,
    damping: 0.5,
    max_torque: 10.0,
    integral: 0.0,
    no_load_speed: None,
    rotor_inertia: 0.0,
    deadband: 0.0,
};
const NECK_SERVO: PdGains = PdGains {
    stiffness: 100.0,
    damping: 5.0,
    max_torque: 20.0,
    integral: 0.0,
    no_load_speed: None,
    rotor_inertia: 0.0,
    deadband: 0.0,
};

/// The seamour's blocks, built as the scene loader builds them.
const BLOCK: ParamsBlock<'static> = ParamsBlock::new(&Sealion, "seamour");

/// [`SEAL`] with its foreflippers in two segments ([`SEGMENTED`], on line 6).
fn segmented() -> String {
    edit(SEAL, "mount: (0.1, 0.115, -0.03)", &format!("mount: (0.1, 0.115, -0.03), {SEGMENTED}"))
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() <= 1e-9 * want.abs(), "{what}: got {got}, expected {want}");
}

fn assert_vec_close(got: DVec3, want: DVec3, what: &str) {
    let tolerance = 1e-9 * want.abs().max_element();
    assert!((got - want).abs().max_element() <= tolerance, "{what}: got {got}, expected {want}");
}

fn names(body: &RobotBody) -> Vec<&str> {
    body.links.iter().map(|l| l.name.as_str()).collect()
}

/// The link's blade-element fin.
fn fin(link: &LinkSpec) -> &BladeFin {
    link.fin.as_ref().unwrap_or_else(|| panic!("{} has a fin", link.name))
}

/// The link's drag by strips, after its quadratic drag.
fn strips(link: &LinkSpec) -> &[DragStrip] {
    match link.drag.as_slice() {
        [DragLaw::Quadratic(_), DragLaw::Strips(list)] => list.as_slice(),
        other => panic!("expected quadratic drag and strips on {}, got {other:?}", link.name),
    }
}

#[test]
fn paper_004s_block_builds_the_body_head_pelvis_and_four_flippers_on_their_joints() {
    let body = BLOCK.built(SEAL);
    // Each multi-axis joint's revolutes chained through a stage link named after the first.
    assert_eq!(
        names(&body),
        [
            "main_body",
            "head",
            "head_yaw.stage",
            "pelvis",
            "pelvis_yaw.stage",
            "fore_left",
            "fore_left_pitch.stage",
            "fore_left_yaw.stage",
            "hind_left",
            "hind_left_yaw.stage",
            "fore_right",
            "fore_right_pitch.stage",
            "fore_right_yaw.stage",
            "hind_right",
            "hind_right_yaw.stage",
        ]
    );
    // A stage weighs a thousandth of the link after it: 2.33e-3 kg before the head, 1.79e-3 kg
    // before the pelvis, 2e-4 kg before a foreflipper, 1.4e-4 kg before a hind flipper.
    let masses = [6.08, 2.33, 2.33e-3, 1.79, 1.79e-3, 0.20, 2e-4, 2e-4, 0.14, 1.4e-4, 0.20, 2e-4, 2e-4, 0.14, 1.4e-4];
    for (link, mass) in body.links.iter().zip(masses) {
        assert_close(link.mass, mass, &link.name);
        // Every link neutral: volume = mass / 1000 kg/m^3.
        assert_close(link.volume, mass / 1000.0, &link.name);
        assert_eq!(link.buoyancy_offset, DVec3::ZERO, "{}", link.name);
        assert!(!link.implicit_drag, "{}", link.name);
    }
    assert_eq!(body.links[0].shape, Shape::Ellipsoid { semi_axes: DVec3::new(0.25, 0.125, 0.125) });
    assert_eq!(body.links[1].shape, Shape::Ellipsoid { semi_axes: DVec3::new(0.11, 0.09, 0.08) });
    for stage in [2, 4, 6, 7, 9, 11, 12, 14] {
        let link = &body.links[stage];
        assert_eq!(link.shape, Shape::Sphere { radius: 0.005 }, "{}", link.name);
        assert!(link.drag.is_empty() && link.fin.is_none(), "{}", link.name);
        assert_eq!(link.added_mass_basis, "none (an intermediate link)");
    }
    // The main body's surge drag, 1/2 rho C_D A with C_D = 0.2 on its frontal area
    // pi 0.125^2 = 0.015625 pi m^2: 1.5625 pi kg/m; none across (its strips are left out).
    match body.links[0].drag.as_slice() {
        [DragLaw::Quadratic(drag)] => assert_vec_close(drag.linear, DVec3::new(1.5625 * PI, 0.0, 0.0), "main drag"),
        other => panic!("expected the main body's quadratic drag alone, got {other:?}"),
    }

    // The flippers: plates along -x from their roots, blade elements of the flat-plate law with
    // `cd_normal` and `cd_plane`, and the table's plate added mass along their normals.
    for (index, normal, half, added, area) in [
        // A foreflipper faces outward (+-y), its chord vertical: half-extents 0.27/2 along its
        // span, 0.022/2 through it, 0.07/2 along its chord; its span times chord 0.0189 m^2.
        (5, DVec3::Y, DVec3::new(0.135, 0.011, 0.035), DVec3::new(0.0, 0.99, 0.0), 0.0189),
        (10, DVec3::NEG_Y, DVec3::new(0.135, 0.011, 0.035), DVec3::new(0.0, 0.99, 0.0), 0.0189),
        // A hind flipper lies flat (normal z), its chord across: 0.185 x 0.08 m, 0.0148 m^2.
        (8, DVec3::Z, DVec3::new(0.0925, 0.04, 0.0075), DVec3::new(0.0, 0.0, 0.725), 0.0148),
        (13, DVec3::Z, DVec3::new(0.0925, 0.04, 0.0075), DVec3::new(0.0, 0.0, 0.725), 0.0148),
    ] {
        let plate = &body.links[index];
        assert!(matches!(plate.shape, Shape::Box { .. }), "{}", plate.name);
        assert_vec_close(plate.shape.half_extents(), half, &plate.name);
        assert_vec_close(plate.added_mass.translational, added, &plate.name);
        assert!(plate.drag.is_empty(), "a flipper's drag is its blade elements': {}", plate.name);
        let blades = fin(plate);
        assert_eq!((blades.normal, blades.span_axis, blades.strips.len()), (normal, DVec3::NEG_X, 8));
        assert_eq!(blades.law, CoefficientLaw::FlatPlate { cn_max: 1.28, cd0: 0.08 }, "{}", plate.name);
        let covered: f64 = blades.strips.iter().map(|s| s.area).sum();
        assert_close(covered, area, &plate.name);
    }

    // The joints: necks (yaw, then pitch) at the main body's ends to the head's and the pelvis's
    // ends; foreflippers (pitch about x, yaw about -z, roll about -x) from their mounts, y mirrored
    // on the right, to their roots half a length (0.135 m) ahead of their centres; hind flippers
    // (yaw, then roll) from the pelvis, roots 0.0925 m ahead.
    let (neck, flipper, o) = (NECK_SERVO, FLIPPER_SERVO, DVec3::ZERO);
    let x = |along: f64| DVec3::new(along, 0.0, 0.0);
    let expected = [
        ("head_yaw", 0, 2, DVec3::Z, x(0.25), o, neck),
        ("head_pitch", 2, 1, DVec3::Y, o, x(-0.11), neck),
        ("pelvis_yaw", 0, 4, DVec3::Z, x(-0.25), o, neck),
        ("pelvis_pitch", 4, 3, DVec3::Y, o, x(0.11), neck),
        ("fore_left_pitch", 0, 6, DVec3::X, DVec3::new(0.1, 0.115, -0.03), o, flipper),
        ("fore_left_yaw", 6, 7, DVec3::NEG_Z, o, o, flipper),
        ("fore_left_roll", 7, 5, DVec3::NEG_X, o, x(0.135), flipper),
        ("hind_left_yaw", 3, 9, DVec3::Z, DVec3::new(-0.11, 0.05, 0.0), o, flipper),
        ("hind_left_roll", 9, 8, DVec3::X, o, x(0.0925), flipper),
        ("fore_right_pitch", 0, 11, DVec3::X, DVec3::new(0.1, -0.115, -0.03), o, flipper),
        ("fore_right_yaw", 11, 12, DVec3::NEG_Z, o, o, flipper),
        ("fore_right_roll", 12, 10, DVec3::NEG_X, o, x(0.135), flipper),
        ("hind_right_yaw", 3, 14, DVec3::Z, DVec3::new(-0.11, -0.05, 0.0), o, flipper),
        ("hind_right_roll", 14, 13, DVec3::X, o, x(0.0925), flipper),
    ];
    assert_eq!(body.joints.len(), expected.len());
    for (joint, (name, parent, child, axis, parent_anchor, child_anchor, servo)) in body.joints.iter().zip(expected) {
        assert_eq!((joint.name.as_str(), joint.parent, joint.child), (name, parent, child));
        assert_eq!(joint.kind, JointKind::Revolute { axis }, "{name}");
        assert_vec_close(joint.parent_anchor, parent_anchor, name);
        assert_vec_close(joint.child_anchor, child_anchor, name);
        assert_eq!(joint.servo, Some(servo), "{name}");
    }
}

#[test]
fn what_the_block_leaves_out_takes_its_documented_default() {
    // A spherical pelvis (radius 0.1 m), whose ellipsoid integrals are Lamb's sphere: half the
    // displaced water, 1/2 1000 4/3 pi 0.1^3 = 2/3 pi kg on every axis, no added inertia.
    let text = edit(SEAL, "semi_axes: (0.11, 0.10, 0.075)", "semi_axes: (0.1, 0.1, 0.1)");
    // One strip on the head, without `heave_drag_scale`.
    let strip = "strips: [(x: 0.0, cd_y: 0.5645, area_y: 0.0031581, cd_z: 0.5645, area_z: 0.0031588)]";
    let text = edit(&text, "mass: 2.33, cd: (0.0, 0.0, 0.0)", &format!("mass: 2.33, cd: (0.0, 0.0, 0.0), {strip}"));
    let body = BLOCK.built(&text);
    // `buoyancy_offset`: 0, the main body's centre of buoyancy at its centre of mass.
    assert_eq!(body.links[0].buoyancy_offset, DVec3::ZERO);
    // `added_mass`: by the ellipsoid integrals.
    let pelvis = &body.links[3];
    assert_eq!(pelvis.added_mass_basis, "general-ellipsoid integrals");
    assert_vec_close(pelvis.added_mass.translational, DVec3::splat(2.0 / 3.0 * PI), "sphere's added mass");
    assert_eq!(pelvis.added_mass.rotational, DVec3::ZERO);
    // `strips`: none, the quadratic drag alone.
    assert!(matches!(body.links[0].drag.as_slice(), [DragLaw::Quadratic(_)]));
    // `heave_drag_scale`: 1, the strip's coefficients 1/2 rho C_D A as written:
    // 500 (0.5645 0.0031581, 0.5645 0.0031588) kg/m across and vertically.
    let head = strips(&body.links[1]);
    assert_eq!(head.len(), 1);
    assert_eq!(head[0].centre, DVec3::ZERO);
    assert_vec_close(head[0].coefficients, DVec3::new(0.0, 0.891373725, 0.8915713), "head strip");
    // `segmented`: none, each foreflipper one plate, no hinge.
    assert_eq!((body.links.len(), body.joints.len()), (15, 14));
    assert!(body.joints.iter().all(|j| !j.name.ends_with("_hinge")));
    // The servos' optional fields (the constants hold them at their defaults).
    assert!(body.joints[..4].iter().all(|j| j.servo == Some(NECK_SERVO)));
    assert!(body.joints[4..].iter().all(|j| j.servo == Some(FLIPPER_SERVO)));
}

#[test]
fn the_optional_parameters_written_out_replace_their_defaults() {
    // Paper 004's main body (scenes/p004_sealion.ron): Table 1's added mass, one of its strips
    // with its heave drag doubled, and the 2 mm buoyancy offset.
    let main = "cd: (0.2, 0.0, 0.0), added_mass: (1.17, 21.26, 25.51), heave_drag_scale: 2.0,
                strips: [(x: 0.185, cd_y: 0.5232, area_y: 0.024875, cd_z: 0.52, area_z: 0.028932)]";
    let text = edit(SEAL, "cd: (0.2, 0.0, 0.0)", main);
    let body = BLOCK.built(&edit(&text, "\n)", "\n    buoyancy_offset: 0.002,\n)"));
    let hull = &body.links[0];
    assert_eq!(hull.added_mass.translational, DVec3::new(1.17, 21.26, 25.51));
    assert_eq!(hull.added_mass_basis, "given (paper 004, Table 1); rotational by the ellipsoid integrals");
    // 500 (0.5232 0.024875, 2 0.52 0.028932) kg/m at x = 0.185 m.
    let main_strips = strips(hull);
    assert_eq!(main_strips.len(), 1);
    assert_eq!(main_strips[0].centre, DVec3::new(0.185, 0.0, 0.0));
    assert_vec_close(main_strips[0].coefficients, DVec3::new(0.0, 6.5073, 15.04464), "main body strip");
    // The centre of buoyancy 2 mm above the main body's centre of mass only (paper 004, 2.4).
    assert_eq!(hull.buoyancy_offset, DVec3::new(0.0, 0.0, 0.002));
    assert!(body.links[1..].iter().all(|l| l.buoyancy_offset == DVec3::ZERO));
}

#[test]
fn a_segmented_foreflipper_is_two_plates_on_a_passive_hinge() {
    let body = BLOCK.built(&segmented());
    assert_eq!(
        names(&body),
        [
            "main_body",
            "head",
            "head_yaw.stage",
            "pelvis",
            "pelvis_yaw.stage",
            "fore_left_upper",
            "fore_left_pitch.stage",
            "fore_left_yaw.stage",
            "fore_left_lower",
            "hind_left",
            "hind_left_yaw.stage",
            "fore_right_upper",
            "fore_right_pitch.stage",
            "fore_right_yaw.stage",
            "fore_right_lower",
            "hind_right",
            "hind_right_yaw.stage",
        ]
    );
    // Upper 0.09 m and 0.072 kg; lower the rest, 0.18 m and 0.128 kg; the table's 0.99 kg of
    // added mass shared by length: 0.33 and 0.66 kg.
    for (upper, lower) in [(5, 8), (11, 14)] {
        let (upper, lower) = (&body.links[upper], &body.links[lower]);
        assert_close(upper.mass, 0.072, &upper.name);
        assert_close(lower.mass, 0.128, &lower.name);
        assert_vec_close(upper.shape.half_extents(), DVec3::new(0.045, 0.011, 0.035), &upper.name);
        assert_vec_close(lower.shape.half_extents(), DVec3::new(0.09, 0.011, 0.035), &lower.name);
        assert_close(upper.added_mass.translational.y, 0.33, &upper.name);
        assert_close(lower.added_mass.translational.y, 0.66, &lower.name);
    }
    // The stages before a foreflipper weigh a thousandth of its upper segment.
    assert_close(body.links[6].mass, 7.2e-5, "fore_left_pitch.stage");
    let joints: Vec<&str> = body.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(
        joints,
        [
            "head_yaw",
            "head_pitch",
            "pelvis_yaw",
            "pelvis_pitch",
            "fore_left_pitch",
            "fore_left_yaw",
            "fore_left_roll",
            "fore_left_hinge",
            "hind_left_yaw",
            "hind_left_roll",
            "fore_right_pitch",
            "fore_right_yaw",
            "fore_right_roll",
            "fore_right_hinge",
            "hind_right_yaw",
            "hind_right_roll",
        ]
    );
    // The roll drives the upper segment at its root, 0.045 m ahead of its centre.
    assert_eq!((body.joints[6].parent, body.joints[6].child), (7, 5));
    assert_vec_close(body.joints[6].child_anchor, DVec3::new(0.045, 0.0, 0.0), "fore_left_roll");
    // The hinge about the chord (-z) from the upper segment's tip (0.045 m aft of its centre) to
    // the lower's root (0.09 m ahead of its centre): a spring-damper of the given gains, with a
    // torque limit of 1000 N m and nothing driving it.
    let hinge = PdGains {
        stiffness: 5.73e-4,
        damping: 1.719,
        max_torque: 1e3,
        integral: 0.0,
        no_load_speed: None,
        rotor_inertia: 0.0,
        deadband: 0.0,
    };
    for (index, upper, lower) in [(7, 5, 8), (13, 11, 14)] {
        let joint = &body.joints[index];
        assert_eq!((joint.parent, joint.child), (upper, lower), "{}", joint.name);
        assert_eq!(joint.kind, JointKind::Revolute { axis: DVec3::NEG_Z }, "{}", joint.name);
        assert_vec_close(joint.parent_anchor, DVec3::new(-0.045, 0.0, 0.0), &joint.name);
        assert_vec_close(joint.child_anchor, DVec3::new(0.09, 0.0, 0.0), &joint.name);
        assert_eq!(joint.servo, Some(hinge), "{}", joint.name);
    }
}

#[test]
fn every_segment_and_flipper_parameter_is_checked_at_its_field() {
    for (from, to, field, line, expected) in [
        (
            "(0.25, 0.125, 0.125)",
            "(0.25, 0.0, 0.125)",
            "main_body.semi_axes",
            2,
            "expected three positive numbers, got (0.25, 0, 0.125)",
        ),
        // 0.11 m against 1 um: 110 000 times.
        (
            "(0.11, 0.09, 0.08)",
            "(0.11, 0.09, 1.0e-6)",
            "head.semi_axes",
            3,
            "longest half-extent is at most 10000 times its shortest",
        ),
        ("mass: 2.33", "mass: 1.0e39", "head.mass", 3, "expected a number that rapier's f32 holds"),
        ("mass: 1.79", "mass: 0.0", "pelvis.mass", 4, "expected a positive finite number, got 0"),
        (
            "mass: 1.79, cd: (0.0, 0.0, 0.0)",
            "mass: 1.79, cd: (0.0, NaN, 0.0)",
            "pelvis.cd",
            4,
            "expected three finite numbers, got (0, NaN, 0)",
        ),
        (
            "mass: 2.33, cd: (0.0, 0.0, 0.0)",
            "mass: 2.33, cd: (0.0, 0.0, 0.0), added_mass: (-1.0, 0.0, 0.0)",
            "head.added_mass",
            3,
            "expected three numbers >= 0, got (-1, 0, 0)",
        ),
        ("length: 0.27", "length: 0.0", "foreflipper.length", 5, "expected a positive finite number, got 0"),
        ("chord: 0.07", "chord: NaN", "foreflipper.chord", 5, "expected a positive finite number, got NaN"),
        (
            "added_mass: 0.99",
            "added_mass: -0.99",
            "foreflipper.added_mass",
            5,
            "expected a finite number >= 0, got -0.99",
        ),
        ("thickness: 0.015", "thickness: -0.015", "hind_flipper.thickness", 7, "got -0.015"),
        ("mass: 0.14", "mass: 1.0e-39", "hind_flipper.mass", 7, "expected a number that rapier's f32 holds"),
        (
            "cd_normal: 1.28, cd_plane: 0.08, mount: (-0.11",
            "cd_normal: NaN, cd_plane: 0.08, mount: (-0.11",
            "hind_flipper.cd_normal",
            7,
            "expected a finite number >= 0, got NaN",
        ),
        ("cd_plane: 0.08, mount: (-0.11", "cd_plane: -0.08, mount: (-0.11", "hind_flipper.cd_plane", 7, "got -0.08"),
        (
            "mount: (-0.11, 0.05, 0.0)",
            "mount: (-2.0e4, 0.05, 0.0)",
            "hind_flipper.mount",
            7,
            "expected a point within 10000 m of the origin on every axis",
        ),
        (
            "max_torque: 10.0",
            "max_torque: 0.0",
            "flipper_servo.max_torque",
            9,
            "expected a positive finite number, got 0",
        ),
        (
            "stiffness: 100.0",
            "stiffness: -100.0",
            "neck_servo.stiffness",
            10,
            "expected a finite number >= 0, got -100",
        ),
        ("damping: 5.0", "damping: 1.0e7", "neck_servo.damping", 10, "expected at most 1000000 N m s/rad"),
    ] {
        let (at_line, col, got, message) = BLOCK.refusal(&edit(SEAL, from, to));
        assert_eq!(got, format!("robots[seamour].params.{field}"));
        assert_eq!((at_line, col), (line, 5), "{field}: at the block's field");
        assert!(message.contains(expected), "{field}: {message}");
    }
}

#[test]
fn a_segments_strips_are_checked_one_by_one_and_counted() {
    let strip = |x: &str, area_z: &str| format!("(x: {x}, cd_y: 0.5, area_y: 0.02, cd_z: 0.5, area_z: {area_z})");
    let main = |listed: &str| edit(SEAL, "cd: (0.2, 0.0, 0.0)", &format!("cd: (0.2, 0.0, 0.0), strips: [{listed}]"));
    let (line, _, field, message) = BLOCK.refusal(&main(&strip("2.0e4", "0.03")));
    assert_eq!((line, field.as_str()), (2, "robots[seamour].params.main_body.strips[0].x"));
    assert!(message.contains("expected a point within 10000 m of the origin"), "{message}");
    let (line, _, field, message) =
        BLOCK.refusal(&main(&format!("{}, {}", strip("0.1", "0.03"), strip("-0.1", "NaN"))));
    assert_eq!((line, field.as_str()), (2, "robots[seamour].params.main_body.strips[1].area_z"));
    assert!(message.contains("expected a finite number >= 0, got NaN"), "{message}");
    // One more strip than a drag law may have (MAX_TABLE_ROWS, 10 000).
    let (line, _, field, message) =
        BLOCK.refusal(&main(&std::iter::repeat_n(strip("0.0", "0.03"), 10_001).collect::<Vec<_>>().join(", ")));
    assert_eq!((line, field.as_str()), (2, "robots[seamour].params.main_body.strips"));
    assert!(message.contains("expected 0 to 10000 strips, got 10001"), "{message}");
}

#[test]
fn a_segmented_flipper_is_checked_against_the_whole_flipper() {
    for (from, to, field, expected) in [
        (
            "upper_length: 0.09",
            "upper_length: 0.27",
            "upper_length",
            "expected a length above 0 and below the flipper's 0.27 m, got 0.27 m",
        ),
        ("upper_length: 0.09", "upper_length: NaN", "upper_length", "got NaN m"),
        (
            "upper_mass: 0.072",
            "upper_mass: 0.20",
            "upper_mass",
            "expected a mass above 0 and below the flipper's 0.2 kg, got 0.2 kg",
        ),
        ("upper_mass: 0.072", "upper_mass: 0.0", "upper_mass", "got 0 kg"),
        ("hinge_damping: 1.719", "hinge_damping: -1.719", "hinge_damping", "expected a finite number >= 0, got -1.719"),
    ] {
        let (line, col, got, message) = BLOCK.refusal(&edit(&segmented(), from, to));
        assert_eq!((line, col, got), (5, 5, format!("robots[seamour].params.foreflipper.segmented.{field}")));
        assert!(message.contains(expected), "{field}: {message}");
    }
    // A flipper length already refused is not compared again.
    let (_, _, field, _) = BLOCK.refusal(&edit(&segmented(), "length: 0.27", "length: NaN"));
    assert_eq!(field, "robots[seamour].params.foreflipper.length");
}

#[test]
fn a_hind_flipper_in_segments_is_refused_rather_than_left_out() {
    // Only the foreflippers are built in two segments; a hind flipper's `segmented` was read,
    // checked, and built into nothing.
    let text = edit(SEAL, "mount: (-0.11, 0.05, 0.0)", &format!("mount: (-0.11, 0.05, 0.0), {SEGMENTED}"));
    let (line, col, field, message) = BLOCK.refusal(&text);
    assert_eq!((line, col, field.as_str()), (7, 5, "robots[seamour].params.hind_flipper.segmented"));
    assert!(message.contains("expected no `segmented` on a hind flipper"), "{message}");
}

#[test]
fn every_refused_parameter_is_reported_at_once() {
    let text = edit(SEAL, "mass: 2.33", "mass: 0.0");
    let text = edit(&text, "cd_plane: 0.08, mount: (-0.11", "cd_plane: NaN, mount: (-0.11");
    let text = edit(&text, "max_torque: 20.0", "max_torque: 0.0");
    let fields: Vec<(usize, String)> =
        BLOCK.refusals(&text).into_iter().map(|(line, _, field, _)| (line, field)).collect();
    assert_eq!(
        fields,
        [
            (3, "robots[seamour].params.head.mass".to_owned()),
            (7, "robots[seamour].params.hind_flipper.cd_plane".to_owned()),
            (10, "robots[seamour].params.neck_servo.max_torque".to_owned()),
        ]
    );
}

#[test]
fn what_ron_cannot_read_is_located_in_the_block() {
    // A field a flipper does not have: at its name, the known ones listed.
    let (line, col, message) =
        BLOCK.unreadable(&edit(SEAL, "cd_plane: 0.08, mount: (0.1", "cd_plane: 0.08, colour: 1.0, mount: (0.1"));
    assert_eq!((line, col), (6, 52));
    assert!(message.contains("Unexpected field named `colour`") && message.contains("`segmented`"), "{message}");
    // Semi-axes written as one number: at the value.
    let (line, col, message) = BLOCK.unreadable(&edit(SEAL, "semi_axes: (0.11, 0.09, 0.08)", "semi_axes: 0.11"));
    assert_eq!((line, col), (3, 23));
    assert!(message.contains("Expected opening `(`"), "{message}");
    // Too few drag coefficients.
    let (line, _, message) = BLOCK.unreadable(&edit(SEAL, "cd: (0.2, 0.0, 0.0)", "cd: (0.2, 0.0)"));
    assert_eq!(line, 2, "{message}");
    assert!(message.contains("found 2 elements"), "{message}");
    // A required field left out.
    let (_, _, message) =
        BLOCK.unreadable(&edit(SEAL, "    neck_servo: (stiffness: 100.0, damping: 5.0, max_torque: 20.0),\n", ""));
    assert!(message.contains("Unexpected missing field named `neck_servo`"), "{message}");
}
