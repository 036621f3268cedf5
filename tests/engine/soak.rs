//! The soak: a million steps each (about 10 s for both on 2 cores, so the suite runs them;
//! `cargo test --workspace --test engine soak -- --nocapture` prints their numbers, and
//! scripts/long_checks.sh keeps its last output in docs/long_checks.md).

use crate::support::{engine, steps};
use glam::DVec3;
use nekton::core::Engine;

/// The body's energy: kinetic with its added mass, 1/2 (m v^2 + v_b . M11 v_b + w_b . (I + M22) w_b)
/// (the ellipsoid has no coupling M12), plus the buoyancy-gravity potential of a neutral body,
/// -rho V g (R b) . z with b its centre of buoyancy from its centre of mass.
fn energy(e: &Engine) -> f64 {
    let r = e.link_reports().into_iter().next().expect("one link");
    let s = e.link_state("body", "hull").expect("the hull");
    let rotation = s.rotation_f64();
    let (v, w) =
        (rotation.conjugate() * s.linear_velocity.as_dvec3(), rotation.conjugate() * s.angular_velocity.as_dvec3());
    let m11 = r.added_mass.translational;
    let kinetic =
        0.5 * (r.mass * v.length_squared() + v.dot(m11 * v) + w.dot((r.inertia + r.added_mass.rotational) * w));
    // rho V g = 1000 * 2.513274e-4 * 9.81 = 2.465522 N (the scene's); b = (0, 0, 0.005) m.
    kinetic - 2.465522 * (rotation * DVec3::new(0.0, 0.0, 0.005)).z
}

#[test]
fn soak_a_passive_body_keeps_its_energy_for_a_million_steps() {
    // From the end of the push (0.2 s), 1e6 steps of 1 ms; the energy is measured above its
    // least, the body upright at rest, -rho V g |b| = -2.465522 * 0.005 = -0.01232761 J. The
    // midpoint step (docs/physics.md section 2.10) keeps the energy of the body and its fluid;
    // the buoyancy's restoring moment, explicit, makes it wander by about 3e-4 without drifting
    // (the explicit Munk moment gained 3.25 % over the million steps). Held to 0.1 % either way.
    let mut e = engine("tests/scenes/soak_free_body.ron");
    steps(&mut e, 200);
    let least = -0.01232761;
    let e0 = energy(&e) - least;
    let mut farthest: f64 = 0.0;
    for block in 1..=100 {
        steps(&mut e, 10_000);
        let en = energy(&e) - least;
        farthest = farthest.max((en - e0).abs() / e0);
        if block % 10 == 0 {
            println!(
                "soak: {} steps, energy {en:.6e} J above the least ({:+.3e} of the start)",
                e.steps(),
                (en - e0) / e0
            );
        }
    }
    println!("soak: energy above the least {e0:.6e} J at the start, farthest from it {farthest:.3e} of it");
    assert!(farthest < 1e-3, "the energy moved by {farthest} of the start");
}

/// The process's resident memory, kB (Linux).
fn resident_kb() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmRSS")
}

/// Set in the child process the memory soak runs in.
const SOAK_CHILD: &str = "NEKTON_SOAK_CHILD";

#[test]
fn soak_a_swimmer_for_a_million_steps_in_flat_memory() {
    // The demo swimmer, 1e6 steps of 1 ms (1000 s, 2000 gait cycles): its memory after the first
    // 1e4 steps and at the end. Each cycle keeps one record (a hundred bytes): 0.2 MB in all.
    // The measure is the process's resident memory, which the suite's other tests, running beside
    // it, would move: the soak runs alone, in a child process of this test binary running this
    // test only.
    if std::env::var_os(SOAK_CHILD).is_none() {
        let exe = std::env::current_exe().expect("the test binary");
        let out = std::process::Command::new(exe)
            .args(["soak::soak_a_swimmer_for_a_million_steps_in_flat_memory", "--exact", "--nocapture"])
            .env(SOAK_CHILD, "1")
            .output()
            .expect("the soak's process runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        println!("{stdout}");
        assert!(out.status.success(), "the soak failed: {stdout}{}", String::from_utf8_lossy(&out.stderr));
        assert!(stdout.contains("1 passed"), "the child ran the soak: {stdout}");
        return;
    }
    let mut e = engine("scenes/swimmer.ron");
    steps(&mut e, 10_000);
    let start = resident_kb();
    for block in 1..=99 {
        steps(&mut e, 10_000);
        if block % 11 == 0 {
            println!("soak: {} steps, resident {} kB", e.steps(), resident_kb());
        }
    }
    let end = resident_kb();
    println!("soak: resident {start} kB after 1e4 steps, {end} kB after 1e6");
    assert!(end < start + 4096, "memory grew by {} kB", end - start);
}
