#!/usr/bin/env bash
# Runs every shipped scene, and each paper scene and the swimmer again at half its dt, with the
# given nekton binary, writing each summary to OUTDIR/<scene>.txt (<scene>_half.txt at dt/2).
# Two such folders, from binaries before and after a change, are compared by
# scripts/compare_numbers.py: the before/after table a physics change reports.
# usage: scripts/scene_numbers.sh OUTDIR NEKTON_BINARY
set -euo pipefail
out=$(realpath -m "$1"); bin=$(realpath "$2")
cd "$(dirname "$0")/.."
mkdir -p "$out"
trap 'rm -f scenes/zz_half_*.ron' EXIT
for s in scenes/*.ron; do
  n=$(basename "$s" .ron)
  "$bin" run "$s" > "$out/$n.txt" 2>&1 || true
  case $n in p0*|swimmer)
    dt=$(grep -m1 -oP '^\s*dt:\s*\K[0-9.e-]+' "$s")
    half=$(python3 -c "print($dt / 2)")
    sed -E "0,/^(\s*)dt:\s*[0-9.e-]+/s//\1dt: $half/" "$s" > "scenes/zz_half_$n.ron"
    "$bin" run "scenes/zz_half_$n.ron" > "$out/${n}_half.txt" 2>&1 || true;;
  esac
done
