"""Bad input to the Python package: a ValueError whose message is the CLI's error line for the
same input (`kingpin <command>: <what>: <why>` on the CLI's stderr), never a crash of the
interpreter, never a NaN or a silent clamp."""
import math
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import kingpin

ROOT = pathlib.Path(__file__).resolve().parents[2]
KINGPIN = ROOT / "target" / "release" / "kingpin"
DAMPERS = ["c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_11", "c_12", "c_13", "c_14", "c_15", "c_16"]


def cli_error(*args):
    """The CLI's error line for args (exit status 2)."""
    r = subprocess.run([str(KINGPIN), *map(str, args)], capture_output=True, text=True, check=False)
    assert r.returncode == 2, (args, r.returncode, r.stderr)
    lines = [l for l in r.stderr.splitlines() if "warning" not in l and "note:" not in l]
    assert len(lines) == 1, r.stderr
    return lines[0]


def python_error(fn, *args, **kw):
    with pytest.raises(ValueError) as e:
        fn(*args, **kw)
    return str(e.value)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad")
    (d / "undamped.toml").write_text('base = "corrected"\n' + "".join(f"{c} = 0.0\n" for c in DAMPERS))
    (d / "typo.toml").write_text('base = "corrected"\nk14 = 2.5e6\n')
    (d / "negative.toml").write_text("k_14 = -1.0\n")
    x = np.arange(4001) * 0.05
    (d / "profile.csv").write_text("x,z\n" + "".join(f"{a!r},{0.004 * math.sin(0.9 * a)!r}\n" for a in x))
    (d / "short.csv").write_text("x,z\n0,0\n1,0\n")
    mission = 'life_km = 1000\n[[segment]]\nroad = "C"\nspeed = 20\nshare = 0.6\n'
    (d / "mission.toml").write_text(mission + '[[segment]]\nroad = "D"\nspeed = 10\nshare = 0.4\n')
    (d / "shares.toml").write_text(mission + '[[segment]]\nroad = "D"\nspeed = 10\nshare = 0.3\n')
    (d / "typo_mission.toml").write_text(mission + '[[segment]]\nroad = "D"\nspead = 10\nshare = 0.4\n')
    (d / "nan.csv").write_text("x,z\n" + "".join(f"{i},{'nan' if i == 5 else 0.001 * i}\n" for i in range(20)))
    return d


