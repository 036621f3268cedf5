//! Drag models (`docs/physics.md` section 1).
//!
//! Every quadratic law is written `v |v|`, never `v^2`, so that drag always opposes motion.

use crate::kinematics::BodyVelocity;
use crate::wrench::Wrench;
use glam::DVec3;
use std::f64::consts::PI;

/// Per-axis quadratic (Morison) drag in the body frame:
/// `F_i = -k_i v_i |v_i|`, `T_i = -c_i omega_i |omega_i|`, with `k_i = 1/2 rho C_D,i A_i` (kg/m)
/// and `c_i` the rotational analogue (kg m^2). Acts at the reference point.
///
/// Source: Morison et al. (1950); Fossen, *Handbook of Marine Craft Hydrodynamics* (2011), 6.4.
/// The lumped form `w = -f v |v|` of paper 003 (f in kg/m) is the same law with `k = f`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct QuadraticDrag {
    /// Translational coefficients `k_i = 1/2 rho C_D,i A_i`, kg/m, per body axis.
    pub linear: DVec3,
    /// Rotational coefficients, kg m^2, per body axis.
    pub angular: DVec3,
}

impl QuadraticDrag {
    /// `k_i = 1/2 rho C_D,i A_i` from drag coefficients and reference areas per axis.
    #[must_use]
    pub fn from_coefficients(density: f64, drag_coefficient: DVec3, area: DVec3) -> Self {
        Self { linear: 0.5 * density * drag_coefficient * area, angular: DVec3::ZERO }
    }

    /// Paper 003's lumped resistance `w = -f v |v|` split tangential (along x) and normal (y, z),
    /// `f` in kg/m.
    #[must_use]
    pub fn lumped(tangential: f64, normal: f64) -> Self {
        Self { linear: DVec3::new(tangential, normal, normal), angular: DVec3::ZERO }
    }

    /// The wrench at the reference point for body-frame velocity `v`.
    #[must_use]
    pub fn wrench(&self, v: &BodyVelocity) -> Wrench {
        Wrench::new(-self.linear * v.linear * v.linear.abs(), -self.angular * v.angular * v.angular.abs())
    }
}

/// Normal/tangential drag of a slender link of length `2l` with elliptic section (Kelasidi et al.,
/// "Modeling of underwater snake robots", ICRA 2014, eqs. 4-6):
/// `f_t = -c_t v_x |v_x| - c_lin v_x`, `f_n,y = -c_n,y v_y |v_y|`, `f_n,z = -c_n,z v_z |v_z|`,
/// `c_t = 1/2 rho pi C_f (r_y + r_z)/2 (2l)`, `c_n,y = 1/2 rho C_D (2 r_z)(2l)` (the flow meets
/// the section's height), `c_n,z = 1/2 rho C_D (2 r_y)(2l)`.
/// A link spinning about its centre meets `tau = -lambda omega |omega|`, with
/// `lambda_z = rho C_D r_z l^4 / 2` (integral of the normal drag along the link: units kg m^2) and
/// `lambda_y = rho C_D r_y l^4 / 2`; none about the link's own axis.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SlenderDrag {
    /// Quadratic tangential coefficient `c_t`, kg/m.
    pub tangential: f64,
    /// Optional linear tangential coefficient `c_lin`, kg/s (skin friction at low Reynolds).
    pub tangential_linear: f64,
    /// Normal coefficients `(c_n,y, c_n,z)`, kg/m.
    pub normal: (f64, f64),
    /// Spin coefficients `(lambda_y, lambda_z)`, kg m^2.
    pub spin: (f64, f64),
}

impl SlenderDrag {
    /// Coefficients of a link of half-length `half_length` with section semi-axes `r_y`, `r_z`,
    /// skin-friction coefficient `c_f` and normal drag coefficient `c_d`.
    #[must_use]
    pub fn for_link(density: f64, half_length: f64, r_y: f64, r_z: f64, c_f: f64, c_d: f64) -> Self {
        let l = half_length;
        Self {
            tangential: 0.5 * density * PI * c_f * 0.5 * (r_y + r_z) * 2.0 * l,
            tangential_linear: 0.0,
            normal: (0.5 * density * c_d * 2.0 * r_z * 2.0 * l, 0.5 * density * c_d * 2.0 * r_y * 2.0 * l),
            spin: (density * c_d * r_y * l.powi(4) / 2.0, density * c_d * r_z * l.powi(4) / 2.0),
        }
    }

    /// The wrench at the link's centre for body-frame velocity `v`.
    #[must_use]
    pub fn wrench(&self, v: &BodyVelocity) -> Wrench {
        let (vx, vy, vz) = (v.linear.x, v.linear.y, v.linear.z);
        let force = DVec3::new(
            -self.tangential * vx * vx.abs() - self.tangential_linear * vx,
            -self.normal.0 * vy * vy.abs(),
            -self.normal.1 * vz * vz.abs(),
        );
        let w = v.angular;
        let torque = DVec3::new(0.0, -self.spin.0 * w.y * w.y.abs(), -self.spin.1 * w.z * w.z.abs());
        Wrench::new(force, torque)
    }
}

