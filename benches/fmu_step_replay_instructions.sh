#!/usr/bin/env bash
# Instructions of single FMU steps (fmi2DoStep + fmi2GetReal(F) through the C ABI, h = 1 ms,
# road C at 20 m/s, seed 7) of the configurations whose steps run no refill units: road_source 1
# (six road inputs) and 2 (front axle input, delayed), linear and nonlinear (tire_liftoff), with
# the two-tone road of benches/step_latency.rs set by fmi2SetReal before every step, and
# road_source 3 mode 2 (spectral playback). Per configuration, steps spread over SECONDS of
# road (default 3600, one hour): the first after step_latency's 1000 warm-up steps, five spread
# evenly, the last, and the 3 slowest steps of a native run timed by the thread's CPU time
# (`fmu_step_replay scan`: candidates, should a step do more work than the others). Each step K
# is recorded (`fmu_step_replay record`: the FMU state WARM = 500 steps before it, serialized)
# and counted as (restore + WARM + 1 steps) - (restore + WARM steps); the replay checks that F
# after its last step equals the native run's bit for bit. The median is over the counted steps.
# Usage: bash benches/fmu_step_replay_instructions.sh [SECONDS [CONFIG...]]
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
. benches/callgrind_lib.sh
callgrind_setup fmu_step_replay_instructions fmu_step_replay
seconds=${1:-3600}
shift || true
configs=${*:-rs1_linear rs1_nonlinear rs2_linear rs2_nonlinear rs3_mode2_playback}
warm=500
last=$(python3 -c "print(round($seconds / 1e-3) - 1)")
for config in $configs; do
  scan=$("$bin" scan "$config" "$seconds")
  steps=$(python3 - "$last" "$scan" <<'PY'
import json, sys
last, scan = int(sys.argv[1]), json.loads(sys.argv[2])
first = 1000
spread = [first + (last - first) * i // 6 for i in range(1, 6)]
print(" ".join(f"{k}:{t}" for k, t in [(first, "spread"), *[(k, "spread") for k in spread], (last, "spread")]
               + [(k, "slowest") for k, _ in scan["slowest"]]))
PY
)
  rows=""
  for st in $steps; do
    k=${st%%:*}
    file="$out/$config-$k.state"
    "$bin" record "$config" "$k" "$warm" "$file" > /dev/null
    one=$(callgrind_total "$out" "$bin" replay "$config" "$file" "$warm" 1)
    zero=$(callgrind_total "$out" "$bin" replay "$config" "$file" "$warm" 0)
    rows="$rows $st:$((one - zero))"
  done
  python3 - "$config" "$scan" $rows <<'PY'
import json, sys
config, scan = sys.argv[1], json.loads(sys.argv[2])
rows = []
for r in sys.argv[3:]:
    k, kind, instr = r.split(":")
    rows.append((int(k), kind, int(instr)))
counts = sorted(r[2] for r in rows)
med = counts[len(counts) // 2]
top = max(rows, key=lambda r: r[2])
spread = ", ".join(f"{k}: {i}" for k, kind, i in rows if kind == "spread")
slow = ", ".join(f"{k}: {i}" for k, kind, i in rows if kind == "slowest")
print(f"{config}: {scan['steps']} steps; instructions per step (step: count)")
print(f"  spread over the run:      {spread}")
print(f"  slowest natively (CPU):   {slow}")
print(f"  steps after which a tire is lifted off (lifted_any): {scan['lifted_steps']}")
print(f"  max {top[2]} (step {top[0]}), median {med}, max/median {top[2] / med:.3f}, min {counts[0]}")
PY
done
