//! CSV output: `time,<instance>.<variable>,...,<probe>...`, one row per base step.
//!
//! Numbers are written with Rust's shortest round-trip formatting (`{}` for ordinary
//! magnitudes, `{:e}` for very large or small ones), so reading the file back gives the exact
//! f64 values: that is what lets a test compare us with fmpy to 1e-12.
//!
//! Formatting is most of a CSV row's cost, so it is done with `zmij` (the same shortest digits
//! as `std`, faster; see [`fmt_f64`] for where they differ) and skipped for a column whose
//! value has not changed since the previous row (held inputs, slow instances): its text is
//! copied instead. And it is done on a thread of its own (`csv-writer`, see [`crate::blocks`]),
//! so on a machine with a second core the file is written while the simulation goes on.

use crate::blocks::{Block, BlockWriter};
use crate::master::{Layout, Row, Sink};
use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// Writes rows as they come (on its thread); flushed on finish (also after a failed run).
pub struct CsvWriter {
    /// The writer thread (`None` once finished).
    writer: Option<BlockWriter<()>>,
}

/// The writer thread's state: the file and what formatting the next row can reuse.
///
/// `text` starts with the previous row's line (already written, `kept` bytes), where value
/// `c` is `text[spans[c].0..spans[c].1]`: a value that has not changed is copied from there,
/// so every value is copied once.
struct Lines {
    out: std::fs::File,
    text: String,
    kept: usize,
    spans: Vec<(usize, usize)>,
    bits: Vec<u64>,
}

impl Lines {
    /// Format `rows` (`width` values each) and write them.
    fn write(&mut self, rows: &Block, width: usize) -> std::io::Result<()> {
        let text = &mut self.text;
        let mut last_line = 0;
        for (r, &t) in rows.times.iter().enumerate() {
            let values = &rows.values[r * width..][..width];
            last_line = text.len();
            fmt_f64(t, text);
            let first = self.spans.len() != width;
            if first {
                self.spans = vec![(0, 0); width];
                self.bits = vec![0; width];
            }
            for ((&v, span), bits) in values.iter().zip(&mut self.spans).zip(&mut self.bits) {
                text.push(',');
                let start = text.len();
                if !first && v.to_bits() == *bits {
                    text.extend_from_within(span.0..span.1);
                } else {
                    fmt_f64(v, text);
                    *bits = v.to_bits();
                }
                *span = (start, text.len());
            }
            text.push('\n');
        }
        self.out.write_all(&text.as_bytes()[self.kept..])?;
        // Keep only the last line, for the next block's unchanged values.
        text.drain(..last_line);
        self.kept = text.len();
        for span in &mut self.spans {
            *span = (span.0 - last_line, span.1 - last_line);
        }
        Ok(())
    }
}

/// Shortest representation that parses back to the same f64: the text of `{}` for `x` = 0,
/// 1e-5 <= |x| < 1e16 and non-finite `x`, of `{:e}` otherwise (`1e-7`, `1.5e300`, `5e-324`).
///
/// zmij prints that text, with three exceptions. It writes an
/// integral value with a trailing `.0` (`1.0`, `-0.0`, `1500.0`), which `{}` leaves off, and a
/// positive exponent with its sign (`1e+16`), which `{:e}` leaves off. And when `x` lies
/// exactly halfway between the two closest shortest candidates (`-2159627884865486.25`
/// between `…486.2` and `…486.3`), it takes the even digit and `std` may not: such values
/// (few, and never a state of a dive, whose exact expansions are long) are left to `std`.
pub fn fmt_f64(x: f64, out: &mut String) {
    let mut buf = zmij::Buffer::new();
    let s = buf.format(x);
    if midpoint_place(x).is_some_and(|k| last_digit_exponent(s) == k) {
        use std::fmt::Write;
        let _ = if (1e-5..1e16).contains(&x.abs()) {
            write!(out, "{x}")
        } else {
            write!(out, "{x:e}")
        };
        return;
    }
    // Only |x| >= 1e16 has a positive exponent: the common case searches nothing.
    match (x.abs() >= 1e16).then(|| s.split_once("e+")).flatten() {
        Some((mantissa, exp)) => {
            out.push_str(mantissa);
            out.push('e');
            out.push_str(exp);
        }
        None => out.push_str(s.strip_suffix(".0").unwrap_or(s)),
    }
}

