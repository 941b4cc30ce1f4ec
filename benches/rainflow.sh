#!/usr/bin/env bash
# Benchmark of rainflow counting of 3.6·10⁶ samples (1 h of F at 1 kHz) by
# the library (streaming, ASTM E1049-85) and, on the same series in the same run, by
# fatpack.find_rainflow_ranges and the `rainflow` package (pinned in tests/requirements.txt).
# Prints the medians and the ratios (target: >= 30x fatpack), and the spectral DEL table
# against the sigma_F table (target: <= 2x).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
py="$(bash tests/venv.sh)/bin/python"
repeats=${1:-9}
series=$(mktemp /tmp/kingpin-rainflow-XXXXXX.f64)
trap 'rm -f "$series"' EXIT
cargo bench --bench rainflow --quiet -- 1 >/dev/null 2>&1 || cargo bench --bench rainflow -- 1   # build
rust=$(cargo bench --bench rainflow --quiet -- "$repeats" "$series" | tail -1)
base=$("$py" benches/rainflow_baseline.py "$series")
"$py" - "$rust" "$base" <<'PY'
import json, sys
r, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"rainflow of n = {r['n']} samples (1 h of F at 1 kHz, road C, 20 m/s); medians")
print(f"  kingpin streaming count (sums only):      {r['count_s']*1e3:9.1f} ms   ({r['cycles']:.0f} cycles, residue <= {r['max_residue']} points)")
print(f"  kingpin count + every cycle into a Vec:   {r['collect_s']*1e3:9.1f} ms   ({r['rows']} rows)")
print(f"  fatpack {b['fatpack']} find_rainflow_ranges:   {b['fatpack_s']*1e3:9.1f} ms")
print(f"  rainflow 3.2.0 extract_cycles (list):     {b['rainflow_s']*1e3:9.1f} ms   ({b['rainflow_rows']} rows)")
print(f"  ratio fatpack / kingpin:  {b['fatpack_s']/r['count_s']:6.1f}x (count)  {b['fatpack_s']/r['collect_s']:6.1f}x (collect)   target >= 30x")
print(f"  ratio rainflow / kingpin: {b['rainflow_s']/r['count_s']:6.1f}x (count)  {b['rainflow_s']/r['collect_s']:6.1f}x (collect)")
print(f"spectral tables, 3 roads x 5 speeds (prepared model): sigma_F {r['sigma_table_s']*1e3:.2f} ms, DEL (NB, Dirlik, TB) {r['del_table_s']*1e3:.2f} ms, ratio {r['del_table_s']/r['sigma_table_s']:.2f} (target <= 2)")
rel = b['rainflow_sum5'] / r['sum_n_sk'] - 1
print(f"  check: sum n dF^5, rainflow package vs kingpin: {rel:+.1e} relative; fatpack (64 classes, residue closed): {b['fatpack_sum5']/r['sum_n_sk']-1:+.2e}")
assert abs(rel) < 1e-12, rel
PY
