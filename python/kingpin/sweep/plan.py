"""The sweep plan: a TOML file read and checked before any case runs.

Every error is a :class:`PlanError` whose message names the file, the line where the text
shows it, the table and the key: ``plan.toml:14: [factors] c_44: no vehicle key (did you mean
c_4?)``. Relative paths in the plan (a vehicle file, a profile) are relative to the plan's
folder.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import os
import re
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

from .. import Vehicle

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.9 and 3.10
    import tomli as tomllib  # type: ignore[no-redef]

DESIGNS = ("factorial", "monte-carlo", "lhs", "sobol")
ANALYSES = ("spectral", "time-domain")
DISTRIBUTIONS = {
    "uniform": "[low, high]",
    "normal": "[mean, standard deviation]",
    "lognormal": "[mu, sigma] of ln x",
    "triangular": "[low, mode, high]",
}
#: Keys of [sweep], with their defaults (None: required by some designs, or no default).
SWEEP_KEYS: Dict[str, Any] = {
    "design": "factorial",
    "samples": None,
    "seed": 1,
    "analysis": "spectral",
    "k": 5.0,
    "n_ref": 1e6,
    "duration": 3600.0,
    "output": "results.parquet",
    "dt": 0.001,
    "tire_liftoff": False,
    "f_max": None,
    "points": None,
    "fmu": None,
}
VEHICLE_TABLE_KEYS = ("base", "file")
#: Factors that are not vehicle keys.
OTHER_FACTORS = ("road", "speed", "seed", "mission")
ROAD_CLASSES = "ABCDEFGH"
SEED_MAX = 2147483647
PROFILE_SUFFIXES = (".csv", ".crg")


class PlanError(ValueError):
    """A plan that cannot run: the message names the file, line, table and key."""


@dataclasses.dataclass(frozen=True)
class Distribution:
    """A continuous factor: ``kind`` one of DISTRIBUTIONS, ``params`` its parameters."""

    kind: str
    params: Tuple[float, ...]

    def ppf(self, u):
        """The values at the probabilities u in (0, 1) (the inverse distribution function)."""
        import numpy as np
        from scipy import stats

        u = np.asarray(u, dtype=float)
        p = self.params
        if self.kind == "uniform":
            return p[0] + u * (p[1] - p[0])
        if self.kind == "normal":
            return stats.norm.ppf(u, loc=p[0], scale=p[1])
        if self.kind == "lognormal":
            return np.exp(stats.norm.ppf(u, loc=p[0], scale=p[1]))
        lo, mode, hi = p
        return stats.triang.ppf(u, (mode - lo) / (hi - lo), loc=lo, scale=hi - lo)

    def text(self) -> str:
        return f"{self.kind}({', '.join(repr(x) for x in self.params)})"


@dataclasses.dataclass(frozen=True)
class Factor:
    """A factor of the design: its levels (a list) or a distribution."""

    name: str
    levels: Optional[Tuple[Any, ...]] = None
    distribution: Optional[Distribution] = None

    @property
    def is_list(self) -> bool:
        return self.levels is not None


@dataclasses.dataclass(frozen=True)
class Road:
    """A road level: an ISO 8608 class, a PSD (S_d0 [m^3/rad], w) or a measured profile file."""

    label: str
    road_class: Optional[str] = None
    psd: Optional[Tuple[float, float]] = None
    profile: Optional[str] = None


@dataclasses.dataclass(frozen=True)
class Plan:
    """A checked plan. ``vehicle_toml`` is the base vehicle file's text (None: a preset), so
    that workers on other machines need not see the plan's folder."""

    path: str
    design: str
    samples: Optional[int]
    seed: int
    analysis: str
    k: float
    n_ref: float
    duration: float
    output: str
    dt: float
    tire_liftoff: bool
    f_max: Optional[float]
    points: Optional[int]
    fmu: Optional[str]
    preset: str
    vehicle_file: Optional[str]
    vehicle_toml: Optional[str]
    vehicle_fixed: Tuple[Tuple[str, Any], ...]
    factors: Tuple[Factor, ...]

    @property
    def factor_names(self) -> List[str]:
        return [f.name for f in self.factors]


