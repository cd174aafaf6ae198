#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds what the viewer tests show: a reachability map of the UR5 (the real one from the shared
# robots when present, else the bundled UR5-like arm), its inverse and capability maps, and a placement result for
# three tasks on a bench; records the expected counts in fixtures.json.
# Usage: make_fixtures.sh REULEAUX SHARED_DIR SOURCE_DIR OUT_DIR
set -euo pipefail
bin=$1 shared=$2 src=$3 out=$4
mkdir -p "$out"
rm -f "$out"/*.h5 "$out"/*.checkpoint "$out"/placement.json "$out"/fixtures.json
if [ -f "$shared/robots/ur5/ur5.urdf" ]; then
  urdf=$shared/robots/ur5/ur5.urdf meshes=true
else
  echo "note: $shared/robots/ur5 not found; using the bundled UR5-like arm (no meshes)"
  urdf=$src/data/robots/ur5_like/ur5_like.urdf meshes=false
fi
tasks=$src/tests/viewer/data/ur5_tasks.yaml
scene=$src/tests/viewer/data/ur5_scene.yaml
"$bin" map create "$urdf" --base base_link --tip tool0 --resolution 0.15 -o "$out/reachability.h5" >/dev/null
"$bin" map inverse "$out/reachability.h5" -o "$out/inverse_reachability.h5" >/dev/null
"$bin" map capability "$out/reachability.h5" -o "$out/capability.h5" >/dev/null
"$bin" place --robot "$urdf" --base base_link --tip tool0 --irm "$out/inverse_reachability.h5" \
  --tasks "$tasks" --scene "$scene" -n 3 -o "$out/placement.json" >/dev/null
count() { "$bin" map info "$1" | sed -n 's/^spheres: *\([0-9]*\) .*/\1/p'; }
forward=$(count "$out/reachability.h5")
inverse=$(count "$out/inverse_reachability.h5")
cones=$("$bin" map info "$out/capability.h5" | sed -n 's/^shapes: *\([0-9]*\) .*/\1/p')
links=$(grep -c '<link ' "$urdf")
cat > "$out/fixtures.json" <<JSON
{"urdf": "$urdf", "base": "base_link", "tip": "tool0", "tasks": "$tasks", "scene": "$scene",
 "forward_spheres": $forward, "inverse_spheres": $inverse,
 "spheres": $((forward + inverse)), "cones": $cones, "links": $links, "meshes": $meshes}
JSON
echo "fixtures in $out: $forward + $inverse spheres, $links links"
