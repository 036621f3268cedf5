//! CSV time series: one file per robot (root link), one per robot's joints, optionally one per
//! robot's force models, and at the end one per robot's gait cycles.
//!
//! Floats are written with Rust's shortest round-trip formatting, so they read back exactly
//! (f32 state as f32, f64 values as f64). Quaternions are written w, x, y, z.

use crate::recorder::{RecordError, Recorder};
use nekton_core::bevy_ecs::prelude::Entity;
use nekton_core::rules::{CYCLES_FILE, FORCES_FILE, JOINTS_FILE};
use nekton_core::{Engine, ForceModelId, Link, LinkModels, LinkWrench, Robot, RobotReport};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Header of a robot's cycles file.
pub const CYCLE_COLUMNS: &str = "cycle,start,end,surge,heave,max_speed,mean_speed,final_pitch_deg,final_yaw_deg,tail_excursion,positive_work,net_work,max_pitch_rate_deg_s,mean_pitch_rate_deg_s";

/// Header of a robot's file.
pub const ROBOT_COLUMNS: &str = "step,time,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz";

/// A file being written, with its path for error messages.
struct CsvFile {
    path: PathBuf,
    writer: BufWriter<File>,
}

impl CsvFile {
    fn create(path: PathBuf) -> Result<Self, RecordError> {
        let file = File::create(&path).map_err(|source| RecordError::Io {
            what: "cannot create",
            path: path.display().to_string(),
            source,
        })?;
        Ok(Self { path, writer: BufWriter::new(file) })
    }

    /// Runs `write` on the file, naming it in the error.
    fn write(&mut self, write: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>) -> Result<(), RecordError> {
        write(&mut self.writer).map_err(|source| RecordError::Io {
            what: "cannot write",
            path: self.path.display().to_string(),
            source,
        })
    }

    fn flush(&mut self) -> Result<(), RecordError> {
        self.write(|w| w.flush())
    }
}

/// A robot's per-model force file: the links and the models attached to each, in column order.
struct ForcesFile {
    file: CsvFile,
    links: Vec<(Entity, Vec<ForceModelId>)>,
}

/// Writes every robot's state at the sampled steps (see the README for the columns).
pub struct CsvRecorder {
    dir: PathBuf,
    robots: Vec<CsvFile>,
    joints: Vec<CsvFile>,
    forces: Vec<ForcesFile>,
}

impl CsvRecorder {
    /// Creates `<dir>/<robot>.csv` and `<dir>/<robot>_joints.csv` for every robot, with headers,
    /// and with `forces`, `<dir>/<robot>_forces.csv`.
    ///
    /// # Errors
    /// The folder or a file cannot be created.
    pub fn create(dir: &Path, engine: &Engine, forces: bool) -> Result<Self, RecordError> {
        std::fs::create_dir_all(dir).map_err(|source| RecordError::Io {
            what: "cannot create CSV folder",
            path: dir.display().to_string(),
            source,
        })?;
        let mut robots = Vec::new();
        let mut joints = Vec::new();
        for report in engine.robot_reports() {
            let mut robot = CsvFile::create(dir.join(format!("{}.csv", report.name)))?;
            robot.write(|w| writeln!(w, "{ROBOT_COLUMNS}"))?;
            let mut joint = CsvFile::create(dir.join(format!("{}{JOINTS_FILE}.csv", report.name)))?;
            let mut header = String::from("step,time");
            for j in &report.joints {
                header.push_str(&format!(",{0}_angle,{0}_target,{0}_torque,{0}_power", j.name));
            }
            joint.write(|w| writeln!(w, "{header}"))?;
            robots.push(robot);
            joints.push(joint);
        }
        let forces = if forces {
            engine
                .robot_entities()
                .into_iter()
                .map(|robot| forces_file(dir, engine, robot))
                .collect::<Result<_, _>>()?
        } else {
            Vec::new()
        };
        Ok(Self { dir: dir.to_owned(), robots, joints, forces })
    }

