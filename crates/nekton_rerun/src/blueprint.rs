//! The viewer layout a recording opens with: the pool in 3D (and a tab per robot whose camera
//! follows it) beside one tab per robot of time series grouped by unit, and the event log under
//! them; the time axis in simulated seconds; the blueprint and selection panels folded away, so
//! that the pool has the room.

use crate::paths;
use rerun::RecordingStream;
use rerun::blueprint::components::PanelState;
use rerun::blueprint::{
    Blueprint, BlueprintActivation, BlueprintPanel, ContainerLike, Grid, Horizontal, SelectionPanel, Spatial3DView,
    Tabs, TextDocumentView, TextLogView, TimePanel, TimeSeriesView, Vertical,
};

/// What the layout needs to know of a robot.
pub(crate) struct RobotLayout {
    pub name: String,
    /// Force arrows left out of the 3D view at first (entity paths): models not drawn by default,
    /// such as weight and buoyancy, nearly constant and, at the arrows' scale, ten body lengths
    /// long. They are in the recording; the view's entity query brings them back.
    pub hidden_arrows: Vec<String>,
    pub joints: Vec<String>,
    /// When its whole-cycle metrics start: `(settling, s)`; `None` without a periodic gait (its
    /// metric and cycle panels are left out: nothing would come).
    pub cycles_after: Option<f64>,
    /// Whether it beats its tail, so that its St and A/L mean something (else their panel is
    /// left out).
    pub tail_beat: bool,
}

/// One robot's tab: a grid of time series, one per unit, those with something to show.
fn robot_panels(robot: &RobotLayout) -> ContainerLike {
    let joint_series = |what: &[&str]| -> Vec<String> {
        robot.joints.iter().flat_map(|j| what.iter().map(move |w| format!("+ $origin/joints/{j}/{w}"))).collect()
    };
    // A panel that waits for whole cycles says so in its title.
    let with_cycles = |title: &str| robot.cycles_after.map(|t| format!("{title} (cycles after {t} s)"));
    let speed = match robot.cycles_after {
        Some(_) => ["speed", "metrics/U", "cycle/mean_speed"].map(|s| format!("+ $origin/{s}")).to_vec(),
        None => vec!["+ $origin/speed".to_owned()],
    };
    let panels: [(Option<String>, Vec<String>); 6] = [
        (Some("speed (m/s)".to_owned()), speed),
        (Some("joint angle and target (rad)".to_owned()), joint_series(&["angle", "target"])),
        (Some("joint torque (N m)".to_owned()), joint_series(&["torque"])),
        (Some("servo power (W)".to_owned()), vec!["+ $origin/power".to_owned()]),
        (
            with_cycles("St and A/L").filter(|_| robot.tail_beat),
            vec!["+ $origin/metrics/St".to_owned(), "+ $origin/metrics/A_L".to_owned()],
        ),
        (
            with_cycles("per cycle: surge m, work J"),
            vec!["+ $origin/cycle/surge".to_owned(), "+ $origin/cycle/positive_work".to_owned()],
        ),
    ];
    let views: Vec<ContainerLike> = panels
        .into_iter()
        .filter_map(|(title, contents)| title.filter(|_| !contents.is_empty()).map(|t| (t, contents)))
        .map(|(title, contents)| {
            TimeSeriesView::new(title).with_origin(format!("plots/{}", robot.name)).with_contents(contents).into()
        })
        .collect();
    Grid::new(views).with_grid_columns(2).with_name(robot.name.clone()).into()
}

/// Sends the layout for these robots; `follow` names the robot whose following view opens first
/// (else the whole pool does).
pub(crate) fn send(
    rec: &RecordingStream,
    robots: &[RobotLayout],
    follow: Option<&str>,
) -> rerun::RecordingStreamResult<()> {
    let hidden: Vec<String> =
        robots.iter().flat_map(|r| r.hidden_arrows.iter().map(|path| format!("- /{path}"))).collect();
    let everything = || std::iter::once("+ /world/**".to_owned()).chain(hidden.iter().cloned());
    let pool: ContainerLike = Spatial3DView::new("pool").with_origin("world").with_contents(everything()).into();
    // A view whose origin is the robot's follow frame (its root's position, not turned) shows the
    // robot (not its trail, which would widen the framing as it grows) from a camera that moves
    // with it.
    let following = |name: &str| -> ContainerLike {
        let robot = std::iter::once(format!("+ /world/{name}/**"))
            .chain(std::iter::once(format!("- /world/{name}/trail/**")))
            .chain(hidden.iter().cloned());
        Spatial3DView::new(format!("follow {name}")).with_origin(paths::follow(name)).with_contents(robot).into()
    };
    let mut views: Vec<ContainerLike> = Vec::new();
    if let Some(name) = follow {
        views.push(following(name));
    }
    views.push(pool);
    views.extend(robots.iter().filter(|r| Some(r.name.as_str()) != follow).map(|r| following(&r.name)));
    let space = Tabs::new(views);
    let side = Vertical::new([
        Tabs::new(
            robots
                .iter()
                .filter(|r| Some(r.name.as_str()) == follow)
                .chain(robots.iter().filter(|r| Some(r.name.as_str()) != follow))
                .map(robot_panels),
        )
        .into(),
        Tabs::new([
            TextLogView::new("events").with_origin(paths::EVENTS).into(),
            TextDocumentView::new("summary").with_origin(paths::SUMMARY).into(),
            TextDocumentView::new("scene").with_origin(paths::SCENE).into(),
        ])
        .into(),
    ])
    .with_row_shares([3.0, 1.0]);
    let layout = Horizontal::new([space.into(), side.into()]).with_column_shares([3.0, 2.0]);
    Blueprint::new(layout)
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(TimePanel::new().with_timeline(paths::TIMELINE_TIME))
        .send(rec, BlueprintActivation { make_active: true, make_default: true })
}
