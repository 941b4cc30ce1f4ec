"""One time-domain case through the packaged FMI 2.0 FMU (``TractorSemitrailer.fmu``) with fmpy.

:func:`simulate_fmu` runs the FMU's internal seeded road (``road_source`` 3, ``mode`` 1,
``road_generator`` 1: the streaming generator that never repeats) and returns the statistics
that ``kingpin.simulate(...).summary["nonlinear"]`` holds for the same case, computed the way
``kingpin simulate`` computes them (cli/src/commands/simulate.rs):

- the rows are t_j = j dt, j = 0 ..= steps with steps = floor(duration / dt (1 + 1e-12)); row 0
  is the state after initialization, row j the outputs after the j-th ``fmi2DoStep`` over dt;
- sigma_F = sqrt(max(0, sum2 / n - (sum / n)^2)) with sum and sum2 added row by row;
- F_total_min / F_total_max over the rows; F_total_negative_share the share of rows with
  F_total < 0; liftoff_share_i the share of rows with N_i <= 0; bump_stop_contacts the number
  of times a B_i turns from 0 to nonzero;
- DEL_rainflow the rainflow DEL of F (``kingpin.damage(F, k, n_ref)["del"]``).

Memory is constant in the run's length except for F itself (8 bytes a row, which the rainflow
count needs: 29 MB for 1 h at 1 ms); the other outputs are reduced chunk by chunk.
"""

from __future__ import annotations

import atexit
import difflib
import math
import os
import shutil
import threading
from typing import Any, Dict, Mapping, Optional, Tuple, Union

import numpy as np

NZETA = 6

#: Set by the arguments of :func:`simulate_fmu` (the road and the run), never by ``parameters``.
RESERVED = {
    "road_source": "3, the internal generator",
    "mode": "1, time-domain integration",
    "road_generator": "1, the streaming road",
    "seed": "the argument seed",
    "road_class": "the argument road_class",
}

#: Outputs read after every step, in this order.
OUTPUTS = ["F", "F_total"] + [f"N_{i}" for i in range(1, NZETA + 1)] + [f"B_{i}" for i in range(1, NZETA + 1)]

_CHUNK = 4096
_CLASSES = "ABCDEFGH"
_MAX_STEPS = float(1 << 31)


class _Unit:
    """An FMU's model description and unzipped directory (shared by the runs of one process)."""

    def __init__(self, path: str) -> None:
        from fmpy import extract, read_model_description

        self.md = read_model_description(path)
        if self.md.coSimulation is None:
            raise ValueError(f"fmu_path: {path}: the FMU has no Co-Simulation interface")
        self.dir = extract(path)
        self.vars = {v.name: v for v in self.md.modelVariables}


_units: Dict[Tuple[str, int, int], _Unit] = {}
_units_lock = threading.Lock()


def _cleanup() -> None:
    for u in _units.values():
        shutil.rmtree(u.dir, ignore_errors=True)


atexit.register(_cleanup)


def _unit(fmu_path: Union[str, "os.PathLike[str]"]) -> _Unit:
    path = os.path.abspath(os.fspath(fmu_path))
    try:
        st = os.stat(path)
    except OSError as e:
        raise ValueError(f"fmu_path: {path}: {e.strerror}") from None
    key = (path, st.st_mtime_ns, st.st_size)
    with _units_lock:
        u = _units.get(key)
        if u is None:
            try:
                u = _Unit(path)
            except ValueError:
                raise
            except Exception as e:  # a file that is no FMU (not a zip, no model description)
                raise ValueError(f"fmu_path: {path}: not a readable FMU: {e}") from None
            _units[key] = u
    return u


def _positive(name: str, x: Any) -> float:
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name}: {x!r} is not a number")
    x = float(x)
    if not (math.isfinite(x) and x > 0.0):
        raise ValueError(f"{name}: {x} must be a finite number > 0")
    return x


