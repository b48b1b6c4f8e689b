#!/usr/bin/env bash
# Every test of the project, from a fresh clone: Rust unit and integration
# tests, then the Python tests that load the packaged FMUs with fmpy and
# check recordings with the rerun CLI. Sets up its own Python venv.
set -euo pipefail
cd "$(dirname "$0")/.."

venv="${AUV_VENV:-$HOME/.cache/auv-cosim/venv}"
if ! "$venv/bin/python" -c "import fmpy, rerun, pytest, numpy, libcosimpy" 2>/dev/null; then
    echo "== setting up the Python venv in $venv"
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --upgrade pip
    "$venv/bin/pip" install --quiet -r tests/python/requirements.txt
fi
export PATH="$venv/bin:$PATH"
# The Rust tests compare against fmpy and verify recordings through these.
export PYTHON="$venv/bin/python"
rerun analytics disable >/dev/null 2>&1 || true

echo "== packaging the FMUs (target/fmu/*.fmu)"
cargo run -q -p auv-harness -- package

echo "== Rust tests"
cargo test --workspace

echo "== Python tests (fmpy, rerun)"
cargo build -q -p auv-harness
python -m pytest tests/python -q
