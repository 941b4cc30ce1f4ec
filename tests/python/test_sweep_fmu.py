"""kingpin.sweep.fmu.simulate_fmu: one time-domain case through the packaged FMI 2.0 FMU with
fmpy (road_source 3, mode 1, road_generator 1), against kingpin.simulate's nonlinear summary of
the same case: the core's run through the CLI's Simulator and its streaming statistics, a code
path the FMU shares only the model with. Every key to 1e-9 relative (counts exactly).

The module is loaded from this tree's python/kingpin/sweep/fmu.py; the package `kingpin` (its
compiled core) is the wheel installed in the venv."""
import importlib.util
import math
import tracemalloc

import numpy as np
import pytest

import kingpin
from fmu_support import ROOT, fmu_path

REL = 1e-9

_spec = importlib.util.spec_from_file_location(
    "kingpin_sweep_fmu", ROOT / "python" / "kingpin" / "sweep" / "fmu.py")
fmu = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fmu)

LETTERS = "ABCDEFGH"

# (id, vehicle overrides, road class 1..8 or None, psd or None, speed, seed, duration, dt, tire_liftoff)
CASES = [
    ("road-C-linear", {}, 3, None, 20.0, 7, 10.0, 0.001, False),
    ("road-E-liftoff", {}, 5, None, 25.0, 3, 10.0, 0.001, True),
    ("road-F-liftoff", {}, 6, None, 25.0, 12, 5.0, 0.001, True),
    ("psd", {}, None, (6.4e-5, 2.5), 15.0, 11, 8.0, 0.001, False),
    ("overrides", {"m_S": 25000.0, "c_4": 30000.0}, 4, None, 22.0, 5, 8.0, 0.001, False),
    ("bump-stops-friction", {"gap_c_2": 0.02, "gap_r_2": 0.03, "gap_c_4": 0.015, "F_fr_1": 300.0,
                             "c_reb_5": 20000.0, "tire_liftoff": True}, 5, None, 20.0, 9, 6.0, 0.001, False),
    ("dt-2ms-partial", {"w": 2.2}, 4, None, 18.0, 2, 5.001, 0.002, True),
]


def native(vehicle, road_class, psd, speed, seed, duration, dt, tire_liftoff, arrays=False):
    road = None if road_class is None else LETTERS[road_class - 1]
    return kingpin.simulate(road, speed, psd=psd, seed=seed, duration=duration, dt=dt,
                            tire_liftoff=tire_liftoff, vehicle=vehicle, arrays=arrays)


def mismatches(got, want):
    """The keys of want whose value in got differs by more than REL relative (counts: at all)."""
    out = {}
    for key, b in want.items():
        a = got[key]
        if isinstance(b, int):
            ok = a == b
        else:
            ok = abs(a - b) <= REL * abs(b)
        if not ok:
            out[key] = (a, b)
    return out


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_the_fmu_gives_the_statistics_of_kingpin_simulate(case):
    _, overrides, road_class, psd, speed, seed, duration, dt, liftoff = case
    vehicle = kingpin.Vehicle(**overrides)
    got = fmu.simulate_fmu(fmu_path(), vehicle.to_dict(), road_class, psd, speed, seed, duration, dt=dt,
                           tire_liftoff=liftoff)
    want = native(vehicle, road_class, psd, speed, seed, duration, dt, liftoff).summary["nonlinear"]
    assert set(want) <= set(got)
    assert mismatches(got, want) == {}
    # The cases exercise what they are named for.
    lifted = max(want[f"liftoff_share_{i}"] for i in range(1, 7))
    if "liftoff" in case[0]:
        assert lifted > 0.01, want
    if "bump" in case[0]:
        assert want["bump_stop_contacts"] > 0 and lifted > 0.0, want
    # rows: t_j = j dt, j = 0..=floor(duration/dt), as the native run's arrays.
    assert got["rows"] == math.floor(duration / dt * (1 + 1e-12)) + 1


def test_f_stat_is_the_static_load_of_analyze():
    vehicle = kingpin.Vehicle(m_S=25000.0, c_4=30000.0)
    got = fmu.simulate_fmu(fmu_path(), vehicle.to_dict(), 3, None, 20.0, 1, 0.01)
    want = float(kingpin.analyze("C", 20.0, vehicle=vehicle)["F_stat"].iloc[0])
    assert abs(got["F_stat"] - want) <= REL * abs(want)


