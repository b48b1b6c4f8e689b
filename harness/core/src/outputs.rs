//! The files a run writes, checked before anything is written.
//!
//! A run must never destroy its own inputs or write two outputs into one file: every output
//! path is compared with the scenario, each FMU it references and the other outputs, as
//! canonical paths (an output that does not exist yet by its canonical parent directory and
//! file name). Then every output is checked writable without touching an existing file, so a
//! bad `--csv` does not leave an empty `.rrd` behind; should creating one still fail,
//! [`Created`] removes the files this run created.
//!
//! [`guard`] is the one check every front end (the CLI's `run` and `sweep`, the Python
//! package's `run`) applies before it writes anything, so that none of them can lose a file
//! the others protect.

use crate::package;
use crate::scenario::Scenario;
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// A file the run reads (scenario, FMU) or writes (`--rrd`, `--csv`), with the option or role
/// that named it, for the messages.
#[derive(Debug, Clone)]
pub struct Named<'a> {
    pub role: String,
    pub path: &'a Path,
}

impl<'a> Named<'a> {
    pub fn new(role: impl Into<String>, path: &'a Path) -> Self {
        Named {
            role: role.into(),
            path,
        }
    }
}

/// The role and the path, as messages name the file: `--csv out/run.csv`.
impl std::fmt::Display for Named<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.role, self.path.display())
    }
}

/// The files a scenario reads: the scenario and each FMU it names (project FMUs by the archive
/// path `package` writes).
pub fn scenario_inputs(sc: &Scenario) -> Vec<(String, PathBuf)> {
    let mut inputs = vec![("scenario".to_string(), sc.path.clone())];
    for (name, spec) in &sc.instances {
        let archive = |id: &str| Ok(package::fmu_dir().join(format!("{id}.fmu")));
        let path = sc.archive(spec, &archive).unwrap_or_else(PathBuf::from);
        inputs.push((format!("FMU of instance '{}'", name.get_ref()), path));
    }
    inputs
}

/// Before a run of `sc` writes `outputs` (each the option or argument that names it, and its
/// path if given): no output is the scenario, an FMU it runs or another output, and every
/// output can be written. Nothing is written or changed by the check.
pub fn guard(sc: &Scenario, outputs: &[(&str, Option<&Path>)]) -> Result<()> {
    let inputs = scenario_inputs(sc);
    let inputs: Vec<Named> = inputs
        .iter()
        .map(|(role, p)| Named::new(role.clone(), p))
        .collect();
    let outputs: Vec<Named> = outputs
        .iter()
        .filter_map(|&(role, p)| p.map(|p| Named::new(role, p)))
        .collect();
    check_distinct(&inputs, &outputs)?;
    outputs.iter().try_for_each(check_writable)
}

/// The canonical path of `p`, also when `p` does not exist yet (its parent must).
pub fn identity(p: &Path) -> Result<PathBuf> {
    if let Ok(c) = p.canonicalize() {
        return Ok(c);
    }
    let name = p
        .file_name()
        .with_context(|| format!("{}: not a file name", p.display()))?;
    let parent = directory_of(p);
    let dir = parent.canonicalize().with_context(|| {
        format!(
            "cannot write {}: directory {} does not exist",
            p.display(),
            parent.display()
        )
    })?;
    Ok(dir.join(name))
}

/// An output that is an input or another output: a mistake in the arguments, where any other
/// error of [`guard`] is one of the file system (a Python caller gets ValueError for this one,
/// OSError for those).
#[derive(Debug)]
pub struct Clash(pub String);