    /// Writes `<dir>/<robot>_cycles.csv` for every robot: one row per whole gait cycle after
    /// settling (none for a robot without a gait).
    fn write_cycles(&self, engine: &Engine) -> Result<(), RecordError> {
        for (name, cycles) in engine.cycles() {
            let mut file = CsvFile::create(self.dir.join(format!("{name}{CYCLES_FILE}.csv")))?;
            file.write(|w| {
                writeln!(w, "{CYCLE_COLUMNS}")?;
                for c in cycles {
                    writeln!(
                        w,
                        "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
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
                        c.net_work,
                        c.max_pitch_rate_deg_s,
                        c.mean_pitch_rate_deg_s
                    )?;
                }
                w.flush()
            })?;
        }
        Ok(())
    }
}

impl Recorder for CsvRecorder {
    /// Appends one row per robot (and per robot's joints and forces) for the current step.
    fn sample(&mut self, engine: &Engine) -> Result<(), RecordError> {
        let (step, time) = (engine.steps(), engine.time());
        for ((report, robot), joint) in engine.robot_reports().iter().zip(&mut self.robots).zip(&mut self.joints) {
            robot.write(|w| write_robot_row(w, step, time, report))?;
            joint.write(|w| {
                write!(w, "{step},{time}")?;
                for j in &report.joints {
                    write!(w, ",{},{},{},{}", j.state.angle, j.target.angle, j.state.torque, j.metrics.power)?;
                }
                writeln!(w)
            })?;
        }
        for forces in &mut self.forces {
            let links = &forces.links;
            forces.file.write(|w| {
                write!(w, "{step},{time}")?;
                for (link, models) in links {
                    let wrench = engine.world().get::<LinkWrench>(*link);
                    for &model in models {
                        let entry = wrench.map(|w| w.of(model)).unwrap_or_default();
                        let (f, t) = (entry.force, entry.torque);
                        write!(w, ",{},{},{},{},{},{}", f.x, f.y, f.z, t.x, t.y, t.z)?;
                    }
                }
                writeln!(w)
            })?;
        }
        Ok(())
    }

    /// Writes the cycles tables and flushes every file.
    fn finish(&mut self, engine: &Engine) -> Result<(), RecordError> {
        self.write_cycles(engine)?;
        for file in self.robots.iter_mut().chain(&mut self.joints).chain(self.forces.iter_mut().map(|f| &mut f.file)) {
            file.flush()?;
        }
        Ok(())
    }
}

/// A robot's forces file with its header: `step,time`, then for every link and every force model
/// attached to it, `<link>/<model>/fx,fy,fz,tx,ty,tz` (N and N m, world frame, about the link's
/// centre of mass).
fn forces_file(dir: &Path, engine: &Engine, robot: Entity) -> Result<ForcesFile, RecordError> {
    let world = engine.world();
    let Some(robot) = world.get::<Robot>(robot) else {
        return Err(RecordError::Other("a robot entity without its robot".into()));
    };
    let mut file = CsvFile::create(dir.join(format!("{}{FORCES_FILE}.csv", robot.name)))?;
    let table = engine.force_models();
    let mut header = String::from("step,time");
    let mut links = Vec::new();
    for &entity in &robot.links {
        let (Some(link), Some(models)) = (world.get::<Link>(entity), world.get::<LinkModels>(entity)) else { continue };
        for &model in &models.0 {
            let name = &table.info(model).name;
            for axis in ["fx", "fy", "fz", "tx", "ty", "tz"] {
                header.push_str(&format!(",{}/{name}/{axis}", link.name));
            }
        }
        links.push((entity, models.0.clone()));
    }
    file.write(|w| writeln!(w, "{header}"))?;
    Ok(ForcesFile { file, links })
}

fn write_robot_row(w: &mut impl Write, step: u64, time: f64, r: &RobotReport) -> std::io::Result<()> {
    let (p, q, v, a) = (r.position, r.rotation, r.linear_velocity, r.angular_velocity);
    writeln!(
        w,
        "{step},{time},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        p.x, p.y, p.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, a.x, a.y, a.z
    )
}
