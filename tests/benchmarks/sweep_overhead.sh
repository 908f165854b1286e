#!/bin/bash
# What a sweep costs beyond its runs: 8 points of the small bin (8 seeds, so
# 8 beds: no sharing) through `soilbin sweep --jobs 1` and `--jobs 2`,
# against the same 8 runs started one by one with `soilbin run`. Interleaved,
# 3 rounds; prints the medians and the ratios and writes bench/sweep_overhead.json.
# Usage: tests/benchmarks/sweep_overhead.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
soilbin="${1:-build}/soilbin"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
sets=(--set run.duration_s=0.05 --set run.frames_every_s=0)
seconds() { local t0=$EPOCHREALTIME; "$@" > /dev/null 2>&1; python3 -c "print($EPOCHREALTIME - $t0)"; }
one_by_one() {
  for seed in 1 2 3 4 5 6 7 8; do
    "$soilbin" run scenarios/tests/small-bin.toml "${sets[@]}" --set run.seed=$seed --no-pictures --quiet \
      --out "$scratch/run-$seed"
  done
}
declare -a by_one jobs1 jobs2
for round in 1 2 3; do
  rm -rf "$scratch"/*
  by_one+=("$(seconds one_by_one)")
  jobs1+=("$(seconds "$soilbin" sweep scenarios/tests/small-bin.toml "${sets[@]}" --seeds 8 --jobs 1 --no-pictures --quiet --out "$scratch/j1")")
  jobs2+=("$(seconds "$soilbin" sweep scenarios/tests/small-bin.toml "${sets[@]}" --seeds 8 --jobs 2 --no-pictures --quiet --out "$scratch/j2")")
done
python3 - "${by_one[*]}" "${jobs1[*]}" "${jobs2[*]}" <<'PY'
import json, statistics, sys
by_one, jobs1, jobs2 = ([float(v) for v in a.split()] for a in sys.argv[1:4])
m = {k: statistics.median(v) for k, v in (("one_by_one_s", by_one), ("sweep_jobs1_s", jobs1), ("sweep_jobs2_s", jobs2))}
m["overhead_ratio_jobs1"] = m["sweep_jobs1_s"] / m["one_by_one_s"]
m["speedup_jobs2"] = m["one_by_one_s"] / m["sweep_jobs2_s"]
m["rounds"] = {"one_by_one_s": by_one, "sweep_jobs1_s": jobs1, "sweep_jobs2_s": jobs2}
print("8 runs one by one: %.2f s; sweep --jobs 1: %.2f s (x%.3f); sweep --jobs 2: %.2f s (%.2f times as fast)"
      % (m["one_by_one_s"], m["sweep_jobs1_s"], m["overhead_ratio_jobs1"], m["sweep_jobs2_s"], m["speedup_jobs2"]))
json.dump(m, open("bench/sweep_overhead.json", "w"), indent=2)
PY
