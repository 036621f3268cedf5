//! The acceleration form of added mass (`added_mass_form: Acceleration`, docs/physics.md section
//! 2.12) through a scene: no Munk moment, the added mass times the body's acceleration in its
//! own axes; and its guard.

use crate::support::{edited, engine, scene_text, steps};

/// The planar body's yaw (rad) and its centre's world velocity in the plane (m/s).
fn yaw_and_velocity(e: &nekton::core::Engine) -> (f64, f64, f64) {
    let s = e.link_state("body", "hull").expect("the hull");
    let x = s.rotation.as_dquat() * glam::DVec3::X;
    let v = s.linear_velocity.as_dvec3();
    (x.y.atan2(x.x), v.x, v.y)
}

#[test]
fn in_the_acceleration_form_a_pushed_body_goes_straight_on_and_turns_only_by_its_torque() {
    // tests/scenes/planar_body_acceleration_form.ron, worked in its comment: after the push,
    // v = (0.0363636, 0.01) m/s and no turn; after the torque, 0.1 rad/s and the same velocity;
    // at 1 s the yaw is 0.065 rad. The step is first order in the explicit velocity products
    // (the turn's), so the bands are 1e-3 of each value; the straight path before the turn is
    // held to 1e-6 rad (rapier's f32 rounding).
    let mut e = engine("tests/scenes/planar_body_acceleration_form.ron");
    steps(&mut e, 250);
    let (yaw, vx, vy) = yaw_and_velocity(&e);
    println!("after the push: yaw {yaw:.3e} rad, v ({vx:.7}, {vy:.7}) m/s");
    assert!(yaw.abs() < 1e-6, "the push turned it by {yaw} rad");
    assert!((vx - 0.0363636).abs() < 1e-3 * 0.0363636 && (vy - 0.01).abs() < 1e-3 * 0.01, "v ({vx}, {vy})");
    steps(&mut e, 750);
    let (yaw, vx, vy) = yaw_and_velocity(&e);
    let rate = f64::from(e.link_state("body", "hull").expect("the hull").angular_velocity.z);
    println!("at 1 s: yaw {yaw:.6} rad (0.065), rate {rate:.6} rad/s (0.1), v ({vx:.7}, {vy:.7}) m/s");
    assert!((yaw - 0.065).abs() < 1e-3 * 0.065, "yaw {yaw}");
    assert!((rate - 0.1).abs() < 1e-3 * 0.1, "rate {rate}");
    assert!((vx - 0.0363636).abs() < 1e-3 * 0.0363636 && (vy - 0.01).abs() < 1e-3 * 0.01, "v ({vx}, {vy})");
}

#[test]
fn in_kirchhoffs_form_the_same_body_is_turned_by_its_munk_moment() {
    // The same scene in Kirchhoff's form: the Munk moment -(m_y - m_x) u v = -0.45 * 0.0364 *
    // 0.01 = -1.6e-4 N m at the end of the push turns it right (against the torque's left turn to
    // come) at about 1.6e-4 / 3e-3 = 0.055 rad/s^2, so by 0.3 s (before the torque) its yaw is
    // below -1e-4 rad, where the acceleration form's is 0.
    let text = edited(
        "tests/scenes/planar_body_acceleration_form.ron",
        "added_mass_form: Acceleration",
        "added_mass_form: Kirchhoff",
    );
    let scene = scene_text("kirchhoff.ron", &text).expect("reads");
    let mut e = scene.build_engine().expect("builds");
    steps(&mut e, 300);
    let (yaw, _, _) = yaw_and_velocity(&e);
    println!("Kirchhoff's form at 0.3 s: yaw {yaw:.3e} rad");
    assert!(yaw < -1e-4, "yaw {yaw}");
}

#[test]
fn the_acceleration_form_on_a_free_body_of_one_link_is_refused_at_its_field() {
    // A free robot of one link is stepped whole by Kirchhoff's equations, so the form cannot act
    // there: the error names the link's field and says what to do.
    let text = edited("tests/scenes/planar_body_acceleration_form.ron", "mount: Planar,", "");
    let error = scene_text("free.ron", &text).map(|_| ()).expect_err("refused").to_string();
    assert!(error.contains("robots[body].params.links[0].added_mass_form"), "{error}");
    assert!(error.contains("stepped whole by Kirchhoff's equations"), "{error}");
    let unknown = edited(
        "tests/scenes/planar_body_acceleration_form.ron",
        "added_mass_form: Acceleration",
        "added_mass_form: Munk",
    );
    let error = scene_text("unknown.ron", &unknown).map(|_| ()).expect_err("refused").to_string();
    assert!(
        error.starts_with("unknown.ron:") && error.contains("Kirchhoff") && error.contains("Acceleration"),
        "{error}"
    );
}
