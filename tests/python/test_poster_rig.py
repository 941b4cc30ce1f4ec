"""`kingpin rig`, the virtual 6-poster rig, against independent references.

- The posters: their actual displacement (the response's zeta_k) against scipy.signal.lsim of
  the continuous second-order system (first-order hold, as the rig's command), and against the
  analytic frequency response w0^2/(w0^2 - w^2 + 2i zeta w0 w) of steady sines.
- Stiff/ideal posters: the rig's F on the drive file of `kingpin drive` equals drive's F (the
  core's other path, itself equal to the FMU with six inputs: test_drive_fmu.py).
- One channel with --speed equals six channels given its delayed copies (theta_k from the
  vehicle's lengths, eqs. 26-30, computed here).
- The linear rig superposes and scales; with tire lift-off and a large drive it does not.
- Bad inputs: one line on stderr naming the file, channel or flag, exit 2, nothing written.
"""
import math
import tomllib

import numpy as np
import pytest
from scipy import signal

from fmu_support import kingpin_cli as run, random_walk_profile

DT = 1e-3


def write_csv(path, t, columns):
    """A time history: t and the named columns, numbers in their shortest round-trip form."""
    names = list(columns)
    with open(path, "w") as f:
        f.write(",".join(["t"] + names) + "\n")
        for j in range(len(t)):
            f.write(",".join(repr(float(x)) for x in [t[j]] + [columns[n][j] for n in names]) + "\n")


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def rig(tmp_path, drive, *flags, name="r.csv"):
    out = tmp_path / name
    run("rig", "--drive", drive, "-o", out, *flags)
    return read_csv(out)


def smooth_noise(rng, n, channels, f_cut=12.0, amp=0.01):
    """Band-limited random commands (a Butterworth low-pass of white noise), starting at 0."""
    b, a = signal.butter(4, f_cut * 2 * DT)
    x = signal.lfilter(b, a, rng.normal(0, 1, (channels, n)), axis=1)
    x -= x[:, :1]
    return amp * x / np.std(x)


def six(x):
    return {f"zeta_{k + 1}": x[k] for k in range(6)}


@pytest.fixture(scope="module")
def profile_drive(tmp_path_factory):
    """`kingpin drive` of a synthesized profile (a random walk, class-C-like) at 20 m/s."""
    d = tmp_path_factory.mktemp("rig")
    prof = random_walk_profile(d / "p.csv", 4000)
    out = d / "drive.csv"
    run("drive", "--profile", prof, "--speed", "20", "-o", out)
    return d, out, read_csv(out)


@pytest.mark.parametrize("f0,zeta", [(15.0, 0.7), (6.0, 0.2), (40.0, 1.0), (9.0, 2.5)])
def test_posters_equal_lsim_of_the_second_order_system(tmp_path, f0, zeta):
    n = 3000
    t = np.arange(n) * DT
    rng = np.random.default_rng(3)
    u = smooth_noise(rng, n, 6, f_cut=30.0)
    u[5] = np.where(t >= 0.3, 0.01, 0.0)  # a step (a ramp over one sample)
    drive = tmp_path / "d.csv"
    write_csv(drive, t, six(u))
    r = rig(tmp_path, drive, "--actuator", f"{f0!r},{zeta!r}")
    w0 = 2 * math.pi * f0
    sys = signal.lti([w0 * w0], [1.0, 2 * zeta * w0, w0 * w0])
    for k in range(6):
        _, y, _ = signal.lsim(sys, u[k], t)  # interp=True: linear between samples
        err = np.max(np.abs(r[f"zeta_{k + 1}"] - y)) / np.max(np.abs(u[k]))
        assert err < 1e-9, f"poster {k + 1}: max |y - lsim| / max |u| = {err:.2e}"


