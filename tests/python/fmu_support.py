"""Helpers shared by the FMU tests: the packaged FMU, instances with a recording logger, and
reference values from the core's command-line tools (never from the FMU itself)."""
import csv
import functools
import io
import math
import os
import pathlib
import subprocess

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "TractorSemitrailer.fmu"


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


def csv_rows(text):
    return list(csv.DictReader(io.StringIO(text)))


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
