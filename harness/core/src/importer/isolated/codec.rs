//! The bytes the master and its FMU host exchange: one frame per request and per answer, a
//! little-endian `u32` length and then the body. Numbers cross as their bits (`f64::to_bits`),
//! so what the host's FMU computed reaches the master unchanged, NaN payloads included.

use super::super::{Failure, FmiError, Status, StepOutcome};
use crate::model_description::Wire;
use fmi2_schema::InvalidStatus;
use std::io;
use std::sync::Mutex;

/// Every [`Wire`], indexed by its code on the pipe.
const WIRES: [Wire; 14] = [
    Wire::Float64,
    Wire::Float32,
    Wire::Int8,
    Wire::UInt8,
    Wire::Int16,
    Wire::UInt16,
    Wire::Int32,
    Wire::UInt32,
    Wire::Int64,
    Wire::UInt64,
    Wire::Boolean,
    Wire::String,
    Wire::Binary,
    Wire::Clock,
];

/// A frame being written: the length is filled in by [`Frame::finish`].
pub(super) struct Frame(pub Vec<u8>);

impl Frame {
    /// A frame in `buf` (cleared; its allocation is reused) whose body starts with `tag`.
    pub fn new(mut buf: Vec<u8>, tag: u8) -> Self {
        buf.clear();
        buf.extend_from_slice(&[0; 4]);
        buf.push(tag);
        Self(buf)
    }
    pub fn u8(&mut self, x: u8) -> &mut Self {
        self.0.push(x);
        self
    }
    pub fn u32(&mut self, x: u32) -> &mut Self {
        self.0.extend_from_slice(&x.to_le_bytes());
        self
    }
    pub fn f64(&mut self, x: f64) -> &mut Self {
        self.0.extend_from_slice(&x.to_bits().to_le_bytes());
        self
    }
    pub fn opt_f64(&mut self, x: Option<f64>) -> &mut Self {
        match x {
            Some(x) => self.u8(1).f64(x),
            None => self.u8(0),
        }
    }
    pub fn f64s(&mut self, xs: &[f64]) -> &mut Self {
        self.u32(len32(xs.len()));
        xs.iter().for_each(|&x| {
            self.f64(x);
        });
        self
    }
    pub fn u32s(&mut self, xs: &[u32]) -> &mut Self {
        self.u32(len32(xs.len()));
        xs.iter().for_each(|&x| {
            self.u32(x);
        });
        self
    }
    pub fn bytes(&mut self, b: &[u8]) -> &mut Self {
        self.u32(len32(b.len()));
        self.0.extend_from_slice(b);
        self
    }
    pub fn str(&mut self, s: &str) -> &mut Self {
        self.bytes(s.as_bytes())
    }
    pub fn opt_str(&mut self, s: Option<&str>) -> &mut Self {
        match s {
            Some(s) => self.u8(1).str(s),
            None => self.u8(0),
        }
    }
    pub fn wire(&mut self, w: Wire) -> &mut Self {
        self.u8(w as u8)
    }
    /// The bytes to send: the length written in front of the body.
    pub fn finish(&mut self) -> &[u8] {
        let body = len32(self.0.len() - 4);
        self.0[..4].copy_from_slice(&body.to_le_bytes());
        &self.0
    }
}

/// Lengths cross as `u32`: no FMI call moves 4 GiB.
fn len32(n: usize) -> u32 {
    u32::try_from(n).expect("a value array of more than 4 GiB")
}

/// A received body, read front to back.
pub(super) struct Body<'a> {
    b: &'a [u8],
}

fn truncated() -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, "a truncated or garbled frame")
}

