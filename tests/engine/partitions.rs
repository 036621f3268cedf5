//! Both cores on one pool: with contacts off, the pool is split into one rapier
//! world per thread, stepped in parallel, and every number is the same, bit for bit, for any
//! thread count; with contacts on, it stays one world and the robots still touch.

use crate::support::{edited, scene, scene_text};
use nekton::core::Engine;
use nekton::scene::LoadedScene;

/// Every link's state and every robot's summary, printed with Rust's shortest round-trip
/// formatting: two runs print the same text exactly when their numbers have the same bits.
fn fingerprint(engine: &Engine) -> Vec<String> {
    let mut out: Vec<String> = engine
        .link_reports()
        .iter()
        .map(|r| format!("{}/{}: {:?}", r.robot, r.link, engine.link_state(&r.robot, &r.link).expect("a state")))
        .collect();
    out.extend(engine.summaries().iter().map(|s| format!("{s:?}")));
    out
}

/// Builds the scene stepped on `threads` threads, runs `steps` steps, and returns the engine.
fn run(loaded: &LoadedScene, threads: usize, steps: u64) -> Engine {
    let mut loaded = loaded.clone();
    loaded.settings.threads = threads;
    let mut engine = loaded.build_engine().expect("builds");
    for _ in 0..steps {
        engine.step().unwrap_or_else(|e| panic!("{threads} threads: {e}"));
    }
    engine
}

#[test]
fn the_papers_robots_give_the_same_bits_on_one_two_and_three_threads() {
    // The mixed pool's seven robots (every morphology, gait, servo law and added-mass path the
    // papers use, computed torque included) without contacts: 2 s each way.
    let text = edited("scenes/mixed_pool.ron", "pool: (size: (6.0, 3.0, 1.5), lid: true),", "contacts: false,");
    let loaded = scene_text("mixed_pool_apart.ron", &text).expect("loads");
    let one = run(&loaded, 1, 2000);
    assert_eq!(one.partitions(), 1);
    let reference = fingerprint(&one);
    assert_eq!(reference.len(), one.link_reports().len() + 7, "every link and every robot");
    for threads in [2, 3] {
        let engine = run(&loaded, threads, 2000);
        // Seven robots dealt round robin: every thread has a world of its own.
        assert_eq!(engine.partitions(), threads, "{threads} threads");
        let got = fingerprint(&engine);
        assert_eq!(reference.len(), got.len(), "{threads} threads: the same links and robots");
        for (a, b) in reference.iter().zip(&got) {
            assert_eq!(a, b, "{threads} threads against one");
        }
    }
}

#[test]
fn with_contacts_on_the_pool_stays_one_world_and_robots_still_touch() {
    let loaded = scene("scenes/mixed_pool.ron");
    let one = run(&loaded, 1, 3000);
    let two = run(&loaded, 2, 3000);
    assert_eq!(two.partitions(), 1, "robots that may touch share a world");
    assert_eq!(fingerprint(&one), fingerprint(&two));
    let touched: u64 = ["fish000", "fish001", "rower", "anguilliform", "carangiform", "combined", "seamour"]
        .iter()
        .map(|name| {
            let c = two.contacts(name).expect("logged");
            c.floor + c.wall + c.robot
        })
        .sum();
    assert!(touched > 0, "some robot touched the floor, a wall or another robot in 3 s");
}

#[test]
fn a_thread_count_out_of_range_is_refused() {
    let mut loaded = scene("scenes/swimmer.ron");
    for threads in [0, 257] {
        loaded.settings.threads = threads;
        let Err(e) = loaded.build_engine() else { panic!("{threads} threads should be refused") };
        let message = e.to_string();
        assert!(message.contains("threads") && message.contains("1 to 256"), "{threads}: {message}");
    }
}
