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
import warnings

ROOT = pathlib.Path(__file__).resolve().parents[1]
KINGPIN = ROOT / "target" / "release" / "kingpin"


def medians(fns, repeats):
    """The median time of each function, the runs interleaved (so a change of the machine's
    load falls on every function alike)."""
    times = [[] for _ in fns]
    for _ in range(repeats):
        for fn, ts in zip(fns, times):
            t0 = time.perf_counter()
            fn()
            ts.append(time.perf_counter() - t0)
    return [statistics.median(ts) for ts in times]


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
    ap.add_argument("--repeats", type=int, default=21, help="runs of each spectral case (median)")
    ap.add_argument("--sim-repeats", type=int, default=3, help="runs of each simulate case (median)")
    ap.add_argument("--hours", type=float, default=1.0, help="length of the simulate case in h (0: none)")
    a = ap.parse_args()
    if not KINGPIN.exists():
        sys.exit(f"{KINGPIN} is missing: ./run.sh (or cargo build --release --bins) first")
    import kingpin

    warnings.simplefilter("ignore", kingpin.KingpinWarning)  # road D at 25 m/s: F_min < 0
    print(f"kingpin {kingpin.__version__} from {pathlib.Path(kingpin.__file__).parent}")
    # Warm up: the page cache of the binary and the extension.
    cli("analyze", "--csv")
    kingpin.analyze()

    t_cli, t_py, t_ext = medians([lambda: cli("analyze", "--csv", "--full-precision"), lambda: kingpin.analyze(),
                                  lambda: kingpin._kingpin.analyze([])], a.repeats)
    report("spectral: analyze, 3 roads x 5 speeds", t_cli, t_py, 0.10)
    # The wrapper alone: keyword arguments to flags and the DataFrame, over the extension call.
    print(f"{'  the extension call alone (no DataFrame)':<44} {t_ext:9.4f} s: the Python layer adds "
          f"{1e3 * (t_py - t_ext):.2f} ms ({100 * (t_py / t_ext - 1):.1f} %)")

    t_cli, t_py = medians([lambda: cli("fatigue", "--csv"), lambda: kingpin.fatigue()], a.repeats)
    report("spectral: fatigue, 3 roads x 5 speeds", t_cli, t_py, 0.10)

    if a.hours <= 0:
        return
    duration = 3600.0 * a.hours
    args = ["--road", "C", "--speed", "20", "--seed", "1", "--duration", repr(duration)]
    with tempfile.TemporaryDirectory() as d:
        out = pathlib.Path(d) / "sim.csv"
        t_cli, t_py, t_py0 = medians([
            lambda: cli("simulate", *args, "-o", out),
            lambda: kingpin.simulate(road="C", speed=20, seed=1, duration=duration),
            lambda: kingpin.simulate(road="C", speed=20, seed=1, duration=duration, arrays=False),
        ], a.sim_repeats)
    report(f"time domain: simulate {a.hours:g} h, arrays", t_cli, t_py, 0.02)
    report(f"time domain: simulate {a.hours:g} h, summary only", t_cli, t_py0, 0.02)
    print(f"{'  the arrays over the summary-only run':<44} +{t_py - t_py0:.3f} s "
          f"({100 * (t_py / t_py0 - 1):.1f} %: 15 channels of 8-byte floats, first touch of the pages)")


if __name__ == "__main__":
    main()
