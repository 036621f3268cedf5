//! An in-memory recorder: what sweeps and calibration read instead of files.

use crate::recorder::{RecordError, Recorder, RunEvent};
use nekton_core::{CycleRecord, Engine, RobotReport};

/// One sampled step: every robot's root and joint state.
#[derive(Clone, Debug, PartialEq)]
pub struct MemorySample {
    /// Step index.
    pub step: u64,
    /// Simulated time, s.
    pub time: f64,
    /// Every robot, in spawn order.
    pub robots: Vec<RobotReport>,
}

/// Keeps every sample, the events and, at the end, every robot's gait cycles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MemoryRecorder {
    /// The samples, in step order.
    pub samples: Vec<MemorySample>,
    /// Events, with the step they happened at.
    pub events: Vec<(u64, RunEvent)>,
    /// Each robot's whole gait cycles (name, cycles), in spawn order, once the run is over.
    pub cycles: Vec<(String, Vec<CycleRecord>)>,
}

impl Recorder for MemoryRecorder {
    fn sample(&mut self, engine: &Engine) -> Result<(), RecordError> {
        self.samples.push(MemorySample { step: engine.steps(), time: engine.time(), robots: engine.robot_reports() });
        Ok(())
    }

    fn event(&mut self, engine: &Engine, event: &RunEvent) -> Result<(), RecordError> {
        self.events.push((engine.steps(), event.clone()));
        Ok(())
    }

    fn finish(&mut self, engine: &Engine) -> Result<(), RecordError> {
        self.cycles = engine.cycles();
        Ok(())
    }
}