def _class_index(road_class: Any) -> int:
    if isinstance(road_class, str) and len(road_class) == 1 and road_class.upper() in _CLASSES:
        return _CLASSES.index(road_class.upper()) + 1
    if isinstance(road_class, (int, np.integer)) and not isinstance(road_class, (bool, np.bool_)):
        if 1 <= int(road_class) <= 8:
            return int(road_class)
    raise ValueError(f"road_class: {road_class!r} is not an ISO 8608 class 1..8 (or a letter A..H)")


def _psd(psd: Any) -> Tuple[float, float]:
    try:
        S_d0, w = psd
    except (TypeError, ValueError):
        raise ValueError(f"psd: {psd!r} is not a pair (S_d0 [m^3/rad], w)") from None
    S_d0 = _positive("psd: S_d0", S_d0)
    if isinstance(w, (bool, np.bool_)) or not isinstance(w, (int, float, np.integer, np.floating)) \
            or not math.isfinite(float(w)):
        raise ValueError(f"psd: w = {w!r} is not a finite number")
    return S_d0, float(w)


class _Log:
    """The FMU's log messages (the text of a failed call's ValueError)."""

    def __init__(self) -> None:
        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

        self.messages = []
        self._cb = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._cb

    def _log(self, env, name, status, category, message):
        self.messages.append((status, (message or b"").decode("utf-8", "replace")))

    def errors(self, since: int = 0) -> str:
        m = [text for status, text in self.messages[since:] if status >= 2]  # discard, error, fatal
        return "; ".join(m)


