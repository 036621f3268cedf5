//! Property tests of the pure force models: what physics guarantees for any input in
//! the validated ranges. Drag and fins only take energy from a body; Kirchhoff's velocity terms of
//! added mass do no work; a fin's wrench turns with the fin; the ellipsoid's added mass follows
//! its axes; strip sums add up; everything is finite.

use glam::{DQuat, DVec3};
use nekton_hydro::added_mass::{self, AddedMassMatrices, kirchhoff_velocity_terms};
use nekton_hydro::drag::{DragStrip, QuadraticDrag, SlenderDrag, stokes_wrench, strip_drag_wrench};
use nekton_hydro::fin::{BladeFin, CoefficientLaw, Planform};
use nekton_hydro::{BodyVelocity, Wrench};
use proptest::prelude::*;

/// The power of a wrench on a body moving at `v`: `F . v + T . omega`, W.
fn power(w: &Wrench, v: &BodyVelocity) -> f64 {
    w.force.dot(v.linear) + w.torque.dot(v.angular)
}

fn vector(range: f64) -> impl Strategy<Value = DVec3> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn positive_vector(lo: f64, hi: f64) -> impl Strategy<Value = DVec3> {
    (lo..hi, lo..hi, lo..hi).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn velocity() -> impl Strategy<Value = BodyVelocity> {
    (vector(3.0), vector(20.0)).prop_map(|(linear, angular)| BodyVelocity { linear, angular })
}

fn rotation() -> impl Strategy<Value = DQuat> {
    (vector(1.0), 0.0..std::f64::consts::TAU).prop_filter_map("an axis", |(axis, angle)| {
        (axis.length() > 1e-3).then(|| DQuat::from_axis_angle(axis.normalize(), angle))
    })
}

fn law() -> impl Strategy<Value = CoefficientLaw> {
    prop_oneof![
        (0.5..3.5, 0.0..0.1).prop_map(|(cn_max, cd0)| CoefficientLaw::FlatPlate { cn_max, cd0 }),
        Just(CoefficientLaw::Labriform),
        (1.0..8.0, 0.0..0.05, 0.1..0.3).prop_map(|(aspect_ratio, cd0, stall)| CoefficientLaw::ThinAirfoil {
            aspect_ratio,
            cd0,
            oswald: 0.9,
            stall,
            cn_max: 1.2,
        }),
    ]
}

/// A rectangular fin of span `span` and chord `chord` with its root at `root`, span along `e_s`,
/// normal `n`, in `strips` strips.
fn fin(span: f64, chord: f64, root: DVec3, e_s: DVec3, n: DVec3, law: CoefficientLaw, strips: usize) -> BladeFin {
    BladeFin::new(&Planform::Rectangle { span, chord }, root, e_s, n, law, strips)
}

proptest! {
    #[test]
    fn drag_laws_only_take_energy(
        k in positive_vector(0.0, 50.0),
        k_angular in positive_vector(0.0, 1.0),
        v in velocity(),
        centres in proptest::collection::vec(vector(0.5), 1..8),
        coefficients in positive_vector(0.0, 10.0),
        (half_length, r_y, r_z) in (0.01..0.5, 0.005..0.1, 0.005..0.1),
    ) {
        let quadratic = QuadraticDrag { linear: k, angular: k_angular }.wrench(&v);
        prop_assert!(power(&quadratic, &v) <= 0.0, "quadratic: {}", power(&quadratic, &v));
        let strips: Vec<DragStrip> = centres.iter().map(|&centre| DragStrip { centre, coefficients }).collect();
        let strip = strip_drag_wrench(&strips, &v);
        prop_assert!(power(&strip, &v) <= 1e-12 * (1.0 + strip.force.length()), "strips: {}", power(&strip, &v));
        let slender = SlenderDrag::for_link(1000.0, half_length, r_y, r_z, 0.01, 1.0).wrench(&v);
        prop_assert!(power(&slender, &v) <= 1e-12, "slender: {}", power(&slender, &v));
        let stokes = stokes_wrench(1e-3, r_y, &v);
        prop_assert!(power(&stokes, &v) <= 0.0);
        for w in [quadratic, strip, slender, stokes] {
            prop_assert!(w.force.is_finite() && w.torque.is_finite());
        }
    }

    #[test]
    fn a_fin_only_takes_energy_and_turns_with_itself(
        law in law(),
        (span, chord, strips) in (0.01..0.3, 0.005..0.2, 1usize..40),
        root in vector(0.2),
        q in rotation(),
        v in velocity(),
    ) {
        // Lift is normal to each element's flow and drag against it, and neither has a spanwise
        // part: the power, summed over the elements, is -sum C_D q |v|, never positive.
        let f = fin(span, chord, root, DVec3::Y, DVec3::X, law.clone(), strips);
        let w = f.wrench(1000.0, &v);
        let scale = 1.0 + w.force.length() * v.linear.length() + w.torque.length() * v.angular.length();
        prop_assert!(power(&w, &v) <= 1e-9 * scale, "power {}", power(&w, &v));
        prop_assert!(w.force.is_finite() && w.torque.is_finite());
        // The same fin turned by q, seen at the turned velocity: the wrench turned by q.
        let turned = fin(span, chord, q * root, q * DVec3::Y, q * DVec3::X, law, strips);
        let tv = BodyVelocity { linear: q * v.linear, angular: q * v.angular };
        let tw = turned.wrench(1000.0, &tv);
        let tolerance = 1e-9 * (1.0 + w.force.length() + w.torque.length());
        prop_assert!((tw.force - q * w.force).length() <= tolerance, "{} vs {}", tw.force, q * w.force);
        prop_assert!((tw.torque - q * w.torque).length() <= tolerance, "{} vs {}", tw.torque, q * w.torque);
    }

    #[test]
    fn a_fins_strips_add_up(
        (span, chord, strips) in (0.01..0.3, 0.005..0.2, 1usize..20),
        v in velocity(),
    ) {
        // 2N strips over the span are N strips over each half, the outer half's root at S/2.
        let law = CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 };
        let whole = fin(span, chord, DVec3::ZERO, DVec3::Y, DVec3::X, law.clone(), 2 * strips).wrench(1000.0, &v);
        let inner = fin(0.5 * span, chord, DVec3::ZERO, DVec3::Y, DVec3::X, law.clone(), strips).wrench(1000.0, &v);
        let outer =
            fin(0.5 * span, chord, DVec3::Y * 0.5 * span, DVec3::Y, DVec3::X, law, strips).wrench(1000.0, &v);
        let sum = inner + outer;
        let tolerance = 1e-9 * (1.0 + whole.force.length() + whole.torque.length());
        prop_assert!((whole.force - sum.force).length() <= tolerance);
        prop_assert!((whole.torque - sum.torque).length() <= tolerance);
    }

    #[test]
    fn kirchhoffs_velocity_terms_do_no_work(
        translational in positive_vector(0.0, 10.0),
        rotational in positive_vector(0.0, 0.1),
        coupling in proptest::array::uniform9(-0.5..0.5f64),
        v in velocity(),
    ) {
        // f = -w x P, g = -v x P - w x L: f . v + g . w = -(w x P) . v - (v x P) . w = 0.
        let mut m = AddedMassMatrices::diagonal(translational, rotational);
        m.coupling = glam::DMat3::from_cols_array(&coupling);
        let w = kirchhoff_velocity_terms(&m, v.linear, v.angular);
        let scale = 1.0 + w.force.length() * v.linear.length() + w.torque.length() * v.angular.length();
        prop_assert!(power(&w, &v).abs() <= 1e-12 * scale, "power {}", power(&w, &v));
    }

    #[test]
    fn an_ellipsoids_added_mass_follows_its_axes((a, b, c) in (0.01..1.0, 0.01..1.0, 0.01..1.0)) {
        // Swapping two semi-axes swaps the matching entries (the same body, its axes renamed).
        let m = added_mass::ellipsoid(1000.0, DVec3::new(a, b, c));
        let swapped = added_mass::ellipsoid(1000.0, DVec3::new(b, a, c));
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + x.abs());
        prop_assert!(close(m.translational.x, swapped.translational.y));
        prop_assert!(close(m.translational.y, swapped.translational.x));
        prop_assert!(close(m.translational.z, swapped.translational.z));
        prop_assert!(close(m.rotational.x, swapped.rotational.y));
        prop_assert!(close(m.rotational.z, swapped.rotational.z));
        prop_assert!(m.translational.min_element() > 0.0 && m.rotational.min_element() >= 0.0);
        prop_assert!(m.translational.is_finite() && m.rotational.is_finite());
    }
}
