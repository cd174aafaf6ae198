#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the dependencies, builds the reuleaux command, and runs the whole chain on the bundled
# mobile manipulator: its arm's reachability map (joint limits + self-collision), the inverse map,
# and where to park the robot so that its arm reaches four poses on a table without touching it,
# with pictures of a slice of the map and of the placement seen from above.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel "$(nproc)" --target reuleaux_cli
robot=data/robots/mobile_manipulator/mobile_manipulator.urdf
srdf=data/robots/mobile_manipulator/mobile_manipulator.srdf
out=build/demo
mkdir -p "$out"
rm -f "$out"/*.h5 "$out"/*.checkpoint

build/reuleaux info "$robot" --srdf "$srdf" --group arm
build/reuleaux map create "$robot" --srdf "$srdf" --group arm --tip arm_tool0 \
  --resolution 0.1 -o "$out/arm_reachability.h5"
build/reuleaux map plot "$out/arm_reachability.h5" --slice y=0 -o "$out/arm_slice.png"
build/reuleaux map inverse "$out/arm_reachability.h5" -o "$out/arm_inverse_reachability.h5"
build/reuleaux place --robot "$robot" --srdf "$srdf" --group arm \
  --irm "$out/arm_inverse_reachability.h5" --tasks data/tasks/table.yaml \
  --scene data/tasks/table_scene.yaml --method vertical -n 3 -o "$out/placement.json" \
  --plot "$out/placement.png"
