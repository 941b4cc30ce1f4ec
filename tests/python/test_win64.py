"""The win64 binary of the two-platform FMU: what it links, what it exports, and that it computes
what the linux64 binary computes.

Both binaries are driven by the same C harness (tests/c/harness.c), built with gcc for Linux and
with mingw-w64 for Windows and run under wine. The harness gets value references and the GUID
from modelDescription.xml (read here with fmpy), never from magic numbers.

Needs the cross toolchain of packaging/setup_cross.sh (run by tests/run_all.sh). Skipped as a
whole only when KINGPIN_PLATFORMS excludes win64 (quick local linux-only builds).
"""

import math
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import fmpy
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("KINGPIN_FMU", ROOT / "target" / "fmu" / "TractorSemitrailer.fmu"))
HARNESS_C = ROOT / "tests" / "c" / "harness.c"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"  # the official FMI 2.0 headers fmpy ships
OBJDUMP = "x86_64-w64-mingw32-objdump"
MINGW_GCC = "x86_64-w64-mingw32-gcc"

# Linux vs Windows: same Rust code, same x86-64 SSE2 floating point; only libm (exp, sin, ...)
# may differ in the last bits.
REL_TOL = 1e-9

pytestmark = pytest.mark.skipif(
    "win64" not in os.environ.get("KINGPIN_PLATFORMS", "linux64 win64 aarch64").split(),
    reason="KINGPIN_PLATFORMS excludes win64",
)

# Every function of the FMI 2.0 common and co-simulation APIs (standard 2.0.x, sections 2.1, 4.2).
FMI2_CS_FUNCTIONS = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
}

# DLLs present on every Windows installation (system32); anything else would have to ship with
# the FMU. Matched case-insensitively against the import table.
SYSTEM_DLLS = re.compile(
    r"(kernel32|kernelbase|ntdll|msvcrt|ucrtbase|advapi32|bcrypt|bcryptprimitives|userenv|ws2_32"
    r"|user32|shell32|ole32|oleaut32|dbghelp|secur32|crypt32|api-ms-win-(core|crt)-[a-z0-9-]+)\.dll"
)


def wine_env():
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env["WINEDEBUG"] = "-all"
    env["WINEDLLOVERRIDES"] = "mscoree,mshtml="  # never offer the mono/gecko installers
    env.setdefault("WINEPREFIX", str(Path.home() / ".wine-kingpin"))  # as setup_cross.sh
    return env


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, **kw)


def require_tool(name):
    if shutil.which(name) is None:
        pytest.fail(f"{name} not found: run packaging/setup_cross.sh (tests/run_all.sh does)")


def unpack(tmp_path_factory, fmu, name):
    """`fmu` extracted into a fresh folder whose path holds a space: the resource URI the harness
    passes is then percent-encoded (%20), and each binary must decode it."""
    if not fmu.is_file():
        pytest.fail(f"{fmu} missing: build it with ./packaging/build_fmu.sh")
    d = tmp_path_factory.mktemp(name) / "unpacked fmu"
    with zipfile.ZipFile(fmu) as zf:
        zf.extractall(d)
    return d


# ---- fixtures ------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def md():
    if not FMU.is_file():
        pytest.fail(f"{FMU} missing: build it with ./packaging/build_fmu.sh")
    return read_model_description(str(FMU))


@pytest.fixture(scope="module")
def model_id(md):
    return md.coSimulation.modelIdentifier


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory):
    return unpack(tmp_path_factory, FMU, "win64")


@pytest.fixture(scope="module")
def dll(unpacked, model_id):
    p = unpacked / "binaries" / "win64" / f"{model_id}.dll"
    if not p.is_file():
        pytest.fail(f"the FMU has no {p.relative_to(unpacked)}: build it with "
                    "KINGPIN_PLATFORMS='linux64 win64' ./packaging/build_fmu.sh")
    return p


@pytest.fixture(scope="module")
def so(unpacked, model_id):
    p = unpacked / "binaries" / "linux64" / f"{model_id}.so"
    assert p.is_file(), f"the FMU has no {p.relative_to(unpacked)}"
    return p


