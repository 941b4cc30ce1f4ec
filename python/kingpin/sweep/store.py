"""The sweep's results on disk: batch by batch while it runs, one Parquet file at the end.

While a sweep runs, every finished batch is a file ``OUT.parts/part-<first case>.parquet``,
written to a temporary name and renamed, so a file there is always whole. ``OUT.parts/plan.json``
holds the fingerprint of the cases (the plan's design, analysis and engine): a sweep started
again with the same plan reads the parts and computes only the cases that are missing; with
another plan it refuses to mix them. The final table replaces OUT the same way, and then the
parts are removed.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from typing import Any, Callable, Dict, List, Sequence

import pyarrow as pa
import pyarrow.parquet as pq

from .plan import Plan, PlanError


def fingerprint(plan: Plan, cases: Sequence[Dict[str, Any]], engine: str) -> str:
    """sha256 of what the rows depend on: the cases, the analysis and its settings, the engine."""
    what = {
        "analysis": plan.analysis, "k": plan.k, "n_ref": plan.n_ref, "duration": plan.duration, "dt": plan.dt,
        "tire_liftoff": plan.tire_liftoff, "f_max": plan.f_max, "points": plan.points, "engine": engine,
        "preset": plan.preset, "vehicle_toml": plan.vehicle_toml, "vehicle_fixed": [list(x) for x in plan.vehicle_fixed],
        "cases": [[repr(getattr(v, "label", v)) for v in c.values()] for c in cases],
        "profiles": sorted({c["road"].profile for c in cases if "road" in c and c["road"].profile}),
        "missions": sorted({(c["mission"].label, c["mission"].text) for c in cases if "mission" in c}),
    }
    return hashlib.sha256(json.dumps(what, sort_keys=True).encode()).hexdigest()


def write_atomically(path: str, write: Callable[[str], None], suffix: str = "") -> None:
    """``write(tmp)`` to a temporary name beside ``path``, then renamed over it: a reader sees
    the old file or the whole new one, never half of it (nothing is left on an error).
    ``suffix`` keeps the extension that some writers go by (``.png``)."""
    tmp = f"{path}.tmp-{os.getpid()}{suffix}"
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _atomic_parquet(table: pa.Table, path: str) -> None:
    write_atomically(path, lambda tmp: pq.write_table(table, tmp))


def _write_json(value: Any, path: str) -> None:
    with open(path, "w", encoding="utf-8") as f:
        json.dump(value, f)


class Store:
    """The parts folder of one output file."""

    def __init__(self, output: str, fingerprint: str, n_cases: int) -> None:
        self.output = output
        self.parts = output + ".parts"
        self.fingerprint = fingerprint
        self.n_cases = n_cases
        self.manifest = os.path.join(self.parts, "plan.json")

    def open(self) -> List[Dict[str, Any]]:
        """The rows already on disk (none for a new sweep); creates the parts folder."""
        out_dir = os.path.dirname(os.path.abspath(self.output))
        if not os.path.isdir(out_dir):
            raise PlanError(f"output: {self.output}: the folder {out_dir} does not exist")
        if os.path.isdir(self.parts) and os.path.exists(self.manifest):
            with open(self.manifest, encoding="utf-8") as f:
                seen = json.load(f)
            if seen.get("fingerprint") != self.fingerprint:
                raise PlanError(f"{self.parts}: holds the cases of another plan (or engine); remove it to start "
                                "this sweep from the beginning")
            rows: List[Dict[str, Any]] = []
            for name in sorted(os.listdir(self.parts)):
                if name.startswith("part-") and name.endswith(".parquet"):
                    rows.extend(pq.read_table(os.path.join(self.parts, name)).to_pylist())
            return rows
        os.makedirs(self.parts, exist_ok=True)
        manifest = {"fingerprint": self.fingerprint, "cases": self.n_cases}
        write_atomically(self.manifest, lambda tmp: _write_json(manifest, tmp))
        return []

    def write_part(self, table: pa.Table) -> None:
        first = table.column("case")[0].as_py()
        _atomic_parquet(table, os.path.join(self.parts, f"part-{first:09d}.parquet"))

    def finish(self, table: pa.Table, keep_parts: bool = False) -> None:
        """Writes the final table; removes the parts unless some cases are to be run again."""
        _atomic_parquet(table, self.output)
        if not keep_parts:
            shutil.rmtree(self.parts, ignore_errors=True)
