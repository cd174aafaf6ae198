#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian packages Reuleaux builds, tests and benchmarks with.
# Idempotent: packages already present are left alone, and apt is only asked
# when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  clang-format clang-tidy
  libeigen3-dev liburdfdom-dev liburdfdom-tools libconsole-bridge-dev libtinyxml2-dev
  libassimp-dev libfcl-dev libccd-dev libqhull-dev
  libhdf5-dev hdf5-tools zlib1g-dev libdeflate-dev libcli11-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev
  libcairo2-dev fonts-dejavu-core
  libcpp-httplib-dev nlohmann-json3-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  clang libclang-rt-14-dev
  libopenmpi-dev openmpi-bin
)
# The web viewer's bundler and browser tests: node and npm (any install of them will do, e.g.
# NodeSource's nodejs, which carries its own npm), and Chromium.
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)
command -v chromium >/dev/null || packages+=(chromium)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    sudo_cmd=(sudo)
  fi
  echo "Installing: ${missing[*]}" >&2
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The viewer's npm packages, exactly as locked in viewer/package-lock.json (three.js,
# urdf-loader, esbuild, puppeteer-core). Only when the lock file changed since the last install.
viewer=$(dirname "$0")/../viewer
if [ ! -f "$viewer/node_modules/.package-lock.json" ] ||
   [ "$viewer/package-lock.json" -nt "$viewer/node_modules/.package-lock.json" ]; then
  echo "Installing the viewer's npm packages (npm ci)" >&2
  (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error)
fi
