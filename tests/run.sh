#!/usr/bin/env bash
# Every test of the project, from a fresh clone: Rust unit and integration
# tests, then the Python tests that load the packaged FMUs with fmpy, check
# recordings with the rerun CLI and drive the master through the Python
# package auv_cosim (installed here from harness/python). Sets up its own
# Python venv.
set -euo pipefail
cd "$(dirname "$0")/.."

venv="${AUV_VENV:-$HOME/.cache/auv-cosim/venv}"
if ! "$venv/bin/python" -c "import fmpy, rerun, pytest, numpy, libcosimpy, ecospy, maturin, pandas, dask, distributed, gymnasium" 2>/dev/null; then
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

echo "== the core (what the Python extension links) depends on no CLI and no Rerun SDK"
core_tree="$(cargo tree -q -p auv-cosim-core -e normal,build --prefix none)"
if grep -E '^(clap|indicatif|rerun)[ -]' <<<"$core_tree"; then
    echo "auv-cosim-core depends on the crates above (see cargo tree -p auv-cosim-core -i <crate>)" >&2
    exit 1
fi

echo "== Rust tests"
cargo test --workspace

echo "== Python tests (fmpy, rerun, auv_cosim)"
cargo build -q -p auv-harness
# The release build of the extension goes to $CARGO_TARGET_DIR like every other build.
"$venv/bin/pip" install --quiet --no-build-isolation --no-deps --force-reinstall ./harness/python
python -m pytest tests/python -q --durations=15
