"""The Python package `kingpin` against the CLI: every function on the same case as the command
(target/release/kingpin with --csv --full-precision or -o FILE), to 1e-12 relative. The CLI's
numbers are read from its text and files; nothing here is computed by the package's own code
path twice.

The package is the wheel that ./run.sh builds with maturin and installs into .venv."""
import csv
import io
import math
import pathlib
import threading
import time
import warnings

import numpy as np
import pandas as pd
import pytest

import kingpin

from fmu_support import kingpin_cli as cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
REL = 1e-12


def cli_table(*args):
    """The rows of a command's --csv, as text."""
    out = cli(*args).stdout
    reader = csv.reader(io.StringIO(out))
    header = next(reader)
    return header, list(reader)


def assert_close(ours, theirs, rel=REL, what=""):
    ours, theirs = np.asarray(ours, dtype=float), np.asarray(theirs, dtype=float)
    assert ours.shape == theirs.shape, (what, ours.shape, theirs.shape)
    scale = np.maximum(np.abs(ours), np.abs(theirs))
    bad = np.abs(ours - theirs) > rel * scale
    assert not bad.any(), (what, np.flatnonzero(bad)[:5], ours[bad][:5], theirs[bad][:5])


def assert_frame_is_cli_csv(df, header, rows):
    assert list(df.columns) == header
    assert len(df) == len(rows)
    for j, name in enumerate(header):
        col = [r[j] for r in rows]
        if name == "road":
            assert list(df[name]) == col
        else:
            assert_close(df[name].to_numpy(dtype=float), [float(x) for x in col], what=name)


def cli_csv_file(path):
    text = pathlib.Path(path).read_text()
    header = text.splitlines()[0].split(",")
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2)
    return header, data


@pytest.fixture(scope="module")
def nonlinear_vehicle(tmp_path_factory):
    """A vehicle with nonlinear options, as a Vehicle and as the file the CLI reads."""
    v = kingpin.Vehicle(m_S=28000.0, c_4=45000.0, tire_liftoff=True, gap_c_4=0.02, F_fr_2=300.0, c_reb_5=15000.0)
    path = tmp_path_factory.mktemp("vehicle") / "truck.toml"
    path.write_text(v.to_toml())
    return v, path


