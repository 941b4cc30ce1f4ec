"""End-to-end proof that model, integrator, delays, transmittances and generator agree
(section 3.2.13 of the paper): with the same seed, road and speed, the time-domain integration of
the periodic
generated road (mode 1, road_source 3, road_generator 2) and the spectral IDFT playback
(mode 2) give the same F, road heights under every axle and z_T over the second half of a run
longer than two periods. The run leaves stopTime undefined, so that both keep df = 20/1025 Hz
and wrap (each logs one warning); the default streaming road of mode 1 never repeats and is
a different road (tests/python/test_fmu_long_road.py)."""
import numpy as np
import pytest
from fmpy import simulate_fmu

from fmu_support import fmu_path

PERIOD = 1025 / 20.0  # 1/df for the default df = 20 Hz / 1025 lines: the paper's 51.25 s
OUTPUTS = ["F", "z_T"] + [f"road_{i}" for i in range(1, 7)]


def run(mode, v, road_class, seed):
    res = simulate_fmu(
        fmu_path(),
        start_values={"mode": mode, "road_source": 3, "road_generator": 2, "v": v, "road_class": road_class,
                      "seed": seed},
        step_size=1e-3,
        output_interval=1e-3,
        stop_time=2.2 * PERIOD,
        output=OUTPUTS,
        validate=False,
        set_stop_time=False,
    )
    return res


@pytest.mark.parametrize("v,road_class,seed", [(20.0, 3, 7), (5.0, 2, 11)])
def test_time_domain_equals_spectral_playback(v, road_class, seed):
    td, sp = run(1, v, road_class, seed), run(2, v, road_class, seed)
    assert np.array_equal(td["time"], sp["time"])
    half = td["time"] >= 1.1 * PERIOD
    assert half.sum() > 50000
    for name in OUTPUTS:
        a, b = td[name][half], sp[name][half]
        rms = np.sqrt(np.mean(b ** 2))
        assert rms > 0, name
        nrms = np.sqrt(np.mean((a - b) ** 2)) / rms
        print(f"v={v} class={road_class} {name}: normalized RMS difference {nrms:.2e}")
        assert nrms < 0.01, (name, nrms)


def test_different_seeds_give_different_roads():
    a, b = run(2, 20.0, 3, 7), run(2, 20.0, 3, 8)
    corr = np.corrcoef(a["F"], b["F"])[0, 1]
    assert abs(corr) < 0.2, corr
