//! `auv-cosim package`: build the workspace's FMU crates and zip them into `.fmu` archives.
//!
//! An FMU crate is any workspace package with `[package.metadata.fmu] model-identifier = "Id"`
//! (found with `cargo metadata`, so adding an FMU needs no change here). Each is built with
//! `cargo build --release -p <crate>` and packed twice from its one binary, which exports both
//! the `fmi2*` and the `fmi3*` functions: as `<workspace>/target/fmu/<Id>.fmu` (FMI 2.0) with
//! the checked-in `modelDescription/<Id>.xml` and `binaries/linux64/<Id>.so`, and as
//! `target/fmu/fmi3/<Id>.fmu` (FMI 3.0) with `modelDescription/fmi3/<Id>.xml` and
//! `binaries/x86_64-linux/<Id>.so` (the FMU crates generate and test both files); each with a
//! generated `documentation/index.html`. The cargo target
//! directory comes from `cargo metadata` (it honours `CARGO_TARGET_DIR`, which CI points outside
//! the clone), but the archives always go to the workspace's own `target/fmu/`.

use crate::model_description::ModelDescription;
use anyhow::{anyhow, bail, Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::SystemTime;

/// The workspace root, fixed at compile time (harness/core/../..).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("harness/core is two levels below the workspace root")
        .to_path_buf()
}

/// Where `package` writes archives.
pub fn fmu_dir() -> PathBuf {
    workspace_root().join("target").join("fmu")
}

/// One FMU crate of the workspace.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FmuCrate {
    pub package: String,
    pub model_identifier: String,
    /// Directory of the crate's Cargo.toml.
    pub dir: PathBuf,
    /// Directories of its workspace path dependencies (their sources make the FMU stale too).
    pub path_deps: Vec<PathBuf>,
    /// The `.so` cargo builds: `<target>/release/lib<crate_with_underscores>.so`.
    pub library: PathBuf,
}

/// The FMI versions every FMU crate is packaged in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    Fmi2,
    Fmi3,
}

impl FmiVersion {
    pub const ALL: [FmiVersion; 2] = [FmiVersion::Fmi2, FmiVersion::Fmi3];

    /// The folder of this version's archives under `target/fmu` and of its descriptions under
    /// `modelDescription` (the 2.0 ones are at the top).
    fn folder(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "",
            FmiVersion::Fmi3 => "fmi3",
        }
    }

    /// The archive's folder of the Linux x86-64 binary.
    fn binaries(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "linux64",
            FmiVersion::Fmi3 => "x86_64-linux",
        }
    }
}

impl FmuCrate {
    /// `target/fmu/<Id>.fmu`.
    pub fn archive(&self) -> PathBuf {
        self.archive_of(FmiVersion::Fmi2)
    }

    /// `target/fmu/<Id>.fmu` (FMI 2.0) or `target/fmu/fmi3/<Id>.fmu`.
    pub fn archive_of(&self, version: FmiVersion) -> PathBuf {
        fmu_dir()
            .join(version.folder())
            .join(format!("{}.fmu", self.model_identifier))
    }

    /// `modelDescription/<Id>.xml`.
    pub fn model_description(&self) -> PathBuf {
        self.model_description_of(FmiVersion::Fmi2)
    }

    /// `modelDescription/<Id>.xml` (FMI 2.0) or `modelDescription/fmi3/<Id>.xml`.
    pub fn model_description_of(&self, version: FmiVersion) -> PathBuf {
        workspace_root()
            .join("modelDescription")
            .join(version.folder())
            .join(format!("{}.xml", self.model_identifier))
    }

    /// Is an archive missing or older than the library, an XML or any source it is built from?
    pub fn is_stale(&self) -> bool {
        let archives = FmiVersion::ALL.map(|v| mtime(&self.archive_of(v)));
        let Some(archive) = archives.into_iter().min().flatten() else {
            return true;
        };
        let mut newest = FmiVersion::ALL
            .iter()
            .filter_map(|&v| mtime(&self.model_description_of(v)))
            .max()
            .unwrap_or(SystemTime::UNIX_EPOCH);
        if let Some(t) = mtime(&self.library) {
            newest = newest.max(t);
        }
        for d in std::iter::once(&self.dir).chain(&self.path_deps) {
            newest = newest
                .max(newest_in(&d.join("src")))
                .max(mtime(&d.join("Cargo.toml")).unwrap_or(SystemTime::UNIX_EPOCH));
        }
        newest > archive
    }
}

