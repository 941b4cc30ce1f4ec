#!/usr/bin/env bash
# Benchmark of the profile PSD: `kingpin road` on a 100 km profile at 0.05 m (2·10⁶ points)
# against scipy.signal.welch with the same segments (4096 samples, Hann, 50 % overlap), in the
# same run. Both read the same CSV file and fit the same line: kingpin road --csv end to end
# (process start, CSV parse, Welch, fit) vs numpy.loadtxt + scipy.signal.welch + the weighted
# least-squares fit; and the Welch + fit step alone, on an array in memory, of the library
# (benches/road_psd.rs) and of scipy.
# Prints medians of REPEATS runs (default 7) and the ratio.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
repeats=${REPEATS:-7}
py="$(bash tests/venv.sh)/bin/python"
cargo build --release --locked --quiet -p kingpin-cli --bin kingpin
kp="${CARGO_TARGET_DIR:-$root/target}/release/kingpin"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$py" - "$dir/p100km.csv" <<'PY'
import sys, numpy as np
n, dx = 2_000_000, 0.05
rng = np.random.default_rng(1)
z = np.cumsum(rng.normal(0, 1.3e-3, n))   # a random walk: w = 2, class C-like
x = np.arange(n) * dx
np.savetxt(sys.argv[1], np.column_stack([x, z]), fmt=["%.2f", "%.9e"], delimiter=",", header="x,z", comments="")
PY
cargo bench --bench road_psd --quiet -- 0 >/dev/null 2>&1 || true   # build
lib=$(cargo bench --bench road_psd --quiet -- "$repeats" | tail -1)
times=()
for _ in $(seq "$repeats"); do
  s=$(date +%s.%N); "$kp" road --profile "$dir/p100km.csv" --csv > "$dir/out.csv"; e=$(date +%s.%N)
  times+=("$(echo "$e - $s" | bc -l)")
done
"$py" - "$dir/p100km.csv" "$repeats" "$(tail -1 "$dir/out.csv")" "$lib" "${times[@]}" <<'PY'
import json, math, statistics, sys, time
import numpy as np, scipy
from scipy.signal import welch
path, repeats, ours_row, lib = sys.argv[1], int(sys.argv[2]), sys.argv[3], json.loads(sys.argv[4])
rust = statistics.median(float(t) for t in sys.argv[5:])
def pipeline():
    x, z = np.loadtxt(path, delimiter=",", skiprows=1, unpack=True)
    dx = (x[-1] - x[0]) / (len(x) - 1)
    f, G = welch(z, fs=1 / dx, window="hann", nperseg=4096, noverlap=2048)
    om, S = 2 * math.pi * f, G / (2 * math.pi)
    lo, hi = max(om[4], 2 * math.pi / 100), min(0.8 * math.pi / dx, 2 * math.pi / 0.1)
    m = (om >= lo) & (om <= hi)
    slope, icpt = np.polyfit(np.log(om[m]), np.log(S[m]), 1, w=np.sqrt(1 / om[m]))
    return z, dx, math.exp(icpt), -slope
full, only = [], []
for _ in range(repeats):
    t = time.perf_counter(); z, dx, s0, w = pipeline(); full.append(time.perf_counter() - t)
    t = time.perf_counter()
    f, G = welch(z, fs=1 / dx, window="hann", nperseg=4096, noverlap=2048)
    om, S = 2 * math.pi * f, G / (2 * math.pi)
    m = (om >= om[4]) & (om <= 0.8 * math.pi / dx)
    np.polyfit(np.log(om[m]), np.log(S[m]), 1, w=np.sqrt(1 / om[m]))
    only.append(time.perf_counter() - t)
py_full, py_welch = statistics.median(full), statistics.median(only)
print(f"profile: 2000000 points at 0.05 m (100 km), Welch 4096 samples, 976 segments; medians of {repeats}")
print(f"kingpin road --csv (end to end):                 {rust*1e3:9.1f} ms   S_d0,w = {ours_row.split(',')[0]}, {ours_row.split(',')[1]}")
print(f"numpy {np.__version__} loadtxt + scipy {scipy.__version__} welch + fit: {py_full*1e3:9.1f} ms   ratio {py_full/rust:5.1f}x   S_d0,w = {s0:.6e}, {w:.6f}")
print(f"Welch + fit on an array in memory: library {lib['rust_s']*1e3:7.1f} ms, scipy {py_welch*1e3:7.1f} ms   ratio {py_welch/lib['rust_s']:5.1f}x")
PY
