"""The aarch64-linux binary of both FMUs: what it is, what it links and exports, and that it
computes what the linux64 binary computes.

The C harnesses (tests/c/harness.c for FMI 2, harness3.c for FMI 3) are cross-compiled with
aarch64-linux-gnu-gcc and run under qemu-user (qemu-aarch64 -L /usr/aarch64-linux-gnu) against
binaries/aarch64-linux/TractorSemitrailer.so taken straight from the unpacked .fmu; the same
harness source built with gcc runs the linux64 / x86_64-linux binary. Value references and the
GUID / instantiation token come from modelDescription.xml (read with fmpy).

Needs the cross toolchain of packaging/setup_cross.sh (run by tests/run_all.sh). Skipped as a
whole only when KINGPIN_PLATFORMS excludes aarch64.
"""

import os
import re
import shutil
from pathlib import Path

import fmpy
import pytest
from fmpy import read_model_description

import test_fmu3_win64 as fmi3_cases
from test_win64 import (SCENARIOS, compare_runs, harness_args, parse, require_tool, run, skip_unsupported,
                        so_exports, unpack)

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("KINGPIN_FMU", ROOT / "target" / "fmu" / "TractorSemitrailer.fmu"))
FMU3 = ROOT / "target" / "fmu" / "TractorSemitrailer_fmi3.fmu"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"  # the official FMI 2.0 / 3.0 headers fmpy ships
CROSS_GCC = "aarch64-linux-gnu-gcc"
READELF = "aarch64-linux-gnu-readelf"
NM = "aarch64-linux-gnu-nm"
QEMU = "qemu-aarch64"
SYSROOT = "/usr/aarch64-linux-gnu"  # libc6-arm64-cross: the arm64 ld.so and libc qemu loads
# FMI 2.0.4 §2.3: linux64 means x86-64; other platforms use FMI 3.0's platform tuple.
PLATFORM_DIR = "aarch64-linux"

# x86-64 vs aarch64: the same Rust code in IEEE double; rustc never contracts a*b+c into an FMA
# unless asked, so only libm (exp, sin, ... of two glibc ports) may differ in the last bits.
REL_TOL = 1e-12

# What the .so may load: glibc's own libraries and libgcc's unwinder, nothing to ship with it.
ALLOWED_NEEDED = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-aarch64.so.1"}

pytestmark = pytest.mark.skipif(
    "aarch64" not in os.environ.get("KINGPIN_PLATFORMS", "linux64 win64 aarch64").split(),
    reason="KINGPIN_PLATFORMS excludes aarch64",
)


def qemu(cmd):
    require_tool(QEMU)
    return run([QEMU, "-L", SYSROOT, *cmd])


@pytest.fixture(scope="module")
def md():
    return read_model_description(str(FMU))


@pytest.fixture(scope="module")
def md3():
    return read_model_description(str(FMU3))


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory):
    return unpack(tmp_path_factory, FMU, "aarch64_fmi2")


@pytest.fixture(scope="module")
def unpacked3(tmp_path_factory):
    return unpack(tmp_path_factory, FMU3, "aarch64_fmi3")


def binary(unpacked, folder, model_id="TractorSemitrailer"):
    p = unpacked / "binaries" / folder / f"{model_id}.so"
    if not p.is_file():
        pytest.fail(f"the FMU has no {p.relative_to(unpacked)}: build it with "
                    "KINGPIN_PLATFORMS='linux64 win64 aarch64' ./packaging/build_fmu.sh")
    return p


@pytest.fixture(scope="module")
def harnesses(tmp_path_factory):
    """tests/c/harness.c and harness3.c, each built for x86-64 (gcc) and aarch64 (cross gcc)."""
    require_tool(CROSS_GCC)
    out = tmp_path_factory.mktemp("harness_aarch64")
    built = {}
    for src in ("harness", "harness3"):
        flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS}",
                 str(ROOT / "tests" / "c" / f"{src}.c"), "-ldl", "-lm"]
        for cc, arch in (("gcc", "x86_64"), (CROSS_GCC, "aarch64")):
            exe = out / f"{src}_{arch}"
            r = run([cc, *flags, "-o", str(exe)])
            assert r.returncode == 0, f"{cc} {src}.c failed:\n{r.stderr}"
            built[src, arch] = exe
    return built


# ---- the binary itself ---------------------------------------------------------------------


