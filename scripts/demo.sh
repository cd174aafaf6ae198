#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the dependencies, builds the reuleaux command and runs it on the bundled UR5-like arm.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel "$(nproc)" --target reuleaux_cli
robot=data/robots/ur5_like/ur5_like.urdf
build/reuleaux info "$robot" --srdf data/robots/ur5_like/ur5_like.srdf --group manipulator
