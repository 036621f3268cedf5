//! What recording for Rerun costs: the mixed pool (scenes/mixed_pool.ron, 40 links) stepped 100
//! times bare, through `run_scene` with no recorder (recording off), and with the Rerun recorder
//! sampling at 30 Hz into an in-memory stream (every 33rd step at dt = 1 ms).
//!
//! Run with `cargo bench --bench recording`.

#![allow(missing_docs)]

use nekton::core::Engine;
use nekton::rerun::RerunRecorder;
use nekton::rerun::sdk::RecordingStreamBuilder;
use nekton::run::{RunControl, run_scene};

fn main() {
    divan::main();
}

const STEPS: usize = 100;

fn settled_pool() -> Engine {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/mixed_pool.ron");
    let scene = nekton::scene::load_scene(path, &nekton::registry()).expect("the shipped scene loads");
    let mut engine = scene.build_engine().expect("builds");
    for _ in 0..500 {
        engine.step().expect("no divergence");
    }
    engine
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn bare_steps(bencher: divan::Bencher) {
    let mut engine = settled_pool();
    bencher.counter(divan::counter::ItemsCount::new(STEPS)).bench_local(|| {
        for _ in 0..STEPS {
            engine.step().expect("steps");
        }
    });
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn recording_off(bencher: divan::Bencher) {
    let mut engine = settled_pool();
    let duration = STEPS as f64 * engine.dt();
    bencher
        .counter(divan::counter::ItemsCount::new(STEPS))
        .bench_local(|| run_scene(&mut engine, duration, 33, &mut [], RunControl::default()).expect("runs"));
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn rerun_at_30_hz(bencher: divan::Bencher) {
    let mut engine = settled_pool();
    let duration = STEPS as f64 * engine.dt();
    let (stream, _storage) = RecordingStreamBuilder::new("nekton_bench").memory().expect("memory stream");
    let mut recorder = RerunRecorder::new(stream, &engine, "mixed_pool").expect("recorder");
    bencher.counter(divan::counter::ItemsCount::new(STEPS)).bench_local(|| {
        run_scene(
            &mut engine,
            duration,
            33,
            &mut [&mut recorder as &mut dyn nekton::run::Recorder],
            RunControl::default(),
        )
        .expect("runs")
    });
}
