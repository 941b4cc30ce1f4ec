#!/usr/bin/env bash
# Benchmark of the drive-file realization: a 2^22-sample realization of F in Rust (from the parameters: model,
# lines, H_F, inverse FFT) and numpy.fft.irfft of the same size, back to back in one run.
# Prints the medians and the ratio (target: Rust <= 1.5x numpy).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
py="$(bash tests/venv.sh)/bin/python"
repeats=${1:-9}
cargo bench --bench realize --quiet -- 1 >/dev/null 2>&1 || cargo bench --bench realize -- 1   # build
rust=$(cargo bench --bench realize --quiet -- "$repeats" | tail -1)
numpy=$("$py" benches/numpy_realize.py --repeats "$repeats")
"$py" - "$rust" "$numpy" <<'PY'
import json, sys
r, n = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"F realization, n = {r['n']} samples, {r['lines']:.0f} lines (medians of {r['repeats']})")
print(f"  rust cold (from Params, FFT planned):  {r['total_s']*1e3:8.1f} ms")
print(f"    model + modal + road lines:          {r['setup_s']*1e3:8.1f} ms")
print(f"    H_F(i w_k) * Z_k on the lines:       {r['lines_s']*1e3:8.1f} ms")
print(f"    real inverse FFT incl. planning:     {r['fft_s']*1e3:8.1f} ms")
print(f"  rust warm (FFT plan reused):           {r['warm_s']*1e3:8.1f} ms")
print(f"  numpy {n['numpy']} irfft (plan cached):     {n['irfft_s']*1e3:8.1f} ms")
print(f"  ratio cold / numpy: {r['total_s']/n['irfft_s']:.2f}   warm / numpy: {r['warm_s']/n['irfft_s']:.2f}   (target <= 1.5)")
PY
