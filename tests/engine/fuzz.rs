//! The fuzzer: the shipped scenes, mutated (numbers to NaN, infinities, zero, negatives and
//! 1e+-300, counts to huge, names to paths, empty and duplicates), and the documented command lines,
//! mutated (flag values to bad numbers, paths and empty text, flags dropped or doubled), each run by
//! the binary under a wall-clock and memory limit. Whatever the input, the binary answers with exit
//! 0, 1 (a real divergence, named) or 2 (refused, located): never a panic, an abort, a hang or a
//! memory blow-up.
//!
//! A mutation that the binary runs and that then diverges (exit 1) is printed for triage: a
//! divergence from a value that should have been refused is a missing guard. One case in
//! [`CONTROL_EVERY`] is a control, the input left as shipped: it must run (exit 0), so that a
//! binary that refuses everything fails the fuzzer.
//!
//! CI runs `NEKTON_FUZZ_CASES` cases of each kind (default 400, about 4 s on 2 cores) from seed
//! `NEKTON_FUZZ_SEED` (default 1); a long run is
//! `NEKTON_FUZZ_CASES=20000 NEKTON_FUZZ_SEED=13 cargo test --workspace --test engine fuzz -- --nocapture`
//! (`NEKTON_FUZZ_SHOW=1` prints every refusal too).

use crate::support::root;
use std::io::Read;
use std::path::Path;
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

/// Every this many cases, one is a control: the shipped input, unmutated, which must exit 0.
const CONTROL_EVERY: usize = 8;

/// Whether case `case` is a control.
fn is_control(case: usize) -> bool {
    case % CONTROL_EVERY == CONTROL_EVERY - 1
}

/// How one run of the binary ended: `None` when it was still running after its limit.
type Outcome = Option<(Option<i32>, String)>;

/// Runs the binary with `args` (shell-quoted here) in `dir` under a 4 GiB address-space limit,
/// reading its stdout and stderr on threads of their own while it runs (a full pipe would stall
/// it); returns its exit code and stderr.
fn run_binary(args: &[String], dir: &Path, limit: Duration) -> Outcome {
    let binary = env!("CARGO_BIN_EXE_nekton");
    let quoted: Vec<String> = args.iter().map(|a| format!("'{}'", a.replace('\'', "'\\''"))).collect();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v 4194304; exec '{binary}' {}", quoted.join(" ")))
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            pipe.read_to_end(&mut bytes).ok();
            String::from_utf8_lossy(&bytes).into_owned()
        })
    };
    let out = drain(Box::new(child.stdout.take().expect("piped")));
    let err = drain(Box::new(child.stderr.take().expect("piped")));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waits") {
            break Some(status);
        }
        if start.elapsed() > limit {
            child.kill().ok();
            child.wait().ok();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    out.join().ok();
    let err = err.join().unwrap_or_default();
    status.map(|s| (s.code(), err))
}

/// The tally of a fuzzing run: exit codes 0, 1 and 2 of the mutated cases, the controls, and the
/// cases that failed.
#[derive(Default)]
struct Tally {
    counts: [usize; 3],
    controls: usize,
    failures: Vec<String>,
}

impl Tally {
    /// Counts one case; an exit 1 is printed for triage. A control must exit 0.
    fn count(&mut self, case: usize, what: &str, outcome: Outcome) {
        if is_control(case) {
            self.controls += 1;
            if !matches!(outcome, Some((Some(0), _))) {
                self.failures.push(format!("control case {case} ({what}, as shipped) did not run: {outcome:?}"));
            }
            return;
        }
        match outcome {
            None => self.failures.push(format!("case {case} ({what}): still running after its limit")),
            Some((code @ Some(0..=2), err)) if !err.contains("panicked") => {
                let code = code.expect("matched") as usize;
                self.counts[code] += 1;
                if code == 1 {
                    println!("triage: exit 1, case {case} ({what}): {}", err.lines().last().unwrap_or(""));
                } else if std::env::var_os("NEKTON_FUZZ_SHOW").is_some() {
                    println!("exit {code}, case {case} ({what}): {}", err.lines().last().unwrap_or(""));
                }
            }
            Some((code, err)) => self.failures.push(format!("case {case} ({what}): exit {code:?}: {err}")),
        }
    }

    /// Asserts that nothing failed and that the controls were run.
    fn assert_sound(&self, kind: &str, cases: usize, seed: u64) {
        let [ran, diverged, refused] = self.counts;
        println!(
            "{kind}: {cases} cases from seed {seed}: {} controls ran; mutated: exit 0 {ran}, exit 1 {diverged}, exit 2 {refused}",
            self.controls
        );
        assert!(self.failures.is_empty(), "{} cases failed:\n{}", self.failures.len(), self.failures.join("\n"));
        assert!(self.controls >= cases / CONTROL_EVERY, "{kind}: {} controls of {cases} cases", self.controls);
    }
}

/// The number of cases and the seed, from the environment.
fn cases_and_seed(default_cases: usize) -> (usize, u64) {
    let cases = std::env::var("NEKTON_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default_cases);
    let seed: u64 = std::env::var("NEKTON_FUZZ_SEED").ok().and_then(|v| v.parse().ok()).unwrap_or(1);
    (cases, seed)
}

/// A fresh folder of the fuzzer's.
fn scratch(kind: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-fuzz-{kind}-{}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).expect("a folder");
    dir
}

