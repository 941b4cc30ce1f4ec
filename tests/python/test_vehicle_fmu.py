"""A vehicle file that is not the default, applied to the FMU: as fmpy start values read from
the TOML (Python's own tomllib) and from the SSP 1.0 .ssv (fmpy's SSP reader). The FMU's
f_1..f_9, F_stat and sigma_F must equal the CLI's to 1e-12 relative. The .ssv is validated
against the SSP 1.0 XSD that fmpy ships."""
import math
import pathlib
import tomllib

import fmpy
import fmpy.ssp.ssd
import pytest
from lxml import etree

from fmu_support import assert_fmu_matches_simulate, csv_rows, fmu_path, kingpin_cli, model_description

SSV_XSD = pathlib.Path(fmpy.__file__).parent / "ssp" / "schema" / "SystemStructureParameterValues.xsd"
NS = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}

# A 30 t semitrailer with other springs, geometry, road shape and band: only some keys, on top of
# the corrected set. S_d0 is class D's 4^3 * 1e-6 m3/rad; v = 15 m/s.
VEHICLE = """\
base = "corrected"
m_T = 30000.0
I_T = 301000.5
k_4 = 420000.0
k_5 = 420000.0
c_14 = 1500.0
L_SB = 2.6
L_4T = -0.9
v = 15.0
g = 9.80665

[road]
S_d0 = 6.4e-5
w = 2.3
L_min = 0.2
l_op = 0.15
f_max = 15.0
"""
ROAD, SPEED = "D", "15"
CALCULATED = [f"f_{i}" for i in range(1, 10)] + ["F_stat", "sigma_F"]


def kingpin(*args):
    return kingpin_cli(*args).stdout


def vehicle_and_ssv(tmp_path_factory, name, text):
    """The vehicle file `text` written as NAME.toml and the .ssv `kingpin params` makes of it."""
    d = tmp_path_factory.mktemp(name)
    vehicle = d / f"{name}.toml"
    vehicle.write_text(text)
    ssv = d / f"{name}.ssv"
    kingpin("params", "--vehicle", vehicle, "--ssv", ssv)
    return vehicle, ssv


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    return vehicle_and_ssv(tmp_path_factory, "truck30", VEHICLE)


def cli_values(vehicle):
    """f_1..f_9, F_stat and sigma_F from the CLI, in full precision."""
    f = csv_rows(kingpin("frequencies", "--vehicle", vehicle, "--csv", "--full-precision"))
    row = csv_rows(kingpin("analyze", "--vehicle", vehicle, "--road", ROAD, "--speeds", SPEED,
                           "--csv", "--full-precision"))[0]
    values = {f"f_{r['mode']}": float(r["f_hz"]) for r in f}
    values.update(F_stat=float(row["F_stat"]), sigma_F=float(row["sigma_F"]))
    return values


def fmu_values(start_values):
    """The calculated parameters of the FMU started with `start_values`, through fmpy."""
    r = fmpy.simulate_fmu(fmu_path(), start_values=start_values, stop_time=0.01, step_size=1e-3,
                          output=CALCULATED)
    return {n: float(r[n][-1]) for n in CALCULATED}


def assert_equal_12(fmu, cli):
    for n in CALCULATED:
        assert math.isclose(fmu[n], cli[n], rel_tol=1e-12, abs_tol=0.0), (n, fmu[n], cli[n])


