#!/usr/bin/env bash
# Runs two builds' benchmarks alternately on this machine, so that a before→after comparison
# sees one machine state (the VM's speed drifts by ×2 from day to day).
#   benchmarks/side_by_side.sh BEFORE_DIR AFTER_DIR [ROUNDS]
# Each DIR holds bench_step, bench_nlgs, bench_polyhedra and awj_jet (copied from
# build/bench/benchmarks and build/bench/examples of each revision). Prints one tagged line per
# figure: "<before|after> round=<k> <the benchmark's key=value line>".
set -euo pipefail
before=$1 after=$2 rounds=${3:-2}
run() {  # tag dir
  local tag=$1 dir=$2
  "$dir/bench_step" 1000 layer | grep '^bed=' | sed "s/^/$tag round=$k bench=step /"
  "$dir/bench_step" 10000 layer | grep '^bed=' | sed "s/^/$tag round=$k bench=step /"
  "$dir/bench_nlgs" 10000 layer | grep '^bed=' | sed "s/^/$tag round=$k bench=nlgs /"
  "$dir/bench_polyhedra" 20 | grep '^vertices=' | sed "s/^/$tag round=$k bench=narrow_phase /"
  "$dir/bench_polyhedra" pile 300 400 | grep '^pile' | sed "s/^/$tag round=$k bench=/"
  local t0 t1
  t0=$(date +%s.%N)
  local line
  line=$("$dir/awj_jet" 2>/dev/null | grep '^h_mm=')
  t1=$(date +%s.%N)
  echo "$tag round=$k bench=awj wall_s=$(echo "$t1 - $t0" | bc) $line"
}
for k in $(seq 1 "$rounds"); do
  run before "$before"
  run after "$after"
done
