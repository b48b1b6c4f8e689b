//! The workspace's tests are gathered into few binaries, and none is lost on the way.
//!
//! Linking a test executable is most of what a warm CI run spends, so the workspace keeps at
//! most [`MAX_TEST_EXECUTABLES`] (`cargo test --workspace --no-run` lists them). Gathering
//! tests uses three switches that can hide a test silently, so each is checked here:
//! - `test = false` on a library or binary: its sources must hold no `#[test]`;
//! - `doctest = false` on a library: its doc comments must hold no Rust code block;
//! - `autotests = false` on a package: its `tests/it/main.rs` must be compiled by a library's
//!   `#[path]` module, and `tests/` must hold no other test file;
//!
//! and in every `tests/it`, each file must be declared as a module (a file no `mod` names is
//! never compiled).

use crate::common::relative;
use auv_harness::package::workspace_root;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The most test executables a clean `cargo test --workspace --no-run` may link. Each FMU crate
/// has one (it exports the FMI functions by name, so two FMU crates cannot link into one test
/// binary): the eight FMUs' binaries are small (no Rerun SDK); the other four are `fmi2`'s (its
/// schema crate's tests with it), the core's (with `fmi3`'s and `auv-design`'s), the tool's
/// and the hostile suite's.
const MAX_TEST_EXECUTABLES: usize = 12;

/// One workspace package, as `cargo metadata` and its manifest describe it.
struct Package {
    name: String,
    dir: PathBuf,
    targets: Vec<serde_json::Value>,
    autotests: bool,
}

fn packages() -> Vec<Package> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(workspace_root())
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let manifest = PathBuf::from(p["manifest_path"].as_str().unwrap());
            let table: toml::Table = std::fs::read_to_string(&manifest).unwrap().parse().unwrap();
            Package {
                name: p["name"].as_str().unwrap().to_string(),
                dir: manifest.parent().unwrap().to_path_buf(),
                targets: p["targets"].as_array().unwrap().clone(),
                autotests: table["package"]
                    .get("autotests")
                    .and_then(toml::Value::as_bool)
                    .unwrap_or(true),
            }
        })
        .collect()
}

fn kinds(target: &serde_json::Value) -> Vec<&str> {
    target["kind"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k.as_str().unwrap())
        .collect()
}

fn is_lib(target: &serde_json::Value) -> bool {
    kinds(target)
        .iter()
        .any(|k| matches!(*k, "lib" | "rlib" | "cdylib"))
}

/// Every `.rs` file below `dir`.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return out;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(rust_files(&p));
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
    out.sort();
    out
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn the_workspace_links_few_test_executables() {
    let executables: Vec<String> = packages()
        .iter()
        .flat_map(|p| {
            p.targets
                .iter()
                .filter(|t| t["test"].as_bool() == Some(true))
                .map(|t| format!("{} {:?} {}", p.name, kinds(t), t["name"]))
                .collect::<Vec<_>>()
        })
        .collect();
    assert!(
        executables.len() <= MAX_TEST_EXECUTABLES,
        "{} test executables, at most {MAX_TEST_EXECUTABLES}: add tests to an existing binary \
         (a module of a crate's tests/it) rather than a new test target:\n{}",
        executables.len(),
        executables.join("\n")
    );
}

