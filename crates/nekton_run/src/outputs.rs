//! A command's outputs, made before any of them is written: [`Outputs`] makes the folders and
//! creates the files a command will write (an existing file is only checked), remembering what it
//! made; dropped before [`Outputs::keep`], it removes what it made, so that a command refused
//! because one of its outputs cannot be made leaves nothing behind.
//!
//! [`Outputs::check_folder`] and [`Outputs::check_file`] make nothing: they check an output that is
//! written later (at the end of a long run), or before a long computation whose results are
//! written at its end.
//!
//! [`Outputs::check_apart`] checks, before anything is made, every file a command writes against
//! every file it reads and against each other, so that writing one cannot destroy an input and no
//! file has two writers: each command states there, in one place, what it reads and what it
//! writes. [`Outputs::check_not_input`] is its check of one output.

use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::ffi::OsString;
use std::fs::OpenOptions;
use std::io::ErrorKind;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// An output that cannot be made where it is asked for.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum OutputError {
    /// A folder is asked for below something that is not a folder.
    #[error("{}", not_a_folder(.folder, .blocker))]
    NotAFolder {
        /// The folder asked for.
        folder: PathBuf,
        /// It, or the ancestor of it, that exists and is not a folder.
        blocker: PathBuf,
    },
    /// A file is asked for where a folder is.
    #[error("{} is a folder, expected a file (or nothing) there", .path.display())]
    NotAFile {
        /// The file asked for.
        path: PathBuf,
    },
    /// An output is one of the command's inputs: writing it would replace what is read.
    #[error("cannot write {}: it is the input {}; give another path", .output.display(), .input.display())]
    IsAnInput {
        /// The output, as given.
        output: PathBuf,
        /// The input it is, as given.
        input: PathBuf,
    },
    /// Two outputs of the command are one file: two writers would interleave.
    #[error("{}", written_twice(.first_flag, .first, .second_flag, .second))]
    WrittenTwice {
        /// The flag of the output listed first (`--rrd`).
        first_flag: String,
        /// That output, as given.
        first: PathBuf,
        /// The flag of the other (`--csv`).
        second_flag: String,
        /// The other, as given.
        second: PathBuf,
    },
    /// The system refused (no permission, a read-only disk...).
    #[error("{what} {}: {source}", .path.display())]
    Io {
        /// What was being done (`cannot make the folder`, `cannot create`, `cannot write`).
        what: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

fn not_a_folder(folder: &Path, blocker: &Path) -> String {
    if folder == blocker {
        format!("{} is a file, expected a folder", folder.display())
    } else {
        format!("cannot make the folder {}: {} is a file, expected a folder", folder.display(), blocker.display())
    }
}

fn written_twice(first_flag: &str, first: &Path, second_flag: &str, second: &Path) -> String {
    // As written: `Path`'s `==` takes `a/./b` for `a/b`.
    let file = if first.as_os_str() == second.as_os_str() {
        first.display().to_string()
    } else {
        format!("one file, {} and {}", first.display(), second.display())
    };
    format!("{first_flag} and {second_flag} both write {file}; give one of them another path")
}

/// Files a command writes, with the flag that names them (for [`OutputError::WrittenTwice`]).
#[derive(Debug, Clone)]
pub struct Written<'a> {
    /// The flag, as the command line spells it (`--rrd`, `--csv`, `--out`).
    pub flag: &'a str,
    /// The files.
    pub files: Vec<PathBuf>,
}

/// What [`Outputs`] made.
#[derive(Debug)]
enum Made {
    Folder(PathBuf),
    File(PathBuf),
}

/// The folders and files a command writes, made before it writes any. Without [`Outputs::keep`],
/// dropping it removes every folder and file it made (a folder only when empty: nothing it did not
/// make is removed).
#[derive(Debug, Default)]
#[must_use = "dropped without `keep`, it removes what it made"]
pub struct Outputs {
    /// What was made, in order.
    made: Vec<Made>,
}

/// A path's folder, `None` for a bare file name (the current folder).
fn parent(path: &Path) -> Option<&Path> {
    path.parent().filter(|p| !p.as_os_str().is_empty())
}

/// The nearest of `path` and its ancestors that exists, and whether it is a folder; `None` when
/// none of them exists (a relative path in the current folder).
fn nearest_existing(path: &Path) -> Option<(&Path, bool)> {
    path.ancestors()
        .filter(|a| !a.as_os_str().is_empty())
        .find_map(|a| std::fs::metadata(a).ok().map(|m| (a, m.is_dir())))
}