fn mtime(p: &Path) -> Option<SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

fn newest_in(dir: &Path) -> SystemTime {
    let mut t = SystemTime::UNIX_EPOCH;
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            t = t.max(if p.is_dir() {
                newest_in(&p)
            } else {
                mtime(&p).unwrap_or(t)
            });
        }
    }
    t
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

/// The workspace's FMU crates, from `cargo metadata`. It takes 20–30 ms, as long as a 200 s
/// dive, so one process asks once (not once per instance) and keeps the answer: the
/// workspace's members do not change under a running command. Between commands the answer is
/// kept in `target/fmu/crates.json` (see [`crates_of`]).
pub fn fmu_crates() -> Result<Vec<FmuCrate>> {
    static CRATES: Mutex<Option<Vec<FmuCrate>>> = Mutex::new(None);
    let mut known = CRATES.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(crates) = known.as_ref() {
        return Ok(crates.clone());
    }
    let crates = crates_of(&workspace_root(), &cargo(), &fmu_dir().join("crates.json"))?;
    *known = Some(crates.clone());
    Ok(crates)
}

/// What `cargo metadata`'s answer depends on: the manifests of the workspace and its members
/// and the cargo configuration files that may set the target directory (length and
/// modification time of each, `None` when absent), and the environment variables and cargo
/// home that may.
#[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Fingerprint {
    files: Vec<(PathBuf, Option<(u64, u128)>)>,
    env: Vec<(String, Option<String>)>,
}

impl Fingerprint {
    fn of(files: Vec<PathBuf>) -> Self {
        let stat = |p: &Path| {
            let m = std::fs::metadata(p).ok()?;
            let t = m
                .modified()
                .ok()?
                .duration_since(SystemTime::UNIX_EPOCH)
                .ok()?;
            Some((m.len(), t.as_nanos()))
        };
        Fingerprint {
            files: files
                .into_iter()
                .map(|p| {
                    let s = stat(&p);
                    (p, s)
                })
                .collect(),
            env: ["CARGO_TARGET_DIR", "CARGO_BUILD_TARGET_DIR"]
                .iter()
                .map(|k| (k.to_string(), std::env::var(k).ok()))
                .chain([(
                    "cargo home".to_string(),
                    cargo_home().map(|h| h.display().to_string()),
                )])
                .collect(),
        }
    }
}

/// `$CARGO_HOME`, default `~/.cargo`, resolved: rustup sets the variable for the commands it
/// runs, so `cargo run` and a direct call name the same directory two ways.
fn cargo_home() -> Option<PathBuf> {
    std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| Path::new(&h).join(".cargo")))
}

/// Cargo configuration files that apply in `root`: `.cargo/config{,.toml}` in it and its
/// ancestors, and in [`cargo_home`].
fn cargo_configs(root: &Path) -> Vec<PathBuf> {
    let dirs = root
        .ancestors()
        .map(|d| d.join(".cargo"))
        .chain(cargo_home());
    dirs.flat_map(|d| [d.join("config"), d.join("config.toml")])
        .collect()
}

/// The cache file's contents.
#[derive(serde::Serialize, serde::Deserialize)]
struct Cached {
    fingerprint: Fingerprint,
    crates: Vec<FmuCrate>,
}

/// The FMU crates of the workspace at `root`, from `cache` when nothing `cargo metadata`'s
/// answer depends on has changed since it was written, else from `cargo` (and the cache is
/// rewritten).
pub fn crates_of(root: &Path, cargo: &str, cache: &Path) -> Result<Vec<FmuCrate>> {
    if let Ok(text) = std::fs::read(cache) {
        if let Ok(c) = serde_json::from_slice::<Cached>(&text) {
            let files = c.fingerprint.files.iter().map(|(p, _)| p.clone()).collect();
            if Fingerprint::of(files) == c.fingerprint {
                return Ok(c.crates);
            }
        }
    }
    let (crates, manifests) = read_fmu_crates(root, cargo)?;
    let mut files = vec![root.join("Cargo.toml")];
    files.extend(manifests);
    files.extend(cargo_configs(root));
    let fresh = Cached {
        fingerprint: Fingerprint::of(files),
        crates,
    };
    // A cache that cannot be written only costs the next command the cargo call.
    let _ = write_cache(cache, &fresh);
    Ok(fresh.crates)
}