#[test]
fn no_test_sits_where_it_is_not_compiled() {
    let mut problems = Vec::new();
    for p in packages() {
        for t in &p.targets {
            let root = PathBuf::from(t["src_path"].as_str().unwrap());
            // A library's sources: everything under its directory (binaries' roots aside).
            let files = if is_lib(t) {
                rust_files(root.parent().unwrap())
            } else {
                vec![root.clone()]
            };
            for f in files {
                let text = read(&f);
                if t["test"].as_bool() == Some(false)
                    && (is_lib(t) || kinds(t) == ["bin"])
                    && (has_test_outside_macros(&text) || text.contains("#[cfg(test)]"))
                {
                    problems.push(format!(
                        "{}: a test in {} target {}, which has test = false",
                        relative(&f),
                        p.name,
                        t["name"]
                    ));
                }
                if is_lib(t) && t["doctest"].as_bool() == Some(false) {
                    for (n, line) in text.lines().enumerate() {
                        let l = line.trim_start();
                        let doc = l.strip_prefix("///").or_else(|| l.strip_prefix("//!"));
                        if let Some(fence) = doc.and_then(|d| d.trim().strip_prefix("```")) {
                            if matches!(fence.trim(), "" | "rust") && !in_block(&text, n) {
                                problems.push(format!(
                                    "{}:{}: a doc test in {}, which has doctest = false \
                                     (mark the block `text` or put the check in a test)",
                                    relative(&f),
                                    n + 1,
                                    p.name
                                ));
                            }
                        }
                    }
                }
            }
        }
        let tests = p.dir.join("tests");
        if !p.autotests {
            let main = tests.join("it").join("main.rs");
            if !included_by_a_library(&main) {
                problems.push(format!(
                    "{}: {} has autotests = false, but no library compiles this file \
                     (#[path = \".../tests/it/main.rs\"] mod ...)",
                    relative(&main),
                    p.name
                ));
            }
            for f in rust_files(&tests) {
                if f.parent() == Some(tests.as_path()) {
                    problems.push(format!(
                        "{}: {} has autotests = false, so this file is no test target",
                        relative(&f),
                        p.name
                    ));
                }
            }
        }
        problems.extend(undeclared_modules(&tests.join("it")));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn a_test_in_a_macro_body_is_the_invoking_crates() {
    let in_macro = "macro_rules! m {\n    () => {\n        #[test]\n        fn t() {}\n    };\n}\n";
    assert!(!has_test_outside_macros(in_macro));
    assert!(has_test_outside_macros(&format!(
        "{in_macro}#[test]\nfn u() {{}}\n"
    )));
    assert!(has_test_outside_macros(
        "#[test]\nfn u() {}\nmacro_rules! m { () => {} }\n"
    ));
}

/// Does `text` hold a `#[test]` that is not inside a `macro_rules!` body? A test a macro
/// generates is compiled where the macro is invoked (`fmi3::checked_in_descriptions!` in each
/// model crate's tests), not in the crate that defines it.
fn has_test_outside_macros(text: &str) -> bool {
    text.match_indices("#[test]").any(|(at, _)| {
        !text[..at].match_indices("macro_rules!").any(|(m, _)| {
            let Some(open) = text[m..].find('{').map(|o| m + o) else {
                return false;
            };
            let mut depth = 0usize;
            for (i, c) in text[open..].char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            return open + i > at;
                        }
                    }
                    _ => {}
                }
            }
            true
        })
    })
}

/// Is the `n`-th line of `text` the closing fence of a doc code block (an odd fence)?
fn in_block(text: &str, n: usize) -> bool {
    let fences = text
        .lines()
        .take(n)
        .filter(|l| {
            let l = l.trim_start();
            l.strip_prefix("///")
                .or_else(|| l.strip_prefix("//!"))
                .is_some_and(|d| d.trim().starts_with("```"))
        })
        .count();
    fences % 2 == 1
}

/// Does a `#[path = "..."]` in some library root of the workspace name `main`?
fn included_by_a_library(main: &Path) -> bool {
    let want = std::fs::canonicalize(main).ok();
    packages().iter().any(|p| {
        p.targets.iter().filter(|t| is_lib(t)).any(|t| {
            let root = PathBuf::from(t["src_path"].as_str().unwrap());
            read(&root).lines().any(|l| {
                let path = l
                    .trim()
                    .strip_prefix("#[path = \"")
                    .and_then(|r| r.strip_suffix("\"]"));
                path.is_some_and(|r| {
                    want.is_some()
                        && std::fs::canonicalize(root.parent().unwrap().join(r)).ok() == want
                })
            })
        })
    })
}

/// The files of a `tests/it` tree that no `mod` declaration names.
fn undeclared_modules(it: &Path) -> Vec<String> {
    let mut problems = Vec::new();
    for f in rust_files(it) {
        if f == it.join("main.rs") {
            continue;
        }
        let dir = f.parent().unwrap();
        let stem = f.file_stem().unwrap().to_str().unwrap();
        let module = if stem == "mod" {
            dir.file_name().unwrap().to_str().unwrap()
        } else {
            stem
        };
        let owner_dir = if stem == "mod" {
            dir.parent().unwrap()
        } else {
            dir
        };
        let owner = if owner_dir == it {
            it.join("main.rs")
        } else {
            let d = owner_dir.with_extension("rs");
            if d.exists() {
                d
            } else {
                owner_dir.join("mod.rs")
            }
        };
        let declared = std::fs::read_to_string(&owner).is_ok_and(|text| {
            text.lines().any(|l| {
                let l = l.trim();
                l == format!("mod {module};") || l == format!("pub mod {module};")
            })
        });
        if !declared {
            problems.push(format!(
                "{}: no `mod {module};` in {}, so it is never compiled",
                relative(&f),
                relative(&owner)
            ));
        }
    }
    problems
}

/// Cargo does not rebuild a workspace that moved to another path, yet the tests find their
/// fixtures and the packager its clone by the path compiled in: a build reused by a clone
/// elsewhere (a shared target dir, `.ci/mtimes.py`) would test the other clone's files. Cargo
/// runs a test binary in its package's directory, so that is where the build must be from.
#[test]
fn this_test_binary_was_built_from_the_clone_it_runs_in() {
    let real = |p: std::path::PathBuf| std::fs::canonicalize(&p).unwrap_or(p);
    let built = real(env!("CARGO_MANIFEST_DIR").into());
    let here = real(std::env::current_dir().unwrap());
    assert_eq!(
        built,
        here,
        "this binary was built from {} but runs in {}: rebuild (touch the sources)",
        built.display(),
        here.display()
    );
}
