#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# `mpirun -np N reuleaux map evaluate` and `collision analyse` against single-process runs.
# Usage: mpi_commands.sh CASE REULEAUX MPIEXEC ROBOT.urdf WORK_DIR   (exit 77: skipped)
#   evaluate   -np 2 and -np 3 (1 thread each) and -np 2 --threads 2 print the single-process
#              report (text and JSON, but for the time and the ranks line) and record the same
#              evaluation in the map file (h5diff)
#   collision  the same runs write the single-process allowed-collision file, byte for byte, and
#              print its report
#   errors     a map file missing on one rank, and one rank with other options, stop the job with
#              the rank's message and leave no output
set -uo pipefail
case=$1 exe=$2 mpiexec=$3 urdf=$4 dir=$5
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -e "$urdf" ] || { echo "skipped: $urdf is absent"; exit 77; }
rm -rf "$dir" && mkdir -p "$dir"
# Root in CI containers; more ranks than cores on small machines; threads free to use every core.
launch=("$mpiexec" --allow-run-as-root --oversubscribe --bind-to none)
runs=("np2 2 1" "np3 3 1" "np2t2 2 2")

# A small map to evaluate.
make_map() {
  "$exe" map create "$urdf" --resolution 0.2 --radius 0.9 --samples fibonacci:16 --threads 2 \
    -o "$dir/map.h5" >"$dir/map.out" 2>&1 || fail "map create: $(cat "$dir/map.out")"
}

# The report without what may differ between runs: the time and the process layout.
report() { grep -Ev '^(time: |ranks: [0-9]+, threads: )' "$1"; }
json_report() { jq -S 'del(.seconds, .processes)' "$1"; }

# The ranks line on standard output, and the other ranks' share on standard error.
check_shared() {  # check_shared NAME NP THREADS
  local name=$1 np=$2 threads=$3
  grep -q "^ranks: $np, threads: $threads$" "$dir/$name.out" ||
    fail "$name: no ranks line: $(cat "$dir/$name.out")"
  grep -Eq "^ranks: [1-9][0-9]* chunks from the other ranks" "$dir/$name.err" ||
    fail "$name: the other ranks computed nothing: $(cat "$dir/$name.err")"
}

case $case in
evaluate)
  make_map
  eval_opts=(--samples 3000 --seed 7)
  cp "$dir/map.h5" "$dir/ref.h5"
  "$exe" map evaluate "$dir/ref.h5" "$urdf" "${eval_opts[@]}" --threads 2 --record \
    >"$dir/ref.out" 2>"$dir/ref.err" || fail "single-process evaluation: $(cat "$dir/ref.err")"
  grep -q "^ranks: " "$dir/ref.out" && fail "a single process printed a ranks line"
  "$exe" map evaluate "$dir/map.h5" "$urdf" "${eval_opts[@]}" --threads 2 --json \
    >"$dir/ref.json" 2>"$dir/ref.json.err" || fail "single-process JSON: $(cat "$dir/ref.json.err")"
  grep -q '"true_positive": [1-9]' "$dir/ref.json" || fail "nothing reached: $(cat "$dir/ref.json")"
  for run in "${runs[@]}"; do
    read -r name np threads <<<"$run"
    cp "$dir/map.h5" "$dir/$name.h5"
    "${launch[@]}" -np "$np" "$exe" map evaluate "$dir/$name.h5" "$urdf" "${eval_opts[@]}" \
      --threads "$threads" --record >"$dir/$name.out" 2>"$dir/$name.err" ||
      fail "-np $np --threads $threads: $(cat "$dir/$name.err")"
    check_shared "$name" "$np" "$threads"
    diff <(report "$dir/ref.out" | sed "s|$dir/ref.h5|MAP|") \
      <(report "$dir/$name.out" | sed "s|$dir/$name.h5|MAP|") >"$dir/$name.diff" ||
      fail "-np $np --threads $threads: another report: $(cat "$dir/$name.diff")"
    h5diff "$dir/ref.h5" "$dir/$name.h5" >"$dir/$name.h5diff" 2>&1 ||
      fail "-np $np --threads $threads: another recorded evaluation: $(head -20 "$dir/$name.h5diff")"
    "${launch[@]}" -np "$np" "$exe" map evaluate "$dir/map.h5" "$urdf" "${eval_opts[@]}" \
      --threads "$threads" --json >"$dir/$name.json" 2>"$dir/$name.json.err" ||
      fail "-np $np --threads $threads --json: $(cat "$dir/$name.json.err")"
    [ "$(jq -r .processes "$dir/$name.json")" = "ranks: $np, threads: $threads" ] ||
      fail "-np $np: JSON layout: $(jq .processes "$dir/$name.json")"
    diff <(json_report "$dir/ref.json") <(json_report "$dir/$name.json") >"$dir/$name.jdiff" ||
      fail "-np $np --threads $threads: another JSON report: $(cat "$dir/$name.jdiff")"
  done
  # The comparison sees a different evaluation.
  "$exe" map evaluate "$dir/map.h5" "$urdf" --samples 3000 --seed 8 --threads 2 --json \
    >"$dir/seed8.json" 2>&1 || fail "seed 8: $(cat "$dir/seed8.json")"
  diff <(json_report "$dir/ref.json") <(json_report "$dir/seed8.json") >/dev/null &&
    fail "the comparison finds no difference between seeds"
  echo "${runs[*]} (name, ranks, threads): the single-process evaluation"
  ;;
