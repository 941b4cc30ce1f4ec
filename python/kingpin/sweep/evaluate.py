"""One case of a sweep: its vehicle and road through the Rust core (or the FMU), to one row.

The columns of every analysis start with the spectral ones, eqs. (67)-(70) and the spectral
fatigue of ``kingpin fatigue``: sigma_F, F_max = F_stat + 3 sigma_F, F_min = F_stat - 3
sigma_F and DEL_nb, DEL_dirlik, DEL_tb at the plan's k, n_ref and duration. Then:

- spectral: P_liftoff_1..6, the probability that the linear tire force of axle i exceeds its
  static load (``kingpin extremes --tire-liftoff``);
- time-domain: the nonlinear run of ``kingpin simulate`` (the vehicle's [nonlinear] options and
  the plan's tire_liftoff) over the plan's duration: DEL_rainflow at k and n_ref, the least and
  largest F_total, and liftoff_share_i, the share of the time tire i is off the ground.

A mission case (a ``mission`` factor: ``kingpin mission``, its segments' roads and speeds, the
case's vehicle for the segments that name none) has one number: DEL_dirlik is the mission's
life DEL at k and n_ref (Dirlik, the damage added over the segments); the per-road columns
are null.

A case that fails (a parameter out of range, an unstable set) is a row with ``error`` set and
the result columns null; the sweep goes on.
"""

from __future__ import annotations

import time
import warnings
from typing import Any, Dict, List

import kingpin

from .plan import Plan, Road, make_vehicle

NZETA = 6
SPECTRAL_FIRST = ["sigma_F", "F_max", "F_min", "DEL_nb", "DEL_dirlik", "DEL_tb"]
RESULTS = {
    "spectral": SPECTRAL_FIRST + [f"P_liftoff_{i}" for i in range(1, NZETA + 1)],
    "time-domain": SPECTRAL_FIRST + ["DEL_rainflow", "F_total_min", "F_total_max"]
    + [f"liftoff_share_{i}" for i in range(1, NZETA + 1)],
}
ENGINES = ("native", "fmu")


def result_columns(plan: Plan) -> List[str]:
    return RESULTS[plan.analysis]


def _road_kwargs(road: Road) -> Dict[str, Any]:
    if road.road_class is not None:
        return {"road": road.road_class}
    if road.psd is not None:
        return {"psd": road.psd}
    return {"profile": road.profile}


def _vehicle(plan: Plan, case: Dict[str, Any]) -> kingpin.Vehicle:
    factors = {k: v for k, v in case.items() if k not in ("case", "seed", "road", "speed", "mission")}
    return make_vehicle(plan.preset, plan.vehicle_toml, plan.vehicle_fixed, factors)


def _grid(plan: Plan) -> Dict[str, Any]:
    return {"f_max": plan.f_max, "points": plan.points}


def spectral_columns(plan: Plan, vehicle: kingpin.Vehicle, road: Road, speed: float) -> Dict[str, float]:
    kw = {**_road_kwargs(road), "speeds": [speed], "vehicle": vehicle, **_grid(plan)}
    a = kingpin.analyze(**kw).iloc[0]
    f = kingpin.fatigue(**kw, k=plan.k, n_ref=plan.n_ref, duration=plan.duration).iloc[0]
    return {"sigma_F": float(a["sigma_F"]), "F_max": float(a["F_max"]), "F_min": float(a["F_min"]),
            "DEL_nb": float(f["DEL_nb"]), "DEL_dirlik": float(f["DEL_dirlik"]), "DEL_tb": float(f["DEL_tb"])}


def _liftoff_probabilities(plan: Plan, vehicle: kingpin.Vehicle, road: Road, speed: float) -> Dict[str, float]:
    e = kingpin.extremes(**_road_kwargs(road), speeds=[speed], vehicle=vehicle, tire_liftoff=True,
                         duration=plan.duration, **_grid(plan))
    return {f"P_liftoff_{int(axle)}": float(p) for axle, p in zip(e["axle"], e["p_liftoff"])}