def simulate_fmu(fmu_path: Union[str, "os.PathLike[str]"], parameters: Optional[Mapping[str, Any]],
                 road_class: Optional[Union[int, str]], psd: Optional[Tuple[float, float]], speed: float,
                 seed: int, duration: float, dt: float = 0.001, tire_liftoff: bool = False,
                 k: float = 5.0, n_ref: float = 1e6) -> Dict[str, float]:
    """One time-domain case through the FMU: the statistics of ``kingpin.simulate``'s nonlinear run.

    fmu_path: the FMI 2.0 FMU (target/fmu/TractorSemitrailer.fmu). parameters: FMU parameter
    name -> value (``kingpin.Vehicle(...).to_dict()``: Real parameters numbers, Boolean ones
    bools; tire_liftoff among them); its v is replaced by speed and its S_d0 by the road's, and
    with psd also w and Omega_0 (= 1 rad/m), as ``kingpin simulate`` does. road_class: ISO 8608
    class 1..8 (A..H, S_d0 = 4^(k-1) 1e-6 m^3/rad at the parameters' w and Omega_0), or psd =
    (S_d0 [m^3/rad], w): exactly one. speed [m/s]; seed 0..2147483647 (the generator's, as
    ``--seed``); duration and dt [s]; tire_liftoff: tires may lift off (or-ed with the
    parameter); k, n_ref: the S-N line of DEL_rainflow.

    Returns {"sigma_F", "F_total_min", "F_total_max" [N], "F_total_negative_share",
    "liftoff_share_1".."liftoff_share_6", "bump_stop_contacts", "DEL_rainflow" [N], "F_stat" [N],
    "rows"}. Bad input (an unknown parameter name, a value the FMU refuses) raises ValueError
    naming it.
    """
    from fmpy.fmi2 import FMU2Slave, fmi2Real, fmi2ValueReference
    from fmpy.fmi1 import FMICallException
    import kingpin

    # -- the arguments, checked before anything runs --------------------------------------------
    if (road_class is None) == (psd is None):
        raise ValueError("road_class, psd: exactly one of road_class (ISO 8608 class) or psd (S_d0, w) is required")
    speed = _positive("speed", speed)
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) \
            or not 0 <= int(seed) <= 2147483647:
        raise ValueError(f"seed: {seed!r} is not an integer in 0..2147483647")
    seed = int(seed)
    duration = _positive("duration", duration)
    dt = _positive("dt", dt)
    steps = math.floor(duration / dt * (1.0 + 1e-12))
    if steps < 1 or steps > _MAX_STEPS:
        raise ValueError(f"duration {duration} / dt {dt}: {steps} steps (1 to 2^31 are possible)")
    k = _positive("k", k)
    n_ref = _positive("n_ref", n_ref)
    if not isinstance(tire_liftoff, (bool, np.bool_)):
        raise ValueError(f"tire_liftoff: {tire_liftoff!r} is not a bool")

    unit = _unit(fmu_path)
    variables = unit.vars
    reals: Dict[str, float] = {}
    booleans: Dict[str, bool] = {}
    integers: Dict[str, int] = {}
    for name, value in dict(parameters or {}).items():
        if not isinstance(name, str):
            raise ValueError(f"parameters: the key {name!r} is not a parameter name")
        var = variables.get(name)
        if var is None:
            close = difflib.get_close_matches(name, [n for n, v in variables.items() if v.causality == "parameter"], 1)
            hint = f" (did you mean {close[0]}?)" if close else ""
            raise ValueError(f"parameters: {name} is no parameter of the FMU{hint}")
        if var.causality != "parameter":
            raise ValueError(f"parameters: {name} is a {var.causality} of the FMU, not a parameter")
        if name in RESERVED:
            raise ValueError(f"parameters: {name} is set by simulate_fmu ({RESERVED[name]}), not by parameters")
        if var.type == "Real":
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
                raise ValueError(f"parameters: {name} = {value!r} is not a number")
            reals[name] = float(value)
        elif var.type == "Boolean":
            if not isinstance(value, (bool, np.bool_)):
                raise ValueError(f"parameters: {name} = {value!r} is not a bool")
            booleans[name] = bool(value)
        elif var.type == "Integer":
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
                raise ValueError(f"parameters: {name} = {value!r} is not an integer")
            integers[name] = int(value)
        else:
            raise ValueError(f"parameters: {name} is a {var.type} parameter, which simulate_fmu does not set")

    reals["v"] = speed
    integers.update(road_source=3, mode=1, road_generator=1, seed=seed)
    if psd is not None:
        S_d0, w = _psd(psd)
        reals.update(S_d0=S_d0, w=w, Omega_0=1.0)
    else:
        integers["road_class"] = _class_index(road_class)
        reals["S_d0"] = 0.0  # the FMU's "from road_class"
    if tire_liftoff:
        booleans["tire_liftoff"] = True
    for name in list(reals) + list(booleans) + list(integers) + OUTPUTS + ["F_stat"]:
        if name not in variables:
            raise ValueError(f"fmu_path: the FMU has no variable {name}: not the TractorSemitrailer FMU")

    # -- the run --------------------------------------------------------------------------------
    log = _Log()
    fmu = FMU2Slave(guid=unit.md.guid, unzipDirectory=unit.dir,
                    modelIdentifier=unit.md.coSimulation.modelIdentifier, instanceName="simulate_fmu")
    vr = {n: v.valueReference for n, v in variables.items()}
    stage = "instantiate"
    instantiated = False
    try:
        fmu.instantiate(callbacks=log.callbacks, loggingOn=False)
        instantiated = True
        stage = "setupExperiment"
        fmu.setupExperiment(startTime=0.0)
        stage = "enterInitializationMode"
        fmu.enterInitializationMode()
        for name, x in integers.items():
            stage = f"parameter {name} = {x}"
            fmu.setInteger([vr[name]], [x])
        for name, x in reals.items():
            stage = f"parameter {name} = {x}"
            fmu.setReal([vr[name]], [x])
        for name, x in booleans.items():
            stage = f"parameter {name} = {x}"
            fmu.setBoolean([vr[name]], [x])
        stage = "exitInitializationMode"
        fmu.exitInitializationMode()
        stage = "F_stat"
        (F_stat,) = fmu.getReal([vr["F_stat"]])

        n_out = len(OUTPUTS)
        vrs = (fmi2ValueReference * n_out)(*[vr[n] for n in OUTPUTS])
        buf = (fmi2Real * n_out)()
        row = np.frombuffer(buf, dtype=np.float64)
        get_real, do_step, component = fmu.fmi2GetReal, fmu.fmi2DoStep, fmu.component
        rows = steps + 1
        F = np.empty(rows, dtype=np.float64)
        chunk = np.empty((_CHUNK, n_out), dtype=np.float64)
        acc = _Accumulator()
        j = 0
        while j < rows:
            m = min(_CHUNK, rows - j)
            for i in range(m):
                if j + i > 0:
                    stage = f"doStep at t = {(j + i - 1) * dt!r} s"
                    do_step(component, (j + i - 1) * dt, dt, 1)
                get_real(component, vrs, n_out, buf)
                chunk[i] = row
            stage = "the outputs"
            F[j:j + m] = chunk[:m, 0]
            acc.add(chunk[:m], j * dt, dt)
            j += m
        stage = "terminate"
        fmu.terminate()
    except FMICallException as e:
        why = log.errors() or str(e)
        raise ValueError(f"simulate_fmu: {stage}: {why}") from None
    finally:
        if instantiated:
            fmu.freeInstance()
        else:
            fmu.freeLibrary()

    d = kingpin.damage(F, k=k, n_ref=n_ref)
    out = acc.summary()
    out["DEL_rainflow"] = float(d["del"])
    out["F_stat"] = float(F_stat)
    out["rows"] = rows
    return out


