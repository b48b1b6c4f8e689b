#!/usr/bin/env bash
# The whole test suite (tests/run.sh) three times in a row with two CPU-burning processes
# beside it: a test that depends on timing shows itself here rather than at random in CI.
# The burners are stopped by their pid when the script ends, passes or fails (trap).
# Usage: bash tests/stress.sh [RUNS] (default 3); the environment is passed to tests/run.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=${1:-3}
burners=()
stop_burners() {
    for pid in "${burners[@]}"; do
        kill "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
    done
    burners=()
}
trap stop_burners EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

for _ in 1 2; do
    # A shell loop that never sleeps: one core's worth of load each.
    bash -c 'while :; do :; done' &
    burners+=("$!")
done
echo "stress: CPU burners ${burners[*]} beside $runs runs of tests/run.sh"

for k in $(seq 1 "$runs"); do
    start=$(date +%s)
    if ! bash tests/run.sh; then
        echo "stress: run $k of $runs FAILED after $(( $(date +%s) - start )) s"
        exit 1
    fi
    echo "stress: run $k of $runs passed in $(( $(date +%s) - start )) s"
done
echo "stress: all $runs runs passed under load"
