//! Shared helpers: build the C fixture FMUs, write scenarios, read recordings back.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// `<workspace>/tests/fixtures`.
pub fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("tests")
        .join("fixtures")
}

/// A scratch directory under cargo's target tmp dir, one per process and calling test module
/// (`harness-<pid>/<module file>`): the modules run side by side in one binary, so two of them
/// may write the same file name without meeting.
///
/// A test binary has no teardown, so the first call removes the `harness-<pid>` directories of
/// processes that no longer run: without that every run of the suite would leave its scratch
/// (about 1 GB of FMUs and recordings) in the target dir for good.
#[track_caller]
pub fn scratch() -> PathBuf {
    let root = Path::new(env!("CARGO_TARGET_TMPDIR"));
    auv_cosim_core::leftovers::remove_dead_once(root, "harness-");
    let caller = Path::new(std::panic::Location::caller().file());
    let module = caller
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("common");
    let d = root
        .join(format!("harness-{}", std::process::id()))
        .join(module);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The `auv-cosim` binary under test, to run in `dir`.
pub fn auv_cosim_in(dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_auv-cosim"));
    c.current_dir(dir);
    c
}

/// `auv-cosim ARGS...` in `dir`, run to its end.
pub fn auv_cosim(dir: &Path, args: &[&str]) -> Output {
    auv_cosim_in(dir).args(args).output().unwrap()
}

/// A command line of string literals and paths, as `&str`s: `args!["run", sc, "--csv", csv]`
/// for `["run", sc.to_str().unwrap(), "--csv", csv.to_str().unwrap()]`.
macro_rules! args {
    ($($arg:expr),* $(,)?) => {
        [$($crate::common::arg(&$arg)),*]
    };
}
pub(crate) use args;

/// `a` (a string or a path; the tests' paths are UTF-8) as a command-line argument.
pub fn arg<A: AsRef<std::ffi::OsStr> + ?Sized>(a: &A) -> &str {
    a.as_ref().to_str().unwrap()
}

/// What a run wrote to stderr, as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The shipped scenarios, `<workspace>/scenarios/*.toml`, in name order.
pub fn shipped_scenarios() -> Vec<PathBuf> {
    let dir = auv_harness::package::workspace_root().join("scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 14, "{files:?}");
    files
}

/// `p` relative to the workspace root, for messages (as it is when it lies outside).
pub fn relative(p: &Path) -> String {
    p.strip_prefix(auv_harness::package::workspace_root())
        .unwrap_or(p)
        .display()
        .to_string()
}

/// Compile the C file `src` into the shared library `so` (`cc -shared -fPIC`, the fixtures'
/// flags).
fn compile(src: &Path, so: &Path) {
    let out = Command::new("cc")
        .args([
            "-shared",
            "-fPIC",
            "-O1",
            "-Wall",
            "-fvisibility=hidden",
            "-o",
        ])
        .arg(so)
        .arg(src)
        .args(["-lm", "-ldl"])
        .output()
        .expect("cc is needed to build the fixture FMUs");
    assert!(
        out.status.success() && out.stderr.is_empty(),
        "cc failed or warned for {}: {}",
        src.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Built once per test binary: `key` → what `build` made of it.
fn once(key: &str, build: impl FnOnce() -> PathBuf) -> PathBuf {
    static BUILT: OnceLock<std::sync::Mutex<BTreeMap<String, PathBuf>>> = OnceLock::new();
    let map = BUILT.get_or_init(Default::default);
    let mut map = map.lock().unwrap();
    if let Some(p) = map.get(key) {
        return p.clone();
    }
    let p = build();
    map.insert(key.to_string(), p.clone());
    p
}

/// Compile `tests/fixtures/<name>/<name>.c` and zip it with its modelDescription.xml and its
/// `resources/` (if it has one) into `<scratch>/<name>.fmu` (once per test binary), under the
/// platform directory of its FMI version.
pub fn fixture_fmu(name: &str) -> PathBuf {
    once(name, || {
        let dir = scratch().join(format!("build-{name}"));
        std::fs::create_dir_all(&dir).unwrap();
        let so = dir.join(format!("{name}.so"));
        compile(&fixtures_dir().join(name).join(format!("{name}.c")), &so);
        let xml = std::fs::read(fixtures_dir().join(name).join("modelDescription.xml")).unwrap();
        // The platform directory is named differently in FMI 3.0.
        let fmi3 = String::from_utf8_lossy(&xml).contains(r#"fmiVersion="3.0""#);
        let platform = if fmi3 { "x86_64-linux" } else { "linux64" };
        let mut entries = vec![
            ("modelDescription.xml".to_string(), xml),
            (
                format!("binaries/{platform}/{name}.so"),
                std::fs::read(&so).unwrap(),
            ),
        ];
        let resources = fixtures_dir().join(name).join("resources");
        if resources.is_dir() {
            for entry in std::fs::read_dir(&resources).unwrap() {
                let path = entry.unwrap().path();
                let file = path.file_name().unwrap().to_string_lossy().into_owned();
                entries.push((format!("resources/{file}"), std::fs::read(&path).unwrap()));
            }
        }
        let fmu = scratch().join(format!("{name}.fmu"));
        write_zip(&fmu, &entries);
        fmu
    })
}

/// `archive` with the logging shim (tests/fixtures/shim) in place of its binary, which moves
/// to `<id>.wrapped.so` beside it: `<scratch>/shimmed/<file name>` (once per test binary).
/// The shim logs a line starting "FMI 2.0 state table: " for every call the table forbids.
pub fn shimmed(archive: &Path) -> PathBuf {
    let shim = once("shim", || {
        let so = scratch().join("shim.so");
        compile(&fixtures_dir().join("shim").join("shim.c"), &so);
        so
    });
    once(&archive.display().to_string(), || {
        use std::io::Read;
        let mut z = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
        let mut entries = Vec::new();
        for i in 0..z.len() {
            let mut f = z.by_index(i).unwrap();
            if f.is_dir() {
                continue;
            }
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).unwrap();
            let name = f.name().to_string();
            match name.strip_prefix("binaries/linux64/") {
                Some(lib) if lib.ends_with(".so") => {
                    let wrapped = name.replace(".so", ".wrapped.so");
                    entries.push((name, std::fs::read(&shim).unwrap()));
                    entries.push((wrapped, bytes));
                }
                _ => entries.push((name, bytes)),
            }
        }
        let dir = scratch().join("shimmed");
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join(archive.file_name().unwrap());
        write_zip(&out, &entries);
        out
    })
}

/// A zip archive at `path` holding these (name, bytes) entries, deflated.
fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let opt = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        z.start_file(name.as_str(), opt).unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
}

/// Write a scenario text to `<scratch>/<file>` with `{lag}` / `{gain}` / `{feedlag}` replaced
/// by fixture paths.
#[track_caller]
pub fn scenario_file(file: &str, text: &str) -> PathBuf {
    let mut text = text.to_string();
    for name in ["lag", "gain", "feedlag"] {
        let key = format!("{{{name}}}");
        if text.contains(&key) {
            text = text.replace(&key, &fixture_fmu(name).display().to_string());
        }
    }
    let p = scratch().join(file);
    std::fs::write(&p, text).unwrap();
    p
}

/// Parse a CSV written by the harness: header and rows of f64.
pub fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let (header, rows) = read_fields(p);
    let rows = rows
        .iter()
        .map(|r| r.iter().map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

/// A CSV file as its header and the text of every field, quoted fields unquoted.
pub fn read_fields(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let bytes = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    read_fields_from(&bytes)
}

/// [`read_fields`] of CSV bytes.
pub fn read_fields_from(bytes: &[u8]) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_reader(bytes);
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// Run `sc` with its FMUs found by `resolve`, recording only `<scratch>/<name>.csv`, and read
/// the CSV back.
#[track_caller]
pub fn run_to_csv(
    sc: &auv_harness::scenario::Scenario,
    resolve: &dyn Fn(&str) -> anyhow::Result<PathBuf>,
    name: &str,
) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut m = auv_harness::master::Master::from_scenario(sc, resolve, None)
        .unwrap_or_else(|e| panic!("{e:#}"));
    let csv = scratch().join(format!("{name}.csv"));
    auv_harness::cli::run_with_sinks(&mut m, None, Some(&csv), &sc.metrics)
        .unwrap_or_else(|e| panic!("{e:#}"));
    read_csv(&csv)
}

/// A scenario error: one line that points at `file:line:` and contains every needle.
pub fn assert_scenario_error(e: &str, file: &str, line: usize, needles: &[&str]) {
    let at = format!("{file}:{line}:");
    assert!(e.contains(&at), "expected location {at} in: {e}");
    for n in needles {
        assert!(e.contains(n), "expected '{n}' in: {e}");
    }
    assert_eq!(e.lines().count(), 1, "one line: {e}");
}

/// `fmpy.simulate_fmu(fmu, <kwargs>)` run by `$PYTHON` (default `python3`; missing fmpy is a
/// failure), its result written to `out` as CSV and read back: header and rows.
#[track_caller]
pub fn fmpy_simulate(fmu: &Path, kwargs: &str, out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let py = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let has_fmpy = Command::new(&py)
        .args(["-c", "import fmpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        has_fmpy,
        "fmpy is not importable by {py}: run bash tests/run.sh, or set PYTHON to a venv's \
         python that has it"
    );
    let script = format!(
        "import fmpy, numpy as np\n\
         r = fmpy.simulate_fmu(r'{}', {kwargs})\n\
         names = r.dtype.names\n\
         with open(r'{}', 'w') as f:\n\
         \x20   f.write(','.join(names) + '\\n')\n\
         \x20   for row in r:\n\
         \x20       f.write(','.join(repr(float(v)) for v in row) + '\\n')\n",
        fmu.display(),
        out.display()
    );
    let o = Command::new(&py).args(["-c", &script]).output().unwrap();
    assert!(
        o.status.success(),
        "fmpy failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    read_csv(out)
}

/// Column `name` of a CSV.
pub fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let c = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[c]).collect()
}

/// Entity path → number of rows on the `sim_time` timeline, read back with the Rerun
/// dataframe API (fails if the file cannot be decoded).
pub fn rrd_sample_counts(path: &Path) -> BTreeMap<String, u64> {
    use rerun::dataframe::{
        ChunkStoreConfig, EntityPathFilter, QueryEngine, QueryExpression, StoreKind,
        ViewContentsSelector,
    };
    let engines = QueryEngine::from_rrd_filepath(&ChunkStoreConfig::DEFAULT, path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e:#}", path.display()));
    let mut counts = BTreeMap::new();
    for (id, engine) in engines {
        if id.kind() != StoreKind::Recording {
            continue;
        }
        let filter = EntityPathFilter::all();
        for ent in engine.iter_entity_paths_sorted(&filter) {
            let q = QueryExpression {
                view_contents: Some(ViewContentsSelector(
                    [(ent.clone(), None)].into_iter().collect(),
                )),
                filtered_index: Some("sim_time".into()),
                ..Default::default()
            };
            let n = engine.query(q).num_rows();
            counts.insert(ent.to_string(), n);
        }
    }
    counts
}

/// The `rerun` CLI (pip `rerun-sdk`), beside `$PYTHON` or on PATH (tests/run.sh provides both).
/// A test that needs it fails without it: a recording left unverified is no pass.
pub fn rerun_cli() -> PathBuf {
    let beside_python = std::env::var("PYTHON")
        .ok()
        .and_then(|p| Path::new(&p).parent().map(|d| d.join("rerun")))
        .filter(|p| p.is_file());
    beside_python
        .or_else(|| {
            Command::new("rerun")
                .arg("--version")
                .output()
                .is_ok_and(|o| o.status.success())
                .then(|| PathBuf::from("rerun"))
        })
        .expect(
            "the rerun CLI (pip rerun-sdk) is needed: run bash tests/run.sh, or set PYTHON to a \
             venv's python that has it, or put it on PATH",
        )
}

/// Does `rerun rrd verify FILE` accept the recording? (Its output is printed when not.)
pub fn rerun_verify(path: &Path) -> bool {
    let out = Command::new(rerun_cli())
        .args(["rrd", "verify"])
        .arg(path)
        .output()
        .unwrap();
    if !out.status.success() {
        eprintln!(
            "rerun rrd verify failed:\n{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    out.status.success()
}

/// A run's finished files: the CSV's header and rows, each row whole and the file ending on a
/// newline, once `rrd` verifies with as many depth samples as the CSV has rows.
pub fn finished_files(csv: &Path, rrd: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(csv).unwrap();
    assert!(
        text.ends_with('\n'),
        "{}: the last row is whole",
        csv.display()
    );
    let (header, rows) = read_csv(csv);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    assert!(rerun_verify(rrd), "rerun rrd verify {}", rrd.display());
    assert_eq!(
        rrd_sample_counts(rrd).get("/plots/depth"),
        Some(&(rows.len() as u64))
    );
    (header, rows)
}
