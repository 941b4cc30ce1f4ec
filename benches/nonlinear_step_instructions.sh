#!/usr/bin/env bash
# Instructions per step (Simulator::do_step + output F, h = 1 ms, road_source 3) of the linear
# and the nonlinear integrator on road C at 20 m/s and road D at 25 m/s, counted by valgrind's
# callgrind: load-independent, unlike ns/step. Each count is (run of STEPS steps) - (run of 0
# steps), so construction and warm-up cancel; STEPS = 100000 (100 s) by default.
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
command -v valgrind > /dev/null || { echo "nonlinear_step_instructions: valgrind is not installed" >&2; exit 2; }
steps=${1:-100000}
cargo bench --bench nonlinear_step --no-run --quiet 2>/dev/null || cargo bench --bench nonlinear_step --no-run
bin=$(cargo bench --bench nonlinear_step --no-run --message-format=json 2>/dev/null | python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("target", {}).get("name") == "nonlinear_step" and m.get("executable"):
        print(m["executable"])
')
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {  # case steps -> total instructions
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" 1 "$2" "$1" > /dev/null 2> "$out/log" \
    || { tail -20 "$out/log" >&2; exit 1; }
  callgrind_annotate "$out/cg" 2> /dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
}
echo "instructions per step over $steps steps (callgrind):"
for road in C D; do
  lin=$(python3 -c "print(f'{($(count lin-$road "$steps") - $(count lin-$road 0)) / $steps:.1f}')")
  nl=$(python3 -c "print(f'{($(count nl-$road "$steps") - $(count nl-$road 0)) / $steps:.1f}')")
  python3 -c "print(f'  road $road: linear $lin, nonlinear $nl, ratio {$nl / $lin:.2f}x')"
done
