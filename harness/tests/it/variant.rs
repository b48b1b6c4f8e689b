//! Fixture FMUs with an edited modelDescription.xml (same binary), for declarations the
//! fixtures do not make: capability flags, min/max, initialization dependencies.

use super::common::{fixture_fmu, fixtures_dir, scratch};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// Rebuild fixture `name` with text replacements in its modelDescription.xml, as `new`.
pub fn variant_fixture(name: &str, new: &str, edits: &[(&str, &str)]) -> PathBuf {
    let built = fixture_fmu(name);
    let mut xml =
        std::fs::read_to_string(fixtures_dir().join(name).join("modelDescription.xml")).unwrap();
    for (from, to) in edits {
        assert!(xml.contains(from), "{from} not in {name}'s XML");
        xml = xml.replace(from, to);
    }
    let so = unzip(&built, &format!("binaries/linux64/{name}.so"));
    // Tests running in parallel build the same variant: each writes its own file and renames
    // it into place, so none reads an archive another is still writing.
    let p = scratch().join(format!("{new}.fmu"));
    let part = p.with_extension(format!("part-{:?}", std::thread::current().id()));
    let mut z = zip::ZipWriter::new(std::fs::File::create(&part).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).unwrap();
    z.write_all(xml.as_bytes()).unwrap();
    z.start_file(format!("binaries/linux64/{name}.so"), o)
        .unwrap();
    z.write_all(&so).unwrap();
    z.finish().unwrap();
    std::fs::rename(&part, &p).unwrap();
    p
}

fn unzip(archive: &Path, member: &str) -> Vec<u8> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
    let mut f = z.by_name(member).unwrap();
    let mut out = Vec::new();
    f.read_to_end(&mut out).unwrap();
    out
}
