#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Map files written where there is no room (a file size limit, as a full disk): the command says
# which file could not be written, exits 1 (no crash, also not while the program ends), and leaves
# neither the file nor a temporary of it; an older file of that name is kept.
# Usage: full_disk.sh REULEAUX ROBOT.urdf WORK_DIR
set -uo pipefail
exe=$1 urdf=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir"
fail() { echo "FAIL: $*" >&2; exit 1; }

# Past the limit, writes fail with EFBIG instead of killing the process with SIGXFSZ.
limited() { (trap '' XFSZ; ulimit -f 16; "$@"); }

"$exe" map create "$urdf" --resolution 0.4 --no-collision -o "$dir/small.h5" >/dev/null ||
  fail "the small map could not be built"
cp "$dir/small.h5" "$dir/map.h5"

# A checkpoint bigger than the limit (one after every chunk).
limited "$exe" map create "$urdf" --resolution 0.2 --radius 0.8 --no-collision --chunk 8 --checkpoint-every 0.001 -o "$dir/map.h5" \
  >"$dir/out.log" 2>"$dir/err.log"
rc=$?
[ "$rc" -eq 1 ] || fail "map create exited $rc, expected 1: $(cat "$dir/err.log")"
grep -q "map.h5.checkpoint: cannot write the file: .*(disk full, or a file size limit?)" \
  "$dir/err.log" || fail "no message naming the checkpoint: $(cat "$dir/err.log")"

# A slow machine may have written a first checkpoint that fitted: it is kept, as it should be,
# and left out of the next case.
rm -f "$dir/map.h5.checkpoint"

# The finished map bigger than the limit.
limited "$exe" map create "$urdf" --resolution 0.2 --radius 0.8 --no-collision --checkpoint-every 1e6 -o "$dir/map.h5" \
  >"$dir/out.log" 2>"$dir/err.log"
rc=$?
[ "$rc" -eq 1 ] || fail "map create exited $rc, expected 1: $(cat "$dir/err.log")"
grep -q "map.h5: cannot write the file: " "$dir/err.log" ||
  fail "no message naming the map: $(cat "$dir/err.log")"
cmp -s "$dir/small.h5" "$dir/map.h5" || fail "the older map.h5 was changed"
leftovers=$(find "$dir" -name '*partial*')
[ -z "$leftovers" ] || fail "temporaries left: $leftovers"
echo "ok: full disk reported, exit 1, older file kept, no temporaries"
