#!/usr/bin/env bash
# Instructions of single steps of the nonlinear integrator (Simulator::do_step + output F,
# h = 1 ms, road_source 3, road D at 25 m/s, lift-off and bump stops 4 cm / 5 cm), counted by
# valgrind's callgrind: the step of the most work units in SECONDS of road (default 3600, one
# hour), the next one, the step of the most work without a halving or an exponential, and a
# step of the median work. `step_worst scan` finds them natively (deterministic work units)
# and saves the state WARM = 2000 steps before each; each count is (restore + WARM + 1 steps)
# - (restore + WARM steps), so restoring, the warm-up and the construction cancel. The replay
# checks that its step does the work the scan counted.
# Usage: bash benches/step_worst_instructions.sh [SECONDS]
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
. benches/callgrind_lib.sh
need_valgrind step_worst_instructions
seconds=${1:-3600}
warm=2000
bin=$(bench_binary step_worst)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scan=$("$bin" scan "$seconds" "$out" "$warm")
count() {  # name measure -> total instructions
  callgrind_total "$out" "$bin" replay nl "$out/$1.state" "$warm" "$2"
}
rows=""
for name in max max2 plain median; do
  one=$(count "$name" 1)
  zero=$(count "$name" 0)
  rows="$rows $name:$(head -1 "$out/$name.state" | tr ' ' ':'):$((one - zero))"
done
python3 - "$scan" $rows <<'PY'
import json, sys
s = json.loads(sys.argv[1])
st = s["stats"]
print(f"{s['steps']} steps of h = {s['h'] * 1e3:g} ms (road D at 25 m/s, lift-off + bump stops 4 cm / 5 cm, road_source 3):")
print(f"  work units per step: median {s['median_work']}, P99 {s['p99']}, P99.9 {s['p99_9']}, P99.999 {s['p99_999']}, "
      f"max {s['max_work']} (steps {s['top']}: {s['top_work']}); mean {s['mean_work']:.3f}")
print(f"  counters: {st['trials']} trials, {st['event_steps']} event steps, {st['halvings']} halvings, "
      f"{st['unconverged']} unconverged, {st['newton_iterations']} Newton iterations, "
      f"{st['factorizations']} factorizations, {st['exponentials']} exponentials, {st['work']} work units")
rows = []
for r in sys.argv[2:]:
    name, step, work, instr = r.split(":")
    rows.append((name, int(step), int(work), int(instr)))
med = next(r for r in rows if r[0] == "median")
print("  instructions per step (callgrind):")
for name, step, work, instr in rows:
    extra = ""
    if work > med[2]:
        extra = f", {(instr - med[3]) / (work - med[2]):.0f} per work unit above the median step"
    print(f"    {name:6s} step {step:8d}: {work:4d} work units, {instr:8d} instructions ({instr / med[3]:.1f}x the median){extra}")
PY