# Each case: the Python call and the CLI arguments of the same input.
CASES = [
    ("speed <= 0", lambda f: kingpin.analyze(speeds=[10, -1]), lambda f: ["analyze", "--speeds", "10,-1"]),
    ("NaN speed", lambda f: kingpin.analyze(speeds=[math.nan]), lambda f: ["analyze", "--speeds", "nan"]),
    ("unknown class", lambda f: kingpin.analyze(road="B,X"), lambda f: ["analyze", "--road", "B,X"]),
    ("road and psd", lambda f: kingpin.analyze(road="C", psd=(1e-5, 2)), lambda f: ["analyze", "--road", "C", "--psd", "1e-5,2"]),
    ("bad psd", lambda f: kingpin.fatigue(psd=(1e-5, 12)), lambda f: ["fatigue", "--psd", "1e-5,12"]),
    ("f_max", lambda f: kingpin.analyze(f_max=-3.0), lambda f: ["analyze", "--f-max", "-3"]),
    ("k <= 0", lambda f: kingpin.fatigue(k=0), lambda f: ["fatigue", "--k", "0"]),
    ("NaN n_ref", lambda f: kingpin.fatigue(n_ref=math.nan), lambda f: ["fatigue", "--n-ref", "nan"]),
    ("duration", lambda f: kingpin.extremes(duration=0.0), lambda f: ["extremes", "--duration", "0"]),
    ("short duration", lambda f: kingpin.extremes(duration=0.01), lambda f: ["extremes", "--duration", "0.01"]),
    ("missing profile", lambda f: kingpin.analyze(profile=f / "missing.csv"), lambda f: ["analyze", "--profile", f / "missing.csv"]),
    ("short profile", lambda f: kingpin.analyze(profile=f / "short.csv"), lambda f: ["analyze", "--profile", f / "short.csv"]),
    ("NaN in a profile", lambda f: kingpin.analyze(profile=f / "nan.csv"), lambda f: ["analyze", "--profile", f / "nan.csv"]),
    ("preset", lambda f: kingpin.analyze(preset="empty"), lambda f: ["analyze", "--preset", "empty"]),
    ("preset and vehicle", lambda f: kingpin.analyze(preset="corrected", vehicle=kingpin.Vehicle()),
     lambda f: ["analyze", "--vehicle", "<Vehicle>", "--preset", "corrected"]),
    ("missing vehicle", lambda f: kingpin.analyze(vehicle=f / "missing.toml"), lambda f: ["analyze", "--vehicle", f / "missing.toml"]),
    ("unknown key", lambda f: kingpin.analyze(vehicle=f / "typo.toml"), lambda f: ["analyze", "--vehicle", f / "typo.toml"]),
    ("unstable file", lambda f: kingpin.analyze(vehicle=f / "undamped.toml"), lambda f: ["analyze", "--vehicle", f / "undamped.toml"]),
    ("unstable file, simulate", lambda f: kingpin.simulate(road="C", speed=20, vehicle=f / "undamped.toml"),
     lambda f: ["simulate", "--road", "C", "--speed", "20", "--vehicle", f / "undamped.toml", "-o", f / "x.csv"]),
    ("seed", lambda f: kingpin.realize(road="C", speed=20, seed=-1), lambda f: ["realize", "--road", "C", "--speed", "20", "--seed", "-1", "-o", f / "x.csv"]),
    ("seed range", lambda f: kingpin.simulate(road="C", speed=20, seed=2**31), lambda f: ["simulate", "--road", "C", "--speed", "20", "--seed", str(2**31), "-o", f / "x.csv"]),
    ("no road", lambda f: kingpin.realize(speed=20), lambda f: ["realize", "--speed", "20", "-o", f / "x.csv"]),
    ("no speed", lambda f: kingpin.simulate(road="C"), lambda f: ["simulate", "--road", "C", "-o", f / "x.csv"]),
    ("dt aliasing", lambda f: kingpin.realize(road="C", speed=20, dt=0.05), lambda f: ["realize", "--road", "C", "--speed", "20", "--dt", "0.05", "-o", f / "x.csv"]),
    ("NaN dt", lambda f: kingpin.simulate(road="C", speed=20, dt=math.nan), lambda f: ["simulate", "--road", "C", "--speed", "20", "--dt", "nan", "-o", f / "x.csv"]),
    ("inf duration", lambda f: kingpin.simulate(road="C", speed=20, duration=math.inf), lambda f: ["simulate", "--road", "C", "--speed", "20", "--duration", "inf", "-o", f / "x.csv"]),
    ("amplitudes", lambda f: kingpin.realize(road="C", speed=20, amplitudes="gauss"), lambda f: ["realize", "--road", "C", "--speed", "20", "--amplitudes", "gauss", "-o", f / "x.csv"]),
    ("drive: missing profile", lambda f: kingpin.drive(f / "missing.csv", 10), lambda f: ["drive", "--profile", f / "missing.csv", "--speed", "10", "-o", f / "x.csv"]),
    ("drive: dt", lambda f: kingpin.drive(f / "profile.csv", 10, dt=0.0), lambda f: ["drive", "--profile", f / "profile.csv", "--speed", "10", "--dt", "0", "-o", f / "x.csv"]),
    ("drive: unstable", lambda f: kingpin.drive(f / "profile.csv", 10, vehicle=f / "undamped.toml"),
     lambda f: ["drive", "--profile", f / "profile.csv", "--speed", "10", "--vehicle", f / "undamped.toml", "-o", f / "x.csv"]),
    ("drive: track of a CSV", lambda f: kingpin.drive(f / "profile.csv", 10, track_width=1.5),
     lambda f: ["drive", "--profile", f / "profile.csv", "--speed", "10", "--track-width", "1.5", "-o", f / "x.csv"]),
    ("mission: missing file", lambda f: kingpin.mission(f / "missing.toml"), lambda f: ["mission", f / "missing.toml"]),
    ("mission: shares", lambda f: kingpin.mission(f / "shares.toml"), lambda f: ["mission", f / "shares.toml"]),
    ("mission: unknown key", lambda f: kingpin.mission(f / "typo_mission.toml"), lambda f: ["mission", f / "typo_mission.toml"]),
    ("mission: k", lambda f: kingpin.mission(f / "mission.toml", k=-1), lambda f: ["mission", f / "mission.toml", "--k", "-1"]),
    ("mission: td_duration", lambda f: kingpin.mission(f / "mission.toml", time_domain=True, td_duration=0.0),
     lambda f: ["mission", f / "mission.toml", "--time-domain", "--td-duration", "0"]),
    ("mission: seed without time_domain", lambda f: kingpin.mission(f / "mission.toml", seed=3),
     lambda f: ["mission", f / "mission.toml", "--seed", "3"]),
    ("mission: unstable vehicle", lambda f: kingpin.mission(f / "mission.toml", vehicle=f / "undamped.toml"),
     lambda f: ["mission", f / "mission.toml", "--vehicle", f / "undamped.toml"]),
    ("mission: preset and vehicle", lambda f: kingpin.mission(f / "mission.toml", preset="corrected", vehicle=kingpin.Vehicle()),
     lambda f: ["mission", f / "mission.toml", "--vehicle", "<Vehicle>", "--preset", "corrected"]),
    ("rainflow bins", lambda f: kingpin.rainflow([1.0, 2.0, 1.0], bins=0), lambda f: ["rainflow", f / "profile.csv", "--column", "z", "--bins", "0"]),
    ("damage k", lambda f: kingpin.damage([1.0, 2.0, 1.0], k=-2), lambda f: ["rainflow", f / "profile.csv", "--column", "z", "--k", "-2"]),
]