impl Outputs {
    /// Nothing made yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Checks, making nothing, that `dir` is a folder or can be made one: the nearest of it and its
    /// ancestors that exists is a folder.
    ///
    /// # Errors
    /// [`OutputError::NotAFolder`].
    pub fn check_folder(dir: &Path) -> Result<(), OutputError> {
        match nearest_existing(dir) {
            Some((blocker, false)) => {
                Err(OutputError::NotAFolder { folder: dir.to_path_buf(), blocker: blocker.to_path_buf() })
            }
            _ => Ok(()),
        }
    }

    /// Checks, making nothing, that `path` can be written as a file: it is a file that opens for
    /// writing (it is not changed), or it is missing and its folder is one or can be made one.
    ///
    /// # Errors
    /// [`OutputError::NotAFile`] for a folder, [`OutputError::NotAFolder`] for a file where its
    /// folder should be, [`OutputError::Io`] for a file that does not open for writing.
    pub fn check_file(path: &Path) -> Result<(), OutputError> {
        match std::fs::metadata(path) {
            Ok(found) if found.is_dir() => Err(OutputError::NotAFile { path: path.to_path_buf() }),
            Ok(_) => OpenOptions::new().write(true).open(path).map(drop).map_err(|source| OutputError::Io {
                what: "cannot write",
                path: path.to_path_buf(),
                source,
            }),
            Err(missing) => {
                if let Some(dir) = parent(path) {
                    Self::check_folder(dir)?;
                }
                match missing.kind() {
                    ErrorKind::NotFound => Ok(()),
                    _ => Err(OutputError::Io { what: "cannot reach", path: path.to_path_buf(), source: missing }),
                }
            }
        }
    }

    /// Checks, making nothing, that `output` is none of `inputs`: the same file under another name
    /// (a relative path, `..`, a symbolic link, and on unix a hard link) counts as the same. A
    /// missing output or input is none of the others. [`Outputs::check_apart`] checks every output
    /// of a command at once: [`Outputs::file`] leaves an existing file as it is, but its writer
    /// replaces it.
    ///
    /// # Errors
    /// [`OutputError::IsAnInput`], naming the output and the input it is.
    pub fn check_not_input(output: &Path, inputs: &[impl AsRef<Path>]) -> Result<(), OutputError> {
        let Some(id) = file_id(output) else { return Ok(()) };
        for input in inputs {
            let input: &Path = input.as_ref();
            if file_id(input).as_ref() == Some(&id) {
                return Err(OutputError::IsAnInput { output: output.to_path_buf(), input: input.to_path_buf() });
            }
        }
        Ok(())
    }