def build_harnesses(tmp_path_factory, source):
    """The C harness `source` built for both platforms (gcc for Linux, mingw-w64 for Windows),
    against the official FMI headers fmpy ships: the two executables."""
    require_tool(MINGW_GCC)
    out = tmp_path_factory.mktemp(source.stem)
    linux, win = out / source.stem, out / f"{source.stem}.exe"
    flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS}", str(source)]
    for cmd in (["gcc", *flags, "-o", str(linux), "-ldl", "-lm"],
                [MINGW_GCC, *flags, "-o", str(win)]):
        r = run(cmd)
        assert r.returncode == 0, f"{' '.join(cmd)} failed:\n{r.stderr}"
    return linux, win


@pytest.fixture(scope="module")
def harnesses(tmp_path_factory):
    return build_harnesses(tmp_path_factory, HARNESS_C)


# ---- import table and exports --------------------------------------------------------------


def imported_dlls(path):
    r = run([OBJDUMP, "-p", str(path)])
    assert r.returncode == 0, r.stderr
    return re.findall(r"DLL Name:\s*(\S+)", r.stdout)


def non_system_imports(path):
    return [name for name in imported_dlls(path) if not SYSTEM_DLLS.fullmatch(name.lower())]


def test_fmu_carries_both_platforms(md, dll, so):
    r = run([OBJDUMP, "-f", str(dll)])
    assert "file format pei-x86-64" in r.stdout, r.stdout + r.stderr
    r = run(["file", "-b", str(so)]) if shutil.which("file") else None
    if r is not None:
        assert "ELF 64-bit" in r.stdout and "x86-64" in r.stdout, r.stdout


def test_dll_imports_only_system_dlls(dll):
    require_tool(OBJDUMP)
    imports = imported_dlls(dll)
    assert any(n.lower() == "kernel32.dll" for n in imports), f"import table not read: {imports}"
    bad = non_system_imports(dll)
    assert not bad, (f"{dll.name} imports DLLs that Windows does not ship: {bad} "
                     "(libgcc/winpthread must be linked statically, see .cargo/config.toml)")


def test_import_check_catches_mingw_runtime_dlls(tmp_path):
    """The check above can fail: a DLL linked the default mingw way (shared libgcc, winpthread)
    is rejected by it."""
    require_tool(OBJDUMP)
    posix_gcc = MINGW_GCC + "-posix"
    require_tool(posix_gcc)
    src = tmp_path / "bad.c"
    src.write_text(
        "#include <pthread.h>\n"
        "static void *run(void *p) { return p; }\n"
        "__declspec(dllexport) int fmi2Bad(__int128 a, __int128 b) {\n"
        "  pthread_t t; pthread_create(&t, 0, run, 0); pthread_join(t, 0);\n"
        "  return (int)(a / b); }\n")
    bad_dll = tmp_path / "bad.dll"
    r = run([posix_gcc, "-O2", "-shared", "-shared-libgcc", str(src), "-o", str(bad_dll),
             "-lwinpthread"])
    assert r.returncode == 0, r.stderr
    bad = {n.lower() for n in non_system_imports(bad_dll)}
    assert bad == {"libwinpthread-1.dll", "libgcc_s_seh-1.dll"}, bad


def dll_exports(path):
    r = run([OBJDUMP, "-p", str(path)])
    assert r.returncode == 0, r.stderr
    m = re.search(r"\[Ordinal/Name Pointer\] Table\n(.*?)(?:\n\s*\n|\Z)", r.stdout, re.S)
    assert m, f"no export table in {path}"
    return set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)$", m.group(1), re.M))


def so_exports(path, nm="nm"):
    r = run([nm, "-D", "--defined-only", str(path)])
    assert r.returncode == 0, r.stderr
    return {parts[-1] for parts in (line.split() for line in r.stdout.splitlines())
            if len(parts) >= 3 and parts[-2] in ("T", "t", "W", "i")}


def test_dll_exports_the_same_fmi2_symbols_as_so(dll, so):
    require_tool(OBJDUMP)
    win, linux = dll_exports(dll), so_exports(so)
    win_fmi2 = {s for s in win if s.startswith("fmi2")}
    linux_fmi2 = {s for s in linux if s.startswith("fmi2")}
    assert linux_fmi2 >= FMI2_CS_FUNCTIONS, f".so misses {sorted(FMI2_CS_FUNCTIONS - linux_fmi2)}"
    assert win_fmi2 == linux_fmi2, (f"only in .dll: {sorted(win_fmi2 - linux_fmi2)}; "
                                    f"only in .so: {sorted(linux_fmi2 - win_fmi2)}")
    # Nothing else leaks out of the DLL (GNU ld exports every symbol, runtime ones included,
    # when no export list is given).
    assert win == linux, f"only in .dll: {sorted(win - linux)[:20]}; only in .so: {sorted(linux - win)[:20]}"


