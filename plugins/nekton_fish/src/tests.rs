//! The `fish` morphology's own parameters, through the path the scene loader takes
//! (`Morphology::build` on the raw `params: (...)` block): what a block builds, the defaults of
//! what it leaves out, and every refusal at its field. The expected numbers are worked by hand
//! from the block's values (the derivations beside them); the block is the whole text here, so a
//! location is its line and column in [`FISH`].

use super::Fish;
use glam::DVec3;
use nekton_core::gait::PdGains;
use nekton_core::{DragLaw, JointKind, LinkSpec};
use nekton_hydro::Shape;
use nekton_hydro::drag::QuadraticDrag;
use nekton_hydro::fin::CoefficientLaw;
use nekton_scene::testing::{ParamsBlock, edit};
use std::f64::consts::PI;

/// Paper 000's three-link fish (`scenes/p000_three_link_fish.ron`) with its required fields
/// only: no `thickness`, `fin_in_plane`, `buoyancy_offset` or `pectoral_fins`. Its fields are at
/// column 5 of lines 2 (`head`), 3 (`segments`), 7 (`caudal_fin`), 8 (`drag`) and 9 (`servo`).
const FISH: &str = "(
    head: (length: 0.20, mass: 0.18, width: 0.04, depth: 0.08),
    segments: [
        (length: 0.10, mass: 0.07, width: 0.03, depth: 0.06),
        (length: 0.07, mass: 0.03, width: 0.015, depth: 0.03),
    ],
    caudal_fin: (chord: 0.03, span: 0.08, mass: 0.02),
    drag: (axial: 0.2, normal: 1.0, fin_normal: 1.2),
    servo: (stiffness: 5.0, damping: 0.05, max_torque: 1.0),
)";

/// [`FISH`]'s list of segments.
const SEGMENTS: &str = "[
        (length: 0.10, mass: 0.07, width: 0.03, depth: 0.06),
        (length: 0.07, mass: 0.03, width: 0.015, depth: 0.03),
    ]";

/// Paper 001's pair of pectoral fins (`scenes/p001_bcf_fish.ron`, its mount moved to this head),
/// without `cn_max`.
const PECTORALS: &str = "pectoral_fins: (span: 0.06, chord: 0.04, mass: 0.01, mount: (0.03, 0.02, 0.0))";

/// The fish's blocks, built as the scene loader builds them.
const BLOCK: ParamsBlock<'static> = ParamsBlock::new(&Fish, "fish");

/// [`FISH`] with one more field, `field`, on line 10.
fn with(field: &str) -> String {
    edit(FISH, "\n)", &format!("\n    {field},\n)"))
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() <= 1e-9 * want.abs(), "{what}: got {got}, expected {want}");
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

/// The servo every joint of [`FISH`] gets: its three gains, and the servo's optional fields at
/// their defaults (`ServoSpec`: no integral term, no speed limit, no rotor inertia, no deadband).
const SERVO: PdGains = PdGains {
    stiffness: 5.0,
    damping: 0.05,
    max_torque: 1.0,
    integral: 0.0,
    no_load_speed: None,
    rotor_inertia: 0.0,
    deadband: 0.0,
};

