"""``kingpin-sweep PLAN.toml [-o OUT] [--workers N] [--scheduler ADDRESS] [--engine native|fmu]``.

Exit status: 0 when every case ran, 1 when some cases have an error, 2 for a bad plan or bad
arguments (nothing ran), 130 when interrupted (the finished batches are on disk; the same
command resumes).
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading
from typing import List, Optional

from .plan import PlanError
from .runner import STOP, SweepInterrupted, run


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="kingpin-sweep",
        description="Runs the cases of a sweep plan (TOML) on Dask: one row per case in a Parquet file, "
                    "its percentiles in OUT.summary.csv, and for design = \"sobol\" the Sobol indices "
                    "(OUT.sobol.csv, OUT.sobol.png).",
        epilog="Exit status: 0 every case ran; 1 some cases have an error (their rows say which); 2 a bad "
               "plan or argument, nothing ran; 130 interrupted, the same command resumes. The plan's "
               "format: docs/sweep.md.")
    p.add_argument("plan", metavar="PLAN.toml", help="the sweep plan")
    p.add_argument("-o", "--output", metavar="OUT", help="the Parquet file [default: the plan's output]")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes of the embedded LocalCluster [default: one per core]")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run on the Dask cluster whose scheduler is at ADDRESS (tcp://host:8786)")
    p.add_argument("--engine", choices=["native", "fmu"], default="native",
                   help="native: the Rust core; fmu: time-domain cases through the FMU with fmpy [default: native]")
    p.add_argument("--fmu", metavar="PATH", help="the FMU of --engine fmu [default: the plan's fmu]")
    p.add_argument("--batch-size", type=int, metavar="N", help="cases a batch [default: adaptive]")
    bar = p.add_mutually_exclusive_group()
    bar.add_argument("--progress", action="store_true", default=None, help="a progress bar even when stderr is no terminal")
    bar.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    return p


def _on_sigint(signum, frame) -> None:
    # The first Ctrl-C stops the sweep after the batch that finishes next (it reaches disk);
    # a second one interrupts at once.
    STOP.set()
    signal.signal(signal.SIGINT, signal.default_int_handler)


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(argv)
    STOP.clear()
    in_main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, _on_sigint) if in_main else None
    try:
        df = run(args.plan, output=args.output, workers=args.workers, scheduler=args.scheduler,
                 engine=args.engine, fmu=args.fmu, batch_size=args.batch_size, progress=args.progress)
    except PlanError as e:
        print(f"kingpin-sweep: {e}", file=sys.stderr)
        return 2
    except SweepInterrupted as e:
        print(f"kingpin-sweep: {e}", file=sys.stderr)
        return 130
    finally:
        if in_main:
            signal.signal(signal.SIGINT, previous)
    summary = df.attrs["summary"]
    print(summary.to_string(index=False, float_format=lambda x: f"{x:.6g}"))
    return 1 if df["error"].notna().any() else 0
