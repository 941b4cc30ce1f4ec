"""The kingpin model in Python: the commands of the ``kingpin`` CLI as functions.

Dynamic kingpin (fifth-wheel) force of a tractor-semitrailer on a random road: the 9-DOF
model, its spectral analysis, spectral and rainflow fatigue, drive files and time-domain runs.

Every function is a command of the CLI with the same names, units and defaults: a flag
``--n-ref`` is the keyword ``n_ref``, a list flag (``--speeds 10,20``) takes a sequence. Units
are SI: m, s, kg, N; speeds in m/s, frequencies in Hz, every duration and time step in s.

- ``analyze``, ``fatigue``, ``extremes`` (and ``frequencies``, ``spectra``) return a
  ``pandas.DataFrame`` with exactly the columns of the command's ``--csv``.
- ``mission`` returns a :class:`MissionResult`, the segments' DataFrame of ``mission --csv``
  and the summary row of ``--summary-csv`` as a dict.
- ``realize``, ``simulate``, ``drive`` return a :class:`TimeSeries`, a dict of NumPy arrays
  ``t, zeta_1..zeta_6, F, F_total`` (``simulate`` also ``N_1..N_6``).
- ``rainflow``, ``damage``, ``road_psd``, ``read_profile``, ``read_rpc3``, ``write_rpc3`` work on
  arrays and files.

Many cases at once: :mod:`kingpin.sweep` (the console script ``kingpin-sweep PLAN.toml``) runs
a population of cases from a TOML plan on Dask (docs/sweep.md).

The computation is the Rust core's (the extension ``kingpin._kingpin``); each call releases the
GIL while it computes, so threads run in parallel. Every error is a ``ValueError`` whose
message is the CLI's error line, ``kingpin <command>: <what>: <why>``.
"""

from __future__ import annotations

import os
import warnings
from typing import Any, Dict, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _kingpin
from ._kingpin import Vehicle

__version__ = _kingpin.__version__

__all__ = [
    "Vehicle",
    "TimeSeries",
    "MissionResult",
    "KingpinWarning",
    "frequencies",
    "spectra",
    "analyze",
    "fatigue",
    "extremes",
    "mission",
    "realize",
    "simulate",
    "drive",
    "rainflow",
    "damage",
    "road_psd",
    "read_profile",
    "read_rpc3",
    "write_rpc3",
    "SPEEDS",
]

PathLike = Union[str, "os.PathLike[str]"]
VehicleLike = Union[Vehicle, PathLike, None]
Roads = Union[str, Sequence[str], None]

#: The seed of the time-domain realizations of ``mission`` by default (the CLI's).
_MISSION_SEED = 1
#: The length of each generated road's realization of ``mission`` by default [s] (the CLI's).
_MISSION_TD_DURATION = 3600.0

#: The speeds of ``analyze``, ``fatigue`` and ``extremes`` by default [m/s] (the CLI's).
SPEEDS: Tuple[float, ...] = (5.0, 10.0, 15.0, 20.0, 25.0)

#: Units of the channels of the time histories.
UNITS: Dict[str, str] = {
    "t": "s",
    **{f"zeta_{i}": "m" for i in range(1, 7)},
    "F": "N",
    "F_total": "N",
    **{f"N_{i}": "N" for i in range(1, 7)},
}


class KingpinWarning(UserWarning):
    """A warning of a command (the CLI prints it on stderr as ``kingpin <command>: warning: ...``)."""


