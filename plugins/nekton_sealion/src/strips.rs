//! Paper 004's own added mass (`added_mass_model: Strips`; its section 2.4): the main body's surge
//! added mass `X_udot` at its centre of mass; its sway and heave added mass `Y_vdot`, `Z_wdot`
//! shared over the model's eight segments (the head, six sections of the main body, the pelvis:
//! the strips of the scene) in proportion to each strip's area in that direction, each share at
//! its strip's centre; every added-mass force the added mass times the acceleration sensed at its
//! node (its eq. 22), so no Munk moment (`docs/physics.md` section 2.12).
//!
//! A share `m` at `r = (x, 0, 0)` on a link adds `diag(0, m_y, m_z)` to the link's `M11`, the
//! coupling `M12 = -D [r x]` (`M12[y][z] = m_y x`, `M12[z][y] = -m_z x`) and the rotational
//! `M22 = diag(0, m_z x^2, m_y x^2)`: the pitch and yaw inertia of the water the strips carry.

use crate::{Params, SideStrip};
use glam::{DMat3, DVec3};
use nekton_core::LinkSpec;
use nekton_hydro::{AddedMassForm, AddedMassMatrices};

/// What `added_mass_model: Strips` refuses in `p`, as (field, what is expected): a head's or a
/// pelvis's own `added_mass` (it would be left unused), and strips without area in y or z.
pub(crate) fn refusals(p: &Params) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (key, s) in [("head", &p.head), ("pelvis", &p.pelvis)] {
        if s.added_mass.is_some() {
            out.push((
                format!("{key}.added_mass"),
                format!(
                    "no `{key}.added_mass` with `added_mass_model: Strips` (the {key}'s added mass is then its \
                     strips' share of the main body's)"
                ),
            ));
        }
    }
    if per_area(1.0, 1.0, &[&p.main_body.strips, &p.head.strips, &p.pelvis.strips]).is_none() {
        out.push((
            "added_mass_model".to_owned(),
            "strips with area in y and in z for `added_mass_model: Strips` (the main body's sway and heave added \
             mass is shared over them by area)"
                .to_owned(),
        ));
    }
    out
}

/// Gives the main body, head and pelvis (`segments`, their indices in `links`) their strips'
/// added mass, and every link the acceleration form; `None` if the strips have no area (which
/// [`refusals`] reports first).
pub(crate) fn apply(links: &mut [LinkSpec], p: &Params, segments: [usize; 3]) -> Option<()> {
    let main = links[segments[0]].added_mass.translational;
    let per = per_area(main.y, main.z, &[&p.main_body.strips, &p.head.strips, &p.pelvis.strips])?;
    let surges = [(&p.main_body, main.x), (&p.head, 0.0), (&p.pelvis, 0.0)];
    for (index, (segment, surge)) in segments.into_iter().zip(surges) {
        let link = &mut links[index];
        link.added_mass = segment_added_mass(surge, &segment.strips, per);
        link.added_mass_basis = "paper 004's strips (section 2.4): the main body's Table 1 sway and heave added mass \
                                 shared over the strips by area, its surge at its centre"
            .to_owned();
    }
    for link in links.iter_mut() {
        link.added_mass_form = AddedMassForm::Acceleration;
    }
    Some(())
}

/// The sway and heave added mass per unit strip area, kg/m^2: `Y_vdot / sum A_y` and
/// `Z_wdot / sum A_z` over every strip of the model; `None` if the strips have no area in a
/// direction.
#[must_use]
pub(crate) fn per_area(sway: f64, heave: f64, strips: &[&[SideStrip]]) -> Option<(f64, f64)> {
    let (area_y, area_z) =
        strips.iter().flat_map(|s| s.iter()).fold((0.0, 0.0), |(y, z), t| (y + t.area_y, z + t.area_z));
    (area_y > 0.0 && area_z > 0.0).then(|| (sway / area_y, heave / area_z))
}

/// A segment's added mass from its strips' shares (`per_area`), with `surge` along its axis at
/// its centre.
#[must_use]
pub(crate) fn segment_added_mass(
    surge: f64,
    strips: &[SideStrip],
    (y_per_area, z_per_area): (f64, f64),
) -> AddedMassMatrices {
    let mut added = AddedMassMatrices::diagonal(DVec3::new(surge, 0.0, 0.0), DVec3::ZERO);
    for t in strips {
        let (m_y, m_z, x) = (y_per_area * t.area_y, z_per_area * t.area_z, t.x);
        let coupling = DMat3::from_cols(DVec3::ZERO, DVec3::new(0.0, 0.0, -m_z * x), DVec3::new(0.0, m_y * x, 0.0));
        let share = AddedMassMatrices {
            translational: DVec3::new(0.0, m_y, m_z),
            rotational: DVec3::new(0.0, m_z * x * x, m_y * x * x),
            coupling,
        };
        added = added.plus(&share);
    }
    added
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strip(x: f64, area_y: f64, area_z: f64) -> SideStrip {
        SideStrip { x, cd_y: 0.5, area_y, cd_z: 0.5, area_z }
    }

    #[test]
    fn the_shares_follow_the_areas_and_carry_their_lever_arms() {
        // Two strips on the body (areas y 0.01 and 0.03, z 0.02 and 0.02, at x = +0.2 and -0.1)
        // and one elsewhere (y 0.01, z 0.06): sum A_y = 0.05, sum A_z = 0.1, so with Y = 10 kg and
        // Z = 20 kg, 200 kg/m^2 in y and 200 in z. On the body: m_y = 2 and 6 kg, m_z = 4 and 4
        // kg. M11 = (1.5, 8, 8); M12[y][z] = 2 * 0.2 + 6 * -0.1 = -0.2, M12[z][y] = -(4 * 0.2 +
        // 4 * -0.1) = -0.4; M22 = (0, 4 * 0.04 + 4 * 0.01, 2 * 0.04 + 6 * 0.01) = (0, 0.2, 0.14).
        let body = [strip(0.2, 0.01, 0.02), strip(-0.1, 0.03, 0.02)];
        let other = [strip(0.0, 0.01, 0.06)];
        let per = per_area(10.0, 20.0, &[&body, &other]).expect("areas");
        assert!((per.0 - 200.0).abs() < 1e-9 && (per.1 - 200.0).abs() < 1e-9, "{per:?}");
        let added = segment_added_mass(1.5, &body, per);
        assert!((added.translational - DVec3::new(1.5, 8.0, 8.0)).length() < 1e-12, "{:?}", added.translational);
        assert!((added.coupling.z_axis.y - -0.2).abs() < 1e-12, "{:?}", added.coupling);
        assert!((added.coupling.y_axis.z - -0.4).abs() < 1e-12, "{:?}", added.coupling);
        assert!((added.rotational - DVec3::new(0.0, 0.2, 0.14)).length() < 1e-12, "{:?}", added.rotational);
        assert_eq!(per_area(10.0, 20.0, &[&[strip(0.0, 0.0, 0.1)]]), None);
    }
}
