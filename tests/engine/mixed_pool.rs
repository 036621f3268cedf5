//! The mixed pool (scenes/mixed_pool.ron): the papers' seven robots in one pool for 60 s.

use crate::support::scene;

#[test]
fn seven_robots_share_a_pool_for_a_minute() {
    // Issue 3: 60 s of simulated time without divergence; the summary lists every robot;
    // robot-wall and robot-floor contacts happened; no body ended up inside another or outside
    // the pool.
    let loaded = scene("scenes/mixed_pool.ron");
    let pool = loaded.settings.pool.expect("a pool");
    let mut engine = loaded.build_engine().expect("builds");
    for _ in 0..(loaded.duration / loaded.settings.dt).round() as u64 {
        engine.step().expect("no divergence in the mixed pool");
    }
    let summaries = engine.summaries();
    let names: Vec<&str> = summaries.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["fish000", "fish001", "rower", "anguilliform", "carangiform", "combined", "seamour"]);
    let (mut wall, mut floor, mut deepest) = (0, 0, 0.0f64);
    for name in &names {
        let c = engine.contacts(name).expect("logged");
        println!(
            "mixed pool: {name}: floor {} steps, wall {} steps, other robots {} steps (deepest {:.4} m)",
            c.floor, c.wall, c.robot, c.deepest_robot_penetration
        );
        wall += c.wall;
        floor += c.floor;
        deepest = deepest.max(c.deepest_robot_penetration);
    }
    assert!(wall > 0, "some robot touched a wall");
    assert!(floor > 0, "some robot touched the floor");
    assert!(deepest < 0.01, "no body sank into another: deepest penetration {deepest} m");
    // Every link's centre is inside the pool (1 cm of slack for contact compliance).
    for report in engine.link_reports() {
        let p = engine.link_state(&report.robot, &report.link).expect("state").position.as_dvec3();
        let inside = p.x.abs() <= pool.size.x / 2.0 + 0.01
            && p.y.abs() <= pool.size.y / 2.0 + 0.01
            && p.z >= -0.01
            && p.z <= pool.size.z + 0.01;
        assert!(inside, "{} / {} ended at {p:?}, outside the pool", report.robot, report.link);
    }
}
