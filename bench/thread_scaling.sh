#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Scaling with threads, side by side: the UR5 map of BENCHMARKS.md (0.08 m, 1 m cube, 50 poses,
# limits + self-collision with the SRDF) built with --threads 1 on CPU 0, --threads 1 on CPU 1
# and --threads 2 on both, in alternating rounds. Reported: the wall times, the build's own time
# (the "built in" line), the ratio of one thread on CPU 0 to two threads, and the most two
# threads could give when the CPUs differ in speed (1 + T_cpu0 / T_cpu1). The maps must be
# identical, and so must `place` on them with either thread count.
#   usage: bench/thread_scaling.sh BUILD_DIR SHARED_DIR [ROUNDS]   (default 3 rounds)
set -euo pipefail
build=$1 shared=$2 rounds=${3:-3}
exe=$build/reuleaux
robot=$shared/robots/ur5
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args=("$robot/ur5.urdf" --srdf "$robot/ur5.srdf" --base base_link --tip tool0)
ms() { echo $(( ($2 - $1) / 1000000 )); }
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
sum0=0 sum2=0 sumb0=0 sumb2=0 ideal=0
for ((r = 1; r <= rounds; ++r)); do
  declare -A wall=() built=()
  for run in cpu0 cpu1 both; do
    case $run in
      cpu0) cpus=0 threads=1 ;;
      cpu1) cpus=1 threads=1 ;;
      both) cpus=0,1 threads=2 ;;
    esac
    start=$(date +%s%N)
    taskset -c "$cpus" "$exe" map create "${args[@]}" --resolution 0.08 --radius 1.0 \
      --threads "$threads" -o "$dir/$run.h5" >/dev/null 2>"$dir/$run.log"
    end=$(date +%s%N)
    wall[$run]=$(ms "$start" "$end")
    built[$run]=$(sed -n 's/^built in \([0-9.]*\) s.*/\1/p' "$dir/$run.log")
  done
  sum0=$((sum0 + wall[cpu0])) sum2=$((sum2 + wall[both]))
  echo "round $r: 1 thread on CPU 0 ${wall[cpu0]} ms (build ${built[cpu0]} s)," \
    "on CPU 1 ${wall[cpu1]} ms (build ${built[cpu1]} s), 2 threads ${wall[both]} ms" \
    "(build ${built[both]} s); ratio $(awk -v a="${wall[cpu0]}" -v b="${wall[both]}" 'BEGIN { printf "%.2f", a / b }')," \
    "build $(awk -v a="${built[cpu0]}" -v b="${built[both]}" 'BEGIN { printf "%.2f", a / b }')," \
    "at most $(awk -v a="${built[cpu0]}" -v b="${built[cpu1]}" 'BEGIN { printf "%.2f", 1 + a / b }')" \
    "(load $(cut -d' ' -f1 /proc/loadavg))"
  # The build record (/Reuleaux/build: time, threads) differs by design; every map dataset and
  # attribute must not.
  for run in cpu1 both; do
    h5diff --exclude-path /Reuleaux/build "$dir/cpu0.h5" "$dir/$run.h5" >/dev/null ||
      { echo "round $r: the maps of cpu0 and $run differ" >&2; exit 1; }
  done
done
echo "all rounds: wall ratio $(awk -v a="$sum0" -v b="$sum2" 'BEGIN { printf "%.2f", a / b }')," \
  "maps identical in every round"
cp "$dir/both.h5" "$dir/t2.h5"

# Placement on that map with 1 and 2 threads: the same bases, scores and solutions.
"$exe" map inverse "$dir/t2.h5" -o "$dir/irm.h5" >/dev/null
cat >"$dir/tasks.yaml" <<'EOF'
frame: world
tasks:
  - {name: a, position: [0.9, 0.2, 0.4], rpy: [0, 1.5708, 0]}
  - {name: b, position: [0.9, -0.2, 0.4], rpy: [0, 1.5708, 0]}
  - {name: c, position: [1.1, 0.0, 0.2], rpy: [3.1416, 0, 0]}
  - {name: d, position: [0.7, 0.0, 0.6], rpy: [0, 1.5708, 0.5]}
EOF
for t in 1 2; do
  "$exe" place --robot "${args[@]}" --irm "$dir/irm.h5" --tasks "$dir/tasks.yaml" --method pca -n 5 \
    --threads "$t" -o "$dir/place$t.json" >/dev/null
done
# Timings and the thread count are reported by design; everything else must agree.
strip() { /usr/bin/python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
def clean(x):
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items() if k not in ("seconds", "timing", "threads", "elapsed_s", "work")}
    if isinstance(x, list):
        return [clean(v) for v in x]
    return x
print(json.dumps(clean(d), sort_keys=True))' "$1"; }
if [ "$(strip "$dir/place1.json")" = "$(strip "$dir/place2.json")" ]; then
  echo "place: the same $(grep -o '"rank"' "$dir/place1.json" | wc -l) bases with 1 and 2 threads"
else
  echo "place: the results differ" >&2
  diff <(strip "$dir/place1.json") <(strip "$dir/place2.json") | head >&2
  exit 1
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
