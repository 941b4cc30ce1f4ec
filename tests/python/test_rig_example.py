"""examples/rig: the C++ rig loop that links the FMU's shared library directly.

It is built with CMake into a temporary directory against the shipped binary
(binaries/linux64/TractorSemitrailer.so of the packaged .fmu) and the official FMI 2.0 headers
fmpy ships, then fed drive files of `kingpin realize`.

References, none of them the rig's own output:
- fmpy driving the same binary with the same inputs, read from the drive file by the independent
  RPC III reader rpc3-file (first-order hold: the sample and the chord slope each period). With a
  FLOATING_POINT drive both readers give the same doubles, so F must agree exactly (1e-12);
  with SHORT_INTEGER rpc3-file returns float32 values, so to 1e-6.
- the drive file's own F channel (realize's spectral F): the FMU starts from static equilibrium,
  realize is the stationary response, so they agree only after the start transient has decayed.

Timing on a loaded CI machine is only reported: missed deadlines never fail the test.
"""
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
import rpc3
import rpc3.rpc3
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave

rpc3.rpc3.progressbar = False

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "TractorSemitrailer.fmu"
KINGPIN = ROOT / "target" / "release" / "kingpin"
RIG_SRC = ROOT / "examples" / "rig"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"
H = 1e-3            # the rig's period at 1 kHz = realize's default dt
REAL_TIME_S = 10.0  # how long the real-time run lasts (the drive file is made this long)
TRANSIENT_S = 2.0   # after this the FMU's start transient has decayed below REALIZE_TOL
REALIZE_TOL = 1e-3  # |F_rig - F_realize| / max |F_realize| after TRANSIENT_S (measured 3.0e-4)


def run(cmd, timeout=300, **kw):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout, **kw)


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory):
    if not FMU.is_file():
        pytest.fail(f"{FMU} missing: build it with ./packaging/build_fmu.sh")
    d = tmp_path_factory.mktemp("rig_fmu")
    with zipfile.ZipFile(FMU) as zf:
        zf.extractall(d)
    return d


@pytest.fixture(scope="module")
def rig(tmp_path_factory, unpacked):
    if shutil.which("cmake") is None:
        pytest.fail("cmake not found: run tests/setup_tools.sh (tests/run_all.sh does)")
    build = tmp_path_factory.mktemp("rig_build")
    lib = unpacked / "binaries" / "linux64" / "TractorSemitrailer.so"
    r = run(["cmake", "-S", RIG_SRC, "-B", build, f"-DFMI2_INCLUDE_DIR={FMI_HEADERS}",
             f"-DKINGPIN_LIBRARY={lib}", "-DKINGPIN_RIG_WERROR=ON"])
    assert r.returncode == 0, f"cmake configure failed:\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    r = run(["cmake", "--build", build, "-j1"])
    assert r.returncode == 0, f"cmake --build failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    exe = build / "kingpin_rig"
    # Linked, not loaded: the FMU's binary is a DT_NEEDED of the executable.
    r = run(["readelf", "-d", exe])
    assert "[TractorSemitrailer.so]" in r.stdout, r.stdout
    return exe


@pytest.fixture(scope="module")
def drives(tmp_path_factory):
    assert KINGPIN.exists(), f"{KINGPIN} is missing: cargo build --release --locked --bins"
    d = tmp_path_factory.mktemp("rig_drive")
    out = {}
    for kind, extra in (("float", ["--rpc-float"]), ("short", [])):
        p = d / f"drive_{kind}.rsp"
        r = run([KINGPIN, "realize", "--road", "C", "--speed", "20", "--seed", "7",
                 "--duration", repr(REAL_TIME_S), *extra, "-o", p])
        assert r.returncode == 0, r.stderr
        out[kind] = p
    return out


def read_drive(path):
    channels, _ = rpc3.read(str(path))
    data = {c.name: np.asarray(c.data, dtype=np.float64) for c in channels}
    return np.stack([data[f"zeta_{k}"] for k in range(1, 7)], axis=1), data.get("F")


