//! The README and the reference document what the engine has: the reference's table of force
//! models is the engine's, and the README's quick start prints what it shows.

/// The rows of the reference's force-model table: (name, colour, drawn at first, description).
fn reference_force_models() -> Vec<(String, [u8; 3], bool, String)> {
    let readme = std::fs::read_to_string(crate::support::root().join("docs/reference.md")).expect("docs/reference.md");
    let start = readme.find("<!-- force-models").expect("the reference marks its force-model table");
    let end = readme.find("<!-- end force-models -->").expect("and its end");
    readme[start..end]
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|line| {
            let cells: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
            assert_eq!(cells.len(), 4, "four columns: {line}");
            let rgb: Vec<u8> = cells[1]
                .split(" (")
                .next()
                .expect("the colour")
                .split(',')
                .map(|c| c.trim().parse().unwrap_or_else(|e| panic!("colour in {line}: {e}")))
                .collect();
            let drawn = match cells[2] {
                "yes" => true,
                "no" => false,
                other => panic!("drawn at first is yes or no, got {other}"),
            };
            (cells[0].trim_matches('`').to_owned(), [rgb[0], rgb[1], rgb[2]], drawn, cells[3].to_owned())
        })
        .collect()
}

#[test]
fn the_reference_lists_the_force_model_table() {
    // The engine's table as a scene sees it: the core's models and the built-in attached ones.
    let engine: Vec<(String, [u8; 3], bool, String)> = nekton::scene::Registry::with_builtins()
        .extensions()
        .models()
        .iter()
        .map(|(_, m)| (m.name.clone(), m.color, m.shown, m.description.clone()))
        .collect();
    assert_eq!(reference_force_models(), engine, "the reference's force-model table and the engine's differ");
}

#[test]
fn the_quick_start_output_in_the_readme_is_what_the_run_prints() {
    // The README's first command, `cargo run` (the demo), its output verbatim.
    let readme = std::fs::read_to_string(crate::support::root().join("README.md")).expect("README.md");
    let command = "$ cargo run\n";
    let start = readme.find(command).expect("the README shows the quick start's run") + command.len();
    let shown = &readme[start..start + readme[start..].find("```").expect("the block ends")];
    let (code, out, err) = crate::bad_input::nekton(&["run", "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(shown, out, "the README's quick-start output is stale");
}
