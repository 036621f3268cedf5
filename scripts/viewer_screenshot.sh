#!/usr/bin/env bash
# A screenshot of the Rerun viewer without a GPU: records SCENE for 10 s, serves the recording
# with `rerun --serve-web` (the rerun-sdk of tests/crosscheck/requirements.txt, first on PATH),
# opens it in Debian's chromium through playwright-core (installed, pinned, into
# ${NEKTON_NODE:-/var/tmp/nekton-node}) and writes OUT.png after the viewer has drawn (40 s).
# Needs: `apt-get install chromium`, node and npm.
#   scripts/viewer_screenshot.sh SCENE OUT.png [NEKTON_BINARY] [extra `nekton run` flags...]
set -euo pipefail
scene=$(realpath "$1"); out=$(realpath -m "$2"); shift 2
cd "$(dirname "$0")/.."
if [[ $# -ge 1 ]]; then nekton=("$(realpath "$1")"); shift; else nekton=(cargo run --quiet --); fi
node_dir="${NEKTON_NODE:-/var/tmp/nekton-node}"
if [[ ! -d "$node_dir/node_modules/playwright-core" ]]; then
    mkdir -p "$node_dir"
    (cd "$node_dir" && npm install --no-save --silent playwright-core@1.64.1)
fi
work=$(mktemp -d)
trap 'kill "$server" 2>/dev/null || true; rm -rf "$work"' EXIT
"${nekton[@]}" run "$scene" --duration 10 --rrd "$work/run.rrd" --quiet "$@" > /dev/null
rerun --serve-web "$work/run.rrd" > "$work/rerun.log" 2>&1 &
server=$!
sleep 8
NODE_PATH="$node_dir/node_modules" node scripts/viewer_screenshot.js \
    "http://127.0.0.1:9090?url=rerun%2Bhttp%3A%2F%2Flocalhost%3A9876%2Fproxy" "$out" 40000
echo "wrote $out"
