#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Checks dependencies, builds one example with the release preset and runs it.
#   bash tools/demo.sh [args...]             # awj_jet if it exists, else sphere_pile
#   DEMO=<example> bash tools/demo.sh [args...]
# Extra arguments go to the example. It runs in the directory you call this from, so
# relative paths in the arguments and any files it writes are relative to that directory.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [[ -z "${DEMO:-}" ]]; then
  if [[ -d "$root/examples/awj_jet" ]]; then DEMO=awj_jet; else DEMO=sphere_pile; fi
fi
if [[ ! -f "$root/examples/$DEMO/main.cpp" ]]; then
  echo "demo.sh: error: no example '$DEMO' (expected examples/$DEMO/main.cpp)." >&2
  available=$(cd "$root/examples" 2>/dev/null && for d in */; do [[ -f "$d/main.cpp" ]] && echo "${d%/}"; done || true)
  echo "demo.sh: available examples: ${available:-none}" >&2
  exit 1
fi

bash "$root/tools/setup.sh"
(
  cd "$root"
  cmake --preset release
  cmake --build --preset release --target "$DEMO"
)
exe="$root/build/release/examples/$DEMO"
echo "demo.sh: running $exe $*"
"$exe" "$@"
