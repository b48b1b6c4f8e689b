//! Small numerical rules that several crates need and that must agree wherever they are used:
//! an autopilot and the manoeuvre figures wrap an angle the same way, the sea FMU and the sweep
//! draw normals the same way, and the FMU-state checksum, the GUID and the instance tag hash
//! bytes the same way. Each is written here once; the FMU crates and the master depend on this
//! leaf crate (no FMI, no I/O).

pub mod angle;
pub mod hash;
pub mod random;
