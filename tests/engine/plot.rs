//! Issue 11, plots: `nekton plot` draws a finished sweep's metric against a swept value, PNG and
//! SVG, with its own font (so that it renders where no font is installed).

use crate::bad_input::nekton;
use crate::support::root;

#[test]
fn a_sweep_is_drawn_and_a_column_that_is_not_there_is_refused() {
    let dir = std::env::temp_dir().join(format!("nekton-plot-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (scene, out) = (root().join("scenes/swimmer.ron"), dir.to_string_lossy().into_owned());
    let (code, _, err) = nekton(&[
        "sweep",
        &scene.to_string_lossy(),
        "--set",
        "duration=1.0",
        "--set",
        "robots[swimmer].gait.frequency=1.5,2.0,2.5",
        "--out",
        &out,
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let x = "robots[swimmer].gait.frequency";
    let (code, said, err) = nekton(&["plot", &out, "--x", x, "--y", "BL_per_s"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(said.contains("BL_per_s_vs_robots_swimmer__gait_frequency.png"), "{said}");
    let png = std::fs::read(dir.join("BL_per_s_vs_robots_swimmer__gait_frequency.png")).expect("the PNG");
    // A PNG's header, then its IHDR: 900 x 628 pixels (the chart's 600 and the caption line).
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(
        (
            u32::from_be_bytes(png[16..20].try_into().expect("4 bytes")),
            u32::from_be_bytes(png[20..24].try_into().expect("4 bytes"))
        ),
        (900, 628)
    );
    let svg = std::fs::read_to_string(dir.join("BL_per_s_vs_robots_swimmer__gait_frequency.svg")).expect("the SVG");
    assert!(
        svg.contains("body lengths per second") && svg.contains(x) && svg.contains("swimmer"),
        "the labels and the legend"
    );
    // Reference points on the same axes (a paper's table): a series per label, in the legend.
    let table = dir.join("paper.csv");
    std::fs::write(&table, "x,y,label\n1.5,0.01,\"a paper, Table 9\"\n2.5,0.02,\"a paper, Table 9\"\n")
        .expect("written");
    let (code, _, err) = nekton(&["plot", &out, "--x", x, "--reference", &table.to_string_lossy()]);
    assert_eq!(code, Some(0), "{err}");
    let svg = std::fs::read_to_string(dir.join("U_vs_robots_swimmer__gait_frequency.svg")).expect("the SVG");
    assert!(svg.contains("a paper, Table 9"), "the reference's label is in the legend");
    // A band around a reference point where its source gives one (an error bar): y_low <= y <= y_high,
    // both given or neither.
    std::fs::write(&table, "x,y,label,y_low,y_high\n1.5,0.01,lab,0.008,0.013\n2.5,0.02,lab,,\n").expect("written");
    let (code, _, err) = nekton(&["plot", &out, "--x", x, "--reference", &table.to_string_lossy()]);
    assert_eq!(code, Some(0), "{err}");
    for (rows, says) in [
        ("1.5,0.01,lab,0.011,0.013", "expected y_low <= y <= y_high, got 0.011, 0.01, 0.013"),
        ("1.5,0.01,lab,0.008,", "expected both y_low and y_high, or neither"),
    ] {
        std::fs::write(&table, format!("x,y,label,y_low,y_high\n{rows}\n")).expect("written");
        let (code, _, err) = nekton(&["plot", &out, "--x", x, "--reference", &table.to_string_lossy()]);
        assert_eq!(code, Some(2), "{rows}: {err}");
        assert!(err.contains("paper.csv:2: ") && err.contains(says), "{rows}: {err}");
    }
    std::fs::write(&table, "f,U\n1.5,0.01\n").expect("written");
    let (code, _, err) = nekton(&["plot", &out, "--x", x, "--reference", &table.to_string_lossy()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("expected the header `x,y,label`"), "{err}");
    // A path named with its unit; the y axis from zero (a speed's change drawn at its size) unless
    // asked otherwise; the caption names the scene, the engine and the day.
    let label = format!("{x}=tail-beat frequency f, Hz");
    let (code, _, err) = nekton(&["plot", &out, "--x", x, "--label", &label]);
    assert_eq!(code, Some(0), "{err}");
    let svg = std::fs::read_to_string(dir.join("U_vs_robots_swimmer__gait_frequency.svg")).expect("the SVG");
    assert!(svg.contains("forward speed U against tail-beat frequency f"), "the title, without units");
    assert!(svg.contains("tail-beat frequency f, Hz"), "the x axis, named with its unit");
    assert!(svg.contains("\n0.0\n"), "the y axis starts at zero");
    let caption = svg.lines().find(|l| l.contains("drawn by nekton")).unwrap_or_else(|| panic!("a caption: {svg}"));
    assert!(caption.contains("swimmer.ron run by nekton 0.1.0"), "{caption}");
    let day = caption.rsplit(" on ").next().expect("a day");
    assert!(day.len() == 10 && day.as_bytes()[4] == b'-' && day.as_bytes()[7] == b'-', "{caption}");
    let (code, _, err) = nekton(&["plot", &out, "--x", x, "--y-from-data"]);
    assert_eq!(code, Some(0), "{err}");
    let svg = std::fs::read_to_string(dir.join("U_vs_robots_swimmer__gait_frequency.svg")).expect("the SVG");
    assert!(!svg.contains("\n0.0\n"), "--y-from-data: the axis spans the data only");
    for (flag, says) in [
        ("tail-beat frequency".to_owned(), "expected PATH=NAME"),
        (
            "robots[swimmer].gait.amplitude_deg=amplitude".to_owned(),
            "has no effect: `robots[swimmer].gait.amplitude_deg` is none of --x, --y and --by",
        ),
        (format!("{x}="), "expected a name of 1 to 80 characters on one line"),
        (format!("{x}={}", "f".repeat(81)), "expected a name of 1 to 80 characters"),
    ] {
        let (code, _, err) = nekton(&["plot", &out, "--x", x, "--label", &flag]);
        assert_eq!(code, Some(2), "{flag}: {err}");
        assert!(err.contains(says), "{flag}: {err}");
    }
    let (code, _, err) = nekton(&["plot", &out, "--x", x, "--label", &label, "--label", &label]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("is labelled twice"), "{err}");
    // A metric or a path the sweep does not have: exit 2, naming what it has.
    let (code, _, err) = nekton(&["plot", &out, "--x", x, "--y", "speed"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no column `speed`") && err.contains("the metrics U, BL_per_s"), "{err}");
    let (code, _, err) = nekton(&["plot", &out, "--x", "robots[swimmer].gait.amplitude_deg"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("the swept paths are duration, robots[swimmer].gait.frequency"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn several_sweeps_share_the_axes_and_x_may_be_a_metric() {
    // Power and cost of transport against speed (paper 003's figures): two sweeps, x the speed.
    let dir = std::env::temp_dir().join(format!("nekton-plot-two-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let scene = root().join("scenes/swimmer.ron").to_string_lossy().into_owned();
    let (a, b, figures) = (dir.join("a"), dir.join("b"), dir.join("figures"));
    for (out, frequencies) in [(&a, "2.0,2.5"), (&b, "3.0,3.5")] {
        let set = format!("robots[swimmer].gait.frequency={frequencies}");
        let out = out.to_string_lossy();
        let (code, _, err) =
            nekton(&["sweep", &scene, "--set", "duration=2.0", "--set", &set, "--out", &out, "--quiet"]);
        assert_eq!(code, Some(0), "{err}");
    }
    // Each row's COT is P+ / (m_dry g U) with the swimmer's dry mass from scenes/swimmer.ron,
    // 0.150796 + 0.0784142 + 0.0316673 + 0.0048 = 0.2656775 kg, and g = 9.81.
    let csv = std::fs::read_to_string(a.join("results.csv")).expect("results.csv");
    let header: Vec<&str> = csv.lines().next().expect("a header").split(',').collect();
    let column = |name: &str| header.iter().position(|c| *c == name).expect(name);
    for line in csv.lines().skip(1) {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap_or(f64::NAN)).collect();
        let (u, power, cot) = (cells[column("U")], cells[column("P_plus")], cells[column("COT")]);
        let expected = power / (0.2656775 * 9.81 * u);
        assert!((cot - expected).abs() < 1e-9 * expected, "COT {cot} against {expected} in {line}");
    }
    let (dirs, out) = ([a.to_string_lossy(), b.to_string_lossy()], figures.to_string_lossy());
    let (code, said, err) = nekton(&["plot", &dirs[0], &dirs[1], "--x", "U", "--y", "COT", "--out", &out]);
    assert_eq!(code, Some(0), "{err}");
    assert!(said.contains("COT_vs_U.png"), "{said}");
    let svg = std::fs::read_to_string(figures.join("COT_vs_U.svg")).expect("the SVG");
    assert!(svg.contains("cost of transport") && svg.contains("U, m/s"), "the axes' labels");
    assert!(svg.contains("\nswimmer (a)\n") && svg.contains("\nswimmer (b)\n"), "one line per sweep, told apart");
    assert!(!a.join("COT_vs_U.png").exists(), "--out takes the figure");
    let _ = std::fs::remove_dir_all(&dir);
}
