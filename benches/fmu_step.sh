#!/usr/bin/env bash
# Benchmark of the FMU step: ns per fmi2DoStep (h = 1 ms, road_source 1, six inputs, first-order
# hold) through the C ABI, the same for FMI 3 (held inputs), and scipy.signal.lsim on the same
# system and input, back to back.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
py="$(bash tests/venv.sh)/bin/python"
out="${CARGO_TARGET_DIR:-$root/target}/bench/fmu_step"
cargo bench --bench fmu_step --quiet -- 1 "$out" >/dev/null 2>&1 || true   # build
rust=$(cargo bench --bench fmu_step --quiet -- 7 "$out" | tail -1)
lsim=$("$py" benches/fmu_lsim_baseline.py "$out" --repeats 5)
"$py" - "$rust" "$lsim" <<'PY'
import json, sys
r, l = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"fmi2DoStep alone (median of {r['repeats']} x {r['steps']} steps): {r['do_step_ns']:8.1f} ns/step")
print(f"rig step: SetReal(6) + SetRealInputDerivatives(6) + DoStep + GetReal(F): {r['rig_step_ns']:8.1f} ns/step")
print(f"fmi3DoStep alone: {r['fmi3_do_step_ns']:8.1f} ns/step; FMI 3 rig step: SetFloat64(6) + DoStep + GetFloat64(F): {r['fmi3_rig_step_ns']:8.1f} ns/step")
print(f"scipy {l['scipy']} signal.lsim, same system and input:  {l['lsim_ns']:8.1f} ns/step")
print(f"ratio lsim / fmi2DoStep: {l['lsim_ns'] / r['do_step_ns']:.1f}x; lsim / rig step: {l['lsim_ns'] / r['rig_step_ns']:.1f}x")
print(f"max |F_lsim - F_fmu| / max |F|: {l['max_rel_diff']:.2e}")
PY
