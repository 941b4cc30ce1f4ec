"""`kingpin compress` (damage-preserving test compression) against an independent rainflow
counter, the PyPI package `rainflow` 3.2.0 (extract_cycles, residue as half cycles), and an
independent RPC III reader, the PyPI package rpc3-file.

The drives come from `kingpin realize` at --dt 0.01 s (f_max = 20 Hz needs dt <= 0.025 s; 1 ms
would make the 2 h mission 7.2e6 rows for no gain in what is tested): 1 h of road B and 1 h of
road D at 20 m/s, concatenated (the second hour's t shifted by 3600 s), and 1 h of road D.
Needs target/release/kingpin (cargo build --release --bins).
"""
import math
import re
import subprocess
import warnings

import numpy as np
import pytest
import rainflow
import rpc3
import rpc3.rpc3

from fmu_support import ROOT

rpc3.rpc3.progressbar = False
KINGPIN = ROOT / "target" / "release" / "kingpin"
KS = (3, 5, 8)
DT = 0.01


def run(*args):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, check=False)
    return r.returncode, r.stdout, r.stderr


def sum_n_sk(x, k):
    """sum n dF^k by the `rainflow` package, residue half cycles included."""
    return sum(n * r**k for r, _, n, _, _ in rainflow.extract_cycles(np.asarray(x, float)))


def load(path):
    with open(path) as f:
        header = f.readline().strip()
    return header, np.loadtxt(path, delimiter=",", skiprows=1)


def realize(path, road, seed, duration=3600, extra=()):
    code, _, err = run(KINGPIN, "realize", "--road", road, "--speed", "20", "--seed", seed,
                       "--duration", duration, "--dt", DT, *extra, "-o", path)
    assert code == 0, err


@pytest.fixture(scope="module")
def drives(tmp_path_factory):
    assert KINGPIN.exists(), f"{KINGPIN} is missing: cargo build --release --bins"
    d = tmp_path_factory.mktemp("compress")
    realize(d / "b.csv", "B", 1)
    realize(d / "d.csv", "D", 2)
    header, b = load(d / "b.csv")
    _, dd = load(d / "d.csv")
    dd = dd.copy()
    dd[:, 0] += 3600.0
    m = np.vstack([b, dd])
    with open(d / "mission.csv", "w") as f:
        f.write(header + "\n")
        for row in m:
            f.write("%.9f,%.9e,%.9e,%.9e\n" % tuple(row))
    return d


def report(err):
    """The numbers of the report on stderr."""
    m = re.search(r": ([0-9.]+) s -> ([0-9.]+) s \(ratio ([0-9.]+), ([0-9.]+) s saved\), "
                  r"(\d+) of (\d+) windows kept, (\d+) splices", err)
    assert m, err
    t_in, t_out, ratio, saved = map(float, m.groups()[:4])
    kept = {}
    for line in re.findall(r"damage kept: (\S+): (.*)", err):
        name, parts = line
        for k, v in re.findall(r"k=(\S+) ([0-9.]+)", parts):
            kept[(name, float(k))] = float(v)
    return dict(t_in=t_in, t_out=t_out, ratio=ratio, saved=saved, splices=int(m.group(7)), kept=kept)


def steps(x):
    return np.max(np.abs(np.diff(x))), np.max(np.abs(np.diff(x, 2)))


def assert_smooth(before, after, names):
    for j, name in enumerate(names):
        s1, s2 = steps(after[:, j])
        i1, i2 = steps(before[:, j])
        assert s1 <= i1 and s2 <= i2, f"{name}: |dx| {s1} vs {i1}, |d2x| {s2} vs {i2}"


def test_mission_b_then_d_is_at_least_twice_shorter_keeping_95_percent_of_F(drives):
    d = drives
    code, out, err = run(KINGPIN, "compress", d / "mission.csv", "-o", d / "mission_c.csv",
                         "--channel", "F", "--csv")
    assert code == 0, err
    header, m = load(d / "mission.csv")
    header_c, c = load(d / "mission_c.csv")
    assert header_c == header
    assert len(m) / len(c) >= 2.0, (len(m), len(c))
    # The output's time is uniform from the input's start.
    assert np.allclose(c[:, 0], m[0, 0] + DT * np.arange(len(c)), atol=1e-6)
    r = report(err)
    assert abs(r["t_out"] - len(c) * DT) < 1e-6 and abs(r["t_in"] - len(m) * DT) < 1e-6
    rows = [line.split(",") for line in out.splitlines()[1:]]
    for k in KS:
        kept = sum_n_sk(c[:, 2], k) / sum_n_sk(m[:, 2], k)
        assert kept >= 0.95, (k, kept)
        # The report's fresh count is the independent counter's, to the CSV's 10 digits.
        assert abs(r["kept"][("F", float(k))] - kept) < 2e-4, (k, kept, r["kept"])
        row = next(x for x in rows if x[0] == "F" and float(x[1]) == k)
        assert abs(float(row[4]) - kept) < 1e-6 * k, (row, kept)
    assert_smooth(m[:, 1:], c[:, 1:], header.split(",")[1:])
    print(f"mission B+D: {r['t_in']} s -> {r['t_out']} s, ratio {r['ratio']}, kept {r['kept']}")


