//! Issue 14, plugins' parameters: every number a plugin reads is checked where it is written, with
//! the located error, before the robot is built. Each case used to run (exit 0 or "diverged")
//! with the value silently used, clamped or turned into NaN.

use crate::bad_input::error_of;
use crate::support::edited;

/// A shipped scene with one value changed; (field, message) of the error it gives.
fn broken_scene(path: &str, from: &str, to: &str) -> (String, String) {
    let (_, _, field, message) = error_of(&edited(path, from, to));
    (field, message)
}

#[test]
fn the_rowers_parameters_are_checked_at_their_field() {
    let rower = "scenes/p002_labriform_rower.ron";
    // NaN yaw damping was clamped to 0 by max(0.0), a negative one too.
    for (value, shown) in [("NaN", "got NaN"), ("-1.0", "got -1")] {
        let (field, message) = broken_scene(rower, "yaw_damping: 1.52e-3", &format!("yaw_damping: {value}"));
        assert_eq!(field, "robots[rower].params.body.yaw_damping");
        assert!(message.contains("expected a finite number >= 0") && message.contains(shown), "{message}");
    }
    let (field, message) = broken_scene(rower, "mount: (0.04, 0.03, 0.0)", "mount: (NaN, 0.03, 0.0)");
    assert_eq!(field, "robots[rower].params.fin.mount");
    assert!(message.contains("expected three finite numbers"), "{message}");
    // Lamb's prolate factors of a body wider than long are NaN.
    let (field, message) = broken_scene(rower, "width: 0.06", "width: 0.3");
    assert_eq!(field, "robots[rower].params.body.width");
    assert!(message.contains("expected a width below the length 0.185 m"), "{message}");
}

#[test]
fn the_sea_lions_parameters_are_checked_at_their_field() {
    let seal = "scenes/p004_sealion.ron";
    for (from, to, field, expected) in [
        (
            "cd_normal: 1.28, cd_plane: 0.08, mount: (0.1",
            "cd_normal: -1.28, cd_plane: 0.08, mount: (0.1",
            "foreflipper.cd_normal",
            "expected a finite number >= 0, got -1.28",
        ),
        (
            "mount: (0.1, 0.115, -0.03)",
            "mount: (NaN, 0.115, -0.03)",
            "foreflipper.mount",
            "expected three finite numbers",
        ),
        ("added_mass: 0.725", "added_mass: NaN", "hind_flipper.added_mass", "got NaN"),
        (
            "cd: (0.2, 0.0, 0.0), heave",
            "cd: (-0.2, 0.0, 0.0), heave",
            "main_body.cd",
            "expected three numbers >= 0, got (-0.2, 0, 0)",
        ),
        ("heave_drag_scale: 3.446", "heave_drag_scale: -1.0", "main_body.heave_drag_scale", ">= 0"),
        ("heave_drag_scale: 3.446", "heave_drag_scale: 1e3", "main_body.heave_drag_scale", "at most 100"),
        (
            "cd_y: 0.5232, area_y: 0.024875",
            "cd_y: -0.5232, area_y: 0.024875",
            "main_body.strips[0].cd_y",
            "got -0.5232",
        ),
        ("buoyancy_offset: 0.01959", "buoyancy_offset: inf", "buoyancy_offset", "expected a finite number, got inf"),
    ] {
        let (got, message) = broken_scene(seal, from, to);
        assert_eq!(got, format!("robots[seamour].params.{field}"));
        assert!(message.contains(expected), "{field}: {message}");
    }
    // The passive hinge's gains of a segmented flipper (the flow-tank rig).
    let (field, message) =
        broken_scene("tests/scenes/sealion_flow_tank.ron", "hinge_stiffness: 5.73e-4", "hinge_stiffness: NaN");
    assert_eq!(field, "robots[rig].params.foreflipper.segmented.hinge_stiffness");
    assert!(message.contains("got NaN"), "{message}");
}

#[test]
fn the_fishs_pectoral_mount_and_its_link_count_are_checked() {
    let (field, message) =
        broken_scene("scenes/p001_bcf_fish.ron", "mount: (0.05, 0.03, 0.0)", "mount: (0.05, inf, 0.0)");
    assert_eq!(field, "robots[fish001].params.pectoral_fins.mount");
    assert!(message.contains("expected three finite numbers"), "{message}");
    // 1001 more segments before the scene's two: head, 1003 segments and the caudal fin, 1005
    // links, beyond MAX_LINKS (200).
    let segment = "(length: 0.01, mass: 0.01, width: 0.01, depth: 0.01), ".repeat(1001);
    let (field, message) =
        broken_scene("scenes/p000_three_link_fish.ron", "segments: [", &format!("segments: [{segment}"));
    assert!(field.starts_with("robots[fish000]"), "{field}");
    assert!(message.contains("expected 1 to 200 links, got 1005"), "{message}");
}

#[test]
fn a_fish_section_too_thin_for_f32_is_refused_before_its_added_mass_is_integrated() {
    // Found by the fuzzer (tests/engine/fuzz.rs, seed 7, case 352): a head 1e-300 m deep made the
    // ellipsoid's quadrature run for ever (its panel count was infinite) before any check.
    let (field, message) = broken_scene("scenes/p000_three_link_fish.ron", "depth: 0.08)", "depth: 1e-300)");
    assert_eq!(field, "robots[fish000].params.head");
    assert!(
        message.contains("expected a number that rapier's f32 holds") && message.contains("got 5e-301"),
        "{message}"
    );
}

#[test]
fn the_sea_lions_strips_model_refuses_what_it_would_leave_unused() {
    // With `added_mass_model: Strips` the head's and the pelvis's added mass are their strips'
    // share of the main body's: one given as well is refused at its field, not dropped.
    let text = crate::support::text("scenes/p004_sealion.ron")
        .replace("added_mass_model: Kirchhoff,", "added_mass_model: Strips,")
        .replace(
            "head: (semi_axes: (0.11, 0.09, 0.08), mass: 2.33,",
            "head: (semi_axes: (0.11, 0.09, 0.08), mass: 2.33, added_mass: (1.0, 1.0, 1.0),",
        );
    let (_, _, field, message) = crate::bad_input::error_of(&text);
    assert_eq!(field, "robots[seamour].params.head.added_mass");
    assert!(message.contains("added_mass_model: Strips"), "{message}");
    // An unknown model is named with the two there are.
    let (_, _, _, message) = crate::bad_input::error_of(&crate::support::edited(
        "scenes/p004_sealion.ron",
        "added_mass_model: Kirchhoff,",
        "added_mass_model: Munk,",
    ));
    assert!(message.contains("Kirchhoff") && message.contains("Strips"), "{message}");
}
