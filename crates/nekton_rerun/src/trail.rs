//! A robot's head trail: the whole path since the start, in segments.

use crate::{RecorderError, paths};
use rerun::{Color, EntityPath, LineStrips3D, RecordingStream};

/// Samples per segment of a head trail. The trail is the whole path since the start, logged as
/// consecutive segments `world/<robot>/trail/<k>` that share their end points: each sample
/// re-sends only the open segment, and a finished segment stays in view because nothing
/// replaces it (scrubbing back in time shows the path up to that time).
pub const TRAIL_SEGMENT_SAMPLES: usize = 100;

/// The head trail: the open segment's points and its number, in the robot's colour.
pub(crate) struct Trail {
    segment: usize,
    path: EntityPath,
    points: Vec<[f32; 3]>,
    color: Color,
    /// The open segment's colour is still to be logged.
    fresh: bool,
}

impl Trail {
    pub(crate) fn new(robot: &str, color: Color) -> Self {
        let points = Vec::with_capacity(TRAIL_SEGMENT_SAMPLES + 1);
        Self { segment: 0, path: paths::trail(robot, 0).into(), points, color, fresh: true }
    }

    /// Adds a point and logs the open segment; a full segment is closed and the next one starts
    /// at its last point. Each segment's colour is logged once, statically.
    pub(crate) fn extend(&mut self, rec: &RecordingStream, robot: &str, point: [f32; 3]) -> Result<(), RecorderError> {
        if self.points.len() > TRAIL_SEGMENT_SAMPLES {
            let last = self.points[TRAIL_SEGMENT_SAMPLES];
            self.points.clear();
            self.points.push(last);
            self.segment += 1;
            self.path = paths::trail(robot, self.segment).into();
            self.fresh = true;
        }
        if self.fresh {
            rec.log_static(self.path.clone(), &LineStrips3D::update_fields().with_colors([self.color]))?;
            self.fresh = false;
        }
        self.points.push(point);
        rec.log(self.path.clone(), &LineStrips3D::new([self.points.as_slice()]))?;
        Ok(())
    }
}
