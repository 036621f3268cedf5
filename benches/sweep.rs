//! A sweep's speed-up on the machine's cores (issue 11): the same eight points of the swimmer
//! (its gait frequency from 1 to 2.75 Hz, 1 s each), run by `nekton_run::run_points` on a rayon
//! pool of one thread and of every core, in one bench run. A sweep of N points on k cores should
//! take about N/k times one point: compare the two times (their ratio is the speed-up).
//!
//! Run with `cargo bench --bench sweep --profile dev` (the one build profile; the bench profile
//! would build everything again in release). Measured on this 2-core machine: median 285 ms on
//! one thread, 147 ms on two, a speed-up of 1.94.

#![allow(missing_docs)]

use nekton::run::{SweepAxis, load_points, points, run_points};
use nekton::scene::{LoadedScene, SceneSource};

fn main() {
    divan::main();
}

fn scenes() -> Vec<(usize, LoadedScene)> {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/swimmer.ron")).expect("the swimmer");
    let axes: Vec<SweepAxis> = ["duration=1.0", "robots[swimmer].gait.frequency=1.0:2.75:0.25"]
        .iter()
        .map(|s| s.parse().expect("an axis"))
        .collect();
    let points = points(&axes, false).expect("points");
    let loaded = load_points(&SceneSource::new("swimmer.ron", text), &nekton::registry(), &points).expect("they read");
    loaded.into_iter().enumerate().collect()
}

#[divan::bench(args = [1, 0], sample_count = 5)]
fn eight_points_on_threads(bencher: divan::Bencher, threads: usize) {
    // 0: rayon's default, every core.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a pool");
    let scenes = scenes();
    bencher.bench_local(|| pool.install(|| run_points(&scenes, None, &|_| {})));
}
