//! The viewer layout a recording opens with: the pool in 3D beside one tab of time series per
//! robot, and the event log under them.

use crate::paths;
use rerun::RecordingStream;
use rerun::blueprint::{
    Blueprint, BlueprintActivation, ContainerLike, Horizontal, Spatial3DView, Tabs, TextLogView, TimeSeriesView,
    Vertical,
};

/// Sends the layout for these robots.
pub(crate) fn send(rec: &RecordingStream, robots: &[String]) -> rerun::RecordingStreamResult<()> {
    let plots: Vec<ContainerLike> = robots
        .iter()
        .map(|robot| {
            TimeSeriesView::new(robot.clone())
                .with_origin(format!("plots/{robot}"))
                .with_contents(["$origin/**"])
                .into()
        })
        .collect();
    let side = Vertical::new([Tabs::new(plots).into(), TextLogView::new("events").with_origin(paths::EVENTS).into()])
        .with_row_shares([3.0, 1.0]);
    let layout = Horizontal::new([Spatial3DView::new("pool").with_origin("world").into(), side.into()])
        .with_column_shares([3.0, 2.0]);
    Blueprint::new(layout).send(rec, BlueprintActivation { make_active: true, make_default: true })
}
