//! One call with valid arguments of every FMI 3.0 function that takes an instance, for the
//! tests that call each function once: the state table, a panic in each export, a NULL
//! instance. The values are the standard's valid ones for this FMU; functions of things it does
//! not have get arguments of the right shape (an empty list, a scalar).

use crate::fmu_harness::vr;
use kingpin::fmi::fmi3::exports::*;
use std::ptr;

/// `func` on `c` (which may be NULL); `time` is the instance's time (fmi3DoStep's
/// currentCommunicationPoint), `handle` an FMU state of the instance and `blob` a serialized one.
pub unsafe fn valid_call(
    c: fmi3Instance,
    time: f64,
    func: &str,
    handle: fmi3FMUState,
    blob: &[u8],
) -> fmi3Status {
    let zeta = vr("zeta_1");
    let fv = vr("F");
    let mut x = [0.0f64; 18];
    let mut i = 0i32;
    let mut b = [0u8; 5];
    let mut n = 0usize;
    let u = [0u64; 2];
    let none = ptr::null::<u32>();
    match func {
        "fmi3SetDebugLogging" => fmi3SetDebugLogging(c, 1, 0, ptr::null()),
        "fmi3Reset" => fmi3Reset(c),
        "fmi3GetFMUState" => {
            let mut h = handle;
            fmi3GetFMUState(c, &mut h)
        }
        "fmi3SetFMUState" => fmi3SetFMUState(c, handle),
        "fmi3FreeFMUState" => {
            let mut h = handle;
            fmi3FreeFMUState(c, &mut h)
        }
        "fmi3SerializedFMUStateSize" => fmi3SerializedFMUStateSize(c, handle, &mut n),
        "fmi3SerializeFMUState" => {
            let mut out = vec![0u8; blob.len()];
            fmi3SerializeFMUState(c, handle, out.as_mut_ptr(), out.len())
        }
        "fmi3DeserializeFMUState" => {
            let mut h: fmi3FMUState = ptr::null_mut();
            fmi3DeserializeFMUState(c, blob.as_ptr(), blob.len(), &mut h)
        }
        "fmi3EnterInitializationMode" => fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
        "fmi3ExitInitializationMode" => fmi3ExitInitializationMode(c),
        "fmi3Terminate" => fmi3Terminate(c),
        "fmi3GetFloat64" => fmi3GetFloat64(c, &fv, 1, x.as_mut_ptr(), 1),
        "fmi3GetInt32" => fmi3GetInt32(c, &vr("road_source"), 1, &mut i, 1),
        "fmi3GetBoolean" => fmi3GetBoolean(c, &vr("tire_liftoff"), 1, b.as_mut_ptr(), 1),
        "fmi3SetFloat64" => fmi3SetFloat64(c, &zeta, 1, &0.01, 1),
        // Every Int32 and Boolean variable is a fixed parameter: an empty call is the valid
        // one in every state.
        "fmi3SetInt32" => fmi3SetInt32(c, none, 0, ptr::null(), 0),
        "fmi3SetBoolean" => fmi3SetBoolean(c, none, 0, ptr::null(), 0),
        // The types this FMU has no variables of: an empty list.
        "fmi3GetFloat32" => fmi3GetFloat32(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetInt8" => fmi3GetInt8(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetUInt8" => fmi3GetUInt8(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetInt16" => fmi3GetInt16(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetUInt16" => fmi3GetUInt16(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetUInt32" => fmi3GetUInt32(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetInt64" => fmi3GetInt64(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetUInt64" => fmi3GetUInt64(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetString" => fmi3GetString(c, none, 0, ptr::null_mut(), 0),
        "fmi3GetBinary" => fmi3GetBinary(c, none, 0, ptr::null_mut(), ptr::null_mut(), 0),
        "fmi3SetFloat32" => fmi3SetFloat32(c, none, 0, ptr::null(), 0),
        "fmi3SetInt8" => fmi3SetInt8(c, none, 0, ptr::null(), 0),
        "fmi3SetUInt8" => fmi3SetUInt8(c, none, 0, ptr::null(), 0),
        "fmi3SetInt16" => fmi3SetInt16(c, none, 0, ptr::null(), 0),
        "fmi3SetUInt16" => fmi3SetUInt16(c, none, 0, ptr::null(), 0),
        "fmi3SetUInt32" => fmi3SetUInt32(c, none, 0, ptr::null(), 0),
        "fmi3SetInt64" => fmi3SetInt64(c, none, 0, ptr::null(), 0),
        "fmi3SetUInt64" => fmi3SetUInt64(c, none, 0, ptr::null(), 0),
        "fmi3SetString" => fmi3SetString(c, none, 0, ptr::null(), 0),
        "fmi3SetBinary" => fmi3SetBinary(c, none, 0, ptr::null(), ptr::null(), 0),
        "fmi3EnterConfigurationMode" => fmi3EnterConfigurationMode(c),
        "fmi3ExitConfigurationMode" => fmi3ExitConfigurationMode(c),
        "fmi3EnterEventMode" => fmi3EnterEventMode(c),
        "fmi3EnterStepMode" => fmi3EnterStepMode(c),
        "fmi3DoStep" => {
            let (mut e, mut tm, mut er, mut last) = (0u8, 0u8, 0u8, 0.0);
            fmi3DoStep(c, time, 1e-3, 1, &mut e, &mut tm, &mut er, &mut last)
        }
        "fmi3GetOutputDerivatives" => fmi3GetOutputDerivatives(c, none, 0, ptr::null(), ptr::null_mut(), 0),
        "fmi3GetDirectionalDerivative" => {
            fmi3GetDirectionalDerivative(c, &fv, 1, &zeta, 1, &1.0, 1, x.as_mut_ptr(), 1)
        }
        "fmi3GetAdjointDerivative" => {
            fmi3GetAdjointDerivative(c, &fv, 1, &zeta, 1, &1.0, 1, x.as_mut_ptr(), 1)
        }
        "fmi3GetNumberOfVariableDependencies" => fmi3GetNumberOfVariableDependencies(c, fv, &mut n),
        "fmi3GetVariableDependencies" => fmi3GetVariableDependencies(
            c,
            fv,
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            0,
        ),
        "fmi3EvaluateDiscreteStates" => fmi3EvaluateDiscreteStates(c),
        "fmi3UpdateDiscreteStates" => {
            let [a, bb, cc, d, e] = &mut b;
            fmi3UpdateDiscreteStates(c, a, bb, cc, d, e, x.as_mut_ptr())
        }
        "fmi3GetClock" => fmi3GetClock(c, none, 0, ptr::null_mut()),
        "fmi3SetClock" => fmi3SetClock(c, none, 0, ptr::null()),
        "fmi3GetIntervalDecimal" => fmi3GetIntervalDecimal(c, none, 0, ptr::null_mut(), ptr::null_mut()),
        "fmi3GetIntervalFraction" => {
            fmi3GetIntervalFraction(c, none, 0, ptr::null_mut(), ptr::null_mut(), ptr::null_mut())
        }
        "fmi3GetShiftDecimal" => fmi3GetShiftDecimal(c, none, 0, ptr::null_mut()),
        "fmi3GetShiftFraction" => fmi3GetShiftFraction(c, none, 0, ptr::null_mut(), ptr::null_mut()),
        "fmi3SetIntervalDecimal" => fmi3SetIntervalDecimal(c, none, 0, ptr::null()),
        "fmi3SetIntervalFraction" => fmi3SetIntervalFraction(c, none, 0, ptr::null(), ptr::null()),
        "fmi3SetShiftDecimal" => fmi3SetShiftDecimal(c, none, 0, ptr::null()),
        "fmi3SetShiftFraction" => fmi3SetShiftFraction(c, none, 0, u.as_ptr(), u.as_ptr()),
        "fmi3EnterContinuousTimeMode" => fmi3EnterContinuousTimeMode(c),
        "fmi3CompletedIntegratorStep" => {
            let [a, bb, ..] = &mut b;
            fmi3CompletedIntegratorStep(c, 1, a, bb)
        }
        "fmi3SetTime" => fmi3SetTime(c, time),
        "fmi3SetContinuousStates" => fmi3SetContinuousStates(c, x.as_ptr(), x.len()),
        "fmi3GetContinuousStateDerivatives" => fmi3GetContinuousStateDerivatives(c, x.as_mut_ptr(), x.len()),
        "fmi3GetEventIndicators" => fmi3GetEventIndicators(c, ptr::null_mut(), 0),
        "fmi3GetContinuousStates" => fmi3GetContinuousStates(c, x.as_mut_ptr(), x.len()),
        "fmi3GetNominalsOfContinuousStates" => fmi3GetNominalsOfContinuousStates(c, x.as_mut_ptr(), x.len()),
        "fmi3GetNumberOfEventIndicators" => fmi3GetNumberOfEventIndicators(c, &mut n),
        "fmi3GetNumberOfContinuousStates" => fmi3GetNumberOfContinuousStates(c, &mut n),
        "fmi3ActivateModelPartition" => fmi3ActivateModelPartition(c, 0, time),
        other => panic!("no call for {other}"),
    }
}