class TimeSeries(dict):
    """A time history: a dict of NumPy arrays of one length, ``t`` [s] first.

    Attributes: ``dt`` (the time step [s]), ``units`` (channel -> unit), and what the command
    adds: ``F_stat`` [N] (realize, drive), ``df`` [Hz] (realize), ``summary`` (simulate: the
    statistics of the linear and the nonlinear run, as the CLI prints them on stderr).
    """

    dt: float
    units: Dict[str, str]
    F_stat: Optional[float]
    df: Optional[float]
    summary: Optional[Dict[str, Any]]

    def __init__(self, data: Mapping[str, np.ndarray], dt: float, units: Optional[Mapping[str, str]] = None,
                 **attrs: Any) -> None:
        super().__init__(data)
        self.dt = float(dt)
        self.units = dict(units) if units is not None else {k: UNITS.get(k, "") for k in data}
        self.F_stat = attrs.pop("F_stat", None)
        self.df = attrs.pop("df", None)
        self.summary = attrs.pop("summary", None)
        for k, v in attrs.items():
            setattr(self, k, v)

    def __reduce__(self):  # keep the attributes through pickle (multiprocessing, Dask)
        return (_restore_series, (dict(self), dict(self.__dict__)))


def _restore_series(data: Dict[str, np.ndarray], attrs: Dict[str, Any]) -> TimeSeries:
    s = TimeSeries(data, attrs.pop("dt"), attrs.pop("units"))
    s.__dict__.update(attrs)
    return s


# ---------------------------------------------------------------------------------------------
# Arguments: keyword arguments to the CLI's flags
# ---------------------------------------------------------------------------------------------

def _text(value: Any) -> str:
    """A flag's value as the CLI reads it (floats in the shortest form that reads back)."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{value!r} is a boolean, not a value")
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    if isinstance(value, (Sequence, np.ndarray)):
        return ",".join(_text(v) for v in value)
    raise TypeError(f"{value!r} ({type(value).__name__}) is not a value of a flag")


def _argv(vehicle: VehicleLike = None, preset: Optional[str] = None, **flags: Any) -> Tuple[list, Optional[Vehicle]]:
    """The CLI's arguments for ``flags`` (None and False left out) and the Vehicle object."""
    argv = []
    given = None
    if isinstance(vehicle, Vehicle):
        given = vehicle
        argv.append(f"--vehicle={_kingpin.VEHICLE_OBJECT}")
    elif vehicle is not None:
        argv.append(f"--vehicle={_text(vehicle)}")
    if preset is not None:
        argv.append(f"--preset={_text(preset)}")
    for name, value in flags.items():
        if value is None or value is False:
            continue
        flag = "--" + name.replace("_", "-")
        if value is True:
            argv.append(flag)
        else:
            try:
                argv.append(f"{flag}={_text(value)}")
            except TypeError as e:
                raise ValueError(f"{name}: {e}") from None
    return argv, given


def _roads(road: Roads) -> Optional[str]:
    if road is None or isinstance(road, str):
        return road
    return ",".join(road)


def _psd(psd: Optional[Tuple[float, float]]) -> Optional[str]:
    if psd is None:
        return None
    if isinstance(psd, str):
        return psd
    return ",".join(_text(float(p)) for p in psd)


def _table(result) -> "Any":
    import pandas as pd

    names, values, warns = result
    for w in warns:
        warnings.warn(w, KingpinWarning, stacklevel=3)
    return pd.DataFrame(dict(zip(names, values)), columns=list(names))


def _series(result: Dict[str, Any]) -> TimeSeries:
    data = result.pop("data")
    dt = result.pop("dt")
    return TimeSeries(data, dt, **result)


def _signal(x: Any, name: str = "x") -> np.ndarray:
    a = np.asarray(x)
    if a.ndim != 1:
        raise ValueError(f"{name}: an array of {a.ndim} dimensions, expected one (a signal)")
    if a.dtype.kind not in "fiub":
        raise ValueError(f"{name}: an array of {a.dtype}, expected numbers")
    return np.ascontiguousarray(a, dtype=np.float64)


# ---------------------------------------------------------------------------------------------
# Spectral tables
# ---------------------------------------------------------------------------------------------

def frequencies(*, vehicle: VehicleLike = None, preset: Optional[str] = None):
    """Natural frequencies of the undamped model, eqs. (71)-(74) (``kingpin frequencies``).

    Returns a DataFrame with the columns of ``--csv``: mode (1..9), f_hz [Hz].
    """
    argv, given = _argv(vehicle, preset)
    return _table(_kingpin.frequencies(argv, given))


