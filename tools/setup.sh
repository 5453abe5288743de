#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Makes sure the build dependencies of Moreau are installed (Debian 12). Idempotent: when
# everything is present it only checks and prints; otherwise, as root, it runs
# `apt-get update` and `apt-get install -y` for the missing packages.
#   cmake (>= 3.25)  g++ (>= 12)  make  libeigen3-dev (3.4)  catch2 (v2.13)
# Optional extras are named as arguments: `bash tools/setup.sh libhdf5-dev` (FCLIB I/O, the
# hdf5 presets; .ci/run asks for it when .ci/with-fclib exists).
set -euo pipefail

packages=(cmake g++ make libeigen3-dev catch2 "$@")

if ! command -v dpkg >/dev/null 2>&1; then
  echo "setup.sh: dpkg not found; this script knows Debian 12 only." >&2
  echo "setup.sh: install yourself: ${packages[*]} (CMake >= 3.25, GCC >= 12, Eigen 3.4, Catch2 v2). Continuing." >&2
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg -s "$p" 2>/dev/null | grep -q '^Status: install ok installed$'; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup.sh: all dependencies present (${packages[*]})"
  exit 0
fi

echo "setup.sh: missing packages: ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "setup.sh: error: not root, cannot install ${missing[*]}." >&2
  echo "setup.sh: run as root, or: sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
if ! apt-get update; then
  echo "setup.sh: error: 'apt-get update' failed (no network or no apt sources?)" >&2
  exit 1
fi
if ! apt-get install -y "${missing[@]}"; then
  echo "setup.sh: error: 'apt-get install -y ${missing[*]}' failed" >&2
  exit 1
fi
echo "setup.sh: installed ${missing[*]}"
