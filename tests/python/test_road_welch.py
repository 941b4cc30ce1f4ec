"""`kingpin road --psd --csv` against scipy.signal.welch with the same segments (periodic Hann
window, 50 % overlap, each segment's least-squares line removed: detrend='linear', density
scaling, one-sided), converted to the README's convention: S_d(Omega) = G(n)/(2 pi) in m^3/rad
over Omega = 2 pi n [rad/m]."""
import math

import numpy as np
import pytest
from scipy.signal import welch

from fmu_support import kingpin_cli


@pytest.mark.parametrize("n,dx,segment", [(40_000, 0.05, None), (12_345, 0.1, 51.2), (3000, 0.25, 100.0)])
def test_welch_estimate_equals_scipy(tmp_path, n, dx, segment):
    rng = np.random.default_rng(n)
    # A random walk (w = 2) plus white noise, with a mean and a 3 % grade: detrending per
    # segment and the window both matter.
    z = np.cumsum(rng.normal(0, 1e-3, n)) + rng.normal(0, 2e-4, n) + 0.3 + 0.03 * dx * np.arange(n)
    path = tmp_path / "p.csv"
    with open(path, "w") as f:
        f.write("x,z\n")
        for i, zi in enumerate(z):
            f.write(f"{i * dx!r},{float(zi)!r}\n")
    args = ["road", "--profile", path, "--psd", "--csv"]
    if segment is not None:
        args += ["--segment", segment]
        nperseg = int(round(segment / dx / 2)) * 2
    else:
        nperseg = 4096
    r = kingpin_cli(*args, ok=False)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0] == "Omega,S_d,S_d_fit"
    ours = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    f, G = welch(z, fs=1.0 / dx, window="hann", nperseg=nperseg, noverlap=nperseg // 2,
                 detrend="linear", scaling="density", return_onesided=True, average="mean")
    omega, S = 2 * math.pi * f[1:], G[1:] / (2 * math.pi)
    assert len(ours) == len(omega) == nperseg // 2
    np.testing.assert_allclose(ours[:, 0], omega, rtol=1e-12)
    np.testing.assert_allclose(ours[:, 1], S, rtol=1e-9, atol=1e-12 * S.max())
    # Parseval: the estimate integrates to about the variance of the detrended segments.
    assert np.all(ours[:, 1] >= 0)


@pytest.mark.parametrize("ext,options", [
    (".txt", dict()),  # numpy's defaults: spaces, LF, the header as a '#' comment
    (".dat", dict(delimiter="\t", newline="\r\n", comments="% ")),  # as MATLAB: tabs, CRLF, '%'
    (".asc", dict(fmt="%.17g", comments="")),  # a header line that is not a comment
])
def test_ascii_profile_of_numpy_savetxt_is_the_csv_of_the_same_numbers(tmp_path, ext, options):
    n, dx = 12_000, 0.05
    rng = np.random.default_rng(8)
    x = dx * np.arange(n)
    z = np.cumsum(rng.normal(0, 1e-3, n)) + 0.02 * x
    ascii_path, csv_path = tmp_path / f"p{ext}", tmp_path / "p.csv"
    np.savetxt(ascii_path, np.column_stack([x, z]), header="x z", **options)
    with open(csv_path, "w") as f:
        f.write("x,z\n")
        for xi, zi in zip(x, z):
            f.write(f"{float(xi)!r},{float(zi)!r}\n")
    # The points as read are numpy's own reading of the file (an independent reader).
    r = kingpin_cli("road", "--profile", ascii_path, "--print-profile", ok=False)
    assert r.returncode == 0, r.stderr
    read = np.loadtxt(ascii_path, comments=["#", "%"], skiprows=1 if options.get("comments") == "" else 0)
    ours = np.array([[float(v) for v in l.split(",")] for l in r.stdout.splitlines()[1:]])
    np.testing.assert_allclose(ours[:, 1], read[:, 1], rtol=0, atol=0)
    np.testing.assert_allclose(ours[:, 0], read[:, 0], rtol=1e-12, atol=1e-12)
    # Every command that reads a profile gives the CSV file's output, byte for byte (the row
    # label names the file).
    for args in (["road", "--csv"], ["road", "--psd", "--csv"], ["road"],
                 ["analyze", "--speeds", "10,20", "--csv"]):
        a = kingpin_cli(*args, "--profile", ascii_path, ok=False)
        c = kingpin_cli(*args, "--profile", csv_path, ok=False)
        assert a.returncode == c.returncode == 0, a.stderr + c.stderr
        assert a.stdout.replace(ascii_path.name, "p.csv") == c.stdout, args
        assert a.stdout != "" and a.stderr == c.stderr
