#!/usr/bin/env bash
# The long checks, run by hand before a release or after a change to the step, with their numbers
# kept: the million-step soaks (tests/engine/soak.rs: a passive body's energy, the demo swimmer's
# memory; the suite runs them too) and the timed Ctrl-C latency at the link limit
# (tests/engine/limits.rs, ignored: a timed check is not CI's pass/fail). Writes their printed
# numbers and verdicts to docs/long_checks.md (or the file given), with the commit and the date.
#
#   scripts/long_checks.sh [OUT.md]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/long_checks.md}"
export CARGO_TARGET_DIR="${NEKTON_TARGET_DIR:-${CARGO_TARGET_DIR:-target}}"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
start=$(date +%s)
for filter in soak_ ctrl_c_stops_a_run_at_the_link_limit; do
    cargo test --workspace --test engine "$filter" -- --include-ignored --nocapture --test-threads 1 >>"$log" 2>&1 || status=$?
done
elapsed=$(( $(date +%s) - start ))
{
    echo "# Long checks"
    echo
    echo "The last output of \`scripts/long_checks.sh\` (the soaks of \`tests/engine/soak.rs\`, which the suite"
    echo "runs too, and the timed Ctrl-C check of \`tests/engine/limits.rs\`, which it does not): commit $(git rev-parse --short HEAD), $(date -u +%Y-%m-%d),"
    echo "$(nproc) cores, ${elapsed} s in all, exit status ${status}."
    echo
    echo '```text'
    grep -E '^(soak|Ctrl-C|test |test result)' "$log" || true
    echo '```'
} >"$out"
echo "wrote $out"
exit "$status"