class _Text:
    """The plan's text, to find the line of a key for the messages."""

    def __init__(self, path: str, text: str) -> None:
        self.path = path
        self.lines = text.splitlines()

    def line(self, table: Optional[str], key: Optional[str] = None) -> Optional[int]:
        current = None
        header = re.compile(r"^\s*\[\s*([A-Za-z0-9_.-]+)\s*\]\s*(#.*)?$")
        for i, raw in enumerate(self.lines, start=1):
            m = header.match(raw)
            if m:
                current = m.group(1)
                if key is None and current == table:
                    return i
                continue
            if key is not None and current == table and re.match(rf"^\s*{re.escape(key)}\s*=", raw):
                return i
        return None

    def error(self, table: Optional[str], key: Optional[str], why: str) -> PlanError:
        line = self.line(table, key) if table else None
        where = f"{self.path}:{line}" if line else self.path
        what = f"[{table}]" if table else ""
        if key:
            what = f"{what} {key}" if what else key
        return PlanError(f"{where}: {what}: {why}" if what else f"{where}: {why}")


def _closest(name: str, known: Sequence[str]) -> str:
    near = difflib.get_close_matches(name, list(known), n=1, cutoff=0.6)
    return f" (did you mean {near[0]}?)" if near else ""


def _vehicle_keys() -> List[str]:
    return list(Vehicle().to_dict())


