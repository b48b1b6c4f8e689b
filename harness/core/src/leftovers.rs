//! Temporary directories that outlive the process that made them.
//!
//! An FMU is unzipped into a temporary directory that its `Fmu` removes when dropped. A process
//! that ends without dropping it (SIGKILL, the immediate exit on a user's second Ctrl-C, a
//! crashed FMU) leaves it behind, and a campaign or a test suite run every day would fill the
//! disk. So each such directory carries the pid of its owner in its name (`<prefix><pid>-…`),
//! and the first directory a process makes with a prefix removes that prefix's directories whose
//! owner no longer runs. A directory of a live process, or of another user, is never touched.
//! Pids are this pid namespace's: two containers that share one `/tmp` but not their pids are
//! not a setup this supports.

use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// A fresh directory `<temp dir>/<prefix><pid>-…`, removed when the handle is dropped; the
/// first one with a prefix removes what dead processes left under it ([`remove_dead_once`]).
pub fn tempdir(prefix: &str) -> std::io::Result<tempfile::TempDir> {
    let root = std::env::temp_dir();
    remove_dead_once(&root, prefix);
    tempfile::Builder::new()
        .prefix(&format!("{prefix}{}-", std::process::id()))
        .tempdir_in(&root)
}

/// [`remove_dead`], once per process for each `root` and `prefix`.
pub fn remove_dead_once(root: &Path, prefix: &str) {
    static SWEPT: Mutex<Vec<(PathBuf, String)>> = Mutex::new(Vec::new());
    let mut swept = SWEPT.lock().unwrap_or_else(|e| e.into_inner());
    if !swept.iter().any(|(r, p)| r == root && p == prefix) {
        remove_dead(root, prefix);
        swept.push((root.to_path_buf(), prefix.to_string()));
    }
}

/// Remove every entry `root/<prefix><pid>…` (the pid followed by `-` or the end of the name)
/// whose process is gone (`/proc/<pid>` does not exist) and which belongs to this user. Best
/// effort: what cannot be read or removed costs only disk, never the run.
pub fn remove_dead(root: &Path, prefix: &str) {
    let Ok(entries) = std::fs::read_dir(root) else {
        return;
    };
    let me = std::process::id();
    // SAFETY: geteuid has no preconditions and cannot fail.
    let uid = unsafe { libc::geteuid() };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(|n| owner(n, prefix)) else {
            continue;
        };
        let ours = entry.metadata().is_ok_and(|m| m.uid() == uid);
        if ours && pid != me && !Path::new("/proc").join(pid.to_string()).exists() {
            let _ = std::fs::remove_dir_all(entry.path());
        }
    }
}

/// The owner pid in `name`, if `name` is `<prefix><pid>` or `<prefix><pid>-…`.
fn owner(name: &str, prefix: &str) -> Option<u32> {
    let rest = name.strip_prefix(prefix)?;
    let digits = rest.split('-').next()?;
    digits.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_owner_is_read_from_the_name_and_only_with_the_prefix() {
        assert_eq!(owner("auv-cosim-fmu-123-AbC", "auv-cosim-fmu-"), Some(123));
        assert_eq!(owner("harness-77", "harness-"), Some(77));
        assert_eq!(owner("auv-cosim-fmu-AbCdEf", "auv-cosim-fmu-"), None);
        assert_eq!(owner("other-123", "harness-"), None);
    }

    #[test]
    fn directories_of_dead_processes_go_and_live_ones_stay() {
        let root = tempfile::tempdir().unwrap();
        // A pid above the kernel's limit (pid_max is at most 2^22) never runs.
        let dead = root.path().join("x-4294967-a");
        let live = root.path().join(format!("x-{}-b", std::process::id()));
        let parent = root
            .path()
            .join(format!("x-{}-c", std::os::unix::process::parent_id()));
        let other = root.path().join("y-4294967-d");
        for d in [&dead, &live, &parent, &other] {
            std::fs::create_dir(d).unwrap();
            std::fs::write(d.join("f"), b"1").unwrap();
        }
        remove_dead(root.path(), "x-");
        assert!(!dead.exists());
        assert!(live.exists() && parent.exists() && other.exists());
    }
}
