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
# Paper 004: what pitches SEAMOUR (docs/sealion.md): each force model's pitching moment about the
# robot's centre of mass, over the coast and the characteristic stroke, with Kirchhoff's added mass
# (the shipped scenes') and paper 004's strips in the acceleration form, the fitted values in both.
moments() { # scene, added_mass_model, folder
    "${nekton[@]}" run "scenes/$1.ron" --quiet --csv "$work/$3" --forces --record-hz 100 \
        --set "robots[seamour].params.added_mass_model=$2" > /dev/null
}
for m in Kirchhoff Strips; do moments p004_sealion_coast "$m" "coast_$m"; moments p004_sealion "$m" "stroke_$m"; done
y_label="pitching moment about the centre of mass, N m (> 0 nose down)"
series() { # kind, title, columns...
    local kind=$1 title=$2; shift 2
    local columns=()
    for c in "$@"; do
        case $c in
            added_mass/my) name="added mass";; buoyancy/my) name="buoyancy";; drag/my) name="body drag";;
            fin_drag/my) name="flippers' drag";; lift/my) name="flippers' lift";; *) name=$c;;
        esac
        columns+=(--y "$c" --label "$c=$name")
    done
    "${nekton[@]}" series "$work/${kind}_Kirchhoff/seamour_moments.csv" "$work/${kind}_Strips/seamour_moments.csv" "${columns[@]}" \
        --label "$work/${kind}_Kirchhoff/seamour_moments.csv=Kirchhoff" --label "$work/${kind}_Strips/seamour_moments.csv=paper 004's strips" \
        --y-label "$y_label" --title "$title" --name "p004_${kind}_moments" --out "$work/figures"
    cp "$work/figures/p004_${kind}_moments.png" docs/figures/
}
series coast "SEAMOUR coasting 5 deg nose up: each force model's pitching moment" \
    added_mass/my buoyancy/my drag/my fin_drag/my
series stroke "SEAMOUR's stroke: each force model's pitching moment" \
    added_mass/my buoyancy/my fin_drag/my lift/my
echo "figures in docs/figures; sweeps in $work"
