"""`.ci/mtimes.py`, which keeps CI's cargo cache warm across fresh clones: it may give an
unchanged file its old mtime back only when the last build is of this very clone.

A build reused by a clone at another path once ran the tests against the other clone's files
(the crates compile their own path in), so a moved clone must rebuild.
"""
import os
import subprocess
import sys

from conftest import ROOT

SCRIPT = ROOT / ".ci" / "mtimes.py"
OLD = 1_000_000_000 * 1_000_000_000  # an mtime in ns (2001), before any checkout


def git(*args, cwd):
    subprocess.run(["git", *args], cwd=cwd, check=True, capture_output=True)


def mtimes(command, clone, target):
    table = str(target / "ci-mtimes.tsv")
    args = [sys.executable, str(SCRIPT), command, table] + ([str(target)] if command == "restore" else [])
    return subprocess.run(args, cwd=clone, check=True, capture_output=True, text=True).stdout


def ci_run(clone, target):
    """What `.ci/run` does around a build: restore, build (a fingerprint file written), seal."""
    target.mkdir(exist_ok=True)
    out = mtimes("restore", clone, target)
    fingerprint = target / "debug" / ".fingerprint" / "crate-0123"
    fingerprint.mkdir(parents=True, exist_ok=True)
    (fingerprint / "lib-crate").write_text("built")
    mtimes("seal", clone, target)
    return out


def fresh_clone(origin, path):
    git("clone", "-q", str(origin), str(path), cwd=origin.parent)
    return path


def test_an_unchanged_file_gets_its_mtime_back_only_in_a_clone_at_the_same_path(tmp_path):
    origin = tmp_path / "origin"
    origin.mkdir()
    (origin / "lib.rs").write_text("pub fn f() {}\n")
    git("init", "-q", cwd=origin)
    git("add", "lib.rs", cwd=origin)
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "one", cwd=origin)
    target = tmp_path / "target"

    first = fresh_clone(origin, tmp_path / "clone")
    os.utime(first / "lib.rs", ns=(OLD, OLD))
    ci_run(first, target)

    # The next CI at the same path: the file is back at the mtime of the last build's checkout.
    subprocess.run(["rm", "-rf", str(first)], check=True)
    again = fresh_clone(origin, tmp_path / "clone")
    assert ci_run(again, target).endswith("1 of 1 tracked files unchanged since the last run\n")
    assert (again / "lib.rs").stat().st_mtime_ns == OLD

    # A clone elsewhere keeps its checkout mtime (a full rebuild) and says why.
    moved = fresh_clone(origin, tmp_path / "elsewhere")
    out = ci_run(moved, target)
    assert f"written by a clone at {again.resolve()}, not {moved.resolve()}; full rebuild" in out
    assert (moved / "lib.rs").stat().st_mtime_ns != OLD

    # Something built into the target dir after the seal: a full rebuild there too.
    subprocess.run(["rm", "-rf", str(moved)], check=True)
    moved = fresh_clone(origin, tmp_path / "elsewhere")
    os.utime(target / "debug" / ".fingerprint" / "crate-0123" / "lib-crate")
    (target / "ci-mtimes.tsv.sealed").touch()
    os.utime(target / "ci-mtimes.tsv.sealed", ns=(OLD, OLD))
    assert "the target dir was built into since the last run; full rebuild" in ci_run(moved, target)
    assert (moved / "lib.rs").stat().st_mtime_ns != OLD
