//! Unpacking an archive (an `.fmu`, an `.ssp`) into a fresh directory.
//!
//! The `zip` crate's own `extract` copies each entry through an 8 KiB buffer: a `read` and a
//! `write` for every 8 KiB, some 650 of each for ModelFollowingAutopilot's 5.4 MB library, which
//! cost about a sixth of `dive_mfc`'s start-up (docs/performance.md). Here each entry is read
//! from the archive through a 1 MiB buffer and written in pieces of up to 1 MiB, with zip's
//! rules: an entry whose name would leave the directory (absolute, or `..` past the top) is
//! refused, a corrupt entry fails its CRC check, and each file gets its Unix mode once every file
//! is written. An archive that holds a symbolic link is handed to zip's `extract`, which makes
//! the link (and checks where it points) as it always has.

use anyhow::{bail, Context, Result};
use std::fs::File;
use std::io::{BufReader, Read, Seek, Write};
use std::path::Path;

/// The size of the archive's read buffer and of the pieces an entry is copied in.
const PIECE: usize = 1 << 20;

/// An archive read through a buffer of `PIECE` bytes (1 MiB).
pub type Archive = zip::ZipArchive<BufReader<File>>;

/// Read the archive's central directory; an error means `file` is not a zip archive.
pub fn open(file: File) -> zip::result::ZipResult<Archive> {
    zip::ZipArchive::new(BufReader::with_capacity(PIECE, file))
}

/// Unpack `zip` into `dir`, which exists and is empty.
pub fn unpack(mut zip: Archive, dir: &Path) -> Result<()> {
    if (0..zip.len()).any(|i| zip.by_index_raw(i).is_ok_and(|e| e.is_symlink())) {
        zip.extract(dir)?;
        return Ok(());
    }
    let mut piece = vec![0u8; PIECE];
    let mut modes = Vec::new();
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i)?;
        let Some(name) = entry.enclosed_name() else {
            bail!(
                "entry '{}' would be written outside the archive's directory",
                entry.name()
            );
        };
        let out = dir.join(name);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).with_context(|| out.display().to_string())?;
            continue;
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).with_context(|| parent.display().to_string())?;
        }
        let mut file = File::create(&out).with_context(|| out.display().to_string())?;
        copy(&mut entry, &mut file, &mut piece)
            .with_context(|| format!("entry '{}'", entry.name()))?;
        if let Some(mode) = entry.unix_mode() {
            modes.push((out, mode));
        }
    }
    set_modes(modes)
}

/// Copy `entry` to `file` in pieces of `piece`'s size, to the entry's end (where its CRC is
/// checked).
fn copy<R: Read + Seek>(
    entry: &mut zip::read::ZipFile<'_, R>,
    file: &mut File,
    piece: &mut [u8],
) -> Result<()> {
    loop {
        let n = entry.read(piece)?;
        if n == 0 {
            return Ok(());
        }
        file.write_all(&piece[..n])?;
    }
}

#[cfg(unix)]
fn set_modes(modes: Vec<(std::path::PathBuf, u32)>) -> Result<()> {
    use std::os::unix::fs::PermissionsExt;
    for (path, mode) in modes {
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(mode))
            .with_context(|| path.display().to_string())?;
    }
    Ok(())
}