def fmpy_F(unpacked, zeta, steps):
    """F at t_0..t_steps from fmpy on the same binary, fed exactly as the rig feeds it."""
    md = read_model_description(str(FMU))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(unpacked), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="reference")
    fmu.instantiate()
    inputs = [vr[f"zeta_{k}"] for k in range(1, 7)]
    fmu.setInteger([vr["road_source"]], [1])
    fmu.setupExperiment(startTime=0.0, stopTime=steps * H)
    fmu.setReal(inputs, [float(x) for x in zeta[0]])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    F = np.empty(steps + 1)
    n = len(zeta)
    for j in range(steps + 1):
        seg = min(j, n - 2)
        slope = [float(x) for x in (zeta[seg + 1] - zeta[seg]) / H]
        fmu.setReal(inputs, [float(x) for x in zeta[j]])
        fmu.setRealInputDerivatives(inputs, [1] * 6, slope)
        F[j] = fmu.getReal([vr["F"]])[0]
        if j < steps:
            fmu.doStep(j * H, H)
    fmu.terminate()
    fmu.freeInstance()
    return F


def read_csv(path):
    lines = Path(path).read_text().splitlines()
    assert lines[0] == "t,F", lines[0]
    a = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    return a[:, 0], a[:, 1]


def report_value(pattern, text):
    m = re.search(pattern, text, re.M)
    assert m, f"no line matching {pattern!r} in the report:\n{text}"
    return m


def test_real_time_run_reproduces_fmpy_and_reports_timing(rig, unpacked, drives, tmp_path):
    zeta, _ = read_drive(drives["float"])
    steps = len(zeta) - 1  # the drive's last point is the last communication point
    out = tmp_path / "F.csv"
    r = run([rig, drives["float"], "-o", out, "--duration", repr(steps * H)], timeout=120)
    assert r.returncode == 0, f"rig failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    print(r.stdout)
    rep = r.stdout

    # The report: how the loop was scheduled, its timing, the FMI costs. Only reported.
    report_value(r"^rig: scheduling: (SCHED_FIFO priority \d+|SCHED_FIFO not permitted .*)$", rep)
    report_value(r"^rig: memory: (mlockall\(MCL_CURRENT \| MCL_FUTURE\) locked|mlockall not permitted .*)$", rep)
    m = report_value(r"^rig: steps (\d+) of h = 0\.001 s \(1000 Hz\), simulated ([\d.]+) s, wall ([\d.]+) s$", rep)
    assert int(m.group(1)) == steps
    # Locked to the clock: it cannot finish before the last deadline (a loaded machine may make
    # it later, never earlier).
    assert float(m.group(3)) >= steps * H * 0.999, f"finished before its deadlines: {m.group(0)}"
    m = report_value(r"^rig: missed deadlines (\d+) of (\d+)$", rep)
    assert int(m.group(2)) == steps and 0 <= int(m.group(1)) <= steps
    report_value(r"^rig: wake-up jitter \(lateness after the deadline\) \[us\]: median [\d.]+, p99 [\d.]+, max [\d.]+$", rep)
    bins = [int(x) for x in re.findall(r"^rig:   jitter \S+(?: \S+)?\s+us: (\d+)$", rep, re.M)]
    assert len(bins) == 8 and sum(bins) == steps, f"histogram {bins} does not count {steps} periods"
    m = report_value(r"^rig: fmi2DoStep \[us\]: median ([\d.]+), p99 ([\d.]+), max ([\d.]+) \(period 1000 us\)$", rep)
    assert 0.0 < float(m.group(1)) <= float(m.group(2)) <= float(m.group(3))
    report_value(r"^rig: wrote .*F\.csv \(%d rows: t,F\)$" % (steps + 1), rep)

    t, F = read_csv(out)
    assert len(F) == steps + 1
    assert np.array_equal(t, np.round(np.arange(steps + 1) * H, 9))
    ref = fmpy_F(unpacked, zeta, steps)
    scale = np.max(np.abs(ref))
    assert scale > 1000.0, "no load: the drive did not move the vehicle"
    err = np.max(np.abs(F - ref)) / scale
    print(f"real-time rig vs fmpy (FLOATING_POINT drive): max |dF| / max |F| = {err:.3g}")
    assert err <= 1e-12, f"rig F differs from fmpy's by {err:.3g} of max |F|"