/// Write `cached` to `cache` through a staged file, so a concurrent command reads the old
/// answer or the new one, never half of one.
fn write_cache(cache: &Path, cached: &Cached) -> std::io::Result<()> {
    if let Some(dir) = cache.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let mut file = crate::outputs::staged(cache)?;
    file.write_all(&serde_json::to_vec(cached)?)?;
    file.persist(cache).map_err(|e| e.error)?;
    Ok(())
}

/// `cargo metadata --no-deps --offline` of the workspace at `root` (its `target_directory`
/// honours `CARGO_TARGET_DIR`).
fn workspace_metadata(root: &Path, cargo: &str) -> Result<cargo_metadata::Metadata> {
    cargo_metadata::MetadataCommand::new()
        .cargo_path(cargo)
        .current_dir(root)
        .no_deps()
        .other_options(vec!["--offline".to_string()])
        .exec()
        // cargo_metadata's message already includes its cause's: the cause is said once.
        .map_err(|e| anyhow!("cannot run cargo metadata: {e}"))
}

/// The FMU crates and the manifest of every workspace member, from `cargo metadata`.
fn read_fmu_crates(root: &Path, cargo: &str) -> Result<(Vec<FmuCrate>, Vec<PathBuf>)> {
    let meta = workspace_metadata(root, cargo)?;
    let target = meta.target_directory.into_std_path_buf();
    let packages = &meta.packages;
    let dir_of = |name: &str| -> Option<PathBuf> {
        packages
            .iter()
            .find(|p| p.name.as_str() == name)
            .and_then(|p| p.manifest_path.parent())
            .map(|d| d.as_std_path().to_path_buf())
    };
    let mut crates = Vec::new();
    for p in packages {
        let Some(id) = p.metadata["fmu"]["model-identifier"].as_str() else {
            continue;
        };
        let name = p.name.to_string();
        let path_deps = p
            .dependencies
            .iter()
            .filter(|d| d.path.is_some())
            .filter_map(|d| dir_of(&d.name))
            .collect();
        crates.push(FmuCrate {
            library: target
                .join("release")
                .join(format!("lib{}.so", name.replace('-', "_"))),
            dir: dir_of(&name).unwrap_or_default(),
            package: name,
            model_identifier: id.to_string(),
            path_deps,
        });
    }
    let manifests = packages
        .iter()
        .map(|p| p.manifest_path.clone().into_std_path_buf())
        .collect();
    Ok((crates, manifests))
}