#[cfg(not(unix))]
fn set_modes(_: Vec<(std::path::PathBuf, u32)>) -> Result<()> {
    Ok(())
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::collections::BTreeMap;
    use std::io::Cursor;
    use zip::write::SimpleFileOptions;

    /// Every file and directory under `dir`: its bytes (none for a directory, the target for
    /// a link) and its mode.
    fn tree(dir: &Path) -> BTreeMap<String, (Option<Vec<u8>>, u32)> {
        use std::os::unix::fs::PermissionsExt;
        let mut out = BTreeMap::new();
        let mut stack = vec![dir.to_path_buf()];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                let meta = std::fs::symlink_metadata(&p).unwrap();
                let rel = p.strip_prefix(dir).unwrap().display().to_string();
                let bytes = if meta.is_symlink() {
                    Some(
                        std::fs::read_link(&p)
                            .unwrap()
                            .display()
                            .to_string()
                            .into_bytes(),
                    )
                } else if meta.is_dir() {
                    stack.push(p.clone());
                    None
                } else {
                    Some(std::fs::read(&p).unwrap())
                };
                out.insert(rel, (bytes, meta.permissions().mode()));
            }
        }
        out
    }

    type Writer = zip::ZipWriter<Cursor<Vec<u8>>>;

    /// A deflated file `name` holding `bytes`.
    fn add(z: &mut Writer, name: &str, bytes: &[u8]) {
        z.start_file(name, SimpleFileOptions::default()).unwrap();
        z.write_all(bytes).unwrap();
    }

    fn archive(build: impl FnOnce(&mut Writer)) -> tempfile::NamedTempFile {
        let mut z = zip::ZipWriter::new(Cursor::new(Vec::new()));
        build(&mut z);
        let bytes = z.finish().unwrap().into_inner();
        let mut f = tempfile::NamedTempFile::new().unwrap();
        f.write_all(&bytes).unwrap();
        f
    }

    /// Both ways of unpacking `path`: this module's and zip's `extract`.
    fn both(path: &Path) -> (Result<()>, tempfile::TempDir, tempfile::TempDir) {
        let (ours, theirs) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let result = unpack(open(File::open(path).unwrap()).unwrap(), ours.path());
        zip::ZipArchive::new(File::open(path).unwrap())
            .unwrap()
            .extract(theirs.path())
            .unwrap();
        (result, ours, theirs)
    }

    #[test]
    fn an_archive_unpacks_to_what_zips_extract_gives() {
        // A stored library of several pieces, deflated text, modes, nested and empty folders.
        let library: Vec<u8> = (0..3 * PIECE + 12345)
            .map(|i| (i * 7919 % 251) as u8)
            .collect();
        let f = archive(|z| {
            let stored = SimpleFileOptions::default()
                .compression_method(zip::CompressionMethod::Stored)
                .unix_permissions(0o755);
            let deflated = SimpleFileOptions::default().unix_permissions(0o640);
            z.start_file("modelDescription.xml", deflated).unwrap();
            z.write_all("<fmiModelDescription/>\n".repeat(2000).as_bytes())
                .unwrap();
            z.add_directory("binaries/linux64/", stored).unwrap();
            z.start_file("binaries/linux64/M.so", stored).unwrap();
            z.write_all(&library).unwrap();
            z.start_file("resources/deep/er/data.csv", deflated)
                .unwrap();
            z.write_all(b"t,x\n0,1\n").unwrap();
            z.add_directory("documentation/", stored).unwrap();
        });
        let (result, ours, theirs) = both(f.path());
        result.unwrap();
        let got = tree(ours.path());
        assert_eq!(got, tree(theirs.path()));
        assert_eq!(got["binaries/linux64/M.so"], (Some(library), 0o100755));
        assert!(got.contains_key("documentation"));
    }

    #[test]
    fn an_entry_that_would_leave_the_directory_is_refused_and_written_nowhere() {
        let f = archive(|z| {
            add(z, "ok.txt", b"fine");
            add(z, "../escaped.txt", b"bad");
        });
        let parent = tempfile::tempdir().unwrap();
        let dir = parent.path().join("fmu");
        std::fs::create_dir(&dir).unwrap();
        let e = format!(
            "{:#}",
            unpack(open(File::open(f.path()).unwrap()).unwrap(), &dir).unwrap_err()
        );
        assert_eq!(
            e,
            "entry '../escaped.txt' would be written outside the archive's directory"
        );
        assert!(!parent.path().join("escaped.txt").exists());
    }

    #[test]
    fn an_archive_with_a_link_is_unpacked_as_zip_unpacks_it() {
        let f = archive(|z| {
            add(z, "resources/data.csv", b"t,x\n");
            z.add_symlink(
                "resources/latest.csv",
                "data.csv",
                SimpleFileOptions::default(),
            )
            .unwrap();
        });
        let (result, ours, theirs) = both(f.path());
        result.unwrap();
        let got = tree(ours.path());
        assert_eq!(got, tree(theirs.path()));
        assert!(
            std::fs::symlink_metadata(ours.path().join("resources/latest.csv"))
                .unwrap()
                .is_symlink()
        );
    }

    #[test]
    fn a_corrupt_entry_fails_its_check_and_names_itself() {
        let f = archive(|z| {
            let stored =
                SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
            z.start_file("binaries/linux64/M.so", stored).unwrap();
            z.write_all(&[7u8; 4096]).unwrap();
        });
        // Flip one byte of the stored data (it follows the 30-byte local header and the name).
        let mut bytes = std::fs::read(f.path()).unwrap();
        bytes[30 + "binaries/linux64/M.so".len() + 100] ^= 1;
        std::fs::write(f.path(), &bytes).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let e = format!(
            "{:#}",
            unpack(open(File::open(f.path()).unwrap()).unwrap(), dir.path()).unwrap_err()
        );
        assert!(e.starts_with("entry 'binaries/linux64/M.so': "), "{e}");
        assert!(e.to_lowercase().contains("checksum"), "{e}");
    }
}
