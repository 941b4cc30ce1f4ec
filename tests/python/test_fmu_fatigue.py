"""The FMU's calculated parameter DEL_dirlik (vr 314) and its parameters k_SN, N_ref, T_DEL
(1102-1104): equal to the library's spectral fatigue (examples/fatigue.rs `spectral`, the
function `kingpin fatigue` will call) to 1e-12 relative; a damper sweep changes it; bad
values are refused with the parameter's name. The FMU must be built first
(KINGPIN_PLATFORMS=linux64 ./packaging/build_fmu.sh) and the example in release mode."""
import subprocess

import pytest
from fmpy.fmi1 import FMICallException

from fmu_support import ROOT, csv_rows, initialized, instance, start, vr

TOOL = ROOT / "target" / "release" / "examples" / "fatigue"
HEADER = "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb"


def library(road, v, *extra):
    assert TOOL.exists(), f"{TOOL} is missing: cargo build --release --examples"
    r = subprocess.run(
        [str(TOOL), "spectral", "--road", road, "--speed", repr(float(v)), *map(str, extra)],
        capture_output=True, text=True, check=False,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0] == HEADER
    (row,) = csv_rows(r.stdout)
    return row


def fmu_del(reals=None, integers=None):
    fmu = initialized(reals=reals, integers=integers)
    try:
        return fmu.getReal([vr("DEL_dirlik")])[0]
    finally:
        fmu.terminate()
        fmu.freeInstance()


def test_variables_and_defaults():
    assert vr("DEL_dirlik") == 314
    assert [vr(n) for n in ["k_SN", "N_ref", "T_DEL"]] == [1102, 1103, 1104]
    assert (start("k_SN"), start("N_ref"), start("T_DEL")) == (5.0, 1e6, 3600.0)


@pytest.mark.parametrize(
    "road_class, letter, v, k, n_ref, t",
    [(3, "C", 20.0, 5.0, 1e6, 3600.0), (2, "B", 5.0, 3.0, 2e6, 600.0), (4, "D", 25.0, 8.0, 1e7, 36_000.0)],
)
def test_del_dirlik_equals_the_library(road_class, letter, v, k, n_ref, t):
    got = fmu_del(reals={"v": v, "k_SN": k, "N_ref": n_ref, "T_DEL": t}, integers={"road_class": road_class})
    row = library(letter, v, "--k", k, "--n-ref", n_ref, "--duration", t)
    want = float(row["DEL_dirlik"])
    assert want > 0 and abs(got / want - 1) < 1e-12, (got, want)
    assert float(row["k"]) == k and float(row["duration"]) == t


def test_defaults_are_one_hour_k5_one_million_cycles():
    got = fmu_del(reals={"v": 20.0})
    want = float(library("C", 20.0)["DEL_dirlik"])
    assert abs(got / want - 1) < 1e-12
    # The DEL scales as (T/N_ref)^(1/k): 10 h is 10^(1/5) times the DEL of 1 h.
    ten_h = fmu_del(reals={"v": 20.0, "T_DEL": 36_000.0})
    assert abs(ten_h / got / 10 ** 0.2 - 1) < 1e-12


def test_damper_sweep_changes_del_dirlik():
    """A master sweeping the tractor's rear-axle damper c_3 (the axle under the fifth wheel)
    reads the damage directly (each value equal to the library's for that c_3)."""
    c3 = start("c_3")
    dels = []
    for f in [0.25, 0.5, 1.0, 2.0, 4.0]:
        got = fmu_del(reals={"v": 20.0, "c_3": f * c3})
        want = float(library("C", 20.0, "--set", f"c_3={f * c3!r}")["DEL_dirlik"])
        assert abs(got / want - 1) < 1e-12
        dels.append(got)
    assert len(set(dels)) == len(dels), dels
    # Over a 16x range of damping the DEL moves by more than 10 %; stiffer damping than the
    # default passes more of the road's high frequencies.
    assert max(dels) / min(dels) > 1.1 and dels[2] < dels[3] < dels[4], dels


@pytest.mark.parametrize("name, bad", [("k_SN", 0.0), ("k_SN", -5.0), ("N_ref", 0.0), ("T_DEL", -1.0)])
def test_bad_values_are_refused_naming_the_parameter(name, bad):
    fmu = instance()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setReal([vr(name)], [bad])
    assert any(name in m and "> 0" in m for m in fmu.log.errors()), fmu.log.messages
    fmu.freeInstance()


def test_out_of_range_del_fails_only_when_read():
    """k_SN = 400 overflows every double: initialization still succeeds (nothing else needs the
    DEL), reading DEL_dirlik is an error naming it, sigma_F still reads."""
    fmu = initialized(reals={"k_SN": 400.0})
    assert fmu.getReal([vr("sigma_F")])[0] > 0
    with pytest.raises(FMICallException):
        fmu.getReal([vr("DEL_dirlik")])
    assert any("DEL_dirlik" in m for m in fmu.log.errors()), fmu.log.messages
    fmu.terminate()
    fmu.freeInstance()
