#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# 4-D maps of the UR5 (with its SRDF, self-collision), the MH5 (no collision) and the Panda (SRDF,
# self-collision): build time and peak memory, file size, and the accuracy against exact IK on
# both pose sets (100,000 poses each, seed 1). The exact answer is the arm's own solver (the Panda:
# numeric IK, which goes on past colliding configurations), also where the map's edge was decided
# by another (panda_edge: the shoulder closed form).
#   usage: bench/map4d_accuracy.sh REULEAUX_BINARY SHARED_ROBOTS_DIR OUT_DIR [NAME...]
set -euo pipefail
exe="$1"
robots="$2"
out="$3"
shift 3
mkdir -p "$out"
ur5=("$robots/ur5/ur5.urdf" --srdf "$robots/ur5/ur5.srdf" --base base_link --tip tool0)
mh5=("$robots/motoman_mh5/motoman_mh5.urdf" --base base_link --tip link_t --no-collision)
panda=("$robots/panda/panda.urdf" --srdf "$robots/panda/panda.srdf" --base panda_link0
       --tip panda_link8)
declare -A runs=(
  [ur5_default]="ur5"
  [ur5_fine]="ur5 --resolution 0.035 --tilt-step 4 --per-cell 4"
  [mh5_default]="mh5"
  [mh5_fine]="mh5 --resolution 0.035 --tilt-step 4 --per-cell 4"
  [mh5_finer]="mh5 --resolution 0.025 --tilt-step 3 --per-cell 4"
  [mh5_fine_dense]="mh5 --resolution 0.035 --tilt-step 4 --per-cell 8"
  [mh5_030]="mh5 --resolution 0.03 --tilt-step 4 --per-cell 6"
  [mh5_030_dense]="mh5 --resolution 0.03 --tilt-step 4 --per-cell 7"
  [panda_coarse]="panda --resolution 0.06 --tilt-step 8 --roll-step 45 --per-cell 4"
  [panda_edge]="panda --resolution 0.06 --tilt-step 8 --roll-step 45 --per-cell 4 --ik shoulder --split-edges off"
)
names=("$@")
if [[ ${#names[@]} -eq 0 ]]; then
  names=(ur5_default ur5_fine mh5_default mh5_fine mh5_finer mh5_fine_dense mh5_030 panda_coarse
    panda_edge)
fi
for name in "${names[@]}"; do
  read -r robot extra <<<"${runs[$name]}"
  declare -n args="$robot"
  file="$out/$name.h5"
  echo "== $name: ${runs[$name]} (load $(cut -d' ' -f1-3 /proc/loadavg))"
  # shellcheck disable=SC2086
  /usr/bin/time -f "build: %e s wall, %U s user, %M KB peak" \
    "$exe" map create "${args[@]}" --type 4d $extra -o "$file" 2>&1 | grep -E "^(map|built|build|wrote)"
  echo "file: $(du -h "$file" | cut -f1)"
  "$exe" map evaluate "$file" "${args[@]}" --samples 100000 |
    grep -E "poses|accuracy|precision|recall|false pos"
done
