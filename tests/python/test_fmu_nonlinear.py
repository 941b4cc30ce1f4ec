"""The nonlinear model in the packaged FMU, through fmpy: tire_liftoff (a Boolean
parameter), N_1..N_6 and contact_1..contact_6 on road D at 25 m/s, against `kingpin simulate`
(the CLI's run of the same streaming road through the core), and the encodings of the model
description (gaps start at INF, c_reb_i at c_i)."""
import math

import numpy as np
from fmpy import simulate_fmu

from fmu_support import assert_fmu_matches_simulate, cargo_bin, csv_rows, fmu_path, model_description

N = [f"N_{k}" for k in range(1, 7)]
CONTACT = [f"contact_{k}" for k in range(1, 7)]
B = [f"B_{k}" for k in range(1, 7)]


def run(start, stop=5.0):
    return simulate_fmu(
        fmu_path(), start_values=start, output=["F", "F_total"] + N + B + CONTACT,
        stop_time=stop, step_size=1e-3, output_interval=1e-3,
    )


def test_model_description_declares_the_options_and_outputs():
    v = {x.name: x for x in model_description().modelVariables}
    assert v["tire_liftoff"].type == "Boolean" and v["tire_liftoff"].start in ("false", False)
    assert v["tire_liftoff"].causality == "parameter" and v["tire_liftoff"].variability == "fixed"
    for k in range(1, 7):
        assert float(v[f"gap_c_{k}"].start) == math.inf and v[f"gap_c_{k}"].unit == "m"
        assert float(v[f"gap_r_{k}"].start) == math.inf
        assert float(v[f"k_bs_{k}"].start) == 5e6
        assert float(v[f"c_reb_{k}"].start) == float(v[f"c_{k}"].start)
        assert float(v[f"F_fr_{k}"].start) == 0.0
        assert v[f"contact_{k}"].type == "Boolean" and v[f"contact_{k}"].variability == "discrete"
        assert v[f"N_{k}"].unit == "N" and v[f"B_{k}"].unit == "N"
    assert float(v["v_fr"].start) == 0.01


def test_road_d_with_liftoff_gives_nonnegative_tire_forces_and_lift_off():
    r = run({"road_source": 3, "road_class": 4, "v": 25.0, "tire_liftoff": True})
    n = np.array([r[name] for name in N])
    c = np.array([r[name] for name in CONTACT]).astype(bool)
    assert np.all(np.isfinite(n)) and np.all(n >= 0.0)
    assert np.array_equal(c, n > 0.0)
    off = 1.0 - c.mean(axis=1)
    assert off.max() > 0.0, off  # road D at 25 m/s lifts wheels off
    assert np.all(np.array([r[name] for name in B]) == 0.0)  # no bump stop set
    # The linear model on the same road needs pulling tires (N < 0) there.
    lin = run({"road_source": 3, "road_class": 4, "v": 25.0})
    nl = np.array([lin[name] for name in N])
    assert nl.min() < 0.0
    assert np.all(np.array([lin[name] for name in CONTACT]).astype(bool))  # bilateral tire


def test_the_fmu_is_kingpin_simulate_on_the_same_road(tmp_path):
    """`kingpin simulate` integrates the same seeded streaming road (seed 1) through the core:
    its nonlinear run's N_1..N_6 and F equal the FMU's with road_source 3."""
    path = tmp_path / "sim.csv"
    cargo_bin("kingpin", "simulate", "--road", "D", "--speed", "25", "--seed", "1",
              "--duration", "2", "--tire-liftoff", "-o", str(path))
    r = run({"road_source": 3, "road_class": 4, "v": 25.0, "tire_liftoff": True}, stop=2.0)
    assert_fmu_matches_simulate(r, csv_rows(path.read_text()), N)
