//! CSV time series: one file per robot (root link), one per robot's joints, optionally one per
//! robot's force models, and at the end one per robot's gait cycles.
//!
//! Floats are written with Rust's shortest round-trip formatting, so they read back exactly
//! (f32 state as f32, f64 values as f64). Quaternions are written w, x, y, z.

use crate::Outputs;
use crate::recorder::{RecordError, Recorder};
use nekton_core::bevy_ecs::prelude::Entity;
use nekton_core::rules::{CYCLES_FILE, FORCES_FILE, JOINTS_FILE, MOMENTS_FILE};
use nekton_core::{Engine, ForceModelId, Link, LinkModels, LinkWrench, Robot, RobotReport};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Header of a robot's cycles file.
pub const CYCLE_COLUMNS: &str = "cycle,start,end,surge,heave,max_speed,mean_speed,final_pitch_deg,final_yaw_deg,tail_excursion,positive_work,net_work,max_pitch_rate_deg_s,mean_pitch_rate_deg_s,peak_yaw_rate_deg_s,mean_yaw_rate_deg_s";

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

/// A robot's per-model force file: the links and the models attached to each, in column order;
/// and its whole-robot file, each model's force and moment about the robot's centre of mass.
struct ForcesFile {
    file: CsvFile,
    links: Vec<(Entity, Vec<ForceModelId>)>,
    robot: Entity,
    moments: CsvFile,
}

/// Writes every robot's state at the sampled steps (see docs/reference.md for the columns).
pub struct CsvRecorder {
    dir: PathBuf,
    robots: Vec<CsvFile>,
    joints: Vec<CsvFile>,
    forces: Vec<ForcesFile>,
}

/// A CSV recording's folder and files, made (a file that exists is only checked) but not yet
/// written: [`CsvRecorder::reserve`] returns it, [`ReservedCsv::open`] starts the recording. A
/// command reserves every output first and opens them once all are known to open, so that a
/// refused command changes no existing file.
#[derive(Debug)]
#[must_use = "the recording starts when it is opened"]
pub struct ReservedCsv {
    dir: PathBuf,
    forces: bool,
}

impl ReservedCsv {
    /// Starts the recording: creates `<dir>/<robot>.csv` and `<dir>/<robot>_joints.csv` (and the
    /// forces files) for every robot of `engine`, replacing any there, and writes their headers.
    ///
    /// # Errors
    /// A file cannot be created or written.
    pub fn open(self, engine: &Engine) -> Result<CsvRecorder, RecordError> {
        let Self { dir, forces } = self;
        let mut robots = Vec::new();
        let mut joints = Vec::new();
        for report in &engine.robot_reports() {
            let mut robot = CsvFile::create(robot_file(&dir, &report.name))?;
            robot.write(|w| writeln!(w, "{ROBOT_COLUMNS}"))?;
            let mut joint = CsvFile::create(joints_file(&dir, &report.name))?;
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
                .map(|robot| forces_file(&dir, engine, robot))
                .collect::<Result<_, _>>()?
        } else {
            Vec::new()
        };
        Ok(CsvRecorder { dir, robots, joints, forces })
    }
}

impl CsvRecorder {
    /// Creates `<dir>/<robot>.csv` and `<dir>/<robot>_joints.csv` for every robot, with headers,
    /// and with `forces`, `<dir>/<robot>_forces.csv` and `<dir>/<robot>_moments.csv`; checks that `<dir>/<robot>_cycles.csv`, written
    /// at the end, can be. When one of them cannot be made, none is left (nor the folder, if it was
    /// made).
    ///
    /// # Errors
    /// The folder or a file cannot be created.
    pub fn create(dir: &Path, engine: &Engine, forces: bool) -> Result<Self, RecordError> {
        let mut outputs = Outputs::new();
        let recorder = Self::reserve(&mut outputs, dir, engine, forces)?.open(engine)?;
        outputs.keep();
        Ok(recorder)
    }

    /// Makes the folder and the files of [`CsvRecorder::create`] through `outputs`, a command's
    /// plan of all its outputs, writing nothing: a missing file is created empty (and removed if
    /// the command is refused before it keeps `outputs`), an existing one is only checked, and
    /// the cycles files are checked. [`ReservedCsv::open`] then starts the recording.
    ///
    /// # Errors
    /// The folder or a file cannot be made.
    pub fn reserve(
        outputs: &mut Outputs,
        dir: &Path,
        engine: &Engine,
        forces: bool,
    ) -> Result<ReservedCsv, RecordError> {
        outputs.folder(dir)?;
        for report in &engine.robot_reports() {
            for path in started_files(dir, &report.name, forces) {
                outputs.file(&path)?;
            }
            Outputs::check_file(&cycles_file(dir, &report.name))?;
        }
        Ok(ReservedCsv { dir: dir.to_owned(), forces })
    }

