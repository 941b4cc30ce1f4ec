"""The x86_64-windows binary of the FMI 3.0 FMU runs under wine like FMI 2's (test_win64.py):
it exports every function of the official fmi3Functions.h, and tests/c/harness3.c built with
mingw-w64 and run under wine computes what the same harness computes on Linux.

Skipped as a whole only when KINGPIN_PLATFORMS excludes win64."""
import os
import re
from pathlib import Path

import fmpy
import pytest
from fmpy import read_model_description

from test_win64 import (OBJDUMP, REL_TOL, build_harnesses, compare_runs, dll_exports, non_system_imports,
                        require_tool, run, so_exports, unpack, wine_env)

ROOT = Path(__file__).resolve().parents[2]
FMU3 = ROOT / "target" / "fmu" / "TractorSemitrailer_fmi3.fmu"
HARNESS3_C = ROOT / "tests" / "c" / "harness3.c"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"

pytestmark = pytest.mark.skipif(
    "win64" not in os.environ.get("KINGPIN_PLATFORMS", "linux64 win64 aarch64").split(),
    reason="KINGPIN_PLATFORMS excludes win64",
)


def header_functions():
    """Every function fmi3Functions.h declares (its `#define fmi3X fmi3FullName(fmi3X)` lines)."""
    text = (FMI_HEADERS / "fmi3Functions.h").read_text()
    names = set(re.findall(r"#define\s+(fmi3\w+)\s+fmi3FullName\(", text))
    assert len(names) > 60, names
    return names


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory):
    return unpack(tmp_path_factory, FMU3, "win64_fmi3")


@pytest.fixture(scope="module")
def md(unpacked):
    return read_model_description(str(FMU3))


@pytest.fixture(scope="module")
def binaries(unpacked):
    dll = unpacked / "binaries" / "x86_64-windows" / "TractorSemitrailer.dll"
    so = unpacked / "binaries" / "x86_64-linux" / "TractorSemitrailer.so"
    assert dll.is_file() and so.is_file()
    return dll, so


@pytest.fixture(scope="module")
def harnesses(tmp_path_factory):
    return build_harnesses(tmp_path_factory, HARNESS3_C)


def test_both_binaries_export_every_fmi3_function_and_the_dll_only_system_dlls(binaries):
    require_tool(OBJDUMP)
    dll, so = binaries
    want = header_functions()
    win = {s for s in dll_exports(dll) if s.startswith("fmi3")}
    linux = {s for s in so_exports(so) if s.startswith("fmi3")}
    assert linux >= want, f".so misses {sorted(want - linux)}"
    assert win == linux
    assert not non_system_imports(dll)


ROAD = 0.005
SCENARIOS = {
    "source1": ({"road_source": 1}, {"v": 15.0},
                [(f"zeta_{i}", 0.0, ROAD, f, 0.4 * i) for i, f in enumerate((0.7, 1.9, 3.1, 5.3, 8.9, 12.7), 1)]),
    "source2": ({"road_source": 2}, {"v": 20.0}, [("zeta_1", 0.001, ROAD, 2.3, 0.2)]),
    "source3_time": ({"road_source": 3, "mode": 1, "seed": 7, "road_class": 4}, {"v": 20.0}, []),
    "source3_spectral": ({"road_source": 3, "mode": 2, "seed": 7, "road_class": 4}, {"v": 20.0}, []),
}


def harness3_args(md, name, steps=500):
    """The arguments of tests/c/harness3.c for scenario `name` over `steps` steps of 2 ms, value
    references from `md`, and the Float64 outputs it prints after t, in order."""
    integers, reals, inputs = SCENARIOS[name]
    vr = {v.name: v.valueReference for v in md.modelVariables}
    args = [md.coSimulation.modelIdentifier, md.instantiationToken, "-h", "2e-3", "-n", str(steps)]
    for n, x in integers.items():
        args += ["-i", f"{vr[n]}={x}"]
    for n, x in reals.items():
        args += ["-r", f"{vr[n]}={x!r}"]
    for n, off, amp, f, ph in inputs:
        args += ["-u", f"{vr[n]}={off!r},{amp!r},{f!r},{ph!r}"]
    printed = [v for v in md.modelVariables
               if v.type == "Float64" and v.causality in ("output", "calculatedParameter")]
    for v in printed:
        args += ["-o", str(v.valueReference)]
    return args, printed


@pytest.mark.parametrize("name", list(SCENARIOS))
def test_wine_matches_linux(md, unpacked, binaries, harnesses, name):
    require_tool("wine")
    args, printed = harness3_args(md, name)
    linux_exe, win_exe = harnesses
    lin = run([str(linux_exe), str(unpacked), *args])
    assert lin.returncode == 0, lin.stderr[-3000:]
    win = run(["wine", str(win_exe), str(unpacked), *args], env=wine_env())
    assert win.returncode == 0, win.stderr[-3000:]
    a = [[float(x) for x in line.split()] for line in lin.stdout.splitlines()[1:]]
    b = [[float(x) for x in line.split()] for line in win.stdout.splitlines()[1:]]
    assert lin.stdout.splitlines()[0] == win.stdout.splitlines()[0] == "version=3.0"
    assert len(a) == len(b) == 501
    compare_runs(f"FMI 3 {name}", ["t"] + [v.name for v in printed], a, b, REL_TOL, "linux", "windows")
