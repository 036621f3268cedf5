#!/usr/bin/env bash
# Remakes every figure shipped in docs/figures from its sweeps: the papers' curves of the README's
# "Sweeps and figures". The sweeps go to WORKDIR (one folder each, kept, so that `nekton plot` can
# redraw them); the figures are copied into docs/figures.
# usage: scripts/figures.sh WORKDIR [NEKTON_BINARY]   (default binary: `cargo run --quiet --`)
set -euo pipefail
work=$(realpath -m "$1")
cd "$(dirname "$0")/.."
if [[ $# -ge 2 ]]; then nekton=("$(realpath "$2")"); else nekton=(cargo run --quiet --); fi
mkdir -p "$work"
sweep() { local out="$work/$1"; shift; "${nekton[@]}" sweep "$@" --out "$out" --quiet; }
plot() { "${nekton[@]}" plot "$@"; }

# Paper 000: speed against tail-beat frequency, with Table 3 before and after link optimisation.
f000="robots[fish000].gait.frequency"
sweep p000 scenes/p000_three_link_fish.ron --set "$f000=0.5:2.0:0.25"
plot "$work/p000" --x "$f000" --reference docs/figures/p000_table3.csv --out "$work/figures"
cp "$work/figures/U_vs_robots_fish000__gait_frequency.png" docs/figures/p000_speed_against_frequency.png

# Paper 000: link lengths. The scene's (the paper's Table 1: 0.10 : 0.07 : 0.03 m), the optimum of
# `nekton optimise-links` for 3 links (eq. 8, rigid-body fitting: 0.0906 : 0.0687 : 0.0406 m), and
# equal links over the same 0.2 m, each part otherwise the same (masses, widths, depths, the fin's
# span and thickness, so that the fin's area grows with its chord), and equal links with the fin's
# area kept (its span 0.08 x 0.03 / 0.066667 = 0.036 m).
p="robots[fish000].params"
lengths() { echo --set "$p.segments[0].length=$1" --set "$p.segments[1].length=$2" --set "$p.caudal_fin.chord=$3"; }
f="$f000=0.5:1.5:0.1"
mkdir -p "$work/links"
sweep links/paper_lengths scenes/p000_three_link_fish.ron --set "$f"
sweep links/optimised_eq8 scenes/p000_three_link_fish.ron $(lengths 0.0906 0.0687 0.0406) --set "$f"
sweep links/equal_links scenes/p000_three_link_fish.ron $(lengths 0.066667 0.066667 0.066667) --set "$f"
sweep links/equal_links_fin_area_kept scenes/p000_three_link_fish.ron $(lengths 0.066667 0.066667 0.066667) \
    --set "$p.caudal_fin.span=0.036" --set "$f"
plot "$work/links/paper_lengths" "$work/links/optimised_eq8" "$work/links/equal_links" \
    "$work/links/equal_links_fin_area_kept" --x "$f000" --reference docs/figures/p000_table3.csv --out "$work/links"
cp "$work/links/U_vs_robots_fish000__gait_frequency.png" docs/figures/p000_link_lengths.png

# Paper 002: speed against the stroke's power/recovery ratio, with the robot at R_F = 3.
sweep p002 scenes/p002_labriform_rower.ron --set "robots[rower].gait.ratio=1.0:5.0:0.5"
plot "$work/p002" --x "robots[rower].gait.ratio" --reference docs/figures/p002_table3.csv --out "$work/figures"
cp "$work/figures/U_vs_robots_rower__gait_ratio.png" docs/figures/p002_speed_against_stroke_ratio.png

# Paper 003: power and cost of transport against speed, both robots swept in frequency.
sweep p003_anguilliform scenes/p003_anguilliform.ron --set "robots[anguilliform].gait.frequency=0.5:3.0:0.25"
sweep p003_carangiform scenes/p003_carangiform.ron --set "robots[carangiform].gait.frequency=0.5:3.0:0.25"
for y in P_plus COT; do
    plot "$work/p003_anguilliform" "$work/p003_carangiform" --x U --y "$y" --out "$work/figures"
done
cp "$work/figures/P_plus_vs_U.png" docs/figures/p003_power_against_speed.png
cp "$work/figures/COT_vs_U.png" docs/figures/p003_cost_of_transport_against_speed.png
echo "figures in docs/figures; sweeps in $work"