def test_posters_frequency_response_is_the_second_order_one(tmp_path):
    f0, zeta = 15.0, 0.7
    freqs = [1.0, 5.0, 10.0, 15.0, 22.0, 35.0]
    n = 6000
    t = np.arange(n) * DT
    u = np.array([1e-3 * np.sin(2 * math.pi * f * t) for f in freqs])
    drive = tmp_path / "d.csv"
    write_csv(drive, t, six(u))
    r = rig(tmp_path, drive, "--actuator", f"{f0},{zeta}")
    w0 = 2 * math.pi * f0
    tail = t >= 2.0  # the start transient has decayed (e^{-zeta w0 2 s} ~ 1e-57)
    for k, f in enumerate(freqs):
        w = 2 * math.pi * f
        # Least squares of y = a sin + b cos over the tail.
        y = r[f"zeta_{k + 1}"][tail]
        m = np.column_stack([np.sin(w * t[tail]), np.cos(w * t[tail])])
        (a, b), *_ = np.linalg.lstsq(m, y, rcond=None)
        h = complex(a, b) / 1e-3
        want = w0 * w0 / complex(w0 * w0 - w * w, 2 * zeta * w0 * w)
        # The command is the sine's chords (linear between samples): their fundamental is the
        # sine times sinc^2(f dt) with no delay (1 - (pi f dt)^2/3: 4e-3 at 35 Hz); the
        # chords' images near 1/dt alias onto f at ~1e-6 of it.
        chord = np.sinc(f * DT) ** 2
        assert abs(abs(h) / (abs(want) * chord) - 1) < 1e-5, f"{f} Hz: gain {abs(h)} vs {abs(want) * chord}"
        assert abs(np.angle(h) - np.angle(want)) < 2e-5, f"{f} Hz: phase {np.angle(h)} vs {np.angle(want)}"


def test_ideal_and_stiff_posters_give_the_drive_force(tmp_path, profile_drive):
    _, drive_file, d = profile_drive
    F = d["F"]
    scale = np.max(np.abs(F))
    assert scale > 100.0 and len(F) > 5000
    ideal = rig(tmp_path, drive_file, "--actuator", "ideal", name="ideal.csv")
    assert np.array_equal(ideal["t"], d["t"])
    err = np.max(np.abs(ideal["F"] - F)) / scale
    assert err < 1e-9, f"ideal posters: max |F_rig - F_drive| / max |F| = {err:.2e}"
    for k in range(6):
        assert np.max(np.abs(ideal[f"zeta_{k + 1}"] - d[f"zeta_{k + 1}"])) < 1e-12
    # f0 = 1000 Hz: the posters lag the command by about 2 zeta / w0 = 0.22 ms, so F differs
    # by at most that lag times max |dF/dt| (a factor 2 of margin).
    stiff = rig(tmp_path, drive_file, "--actuator", "1000,0.7", name="stiff.csv")
    lag = 2 * 0.7 / (2 * math.pi * 1000)
    bound = 2 * lag * np.max(np.abs(np.diff(F))) / DT
    err_stiff = np.max(np.abs(stiff["F"] - F))
    assert err_stiff < bound, f"f0 = 1000 Hz: {err_stiff:.3e} N against the lag bound {bound:.3e} N"
    assert err_stiff < 0.03 * scale
    # The default 15 Hz posters are a real filter: F differs far more.
    soft = rig(tmp_path, drive_file, name="soft.csv")
    assert np.max(np.abs(soft["F"] - F)) > 10 * err_stiff


def vehicle_delays(v):
    """theta_1..theta_6 of eqs. (26)-(30) from the lengths of the default vehicle file."""
    L = tomllib.loads(run("params").stdout)
    L_12 = L["L_1S"] + L["L_S2"]
    d4 = L["L_1S"] + L["L_SB"] + L["L_B4"]
    a = [0.0, L_12, L_12 + L["L_23"], d4, d4 + L["L_4T"] + L["L_T5"], d4 + L["L_4T"] + L["L_T5"] + L["L_56"]]
    return [x / v for x in a]