@pytest.mark.parametrize("name,call,args", CASES, ids=[c[0] for c in CASES])
def test_errors_are_the_cli_error_lines(files, name, call, args):
    assert python_error(call, files) == cli_error(*args(files))


def test_an_unstable_vehicle_object_is_refused_with_the_rule(files):
    v = kingpin.Vehicle(**{c: 0.0 for c in DAMPERS})
    want = cli_error("analyze", "--vehicle", files / "undamped.toml")
    rule = want.split(f"{files / 'undamped.toml'}: ", 1)[1]
    for fn in [lambda: kingpin.analyze(vehicle=v), lambda: kingpin.fatigue(vehicle=v), lambda: kingpin.extremes(vehicle=v),
               lambda: kingpin.realize(road="C", speed=10, vehicle=v), lambda: kingpin.simulate(road="C", speed=10, vehicle=v),
               lambda: kingpin.drive(files / "profile.csv", 10, vehicle=v),
               lambda: kingpin.mission(files / "mission.toml", vehicle=v)]:
        msg = python_error(fn)
        assert msg.endswith(": " + rule), msg
    with pytest.raises(ValueError, match="unstable"):
        v.check_stable()
    kingpin.Vehicle().check_stable()


def test_vehicle_errors_are_the_vehicle_file_errors(files, tmp_path):
    for key, value in [("k_14", -1.0), ("m_S", math.nan), ("L_min", 500.0), ("f_max", 0.0), ("gap_c_3", -0.01),
                       ("k_bs_1", math.inf), ("c_1", -5.0), ("I_S", 0.0)]:
        table = {"L_min": "road", "f_max": "road", "gap_c_3": "nonlinear", "k_bs_1": "nonlinear"}.get(key)
        text = f"[{table}]\n" if table else ""
        literal = {math.inf: "inf"}.get(value, repr(value))
        text += f"{key} = {literal}\n"
        path = tmp_path / "v.toml"
        path.write_text(text)
        want = cli_error("params", "--vehicle", path)
        # The file's error after `file:line:column: `.
        rule = want.split(f"{path}:", 1)[1].split(": ", 1)[1]
        assert python_error(kingpin.Vehicle, **{key: value}) == rule, key
    assert "did you mean m_S?" in python_error(kingpin.Vehicle, m_s=1.0)
    assert "did you mean k_14?" in python_error(kingpin.Vehicle, k14=1.0)
    assert "did you mean S_d0?" in python_error(kingpin.Vehicle, Sd0=1.0)
    assert "tire_liftoff" in python_error(kingpin.Vehicle, tire_liftoff=2)
    assert "unknown preset" in python_error(kingpin.Vehicle, "nope")
    assert "is not a number" in python_error(kingpin.Vehicle, m_S="heavy")
    msg = python_error(kingpin.Vehicle.from_toml, files / "typo.toml")
    assert msg == cli_error("params", "--vehicle", files / "typo.toml").split("--vehicle: ", 1)[1]
    assert "cannot read the vehicle file" in python_error(kingpin.Vehicle.from_toml, files / "missing.toml")