def elf_header(path):
    require_tool(READELF)
    r = run([READELF, "-h", str(path)])
    assert r.returncode == 0, r.stderr
    return dict(re.findall(r"^\s*([A-Za-z ]+?):\s+(.*?)\s*$", r.stdout, re.M))


def test_both_fmus_carry_the_same_aarch64_shared_object(unpacked, unpacked3):
    so2, so3 = binary(unpacked, PLATFORM_DIR), binary(unpacked3, PLATFORM_DIR)
    h = elf_header(so2)
    assert h["Class"] == "ELF64" and h["Machine"] == "AArch64", h
    assert h["Type"].startswith("DYN"), h
    assert so2.read_bytes() == so3.read_bytes(), "FMI 2 and FMI 3 archives carry different aarch64 builds"
    # linux64 stays the x86-64 binary (FMI 2.0.4 §2.3); the ARM one never lands there.
    assert elf_header(binary(unpacked, "linux64"))["Machine"].startswith("Advanced Micro Devices X86-64")


def test_needs_only_glibc_and_libgcc(unpacked):
    r = run([READELF, "-d", str(binary(unpacked, PLATFORM_DIR))])
    assert r.returncode == 0, r.stderr
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", r.stdout))
    assert "libc.so.6" in needed, f"dynamic section not read: {r.stdout[:500]}"
    assert needed <= ALLOWED_NEEDED, f"loads libraries beyond glibc/libgcc: {sorted(needed - ALLOWED_NEEDED)}"


def test_exports_the_same_symbols_as_linux64(unpacked):
    require_tool(NM)
    arm = so_exports(binary(unpacked, PLATFORM_DIR), nm=NM)
    x86 = so_exports(binary(unpacked, "linux64"))
    assert len({s for s in arm if s.startswith("fmi2")}) >= 34
    assert len({s for s in arm if s.startswith("fmi3")}) > 60
    assert arm == x86, f"only on aarch64: {sorted(arm - x86)[:20]}; only on x86-64: {sorted(x86 - arm)[:20]}"


# ---- the same scenarios on both architectures ----------------------------------------------


def compare(columns, x86_rows, arm_rows, steps, what):
    assert len(x86_rows) == len(arm_rows) == steps + 1, what
    compare_runs(what, columns, x86_rows, arm_rows, REL_TOL, "x86-64", "aarch64")


@pytest.mark.parametrize("sc", SCENARIOS, ids=[s.name for s in SCENARIOS])
def test_fmi2_qemu_matches_linux64(md, unpacked, harnesses, sc):
    skip_unsupported(md, sc)
    binary(unpacked, PLATFORM_DIR)
    args, columns = harness_args(md, sc, md.coSimulation.canInterpolateInputs)
    x86 = run([str(harnesses["harness", "x86_64"]), str(unpacked), *args])
    assert x86.returncode == 0, f"x86-64 harness failed ({x86.returncode}):\n{x86.stderr[-3000:]}"
    arm = qemu([str(harnesses["harness", "aarch64"]), str(unpacked), *args])
    assert arm.returncode == 0, f"aarch64 harness under qemu failed ({arm.returncode}):\n{arm.stderr[-3000:]}"
    x86_head, x86_rows = parse(x86.stdout)
    arm_head, arm_rows = parse(arm.stdout)
    assert x86_head == arm_head == "version=2.0 platform=default"
    compare(columns, x86_rows, arm_rows, sc.steps, f"FMI 2 {sc.name}")


@pytest.mark.parametrize("name", list(fmi3_cases.SCENARIOS))
def test_fmi3_qemu_matches_x86_64_linux(md3, unpacked3, harnesses, name):
    binary(unpacked3, PLATFORM_DIR)
    steps = 500
    args, printed = fmi3_cases.harness3_args(md3, name, steps)
    x86 = run([str(harnesses["harness3", "x86_64"]), str(unpacked3), *args])
    assert x86.returncode == 0, x86.stderr[-3000:]
    arm = qemu([str(harnesses["harness3", "aarch64"]), str(unpacked3), *args])
    assert arm.returncode == 0, arm.stderr[-3000:]
    assert x86.stdout.splitlines()[0] == arm.stdout.splitlines()[0] == "version=3.0"
    rows = [[[float(x) for x in line.split()] for line in out.stdout.splitlines()[1:]] for out in (x86, arm)]
    compare(["t"] + [v.name for v in printed], rows[0], rows[1], steps, f"FMI 3 {name}")


