#!/usr/bin/env bash
# Benchmark: LIGGGHTS with our styles (lsgrain-liggghts triaxial, 1, 2, ... ranks)
# against our engine (lsgrain triaxial, 1 thread) on the same triaxial run, in one invocation:
# particle-steps/s of each, the ratio to our engine, peak memory per rank, and whether the
# outputs are the same bytes. Weak scaling: --weak runs N particles per rank.
#   scripts/bench_liggghts.sh [--particles N] [--ranks "1 2"] [--strain E] [--mode deepest|node] [--nodes K] [--weak]
# Defaults: 500 particles of the bundled ballast (docs/examples/triaxial_1000.toml otherwise),
# to eps1 = 0.01 (compression, then 1 % of shear). Needs a built tree (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${LSGRAIN_BUILD:-build}
n=500 ranks="1 2" strain=0.01 mode=deepest nodes=1000 weak=0
while [ $# -gt 0 ]; do
  case $1 in
    --particles) n=$2; shift 2;; --ranks) ranks=$2; shift 2;; --strain) strain=$2; shift 2;;
    --mode) mode=$2; shift 2;; --nodes) nodes=$2; shift 2;; --weak) weak=1; shift;;
    *) echo "bench_liggghts: unknown option $1" >&2; exit 2;;
  esac
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
config() {  # count -> a config in $work
  sed -e "s#\.\./\.\./assets#$PWD/assets#g" -e "s/^count = .*/count = $1/" -e "s/^axial_strain = .*/axial_strain = $strain/" \
      -e "s/^mode = .*/mode = \"$mode\"/" -e "s/^nodes = .*/nodes = $nodes/" docs/examples/triaxial_1000.toml > "$work/c$1.toml"
  [ "$mode" = node ] && sed -i -e 's/^kn = .*/kn = 1e5/' -e 's/^ks = .*/ks = 1e5/' -e 's/^time_step_factor = .*/time_step_factor = 0.03/' "$work/c$1.toml"
  echo "$work/c$1.toml"
}
rate() { grep -o '[0-9]* particle-steps/s' "$1" | awk '{print $1}'; }
echo "bench_liggghts: $mode law, $nodes nodes per shape, to eps1 = $strain; $(nproc) cores"
base=$(config $n)
/usr/bin/time -f "%M" -o "$work/ours.mem" "$build/apps/lsgrain/lsgrain" -j 1 triaxial "$base" --out "$work/ours" > "$work/ours.log"
r0=$(rate "$work/ours.log")
printf "%-34s %8s particles %10s particle-steps/s  %7s MB peak\n" "lsgrain triaxial -j 1" "$n" "$r0" "$(( $(cat "$work/ours.mem") / 1024 ))"
for np in $ranks; do
  m=$n; [ $weak = 1 ] && m=$(( n * np ))
  c=$(config $m)
  # each rank's peak memory (OpenMPI names the rank in OMPI_COMM_WORLD_RANK)
  mpirun -np $np bash -c '/usr/bin/time -f "%M" -o "$0.$OMPI_COMM_WORLD_RANK" "$@"' "$work/lig$np.mem" \
    "$build/apps/liggghts/lsgrain-liggghts" triaxial "$c" --out "$work/lig$np" > "$work/lig$np.log" 2>&1 || { tail -3 "$work/lig$np.log"; exit 1; }
  r=$(rate "$work/lig$np.log")
  mem=$(cat "$work/lig$np.mem."* 2>/dev/null | sort -n | tail -1)
  same="-"
  [ $m = $n ] && { diff -rq -x checkpoint.bin -x liggghts "$work/ours" "$work/lig$np" > /dev/null && same="same bytes" || same="outputs differ"; }
  printf "%-34s %8s particles %10s particle-steps/s  %7s MB peak per rank; %s x ours; %s\n" "lsgrain-liggghts triaxial -np $np" "$m" "$r" \
         "$(( ${mem:-0} / 1024 ))" "$(awk -v a=$r -v b=$r0 'BEGIN {printf "%.2f", a / b}')" "$same"
done
