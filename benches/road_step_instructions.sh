#!/usr/bin/env bash
# Instructions per step (fmi2DoStep + fmi2GetReal(F), h = 1 ms, road_source 3, mode 1) of the
# streaming road and of the periodic generator, counted by valgrind's callgrind: load-independent,
# unlike ns/step. Each count is (run of STEPS steps) - (run of 0 steps), so instantiation and
# initialization cancel; STEPS = 300000 (300 s: two block refills) by default.
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
command -v valgrind > /dev/null || { echo "road_step_instructions: valgrind is not installed" >&2; exit 2; }
steps=${1:-300000}
cargo bench --bench road_step --no-run --quiet 2>/dev/null || cargo bench --bench road_step --no-run
bin=$(cargo bench --bench road_step --no-run --message-format=json 2>/dev/null | python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("target", {}).get("name") == "road_step" and m.get("executable"):
        print(m["executable"])
')
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {  # generator steps -> total instructions
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" 1 "$2" "$1" > /dev/null 2> "$out/log" \
    || { tail -20 "$out/log" >&2; exit 1; }
  callgrind_annotate "$out/cg" 2> /dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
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
