#!/usr/bin/env bash
# Instructions of single steps of the linear model (Simulator::do_step + output F, h = 1 ms,
# road_source 3, road D at 25 m/s, seed 7), counted by valgrind's callgrind, per kind of the
# streaming road's refill unit the step runs (road_generator 1), and for comparison the
# periodic generator (road_generator 2). `step_worst scan-lin` runs SECONDS of road (default
# 3600, one hour) natively, classes every step by its refill unit (none, 16 line draws, a
# column's or a row's first pass, second pass or stores) and saves the state WARM = 2000 steps
# before up to 4 steps of each class (the first unit of its kind in a refill, the last one,
# two more spread over the hour) and a median step (no unit, mid-run). Each count is
# (restore + WARM + 1 steps) - (restore + WARM steps); the replay checks that its step runs a
# unit of the scan's class. Per class the work is deterministic (one unit of fixed size), so
# the maximum over the replayed steps of every class is the maximum over the hour's steps up to
# the few instructions that vary with the data (indices, branches of the ring's wrap).
# Usage: bash benches/step_worst_linear_instructions.sh [SECONDS]
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
. benches/callgrind_lib.sh
callgrind_setup step_worst_linear_instructions step_worst
seconds=${1:-3600}
warm=2000
for generator in 1 2; do
  case $generator in 1) case=lin ;; 2) case=lin-periodic ;; esac
  dir="$out/g$generator"
  mkdir -p "$dir"
  scan=$("$bin" scan-lin "$seconds" "$dir" "$warm" "$generator")
  rows=""
  for file in "$dir"/*.state; do
    name=$(basename "$file" .state)
    one=$(callgrind_total "$out" "$bin" replay "$case" "$file" "$warm" 1)
    zero=$(callgrind_total "$out" "$bin" replay "$case" "$file" "$warm" 0)
    rows="$rows $name:$(head -1 "$file" | tr ' ' ':'):$((one - zero))"
  done
  python3 - "$generator" "$scan" $rows <<'PY'
import json, sys
generator, s = sys.argv[1], json.loads(sys.argv[2])
rows = []
for r in sys.argv[3:]:
    name, step, code, unit, instr = r.split(":")
    rows.append((name, int(step), int(unit), int(instr)))
med = next(r for r in rows if r[0] == "median")
road = {"1": "streaming road (road_generator 1)", "2": "periodic generator (road_generator 2)"}[generator]
print(f"linear, {road}: {s['steps']} steps of h = {s['h'] * 1e3:g} ms, road D at 25 m/s, seed 7, road_source 3"
      + (f", {s['units_per_block']} refill units per block, {s['blocks']} blocks" if "units_per_block" in s else ""))
print(f"  median step {med[1]} (no refill unit): {med[3]} instructions")
classes = {}
for name, step, unit, instr in rows:
    if name != "median":
        classes.setdefault(name.rsplit("-", 1)[0], []).append((step, unit, instr))
print(f"  {'class':20s} {'steps':>9s}  {'replayed (step/unit: instructions)':60s} {'max':>7s} {'x median':>8s}")
top = med
for c, v in classes.items():
    m = max(v, key=lambda r: r[2])
    if m[2] > top[3]:
        top = (c, m[0], m[1], m[2])
    detail = ", ".join(f"{st}/{u}: {i}" for st, u, i in v)
    print(f"  {c:20s} {s['classes'].get(c, 0):9d}  {detail:60s} {m[2]:7d} {m[2] / med[3]:8.2f}")
print(f"  max over the replayed steps: {top[3]} instructions (step {top[1]}, {top[0]}, unit {top[2]}) "
      f"against the median step's {med[3]}: {top[3] / med[3]:.2f}x")
PY
done
