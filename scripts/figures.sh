#!/usr/bin/env bash
# Remakes every figure shipped in docs/figures from its sweeps (the files in sweeps/): the papers'
# curves of docs/reference.md's "Sweeps and figures". The sweeps go to WORKDIR (one folder each, kept, so that `nekton plot` can
# redraw them); the figures are copied into docs/figures.
# usage: scripts/figures.sh WORKDIR [NEKTON_BINARY]   (default binary: `cargo run --quiet --`)
set -euo pipefail
work=$(realpath -m "$1")
cd "$(dirname "$0")/.."
if [[ $# -ge 2 ]]; then nekton=("$(realpath "$2")"); else nekton=(cargo run --quiet --); fi
mkdir -p "$work"
plot() { "${nekton[@]}" plot "$@"; }

# Each sweep is a file in sweeps/ (its comment says what it is).
# Each sweep shows its progress bar and ETA on a terminal.
sweep() { echo "sweep $1"; "${nekton[@]}" sweep --from "sweeps/$1.ron" --out "$work/$1"; }
f000="robots[fish000].gait.frequency"
l000="$f000=tail-beat frequency f, Hz"

# Paper 000: speed against tail-beat frequency, with Table 3 before and after link optimisation.
sweep p000_frequency
plot "$work/p000_frequency" --x "$f000" --label "$l000" --reference docs/figures/p000_table3.csv --out "$work/figures"
cp "$work/figures/U_vs_robots_fish000__gait_frequency.png" docs/figures/p000_speed_against_frequency.png

# Paper 000: link lengths, the paper's, the optimum and equal links (twice: the fin's span kept, and
# its area kept).
links=(p000_links_paper p000_links_optimised p000_links_equal p000_links_equal_fin_area_kept)
for s in "${links[@]}"; do sweep "$s"; done
plot "${links[@]/#/$work/}" --x "$f000" --label "$l000" --reference docs/figures/p000_table3.csv --out "$work/links"
cp "$work/links/U_vs_robots_fish000__gait_frequency.png" docs/figures/p000_link_lengths.png

# Paper 002: speed against the stroke's power/recovery ratio, with the robot at R_F = 3.
sweep p002_stroke_ratio
plot "$work/p002_stroke_ratio" --x "robots[rower].gait.ratio" --label "robots[rower].gait.ratio=stroke ratio R_F, power to recovery speed" \
    --reference docs/figures/p002_table3.csv --out "$work/figures"
cp "$work/figures/U_vs_robots_rower__gait_ratio.png" docs/figures/p002_speed_against_stroke_ratio.png

# Paper 003: power and cost of transport against speed, both robots swept in frequency.
sweep p003_anguilliform_frequency
sweep p003_carangiform_frequency
for y in P_plus COT; do
    plot "$work/p003_anguilliform_frequency" "$work/p003_carangiform_frequency" --x U --y "$y" --out "$work/figures"
done
cp "$work/figures/P_plus_vs_U.png" docs/figures/p003_power_against_speed.png
cp "$work/figures/COT_vs_U.png" docs/figures/p003_cost_of_transport_against_speed.png
echo "figures in docs/figures; sweeps in $work"
