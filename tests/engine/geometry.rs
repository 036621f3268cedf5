//! Issue 14, geometry that cannot be simulated: shapes too slender for their added-mass integrals
//! (an ellipsoid of 1000 m by 1 um overflowed them, or gave infinities the error then showed) and
//! inertias no body has, refused at their field.

use crate::bad_input::{broken, error_of};

#[test]
fn a_shape_more_slender_than_the_limit_is_refused_at_its_size() {
    let (_, _, field, message) =
        error_of(&broken("Sphere(radius: 0.05)", "Ellipsoid(semi_axes: (1000.0, 0.000001, 0.000001))"));
    assert_eq!(field, "robots[fish].params.links[0].shape.semi_axes");
    assert!(message.contains("at most 10000 times its shortest, got 1e9 times"), "{message}");
    // A plate 0.05 m in chord and span, 1 um thick: half-extents 0.025 / 5e-7 = 5e4.
    let (_, _, field, message) = error_of(&broken(
        "Plate(chord: 0.05, span: 0.05, thickness: 0.002)",
        "Plate(chord: 0.05, span: 0.05, thickness: 0.000001)",
    ));
    assert_eq!(field, "robots[fish].params.links[2].shape.thickness");
    assert!(message.contains("got 50000"), "{message}");
    // Below the limit is allowed: a plate 0.05 m square and 10 um thick (5000).
    crate::support::scene_text(
        "ok.ron",
        &broken(
            "Plate(chord: 0.05, span: 0.05, thickness: 0.002)",
            "Plate(chord: 0.05, span: 0.05, thickness: 0.00001)",
        ),
    )
    .expect("a ratio of 5000");
}

#[test]
fn principal_inertias_no_body_has_are_refused() {
    // I_x = 1 > I_y + I_z = 0.2.
    let (line, _, field, message) = error_of(&broken("mass: 0.5)", "mass: 0.5, inertia: (1.0, 0.1, 0.1))"));
    assert_eq!(line, 11);
    assert_eq!(field, "robots[fish].params.links[0].inertia");
    assert!(
        message.contains("none of which exceeds the sum of the other two") && message.contains("(1, 0.1, 0.1)"),
        "{message}"
    );
    // A flat body's equality (I_z = I_x + I_y) is allowed.
    crate::support::scene_text("ok.ron", &broken("mass: 0.5)", "mass: 0.5, inertia: (0.1, 0.2, 0.3))")).expect("flat");
}

/// The base scene in a 2 x 1 x 1 m pool with walls and a lid, its head (a sphere of 0.05 m) at
/// `position`; the error of building its engine.
fn pooled(position: &str) -> String {
    let text = broken("duration: 1.0,", "duration: 1.0,\n    pool: (size: (2.0, 1.0, 1.0), walls: true, lid: true),")
        .replacen(
            "morphology: \"chain\",",
            &format!("morphology: \"chain\",\n            pose: (position: {position}),"),
            1,
        );
    engine_error(&text)
}

/// The error of building the engine of a scene that reads, or "" if it builds.
fn engine_error(text: &str) -> String {
    let scene = crate::support::scene_text("pool.ron", text).expect("the scene reads");
    match scene.build_engine() {
        Ok(_) => String::new(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_robot_starting_through_the_pools_floor_walls_or_lid_is_refused() {
    // Found by the fuzzer (seed 13, case 14136): mixed_pool's `combined` chain moved to z = 0
    // left the floor at 3e5 m/s in its first step.
    let text = crate::support::edited(
        "scenes/mixed_pool.ron",
        "pose: (position: (1.0, -0.3, 0.25), yaw_deg: 90.0)",
        "pose: (position: (1.0, -0.3, 0.0), yaw_deg: 90.0)",
    );
    let message = engine_error(&text);
    assert!(message.contains("robots[combined]"), "{message}");
    assert!(message.contains("link `head` starts 0.0160 m through the floor of the pool"), "{message}");
    // The head, r = 0.05 m: 0.02 m into the floor, the +x wall and the lid, one at a time.
    assert!(pooled("(0.0, 0.0, 0.03)").contains("link `head` starts 0.0200 m through the floor"));
    assert!(pooled("(0.97, 0.0, 0.5)").contains("link `head` starts 0.0200 m through the wall at +x"));
    assert!(pooled("(0.0, 0.47, 0.5)").contains("link `head` starts 0.0200 m through the wall at +y"));
    assert!(pooled("(0.0, 0.0, 0.97)").contains("link `head` starts 0.0200 m through the lid"));
    // Resting on the floor is allowed.
    assert_eq!(pooled("(0.0, 0.0, 0.05)"), "");
}

#[test]
fn a_robot_starting_inside_another_robot_is_refused() {
    // Two copies of the base fish in a pool, the second's head (a sphere of r = 0.05 m) `gap`
    // metres ahead of the first's along x: at 0.06 m the two heads overlap by 2 r - 0.06 = 0.04 m
    // (the bodies behind them are 0.15 m and more apart); at 0.1 m they touch, which is allowed.
    let pair = |gap: f64| {
        let robot = |name: &str, x: f64| {
            crate::bad_input::BASE
                .split_once("robots: [")
                .and_then(|(_, rest)| rest.rsplit_once("],"))
                .map(|(robots, _)| {
                    robots.replacen(
                        "name: \"fish\",",
                        &format!("name: \"{name}\",\n            pose: (position: ({x}, 0.0, 0.5)),"),
                        1,
                    )
                })
                .expect("the base's robot")
        };
        let robots = format!("{}{}", robot("fish", 0.0), robot("fish2", gap));
        let text = format!(
            "(\n    version: 1,\n    dt: 0.001,\n    duration: 1.0,\n    pool: (size: (4.0, 2.0, 1.0)),\n    robots: [{robots}],\n)\n"
        );
        engine_error(&text)
    };
    let message = pair(0.06);
    assert!(
        message.contains("robot `fish2`, link `head` starts 0.0400 m inside robot `fish`, link `head`"),
        "{message}"
    );
    assert_eq!(pair(0.1), "");
    assert_eq!(pair(0.5), "");
}