def test_short_integer_drive_matches_fmpy_and_realize(rig, unpacked, drives, tmp_path):
    zeta, F_realize = read_drive(drives["short"])
    steps = len(zeta) - 1
    out = tmp_path / "F.csv"
    r = run([rig, drives["short"], "-o", out, "--fast"])
    assert r.returncode == 0, f"rig failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    assert "rig: drive " in r.stdout and "SHORT_INTEGER, DELTA_T 0.001 s, %d points" % len(zeta) in r.stdout, r.stdout
    assert "missed deadlines" not in r.stdout  # --fast has none
    report_value(r"^rig: fmi2DoStep \[us\]: median [\d.]+", r.stdout)
    _, F = read_csv(out)
    assert len(F) == steps + 1

    scale = np.max(np.abs(F_realize))
    # rpc3-file returns float32 values (2^-24 relative of each zeta): agreement to 1e-6, not exactly.
    err_fmpy = np.max(np.abs(F - fmpy_F(unpacked, zeta, steps))) / scale
    assert err_fmpy <= 1e-6, f"rig vs fmpy: {err_fmpy:.3g}"
    # realize's F: the stationary response. The FMU starts at rest, so the two differ at first
    # (by a third of max |F|), then converge.
    k0 = int(round(TRANSIENT_S / H))
    err_start = np.max(np.abs(F[:k0] - F_realize[:k0])) / scale
    err_after = np.max(np.abs(F[k0:] - F_realize[k0:steps + 1])) / scale
    print(f"SHORT_INTEGER drive: rig vs fmpy {err_fmpy:.3g}; rig vs realize's F {err_start:.3g} in the first "
          f"{TRANSIENT_S} s, {err_after:.3g} after (of max |F| = {scale:.6g} N)")
    assert err_after <= REALIZE_TOL, f"after {TRANSIENT_S} s the rig's F is {err_after:.3g} of max |F| off realize's"
    assert err_start > err_after  # the transient is real: the check above compares something


def test_bad_drive_files_are_refused_by_name(rig, drives, tmp_path):
    # Truncated: the header says more data than the file has.
    cut = tmp_path / "cut.rsp"
    cut.write_bytes(drives["short"].read_bytes()[:-4096])
    r = run([rig, cut, "-o", tmp_path / "x.csv", "--fast"])
    assert r.returncode == 2 and re.search(r"cut\.rsp: truncated: FRAMES = \d+ ", r.stderr), r.stderr
    assert not (tmp_path / "x.csv").exists()
    # A valid RPC III file without the road channels.
    other = tmp_path / "other.rsp"
    rpc3.write(str(other), [rpc3.Channel("x", "m", dt=H, data=np.zeros(100))])
    r = run([rig, other, "--fast"])
    assert r.returncode == 2 and "other.rsp: no channel zeta_1" in r.stderr, r.stderr
    # Not an RPC III file at all.
    junk = tmp_path / "junk.rsp"
    junk.write_bytes(b"t,F\n" * 200)
    r = run([rig, junk, "--fast"])
    assert r.returncode == 2 and "junk.rsp: header entry 1 is" in r.stderr, r.stderr
    # Longer than the drive.
    r = run([rig, drives["short"], "--fast", "--duration", "60"])
    assert r.returncode == 2 and "--duration" in r.stderr, r.stderr


@pytest.mark.parametrize("datatype, n, omit_samples", [(float, 3072, True), (int, 3000, False)],
                         ids=["float_no_samples", "int_padded_last_group"])
def test_reads_drive_files_of_another_writer(rig, unpacked, tmp_path, datatype, n, omit_samples):
    """rpc3-file writes the drive (channels in another order, an extra channel first, groups of
    256 points, with or without SAMPLES); the rig must find zeta_1..zeta_6 by name and compute
    what fmpy computes from rpc3-file's own reading of the file."""
    t = np.arange(n) * H
    chans = [rpc3.Channel("load", "kN", dt=H, data=np.cos(t))]
    for k in (3, 1, 2, 6, 4, 5):
        chans.append(rpc3.Channel(f"zeta_{k}", "m", dt=H,
                                  data=0.004 * np.sin(2 * np.pi * (0.9 + 1.7 * k) * t + 0.3 * k)))
    path = tmp_path / "foreign.rsp"
    rpc3.write(str(path), chans, datatype=datatype, pts_per_group=256, omit_samples_param=omit_samples)
    zeta, _ = read_drive(path)
    steps = len(zeta) - 1
    out = tmp_path / "F.csv"
    r = run([rig, path, "-o", out, "--fast"])
    assert r.returncode == 0, f"rig failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    assert f"{len(zeta)} points" in r.stdout, r.stdout
    _, F = read_csv(out)
    ref = fmpy_F(unpacked, zeta, steps)
    err = np.max(np.abs(F - ref)) / np.max(np.abs(ref))
    # float: both readers give the file's float32 values exactly; int: rpc3-file rounds
    # count x SCALE to float32, the rig keeps it in double.
    assert err <= (1e-12 if datatype is float else 1e-6), f"rig vs fmpy: {err:.3g}"