impl std::fmt::Display for Clash {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Clash {}

/// Refuse an output that is an input or another output. Inputs that do not exist are skipped
/// (the run reports them itself).
pub fn check_distinct(inputs: &[Named], outputs: &[Named]) -> Result<()> {
    let inputs: Vec<(&Named, PathBuf)> = inputs
        .iter()
        .filter_map(|i| i.path.canonicalize().ok().map(|c| (i, c)))
        .collect();
    let mut seen: Vec<(&Named, PathBuf)> = Vec::new();
    for o in outputs {
        let id = identity(o.path)?;
        if let Some((i, _)) = inputs.iter().find(|(_, c)| *c == id) {
            let why = format!("{o} is the {i}: refusing to overwrite an input");
            return Err(Clash(why).into());
        }
        if let Some((other, _)) = seen.iter().find(|(_, c)| *c == id) {
            let why = format!("{other} and {o} are the same file: give two different paths");
            return Err(Clash(why).into());
        }
        seen.push((o, id));
    }
    Ok(())
}

/// Can `p` be written? Checked without changing an existing file (opened for writing, not
/// truncated); a new file is created and removed again.
pub fn check_writable(o: &Named) -> Result<()> {
    let p = o.path;
    let cannot = || format!("cannot write {o}");
    if p.is_dir() {
        bail!("{}: it is a directory", cannot());
    }
    if p.exists() {
        std::fs::OpenOptions::new()
            .write(true)
            .open(p)
            .with_context(cannot)?;
    } else {
        identity(p)?;
        std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(p)
            .with_context(cannot)?;
        std::fs::remove_file(p).with_context(cannot)?;
    }
    Ok(())
}

/// Output files created so far by this run; dropped without [`Created::keep`] it removes them
/// (a run that could not start leaves nothing behind).
#[derive(Default)]
pub struct Created {
    paths: Vec<PathBuf>,
}

impl Created {
    /// Note `p` as about to be created by us (only if it does not exist yet).
    pub fn note(&mut self, p: &Path) {
        if !p.exists() {
            self.paths.push(p.to_path_buf());
        }
    }

    /// The run started: the files stay whatever happens next.
    pub fn keep(mut self) {
        self.paths.clear();
    }
}

impl Drop for Created {
    fn drop(&mut self) {
        for p in &self.paths {
            let _ = std::fs::remove_file(p);
        }
    }
}

/// A new file in `path`'s directory that takes `path`'s place in one rename when it is
/// persisted (`NamedTempFile::persist`), and is removed if it is dropped first (an error on the
/// way): a concurrent reader of `path` sees the old file or the new one, never half of one.
/// Unique per call, so processes and threads may write the same path at once. Mode 0644, as
/// `File::create` gives under the usual umask.
pub fn staged(path: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    use std::os::unix::fs::PermissionsExt;
    tempfile::Builder::new()
        .prefix(".part-")
        .permissions(std::fs::Permissions::from_mode(0o644))
        .tempfile_in(directory_of(path))
}

/// The directory `p` is in: its parent, or `.` for a bare file name.
fn directory_of(p: &Path) -> &Path {
    match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_output_that_is_an_input_or_the_other_output_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let scenario = dir.path().join("s.toml");
        std::fs::write(&scenario, "x").unwrap();
        let inputs = [Named::new("scenario", &scenario)];
        let same = dir.path().join("sub/../s.toml");
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        let e = check_distinct(&inputs, &[Named::new("--csv", &same)]).unwrap_err();
        assert!(e.to_string().contains("is the scenario"), "{e}");
        let out = dir.path().join("new.rrd");
        let twice = dir.path().join("sub/../new.rrd");
        let e = check_distinct(
            &inputs,
            &[Named::new("--rrd", &out), Named::new("--csv", &twice)],
        )
        .unwrap_err();
        assert!(e.to_string().contains("are the same file"), "{e}");
        check_distinct(&inputs, &[Named::new("--rrd", &out)]).unwrap();
        assert!(!out.exists());
    }

    #[test]
    fn writability_is_checked_without_touching_files() {
        let dir = tempfile::tempdir().unwrap();
        let existing = dir.path().join("old.csv");
        std::fs::write(&existing, "keep me").unwrap();
        check_writable(&Named::new("--csv", &existing)).unwrap();
        assert_eq!(std::fs::read_to_string(&existing).unwrap(), "keep me");
        let fresh = dir.path().join("new.csv");
        check_writable(&Named::new("--csv", &fresh)).unwrap();
        assert!(!fresh.exists());
        let missing = dir.path().join("no/such/dir/x.csv");
        let e = check_writable(&Named::new("--csv", &missing)).unwrap_err();
        assert!(format!("{e:#}").contains("does not exist"), "{e:#}");
        let e = check_writable(&Named::new("--csv", dir.path())).unwrap_err();
        assert!(e.to_string().contains("directory"), "{e}");
    }
}
