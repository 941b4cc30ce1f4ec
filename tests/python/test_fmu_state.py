"""fmi2GetFMUstate/SetFMUstate and serialization: the continuation is identical bit for bit."""
import math

import pytest
from fmpy.fmi1 import FMICallException

from fmu_support import initialized, model_description, vr

H = 1e-3
OUTPUTS = [v.name for v in model_description().modelVariables if v.causality == "output" and v.type == "Real"]


def drive(fmu, source, n0, n):
    """n steps from step n0 with a two-tone road; returns every output after each step."""
    inputs = [vr(f"zeta_{k}") for k in range(1, 7 if source == 1 else 2)]
    out_vrs = [vr(o) for o in OUTPUTS]
    rows = []
    for i in range(n0, n0 + n):
        t = i * H
        z = [0.01 * math.sin(7.0 * t + k) + 0.004 * math.sin(61.0 * t) for k in range(len(inputs))]
        dz = [0.07 * math.cos(7.0 * t + k) + 0.244 * math.cos(61.0 * t) for k in range(len(inputs))]
        fmu.setReal(inputs, z)
        fmu.setRealInputDerivatives(inputs, [1] * len(inputs), dz)
        fmu.doStep(t, H)
        rows.append(fmu.getReal(out_vrs))
    return rows


@pytest.mark.parametrize("source", [1, 2])
def test_get_set_state_continues_bit_for_bit(source):
    fmu = initialized(road_source=source)
    drive(fmu, source, 0, 300)
    state = fmu.getFMUstate()
    first = drive(fmu, source, 300, 200)
    fmu.setFMUstate(state)
    assert fmu.getRealStatus(2) == 300 * H
    again = drive(fmu, source, 300, 200)
    assert again == first  # exact float equality, every output, every step
    fmu.freeFMUstate(state)
    fmu.freeInstance()


@pytest.mark.parametrize("source", [1, 2])
def test_serialized_state_continues_bit_for_bit_in_another_instance(source):
    a = initialized(road_source=source, reals={"v": 17.0})
    drive(a, source, 0, 400)
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    first = drive(a, source, 400, 200)
    # A fresh instance with default parameters takes over everything from the blob.
    b = initialized(road_source=1)
    restored = b.deSerializeFMUstate(blob)
    b.setFMUstate(restored)
    assert b.getReal([vr("v")]) == [17.0] and b.getInteger([vr("road_source")]) == [source]
    assert drive(b, source, 400, 200) == first
    for f, s in [(a, state), (b, restored)]:
        f.freeFMUstate(s)
        f.freeInstance()


def test_truncated_corrupted_and_foreign_blobs_are_rejected():
    a = initialized()
    drive(a, 1, 0, 10)
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    bad = {
        "truncated": blob[: len(blob) // 2],
        "one byte short": blob[:-1],
        "corrupted": blob[:40] + bytes([blob[40] ^ 1]) + blob[41:],
        "other version": blob[:8] + bytes([99]) + blob[9:],
        "not a state": b"hello world, not an FMU state at all",
    }
    for what, data in bad.items():
        with pytest.raises(FMICallException):
            a.deSerializeFMUstate(data)
        assert "serialized" in a.log.errors()[-1] or "FMU" in a.log.errors()[-1], what
    a.freeFMUstate(state)
    a.freeInstance()


def test_reset_gives_the_behaviour_of_a_fresh_instance():
    fresh = initialized(road_source=2)
    want = drive(fresh, 2, 0, 100)
    fresh.freeInstance()
    fmu = initialized(road_source=2, reals={"v": 9.0})
    drive(fmu, 2, 0, 50)
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr("road_source")], [2])
    fmu.exitInitializationMode()
    assert fmu.getReal([vr("v")]) == [20.0]  # parameters are back at their start values
    assert drive(fmu, 2, 0, 100) == want
    fmu.freeInstance()