/// The power of ten of the last significant digit zmij printed (`1500.0`: 2, `0.25`: -2,
/// `1.5e+300`: 299).
fn last_digit_exponent(s: &str) -> i32 {
    let s = s.trim_start_matches('-');
    let (mantissa, exp) = match s.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().unwrap_or(0)),
        None => (s, 0),
    };
    match mantissa.split_once('.') {
        Some((int, "0")) => exp + (int.len() - int.trim_end_matches('0').len()) as i32,
        Some((_, frac)) => exp - frac.len() as i32,
        None => exp,
    }
}

/// The one digit place 10^k at which the finite, nonzero `x` is a midpoint (an odd multiple
/// of 10^k / 2), if that place can be the last digit of a representation of at most 17
/// digits; `None` for zero, non-finite and almost every other `x`, without printing it.
/// With `x = m·2^e` (m odd), `2x / 10^k = m·5^-k·2^(e+1-k)` is an odd integer iff
/// `k = e + 1` and, for k > 0, 5^k divides m.
fn midpoint_place(x: f64) -> Option<i32> {
    let bits = x.to_bits() & !(1 << 63);
    let (exp, frac) = ((bits >> 52) as i32, bits & ((1 << 52) - 1));
    if bits == 0 || exp == 0x7FF {
        return None;
    }
    let (m, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | 1 << 52, exp - 1075)
    };
    // 2^p <= x < 2^(p+1), so x has `digits` = floor(p·log10 2) + 1 or one more integer
    // digits (78913 / 2^18 = log10 2 to 6 places), and its last digit of at most 17 lies at
    // 10^(digits - 17) or above.
    let p = e + 63 - m.leading_zeros() as i32;
    let digits = ((p * 78913) >> 18) + 1;
    let tz = m.trailing_zeros() as i32;
    let (m, k) = (m >> tz, e + tz + 1);
    let place_fits = (digits - 17..=digits).contains(&k);
    // 5^23 > 2^53 > m: for k > 22 the quotient is never an integer.
    let divides = k <= 0 || (k <= 22 && m % 5u64.pow(k as u32) == 0);
    (place_fits && divides).then_some(k)
}

/// A header field, quoted as RFC 4180 says when it holds a comma or a quote
/// (StateSpace's `A[1,2]`, say).
pub fn field(name: &str) -> std::borrow::Cow<'_, str> {
    if name.contains([',', '"']) {
        format!("\"{}\"", name.replace('"', "\"\"")).into()
    } else {
        name.into()
    }
}