#[test]
fn paper_000s_block_builds_the_head_two_segments_and_the_caudal_fin() {
    let body = BLOCK.built(FISH);
    let names: Vec<&str> = body.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["head", "segment1", "segment2", "caudal_fin"]);
    let masses: Vec<f64> = body.links.iter().map(|l| l.mass).collect();
    assert_eq!(masses, [0.18, 0.07, 0.03, 0.02]);
    // Ellipsoids of half the written length, width and depth; the fin a plate of its own sizes.
    assert_eq!(body.links[0].shape, Shape::Ellipsoid { semi_axes: DVec3::new(0.10, 0.02, 0.04) });
    assert_eq!(body.links[1].shape, Shape::Ellipsoid { semi_axes: DVec3::new(0.05, 0.015, 0.03) });
    assert_eq!(body.links[2].shape, Shape::Ellipsoid { semi_axes: DVec3::new(0.035, 0.0075, 0.015) });
    assert_eq!(body.links[3].shape, Shape::Plate { chord: 0.03, span: 0.08, thickness: 0.002 });
    // Paper 000's 0.40 m: head 0.20 + segments 0.10 + 0.07 + fin chord 0.03.
    let length: f64 = body.links.iter().map(|l| 2.0 * l.shape.half_extents().x).sum();
    assert_close(length, 0.40, "body length");
    // Neutral: volume = mass / 1000 kg/m^3.
    for (link, volume) in body.links.iter().zip([1.8e-4, 7.0e-5, 3.0e-5, 2.0e-5]) {
        assert_close(link.volume, volume, &link.name);
    }
    // The head's solid-ellipsoid inertia m/5 (r_y^2 + r_z^2, r_x^2 + r_z^2, r_x^2 + r_y^2) with
    // m = 0.18, r = (0.10, 0.02, 0.04): 0.036 (0.0020, 0.0116, 0.0104).
    assert_vec_close(body.links[0].inertia, DVec3::new(7.2e-5, 4.176e-4, 3.744e-4), "head inertia");

    // One servoed yaw joint between each link and the next, end to end: from the back of the one
    // ahead (minus its half length) to the front of the next (plus its half length).
    let joints: Vec<(&str, usize, usize)> = body.joints.iter().map(|j| (j.name.as_str(), j.parent, j.child)).collect();
    assert_eq!(joints, [("j1", 0, 1), ("j2", 1, 2), ("j3", 2, 3)]);
    let anchors = [(-0.10, 0.05), (-0.05, 0.035), (-0.035, 0.015)];
    for (joint, (parent, child)) in body.joints.iter().zip(anchors) {
        assert_eq!(joint.kind, JointKind::Revolute { axis: DVec3::Z }, "{}", joint.name);
        assert_vec_close(joint.parent_anchor, DVec3::new(parent, 0.0, 0.0), &joint.name);
        assert_vec_close(joint.child_anchor, DVec3::new(child, 0.0, 0.0), &joint.name);
        assert_eq!(joint.servo, Some(SERVO), "{}", joint.name);
    }

    // The head's drag, 1/2 rho C_D A on the ellipsoid's projected areas pi (r_y r_z, r_x r_z,
    // r_x r_y) = pi (8e-4, 4e-3, 2e-3) m^2: 500 (0.2, 1.0, 1.0) pi (8e-4, 4e-3, 2e-3) kg/m.
    let head = quadratic(&body.links[0]);
    assert_vec_close(head.linear, DVec3::new(0.08 * PI, 2.0 * PI, PI), "head drag");
    assert_eq!(head.angular, DVec3::ZERO);
    // The first segment's: areas pi (4.5e-4, 1.5e-3, 7.5e-4) m^2.
    let segment = quadratic(&body.links[1]);
    assert_vec_close(segment.linear, DVec3::new(0.045 * PI, 0.75 * PI, 0.375 * PI), "segment1 drag");
    // Lighthill's lateral added mass of the first segment: pi/4 rho depth^2 l across,
    // pi/4 1000 0.06^2 0.10 = 0.09 pi kg; pi/4 rho width^2 l vertically, 0.0225 pi kg; none along.
    assert_vec_close(
        body.links[1].added_mass.translational,
        DVec3::new(0.0, 0.09 * PI, 0.0225 * PI),
        "segment1 added mass",
    );
    assert!(body.links[1].added_mass_basis.starts_with("Lighthill's lateral added mass"));
    assert!(body.links[0].added_mass_basis.contains("ellipsoid integrals"));

    // The caudal fin: plate drag (in-plane 0.02 on the areas thickness x span and chord x
    // thickness, 1.2 across on chord x span): 500 (0.02 1.6e-4, 1.2 2.4e-3, 0.02 6e-5) kg/m.
    let fin = &body.links[3];
    assert_vec_close(quadratic(fin).linear, DVec3::new(1.6e-3, 1.44, 6.0e-4), "caudal fin drag");
    assert!(fin.implicit_drag, "a light link's drag is implicit");
    assert!(body.links[..3].iter().all(|l| !l.implicit_drag));
    // Its plate added mass across it, k pi rho chord^2 span / 4 = k 0.018 pi kg, with Patton's k
    // at span/chord = 8/3 between the table's 0.801 (2.5) and 0.830 (3.0): 0.801 + 0.029 / 3.
    let k = 0.801 + 0.029 / 3.0;
    assert_vec_close(fin.added_mass.translational, DVec3::new(0.0, k * 0.018 * PI, 0.0), "caudal fin added mass");
    // Lighthill's trailing-edge force at its tip, m = pi/4 rho span^2 = pi/4 1000 0.08^2 = 1.6 pi kg/m.
    let tip = fin.trailing_edge.expect("the caudal fin carries the trailing-edge force");
    assert_close(tip, 1.6 * PI, "trailing-edge added mass");
    assert!(body.links[..3].iter().all(|l| l.trailing_edge.is_none() && l.fin.is_none()));
}

