//! docs/plugins.md quotes the lab example (`examples/lab`) rather than paraphrasing it: every
//! block marked `<!-- quoted from FILE -->` is a run of that file's lines, as they are, so the
//! guide shows what compiles (the lab example is built and tested with the workspace).

use crate::support::{root, text};

/// Each quoted block of the guide: the file it quotes and its lines.
fn quoted_blocks() -> Vec<(String, Vec<String>)> {
    let guide = text("docs/plugins.md");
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

#[test]
fn the_plugin_guide_quotes_the_lab_example_line_for_line() {
    let blocks = quoted_blocks();
    assert!(blocks.len() >= 5, "the guide quotes the lab {} times", blocks.len());
    for (file, block) in blocks {
        let source = std::fs::read_to_string(root().join(&file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let lines: Vec<&str> = source.lines().collect();
        let found = lines.windows(block.len()).any(|w| w.iter().zip(&block).all(|(a, b)| a == b));
        assert!(found, "docs/plugins.md quotes {file}, which does not have these lines:\n{}", block.join("\n"));
    }
}