def _number(text: _Text, table: str, key: str, value: Any, *, positive: bool = False,
            integer: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise text.error(table, key, f"{value!r} is not a number")
    if integer and not (isinstance(value, int) or float(value).is_integer()):
        raise text.error(table, key, f"{value!r} is not a whole number")
    if not math.isfinite(value):
        raise text.error(table, key, f"{value!r} is not a finite number")
    if positive and not value > 0:
        raise text.error(table, key, f"{value!r} must be > 0")
    return int(value) if integer else float(value)


def load_plan(plan: Union[str, "os.PathLike[str]", Dict[str, Any], Plan], *, base_dir: Optional[str] = None) -> Plan:
    """Reads and checks a plan: a TOML file's path, its parsed dict, or a Plan (returned as is).

    A dict's relative paths are relative to ``base_dir`` (default: the working folder).
    """
    if isinstance(plan, Plan):
        return plan
    if isinstance(plan, dict):
        return _check(plan, _Text("<plan>", ""), base_dir or os.getcwd())
    path = os.fspath(plan)
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as e:
        raise PlanError(f"{path}: cannot read the plan: {e.strerror or e}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise PlanError(f"{path}: not UTF-8 text (byte {e.start})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        # The message ends with "(at line L, column C)".
        m = re.search(r"\(at line (\d+), column (\d+)\)", str(e))
        end = "(at end of document)" in str(e)
        line = m.group(1) if m else len(text.splitlines()) if end else None
        where = f"{path}:{line}" if line else path
        why = re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", str(e))
        raise PlanError(f"{where}: not TOML: {why}") from None
    return _check(data, _Text(path, text), os.path.dirname(os.path.abspath(path)))


def _check(data: Dict[str, Any], text: _Text, base_dir: str) -> Plan:
    for table in data:
        if table not in ("sweep", "vehicle", "factors"):
            raise text.error(None, None, f"[{table}]: no table of a plan (sweep, vehicle, factors)"
                             f"{_closest(table, ['sweep', 'vehicle', 'factors'])}")
        if not isinstance(data[table], dict):
            raise text.error(None, table, "must be a table")
    sweep = _sweep(data.get("sweep", {}), text, base_dir)
    preset, vehicle_file, vehicle_toml, fixed = _vehicle(data.get("vehicle", {}), text, base_dir)
    factors = _factors(data.get("factors", {}), text, base_dir, sweep)
    plan = Plan(path=text.path, **sweep, preset=preset, vehicle_file=vehicle_file, vehicle_toml=vehicle_toml,
                vehicle_fixed=fixed, factors=factors)
    _check_design(plan, text)
    return plan


def _sweep(table: Dict[str, Any], text: _Text, base_dir: str) -> Dict[str, Any]:
    out = dict(SWEEP_KEYS)
    for key, value in table.items():
        if key not in SWEEP_KEYS:
            raise text.error("sweep", key, f"no key of [sweep]{_closest(key, list(SWEEP_KEYS))}")
        out[key] = value
    if out["design"] not in DESIGNS:
        raise text.error("sweep", "design", f"{out['design']!r} is none of {', '.join(DESIGNS)}")
    if out["analysis"] not in ANALYSES:
        raise text.error("sweep", "analysis", f"{out['analysis']!r} is none of {', '.join(ANALYSES)}")
    if out["samples"] is not None:
        out["samples"] = _number(text, "sweep", "samples", out["samples"], integer=True)
        if out["samples"] < 1:
            raise text.error("sweep", "samples", f"{out['samples']}: the design would be empty (samples >= 1)")
    seed = _number(text, "sweep", "seed", out["seed"], integer=True)
    if not 0 <= seed <= SEED_MAX:
        raise text.error("sweep", "seed", f"{seed} is not a seed 0..{SEED_MAX}")
    out["seed"] = seed
    for key in ("k", "n_ref", "duration", "dt"):
        out[key] = _number(text, "sweep", key, out[key], positive=True)
    if out["f_max"] is not None:
        out["f_max"] = _number(text, "sweep", "f_max", out["f_max"], positive=True)
    if out["points"] is not None:
        out["points"] = _number(text, "sweep", "points", out["points"], integer=True, positive=True)
    if not isinstance(out["tire_liftoff"], bool):
        raise text.error("sweep", "tire_liftoff", f"{out['tire_liftoff']!r} is not true or false")
    for key in ("output", "fmu"):
        if out[key] is not None:
            if not isinstance(out[key], str) or not out[key]:
                raise text.error("sweep", key, f"{out[key]!r} is not a file name")
            out[key] = os.path.join(base_dir, out[key])
    return out


def _vehicle(table: Dict[str, Any], text: _Text, base_dir: str):
    keys = _vehicle_keys()
    if "base" in table and "file" in table:
        raise text.error("vehicle", "file", "give base (a preset) or file (a vehicle file), not both")
    preset, vehicle_file, vehicle_toml = "corrected", None, None
    if "base" in table:
        preset = table["base"]
        try:
            Vehicle(preset)
        except ValueError as e:
            raise text.error("vehicle", "base", str(e).split(": ", 1)[-1]) from None
    if "file" in table:
        if not isinstance(table["file"], str):
            raise text.error("vehicle", "file", f"{table['file']!r} is not a file name")
        vehicle_file = os.path.join(base_dir, table["file"])
        try:
            with open(vehicle_file, encoding="utf-8") as f:
                vehicle_toml = f.read()
            base = Vehicle.from_toml_str(vehicle_toml, vehicle_file)
        except OSError as e:
            raise text.error("vehicle", "file", f"{vehicle_file}: {e.strerror or e}") from None
        except ValueError as e:
            raise text.error("vehicle", "file", str(e)) from None
        preset = base.preset
    fixed = []
    for key, value in table.items():
        if key in VEHICLE_TABLE_KEYS:
            continue
        if key not in keys:
            raise text.error("vehicle", key, f"no vehicle key{_closest(key, keys + list(VEHICLE_TABLE_KEYS))}")
        fixed.append((key, _vehicle_value(text, "vehicle", key, value)))
    fixed = tuple(fixed)
    try:
        make_vehicle(preset, vehicle_toml, fixed, {})
    except ValueError as e:
        raise text.error("vehicle", None, str(e)) from None
    return preset, vehicle_file, vehicle_toml, fixed


def _vehicle_value(text: _Text, table: str, key: str, value: Any) -> Any:
    if key == "tire_liftoff":
        if not isinstance(value, bool):
            raise text.error(table, key, f"{value!r} is not true or false")
        return value
    return _number(text, table, key, value)


def make_vehicle(preset: str, vehicle_toml: Optional[str], fixed: Sequence[Tuple[str, Any]],
                 factors: Dict[str, Any]) -> Vehicle:
    """The case's vehicle: the base (preset or file), the plan's fixed keys, the case's factors.

    Only the keys a file sets are carried over its preset, so that an unset c_reb_i still
    follows a c_i that a factor varies.
    """
    over: Dict[str, Any] = {}
    if vehicle_toml is not None:
        base = Vehicle.from_toml_str(vehicle_toml, "vehicle file")
        every = base.to_dict()
        for key in base.overrides:
            name = key.rsplit(".", 1)[-1]
            over[name] = every[name]
    over.update(fixed)
    over.update(factors)
    return Vehicle(preset, **over)


def _factors(table: Dict[str, Any], text: _Text, base_dir: str, sweep: Dict[str, Any]) -> Tuple[Factor, ...]:
    keys = _vehicle_keys()
    known = list(OTHER_FACTORS) + keys
    out = []
    for name, spec in table.items():
        if name not in known:
            raise text.error("factors", name, f"no factor: a vehicle key, road, speed, seed or mission"
                             f"{_closest(name, known)}")
        if isinstance(spec, list):
            if not spec:
                raise text.error("factors", name, "an empty list of levels: the design would be empty")
            levels = tuple(_level(text, name, v, base_dir, sweep) for v in spec)
            out.append(Factor(name, levels=levels))
        elif isinstance(spec, dict):
            if name in ("road", "seed", "tire_liftoff", "mission"):
                raise text.error("factors", name, "takes a list of levels, not a distribution")
            out.append(Factor(name, distribution=_distribution(text, name, spec)))
        else:
            raise text.error("factors", name, f"{spec!r}: give a list of levels or a distribution table "
                             f"({', '.join(f'{k} = {v}' for k, v in DISTRIBUTIONS.items())})")
    return tuple(out)


def _level(text: _Text, name: str, value: Any, base_dir: str, sweep: Dict[str, Any]) -> Any:
    if name == "mission":
        return _mission(text, value, base_dir, sweep)
    if name == "road":
        return _road(text, value, base_dir, sweep)
    if name == "seed":
        seed = _number(text, "factors", name, value, integer=True)
        if not 0 <= seed <= SEED_MAX:
            raise text.error("factors", name, f"{seed} is not a seed 0..{SEED_MAX}")
        return seed
    if name == "speed":
        return _number(text, "factors", name, value, positive=True)
    return _vehicle_value(text, "factors", name, value)


def _road(text: _Text, value: Any, base_dir: str, sweep: Dict[str, Any]) -> Road:
    if isinstance(value, dict):
        if set(value) != {"psd"}:
            raise text.error("factors", "road", f"{value!r}: a road table is {{ psd = [S_d0, w] }}")
        p = value["psd"]
        if (not isinstance(p, list) or len(p) != 2
                or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in p)
                or not all(math.isfinite(x) and x > 0 for x in p)):
            raise text.error("factors", "road", f"psd = {p!r}: give [S_d0, w], S_d0 > 0 in m^3/rad, w > 0")
        s_d0, w = float(p[0]), float(p[1])
        return Road(label=f"psd({s_d0!r},{w!r})", psd=(s_d0, w))
    if not isinstance(value, str) or not value:
        raise text.error("factors", "road", f"{value!r}: a road is a class A..H, {{ psd = [S_d0, w] }} or a profile file")
    if len(value) == 1:
        if value.upper() not in ROAD_CLASSES:
            raise text.error("factors", "road", f"{value!r} is not an ISO 8608 class A..H")
        return Road(label=value.upper(), road_class=value.upper())
    if not value.lower().endswith(PROFILE_SUFFIXES):
        raise text.error("factors", "road", f"{value!r}: a road is a class A..H, {{ psd = [S_d0, w] }} or a "
                         "profile file (.csv or .crg)")
    if sweep["analysis"] == "time-domain":
        raise text.error("factors", "road", f"{value!r}: a measured profile runs in analysis = \"spectral\" "
                         "(its fitted PSD); the time-domain sweep drives generated roads")
    path = os.path.join(base_dir, value)
    if not os.path.isfile(path):
        raise text.error("factors", "road", f"{value!r}: no such profile file ({path})")
    return Road(label=value, profile=path)


@dataclasses.dataclass(frozen=True)
class MissionFile:
    """A mission profile (``kingpin mission``): its name as the plan gives it, its path, and
    its text (for the parts' fingerprint)."""

    label: str
    path: str
    text: str


def _mission(text: _Text, value: Any, base_dir: str, sweep: Dict[str, Any]) -> MissionFile:
    if not isinstance(value, str) or not value:
        raise text.error("factors", "mission", f"{value!r} is not a mission file (TOML)")
    if sweep["analysis"] != "spectral":
        raise text.error("factors", "mission", "a mission runs in analysis = \"spectral\" (its life DEL)")
    path = os.path.join(base_dir, value)
    try:
        with open(path, encoding="utf-8") as f:
            body = f.read()
    except OSError as e:
        raise text.error("factors", "mission", f"{value!r}: {e.strerror or e} ({path})") from None
    return MissionFile(label=value, path=path, text=body)


def _distribution(text: _Text, name: str, spec: Dict[str, Any]) -> Distribution:
    kinds = [k for k in spec if k in DISTRIBUTIONS]
    unknown = [k for k in spec if k not in DISTRIBUTIONS]
    if unknown:
        raise text.error("factors", name, f"{unknown[0]}: no distribution{_closest(unknown[0], list(DISTRIBUTIONS))} "
                         f"({', '.join(f'{k} = {v}' for k, v in DISTRIBUTIONS.items())})")
    if len(kinds) != 1:
        raise text.error("factors", name, "give one distribution")
    kind = kinds[0]
    p = spec[kind]
    n = 3 if kind == "triangular" else 2
    if (not isinstance(p, list) or len(p) != n
            or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in p)
            or not all(math.isfinite(x) for x in p)):
        raise text.error("factors", name, f"{kind} = {p!r}: give {DISTRIBUTIONS[kind]} as finite numbers")
    p = tuple(float(x) for x in p)
    if kind == "uniform" and not p[0] < p[1]:
        raise text.error("factors", name, f"uniform = {list(p)}: low must be < high")
    if kind in ("normal", "lognormal") and not p[1] > 0:
        raise text.error("factors", name, f"{kind} = {list(p)}: the standard deviation must be > 0")
    if kind == "triangular" and not (p[0] <= p[1] <= p[2] and p[0] < p[2]):
        raise text.error("factors", name, f"triangular = {list(p)}: give low <= mode <= high with low < high")
    return Distribution(kind, p)


