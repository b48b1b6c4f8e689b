//! The layer's serialized FMU state, as far as a hostile caller needs it to
//! forge states that pass the checksum: the machine state byte (to reach
//! the error and step-failed states in every FMU) and the stored values.
//!
//! Frame: magic `AUVFMI2S`, version u32, GUID (u64 length + bytes), payload
//! (u64 length + bytes), FNV-1a 64 checksum of all before it. The payload
//! opens with the machine state, the clock, the flags and the values.

use auv_numerics::hash::{fnv1a, FNV_OFFSET};

/// Machine state codes the layer writes.
pub const INSTANTIATED: u8 = 1;
pub const INITIALIZATION_MODE: u8 = 2;
pub const STEP_COMPLETE: u8 = 4;
pub const STEP_FAILED: u8 = 8;
pub const TERMINATED: u8 = 16;
pub const ERROR: u8 = 32;
pub const FATAL: u8 = 64;
/// Model Exchange's Event Mode and Continuous-Time Mode.
pub const EVENT_MODE: u8 = 128;
pub const CONTINUOUS_TIME_MODE: u8 = 3;

fn u64_at(b: &[u8], at: usize) -> Option<u64> {
    Some(u64::from_le_bytes(b.get(at..at + 8)?.try_into().ok()?))
}

/// Offset of the payload's first byte.
fn payload(b: &[u8]) -> Option<usize> {
    let guid_len = usize::try_from(u64_at(b, 12)?).ok()?;
    20usize.checked_add(guid_len)?.checked_add(8)
}

/// Recompute the checksum after a change.
pub fn reseal(b: &mut [u8]) {
    if b.len() < 8 {
        return;
    }
    let end = b.len() - 8;
    let sum = fnv1a(&b[..end], FNV_OFFSET);
    b[end..].copy_from_slice(&sum.to_le_bytes());
}

/// The machine state recorded in `b`.
pub fn machine(b: &[u8]) -> Option<u8> {
    b.get(payload(b)?).copied()
}

/// `b` with another machine state, checksum recomputed.
pub fn with_machine(b: &[u8], m: u8) -> Option<Vec<u8>> {
    let at = payload(b)?;
    let mut out = b.to_vec();
    *out.get_mut(at)? = m;
    reseal(&mut out);
    Some(out)
}

/// Each stored value in value-reference order: its type tag (0 Real,
/// 1 Integer, 2 Boolean, 3 String) and the offset of its data; then the
/// offset of the model's state version (u32) that follows them.
pub fn values(b: &[u8]) -> (Vec<(u8, usize)>, Option<usize>) {
    let mut found = Vec::new();
    let Some(start) = payload(b) else {
        return (found, None);
    };
    // machine, clock (3 x 8), stop flag and time, last time, two flags, count.
    let mut at = start + 1 + 24 + 1 + 8 + 8 + 2;
    let Some(n) = b
        .get(at..at + 4)
        .map(|x| u32::from_le_bytes(x.try_into().unwrap()))
    else {
        return (found, None);
    };
    at += 4;
    for _ in 0..n {
        let Some(&tag) = b.get(at) else {
            return (found, None);
        };
        found.push((tag, at + 1));
        at += match tag {
            0 => 9,
            1 => 5,
            2 => 2,
            3 => match u64_at(b, at + 1) {
                Some(len) => 9 + len as usize,
                None => return (found, None),
            },
            _ => return (found, None),
        };
    }
    (found, (at + 4 <= b.len()).then_some(at))
}

/// Offsets of the stored Real values (their 8 bytes) in `b`.
pub fn real_offsets(b: &[u8]) -> Vec<usize> {
    values(b)
        .0
        .into_iter()
        .filter(|(tag, _)| *tag == 0)
        .map(|(_, at)| at)
        .collect()
}

/// `b` with the 4 or 8 bytes at `at` replaced, checksum recomputed.
pub fn patched(b: &[u8], at: usize, bytes: &[u8]) -> Vec<u8> {
    let mut out = b.to_vec();
    out[at..at + bytes.len()].copy_from_slice(bytes);
    reseal(&mut out);
    out
}