def _time_domain(plan: Plan, vehicle: kingpin.Vehicle, road: Road, speed: float, seed: int,
                 engine: str) -> Dict[str, float]:
    if engine == "fmu":
        from .fmu import simulate_fmu

        parameters = vehicle.to_dict()
        if plan.f_max is not None:
            parameters["f_max"] = plan.f_max
        s = simulate_fmu(plan.fmu, parameters, road_class=road.road_class, psd=road.psd, speed=speed, seed=seed,
                         duration=plan.duration, dt=plan.dt, tire_liftoff=plan.tire_liftoff, k=plan.k,
                         n_ref=plan.n_ref)
    else:
        r = kingpin.simulate(**_road_kwargs(road), speed=speed, seed=seed, duration=plan.duration, dt=plan.dt,
                             f_max=plan.f_max, tire_liftoff=plan.tire_liftoff, k=plan.k, n_ref=plan.n_ref,
                             vehicle=vehicle, arrays=False)
        s = r.summary["nonlinear"]
    out = {"DEL_rainflow": s["DEL_rainflow"], "F_total_min": s["F_total_min"], "F_total_max": s["F_total_max"]}
    out.update({f"liftoff_share_{i}": s[f"liftoff_share_{i}"] for i in range(1, NZETA + 1)})
    return {k: float(v) for k, v in out.items()}


def _mission(plan: Plan, vehicle: kingpin.Vehicle, mission) -> Dict[str, float]:
    _, summary = kingpin.mission(mission.path, k=plan.k, n_ref=plan.n_ref, vehicle=vehicle, **_grid(plan))
    return {"DEL_dirlik": float(summary["DEL_life"])}


def _results(plan: Plan, case: Dict[str, Any], engine: str, row: Dict[str, Any]) -> None:
    vehicle = _vehicle(plan, case)
    if "mission" in case:
        row.update(_mission(plan, vehicle, case["mission"]))
        return
    road, speed = case["road"], case["speed"]
    row.update(spectral_columns(plan, vehicle, road, speed))
    if plan.analysis == "spectral":
        row.update(_liftoff_probabilities(plan, vehicle, road, speed))
    else:
        row.update(_time_domain(plan, vehicle, road, speed, case["seed"], engine))


def evaluate(plan: Plan, case: Dict[str, Any], engine: str = "native") -> Dict[str, Any]:
    """The row of one case: its case number, seed and factors as the design gave them, the
    analysis columns, ``error`` (None when it ran) and ``wall_s``."""
    start = time.perf_counter()
    row: Dict[str, Any] = dict(case)
    row.update({name: None for name in result_columns(plan)})
    try:
        with warnings.catch_warnings():
            # The commands' warnings (wheels lifting off, F_min < 0) are the row's P_liftoff_i,
            # F_min and liftoff_share_i; thousands of cases would repeat them.
            warnings.simplefilter("ignore")
            _results(plan, case, engine, row)
        row["error"] = None
    except Exception as e:  # noqa: BLE001 - every failure of a case is its row's error
        row.update({name: None for name in result_columns(plan)})
        row["error"] = str(e) if isinstance(e, ValueError) else f"{type(e).__name__}: {e}"
    for name in ("road", "mission"):
        if name in case:
            row[name] = case[name].label
    row["wall_s"] = time.perf_counter() - start
    return row


_MALLOC_TUNED = False


def tune_malloc() -> None:
    """Keeps glibc from returning the heap to the system after every case.

    Dask's nanny starts workers with MALLOC_TRIM_THRESHOLD_=65536, which also freezes glibc's
    mmap threshold at its 128 KiB start: every frequency grid of a case (20,001 points of
    complex matrices) is then a fresh mmap, zeroed page by page. Measured: a spectral case
    takes 12-18 % longer so. Large thresholds restore reuse (mallopt; glibc only, once a process).
    """
    global _MALLOC_TUNED
    if _MALLOC_TUNED:
        return
    _MALLOC_TUNED = True
    import platform

    if platform.system() != "Linux" or platform.libc_ver()[0] != "glibc":
        return
    import ctypes

    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:
        return
    M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
    libc.mallopt(M_MMAP_THRESHOLD, 64 << 20)
    libc.mallopt(M_TRIM_THRESHOLD, 128 << 20)


def run_batch(plan: Plan, cases: List[Dict[str, Any]], engine: str = "native") -> List[Dict[str, Any]]:
    """The rows of a batch of cases, in its order (the unit of work a Dask worker gets)."""
    tune_malloc()
    return [evaluate(plan, case, engine) for case in cases]