def _check_design(plan: Plan, text: _Text) -> None:
    sampled = plan.design != "factorial"
    distributions = [f for f in plan.factors if not f.is_list]
    if sampled and plan.samples is None:
        raise text.error("sweep", "samples", f"design {plan.design!r} needs samples (the number of draws)")
    if plan.design == "factorial" and distributions and plan.samples is None:
        raise text.error("factors", distributions[0].name,
                         "a distribution in a factorial design needs [sweep] samples: the draws that "
                         "every cell of the product gets")
    if plan.design == "sobol" and not plan.factors:
        raise text.error("factors", None, "design 'sobol' needs at least one factor")
    if plan.design == "sobol" and any(f.name == "seed" for f in plan.factors):
        raise text.error("factors", "seed", "design 'sobol': the seed cannot be a factor of a sensitivity "
                         "analysis (each case gets its own seed)")
    names = plan.factor_names
    if "v" in names:
        raise text.error("factors", "v", "the speed of a case is the factor speed")
    if "mission" in names:
        for other in ("road", "speed"):
            if other in names:
                raise text.error("factors", other, "a mission's segments give the roads and speeds: "
                                 "a plan with missions has no road or speed factor")
    else:
        for needed in ("road", "speed"):
            if needed not in names:
                raise text.error("factors", None, f"{needed}: missing: every case needs a {needed} "
                                 "(a list of one level for one value), or a mission")
    if plan.fmu is not None and plan.analysis != "time-domain":
        raise text.error("sweep", "fmu", "the FMU runs time-domain cases: set analysis = \"time-domain\"")
