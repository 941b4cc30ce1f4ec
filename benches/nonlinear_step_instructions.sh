#!/usr/bin/env bash
# Instructions per step (Simulator::do_step + output F, h = 1 ms, road_source 3) of the linear
# and the nonlinear integrator on road C at 20 m/s and road D at 25 m/s, counted by valgrind's
# callgrind: load-independent, unlike ns/step. Each count is (run of STEPS steps) - (run of 0
# steps), so construction and warm-up cancel; STEPS = 100000 (100 s) by default.
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
. benches/callgrind_lib.sh
callgrind_setup nonlinear_step_instructions nonlinear_step
steps=${1:-100000}
echo "instructions per step over $steps steps (callgrind):"
for road in C D; do
  lin=$(per_step "$steps" "lin-$road")
  nl=$(per_step "$steps" "nl-$road")
  python3 -c "print(f'  road $road: linear $lin, nonlinear $nl, ratio {$nl / $lin:.2f}x')"
done
