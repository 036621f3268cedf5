//! Lighthill's elongated-body theory: lateral added mass and the trailing-edge force
//! (`docs/physics.md` section 4).

use crate::added_mass::AddedMassMatrices;
use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// Lateral added mass per unit length of a section of full depth `s` across the motion,
/// `m = pi/4 rho s^2` (kg/m): the added mass of a flat plate of chord `s` in 2D potential flow.
#[must_use]
pub fn section_added_mass(density: f64, depth: f64) -> f64 {
    PI / 4.0 * density * depth * depth
}

/// The lateral added mass of a link of length `l` along body x whose section depth varies
/// linearly from `depth_front` (at `x = +l/2`, head-ward) to `depth_back` (at `-l/2`), and whose
/// width (across vertical motion) does so from `width_front` to `width_back`, about the link's
/// centre. Each strip `dx` at `x` moves across at `v_y + omega_z x` (sway) and `v_z - omega_y x`
/// (heave) and carries the impulse `m_y (v_y + omega_z x) dx` and `m_z (v_z - omega_y x) dx`, with
/// `m_y = pi/4 rho s(x)^2`, `m_z = pi/4 rho w(x)^2` (Lighthill 1960, section 4.1 of
/// `docs/physics.md`). Summed over the strips, with `M = integral m dx`, `S = integral m x dx`,
/// `I = integral m x^2 dx`:
///
/// ```text
/// M11 = diag(0, M_y, M_z),   M22 = diag(0, I_z, I_y),   M12[y][z] = S_y,   M12[z][y] = -S_z
/// ```
///
/// none along the link or about it. A tapered link has `S != 0`: its added mass sits toward the
/// deeper end, so that a rotation about its centre moves fluid impulse, and sway makes an angular
/// impulse. With linear sections the integrands are polynomials of degree 4 at most, so 4-point
/// Gauss-Legendre quadrature is exact.
#[must_use]
pub fn lateral_strip_added_mass(density: f64, length: f64, depth: (f64, f64), width: (f64, f64)) -> AddedMassMatrices {
    const NODES: [f64; 4] =
        [-0.861_136_311_594_052_6, -0.339_981_043_584_856_3, 0.339_981_043_584_856_3, 0.861_136_311_594_052_6];
    const WEIGHTS: [f64; 4] =
        [0.347_854_845_137_453_9, 0.652_145_154_862_546_1, 0.652_145_154_862_546_1, 0.347_854_845_137_453_9];
    let mut m = AddedMassMatrices::ZERO;
    let (mut first_y, mut first_z) = (0.0, 0.0);
    for (node, weight) in NODES.iter().zip(WEIGHTS) {
        let x = 0.5 * length * node;
        let u = 0.5 - x / length;
        let s = depth.0 + (depth.1 - depth.0) * u;
        let w = width.0 + (width.1 - width.0) * u;
        let dx = 0.5 * length * weight;
        let (my, mz) = (section_added_mass(density, s) * dx, section_added_mass(density, w) * dx);
        m.translational += DVec3::new(0.0, my, mz);
        m.rotational += DVec3::new(0.0, mz * x * x, my * x * x);
        first_y += my * x;
        first_z += mz * x;
    }
    m.coupling = DMat3::from_cols(DVec3::ZERO, DVec3::new(0.0, 0.0, -first_z), DVec3::new(0.0, first_y, 0.0));
    m
}