/// Linear (Stokes) drag of a sphere of radius `r` in a fluid of dynamic viscosity `mu`:
/// `F = -6 pi mu r v`, `T = -8 pi mu r^3 omega` (Stokes 1851; Lamb, *Hydrodynamics*, art. 334).
/// Valid for Re << 1; use it for slow motion only.
#[must_use]
pub fn stokes_wrench(viscosity: f64, radius: f64, v: &BodyVelocity) -> Wrench {
    Wrench::new(-6.0 * PI * viscosity * radius * v.linear, -8.0 * PI * viscosity * radius.powi(3) * v.angular)
}

/// Linear damping, diagonal in the body frame: `F = -D_v v`, `T = -D_w omega`, with `D_v`
/// (N s/m) and `D_w` (N m s/rad) the diagonals of the linear part `D` of an underwater vehicle's
/// damping matrix `D(nu) = D + D_n(nu)` (Fossen, *Handbook of Marine Craft Hydrodynamics and
/// Motion Control*, 2011, chapter 6, viscous damping): the skin friction and the low-speed terms
/// a vehicle's identification gives. `docs/physics.md` section 1.7.
#[must_use]
pub fn linear_damping_wrench(linear: DVec3, angular: DVec3, v: &BodyVelocity) -> Wrench {
    Wrench::new(-linear * v.linear, -angular * v.angular)
}

/// One strip of a body cut into strips (`docs/physics.md` section 1, "Strips"): its centre in the body
/// frame and its per-axis coefficients `k_i = 1/2 rho C_D,i A_i` (kg/m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragStrip {
    /// Strip centre relative to the body's reference point, body frame, m.
    pub centre: DVec3,
    /// Per-axis coefficients, kg/m.
    pub coefficients: DVec3,
}

/// Drag by strips: each strip sees `v_j = v + omega x r_j` and pushes back with
/// `F_j,i = -k_j,i v_j,i |v_j,i|` at its centre; the wrench is summed about the reference point.
#[must_use]
pub fn strip_drag_wrench(strips: &[DragStrip], v: &BodyVelocity) -> Wrench {
    strips.iter().fold(Wrench::ZERO, |sum, strip| {
        let vj = v.at_point(strip.centre);
        let force = -strip.coefficients * vj * vj.abs();
        sum + Wrench::force_at(force, strip.centre)
    })
}

