"""valgrind memcheck of the FMI 3.0 edge of the packaged binary: tests/c/robust_cycles3.c runs
whole FMI 3 life cycles (instantiate -> initialize -> steps -> FMU state round trip -> refused
calls -> reset -> free), the FMI 3 twin of test_robust_valgrind.py."""
import os
import pathlib
import subprocess
import zipfile

import fmpy
import pytest
from fmpy import read_model_description

from fmu_support import ROOT
from valgrind_support import VALGRIND, memcheck, summary

CODE = pathlib.Path(os.path.dirname(fmpy.__file__)) / "c-code"
FMU3 = ROOT / "target" / "fmu" / "TractorSemitrailer_fmi3.fmu"


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    assert FMU3.is_file(), f"{FMU3} missing: run ./packaging/build_fmu.sh"
    d = tmp_path_factory.mktemp("cycles3")
    with zipfile.ZipFile(FMU3) as z:
        z.extractall(d / "fmu")
    exe = d / "robust_cycles3"
    cmd = ["gcc", "-std=c99", "-D_DEFAULT_SOURCE", "-O1", "-g", "-Wall", "-Wextra", "-Werror",
           "-I", str(CODE), str(ROOT / "tests" / "c" / "robust_cycles3.c"), "-o", str(exe), "-ldl", "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    so = d / "fmu" / "binaries" / "x86_64-linux" / "TractorSemitrailer.so"
    return exe, so, read_model_description(str(FMU3)).instantiationToken


def test_cycles_run_natively_with_exactly_the_expected_errors(setup):
    exe, so, token = setup
    r = subprocess.run([str(exe), str(so), token, "200"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    s = summary(r.stdout)
    # One refused instantiation every 5th cycle, five refused calls in each other cycle.
    assert s["cycles"] == 200 and s["steps"] == 160 * 20
    assert s["errors"] == s["expected_errors"] == 40 + 5 * 160


@pytest.mark.parametrize("keep_loaded", [True, False], ids=["kept-loaded", "dlclose"])
def test_valgrind_no_errors_and_no_leaks(setup, keep_loaded):
    require_valgrind()
    exe, so, token = setup
    errors, lost, log = memcheck([exe, so, token], 20, keep_loaded=keep_loaded)
    assert errors == 0, log[-6000:]
    assert lost == {"definitely": 0, "indirectly": 0, "possibly": 0}, log[-6000:]


def test_valgrind_leak_check_sees_a_leaked_instance(setup):
    # Negative control: the harness leaks its first instance (no fmi3FreeInstance), which the
    # same check must report, so the zero above is a measurement.
    require_valgrind()
    exe, so, token = setup
    errors, lost, log = memcheck([exe, so, token], 2, keep_loaded=True, leak_control=True)
    assert errors == 0, log[-6000:]
    assert lost["definitely"] + lost["indirectly"] + lost["possibly"] > 10_000, lost


def require_valgrind():
    if VALGRIND is None:
        if os.environ.get("CI") == "true":
            pytest.fail("valgrind is not installed (required under CI=true)")
        pytest.skip("valgrind is not installed")