# ---- the same scenario on both platforms ---------------------------------------------------


def variable(md, name):
    for v in md.modelVariables:
        if v.name == name:
            return v
    return None


def allowed_values(v):
    """The values an Integer/Enumeration variable admits per modelDescription: enumeration items,
    or [min, max] (None where unbounded)."""
    t = v.declaredType
    if v.type == "Enumeration":
        return {int(item.value) for item in t.items}
    lo = v.min if v.min is not None else (t.min if t is not None else None)
    hi = v.max if v.max is not None else (t.max if t is not None else None)
    return (None if lo is None else int(lo), None if hi is None else int(hi))


def supports(md, name, value):
    v = variable(md, name)
    if v is None:
        return False, f"modelDescription has no variable {name!r}"
    allowed = allowed_values(v)
    if isinstance(allowed, set):
        ok = value in allowed
        shown = sorted(allowed)
    else:
        lo, hi = allowed
        ok = (lo is None or lo <= value) and (hi is None or value <= hi)
        shown = f"[{lo}, {hi}]"
    return ok, f"{name} = {value} is not among the values modelDescription declares ({shown})"


ROAD = 0.005  # [m] sine amplitude of the road inputs


class Scenario:
    def __init__(self, name, integers, reals, inputs=(), required=True, h=2e-3, steps=500):
        self.name = name
        self.integers = integers  # name -> value, set with fmi2SetInteger
        self.reals = reals        # name -> value, set with fmi2SetReal
        self.inputs = inputs      # (name, offset, amplitude, f [Hz], phase [rad])
        self.required = required  # False: skipped if modelDescription lacks the capability
        self.h, self.steps = h, steps


SCENARIOS = [
    # Six independent road inputs with first-order hold, at a non-default speed.
    Scenario("source1_time", {"road_source": 1, "mode": 1}, {"v": 15.0},
             inputs=[(f"zeta_{i}", 0.0, ROAD, f, 0.4 * i)
                     for i, f in enumerate((0.7, 1.9, 3.1, 5.3, 8.9, 12.7), start=1)]),
    # Front-axle input only, delayed internally to axles 2..6; 1 s covers the longest delay.
    Scenario("source2_time", {"road_source": 2, "mode": 1}, {"v": 20.0},
             inputs=[("zeta_1", 0.001, ROAD, 2.3, 0.2)]),
    # The internal seeded generator, integrated in the time domain.
    Scenario("source3_time", {"road_source": 3, "mode": 1, "seed": 7, "road_class": 4},
             {"v": 20.0}, required=False),
    # Spectral IDFT playback of the same seeded realization.
    Scenario("source3_spectral", {"road_source": 3, "mode": 2, "seed": 7, "road_class": 4},
             {"v": 20.0}, required=False),
]


def harness_args(md, sc, canInterpolate):
    def vr(name):
        v = variable(md, name)
        assert v is not None, f"modelDescription has no variable {name!r} (scenario {sc.name})"
        return v.valueReference

    args = [md.coSimulation.modelIdentifier, md.guid, "-h", repr(sc.h), "-n", str(sc.steps)]
    for name, value in sc.integers.items():
        if name == "mode" and variable(md, "mode") is None and value == 1:
            continue  # an FMU without the mode parameter only does time-domain integration
        args += ["-i", f"{vr(name)}={value}"]
    for name, value in sc.reals.items():
        args += ["-r", f"{vr(name)}={value!r}"]
    for name, offset, amp, f, phase in sc.inputs:
        args += ["-u", f"{vr(name)}={offset!r},{amp!r},{f!r},{phase!r}"]
    if sc.inputs and canInterpolate:
        args.append("-d")
    printed = [v for v in md.modelVariables
               if v.type == "Real" and v.causality in ("output", "calculatedParameter")]
    for v in printed:
        args += ["-o", str(v.valueReference)]
    return args, ["t"] + [v.name for v in printed]


