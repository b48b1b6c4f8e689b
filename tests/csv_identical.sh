#!/usr/bin/env bash
# Shows that a change keeps every shipped scenario's CSV byte-identical.
#
#   bash tests/csv_identical.sh write DIR   # run every scenarios/*.toml, CSVs into DIR
#   bash tests/csv_identical.sh check DIR   # run them again and cmp each CSV with DIR's
#
# Write the baseline on the commit before the change (a second worktree:
# `git worktree add ../base main`, then `bash ../base/tests/csv_identical.sh write ../csv-base`),
# check on the change (docs/testing.md). Each scenario runs with `auv-cosim run SCENARIO
# --no-rrd --csv`; a scenario with a [sweep] table also runs its campaign (`auv-cosim sweep
# --samples 8`), whose table is compared too. `check` fails on the first missing or different
# file and names it. Two trees that share a CARGO_TARGET_DIR share their builds: touch the
# changed sources (or use a target directory per tree) so that each runs its own code.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
    echo "usage: $0 write|check DIR" >&2
    exit 2
}
[[ $# -eq 2 ]] || usage
mode="$1"
case "$mode" in
    write) out="$2"; mkdir -p "$out" ;;
    check) baseline="$2"; out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT ;;
    *) usage ;;
esac
out="$(cd "$out" && pwd)"

cargo build -q -p auv-harness
bin="$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')/debug/auv-cosim"

files=()
for scenario in scenarios/*.toml; do
    name="$(basename "$scenario" .toml)"
    "$bin" run "$scenario" --no-rrd --csv "$out/$name.csv" >/dev/null 2>&1 ||
        { echo "$scenario: auv-cosim run failed" >&2; exit 1; }
    files+=("$name.csv")
    if grep -q '^\[sweep\]' "$scenario"; then
        "$bin" sweep "$scenario" --samples 8 --threads 2 --out "$out/$name.sweep.csv" >/dev/null 2>&1 ||
            { echo "$scenario: auv-cosim sweep failed" >&2; exit 1; }
        files+=("$name.sweep.csv")
    fi
done

if [[ "$mode" == write ]]; then
    echo "wrote ${#files[@]} CSVs to $out"
    exit 0
fi
for f in "${files[@]}"; do
    [[ -f "$baseline/$f" ]] || { echo "$baseline/$f: missing from the baseline" >&2; exit 1; }
    cmp "$baseline/$f" "$out/$f" || { echo "$f differs from $baseline/$f" >&2; exit 1; }
done
extra="$(comm -23 <(ls "$baseline" | sort) <(printf '%s\n' "${files[@]}" | sort))"
[[ -z "$extra" ]] || { echo "in the baseline but not produced now: $extra" >&2; exit 1; }
echo "${#files[@]} CSVs identical to $baseline"
