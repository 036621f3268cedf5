//! Nekton's integration tests: every check runs through the real path, scene file -> engine ->
//! numbers. One test binary (a folder of modules) so that the engine is linked once. Tests print
//! the numbers they measure (`cargo test -- --nocapture` shows them).

#![allow(clippy::print_stdout, missing_docs)]

mod support;

mod added_mass_form;
mod assign;
mod attitude;
mod bad_input;
mod bounds;
mod calibrate_budget;
mod calibration;
mod cli_guards;

mod closed_form;
mod computed_torque;
mod convergence;
mod energy;
mod fin_rotation;
mod fuzz;
mod gait_rules;
mod geometry;
mod ideal_fluid;
mod inertia_box;
mod initial_velocity;
mod joint_range;
mod limits;
mod linear_damping;
mod metrics;
mod mixed_pool;
mod mjcf_import;
mod moments;
mod mount_armature;
mod mujoco_fluid;
mod names;
mod outputs_not_inputs;
mod paper000;
mod paper001;
mod paper002;
mod paper003;
mod paper004;
mod partitions;
mod plot;
mod plugin_guide;
mod plugin_params;
mod plugins;
mod published_reference;
mod readme;
#[cfg(feature = "recording")]
mod recording;
mod refused_outputs;
mod run_guards;
mod run_library;
mod scenery;
mod servo_limits;
mod set_errors;
mod shards;
mod simulation;
mod soak;
mod storage_order;
mod strip_coupling;
mod sweep;
mod swimmer;
mod towing;
mod tutorial;
mod urdf_import;
mod validation;
mod warnings;
