#!/usr/bin/env bash
# Benchmark of the spectral analysis: the σ_F table (3 roads × 5 speeds × 20001 points) in Rust and in the
# vectorized numpy baseline, run back to back on the same machine. Prints medians and ratios.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
py="$(bash tests/venv.sh)/bin/python"
cargo bench --bench analyze --quiet -- 0 >/dev/null 2>&1 || true   # build
rust=$(cargo bench --bench analyze --quiet -- 51 | tail -1)
numpy=$("$py" benches/numpy_analyze.py --repeats 7)
"$py" - "$rust" "$numpy" <<'PY'
import json, sys
r, n = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"rust (modal, median of {r['repeats']}):     {r['rust_s']*1e3:9.2f} ms")
print(f"numpy {n['numpy']} direct eq. (45) per case: {n['direct_s']*1e3:9.2f} ms   ratio {n['direct_s']/r['rust_s']:6.1f}x")
print(f"numpy {n['numpy']} H_q shared by all cases:  {n['shared_s']*1e3:9.2f} ms   ratio {n['shared_s']/r['rust_s']:6.1f}x")
PY
