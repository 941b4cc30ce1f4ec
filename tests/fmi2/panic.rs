//! A panic inside an export becomes fmi2Error, is logged with the function's name, never unwinds
//! into C (Rust aborts the process if an `extern "C"` function unwinds, so a missing guard would
//! kill this test binary), puts that instance into the Error state and leaves other instances
//! alone.
//!
//! The panic is injected through `Instance::panic_in`, a field the C API cannot reach: in an
//! importer's process it is always `None` (see docs/robustness.md).

use crate::fmu_harness::*;
use crate::fuzz_support::fmi::quiet_injected_panics;
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::fmi2::state_machine::State;
use std::ptr;

/// Calls `func` with valid arguments on an instance in StepComplete.
unsafe fn call(func: &str, fmu: &Fmu2, st: &mut fmi2FMUstate, blob: &[u8]) -> fmi2Status {
    let c = fmu.c;
    let r = [vr("F")];
    let mut y = [0.0];
    let mut i = [0 as fmi2Integer];
    let mut n = 0usize;
    let mut s: fmi2Status = 0;
    let mut b: fmi2Boolean = 0;
    let mut t = 0.0;
    let mut buf = vec![0 as fmi2Byte; blob.len()];
    let mut fresh: fmi2FMUstate = ptr::null_mut();
    let mut string: fmi2String = ptr::null();
    match func {
        "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 1, 0, ptr::null()),
        "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
        "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
        "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
        "fmi2Terminate" => fmi2Terminate(c),
        "fmi2Reset" => fmi2Reset(c),
        "fmi2GetReal" => fmi2GetReal(c, r.as_ptr(), 1, y.as_mut_ptr()),
        "fmi2GetInteger" => fmi2GetInteger(c, [vr("mode")].as_ptr(), 1, i.as_mut_ptr()),
        "fmi2GetBoolean" => fmi2GetBoolean(c, ptr::null(), 0, ptr::null_mut()),
        "fmi2GetString" => fmi2GetString(c, ptr::null(), 0, ptr::null_mut()),
        "fmi2SetReal" => fmi2SetReal(c, [vr("zeta_1")].as_ptr(), 1, [0.01].as_ptr()),
        "fmi2SetInteger" => fmi2SetInteger(c, ptr::null(), 0, ptr::null()),
        "fmi2SetBoolean" => fmi2SetBoolean(c, ptr::null(), 0, ptr::null()),
        "fmi2SetString" => fmi2SetString(c, ptr::null(), 0, ptr::null()),
        "fmi2GetFMUstate" => fmi2GetFMUstate(c, st),
        "fmi2SetFMUstate" => fmi2SetFMUstate(c, *st),
        "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, st),
        "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, *st, &mut n),
        "fmi2SerializeFMUstate" => fmi2SerializeFMUstate(c, *st, buf.as_mut_ptr(), buf.len()),
        "fmi2DeSerializeFMUstate" => {
            fmi2DeSerializeFMUstate(c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut fresh)
        }
        "fmi2GetDirectionalDerivative" => {
            fmi2GetDirectionalDerivative(c, ptr::null(), 0, ptr::null(), 0, ptr::null(), ptr::null_mut())
        }
        "fmi2SetRealInputDerivatives" => {
            fmi2SetRealInputDerivatives(c, [vr("zeta_1")].as_ptr(), 1, [1].as_ptr(), [0.1].as_ptr())
        }
        "fmi2GetRealOutputDerivatives" => {
            fmi2GetRealOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut())
        }
        "fmi2DoStep" => fmi2DoStep(c, fmu.inst().time(), 1e-3, 1),
        "fmi2CancelStep" => fmi2CancelStep(c),
        "fmi2GetStatus" => fmi2GetStatus(c, fmi2DoStepStatus, &mut s),
        "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t),
        "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, 0, &mut i[0]),
        "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, &mut b),
        "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2PendingStatus, &mut string),
        other => panic!("no call for {other}"),
    }
}

