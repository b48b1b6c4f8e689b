//! The compatibility package and the FMI-LS-REF reference in an archive, on a C fixture:
//! what `auv-cosim compat` writes per FMU, that a kind covers only the archives that declare
//! its interface, and that it refuses a directory that is not empty.

use crate::common;
use auv_harness::compat;
use common::*;
use std::io::Read;

fn member(archive: &std::path::Path, name: &str) -> String {
    let mut z = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
    let mut s = String::new();
    z.by_name(name).unwrap().read_to_string(&mut s).unwrap();
    s
}

#[test]
fn an_archive_carries_its_reference_and_the_package_the_same() {
    let archive = scratch().join("lag_with_reference.fmu");
    std::fs::copy(fixture_fmu("lag"), &archive).unwrap();
    let reference = compat::embed_reference(&archive).unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(reference.result.header, ["time", "y", "last_h", "steps"]);
    assert_eq!(reference.result.rows.len(), 21, "0 .. 2 s by 0.1 s");
    let ls = "extra/org.fmi-standard.fmi-ls-ref";
    let out = member(&archive, &format!("{ls}/lag_out.csv"));
    assert!(
        out.starts_with("\"time\",\"y\",\"last_h\",\"steps\"\n0,0,0,0\n"),
        "{out}"
    );
    let manifest = member(&archive, &format!("{ls}/fmi-ls-manifest.xml"));
    assert!(
        manifest.contains(
            r#"<fmiReferences xmlns:fmi-ls="http://fmi-standard.org/fmi-ls-manifest" fmi-ls:fmi-ls-name="org.fmi-standard.fmi-ls-ref" fmi-ls:fmi-ls-version="1.0.0-alpha.1">"#
        ) && manifest.contains(
            r#"<Related type="text/csv" source="lag_out.csv" role="result" description="Output of the default experiment"/>"#
        ),
        "{manifest}"
    );
    let dir = scratch().join("compat_package");
    let kind = &compat::ARCHIVES[0];
    let page = "| `lag` | fmpy | 0.3.32 | reproduced |\n| `lag` | Ecos | 0.7.2 | differs: x |\n";
    let folders = compat::write_package(&dir, &[(kind, archive.clone())], page)
        .unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(folders, [dir.join("lag")]);
    let folder = &folders[0];
    assert_eq!(
        std::fs::read_to_string(folder.join("lag_ref.csv")).unwrap(),
        out
    );
    assert!(
        !folder.join("lag_in.csv").exists(),
        "no input steps, no _in.csv"
    );
    assert_eq!(
        std::fs::read_to_string(folder.join("lag_ref.opt")).unwrap(),
        "StartTime, 0.0\nStopTime, 2.0\nStepSize, 0.1\nRelTol, 1e-6\n"
    );
    let readme = std::fs::read_to_string(folder.join("ReadMe.txt")).unwrap();
    assert!(
        readme.contains("First-order lag (harness test fixture)"),
        "{readme}"
    );
    assert!(
        readme.contains(
            "Reproduced by (relative difference at most 1e-6 at every row): fmpy 0.3.32."
        ),
        "{readme}"
    );
    // A Model Exchange kind covers only the archives that declare <ModelExchange>.
    let me = compat::ARCHIVES
        .iter()
        .find(|k| k.interface == compat::Interface::ModelExchange)
        .unwrap();
    assert!(compat::offers(&archive, compat::Interface::CoSimulation).unwrap());
    assert!(!compat::offers(&archive, me.interface).unwrap());
    let e = compat::write_package(&scratch().join("compat_me"), &[(me, archive.clone())], page)
        .unwrap_err();
    assert!(
        format!("{e:#}")
            .contains("declares no <ModelExchange>: it has no FMI 2.0 Model Exchange folder"),
        "{e:#}"
    );
    // The same directory again: not empty, refused before anything is written.
    let e = compat::write_package(&dir, &[(kind, archive)], page).unwrap_err();
    assert!(
        format!("{e:#}").contains("exists and is not empty: give a new or empty directory"),
        "{e:#}"
    );
}
