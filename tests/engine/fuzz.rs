//! Issue 14's fuzzer: the shipped scenes, mutated (numbers to NaN, infinities, zero, negatives and
//! 1e+-300, counts to huge, names to paths, empty and duplicates), each run by the binary under a
//! wall-clock and memory limit. Whatever the input, the engine answers with exit 0, 1 (a real
//! divergence, named) or 2 (refused, located): never a panic, an abort, a hang or a memory blow-up.
//!
//! CI runs `NEKTON_FUZZ_CASES` cases (default 48) from seed `NEKTON_FUZZ_SEED` (default 1); a long
//! run is `NEKTON_FUZZ_CASES=2000 cargo test --test engine fuzz -- --nocapture`, which prints every
//! exit-1 case for triage.

use crate::support::root;
use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A small, seeded generator (xorshift64*): the cases are the same on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

const NUMBERS: [&str; 12] =
    ["NaN", "inf", "-inf", "0.0", "0", "-1.0", "1e300", "-1e300", "1e-300", "1e9", "1000000000000", "-0.0"];
const NAMES: [&str; 5] = ["../x", "", "a/b", "head", "fish000"];

/// The byte ranges of the number literals in `text` outside comments and strings.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let (mut out, mut i) = (Vec::new(), 0);
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += 1;
                }
                i += 1;
            }
            b'0'..=b'9' if i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_') => {
                let start = if i > 0 && bytes[i - 1] == b'-' { i - 1 } else { i };
                while i < bytes.len()
                    && (bytes[i].is_ascii_digit() || matches!(bytes[i], b'.' | b'e' | b'E' | b'-' | b'+'))
                {
                    i += 1;
                }
                out.push((start, i));
            }
            _ => i += 1,
        }
    }
    out
}

/// One mutation of `text`: one to three numbers replaced, or a name.
fn mutate(text: &str, rng: &mut Rng) -> (String, String) {
    if rng.below(5) == 0 {
        let names: Vec<usize> = text.match_indices("name: \"").map(|(i, _)| i + 7).collect();
        if let Some(&at) = names.get(rng.below(names.len().max(1))) {
            let end = at + text[at..].find('"').expect("a closing quote");
            let to = NAMES[rng.below(NAMES.len())];
            return (format!("{}{to}{}", &text[..at], &text[end..]), format!("name `{}` -> `{to}`", &text[at..end]));
        }
    }
    let spots = numbers(text);
    let mut picked: Vec<(usize, usize, &str)> = Vec::new();
    for _ in 0..1 + rng.below(3) {
        let (a, b) = spots[rng.below(spots.len())];
        picked.push((a, b, NUMBERS[rng.below(NUMBERS.len())]));
    }
    picked.sort_by_key(|p| std::cmp::Reverse(p.0));
    picked.dedup_by_key(|p| p.0);
    let mut out = text.to_owned();
    let mut what = Vec::new();
    for (a, b, to) in picked {
        what.push(format!("{} at byte {a} -> {to}", &text[a..b]));
        out.replace_range(a..b, to);
    }
    (out, what.join(", "))
}

/// Runs the binary on `scene` for 0.05 s of simulated time under a 4 GiB address-space limit;
/// `None` when it is still running after `limit`.
fn run(scene: &std::path::Path, limit: Duration) -> Option<(Option<i32>, String)> {
    let binary = env!("CARGO_BIN_EXE_nekton");
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v 4194304; exec '{binary}' run '{}' --duration 0.05 --quiet", scene.display()))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("waits") {
            let mut err = String::new();
            child.stderr.take().expect("piped").read_to_string(&mut err).ok();
            return Some((status.code(), err));
        }
        if start.elapsed() > limit {
            child.kill().ok();
            child.wait().ok();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

#[test]
fn mutated_scenes_exit_0_1_or_2_and_never_panic_hang_or_abort() {
    let cases: usize = std::env::var("NEKTON_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(48);
    let seed: u64 = std::env::var("NEKTON_FUZZ_SEED").ok().and_then(|v| v.parse().ok()).unwrap_or(1);
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut scenes: Vec<std::path::PathBuf> = std::fs::read_dir(root().join("scenes"))
        .expect("scenes/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    scenes.sort();
    let dir = std::env::temp_dir().join(format!("nekton-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    let (mut counts, mut failures) = ([0usize; 3], Vec::new());
    for case in 0..cases {
        let source = &scenes[rng.below(scenes.len())];
        let text = std::fs::read_to_string(source).expect("shipped");
        let (mutated, what) = mutate(&text, &mut rng);
        let file = dir.join(format!("case{case}.ron"));
        std::fs::write(&file, &mutated).expect("written");
        let name = source.file_name().expect("a file").to_string_lossy().into_owned();
        match run(&file, Duration::from_secs(60)) {
            None => failures.push(format!("case {case} ({name}: {what}): still running after 60 s")),
            Some((code @ Some(0..=2), err)) if !err.contains("panicked") => {
                let code = code.expect("matched") as usize;
                counts[code] += 1;
                if code == 1 {
                    println!("exit 1, case {case} ({name}: {what}): {}", err.lines().last().unwrap_or(""));
                }
            }
            Some((code, err)) => failures.push(format!("case {case} ({name}: {what}): exit {code:?}: {err}")),
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    println!("{cases} cases from seed {seed}: exit 0 {}, exit 1 {}, exit 2 {}", counts[0], counts[1], counts[2]);
    assert!(failures.is_empty(), "{} cases failed:\n{}", failures.len(), failures.join("\n"));
}
