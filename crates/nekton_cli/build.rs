//! Puts the commit the binary is built from into `NEKTON_COMMIT` (empty outside a git checkout),
//! for the caption of `nekton plot`'s figures.

use std::path::Path;
use std::process::Command;

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default();
    let git = Path::new(&manifest).join("../../.git");
    let watched: Vec<_> =
        ["HEAD", "refs/heads", "packed-refs"].iter().map(|p| git.join(p)).filter(|p| p.exists()).collect();
    for path in &watched {
        println!("cargo:rerun-if-changed={}", path.display());
    }
    if watched.is_empty() {
        println!("cargo:rerun-if-changed=build.rs");
    }
    let commit = Command::new("git")
        .args(["rev-parse", "--short=7", "HEAD"])
        .current_dir(&manifest)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_default();
    println!("cargo:rustc-env=NEKTON_COMMIT={commit}");
}