def spectra(road: Optional[str] = None, speed: Optional[float] = None, *,
            psd: Optional[Tuple[float, float]] = None, profile: Optional[PathLike] = None,
            use_fit: bool = False, resample: Optional[float] = None, segment: Optional[float] = None,
            track_offset: Optional[float] = None, track_width: Optional[float] = None,
            vehicle: VehicleLike = None, preset: Optional[str] = None,
            f_max: Optional[float] = None, points: Optional[int] = None):
    """The spectra of Figs. 9-11 for one road and speed (``kingpin spectra``).

    road: one ISO 8608 class A..H (or psd, or profile as in :func:`analyze`); speed [m/s].

    Returns a DataFrame with the columns of the command's CSV, unrounded: omega [rad/s], the road
    PSD at the tire after the footprint filter S_df [m^2 s/rad], |H_F| [N/m] and the force PSD
    S_F [N^2 s/rad].
    """
    argv, given = _argv(vehicle, preset, road=road, psd=_psd(psd), profile=profile, use_fit=use_fit,
                        resample=resample, segment=segment, track_offset=track_offset,
                        track_width=track_width, speed=speed, f_max=f_max, points=points)
    return _table(_kingpin.spectra(argv, given))


def analyze(road: Roads = None, speeds: Union[float, Sequence[float]] = SPEEDS, *,
            psd: Optional[Tuple[float, float]] = None, profile: Optional[PathLike] = None,
            use_fit: bool = False, resample: Optional[float] = None, segment: Optional[float] = None,
            track_offset: Optional[float] = None, track_width: Optional[float] = None,
            vehicle: VehicleLike = None, preset: Optional[str] = None,
            f_max: Optional[float] = None, points: Optional[int] = None):
    """sigma_F and F_stat +- 3 sigma_F, eqs. (67)-(70), for every road x speed (``kingpin analyze``).

    road: ISO 8608 classes A..H (``"B,C,D"`` or ``["B", "C"]``) [default: B, C, D]; or
    psd=(S_d0 [m^3/rad] at Omega_0 = 1 rad/m, w); or profile=FILE (CSV x,z [m] or OpenCRG) with
    use_fit, resample [m], segment [m], track_offset [m], track_width [m].
    speeds [m/s]; f_max [Hz] (default: the vehicle's road.f_max, 20); points (default 20001).
    vehicle: a Vehicle or a vehicle file; preset: ``corrected`` (default) or ``paper-as-printed``.

    Returns a DataFrame with the columns of ``--csv``: road, v [m/s], sigma_F, three_sigma_F,
    F_stat, F_max, F_min [N].
    """
    argv, given = _argv(vehicle, preset, road=_roads(road), speeds=speeds, psd=_psd(psd), profile=profile,
                        use_fit=use_fit, resample=resample, segment=segment, track_offset=track_offset,
                        track_width=track_width, f_max=f_max, points=points)
    return _table(_kingpin.analyze(argv, given))


def fatigue(road: Roads = None, speeds: Union[float, Sequence[float]] = SPEEDS, *,
            k: float = 5.0, n_ref: float = 1e6, duration: float = 3600.0, c: Optional[float] = None,
            psd: Optional[Tuple[float, float]] = None, profile: Optional[PathLike] = None,
            use_fit: bool = False, resample: Optional[float] = None, segment: Optional[float] = None,
            track_offset: Optional[float] = None, track_width: Optional[float] = None,
            vehicle: VehicleLike = None, preset: Optional[str] = None,
            f_max: Optional[float] = None, points: Optional[int] = None):
    """Spectral fatigue of F: narrow-band, Dirlik and Tovo-Benasciutti DEL (``kingpin fatigue``).

    k: slope of the S-N line N dF^k = C; n_ref: cycles of the damage-equivalent load;
    duration [s] whose cycles count; c [N^k]: adds the damage columns D_nb, D_dirlik, D_tb.
    The roads, speeds [m/s], vehicle and grid are those of :func:`analyze`.

    Returns a DataFrame with the columns of ``--csv``: road, v [m/s], k, n_ref, duration [s],
    nu_p [Hz], DEL_nb, DEL_dirlik, DEL_tb [N] (and D_nb, D_dirlik, D_tb with c).
    """
    argv, given = _argv(vehicle, preset, road=_roads(road), speeds=speeds, k=k, n_ref=n_ref, duration=duration,
                        c=c, psd=_psd(psd), profile=profile, use_fit=use_fit, resample=resample,
                        segment=segment, track_offset=track_offset, track_width=track_width, f_max=f_max,
                        points=points)
    return _table(_kingpin.fatigue(argv, given))