def test_params_prints_the_file_on_top_of_its_base(files):
    vehicle, _ = files
    full = tomllib.loads(kingpin("params", "--vehicle", vehicle))
    partial = tomllib.loads(VEHICLE)
    default = tomllib.loads(kingpin("params"))
    for table in (None, "road"):
        got = full[table] if table else full
        mine = partial.get(table, {}) if table else partial
        base = default[table] if table else default
        for key, x in got.items():
            if isinstance(x, dict):
                continue
            # Exactly the file's value where it sets the key, else the base's.
            assert x == mine.get(key, base[key]), key
    # Every FMU Real parameter except the generator's df is a key of the file.
    names = {k for k, x in full.items() if not isinstance(x, (dict, str))} | set(full["road"])
    fmu = {v.name for v in model_description().modelVariables
           if v.causality == "parameter" and v.type == "Real"}
    # The nonlinear options are keys of the file's [nonlinear] table, which
    # `kingpin params` writes only where they differ from their defaults.
    nonlinear = {f"{p}_{k}" for p in ("gap_c", "gap_r", "k_bs", "c_reb", "F_fr") for k in range(1, 7)} | {"v_fr"}
    names |= set(full.get("nonlinear", {}))
    assert fmu - names - nonlinear == {"df", "k_SN", "N_ref", "T_DEL"} and names <= fmu | {"tire_liftoff"}


def test_fmu_started_from_the_toml_equals_the_cli(files):
    vehicle, _ = files
    full = tomllib.loads(kingpin("params", "--vehicle", vehicle))
    start = {k: x for k, x in full.items() if isinstance(x, float)}
    start.update(full["road"])
    fmu = fmu_values(start)
    cli = cli_values(vehicle)
    assert_equal_12(fmu, cli)
    # Not the default truck: the file moves every compared value.
    default = fmu_values({"v": 15.0, "road_class": 4, "w": 2.3})
    for n in ["f_1", "F_stat", "sigma_F"]:
        assert abs(default[n] / fmu[n] - 1) > 1e-3, n


def test_ssv_is_valid_ssp_1_0(files):
    _, ssv = files
    schema = etree.XMLSchema(etree.parse(str(SSV_XSD)))
    doc = etree.parse(str(ssv))
    assert schema.validate(doc), schema.error_log
    root = doc.getroot()
    assert root.tag == "{%s}ParameterSet" % NS["ssv"] and root.get("version") == "1.0"
    # The units of the parameters are the FMU's, and defined as in its modelDescription.xml.
    md = model_description()
    fmu_unit = {v.name: v.unit for v in md.modelVariables}
    for p in root.findall("ssv:Parameters/ssv:Parameter", NS):
        assert p.find("ssv:Real", NS).get("unit") == fmu_unit[p.get("name")], p.get("name")
    md_units = {u.name: u.baseUnit for u in md.unitDefinitions}
    defined = root.findall("ssv:Units/ssc:Unit", NS)
    used = {p.find("ssv:Real", NS).get("unit") for p in root.findall("ssv:Parameters/ssv:Parameter", NS)}
    assert {u.get("name") for u in defined} == used
    for u in defined:
        b = u.find("ssc:BaseUnit", NS)
        ref = md_units[u.get("name")]
        for e in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]:
            assert int(b.get(e, "0")) == (getattr(ref, e) if ref else 0), (u.get("name"), e)
    # A broken document fails the same validation (the check can fail).
    bad = etree.fromstring(etree.tostring(root).replace(b'version="1.0"', b'version="one"'))
    assert not schema.validate(bad)


def test_fmu_started_from_the_ssv_equals_the_cli(files):
    vehicle, ssv = files
    ps = fmpy.ssp.ssd.read_ssv(str(ssv))  # fmpy's reader, validating against the XSD again
    start = {p.name: float(p.value) for p in ps.parameters}
    full = tomllib.loads(kingpin("params", "--vehicle", vehicle))
    flat = {k: x for k, x in full.items() if isinstance(x, float)} | full["road"]
    assert start == flat  # bit for bit, both text forms read back to the same doubles
    assert_equal_12(fmu_values(start), cli_values(vehicle))


