"""ASAM's own OpenCRG sample files (tests/data/opencrg, copied unchanged from asam-ev/OpenCRG)
against the OpenCRG C library: pycrg (the ASAM OpenCRG C API, pinned in tests/requirements.txt)
loads each file as the OpenCRG tools do (`DataSet.open`: its modifiers applied, or OpenCRG's
default modifiers where it has no `$ROAD_CRG_MODS` block; its options on the contact point) and
evaluates z(u, v); kingpin reads the same file (`kingpin road --profile FILE --print-profile`)
and must give the same heights on the reference line (v = 0) and on the tracks at v = ±0.5 m,
at every cross section, to 1e-6 m. A sample the C library cannot load, kingpin must refuse with
a clear error (exit status 2, the file and line, nothing on stdout)."""
import pathlib

import numpy as np
import pycrg
import pytest
from pycrg.errors import OpenCRGLoadError

from fmu_support import kingpin_cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "opencrg"
TEXT = sorted((DATA / "crg-txt").glob("*.crg"))
BINARY = DATA / "c-api" / "demo" / "bin" / "belgian_block.crg"
SAMPLES = TEXT + [BINARY]
TRACKS = (0.0, -0.5, 0.5)
# The only sample the C library refuses: it references ../../../crg-txt/handmade_sloped_opt.crg,
# which is not in the repository.
REFUSED = {"testOptionBorderMode.crg"}


def profile(path, *track):
    r = kingpin_cli("road", "--profile", path, "--print-profile", *track, ok=False)
    assert r.returncode == 0, f"kingpin on {path.name} {track}: {r.stderr}"
    lines = r.stdout.splitlines()
    assert lines[0] == "x,z"
    return np.array([[float(x) for x in l.split(",")] for l in lines[1:]])


def test_the_samples_are_all_of_asams():
    names = {p.name for p in TEXT}
    assert len(TEXT) == 17 and BINARY.is_file()
    assert len([n for n in names if n.startswith("handmade_")]) == 13
    assert {"fileref.crg", "fileref_mods.crg", "fileref_opts.crg"} | REFUSED <= names
    assert (DATA / "LICENSE").is_file() and (DATA / "README.md").is_file()


@pytest.mark.parametrize("path", SAMPLES, ids=lambda p: p.name)
def test_sample_equals_the_opencrg_c_library(path):
    if path.name in REFUSED:
        with pytest.raises(OpenCRGLoadError):
            pycrg.DataSet.open(str(path))
        r = kingpin_cli("road", "--profile", path, "--print-profile", ok=False)
        assert r.returncode == 2 and r.stdout == "" and f"{path.name}:" in r.stderr, r
        return
    ds = pycrg.DataSet.open(str(path))
    cp = ds.create_contact_point()
    (u0, u1), (v0, v1) = ds.u_range(), ds.v_range()
    du = ds.increments()[0]
    centre = profile(path)
    u = centre[:, 0]
    # The cross sections: from u_start every increment to u_end, as the C library has them.
    np.testing.assert_allclose(u, u0 + du * np.arange(len(u)), rtol=0, atol=1e-9)
    assert abs(u[-1] - u1) < 1e-9, (u[-1], u1)
    c_lib = {}
    for v in TRACKS:
        if not v0 <= v <= v1:
            # Beyond the road the C library extends its border (BORDER_MODE_V); kingpin refuses
            # rather than extend silently (handmade_straight_minimalist.crg spans v = 0 ... 3 m).
            r = kingpin_cli("road", "--profile", path, "--print-profile", "--track-offset", v, ok=False)
            assert r.returncode == 2 and r.stdout == "", r
            assert f"v = {v} m lies outside" in r.stderr and path.name in r.stderr, r.stderr
            continue
        ours = profile(path, "--track-offset", v)
        np.testing.assert_array_equal(ours[:, 0], u)
        c_lib[v] = np.array([cp.uv_to_z(float(ui), v) for ui in u])
        assert np.isfinite(c_lib[v]).all()
        np.testing.assert_allclose(ours[:, 1], c_lib[v], rtol=0, atol=1e-6, err_msg=f"{path.name} v = {v}")
    assert 0.0 in c_lib, f"{path.name}: the reference line lies outside [{v0}, {v1}]"
    np.testing.assert_array_equal(centre, profile(path, "--track-offset", 0.0))
    if -0.5 in c_lib and 0.5 in c_lib:
        both = profile(path, "--track-width", 1.0)
        np.testing.assert_allclose(both[:, 1], (c_lib[-0.5] + c_lib[0.5]) / 2, rtol=0, atol=1e-6)


def test_a_sample_that_references_a_missing_file_is_refused():
    path = DATA / "crg-txt" / "testOptionBorderMode.crg"
    r = kingpin_cli("road", "--profile", path, "--print-profile", ok=False)
    assert r.returncode == 2 and r.stdout == "", r
    assert "testOptionBorderMode.crg:36:" in r.stderr, r.stderr
    assert "handmade_sloped_opt.crg" in r.stderr and "panicked" not in r.stderr, r.stderr


def test_the_binary_sample_with_its_line_ends_converted_is_refused(tmp_path):
    """ASAM's crg-bin/belgian_block.crg holds the same records with each CR LF byte pair of the
    binary data turned into LF and an LF added at the end (a text conversion); the C library
    reads it shifted (values up to 3e38 m). Rebuilt here from the intact copy."""
    data = BINARY.read_bytes()
    start = data.index(b"\n", data.index(b"$$$$")) + 1
    assert data[start:].count(b"\r\n") == 6
    bad = tmp_path / "belgian_block.crg"
    bad.write_bytes(data[:start] + data[start:].replace(b"\r\n", b"\n") + b"\n")
    r = kingpin_cli("road", "--profile", bad, "--print-profile", ok=False)
    assert r.returncode == 2 and r.stdout == "", r
    assert "belgian_block.crg:" in r.stderr and "line ends" in r.stderr, r.stderr