def extremes(road: Roads = None, speeds: Union[float, Sequence[float]] = SPEEDS, *,
             duration: float = 3600.0, tire_liftoff: bool = False,
             psd: Optional[Tuple[float, float]] = None, profile: Optional[PathLike] = None,
             use_fit: bool = False, resample: Optional[float] = None, segment: Optional[float] = None,
             track_offset: Optional[float] = None, track_width: Optional[float] = None,
             vehicle: VehicleLike = None, preset: Optional[str] = None,
             f_max: Optional[float] = None, points: Optional[int] = None):
    """Crossing rates of F and its largest value over a test duration (``kingpin extremes``).

    duration [s] of the test; tire_liftoff: per axle instead, the probability that the linear
    dynamic tire force exceeds the static load (``--tire-liftoff``, alias ``--lift-off``).
    The roads, speeds [m/s], vehicle and grid are those of :func:`analyze`.

    Returns a DataFrame with the columns of ``--csv``: road, v [m/s], sigma_F [N], nu_0, nu_p
    [Hz], alpha_2, upcrossings_3sigma_per_h [1/h], duration [s], expected_max_F, max_F_1pct,
    F_total_max, F_total_min [N]; with tire_liftoff: road, v, axle, N0 [N], sigma_T [N],
    p_liftoff, liftoffs_per_h [1/h], liftoffs_in_duration.
    """
    argv, given = _argv(vehicle, preset, road=_roads(road), speeds=speeds, duration=duration,
                        tire_liftoff=tire_liftoff, psd=_psd(psd), profile=profile, use_fit=use_fit,
                        resample=resample, segment=segment, track_offset=track_offset,
                        track_width=track_width, f_max=f_max, points=points)
    return _table(_kingpin.extremes(argv, given))


# ---------------------------------------------------------------------------------------------
# Mission
# ---------------------------------------------------------------------------------------------

class MissionResult(NamedTuple):
    """The result of :func:`mission`: ``segments, summary = kingpin.mission(FILE)``.

    segments: a ``pandas.DataFrame`` with exactly the columns of ``kingpin mission --csv``:
    segment (1-based, int), road (``B``, ``psd(1.6e-5,2)``, ``profile(road.csv)``), v [m/s],
    vehicle (the segment's vehicle file as written, or ``corrected``), hours [h], DEL_dirlik [N],
    damage_share; with time_domain also DEL_rainflow [N], damage_share_rainflow and
    rainflow_seconds [s] (the length of the counted series).

    summary: the row of ``--summary-csv`` by the names of its header, in its order: life_km
    [km], DEL_life [N], rig_segment (int), rig_hours [h] (both None without a [rig] table);
    with time_domain also DEL_life_rainflow [N] and rig_hours_rainflow [h] (None without [rig]).
    """

    segments: Any
    summary: Dict[str, Optional[float]]