    /// Every file a recorder writes in `dir` for robots of these names, with `forces` their forces
    /// files too: `<robot>.csv`, `<robot>_joints.csv`, `<robot>_forces.csv`, `<robot>_moments.csv`,
    /// `<robot>_cycles.csv`.
    #[must_use]
    pub fn files<'a>(dir: &Path, robots: impl IntoIterator<Item = &'a str>, forces: bool) -> Vec<PathBuf> {
        robots
            .into_iter()
            .flat_map(|name| {
                let mut files = started_files(dir, name, forces);
                files.push(cycles_file(dir, name));
                files
            })
            .collect()
    }

    /// Writes `<dir>/<robot>_cycles.csv` for every robot: one row per whole gait cycle after
    /// settling (none for a robot without a gait).
    fn write_cycles(&self, engine: &Engine) -> Result<(), RecordError> {
        for (name, cycles) in engine.cycles() {
            let mut file = CsvFile::create(cycles_file(&self.dir, &name))?;
            file.write(|w| {
                writeln!(w, "{CYCLE_COLUMNS}")?;
                for c in cycles {
                    writeln!(
                        w,
                        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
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
                        c.mean_pitch_rate_deg_s,
                        c.peak_yaw_rate_deg_s,
                        c.mean_yaw_rate_deg_s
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
            let robot = engine.robot_wrench_by_model(forces.robot);
            forces.moments.write(|w| {
                write!(w, "{step},{time}")?;
                for (_, wrench) in &robot {
                    let (f, m) = (wrench.force, wrench.torque);
                    write!(w, ",{},{},{},{},{},{}", f.x, f.y, f.z, m.x, m.y, m.z)?;
                }
                writeln!(w)
            })?;
        }
        Ok(())
    }

    /// Writes the cycles tables and flushes every file.
    fn finish(&mut self, engine: &Engine) -> Result<(), RecordError> {
        self.write_cycles(engine)?;
        let forces = self.forces.iter_mut().flat_map(|f| [&mut f.file, &mut f.moments]);
        for file in self.robots.iter_mut().chain(&mut self.joints).chain(forces) {
            file.flush()?;
        }
        Ok(())
    }
}

/// `<dir>/<robot>.csv`.
fn robot_file(dir: &Path, robot: &str) -> PathBuf {
    dir.join(format!("{robot}.csv"))
}

/// `<dir>/<robot>_joints.csv`.
fn joints_file(dir: &Path, robot: &str) -> PathBuf {
    dir.join(format!("{robot}{JOINTS_FILE}.csv"))
}

/// `<dir>/<robot>_forces.csv`.
fn forces_path(dir: &Path, robot: &str) -> PathBuf {
    dir.join(format!("{robot}{FORCES_FILE}.csv"))
}

/// `<dir>/<robot>_moments.csv`.
fn moments_path(dir: &Path, robot: &str) -> PathBuf {
    dir.join(format!("{robot}{MOMENTS_FILE}.csv"))
}

/// `<dir>/<robot>_cycles.csv`, written at the end of a run.
fn cycles_file(dir: &Path, robot: &str) -> PathBuf {
    dir.join(format!("{robot}{CYCLES_FILE}.csv"))
}

/// The files a robot's recording opens at its start (all but the cycles table).
fn started_files(dir: &Path, robot: &str, forces: bool) -> Vec<PathBuf> {
    let mut files = vec![robot_file(dir, robot), joints_file(dir, robot)];
    if forces {
        files.push(forces_path(dir, robot));
        files.push(moments_path(dir, robot));
    }
    files
}

/// A robot's forces file with its header: `step,time`, then for every link and every force model
/// attached to it, `<link>/<model>/fx,fy,fz,tx,ty,tz` (N and N m, world frame, about the link's
/// centre of mass); and its moments file: `step,time`, then for every model attached to any of
/// its links, `<model>/fx,fy,fz,mx,my,mz`, the model's force on the robot and its moment about
/// the robot's centre of mass, in the root link's frame ([`Engine::robot_wrench_by_model`]).
fn forces_file(dir: &Path, engine: &Engine, entity: Entity) -> Result<ForcesFile, RecordError> {
    let world = engine.world();
    let Some(robot) = world.get::<Robot>(entity) else {
        return Err(RecordError::Other("a robot entity without its robot".into()));
    };
    let mut file = CsvFile::create(forces_path(dir, &robot.name))?;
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
    let mut moments = CsvFile::create(moments_path(dir, &robot.name))?;
    let mut header = String::from("step,time");
    for (model, _) in engine.robot_wrench_by_model(entity) {
        let name = &table.info(model).name;
        for axis in ["fx", "fy", "fz", "mx", "my", "mz"] {
            header.push_str(&format!(",{name}/{axis}"));
        }
    }
    moments.write(|w| writeln!(w, "{header}"))?;
    Ok(ForcesFile { file, links, robot: entity, moments })
}

fn write_robot_row(w: &mut impl Write, step: u64, time: f64, r: &RobotReport) -> std::io::Result<()> {
    let (p, q, v, a) = (r.position, r.rotation, r.linear_velocity, r.angular_velocity);
    writeln!(
        w,
        "{step},{time},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        p.x, p.y, p.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, a.x, a.y, a.z
    )
}