#[test]
fn what_the_block_leaves_out_takes_its_documented_default() {
    let body = BLOCK.built(FISH);
    // `thickness`: 2 mm.
    assert_eq!(body.links[3].shape, Shape::Plate { chord: 0.03, span: 0.08, thickness: 0.002 });
    // `fin_in_plane`: 0.02, on the fin's edge-on areas: 500 0.02 (0.08 0.002, 0.03 0.002) kg/m.
    let fin = quadratic(&body.links[3]).linear;
    assert_close(fin.x, 1.6e-3, "in-plane drag along the chord");
    assert_close(fin.z, 6.0e-4, "in-plane drag along the span");
    // `buoyancy_offset`: 0, buoyancy at every centre of mass.
    assert!(body.links.iter().all(|l| l.buoyancy_offset == DVec3::ZERO));
    // `pectoral_fins`: none.
    assert_eq!((body.links.len(), body.joints.len()), (4, 3));
    // The servo's optional fields (`SERVO` holds them at their defaults).
    assert!(body.joints.iter().all(|j| j.servo == Some(SERVO)));
    // `cn_max` of the pectoral fins: 1.2, and their in-plane drag the fish's `fin_in_plane`, 0.02.
    let body = BLOCK.built(&with(PECTORALS));
    for link in &body.links[4..] {
        let fin = link.fin.as_ref().expect("a pectoral fin has blade elements");
        assert_eq!(fin.law, CoefficientLaw::FlatPlate { cn_max: 1.2, cd0: 0.02 }, "{}", link.name);
    }
}

#[test]
fn the_optional_parameters_written_out_replace_their_defaults() {
    let text = edit(
        &with(&PECTORALS.replace("mount", "cn_max: 1.5, mount")),
        "span: 0.08, mass: 0.02",
        "span: 0.08, thickness: 0.003, mass: 0.02",
    );
    let text = edit(&text, "fin_normal: 1.2", "fin_normal: 1.2, fin_in_plane: 0.05");
    let body = BLOCK.built(&edit(&text, "\n)", "\n    buoyancy_offset: 0.01,\n)"));
    assert_eq!(body.links[3].shape, Shape::Plate { chord: 0.03, span: 0.08, thickness: 0.003 });
    // 500 0.05 (0.08 0.003, 0.03 0.003) kg/m along the chord and the span; across, 500 1.2 2.4e-3.
    assert_vec_close(quadratic(&body.links[3]).linear, DVec3::new(6.0e-3, 1.44, 2.25e-3), "caudal fin drag");
    // The centre of buoyancy 1 cm above the head's and the segments' centres of mass, the fins'
    // excepted.
    for link in &body.links[..3] {
        assert_eq!(link.buoyancy_offset, DVec3::new(0.0, 0.0, 0.01), "{}", link.name);
    }
    assert!(body.links[3..].iter().all(|l| l.buoyancy_offset == DVec3::ZERO));
    // The pectoral plates take the caudal fin's thickness and in-plane drag.
    for link in &body.links[4..] {
        assert_eq!(link.shape, Shape::Box { half_extents: DVec3::new(0.02, 0.03, 0.0015) }, "{}", link.name);
        let fin = link.fin.as_ref().expect("a pectoral fin has blade elements");
        assert_eq!(fin.law, CoefficientLaw::FlatPlate { cn_max: 1.5, cd0: 0.05 }, "{}", link.name);
    }
}

#[test]
fn pectoral_fins_are_two_plates_on_pitch_joints_after_the_body_joints() {
    let body = BLOCK.built(&with(PECTORALS));
    let names: Vec<&str> = body.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["head", "segment1", "segment2", "caudal_fin", "pectoral_left", "pectoral_right"]);
    let joints: Vec<(&str, usize, usize)> = body.joints.iter().map(|j| (j.name.as_str(), j.parent, j.child)).collect();
    assert_eq!(joints, [("j1", 0, 1), ("j2", 1, 2), ("j3", 2, 3), ("pectoral_left", 0, 4), ("pectoral_right", 0, 5)]);
    // Each plate's root at the mount (y mirrored for the right fin), its span out of the side:
    // the root half a span (0.03 m) from the plate's centre, towards the body.
    for (link, joint, side) in [(4, 3, 1.0), (5, 4, -1.0)] {
        let (plate, joint) = (&body.links[link], &body.joints[joint]);
        assert_eq!(plate.mass, 0.01);
        assert_close(plate.volume, 1.0e-5, "neutral");
        // Chord 0.04 m along x, span 0.06 m along y, the caudal fin's 2 mm thick along z.
        assert_eq!(plate.shape, Shape::Box { half_extents: DVec3::new(0.02, 0.03, 0.001) });
        // Plate added mass normal to it (z): k pi rho chord^2 span / 4 with Patton's k = 0.690
        // at span/chord = 1.5 (a table entry): 0.690 pi 1000 0.04^2 0.06 / 4 = 0.01656 pi kg.
        assert_vec_close(plate.added_mass.translational, DVec3::new(0.0, 0.0, 0.01656 * PI), &plate.name);
        let fin = plate.fin.as_ref().expect("a pectoral fin has blade elements");
        assert_eq!((fin.normal, fin.span_axis, fin.strips.len()), (DVec3::Z, DVec3::new(0.0, side, 0.0), 8));
        let area: f64 = fin.strips.iter().map(|s| s.area).sum();
        assert_close(area, 0.06 * 0.04, "the fin's strips cover its span times its chord");
        assert_eq!(joint.kind, JointKind::Revolute { axis: DVec3::Y }, "{}", joint.name);
        assert_vec_close(joint.parent_anchor, DVec3::new(0.03, side * 0.02, 0.0), &joint.name);
        assert_vec_close(joint.child_anchor, DVec3::new(0.0, -side * 0.03, 0.0), &joint.name);
        assert_eq!(joint.servo, Some(SERVO), "{}", joint.name);
    }
}

