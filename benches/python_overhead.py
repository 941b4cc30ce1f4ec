"""The Python package's overhead against the CLI on the same work (a benchmark, not a test).

- spectral: `kingpin analyze` (3 roads x 5 speeds, 20001 nodes) as a CLI process against
  `kingpin.analyze()` in this interpreter (target: <= 10 % more);
- time domain: a one-hour `kingpin simulate` (road C, 20 m/s, 1 ms: 3.6 million rows, the
  linear and the nonlinear run) as a CLI process writing its CSV against `kingpin.simulate()`
  returning the arrays (target: <= 2 % more), and with arrays=False (the summary only).

The CLI's time is the whole process (start, parse, compute, write), the package's the call
(argument building, parse, compute, arrays, DataFrame). Prints each median and the ratio
package / CLI. Run after ./run.sh (the release binary and the installed wheel):

    .venv/bin/python benches/python_overhead.py [--repeats N] [--hours H]
"""
import argparse
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
KINGPIN = ROOT / "target" / "release" / "kingpin"


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times


def cli(*args):
    subprocess.run([str(KINGPIN), *map(str, args)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def report(name, t_cli, t_py, target):
    ratio = t_py / t_cli
    verdict = "within" if ratio <= 1 + target else "OVER"
    print(f"{name:<44} CLI {t_cli:9.3f} s   Python {t_py:9.3f} s   ratio {ratio:6.3f}  "
          f"({verdict} the target of +{100 * target:.0f} %)")
    return ratio


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5, help="runs of each spectral case (median)")
    ap.add_argument("--sim-repeats", type=int, default=3, help="runs of each simulate case (median)")
    ap.add_argument("--hours", type=float, default=1.0, help="length of the simulate case in h")
    a = ap.parse_args()
    if not KINGPIN.exists():
        sys.exit(f"{KINGPIN} is missing: ./run.sh (or cargo build --release --bins) first")
    import kingpin

    print(f"kingpin {kingpin.__version__} from {pathlib.Path(kingpin.__file__).parent}")
    # Warm up: the page cache of the binary and the extension.
    cli("analyze", "--csv")
    kingpin.analyze()

    t_cli, _ = median_time(lambda: cli("analyze", "--csv", "--full-precision"), a.repeats)
    t_py, _ = median_time(lambda: kingpin.analyze(), a.repeats)
    report("spectral: analyze, 3 roads x 5 speeds", t_cli, t_py, 0.10)

    t_cli, _ = median_time(lambda: cli("fatigue", "--csv"), a.repeats)
    t_py, _ = median_time(lambda: kingpin.fatigue(), a.repeats)
    report("spectral: fatigue, 3 roads x 5 speeds", t_cli, t_py, 0.10)

    duration = 3600.0 * a.hours
    args = ["--road", "C", "--speed", "20", "--seed", "1", "--duration", repr(duration)]
    with tempfile.TemporaryDirectory() as d:
        out = pathlib.Path(d) / "sim.csv"
        t_cli, _ = median_time(lambda: cli("simulate", *args, "-o", out), a.sim_repeats)
    t_py, _ = median_time(lambda: kingpin.simulate(road="C", speed=20, seed=1, duration=duration), a.sim_repeats)
    report(f"time domain: simulate {a.hours:g} h, arrays", t_cli, t_py, 0.02)
    t_py0, _ = median_time(lambda: kingpin.simulate(road="C", speed=20, seed=1, duration=duration, arrays=False),
                           a.sim_repeats)
    report(f"time domain: simulate {a.hours:g} h, summary only", t_cli, t_py0, 0.02)


if __name__ == "__main__":
    main()
