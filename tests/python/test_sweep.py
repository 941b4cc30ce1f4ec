"""kingpin-sweep: plans, designs, the table, and its guarantees (reproducible, resumable, faults,
bad plans), on Dask LocalClusters and a cluster started by hand.

Expected values come from elsewhere than the sweep's own code: the package's functions called
case by case (themselves checked against the CLI in test_python_api.py), itertools' product,
the properties of the designs (Latin-hypercube strata, sample moments), a Sobol answer known in
closed form (sigma_F does not depend on g), and fmpy running the FMU."""
import itertools
import os
import pathlib
import signal
import socket
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pandas as pd
import pytest

import kingpin
from kingpin.sweep import PlanError, load_plan, run
from kingpin.sweep.design import cases as design_cases

from fmu_support import fmu_path

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPECTRAL_RESULTS = ["sigma_F", "F_max", "F_min", "DEL_nb", "DEL_dirlik", "DEL_tb"]
LIFTOFF = [f"P_liftoff_{i}" for i in range(1, 7)]
TD_RESULTS = SPECTRAL_RESULTS + ["DEL_rainflow", "F_total_min", "F_total_max"] + [f"liftoff_share_{i}" for i in range(1, 7)]



def guide_plan():
    """The plan of docs/sweep.md's section "The plan", as written there."""
    text = (ROOT / "docs" / "sweep.md").read_text()
    section = text[text.index("## The plan"):]
    return section[section.index("```toml\n") + 8 : section.index("```\n", section.index("```toml\n") + 8)]


GUIDE_PLAN = guide_plan()

SMALL_TD = """\
[sweep]
design = "monte-carlo"
samples = 8
seed = 4
analysis = "time-domain"
duration = {duration}
tire_liftoff = true
output = "td.parquet"

[factors]
road = ["D", "E"]
speed = [20.0, 25.0]
c_4 = {{ normal = [40000.0, 3000.0] }}
m_S = {{ lognormal = [10.2, 0.1] }}
"""


