#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Wall time of `reuleaux map create` as 1 and as 2 MPI ranks of one thread each, side by side, on
# the Panda (numeric IK, self-collision); each rank's CPU time (/usr/bin/time), and the traffic
# rank 0 received. Usage: bench/mpi_map_scaling.sh BUILD_DIR SHARED_DIR [build options...]
#   default options: --resolution 0.08 --radius 1.0 (the Panda map of BENCHMARKS.md)
set -euo pipefail
build=$1 shared=$2
shift 2
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(--resolution 0.08 --radius 1.0)
exe=$build/reuleaux
robot=$shared/robots/panda
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for np in 1 2; do
  start=$(date +%s%N)
  mpirun --allow-run-as-root --oversubscribe --bind-to none -np "$np" /usr/bin/time -f "cpu: %U s user, %S s sys" \
    "$exe" map create "$robot/panda.urdf" --srdf "$robot/panda.srdf" --base panda_link0 \
    --tip panda_link8 "${opts[@]}" --threads 1 -o "$dir/np$np.h5" >"$dir/np$np.out" 2>"$dir/np$np.err"
  end=$(date +%s%N)
  echo "-np $np --threads 1: $(((end - start) / 1000000)) ms wall (load $(cut -d' ' -f1 /proc/loadavg))"
  grep -hE "^(ranks|built in|cpu)" "$dir/np$np.out" "$dir/np$np.err"
done
h5diff --exclude-path /Reuleaux/build "$dir/np1.h5" "$dir/np2.h5" && echo "files: identical maps"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
