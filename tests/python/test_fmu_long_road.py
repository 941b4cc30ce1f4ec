"""The streaming road: the FMU's internal road (road_source 3) in mode 1 never repeats, and its result does
not depend on the master's communication step.

The reference values come from outside the FMU: the road PSD is written out here from the
paper's formulas (eqs. 63-66) and integrated with scipy; sigma_F and Davenport's expected maximum
come from the CLI (`kingpin analyze`, `kingpin extremes`); the PSD estimate is scipy's Welch."""
import ctypes
import functools
import math

import numpy as np
import pytest
from scipy import integrate, signal

from fmu_support import Log, cargo_bin, csv_rows, initialized, instance, vr

V = 20.0
ROAD_CLASS = 3  # C
SEED = 7
OLD_PERIOD = 1025 / 20.0  # the periodic generator's 1/df: 51.25 s
# Streaming blocks: 2^16 samples at 12 per period of f_top = min(f_max, v/L_min) = 20 Hz.
BLOCK = 2 ** 16 / (12 * 20.0)


def S_df(omega, v=V, S_d0=16e-6, w=2.0, L_min=0.1, L_max=100.0, l_op=0.125):
    """One-sided road PSD seen by the tire at speed v [m^2 s/rad], eqs. (63)-(66)."""
    Omega = omega / v
    if Omega < 2 * math.pi / L_max or Omega > 2 * math.pi / L_min:
        return 0.0
    x = Omega * l_op
    footprint = (math.sin(x) / x) ** 2
    return footprint * S_d0 * (1.0 / Omega) ** w / v


def band_power(f_lo, f_hi):
    """Integral of the road PSD over [f_lo, f_hi] Hz (m^2)."""
    a, b = 2 * math.pi * max(f_lo, V / 100.0), 2 * math.pi * min(f_hi, 20.0)
    if b <= a:
        return 0.0
    return integrate.quad(S_df, a, b, limit=200, epsrel=1e-10)[0]


class Fast:
    """fmi2DoStep + fmi2GetReal through the FMU's own C functions, with ctypes arrays made once
    (fmpy's wrappers build them per call, which would dominate an hour at 1 ms)."""

    def __init__(self, fmu, names):
        self.fmu = fmu
        self.n = len(names)
        self.vrs = (ctypes.c_uint * self.n)(*[vr(n) for n in names])
        self.values = (ctypes.c_double * self.n)()
        self.do_step = fmu.dll.fmi2DoStep
        self.do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        self.get_real = fmu.dll.fmi2GetReal
        self.get_real.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]

    def run(self, t0, steps):
        """`steps` as a sequence of step sizes; returns (times, outputs[len(steps), n])."""
        c = self.fmu.component
        out = np.empty((len(steps), self.n))
        times = np.empty(len(steps))
        t = t0
        for i, h in enumerate(steps):
            status = self.do_step(c, t, h, 1)
            assert status in (0, 1), f"fmi2DoStep at t = {t} returned {status}: {self.fmu.log.messages[-3:]}"
            t += h
            assert self.get_real(c, self.vrs, self.n, self.values) == 0
            out[i] = self.values
            times[i] = t
        return times, out


def run(names, steps, integers=None, reals=None):
    integers = {"road_class": ROAD_CLASS, "seed": SEED, **(integers or {})}
    fmu = initialized(road_source=3, reals={"v": V, **(reals or {})}, integers=integers)
    t, y = Fast(fmu, names).run(0.0, steps)
    fmu.terminate()
    fmu.freeInstance()
    return t, y


@functools.lru_cache(maxsize=None)
def hour():
    """One hour of mode 1 at h = 1 ms, road C at 20 m/s: (t, road_1, F, sigma_F of the FMU)."""
    t, y = run(["road_1", "F", "sigma_F"], np.full(3_600_000, 1e-3))
    return t, y[:, 0], y[:, 1], y[-1, 2]


@functools.lru_cache(maxsize=None)
def cli_row(command, duration=None):
    args = [command, "--road", "C", "--speeds", "20", "--csv"]
    if duration is not None:
        args += ["--duration", repr(duration)]
    (row,) = csv_rows(cargo_bin("kingpin", *args))
    return row


