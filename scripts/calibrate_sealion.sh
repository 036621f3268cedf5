#!/usr/bin/env bash
# The sea lion's calibration (issue 12, docs/calibration.md "The sea lion"): fits the four values
# paper 004 fitted (the main body's mass with the water inside it, its heave added mass, its
# buoyancy offset, a factor on its strips' heave drag) to the robot's per-cycle table of the
# characteristic stroke with pelvis actuation, then runs the held-out cases (C4, C5 on the
# characteristic stroke, C6 on both manoeuvres) with the fitted set and prints them beside the
# paper's. About 6 minutes on two cores.
# usage: scripts/calibrate_sealion.sh OUTDIR NEKTON_BINARY
set -euo pipefail
out=$(realpath -m "$1"); bin=$(realpath "$2")
cd "$(dirname "$0")/.."
fits=(
  --fit 'robots[seamour].params.main_body.mass=4.5:9.0'
  --fit 'robots[seamour].params.main_body.added_mass[2]=5:60'
  --fit 'robots[seamour].params.buoyancy_offset=0:0.03'
  --fit 'robots[seamour].params.main_body.heave_drag_scale=0.25:4'
)
"$bin" calibrate scenes/p004_sealion_pelvis.ron --objective cycles \
  --target scenes/targets/p004_cs_pelvis_robot_cycles.csv "${fits[@]}" --budget 400 --seed 1 \
  --out "$out" --quiet | tee "$out.log"
sets=()
while read -r path value; do sets+=(--set "$path=$value"); done < <(grep -oP '^  \K\S+ = \S+' "$out.log" | sed 's/ = / /')
"$bin" run scenes/p004_sealion.ron --quiet "${sets[@]}" --csv "$out/held_out_cs" > /dev/null
for m in pitch yaw; do
  "$bin" run "scenes/p004_sealion_${m}_manoeuvre.ron" --quiet "${sets[@]}" --csv "$out/held_out_$m" > /dev/null
done
python3 - "$out" <<'PY'
import csv, math, sys
out = sys.argv[1]
cycles = list(csv.DictReader(open(f"{out}/held_out_cs/seamour_cycles.csv")))
def row(case, what, paper, sim, band):
    err = (sim - paper) / paper
    print(f"{case}  {what:<34} paper {paper:8.3f}  fitted model {sim:8.3f}  {100 * err:+7.1f} %  band +-{band} %  {'in' if abs(err) <= band / 100 else 'OUT'}")
for c, paper in zip(cycles, [0.15, 0.26, 0.27]):
    row("C4", f"mean |V| in cycle {int(c['cycle']) + 1}, m/s", paper, float(c["mean_speed"]), 30)
row("C5", "surge after three cycles, m", 1.79, sum(float(c["surge"]) for c in cycles), 20)
for m, paper in [("pitch", 42.4), ("yaw", 34.8)]:
    r = list(csv.DictReader(open(f"{out}/held_out_{m}/seamour.csv")))[-1]
    qw, qx, qy, qz = (float(r[k]) for k in ("qw", "qx", "qy", "qz"))
    xz, xy, xx = 2 * (qx * qz - qw * qy), 2 * (qx * qy + qw * qz), 1 - 2 * (qy * qy + qz * qz)
    turned = math.degrees(math.asin(xz)) if m == "pitch" else math.degrees(math.atan2(xy, xx))
    row("C6", f"final |{m}| after the manoeuvre, deg", paper, abs(turned), 25)
PY
