"""What a sweep's table says: the distribution of every result column, and for a Sobol design
the first-order and total sensitivity indices of each factor (SALib)."""

from __future__ import annotations

import warnings
from typing import List, Optional

import numpy as np
import pandas as pd

from .design import salib_problem
from .evaluate import result_columns
from .plan import Plan
from .store import write_atomically

STATISTICS = ["min", "P10", "P50", "P90", "P99", "max"]


def side_path(output: str, suffix: str) -> str:
    """``results.parquet`` -> ``results<suffix>`` beside it."""
    stem = output[: -len(".parquet")] if output.endswith(".parquet") else output
    return stem + suffix


def distribution(plan: Plan, df: pd.DataFrame) -> pd.DataFrame:
    """min, P10, P50, P90, P99 and max of every result column (and wall_s) over the cases that
    ran (numpy's linear percentiles); ``cases`` counts them."""
    ok = df[df["error"].isna()]
    rows = []
    for name in [*result_columns(plan), "wall_s"]:
        x = ok[name].to_numpy(dtype=float)
        if len(x) == 0:
            rows.append([name, 0, *[np.nan] * len(STATISTICS)])
            continue
        p = np.percentile(x, [10, 50, 90, 99])
        rows.append([name, len(x), x.min(), *p, x.max()])
    return pd.DataFrame(rows, columns=["column", "cases", *STATISTICS])


def sobol_indices(plan: Plan, df: pd.DataFrame, log) -> Optional[pd.DataFrame]:
    """S1 and ST with their 95 % confidence half-widths, per result column and factor; None
    when some case failed (Saltelli's estimators need every case)."""
    from SALib.analyze import sobol

    if df["error"].notna().any():
        log(f"sobol indices: not computed, {int(df['error'].notna().sum())} cases failed (the estimators need every case)")
        return None
    problem = salib_problem(plan.factor_names)
    rows = []
    for name in result_columns(plan):
        y = df.sort_values("case")[name].to_numpy(dtype=float)
        if not np.all(np.isfinite(y)) or np.ptp(y) == 0.0 or np.var(y) == 0.0:
            log(f"sobol indices: {name} is the same in every case; no indices")
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            s = sobol.analyze(problem, y, calc_second_order=False, num_resamples=100, conf_level=0.95,
                              seed=plan.seed)
        for j, factor in enumerate(plan.factor_names):
            rows.append([name, factor, s["S1"][j], s["S1_conf"][j], s["ST"][j], s["ST_conf"][j]])
    return pd.DataFrame(rows, columns=["output", "factor", "S1", "S1_conf", "ST", "ST_conf"])


def sobol_chart(indices: pd.DataFrame, path: str, outputs: Optional[List[str]] = None) -> None:
    """Bar charts of S1 and ST with their confidence intervals, one panel per result column."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    outputs = outputs or list(dict.fromkeys(indices["output"]))
    n = len(outputs)
    cols = min(3, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for ax, name in zip(axes.flat, outputs):
        d = indices[indices["output"] == name]
        x = np.arange(len(d))
        ax.bar(x - 0.2, d["S1"], 0.4, yerr=d["S1_conf"], label="first order S1", capsize=2)
        ax.bar(x + 0.2, d["ST"], 0.4, yerr=d["ST_conf"], label="total ST", capsize=2)
        ax.set_xticks(x, d["factor"], rotation=45, ha="right")
        ax.set_title(name)
        ax.set_ylim(bottom=min(0.0, float(np.nanmin(d[["S1", "ST"]].to_numpy())) - 0.05))
        ax.grid(axis="y", alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    axes.flat[0].legend(fontsize=8)
    fig.suptitle("Sobol indices: which factor drives each result")
    fig.tight_layout()
    try:
        write_atomically(path, lambda tmp: fig.savefig(tmp, dpi=110), suffix=".png")
    finally:
        plt.close(fig)
