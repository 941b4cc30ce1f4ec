#!/usr/bin/env bash
# Benchmark of `kingpin compress`'s numerics (kingpin::compress) on one hour at 1 kHz of 8
# channels (3.6·10⁶ samples each, every channel a criterion, k = 3, 5, 8, keep 0.95, 1 s
# windows, 0.05 s crossfades). Prints the median of REPEATS runs (default 5); target < 1 s.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
repeats=${1:-5}
cargo bench -j1 --bench compress --quiet -- 1 >/dev/null 2>&1 || cargo bench -j1 --bench compress -- 1   # build
out=$(cargo bench -j1 --bench compress --quiet -- "$repeats" | tail -1)
echo "$out"
python3 - "$out" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
print(f"compress of {r['channels']} channels x {r['n']} samples (1 h at 1 kHz), median of {r['repeats']}: "
      f"{r['median_s']*1e3:.0f} ms (min {r['min_s']*1e3:.0f}, max {r['max_s']*1e3:.0f}); target < 1000 ms")
print(f"  output {r['out']} samples ({r['n']/r['out']:.2f}x shorter), {r['splices']} splices, "
      f"smallest damage kept {r['worst_kept']:.4f}")
PY
