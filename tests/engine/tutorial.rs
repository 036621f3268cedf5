//! docs/tutorial.md as a new user runs it: every `sh` block, in order, in a fresh folder that
//! sees the repository's `scenes/`, with the built `nekton` first on `PATH`, each `ron file=PATH`
//! block written to its path first. Each block must exit 0 (a command the tutorial shows failing
//! says so with `|| echo`); what the tutorial says a command writes must be there.

use crate::support::root;
use std::path::Path;
use std::process::Command;

/// The tutorial's blocks in order: `(info string, text)`.
fn blocks(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut open: Option<(String, String)> = None;
    for line in text.lines() {
        match (&mut open, line.strip_prefix("```")) {
            (None, Some(info)) => open = Some((info.trim().to_owned(), String::new())),
            (Some(_), Some("")) => out.push(open.take().expect("an open block")),
            (Some((_, body)), _) => {
                body.push_str(line);
                body.push('\n');
            }
            (None, None) => {}
        }
    }
    assert!(open.is_none(), "docs/tutorial.md ends inside a block");
    out
}

#[test]
fn every_command_of_the_tutorial_runs_as_written() {
    let text = std::fs::read_to_string(root().join("docs/tutorial.md")).expect("docs/tutorial.md");
    let dir = std::env::temp_dir().join(format!("nekton-tutorial-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("work")).expect("a folder");
    std::os::unix::fs::symlink(root().join("scenes"), dir.join("scenes")).expect("scenes/ seen from the folder");
    let binary = Path::new(env!("CARGO_BIN_EXE_nekton"));
    let path =
        format!("{}:{}", binary.parent().expect("its folder").display(), std::env::var("PATH").unwrap_or_default());
    let (mut commands, mut files) = (0, 0);
    for (info, body) in blocks(&text) {
        if let Some(file) = info.strip_prefix("ron file=") {
            std::fs::write(dir.join(file), &body).expect("the tutorial's file written");
            files += 1;
        } else if info == "sh" {
            let out = Command::new("bash")
                .args(["-euo", "pipefail", "-c", &body])
                .current_dir(&dir)
                .env("PATH", &path)
                .output()
                .expect("bash runs");
            let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
            println!("$ {body}{stdout}{stderr}");
            assert!(out.status.success(), "the tutorial's block\n{body}exited {:?}:\n{stdout}\n{stderr}", out.status);
            assert!(!stderr.contains("panicked"), "{stderr}");
            commands += 1;
        }
    }
    println!("{commands} blocks run, {files} file written");
    assert!(commands >= 8 && files == 1, "the tutorial's blocks were found: {commands} run, {files} files");
    // What the tutorial says each step writes.
    for written in [
        "work/pool.rrd",
        "work/my_fish/myfish.csv",
        "work/my_fish/myfish_joints.csv",
        "work/my_fish/myfish_cycles.csv",
        "work/sweep/results.csv",
        "work/sweep/U_vs_robots_myfish__gait_frequency.png",
        "work/fit/fitted.ron",
        "work/fit/report.md",
        "work/fit/fit.png",
    ] {
        assert!(dir.join(written).is_file(), "the tutorial says it writes {written}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
