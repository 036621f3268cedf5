//! Paper 000's three-link carangiform fish (scenes/p000_three_link_fish.ron): the link-length
//! optimisation (its cases C1, C2, B1 and B2 run through the validation library:
//! tests/engine/validation.rs).

/// The rows of `nekton optimise-links`: (label, lengths, [linear curve, linear rigid, square curve,
/// square rigid]).
fn link_rows(out: &str) -> Vec<(String, Vec<f64>, Vec<f64>)> {
    out.lines()
        .filter(|l| l.split_whitespace().next().is_some_and(|w| w == "own" || w.parse::<usize>().is_ok()))
        .map(|l| {
            let cells: Vec<&str> = l.split_whitespace().collect();
            let lengths = cells[2].split(':').map(|x| x.parse().expect("a length")).collect();
            let errors = cells[3..7].iter().map(|x| x.parse().expect("an error")).collect();
            (cells[0].to_owned(), lengths, errors)
        })
        .collect()
}

#[test]
fn c2_optimised_link_lengths_shorten_toward_the_tail_as_table_4s_do() {
    // Issue 11 (g): `nekton optimise-links` minimises eq. 8's linear error of rigid-body fitting
    // over the scene's 0.2 m span for 1 to 4 links. Table 4's ratios (1; 1:0.5; 1:0.75:0.5;
    // 1:0.8:0.4:0.2) all shorten from head to tail, and at each its rigid-body errors are below
    // curve fitting's: both must hold at our optimum. The ratios themselves are printed beside the
    // paper's (docs/validation.md C2).
    let scene = crate::support::root().join("scenes/p000_three_link_fish.ron");
    let (code, out, err) = crate::bad_input::nekton(&["optimise-links", &scene.to_string_lossy()]);
    assert_eq!(code, Some(0), "{err}");
    let rows = link_rows(&out);
    assert_eq!(rows.iter().map(|r| r.0.as_str()).collect::<Vec<_>>(), ["1", "2", "3", "4", "own"], "{out}");
    for (label, lengths, errors) in &rows[..4] {
        println!("C2 optimum, {label} links: {lengths:?}, errors {errors:?}");
        let span: f64 = lengths.iter().sum();
        assert!((span - 0.2).abs() < 5e-4, "{label} links span the scene's 0.2 m: {lengths:?}");
        assert!(lengths.windows(2).all(|w| w[0] > w[1]), "{label} links shorten toward the tail: {lengths:?}");
        assert!(errors[1] < errors[0] && errors[3] < errors[2], "{label} links: rigid body errs less: {errors:?}");
    }
    // The optimum's linear error is below the scene's own lengths' (0.10 : 0.07 : 0.03 m).
    assert!(rows[2].2[1] < rows[4].2[1], "3 links: the optimum {:?} against the robot's own {:?}", rows[2], rows[4]);
    // Bad requests: located, exit 2.
    let swimmer = crate::support::root().join("scenes/swimmer.ron");
    for (args, said) in [
        (vec![scene.to_string_lossy().into_owned(), "--links".into(), "0".into()], "expected 1 to 12"),
        (vec![scene.to_string_lossy().into_owned(), "--links".into(), "13".into()], "expected 1 to 12"),
        (
            vec![scene.to_string_lossy().into_owned(), "--robot".into(), "fish".into()],
            "no robot `fish`; its robots are fish000",
        ),
        (vec![swimmer.to_string_lossy().into_owned()], "no robot has a BodyWave gait"),
    ] {
        let args: Vec<&str> = std::iter::once("optimise-links").chain(args.iter().map(String::as_str)).collect();
        let (code, _, err) = crate::bad_input::nekton(&args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(said), "{args:?}: {err}");
    }
}
