#!/bin/sh
# SPDX-License-Identifier: MIT
# Runs the two scenes shared with YADE and LIGGGHTS (../shared/scenes/README.md) as reported in
# benchmarks/README.md: the jet at 100 and 600 m/s with both models, the 600 m/s step sweep,
# and the canon deposit with both models. Result lines go to stdout, diagnostics (`#`) to stderr.
#   cmake --preset bench && cmake --build --preset bench --target canon_deposit jet_impact
#   benchmarks/scenes/run_scenes.sh [build/bench/benchmarks] [NSCD deposit CPU cap, s] [Hertz deposit CPU cap, s]
# (caps: 0 = run to the stop rule; both deposits now meet it: NSCD in ≈ 38 s, Hertz in ≈ 223 s).
# One run at a time: the figures are single-core timings.
set -e
bin=${1:-build/bench/benchmarks}
nscd_cap=${2:-0}
hertz_cap=${3:-0}
for model in nscd hertz_mindlin; do
  for v0 in 100 600; do
    "$bin/jet_impact" --model "$model" --v0 "$v0" --csv "jet_${model}_${v0}.csv"
  done
done
"$bin/jet_impact" --sweep
"$bin/canon_deposit" --model nscd --max-cpu "$nscd_cap"
"$bin/canon_deposit" --model hertz_mindlin --max-cpu "$hertz_cap"
