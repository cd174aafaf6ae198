#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs every libFuzzer target of BUILD_DIR (configured with clang and -DREULEAUX_BUILD_FUZZERS=ON)
# for SECONDS each, FUZZ_JOBS at a time, on a copy of its seed corpus in fuzz/corpus/<target>/.
# Fails when a target finds a crash, leak, sanitizer report or time-out; the input is left in
# BUILD_DIR/fuzz-findings/<target>/ (add it to tests/data/bad with a test).
#   usage: scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]
# FUZZ_SEED=N makes the runs repeatable (libFuzzer's -seed; 0, the default, draws one).
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 BUILD_DIR SECONDS [TARGET...]" >&2
  exit 2
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "$1" && pwd)"
seconds="$2"
shift 2
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  targets=(fuzz_urdf fuzz_srdf fuzz_tasks fuzz_scene fuzz_acm fuzz_map fuzz_ik fuzz_cloud)
fi
# FUZZ_JOBS=N runs N targets at a time (default 1: the machine may be shared; CI, alone on its
# machine, runs one per core).
jobs="${FUZZ_JOBS:-1}"

run_target() {
  local target="$1"
  local exe="$build/fuzz/$target"
  local work="$build/fuzz-run/$target"
  local findings="$build/fuzz-findings/$target"
  rm -rf "$work"
  mkdir -p "$work" "$findings"
  cp -r "$root/fuzz/corpus/$target/." "$work/"
  # 2 GB and 10 s per input bound every run.
  if ! ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0" \
      LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp" \
      UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
      "$exe" -max_total_time="$seconds" -seed="${FUZZ_SEED:-0}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$work" \
      >"$build/fuzz-run/$target.log" 2>&1; then
    {
      echo "== $target: ${seconds} s: FINDING (see $build/fuzz-run/$target.log and $findings/)"
      tail -n 40 "$build/fuzz-run/$target.log"
    } >&2
    return 1
  fi
  echo "== $target: ${seconds} s"
  grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$build/fuzz-run/$target.log" || true
}

for target in "${targets[@]}"; do
  if [[ ! -x "$build/fuzz/$target" ]]; then
    echo "$build/fuzz/$target: not built (configure with clang and -DREULEAUX_BUILD_FUZZERS=ON)" >&2
    exit 2
  fi
done
mkdir -p "$build/fuzz-run"
status=0
running=0
for target in "${targets[@]}"; do
  if (( running >= jobs )); then
    wait -n || status=1
    running=$((running - 1))
  fi
  run_target "$target" &
  running=$((running + 1))
done
while (( running > 0 )); do
  wait -n || status=1
  running=$((running - 1))
done
exit "$status"