def test_hour_long_road_has_the_spectral_sigma():
    t, road, F, _ = hour()
    want = math.sqrt(band_power(0.0, 20.0))
    got = road.std()
    print(f"sigma road_1: {got:.6e} m over 1 h, spectral {want:.6e} m ({got / want - 1:+.3%})")
    assert abs(got / want - 1) < 0.01


def test_hour_long_road_psd_matches_S_df_in_every_octave():
    t, road, F, _ = hour()
    # Segments of 2^18 samples (262 s: 0.004 Hz bins) resolve the band's lower edge at 0.2 Hz.
    f, P = signal.welch(road, fs=1000.0, window="hann", nperseg=2 ** 18, noverlap=2 ** 17)
    edges = [0.2 * 2 ** k for k in range(7)] + [20.0]  # 0.2 .. 12.8, 20 Hz
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = (f >= lo) & (f < hi)
        est = np.sum(P[inside]) * (f[1] - f[0])
        want = band_power(lo, hi)
        print(f"octave {lo:6.2f}-{hi:6.2f} Hz: Welch {est:.4e} m^2, S_df {want:.4e} m^2 ({est / want - 1:+.2%})")
        assert abs(est / want - 1) < 0.10, (lo, hi)


def pooled_correlation(x, lag_s, window_s=50.0, fs=1000.0):
    """Normalized cross-correlation between every 50 s window and the window lag_s later,
    pooled over the run: sum(x_w * x_w+lag) / sqrt(sum(x_w^2) * sum(x_w+lag^2))."""
    x = x - x.mean()
    n_w, lag = int(window_s * fs), int(round(lag_s * fs))
    a, b = [], []
    start = 0
    while start + lag + n_w <= len(x):
        a.append(x[start:start + n_w])
        b.append(x[start + lag:start + lag + n_w])
        start += n_w
    a, b = np.concatenate(a), np.concatenate(b)
    return float(np.dot(a, b) / math.sqrt(np.dot(a, a) * np.dot(b, b)))


def test_hour_long_road_does_not_repeat_at_the_old_period_or_the_block_length():
    t, road, F, _ = hour()
    for name, x in [("road_1", road), ("F", F)]:
        for lag in [OLD_PERIOD, BLOCK]:
            rho = pooled_correlation(x, lag)
            print(f"{name}: correlation at lag {lag:.2f} s = {rho:+.4f}")
            assert abs(rho) < 0.05, (name, lag, rho)


def test_the_correlation_sees_a_repeating_road():
    """Negative control: the periodic generator (road_generator 2, no stopTime: 1/df = 51.25 s)
    repeats, and the same statistic says so."""
    fmu = instance()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr(n) for n in ["road_source", "road_class", "seed", "road_generator"]], [3, ROAD_CLASS, SEED, 2])
    fmu.setReal([vr("v")], [V])
    fmu.exitInitializationMode()
    _, y = Fast(fmu, ["road_1", "F"]).run(0.0, np.full(160_000, 1e-3))
    warnings = [m for s, c, m in fmu.log.messages if s == 1]
    fmu.freeInstance()
    for k in range(2):
        rho = pooled_correlation(y[:, k], OLD_PERIOD)
        assert rho > 0.99, rho
    assert len(warnings) == 1 and "repeat" in warnings[0], warnings


def test_hour_long_force_has_the_spectral_sigma():
    t, road, F, sigma_fmu = hour()
    sigma_cli = float(cli_row("analyze")["sigma_F"])
    assert abs(sigma_fmu / sigma_cli - 1) < 1e-9
    late = t > 10.0  # the start from rest on the road decays within a few seconds
    got = F[late].std()
    print(f"std(F) over the hour: {got:.1f} N, sigma_F {sigma_cli:.1f} N ({got / sigma_cli - 1:+.2%})")
    assert abs(got / sigma_cli - 1) < 0.02