#[test]
fn a_fish_without_segments_is_its_head_and_caudal_fin_on_one_joint() {
    let body = BLOCK.built(&edit(FISH, SEGMENTS, "[]"));
    let names: Vec<&str> = body.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["head", "caudal_fin"]);
    assert_eq!(body.joints.len(), 1);
    // From the head's back (-0.10 m) to the fin's front (+0.015 m).
    assert_vec_close(body.joints[0].parent_anchor, DVec3::new(-0.10, 0.0, 0.0), "j1");
    assert_vec_close(body.joints[0].child_anchor, DVec3::new(0.015, 0.0, 0.0), "j1");
}

#[test]
fn every_size_mass_and_drag_coefficient_must_be_positive_at_its_field() {
    for (from, to, field, line, expected) in [
        ("length: 0.20", "length: 0.0", "head.length", 2, "expected a positive finite number, got 0"),
        ("mass: 0.18", "mass: -0.18", "head.mass", 2, "expected a positive finite number, got -0.18"),
        ("width: 0.04", "width: NaN", "head.width", 2, "got NaN"),
        ("depth: 0.08", "depth: inf", "head.depth", 2, "got inf"),
        ("mass: 0.07", "mass: 0.0", "segments[0].mass", 3, "got 0"),
        ("depth: 0.03)", "depth: -0.03)", "segments[1].depth", 3, "got -0.03"),
        ("chord: 0.03", "chord: 0.0", "caudal_fin.chord", 7, "got 0"),
        ("span: 0.08", "span: NaN", "caudal_fin.span", 7, "got NaN"),
        ("span: 0.08", "span: 0.08, thickness: 0.0", "caudal_fin.thickness", 7, "got 0"),
        ("mass: 0.02", "mass: -0.02", "caudal_fin.mass", 7, "got -0.02"),
        ("axial: 0.2", "axial: 0.0", "drag.axial", 8, "got 0"),
        ("normal: 1.0", "normal: NaN", "drag.normal", 8, "got NaN"),
        ("fin_normal: 1.2", "fin_normal: -1.2", "drag.fin_normal", 8, "got -1.2"),
        ("fin_normal: 1.2", "fin_normal: 1.2, fin_in_plane: 0.0", "drag.fin_in_plane", 8, "got 0"),
    ] {
        let (at_line, col, got, message) = BLOCK.refusal(&edit(FISH, from, to));
        assert_eq!(got, format!("robots[fish].params.{field}"));
        assert_eq!((at_line, col), (line, 5), "{field}: at the block's field");
        assert!(message.contains("expected a positive finite number") && message.contains(expected), "{message}");
    }
}

#[test]
fn a_section_the_engine_cannot_hold_is_refused_at_the_section() {
    // A head 1000 m long and 4 cm wide: half-extents 500 m and 0.02 m, 25 000 times.
    let (line, _, field, message) = BLOCK.refusal(&edit(FISH, "length: 0.20", "length: 1000.0"));
    assert_eq!((line, field.as_str()), (2, "robots[fish].params.head"));
    assert!(message.contains("longest half-extent is at most 10000 times its shortest"), "{message}");
    // A segment 30 km long: a half-length of 15 km, beyond the 10 km rapier's f32 resolves.
    let (line, _, field, message) = BLOCK.refusal(&edit(FISH, "length: 0.10", "length: 3.0e4"));
    assert_eq!((line, field.as_str()), (3, "robots[fish].params.segments[0]"));
    assert!(message.contains("expected at most 10000 m in size") && message.contains("got 15000"), "{message}");
}