def mission(file: PathLike, *, k: float = 5.0, n_ref: float = 1e6, time_domain: bool = False,
            td_duration: float = _MISSION_TD_DURATION, seed: int = _MISSION_SEED,
            f_max: Optional[float] = None, points: Optional[int] = None,
            vehicle: VehicleLike = None, preset: Optional[str] = None) -> MissionResult:
    """The life damage of a mission profile, segment by segment, its life DEL and the rig test
    duration (``kingpin mission FILE.toml``).

    file: the mission profile (TOML): life_km, one [[segment]] per road/speed/load state
    (road = "B", psd = [S_d0, w] or profile = "FILE"; speed [m/s]; share of life_km, the
    shares summing to 1; optional vehicle = "FILE.toml", relative to the mission file), and an
    optional [rig] table (segment, 1-based; scale s, damage ~ s^k).
    vehicle: a Vehicle or a vehicle file (relative to the working directory); preset:
    ``corrected`` (default) or ``paper-as-printed``: the set of the segments that name no
    vehicle file of their own (a segment's own file wins). Their ``vehicle`` column is the file
    as given, the preset name, or ``<Vehicle>`` for a Vehicle object.
    k: slope of the S-N line N dF^k = C; n_ref: cycles of the DEL; f_max [Hz] (default each
    segment vehicle's road.f_max, 20) and points (default 20001): the grid of the Dirlik
    integrals. time_domain: also count F by rainflow in the time domain, a seeded realization
    of each generated road td_duration [s] long (segment n uses seed + n - 1), a measured
    profile driven through the model at 1 kHz; td_duration and seed need time_domain.

    Returns a :class:`MissionResult` (segments, summary): the table of ``--csv`` as a
    DataFrame and the row of ``--summary-csv`` as a dict (see :class:`MissionResult`).
    """
    # --td-duration and --seed require --time-domain: given only with it, or when set to
    # other than their defaults (then the CLI's parser refuses them as on the command line).
    td = time_domain or td_duration != _MISSION_TD_DURATION
    sd = time_domain or seed != _MISSION_SEED
    argv, given = _argv(vehicle, preset, k=k, n_ref=n_ref, time_domain=time_domain,
                        td_duration=td_duration if td else None, seed=seed if sd else None, f_max=f_max,
                        points=points)
    argv += ["--", _text(file)]
    table, summary = _kingpin.mission(argv, given)
    return MissionResult(_table(table), summary)


# ---------------------------------------------------------------------------------------------
# Time histories
# ---------------------------------------------------------------------------------------------

def realize(road: Optional[str] = None, speed: Optional[float] = None, *, psd: Optional[Tuple[float, float]] = None,
            seed: int = 1, duration: Optional[float] = None, dt: float = 0.001, df: Optional[float] = None,
            f_max: Optional[float] = None, amplitudes: str = "deterministic",
            vehicle: VehicleLike = None, preset: Optional[str] = None, force: bool = False) -> TimeSeries:
    """The drive file of ``kingpin realize``: the IDFT realization of section 3.2.13 on a seeded road.

    road: ISO 8608 class A..H, or psd=(S_d0 [m^3/rad], w); speed [m/s]; seed 0..2147483647;
    duration [s] (default one period 1/df; longer sets df = 1/duration); dt [s]; df [Hz]
    (default 20/1025); f_max [Hz] (default the vehicle's, 20); amplitudes ``deterministic`` or
    ``rayleigh``. Arrays over 1 GB need force=True.

    Returns t [s], zeta_1..zeta_6 [m], F, F_total [N] on t_j = j dt < duration (zeta_1, F and
    F_total are the columns of the CSV file, the others those of the RPC III file), with
    ``F_stat`` [N] and ``df`` [Hz].
    """
    argv, given = _argv(vehicle, preset, road=road, psd=_psd(psd), speed=speed, seed=seed, duration=duration,
                        dt=dt, df=df, f_max=f_max, amplitudes=amplitudes, force=force)
    argv.append(f"--output={_kingpin.NO_FILE}")
    return _series(_kingpin.realize(argv, given))


