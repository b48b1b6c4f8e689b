//! Shared helpers: build the C fixture FMUs, write scenarios, read recordings back.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// `<workspace>/tests/fixtures`.
pub fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("tests")
        .join("fixtures")
}

/// A per-test-binary scratch directory under cargo's target tmp dir.
pub fn scratch() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("harness-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Compile `tests/fixtures/<name>/<name>.c` with `cc -shared -fPIC` and zip it with its
/// modelDescription.xml and its `resources/` (if it has one) into `<scratch>/<name>.fmu`
/// (once per test binary).
pub fn fixture_fmu(name: &str) -> PathBuf {
    static BUILT: OnceLock<std::sync::Mutex<BTreeMap<String, PathBuf>>> = OnceLock::new();
    let map = BUILT.get_or_init(Default::default);
    let mut map = map.lock().unwrap();
    if let Some(p) = map.get(name) {
        return p.clone();
    }
    let dir = scratch().join(format!("build-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    let src = fixtures_dir().join(name).join(format!("{name}.c"));
    let so = dir.join(format!("{name}.so"));
    let out = Command::new("cc")
        .args([
            "-shared",
            "-fPIC",
            "-O1",
            "-Wall",
            "-fvisibility=hidden",
            "-o",
        ])
        .arg(&so)
        .arg(&src)
        .arg("-lm")
        .output()
        .expect("cc is needed to build the fixture FMUs");
    assert!(
        out.status.success(),
        "cc failed for {}: {}",
        src.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let fmu = scratch().join(format!("{name}.fmu"));
    let f = std::fs::File::create(&fmu).unwrap();
    let mut z = zip::ZipWriter::new(f);
    let opt = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    z.start_file("modelDescription.xml", opt).unwrap();
    z.write_all(&std::fs::read(fixtures_dir().join(name).join("modelDescription.xml")).unwrap())
        .unwrap();
    z.start_file(format!("binaries/linux64/{name}.so"), opt)
        .unwrap();
    z.write_all(&std::fs::read(&so).unwrap()).unwrap();
    let resources = fixtures_dir().join(name).join("resources");
    if resources.is_dir() {
        for entry in std::fs::read_dir(&resources).unwrap() {
            let path = entry.unwrap().path();
            let file = path.file_name().unwrap().to_string_lossy().into_owned();
            z.start_file(format!("resources/{file}"), opt).unwrap();
            z.write_all(&std::fs::read(&path).unwrap()).unwrap();
        }
    }
    z.finish().unwrap();
    map.insert(name.to_string(), fmu.clone());
    fmu
}

/// Write a scenario text to `<scratch>/<file>` with `{lag}` / `{gain}` replaced by fixture paths.
pub fn scenario_file(file: &str, text: &str) -> PathBuf {
    let text = text
        .replace("{lag}", &fixture_fmu("lag").display().to_string())
        .replace("{gain}", &fixture_fmu("gain").display().to_string());
    let p = scratch().join(file);
    std::fs::write(&p, text).unwrap();
    p
}

/// Parse a CSV written by the harness: header and rows of f64.
pub fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Run `sc` with its FMUs found by `resolve`, recording only `<scratch>/<name>.csv`, and read
/// the CSV back.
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

/// Run `rerun rrd verify FILE` if a `rerun` binary is on PATH; prints a notice and returns
/// `None` when it is not.
pub fn rerun_verify(path: &Path) -> Option<bool> {
    let ok = Command::new("rerun")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!("notice: no `rerun` binary on PATH; skipping `rerun rrd verify`");
        return None;
    }
    let out = Command::new("rerun")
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
    Some(out.status.success())
}