#[test]
fn a_size_already_refused_is_not_checked_again_as_a_shape() {
    // Only the length's error: the ellipsoid it would make is not checked as well.
    let (_, _, field, _) = BLOCK.refusal(&edit(FISH, "length: 0.20", "length: NaN"));
    assert_eq!(field, "robots[fish].params.head.length");
}

#[test]
fn the_servo_and_the_pectoral_fins_are_checked_at_their_fields() {
    let servo = "servo: (stiffness: 5.0, damping: 0.05, max_torque: 1.0)";
    for (to, field, expected) in [
        (
            "servo: (stiffness: -5.0, damping: 0.05, max_torque: 1.0)",
            "stiffness",
            "expected a finite number >= 0, got -5",
        ),
        ("servo: (stiffness: 5.0, damping: 1.0e7, max_torque: 1.0)", "damping", "expected at most 1000000 N m s/rad"),
        (
            "servo: (stiffness: 5.0, damping: 0.05, max_torque: 0.0)",
            "max_torque",
            "expected a positive finite number, got 0",
        ),
        (
            "servo: (stiffness: 5.0, damping: 0.05, max_torque: 1.0, no_load_speed: NaN)",
            "no_load_speed",
            "expected a positive finite number, got NaN",
        ),
    ] {
        let (line, col, got, message) = BLOCK.refusal(&edit(FISH, servo, to));
        assert_eq!((line, col, got), (9, 5, format!("robots[fish].params.servo.{field}")));
        assert!(message.contains(expected), "{field}: {message}");
    }
    let pectorals = with(PECTORALS);
    for (from, to, field, expected) in [
        ("span: 0.06", "span: 0.0", "span", "expected a positive finite number, got 0"),
        ("chord: 0.04", "chord: NaN", "chord", "expected a positive finite number, got NaN"),
        ("mass: 0.01", "mass: -0.01", "mass", "expected a positive finite number, got -0.01"),
        ("mount: (0.03", "cn_max: 0.0, mount: (0.03", "cn_max", "expected a positive finite number, got 0"),
        ("mount: (0.03", "mount: (2.0e4", "mount", "expected a point within 10000 m of the origin on every axis"),
    ] {
        let (line, col, got, message) = BLOCK.refusal(&edit(&pectorals, from, to));
        assert_eq!((line, col, got), (10, 5, format!("robots[fish].params.pectoral_fins.{field}")));
        assert!(message.contains(expected), "{field}: {message}");
    }
}

#[test]
fn every_refused_parameter_is_reported_at_once() {
    let text = edit(FISH, "mass: 0.18", "mass: 0.0");
    let text = edit(&text, "normal: 1.0", "normal: NaN");
    let text = edit(&text, "max_torque: 1.0", "max_torque: 0.0");
    let fields: Vec<(usize, String)> =
        BLOCK.refusals(&text).into_iter().map(|(line, _, field, _)| (line, field)).collect();
    assert_eq!(
        fields,
        [
            (2, "robots[fish].params.head.mass".to_owned()),
            (8, "robots[fish].params.drag.normal".to_owned()),
            (9, "robots[fish].params.servo.max_torque".to_owned()),
        ]
    );
}

#[test]
fn what_ron_cannot_read_is_located_in_the_block() {
    // A field the fish does not have: at its name, the known ones listed.
    let (line, col, message) = BLOCK.unreadable(&edit(FISH, "depth: 0.08)", "depth: 0.08, colour: 1.0)"));
    assert_eq!((line, col), (2, 64));
    assert!(message.contains("Unexpected field named `colour`") && message.contains("`depth`"), "{message}");
    // A number written as a string: at the value.
    let (line, col, message) = BLOCK.unreadable(&edit(FISH, "mass: 0.07", "mass: \"heavy\""));
    assert_eq!((line, col), (4, 30));
    assert!(message.contains("Expected float"), "{message}");
    // A required field left out.
    let (_, _, message) =
        BLOCK.unreadable(&edit(FISH, "    servo: (stiffness: 5.0, damping: 0.05, max_torque: 1.0),\n", ""));
    assert!(message.contains("Unexpected missing field named `servo`"), "{message}");
    // One segment written without its list.
    let (_, _, message) =
        BLOCK.unreadable(&edit(FISH, SEGMENTS, "(length: 0.10, mass: 0.07, width: 0.03, depth: 0.06)"));
    assert!(message.contains("Expected opening `[`"), "{message}");
}
