//! Where a recording goes: an `.rrd` file (written whole or not at all), a running viewer, or a
//! viewer spawned for it.

use std::net::{TcpStream, ToSocketAddrs};
use std::path::PathBuf;
use std::time::Duration;

use ecowalker_io::atomic::PartialFile;
use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::ViewerError;

/// Application id of every EcoWalker recording.
pub const APP_ID: &str = "ecowalker";
/// Where a viewer started with `rerun` on this machine listens: the `--rerun` flags' default.
pub const LOCAL_VIEWER_URL: &str = "rerun+http://127.0.0.1:9876/proxy";

/// A destination for logged data.
#[derive(Debug, Clone, PartialEq)]
pub enum Destination {
    /// Write an `.rrd` file.
    Save(PathBuf),
    /// Stream to a running viewer, e.g. `rerun+http://127.0.0.1:9876/proxy`.
    Connect(String),
    /// Start a viewer (`rerun` on the PATH) and stream to it.
    Spawn,
}

/// An open destination; call [`Output::finish`] to complete it. Dropped unfinished, a file
/// destination leaves nothing behind.
pub struct Output {
    stream: Option<RecordingStream>,
    file: Option<PartialFile>,
}

impl Output {
    pub fn open(dest: &Destination) -> Result<Self, ViewerError> {
        let builder = RecordingStreamBuilder::new(APP_ID).enabled(true);
        Ok(match dest {
            Destination::Save(path) => {
                let dir = ecowalker_io::atomic::directory_of(path);
                if !dir.is_dir() {
                    return Err(ViewerError::Input(format!("no directory {} for {}", dir.display(), path.display())));
                }
                let partial = PartialFile::reserve(path);
                let stream = builder.save(partial.path())?;
                Output { stream: Some(stream), file: Some(partial) }
            }
            Destination::Connect(url) => {
                check_reachable(url)?;
                Output { stream: Some(builder.connect_grpc_opts(url.as_str())?), file: None }
            }
            Destination::Spawn => Output { stream: Some(builder.spawn()?), file: None },
        })
    }

    /// The stream to log to.
    pub fn stream(&self) -> &RecordingStream {
        self.stream.as_ref().expect("open until finished")
    }

    /// Flushes everything; a file is renamed to its name only now.
    pub fn finish(mut self) -> Result<(), ViewerError> {
        let stream = self.stream.take().expect("finished once");
        stream.flush_blocking().map_err(|e| ViewerError::Io(format!("flushing the recording: {e}")))?;
        drop(stream);
        if let Some(partial) = self.file.take() {
            partial.commit().map_err(|e| ViewerError::Io(e.to_string()))?;
        }
        Ok(())
    }
}

impl Drop for Output {
    fn drop(&mut self) {
        // The stream closes its file before the unfinished file is removed.
        drop(self.stream.take());
        drop(self.file.take());
    }
}

/// The gRPC sink connects lazily and never reports a dead address: check it first.
fn check_reachable(url: &str) -> Result<(), ViewerError> {
    let unreachable = |why: String| ViewerError::Unreachable { url: url.to_string(), why };
    let rest = url.split_once("://").map_or(url, |(_, r)| r);
    let authority = rest.split('/').next().unwrap_or_default();
    let addrs: Vec<_> = authority.to_socket_addrs().map_err(|e| unreachable(e.to_string()))?.collect();
    let addr = addrs.first().ok_or_else(|| unreachable("no address".into()))?;
    TcpStream::connect_timeout(addr, Duration::from_secs(2)).map_err(|e| unreachable(e.to_string()))?;
    Ok(())
}
