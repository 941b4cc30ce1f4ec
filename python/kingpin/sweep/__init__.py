"""Sweeps: a population of cases (payload, tolerances, road mix, speeds, seeds) from a TOML plan,
run on Dask, to one Parquet table and its summary.

``kingpin-sweep PLAN.toml`` (or ``python -m kingpin.sweep``) on the command line, or
:func:`run` from Python. The plan's format is in docs/sweep.md.
"""

from .plan import Plan, PlanError, load_plan
from .runner import SweepInterrupted, run

__all__ = ["run", "load_plan", "Plan", "PlanError", "SweepInterrupted"]
