#!/usr/bin/env bash
# Instructions per step (Simulator::do_step + output F, h = 1 ms, road_source 3) of the linear
# and the nonlinear integrator on road C at 20 m/s and road D at 25 m/s, counted by valgrind's
# callgrind: load-independent, unlike ns/step. Each count is (run of STEPS steps) - (run of 0
# steps), so construction and warm-up cancel; STEPS = 100000 (100 s) by default.
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
. benches/callgrind_lib.sh
need_valgrind nonlinear_step_instructions
steps=${1:-100000}
bin=$(bench_binary nonlinear_step)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {  # case steps -> total instructions
  callgrind_total "$out" "$bin" 1 "$2" "$1"
}
echo "instructions per step over $steps steps (callgrind):"
for road in C D; do
  lin=$(python3 -c "print(f'{($(count lin-$road "$steps") - $(count lin-$road 0)) / $steps:.1f}')")
  nl=$(python3 -c "print(f'{($(count nl-$road "$steps") - $(count nl-$road 0)) / $steps:.1f}')")
  python3 -c "print(f'  road $road: linear $lin, nonlinear $nl, ratio {$nl / $lin:.2f}x')"
done
