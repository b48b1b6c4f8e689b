//! FNV-1a, 64 bit: the FMU-state checksum, the GUID of a model description and the tag that
//! tells one model's instances from another's are all this hash. It is fast and fixed (no
//! per-process key), and none of them needs resistance to a deliberate collision.

/// The standard FNV-1a 64 offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a 64 of `bytes` from the offset basis `basis` (`FNV_OFFSET` for the standard hash; a
/// second basis gives a second, independent 64 bits of the same bytes).
pub const fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    let mut h = basis;
    let mut i = 0;
    while i < bytes.len() {
        h = (h ^ bytes[i] as u64).wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}