def test_one_minute_maxima_agree_with_davenport():
    t, road, F, _ = hour()
    row = cli_row("extremes", 60.0)
    expected, sigma, nu0 = float(row["expected_max_F"]), float(row["sigma_F"]), float(row["nu_0"])
    maxima = F.reshape(60, 60_000).max(axis=1)
    # Davenport: the standard deviation of the largest value over T is
    # sigma * pi / sqrt(6) / sqrt(2 ln(nu_0 T)); the mean of 60 has 1/sqrt(60) of it.
    se = sigma * math.pi / math.sqrt(6) / math.sqrt(2 * math.log(nu0 * 60.0)) / math.sqrt(60)
    print(f"mean of 60 one-minute maxima {maxima.mean():.0f} N, Davenport {expected:.0f} N, "
          f"standard error {se:.0f} N ({(maxima.mean() - expected) / se:+.2f} SE)")
    assert abs(maxima.mean() - expected) < 3 * se


@functools.lru_cache(maxsize=None)
def sigma_F():
    return float(cli_row("analyze")["sigma_F"])


def quantized_random_steps(total, lo, hi, quantum, seed):
    """Step sizes drawn uniformly from the multiples of `quantum` in [lo, hi], summing to total."""
    rng = np.random.default_rng(seed)
    k = rng.integers(round(lo / quantum), round(hi / quantum) + 1, size=int(2 * total / lo))
    steps = k * quantum
    n = np.searchsorted(np.cumsum(steps), total - 1e-9) + 1
    steps = steps[:n]
    steps[-1] -= steps.sum() - total
    return steps


@functools.lru_cache(maxsize=None)
def reference_run():
    """20 s at h = 0.25 ms: F, z_T and road_1 at every multiple of 0.25 ms."""
    t, y = run(["F", "z_T", "road_1"], np.full(80_000, 0.25e-3))
    return t, y


def at_reference_times(t, y):
    """The reference's values at the times t (all on its 0.25 ms grid)."""
    t_ref, y_ref = reference_run()
    idx = np.rint(t / 0.25e-3).astype(int) - 1
    assert np.allclose(t_ref[idx], t, rtol=0, atol=1e-9)
    return y_ref[idx]


@pytest.mark.parametrize("h", [0.5e-3, 1e-3, 2e-3, 5e-3, 10e-3, 20e-3, 50e-3, 0.1])
def test_force_does_not_depend_on_the_communication_step(h):
    n = int(round(20.0 / h))
    t, y = run(["F", "z_T", "road_1"], np.full(n, h))
    ref = at_reference_times(t, y)
    dev = np.abs(y[:, 0] - ref[:, 0]).max() / sigma_F()
    print(f"h = {h * 1e3:g} ms: max |F - F(h = 0.25 ms)| = {dev:.3%} of sigma_F over {n} points")
    assert dev < 0.005
    # The road at the communication points is the generator's own: the same up to the
    # rounding of the master's accumulated time (t += h).
    assert np.abs(y[:, 2] - ref[:, 2]).max() < 1e-9 * np.abs(ref[:, 2]).max()
    assert np.abs(y[:, 1] - ref[:, 1]).max() < 0.005 * np.abs(ref[:, 1]).max()


def test_random_step_sequence_gives_the_same_force():
    steps = quantized_random_steps(20.0, 0.5e-3, 2e-3, 0.25e-3, seed=14)
    t, y = run(["F", "z_T", "road_1"], steps)
    ref = at_reference_times(t, y)
    dev = np.abs(y[:, 0] - ref[:, 0]).max() / sigma_F()
    print(f"random h in [0.5, 2] ms ({len(steps)} steps): max |F - F(h = 0.25 ms)| = {dev:.3%} of sigma_F")
    assert dev < 0.005


