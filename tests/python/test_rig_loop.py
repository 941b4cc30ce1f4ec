"""Variant 2 of the paper's Fig. 1 end to end: the drive of the virtual 6-poster rig (`kingpin
rig`) iterated until it reproduces a kingpin-force target, with the commands a test engineer
runs against a real rig (`kingpin noise`, `kingpin frf`, `kingpin iterate`).

- Linear: the target is the F(t) of `kingpin realize --road C --speed 20` over 120 s; the rig
  (15 Hz, zeta 0.7 posters, one drive channel with the axle delays) is identified from 300 s of
  noise; the RMS error must fall below 5 % of the target's RMS within 6 iterations, with the
  damage ratio (k = 5) within 0.95-1.05.
- Nonlinear: road D at 25 m/s with tire lift-off on the rig, within 10 iterations. The target is
  the F(t) of the vehicle that lifts its tires on that road (`kingpin simulate --tire-liftoff`),
  as a road test of that truck would measure it: the linear realization there has tire forces
  below zero a few per cent of the time (a tire pulling its axle down), and while a tire is off
  its poster no drive acts on that axle, so no rig with lift-off can reproduce it (measured: the
  error stalls near 11 %; docs/rig.md).

The error and the damage ratio are compared from t = 2 s (`--settle 2`): the rig starts at rest
and the vehicle settles in its first second. The figures iterate prints are checked against
numpy (the RMS error) and the pip `rainflow` package (the damage ratio) on the files themselves,
read by the pip `rpc3-file` package, not by the library."""
import csv
import subprocess
import warnings

import numpy as np
import pytest
import rainflow
import rpc3
import rpc3.rpc3

from fmu_support import ROOT

rpc3.rpc3.progressbar = False
KINGPIN = ROOT / "target" / "release" / "kingpin"
SETTLE = 2.0


def ok(*args):
    assert KINGPIN.exists(), f"{KINGPIN} is missing: cargo build --release --bins"
    r = subprocess.run([str(KINGPIN), *map(str, args)], capture_output=True, text=True, check=False)
    assert r.returncode == 0, f"kingpin {' '.join(map(str, args))}: {r.stderr}"
    return r.stdout + r.stderr


def channel(path, name):
    """One channel of an RPC III file (rpc3-file) or a CSV with a header (numpy)."""
    if str(path).endswith(".csv"):
        with open(path) as f:
            names = next(csv.reader(f))
        return np.loadtxt(path, delimiter=",", skiprows=1, usecols=names.index(name))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        channels, _ = rpc3.read(str(path))
    return np.asarray(next(c for c in channels if c.name == name).data, dtype=float)


def damage(x, k=5.0):
    return sum(n * r**k for r, n in rainflow.count_cycles(x))


def independent_measures(target, response, dt):
    """rms(r - t)/std(t) and the rainflow damage ratio from t = SETTLE on."""
    j = int(round(SETTLE / dt))
    t, r = target[j:], response[j:]
    return np.sqrt(np.mean((r - t) ** 2)) / np.std(t), damage(r) / damage(t)