#[test]
fn mutated_scenes_exit_0_1_or_2_and_never_panic_hang_or_abort() {
    let (cases, seed) = cases_and_seed(400);
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut scenes: Vec<std::path::PathBuf> = std::fs::read_dir(root().join("scenes"))
        .expect("scenes/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    scenes.sort();
    let dir = scratch("scenes");
    // The files the shipped scenes import, where they name them (beside the scene).
    std::fs::create_dir_all(dir.join("assets")).expect("a folder");
    for entry in std::fs::read_dir(root().join("scenes/assets")).expect("scenes/assets/") {
        let path = entry.expect("entry").path();
        std::fs::copy(&path, dir.join("assets").join(path.file_name().expect("a name"))).expect("copied");
    }
    let mut tally = Tally::default();
    for case in 0..cases {
        let source = &scenes[rng.below(scenes.len())];
        let text = std::fs::read_to_string(source).expect("shipped");
        let (mutated, what) =
            if is_control(case) { (text.clone(), "unmutated".to_owned()) } else { mutate(&text, &mut rng) };
        let file = dir.join(format!("case{case}.ron"));
        std::fs::write(&file, &mutated).expect("written");
        let name = source.file_name().expect("a file").to_string_lossy().into_owned();
        let args = ["run", &file.to_string_lossy(), "--duration", "0.05", "--quiet"].map(str::to_owned);
        tally.count(case, &format!("{name}: {what}"), run_binary(&args, &dir, Duration::from_secs(60)));
    }
    std::fs::remove_dir_all(&dir).ok();
    tally.assert_sound("scenes", cases, seed);
}

/// The documented commands (docs/reference.md, docs/tutorial.md), made short (0.05 s of simulated time, a two-point sweep, a dry run): each
/// word is a flag, a value or `{dir}` (the case's own folder) and `{root}` (the repository).
const COMMAND_LINES: [&[&str]; 8] = [
    &["run", "{root}/scenes/swimmer.ron", "--duration", "0.05", "--quiet"],
    &["run", "{root}/scenes/swimmer.ron", "--duration", "0.05", "--csv", "{dir}/csv", "--forces", "--record-hz", "50"],
    &["run", "{root}/scenes/mixed_pool.ron", "--duration", "0.02", "--threads", "2", "--quiet"],
    &["run", "{root}/scenes/swimmer.ron", "--duration", "0.05", "--set", "robots[swimmer].gait.frequency=1.5"],
    &["check", "{root}/scenes/p000_three_link_fish.ron", "--set", "robots[fish000].gait.frequency=0.75"],
    &[
        "sweep",
        "{root}/scenes/swimmer.ron",
        "--set",
        "robots[swimmer].gait.frequency=1.5,2.0",
        "--out",
        "{dir}/sweep",
        "--dry-run",
    ],
    &["inspect", "{root}/scenes/p002_labriform_rower.ron"],
    &["optimise-links", "{root}/scenes/p000_three_link_fish.ron", "--links", "1,2", "--error", "square"],
];

/// What a flag's value may be turned into.
const VALUES: [&str; 14] =
    ["NaN", "inf", "-1", "0", "1e300", "1e-300", "", "../x", "/", "{dir}", "a=b", "-", "robots[nobody].x=1", "1,2,3:"];

/// One mutation of a command line: a value replaced, a word dropped, or a flag doubled.
fn mutate_command(words: &[&str], rng: &mut Rng) -> (Vec<String>, String) {
    let mut out: Vec<String> = words.iter().map(|w| (*w).to_owned()).collect();
    let at = 1 + rng.below(words.len() - 1);
    match rng.below(4) {
        0 => {
            let gone = out.remove(at);
            (out, format!("`{gone}` dropped"))
        }
        1 if words[at].starts_with("--") => {
            let doubled: Vec<String> = out[at..(at + 2).min(out.len())].to_vec();
            out.extend(doubled.iter().cloned());
            (out, format!("`{}` given twice", doubled.join(" ")))
        }
        _ => {
            let to = VALUES[rng.below(VALUES.len())];
            let from = std::mem::replace(&mut out[at], to.to_owned());
            (out, format!("`{from}` -> `{to}`"))
        }
    }
}

#[test]
fn mutated_command_lines_exit_0_1_or_2_and_never_panic_hang_or_abort() {
    let (cases, seed) = cases_and_seed(400);
    let mut rng = Rng(seed.wrapping_mul(0x2545_f491_4f6c_dd1d) | 1);
    let base = scratch("commands");
    let root = root().to_string_lossy().into_owned();
    let mut tally = Tally::default();
    for case in 0..cases {
        let dir = base.join(format!("case{case}"));
        std::fs::create_dir_all(&dir).expect("a folder");
        let words = COMMAND_LINES[rng.below(COMMAND_LINES.len())];
        let (args, what) = if is_control(case) {
            (words.iter().map(|w| (*w).to_owned()).collect(), "unmutated".to_owned())
        } else {
            mutate_command(words, &mut rng)
        };
        let dir_text = dir.to_string_lossy();
        let args: Vec<String> = args.iter().map(|a| a.replace("{dir}", &dir_text).replace("{root}", &root)).collect();
        tally.count(case, &format!("{}: {what}", words[0]), run_binary(&args, &dir, Duration::from_secs(60)));
    }
    std::fs::remove_dir_all(&base).ok();
    tally.assert_sound("command lines", cases, seed);
}