def test_signal_errors(files):
    assert python_error(kingpin.rainflow, [0.0, 1.0, math.nan, 2.0]) == \
        "kingpin rainflow: x: sample 2 (0-based) is NaN: the signal must be finite numbers"
    assert "sample 1 (0-based) is inf" in python_error(kingpin.damage, [0.0, math.inf, 2.0])
    assert "sample 3" in python_error(kingpin.rainflow, [0.0, 1.0, 0.5, -math.inf], bins=4)
    assert "empty" in python_error(kingpin.rainflow, np.array([]))
    assert "empty" in python_error(kingpin.damage, [])
    assert "one dimension" not in python_error(kingpin.rainflow, np.zeros((3, 3)))
    assert "2 dimensions" in python_error(kingpin.rainflow, np.zeros((3, 3)))
    assert "expected numbers" in python_error(kingpin.rainflow, np.array(["a", "b"]))
    assert python_error(kingpin.damage, [1.0, 2.0, 1.0], c=-1.0) == "kingpin rainflow: --c: -1 must be a finite number > 0"
    # A strided view is counted as its values.
    x = np.sin(np.arange(2000) * 0.1)
    assert kingpin.damage(x[::2]) == kingpin.damage(x[::2].copy())


def test_profile_errors(files):
    x = np.arange(100) * 0.1
    z = np.zeros(100)
    assert "index 3: z = NaN is not finite" in python_error(kingpin.road_psd, x, np.where(np.arange(100) == 3, np.nan, z))
    assert "index 1: x = 0 does not increase" in python_error(kingpin.road_psd, np.r_[0.0, 0.0, x[2:]], z)
    assert "differs from the first step" in python_error(kingpin.road_psd, np.r_[x[:50], x[50:] + 0.01], z)
    assert "one length" in python_error(kingpin.road_psd, x, z[:50])
    assert "only 0 data rows" in python_error(kingpin.road_psd, [], [])
    assert "--resample" in python_error(kingpin.road_psd, x, z, resample=-1.0)
    assert python_error(kingpin.read_profile, files / "missing.csv") == cli_error("road", "--profile", files / "missing.csv")
    assert python_error(kingpin.read_profile, files / "nan.csv") == cli_error("road", "--profile", files / "nan.csv")


def test_rpc3_errors(tmp_path):
    assert "cannot read" in python_error(kingpin.read_rpc3, tmp_path / "missing.rsp")
    (tmp_path / "junk.rsp").write_bytes(b"not an rpc file" * 100)
    python_error(kingpin.read_rpc3, tmp_path / "junk.rsp")
    assert "dt" in python_error(kingpin.write_rpc3, tmp_path / "a.rsp", {"F": [1.0, 2.0]})
    assert "point 1 (0-based) is NaN" in python_error(kingpin.write_rpc3, tmp_path / "a.rsp", {"F": [1.0, math.nan]}, 0.1)
    assert "no points" in python_error(kingpin.write_rpc3, tmp_path / "a.rsp", {"F": []}, 0.1)
    assert "points, the first channel" in python_error(kingpin.write_rpc3, tmp_path / "a.rsp", {"F": [1.0, 2.0], "G": [1.0]}, 0.1)
    assert "dt = 0 s" in python_error(kingpin.write_rpc3, tmp_path / "a.rsp", {"F": [1.0, 2.0]}, 0.0)
    assert "cannot write" in python_error(kingpin.write_rpc3, tmp_path / "no" / "dir" / "a.rsp", {"F": [1.0, 2.0]}, 0.1)
    assert not (tmp_path / "a.rsp").exists() and not (tmp_path / "a.rsp.partial").exists()