def test_one_channel_with_delays_equals_six_delayed_copies(tmp_path):
    v = 25.0
    front_file = tmp_path / "front.csv"
    run("realize", "--road", "C", "--speed", v, "--duration", "8", "-o", front_file)
    front = read_csv(front_file)
    t, z1 = front["t"], front["zeta_1"]
    theta = vehicle_delays(v)
    copies = {f"zeta_{k + 1}": np.interp(t - theta[k], t, z1, left=z1[0]) for k in range(6)}
    six_file = tmp_path / "six.csv"
    write_csv(six_file, t, copies)
    for actuator in ["15,0.7", "ideal"]:
        one = rig(tmp_path, front_file, "--speed", v, "--actuator", actuator, name="one.csv")
        many = rig(tmp_path, six_file, "--actuator", actuator, name="six_r.csv")
        scale = np.max(np.abs(many["F"]))
        # Ideal posters at dt = 1 ms: the vehicle follows the road in 1 ms chords between the
        # drive's samples, which are the copies: the same F to rounding. The 15 Hz posters
        # follow the delayed interpolant between the samples, the copies' own chords differ
        # from it by O(dt^2) of the road's curvature (measured: 1.2e-5).
        tol = 1e-9 if actuator == "ideal" else 1e-4
        err = np.max(np.abs(one["F"] - many["F"])) / scale
        assert err < tol, f"{actuator}: max |F_one - F_six| / max |F| = {err:.2e}"
        for k in range(6):
            # The posters' command is exactly the delayed chord at the samples.
            if actuator == "ideal":
                assert np.max(np.abs(one[f"zeta_{k + 1}"] - copies[f"zeta_{k + 1}"])) < 1e-12
    # Without the delays (six equal channels) F is another force altogether.
    same_file = tmp_path / "same.csv"
    write_csv(same_file, t, {f"zeta_{k + 1}": z1 for k in range(6)})
    same = rig(tmp_path, same_file, name="same_r.csv")
    assert np.max(np.abs(same["F"] - many["F"])) > 0.2 * scale


def test_linear_rig_superposes_and_scales(tmp_path):
    n = 4000
    t = np.arange(n) * DT
    rng = np.random.default_rng(11)
    a, b = smooth_noise(rng, n, 6), smooth_noise(rng, n, 6, f_cut=5.0)
    a += 0.003  # a start away from 0: the static equilibrium is linear in it too
    out = {}
    for name, x in [("a", a), ("b", b), ("ab", a + b), ("3a", 3 * a)]:
        f = tmp_path / f"{name}.csv"
        write_csv(f, t, six(x))
        out[name] = rig(tmp_path, f, name=f"r_{name}.csv")
    scale = np.max(np.abs(out["ab"]["F"]))
    assert scale > 100.0
    assert np.max(np.abs(out["ab"]["F"] - out["a"]["F"] - out["b"]["F"])) < 1e-9 * scale
    assert np.max(np.abs(out["3a"]["F"] - 3 * out["a"]["F"])) < 1e-9 * scale
    # The tire forces about their static loads (F_total - F = F_stat, N_i - N0_i linear).
    zero = tmp_path / "zero.csv"
    write_csv(zero, t[:2], six(np.zeros((6, 2))))
    N0 = rig(tmp_path, zero, name="r_zero.csv")
    for k in range(1, 7):
        dn = {s: out[s][f"N_{k}"] - N0[f"N_{k}"][0] for s in out}
        sc = np.max(np.abs(dn["ab"]))
        assert np.max(np.abs(dn["ab"] - dn["a"] - dn["b"])) < 1e-9 * sc
        assert np.max(np.abs(dn["3a"] - 3 * dn["a"])) < 1e-9 * sc


