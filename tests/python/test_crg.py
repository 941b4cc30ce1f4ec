"""The OpenCRG reader against an independent implementation: pycrg (the ASAM OpenCRG C API,
pinned in tests/requirements.txt) writes the .crg files in the four OpenCRG 1.x data forms
(KRBI, KDBI binary; LRFI, LDFI text) and evaluates them with the C library's uv_to_z; kingpin
reads them (`kingpin road --profile FILE.crg --print-profile`) and must give the same profile as
the C library, and the same profile as its CSV reader of the numbers written."""
import math

import numpy as np
import pycrg
import pytest

from fmu_support import kingpin_cli as kingpin


def profile(text):
    lines = text.splitlines()
    assert lines[0] == "x,z"
    return np.array([[float(x) for x in l.split(",")] for l in lines[1:]])


NU, DU = 3000, 0.05
V = np.array([-1.0, -0.3, 0.4, 1.0])  # not equidistant: the positions are in the channel names


def surface(seed):
    rng = np.random.default_rng(seed)
    p = np.cumsum(rng.normal(0, 4e-4, NU))
    i = np.arange(NU)[:, None]
    return p[:, None] + 0.002 * V[None, :] + 0.001 * np.sin(0.1 * i + np.arange(len(V))[None, :])


def expected(grid, v, slope=None, bank=0.0, z0=0.0):
    """z_ref(u) + bank v + the grid interpolated linearly across the long sections."""
    j = min(max(np.searchsorted(V, v, side="right") - 1, 0), len(V) - 2)
    t = (v - V[j]) / (V[j + 1] - V[j])
    g = grid[:, j] + t * (grid[:, j + 1] - grid[:, j])
    zref = z0 + np.concatenate([[0.0], np.cumsum(slope * DU)]) if slope is not None else z0
    return zref + bank * v + g


@pytest.mark.parametrize("fmt", ["KDBI", "KRBI", "LDFI", "LRFI"])
@pytest.mark.parametrize("track", [("--track-offset", 0.1), ("--track-width", 1.6), (None, None)])
def test_crg_reader_equals_the_opencrg_c_library(tmp_path, fmt, track):
    grid = surface(3)
    slope = 1e-3 * np.sin(np.arange(NU - 1) * 0.01)
    path = tmp_path / f"road_{fmt}.crg"
    pycrg.write(str(path), grid, DU, V, slope=slope, banking=0.01, z0=0.25, fmt=fmt, mods={})
    args = ["road", "--profile", path, "--print-profile"]
    if track[0]:
        args += [track[0], track[1]]
    ours = profile(kingpin(*args).stdout)
    assert len(ours) == NU
    np.testing.assert_allclose(ours[:, 0], np.arange(NU) * DU, rtol=1e-12, atol=1e-12)
    if track[0] == "--track-offset":
        vs = [track[1]]
    elif track[0] == "--track-width":
        vs = [-track[1] / 2, track[1] / 2]
    else:
        vs = [0.0]
    ds = pycrg.DataSet.open(str(path), apply_modifiers=False)
    cp = ds.create_contact_point()
    u = np.arange(NU) * DU
    # The C library's u range may stop short of the last cross section by rounding: compare
    # the interior.
    c_lib = np.array([np.mean([cp.uv_to_z(float(ui), float(v)) for v in vs]) for ui in u[1:-1]])
    # OpenCRG keeps the grid in single precision (whatever the format): |z| < 0.5 m here, so
    # float32 rounding is below 0.5 * 2^-24 = 3e-8 m per value.
    np.testing.assert_allclose(ours[1:-1, 1], c_lib, rtol=0, atol=6e-8)
    # Against the numbers written: exact for KDBI (double), to the text's digits for LDFI
    # (17 significant), LRFI (about 7) and float32 for KRBI.
    want = np.mean([expected(grid, v, slope, 0.01, 0.25) for v in vs], axis=0)
    atol = {"KDBI": 1e-14, "LDFI": 1e-14, "LRFI": 5e-7, "KRBI": 6e-8}[fmt]
    np.testing.assert_allclose(ours[:, 1], want, rtol=0, atol=atol)


def test_crg_and_csv_readers_give_the_same_profile_and_psd(tmp_path):
    grid = surface(5)
    crg = tmp_path / "road.crg"
    pycrg.write(str(crg), grid, DU, V, fmt="KDBI", mods={})
    csv = tmp_path / "road.csv"
    z = expected(grid, 0.0)
    with open(csv, "w") as f:
        f.write("x,z\n")
        for i, zi in enumerate(z):
            f.write(f"{i * DU!r},{float(zi)!r}\n")
    a = profile(kingpin("road", "--profile", crg, "--print-profile").stdout)
    b = profile(kingpin("road", "--profile", csv, "--print-profile").stdout)
    np.testing.assert_allclose(a[:, 1], b[:, 1], rtol=0, atol=1e-15)
    ra = kingpin("road", "--profile", crg, "--csv").stdout.splitlines()[1].split(",")
    rb = kingpin("road", "--profile", csv, "--csv").stdout.splitlines()[1].split(",")
    assert ra[2] == rb[2]
    for x, y in zip(ra[:2] + ra[3:], rb[:2] + rb[3:]):
        assert math.isclose(float(x), float(y), rel_tol=1e-9), (ra, rb)


@pytest.mark.parametrize("cut", [10, 600, -7])
def test_truncated_and_garbage_crg_exit_2(tmp_path, cut):
    good = tmp_path / "good.crg"
    pycrg.write(str(good), surface(1), DU, V, fmt="KRBI", mods={})
    data = good.read_bytes()
    bad = tmp_path / "bad.crg"
    bad.write_bytes(data[:cut] if cut > 0 else data[: cut - 4 * len(V) * 100])
    r = kingpin("road", "--profile", bad, "--csv", ok=False)
    assert r.returncode == 2 and r.stdout == "", r
    assert "bad.crg" in r.stderr and "panicked" not in r.stderr, r.stderr
    bad.write_bytes(b"\x00\xff garbage\n" * 20)
    r = kingpin("road", "--profile", bad, "--csv", ok=False)
    assert r.returncode == 2 and "bad.crg:1:" in r.stderr, r.stderr


def test_drive_on_a_crg_equals_drive_on_its_csv(tmp_path):
    grid = surface(8)
    crg = tmp_path / "road.crg"
    pycrg.write(str(crg), grid, DU, V, fmt="KDBI", mods={})
    csv = tmp_path / "road.csv"
    with open(csv, "w") as f:
        f.write("x,z\n")
        for i, zi in enumerate(expected(grid, -0.8) / 2 + expected(grid, 0.8) / 2):
            f.write(f"{i * DU!r},{float(zi)!r}\n")
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    kingpin("drive", "--profile", crg, "--track-width", 1.6, "--speed", 15, "-o", a)
    kingpin("drive", "--profile", csv, "--speed", 15, "-o", b)
    fa = np.loadtxt(a, delimiter=",", skiprows=1)
    fb = np.loadtxt(b, delimiter=",", skiprows=1)
    assert fa.shape == fb.shape and fa.shape[0] > 5000
    np.testing.assert_allclose(fa, fb, rtol=1e-12, atol=1e-12)
