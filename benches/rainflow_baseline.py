"""Python baselines for benches/rainflow.sh on the series the Rust bench wrote (raw f64):
fatpack.find_rainflow_ranges (the issue's baseline) and the `rainflow` package's
extract_cycles (ASTM, pure Python). Prints a JSON line with the medians and the Σ ΔF^5 of each
(a check that every tool counted the same series)."""
import argparse
import json
import math
import time

import fatpack
import numpy as np
import rainflow

ap = argparse.ArgumentParser()
ap.add_argument("file")
ap.add_argument("--repeats", type=int, default=5)
ap.add_argument("--rainflow-repeats", type=int, default=3)
a = ap.parse_args()
x = np.fromfile(a.file, dtype="<f8")


def timed(f, n):
    t, out = [], None
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        t.append(time.perf_counter() - t0)
    return sorted(t)[len(t) // 2], out


fp_s, ranges = timed(lambda: fatpack.find_rainflow_ranges(x), a.repeats)
xl = x.tolist()
rf_s, cycles = timed(lambda: list(rainflow.extract_cycles(xl)), a.rainflow_repeats)
print(json.dumps({
    "n": len(x),
    "fatpack": fatpack.__version__ if hasattr(fatpack, "__version__") else "0.7.8",
    "fatpack_s": fp_s,
    "fatpack_sum5": math.fsum(ranges ** 5),
    "rainflow_s": rf_s,
    "rainflow_sum5": math.fsum(c * r ** 5 for r, _, c, _, _ in cycles),
    "rainflow_rows": len(cycles),
}))