collision)
  # Enough samples that every rank gets some before the root's threads have done them all.
  acm_opts=(--samples 200000 --seed 3)
  "$exe" collision analyse "$urdf" "${acm_opts[@]}" --threads 2 -o "$dir/ref.yaml" \
    >"$dir/ref.out" 2>"$dir/ref.err" || fail "single-process analysis: $(cat "$dir/ref.err")"
  grep -Eq " [1-9][0-9]* never in collision" "$dir/ref.out" || fail "no pair: $(cat "$dir/ref.out")"
  for run in "${runs[@]}"; do
    read -r name np threads <<<"$run"
    "${launch[@]}" -np "$np" "$exe" collision analyse "$urdf" "${acm_opts[@]}" \
      --threads "$threads" -o "$dir/$name.yaml" >"$dir/$name.out" 2>"$dir/$name.err" ||
      fail "-np $np --threads $threads: $(cat "$dir/$name.err")"
    check_shared "$name" "$np" "$threads"
    cmp "$dir/ref.yaml" "$dir/$name.yaml" ||
      fail "-np $np --threads $threads: another file: $(diff "$dir/ref.yaml" "$dir/$name.yaml")"
    diff <(report "$dir/ref.out" | sed "s|$dir/ref.yaml|ACM|") \
      <(report "$dir/$name.out" | sed "s|$dir/$name.yaml|ACM|") >"$dir/$name.diff" ||
      fail "-np $np --threads $threads: another report: $(cat "$dir/$name.diff")"
  done
  # The comparison sees a different analysis.
  "$exe" collision analyse "$urdf" --samples 40 --seed 3 --threads 2 -o "$dir/few.yaml" \
    >"$dir/few.out" 2>&1 || fail "40 samples: $(cat "$dir/few.out")"
  cmp -s "$dir/ref.yaml" "$dir/few.yaml" && fail "the comparison finds no difference"
  echo "${runs[*]} (name, ranks, threads): the single-process allowed-collision file"
  ;;
errors)
  make_map
  # A map file missing on one rank.
  "${launch[@]}" -np 1 "$exe" map evaluate "$dir/map.h5" "$urdf" --samples 500 : \
    -np 1 "$exe" map evaluate "$dir/absent.h5" "$urdf" --samples 500 \
    >"$dir/missing.out" 2>"$dir/missing.err" && fail "a job with a missing map on rank 1 succeeded"
  grep -q "error: rank 1 of 2: .*absent.h5" "$dir/missing.err" ||
    fail "missing map message: $(cat "$dir/missing.err")"
  grep -q "^positions:" "$dir/missing.out" && fail "a failed job printed a report"
  # One rank of three evaluating with another seed.
  "${launch[@]}" -np 2 "$exe" map evaluate "$dir/map.h5" "$urdf" --samples 500 : \
    -np 1 "$exe" map evaluate "$dir/map.h5" "$urdf" --samples 500 --seed 5 \
    >"$dir/seed.out" 2>"$dir/seed.err" && fail "a job whose ranks differ succeeded"
  grep -q "error: rank 0 of 3: the ranks were given different jobs: rank 2 has seed=5" \
    "$dir/seed.err" || fail "differing ranks message: $(cat "$dir/seed.err")"
  # One rank of three analysing with other samples, and a robot file missing on one rank: no file.
  refused_analysis() {  # refused_analysis NAME MESSAGE NP0 URDF0 SAMPLES0 NP1 URDF1 SAMPLES1
    local name=$1 message=$2
    "${launch[@]}" -np "$3" "$exe" collision analyse "$4" --samples "$5" -o "$dir/acm.yaml" : \
      -np "$6" "$exe" collision analyse "$7" --samples "$8" -o "$dir/acm.yaml" \
      >"$dir/$name.out" 2>"$dir/$name.err" && fail "$name: the job succeeded"
    grep -q "$message" "$dir/$name.err" || fail "$name: message: $(cat "$dir/$name.err")"
    [ -e "$dir/acm.yaml" ] && fail "$name: output written by a failed job"
    return 0
  }
  refused_analysis samples \
    "error: rank 0 of 3: the ranks were given different jobs: rank 1 has samples=200" \
    1 "$urdf" 300 2 "$urdf" 200
  refused_analysis robot \
    "error: rank 2 of 3: .*absent.urdf: robot description file does not exist" \
    2 "$urdf" 300 1 "$dir/absent.urdf" 300
  echo "errors on one rank stop the job with its message"
  ;;
*)
  fail "unknown case $case"
  ;;
esac
