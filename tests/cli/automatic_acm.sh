#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A robot given without --srdf or --acm gets its automatic allowed-collision matrix: computed by
# the first `map create` and cached, read by the next, and the map is the one that `--acm` with
# the matrix of `collision analyse` gives. `--adjacent-only` turns it off.
# Usage: automatic_acm.sh REULEAUX ROBOT.urdf WORK_DIR
set -uo pipefail
exe=$1 urdf=$2 dir=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$dir" && mkdir -p "$dir"
export REULEAUX_CACHE_DIR="$dir/cache"
opts=(--resolution 0.25 --radius 0.75 --threads 2)
same_map() { h5diff "$1" "$2" >"$dir/h5diff.log" 2>&1; }

"$exe" map create "$urdf" "${opts[@]}" -o "$dir/first.h5" >"$dir/first.out" 2>"$dir/first.err" ||
  fail "first build: $(cat "$dir/first.err")"
grep -q "^note: collision: self (automatic matrix: .* run now in .* s; cached in $dir/cache/acm/[0-9a-f]\{64\}\.acm\.yaml)$" \
  "$dir/first.err" || fail "first build's note: $(cat "$dir/first.err")"
cached=$(ls "$dir"/cache/acm/*.acm.yaml) || fail "no cache file"
[ "$(grep -c '^note: collision' "$dir/first.err")" -eq 1 ] || fail "not one note: $(cat "$dir/first.err")"

"$exe" map create "$urdf" "${opts[@]}" -o "$dir/second.h5" >"$dir/second.out" 2>"$dir/second.err" ||
  fail "second build: $(cat "$dir/second.err")"
grep -q "^note: collision: self (automatic matrix: .*; from the cache $cached)$" "$dir/second.err" ||
  fail "second build's note: $(cat "$dir/second.err")"
same_map "$dir/first.h5" "$dir/second.h5" || fail "maps differ: $(cat "$dir/h5diff.log")"

# The independent route: the matrix `collision analyse` writes, given with --acm.
"$exe" collision analyse "$urdf" -o "$dir/analysed.acm.yaml" >/dev/null 2>&1 || fail "collision analyse"
"$exe" map create "$urdf" "${opts[@]}" --acm "$dir/analysed.acm.yaml" -o "$dir/given.h5" \
  >/dev/null 2>"$dir/given.err" || fail "--acm build: $(cat "$dir/given.err")"
grep -q "automatic" "$dir/given.err" && fail "--acm build used the automatic matrix"
same_map "$dir/first.h5" "$dir/given.h5" || fail "automatic and --acm maps differ: $(cat "$dir/h5diff.log")"
# The cached matrix lists the same pairs as the analysed one.
diff <(grep '^  - ' "$cached") <(grep '^  - ' "$dir/analysed.acm.yaml") >"$dir/pairs.diff" ||
  fail "cached and analysed pairs differ: $(cat "$dir/pairs.diff")"

# --adjacent-only: no analysis, no note, no new cache file.
rm -rf "$dir/cache"
"$exe" map create "$urdf" "${opts[@]}" --adjacent-only -o "$dir/adjacent.h5" >/dev/null \
  2>"$dir/adjacent.err" || fail "--adjacent-only build: $(cat "$dir/adjacent.err")"
grep -q "automatic" "$dir/adjacent.err" && fail "--adjacent-only printed: $(cat "$dir/adjacent.err")"
[ -e "$dir/cache" ] && fail "--adjacent-only made a cache"
echo "automatic matrix: computed, cached, read back; same map as --acm"