/// The force of the water on the body at its trailing edge (Lighthill 1971, "Large-amplitude
/// elongated-body theory of fish locomotion", Proc. R. Soc. B 179):
/// `F_TE = -m w u n + 1/2 m w^2 t`, with `t` the unit body tangent at the tip pointing head-ward,
/// `n` a unit normal (the body's lateral axis; its sign does not matter), `v` the tip's velocity
/// relative to the water, `u = v . t`, `w = v . n`, and `m` the lateral added mass per unit
/// length there. Averaged over a cycle of small amplitude it gives Lighthill's 1960 thrust
/// `m/2 <(dh/dt)^2 - U^2 (dh/dx)^2>`.
#[must_use]
pub fn trailing_edge_force(m: f64, velocity: DVec3, tangent: DVec3, normal: DVec3) -> DVec3 {
    let (u, w) = (velocity.dot(tangent), velocity.dot(normal));
    -m * w * u * normal + 0.5 * m * w * w * tangent
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn section_added_mass_of_case_a9() {
        // docs/validation.md A9: s = 0.08 m -> m = pi/4 * 1000 * 0.0064 = 5.027 kg/m.
        assert!((section_added_mass(1000.0, 0.08) - 5.026_548).abs() < 1e-6);
    }

    #[test]
    fn a_constant_section_integrates_exactly() {
        // l = 0.1, s = 0.08: M_y = 0.5026548 kg; about z: m l^3 / 12 = 5.026548 * 1e-3 / 12.
        let m = lateral_strip_added_mass(1000.0, 0.1, (0.08, 0.08), (0.0, 0.0));
        assert!((m.translational.y - 0.502_654_8).abs() < 1e-7);
        assert_eq!(m.translational.x, 0.0);
        assert_eq!(m.translational.z, 0.0);
        assert!((m.rotational.z - 5.026_548e-3 / 12.0).abs() < 1e-9);
    }

    #[test]
    fn a_tapered_section_by_hand() {
        // l = 0.2, depth 0.1 -> 0.0 (head-ward to tail-ward), width 0: integral of
        // pi/4 rho s^2 = pi/4 * 1000 * 0.01 * 0.2 / 3 = pi / 6 kg.
        let m = lateral_strip_added_mass(1000.0, 0.2, (0.1, 0.0), (0.0, 0.0));
        assert!((m.translational.y - std::f64::consts::FRAC_PI_6).abs() < 1e-12);
    }

    #[test]
    fn a_tapered_link_couples_sway_and_yaw() {
        // l = 0.2, depth 0.1 (front, x = +0.1) -> 0.02 (back), so s(x) = 0.06 + 0.4 x, and
        // m_y = 250 pi (0.0036 + 0.048 x + 0.16 x^2) kg/m. Over x in [-0.1, 0.1]:
        // M_y = 250 pi (0.0036 * 0.2 + 0.16 * 0.002/3) = 0.6492625 kg,
        // S_y = 250 pi (0.048 * 0.002/3) = 0.02513274 kg m (toward the deeper front),
        // I_z = 250 pi (0.0036 * 0.002/3 + 0.16 * 0.00002/5) = 2.387610e-3 kg m^2.
        let m = lateral_strip_added_mass(1000.0, 0.2, (0.1, 0.02), (0.0, 0.0));
        assert!((m.translational.y - 0.649_262_5).abs() < 1e-7, "{m:?}");
        assert!((m.rotational.z - 2.387_610e-3).abs() < 1e-9, "{m:?}");
        assert!((m.coupling.col(2).y - 0.025_132_74).abs() < 1e-8, "{m:?}");
        // Sway at 1 m/s makes the angular impulse S_y about z; yaw at 1 rad/s the impulse S_y on y.
        let (p, l) = m.impulse(DVec3::Y, DVec3::ZERO);
        assert!((p - DVec3::new(0.0, 0.649_262_5, 0.0)).length() < 1e-7 && (l.z - 0.025_132_74).abs() < 1e-8);
        let (p, l) = m.impulse(DVec3::ZERO, DVec3::Z);
        assert!((p.y - 0.025_132_74).abs() < 1e-8 && (l.z - 2.387_610e-3).abs() < 1e-9);
        // The same taper in width: heave v_z - omega_y x, so M12[z][y] = -S_z.
        let m = lateral_strip_added_mass(1000.0, 0.2, (0.0, 0.0), (0.1, 0.02));
        assert!((m.coupling.col(1).z + 0.025_132_74).abs() < 1e-8, "{m:?}");
        assert!((m.rotational.y - 2.387_610e-3).abs() < 1e-9, "{m:?}");
        // A constant section has no coupling.
        let m = lateral_strip_added_mass(1000.0, 0.2, (0.08, 0.08), (0.05, 0.05));
        assert!(m.coupling.abs_diff_eq(glam::DMat3::ZERO, 1e-15), "{m:?}");
    }

    #[test]
    fn trailing_edge_force_by_hand() {
        // A tip moving head-ward at u = 0.3 with lateral w = 0.1: F = -m 0.1 0.3 n + m/2 0.01 t.
        let (t, n) = (DVec3::X, DVec3::Y);
        let f = trailing_edge_force(2.0, DVec3::new(0.3, 0.1, 0.0), t, n);
        assert!((f - DVec3::new(0.01, -0.06, 0.0)).length() < 1e-15);
        // Flipping the normal changes nothing.
        assert_eq!(f, trailing_edge_force(2.0, DVec3::new(0.3, 0.1, 0.0), t, -n));
    }

    #[test]
    fn small_amplitude_mean_thrust_of_case_a9() {
        // h = H sin(k x - w t) at the tail x = L, towed at U: time-mean forward force
        // = m H^2 k^2 (c^2 - U^2) / 4 = 0.01488 N (docs/validation.md A9) for the tip alone, in the limit
        // of small slope; here the tangent is tilted by the local slope.
        let (m, h, l, f, u) = (section_added_mass(1000.0, 0.08), 0.01, 0.3, 2.0, 0.3);
        let (k, w) = (std::f64::consts::TAU / l, std::f64::consts::TAU * f);
        let steps = 4000;
        let mut mean = 0.0;
        for i in 0..steps {
            let t = i as f64 / (f * steps as f64);
            let (slope, lateral) = (h * k * (k * l - w * t).cos(), -h * w * (k * l - w * t).cos());
            let tangent = DVec3::new(1.0, -slope, 0.0).normalize();
            let normal = DVec3::new(slope, 1.0, 0.0).normalize();
            mean += trailing_edge_force(m, DVec3::new(u, lateral, 0.0), tangent, normal).x / steps as f64;
        }
        assert!((mean - 0.01488).abs() < 0.01 * 0.01488, "mean thrust {mean}");
    }
}
