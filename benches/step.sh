#!/usr/bin/env bash
# Benchmark of the integrator: ns per integrator step at h = 1 ms (Rust, median of repeats)
# and scipy.signal.lsim on the same 18-state system and input, run back to back on the same
# machine. Prints the medians and the ratio.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
py="${KINGPIN_PYTHON:-$(bash tests/venv.sh)/bin/python}"
mkdir -p target
sys_json=target/bench_step_system.json
cargo bench --bench step --no-run --quiet 2>/dev/null || cargo bench --bench step --no-run
load=$(cut -d' ' -f1-3 /proc/loadavg)
rust=$(cargo bench --bench step --quiet -- "${1:-501}" "$sys_json" | tail -1)
lsim=$("$py" benches/lsim_baseline.py "$sys_json" --repeats "${2:-7}")
"$py" - "$rust" "$lsim" "$load" "$(nproc)" <<'PY'
import json, sys
r, l = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"load average {sys.argv[3]} on {sys.argv[4]} cores")
print(f"h = {r['h']*1e3:g} ms, {r['steps']} steps per repeat, {r['repeats']} repeats: median (min) ns/step")
print(f"rust do_step alone (six inputs, FOH):                 {r['do_step_ns']:8.1f} ({r['do_step_min_ns']:.1f})")
print(f"rust do_step alone, dense 18x30 fallback kernel:      {r['do_step_dense_ns']:8.1f} ({r['do_step_dense_min_ns']:.1f})")
print(f"rust set inputs+slopes, do_step, read F (source 1):   {r['full_step_six_ns']:8.1f} ({r['full_step_six_min_ns']:.1f})")
print(f"rust set input+slope, do_step, read F (source 2):     {r['full_step_delayed_ns']:8.1f} ({r['full_step_delayed_min_ns']:.1f})")
print(f"rust do_step with a new h (exp of the 30x30 E*h):    {r['new_h_us']*1e3:8.0f} ({r['new_h_min_us']*1e3:.0f})")
print(f"scipy {l['scipy']} lsim(interp=True), {l['steps']} steps:     {l['lsim_ns']:8.1f} ({l['lsim_min_ns']:.1f})")
print(f"ratio lsim / rust source 1 step: {l['lsim_ns']/r['full_step_six_ns']:.0f}x   "
      f"(lsim / do_step alone: {l['lsim_ns']/r['do_step_ns']:.0f}x)")
print(f"same problem: max |F_lsim - F_rust| / max |F| = {l['max_rel_diff_F']:.1e}")
PY
