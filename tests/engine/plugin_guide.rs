//! docs/plugins.md quotes the lab example (`examples/lab`) and docs/architecture.md the engine
//! handle's tests rather than paraphrasing them: every block marked `<!-- quoted from FILE -->`
//! is a run of that file's lines, as they are, so the guides show what compiles (the lab example
//! and the tests are built with the workspace).

use crate::support::{root, text};

/// Each quoted block of a guide: the file it quotes and its lines.
fn quoted_blocks(guide: &str) -> Vec<(String, Vec<String>)> {
    let guide = text(guide);
    let mut out = Vec::new();
    let mut lines = guide.lines();
    while let Some(line) = lines.next() {
        let Some(file) = line.strip_prefix("<!-- quoted from ").and_then(|l| l.strip_suffix(" -->")) else { continue };
        assert_eq!(lines.next(), Some("```rust"), "a quote of {file} opens a rust block");
        let block: Vec<String> = lines.by_ref().take_while(|l| *l != "```").map(str::to_owned).collect();
        out.push((file.to_owned(), block));
    }
    out
}

/// Asserts every quoted block of `guide` is a run of its file's lines; returns how many there are.
fn check_quotes(guide: &str) -> usize {
    let blocks = quoted_blocks(guide);
    for (file, block) in &blocks {
        let source = std::fs::read_to_string(root().join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let lines: Vec<&str> = source.lines().collect();
        let found = lines.windows(block.len()).any(|w| w.iter().zip(block).all(|(a, b)| a == b));
        assert!(found, "{guide} quotes {file}, which does not have these lines:\n{}", block.join("\n"));
    }
    blocks.len()
}

#[test]
fn the_plugin_guide_quotes_the_lab_example_line_for_line() {
    let quotes = check_quotes("docs/plugins.md");
    assert!(quotes >= 5, "the guide quotes the lab {quotes} times");
}

#[test]
fn the_architecture_page_quotes_the_engine_handles_test_line_for_line() {
    assert_eq!(check_quotes("docs/architecture.md"), 1);
}
