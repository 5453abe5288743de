#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Checks dependencies, then configures, builds and runs every test with the release preset
# (build/release). Works from any directory.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/setup.sh
cmake --workflow --preset test