def history(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def loop(tmp, target, speed, iterations, rig_flags=(), plot=None):
    """noise -> rig -> frf -> iterate x iterations on the rig; returns the history rows."""
    noise, noise_r, frf, h = tmp / "noise.drv", tmp / "noise_r.rsp", tmp / "rig.frf", tmp / "h.csv"
    ok("noise", "--band", "0.3,40", "--rms", "0.004", "--duration", "300", "--channels", "1", "-o", noise)
    ok("rig", "--drive", noise, "--speed", speed, *rig_flags, "--rpc-float", "-o", noise_r)
    ok("frf", "--drive", noise, "--response", noise_r, "--response-channels", "F",
       "--segment-points", "16384", "-o", frf)
    ok("iterate", "--frf", frf, "--target", target, "--history", h, "--rpc-float", "-o", tmp / "d1.drv")
    for k in range(1, iterations + 1):
        d, r = tmp / f"d{k}.drv", tmp / f"r{k}.rsp"
        ok("rig", "--drive", d, "--speed", speed, *rig_flags, "--rpc-float", "-o", r)
        extra = ("--plot", plot) if plot is not None and k == iterations else ()
        out = ok("iterate", "--frf", frf, "--target", target, "--drive", d, "--response", r,
                 "--settle", SETTLE, "--history", h, "--rpc-float", *extra, "-o", tmp / f"d{k + 1}.drv")
        assert f"iteration {k}: " in out and "compared from t = 2 s" in out, out
    rows = history(h)
    assert [int(x["iteration"]) for x in rows] == list(range(iterations + 1))
    return rows


def check_converged(tmp, rows, target, iterations, dt):
    errors = [float(x["rms_error:F"]) for x in rows[1:]]
    ratios = [float(x["damage_ratio:F"]) for x in rows[1:]]
    first = next((k for k, e in enumerate(errors, 1) if e < 0.05), None)
    assert first is not None and first <= iterations, errors
    # From the first iteration under 5 % on, the error stays under it and the damage is kept.
    assert all(e < 0.05 for e in errors[first - 1:]), errors
    assert all(0.95 <= q <= 1.05 for q in ratios[first - 1:]), ratios
    # The last iteration's figures, computed here from the files.
    r = channel(tmp / f"r{iterations}.rsp", "F")
    err, q = independent_measures(target, r, dt)
    assert abs(err - errors[-1]) < 1e-6 * max(err, 1e-3), (err, errors[-1])
    assert abs(q - ratios[-1]) < 1e-6, (q, ratios[-1])
    return errors, ratios


def test_linear_rig_reproduces_the_road_c_target_within_six_iterations(tmp_path):
    target = tmp_path / "target.rsp"
    ok("realize", "--road", "C", "--speed", "20", "--seed", "7", "--duration", "120",
       "--rpc-float", "-o", target)
    plots = tmp_path / "plots"
    rows = loop(tmp_path, target, 20, 6, plot=plots)
    errors, ratios = check_converged(tmp_path, rows, channel(target, "F"), 6, 0.001)
    # The loop converges: each iteration better than the one before.
    assert all(b < a for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] < 0.02, errors
    for name in ("iterate_error", "iterate_response", "iterate_frf", "iterate_coherence"):
        for ext in ("png", "svg"):
            f = plots / f"{name}.{ext}"
            assert f.exists() and f.stat().st_size > 1000, f
    assert not list(plots.glob("*.partial"))


def test_nonlinear_rig_with_liftoff_on_road_d_within_ten_iterations(tmp_path):
    target = tmp_path / "target.csv"
    ok("simulate", "--road", "D", "--speed", "25", "--seed", "7", "--duration", "120",
       "--tire-liftoff", "-o", target)
    rows = loop(tmp_path, target, 25, 10, rig_flags=("--tire-liftoff",))
    check_converged(tmp_path, rows, channel(target, "F"), 10, 0.001)
    # The rig really was nonlinear on the last drive: some tire lost contact (N_i = 0), as the
    # target's truck did.
    r = tmp_path / "r10.rsp"
    lifted = max(np.mean(channel(r, f"N_{i}") <= 0.0) for i in range(1, 7))
    target_lifted = max(np.mean(channel(target, f"N_{i}") <= 0.0) for i in range(1, 7))
    assert target_lifted > 0.005 and lifted > 0.005, (target_lifted, lifted)


def test_the_measures_can_fail(tmp_path):
    """The independent check tells a poor response from a good one."""
    t = np.sin(2 * np.pi * np.arange(20000) / 100)  # whole periods after the settling time
    err, q = independent_measures(t, t, 0.001)
    assert err == 0.0 and q == 1.0
    err, q = independent_measures(t, 0.9 * t, 0.001)
    assert abs(err - 0.1) < 1e-12 and abs(q - 0.9**5) < 1e-9
