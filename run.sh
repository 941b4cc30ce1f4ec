#!/usr/bin/env bash
# The main job on a fresh machine: build everything, print the paper's results (eq. 74 and the
# 3σ table of eq. 70), write a drive file, build and install the Python package, run a sweep of
# 64 cases on Dask, package the three-platform FMU and simulate it with fmpy.
set -euo pipefail
cd "$(dirname "$0")"
cargo build --release --locked --bins
echo "== natural frequencies, eq. (74)"
./target/release/kingpin frequencies
echo "== kingpin force extremes, eq. (70): roads B, C, D at 5..25 m/s"
./target/release/kingpin analyze
echo "== drive file: road C, 20 m/s, seed 7, one 51.25 s period at 1 ms"
./target/release/kingpin realize --road C --speed 20 --seed 7 -o target/drive_C_20mps_seed7.csv
echo "wrote target/drive_C_20mps_seed7.csv"
echo "== Python package kingpin: an abi3 wheel for Python >= 3.9 (maturin), installed into .venv"
venv=$(bash tests/venv.sh)
bash python/build_wheel.sh "$venv"
"$venv/bin/python" -c "import kingpin; print(kingpin.analyze(road='C', speeds=[20]).to_string(index=False))"
echo "== sweep: 64 cases of payload, damper and tire tolerances on a road mix, on a Dask LocalCluster"
mkdir -p target/sweep
"$venv/bin/kingpin-sweep" python/examples/sweep.toml --no-progress
echo "== FMU"
./packaging/setup_cross.sh
./packaging/build_fmu.sh
"$venv/bin/python" - <<'PY'
import sys
import fmpy, numpy as np
from fmpy.validation import validate_fmu
fmu = "target/fmu/TractorSemitrailer.fmu"
problems = validate_fmu(fmu)
print("fmpy validate_fmu:", problems or "no problems")
if problems:
    sys.exit("run.sh: fmpy found problems in the FMU")
r = fmpy.simulate_fmu(fmu, start_values={"road_source": 3, "road_class": 3, "v": 20, "seed": 7},
                      stop_time=120, step_size=1e-3, output_interval=1e-3, output=["F", "F_total", "sigma_F"])
late = r["time"] > 10
print(f"fmpy, road C at 72 km/h, 120 s, h = 1 ms: std(F) = {r['F'][late].std():.1f} N over 110 s of a "
      f"random road that never repeats (a few % from sigma_F; an hour: 0.2 %), "
      f"sigma_F (spectral) = {r['sigma_F'][-1]:.1f} N, max F_total = {r['F_total'].max():.0f} N")
PY
