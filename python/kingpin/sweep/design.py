"""The cases of a plan: the design's points, each with its case number and seed.

- ``factorial``: the product of the factors' level lists, in plan order (the last factor
  varies fastest). A plan that also has distributions crosses every cell of the product with
  the same ``samples`` Monte-Carlo draws of them (common random numbers across the cells).
- ``monte-carlo``, ``lhs``, ``sobol``: ``samples`` points of the unit cube (independent
  uniform draws, a Latin hypercube, or Saltelli's sampling through SALib, which gives
  samples x (factors + 2) cases), mapped to each factor: a list is a discrete uniform choice
  of its levels, a distribution its inverse distribution function.

Case i's seed is the ``seed`` factor's level when the plan has one, else a function of (the
plan's seed, i) only, so a case's numbers do not depend on which worker runs it, in which
batch or order.
"""

from __future__ import annotations

import itertools
from typing import Any, Dict, List

import numpy as np

from .plan import SEED_MAX, Plan

#: The stream of the design's draws, apart from the cases' seeds (which use (seed, i)).
_DESIGN_STREAM = 0x5EED_DE51


def case_seed(base_seed: int, case: int) -> int:
    """The road seed of case ``case``: 31 bits of SeedSequence((base_seed, case)), bit-stable."""
    state = np.random.SeedSequence([base_seed, case]).generate_state(1, dtype=np.uint32)[0]
    return int(state) & SEED_MAX


def _open_unit(u: np.ndarray) -> np.ndarray:
    """u in [0, 1) to the open (0, 1), so that no inverse distribution function is infinite."""
    return u * (1.0 - 2.0**-53) + 2.0**-54


def unit_points(plan: Plan, n: int, dims: int) -> np.ndarray:
    """n points of the unit cube [0, 1)^dims by the plan's sampled design."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([plan.seed, _DESIGN_STREAM])))
    if plan.design in ("monte-carlo", "factorial"):
        return rng.random((n, dims))
    if plan.design == "lhs":
        from scipy.stats import qmc

        return qmc.LatinHypercube(d=dims, rng=rng).random(n)
    return saltelli_points(plan, dims)


def salib_problem(names: List[str]) -> Dict[str, Any]:
    return {"num_vars": len(names), "names": names, "bounds": [[0.0, 1.0]] * len(names)}


def saltelli_points(plan: Plan, dims: int) -> np.ndarray:
    import warnings

    from SALib.sample import sobol as saltelli

    names = [f.name for f in plan.factors]
    with warnings.catch_warnings():
        # SALib asks for a power of 2; any N is a valid Saltelli design.
        warnings.simplefilter("ignore")
        return saltelli.sample(salib_problem(names), plan.samples, calc_second_order=False, seed=plan.seed)


def _map(factor, u: np.ndarray) -> List[Any]:
    if factor.is_list:
        n = len(factor.levels)
        idx = np.minimum((u * n).astype(np.int64), n - 1)
        return [factor.levels[i] for i in idx]
    return [float(x) for x in factor.distribution.ppf(_open_unit(u))]


def points(plan: Plan) -> List[Dict[str, Any]]:
    """The factors' values of every case, in case order (road levels as plan.Road)."""
    factors = plan.factors
    if plan.design == "factorial":
        lists = [f for f in factors if f.is_list]
        dists = [f for f in factors if not f.is_list]
        cells = list(itertools.product(*[f.levels for f in lists]))
        draws: List[Dict[str, Any]] = [{}]
        if dists:
            u = unit_points(plan, plan.samples, len(dists))
            cols = {f.name: _map(f, u[:, j]) for j, f in enumerate(dists)}
            draws = [{name: cols[name][i] for name in cols} for i in range(plan.samples)]
        out = []
        for cell in cells:
            fixed = dict(zip([f.name for f in lists], cell))
            for d in draws:
                merged = {**fixed, **d}
                out.append({f.name: merged[f.name] for f in factors})
        return out
    u = unit_points(plan, plan.samples, len(factors))
    cols = {f.name: _map(f, u[:, j]) for j, f in enumerate(factors)}
    return [{f.name: cols[f.name][i] for f in factors} for i in range(len(u))]


def cases(plan: Plan) -> List[Dict[str, Any]]:
    """Every case: {"case": i, "seed": s, factor: value ...} in plan order."""
    out = []
    for i, values in enumerate(points(plan)):
        seed = values["seed"] if "seed" in values else case_seed(plan.seed, i)
        out.append({"case": i, "seed": seed, **{k: v for k, v in values.items() if k != "seed"}})
    return out
