"""Helpers shared by the FMU tests: the packaged FMU, instances with a recording logger, and
reference values from the core's command-line tools (never from the FMU itself)."""
import csv
import functools
import io
import math
import os
import pathlib
import subprocess

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "TractorSemitrailer.fmu"
KINGPIN = ROOT / "target" / "release" / "kingpin"


def fmu_path():
    assert FMU.exists(), f"{FMU} is missing: run ./packaging/build_fmu.sh first"
    return str(FMU)


@functools.lru_cache(maxsize=None)
def model_description():
    return read_model_description(fmu_path())


@functools.lru_cache(maxsize=None)
def unzip_dir():
    return extract(fmu_path())


@functools.lru_cache(maxsize=None)
def _vrs():
    return {v.name: v.valueReference for v in model_description().modelVariables}


def vr(name):
    return _vrs()[name]


def start(name):
    return float(next(v for v in model_description().modelVariables if v.name == name).start)


class Log:
    """Records (status, category, message) of every logger call."""

    def __init__(self):
        self.messages = []
        self._cb = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._cb

    def _log(self, env, name, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def errors(self):
        return [m for s, c, m in self.messages if s == 3]


def instance(name="test", log=None, logging_on=False):
    md = model_description()
    log = log or Log()
    fmu = FMU2Slave(
        guid=md.guid, unzipDirectory=unzip_dir(), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
    )
    fmu.instantiate(callbacks=log.callbacks, loggingOn=logging_on)
    fmu.log = log
    return fmu


def initialized(road_source=1, reals=None, integers=None, log=None):
    fmu = instance(log=log)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr("road_source")], [road_source])
    for n, x in (integers or {}).items():
        fmu.setInteger([vr(n)], [x])
    for n, x in (reals or {}).items():
        fmu.setReal([vr(n)], [x])
    fmu.exitInitializationMode()
    return fmu


def cargo_bin(name, *args):
    """stdout of a binary of this workspace (kingpin, fmu-gen; built in release mode like the FMU)."""
    r = subprocess.run(
        ["cargo", "run", "--release", "--locked", "--quiet", "--bin", name, "--", *args],
        cwd=ROOT, capture_output=True, text=True, check=False,
    )
    assert r.returncode == 0, f"{name} {' '.join(args)} failed: {r.stderr}"
    return r.stdout


def kingpin_cli(*args, ok=True):
    """`kingpin ARGS` of this workspace's release build, the completed process (text); with `ok`
    it must succeed."""
    assert KINGPIN.exists(), f"{KINGPIN} is missing: cargo build --release --locked --bins"
    r = subprocess.run([str(KINGPIN), *map(str, args)], capture_output=True, text=True, check=False)
    if ok:
        assert r.returncode == 0, f"kingpin {args}: {r.stderr}"
    return r


def random_walk_profile(path, n, dx=0.05, seed=7):
    """A class-C-like profile written to `path` as CSV x,z: n heights every dx m, a random walk
    of 0.5 mm steps (numpy, seeded: class C has sigma_z of a few mm over 100 m waves)."""
    z = np.cumsum(np.random.default_rng(seed).normal(0, 5e-4, n))
    with open(path, "w") as f:
        f.write("x,z\n")
        for i, zi in enumerate(z):
            f.write(f"{i * dx!r},{float(zi)!r}\n")
    return path


def csv_rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def assert_fmu_matches_simulate(result, rows, tire_forces):
    """The FMU's `result` (fmpy) equals the CSV `rows` of `kingpin simulate` at every time both
    hold: F to 1e-9 of max |F|, each of `tire_forces` (N_1..N_6) to 1e-9 of max(|N_i|, 1e4 N),
    at more than 1000 common times. Returns max |F| of `rows`."""
    by_t = {round(float(x["t"]), 9): x for x in rows}
    scale = max(abs(float(x["F"])) for x in rows)
    compared = 0
    for i, t in enumerate(result["time"]):
        x = by_t.get(round(float(t), 9))
        if x is None:
            continue
        compared += 1
        assert abs(result["F"][i] - float(x["F"])) <= 1e-9 * scale, t
        for name in tire_forces:
            assert abs(result[name][i] - float(x[name])) <= 1e-9 * max(abs(float(x[name])), 1e4), (t, name)
    assert compared > 1000
    return scale


def delays(v):
    """theta_1..theta_6 of eqs. (26)-(30) from the FMU's length parameters (start values)."""
    L = {n: start(n) for n in ["L_1S", "L_S2", "L_23", "L_SB", "L_B4", "L_4T", "L_T5", "L_56"]}
    L_12 = L["L_1S"] + L["L_S2"]
    d4 = L["L_1S"] + L["L_SB"] + L["L_B4"]
    d = [0.0, L_12, L_12 + L["L_23"], d4, d4 + L["L_4T"] + L["L_T5"], d4 + L["L_4T"] + L["L_T5"] + L["L_56"]]
    return [x / v for x in d]


def core_h_F(v, freqs):
    """The spectral core's H_F(i*2*pi*f) at speed v, eq. (62), as complex numbers."""
    rows = csv_rows(cargo_bin("fmu-gen", "hf", repr(float(v)), ",".join(repr(float(f)) for f in freqs)))
    return [complex(float(r["re"]), float(r["im"])) for r in rows]
