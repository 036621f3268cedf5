//! The added mass's acceleration form: the force of the added mass taken as the added mass times
//! the link's acceleration in its own axes, `F = -M11 a_b`, with no moment of its own, as
//! block-diagram models build it (paper 004, section 2.4, its eq. 22: "Added mass = M_a a, where
//! a is the acceleration sensed at the same node"; `docs/physics.md` section 2.12).
//!
//! Kirchhoff's equations (section 2.8) give the force `-(dP/dt + omega x P)` and the moment
//! `-(dL/dt + omega x L + v x P)` of the fluid impulse `P = M11 v + M12 omega`, `L = M12^T v +
//! M22 omega` (body frame; `dP/dt` the rate of its body-frame components). The acceleration form
//! keeps the terms in `dv/dt` and replaces the velocity products by those of the acceleration
//! `a_b = dv/dt + omega x v`:
//!
//! ```text
//! F = -(M11 (dv/dt + omega x v) + M12 domega/dt),   M = -(M12^T (dv/dt + omega x v) + M22 domega/dt) - omega x (M22 omega)
//! ```
//!
//! so it differs from Kirchhoff's by
//!
//! ```text
//! dF = omega x P - M11 (omega x v),    dM = omega x L - M12^T (omega x v) + v x P
//! ```
//!
//! (the `M22` terms are those of a rigid body's inertia, the same in both). Without `v x P` there
//! is no Munk moment: a slender body coasting at an angle of attack is not turned broadside, and
//! the heave force of a pitch rate `q` at surge speed `u` is `m_z q u` instead of Kirchhoff's
//! `m_x q u`. For a link's strips, `M12` sums each strip's `-m_i [r_i x]`, and `dM` is then the
//! sum of `r_i x dF_i` of the strips' own accelerations, but for the centripetal part of a roll
//! (`m_i (omega x (omega x r_i))` with `omega` out of the strips' plane), which the aggregate cannot
//! carry. The form is not Kirchhoff's and does not keep the energy of a body in ideal fluid: its
//! power is `-dE_a/dt - (omega x v) . M11 v`.

use crate::AddedMassMatrices;
use glam::DVec3;

/// How a link's added mass acts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AddedMassForm {
    /// Kirchhoff's equations: the force and moment of the fluid impulse, the Munk moment with them
    /// (potential flow; `docs/physics.md` section 2.8).
    #[default]
    Kirchhoff,
    /// The added mass times the link's acceleration in its own axes, no Munk moment (paper 004's
    /// eq. 22, and block-diagram models in general).
    Acceleration,
}

/// What the acceleration form adds to Kirchhoff's force and moment on a link moving at `v`,
/// `omega` (body frame): `(omega x P - M11 (omega x v), omega x L - M12^T (omega x v) + v x P)`
/// with `(P, L)` the impulse of `added` (its `M22` ignored: it acts as a rigid body's inertia in
/// both forms).
#[must_use]
pub fn acceleration_form_change(added: &AddedMassMatrices, v: DVec3, omega: DVec3) -> (DVec3, DVec3) {
    let translational = AddedMassMatrices { rotational: DVec3::ZERO, ..*added };
    let (p, l) = translational.impulse(v, omega);
    let turned = omega.cross(v);
    let force = omega.cross(p) - added.translational * turned;
    let moment = omega.cross(l) - added.coupling.transpose() * turned + v.cross(p);
    (force, moment)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DMat3;

    fn close(a: DVec3, b: DVec3) {
        assert!((a - b).length() < 1e-12, "{a} against {b}");
    }

    #[test]
    fn a_pitch_rate_at_surge_speed_lifts_with_the_heave_mass_and_there_is_no_munk_moment() {
        // M11 = diag(1, 20, 25) kg, no coupling; u = 0.25, w = 0.05 m/s, q = 0.3 rad/s (pitch).
        // omega x v = (q w, 0, -q u) = (0.015, 0, -0.075); P = (0.25, 0, 1.25).
        // dF = omega x P - M11 (omega x v) = (q P_z, 0, -q P_x) - (0.015, 0, -1.875)
        //    = (0.375 - 0.015, 0, -0.075 + 1.875) = (0.36, 0, 1.8).
        // dM = v x P = (0, w P_x - u P_z, 0) = (0, 0.0125 - 0.3125, 0) = (0, -0.3, 0): it cancels
        // Kirchhoff's Munk moment -v x P = (0, (m_z - m_x) u w, 0) = (0, 0.3, 0).
        let added = AddedMassMatrices::diagonal(DVec3::new(1.0, 20.0, 25.0), DVec3::new(0.1, 0.2, 0.3));
        let (force, moment) = acceleration_form_change(&added, DVec3::new(0.25, 0.0, 0.05), DVec3::new(0.0, 0.3, 0.0));
        close(force, DVec3::new(0.36, 0.0, 1.8));
        close(moment, DVec3::new(0.0, -0.3, 0.0));
    }

    #[test]
    fn an_isotropic_added_mass_is_the_same_in_both_forms() {
        // M11 = m I: omega x (m v) = m (omega x v), and v x (m v) = 0.
        let added = AddedMassMatrices::diagonal(DVec3::splat(2.0), DVec3::ZERO);
        let (force, moment) = acceleration_form_change(&added, DVec3::new(0.3, -0.2, 0.1), DVec3::new(0.5, 1.0, -2.0));
        close(force, DVec3::ZERO);
        close(moment, DVec3::ZERO);
    }

    #[test]
    fn a_strip_off_the_centre_pitches_the_link_by_its_own_acceleration() {
        // One strip of heave mass m = 2 kg at r = (0.5, 0, 0): M11 = diag(0, 0, 2) and
        // M12 = -M11 [r x], whose one entry is M12[z][y] = -m r_x = -1 (P_z = -1 q). At u = 0.4
        // m/s and q = 0.5 rad/s the strip moves at v_p = v + omega x r = (0.4, 0, -0.25) and its
        // acceleration in the link's axes is omega x v_p = (-0.125, 0, -0.2): its force -m a_z =
        // 0.4 along z, and about the centre r x F = (0, -0.2, 0). Kirchhoff's: P = (0, 0, -0.5),
        // L = M12^T v = 0 (M22 omega acts as the rigid inertia in both forms), so F_K =
        // -omega x P = (0.25, 0, 0) and M_K = -v x P = (0, -0.2, 0). So dF = (-0.25, 0, 0.4)
        // and dM = 0: the strip's pitching moment is the same in both forms.
        let added = AddedMassMatrices {
            translational: DVec3::new(0.0, 0.0, 2.0),
            rotational: DVec3::new(0.0, 0.5, 0.0),
            coupling: DMat3::from_cols(DVec3::ZERO, DVec3::new(0.0, 0.0, -1.0), DVec3::ZERO),
        };
        let (force, moment) = acceleration_form_change(&added, DVec3::new(0.4, 0.0, 0.0), DVec3::new(0.0, 0.5, 0.0));
        close(force, DVec3::new(-0.25, 0.0, 0.4));
        close(moment, DVec3::ZERO);
    }
}
