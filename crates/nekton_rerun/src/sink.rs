//! Where a recording goes.

use rerun::log::ChunkBatcherConfig;
use rerun::{RecordingStream, RecordingStreamBuilder};
use std::path::PathBuf;
use std::time::Duration;

/// The application id of every Nekton recording.
const APPLICATION_ID: &str = "nekton";

/// Batching for a file: the SDK's default flushes every 200 ms of wall-clock, which cuts each
/// series into a chunk per flush (a 10 s mixed pool made 29 chunks of 10 rows per entity, mostly
/// per-chunk overhead). Nobody watches a file while it is written: flush every 5 s or 16 MiB.
const FILE_BATCHING: ChunkBatcherConfig = ChunkBatcherConfig {
    flush_tick: Duration::from_secs(5),
    flush_num_bytes: 16 * 1024 * 1024,
    ..ChunkBatcherConfig::DEFAULT
};

/// Where a recording goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Sink {
    /// A `.rrd` file.
    File(PathBuf),
    /// A new viewer started from the `rerun` binary on PATH.
    Spawn,
    /// A running viewer at this gRPC URL (e.g. `rerun+http://127.0.0.1:9876/proxy`).
    Connect(String),
}

/// What can go wrong when recording.
#[derive(Debug, thiserror::Error)]
pub enum RecorderError {
    /// The `rerun` binary is not on PATH.
    #[error(
        "cannot open a Rerun viewer: no `rerun` binary on PATH (install it with `pip install rerun-sdk==0.36.3` \
         or `cargo install rerun-cli --version 0.36.3`, or record to a file with --rrd)"
    )]
    NoViewer,
    /// The file could not be created.
    #[error("cannot create the recording {path}")]
    File {
        /// The file.
        path: PathBuf,
        /// Why.
        source: rerun::RecordingStreamError,
    },
    /// The file's folder could not be created.
    #[error("cannot create the folder of the recording {path}")]
    Folder {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The URL of `--connect` is not a viewer's.
    #[error(
        "cannot connect to {url}: a Rerun viewer's URL looks like rerun+http://127.0.0.1:9876/proxy \
         (what `rerun` prints when it starts)"
    )]
    NotAViewerUrl {
        /// The URL given.
        url: String,
    },
    /// The sink could not write everything.
    #[error("rerun: the recording could not be written completely: {0}")]
    Flush(String),
    /// Any other error of the SDK (spawning, connecting, logging).
    #[error("the Rerun stream failed")]
    Stream(#[from] rerun::RecordingStreamError),
}

impl Sink {
    /// Opens a recording stream named after the scene.
    ///
    /// # Errors
    /// [`RecorderError::NoViewer`] for `Spawn` without a `rerun` binary on PATH,
    /// [`RecorderError::NotAViewerUrl`] for a URL without a Rerun scheme, the SDK's error when the
    /// file cannot be created or the stream cannot start.
    pub fn open(&self, scene_name: &str) -> Result<RecordingStream, RecorderError> {
        let builder = RecordingStreamBuilder::new(APPLICATION_ID).recording_name(scene_name);
        match self {
            Sink::File(path) => {
                // Like the CSV folder, the file's folder is created when missing.
                if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                    std::fs::create_dir_all(dir)
                        .map_err(|source| RecorderError::Folder { path: path.clone(), source })?;
                }
                builder
                    .batcher_config(FILE_BATCHING)
                    .save(path)
                    .map_err(|source| RecorderError::File { path: path.clone(), source })
            }
            Sink::Spawn => {
                if !rerun_on_path() {
                    return Err(RecorderError::NoViewer);
                }
                Ok(builder.spawn()?)
            }
            Sink::Connect(url) => {
                if !["rerun://", "rerun+http://", "rerun+https://"].iter().any(|scheme| url.starts_with(scheme)) {
                    return Err(RecorderError::NotAViewerUrl { url: url.clone() });
                }
                Ok(builder.connect_grpc_opts(url.clone())?)
            }
        }
    }
}

/// Whether an executable `rerun` is on PATH.
fn rerun_on_path() -> bool {
    std::env::var_os("PATH").is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join("rerun").is_file()))
}
