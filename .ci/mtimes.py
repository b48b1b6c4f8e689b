#!/usr/bin/env python3
"""Keep cargo's cache warm across fresh clones, without ever reusing a stale build.

Cargo decides that a workspace crate is up to date by comparing its source files' mtimes with
its last build's. A fresh clone gives every file a new mtime, so every CI run rebuilt every
workspace crate (debug, release and clippy's check: about half of a warm run). So:

- `restore TABLE`: every tracked file whose content (its git blob) is what the table recorded
  gets back the mtime recorded with it; a changed or new file keeps its checkout mtime, newer
  than any build before this clone (contents are hashed from the working tree). The table is trusted only if nothing was built into the
  target dir since it was sealed (another clone building there would make it lie): otherwise
  every file keeps its checkout mtime, which is a full rebuild, as without this script.
  It is trusted only by a clone at the path that wrote it, too: cargo does not rebuild a
  workspace that moved, yet its crates compile their own path in (`env!("CARGO_MANIFEST_DIR")`
  finds fixtures, and the packager and the Python extension find the clone by it), so a
  build reused from another path would run against the other clone's files.
  The new table (old mtimes for unchanged files, checkout mtimes for the rest) is written
  beside it, unsealed.
- `seal TABLE`: after the run, the new table replaces the old one and the seal is touched.

A recorded mtime is always a checkout time, earlier than any build of that content and later
than any build of other content, so an unchanged file never looks newer than its build and a
changed one always does.
"""
import os
import subprocess
import sys


def tracked():
    """(path, blob) of every tracked regular file, the blob hashed from the working tree (so a
    file edited but not committed counts as changed)."""
    out = subprocess.run(["git", "ls-files", "-z"], check=True, capture_output=True).stdout
    names = [n for n in os.fsdecode(out).split("\0") if n and os.path.isfile(n) and not os.path.islink(n)]
    blobs = subprocess.run(
        ["git", "hash-object", "--no-filters", "--stdin-paths"],
        check=True, capture_output=True, input="\n".join(names).encode(),
    ).stdout.decode().split()
    return zip(names, blobs)


ROOT = "root"


def read_table(path):
    """The clone path the table was written at (None in a table from before paths were kept)
    and, by file name, (blob, mtime)."""
    root, table = None, {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            fields = line.rstrip("\n").split("\t", 2)
            if fields[0] == ROOT:
                root = fields[1]
            else:
                blob, mtime, name = fields
                table[name] = (blob, int(mtime))
    return root, table


def built_since(target, seal):
    """Whether any fingerprint file under the target dir is newer than the seal (cargo
    rewrites a crate's fingerprint files in place whenever it builds the crate)."""
    limit = os.stat(seal).st_mtime_ns
    for profile in os.scandir(target):
        fingerprints = os.path.join(profile.path, ".fingerprint")
        if not os.path.isdir(fingerprints):
            continue
        for crate in os.scandir(fingerprints):
            for f in os.scandir(crate.path):
                if f.stat().st_mtime_ns > limit:
                    return True
    return False


def restore(table_path, target):
    here = os.path.realpath(os.getcwd())
    seal = table_path + ".sealed"
    old = {}
    if os.path.exists(table_path) and os.path.exists(seal):
        root, table = read_table(table_path)
        if root != here:
            print(f"== {table_path}: written by a clone at {root}, not {here}; full rebuild")
        elif built_since(target, seal):
            print(f"== {table_path}: the target dir was built into since the last run; full rebuild")
        else:
            old = table
    kept = 0
    lines = [f"{ROOT}\t{here}\n"]
    for name, blob in tracked():
        recorded = old.get(name)
        if recorded and recorded[0] == blob:
            os.utime(name, ns=(recorded[1], recorded[1]))
            mtime = recorded[1]
            kept += 1
        else:
            mtime = os.stat(name).st_mtime_ns
        lines.append(f"{blob}\t{mtime}\t{name}\n")
    with open(table_path + ".new", "w", encoding="utf-8") as f:
        f.writelines(lines)
    print(f"== mtimes: {kept} of {len(lines) - 1} tracked files unchanged since the last run")


def seal(table_path):
    fresh = table_path + ".new"
    if os.path.exists(fresh):
        os.replace(fresh, table_path)
        with open(table_path + ".sealed", "w", encoding="utf-8"):
            pass


if __name__ == "__main__":
    command, table_path = sys.argv[1], sys.argv[2]
    if command == "restore":
        restore(table_path, sys.argv[3])
    elif command == "seal":
        seal(table_path)
    else:
        sys.exit(f"usage: {sys.argv[0]} restore TABLE TARGET_DIR | seal TABLE")
