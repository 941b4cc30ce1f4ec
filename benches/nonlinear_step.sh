#!/usr/bin/env bash
# Benchmark of the nonlinear step: ns per step (Simulator::do_step + output F, h = 1 ms, the generated
# road that never repeats) of the nonlinear integrator (tire lift-off, bump stops 4 cm / 5 cm)
# against the linear one in the same run, on road C at 20 m/s and road D at 25 m/s.
# Usage: bash benches/nonlinear_step.sh [REPEATS [STEPS]]
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
r=$(cargo bench --bench nonlinear_step --quiet -- "${1:-101}" "${2:-20000}" | tail -1)
python3 - "$r" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
print(f"median (min) of {r['repeats']} x {r['steps']} steps of h = {r['h'] * 1e3:g} ms, road_source 3 (streaming road):")
for road in ("C", "D"):
    c = r[road]
    print(f"  road {road} at {c['v']:g} m/s: linear {c['linear_ns']:7.1f} ({c['linear_min_ns']:.1f}) ns/step, "
          f"nonlinear {c['nonlinear_ns']:7.1f} ({c['nonlinear_min_ns']:.1f}) ns/step, "
          f"ratio {c['ratio']:.2f}x (target <= 4x); {c['event_steps']} event steps, "
          f"{c['newton_per_step']:.2f} Newton iterations per step")
PY