fn exports() -> Vec<&'static str> {
    super::state_table::TABLE
        .iter()
        .map(|(f, _)| *f)
        .filter(|f| !matches!(*f, "fmi2FreeInstance" | "fmi2GetTypesPlatform" | "fmi2GetVersion"))
        .collect()
}

#[test]
fn a_panic_in_any_export_becomes_a_logged_error_of_that_instance_only() {
    quiet_injected_panics();
    let bystander = Fmu2::new("bystander");
    bystander.initialize(2, 20.0);
    let reference = Fmu2::new("reference");
    reference.initialize(2, 20.0);
    let mut n0 = 0;
    for func in exports() {
        let fmu = Fmu2::new("victim");
        fmu.initialize(2, 20.0);
        drive(&fmu, 2, 0, 5, 1e-3);
        let mut st = ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut st) }, OK);
        let mut n = 0;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, st, &mut n) }, OK);
        let mut blob = vec![0u8; n];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(fmu.c, st, blob.as_mut_ptr() as *mut fmi2Byte, n) },
            OK
        );
        fmu.log.take();

        fmu.inst().panic_in = Some(func);
        let s = unsafe { call(func, &fmu, &mut st, &blob) };
        fmu.inst().panic_in = None;
        assert!(s == ERROR || s == FATAL, "{func}: a panic returned {s}");
        let errors = fmu.log.errors();
        assert!(
            errors
                .iter()
                .any(|m| m.contains(func) && m.contains("panic") && m.contains("injected panic")),
            "{func}: the panic was not logged: {errors:?}"
        );
        assert_eq!(fmu.state(), State::Error, "{func}");
        // In Error the standard allows fmi2Get*, fmi2Reset, fmi2SetFMUstate, fmi2FreeInstance.
        assert_eq!(fmu.do_step(fmu.inst().time(), 1e-3), ERROR);
        assert!(fmu.get_reals(&["F"]).is_ok());
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK, "{func}: {:?}", fmu.log.errors());
        fmu.initialize(2, 20.0);
        let fresh = Fmu2::new("fresh");
        fresh.initialize(2, 20.0);
        assert_eq!(
            drive(&fmu, 2, 0, 10, 1e-3),
            drive(&fresh, 2, 0, 10, 1e-3),
            "{func}"
        );
        if !st.is_null() {
            unsafe { fmi2FreeFMUstate(fmu.c, &mut st) };
        }
        // Meanwhile another instance goes on undisturbed.
        assert_eq!(
            drive(&bystander, 2, n0, 10, 1e-3),
            drive(&reference, 2, n0, 10, 1e-3)
        );
        n0 += 10;
    }
}

#[test]
fn a_panic_in_free_instance_does_not_unwind_into_c() {
    quiet_injected_panics();
    let mut fmu = Fmu2::new("free");
    fmu.initialize(1, 20.0);
    let mut st = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut st) }, OK);
    fmu.inst().panic_in = Some("fmi2FreeInstance");
    unsafe { fmi2FreeInstance(fmu.c) };
    fmu.c = ptr::null_mut();
    // Reaching this line is the test: an unwinding FreeInstance would have aborted the process.
}

#[test]
fn a_panic_after_an_fmu_state_was_taken_can_be_undone_with_set_fmu_state() {
    quiet_injected_panics();
    let fmu = Fmu2::new("undo");
    fmu.initialize(1, 20.0);
    drive(&fmu, 1, 0, 30, 1e-3);
    let mut st = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut st) }, OK);
    let after = drive(&fmu, 1, 30, 30, 1e-3);
    fmu.inst().panic_in = Some("fmi2DoStep");
    assert_eq!(fmu.do_step(fmu.inst().time(), 1e-3), ERROR);
    fmu.inst().panic_in = None;
    assert_eq!(fmu.state(), State::Error);
    // FMI 2.0 §2.1.3: after fmi2Error the simulation can be restarted from an earlier state.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, st) }, OK);
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(drive(&fmu, 1, 30, 30, 1e-3), after);
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut st) }, OK);
}
