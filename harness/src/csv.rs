//! CSV output: `time,<instance>.<variable>,...,<probe>...`, one row per base step.
//!
//! Numbers are written with Rust's shortest round-trip formatting (`{}` for ordinary
//! magnitudes, `{:e}` for very large or small ones), so reading the file back gives the exact
//! f64 values: that is what lets a test compare us with fmpy to 1e-12.

use crate::master::{Layout, Row, Sink};
use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes rows as they come; flushed on finish (also after a failed run).
pub struct CsvWriter {
    out: Option<std::io::BufWriter<std::fs::File>>,
    path: PathBuf,
    line: String,
}

/// Shortest representation that parses back to the same f64.
pub fn fmt_f64(x: f64, out: &mut String) {
    use std::fmt::Write;
    let a = x.abs();
    if x == 0.0 || (1e-5..1e16).contains(&a) || !x.is_finite() {
        let _ = write!(out, "{x}");
    } else {
        let _ = write!(out, "{x:e}");
    }
}

/// A header field, quoted as RFC 4180 says when it holds a comma or a quote
/// (StateSpace's `A[1,2]`, say).
pub(crate) fn field(name: &str) -> std::borrow::Cow<'_, str> {
    if name.contains([',', '"']) {
        format!("\"{}\"", name.replace('"', "\"\"")).into()
    } else {
        name.into()
    }
}

impl CsvWriter {
    /// Create `path` and write the header.
    pub fn create(path: &Path, layout: &Layout) -> Result<Self> {
        let f = std::fs::File::create(path)
            .with_context(|| format!("cannot create CSV file {}", path.display()))?;
        let mut out = std::io::BufWriter::new(f);
        let mut header = String::from("time");
        for c in 0..layout.channels.len() {
            header.push(',');
            header.push_str(&field(&layout.channel_name(c)));
        }
        for p in &layout.probes {
            header.push(',');
            header.push_str(&field(p));
        }
        writeln!(out, "{header}")?;
        Ok(Self {
            out: Some(out),
            path: path.to_path_buf(),
            line: String::new(),
        })
    }
}

impl Sink for CsvWriter {
    fn row(&mut self, row: &Row) -> Result<()> {
        let Some(out) = self.out.as_mut() else {
            return Ok(());
        };
        self.line.clear();
        fmt_f64(row.time, &mut self.line);
        for &v in row.values {
            self.line.push(',');
            fmt_f64(v, &mut self.line);
        }
        self.line.push('\n');
        out.write_all(self.line.as_bytes())
            .with_context(|| format!("writing {}", self.path.display()))
    }

    fn finish(&mut self) -> Result<()> {
        if let Some(mut out) = self.out.take() {
            out.flush()
                .with_context(|| format!("writing {}", self.path.display()))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn round_trips() {
        for x in [0.1, 1.885, -3.0e-7, 1e300, 0.030000000000000002, 123456.789] {
            let mut s = String::new();
            super::fmt_f64(x, &mut s);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
        }
    }

    #[test]
    fn names_with_commas_or_quotes_are_quoted() {
        use super::field;
        assert_eq!(field("plant.z"), "plant.z");
        assert_eq!(field("ss.A[1,2]"), "\"ss.A[1,2]\"");
        assert_eq!(field("a\"b"), "\"a\"\"b\"");
    }
}