impl<'a> Body<'a> {
    pub fn new(b: &'a [u8]) -> Self {
        Self { b }
    }
    fn take(&mut self, n: usize) -> io::Result<&'a [u8]> {
        if self.b.len() < n {
            return Err(truncated());
        }
        let (head, tail) = self.b.split_at(n);
        self.b = tail;
        Ok(head)
    }
    pub fn u8(&mut self) -> io::Result<u8> {
        Ok(self.take(1)?[0])
    }
    pub fn u32(&mut self) -> io::Result<u32> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn f64(&mut self) -> io::Result<f64> {
        let bits = u64::from_le_bytes(self.take(8)?.try_into().unwrap());
        Ok(f64::from_bits(bits))
    }
    pub fn opt_f64(&mut self) -> io::Result<Option<f64>> {
        Ok(match self.u8()? {
            0 => None,
            _ => Some(self.f64()?),
        })
    }
    pub fn f64s(&mut self) -> io::Result<Vec<f64>> {
        let n = self.u32()? as usize;
        (0..n).map(|_| self.f64()).collect()
    }
    /// An array of exactly `out.len()` numbers into `out`.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> io::Result<()> {
        if self.u32()? as usize != out.len() {
            return Err(truncated());
        }
        out.iter_mut().try_for_each(|o| {
            *o = self.f64()?;
            Ok(())
        })
    }
    pub fn u32s(&mut self) -> io::Result<Vec<u32>> {
        let n = self.u32()? as usize;
        (0..n).map(|_| self.u32()).collect()
    }
    pub fn bytes(&mut self) -> io::Result<&'a [u8]> {
        let n = self.u32()? as usize;
        self.take(n)
    }
    pub fn str(&mut self) -> io::Result<String> {
        String::from_utf8(self.bytes()?.to_vec()).map_err(|_| truncated())
    }
    pub fn opt_str(&mut self) -> io::Result<Option<String>> {
        Ok(match self.u8()? {
            0 => None,
            _ => Some(self.str()?),
        })
    }
    pub fn wire(&mut self) -> io::Result<Wire> {
        WIRES
            .get(self.u8()? as usize)
            .copied()
            .ok_or_else(truncated)
    }
}

/// The first byte of an answer.
pub(super) const OK: u8 = 0;
pub(super) const ERR: u8 = 1;

/// A step's outcome after [`OK`].
pub(super) fn put_outcome(f: &mut Frame, o: &StepOutcome) {
    match o {
        StepOutcome::Completed => f.u8(0),
        StepOutcome::Terminated { time, message } => f.u8(1).f64(*time).opt_str(message.as_deref()),
    };
}

pub(super) fn outcome(b: &mut Body) -> io::Result<StepOutcome> {
    Ok(match b.u8()? {
        0 => StepOutcome::Completed,
        _ => StepOutcome::Terminated {
            time: b.f64()?,
            message: b.opt_str()?,
        },
    })
}

/// An [`FmiError`] after [`ERR`]. Only the failures an FMU in the host can cause cross: the
/// host's own death is seen by the master, never sent.
pub(super) fn put_error(f: &mut Frame, e: &FmiError) {
    f.str(&e.instance).str(e.call);
    match &e.failure {
        Failure::Returned(s) => f.u8(0).u32(*s as u32),
        Failure::Invalid(InvalidStatus(x)) => f.u8(1).u32(*x as u32),
        Failure::Null => f.u8(2),
        Failure::Missing => f.u8(3),
        Failure::NotCalled(why) => f.u8(4).str(why),
        Failure::BadValue(what) => f.u8(5).str(what),
        Failure::Died(how) => f.u8(6).str(how),
        Failure::TimedOut(limit) => f.u8(7).f64(limit.as_secs_f64()),
    };
    f.opt_str(e.message.as_deref());
}

pub(super) fn error(b: &mut Body) -> io::Result<FmiError> {
    let instance = b.str()?;
    let call = intern(b.str()?);
    let failure = match b.u8()? {
        0 => Failure::Returned(Status::from_raw(b.u32()? as i32).map_err(|_| truncated())?),
        1 => Failure::Invalid(InvalidStatus(b.u32()? as i32)),
        2 => Failure::Null,
        3 => Failure::Missing,
        4 => Failure::NotCalled(intern(b.str()?)),
        5 => Failure::BadValue(b.str()?),
        6 => Failure::Died(b.str()?),
        7 => Failure::TimedOut(std::time::Duration::from_secs_f64(b.f64()?)),
        _ => return Err(truncated()),
    };
    Ok(FmiError {
        instance,
        call,
        failure,
        message: b.opt_str()?,
    })
}

/// `s` as a `&'static str`, as [`FmiError`] names calls: each distinct text is leaked once
/// (they are the few FMI function names and reasons an importer uses).
pub(super) fn intern(s: String) -> &'static str {
    static SEEN: Mutex<Vec<&'static str>> = Mutex::new(Vec::new());
    let mut seen = SEEN.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(&known) = seen.iter().find(|&&k| k == s) {
        return known;
    }
    let leaked: &'static str = Box::leak(s.into_boxed_str());
    seen.push(leaked);
    leaked
}
