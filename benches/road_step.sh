#!/usr/bin/env bash
# Benchmark of the streaming road: ns per step (fmi2DoStep + fmi2GetReal(F), h = 1 ms) of the internal
# road in mode 1: the streaming road that never repeats (its block refills, about seven in the
# 1000 s, spread over the steps) against the periodic generator in the same run, and the slowest
# single step of each (one run's wall clock: preemption included). Usage: bash benches/road_step.sh [REPEATS]
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
r=$(cargo bench --bench road_step --quiet -- "${1:-7}" | tail -1)
python3 - "$r" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
print(f"median of {r['repeats']} x {r['steps']} steps of h = {r['h'] * 1e3:g} ms, road_source 3, mode 1:")
print(f"  streaming road (road_generator 1): {r['streaming_ns']:7.1f} ns/step, slowest step {r['slowest_streaming_us']:.0f} us")
print(f"  periodic road  (road_generator 2): {r['periodic_ns']:7.1f} ns/step, slowest step {r['slowest_periodic_us']:.0f} us")
print(f"  ratio streaming / periodic (median of per-repeat ratios): {r['ratio']:.2f}x (target <= 1.5x)")
PY