impl CsvWriter {
    /// Create `path`, write the header and start the writer thread.
    pub fn create(path: &Path, layout: &Layout) -> Result<Self> {
        let mut out = std::fs::File::create(path)
            .with_context(|| format!("cannot create CSV file {}", path.display()))?;
        let mut header = String::from("time");
        for c in 0..layout.channels.len() {
            header.push(',');
            header.push_str(&field(&layout.channel_name(c)));
        }
        for p in &layout.probes {
            header.push(',');
            header.push_str(&field(p));
        }
        header.push('\n');
        out.write_all(header.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
        let width = layout.channels.len() + layout.probes.len();
        let mut lines = Lines {
            out,
            text: String::new(),
            kept: 0,
            spans: Vec::new(),
            bits: Vec::new(),
        };
        let shown = path.display().to_string();
        let writer =
            BlockWriter::spawn("csv-writer", width, layout.instances.len(), move |blocks| {
                blocks
                    .into_iter()
                    .try_for_each(|rows| lines.write(&rows, width))
                    .with_context(|| format!("writing {shown}"))
            })?;
        Ok(Self {
            writer: Some(writer),
        })
    }

    /// Wait until everything handed over is written; the writer's error if it stopped on one.
    fn join(&mut self) -> Result<()> {
        // The thread's errors say "writing <path>" already.
        self.writer.take().map_or(Ok(()), BlockWriter::finish)
    }
}

impl Sink for CsvWriter {
    fn row(&mut self, row: &Row) -> Result<()> {
        // A writer that stopped on an error: that error ends the run.
        if self.writer.as_mut().is_some_and(|w| !w.push(row)) {
            return self.join();
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        self.join()
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::{fmt_f64, CsvWriter};

    /// What `std` writes: the text the CSV must keep, byte for byte.
    fn std_text(x: f64) -> String {
        let a = x.abs();
        if x == 0.0 || (1e-5..1e16).contains(&a) || !x.is_finite() {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    }

    fn text(x: f64) -> String {
        let mut out = String::new();
        fmt_f64(x, &mut out);
        out
    }

    #[test]
    fn round_trips() {
        for x in [0.1, 1.885, -3.0e-7, 1e300, 0.030000000000000002, 123456.789] {
            let s = text(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
        }
    }

    #[test]
    fn the_text_of_std_for_special_and_boundary_values() {
        let mut values = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            2.0,
            10.0,
            1500.0,
            -123456789.0,
            1e-20,
            1e21,
            1e15,
            9999999999999998.0,
            1e16,
            1e-5,
            9.999999999999999e-6,
            0.1,
            0.2 + 0.1,
            1.0 / 3.0,
            f64::MIN_POSITIVE,
            f64::MIN_POSITIVE / 3.0,
            5e-324,
            -5e-324,
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            // Midpoints between two shortest candidates: zmij and std break the tie apart.
            f64::from_bits(0xc31e_b0ae_33b2_9f39), // -2159627884865486.25
            f64::from_bits(0x431e_b0ae_33b2_9f39),
            4503599627370497.5,
            0.5,
            2.5,
        ];
        // Every power of ten and its neighbours, the integers around 2^53.
        for e in -324..=308 {
            let p: f64 = format!("1e{e}").parse().unwrap();
            values.extend([
                p,
                -p,
                f64::from_bits(p.to_bits() + 1),
                f64::from_bits(p.to_bits().saturating_sub(1)),
            ]);
        }
        for k in 0..64 {
            let n = (1u64 << 53) - 32 + k;
            values.extend([n as f64, k as f64, -(k as f64) * 0.25]);
        }
        for x in values {
            assert_eq!(text(x), std_text(x), "bits {:#018x}", x.to_bits());
        }
    }

    #[test]
    fn the_text_of_std_on_random_bits() {
        // xorshift64*: a fixed seed, so a failure repeats; every exponent and sign is drawn,
        // subnormals, NaN payloads and infinities included.
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            state.wrapping_mul(0x2545_F491_4F6C_DD1D)
        };
        for _ in 0..200_000 {
            let bits = next();
            // Half of them with a small exponent range, where the CSV's values live.
            let bits = if bits & 1 == 0 {
                bits
            } else {
                (bits & 0x800F_FFFF_FFFF_FFFF) | ((0x3C0 + (bits >> 52) % 0x80) << 52)
            };
            let x = f64::from_bits(bits);
            assert_eq!(text(x), std_text(x), "bits {bits:#018x}");
        }
    }

    #[test]
    fn repeated_values_are_written_as_when_they_change() {
        use crate::master::{Channel, InstanceInfo, Layout, Row, Sink};
        use crate::model_description::{Causality, VarType};
        let channel = |v: &str| Channel {
            instance: 0,
            variable: v.into(),
            causality: Causality::Output,
            var_type: VarType::Real,
            unit: None,
            description: None,
        };
        let layout = Layout {
            instances: vec![InstanceInfo {
                name: "a".into(),
                decimation: 1,
                model_identifier: "M".into(),
                outputs: vec![],
            }],
            channels: vec![channel("x"), channel("y")],
            probes: vec!["p".into()],
            start_time: 0.0,
            step: 0.5,
            steps: 3,
            output_every: None,
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        let mut w = CsvWriter::create(&path, &layout).unwrap();
        let rows = [
            [1.0, -0.0, 1e-20],
            [1.0, 0.0, 1e-20],
            [1.5, 0.0, f64::NAN],
            [1.5, 2e21, f64::NAN],
        ];
        for (n, values) in rows.iter().enumerate() {
            let row = Row {
                n: n as u64,
                time: n as f64 * 0.5,
                values,
                fresh: &[true],
                timing: None,
            };
            w.row(&row).unwrap();
        }
        w.finish().unwrap();
        let want = "time,a.x,a.y,p\n0,1,-0,1e-20\n0.5,1,0,1e-20\n1,1.5,0,NaN\n1.5,1.5,2e21,NaN\n";
        assert_eq!(std::fs::read_to_string(&path).unwrap(), want);
    }

    #[test]
    fn names_with_commas_or_quotes_are_quoted() {
        use super::field;
        assert_eq!(field("plant.z"), "plant.z");
        assert_eq!(field("ss.A[1,2]"), "\"ss.A[1,2]\"");
        assert_eq!(field("a\"b"), "\"a\"\"b\"");
    }
}
