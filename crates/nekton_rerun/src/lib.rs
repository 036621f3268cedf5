//! Recording Nekton runs for the Rerun viewer.
//!
//! The [`RerunRecorder`] reads the engine's components (it never changes them: no physics depends on
//! it) and logs, at the steps it is asked to sample, to a `.rrd` file, a spawned viewer or a
//! running one ([`Sink`]). [`read_recording`] reads a `.rrd` file back with rerun's own decoder.
//!
//! # Entity paths
//!
//! World coordinates, z up, metres.
//!
//! | path | what | when |
//! |---|---|---|
//! | `world/pool/floor`, `world/pool/wall_<k>`, `world/pool/lid` | boxes of the pool | static |
//! | `world/<robot>/<link>` | the link's pose (centre of mass, orientation) | every sample |
//! | `world/<robot>/<link>/shape` | the geometry the force models use, link frame | static |
//! | `world/<robot>/<link>/fin` | a blade-element fin: the outline of each strip, link frame | static |
//! | `world/<robot>/<link>/force/<model>` | force arrow of one model (drag, added_mass, lift, fin_drag, buoyancy, reactive, ...) at the centre of mass | every sample |
//! | `world/follow/<robot>` | the root link's position, a translation only: the frame of the view that follows the robot | every sample |
//! | `world/<robot>/trail/<k>` | the root link's path since the start, in segments of [`TRAIL_SEGMENT_SAMPLES`] samples (k = 0, 1, ...; only the open one is re-sent) | every sample |
//! | `plots/<robot>/speed`, `plots/<robot>/power` | root speed (m/s), summed joint power (W) | every sample |
//! | `plots/<robot>/joints/<joint>/{angle,target,torque}` | rad, rad, N m | every sample |
//! | `plots/<robot>/metrics/{U,St,A_L}` | the run summary's whole-cycle speed (m/s), Strouhal number and amplitude ratio so far | every sample, once defined |
//! | `plots/<robot>/cycle/{mean_speed,surge,positive_work}` | each whole gait cycle's row of the cycles table (m/s, m, J) | at the sample after the cycle ends |
//! | `scene` | the scene file the run was built from (markdown, with the Nekton version) | static |
//! | `summary` | the run summary table as `nekton run` prints it | at the last step |
//! | `events` | text log: run start, gait switches, fin deployment and retraction, torque-limit hits, divergence, interruption | when they happen |
//!
//! Timelines: `step` (the physics step index, a sequence) and `sim_time` (simulated time, a
//! duration). A force arrow one body length long stands for [`ARROW_WEIGHT_FRACTION`] of the
//! robot's dry weight; arrows are coloured by model, each model's colour and whether it is drawn at
//! first coming from the engine's force-model table (`nekton_core::ForceModels`, listed in
//! docs/reference.md). The blueprint leaves the models not drawn by default (weight and buoyancy) out of the
//! 3D view (they are recorded; the view's entity query brings them back).

mod blueprint;
mod events;
mod paths;
mod readback;
mod recorder;
mod shapes;
mod sink;
mod trail;

pub use paths::{TIMELINE_STEP, TIMELINE_TIME};
pub use readback::{EntityRecord, ReadError, RecordedSample, Recording, read_recording};
pub use recorder::{ARROW_WEIGHT_FRACTION, RerunRecorder};
pub use sink::{RecorderError, Sink};
pub use trail::TRAIL_SEGMENT_SAMPLES;

/// The Rerun SDK this crate records with (0.36), for callers that open their own streams.
pub use rerun as sdk;
