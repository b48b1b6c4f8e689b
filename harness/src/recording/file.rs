//! The `.rrd` file itself: each message encoded on the thread that sends it (LZ4-compressed)
//! and written straight to the file.
//!
//! Rerun's own `FileSink` hands every message to a thread of its own and encodes it there; for
//! a recording of plain `f64` series that thread was 28 % of the CPU of a whole `dive_mfc` run
//! with both outputs (`perf record -F 4000 -g`). This sink encodes on the recording's writer
//! thread, beside the simulation, without the extra thread. LZ4 pays for itself: a 200 s
//! `dive_mfc` is 9.7 MB instead of 16.9 MB uncompressed, and fewer bytes are written.

use anyhow::{Context, Result};
use rerun::external::re_log_encoding::{CrateVersion, Encoder, EncodingOptions};
use rerun::log::LogMsg;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// Small messages (static data, the blueprint) are collected up to this size before a write;
/// a chunk of series data is larger and goes to the file directly.
const BUFFER: usize = 64 << 10;

/// The file's encoder, shared by the sink and whoever writes chunks directly, and the first
/// error it met (later messages are dropped; the error is reported at the next flush).
#[derive(Clone)]
pub struct RrdFile(Arc<Mutex<State>>);

struct State {
    encoder: Option<Encoder<BufWriter<File>>>,
    error: Option<String>,
}

impl RrdFile {
    /// Create `path` and write the stream header.
    pub fn create(path: &Path) -> Result<Self> {
        let file = File::create(path)
            .with_context(|| format!("cannot create recording {}", path.display()))?;
        let encoder = Encoder::new_eager(
            CrateVersion::LOCAL,
            EncodingOptions::PROTOBUF_COMPRESSED,
            BufWriter::with_capacity(BUFFER, file),
        )
        .with_context(|| format!("cannot write recording {}", path.display()))?;
        Ok(Self(Arc::new(Mutex::new(State {
            encoder: Some(encoder),
            error: None,
        }))))
    }

    /// Encode and write `msg`.
    pub fn append(&self, msg: &LogMsg) {
        let mut s = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if s.error.is_some() {
            return;
        }
        if let Some(e) = s.encoder.as_mut().and_then(|enc| enc.append(msg).err()) {
            s.error = Some(e.to_string());
        }
    }

    /// The first error so far.
    pub fn error(&self) -> Option<String> {
        self.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .error
            .clone()
    }

    /// Write what is buffered; the first error so far.
    pub fn flush(&self) -> Result<(), String> {
        let mut s = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(e) = s
            .encoder
            .as_mut()
            .and_then(|enc| enc.flush_blocking().err())
        {
            s.error.get_or_insert(e.to_string());
        }
        s.error.clone().map_or(Ok(()), Err)
    }

    /// Write the footer and close the file.
    pub fn finish(&self) -> Result<(), String> {
        let mut s = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(mut enc) = s.encoder.take() {
            let r = enc
                .finish()
                .and_then(|()| enc.flush_blocking())
                .map_err(|e| e.to_string());
            if let Err(e) = r {
                s.error.get_or_insert(e);
            }
        }
        s.error.clone().map_or(Ok(()), Err)
    }
}
