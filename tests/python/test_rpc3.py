"""RPC III drive files against an independent reader and writer: the PyPI package rpc3-file
(pinned in tests/requirements.txt) reads what `kingpin realize` writes, and the
library's reader reads what rpc3-file writes. Reference values come from the CLI's CSV drive
file (`kingpin realize`) and from numpy, never from the RPC writer itself."""
import math
import pathlib
import subprocess
import warnings

import numpy as np
import pytest
import rpc3
import rpc3.rpc3

from fmu_support import ROOT, delays

rpc3.rpc3.progressbar = False  # no tqdm bars in the test log
RELEASE = ROOT / "target" / "release"
TOOL = RELEASE / "examples" / "rpc3"
CHANNELS = ["zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total"]
UNITS = ["m"] * 6 + ["N", "N"]
ROAD = ["--road", "C", "--speed", "20", "--seed", "7"]  # one period, 51.25 s at 1 ms


def run(*args):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, check=False)
    return r.returncode, r.stdout, r.stderr


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    assert TOOL.exists(), f"{TOOL} is missing: cargo build --release --examples"
    d = tmp_path_factory.mktemp("rpc3")
    code, _, err = run(RELEASE / "kingpin", "realize", *ROAD, "-o", d / "drive.csv")
    assert code == 0, err
    for name, extra in [("drive.rsp", []), ("drive_float.rsp", ["--rpc-float"])]:
        code, out, err = run(RELEASE / "kingpin", "realize", *ROAD, *extra, "-o", d / name)
        assert code == 0, err
        assert not (d / (name + ".partial")).exists()
    csv = np.loadtxt(d / "drive.csv", delimiter=",", skiprows=1)
    assert (d / "drive.csv").read_text().splitlines()[0] == "t,zeta_1,F,F_total"
    return d, csv