def skip_unsupported(md, sc):
    """Fails (a required scenario) or skips when modelDescription does not declare the
    road_source or mode that scenario `sc` sets; an FMU without a mode parameter passes with
    mode 1 (it only integrates in the time domain)."""
    for name, value in sc.integers.items():
        if name in ("road_source", "mode"):
            ok, why = supports(md, name, value)
            if not ok and name == "mode" and value == 1 and variable(md, "mode") is None:
                continue
            if not ok:
                if sc.required:
                    pytest.fail(why)
                pytest.skip(why)


def compare_runs(what, columns, ref_rows, rows, rel_tol, ref_platform, platform):
    """Asserts that every column of `rows` (the run on `platform`) is finite and within `rel_tol`
    of `ref_rows` (the run on `ref_platform`), relative to the column's largest magnitude over the
    run (a column that is zero throughout must be zero in both), and that F moves: a run in
    which nothing moves would compare nothing."""
    worst = (0.0, "all bit-identical")
    for j, name in enumerate(columns):
        a, b = [r[j] for r in ref_rows], [r[j] for r in rows]
        assert all(math.isfinite(x) for x in a + b), f"{what} {name}: non-finite values"
        scale = max(max(abs(x) for x in a), max(abs(x) for x in b))
        diff = max(abs(x - y) for x, y in zip(a, b))
        if scale == 0.0:
            assert diff == 0.0
            continue
        rel = diff / scale
        assert rel <= rel_tol, (f"{what} {name}: {platform} differs from {ref_platform} by {rel:.3g} "
                                f"of max |{name}|")
        worst = max(worst, (rel, name), key=lambda w: w[0])
    F = [r[columns.index("F")] for r in ref_rows]
    assert max(F) - min(F) > 0.0, f"F is constant ({F[0]}) in {what}: no dynamics ran"
    print(f"{what}: {len(columns) - 1} outputs x {len(ref_rows)} points, max relative difference "
          f"{worst[0]:.3g} ({worst[1]}), F range {min(F):.6g}..{max(F):.6g} N")


def parse(stdout):
    lines = stdout.splitlines()
    assert lines and lines[0].startswith("version="), stdout[:500]
    return lines[0].strip(), [[float(x) for x in line.split()] for line in lines[1:]]


@pytest.mark.parametrize("sc", SCENARIOS, ids=[s.name for s in SCENARIOS])
def test_wine_matches_linux(md, unpacked, dll, so, harnesses, sc):
    skip_unsupported(md, sc)
    require_tool("wine")
    linux_exe, win_exe = harnesses
    args, columns = harness_args(md, sc, md.coSimulation.canInterpolateInputs)

    lin = run([str(linux_exe), str(unpacked), *args])
    assert lin.returncode == 0, f"linux harness failed ({lin.returncode}):\n{lin.stderr[-3000:]}"
    win = run(["wine", str(win_exe), str(unpacked), *args], env=wine_env())
    assert win.returncode == 0, (f"wine harness failed ({win.returncode}; is the wine prefix set up by "
                                 f"packaging/setup_cross.sh?):\n{win.stderr[-3000:]}")

    lin_head, lin_rows = parse(lin.stdout)
    win_head, win_rows = parse(win.stdout)
    assert lin_head == "version=2.0 platform=default", lin_head
    assert win_head == lin_head
    assert len(lin_rows) == len(win_rows) == sc.steps + 1
    assert all(len(r) == len(columns) for r in lin_rows + win_rows)
    compare_runs(sc.name, columns, lin_rows, win_rows, REL_TOL, "linux", "windows")


# ---- the FMU as a whole --------------------------------------------------------------------


def test_validate_fmu_two_platforms(md, dll):
    assert validate_fmu(str(FMU)) == []


def test_model_description_is_the_committed_one():
    """One modelDescription.xml (and so one GUID) for both binaries: the packaged file is the
    committed one, unchanged by the win64 build."""
    committed = ROOT / "modelDescription" / "modelDescription.xml"
    assert committed.is_file(), f"{committed} missing"
    with zipfile.ZipFile(FMU) as zf:
        assert zf.read("modelDescription.xml") == committed.read_bytes()
