"""Rig drive-signal iteration (`kingpin noise`, `kingpin frf`, `kingpin iterate`) against
independent references: scipy.signal.welch / csd for the noise spectrum and the H1 estimate,
scipy.signal.freqz for the analytic frequency response of the IIR filters that form the
synthetic rig, numpy's per-frequency solve for the Tikhonov inverse, and a linear MIMO rig
simulated here with scipy.signal.lfilter for the whole loop. The CLI is target/release/kingpin
(cargo build --release --bins); the .frf file is parsed here from its documented format
(docs/rig.md), not through the library."""
import math
import subprocess
import warnings

import numpy as np
import pytest
import rpc3
import rpc3.rpc3
from scipy import signal

from fmu_support import ROOT

rpc3.rpc3.progressbar = False
KINGPIN = ROOT / "target" / "release" / "kingpin"
DT = 0.002
SEG = 4096


def run(*args):
    assert KINGPIN.exists(), f"{KINGPIN} is missing: cargo build --release --bins"
    r = subprocess.run([str(KINGPIN), *map(str, args)], capture_output=True, text=True, check=False)
    return r.returncode, r.stdout, r.stderr


def ok(*args):
    code, out, err = run(*args)
    assert code == 0, f"kingpin {' '.join(map(str, args))}: {err}"
    return out


def refused(*args, needles=()):
    code, out, err = run(*args)
    assert code == 2, (code, out, err)
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


