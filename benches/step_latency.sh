#!/usr/bin/env bash
# Worst-case step latency for a 1 kHz rig loop: per configuration (road source, mode, road
# generator, linear/nonlinear) the median, P99.9, P99.999 and maximum of fmi2DoStep +
# fmi2GetReal(F) at h = 1 ms, the same for an empty interval (noise floor), and the median over
# 136.5 s blocks of each block's slowest step, against the target
# median block maximum <= 5 x median step + the noise floor (the median block maximum of a spin
# as long as the median step, timed in the same loop; the empty interval is shown too).
# Statistics of each step's least time over REPEATS runs (default 3): preemption by other processes
# drops out, the step's own work stays.
# Usage: bash benches/step_latency.sh [SECONDS [CLOCK [REPEATS [NAME]]]]   (simulated seconds per
# configuration, default 3600 = 1 h; CLOCK wall (default) or cpu: the thread's CPU time, without preemption)
set -euo pipefail
cd "$(cd "$(dirname "$0")/.." && pwd)"
out=$(cargo bench -j1 --bench step_latency --quiet -- "$@")
python3 - "$out" <<'PY'
import json, sys
rows = [json.loads(l) for l in sys.argv[1].splitlines() if l.startswith("{")]
r0 = rows[0]
print(f"{r0['seconds']:g} s of simulated time per configuration at h = 1 ms, clock {r0['clock']}, "
      f"{r0['blocks']} blocks of {r0['block_s']} s after 1 s of warm-up; ns per step, each step's least time over {r0['repeats']} repeats")
print("| configuration | median | P99.9 | P99.999 | max | median block max | empty interval: median / P99.9 / P99.999 / max / median block max | spin of the median step's length: same | bound: 5 x median + spin's median block max | within | one run: median block max / max | first step |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
q = lambda s: f"{s['median']} / {s['p99_9']} / {s['p99_999']} / {s['max']} / {s['block_max_median']}"
for r in rows:
    s = r["step_ns"]
    print(f"| {r['name']} | {s['median']} | {s['p99_9']} | {s['p99_999']} | {s['max']} | **{s['block_max_median']}** | "
          f"{q(r['empty_ns'])} | {q(r['spin_ns'])} | {r['bound_ns']} | {'yes' if r['within'] else 'no'} | {r['single_run']['block_max_median']} / {r['single_run']['max']} | {r['first_step_ns']} |")
PY