def test_same_seed_same_road_in_two_instances_and_across_state_round_trips():
    """Bit for bit: two instances of one seed; and an instance restored from a serialized FMU
    state continues exactly like the one that was saved, when the state is taken just before
    and just after the first block refill (hop T_b/2 = 136.5 s, refilled 9 grid steps early)
    and in the middle of a block."""
    h = 0.01
    names = ["road_1", "road_6", "F", "z_T"]
    a = initialized(road_source=3, reals={"v": V}, integers={"road_class": ROAD_CLASS, "seed": SEED})
    b = initialized(road_source=3, reals={"v": V}, integers={"road_class": ROAD_CLASS, "seed": SEED})
    fa, fb = Fast(a, names), Fast(b, names)
    t = 0.0
    saved = {}
    for save_at in [136.49, 136.50, 200.0]:
        n = int(round((save_at - t) / h))
        ta, ya = fa.run(t, np.full(n, h))
        _, yb = fb.run(t, np.full(n, h))
        assert np.array_equal(ya, yb)
        t = ta[-1]
        saved[save_at] = (t, a.serializeFMUstate(a.getFMUstate()))
    mid_state, t_mid = a.getFMUstate(), t
    ta, ya = fa.run(t, np.full(5000, h))  # the original goes on to 250 s
    # The same instance set back to its own state (no serialization) repeats itself exactly.
    a.setFMUstate(mid_state)
    _, again = fa.run(t_mid, np.full(5000, h))
    assert np.array_equal(again, ya)
    a.freeFMUstate(mid_state)
    for save_at, (t0, blob) in saved.items():
        c = initialized(road_source=3, reals={"v": V}, integers={"road_class": ROAD_CLASS, "seed": SEED})
        c.setFMUstate(c.deSerializeFMUstate(blob))
        _, yc = Fast(c, names).run(t0, np.full(int(round((ta[-1] - t0) / h)), h))
        assert np.array_equal(yc[-5000:], ya), f"state saved at t = {save_at} s"
        c.freeInstance()
    other = initialized(road_source=3, reals={"v": V}, integers={"road_class": ROAD_CLASS, "seed": SEED + 1})
    _, yo = Fast(other, names).run(0.0, np.full(100, h))
    assert not np.array_equal(yo, ya[:100])
    for f in (a, b, other):
        f.freeInstance()


def spectral_instance(stop_time, log=None):
    fmu = instance(log=log)
    fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
    fmu.enterInitializationMode()
    fmu.setInteger([vr(n) for n in ["road_source", "mode", "road_class", "seed"]], [3, 2, ROAD_CLASS, SEED])
    fmu.setReal([vr("v")], [V])
    return fmu


def test_mode_2_takes_its_period_from_stop_time_and_warns_at_a_wrap():
    # stopTime = 120 s > 1/df: df = 1/120 Hz, so the playback does not repeat within the run.
    fmu = spectral_instance(120.0)
    fmu.exitInitializationMode()
    _, y = Fast(fmu, ["F", "road_1"]).run(0.0, np.full(120_000, 1e-3))
    assert not [m for s, c, m in fmu.log.messages if s == 1]
    assert abs(pooled_correlation(y[:, 1], OLD_PERIOD)) < 0.2
    fmu.freeInstance()
    # Without stopTime it keeps 1/df = 51.25 s, repeats, and says so once, when it wraps.
    fmu = spectral_instance(None)
    fmu.exitInitializationMode()
    fast = Fast(fmu, ["F"])
    fast.run(0.0, np.full(51_000, 1e-3))
    assert not fmu.log.messages
    fast.run(51.0, np.full(1_000, 1e-3))
    warnings = [m for s, c, m in fmu.log.messages if s == 1]
    assert len(warnings) == 1 and "51.25" in warnings[0] and "repeat" in warnings[0], fmu.log.messages
    fast.run(52.0, np.full(60_000, 1e-3))
    assert len(fmu.log.messages) == 1
    fmu.freeInstance()


def test_mode_2_refuses_a_stop_time_whose_playback_would_not_fit_in_memory():
    log = Log()
    fmu = spectral_instance(10 * 3600.0, log=log)
    with pytest.raises(Exception):
        fmu.exitInitializationMode()
    (msg,) = log.errors()
    assert "stopTime" in msg and "mode = 1" in msg and "MB" in msg, msg
    fmu.freeInstance()