@pytest.fixture(scope="module")
def profile_csv(tmp_path_factory):
    """A measured-like profile: 400 m of a class-C-like random road every 0.05 m (x,z CSV)."""
    rng = np.random.default_rng(5)
    dx, n = 0.05, 8000
    k = np.fft.rfftfreq(n, dx) * 2 * np.pi
    amp = np.zeros_like(k)
    amp[1:] = np.sqrt(2 * 64e-6 * k[1:] ** -2.0 * (2 * np.pi / (n * dx)))
    z = np.fft.irfft(amp * np.exp(1j * rng.uniform(0, 2 * np.pi, k.size)) * n / 2, n)
    x = np.arange(n) * dx
    path = tmp_path_factory.mktemp("profile") / "road.csv"
    path.write_text("x,z\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(x, z)))
    return path, x, z


# --- spectral tables -------------------------------------------------------------------------

def test_frequencies_is_the_cli_table(nonlinear_vehicle):
    v, path = nonlinear_vehicle
    header, rows = cli_table("frequencies", "--csv", "--full-precision")
    df = kingpin.frequencies()
    assert_frame_is_cli_csv(df, header, rows)
    assert df["mode"].dtype.kind == "i"
    header, rows = cli_table("frequencies", "--vehicle", path, "--csv", "--full-precision")
    assert_frame_is_cli_csv(kingpin.frequencies(vehicle=v), header, rows)


def test_spectra_is_the_cli_table_to_its_digits():
    header, rows = cli_table("spectra", "--road", "D", "--speed", "17", "--points", "2001")
    df = kingpin.spectra(road="D", speed=17, points=2001)
    assert list(df.columns) == header == ["omega", "S_df", "H_F_abs", "S_F"]

    def e9(x):  # Rust's {:.9e}
        m, e = f"{x:.9e}".split("e")
        return f"{m}e{int(e)}"

    ours = [[f"{w:.9f}", e9(a), e9(b), e9(c)] for w, a, b, c in df.itertuples(index=False)]
    assert ours == rows


def test_analyze_is_the_cli_table():
    header, rows = cli_table("analyze", "--csv", "--full-precision")
    assert_frame_is_cli_csv(kingpin.analyze(), header, rows)


def test_analyze_psd_and_preset_and_grid():
    header, rows = cli_table("analyze", "--psd", "2.5e-5,2.2", "--speeds", "7.5,31", "--preset", "paper-as-printed",
                             "--f-max", "15", "--points", "4001", "--csv", "--full-precision")
    df = kingpin.analyze(psd=(2.5e-5, 2.2), speeds=[7.5, 31], preset="paper-as-printed", f_max=15.0, points=4001)
    assert_frame_is_cli_csv(df, header, rows)
    assert df["road"][0] == "psd(2.5e-5,2.2)"


def test_analyze_with_a_vehicle_object_is_the_cli_with_its_file(nonlinear_vehicle):
    v, path = nonlinear_vehicle
    header, rows = cli_table("analyze", "--road", "A,C", "--speeds", "12", "--vehicle", path, "--csv",
                             "--full-precision")
    assert_frame_is_cli_csv(kingpin.analyze(road="A,C", speeds=12, vehicle=v), header, rows)
    assert_frame_is_cli_csv(kingpin.analyze(road=["A", "C"], speeds=[12.0], vehicle=path), header, rows)


def test_analyze_on_a_profile_is_the_cli(profile_csv):
    path, _, _ = profile_csv
    for extra, kw in [([], {}), (["--use-fit"], {"use_fit": True}), (["--segment", "51.2"], {"segment": 51.2})]:
        header, rows = cli_table("analyze", "--profile", path, *extra, "--speeds", "10,20", "--csv", "--full-precision")
        assert_frame_is_cli_csv(kingpin.analyze(profile=path, speeds=[10, 20], **kw), header, rows)


def test_fatigue_is_the_cli_table_with_damage():
    header, rows = cli_table("fatigue", "--road", "C,D", "--speeds", "10,20", "--k", "4", "--n-ref", "2e6",
                             "--duration", "7200", "--c", "1e20", "--csv")
    df = kingpin.fatigue(road="C,D", speeds=[10, 20], k=4, n_ref=2e6, duration=7200, c=1e20)
    assert_frame_is_cli_csv(df, header, rows)
    assert list(df.columns)[-3:] == ["D_nb", "D_dirlik", "D_tb"]


def test_fatigue_defaults_are_the_cli_defaults():
    header, rows = cli_table("fatigue", "--csv")
    assert_frame_is_cli_csv(kingpin.fatigue(), header, rows)


def test_extremes_is_the_cli_table():
    header, rows = cli_table("extremes", "--csv", "--full-precision", "--duration", "1800")
    assert_frame_is_cli_csv(kingpin.extremes(duration=1800), header, rows)


def test_extremes_tire_liftoff_is_the_cli_table():
    header, rows = cli_table("extremes", "--tire-liftoff", "--road", "D", "--speeds", "20,25", "--csv",
                             "--full-precision")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", kingpin.KingpinWarning)
        df = kingpin.extremes(road="D", speeds=[20, 25], tire_liftoff=True)
    assert_frame_is_cli_csv(df, header, rows)
    assert df["axle"].dtype.kind == "i" and list(df["axle"][:6]) == [1, 2, 3, 4, 5, 6]


def test_the_cli_warnings_are_python_warnings():
    r = cli("analyze", "--road", "H", "--speeds", "25", "--csv")
    assert "warning" in r.stderr
    with pytest.warns(kingpin.KingpinWarning) as record:
        kingpin.analyze(road="H", speeds=25)
    want = r.stderr.strip().split("kingpin analyze: warning: ", 1)[1]
    assert [str(w.message) for w in record] == [want]


# --- mission ---------------------------------------------------------------------------------

MISSION = """\
life_km = 800000
[[segment]]
road = "B"
speed = 25
share = 0.55
[[segment]]
psd = [2.5e-5, 2.2]
speed = 15
share = 0.3
vehicle = "laden.toml"
[[segment]]
road = "D"
speed = 8.5
share = 0.15
"""


@pytest.fixture(scope="module")
def mission_files(tmp_path_factory, nonlinear_vehicle):
    """A mission of three segments (B, a formula PSD with its own vehicle file, D) with a [rig]
    table, and the same mission without one."""
    v, _ = nonlinear_vehicle
    d = tmp_path_factory.mktemp("mission")
    (d / "laden.toml").write_text(v.to_toml())
    (d / "rig.toml").write_text(MISSION + "[rig]\nsegment = 3\nscale = 1.25\n")
    (d / "norig.toml").write_text(MISSION)
    return d


def cli_mission(tmp_path, file, *args):
    """The CLI's --csv table (as text) and its --summary-csv row: (header, rows, summary)."""
    summary_csv = tmp_path / "summary.csv"
    header, rows = cli_table("mission", file, "--csv", "--summary-csv", summary_csv, *args)
    names, values = summary_csv.read_text().splitlines()
    return header, rows, dict(zip(names.split(","), values.split(",")))


def assert_mission_is_the_cli(result, header, rows, summary):
    df, ours = result
    assert isinstance(result, kingpin.MissionResult) and result.segments is df and result.summary is ours
    assert list(df.columns) == header and len(df) == len(rows)
    for j, name in enumerate(header):
        col = [r[j] for r in rows]
        if name in ("road", "vehicle"):
            assert list(df[name]) == col, name
        elif name == "segment":
            assert df[name].dtype.kind == "i" and list(df[name]) == [int(x) for x in col]
        else:
            assert_close(df[name].to_numpy(dtype=float), [float(x) for x in col], what=name)
    assert list(ours) == list(summary)
    for name, text in summary.items():
        if text == "":
            assert ours[name] is None, name
        elif name == "rig_segment":
            assert type(ours[name]) is int and ours[name] == int(text)
        else:
            assert_close(ours[name], float(text), what=name)


def test_mission_is_the_cli_table_and_summary(tmp_path, mission_files):
    file = mission_files / "rig.toml"
    header, rows, summary = cli_mission(tmp_path, file)
    assert header == ["segment", "road", "v", "vehicle", "hours", "DEL_dirlik", "damage_share"]
    assert list(summary) == ["life_km", "DEL_life", "rig_segment", "rig_hours"]
    assert [r[1] for r in rows] == ["B", "psd(2.5e-5,2.2)", "D"] and [r[3] for r in rows] == \
        ["corrected", "laden.toml", "corrected"]
    assert_mission_is_the_cli(kingpin.mission(file), header, rows, summary)
    args = ["--k", "4", "--n-ref", "2e6", "--f-max", "15", "--points", "4001"]
    assert_mission_is_the_cli(kingpin.mission(str(file), k=4, n_ref=2e6, f_max=15.0, points=4001),
                              *cli_mission(tmp_path, file, *args))


def test_mission_time_domain_is_the_cli_table_and_summary(tmp_path, mission_files):
    for name in ("rig.toml", "norig.toml"):
        file = mission_files / name
        header, rows, summary = cli_mission(tmp_path, file, "--time-domain", "--td-duration", "20", "--seed", "11")
        assert header[-3:] == ["DEL_rainflow", "damage_share_rainflow", "rainflow_seconds"]
        assert list(summary)[-2:] == ["DEL_life_rainflow", "rig_hours_rainflow"]
        result = kingpin.mission(file, time_domain=True, td_duration=20.0, seed=11)
        assert_mission_is_the_cli(result, header, rows, summary)
        assert (result.summary["rig_segment"] is None) == (name == "norig.toml")
    # The default seed and td_duration are the CLI's.
    header, rows, summary = cli_mission(tmp_path, mission_files / "norig.toml", "--time-domain",
                                        "--td-duration", "3")
    assert_mission_is_the_cli(kingpin.mission(mission_files / "norig.toml", time_domain=True, td_duration=3),
                              header, rows, summary)


def test_mission_vehicle_object_is_the_cli_vehicle_file(tmp_path, mission_files):
    """The segments without a vehicle file take vehicle= as the CLI's --vehicle; the segment
    with laden.toml keeps it. The column names the object <Vehicle>, the CLI the file."""
    v = kingpin.Vehicle(m_S=25000.0)
    vfile = tmp_path / "heavy.toml"
    vfile.write_text(v.to_toml())
    file = mission_files / "rig.toml"
    header, rows, summary = cli_mission(tmp_path, file, "--vehicle", vfile)
    assert [r[3] for r in rows] == [str(vfile), "laden.toml", str(vfile)]
    # The CLI's file path as given is the object's placeholder in the package's table.
    as_object = [[kingpin._kingpin.VEHICLE_OBJECT if x == str(vfile) else x for x in r] for r in rows]
    assert_mission_is_the_cli(kingpin.mission(file, vehicle=v), header, as_object, summary)
    # A vehicle file and a preset by name are the CLI's, column and all.
    assert_mission_is_the_cli(kingpin.mission(file, vehicle=vfile), header, rows, summary)
    assert_mission_is_the_cli(kingpin.mission(file, vehicle=str(vfile)), header, rows, summary)
    assert_mission_is_the_cli(kingpin.mission(file, preset="paper-as-printed"),
                              *cli_mission(tmp_path, file, "--preset", "paper-as-printed"))
    # The set changes the damage of the segments without their own file, not of laden.toml's.
    _, plain, _ = cli_mission(tmp_path, file)
    dels = lambda rs: [float(r[5]) for r in rs]
    assert [abs(a / b - 1) > 1e-3 for a, b in zip(dels(rows), dels(plain))] == [True, False, True]

# --- time histories --------------------------------------------------------------------------

def test_realize_is_the_cli_drive_file_csv_and_rpc3(tmp_path):
    args = ["--road", "C", "--speed", "20", "--seed", "7", "--duration", "3", "--dt", "0.002"]
    cli("realize", *args, "-o", tmp_path / "d.csv")
    cli("realize", *args, "--rpc-float", "-o", tmp_path / "d.rsp")
    r = kingpin.realize(road="C", speed=20, seed=7, duration=3, dt=0.002)
    assert list(r) == ["t", *[f"zeta_{i}" for i in range(1, 7)], "F", "F_total"]
    text = (tmp_path / "d.csv").read_text().splitlines()
    assert text[0] == "t,zeta_1,F,F_total" and len(text) - 1 == len(r["t"]) == 1500
    # The CSV holds t to 9 decimals and the others to 10 significant digits: ours give the same
    # text, digit for digit.
    def e9(x):  # Rust's {:.9e}: no exponent sign for positive, no leading zeros
        m, e = f"{x:.9e}".split("e")
        return f"{m}e{int(e)}"

    for j, line in enumerate(text[1:]):
        ours = f"{r['t'][j]:.9f},{e9(r['zeta_1'][j])},{e9(r['F'][j])},{e9(r['F_total'][j])}"
        assert ours == line, (j, ours, line)
    # Every channel of the RPC III file, FLOATING_POINT (4-byte floats).
    f = kingpin.read_rpc3(tmp_path / "d.rsp")
    for name in [f"zeta_{i}" for i in range(1, 7)] + ["F", "F_total"]:
        np.testing.assert_array_equal(r[name].astype(np.float32), f[name].astype(np.float32), err_msg=name)
    assert r.dt == 0.002 and r.units["F"] == "N" and r.units["zeta_3"] == "m"
    assert r.F_stat == pytest.approx(float(r["F_total"][0] - r["F"][0]), rel=1e-12)


def test_realize_default_is_one_period():
    r = kingpin.realize(road="B", speed=10)
    assert len(r["t"]) == 51250 and r.df == pytest.approx(20 / 1025, rel=1e-15)


def check_simulate(r, path, stderr):
    header, data = cli_csv_file(path)
    assert header == ["t", "zeta_1", "F", "F_total", "N_1", "N_2", "N_3", "N_4", "N_5", "N_6"]
    assert len(r["t"]) == len(data)
    for j, name in enumerate(header):
        assert_close(r[name], data[:, j], what=name)
    # The stderr summary is the package's summary at the CLI's digits.
    rows = [l.split("kingpin simulate: ", 1)[1].split() for l in stderr.splitlines()[2:]]
    lines = {" ".join(r[:-2]): r[-2:] for r in rows}
    s = r.summary
    for key, name, scale, digits in [("sigma_F [N]", "sigma_F", 1, 1), ("F_total min [N]", "F_total_min", 1, 1),
                                     ("F_total max [N]", "F_total_max", 1, 1),
                                     ("tire 3 off the ground [% of time]", "liftoff_share_3", 100, 2)]:
        assert lines[key] == [f"{scale * s['linear'][name]:.{digits}f}", f"{scale * s['nonlinear'][name]:.{digits}f}"], key
    dels = [l for l in stderr.splitlines() if "DEL of F" in l][0].split()[-2:]
    assert dels == [f"{s['linear']['DEL_rainflow']:.1f}", f"{s['nonlinear']['DEL_rainflow']:.1f}"]


def test_simulate_linear_is_the_cli_file(tmp_path):
    r_cli = cli("simulate", "--road", "C", "--speed", "20", "--seed", "3", "--duration", "4", "-o", tmp_path / "s.csv")
    r = kingpin.simulate(road="C", speed=20, seed=3, duration=4)
    assert list(r) == ["t", *[f"zeta_{i}" for i in range(1, 7)], "F", "F_total", *[f"N_{i}" for i in range(1, 7)]]
    check_simulate(r, tmp_path / "s.csv", r_cli.stderr)
    assert r.summary["options"] == [] and r.summary["road"] == "C"


def test_simulate_nonlinear_is_the_cli_file(tmp_path, nonlinear_vehicle):
    v, path = nonlinear_vehicle
    r_cli = cli("simulate", "--road", "E", "--speed", "25", "--seed", "11", "--duration", "3", "--dt", "0.0005",
                "--vehicle", path, "-o", tmp_path / "s.csv")
    r = kingpin.simulate(road="E", speed=25, seed=11, duration=3, dt=0.0005, vehicle=v)
    check_simulate(r, tmp_path / "s.csv", r_cli.stderr)
    assert "tire_liftoff" in r.summary["options"]
    s = r.summary["nonlinear"]
    assert s["liftoff_share_3"] > 0 and s["bump_stop_contacts"] > 0  # class E at 25 m/s: wheels off, stops hit


def test_simulate_psd_periodic_tire_liftoff_is_the_cli_file(tmp_path):
    r_cli = cli("simulate", "--psd", "1e-4,2.5", "--speed", "15", "--periodic", "--tire-liftoff", "--duration", "2",
                "--f-max", "15", "-o", tmp_path / "s.csv")
    r = kingpin.simulate(psd=(1e-4, 2.5), speed=15, periodic=True, tire_liftoff=True, duration=2, f_max=15)
    check_simulate(r, tmp_path / "s.csv", r_cli.stderr)


def test_simulate_without_arrays_gives_the_same_summary():
    a = kingpin.simulate(road="D", speed=20, duration=2)
    b = kingpin.simulate(road="D", speed=20, duration=2, arrays=False)
    assert len(b) == 0 and b.summary == a.summary


def test_simulate_periodic_road_is_realize_road():
    """zeta_2..zeta_6 of simulate (not in its CSV) against realize's RPC III channels: on the
    periodic road both sample the same line spectrum (simulate holds it in substeps)."""
    r = kingpin.realize(road="C", speed=20, seed=4, duration=2)
    s = kingpin.simulate(road="C", speed=20, seed=4, duration=2, periodic=True)
    n = len(r["t"])
    for i in range(1, 7):
        scale = np.abs(r[f"zeta_{i}"]).max()
        np.testing.assert_allclose(s[f"zeta_{i}"][:n], r[f"zeta_{i}"], rtol=0, atol=1e-9 * scale, err_msg=f"zeta_{i}")


def test_drive_is_the_cli_file(tmp_path, profile_csv, nonlinear_vehicle):
    path, _, _ = profile_csv
    v, vpath = nonlinear_vehicle
    for extra, kw in [([], {}), (["--keep-trend", "--dt", "0.004", "--vehicle", vpath], {"keep_trend": True, "dt": 0.004, "vehicle": v})]:
        cli("drive", "--profile", path, "--speed", "15", *extra, "-o", tmp_path / "d.csv")
        r = kingpin.drive(path, 15, **kw)
        header, data = cli_csv_file(tmp_path / "d.csv")
        assert header == list(r)
        for j, name in enumerate(header):
            assert_close(r[name], data[:, j], what=name)


# --- signals and files -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def signal(tmp_path_factory):
    x = kingpin.simulate(road="D", speed=20, seed=2, duration=5)["F"]
    path = tmp_path_factory.mktemp("signal") / "f.csv"
    path.write_text("t,F\n" + "".join(f"{i},{float(v)!r}\n" for i, v in enumerate(x)))
    return x, path


def test_rainflow_is_the_cli_cycles(signal):
    x, path = signal
    for extra, kw in [([], {}), (["--bins", "16"], {"bins": 16})]:
        header, rows = cli_table("rainflow", path, "--csv", *extra)
        assert header == ["range", "mean", "count"]
        ours = kingpin.rainflow(x, **kw)
        for j in range(3):
            assert_close(ours[j], [float(r[j]) for r in rows], what=header[j])
    assert len(ours[0]) == 16 * 16


def test_damage_is_the_cli_totals(signal):
    x, path = signal
    err = cli("rainflow", path, "--k", "3.5", "--n-ref", "2e6").stderr
    totals = dict(kv.split("=") for kv in err.split("totals: ")[1].split())
    d = kingpin.damage(x, k=3.5, n_ref=2e6, c=1e18)
    for name in ["sum_n_sk", "del", "cycles", "max_range", "max_residue"]:
        assert_close(d[name], float(totals[name]), what=name)
    assert_close(d["damage"], d["sum_n_sk"] / 1e18)
    assert d["del"] == pytest.approx((d["sum_n_sk"] / 2e6) ** (1 / 3.5), rel=1e-14)


def test_road_psd_is_the_cli_road_fit_and_estimate(profile_csv):
    path, x, z = profile_csv
    header, rows = cli_table("road", "--profile", path, "--csv", "--segment", "102.4")
    assert header == ["S_d0", "w", "iso_class", "length_m", "dx_m"]
    r = kingpin.road_psd(x, z, segment=102.4)
    for j, name in enumerate(header):
        if name == "iso_class":
            assert r[name] == rows[0][j]
        else:
            assert_close(r[name], float(rows[0][j]), what=name)
    header, rows = cli_table("road", "--profile", path, "--psd", "--segment", "102.4")
    assert header == ["Omega", "S_d", "S_d_fit"]
    for j, name in enumerate(header):
        assert_close(r[name], [float(row[j]) for row in rows], what=name)


def test_road_psd_resampled_is_the_cli(tmp_path):
    rng = np.random.default_rng(9)
    x = np.cumsum(rng.uniform(0.04, 0.06, 6000))
    z = np.cumsum(rng.normal(0, 1e-4, x.size))
    path = tmp_path / "p.csv"
    path.write_text("x,z\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(x, z)))
    header, rows = cli_table("road", "--profile", path, "--resample", "0.05", "--csv")
    r = kingpin.road_psd(x, z, resample=0.05)
    for j, name in enumerate(header):
        if name != "iso_class":
            assert_close(r[name], float(rows[0][j]), what=name)


def test_read_profile_is_the_cli_profile_csv_and_crg(tmp_path, profile_csv):
    import pycrg

    path, _, _ = profile_csv
    header, rows = cli_table("road", "--profile", path, "--print-profile", "--resample", "0.1")
    p = kingpin.read_profile(path, resample=0.1)
    assert_close(p["x"], [float(r[0]) for r in rows])
    assert_close(p["z"], [float(r[1]) for r in rows])
    rng = np.random.default_rng(1)
    grid = np.cumsum(rng.normal(0, 4e-4, (2000, 1)), axis=0) + np.array([[-0.001, 0.0, 0.002]])
    crg = tmp_path / "road.crg"
    pycrg.write(str(crg), grid, 0.05, np.array([-1.0, 0.0, 1.0]), fmt="KDBI", mods={})
    for extra, kw in [([], {}), (["--track-offset", "0.3"], {"track_offset": 0.3}), (["--track-width", "1.2"], {"track_width": 1.2})]:
        header, rows = cli_table("road", "--profile", crg, "--print-profile", *extra)
        p = kingpin.read_profile(crg, **kw)
        assert_close(p["x"], [float(r[0]) for r in rows])
        assert_close(p["z"], [float(r[1]) for r in rows])


def test_read_rpc3_is_the_independent_reader_and_the_cli_csv(tmp_path, profile_csv):
    import rpc3
    import rpc3.rpc3

    rpc3.rpc3.progressbar = False
    path, _, _ = profile_csv
    cli("drive", "--profile", path, "--speed", "20", "-o", tmp_path / "d.csv")
    cli("drive", "--profile", path, "--speed", "20", "-o", tmp_path / "d.rsp")
    ours = kingpin.read_rpc3(tmp_path / "d.rsp")
    theirs, params = rpc3.read(str(tmp_path / "d.rsp"))
    assert list(ours)[1:] == [c.name for c in theirs]
    assert ours.dt == params["DELTA_T"] and ours.data_type == "SHORT_INTEGER"
    header, data = cli_csv_file(tmp_path / "d.csv")
    for c in theirs:
        # rpc3-file's values are float32 of count x SCALE.
        np.testing.assert_array_equal(ours[c.name][: len(c.data)].astype(np.float32), c.data[: len(ours[c.name])])
        assert ours.units[c.name] == c.unit
        want = data[:, header.index(c.name)]
        step = np.abs(want).max() / 32752
        assert np.abs(ours[c.name] - want).max() <= 0.5 * step * (1 + 1e-9), c.name
    assert_close(ours["t"], data[:, 0])


def test_write_rpc3_reads_back_in_the_cli_and_the_independent_reader(tmp_path, signal):
    import rpc3
    import rpc3.rpc3

    rpc3.rpc3.progressbar = False
    x, _ = signal
    out = tmp_path / "f.rsp"
    kingpin.write_rpc3(out, {"F": x, "zeta": x * 1e-6}, dt=0.001, units={"zeta": "m"}, floating_point=True)
    assert not (tmp_path / "f.rsp.partial").exists()
    theirs, params = rpc3.read(str(out))
    assert [c.name for c in theirs] == ["F", "zeta"] and [c.unit for c in theirs] == ["N", "m"]
    np.testing.assert_array_equal(theirs[0].data[: len(x)], x.astype(np.float32))
    err = cli("rainflow", out, "--column", "F").stderr
    totals = dict(kv.split("=") for kv in err.split("totals: ")[1].split())
    back = kingpin.read_rpc3(out)
    assert_close(kingpin.damage(back["F"])["del"], float(totals["del"]))
    # A time series round trip keeps dt and units (SHORT_INTEGER: within half a step).
    s = kingpin.simulate(road="C", speed=20, duration=1)
    kingpin.write_rpc3(tmp_path / "s.rsp", s)
    b = kingpin.read_rpc3(tmp_path / "s.rsp")
    assert b.dt == s.dt and list(b) == list(s) and b.units == s.units
    for name in list(s)[1:]:
        step = np.abs(s[name]).max() / 32752
        assert np.abs(b[name] - s[name]).max() <= 0.5 * step * (1 + 1e-9), name


# --- vehicles --------------------------------------------------------------------------------

def test_vehicle_to_toml_is_kingpin_params(tmp_path, nonlinear_vehicle):
    assert kingpin.Vehicle().to_toml() == cli("params").stdout
    assert kingpin.Vehicle("paper-as-printed").to_toml() == cli("params", "--preset", "paper-as-printed").stdout
    v, path = nonlinear_vehicle
    assert v.to_toml() == cli("params", "--vehicle", path).stdout
    assert kingpin.Vehicle.from_toml(path) == v


def test_vehicle_to_dict_has_the_fmu_parameter_names():
    import xml.etree.ElementTree as ET

    md = ET.parse(ROOT / "modelDescription" / "modelDescription.xml").getroot()
    fmu = {}
    for sv in md.iter("ScalarVariable"):
        if sv.get("causality") == "parameter":
            child = sv[0]
            fmu[sv.get("name")] = (child.tag, child.get("start"))
    d = kingpin.Vehicle().to_dict()
    # Every key is an FMU parameter, and its value the FMU's start value (the FMU's defaults are
    # the corrected preset), but S_d0: the FMU's 0 takes it from road_class, 3 (C) by default.
    assert fmu["S_d0"][1] == "0" and fmu["road_class"][1] == "3"
    assert d["S_d0"] == 16e-6
    for name, value in d.items():
        assert name in fmu, name
        tag, start = fmu[name]
        if name == "S_d0":
            continue
        if tag == "Boolean":
            assert value is (start == "true"), name
        else:
            assert value == float(start), (name, value, start)
    # The FMU's other parameters are the run's, not the vehicle's.
    assert set(fmu) - set(d) == {"df", "k_SN", "N_ref", "T_DEL", "road_source", "road_class", "seed", "mode",
                                 "road_generator", "nonlinear_step_budget"}
    v = kingpin.Vehicle(k_14=3e6, S_d0=4e-6, f_max=15.0, gap_c_2=0.05, tire_liftoff=True)
    d = v.to_dict()
    assert (d["k_14"], d["S_d0"], d["f_max"], d["gap_c_2"], d["tire_liftoff"]) == (3e6, 4e-6, 15.0, 0.05, True)
    assert kingpin.Vehicle(**d) == kingpin.Vehicle(**kingpin.Vehicle(**d).to_dict())
    assert v["k_14"] == 3e6 and v.overrides == ["k_14", "road.S_d0", "road.f_max", "nonlinear.gap_c_2",
                                                 "nonlinear.tire_liftoff"]


def test_vehicle_pickles_bit_for_bit():
    import pickle

    v = kingpin.Vehicle(m_S=1 / 3 * 1e5, c_reb_2=12345.678, tire_liftoff=True)
    w = pickle.loads(pickle.dumps(v))
    assert w == v and w.to_dict() == v.to_dict()


def test_the_defaults_are_the_cli_defaults():
    """Every keyword default of a function equals the default of the CLI's flag of that name."""
    import inspect

    for fn, command in [(kingpin.analyze, "analyze"), (kingpin.fatigue, "fatigue"), (kingpin.extremes, "extremes"),
                        (kingpin.realize, "realize"), (kingpin.simulate, "simulate"), (kingpin.drive, "drive"),
                        (kingpin.mission, "mission")]:
        defaults = dict(kingpin._kingpin.cli_defaults(command))
        params = inspect.signature(fn).parameters
        for name, text in defaults.items():
            if name in ("seed",):
                assert params[name].default == int(text)
            elif name in params:
                want = params[name].default
                if isinstance(want, tuple):
                    assert [float(t) for t in text.split(",")] == list(want), (command, name)
                elif isinstance(want, str):
                    assert want == text, (command, name)
                else:
                    assert float(text) == want, (command, name)
            else:
                assert name in ("format", "rpc_float"), (command, name)
        for name, p in params.items():
            if p.default not in (None, False, True, inspect.Parameter.empty) and name not in ("arrays",):
                assert name in defaults, (command, name)


# --- the GIL ---------------------------------------------------------------------------------

def test_long_calls_release_the_gil():
    """A Python thread keeps running while simulate computes in another."""
    ticks = []
    done = threading.Event()

    def work():
        kingpin.simulate(road="C", speed=20, duration=900, arrays=False)
        done.set()

    t = threading.Thread(target=work)
    start = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    elapsed = time.perf_counter() - start
    assert elapsed > 0.2, elapsed  # long enough to tell
    # With the GIL held the loop would stall for the whole call; released, it ticks throughout.
    gaps = np.diff([start, *ticks])
    assert gaps.max() < 0.5 * elapsed, (gaps.max(), elapsed)
    assert len(ticks) > 50


def test_time_series_pickle_with_their_attributes():
    import pickle

    s = kingpin.simulate(road="C", speed=20, duration=0.5)
    t = pickle.loads(pickle.dumps(s))
    assert isinstance(t, kingpin.TimeSeries) and list(t) == list(s)
    assert t.dt == s.dt and t.units == s.units and t.summary == s.summary
    for k in s:
        np.testing.assert_array_equal(t[k], s[k])


def test_threads_compute_in_parallel_and_agree():
    """Four threads on the same cases give the single-thread numbers (no shared state)."""
    from concurrent.futures import ThreadPoolExecutor

    cases = [dict(road="C", speed=v, seed=s, duration=2) for v in (10, 20) for s in (1, 2)]
    alone = [kingpin.simulate(**c, arrays=False).summary for c in cases]
    with ThreadPoolExecutor(4) as ex:
        together = list(ex.map(lambda c: kingpin.simulate(**c, arrays=False).summary, cases))
    assert together == alone


def test_simulate_summary_del_at_k_and_n_ref_is_an_independent_rainflow_count(tmp_path):
    """--k/--n-ref (k, n_ref) set the S-N line of the summary's DEL_rainflow; the pip package
    rainflow counts F of the same run (its residue as half cycles, as ours)."""
    import rainflow

    r = kingpin.simulate(road="D", speed=20, seed=5, duration=6, k=3.0, n_ref=2e5)
    ranges_counts = np.array([(rng, n) for rng, n in rainflow.count_cycles(r["F"])])
    del_ref = (np.sum(ranges_counts[:, 1] * ranges_counts[:, 0] ** 3.0) / 2e5) ** (1.0 / 3.0)
    assert_close(r.summary["nonlinear"]["DEL_rainflow"], del_ref, rel=1e-12, what="DEL k=3")
    default = kingpin.simulate(road="D", speed=20, seed=5, duration=6, arrays=False)
    assert default.summary["nonlinear"]["DEL_rainflow"] != r.summary["nonlinear"]["DEL_rainflow"]
    r_cli = cli("simulate", "--road", "D", "--speed", "20", "--seed", "5", "--duration", "6", "--k", "3",
                "--n-ref", "2e5", "-o", tmp_path / "s.csv")
    assert "DEL of F [N] (k = 3, N_ref = 2e5)" in r_cli.stderr
    assert f"{r.summary['nonlinear']['DEL_rainflow']:.1f}" in r_cli.stderr