def test_arrays_over_a_gigabyte_need_force():
    msg = python_error(kingpin.simulate, road="C", speed=20, duration=36000.0)
    # 36 000 001 rows of t, zeta_1..zeta_6, F, F_total, N_1..N_6 in 8-byte floats.
    assert msg == ("kingpin simulate: the arrays would be 4.32 GB (36 000 001 rows of 15 channels; set by "
                   "--duration 36000 s and --dt 0.001 s); more than 1.00 GB needs force=True"), msg
    msg = python_error(kingpin.realize, road="C", speed=20, duration=20000.0)
    assert "(20 000 000 rows of 9 channels" in msg and "force=True" in msg, msg
    # Without arrays nothing is stored: no limit (not run here).


def test_bad_calls_never_crash_the_interpreter(files):
    """Every bad call in a fresh interpreter: each raises, and the interpreter is alive after."""
    script = textwrap.dedent(f"""
        import math, numpy as np, kingpin
        files = {str(files)!r}
        calls = [
            lambda: kingpin.rainflow(np.full(10, np.nan)),
            lambda: kingpin.rainflow(np.array([], dtype=np.float32)),
            lambda: kingpin.rainflow(object()),
            lambda: kingpin.damage(np.zeros((2, 2))),
            lambda: kingpin.road_psd(np.arange(10.0), np.arange(9.0)),
            lambda: kingpin.road_psd(np.full(100, np.inf), np.zeros(100)),
            lambda: kingpin.analyze(speeds=[]),
            lambda: kingpin.analyze(speeds=[1e308 * 10]),
            lambda: kingpin.analyze(points=0),
            lambda: kingpin.analyze(points=-5),
            lambda: kingpin.analyze(points=10**30),
            lambda: kingpin.fatigue(k=1e300),
            lambda: kingpin.realize(road="C", speed=1e-300, duration=1),
            lambda: kingpin.realize(road="C", speed=20, duration=1e12, dt=1e-9),
            lambda: kingpin.simulate(road="C", speed=20, duration=1e-9),
            lambda: kingpin.simulate(road="C", speed=1e300, duration=0.1),
            lambda: kingpin.simulate(road="C", speed=20, vehicle=kingpin.Vehicle(**{{c: 0.0 for c in {DAMPERS!r}}})),
            lambda: kingpin.drive(files + "/short.csv", 10),
            lambda: kingpin.drive(files + "/profile.csv", 0.0),
            lambda: kingpin.Vehicle(m_S=-1.0),
            lambda: kingpin.Vehicle(**{{"L_1S": 0.0, "L_S2": 0.0}}),
            lambda: kingpin.Vehicle.from_toml_str("m_S = [1, 2]"),
            lambda: kingpin.Vehicle.from_toml_str("\\x00\\xff"),
            lambda: kingpin.mission(files),
            lambda: kingpin.mission(files + "/mission.toml", points=10**30),
            lambda: kingpin.mission(files + "/mission.toml", time_domain=True, td_duration=math.nan),
            lambda: kingpin.read_rpc3(files),
            lambda: kingpin.read_profile(files),
            lambda: kingpin.write_rpc3(files, {{"F": [1.0, 2.0]}}, 0.1),
        ]
        raised = 0
        for i, c in enumerate(calls):
            try:
                c()
            except (ValueError, TypeError) as e:
                assert str(e), i
                raised += 1
            else:
                print("no error:", i)
        print("alive", raised, len(calls))
    """)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    last = r.stdout.strip().splitlines()[-1].split()
    assert last[0] == "alive" and last[1] == last[2], r.stdout