    /// Checks, making nothing, every file a command writes (`written`, in the order given) against
    /// every file it reads (`inputs`) and against each other: none is an input (as
    /// [`Outputs::check_not_input`]), and no two are one file. Two outputs are one file when both
    /// exist and are one (the same device and inode on unix, the same canonical path elsewhere),
    /// or when neither exists and their paths are one once the existing part is resolved
    /// (`DIR/a.csv` and `./DIR/a.csv`, or a link to `DIR`). Call it once with all of a command's
    /// files, after its inputs are read and before any output is made.
    ///
    /// # Errors
    /// [`OutputError::IsAnInput`] for the first output that is an input, naming both;
    /// [`OutputError::WrittenTwice`] for the first output that is an earlier one, naming both with
    /// their flags.
    pub fn check_apart(written: &[Written<'_>], inputs: &[impl AsRef<Path>]) -> Result<(), OutputError> {
        let mut read: HashMap<FileId, &Path> = HashMap::new();
        for input in inputs {
            let input: &Path = input.as_ref();
            if let Some(id) = file_id(input) {
                read.entry(id).or_insert(input);
            }
        }
        let mut seen: HashMap<Place, (&str, &Path)> = HashMap::new();
        for group in written {
            for output in &group.files {
                let place = match file_id(output) {
                    Some(id) => {
                        if let Some(input) = read.get(&id) {
                            return Err(OutputError::IsAnInput { output: output.clone(), input: input.to_path_buf() });
                        }
                        Place::Existing(id)
                    }
                    None => Place::Missing(resolved(output)),
                };
                match seen.entry(place) {
                    Entry::Occupied(before) => {
                        let (first_flag, first) = *before.get();
                        return Err(OutputError::WrittenTwice {
                            first_flag: first_flag.to_owned(),
                            first: first.to_path_buf(),
                            second_flag: group.flag.to_owned(),
                            second: output.clone(),
                        });
                    }
                    Entry::Vacant(slot) => {
                        slot.insert((group.flag, output.as_path()));
                    }
                }
            }
        }
        Ok(())
    }

    /// Makes `dir` and every missing ancestor of it, remembering each.
    ///
    /// # Errors
    /// [`OutputError::NotAFolder`] below a file, [`OutputError::Io`] when a folder cannot be made.
    pub fn folder(&mut self, dir: &Path) -> Result<(), OutputError> {
        Self::check_folder(dir)?;
        let missing: Vec<&Path> = dir
            .ancestors()
            .filter(|a| !a.as_os_str().is_empty())
            .take_while(|a| std::fs::metadata(a).is_err())
            .collect();
        for folder in missing.into_iter().rev() {
            match std::fs::create_dir(folder) {
                Ok(()) => self.made.push(Made::Folder(folder.to_path_buf())),
                // Made meanwhile, by another thread of the same command (a sweep's points).
                Err(e) if e.kind() == ErrorKind::AlreadyExists && folder.is_dir() => {}
                Err(source) => {
                    return Err(OutputError::Io { what: "cannot make the folder", path: folder.to_path_buf(), source });
                }
            }
        }
        Ok(())
    }

    /// Makes `path`'s folder and, when `path` is missing, creates it empty, remembering both; an
    /// existing file is checked to open for writing and left as it is (its writer replaces it).
    ///
    /// # Errors
    /// As [`Outputs::check_file`] and [`Outputs::folder`]; [`OutputError::Io`] when the file cannot
    /// be created.
    pub fn file(&mut self, path: &Path) -> Result<(), OutputError> {
        Self::check_file(path)?;
        if let Some(dir) = parent(path) {
            self.folder(dir)?;
        }
        match OpenOptions::new().write(true).create_new(true).open(path) {
            Ok(_) => {
                self.made.push(Made::File(path.to_path_buf()));
                Ok(())
            }
            Err(e) if e.kind() == ErrorKind::AlreadyExists => Self::check_file(path),
            Err(source) => Err(OutputError::Io { what: "cannot create", path: path.to_path_buf(), source }),
        }
    }

    /// Keeps everything made: every output is open, the command goes on.
    pub fn keep(mut self) {
        self.made.clear();
    }
}

/// What a file is, whatever its name: on unix its device and inode, elsewhere its canonical path.
#[derive(Debug, PartialEq, Eq, Hash)]
enum FileId {
    /// Device and inode.
    #[cfg(unix)]
    Inode(u64, u64),
    /// The canonical path.
    #[cfg(not(unix))]
    Canonical(PathBuf),
}

/// The file at `path`, `None` when it is missing.
#[cfg(unix)]
fn file_id(path: &Path) -> Option<FileId> {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata(path).ok().map(|m| FileId::Inode(m.dev(), m.ino()))
}

/// The file at `path`, `None` when it is missing.
#[cfg(not(unix))]
fn file_id(path: &Path) -> Option<FileId> {
    std::fs::canonicalize(path).ok().map(FileId::Canonical)
}

/// Where an output goes: an existing file, or the resolved path of a missing one.
#[derive(Debug, PartialEq, Eq, Hash)]
enum Place {
    Existing(FileId),
    Missing(PathBuf),
}

/// A missing file's path made absolute, its nearest existing ancestor canonical (links resolved)
/// and the missing rest as written; as far as it resolves when a `..` follows a missing folder.
fn resolved(path: &Path) -> PathBuf {
    let mut base = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut rest: Vec<OsString> = Vec::new();
    while std::fs::metadata(&base).is_err() {
        let Some(name) = base.file_name() else { break };
        rest.push(name.to_owned());
        if !base.pop() {
            break;
        }
    }
    let mut place = std::fs::canonicalize(&base).unwrap_or(base);
    for name in rest.iter().rev() {
        place.push(name);
    }
    place
}

impl Drop for Outputs {
    /// Removes what was made, the last first (a folder only when empty).
    fn drop(&mut self) {
        for made in self.made.drain(..).rev() {
            let _ = match made {
                Made::Folder(dir) => std::fs::remove_dir(dir),
                Made::File(path) => std::fs::remove_file(path),
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder under the system's temporary one.
    fn temp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("nekton-outputs-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a temporary folder");
        dir
    }

    fn listing(dir: &Path) -> Vec<PathBuf> {
        let mut found: Vec<PathBuf> =
            std::fs::read_dir(dir).expect("listed").map(|e| e.expect("an entry").path()).collect();
        found.sort();
        found
    }

    #[test]
    fn what_was_made_is_removed_unless_kept() {
        let dir = temp("rollback");
        std::fs::write(dir.join("old.csv"), "kept").expect("written");
        let mut outputs = Outputs::new();
        outputs.file(&dir.join("a/b/new.csv")).expect("made");
        outputs.file(&dir.join("old.csv")).expect("checked");
        assert!(dir.join("a/b/new.csv").is_file());
        drop(outputs);
        assert_eq!(listing(&dir), [dir.join("old.csv")], "the new folders and file are gone");
        assert_eq!(std::fs::read_to_string(dir.join("old.csv")).expect("read"), "kept", "the old file is as it was");
        let mut outputs = Outputs::new();
        outputs.file(&dir.join("a/new.csv")).expect("made");
        outputs.keep();
        assert!(dir.join("a/new.csv").is_file(), "kept");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_output_that_is_an_input_is_named_under_any_of_its_names() {
        let dir = temp("inputs");
        let scene = dir.join("scene.ron");
        std::fs::write(&scene, "(version: 1)").expect("written");
        let other = dir.join("other.ron");
        std::fs::write(&other, "(version: 1)").expect("written");
        let inputs = [other.clone(), scene.clone()];
        let again = dir.join(".").join("scene.ron");
        let e = Outputs::check_not_input(&again, &inputs).expect_err("the same file");
        assert!(matches!(&e, OutputError::IsAnInput { output, input } if *output == again && *input == scene), "{e}");
        assert_eq!(
            e.to_string(),
            format!("cannot write {}: it is the input {}; give another path", again.display(), scene.display())
        );
        #[cfg(unix)]
        {
            let linked = dir.join("linked.ron");
            std::fs::hard_link(&scene, &linked).expect("linked");
            assert!(Outputs::check_not_input(&linked, &inputs).is_err(), "a hard link is the same file");
        }
        Outputs::check_not_input(&dir.join("new.rrd"), &inputs).expect("a missing output is no input");
        std::fs::write(dir.join("copy.ron"), "(version: 1)").expect("written");
        Outputs::check_not_input(&dir.join("copy.ron"), &inputs).expect("the same text is another file");
        Outputs::check_not_input(&scene, &[] as &[&Path]).expect("no inputs");
        assert_eq!(std::fs::read_to_string(&scene).expect("read"), "(version: 1)", "nothing changed");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn two_outputs_that_are_one_file_are_named_with_their_flags() {
        let dir = temp("apart");
        let scene = dir.join("scene.ron");
        std::fs::write(&scene, "(version: 1)").expect("written");
        let csv = dir.join("csv");
        let files = vec![csv.join("fish.csv"), csv.join("fish_joints.csv")];
        let written = |rrd: PathBuf| {
            [Written { flag: "--rrd", files: vec![rrd] }, Written { flag: "--csv", files: files.clone() }]
        };
        // Missing, under one name and under two.
        let e = Outputs::check_apart(&written(csv.join("fish.csv")), &[&scene]).expect_err("one file");
        assert_eq!(
            e.to_string(),
            format!("--rrd and --csv both write {}; give one of them another path", csv.join("fish.csv").display())
        );
        let again = dir.join(".").join("csv").join("fish_joints.csv");
        let e = Outputs::check_apart(&written(again.clone()), &[&scene]).expect_err("one file");
        assert!(
            matches!(&e, OutputError::WrittenTwice { first_flag, first, second_flag, second }
                if first_flag == "--rrd" && *first == again && second_flag == "--csv" && *second == files[1]),
            "{e}"
        );
        assert!(e.to_string().starts_with("--rrd and --csv both write one file, "), "{e}");
        // Existing, under another name.
        std::fs::create_dir(&csv).expect("made");
        std::fs::write(&files[1], "").expect("written");
        assert!(Outputs::check_apart(&written(again), &[&scene]).is_err(), "an existing file written twice");
        Outputs::check_apart(&written(dir.join("run.rrd")), &[&scene]).expect("three files");
        let e = Outputs::check_apart(&written(dir.join("./scene.ron")), &[&scene]).expect_err("the scene");
        assert!(matches!(e, OutputError::IsAnInput { .. }), "{e}");
        assert_eq!(listing(&csv), [files[1].clone()], "nothing made");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_folder_where_a_file_goes_and_a_file_where_a_folder_goes_are_named() {
        let dir = temp("refused");
        std::fs::create_dir(dir.join("taken")).expect("made");
        std::fs::write(dir.join("file"), "").expect("written");
        let mut outputs = Outputs::new();
        let e = outputs.file(&dir.join("taken")).expect_err("a folder is there");
        assert!(matches!(e, OutputError::NotAFile { .. }), "{e}");
        assert!(e.to_string().contains(&dir.join("taken").display().to_string()), "{e}");
        let e = outputs.folder(&dir.join("file/sub")).expect_err("a file is there");
        assert!(e.to_string().contains("is a file, expected a folder"), "{e}");
        let e = Outputs::check_file(&dir.join("file/sub/x.csv")).expect_err("a file is there");
        assert!(matches!(e, OutputError::NotAFolder { .. }), "{e}");
        drop(outputs);
        assert_eq!(listing(&dir), [dir.join("file"), dir.join("taken")], "nothing made");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