def read(path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # e.g. "partially filled last group", "extra bytes"
        channels, params = rpc3.read(str(path))
    return channels, params


@pytest.mark.parametrize("name", ["drive.rsp", "drive_float.rsp"])
def test_independent_reader_reads_every_channel_name_unit_and_delta_t(files, name):
    d, csv = files
    channels, params = read(d / name)
    assert [c.name for c in channels] == CHANNELS
    assert [c.unit for c in channels] == UNITS
    assert all(c.dt == 0.001 for c in channels) and params["DELTA_T"] == 0.001
    assert params["FORMAT"] == "BINARY" and params["FILE_TYPE"] == "TIME_HISTORY"
    assert params["DATA_TYPE"] == ("FLOATING_POINT" if "float" in name else "SHORT_INTEGER")
    assert all(c.data.size == len(csv) == 51250 for c in channels)


def test_short_integer_values_are_the_csv_within_half_a_quantization_step(files):
    d, csv = files
    channels, params = read(d / "drive.rsp")
    assert params["INT_FULL_SCALE"] == 32752
    by_name = {c.name: c for c in channels}
    for col, name in [(1, "zeta_1"), (2, "F"), (3, "F_total")]:
        c, want = by_name[name], csv[:, col]
        scale = c.resolution  # SCALE.CHAN_n
        # SCALE from the peak: the peak is 32752 counts.
        assert scale == pytest.approx(np.abs(want).max() / 32752, rel=1e-9)
        # rpc3-file returns float32; the CSV prints 10 significant digits.
        tol = 0.5 * scale + np.abs(want) * (2.0**-24 + 5e-10)
        err = np.abs(c.data.astype(np.float64) - want)
        assert (err <= tol).all(), f"{name}: worst {err.max()} > {tol[err.argmax()]}"
        # and the step is really used: errors spread over the half step, not far below it.
        assert err.max() > 0.4 * scale


def test_floating_point_values_are_the_csv_exactly_as_f32(files):
    d, csv = files
    channels, _ = read(d / "drive_float.rsp")
    by_name = {c.name: c for c in channels}
    for col, name in [(1, "zeta_1"), (2, "F"), (3, "F_total")]:
        got, want = by_name[name].data, csv[:, col]
        assert got.dtype == np.float32
        # The f32 of the realization: within f32 rounding of the 10-digit CSV value.
        err = np.abs(got.astype(np.float64) - want)
        assert (err <= np.abs(want) * (2.0**-24 + 5e-10)).all(), name
        # Equal to the f32 of the CSV value except where the CSV's own rounding crosses an f32
        # rounding boundary (rare: the f32 grid is ~1e-7 relative, the CSV's ~1e-10).
        assert np.mean(got == want.astype(np.float32)) > 0.99, name


# One period on the realization's own grid: T / 2^14 with T = 51.25 s and 2^14 the smallest power
# of two >= 12 samples per period of the top line (K = 1025 lines; docs/realize.md). Every row is
# then a grid point, where the signal is the exact inverse FFT of its lines (no interpolation).
GRID_DT = 51.25 / 2**14


def test_axles_two_to_six_are_the_front_road_delayed_by_theta(tmp_path):
    """zeta_k(t) = zeta_1(t - theta_k): an exact fractional delay by FFT of the CSV's zeta_1 (one
    period of a periodic signal band-limited to 20 Hz, sampled on the grid), theta_k from the FMU's
    geometry (eqs. 26-30)."""
    args = [*ROAD, "--dt", repr(GRID_DT)]
    code, _, err = run(RELEASE / "kingpin", "realize", *args, "-o", tmp_path / "grid.csv")
    assert code == 0, err
    code, _, err = run(RELEASE / "kingpin", "realize", *args, "-o", tmp_path / "grid.rsp")
    assert code == 0, err
    z1 = np.loadtxt(tmp_path / "grid.csv", delimiter=",", skiprows=1)[:, 1]
    channels, _ = read(tmp_path / "grid.rsp")
    n = len(z1)
    assert n == 2**14
    spec = np.fft.rfft(z1)
    omega = 2 * np.pi * np.fft.rfftfreq(n, d=GRID_DT)
    theta = delays(20.0)
    for k in range(1, 6):
        want = np.fft.irfft(spec * np.exp(-1j * omega * theta[k]), n)
        c = channels[k]
        # Half a step of the file, rpc3-file's f32, and the CSV's 10 digits of zeta_1 (5e-10 of
        # its peak, which the periodic delay kernel amplifies by its Lebesgue constant, < 6 here).
        tol = 0.5 * c.resolution * (1 + 1e-9) + np.abs(want) * 2.0**-24 + 6 * 5e-10 * np.abs(z1).max()
        err = np.abs(c.data.astype(np.float64) - want)
        assert (err <= tol).all(), f"zeta_{k + 1}: {err.max()} > {tol[err.argmax()]}"
        assert np.abs(want - z1).max() > 1000 * c.resolution  # the delay is real, not zero


def dump(path):
    code, out, err = run(TOOL, "dump", path)
    return code, out, err


def parse_dump(out):
    lines = out.splitlines()
    dt = float(lines[0].split(",")[1])
    dtype = lines[1].split(",")[1]
    names, units = lines[2].split(","), lines[3].split(",")
    data = np.array([[float(x) for x in l.split(",")] for l in lines[5:]])
    return dt, dtype, names, units, data


@pytest.mark.parametrize("datatype", [int, float])
@pytest.mark.parametrize("omit_samples", [False, True])
def test_library_reader_reads_files_written_by_rpc3_file(tmp_path, datatype, omit_samples):
    rng = np.random.default_rng(11)
    n = 1000  # 4 groups of 256, the last one padded
    src = [
        rpc3.Channel("Load cell", "kN", dt=1 / 512, data=rng.normal(0, 3.0, n)),
        rpc3.Channel("disp", "mm", dt=1 / 512, data=np.linspace(-40, 25, n)),
        rpc3.Channel("acc", "m/s^2", dt=1 / 512, data=rng.uniform(-1e3, 1e3, n)),
    ]
    path = tmp_path / "other.rsp"
    rpc3.write(str(path), src, datatype=datatype, pts_per_group=256, omit_samples_param=omit_samples)
    code, out, err = dump(path)
    assert code == 0, err
    dt, dtype, names, units, data = parse_dump(out)
    assert dt == 1 / 512
    assert dtype == ("SHORT_INTEGER" if datatype is int else "FLOATING_POINT")
    assert names == ["Load cell", "disp", "acc"] and units == ["kN", "mm", "m/s^2"]
    # Without SAMPLES every point of the frames is data (rpc3-file pads with the last value).
    assert len(data) == (1024 if omit_samples else n)
    theirs, _ = rpc3.read(str(path), strip=False)
    for i, c in enumerate(theirs):
        # rpc3-file's float32 of count * SCALE (or of the stored f32) is the f32 of our f64 value.
        np.testing.assert_array_equal(data[: len(c.data), i].astype(np.float32), c.data[: len(data)])
        if datatype is float:
            np.testing.assert_array_equal(data[:n, i], src[i].data.astype(np.float32))
        else:
            assert np.abs(data[:n, i] - src[i].data).max() <= 0.5 * c.resolution * (1 + 1e-9)
        if omit_samples:
            assert (data[n:, i] == data[n - 1, i]).all()


def test_library_reader_rejects_truncated_and_corrupted_foreign_files_by_name(tmp_path):
    src = [rpc3.Channel("x", "m", dt=0.01, data=np.sin(np.arange(3000) * 0.01))]
    path = tmp_path / "other.rsp"
    rpc3.write(str(path), src, pts_per_group=1024)
    good = path.read_bytes()
    bad = tmp_path / "bad.rsp"
    bad.write_bytes(good[: len(good) - 100])
    code, _, err = dump(bad)
    assert code == 2
    assert "bad.rsp: truncated" in err and f"data record {(len(good) - 100) // 512 + 1}" in err, err
    # DELTA_T's value replaced by text.
    i = good.index(b"DELTA_T")
    corrupt = bytearray(good)
    corrupt[i + 32 : i + 128] = b"abc".ljust(96, b"\0")
    bad.write_bytes(bytes(corrupt))
    code, _, err = dump(bad)
    assert code == 2 and "DELTA_T" in err, err


# Every command that writes a time history follows one rule (docs/cli.md, "Time histories"): a
# name ending in .rsp, .tim or .drv, or --format rpc3, is RPC III (SHORT_INTEGER, FLOATING_POINT
# with --rpc-float), any other name is CSV. `simulate -o X.rsp` wrote CSV text into the .rsp.
# The reference is each command's own CSV, read by numpy; the RPC III files by rpc3-file.
SIMULATE = ["--road", "C", "--speed", "20", "--seed", "7", "--duration", "5"]
TIME_HISTORIES = {
    "simulate": (["zeta_1", "F", "F_total"] + [f"N_{i}" for i in range(1, 7)], ["m"] + ["N"] * 8),
    "drive": (CHANNELS, UNITS),
}
OUTPUTS = [
    # name, extra flags, DATA_TYPE (None: CSV), TIME_TYPE
    ("h.rsp", [], "SHORT_INTEGER", "RESPONSE"),
    ("h.TIM", ["--rpc-float"], "FLOATING_POINT", "RESPONSE"),
    ("h.drv", [], "SHORT_INTEGER", "DRIVE"),
    ("h.bin", ["--format", "rpc3"], "SHORT_INTEGER", "RESPONSE"),
    ("h.txt", [], None, None),
    ("h", [], None, None),
]


@pytest.fixture(scope="module")
def time_histories(tmp_path_factory):
    d = tmp_path_factory.mktemp("time_histories")
    # 400 m of a random walk at dx = 0.05 m (about class C) for drive.
    rng = np.random.default_rng(5)
    x = np.arange(8000) * 0.05
    z = np.cumsum(rng.uniform(-2.75e-3, 2.75e-3, x.size))
    profile = d / "road.csv"
    np.savetxt(profile, np.column_stack([x, z]), delimiter=",", header="x,z", comments="", fmt="%.17g")
    args = {"simulate": SIMULATE, "drive": ["--profile", profile, "--speed", "20"]}
    csvs, runs = {}, {}
    for cmd in TIME_HISTORIES:
        for name, extra, _, _ in [("h.csv", [], None, None)] + OUTPUTS:
            runs[cmd, name] = run(RELEASE / "kingpin", cmd, *args[cmd], *extra, "-o", d / f"{cmd}_{name}")
        code, _, err = runs[cmd, "h.csv"]
        assert code == 0, err
        csvs[cmd] = np.loadtxt(d / f"{cmd}_h.csv", delimiter=",", skiprows=1)
    return d, csvs, runs


@pytest.mark.parametrize("cmd", sorted(TIME_HISTORIES))
@pytest.mark.parametrize("name,extra,data_type,time_type", OUTPUTS)
def test_every_time_history_is_rpc3_for_an_rpc3_name_and_csv_otherwise(
    time_histories, cmd, name, extra, data_type, time_type
):
    d, csvs, runs = time_histories
    path, csv = d / f"{cmd}_{name}", csvs[cmd]
    names, units = TIME_HISTORIES[cmd]
    code, _, err = runs[cmd, name]
    assert code == 0, err
    assert not (d / f"{cmd}_{name}.partial").exists()
    if data_type is None:
        assert path.read_bytes() == (d / f"{cmd}_h.csv").read_bytes()
        assert path.read_text().splitlines()[0] == ",".join(["t"] + names)
        return
    assert not path.read_bytes().startswith(b"t,"), "CSV text in an RPC III file"
    channels, params = read(path)
    assert params["FORMAT"] == "BINARY" and params["FILE_TYPE"] == "TIME_HISTORY"
    assert params["DATA_TYPE"] == data_type and params["TIME_TYPE"] == time_type
    assert params["DELTA_T"] == 0.001
    assert [c.name for c in channels] == names and [c.unit for c in channels] == units
    for i, c in enumerate(channels):
        want = csv[:, 1 + i]  # the CSV's shortest round-trip text: the f64 itself
        assert c.data.size == len(csv)
        if data_type == "FLOATING_POINT":
            np.testing.assert_array_equal(c.data, want.astype(np.float32), err_msg=c.name)
        else:
            # Half a step of the channel's scale (its peak is 32752 counts), and rpc3-file's f32.
            scale = c.resolution
            assert scale == pytest.approx(np.abs(want).max() / 32752, rel=1e-9), c.name
            err = np.abs(c.data.astype(np.float64) - want)
            assert (err <= 0.5 * scale * (1 + 1e-9) + np.abs(want) * 2.0**-24).all(), c.name


@pytest.mark.parametrize("cmd", sorted(TIME_HISTORIES))
def test_rpc_float_with_a_csv_name_is_refused_and_writes_nothing(time_histories, cmd, tmp_path):
    d, _, _ = time_histories
    args = {"simulate": SIMULATE, "drive": ["--profile", d / "road.csv", "--speed", "20"]}
    path = tmp_path / "h.csv"
    code, stdout, err = run(RELEASE / "kingpin", cmd, *args[cmd], "--rpc-float", "-o", path)
    assert code == 2 and stdout == ""
    assert err.startswith(f"kingpin {cmd}: --rpc-float: only for RPC III output"), err
    assert not path.exists() and not (tmp_path / "h.csv.partial").exists()
