#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# `mpirun -np N reuleaux map create` against single-process builds of the same map.
# Usage: mpi_map.sh CASE REULEAUX MPIEXEC ROBOT.urdf WORK_DIR [build options...]   (exit 77: skipped)
#   identical   -np 2 and -np 3 (1 thread each) and -np 2 --threads 2 give the single-process file
#               (h5diff, leaving out /Reuleaux/build, which records the process layout)
#   resume      a job killed after its first checkpoint resumes, on another rank count, to the
#               single-process file
#   errors      a missing robot file on one rank, and one rank with another resolution, stop the
#               job with the rank's message and leave no output
set -uo pipefail
case=$1 exe=$2 mpiexec=$3 urdf=$4 dir=$5
shift 5
opts=("$@")
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -e "$urdf" ] || { echo "skipped: $urdf is absent"; exit 77; }
rm -rf "$dir" && mkdir -p "$dir"
# Root in CI containers; more ranks than cores on small machines; threads free to use every core.
launch=("$mpiexec" --allow-run-as-root --oversubscribe --bind-to none)

# The layout recorded in a file, e.g. "ranks: 2, threads: 1".
layout() { h5dump -a /Reuleaux/build/processes "$1" | sed -n 's/^ *(0): "\(.*\)"$/\1/p'; }
# Exit 0 when two files hold the same map (everything but the recorded process layout).
same_map() { h5diff --exclude-path /Reuleaux/build "$1" "$2" >"$dir/h5diff.log" 2>&1; }

reference() {
  "$exe" map create "$urdf" "${opts[@]}" --threads 2 -o "$dir/ref.h5" >"$dir/ref.out" 2>&1 ||
    fail "single-process build: $(cat "$dir/ref.out")"
  grep -q "^ranks: 1, threads: 2$" "$dir/ref.out" || fail "no ranks line: $(cat "$dir/ref.out")"
  [ "$(layout "$dir/ref.h5")" = "ranks: 1, threads: 2" ] || fail "layout $(layout "$dir/ref.h5")"
}

shared() {  # shared LOG OUTPUT NP THREADS [more options]: logs in LOG.out and LOG.err
  local log=$1 out=$2 np=$3 threads=$4
  shift 4
  "${launch[@]}" -np "$np" "$exe" map create "$urdf" "${opts[@]}" --threads "$threads" "$@" \
    -o "$dir/$out.h5" >"$dir/$log.out" 2>"$dir/$log.err"
}

case $case in
identical | identical-np2)
  reference
  runs=("np2 2 1" "np3 3 1" "np2t2 2 2")
  [ "$case" = identical-np2 ] && runs=("np2 2 1")
  for run in "${runs[@]}"; do
    read -r name np threads <<<"$run"
    shared "$name" "$name" "$np" "$threads" || fail "-np $np --threads $threads: $(cat "$dir/$name.err")"
    grep -q "^ranks: $np, threads: $threads$" "$dir/$name.out" ||
      fail "-np $np: ranks line: $(cat "$dir/$name.out")"
    [ "$(grep -c '^wrote ' "$dir/$name.out")" -eq 1 ] || fail "-np $np: not written exactly once"
    [ "$(layout "$dir/$name.h5")" = "ranks: $np, threads: $threads" ] ||
      fail "-np $np: layout '$(layout "$dir/$name.h5")'"
    same_map "$dir/ref.h5" "$dir/$name.h5" ||
      fail "-np $np --threads $threads differs from one process: $(head -20 "$dir/h5diff.log")"
    grep -Eq "^ranks: [1-9][0-9]* chunks from the other ranks" "$dir/$name.err" ||
      fail "-np $np: the other ranks computed nothing: $(cat "$dir/$name.err")"
  done
  # The comparison sees the recorded layout when it is not left out.
  h5diff "$dir/ref.h5" "$dir/np2.h5" >/dev/null 2>&1 && fail "h5diff finds no layout difference"
  echo "${runs[*]} (name, ranks, threads): the single-process map"
  ;;
