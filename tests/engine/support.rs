//! Helpers shared by the integration tests.

use nekton::core::Engine;
use nekton::scene::{LoadedScene, SceneError, SceneSource, load_scene, load_scene_str};
use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Loads a scene file by its path relative to the repository root.
pub fn scene(path: &str) -> LoadedScene {
    let full = root().join(path);
    load_scene(&full.to_string_lossy(), &nekton::registry()).unwrap_or_else(|e| panic!("{path} should load: {e}"))
}

/// Loads scene text under a name; the error if it does not load.
pub fn scene_text(name: &str, text: &str) -> Result<LoadedScene, SceneError> {
    load_scene_str(SceneSource::new(name, text), &nekton::registry())
}

/// A repository file's text.
pub fn text(path: &str) -> String {
    std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A repository file's text with the first `from` replaced by `to` (which must be there).
pub fn edited(path: &str, from: &str, to: &str) -> String {
    let text = text(path);
    assert!(text.contains(from), "{path} contains {from}");
    text.replacen(from, to, 1)
}

/// An engine for a scene file.
pub fn engine(path: &str) -> Engine {
    scene(path).build_engine().unwrap_or_else(|e| panic!("{path} should build: {e}"))
}

/// Steps `n` times, panicking on divergence.
pub fn steps(engine: &mut Engine, n: u64) {
    for _ in 0..n {
        engine.step().unwrap_or_else(|e| panic!("{e}"));
    }
}

/// Relative error |a - b| / |b|.
pub fn relative_error(value: f64, expected: f64) -> f64 {
    ((value - expected) / expected).abs()
}

/// Asserts `value` is within `tolerance` (relative) of `expected`, naming the case.
pub fn assert_close(case: &str, value: f64, expected: f64, tolerance: f64) {
    let error = relative_error(value, expected);
    println!("{case}: got {value:.6}, expected {expected} (relative error {error:.2e}, tolerance {tolerance:e})");
    assert!(
        error <= tolerance,
        "{case}: got {value}, expected {expected} (relative error {error:.3e} > tolerance {tolerance:e})"
    );
}

/// `count` copies of `text`, each with one to four bytes deleted, duplicated or replaced by one of
/// XML's and numbers' characters, drawn by a seeded xorshift64 (the same cases on every machine).
pub fn byte_mutations(text: &str, seed: u64, count: usize) -> Vec<String> {
    let mut state = seed;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    (0..count)
        .map(|_| {
            let mut bytes = text.as_bytes().to_vec();
            for _ in 0..1 + next() % 4 {
                let at = (next() as usize) % bytes.len();
                match next() % 3 {
                    0 => {
                        bytes.remove(at);
                    }
                    1 => bytes.insert(at, bytes[at]),
                    _ => bytes[at] = b"<>/=\" 0123456789-.exyz"[(next() % 22) as usize],
                }
            }
            String::from_utf8_lossy(&bytes).into_owned()
        })
        .collect()
}