def test_stationary_road_d_reports_the_time_saved_at_95_percent(drives):
    d = drives
    code, _, err = run(KINGPIN, "compress", d / "d.csv", "-o", d / "d_c.csv", "--channel", "F",
                       "--curve")
    assert code == 0, err
    r = report(err)
    _, x = load(d / "d.csv")
    _, c = load(d / "d_c.csv")
    assert abs(r["t_in"] - len(x) * DT) < 1e-6 and abs(r["t_out"] - len(c) * DT) < 1e-6
    assert abs(r["saved"] - (r["t_in"] - r["t_out"])) < 2e-3
    assert abs(r["ratio"] - r["t_in"] / r["t_out"]) < 2e-3
    for k in KS:
        assert sum_n_sk(c[:, 2], k) / sum_n_sk(x[:, 2], k) >= 0.95
    # The curve: duration grows with the damage kept, 1.00 keeps all of it.
    curve = [(float(a), float(b)) for a, b in re.findall(r"curve: keep ([0-9.]+): ([0-9.]+) s", err)]
    assert [a for a, _ in curve] == [0.8, 0.85, 0.9, 0.95, 1.0]
    durations = [b for _, b in curve]
    assert durations == sorted(durations) and durations[3] == r["t_out"], curve
    print(f"stationary road D, 1 h: {r['saved']} s saved at 95 % (ratio {r['ratio']}); curve {curve}")


