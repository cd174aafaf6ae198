#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# `reuleaux info ROBOT.urdf` with no chain options works on every robot description in
# SHARED/robots: exit 0, a chain of at least one joint, the candidate arm chains listed, and no
# console noise from the URDF parser beyond one warning line.
# Usage: info_every_robot.sh REULEAUX SHARED_DIR   (exit 77: skipped)
set -uo pipefail
exe=$1 shared=$2
if [ ! -d "$shared/robots" ]; then
  echo "skipped: $shared/robots not found"
  exit 77
fi
count=0
for urdf in "$shared"/robots/*/*.urdf; do
  out=$("$exe" info "$urdf" 2>"${TMPDIR:-/tmp}/info_err.$$") || {
    echo "FAIL: info $urdf exited $?: $(cat "${TMPDIR:-/tmp}/info_err.$$")"
    exit 1
  }
  grep -Eq '^chain: +[^ ]+ -> [^ ]+ \(([1-9][0-9]*) DOF' <<<"$out" || {
    echo "FAIL: $urdf: no chain line: $out"
    exit 1
  }
  grep -q '^arm chains:' <<<"$out" || { echo "FAIL: $urdf: no arm chain list"; exit 1; }
  if grep -v '^warning: ' "${TMPDIR:-/tmp}/info_err.$$" | grep -q .; then
    echo "FAIL: $urdf: unexpected output on stderr: $(cat "${TMPDIR:-/tmp}/info_err.$$")"
    exit 1
  fi
  count=$((count + 1))
done
rm -f "${TMPDIR:-/tmp}/info_err.$$"
[ "$count" -gt 0 ] || { echo "FAIL: no robot description in $shared/robots"; exit 1; }
echo "info works on all $count robots"
