"""`kingpin drive` equals the packaged FMU with road_source 1 fed the same six axle signals.

The profile is synthesized here (numpy: a random walk, class-C-like), `kingpin drive` writes
t, zeta_1..zeta_6, F, F_total; the FMU (fmpy) gets at every t_n the six zeta_k(t_n) and the
chord slopes (zeta_k(t_{n+1}) - zeta_k(t_n))/dt as input derivatives (first-order hold), its F
is read at t_n before the step. The two must agree to 1e-9 relative (to max |F|)."""
import csv

import numpy as np

from fmu_support import initialized, kingpin_cli, random_walk_profile, vr


def test_drive_equals_the_fmu_with_six_inputs(tmp_path):
    dx, n, v, dt = 0.05, 6000, 20.0, 0.001
    prof = random_walk_profile(tmp_path / "p.csv", n, dx)
    out = tmp_path / "drive.csv"
    kingpin_cli("drive", "--profile", prof, "--speed", repr(v), "-o", out)
    with open(out) as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["t", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total"]
    data = np.array([[float(x) for x in row] for row in rows[1:]])
    zeta, F_drive = data[:, 1:7], data[:, 7]
    assert len(data) > 10_000

    fmu = initialized(road_source=1, reals={"v": v})
    inputs = [vr(f"zeta_{k + 1}") for k in range(6)]
    order = [1] * 6
    vr_F = [vr("F")]
    F_fmu = np.empty(len(data))
    slope = [0.0] * 6
    for j in range(len(data)):
        z0 = [float(x) for x in zeta[j]]
        if j + 1 < len(data):
            slope = [(float(b) - a) / dt for a, b in zip(z0, zeta[j + 1])]
        fmu.setReal(inputs, z0)
        fmu.setRealInputDerivatives(inputs, order, slope)
        F_fmu[j] = fmu.getReal(vr_F)[0]
        if j + 1 < len(data):
            fmu.doStep(j * dt, dt)
    fmu.terminate()
    fmu.freeInstance()
    scale = np.max(np.abs(F_drive))
    assert scale > 100.0
    err = np.max(np.abs(F_fmu - F_drive)) / scale
    assert err < 1e-9, f"max |F_fmu - F_drive| / max |F| = {err:.3e}"
