"""What a sweep costs (a benchmark, not a test): the same cases as a plain Python loop over the
package's API, and as kingpin-sweep on a LocalCluster of 1 and of 2 worker processes, measured in
the same run, one after the other.

- spectral: `--cases` (default 10,000) Latin-hypercube cases of payload, damper and tire on a road
  mix (analyze, fatigue and extremes --tire-liftoff each);
- time-domain: `--td-cases` (default 100) cases of `--td-duration` s (default 3600), linear (no
  nonlinear option) and nonlinear (tire lift-off, bump stops, friction), plus the CLI's
  `kingpin simulate` of the first `--cli-cases` cases as separate processes (CSV to a file).

The sweep's time is the whole of kingpin.sweep.run (cluster start, batches, Parquet parts, final
table); the loop's is the loop over kingpin.sweep.evaluate.evaluate, which is the package's
calls for a case and nothing else. Prints each time, the time a case and the ratios
(targets: 2 workers >= 1.7x 1 worker on 2 cores; 1 worker within 15 % of the loop spectral, 5 %
of the CLI time-domain). Run after ./run.sh:

    .venv/bin/python benches/sweep.py [--cases N] [--td-cases N] [--td-duration S] [--cli-cases N]
                                      [--only spectral|time-domain]
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time
import warnings

from kingpin.sweep import load_plan, run
from kingpin.sweep.design import cases as design_cases
from kingpin.sweep.evaluate import evaluate

ROOT = pathlib.Path(__file__).resolve().parents[1]
KINGPIN = ROOT / "target" / "release" / "kingpin"

SPECTRAL = """\
[sweep]
design = "lhs"
samples = {n}
seed = 1
analysis = "spectral"
[factors]
road = ["B", "C", "C", "D"]
speed = {{ triangular = [15.0, 22.0, 25.0] }}
m_S = {{ uniform = [15000.0, 34000.0] }}
c_4 = {{ normal = [40000.0, 2000.0] }}
k_14 = {{ normal = [2.5e6, 0.125e6] }}
"""

TIME_DOMAIN = """\
[sweep]
design = "monte-carlo"
samples = {n}
seed = 2
analysis = "time-domain"
duration = {duration}
tire_liftoff = {nonlinear}
[vehicle]
{vehicle}
[factors]
road = ["C", "D"]
speed = [20.0, 25.0]
m_S = {{ uniform = [20000.0, 30000.0] }}
"""
NONLINEAR_VEHICLE = "gap_c_2 = 0.03\ngap_r_2 = 0.04\nF_fr_1 = 300.0\nc_reb_4 = 60000.0"


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def loop(plan):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return [evaluate(plan, c) for c in design_cases(plan)]


def sweep(plan_path, workers, out):
    return run(plan_path, workers=workers, output=out, progress=False, log=lambda m: None)


def cli_simulate(plan, cases, tmp):
    total = 0.0
    for c in cases:
        args = [str(KINGPIN), "simulate", "--road", c["road"].label, "--speed", repr(c["speed"]), "--seed",
                str(c["seed"]), "--duration", repr(plan.duration), "--dt", repr(plan.dt), "-o", str(tmp / "s.csv")]
        if plan.tire_liftoff:
            args.append("--tire-liftoff")
        vehicle = tmp / "v.toml"
        from kingpin.sweep.plan import make_vehicle

        vehicle.write_text(make_vehicle(plan.preset, plan.vehicle_toml, plan.vehicle_fixed,
                                        {"m_S": c["m_S"]}).to_toml())
        args += ["--vehicle", str(vehicle)]
        t, r = timed(lambda: subprocess.run(args, capture_output=True, text=True, check=False))
        assert r.returncode == 0, r.stderr
        total += t
    return total / len(cases)


def compare(name, plan_text, tmp, cli_cases=0):
    path = tmp / f"{name}.toml"
    path.write_text(plan_text)
    plan = load_plan(path)
    n = len(design_cases(plan))
    t_loop, rows = timed(lambda: loop(plan))
    assert all(r["error"] is None for r in rows), [r["error"] for r in rows if r["error"]][:3]
    t1, df1 = timed(lambda: sweep(path, 1, str(tmp / f"{name}_1.parquet")))
    t2, df2 = timed(lambda: sweep(path, 2, str(tmp / f"{name}_2.parquet")))
    assert df1.drop(columns="wall_s").equals(df2.drop(columns="wall_s"))
    print(f"{name}: {n} cases")
    print(f"  plain loop over the API   {t_loop:9.2f} s   {1e3 * t_loop / n:9.2f} ms a case")
    print(f"  sweep, 1 worker           {t1:9.2f} s   {1e3 * t1 / n:9.2f} ms a case   {t1 / t_loop:.3f} x the loop")
    print(f"  sweep, 2 workers          {t2:9.2f} s   {1e3 * t2 / n:9.2f} ms a case   speed-up {t1 / t2:.2f} x 1 worker")
    if cli_cases:
        per = cli_simulate(plan, design_cases(plan)[:cli_cases], tmp)
        print(f"  CLI simulate, {cli_cases} cases      {per:9.2f} s a case;  sweep 1 worker {t1 / n / per:.3f} x the CLI")
    sys.stdout.flush()


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cases", type=int, default=10_000)
    p.add_argument("--td-cases", type=int, default=100)
    p.add_argument("--td-duration", type=float, default=3600.0)
    p.add_argument("--cli-cases", type=int, default=5)
    p.add_argument("--only", choices=["spectral", "time-domain"])
    a = p.parse_args()
    print(f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.2f} at the start")
    with tempfile.TemporaryDirectory() as d:
        tmp = pathlib.Path(d)
        if a.only in (None, "spectral"):
            compare("spectral", SPECTRAL.format(n=a.cases), tmp)
        if a.only in (None, "time-domain"):
            for label, nonlinear, vehicle in [("time-domain linear", "false", ""),
                                              ("time-domain nonlinear", "true", NONLINEAR_VEHICLE)]:
                text = TIME_DOMAIN.format(n=a.td_cases, duration=a.td_duration, nonlinear=nonlinear, vehicle=vehicle)
                compare(label, text, tmp, cli_cases=min(a.cli_cases, a.td_cases))
    print(f"load {os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    main()