def test_k_and_n_ref_set_the_del_of_the_native_runs_force():
    vehicle = kingpin.Vehicle()
    got = fmu.simulate_fmu(fmu_path(), vehicle.to_dict(), 4, None, 20.0, 4, 6.0, k=3.0, n_ref=2e6)
    F = native(vehicle, 4, None, 20.0, 4, 6.0, 0.001, False, arrays=True)["F"]
    want = kingpin.damage(F, k=3.0, n_ref=2e6)["del"]
    assert abs(got["DEL_rainflow"] - want) <= REL * want
    at_5 = fmu.simulate_fmu(fmu_path(), vehicle.to_dict(), 4, None, 20.0, 4, 6.0)["DEL_rainflow"]
    assert abs(at_5 - got["DEL_rainflow"]) > 1e-3 * want  # k matters


def test_the_comparison_sees_a_small_change_of_a_parameter_or_of_the_rows():
    """The 1e-9 comparison can fail: a relative change of 1e-6 in one damping, another seed, or
    one row fewer shows as a mismatch."""
    vehicle = kingpin.Vehicle()
    want = native(vehicle, 5, None, 25.0, 3, 4.0, 0.001, True).summary["nonlinear"]
    run = lambda params, seed=3, duration=4.0: fmu.simulate_fmu(  # noqa: E731
        fmu_path(), params, 5, None, 25.0, seed, duration, tire_liftoff=True)
    assert mismatches(run(vehicle.to_dict()), want) == {}
    changed = dict(vehicle.to_dict(), c_4=vehicle["c_4"] * (1 + 1e-6))
    assert "sigma_F" in mismatches(run(changed), want)
    assert "sigma_F" in mismatches(run(vehicle.to_dict(), seed=4), want)
    assert mismatches(run(vehicle.to_dict(), duration=4.0 - 0.001), want) != {}


def test_memory_is_the_force_history_and_a_chunk():
    rows = 30001
    tracemalloc.start()
    try:
        fmu.simulate_fmu(fmu_path(), kingpin.Vehicle().to_dict(), 3, None, 20.0, 1, 30.0)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 8 * rows + 2_000_000, peak  # F (8 bytes a row) + a 4096-row chunk + fmpy


@pytest.mark.parametrize("params, kwargs, names", [
    ({"m_SS": 1.0}, {}, ["m_SS", "m_S"]),
    ({"seed": 2}, {}, ["seed"]),
    ({"road_source": 1}, {}, ["road_source"]),
    ({"F_stat": 1.0}, {}, ["F_stat", "not a parameter"]),
    ({"m_S": -1.0}, {}, ["m_S"]),
    ({"m_S": "heavy"}, {}, ["m_S"]),
    ({"tire_liftoff": 1}, {}, ["tire_liftoff"]),
    ({}, {"road_class": 3, "psd": (1e-5, 2.0)}, ["road_class", "psd"]),
    ({}, {"road_class": None}, ["road_class", "psd"]),
    ({}, {"road_class": 9}, ["road_class"]),
    ({}, {"speed": 0.0}, ["speed"]),
    ({}, {"dt": float("nan")}, ["dt"]),
    ({}, {"duration": 1e-4}, ["duration"]),
    ({}, {"seed": -1}, ["seed"]),
    ({}, {"k": 0.0}, ["k"]),
])
def test_bad_input_raises_value_error_naming_it(params, kwargs, names):
    args = dict(road_class=3, psd=None, speed=20.0, seed=1, duration=0.1)
    args.update(kwargs)
    with pytest.raises(ValueError) as e:
        fmu.simulate_fmu(fmu_path(), params, **args)
    for name in names:
        assert name in str(e.value)


def test_a_missing_fmu_is_named(tmp_path):
    for path in (tmp_path / "none.fmu", ROOT / "README.md"):
        with pytest.raises(ValueError, match="fmu_path"):
            fmu.simulate_fmu(path, {}, 3, None, 20.0, 1, 0.1)
