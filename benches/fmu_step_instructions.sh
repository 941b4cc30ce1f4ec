#!/usr/bin/env bash
# Instructions per call of the rig-step functions, counted by valgrind's callgrind on the
# fmu_step bench (one repeat). Unlike ns/step, the count does not depend on the machine's load:
# the same binary and inputs give the same numbers, so it shows a regression that timing noise
# would hide. Averages are over all calls the bench makes (steps with and without held inputs).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
. benches/callgrind_lib.sh
need_valgrind fmu_step_instructions
bin=$(bench_binary fmu_step)
[ -x "$bin" ] || { echo "fmu_step_instructions: the fmu_step bench binary was not found" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" 1 "$out" > /dev/null 2> "$out/log" \
  || { tail -20 "$out/log" >&2; exit 1; }
callgrind_annotate --tree=caller --inclusive=yes "$out/cg" 2> /dev/null | python3 -c '
import re, sys
lines = sys.stdin.read().splitlines()
want = ["fmi2DoStep", "fmi2SetReal", "fmi2SetRealInputDerivatives", "fmi2GetReal",
        "kingpin::sim::Simulator::do_step", "fmi3DoStep", "fmi3SetFloat64", "fmi3GetFloat64"]
found = {}
for i, line in enumerate(lines):
    m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\*\s+\?\?\?:(\S+) ", line)
    if not m or m.group(2) not in want:
        continue
    calls = 0
    for back in lines[i - 1::-1]:
        c = re.match(r"\s*[\d,]+ \([^)]*\)\s+<\s+.*\(([\d,]+)x\)", back)
        if not c:
            break
        calls += int(c.group(1).replace(",", ""))
    found[m.group(2)] = (int(m.group(1).replace(",", "")), calls)
missing = [w for w in want if w not in found]
if missing:
    sys.exit("fmu_step_instructions: no callgrind data for " + ", ".join(missing))
print("instructions per call (callgrind, fmu_step bench, h = 1 ms, road_source 1; FMI 3: held inputs):")
for w in want:
    ir, calls = found[w]
    print(f"  {w:36s} {ir / calls:8.1f}   ({calls} calls)")
'