def test_tire_liftoff_makes_a_large_drive_nonlinear(tmp_path):
    """Road D at 25 m/s (realize, six exactly delayed channels) at twice its amplitude: the
    tires lift off, and F is no longer twice F of the drive at its own amplitude."""
    d_file = tmp_path / "d.rsp"
    run("realize", "--road", "D", "--speed", "25", "--duration", "10", "--rpc-float", "-o", d_file)
    base = rig(tmp_path, d_file, "--actuator", "ideal", name="base.csv")
    t = base["t"]
    # The drive's channels as the ideal posters applied them (exactly its samples).
    z = np.array([base[f"zeta_{k + 1}"] for k in range(6)])
    results = {}
    for gain in [0.05, 0.1, 2.0, 4.0]:
        f = tmp_path / f"g{gain}.csv"
        write_csv(f, t, six(gain * z))
        results[gain] = {
            "lin": rig(tmp_path, f, name=f"lin{gain}.csv"),
            "nl": rig(tmp_path, f, "--tire-liftoff", name=f"nl{gain}.csv"),
        }
    # Small drives never lift a tire: the nonlinear rig is the linear one.
    for gain in [0.05, 0.1]:
        lin, nl = results[gain]["lin"], results[gain]["nl"]
        assert all(np.min(nl[f"N_{k}"]) > 0 for k in range(1, 7))
        assert np.max(np.abs(nl["F"] - lin["F"])) < 1e-9 * np.max(np.abs(lin["F"]))
    # The linear rig scales at every amplitude.
    lin2, lin4 = results[2.0]["lin"]["F"], results[4.0]["lin"]["F"]
    assert np.max(np.abs(lin4 - 2 * lin2)) < 1e-9 * np.max(np.abs(lin4))
    # Large drives: tires off the ground (N_i = 0) for a share of the time, and F is not linear.
    nl2, nl4 = results[2.0]["nl"], results[4.0]["nl"]
    lifted = np.mean([np.mean(nl4[f"N_{k}"] <= 0.0) for k in range(1, 7)])
    assert lifted > 0.01, f"lifted share {lifted:.4f}"
    assert all(np.min(nl4[f"N_{k}"]) >= 0.0 for k in range(1, 7))
    # The linear model's tire forces go negative there (what lift-off replaces).
    assert min(np.min(results[4.0]["lin"][f"N_{k}"]) for k in range(1, 7)) < 0.0
    dev = np.sqrt(np.mean((nl4["F"] - 2 * nl2["F"]) ** 2)) / np.sqrt(np.mean(nl4["F"] ** 2))
    assert dev > 0.05, f"F(4 x) vs 2 F(2 x): relative RMS {dev:.4f}"
    # The vehicle file's [nonlinear] table is the same switch.
    veh = tmp_path / "liftoff.toml"
    veh.write_text('base = "corrected"\n[nonlinear]\ntire_liftoff = true\n')
    by_file = rig(tmp_path, tmp_path / "g4.0.csv", "--vehicle", veh, name="nl_file.csv")
    assert np.array_equal(by_file["F"], nl4["F"])
    dev_lin = np.sqrt(np.mean((nl4["F"] - results[4.0]["lin"]["F"]) ** 2)) / np.sqrt(np.mean(nl4["F"] ** 2))
    assert dev_lin > 0.05, f"nonlinear vs linear: relative RMS {dev_lin:.4f}"


def test_rpc3_in_and_out(tmp_path, profile_drive):
    """The drive as RPC III FLOATING_POINT gives what its CSV gives (to f32), and the response
    can be RPC III."""
    _, drive_file, d = profile_drive
    # The drive's six channels through the CLI's RPC III writer: realize is not needed, the
    # response of one rig run is a six-channel time history (zeta_1..zeta_6 as applied).
    ideal = tmp_path / "ideal.rsp"
    run("rig", "--drive", drive_file, "--actuator", "ideal", "--rpc-float", "-o", ideal)
    r_rsp = rig(tmp_path, ideal, name="from_rsp.csv")
    r_csv = rig(tmp_path, drive_file, name="from_csv.csv")
    scale = np.max(np.abs(r_csv["F"]))
    assert np.max(np.abs(r_rsp["F"] - r_csv["F"])) < 1e-5 * scale  # f32 of the drive
    out = tmp_path / "resp.drv"
    r = run("rig", "--drive", drive_file, "-o", out)
    assert out.exists() and "RPC III" in r.stdout and "F, F_total, N_1..N_6, zeta_1..zeta_6" in r.stdout


