"""The FMI 3.0 FMU (target/fmu/TractorSemitrailer_fmi3.fmu): contents, fmpy validation and
simulation, equality with the FMI 2.0 FMU in every road source and mode, and a C program built
against the official FMI 3.0 headers (the ones fmpy ships)."""
import math
import os
import pathlib
import subprocess
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from fmu_support import ROOT, core_h_F, fmu_path

FMU3 = ROOT / "target" / "fmu" / "TractorSemitrailer_fmi3.fmu"
FMI_HEADERS = pathlib.Path(fmpy.__file__).parent / "c-code"
HARNESS3_C = ROOT / "tests" / "c" / "harness3.c"
HARNESS2_C = ROOT / "tests" / "c" / "harness.c"

# FMI 2 without input derivatives and FMI 3 run the same arithmetic (to 1e-12 relative).
REL_TOL = 1e-12


def fmu3_path():
    assert FMU3.exists(), f"{FMU3} is missing: run ./packaging/build_fmu.sh first"
    return str(FMU3)


def test_fmpy_validates_the_fmi3_fmu():
    assert validate_fmu(fmu3_path()) == []


def test_archive_layout_same_documentation_and_committed_description():
    with zipfile.ZipFile(fmu3_path()) as z3, zipfile.ZipFile(fmu_path()) as z2:
        names = set(z3.namelist())
        assert {"modelDescription.xml", "binaries/x86_64-linux/TractorSemitrailer.so",
                "documentation/index.html"} <= names
        if "binaries/win64/TractorSemitrailer.dll" in z2.namelist():
            assert "binaries/x86_64-windows/TractorSemitrailer.dll" in names
            assert (z3.read("binaries/x86_64-windows/TractorSemitrailer.dll")
                    == z2.read("binaries/win64/TractorSemitrailer.dll"))
        assert z3.read("documentation/index.html") == z2.read("documentation/index.html")
        assert (z3.read("binaries/x86_64-linux/TractorSemitrailer.so")
                == z2.read("binaries/linux64/TractorSemitrailer.so"))
        xml = z3.read("modelDescription.xml").decode()
    assert xml == (ROOT / "modelDescription" / "fmi3" / "modelDescription.xml").read_text()


def test_same_variables_units_and_references_as_fmi2():
    md2 = read_model_description(fmu_path())
    md3 = read_model_description(fmu3_path())
    assert md3.fmiVersion == "3.0" and md3.instantiationToken == md2.guid
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
    v3 = {v.name: v for v in md3.modelVariables}
    assert v3["time"].causality == "independent" and v3["time"].valueReference == 0
    for v in md2.modelVariables:
        w = v3[v.name]
        assert (w.valueReference, w.type, w.causality, w.variability) == (
            v.valueReference, types[v.type], v.causality, v.variability), v.name
        assert (w.unit, w.displayUnit) == (v.unit, v.displayUnit), v.name
        assert w.start == v.start, v.name
    assert len(md3.modelVariables) == len(md2.modelVariables) + 1
    cs = md3.coSimulation
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.maxOutputDerivativeOrder == 0
    assert not cs.providesIntermediateUpdate and not cs.hasEventMode
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate


@pytest.mark.parametrize("start", [
    {"road_source": 3},
    {"road_source": 3, "road_generator": 2},
    {"road_source": 3, "mode": 2},
    {"road_source": 3, "road_class": 4, "v": 25.0, "tire_liftoff": True, "gap_c_2": 0.03},
])
def test_fmpy_simulates_the_fmi3_fmu_like_the_fmi2_fmu(start):
    """Without inputs fmpy drives both editions identically: the same F at every point."""
    kw = dict(start_values=start, output=["F", "F_total", "z_T"], step_size=1e-3, output_interval=1e-3,
              stop_time=3.0)
    r3 = fmpy.simulate_fmu(fmu3_path(), **kw)
    r2 = fmpy.simulate_fmu(fmu_path(), **kw)
    assert len(r3) == len(r2) == 3001
    for name in ["F", "F_total", "z_T"]:
        assert np.all(np.isfinite(r3[name]))
        scale = np.max(np.abs(r2[name]))
        assert scale > 0
        assert np.max(np.abs(r3[name] - r2[name])) <= REL_TOL * scale, name