def simulate(road: Optional[str] = None, speed: Optional[float] = None, *,
             psd: Optional[Tuple[float, float]] = None, seed: int = 1, duration: float = 60.0, dt: float = 0.001,
             f_max: Optional[float] = None, periodic: bool = False, tire_liftoff: bool = False,
             k: float = 5.0, n_ref: float = 1e6,
             vehicle: VehicleLike = None, preset: Optional[str] = None, force: bool = False,
             arrays: bool = True) -> TimeSeries:
    """Time-domain integration of a seeded generated road, linear and nonlinear (``kingpin simulate``).

    road: ISO 8608 class A..H, or psd=(S_d0 [m^3/rad], w); speed [m/s]; seed; duration [s];
    dt [s] (the communication step); f_max [Hz]; periodic: the periodic road of realize;
    tire_liftoff: tires may lift off (as [nonlinear] tire_liftoff = true); k, n_ref: the S-N
    line N dF^k = C and the cycles of the summary's DEL_rainflow. The vehicle's
    [nonlinear] options apply. Arrays over 1 GB need force=True; arrays=False keeps only the
    summary (no arrays: any duration in constant memory).

    Returns the nonlinear run: t [s], zeta_1..zeta_6 [m], F, F_total, N_1..N_6 [N] on
    t_j = j dt, j = 0..duration/dt; ``summary`` holds the statistics of both runs that the CLI
    prints on stderr: {"road", "options", "linear": {...}, "nonlinear": {...}}, each with sigma_F,
    F_total_min, F_total_max [N], F_total_negative_share, liftoff_share_1..6 (shares of the
    rows), bump_stop_contacts and DEL_rainflow [N] (at k and n_ref).
    """
    argv, given = _argv(vehicle, preset, road=road, psd=_psd(psd), speed=speed, seed=seed, duration=duration,
                        dt=dt, f_max=f_max, periodic=periodic, tire_liftoff=tire_liftoff, k=k, n_ref=n_ref,
                        force=force)
    argv.append(f"--output={_kingpin.NO_FILE}")
    return _series(_kingpin.simulate(argv, given, arrays))


def drive(profile: PathLike, speed: float, *, resample: Optional[float] = None,
          track_offset: Optional[float] = None, track_width: Optional[float] = None,
          dt: float = 0.001, keep_trend: bool = False,
          vehicle: VehicleLike = None, preset: Optional[str] = None, force: bool = False) -> TimeSeries:
    """A measured profile driven through the time-domain model (``kingpin drive``).

    profile: CSV x,z [m] or OpenCRG (.crg) with track_offset or track_width [m]; resample [m];
    speed [m/s]; dt [s] of the rows; keep_trend: keep the profile's grade. The vehicle's
    [nonlinear] options apply. Arrays over 1 GB need force=True.

    Returns t [s], zeta_1..zeta_6 [m], F, F_total [N] (the columns of the CSV file), with
    ``F_stat`` [N].
    """
    argv, given = _argv(vehicle, preset, profile=profile, resample=resample, track_offset=track_offset,
                        track_width=track_width, speed=speed, dt=dt, keep_trend=keep_trend, force=force)
    argv.append(f"--output={_kingpin.NO_FILE}")
    return _series(_kingpin.drive(argv, given))


# ---------------------------------------------------------------------------------------------
# Signals and files
# ---------------------------------------------------------------------------------------------