resume)
  reference
  "${launch[@]}" -np 2 "$exe" map create "$urdf" "${opts[@]}" --threads 1 --checkpoint-every 0.05 \
    -o "$dir/killed.h5" >"$dir/killed.out" 2>"$dir/killed.err" &
  job=$!
  for _ in $(seq 1 400); do
    [ -e "$dir/killed.h5.checkpoint" ] && break
    kill -0 "$job" 2>/dev/null || break
    sleep 0.05
  done
  [ -e "$dir/killed.h5.checkpoint" ] || fail "no checkpoint appeared: $(cat "$dir/killed.err")"
  kill -TERM "$job"
  # The ranks stop within seconds of the signal. Should the launcher then fail to exit (it has
  # been seen to keep its exited ranks as zombies), it is killed after a minute; ranks still
  # running by then fail the test.
  for _ in $(seq 1 600); do
    kill -0 "$job" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$job" 2>/dev/null; then
    live=$(ps -o pid=,stat= --ppid "$job" | awk '$2 !~ /^Z/ {print $1}')
    if [ -n "$live" ]; then
      kill -KILL "$job" $live
      fail "ranks $live still running a minute after SIGTERM: $(cat "$dir/killed.err")"
    fi
    echo "note: the launcher had not exited a minute after its ranks; killed it"
    kill -KILL "$job"
  fi
  wait "$job" && fail "the job finished before it was killed; enlarge it"
  [ -e "$dir/killed.h5" ] && fail "an output file exists after the kill"
  shared rerun killed 2 1 && fail "a rerun without --resume succeeded"
  grep -q "continue it with --resume" "$dir/rerun.err" || fail "rerun: $(cat "$dir/rerun.err")"
  shared resumed killed 3 1 --resume || fail "resume: $(cat "$dir/resumed.err")"
  grep -Eq "^resuming: [1-9][0-9]* of [0-9]+ chunks already done" "$dir/resumed.err" ||
    fail "not resumed from the checkpoint: $(cat "$dir/resumed.err")"
  [ -e "$dir/killed.h5.checkpoint" ] && fail "checkpoint left after completion"
  same_map "$dir/ref.h5" "$dir/killed.h5" ||
    fail "the resumed map differs from one process: $(head -20 "$dir/h5diff.log")"
  echo "killed, resumed on 3 ranks, identical"
  ;;
errors)
  # A robot file missing on one rank.
  "${launch[@]}" -np 1 "$exe" map create "$urdf" "${opts[@]}" -o "$dir/missing.h5" : \
    -np 1 "$exe" map create "$dir/does_not_exist.urdf" "${opts[@]}" -o "$dir/missing.h5" \
    >"$dir/missing.out" 2>"$dir/missing.err" && fail "a job with a missing file on rank 1 succeeded"
  grep -q "error: rank 1 of 2: .*does_not_exist.urdf: robot description file does not exist" \
    "$dir/missing.err" || fail "missing file message: $(cat "$dir/missing.err")"
  [ -e "$dir/missing.h5" ] && fail "output written by a failed job"
  # One rank of three asked for another map.
  "${launch[@]}" -np 2 "$exe" map create "$urdf" "${opts[@]}" -o "$dir/differ.h5" : \
    -np 1 "$exe" map create "$urdf" "${opts[@]}" --samples fibonacci:8 -o "$dir/differ.h5" \
    >"$dir/differ.out" 2>"$dir/differ.err" && fail "a job whose ranks differ succeeded"
  grep -q "error: rank 0 of 3: the ranks were given different jobs: rank 2 has sampling=fibonacci" \
    "$dir/differ.err" || fail "differing ranks message: $(cat "$dir/differ.err")"
  [ -e "$dir/differ.h5" ] && fail "output written by a failed job"
  [ -e "$dir/differ.h5.checkpoint" ] && fail "checkpoint written by a failed job"
  echo "errors on one rank stop the job with its message"
  ;;
*)
  fail "unknown case $case"
  ;;
esac
