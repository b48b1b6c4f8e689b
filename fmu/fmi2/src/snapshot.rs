//! FMU state bytes: a versioned, checked format.
//!
//! Layout: magic `AUVFMI2S`, format version (u32), GUID (length-prefixed),
//! payload length (u64), payload, FNV-1a 64 checksum of everything before it.
//! The payload ends with the model's part, led by the model's own
//! [`crate::Model::STATE_VERSION`], so a layout change inside a model is
//! refused even when its interface (and so the GUID) stays the same.
//! Every read is bounds-checked, so a truncated or corrupted buffer is an
//! error, never a read past its end.

use crate::variables::Value;
use auv_numerics::hash::{fnv1a, FNV_OFFSET};

const MAGIC: &[u8; 8] = b"AUVFMI2S";
/// 2: the model's part carries the model's own layout version.
const FORMAT_VERSION: u32 = 2;

/// Little-endian byte writer.
#[derive(Default)]
pub struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    pub fn u8(&mut self, x: u8) {
        self.buf.push(x);
    }
    pub fn u32(&mut self, x: u32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
    /// A fixed-length run of reals (the reader knows the length).
    pub fn f64s(&mut self, xs: &[f64]) {
        for &x in xs {
            self.f64(x);
        }
    }
    pub(crate) fn value(&mut self, v: &Value) {
        match v {
            Value::Real(x) => {
                self.u8(0);
                self.f64(*x);
            }
            Value::Integer(x) => {
                self.u8(1);
                self.u32(*x as u32);
            }
            Value::Boolean(x) => {
                self.u8(2);
                self.u8(*x as u8);
            }
            Value::String(s) => {
                self.u8(3);
                self.bytes(s.as_bytes());
            }
        }
    }
}

/// Bounds-checked reader over a byte slice.
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        Reader { buf, pos: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len());
        let end = end.ok_or_else(|| format!("FMU state is truncated at byte {}", self.pos))?;
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// Fill `out` with what [`Writer::f64s`] wrote: a state vector, so
    /// every value must be finite (a step never leaves a non-finite state).
    pub fn f64s(&mut self, out: &mut [f64]) -> Result<(), String> {
        for x in out {
            let at = self.pos;
            *x = self.f64()?;
            if !x.is_finite() {
                return Err(format!(
                    "FMU state has a non-finite state value at byte {at}"
                ));
            }
        }
        Ok(())
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n =
            usize::try_from(self.u64()?).map_err(|_| "FMU state length overflows".to_string())?;
        self.take(n)
    }
    pub(crate) fn value(&mut self) -> Result<Value, String> {
        Ok(match self.u8()? {
            0 => Value::Real(self.f64()?),
            1 => Value::Integer(self.u32()? as i32),
            2 => Value::Boolean(self.u8()? != 0),
            3 => Value::String(
                String::from_utf8(self.bytes()?.to_vec())
                    .map_err(|_| "FMU state string is not UTF-8".to_string())?,
            ),
            t => return Err(format!("FMU state has an unknown value tag {t}")),
        })
    }
    pub fn finished(&self) -> bool {
        self.pos == self.buf.len()
    }
}

fn checksum(bytes: &[u8]) -> u64 {
    fnv1a(bytes, FNV_OFFSET)
}

/// Frame a payload with header and checksum.
pub(crate) fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut w = Writer::default();
    w.buf.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.bytes(guid.as_bytes());
    w.bytes(payload);
    let sum = checksum(&w.buf);
    w.u64(sum);
    w.buf
}

/// Check the frame and return the payload.
pub(crate) fn open<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    if bytes.len() < MAGIC.len() + 8 || &bytes[..MAGIC.len()] != MAGIC {
        return Err("not an FMU state of this FMU (bad magic)".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if checksum(body) != u64::from_le_bytes(sum.try_into().unwrap()) {
        return Err("FMU state is corrupted (checksum mismatch)".into());
    }
    let mut r = Reader::new(&body[MAGIC.len()..]);
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version} is not {FORMAT_VERSION}"
        ));
    }
    if r.bytes()? != guid.as_bytes() {
        return Err("FMU state was saved by a different FMU (GUID mismatch)".into());
    }
    let payload = r.bytes()?;
    if !r.finished() {
        return Err("FMU state has trailing bytes".into());
    }
    Ok(payload)
}

impl Writer {
    pub(crate) fn into_bytes(self) -> Vec<u8> {
        self.buf
    }
}