/// Build and package `crates` (all of them in one cargo invocation).
pub fn package(crates: &[FmuCrate]) -> Result<Vec<PathBuf>> {
    if crates.is_empty() {
        return Ok(vec![]);
    }
    let mut cmd = Command::new(cargo());
    cmd.args(["build", "--release"])
        .current_dir(workspace_root());
    for c in crates {
        cmd.args(["-p", &c.package]);
    }
    crate::stderr::say(format_args!(
        "building FMU crates: {}",
        crates
            .iter()
            .map(|c| c.package.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    ));
    let status = cmd.status().context("cannot run cargo build")?;
    if !status.success() {
        bail!("cargo build --release of the FMU crates failed ({status})");
    }
    let mut archives = Vec::new();
    for c in crates {
        for version in FmiVersion::ALL {
            archives.push(write_archive(c, version)?);
        }
    }
    Ok(archives)
}

/// Build the host program of isolated FMUs (`importer::isolated`) and put it beside the
/// archives, `target/fmu/auv-fmu-host`: where the tool and the Python wheel (which ships
/// `target/fmu`) look for it. Replaced by a rename, so a host that runs keeps its file.
pub fn package_host() -> Result<PathBuf> {
    let name = crate::importer::isolated::HOST_NAME;
    let status = Command::new(cargo())
        .args(["build", "--release", "-p", "auv-cosim-core", "--bin", name])
        .current_dir(workspace_root())
        .status()
        .context("cannot run cargo build")?;
    if !status.success() {
        bail!("cargo build --release of {name} failed ({status})");
    }
    let built = workspace_metadata(&workspace_root(), &cargo())?
        .target_directory
        .into_std_path_buf()
        .join("release")
        .join(name);
    let dir = fmu_dir();
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot make {}", dir.display()))?;
    let staged = dir.join(format!(".{name}.partial"));
    let host = dir.join(name);
    std::fs::copy(&built, &staged)
        .and_then(|_| std::fs::rename(&staged, &host))
        .with_context(|| format!("copying {} to {}", built.display(), host.display()))?;
    Ok(host)
}

/// The model identifier the `<CoSimulation>` element of an FMI 3.0 description declares.
fn fmi3_model_identifier(xml: &str) -> Result<String> {
    let doc = fmi3_schema::ModelDescription::read(xml)?;
    doc.co_simulation
        .map(|cs| cs.model_identifier)
        .context("the FMI 3.0 description has no CoSimulation element")
}

/// Zip one built crate into its archive of `version` (staged, then renamed into place).
pub fn write_archive(c: &FmuCrate, version: FmiVersion) -> Result<PathBuf> {
    let xml_path = c.model_description_of(version);
    let xml = std::fs::read_to_string(&xml_path).with_context(|| {
        format!(
            "{} is missing: the {} crate must check in its model description",
            xml_path.display(),
            c.package
        )
    })?;
    let parsing = || format!("parsing {}", xml_path.display());
    let identifier = match version {
        FmiVersion::Fmi2 => {
            ModelDescription::parse(&xml)
                .with_context(parsing)?
                .co_simulation
                .model_identifier
        }
        FmiVersion::Fmi3 => fmi3_model_identifier(&xml).with_context(parsing)?,
    };
    if identifier != c.model_identifier {
        bail!(
            "{}: modelIdentifier is '{}' but {} declares '{}'",
            xml_path.display(),
            identifier,
            c.package,
            c.model_identifier
        );
    }
    // The documentation lists the variables of the table, the same in both versions.
    let md = ModelDescription::parse(&std::fs::read_to_string(c.model_description())?)
        .with_context(|| format!("parsing {}", c.model_description().display()))?;
    let so = std::fs::read(&c.library)
        .with_context(|| format!("cannot read {}", c.library.display()))?;
    let html = crate::docs::index_html(&md);
    let archive = c.archive_of(version);
    if let Some(dir) = archive.parent() {
        std::fs::create_dir_all(dir)?;
    }
    // Tests and users may package concurrently: each writes a staged file of its own.
    let staged = crate::outputs::staged(&archive)?;
    {
        let mut z = zip::ZipWriter::new(staged.as_file());
        let opt = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(0o644);
        z.start_file("modelDescription.xml", opt)?;
        z.write_all(xml.as_bytes())?;
        z.add_directory("binaries/", opt)?;
        z.add_directory(format!("binaries/{}/", version.binaries()), opt)?;
        // The binary is stored, not deflated: every importer unpacks it at every load, and
        // inflating ModelFollowingAutopilot's 4.8 MB was 18 ms, half of `auv-cosim run`'s
        // start-up (the archive grows from 1.3 to 4.8 MB).
        z.start_file(
            format!("binaries/{}/{}.so", version.binaries(), c.model_identifier),
            opt.compression_method(zip::CompressionMethod::Stored)
                .unix_permissions(0o755),
        )?;
        z.write_all(&so)?;
        z.add_directory("documentation/", opt)?;
        z.start_file("documentation/index.html", opt)?;
        z.write_all(html.as_bytes())?;
        z.finish()?;
    }
    // The reference result of the default experiment, run from this very archive.
    crate::compat::embed_reference(staged.path())
        .with_context(|| format!("the reference result of {}", c.model_identifier))?;
    staged.persist(&archive).map_err(|e| e.error)?;
    Ok(archive)
}

/// Path of project FMU `id`, building and packaging it first if it is missing or stale.
pub fn ensure_project_fmu(id: &str) -> Result<PathBuf> {
    let crates = fmu_crates()?;
    let Some(c) = crates.iter().find(|c| c.model_identifier == id) else {
        bail!(
            "no workspace crate declares [package.metadata.fmu] model-identifier = \"{id}\" (known: {})",
            crates.iter().map(|c| c.model_identifier.as_str()).collect::<Vec<_>>().join(", ")
        );
    };
    if c.is_stale() {
        package(std::slice::from_ref(c))?;
    }
    Ok(c.archive())
}

/// Can this process build project FMUs in its clone: is the workspace it was compiled in
/// still there, and is cargo (`$CARGO`, else `cargo` on `PATH`) at hand?
pub fn clone_can_build() -> bool {
    if !workspace_root().join("Cargo.toml").is_file() {
        return false;
    }
    if let Some(c) = std::env::var_os("CARGO") {
        return Path::new(&c).is_file();
    }
    std::env::var_os("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|d| d.join("cargo").is_file()))
}

/// Project FMU `id` for a program that carries archives of its own in `packaged` (laid out
/// as `target/fmu`: `<Id>.fmu` and `fmi3/<Id>.fmu`), as the Python wheel does: the clone's
/// build ([`ensure_project_fmu`]) when [`clone_can_build`], else the packaged archive. An
/// identifier that is not packaged is an error naming it and what is.
pub fn project_fmu_or_packaged(id: &str, packaged: &Path) -> Result<PathBuf> {
    if clone_can_build() {
        return ensure_project_fmu(id);
    }
    let archive = packaged.join(format!("{id}.fmu"));
    if archive.is_file() {
        return Ok(archive);
    }
    bail!(
        "not packaged in {} (it holds: {}), and there is no clone to build it in (this was \
         built in {}; building there needs it and cargo on PATH)",
        packaged.display(),
        packaged_ids(packaged).join(", "),
        workspace_root().display()
    )
}

/// The model identifiers of the FMI 2.0 archives in `dir`, sorted (empty when it is absent).
pub fn packaged_ids(dir: &Path) -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().into_string().ok()?;
            name.strip_suffix(".fmu").map(str::to_string)
        })
        .collect();
    ids.sort();
    ids
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A workspace of one crate declaring FMU `id`.
    fn workspace(root: &Path, id: &str) {
        std::fs::create_dir_all(root.join("m/src")).unwrap();
        std::fs::write(root.join("Cargo.toml"), "[workspace]\nmembers = [\"m\"]\n").unwrap();
        std::fs::write(root.join("m/src/lib.rs"), "").unwrap();
        std::fs::write(
            root.join("m/Cargo.toml"),
            format!(
                "[package]\nname = \"m\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n\
                 [package.metadata.fmu]\nmodel-identifier = \"{id}\"\n"
            ),
        )
        .unwrap();
    }

    #[test]
    fn the_cached_answer_is_cargo_metadatas_until_a_manifest_changes() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join("ws");
        let cache = root.join("target/fmu/crates.json");
        workspace(&root, "First");
        let ids = |c: &[FmuCrate]| {
            c.iter()
                .map(|c| c.model_identifier.clone())
                .collect::<Vec<_>>()
        };
        let asked = crates_of(&root, &cargo(), &cache).unwrap();
        assert_eq!(ids(&asked), ["First"]);
        assert!(asked[0].dir.ends_with("ws/m"), "{:?}", asked[0].dir);
        // A cargo that cannot run: the answer can only come from the cache.
        let cached = crates_of(&root, "/nonexistent/cargo", &cache).unwrap();
        assert_eq!(cached, asked);
        // A member's manifest changes (another length, so a coarse mtime cannot hide it).
        workspace(&root, "Second");
        let e = format!(
            "{:#}",
            crates_of(&root, "/nonexistent/cargo", &cache).unwrap_err()
        );
        assert!(e.contains("cannot run cargo metadata"), "{e}");
        assert_eq!(e.matches("(os error").count(), 1, "the cause once: {e}");
        assert_eq!(
            ids(&crates_of(&root, &cargo(), &cache).unwrap()),
            ["Second"]
        );
        // A cache that does not parse is asked again, not trusted.
        std::fs::write(&cache, "{").unwrap();
        assert_eq!(
            ids(&crates_of(&root, &cargo(), &cache).unwrap()),
            ["Second"]
        );
    }
}
