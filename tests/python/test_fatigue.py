"""Rainflow counting of the library (examples/fatigue.rs, streaming a CSV column) against two
independent implementations from PyPI, pinned in tests/requirements.txt:

- `rainflow` 3.2.0 (ASTM E1049-85 with the residue as half cycles, the library's convention):
  the same cycles as a multiset of (range, mean, count), exactly, and the same Σ n·ΔF^k;
- `fatpack` 0.7.8 (four-point method; its `find_rainflow_ranges` classifies the signal into
  k = 64 load classes and closes the residue by concatenating it with itself, so it is
  compared through its exact core `find_rainflow_cycles` on exact reversals): its closed
  cycles are the library's full cycles and the ranges of its residue the library's half cycles.

Reference values come from those packages and numpy on the series the test writes, never from
the library's output."""
import math
import pathlib
import subprocess
from collections import Counter

import fatpack
import numpy as np
import pytest
import rainflow

from fmu_support import ROOT

TOOL = ROOT / "target" / "release" / "examples" / "fatigue"
N = 1_000_000


def run(*args):
    assert TOOL.exists(), f"{TOOL} is missing: cargo build --release --examples"
    r = subprocess.run([str(TOOL), *map(str, args)], capture_output=True, text=True, check=False)
    return r.returncode, r.stdout, r.stderr


def totals(stderr):
    line = next(l for l in stderr.splitlines() if l.startswith("kingpin rainflow: totals: "))
    return {k: float(v) for k, v in (kv.split("=") for kv in line[len("kingpin rainflow: totals: "):].split())}


def cycles_of(stdout):
    lines = stdout.splitlines()
    assert lines[0] == "range,mean,count"
    return [tuple(float(x) for x in l.split(",")) for l in lines[1:]]


@pytest.fixture(scope="module")
def series(tmp_path_factory):
    """10⁶ samples: a random walk plus white noise (wide band, many nested cycles), with a few
    plateaus, written with 17 significant digits (exact round trip)."""
    rng = np.random.default_rng(20261215)
    x = np.cumsum(rng.standard_normal(N)) * 0.1 + rng.standard_normal(N) * 3.0
    x[1000:1010] = x[1000]  # a plateau
    x[5000:5003] = x[4999]
    path = tmp_path_factory.mktemp("fatigue") / "series.csv"
    with open(path, "w") as f:
        f.write("t,F\n")
        for i, v in enumerate(x):
            f.write(f"{i},{float(v)!r}\n")
    return x, path


def our_cycles(path, k=5.0):
    code, out, err = run("rainflow", path, "--k", k)
    assert code == 0, err
    return cycles_of(out), totals(err)


@pytest.mark.parametrize("k", [3.0, 5.0, 8.0])
def test_same_cycles_and_damage_sum_as_the_rainflow_package(series, k):
    x, path = series
    ours, tot = our_cycles(path, k)
    theirs = [(r, m, c) for r, m, c, _, _ in rainflow.extract_cycles(x.tolist())]
    assert len(ours) == len(theirs) > 300_000
    # Same IEEE operations (|a − b|, (a + b)/2) on the same numbers: equal as a multiset.
    assert Counter(ours) == Counter(theirs)
    ref = math.fsum(c * r**k for r, _, c in theirs)
    assert abs(tot["sum_n_sk"] / ref - 1) < 1e-12
    assert abs(tot["del"] / (ref / 1e6) ** (1 / k) - 1) < 1e-12
    assert tot["max_range"] == max(r for r, _, _ in theirs)
    assert tot["cycles"] == sum(c for _, _, c in theirs)
    # Streaming: the counter never held more than a few dozen turning points.
    assert tot["max_residue"] < 100


def exact_reversals(x):
    """Turning points with numpy: drop repeated values, keep sign changes of the slope, and the
    first and last points."""
    x = x[np.insert(np.diff(x) != 0, 0, True)]
    d = np.diff(x)
    inner = np.nonzero(d[:-1] * d[1:] < 0)[0] + 1
    return x[np.concatenate(([0], inner, [len(x) - 1]))]


def test_full_cycles_and_residue_agree_with_fatpack(series):
    x, path = series
    ours, _ = our_cycles(path)
    rev = exact_reversals(x)
    closed, residue = fatpack.find_rainflow_cycles(rev)
    full_ours = Counter((r, m) for r, m, c in ours if c == 1.0)
    full_theirs = Counter((abs(a - b), 0.5 * (a + b)) for a, b in closed)
    assert sum(full_ours.values()) == len(closed) > 300_000
    assert full_ours == full_theirs
    half_ours = Counter((r, m) for r, m, c in ours if c == 0.5)
    half_theirs = Counter((abs(a - b), 0.5 * (a + b)) for a, b in zip(residue[:-1], residue[1:]))
    assert half_ours == half_theirs


def test_residue_conventions_of_fatpack_default(series, tmp_path):
    """Documents the convention difference (docs/fatigue.md), not an accuracy check (that is
    the exact comparison above): fatpack's find_rainflow_ranges classifies into 64 load classes
    and closes the residue by concatenating it with itself (full cycles), where ASTM counts
    the residue as half cycles. For a stationary load (white noise) the two Σ n·ΔF^5 agree to
    the class quantization; for a drifting signal the residue carries most of the damage and
    the conventions differ by a large factor."""
    rng = np.random.default_rng(7)
    white = rng.standard_normal(200_000)
    p = tmp_path / "white.csv"
    p.write_text("F\n" + "".join(f"{float(v)!r}\n" for v in white))
    _, tot = our_cycles(p)
    for classes, tol in [(64, 0.01), (2**16, 1e-3)]:
        rel = math.fsum(fatpack.find_rainflow_ranges(white, k=classes) ** 5) / tot["sum_n_sk"] - 1
        assert abs(rel) < tol, (classes, rel)
    x, path = series
    ours, tot = our_cycles(path)
    half = math.fsum(c * r**5 for r, _, c in ours if c == 0.5)
    assert half > 0.5 * tot["sum_n_sk"]
    rel = math.fsum(fatpack.find_rainflow_ranges(x, k=2**16) ** 5) / tot["sum_n_sk"] - 1
    assert rel < -0.5, rel


def test_bad_input_exits_2_naming_line_column_or_parameter(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text("t,F\n0,1\n1,2\n2,nan\n3,1\n")
    code, _, err = run("rainflow", p)
    assert code == 2 and "line 4" in err and "nan" in err, err
    code, _, err = run("rainflow", p, "--column", "G")
    assert code == 2 and '"G"' in err, err
    for flag, name in [("--k", "k"), ("--n-ref", "N_ref")]:
        for bad in ["0", "-1"]:
            code, _, err = run("rainflow", p, flag, bad)
            assert code == 2 and f"{name} = {bad} must be a finite number > 0" in err, err
    q = tmp_path / "const.csv"
    q.write_text("F\n" + "5\n" * 100)
    code, out, err = run("rainflow", q)
    assert code == 0 and out == "range,mean,count\n"
    assert "no cycles" in err and "DEL = 0" in err and "NaN" not in err, err