def test_an_x86_64_binary_does_not_load_on_aarch64(unpacked, harnesses, md):
    """Why the ARM binary may not go into binaries/linux64 and why an importer that looks there on
    ARM (fmpy 0.3.32 for FMI 2, docs/platforms.md) fails: the harness built for aarch64, pointed at
    the x86-64 .so through a copy of the FMU whose aarch64-linux folder holds it, cannot load it."""
    wrong = unpacked.parent / "wrong arch"
    shutil.copytree(unpacked, wrong)
    shutil.copy(binary(unpacked, "linux64"), wrong / "binaries" / PLATFORM_DIR / "TractorSemitrailer.so")
    args, _ = harness_args(md, SCENARIOS[1], False)
    arm = qemu([str(harnesses["harness", "aarch64"]), str(wrong), *args])
    assert arm.returncode == 3, (arm.returncode, arm.stderr[-2000:])
    assert "dlopen" in arm.stderr, arm.stderr[-2000:]


# ---- the C++ rig example, built for ARM ----------------------------------------------------

CROSS_GXX = "aarch64-linux-gnu-g++"
KINGPIN = ROOT / "target" / "release" / "kingpin"


def test_rig_example_cross_built_for_aarch64_computes_the_x86_64_F(unpacked, tmp_path):
    """examples/rig built by CMake with the cross g++ against binaries/aarch64-linux (what a
    rig on an ARM board builds) and run under qemu gives the F of the same example built for
    x86-64 against binaries/linux64, from the same drive file."""
    require_tool(CROSS_GXX)
    if shutil.which("cmake") is None:
        pytest.fail("cmake not found: run tests/setup_tools.sh (tests/run_all.sh does)")
    assert KINGPIN.exists(), f"{KINGPIN} is missing: cargo build --release --locked --bins"
    drive = tmp_path / "drive.rsp"
    r = run([str(KINGPIN), "realize", "--road", "C", "--speed", "20", "--seed", "3", "--duration", "5",
             "--rpc-float", "-o", str(drive)])
    assert r.returncode == 0, r.stderr
    cross = ["-DCMAKE_SYSTEM_NAME=Linux", "-DCMAKE_SYSTEM_PROCESSOR=aarch64", f"-DCMAKE_CXX_COMPILER={CROSS_GXX}"]
    F = {}
    for arch, folder, extra in (("x86_64", "linux64", []), ("aarch64", PLATFORM_DIR, cross)):
        build = tmp_path / f"build_{arch}"
        r = run(["cmake", "-S", str(ROOT / "examples" / "rig"), "-B", str(build), *extra,
                 f"-DFMI2_INCLUDE_DIR={FMI_HEADERS}", f"-DKINGPIN_LIBRARY={binary(unpacked, folder)}",
                 "-DKINGPIN_RIG_WERROR=ON"])
        assert r.returncode == 0, f"cmake ({arch}) failed:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
        r = run(["cmake", "--build", str(build), "-j1"])
        assert r.returncode == 0, f"build ({arch}) failed:\n{r.stdout[-3000:]}\n{r.stderr[-2000:]}"
        exe = build / "kingpin_rig"
        assert elf_header(exe)["Machine"].startswith("AArch64" if arch == "aarch64" else "Advanced Micro Devices X86-64")
        out = tmp_path / f"F_{arch}.csv"
        cmd = [str(exe), str(drive), "-o", str(out), "--fast"]
        r = qemu(cmd) if arch == "aarch64" else run(cmd)
        assert r.returncode == 0, f"rig ({arch}) failed:\n{r.stdout}\n{r.stderr[-2000:]}"
        lines = out.read_text().splitlines()
        assert lines[0] == "t,F" and len(lines) == 5001, (lines[0], len(lines))
        F[arch] = [float(line.split(",")[1]) for line in lines[1:]]
    scale = max(abs(x) for x in F["x86_64"])
    assert scale > 1000.0
    diff = max(abs(a - b) for a, b in zip(F["x86_64"], F["aarch64"]))
    print(f"rig example: aarch64 (qemu) vs x86-64, 5000 points: max |dF| / max |F| = {diff / scale:.3g}")
    assert diff <= REL_TOL * scale, f"aarch64 rig differs by {diff / scale:.3g} of max |F|"