def write(tmp_path, text, name="plan.toml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


def sweep_cli(*args, cwd=None, check=None):
    r = subprocess.run([sys.executable, "-m", "kingpin.sweep", *map(str, args)], capture_output=True, text=True,
                       cwd=cwd, check=False)
    if check is not None:
        assert r.returncode == check, (r.returncode, r.stderr)
    return r


def values(df):
    """The table without wall_s, the one column that is a measurement of the machine."""
    return df.drop(columns=["wall_s"]).reset_index(drop=True)


def assert_same_table(a, b):
    pd.testing.assert_frame_equal(values(a), values(b), check_exact=True)


# ------------------------------------------------------------------------------------------------
# The plan as written, and the columns
# ------------------------------------------------------------------------------------------------

def test_readme_plan_as_written_is_the_factorial_product_crossed_with_the_draws(tmp_path):
    plan = load_plan(write(tmp_path, GUIDE_PLAN))
    cases = design_cases(plan)
    assert len(cases) == 3 * 2 * 2 * 200
    cells = list(itertools.product(["B", "C", "D"], [10.0, 20.0], [25000.0, 30000.0]))
    got = [(c["road"].label, c["speed"], c["m_S"]) for c in cases]
    assert got == [cell for cell in cells for _ in range(200)]
    # Every cell gets the same 200 draws of c_4, uniform on [30000, 50000].
    c4 = np.array([c["c_4"] for c in cases]).reshape(12, 200)
    assert (c4 == c4[0]).all() and c4.min() >= 30000.0 and c4.max() <= 50000.0
    assert len(set(c4[0])) == 200 and abs(c4[0].mean() - 40000.0) < 4 * 20000.0 / np.sqrt(12 * 200)
    assert len({c["seed"] for c in cases}) == len(cases)


def test_readme_plan_runs_and_every_row_is_the_package_on_its_case(tmp_path):
    """The plan of docs/sweep.md with samples = 2 (24 cases) through the CLI; each row against
    kingpin.analyze / fatigue / extremes called on the row's own vehicle and road."""
    write(tmp_path, GUIDE_PLAN.replace("samples = 200", "samples = 2"))
    r = sweep_cli("plan.toml", "--workers", "2", cwd=tmp_path, check=0)
    df = pd.read_parquet(tmp_path / "results.parquet")
    assert list(df.columns) == ["case", "seed", "road", "speed", "m_S", "c_4", *SPECTRAL_RESULTS, *LIFTOFF,
                                "error", "wall_s"]
    assert len(df) == 24 and list(df["case"]) == list(range(24)) and df["error"].isna().all()
    for _, row in df.iloc[[0, 7, 23]].iterrows():
        v = kingpin.Vehicle(m_S=row["m_S"], c_4=row["c_4"])
        a = kingpin.analyze(row["road"], row["speed"], vehicle=v).iloc[0]
        f = kingpin.fatigue(row["road"], row["speed"], vehicle=v, k=5, n_ref=1e6, duration=3600).iloc[0]
        with pytest.warns(kingpin.KingpinWarning) if row["road"] == "D" else _nothing():
            e = kingpin.extremes(row["road"], row["speed"], vehicle=v, tire_liftoff=True)
        for name in ["sigma_F", "F_max", "F_min"]:
            assert row[name] == a[name], name
        for name in ["DEL_nb", "DEL_dirlik", "DEL_tb"]:
            assert row[name] == f[name], name
        assert [row[n] for n in LIFTOFF] == list(e["p_liftoff"])
    summary = pd.read_csv(tmp_path / "results.summary.csv")
    assert list(summary.columns) == ["column", "cases", "min", "P10", "P50", "P90", "P99", "max"]
    s = summary.set_index("column")
    for name in ["sigma_F", "DEL_dirlik", "P_liftoff_3"]:
        x = df[name]
        assert s.loc[name, "min"] == x.min() and s.loc[name, "max"] == x.max()
        for p in (10, 50, 90, 99):
            assert np.isclose(s.loc[name, f"P{p}"], x.quantile(p / 100), rtol=1e-15, atol=0), (name, p)
    assert "P90" in r.stdout and "sigma_F" in r.stdout


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def test_time_domain_columns_and_rows_are_simulate(tmp_path):
    write(tmp_path, SMALL_TD.format(duration=4))
    df = run(tmp_path / "plan.toml", workers=1, progress=False, log=lambda m: None)
    assert list(df.columns) == ["case", "seed", "road", "speed", "c_4", "m_S", *TD_RESULTS, "error", "wall_s"]
    assert df["error"].isna().all()
    row = df.iloc[3]
    v = kingpin.Vehicle(c_4=row["c_4"], m_S=row["m_S"])
    s = kingpin.simulate(row["road"], row["speed"], seed=int(row["seed"]), duration=4, tire_liftoff=True,
                         vehicle=v, arrays=False).summary["nonlinear"]
    for name in ["DEL_rainflow", "F_total_min", "F_total_max"] + [f"liftoff_share_{i}" for i in range(1, 7)]:
        assert row[name] == s[name], name
    assert df["liftoff_share_3"].max() > 0  # classes D and E at 20-25 m/s: wheels leave the road


# ------------------------------------------------------------------------------------------------
# Designs
# ------------------------------------------------------------------------------------------------

def test_lhs_puts_one_point_in_every_stratum_of_every_factor(tmp_path):
    plan = load_plan(write(tmp_path, """\
        [sweep]
        design = "lhs"
        samples = 50
        [factors]
        road = ["C"]
        speed = { uniform = [10.0, 30.0] }
        c_4 = { normal = [40000.0, 4000.0] }
        k_14 = { triangular = [2.0e6, 2.2e6, 3.0e6] }
        """))
    cases = design_cases(plan)
    from scipy import stats
    u = {
        "speed": (np.array([c["speed"] for c in cases]) - 10.0) / 20.0,
        "c_4": stats.norm.cdf([c["c_4"] for c in cases], 40000.0, 4000.0),
        "k_14": stats.triang.cdf([c["k_14"] for c in cases], 0.2 / 1.0, loc=2.0e6, scale=1.0e6),
    }
    for name, x in u.items():
        assert sorted(np.floor(x * 50).astype(int)) == list(range(50)), name


def test_monte_carlo_moments_and_discrete_choice(tmp_path):
    plan = load_plan(write(tmp_path, """\
        [sweep]
        design = "monte-carlo"
        samples = 4000
        seed = 9
        [factors]
        road = ["B", "C", "D", "E"]
        speed = [20.0]
        m_S = { lognormal = [10.0, 0.2] }
        c_4 = { normal = [40000.0, 4000.0] }
        """))
    cases = design_cases(plan)
    n = len(cases)
    m = np.log([c["m_S"] for c in cases])
    assert abs(m.mean() - 10.0) < 4 * 0.2 / np.sqrt(n) and abs(m.std() - 0.2) < 0.01
    c4 = np.array([c["c_4"] for c in cases])
    assert abs(c4.mean() - 40000.0) < 4 * 4000.0 / np.sqrt(n)
    counts = pd.Series([c["road"].label for c in cases]).value_counts()
    assert set(counts.index) == set("BCDE") and (abs(counts - n / 4) < 4 * np.sqrt(n * 0.25 * 0.75)).all()
    assert design_cases(plan) == cases  # the same plan, the same design


def test_sobol_indices_find_the_factor_that_drives_sigma_F(tmp_path):
    """sigma_F is the dynamic force: the gravity g changes F_stat, never sigma_F, so its total
    index is 0 exactly (Jansen's estimator sees f(A) = f(AB_g)), and speed carries the variance;
    F_max = F_stat + 3 sigma_F depends on both."""
    write(tmp_path, """\
        [sweep]
        design = "sobol"
        samples = 32
        seed = 2
        output = "s.parquet"
        [factors]
        road = ["C"]
        speed = { uniform = [10.0, 25.0] }
        g = { uniform = [9.0, 10.6] }
        """)
    r = sweep_cli("plan.toml", "--workers", "2", cwd=tmp_path, check=0)
    df = pd.read_parquet(tmp_path / "s.parquet")
    assert len(df) == 32 * (3 + 2)
    s = pd.read_csv(tmp_path / "s.sobol.csv")
    assert list(s.columns) == ["output", "factor", "S1", "S1_conf", "ST", "ST_conf"]
    sig = s[s["output"] == "sigma_F"].set_index("factor")
    assert sig.loc["g", "ST"] == 0.0 and sig.loc["g", "S1"] == 0.0
    assert sig.loc["speed", "ST"] > 0.9 and abs(sig.loc["speed", "S1"] - 1.0) < sig.loc["speed", "S1_conf"] + 0.1
    fmax = s[s["output"] == "F_max"].set_index("factor")
    assert fmax.loc["g", "ST"] > 0.05 and fmax.loc["speed", "ST"] > 0.05
    png = (tmp_path / "s.sobol.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    assert "s.sobol.png" in r.stderr


# ------------------------------------------------------------------------------------------------
# Guarantees
# ------------------------------------------------------------------------------------------------

def test_reproducible_with_any_workers_batch_size_order_and_rerun(tmp_path):
    write(tmp_path, SMALL_TD.format(duration=2))
    quiet = dict(progress=False, log=lambda m: None)
    ref = run(tmp_path / "plan.toml", workers=1, batch_size=8, output=str(tmp_path / "a.parquet"), **quiet)
    two = run(tmp_path / "plan.toml", workers=2, batch_size=1, output=str(tmp_path / "b.parquet"), **quiet)
    adaptive = run(tmp_path / "plan.toml", workers=2, output=str(tmp_path / "c.parquet"), **quiet)
    again = run(tmp_path / "plan.toml", workers=1, batch_size=3, output=str(tmp_path / "d.parquet"), **quiet)
    for other in (two, adaptive, again):
        assert_same_table(ref, other)
    on_disk = pd.read_parquet(tmp_path / "b.parquet")
    assert_same_table(ref, on_disk)
    # The seeds are the design's, not the worker's: case i's seed is a function of (seed, i).
    from kingpin.sweep.design import case_seed
    assert list(ref["seed"]) == [case_seed(4, i) for i in range(8)]
    assert len(set(ref["seed"])) == 8


def test_function_runs_on_a_given_client(tmp_path):
    from distributed import Client, LocalCluster

    write(tmp_path, SMALL_TD.format(duration=2))
    ref = run(tmp_path / "plan.toml", workers=1, output=str(tmp_path / "a.parquet"), progress=False, log=lambda m: None)
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, Client(cluster) as client:
        df = run(tmp_path / "plan.toml", client, output=str(tmp_path / "b.parquet"), progress=False, log=lambda m: None)
        assert client.status == "running"  # a given client stays open
    assert_same_table(ref, df)


def _wait_for_parts(parts, n, proc, timeout=120):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if parts.is_dir() and len(list(parts.glob("part-*.parquet"))) >= n:
            return
        assert proc is None or proc.poll() is None, "the sweep ended before it was interrupted"
        time.sleep(0.05)
    raise AssertionError(f"no {n} parts in {parts} after {timeout} s")


@pytest.mark.parametrize("how", ["kill", "ctrl-c"])
def test_interrupted_sweep_resumes_with_only_the_missing_cases(tmp_path, how):
    write(tmp_path, SMALL_TD.format(duration=30).replace("samples = 8", "samples = 12"))
    ref = run(tmp_path / "plan.toml", workers=2, output=str(tmp_path / "ref.parquet"), progress=False,
              log=lambda m: None)
    proc = subprocess.Popen([sys.executable, "-m", "kingpin.sweep", "plan.toml", "--workers", "1", "--batch-size",
                             "1"], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    parts = tmp_path / "td.parquet.parts"
    _wait_for_parts(parts, 3, proc)
    if how == "kill":
        os.killpg(proc.pid, signal.SIGKILL)  # the client and its cluster, with no chance to clean up
        proc.wait()
    else:
        os.kill(proc.pid, signal.SIGINT)
        out, err = proc.communicate(timeout=60)
        assert proc.returncode == 130, err
        assert "interrupted:" in err and "the same command resumes" in err
    assert not (tmp_path / "td.parquet").exists()
    on_disk = len(list(parts.glob("part-*.parquet")))
    assert 3 <= on_disk < 12
    r = sweep_cli("plan.toml", "--workers", "2", cwd=tmp_path, check=0)
    assert f"resuming: {on_disk} of 12 cases are on disk" in r.stderr
    assert f"{12 - on_disk} cases in" in r.stderr  # only the missing ones ran
    assert_same_table(ref, pd.read_parquet(tmp_path / "td.parquet"))
    assert not parts.exists()


def test_parts_of_another_plan_are_not_mixed_in(tmp_path):
    write(tmp_path, SMALL_TD.format(duration=2))
    parts = tmp_path / "td.parquet.parts"
    parts.mkdir()
    (parts / "plan.json").write_text('{"fingerprint": "another plan", "cases": 8}')
    r = sweep_cli("plan.toml", cwd=tmp_path, check=2)
    assert "holds the cases of another plan" in r.stderr and not (tmp_path / "td.parquet").exists()


def test_a_killed_worker_loses_no_case(tmp_path):
    from distributed import Client, LocalCluster

    write(tmp_path, SMALL_TD.format(duration=300).replace("samples = 8", "samples = 10"))
    ref = run(tmp_path / "plan.toml", workers=2, output=str(tmp_path / "ref.parquet"), progress=False,
              log=lambda m: None)
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, Client(cluster) as client:
        pids = list(client.run(os.getpid).values())
        killed = []

        def kill_one():
            parts = tmp_path / "out.parquet.parts"
            _wait_for_parts(parts, 2, None)
            os.kill(pids[0], signal.SIGKILL)
            killed.append(len(list(parts.glob("part-*.parquet"))))

        t = threading.Thread(target=kill_one)
        t.start()
        df = run(tmp_path / "plan.toml", client, output=str(tmp_path / "out.parquet"), batch_size=1,
                 progress=False, log=lambda m: None)
        t.join()
        # Killed mid-sweep: batches of one case, most of them not yet done.
        assert killed and killed[0] <= 6
        assert pids[0] not in client.run(os.getpid).values()  # the nanny started a new one
    assert df["error"].isna().all()
    assert_same_table(ref, df)


def test_failing_cases_are_rows_with_their_error_and_the_sweep_goes_on(tmp_path):
    write(tmp_path, """\
        [sweep]
        output = "f.parquet"
        [factors]
        road = ["C"]
        speed = [20.0, 25.0]
        m_S = [-1.0, 30000.0]
        """)
    r = sweep_cli("plan.toml", "--workers", "1", cwd=tmp_path, check=1)
    df = pd.read_parquet(tmp_path / "f.parquet")
    bad, ok = df[df["m_S"] == -1.0], df[df["m_S"] == 30000.0]
    assert len(bad) == 2 and all("m_S" in e and "must be" in e for e in bad["error"])
    assert bad[SPECTRAL_RESULTS + LIFTOFF].isna().all().all()
    assert ok["error"].isna().all() and (ok["sigma_F"] > 0).all()
    assert "4 cases, 2 failed" in r.stderr
    # An unstable set (no damper anywhere: undamped modes) is a case's error too.
    dampers = [k for k in kingpin.Vehicle().to_dict() if k.startswith("c_") and not k.startswith("c_reb")]
    write(tmp_path, "[sweep]\noutput = \"u.parquet\"\n[vehicle]\n" + "".join(f"{c} = 0.0\n" for c in dampers)
          + "[factors]\nroad = [\"C\"]\nspeed = [20.0]\n", name="unstable.toml")
    sweep_cli("unstable.toml", "--workers", "1", cwd=tmp_path, check=1)
    u = pd.read_parquet(tmp_path / "u.parquet")
    assert "the model is unstable" in u["error"][0] and np.isnan(u["sigma_F"][0])


# ------------------------------------------------------------------------------------------------
# Bad plans: a clear error before anything runs
# ------------------------------------------------------------------------------------------------

BASE = """\
[sweep]
design = "monte-carlo"
samples = 4
output = "bad.parquet"
[factors]
road = ["C"]
speed = [20.0]
"""


@pytest.mark.parametrize("change, expected", [
    (("[factors]", "[factors]\nc_44 = [1.0]"), "plan.toml:6: [factors] c_44: no factor: a vehicle key, road, speed, seed or mission (did you mean c_4?)"),
    (("samples = 4", "samples = 4\ndesing = \"lhs\""), "plan.toml:4: [sweep] desing: no key of [sweep] (did you mean design?)"),
    (("[factors]", "[factors]\nc_4 = { uniform = [5.0, 1.0] }"), "plan.toml:6: [factors] c_4: uniform = [5.0, 1.0]: low must be < high"),
    (("[factors]", "[factors]\nc_4 = { normal = [4e4, -1.0] }"), "[factors] c_4: normal = [40000.0, -1.0]: the standard deviation must be > 0"),
    (("[factors]", "[factors]\nc_4 = { triangular = [1.0, 5.0, 3.0] }"), "triangular = [1.0, 5.0, 3.0]: give low <= mode <= high"),
    (("[factors]", "[factors]\nc_4 = { gauss = [1.0, 5.0] }"), "gauss: no distribution"),
    (("[factors]", "[factors]\nc_4 = { uniform = [1.0] }"), "uniform = [1.0]: give [low, high] as finite numbers"),
    (("samples = 4", "samples = 0"), "plan.toml:3: [sweep] samples: 0: the design would be empty"),
    (("road = [\"C\"]", "road = []"), "plan.toml:6: [factors] road: an empty list of levels: the design would be empty"),
    (("road = [\"C\"]", "road = [\"Q\"]"), "'Q' is not an ISO 8608 class A..H"),
    (("road = [\"C\"]", "road = [\"missing.csv\"]"), "'missing.csv': no such profile file"),
    (("road = [\"C\"]", "#"), "road: missing: every case needs a road"),
    (("design = \"monte-carlo\"", "design = \"grid\""), "plan.toml:2: [sweep] design: 'grid' is none of factorial, monte-carlo, lhs, sobol"),
    (("samples = 4", "samples = 4\nk = -5"), "[sweep] k: -5 must be > 0"),
    (("[factors]", "[vehicle]\nbase = \"paper\"\n[factors]"), "[vehicle] base:"),
    (("[factors]", "[vehicle]\nfile = \"nope.toml\"\n[factors]"), "nope.toml"),
    (("[factors]", "[factor]"), "[factor]: no table of a plan (sweep, vehicle, factors) (did you mean factors?)"),
    (("speed = [20.0]", "speed = [20.0"), "plan.toml:7: not TOML"),
    (("speed = [20.0]", "speed = [-20.0]"), "[factors] speed: -20.0 must be > 0"),
])
def test_bad_plan_is_refused_before_anything_runs(tmp_path, change, expected):
    old, new = change
    assert old in BASE
    write(tmp_path, BASE.replace(old, new, 1))
    r = sweep_cli("plan.toml", cwd=tmp_path, check=2)
    assert expected in r.stderr, r.stderr
    assert r.stderr.startswith("kingpin-sweep: ") and r.stderr.count("\n") == 1, r.stderr
    assert not (tmp_path / "bad.parquet").exists() and not (tmp_path / "bad.parquet.parts").exists()
    with pytest.raises(PlanError):
        load_plan(tmp_path / "plan.toml")


def test_bad_arguments_exit_2(tmp_path):
    write(tmp_path, BASE)
    assert "--engine fmu: the FMU runs time-domain cases" in sweep_cli("plan.toml", "--engine", "fmu", "--fmu",
                                                                        fmu_path(), cwd=tmp_path, check=2).stderr
    assert "--workers: 0 is not a number of workers" in sweep_cli("plan.toml", "--workers", "0", cwd=tmp_path,
                                                                   check=2).stderr
    assert "--batch-size: -3" in sweep_cli("plan.toml", "--batch-size", "-3", cwd=tmp_path, check=2).stderr
    assert "no Dask scheduler answers" in sweep_cli("plan.toml", "--scheduler", f"tcp://127.0.0.1:{_free_port()}",
                                                    cwd=tmp_path, check=2).stderr
    assert "cannot read the plan" in sweep_cli("nothing.toml", cwd=tmp_path, check=2).stderr


# ------------------------------------------------------------------------------------------------
# The FMU as the unit of a sweep; a cluster started by hand; the console script
# ------------------------------------------------------------------------------------------------

def test_fmu_engine_gives_the_native_table(tmp_path):
    write(tmp_path, SMALL_TD.format(duration=3))
    native = run(tmp_path / "plan.toml", workers=2, output=str(tmp_path / "n.parquet"), progress=False,
                 log=lambda m: None)
    r = sweep_cli("plan.toml", "--engine", "fmu", "--fmu", fmu_path(), "--workers", "2", "-o", "f.parquet",
                  cwd=tmp_path, check=0)
    fmu = pd.read_parquet(tmp_path / "f.parquet")
    assert list(fmu.columns) == list(native.columns)
    numbers = [c for c in native.columns if c not in ("road", "error", "wall_s")]
    a, b = native[numbers].to_numpy(float), fmu[numbers].to_numpy(float)
    assert np.all(np.abs(a - b) <= 1e-9 * np.abs(a)), np.max(np.abs(a - b) / np.abs(a))
    assert fmu["error"].isna().all() and list(fmu["road"]) == list(native["road"])
    assert "8 cases, 0 failed" in r.stderr


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_a_cluster_started_by_hand(tmp_path):
    """docs/sweep.md: `dask scheduler` and `dask worker` by hand, then --scheduler."""
    write(tmp_path, SMALL_TD.format(duration=2))
    port = _free_port()
    dask = str(pathlib.Path(sys.executable).parent / "dask")
    address = f"tcp://127.0.0.1:{port}"
    scheduler = subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                  "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = subprocess.Popen([dask, "worker", address, "--nworkers", "2", "--nthreads", "1", "--no-dashboard"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        from distributed import Client

        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=60)
        r = sweep_cli("plan.toml", "--scheduler", address, "-o", "hand.parquet", cwd=tmp_path, check=0)
        assert "LocalCluster" not in r.stderr
    finally:
        worker.terminate()
        scheduler.terminate()
        worker.wait(30)
        scheduler.wait(30)
    ref = run(tmp_path / "plan.toml", workers=1, output=str(tmp_path / "ref.parquet"), progress=False,
              log=lambda m: None)
    assert_same_table(ref, pd.read_parquet(tmp_path / "hand.parquet"))


def test_slurm_job_of_the_docs_starts_kingpin_workers():
    """The dask-jobqueue example of docs/sweep.md writes the job script SLURM runs (no SLURM
    here: the script is what the example controls)."""
    from dask_jobqueue import SLURMCluster

    cluster = SLURMCluster(cores=32, processes=32, memory="64GB", walltime="02:00:00", queue="batch",
                           job_script_prologue=["source ~/kingpin/.venv/bin/activate"])
    script = cluster.job_script()
    assert "#SBATCH --cpus-per-task=32" in script and "#SBATCH -t 02:00:00" in script
    assert "source ~/kingpin/.venv/bin/activate" in script and "--nworkers 32" in script
    cluster.close()


def test_console_script_and_progress_bar(tmp_path):
    script = pathlib.Path(sys.executable).parent / "kingpin-sweep"
    assert script.exists(), "the wheel installs the console script kingpin-sweep"
    write(tmp_path, BASE)
    r = subprocess.run([str(script), "plan.toml", "--workers", "1", "--progress"], cwd=tmp_path, capture_output=True,
                       text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert "4/4" in r.stderr and "case/s" in r.stderr and "failed=0" in r.stderr
    h = subprocess.run([str(script), "--help"], capture_output=True, text=True, check=True).stdout
    for flag in ("-o OUT", "--workers N", "--scheduler ADDRESS", "--engine {native,fmu}"):
        assert flag in h, flag


def test_batch_size_keeps_the_overhead_under_the_share_and_the_tail_small():
    """The batching rule of runner.py: after the probe, overhead / (size x case time) <= 5 %,
    and no batch takes more than half a worker's share of what remains."""
    from kingpin.sweep.runner import OVERHEAD_SHARE, _Batcher

    b = _Batcher(None, overhead_s=0.020, workers=2)
    assert b.next_size(10_000) == 1  # no case timed yet: a probe
    b.observe([{"wall_s": 0.004}] * 10)
    size = b.next_size(10_000)
    assert 0.020 / (size * 0.004) <= OVERHEAD_SHARE and 0.020 / ((size - 1) * 0.004) > OVERHEAD_SHARE
    assert b.next_size(40) == 10  # 40 left on 2 workers: 2 batches a worker
    assert b.next_size(1) == 1
    slow = _Batcher(None, overhead_s=0.020, workers=2)
    slow.observe([{"wall_s": 5.0}])
    assert slow.next_size(10_000) == 1  # a 5 s case is its own batch
    assert _Batcher(7, 0.02, 2).next_size(100) == 7 and _Batcher(7, 0.02, 2).next_size(3) == 3


MISSION = """\
life_km = 1.0e6
[[segment]]
road = "{a}"
speed = 25.0
share = 0.7
[[segment]]
road = "{b}"
speed = 15.0
share = 0.3
"""


def test_missions_as_a_factor_give_the_life_del_of_kingpin_mission(tmp_path):
    """Each case's DEL_dirlik is `kingpin mission FILE --vehicle V --summary-csv`'s DEL_life,
    with V the case's vehicle written as a file (the CLI's own route to the set)."""
    (tmp_path / "highway.toml").write_text(MISSION.format(a="B", b="C"))
    (tmp_path / "regional.toml").write_text(MISSION.format(a="C", b="D"))
    write(tmp_path, """\
        [sweep]
        k = 4
        n_ref = 2e6
        output = "m.parquet"
        [factors]
        mission = ["highway.toml", "regional.toml"]
        m_S = [25000.0, 30000.0]
        """)
    sweep_cli("plan.toml", "--workers", "1", cwd=tmp_path, check=0)
    df = pd.read_parquet(tmp_path / "m.parquet")
    assert list(df.columns) == ["case", "seed", "mission", "m_S", *SPECTRAL_RESULTS, *LIFTOFF, "error", "wall_s"]
    assert list(df["mission"]) == ["highway.toml"] * 2 + ["regional.toml"] * 2
    kingpin_cli = ROOT / "target" / "release" / "kingpin"
    for _, row in df.iterrows():
        v = tmp_path / f"v{row['case']}.toml"
        v.write_text(kingpin.Vehicle(m_S=row["m_S"]).to_toml())
        out = tmp_path / f"s{row['case']}.csv"
        subprocess.run([str(kingpin_cli), "mission", str(tmp_path / row["mission"]), "--k", "4", "--n-ref", "2e6",
                        "--vehicle", str(v), "--summary-csv", str(out)], check=True, capture_output=True)
        summary = pd.read_csv(out)
        assert row["DEL_dirlik"] == summary["DEL_life"][0]
        assert np.isnan(row["sigma_F"]) and np.isnan(row["DEL_nb"])
    assert df["DEL_dirlik"].nunique() == 4
    write(tmp_path, "[factors]\nmission = [\"highway.toml\"]\nspeed = [20.0]\n", name="both.toml")
    assert "[factors] speed: a mission's segments give the roads and speeds" in sweep_cli(
        "both.toml", cwd=tmp_path, check=2).stderr
    write(tmp_path, "[factors]\nmission = [\"nowhere.toml\"]\n", name="missing.toml")
    assert "missing.toml:2: [factors] mission: 'nowhere.toml': No such file" in sweep_cli(
        "missing.toml", cwd=tmp_path, check=2).stderr


def test_a_measured_profile_of_asam_as_a_road_level(tmp_path):
    """ASAM's own OpenCRG sample (tests/data/opencrg) as a level of the road factor: its row is
    kingpin.analyze / fatigue with profile=, the fitted PSD of the measured road."""
    crg = ROOT / "tests" / "data" / "opencrg" / "c-api" / "demo" / "bin" / "belgian_block.crg"
    write(tmp_path, f"""\
        [sweep]
        output = "p.parquet"
        [factors]
        road = ["C", "{crg}"]
        speed = [10.0]
        """)
    sweep_cli("plan.toml", "--workers", "1", cwd=tmp_path, check=0)
    df = pd.read_parquet(tmp_path / "p.parquet")
    assert list(df["road"]) == ["C", str(crg)] and df["error"].isna().all()
    with pytest.warns(kingpin.KingpinWarning):  # F_min < 0 on the Belgian block at 10 m/s
        a = kingpin.analyze(profile=crg, speeds=[10.0]).iloc[0]
    f = kingpin.fatigue(profile=crg, speeds=[10.0]).iloc[0]
    row = df.iloc[1]
    assert (row["sigma_F"], row["F_min"]) == (a["sigma_F"], a["F_min"]) and row["DEL_dirlik"] == f["DEL_dirlik"]
    assert row["sigma_F"] > 2 * df.iloc[0]["sigma_F"]  # cobblestones: rougher than class C
