"""The packaged FMU: contents, fmpy validation, instantiation checks, state machine, logging."""
import ctypes
import zipfile

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CoSimulation, fmi2ModelExchange
from fmpy.validation import validate_fmu

from fmu_support import ROOT, Log, fmu_path, initialized, instance, model_description, unzip_dir, vr


def test_fmpy_validate_fmu_reports_no_problems():
    assert validate_fmu(fmu_path()) == []


def test_archive_layout_and_committed_model_description():
    with zipfile.ZipFile(fmu_path()) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", "binaries/linux64/TractorSemitrailer.so", "documentation/index.html"} <= names
        xml = z.read("modelDescription.xml").decode()
        doc = z.read("documentation/index.html").decode()
    assert xml == (ROOT / "modelDescription" / "modelDescription.xml").read_text()
    for name in ["F", "F_total", "zeta_1", "road_source", "mode", "der(z_1)", "sigma_F"]:
        assert f"<code>{name}</code>" in doc
    assert "Application of Modelling and Simulation in Durability Tests" in doc


def test_documentation_shows_h_f_and_s_f_inline_as_svg():
    """packaging/build_fmu.sh passes Figs. 10 and 11 of `kingpin plot` to `fmu-gen doc`."""
    import re
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu_path()) as z:
        doc = z.read("documentation/index.html").decode()
    svgs = re.findall(r"<svg\b.*?</svg>", doc, flags=re.S)
    assert len(svgs) == 2, f"{len(svgs)} inline <svg> elements"
    titles = []
    for svg in svgs:
        root = ET.fromstring(svg)  # each one is well-formed XML on its own
        assert root.tag.endswith("svg")
        assert (root.get("width"), root.get("height")) == ("1000", "700")
        text = " ".join(t.text or "" for t in root.iter() if t.tag.endswith("text"))
        assert "[Hz]" in text
        titles.append(text)
    assert "|H_F(iω)| [MN/m]" in titles[0]
    assert "S_F(ω) [N²·s/rad]" in titles[1]
    # No file reference: the page stands alone inside the FMU.
    assert "fig10_H_F.svg" in doc and "fig11_S_F.svg" in doc
    assert "<img" not in doc


def test_capabilities_and_units():
    md = model_description()
    cs = md.coSimulation
    assert cs.modelIdentifier == "TractorSemitrailer"
    assert cs.canHandleVariableCommunicationStepSize and cs.canInterpolateInputs
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.maxOutputDerivativeOrder == 0 and not cs.providesDirectionalDerivative
    v = next(x for x in md.modelVariables if x.name == "v")
    assert v.unit == "m/s" and v.displayUnit == "km/h"
    # Only the forward speed is shown in km/h (not the vertical velocities der(z_1) ...), and v,
    # refused at 0, declares a positive (inclusive) min.
    assert [x.name for x in md.modelVariables if x.displayUnit] == ["v"]
    assert next(x for x in md.modelVariables if x.name == "der(z_1)").unit == "m/s"
    assert 0 < float(v.min) < 1e-300
    assert all(x.description and (x.type in ("Integer", "Boolean") or x.unit) for x in md.modelVariables)


def _raw_instantiate(fmu_type, guid, resource):
    md = model_description()
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir(), modelIdentifier="TractorSemitrailer", instanceName="raw")
    log = Log()
    c = f.fmi2Instantiate(b"raw", fmu_type, guid, resource, ctypes.byref(log.callbacks), 0, 0)
    return f, c, log


def test_model_exchange_and_wrong_guid_are_refused_with_a_message():
    md = model_description()
    f, c, log = _raw_instantiate(fmi2ModelExchange, md.guid.encode(), None)
    assert c is None and any("ModelExchange" in m for m in log.errors())
    f, c, log = _raw_instantiate(fmi2CoSimulation, b"{not-the-guid}", None)
    assert c is None and any("GUID" in m for m in log.errors())


@pytest.mark.parametrize("resource", [None, b"", b"file:///tmp/with%20space/resources", b"http://odd"])
def test_odd_resource_locations_are_accepted(resource):
    f, c, log = _raw_instantiate(fmi2CoSimulation, model_description().guid.encode(), resource)
    assert c is not None, log.messages
    f.fmi2FreeInstance(c)


def test_illegal_call_sequence_names_function_and_state():
    fmu = instance()
    with pytest.raises(FMICallException):
        fmu.doStep(0.0, 1e-3)
    msg = fmu.log.errors()[-1]
    assert "fmi2DoStep" in msg and "Illegal call sequence" in msg and "Instantiated" in msg
    fmu.freeInstance()


def test_do_step_time_and_step_size_errors():
    fmu = initialized()
    for t, h, word in [(0.0, 0.0, "communicationStepSize"), (0.0, -1e-3, "communicationStepSize"), (0.5, 1e-3, "currentCommunicationPoint")]:
        with pytest.raises(FMICallException):
            fmu.doStep(t, h)
        assert word in fmu.log.errors()[-1]
    fmu.doStep(0.0, 1e-3)
    fmu.doStep(1e-3 + 1e-15, 2e-3)  # rounding noise in the master's clock is tolerated
    assert fmu.getRealStatus(2) == pytest.approx(3e-3, abs=1e-14)  # fmi2LastSuccessfulTime
    assert fmu.getBooleanStatus(3) is False  # fmi2Terminated: the FMU never asks to stop
    assert fmu.getStatus(0) == 0  # fmi2DoStepStatus: the last step returned fmi2OK
    fmu.terminate()
    fmu.freeInstance()


def test_bad_parameter_values_are_refused_by_name():
    fmu = instance()
    fmu.setupExperiment(startTime=0.0)
    for name, value in [("m_S", -1.0), ("c_11", float("nan")), ("v", 0.0)]:
        with pytest.raises(FMICallException):
            fmu.setReal([vr(name)], [value])
        assert name in fmu.log.errors()[-1]
    with pytest.raises(FMICallException):
        fmu.setInteger([vr("road_class")], [9])
    assert "road_class" in fmu.log.errors()[-1]
    fmu.freeInstance()


def test_playback_without_the_generator_names_both_parameters():
    fmu = instance()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr("mode")], [2])
    with pytest.raises(FMICallException):
        fmu.exitInitializationMode()
    msg = fmu.log.errors()[-1]
    assert "mode = 2" in msg and "road_source" in msg, msg
    fmu.freeInstance()


def test_debug_logging_is_respected():
    log = Log()
    fmu = instance(log=log, logging_on=False)
    fmu.setupExperiment(startTime=0.0)
    assert not [m for m in log.messages if m[1] == "logCalls"]
    fmu.setDebugLogging(True, ["logCalls"])
    fmu.enterInitializationMode()
    assert any(c == "logCalls" and "fmi2EnterInitializationMode" in m for s, c, m in log.messages)
    with pytest.raises(FMICallException):
        fmu.setDebugLogging(True, ["logNoSuchCategory"])
    assert "logNoSuchCategory" in log.errors()[-1]
    assert all(c for s, c, m in log.messages)  # never an empty category
    fmu.freeInstance()
