"""valgrind memcheck of the packaged FMU binary: tests/c/robust_cycles.c runs whole life cycles
(instantiate -> initialize -> steps -> FMU state round trip -> refused calls -> free). The long run
(10,000 cycles) and its result are in docs/robustness.md; this is the short version."""
import os
import pathlib
import subprocess

import fmpy
import pytest

from fmu_support import ROOT, unzip_dir
from valgrind_support import VALGRIND, memcheck, summary

CODE = pathlib.Path(os.path.dirname(fmpy.__file__)) / "c-code"
SO = pathlib.Path(unzip_dir()) / "binaries" / "linux64" / "TractorSemitrailer.so"
# Under CI=true valgrind must be there (tests/setup_tools.sh installs it): a missing tool fails
# the run instead of skipping the memory checks.
if VALGRIND is None and os.environ.get("CI") == "true":
    pytest.fail("valgrind is not installed, and CI=true requires the memory checks "
                "(tests/setup_tools.sh installs it)", pytrace=False)


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    exe = tmp_path_factory.mktemp("cycles") / "robust_cycles"
    cmd = ["gcc", "-std=c99", "-D_DEFAULT_SOURCE", "-O1", "-g", "-Wall", "-Wextra", "-Werror",
           "-I", str(CODE), "-I", str(ROOT / "include"), str(ROOT / "tests" / "c" / "robust_cycles.c"),
           "-o", str(exe), "-ldl", "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return exe


def test_cycles_run_natively_with_exactly_the_expected_errors(harness):
    r = subprocess.run([str(harness), str(SO), "300"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    s = summary(r.stdout)
    assert s["cycles"] == 300 and s["steps"] == 300 * 20
    # One refused fmi2Instantiate every 5th cycle, five refused calls per cycle, nothing else.
    assert s["errors"] == s["expected_errors"] == 300 // 5 + 5 * 300


@pytest.mark.skipif(VALGRIND is None, reason="valgrind is not installed")
@pytest.mark.parametrize("keep_loaded,cycles", [(True, 40), (False, 20)], ids=["kept-loaded", "dlclose"])
def test_valgrind_no_errors_and_no_leaks(harness, keep_loaded, cycles):
    # With dlclose too: the library keeps no heap memory of its own (the variable table and the
    # GUID are compiled in), so unloading it leaves nothing behind, however often a host
    # loads it.
    errors, lost, log = memcheck([harness, SO], cycles, keep_loaded=keep_loaded)
    assert errors == 0, log[-6000:]
    assert lost == {"definitely": 0, "indirectly": 0, "possibly": 0}, log[-6000:]


@pytest.mark.skipif(VALGRIND is None, reason="valgrind is not installed")
def test_valgrind_leak_check_sees_a_leaked_instance(harness):
    # Negative control: the harness leaks its last instance (no fmi2FreeInstance), which the
    # same check must report, so the zero above is a measurement.
    errors, lost, log = memcheck([harness, SO], 2, keep_loaded=True, leak_control=True)
    assert errors == 0, log[-6000:]
    assert lost["definitely"] + lost["indirectly"] + lost["possibly"] > 10_000, lost
