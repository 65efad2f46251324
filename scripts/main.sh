#!/usr/bin/env bash
# Fresh-machine main job: install missing dependencies, build, then measure the bundled particles
# (assets/particles), abrade them by Firey's law to 2.5, 5, 10, 20 and 30 % mass loss, and run the
# shape study on them (indices and APSS asperity radii per level, figures, report), and run the
# paper's study small: a 48-particle LS-DEM triaxial test and its micromechanics at 0, 20 and 30 %
# abrasion, and the comparison figures (docs/examples/study_small.toml).
# Results go to ${1:-out}/ (on 2 cores: the build ~2.6 min, the work ~3.9 min; README). Each part's
# time is printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
elapsed() { printf '%d min %02d s' $((SECONDS / 60)) $((SECONDS % 60)); }
SECONDS=0
scripts/setup.sh
t_setup=$(elapsed); SECONDS=0
scripts/build.sh lsgrain_cli   # only what the main job runs (the tests build in scripts/test.sh)
t_build=$(elapsed); SECONDS=0
bin=${LSGRAIN_BUILD:-build}/apps/lsgrain/lsgrain
out=${1:-out}
mkdir -p "$out"
"$bin" shape assets/particles/*.stl --csv "$out/shape.csv" --json "$out/shape.json"
"$bin" abrade assets/particles/*.stl --out "$out/abrasion"
"$bin" study shapes assets/particles --out "$out/study" --grading docs/examples/grading_en13450_a.csv
/usr/bin/python3 scripts/plot_study.py "$out/study"
rm -rf "$out/study_triaxial"  # a fresh study (lsgrain study triaxial refuses a folder holding one)
"$bin" study triaxial docs/examples/study_small.toml --out "$out/study_triaxial"
/usr/bin/python3 scripts/plot_study_triaxial.py "$out/study_triaxial"
for level in "$out"/study_triaxial/A*/; do
  /usr/bin/python3 scripts/plot_triaxial.py "$level" && /usr/bin/python3 scripts/plot_micro.py "$level"
done
echo "lsgrain: fresh shapes in $out/shape.csv; abraded levels in $out/abrasion/ (abrasion.csv, one .vdb per particle with grids A00.0 ... A30.0, one mesh per level)"
echo "lsgrain: shape study in $out/study/: report.md, figures fig1a_psd.png fig1b_zingg.png fig4_cdfs.png fig6_ra.png ra/*.png, tables study.csv ra_histograms.csv psd.csv, meshes/*.ply with per-vertex curvature and r_a"
echo "lsgrain: the paper's study in $out/study_triaxial/: report.md, levels.csv/json (one row per abrasion level), figures fig9_study.png ... fig17_study.png"
echo "lsgrain: one triaxial run per level in $out/study_triaxial/A00.0/ A20.0/ A30.0/: timeseries.csv, summary.json, fig9_triaxial.png, vtk/*.pvd (ParaView), contacts/, analysis/ (micromechanics, fig13-17)"
echo "lsgrain: main job took: set-up $t_setup, build $t_build, work $(elapsed)"
