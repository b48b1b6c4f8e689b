//! Where a recording goes: an `.rrd` file, a live Rerun viewer over gRPC, or both, each
//! getting the same messages in the same order (so the viewer shows what the file holds,
//! blueprint included).
//!
//! A viewer is reached before the run starts ([`Viewer::connect`], [`Viewer::spawn`]): one
//! that cannot be reached is an error naming its URL, and nothing has been written yet. A
//! viewer that goes away during the run costs one warning: the messages for it are dropped
//! from then on, and the run and the file go on.

use super::file::RrdFile;
use anyhow::{anyhow, bail, Context, Result};
use rerun::external::re_uri::ProxyUri;
use rerun::log::LogMsg;
use rerun::sink::{GrpcSink, GrpcSinkConnectionState, LogSink, SinkFlushError};
use std::net::{IpAddr, Ipv4Addr, SocketAddr, TcpStream, ToSocketAddrs};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How long a running viewer (`--connect`) may take to accept the connection.
const CONNECT_WITHIN: Duration = Duration::from_secs(5);

/// How long a viewer that we start (`--spawn`) may take to listen: it loads its renderer
/// first, which takes seconds on a loaded machine.
const SPAWN_WITHIN: Duration = Duration::from_secs(60);

/// How long the end of a run waits for the viewer to take what is still queued for it.
const FLUSH_WITHIN: Duration = Duration::from_secs(30);

/// A Rerun viewer (its gRPC message proxy) that the recording streams to.
pub struct Viewer {
    url: String,
    sink: GrpcSink,
    /// The viewer went away (and the warning was given).
    lost: AtomicBool,
}

impl Viewer {
    /// Stream to the viewer at `url` (`rerun+http://HOST:PORT/proxy`); an error naming `url`
    /// when it is no such URL or nothing accepts the connection within a few seconds.
    pub fn connect(url: &str) -> Result<Self> {
        Self::connect_within(url, CONNECT_WITHIN)
    }

    /// Start the `rerun` viewer found on PATH listening on `bind` (its default port; an
    /// already running viewer there is used instead, as Rerun's own `spawn` does), and stream
    /// to it.
    pub fn spawn(bind: &str) -> Result<Self> {
        let ip: IpAddr = bind
            .parse()
            .with_context(|| format!("--bind {bind}: not an IP address"))?;
        let opts = rerun::SpawnOptions {
            extra_args: vec!["--bind".into(), bind.into()],
            ..Default::default()
        };
        let info =
            rerun::spawn(&opts).map_err(|e| anyhow!("cannot start the Rerun viewer: {e}"))?;
        // A viewer on every interface is reached on loopback.
        let host = if ip.is_unspecified() {
            IpAddr::V4(Ipv4Addr::LOCALHOST)
        } else {
            ip
        };
        let addr = SocketAddr::new(host, info.port);
        Self::connect_within(&format!("rerun+http://{addr}/proxy"), SPAWN_WITHIN)
    }

    fn connect_within(url: &str, within: Duration) -> Result<Self> {
        let uri: ProxyUri = url.parse().with_context(|| {
            format!("{url}: not a Rerun viewer URL (rerun+http://HOST:PORT/proxy)")
        })?;
        let host = uri.origin.host.to_string();
        let host = host.trim_start_matches('[').trim_end_matches(']');
        let addrs: Vec<SocketAddr> = (host, uri.origin.port)
            .to_socket_addrs()
            .with_context(|| format!("no Rerun viewer at {url}: cannot resolve {host}"))?
            .collect();
        let deadline = Instant::now() + within;
        // First a plain TCP connection, to fail at once with the system's reason.
        let mut last_error = None;
        let reached = loop {
            match addrs
                .iter()
                .map(|a| TcpStream::connect_timeout(a, Duration::from_secs(1)))
                .find_map(|r| r.map_err(|e| last_error = Some(e)).ok())
            {
                Some(_) => break true,
                None if Instant::now() >= deadline => break false,
                None => std::thread::sleep(Duration::from_millis(100)),
            }
        };
        if !reached {
            let why = last_error.map_or("no address".to_string(), |e| e.to_string());
            bail!("no Rerun viewer at {url}: {why}");
        }
        let sink = GrpcSink::new(uri);
        while !matches!(sink.status(), GrpcSinkConnectionState::Connected) {
            if let GrpcSinkConnectionState::Disconnected(why) = sink.status() {
                bail!("no Rerun viewer at {url}: the connection was refused ({why:?})");
            }
            if Instant::now() >= deadline {
                bail!("no Rerun viewer at {url}: no gRPC connection within {within:?}");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        Ok(Self {
            url: url.to_string(),
            sink,
            lost: AtomicBool::new(false),
        })
    }

    /// The URL streamed to.
    pub fn url(&self) -> &str {
        &self.url
    }

    fn send(&self, msg: LogMsg) {
        if self.lost.load(Ordering::Relaxed) {
            return;
        }
        if let GrpcSinkConnectionState::Disconnected(_) = self.sink.status() {
            self.lose("it went away");
            return;
        }
        self.sink.send(msg);
    }

    /// Wait until the viewer has taken what was sent.
    fn finish(&self) {
        if self.lost.load(Ordering::Relaxed) {
            return;
        }
        if let Err(e) = self.sink.flush_blocking(FLUSH_WITHIN) {
            self.lose(&e.to_string());
        }
    }

    /// The one warning of a viewer that went away.
    fn lose(&self, why: &str) {
        if !self.lost.swap(true, Ordering::Relaxed) {
            crate::cli::say(format_args!(
                "warning: stopped streaming to the Rerun viewer at {}: {why}; the run goes on",
                self.url
            ));
        }
    }
}

/// The destinations of one recording, shared by the stream and the writer thread.
#[derive(Clone)]
pub struct Out {
    file: Option<RrdFile>,
    viewer: Option<Arc<Viewer>>,
}

impl Out {
    pub fn new(file: Option<RrdFile>, viewer: Option<Viewer>) -> Self {
        Self {
            file,
            viewer: viewer.map(Arc::new),
        }
    }

    /// Send `msg` to every destination.
    pub fn append(&self, msg: &LogMsg) {
        if let Some(v) = &self.viewer {
            v.send(msg.clone());
        }
        if let Some(f) = &self.file {
            f.append(msg);
        }
    }

    /// The file's first error so far (a viewer's loss is only warned of).
    pub fn error(&self) -> Option<String> {
        self.file.as_ref().and_then(RrdFile::error)
    }

    /// Let the viewer take what is queued, and write the file's footer.
    pub fn finish(&self) -> Result<(), String> {
        if let Some(v) = &self.viewer {
            v.finish();
        }
        self.file.as_ref().map_or(Ok(()), RrdFile::finish)
    }
}

impl LogSink for Out {
    fn send(&self, msg: LogMsg) {
        self.append(&msg);
    }

    fn flush_blocking(&self, _timeout: Duration) -> Result<(), SinkFlushError> {
        // The viewer gets every message in order as it is sent; only the file buffers.
        match &self.file {
            Some(f) => f.flush().map_err(SinkFlushError::failed),
            None => Ok(()),
        }
    }

    fn defers_finalization_to_shutdown(&self) -> bool {
        true
    }
}