# A vehicle file with nonlinear options (docs/nonlinear.md) on road D at 25 m/s: the .ssv must
# carry each with the FMU's name and type, and applied to the FMU they must change it as the
# file changes `kingpin simulate`. gap_r_5 = inf is set explicitly (an xs:double INF).
NONLINEAR = """\
base = "corrected"
v = 25.0

[road]
S_d0 = 6.4e-5

[nonlinear]
tire_liftoff = true
gap_c_4 = 0.005
gap_r_5 = inf
k_bs_4 = 4e6
c_reb_1 = 30000.0
F_fr_2 = 200.0
"""
N = [f"N_{k}" for k in range(1, 7)]
B = [f"B_{k}" for k in range(1, 7)]


@pytest.fixture(scope="module")
def nonlinear_files(tmp_path_factory):
    return vehicle_and_ssv(tmp_path_factory, "rough", NONLINEAR)


def ssv_start_values(ssv):
    """The .ssv as fmpy start values, read by fmpy's SSP reader (which validates it)."""
    ps = fmpy.ssp.ssd.read_ssv(str(ssv))
    return {p.name: (p.value == "true") if p.type == "Boolean" else float(p.value) for p in ps.parameters}


def test_ssv_carries_the_nonlinear_options_with_their_fmu_names_and_types(nonlinear_files):
    _, ssv = nonlinear_files
    schema = etree.XMLSchema(etree.parse(str(SSV_XSD)))
    assert schema.validate(etree.parse(str(ssv))), schema.error_log
    ps = fmpy.ssp.ssd.read_ssv(str(ssv))
    md = {v.name: v for v in model_description().modelVariables}
    # Every parameter of the .ssv is an FMU parameter, with its type and unit.
    for p in ps.parameters:
        v = md[p.name]
        assert v.causality == "parameter" and v.type == p.type, (p.name, v.type, p.type)
        if p.type == "Real":
            assert p.unit == v.unit, p.name
    # Every option the file sets, with its value (Python's tomllib reads the file).
    options = tomllib.loads(NONLINEAR)["nonlinear"]
    start = ssv_start_values(ssv)
    for k, x in options.items():
        assert start[k] == x and type(start[k]) is type(x), (k, start[k], x)
    assert md["tire_liftoff"].type == "Boolean"
    # The other parameters are the linear keys, as for a vehicle without options.
    full = tomllib.loads(kingpin("params", "--vehicle", nonlinear_files[0]))
    linear = {k for k, x in full.items() if isinstance(x, float)} | set(full["road"])
    assert {p.name for p in ps.parameters} == linear | set(options)


def test_the_ssv_options_change_the_fmu_as_the_vehicle_file_changes_kingpin_simulate(
        nonlinear_files, tmp_path):
    vehicle, ssv = nonlinear_files
    start = ssv_start_values(ssv)
    options = set(tomllib.loads(NONLINEAR)["nonlinear"])
    run = lambda s: fmpy.simulate_fmu(  # noqa: E731
        fmu_path(), start_values={**s, "road_source": 3}, output=["F"] + N + B,
        stop_time=2.0, step_size=1e-3, output_interval=1e-3)
    fmu = run(start)
    linear = run({k: x for k, x in start.items() if k not in options})
    # `kingpin simulate` on the vehicle file: the same streaming road (seed 1, the FMU's default).
    path = tmp_path / "sim.csv"
    kingpin("simulate", "--vehicle", vehicle, "--road", "D", "--speed", "25", "--seed", "1",
            "--duration", "2", "-o", path)
    scale = assert_fmu_matches_simulate(fmu, csv_rows(path.read_text()), N)
    # And the options do change the FMU: lift-off (N_i >= 0 where the linear tire pulls), the
    # bump stop of axle 4, and F itself.
    n_nl = [min(fmu[n]) for n in N]
    n_lin = [min(linear[n]) for n in N]
    assert min(n_nl) >= 0.0 and min(n_lin) < 0.0, (n_nl, n_lin)
    assert max(abs(x) for x in fmu["B_4"]) > 0.0 and max(abs(x) for x in linear["B_4"]) == 0.0
    diff = max(abs(a - b) for a, b in zip(fmu["F"], linear["F"]))
    assert diff > 0.05 * scale, (diff, scale)