BAD = [
    ("nan", "a NaN sample", ["--actuator", "15,0.7"], ["d.csv:4:", "zeta_3", "NaN"]),
    ("missing", "zeta_4 missing", [], ["channel zeta_4 is missing"]),
    ("count", "five unnamed channels", [], ["5 channels", "the rig takes six"]),
    ("one", "one channel, no --speed", [], ["--speed"]),
    ("speed6", "six channels with --speed", ["--speed", "20"], ["--speed", "zeta_2"]),
    ("f0", "f0 = 0", ["--actuator", "0,0.7"], ["--actuator", "f0 = 0"]),
    ("f0neg", "f0 < 0", ["--actuator", "-5,0.7"], ["--actuator", "f0 = -5"]),
    ("zeta", "zeta = 0", ["--actuator", "15,0"], ["--actuator", "zeta = 0"]),
    ("zetanan", "zeta NaN", ["--actuator", "15,NaN"], ["--actuator", "zeta = NaN"]),
    ("f0nan", "f0 NaN", ["--actuator", "nan,0.7"], ["--actuator", "f0 = NaN"]),
    ("one_value", "one number", ["--actuator", "15"], ["--actuator", "f0,zeta"]),
    ("text", "not numbers", ["--actuator", "fast,0.7"], ["--actuator", "not a number"]),
    ("uneven", "t not uniform", [], ["not uniformly spaced"]),
    ("absent", "no such file", [], ["--drive", "absent.csv", "cannot read"]),
    ("speed0", "--speed 0", ["--speed", "0"], ["--speed"]),
]


@pytest.mark.parametrize("case,what,flags,words", BAD, ids=[b[0] for b in BAD])
def test_bad_input_is_one_line_exit_2_nothing_written(tmp_path, case, what, flags, words):
    t = np.arange(5) * DT
    z = np.linspace(0, 1e-3, 5)
    cols = {f"zeta_{k + 1}": z for k in range(6)}
    drive = tmp_path / "d.csv"
    if case == "nan":
        with open(drive, "w") as f:
            f.write("t,zeta_1,zeta_2,zeta_3,zeta_4,zeta_5,zeta_6\n0,0,0,0,0,0,0\n0.001,0,0,0,0,0,0\n")
            f.write("0.002,0,0,NaN,0,0,0\n0.003,0,0,0,0,0,0\n")
    elif case == "missing":
        del cols["zeta_4"]
        write_csv(drive, t, cols)
    elif case == "count":
        write_csv(drive, t, {f"p{k}": z for k in range(5)})
    elif case in ("one", "speed0"):
        write_csv(drive, t, {"zeta_1": z})
    elif case == "uneven":
        write_csv(drive, np.array([0, 0.001, 0.002, 0.0035, 0.004]), cols)
    elif case == "absent":
        drive = tmp_path / "absent.csv"
    else:
        write_csv(drive, t, cols)
    out = tmp_path / "r.csv"
    r = run("rig", "--drive", drive, "-o", out, *flags, ok=False)
    assert r.returncode == 2, f"{what}: rc {r.returncode}, {r.stderr}"
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("kingpin rig: "), r.stderr
    for w in words:
        assert w in lines[0], f"{what}: {w!r} not in {lines[0]!r}"
    assert not out.exists() and not (tmp_path / "r.csv.partial").exists()