/// Linearised backward-Euler factor for stiff quadratic drag on a light body (`docs/physics.md`
/// section 1): for `F = -k v |v|`, `F_eff = F / (1 + 2 k |v| dt / m_eff)`, with `m_eff` the mass on
/// that axis including added mass. It tends to 1 when `2 k |v| dt << m_eff` (drag not stiff) and
/// keeps a light fin from overshooting zero velocity within one step.
#[must_use]
pub fn implicit_drag_factor(k: f64, speed: f64, dt: f64, effective_mass: f64) -> f64 {
    1.0 / (1.0 + 2.0 * k * speed.abs() * dt / effective_mass)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn moving(linear: DVec3, angular: DVec3) -> BodyVelocity {
        BodyVelocity { linear, angular }
    }

    #[test]
    fn quadratic_drag_opposes_motion_and_quadruples_at_double_speed() {
        // Sphere r = 1 cm, C_D = 0.47: k = 0.5 * 1000 * 0.47 * pi * 1e-4 = 0.0738274 kg/m.
        let area = PI * 1e-4;
        let drag = QuadraticDrag::from_coefficients(1000.0, DVec3::splat(0.47), DVec3::splat(area));
        assert!((drag.linear.x - 0.073_827_4).abs() < 1e-7);
        let f1 = drag.wrench(&moving(DVec3::new(0.0, 0.0, -1.0), DVec3::ZERO)).force;
        let f2 = drag.wrench(&moving(DVec3::new(0.0, 0.0, -2.0), DVec3::ZERO)).force;
        assert!(f1.z > 0.0, "drag opposes a downward motion");
        assert!((f2.z / f1.z - 4.0).abs() < 1e-12);
        assert_eq!(drag.wrench(&BodyVelocity::default()), Wrench::ZERO);
    }

    #[test]
    fn lumped_drag_splits_tangential_and_normal() {
        let drag = QuadraticDrag::lumped(0.5, 2.0);
        let f = drag.wrench(&moving(DVec3::new(1.0, -2.0, 0.0), DVec3::ZERO)).force;
        assert_eq!(f, DVec3::new(-0.5, 8.0, 0.0));
    }

    #[test]
    fn slender_link_coefficients_match_kelasidi() {
        // 2l = 0.2 m, r_y = r_z = 0.02 m, C_f = 0.03, C_D = 2: c_t = 0.5*1000*pi*0.03*0.02*0.2
        // = 0.188496; c_n = 0.5*1000*2*0.04*0.2 = 8.0; lambda = 1000*2*0.02*0.1^4/2 = 0.002.
        let d = SlenderDrag::for_link(1000.0, 0.1, 0.02, 0.02, 0.03, 2.0);
        assert!((d.tangential - 0.188_495_6).abs() < 1e-6);
        assert!((d.normal.0 - 8.0).abs() < 1e-12 && (d.normal.1 - 8.0).abs() < 1e-12);
        assert!((d.spin.1 - 0.002).abs() < 1e-15);
        let w = d.wrench(&moving(DVec3::ZERO, DVec3::new(0.0, 0.0, 3.0)));
        assert!((w.torque.z + 0.018).abs() < 1e-15);
    }

    #[test]
    fn spin_torque_equals_the_normal_drag_integrated_along_the_link() {
        // Cut the link into many strips spinning about its centre; their summed torque is
        // lambda omega^2 with lambda = rho C_D r_z l^4 / 2.
        let (l, r_z, c_d, rho) = (0.1, 0.02, 2.0, 1000.0);
        let n = 2000;
        let ds = 2.0 * l / n as f64;
        let strips: Vec<DragStrip> = (0..n)
            .map(|i| DragStrip {
                centre: DVec3::new(-l + (i as f64 + 0.5) * ds, 0.0, 0.0),
                coefficients: DVec3::new(0.0, 0.5 * rho * c_d * 2.0 * r_z * ds, 0.0),
            })
            .collect();
        let omega = 2.0;
        let by_strips = strip_drag_wrench(&strips, &moving(DVec3::ZERO, DVec3::new(0.0, 0.0, omega)));
        let lambda = rho * c_d * r_z * l.powi(4) / 2.0;
        assert!((by_strips.torque.z + lambda * omega * omega).abs() < 1e-6 * lambda * omega * omega);
        assert!(by_strips.force.length() < 1e-12, "a centred spin has no net force");
    }

    #[test]
    fn one_strip_equals_the_same_strip_split_in_two() {
        let v = moving(DVec3::new(0.2, 0.3, -0.1), DVec3::ZERO);
        let one = [DragStrip { centre: DVec3::new(0.1, 0.0, 0.0), coefficients: DVec3::splat(2.0) }];
        let two = [
            DragStrip { centre: DVec3::new(0.1, 0.0, 0.0), coefficients: DVec3::splat(1.0) },
            DragStrip { centre: DVec3::new(0.1, 0.0, 0.0), coefficients: DVec3::splat(1.0) },
        ];
        let (a, b) = (strip_drag_wrench(&one, &v), strip_drag_wrench(&two, &v));
        assert!((a.force - b.force).length() < 1e-15 && (a.torque - b.torque).length() < 1e-15);
    }

    #[test]
    fn stokes_drag_of_a_small_sphere() {
        // r = 1 mm, mu = 1e-3, v = 1 mm/s: F = 6 pi 1e-3 1e-3 1e-3 = 1.884956e-8 N.
        let w = stokes_wrench(1e-3, 1e-3, &moving(DVec3::new(1e-3, 0.0, 0.0), DVec3::new(0.0, 0.0, 1.0)));
        assert!((w.force.x + 1.884_956e-8).abs() < 1e-13);
        assert!((w.torque.z + 8.0 * PI * 1e-12).abs() < 1e-20);
    }

    #[test]
    fn linear_damping_opposes_each_body_axis_on_its_own() {
        // D_v = (1, 2, 3) N s/m at v = (0.5, -1, 2) m/s: F = (-0.5, 2, -6) N; D_w = (0, 0, 4) at
        // omega = (1, 1, -0.25) rad/s: T = (0, 0, 1) N m.
        let w = linear_damping_wrench(
            DVec3::new(1.0, 2.0, 3.0),
            DVec3::new(0.0, 0.0, 4.0),
            &moving(DVec3::new(0.5, -1.0, 2.0), DVec3::new(1.0, 1.0, -0.25)),
        );
        assert_eq!((w.force, w.torque), (DVec3::new(-0.5, 2.0, -6.0), DVec3::new(0.0, 0.0, 1.0)));
    }

    #[test]
    fn implicit_factor_is_one_for_soft_drag_and_small_for_stiff() {
        assert!((implicit_drag_factor(1e-3, 0.1, 1e-3, 1.0) - 1.0).abs() < 1e-6);
        // 2 k |v| dt / m = 2 * 10 * 1 * 1e-3 / 1e-3 = 20 -> 1/21.
        assert!((implicit_drag_factor(10.0, 1.0, 1e-3, 1e-3) - 1.0 / 21.0).abs() < 1e-15);
    }
}
