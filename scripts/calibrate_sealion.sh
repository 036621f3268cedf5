#!/usr/bin/env bash
# The sea lion's calibration (docs/calibration.md, "The sea lion"): fits the four values paper 004
# fitted (the main body's mass with the water inside it, its heave added mass, its buoyancy
# offset, a factor on its strips' heave drag) to the robot's first two cycles of the
# characteristic stroke (scenes/targets/p004_cs_robot_cycles_1_2.csv: max and mean |V|, final
# pitch, max and mean pitch rate), from paper 004's Table 1 values (and docs/sealion.md's 2 mm
# offset); then runs what is held out with the fitted set (the third cycle, the surge and the
# heave, both manoeuvres) and prints it beside the paper's. MODEL is the sea lion's
# `added_mass_model`: Kirchhoff (default, the shipped scenes' fit) or Strips (paper 004's own).
# About 3 minutes on two cores.
# usage: scripts/calibrate_sealion.sh OUTDIR NEKTON_BINARY [MODEL]
set -euo pipefail
out=$(realpath -m "$1"); bin=$(realpath "$2"); model=${3:-Kirchhoff}
cd "$(dirname "$0")/.."
mkdir -p "$out"
# The start: the shipped scene with Table 1's values in place of the fitted ones.
sed -e 's/mass: 7.010, cd: (0.2, 0.0, 0.0), heave_drag_scale: 3.446,/mass: 6.08, cd: (0.2, 0.0, 0.0), heave_drag_scale: 1.0,/' \
    -e 's/added_mass: (1.17, 21.26, 59.78),/added_mass: (1.17, 21.26, 25.51),/' \
    -e 's/buoyancy_offset: 0.01959,/buoyancy_offset: 0.002,/' \
    -e "s/added_mass_model: Kirchhoff,/added_mass_model: $model,/" scenes/p004_sealion.ron > "$out/start.ron"
fits=(
  --fit 'robots[seamour].params.main_body.mass=4.5:9.0'
  --fit 'robots[seamour].params.main_body.added_mass[2]=5:60'
  --fit 'robots[seamour].params.buoyancy_offset=0:0.03'
  --fit 'robots[seamour].params.main_body.heave_drag_scale=0.25:4'
)
"$bin" calibrate "$out/start.ron" --objective cycles --target scenes/targets/p004_cs_robot_cycles_1_2.csv \
  "${fits[@]}" --budget 400 --seed 1 --out "$out/fit" --quiet | tee "$out/fit.log"
sets=(--set "robots[seamour].params.added_mass_model=$model")
while read -r path value; do sets+=(--set "$path=$value"); done < <(grep -oP '^  \K\S+ = \S+' "$out/fit.log" | sed 's/ = / /')
"$bin" run scenes/p004_sealion.ron --quiet "${sets[@]}" --csv "$out/held_out_cs" > /dev/null
for m in pitch yaw; do
  "$bin" run "scenes/p004_sealion_${m}_manoeuvre.ron" --quiet "${sets[@]}" --csv "$out/held_out_$m" > /dev/null
done
python3 - "$out" <<'PY'
import csv, sys
out = sys.argv[1]
def row(case, what, paper, sim, band):
    err = (sim - paper) / paper
    print(f"{case}  {what:<44} paper {paper:8.3f}  fitted {sim:8.3f}  {100 * err:+7.1f} %  band +-{band} %  {'in' if abs(err) <= band / 100 else 'OUT'}")
cycles = list(csv.DictReader(open(f"{out}/held_out_cs/seamour_cycles.csv")))
third = cycles[2]
for name, column, paper in [("max |V|", "max_speed", 0.36), ("mean |V|", "mean_speed", 0.27),
                            ("final pitch", "final_pitch_deg", 42.16), ("max pitch rate", "max_pitch_rate_deg_s", 15.16),
                            ("mean pitch rate", "mean_pitch_rate_deg_s", 4.82)]:
    row("C4", f"{name} in cycle 3", paper, float(third[column]), 30)
row("C5", "surge after three cycles, m", 1.79, sum(float(c["surge"]) for c in cycles), 20)
row("C5", "heave after three cycles, m", 0.73, sum(float(c["heave"]) for c in cycles), 40)
for m, columns, papers in [("pitch", ("final_pitch_deg", "max_pitch_rate_deg_s", "mean_pitch_rate_deg_s"), (42.40, 42.8, 10.6)),
                           ("yaw", ("final_yaw_deg", "peak_yaw_rate_deg_s", "mean_yaw_rate_deg_s"), (34.80, 24.63, 8.70))]:
    c = list(csv.DictReader(open(f"{out}/held_out_{m}/seamour_cycles.csv")))[0]
    for name, column, paper in zip(("final angle", "max rate", "mean rate"), columns, papers):
        row("C6", f"{m} manoeuvre's {name} over 4 s", paper, abs(float(c[column])), 25)
PY
