#!/usr/bin/env bash
# The LS-DEM benchmark matrix of docs/dem.md ("Speed"): `lsgrain bench dem` on YADE's packings,
# N = 100, 500, 1000 on 1 and 2 threads; per (N, threads) one YADE LS-DEM run (deepest law, 2000
# nodes) in the same invocation as ours, then our deepest and node laws at 2000 and 1000 nodes,
# each as a ratio to that YADE run. Prints a Markdown table (and the raw lines to OUT.log).
#   [THREADS="1 2"] scripts/bench_dem.sh [LSGRAIN] [OUT]   (defaults: build/apps/lsgrain/lsgrain, bench_dem)
set -euo pipefail
cli=${1:-build/apps/lsgrain/lsgrain} out=${2:-bench_dem}
: > "$out.log"
echo "| N | threads | law | nodes | steps | ms/step | particle-steps/s | × YADE | engine KB/body | peak RSS MB |"
echo "|---|---|---|---|---|---|---|---|---|---|"
row() {  # N threads law nodes yade-particle-steps/s, from our line
  local line=$1
  local steps ms pss kb rss
  steps=$(sed -E 's/.*: ([0-9]+) steps in.*/\1/' <<<"$line"); ms=$(sed -E 's/.* ([0-9.]+) ms\/step.*/\1/' <<<"$line")
  pss=$(sed -E 's/.* ([0-9]+) particle-steps\/s.*/\1/' <<<"$line"); kb=$(sed -E 's/.*engine state ([0-9.]+) KB.*/\1/' <<<"$line")
  rss=$(sed -E 's/.*peak ([0-9]+) MB.*/\1/' <<<"$line")
  echo "| $2 | $3 | $4 | $5 | $steps | $ms | $pss | $(awk -v a="$pss" -v b="$6" 'BEGIN {printf "%.1f", a / b}') | $kb | $rss |"
}
for n in 100 500 1000; do
  for t in ${THREADS:-1 2}; do
    log=$("$cli" bench dem --n $n --threads $t 2>&1) || { echo "bench failed: $log" >&2; exit 1; }
    echo "$log" >> "$out.log"
    yade=$(grep '^YADE LS-DEM' <<<"$log")
    ypss=$(sed -E 's/.* ([0-9]+) particle-steps\/s.*/\1/' <<<"$yade"); yms=$(sed -E 's/.*: ([0-9.]+) ms\/step.*/\1/' <<<"$yade")
    yrss=$(sed -E 's/.*peak RSS ([0-9]+) MB.*/\1/' <<<"$yade")
    echo "| $n | $t | YADE (deepest) | 2000 | | $yms | $ypss | 1 | | $yrss |"
    row "$(grep '^lsgrain (' <<<"$log")" $n $t deepest 2000 "$ypss"
    for spec in "deepest 1000" "node 2000" "node 1000"; do
      set -- $spec
      log=$("$cli" bench dem --n $n --threads $t --no-yade --law $1 --nodes $2 2>&1) || { echo "bench failed: $log" >&2; exit 1; }
      echo "$log" >> "$out.log"
      row "$(grep '^lsgrain (' <<<"$log")" $n $t $1 $2 "$ypss"
    done
  done
done
