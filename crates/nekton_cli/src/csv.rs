//! CSV time series: one file per robot (root link) and one per robot's joints.
//!
//! Floats are written with Rust's shortest round-trip formatting, so they read back exactly
//! (f32 state as f32, f64 values as f64). Quaternions are written w, x, y, z.

use anyhow::{Context, Result};
use nekton_core::{Engine, RobotReport};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

/// Writes every robot's state at the sampled steps.
pub struct CsvRecorder {
    dir: std::path::PathBuf,
    robots: Vec<BufWriter<File>>,
    joints: Vec<BufWriter<File>>,
}

/// Header of a robot's cycles file.
pub const CYCLE_COLUMNS: &str = "cycle,start,end,surge,heave,max_speed,mean_speed,final_pitch_deg,final_yaw_deg,tail_excursion,positive_work,net_work";

/// Header of a robot's file.
pub const ROBOT_COLUMNS: &str = "step,time,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz";

impl CsvRecorder {
    /// Creates `<dir>/<robot>.csv` and `<dir>/<robot>_joints.csv` for every robot, with headers.
    pub fn create(dir: &Path, engine: &mut Engine) -> Result<Self> {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create CSV folder {}", dir.display()))?;
        let mut robots = Vec::new();
        let mut joints = Vec::new();
        for report in engine.robot_reports() {
            let open = |name: String| -> Result<BufWriter<File>> {
                let path = dir.join(name);
                Ok(BufWriter::new(File::create(&path).with_context(|| format!("cannot create {}", path.display()))?))
            };
            let mut robot = open(format!("{}.csv", report.name))?;
            writeln!(robot, "{ROBOT_COLUMNS}")?;
            let mut joint = open(format!("{}_joints.csv", report.name))?;
            let mut header = String::from("step,time");
            for j in &report.joints {
                header.push_str(&format!(",{0}_angle,{0}_target,{0}_torque,{0}_power", j.name));
            }
            writeln!(joint, "{header}")?;
            robots.push(robot);
            joints.push(joint);
        }
        Ok(Self { dir: dir.to_owned(), robots, joints })
    }

    /// Appends one row per robot for the engine's current step.
    pub fn record(&mut self, engine: &mut Engine) -> Result<()> {
        let (step, time) = (engine.steps(), engine.time());
        for ((report, robot), joint) in engine.robot_reports().iter().zip(&mut self.robots).zip(&mut self.joints) {
            write_robot_row(robot, step, time, report)?;
            write!(joint, "{step},{time}")?;
            for j in &report.joints {
                write!(joint, ",{},{},{},{}", j.state.angle, j.target.angle, j.state.torque, j.metrics.power)?;
            }
            writeln!(joint)?;
        }
        Ok(())
    }

    /// Writes `<dir>/<robot>_cycles.csv` for every robot: one row per whole gait cycle after
    /// settling (none for a robot without a gait).
    pub fn write_cycles(&mut self, engine: &mut Engine) -> Result<()> {
        for (name, cycles) in engine.cycles() {
            let path = self.dir.join(format!("{name}_cycles.csv"));
            let mut w =
                BufWriter::new(File::create(&path).with_context(|| format!("cannot create {}", path.display()))?);
            writeln!(w, "{CYCLE_COLUMNS}")?;
            for c in cycles {
                writeln!(
                    w,
                    "{},{},{},{},{},{},{},{},{},{},{},{}",
                    c.index,
                    c.start,
                    c.end,
                    c.surge,
                    c.heave,
                    c.max_speed,
                    c.mean_speed,
                    c.final_pitch_deg,
                    c.final_yaw_deg,
                    c.tail_excursion,
                    c.positive_work,
                    c.net_work
                )?;
            }
            w.flush()?;
        }
        Ok(())
    }

    /// Flushes every file (also done on drop, but errors are reported here).
    pub fn flush(&mut self) -> Result<()> {
        for w in self.robots.iter_mut().chain(&mut self.joints) {
            w.flush()?;
        }
        Ok(())
    }
}

fn write_robot_row(w: &mut impl Write, step: u64, time: f64, r: &RobotReport) -> std::io::Result<()> {
    let (p, q, v, a) = (r.position, r.rotation, r.linear_velocity, r.angular_velocity);
    writeln!(
        w,
        "{step},{time},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        p.x, p.y, p.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, a.x, a.y, a.z
    )
}
