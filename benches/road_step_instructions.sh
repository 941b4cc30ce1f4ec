#!/usr/bin/env bash
# Instructions per step (fmi2DoStep + fmi2GetReal(F), h = 1 ms, road_source 3, mode 1) of the
# streaming road and of the periodic generator, counted by valgrind's callgrind: load-independent,
# unlike ns/step. Each count is (run of STEPS steps) - (run of 0 steps), so instantiation and
# initialization cancel; STEPS = 300000 (300 s: two block refills) by default.
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
. benches/callgrind_lib.sh
need_valgrind road_step_instructions
steps=${1:-300000}
bin=$(bench_binary road_step)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {  # generator steps -> total instructions
  callgrind_total "$out" "$bin" 1 "$2" "$1"
}
for g in 1 2; do
  per=$(python3 -c "print(f'{($(count $g "$steps") - $(count $g 0)) / $steps:.1f}')")
  eval "per_$g=$per"
done
name_1="streaming road (road_generator 1)"
name_2="periodic road  (road_generator 2)"
echo "instructions per step over $steps steps (callgrind):"
echo "  $name_1: $per_1"
echo "  $name_2: $per_2"
python3 -c "print(f'  ratio streaming / periodic: {$per_1 / $per_2:.2f}x (target <= 1.5x)')"