def _slave(cls, path, md, name):
    d = extract(path)
    if cls is FMU3Slave:
        s = cls(guid=md.instantiationToken, unzipDirectory=d,
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    else:
        s = cls(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=name)
    s.instantiate()
    return s


@pytest.mark.parametrize("road_source,axles,v", [(1, 6, 25.0), (2, 1, 20.0)])
def test_fmi2_without_derivatives_and_fmi3_give_the_same_f_with_inputs(road_source, axles, v):
    md2 = read_model_description(fmu_path())
    md3 = read_model_description(fmu3_path())
    vr = {x.name: x.valueReference for x in md2.modelVariables}
    a = _slave(FMU2Slave, fmu_path(), md2, "two")
    b = _slave(FMU3Slave, fmu3_path(), md3, "three")
    a.setupExperiment(startTime=0.0)
    a.enterInitializationMode()
    b.enterInitializationMode(startTime=0.0)
    a.setInteger([vr["road_source"]], [road_source])
    b.setInt32([vr["road_source"]], [road_source])
    a.setReal([vr["v"]], [v])
    b.setFloat64([vr["v"]], [v])
    a.exitInitializationMode()
    b.exitInitializationMode()
    zeta = [vr[f"zeta_{k + 1}"] for k in range(axles)]
    t, h = 0.0, 2e-3
    F2, F3 = [], []
    for n in range(1500):
        u = [0.01 * math.sin(2 * math.pi * (0.8 + 1.7 * k) * t + k) for k in range(axles)]
        a.setReal(zeta, u)
        b.setFloat64(zeta, u)
        a.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        b.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t = (n + 1) * h
        F2.append(a.getReal([vr["F"]])[0])
        F3.append(b.getFloat64([vr["F"]])[0])
    a.terminate(); a.freeInstance()
    b.terminate(); b.freeInstance()
    F2, F3 = np.array(F2), np.array(F3)
    assert np.max(np.abs(F2)) > 100.0
    assert np.max(np.abs(F3 - F2)) <= REL_TOL * np.max(np.abs(F2))


@pytest.fixture(scope="module")
def unpacked3(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmi3") / "unpacked fmu"
    with zipfile.ZipFile(fmu3_path()) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="module")
def harness3(tmp_path_factory):
    """tests/c/harness3.c, C99 with warnings as errors, against the official FMI 3.0 headers."""
    assert (FMI_HEADERS / "fmi3FunctionTypes.h").is_file()
    exe = tmp_path_factory.mktemp("h3") / "harness3"
    cmd = ["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS}", str(HARNESS3_C),
           "-o", str(exe), "-ldl", "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return exe


def _run(exe, directory, token, *args):
    r = subprocess.run([str(exe), str(directory), "TractorSemitrailer", token, *args],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    lines = r.stdout.splitlines()
    return lines[0], np.array([[float(x) for x in line.split()] for line in lines[1:]])


def test_c_program_against_the_official_fmi3_headers_runs_a_scenario(unpacked3, harness3):
    """tests/c/harness3.c drives the FMU; physics and the spectral core, not the FMU, say what
    comes out. A uniform 1 cm lift under all six axles: the vehicle rests on it lifted rigidly,
    no dynamic force. A 2 Hz sine of 1 cm under the front axle (road_source 2, 20 m/s): the
    steady-state amplitude of F is 0.01 |H_F(2 Hz)| (eq. 62). The held input lags by h/2, which
    changes the phase, not the amplitude; sampling a 2 Hz sine every 1 ms finds its peak to
    1 - cos(pi f h) = 2e-5."""
    md = read_model_description(fmu3_path())
    vr = {x.name: x.valueReference for x in md.modelVariables}
    args = ["-h", "1e-3", "-n", "3000", "-i", f"{vr['road_source']}=1", "-o", str(vr["F"]),
            "-o", str(vr["z_T"]), "-o", str(vr["time"])]
    for k in range(1, 7):
        args += ["-u", f"{vr[f'zeta_{k}']}=0.01,0,0,0"]
    head, rows = _run(harness3, unpacked3, md.instantiationToken, *args)
    assert head == "version=3.0"
    t, F, zT, time = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3]
    assert np.max(np.abs(t - time)) < 1e-9  # the FMU adds up h, the harness multiplies
    assert np.max(np.abs(zT - 0.01)) < 1e-12
    assert np.max(np.abs(F)) < 1e-6

    f, v = 2.0, 20.0
    args = ["-h", "1e-3", "-n", "10000", "-i", f"{vr['road_source']}=2", "-r", f"{vr['v']}={v!r}",
            "-u", f"{vr['zeta_1']}=0,0.01,{f!r},0", "-o", str(vr["F"])]
    _, rows = _run(harness3, unpacked3, md.instantiationToken, *args)
    F = rows[rows[:, 0] >= 5.0, 1]
    amp = 0.5 * (np.max(F) - np.min(F))
    (h_F,) = core_h_F(v, [f])
    assert amp == pytest.approx(0.01 * abs(h_F), rel=2e-3)


def test_c_program_fmi3_equals_the_fmi2_harness_without_derivatives(unpacked3, harness3, tmp_path):
    """The same C scenario through both editions: tests/c/harness.c (FMI 2, no -d) and
    tests/c/harness3.c give the same outputs to 1e-12 relative."""
    exe2 = tmp_path / "harness2"
    r = subprocess.run(["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS}",
                        str(HARNESS2_C), "-o", str(exe2), "-ldl", "-lm"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    d2 = tmp_path / "fmi2"
    with zipfile.ZipFile(fmu_path()) as z:
        z.extractall(d2)
    md2 = read_model_description(fmu_path())
    vr = {x.name: x.valueReference for x in md2.modelVariables}
    for source, inputs in [(1, range(1, 7)), (2, [1]), (3, [])]:
        args = ["-h", "2e-3", "-n", "1000", "-i", f"{vr['road_source']}={source}", "-r", f"{vr['v']}=22.5"]
        for k in inputs:
            args += ["-u", f"{vr[f'zeta_{k}']}=0,0.005,{0.9 + k},{0.3 * k}"]
        for name in ["F", "F_total", "z_T", "road_6"]:
            args += ["-o", str(vr[name])]
        _, y2 = _run(exe2, d2, md2.guid, *args)
        _, y3 = _run(harness3, unpacked3, md2.guid, *args)
        assert y2.shape == y3.shape
        scale = np.max(np.abs(y2), axis=0)
        assert np.all(np.abs(y3 - y2) <= REL_TOL * np.maximum(scale, 1e-300)), f"road_source {source}"
