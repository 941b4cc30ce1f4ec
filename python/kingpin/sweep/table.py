"""The result table's columns and types: case, seed, the factors in plan order, the analysis
columns, error and wall_s."""

from __future__ import annotations

from typing import Any, Dict, List, Sequence

import pyarrow as pa

from .evaluate import result_columns
from .plan import Plan


def columns(plan: Plan) -> List[str]:
    factors = [n for n in plan.factor_names if n != "seed"]
    return ["case", "seed", *factors, *result_columns(plan), "error", "wall_s"]


def schema(plan: Plan) -> pa.Schema:
    fields = [pa.field("case", pa.int64()), pa.field("seed", pa.int64())]
    for name in plan.factor_names:
        if name == "seed":
            continue
        kind = pa.string() if name in ("road", "mission") else pa.bool_() if name == "tire_liftoff" else pa.float64()
        fields.append(pa.field(name, kind))
    fields += [pa.field(n, pa.float64()) for n in result_columns(plan)]
    fields += [pa.field("error", pa.string()), pa.field("wall_s", pa.float64())]
    return pa.schema(fields)


def to_arrow(plan: Plan, rows: Sequence[Dict[str, Any]]) -> pa.Table:
    """The rows as a table of the plan's schema, in case order (null result values stay null)."""
    s = schema(plan)
    ordered = sorted(rows, key=lambda r: r["case"])
    return pa.Table.from_pydict({f.name: [r[f.name] for r in ordered] for f in s}, schema=s)
