#!/bin/bash
# A size-series config (docs/validation.md, "Periodic cell: size"): docs/examples/triaxial_1000.toml
# with `count` N and `seed` S; periodic: [boundary] kind = "periodic", no wall_friction (a cell has
# no walls), time_step_factor 0.15 (the cell packs denser). Asset paths made absolute.
#   scripts/reference/size_series_config.sh walls|periodic N SEED > CONFIG.toml
#   lsgrain -j 1 triaxial CONFIG.toml --out RUN && lsgrain analyze RUN
set -euo pipefail
kind=${1:?walls or periodic}; n=${2:?particles}; seed=${3:?seed}
src=$(cd "$(dirname "$0")/../.." && pwd)
case $kind in walls|periodic) ;; *) echo "size_series_config.sh: kind must be walls or periodic, got $kind" >&2; exit 1 ;; esac
sed -e "s#\.\./\.\./assets#$src/assets#g" -e "s/^count = 1000 .*/count = $n/" -e "s/^seed = 1/seed = $seed/" "$src/docs/examples/triaxial_1000.toml" |
if [ "$kind" = periodic ]; then
  sed -e '/^wall_friction/d' -e 's/^\[isotropic\]/[boundary]\nkind = "periodic"\n[isotropic]/' -e 's/^time_step_factor = 0.2/time_step_factor = 0.15/'
else cat; fi