class _Accumulator:
    """The statistics of ``kingpin simulate`` (cli/src/commands/simulate.rs, Stats), chunk by chunk."""

    def __init__(self) -> None:
        self.n = 0
        self.sum = 0.0
        self.sum2 = 0.0
        self.min_total = math.inf
        self.max_total = -math.inf
        self.negative = 0
        self.off = np.zeros(NZETA, dtype=np.int64)
        self.bump_contacts = 0
        self.in_bump = np.zeros(NZETA, dtype=bool)

    def add(self, chunk: np.ndarray, t0: float, dt: float) -> None:
        F, total = chunk[:, 0], chunk[:, 1]
        N, B = chunk[:, 2:2 + NZETA], chunk[:, 2 + NZETA:2 + 2 * NZETA]
        if not np.all(np.isfinite(F)):
            i = int(np.argmin(np.isfinite(F)))
            raise ValueError(f"simulate_fmu: F is not finite at t = {t0 + i * dt!r} s")
        # sum and sum2 row by row, as the native code adds them: add.accumulate is sequential.
        self.sum = float(np.add.accumulate(np.concatenate(([self.sum], F)))[-1])
        self.sum2 = float(np.add.accumulate(np.concatenate(([self.sum2], F * F)))[-1])
        self.n += len(F)
        self.min_total = min(self.min_total, float(total.min()))
        self.max_total = max(self.max_total, float(total.max()))
        self.negative += int(np.count_nonzero(total < 0.0))
        self.off += np.count_nonzero(N <= 0.0, axis=0)
        touching = B != 0.0
        before = np.vstack((self.in_bump[None, :], touching[:-1]))
        self.bump_contacts += int(np.count_nonzero(touching & ~before))
        self.in_bump = touching[-1].copy()

    def summary(self) -> Dict[str, Any]:
        n = float(self.n)
        mean = self.sum / n
        out: Dict[str, Any] = {
            "sigma_F": math.sqrt(max(self.sum2 / n - mean * mean, 0.0)),
            "F_total_min": self.min_total,
            "F_total_max": self.max_total,
            "F_total_negative_share": self.negative / n,
        }
        for i in range(NZETA):
            out[f"liftoff_share_{i + 1}"] = int(self.off[i]) / n
        out["bump_stop_contacts"] = self.bump_contacts
        return out
