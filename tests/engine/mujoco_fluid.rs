//! MuJoCo's ellipsoid fluid model through a scene.

use crate::support::{assert_close, engine, scene_text, steps};

#[test]
fn a_sphere_falls_to_the_terminal_speed_of_mujocos_model() {
    // tests/scenes/mujoco_sphere.ron: v_t = 1.33313 m/s worked by hand; 0.5 %.
    let mut e = engine("tests/scenes/mujoco_sphere.ron");
    steps(&mut e, 3000);
    let v = e.link_state("sphere", "ball").expect("ball").linear_velocity;
    assert_close("MuJoCo-model terminal speed", -v.z as f64, 1.33313, 0.005);
}

#[test]
fn mujocos_model_with_the_engines_added_mass_is_refused() {
    let text = std::fs::read_to_string(crate::support::root().join("tests/scenes/mujoco_sphere.ron")).expect("there");
    let text = text.replace("added_mass: Off,", "");
    let error = scene_text("mj.ron", &text).map(|_| ()).expect_err("rejected").to_string();
    assert!(error.contains("robots[sphere].params.links[0].fluid") && error.contains("added_mass: Off"), "{error}");
}

/// Cross-check against MuJoCo itself (the pinned Python package of
/// tests/crosscheck/requirements.txt): the same ellipsoids, velocities and coefficients through
/// tests/crosscheck/mujoco_fluid.py and through Nekton's model agree to 1e-6 of the largest
/// component, except for the added-mass velocity terms, which agree to 1e-3 of themselves: MuJoCo
/// takes the kappa integrals by one 15-point Gauss-Kronrod rule with 8-digit weights at compile
/// time (its `mjCGeom::GetAddedMassKappa`), which errs by up to 4e-4 on a flat disc, while
/// Nekton's are good to 1e-12. Ignored by default, since it needs Python and MuJoCo; .ci/run installs them
/// and runs it: `cargo test --test engine mujoco_crosscheck -- --ignored`.
#[test]
#[ignore = "needs python3 with mujoco==4.0.1 (pip install -r tests/crosscheck/requirements.txt)"]
fn mujoco_crosscheck() {
    use nekton::hydro::BodyVelocity;
    use nekton::hydro::mujoco_fluid::EllipsoidFluid;
    use std::io::Write;
    let cases: [[f64; 14]; 6] = [
        [0.1, 0.1, 0.1, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.25, 1.5, 1.0, 1.0],
        [0.3, 0.05, 0.02, 0.2, -0.4, 0.1, 0.5, -1.0, 2.0, 0.5, 0.25, 1.5, 1.0, 1.0],
        [0.1, 0.1, 0.001, 0.866, 0.0, -0.5, 0.0, 0.0, 0.0, 0.5, 0.25, 1.5, 1.0, 1.0],
        [0.2, 0.04, 0.04, 0.05, 0.3, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.05, 0.12, 0.03, -0.7, 0.2, 0.4, 1.5, 0.3, -0.2, 1.2, 0.1, 0.8, 0.5, 2.0],
        [0.1, 0.1, 0.001, 1e-3, 0.0, -5e-4, 0.0, 0.0, 0.0, 0.5, 0.25, 1.5, 1.0, 1.0],
    ];
    let script = crate::support::root().join("tests/crosscheck/mujoco_fluid.py");
    let mut child = std::process::Command::new("python3")
        .arg(&script)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("python3 runs");
    {
        let stdin = child.stdin.as_mut().expect("stdin");
        for c in &cases {
            writeln!(stdin, "{}", c.map(|x| x.to_string()).join(" ")).expect("written");
        }
    }
    let out = child.wait_with_output().expect("the script ends");
    assert!(out.status.success(), "the MuJoCo script failed: is mujoco==4.0.1 installed?");
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let rows: Vec<Vec<f64>> =
        text.lines().map(|l| l.split_whitespace().map(|x| x.parse().expect("a float")).collect()).collect();
    assert_eq!(rows.len(), cases.len());
    for (c, row) in cases.iter().zip(&rows) {
        let mut model = EllipsoidFluid::with_defaults(glam::DVec3::new(c[0], c[1], c[2]));
        (model.blunt, model.slender, model.angular, model.kutta, model.magnus) = (c[9], c[10], c[11], c[12], c[13]);
        let v =
            BodyVelocity { linear: glam::DVec3::new(c[3], c[4], c[5]), angular: glam::DVec3::new(c[6], c[7], c[8]) };
        let w = model.wrench(1000.0, 1e-3, &v);
        let added = model.added_mass_terms(1000.0, &v);
        let ours = [w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z];
        let added = [added.force.x, added.force.y, added.force.z, added.torque.x, added.torque.y, added.torque.z];
        assert_eq!(row.len(), 6, "MuJoCo's six components of case {c:?}");
        let scale = row.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-12);
        for (k, (a, b)) in ours.iter().zip(row).enumerate() {
            let tolerance = 1e-6 * scale + 1e-3 * added[k].abs();
            assert!((a - b).abs() <= tolerance, "case {c:?} component {k}: Nekton {a}, MuJoCo {b}");
        }
        println!(
            "MuJoCo cross-check {:?}: max |difference| {:.2e} of {:.3e}",
            &c[..3],
            ours.iter().zip(row).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max),
            scale
        );
    }
}

