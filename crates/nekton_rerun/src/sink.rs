//! Where a recording goes.

use nekton_run::{OutputError, Outputs};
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
    /// `--spawn` on Linux without a display: the native viewer cannot open a window.
    #[error(
        "cannot open a Rerun viewer: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); record to a \
         file with --rrd FILE and open it with `rerun --serve-web FILE` in a browser, or copy it to a \
         machine with a screen"
    )]
    NoDisplay,
    /// `--follow` names a robot the scene does not have.
    #[error("--follow {robot}: the scene has no robot of that name; its robots are {robots}")]
    NoSuchRobot {
        /// The name given.
        robot: String,
        /// The scene's robots.
        robots: String,
    },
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
        source: OutputError,
    },
    /// The file cannot be made where it is asked for (a folder is there, no permission).
    #[error("cannot create the recording {path}")]
    Output {
        /// The file.
        path: PathBuf,
        /// Why.
        source: OutputError,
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
    /// Nothing listens where `--connect` points.
    #[error(
        "cannot connect to {url}: nothing answers at {address} (start a viewer with `rerun`, or record \
         to a file with --rrd)"
    )]
    NoViewerAt {
        /// The URL given.
        url: String,
        /// The host and port tried.
        address: String,
    },
    /// The viewer did not take the whole recording in time.
    #[error(
        "rerun: the viewer did not take the recording within {seconds} s; did it start? (without a \
         display, record with --rrd FILE and open it with `rerun --serve-web FILE` in a browser)"
    )]
    Undelivered {
        /// How long the run waited, s.
        seconds: u64,
    },
    /// The sink could not write everything.
    #[error("rerun: the recording could not be written completely: {0}")]
    Flush(String),
    /// Any other error of the SDK (spawning, connecting, logging).
    #[error("the Rerun stream failed")]
    Stream(#[from] rerun::RecordingStreamError),
}

impl Sink {
    /// Makes a file sink's folder (like the CSV folder, it is created when missing) and its file
    /// through `outputs`, a command's plan of all its outputs, so that a command checks every
    /// output before it writes any; nothing for a viewer.
    ///
    /// # Errors
    /// [`RecorderError::Folder`] when the folder cannot be made, [`RecorderError::Output`] when the
    /// file cannot (a folder is there).
    pub fn reserve(&self, outputs: &mut Outputs) -> Result<(), RecorderError> {
        let Sink::File(path) = self else { return Ok(()) };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            outputs.folder(dir).map_err(|source| RecorderError::Folder { path: path.clone(), source })?;
        }
        outputs.file(path).map_err(|source| RecorderError::Output { path: path.clone(), source })
    }

    /// Opens a recording stream named after the scene.
    ///
    /// # Errors
    /// [`RecorderError::NoViewer`] for `Spawn` without a `rerun` binary on PATH,
    /// [`RecorderError::NotAViewerUrl`] for a URL without a Rerun scheme, those of
    /// [`Sink::reserve`] and the SDK's error when the file cannot be created or the stream cannot
    /// start (nothing is left of the file then, nor of a folder made for it).
    pub fn open(&self, scene_name: &str) -> Result<RecordingStream, RecorderError> {
        let builder = RecordingStreamBuilder::new(APPLICATION_ID).recording_name(scene_name);
        match self {
            Sink::File(path) => {
                let mut outputs = Outputs::new();
                self.reserve(&mut outputs)?;
                let stream = builder
                    .batcher_config(FILE_BATCHING)
                    .save(path)
                    .map_err(|source| RecorderError::File { path: path.clone(), source })?;
                outputs.keep();
                Ok(stream)
            }
            Sink::Spawn => {
                if !rerun_on_path() {
                    return Err(RecorderError::NoViewer);
                }
                if !display_available() {
                    return Err(RecorderError::NoDisplay);
                }
                Ok(builder.spawn()?)
            }
            Sink::Connect(url) => {
                let Some(address) = viewer_address(url) else {
                    return Err(RecorderError::NotAViewerUrl { url: url.clone() });
                };
                // The SDK would keep retrying an address where nothing listens and the run would
                // wait for it at the end: check it first.
                if !answers(&address) {
                    return Err(RecorderError::NoViewerAt { url: url.clone(), address });
                }
                Ok(builder.connect_grpc_opts(url.clone())?)
            }
        }
    }
}

/// `host:port` of a viewer URL (`rerun+http://127.0.0.1:9876/proxy`; the port defaults to
/// rerun's 9876), or `None` without a Rerun scheme.
fn viewer_address(url: &str) -> Option<String> {
    let rest = ["rerun://", "rerun+http://", "rerun+https://"].iter().find_map(|scheme| url.strip_prefix(scheme))?;
    let authority = rest.split('/').next().filter(|a| !a.is_empty())?;
    let has_port = authority.rsplit_once(':').is_some_and(|(_, port)| port.parse::<u16>().is_ok());
    Some(if has_port { authority.to_owned() } else { format!("{authority}:9876") })
}

/// Whether something accepts a TCP connection at `address` within two seconds.
fn answers(address: &str) -> bool {
    use std::net::{TcpStream, ToSocketAddrs};
    address
        .to_socket_addrs()
        .is_ok_and(|mut addrs| addrs.any(|a| TcpStream::connect_timeout(&a, std::time::Duration::from_secs(2)).is_ok()))
}

/// Whether a window can open: on Linux an X or Wayland display must be named; elsewhere the
/// desktop is assumed.
fn display_available() -> bool {
    !cfg!(target_os = "linux")
        || ["DISPLAY", "WAYLAND_DISPLAY", "WAYLAND_SOCKET"]
            .iter()
            .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()))
}

/// Whether an executable `rerun` is on PATH.
fn rerun_on_path() -> bool {
    std::env::var_os("PATH").is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join("rerun").is_file()))
}

#[cfg(test)]
mod tests {
    use super::viewer_address;

    #[test]
    fn a_viewer_url_names_its_host_and_port() {
        assert_eq!(viewer_address("rerun+http://127.0.0.1:9877/proxy").as_deref(), Some("127.0.0.1:9877"));
        assert_eq!(viewer_address("rerun+http://localhost/proxy").as_deref(), Some("localhost:9876"));
        assert_eq!(viewer_address("rerun://[::1]:9000/proxy").as_deref(), Some("[::1]:9000"));
        assert_eq!(viewer_address("http://localhost:9876/proxy"), None);
        assert_eq!(viewer_address("rerun+http:///proxy"), None);
    }
}