def rainflow(x: Any, bins: Optional[int] = None) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rainflow cycles of a load history (ASTM E1049-85), as ``kingpin rainflow --csv``.

    x: the signal (any unit, e.g. F [N]). Ranges, not amplitudes; the residue counts as half
    cycles. bins: a bins x bins range-mean matrix over the signal's limits instead.

    Returns (range, mean, count) arrays, count 0.5 for a half cycle.
    """
    r, m, n, _ = _kingpin.rainflow(_signal(x), _argv(bins=bins)[0])
    return r, m, n


def damage(x: Any, k: float = 5.0, n_ref: float = 1e6, c: Optional[float] = None) -> Dict[str, float]:
    """The damage totals of the rainflow count of x (the CLI's ``rainflow`` totals line).

    k: slope of the S-N line N dF^k = C; n_ref: cycles of the DEL; c [unit of x ^ k]: adds the
    Miner damage sum n dF^k / C.

    Returns {"sum_n_sk", "del" (DEL = (sum n dF^k / n_ref)^(1/k), unit of x), "cycles",
    "max_range", "max_residue", "full_cycles", "half_cycles", "samples", "turning_points",
    "k", "n_ref"} and "damage" with c.
    """
    return _kingpin.damage(_signal(x), _argv(k=k, n_ref=n_ref)[0], None if c is None else float(c))


def road_psd(x: Any, z: Any, *, resample: Optional[float] = None, segment: Optional[float] = None,
             vehicle: VehicleLike = None, preset: Optional[str] = None) -> Dict[str, Any]:
    """PSD estimate of a measured profile (Welch), its fit and ISO 8608 class (``kingpin road``).

    x, z: the profile [m], x strictly increasing and uniform (or resample [m] onto a uniform
    grid); segment: Welch segment length [m]. The fit band is the vehicle's [L_min, L_max].

    Returns the ``road --csv`` fit: S_d0 [m^3/rad] at Omega_0 = 1 rad/m, w, iso_class,
    length_m, dx_m; and the ``road --psd`` estimate: Omega [rad/m], S_d, S_d_fit [m^3/rad];
    with band (rad/m), segments, nperseg and iso_class_inside.
    """
    argv, given = _argv(vehicle, preset, resample=resample, segment=segment)
    result = _kingpin.road_psd(_signal(x, "x"), _signal(z, "z"), argv, given)
    if not result["iso_class_inside"]:
        warnings.warn(f"kingpin road: S_d0 = {result['S_d0']:e} m^3/rad lies beyond the ISO 8608 classes "
                      f"A..H; reported as the nearest, {result['iso_class']}", KingpinWarning, stacklevel=2)
    return result


def read_profile(path: PathLike, *, resample: Optional[float] = None, track_offset: Optional[float] = None,
                 track_width: Optional[float] = None) -> Dict[str, np.ndarray]:
    """A measured profile as the commands read it: CSV x,z [m], ASCII columns x z [m] (.txt, .dat,
    .asc), or OpenCRG (.crg) at track_offset [m] from the reference line (positive left) or the
    mean of two tracks track_width [m] apart.

    Returns {"x": x [m], "z": z [m]} on the uniform grid (``kingpin road --print-profile``).
    """
    x, z = _kingpin.read_profile(os.fspath(path), _opt_float(resample), _opt_float(track_offset),
                                 _opt_float(track_width))
    return {"x": x, "z": z}


def _opt_float(v: Optional[float]) -> Optional[float]:
    return None if v is None else float(v)


def read_rpc3(path: PathLike) -> TimeSeries:
    """Reads an RPC III time-history file (.rsp, .tim, .drv): t [s] and every channel.

    Returns a TimeSeries of t = j DELTA_T and the channels by name in engineering units, with
    ``units`` (UNITS.CHAN_n), ``dt`` (DELTA_T [s]), ``data_type`` and ``header`` (the keywords).
    """
    r = _kingpin.read_rpc3(os.fspath(path))
    data = r.pop("data")
    n = len(next(iter(data.values()))) if data else 0
    dt = r.pop("dt")
    units = {"t": "s", **r.pop("units")}
    return TimeSeries({"t": np.arange(n) * dt, **data}, dt, units, **r)


def write_rpc3(path: PathLike, data: Mapping[str, Any], dt: Optional[float] = None, *,
               units: Optional[Mapping[str, str]] = None, floating_point: bool = False) -> None:
    """Writes channels as an RPC III file, atomically (``path.partial``, renamed when complete).

    data: channel name -> values (a TimeSeries or a dict; ``t`` is not a channel); dt [s]
    (default: data.dt of a TimeSeries); units: channel -> unit (default: those of the
    TimeSeries, or of the known channel names); floating_point: FLOATING_POINT instead of
    SHORT_INTEGER (16-bit, scaled to each channel's peak).
    """
    if dt is None:
        dt = getattr(data, "dt", None)
        if dt is None:
            raise ValueError(f"{os.fspath(path)}: dt: the time step is required (data has no dt)")
    known = dict(getattr(data, "units", {}) or {})
    names = [n for n in data if n != "t"]
    unit_of = {**{n: UNITS.get(n, "") for n in names}, **known, **(dict(units) if units else {})}
    _kingpin.write_rpc3(os.fspath(path), names, [unit_of[n] for n in names],
                        [_signal(data[n], n) for n in names], float(dt), bool(floating_point))
