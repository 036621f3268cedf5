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