def read_csv(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return names[1:], data[:, 0], data[:, 1:].T


def write_csv(path, names, x, dt=DT):
    t = np.arange(x.shape[1]) * dt
    with open(path, "w") as f:
        f.write(",".join(["t", *names]) + "\n")
        for j in range(x.shape[1]):
            f.write(",".join([repr(float(t[j]))] + [repr(float(v)) for v in x[:, j]]) + "\n")


def read_rpc(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        channels, params = rpc3.read(str(path))
    return [c.name for c in channels], float(params["DELTA_T"]), np.array([c.data for c in channels], dtype=float)


def write_rpc(path, names, units, x, dt=DT):
    chans = [rpc3.Channel(n, u, dt=dt, data=v) for n, u, v in zip(names, units, x)]
    rpc3.write(str(path), chans, datatype=float, overwrite=True)


def read_frf(path):
    """The .frf format of docs/rig.md, parsed independently of the library."""
    lines = path.read_text().splitlines()
    assert lines[0] == "KINGPIN_FRF 1"
    head, drives, responses = {}, [], []
    i = 1
    while lines[i] != "DATA":
        key, _, rest = lines[i].partition(" ")
        if key in ("DRIVE", "RESPONSE"):
            _, unit, name = rest.split(" ", 2)
            (drives if key == "DRIVE" else responses).append((name, "" if unit == "-" else unit))
        else:
            head[key] = rest
        i += 1
    data = np.array([[float(v) for v in l.split()] for l in lines[i + 1:] if l.strip()])
    m, p = len(drives), len(responses)
    assert data.shape == (int(head["FREQUENCIES"]), 1 + 2 * p * m + p)
    f = data[:, 0]
    h = (data[:, 1:1 + 2 * p * m:2] + 1j * data[:, 2:2 + 2 * p * m:2]).reshape(len(f), p, m)
    coh = data[:, 1 + 2 * p * m:]
    band = tuple(float(v) for v in head["BAND"].split())
    return dict(f=f, h=h, coh=coh, band=band, dt=float(head["DELTA_T"]), segment=int(head["SEGMENT"]),
                drives=drives, responses=responses)


def resonator(f0, zeta, gain=1.0, dt=DT):
    """A second-order low-pass w0^2/(s^2 + 2 zeta w0 s + w0^2), bilinear with pre-warping."""
    w0 = 2 * math.pi * f0
    return signal.bilinear([gain * w0**2], [1, 2 * zeta * w0, w0**2], fs=1 / dt)


# The synthetic 3 x 2 rig: response i = sum_j lfilter(RIG[i][j], drive j).
RIG = [
    [resonator(5.0, 0.2, 1.0), resonator(12.0, 0.3, 0.3)],
    [resonator(8.0, 0.25, 0.5), resonator(15.0, 0.2, 1.0)],
    [resonator(20.0, 0.3, 0.4), resonator(6.0, 0.2, 0.4)],
]
RESPONSES = ["F", "N_1", "N_2"]
STATIC = np.array([100.0, 0.0, 0.0])  # a static load on F, as F_total has


# The rig as it is when the drives are iterated: drifted since the identification (its
# resonances 3 % higher, the paths of zeta_1 20 % stiffer in gain), so the FRF is no longer exact.
DRIFTED = [
    [resonator(5.15, 0.2, 1.2), resonator(12.36, 0.3, 0.3)],
    [resonator(8.24, 0.25, 0.6), resonator(15.45, 0.2, 1.0)],
    [resonator(20.6, 0.3, 0.48), resonator(6.18, 0.2, 0.4)],
]


def rig(drive, filters=RIG):
    return np.array([sum(signal.lfilter(b, a, drive[j]) for j, (b, a) in enumerate(row)) for row in filters]) \
        + STATIC[:, None]


def analytic(f):
    """H[f, i, j] of RIG by scipy.signal.freqz."""
    h = np.zeros((len(f), 3, 2), complex)
    for i, row in enumerate(RIG):
        for j, (b, a) in enumerate(row):
            h[:, i, j] = signal.freqz(b, a, worN=f, fs=1 / DT)[1]
    return h


def welch_h1(x, y, nperseg=SEG):
    """H1 = S_yx S_xx^-1 and the multiple coherence from scipy.signal.csd, per frequency."""
    kw = dict(fs=1 / DT, window="hann", nperseg=nperseg, noverlap=nperseg // 2, detrend="constant")
    m, p = len(x), len(y)
    f, _ = signal.welch(x[0], **kw)
    sxx = np.zeros((len(f), m, m), complex)
    syx = np.zeros((len(f), p, m), complex)
    syy = np.zeros((len(f), p))
    for a in range(m):
        for b in range(m):
            sxx[:, a, b] = signal.csd(x[b], x[a], **kw)[1]  # csd(u, v) = conj(U) V
        for i in range(p):
            syx[:, i, a] = signal.csd(x[a], y[i], **kw)[1]
    for i in range(p):
        syy[:, i] = signal.welch(y[i], **kw)[1]
    h = np.zeros((len(f), p, m), complex)
    coh = np.zeros((len(f), p))
    for k in range(1, len(f)):
        h[k] = np.linalg.solve(sxx[k].T, syx[k].T).T
        coh[k] = np.real(np.einsum("ij,ij->i", h[k], syx[k].conj())) / syy[k]
    return f, h, coh


@pytest.fixture(scope="module")
def ident(tmp_path_factory):
    """The identification: 2-channel noise, the rig's response, the FRF."""
    d = tmp_path_factory.mktemp("rig")
    ok("noise", "--band", "0.5,40", "--rms", "0.01", "--duration", "200", "--dt", DT, "--channels", 2,
       "-o", d / "noise.csv")
    names, t, x = read_csv(d / "noise.csv")
    assert names == ["zeta_1", "zeta_2"]
    y = rig(x)
    write_csv(d / "resp.csv", RESPONSES, y)
    out = ok("frf", "--drive", d / "noise.csv", "--response", d / "resp.csv", "--segment-points", SEG,
             "-o", d / "rig.frf", "--csv-out", d / "rig_frf.csv")
    print(out)
    return d, x, y


def test_noise_band_rms_channels_and_seed(tmp_path):
    out = tmp_path / "n.csv"
    ok("noise", "--band", "2,40", "--rms", "0.01", "--duration", "60", "--dt", DT, "--channels", 3,
       "--taper", "1", "-o", out)
    names, t, x = read_csv(out)
    assert names == ["zeta_1", "zeta_2", "zeta_3"] and x.shape == (3, 30000)
    assert np.allclose(np.diff(t), DT)
    m = int(round(1 / DT))
    for c in x:
        assert c[0] == 0.0 and abs(c[-1]) < 1e-6  # tapered: the rig is not kicked
        rms = np.sqrt(np.mean(c[m:-m] ** 2))
        assert rms == pytest.approx(0.01, rel=1e-9)
        f, pxx = signal.welch(c[m:-m], fs=1 / DT, nperseg=2048)
        inband = pxx[(f >= 3) & (f <= 39)]
        assert inband.std() / inband.mean() < 0.15, inband.std() / inband.mean()
        assert np.abs(inband / inband.mean() - 1).max() < 0.5
        # ~0 outside: below -20 dB 1 Hz from the band's edges (the window's leakage), below
        # -60 dB 10 Hz above it
        near = pxx[(f < 1.0) | (f > 41)]
        assert near.max() < 1e-2 * inband.mean(), near.max() / inband.mean()
        far = pxx[f > 50]
        assert far.max() < 1e-6 * inband.mean(), far.max() / inband.mean()
        # the whole drive (with tapers) stays in the band too
        f, pall = signal.welch(c, fs=1 / DT, nperseg=2048)
        assert pall[(f > 45)].max() < 1e-4 * inband.mean()
    for a in range(3):
        for b in range(a + 1, 3):
            f, coh = signal.coherence(x[a], x[b], fs=1 / DT, nperseg=1024)
            band = (f >= 2) & (f <= 40)
            assert coh[band].mean() < 0.05, (a, b, coh[band].mean())
    # seeded: the same bytes with --seed 1 and without; another seed, another drive
    ok("noise", "--band", "2,40", "--rms", "0.01", "--duration", "60", "--dt", DT, "--channels", 3,
       "--taper", "1", "--seed", "1", "-o", tmp_path / "s1.csv")
    ok("noise", "--band", "2,40", "--rms", "0.01", "--duration", "60", "--dt", DT, "--channels", 3,
       "--taper", "1", "--seed", "2", "-o", tmp_path / "s2.csv")
    assert (tmp_path / "s1.csv").read_bytes() == out.read_bytes()
    assert (tmp_path / "s2.csv").read_bytes() != out.read_bytes()
    # RPC III drive file, read by the independent reader
    ok("noise", "--band", "2,40", "--rms", "0.01", "--duration", "10", "--dt", DT, "--channels", 2,
       "--names", "front,rear", "-o", tmp_path / "n.drv")
    names, dt, xr = read_rpc(tmp_path / "n.drv")
    assert names == ["front", "rear"] and dt == DT and xr.shape == (2, 5000)


def test_frf_siso_against_scipy_and_the_analytic_response(tmp_path):
    # A long segment: H1's bias at the resonance (the window's leakage) is then small.
    ok("noise", "--band", "0.5,40", "--rms", "0.01", "--duration", "120", "--dt", DT, "-o", tmp_path / "x.csv")
    _, _, x = read_csv(tmp_path / "x.csv")
    b, a = resonator(7.0, 0.15, 2.0)
    y = signal.lfilter(b, a, x[0])[None, :]
    write_csv(tmp_path / "y.csv", ["F"], y)
    ok("frf", "--drive", tmp_path / "x.csv", "--response", tmp_path / "y.csv", "--segment-points", SEG,
       "-o", tmp_path / "siso.frf")
    fr = read_frf(tmp_path / "siso.frf")
    f, pxy = signal.csd(x[0], y[0], fs=1 / DT, window="hann", nperseg=SEG, noverlap=SEG // 2)
    _, pxx = signal.welch(x[0], fs=1 / DT, window="hann", nperseg=SEG, noverlap=SEG // 2)
    assert np.allclose(fr["f"], f, rtol=0, atol=1e-12)
    band = (f >= 1.0) & (f <= 39.0)
    h_scipy = pxy / pxx
    h = fr["h"][:, 0, 0]
    assert np.abs(h[band] - h_scipy[band]).max() <= 1e-9 * np.abs(h_scipy[band]).max()
    h_true = signal.freqz(b, a, worN=f, fs=1 / DT)[1]
    rel = np.abs(h[band] - h_true[band]) / np.abs(h_true[band])
    print(f"SISO H1 vs analytic: worst relative error {rel.max():.4f} in 1..39 Hz")
    assert rel.max() < 0.02  # 5.7 % at SEG = 4096
    assert fr["coh"][band, 0].min() > 0.99
    assert fr["band"][0] <= 0.6 and 39.5 <= fr["band"][1] <= 41
    # Measurement noise on the response: the coherence drops, H1 stays unbiased.
    rng = np.random.default_rng(5)
    yn = y + rng.normal(0, y.std(), y.shape)
    write_csv(tmp_path / "yn.csv", ["F"], yn)
    ok("frf", "--drive", tmp_path / "x.csv", "--response", tmp_path / "yn.csv", "--segment-points", SEG,
       "-o", tmp_path / "noisy.frf")
    noisy = read_frf(tmp_path / "noisy.frf")
    _, cxy = signal.coherence(x[0], yn[0], fs=1 / DT, window="hann", nperseg=SEG, noverlap=SEG // 2)
    assert np.abs(noisy["coh"][band, 0] - cxy[band]).max() < 1e-9
    assert noisy["coh"][band, 0].mean() < 0.9 and fr["coh"][band, 0].mean() > 0.999
    print(f"SISO coherence in band: noise-free {fr['coh'][band, 0].mean():.5f}, noisy {noisy['coh'][band, 0].mean():.3f}")


def test_frf_mimo_2_drives_3_responses(ident):
    d, x, y = ident
    fr = read_frf(d / "rig.frf")
    assert [n for n, _ in fr["drives"]] == ["zeta_1", "zeta_2"]
    assert [n for n, _ in fr["responses"]] == RESPONSES
    f, h, coh = welch_h1(x, y)
    band = (f >= 1.0) & (f <= 39.0)
    assert np.abs(fr["h"][band] - h[band]).max() <= 1e-8 * np.abs(h[band]).max()
    assert np.abs(fr["coh"][band] - coh[band]).max() < 1e-8
    ht = analytic(f)
    rel = np.abs(fr["h"][band] - ht[band]).max() / np.abs(ht[band]).max()
    print(f"MIMO H1 vs analytic: worst error {rel:.4f} of the largest |H| in 1..39 Hz")
    assert rel < 0.02
    assert fr["coh"][band].min() > 0.99
    # the CSV export for plotting
    rows = np.loadtxt(d / "rig_frf.csv", delimiter=",", skiprows=1)
    header = (d / "rig_frf.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["f", "mag:F/zeta_1", "phase_deg:F/zeta_1"] and header[-1] == "coh:N_2"
    assert np.allclose(rows[:, 1], np.abs(fr["h"][:, 0, 0]), rtol=1e-12)


def tikhonov_numpy(h, coh, beta=1.0):
    """The documented rule: lambda = s (beta (1 - g)/g + 1e-6), s = |H|_F^2 / m, g = min coherence."""
    m = h.shape[1]
    g = coh.min()
    if g <= 1e-6:
        return np.zeros((m, h.shape[0]), complex)
    s = np.sum(np.abs(h) ** 2) / m
    lam = s * (beta * (1 - g) / g + 1e-6)
    return np.linalg.solve(h.conj().T @ h + lam * np.eye(m), h.conj().T)


def test_tikhonov_inverse_against_numpy_per_frequency(ident, tmp_path):
    d, _, _ = ident
    fr = read_frf(d / "rig.frf")
    n = 40000
    t = np.arange(n) * DT
    ks = [12, 41, 77, 150]  # FRF bins in the band (df = 1/(SEG dt))
    rng = np.random.default_rng(2)
    amps = rng.normal(size=(len(ks), 3)) + 1j * rng.normal(size=(len(ks), 3))
    target = np.zeros((3, n))
    want = np.zeros((2, n))
    for k, amp in zip(ks, amps):
        w = 2 * np.pi * fr["f"][k]
        target += np.real(amp[:, None] * np.exp(1j * w * t))
        hinv = tikhonov_numpy(fr["h"][k], fr["coh"][k])
        want += np.real((hinv @ amp)[:, None] * np.exp(1j * w * t))
    write_csv(tmp_path / "target.csv", RESPONSES, target)
    ok("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "target.csv", "-o", tmp_path / "d1.csv")
    names, _, got = read_csv(tmp_path / "d1.csv")
    assert names == ["zeta_1", "zeta_2"]
    mid = slice(2 * SEG, n - 2 * SEG)
    err = np.abs(got[:, mid] - want[:, mid]).max() / np.abs(want).max()
    print(f"first drive vs numpy's Tikhonov solve: {err:.2e} of the peak")
    assert err < 1e-9
    # the same with a low coherence (lambda large), from an edited file
    text = (d / "rig.frf").read_text().splitlines()
    at = text.index("DATA")
    edited = text[:at + 1]
    for line in text[at + 1:]:
        v = line.split()
        v[-3:] = [repr(float(c) * 0.5) for c in v[-3:]]
        edited.append(" ".join(v))
    (tmp_path / "low.frf").write_text("\n".join(edited) + "\n")
    low = read_frf(tmp_path / "low.frf")
    want_low = np.zeros((2, n))
    for k, amp in zip(ks, amps):
        w = 2 * np.pi * fr["f"][k]
        want_low += np.real((tikhonov_numpy(low["h"][k], low["coh"][k]) @ amp)[:, None] * np.exp(1j * w * t))
    ok("iterate", "--frf", tmp_path / "low.frf", "--target", tmp_path / "target.csv", "-o", tmp_path / "d1l.csv")
    _, _, got_low = read_csv(tmp_path / "d1l.csv")
    err = np.abs(got_low[:, mid] - want_low[:, mid]).max() / np.abs(want_low).max()
    assert err < 1e-9
    assert np.abs(want_low).max() < 0.9 * np.abs(want).max()  # the weight did shrink the drive


@pytest.mark.parametrize("case", ["identified", "drifted"])
def test_iteration_converges_on_a_simulated_mimo_rig(ident, tmp_path, case):
    d, _, _ = ident
    filters = RIG if case == "identified" else DRIFTED
    # The target: the rig's response to a drive it can play (band 1..25 Hz), plus the static load.
    rng = np.random.default_rng(11)
    n = 30000
    b, a = signal.butter(4, [1.0, 25.0], btype="band", fs=1 / DT)
    d_true = signal.lfilter(b, a, rng.normal(0, 0.02, (2, n)), axis=1)
    target = rig(d_true, filters)
    write_rpc(tmp_path / "target.rsp", RESPONSES, ["N", "N", "N"], target)
    hist = tmp_path / "history.csv"
    ok("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "target.rsp", "--history", hist,
       "-o", tmp_path / "d1.drv")
    errors = []
    for k in range(1, 7):
        names, dt, drive = read_rpc(tmp_path / f"d{k}.drv")
        assert names == ["zeta_1", "zeta_2"] and dt == DT
        write_rpc(tmp_path / f"r{k}.rsp", RESPONSES, ["N", "N", "N"], rig(drive, filters))
        out = ok("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "target.rsp",
                 "--drive", tmp_path / f"d{k}.drv", "--response", tmp_path / f"r{k}.rsp",
                 "--history", hist, "--plot", tmp_path / "plots", "-o", tmp_path / f"d{k + 1}.drv")
        print(out)
        r = rig(drive, filters)
        e = np.sqrt(np.mean((r - target) ** 2, axis=1)) / target.std(axis=1)
        errors.append(e.max())
    print(f"{case}: RMS error ratio per iteration (numpy):", " ".join(f"{e:.4f}" for e in errors))
    assert min(errors) < 0.05
    assert all(b < a for a, b in zip(errors, errors[1:])), errors
    if case == "drifted":
        assert errors[0] > 0.1  # the FRF's error matters: the loop, not the first drive, converges
    rows = hist.read_text().splitlines()
    header = rows[0].split(",")
    assert header[:3] == ["iteration", "drive_out", "rms_error_max"]
    assert len(rows) == 1 + 7
    assert rows[1].split(",")[0] == "0" and rows[1].split(",")[2] == ""
    for k in range(1, 7):
        v = rows[1 + k].split(",")
        assert int(v[0]) == k
        # the CLI's error ratio is numpy's (the RPC files are float32)
        assert float(v[2]) == pytest.approx(errors[k - 1], rel=1e-4, abs=1e-6)
    last = rows[-1].split(",")
    dmg = [float(v) for v in last[6:9]]
    print("damage ratio response/target at the last iteration:", dmg)
    assert all(abs(x - 1) < 0.1 for x in dmg)
    for name in ["iterate_error", "iterate_response", "iterate_frf", "iterate_coherence"]:
        for ext in ["png", "svg"]:
            p = tmp_path / "plots" / f"{name}.{ext}"
            assert p.exists() and p.stat().st_size > 1000


def test_damage_ratio_against_the_rainflow_package(ident, tmp_path):
    import rainflow
    d, _, _ = ident
    rng = np.random.default_rng(4)
    n = 20000
    target = rig(signal.lfilter(*signal.butter(2, [1, 20], btype="band", fs=1 / DT), rng.normal(0, 0.02, (2, n)), axis=1))
    response = target * 1.1 + 0.001 * rng.normal(size=target.shape)
    write_csv(tmp_path / "t.csv", RESPONSES, target)
    write_csv(tmp_path / "r.csv", RESPONSES, response)
    write_csv(tmp_path / "d.csv", ["zeta_1", "zeta_2"], np.zeros((2, n)) + 1e-3)
    out = ok("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t.csv", "--drive", tmp_path / "d.csv",
             "--response", tmp_path / "r.csv", "-o", tmp_path / "next.csv")
    table = {l.split()[0]: l.split() for l in out.splitlines()}
    for i, name in enumerate(RESPONSES):
        dmg = lambda x: sum(c * r ** 5 for r, m, c, *_ in rainflow.extract_cycles(x))
        want = dmg(response[i]) / dmg(target[i])
        assert float(table[name][2]) == pytest.approx(want, rel=1e-5)
        err = np.sqrt(np.mean((response[i] - target[i]) ** 2)) / target[i].std()
        assert float(table[name][1]) == pytest.approx(err, rel=1e-5)


def test_limit_and_force(ident, tmp_path):
    d, _, _ = ident
    rng = np.random.default_rng(1)
    target = rig(signal.lfilter(*signal.butter(2, [1, 20], btype="band", fs=1 / DT), rng.normal(0, 0.02, (2, 10000)), axis=1))
    write_csv(tmp_path / "t.csv", RESPONSES, target)
    out = tmp_path / "d1.csv"
    line = refused("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t.csv", "--limit", "zeta_2=1e-6",
                   "-o", out, needles=["zeta_2", "--force"])
    assert line.startswith("kingpin iterate: --limit: drive channel zeta_2 peak")
    assert not out.exists() and not (tmp_path / "d1.csv.partial").exists()
    text = ok("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t.csv", "--limit", "zeta_2=1e-6",
              "--limit", "zeta_1=10", "--force", "-o", out)
    assert out.exists() and "EXCEEDED" in text
    refused("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t.csv", "--limit", "nope=1",
            "-o", out, needles=["nope"])


def test_bad_inputs_are_one_line_naming_file_and_channel(ident, tmp_path):
    d, x, y = ident
    o = tmp_path / "out.frf"
    write_csv(tmp_path / "short.csv", RESPONSES, y[:, :-10])
    refused("frf", "--drive", d / "noise.csv", "--response", tmp_path / "short.csv", "-o", o,
            needles=[str(tmp_path / "short.csv"), "points"])
    write_csv(tmp_path / "rate.csv", RESPONSES, y, dt=0.001)
    refused("frf", "--drive", d / "noise.csv", "--response", tmp_path / "rate.csv", "-o", o,
            needles=[str(tmp_path / "rate.csv"), "0.001"])
    refused("frf", "--drive", d / "noise.csv", "--response", d / "resp.csv", "--response-channels", "F,N_9",
            "-o", o, needles=[str(d / "resp.csv"), "N_9"])
    bad = y[:, :2000].copy()
    write_csv(tmp_path / "nan.csv", RESPONSES, bad)
    lines = (tmp_path / "nan.csv").read_text().splitlines()
    v = lines[5].split(",")
    v[2] = "nan"
    lines[5] = ",".join(v)
    (tmp_path / "nan.csv").write_text("\n".join(lines) + "\n")
    refused("frf", "--drive", d / "noise.csv", "--response", tmp_path / "nan.csv", "-o", o,
            needles=[f"{tmp_path / 'nan.csv'}:6:", "N_1"])
    # NaN in an RPC III file (FLOATING_POINT)
    yy = y[:, :4000].copy()
    yy[2, 100] = 12345.5  # then its float32 bytes made a NaN (the header's limits stay numbers)
    write_rpc(tmp_path / "nan.rsp", RESPONSES, ["N"] * 3, yy)
    raw = (tmp_path / "nan.rsp").read_bytes()
    mark = np.float32(12345.5).tobytes()
    assert raw.count(mark) == 1
    (tmp_path / "nan.rsp").write_bytes(raw.replace(mark, np.float32(np.nan).tobytes()))
    write_csv(tmp_path / "x4.csv", ["zeta_1", "zeta_2"], x[:, :4000])
    refused("frf", "--drive", tmp_path / "x4.csv", "--response", tmp_path / "nan.rsp", "-o", o,
            needles=[str(tmp_path / "nan.rsp"), "N_2", "point 100", "NaN"])
    zero = np.vstack([x[0], np.zeros_like(x[1])])
    write_csv(tmp_path / "zero.csv", ["zeta_1", "zeta_2"], zero[:, :4000])
    write_csv(tmp_path / "y4.csv", RESPONSES, y[:, :4000])
    refused("frf", "--drive", tmp_path / "zero.csv", "--response", tmp_path / "y4.csv", "-o", o,
            needles=["zeta_2", "constant"])
    assert not o.exists()
    # a singular FRF: coherence 0 everywhere for one response
    text = (d / "rig.frf").read_text().splitlines()
    at = text.index("DATA")
    edited = text[:at + 1] + [" ".join(l.split()[:-2] + ["0", l.split()[-1]]) for l in text[at + 1:]]
    (tmp_path / "singular.frf").write_text("\n".join(edited) + "\n")
    write_csv(tmp_path / "t.csv", RESPONSES, y[:, :5000])
    dn = tmp_path / "d.csv"
    refused("iterate", "--frf", tmp_path / "singular.frf", "--target", tmp_path / "t.csv", "-o", dn,
            needles=[str(tmp_path / "singular.frf"), "N_1", "coherence is 0"])
    # iterating on F and N_2 alone is fine (2 responses, 2 drives)
    ok("iterate", "--frf", tmp_path / "singular.frf", "--target", tmp_path / "t.csv",
       "--response-channels", "F,N_2", "-o", dn)
    dn.unlink()
    # a target without a response channel of the FRF
    write_csv(tmp_path / "t2.csv", ["F", "N_1"], y[:2, :5000])
    refused("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t2.csv", "-o", dn,
            needles=[str(tmp_path / "t2.csv"), "N_2"])
    # drive and response of different lengths, and a target of another rate
    write_csv(tmp_path / "dk.csv", ["zeta_1", "zeta_2"], x[:, :5000])
    write_csv(tmp_path / "rk.csv", RESPONSES, y[:, :4990])
    refused("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t.csv", "--drive", tmp_path / "dk.csv",
            "--response", tmp_path / "rk.csv", "-o", dn, needles=[str(tmp_path / "rk.csv"), "points"])
    write_csv(tmp_path / "t3.csv", RESPONSES, y[:, :5000], dt=0.001)
    refused("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t3.csv", "-o", dn,
            needles=[str(tmp_path / "t3.csv"), "0.001"])
    # a drive without the FRF's drive channel
    write_csv(tmp_path / "dz.csv", ["zeta_1", "other"], x[:, :5000])
    write_csv(tmp_path / "r5.csv", RESPONSES, y[:, :5000])
    refused("iterate", "--frf", d / "rig.frf", "--target", tmp_path / "t.csv", "--drive", tmp_path / "dz.csv",
            "--response", tmp_path / "r5.csv", "-o", dn, needles=[str(tmp_path / "dz.csv"), "zeta_2"])
    # a .frf with a bad number names its line
    bad = text[:at + 2] + [text[at + 2].replace(text[at + 2].split()[1], "abc", 1)] + text[at + 3:]
    (tmp_path / "bad.frf").write_text("\n".join(bad) + "\n")
    refused("iterate", "--frf", tmp_path / "bad.frf", "--target", tmp_path / "t.csv", "-o", dn,
            needles=[f"{tmp_path / 'bad.frf'}:{at + 3}:", "abc"])
    assert not dn.exists()
    assert not list(tmp_path.glob("*.partial"))