/// Cross-check of the inertia-box model against MuJoCo itself: `qfrc_fluid` of Gymnasium's
/// swimmer.xml (from the pinned gymnasium package) and of a tilted brick in a wind, at seeded
/// states (tests/crosscheck/mujoco_inertia_box.py), against Nekton's `InertiaBox` fed the same
/// bodies and velocities in f64 (wind subtracted by Nekton's own `relative_to_water`) and put
/// through MuJoCo's Jacobians of each body's centre of mass: equal to 1e-9 of the largest
/// component. Ignored by default, as the one above: `cargo test --test engine mujoco_crosscheck --
/// --ignored`.
#[test]
#[ignore = "needs python3 with mujoco==4.0.1 and gymnasium==1.4.0 (pip install -r tests/crosscheck/requirements.txt)"]
fn mujoco_crosscheck_inertia_box() {
    use glam::{DMat3, DQuat, DVec3};
    use nekton::hydro::BodyVelocity;
    use nekton::hydro::inertia_box::InertiaBox;
    let script = crate::support::root().join("tests/crosscheck/mujoco_inertia_box.py");
    let out = std::process::Command::new("python3").arg(&script).output().expect("python3 runs");
    assert!(out.status.success(), "the MuJoCo script failed: {}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let numbers = |v: &serde_json::Value| -> Vec<f64> {
        v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
    };
    let vector = |v: &serde_json::Value| DVec3::from_slice(&numbers(v));
    let cases = json["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), 8, "four states of each of the two models");
    for (n, case) in cases.iter().enumerate() {
        let (density, viscosity) = (case["density"].as_f64().unwrap(), case["viscosity"].as_f64().unwrap());
        let wind = vector(&case["wind"]);
        let mujoco = numbers(&case["qfrc_fluid"]);
        let mut ours = vec![0.0; mujoco.len()];
        for body in case["bodies"].as_array().expect("bodies") {
            let rows = numbers(&body["ximat"]);
            let rotation = DQuat::from_mat3(&DMat3::from_cols_slice(&rows).transpose());
            let v = BodyVelocity::relative_to_water(rotation, vector(&body["linear"]), vector(&body["angular"]), wind);
            let model = InertiaBox::from_inertia(body["mass"].as_f64().unwrap(), vector(&body["inertia"]));
            let wrench = model.wrench(density, viscosity, &v).rotated(rotation);
            let (jacp, jacr) = (body["jacp"].as_array().unwrap(), body["jacr"].as_array().unwrap());
            for i in 0..3 {
                let (p, r) = (numbers(&jacp[i]), numbers(&jacr[i]));
                for (k, q) in ours.iter_mut().enumerate() {
                    *q += p[k] * wrench.force[i] + r[k] * wrench.torque[i];
                }
            }
        }
        let scale = mujoco.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let worst = ours.iter().zip(&mujoco).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        println!("MuJoCo inertia-box cross-check, case {n}: max |difference| {worst:.2e} of {scale:.3e}");
        assert!(scale > 1.0, "case {n}: a state that moves the water");
        assert!(worst <= 1e-9 * scale, "case {n}: Nekton {ours:?}, MuJoCo {mujoco:?}");
    }
}