def read_rpc(path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return rpc3.read(str(path))


@pytest.fixture(scope="module")
def rsp(drives):
    d = drives
    realize(d / "r.rsp", "D", 3, duration=1200)
    realize(d / "rf.rsp", "D", 3, duration=1200, extra=["--rpc-float"])
    return d


@pytest.mark.parametrize("name", ["r.rsp", "rf.rsp"])
def test_rpc3_keeps_channels_units_delta_t_data_type_and_cuts_every_channel_at_once(rsp, name):
    d = rsp
    out = d / ("c_" + name)
    code, _, err = run(KINGPIN, "compress", d / name, "-o", out, "--channel", "F,zeta_1")
    assert code == 0, err
    src, p_in = read_rpc(d / name)
    dst, p_out = read_rpc(out)
    assert [c.name for c in dst] == [c.name for c in src]
    assert [c.unit for c in dst] == [c.unit for c in src]
    assert p_out["DELTA_T"] == p_in["DELTA_T"] == DT
    assert p_out["DATA_TYPE"] == p_in["DATA_TYPE"]
    assert p_out["TIME_TYPE"] == p_in["TIME_TYPE"]
    assert "kingpin compress" in p_out["COMMENT"]
    n_in, n_out = len(src[0].data), len(dst[0].data)
    assert n_out < n_in and all(len(c.data) == n_out for c in dst)
    x = np.column_stack([c.data for c in src]).astype(float)
    y = np.column_stack([c.data for c in dst]).astype(float)
    # Every channel cut at the same instants: F_total = F + F_stat holds in the output as in
    # the input (a crossfade is linear), to the 16-bit counts (or the f32) of the two channels.
    names = [c.name for c in src]
    F, Ft = names.index("F"), names.index("F_total")

    def tol(z):
        if "rf" in name:
            return 1e-6 * np.abs(z[:, Ft]).max()
        return (np.abs(z[:, F]).max() + np.abs(z[:, Ft]).max()) / 32752
    offset = np.median(x[:, Ft] - x[:, F])
    assert np.abs(x[:, Ft] - x[:, F] - offset).max() <= tol(x)
    assert np.abs(y[:, Ft] - y[:, F] - offset).max() <= 2 * tol(y)
    # A stretch of zeta_1 in the output is found in the input at some lag; every other channel
    # of the output is the input's at that same lag. (A stretch that holds a splice matches
    # nowhere and is skipped; most of the output is kept windows.)
    L = 30
    windows = np.lib.stride_tricks.sliding_window_view(x[:, 0], L)
    scale = np.abs(x).max(axis=0)
    matched = 0
    for start in np.linspace(50, n_out - 50 - L, 12).astype(int):
        seg = y[start:start + L]
        dev = np.abs(windows - seg[:, 0]).max(axis=1)
        lag = int(np.argmin(dev))
        if dev[lag] > 2e-4 * scale[0]:
            continue
        matched += 1
        err_ = np.abs(x[lag:lag + L] - seg).max(axis=0) / scale
        assert err_.max() < 2e-4, (start, lag, err_)
    assert matched >= 6, matched
    assert_smooth(x, y, names)


def test_compressing_a_compressed_file_again_changes_nothing_beyond_tolerance(rsp):
    """The RPC III output records the reference sums (COMPRESS_REF.CHAN_n), so a second pass
    measures --keep against the original: what the first pass left above 95 % is all it may
    still take. Tolerance: 1 % of the duration, and the damage of the original kept stays
    >= 95 % for every k (the second pass cuts its windows anew on the compressed time line,
    and the first pass's search stops at the first window in its order that would cross
    --keep, so a few smaller windows can still fit in its margin)."""
    d = rsp
    code, _, err1 = run(KINGPIN, "compress", d / "r.rsp", "-o", d / "once.rsp", "--channel", "F")
    assert code == 0, err1
    code, _, err2 = run(KINGPIN, "compress", d / "once.rsp", "-o", d / "twice.rsp", "--channel", "F")
    assert code == 0, err2
    src, _ = read_rpc(d / "r.rsp")
    once, p1 = read_rpc(d / "once.rsp")
    twice, _ = read_rpc(d / "twice.rsp")
    assert "COMPRESS_REF.CHAN_7" in p1
    n1, n2 = len(once[0].data), len(twice[0].data)
    assert n2 <= n1 and (n1 - n2) <= 0.01 * n1, (n1, n2)
    F = [c.name for c in src].index("F")
    for k in KS:
        ref = sum_n_sk(src[F].data, k)
        assert sum_n_sk(twice[F].data, k) / ref >= 0.95 - 1e-4, k
    print(f"twice: {n1 * DT} s -> {n2 * DT} s")


@pytest.mark.parametrize(
    "case, args, needle",
    [
        ("missing channel", ["--channel", "G"], "--channel: no channel \"G\""),
        ("bad keep", ["--keep", "1.5"], "--keep"),
        ("zero keep", ["--keep", "0"], "--keep"),
        ("nan keep", ["--keep", "nan"], "--keep"),
        ("crossfade", ["--crossfade", "0.5"], "--crossfade"),
    ],
)
def test_bad_flags_are_one_line_exit_2_nothing_written(drives, case, args, needle):
    d = drives
    out = d / f"bad_{case.replace(' ', '_')}.csv"
    code, stdout, err = run(KINGPIN, "compress", d / "d.csv", "-o", out, *args)
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1, err
    assert err.startswith("kingpin compress: ")
    assert not out.exists() and not out.with_name(out.name + ".partial").exists()


def write(path, text):
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    "case, body, needle",
    [
        ("nan", lambda t: t.replace("\n0.050,", "\n0.050,nan #", 1), ":7: column x"),
        ("nonuniform", lambda t: t.replace("\n0.050,", "\n0.055,", 1), ":7: t = 0.055"),
        ("short", lambda t: "\n".join(t.splitlines()[:30]) + "\n", "too short"),
        ("no t", lambda t: t.replace("t,x,y", "time,x,y", 1), ":1: no time column t"),
    ],
)
def test_bad_files_are_one_line_exit_2_nothing_written(tmp_path, case, body, needle):
    rows = ["t,x,y"] + [f"{i * DT:.3f},{math.sin(0.3 * i)},{math.cos(0.2 * i)}" for i in range(3000)]
    text = "\n".join(rows) + "\n"
    text = body(text).replace(" #", "")
    src = write(tmp_path / f"{case}.csv", text)
    out = tmp_path / "out.csv"
    code, _, err = run(KINGPIN, "compress", src, "-o", out)
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1, err
    assert not out.exists() and not (tmp_path / "out.csv.partial").exists()
