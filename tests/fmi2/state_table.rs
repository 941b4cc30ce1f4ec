//! Every export in every Co-Simulation state against the FMI 2.0 state machine.
//!
//! The table below is written from the standard (FMI 2.0.x §4.2.4, "State Machine of Calling
//! Sequence from Master to Slave") and cross-checked with the allowed-state masks of the
//! Modelica Reference-FMUs (`src/fmi2Functions.c`), not from this crate's `state_machine.rs`.
//! A call the table forbids must return fmi2Error, log a message naming the function and the
//! state, and leave the state unchanged; an allowed call with valid arguments must succeed and
//! move the slave where the standard says.
//!
//! StepInProgress, StepFailed and StepCanceled are never entered by this FMU (fmi2DoStep is
//! synchronous and never returns fmi2Discard or fmi2Pending) and Error is entered only after an
//! internal failure; the test forces these states on the instance so that their rows are
//! checked too.

use crate::fmu_harness::*;
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::fmi2::state_machine::State;
use std::ptr;

/// The columns of the standard's table, in its order.
const STATES: [State; 8] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
];

/// Name of a state as the test expects to see it in messages (independent of `State::name`).
fn state_name(s: State) -> &'static str {
    match s {
        State::Instantiated => "Instantiated",
        State::InitializationMode => "InitializationMode",
        State::StepComplete => "StepComplete",
        State::StepInProgress => "StepInProgress",
        State::StepFailed => "StepFailed",
        State::StepCanceled => "StepCanceled",
        State::Terminated => "Terminated",
        State::Error => "Error",
        other => panic!("{other:?} is not a column of the table"),
    }
}

/// FMI 2.0 §4.2.4, one row per function; columns as in `STATES`:
/// instantiated, initialization mode, stepComplete, stepInProgress, stepFailed, stepCanceled,
/// terminated, error.
pub const TABLE: [(&str, &str); 33] = [
    ("fmi2SetDebugLogging", "x x x x x x x x"),
    ("fmi2SetupExperiment", "x - - - - - - -"),
    ("fmi2EnterInitializationMode", "x - - - - - - -"),
    ("fmi2ExitInitializationMode", "- x - - - - - -"),
    ("fmi2Terminate", "- - x - x - - -"),
    ("fmi2Reset", "x x x - x x x x"),
    ("fmi2GetReal", "- x x - x x x x"),
    ("fmi2GetInteger", "- x x - x x x x"),
    ("fmi2GetBoolean", "- x x - x x x x"),
    ("fmi2GetString", "- x x - x x x x"),
    ("fmi2SetReal", "x x x - - - - -"),
    ("fmi2SetInteger", "x x x - - - - -"),
    ("fmi2SetBoolean", "x x x - - - - -"),
    ("fmi2SetString", "x x x - - - - -"),
    ("fmi2GetFMUstate", "x x x - x x x x"),
    ("fmi2SetFMUstate", "x x x - x x x x"),
    ("fmi2FreeFMUstate", "x x x - x x x x"),
    ("fmi2SerializedFMUstateSize", "x x x - x x x x"),
    ("fmi2SerializeFMUstate", "x x x - x x x x"),
    ("fmi2DeSerializeFMUstate", "x x x - x x x x"),
    ("fmi2GetDirectionalDerivative", "- x x - x x x x"),
    ("fmi2SetRealInputDerivatives", "x x x - - - - -"),
    ("fmi2GetRealOutputDerivatives", "- - x - x x x x"),
    ("fmi2DoStep", "- - x - - - - -"),
    ("fmi2CancelStep", "- - - x - - - -"),
    ("fmi2GetStatus", "- - x x x - x -"),
    ("fmi2GetRealStatus", "- - x x x - x -"),
    ("fmi2GetIntegerStatus", "- - x x x - x -"),
    ("fmi2GetBooleanStatus", "- - x x x - x -"),
    ("fmi2GetStringStatus", "- - x x x - x -"),
    // fmi2FreeInstance: "x x x - x x x x"; it returns nothing and is checked separately below.
    // fmi2GetTypesPlatform / fmi2GetVersion: every state; checked separately below.
    // fmi2Instantiate: only in startAndEnd (it creates the instance).
    ("fmi2FreeInstance", "x x x - x x x x"),
    ("fmi2GetTypesPlatform", "x x x x x x x x"),
    ("fmi2GetVersion", "x x x x x x x x"),
];

pub fn allowed(func: &str, s: State) -> bool {
    let row = TABLE
        .iter()
        .find(|(f, _)| *f == func)
        .unwrap_or_else(|| panic!("{func} is not in the table"))
        .1;
    let col = STATES.iter().position(|&x| x == s).expect("a column");
    row.split_whitespace().nth(col).expect("8 columns") == "x"
}

/// An instance in a given state, with an FMU state of its own and a serialized state.
struct Fixture {
    fmu: Fmu2,
    handle: fmi2FMUstate,
    /// The state-machine state `handle` was taken in.
    handle_state: State,
    blob: Vec<u8>,
}

fn serialized(fmu: &Fmu2, st: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0usize;
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, st, &mut n), OK);
        let mut b = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(fmu.c, st, b.as_mut_ptr() as *mut fmi2Byte, n),
            OK
        );
        b
    }
}

/// Reaches `target` through the API where the API can, otherwise forces it from StepComplete.
fn fixture(target: State) -> Fixture {
    let fmu = Fmu2::new("table");
    match target {
        State::Instantiated => {}
        State::InitializationMode => fmu.setup_and_enter(),
        _ => {
            fmu.initialize(2, 20.0);
            drive(&fmu, 2, 0, 3, 1e-3);
        }
    }
    let handle = fmu.get_state();
    let handle_state = fmu.state();
    let blob = serialized(&fmu, handle);
    match target {
        State::Instantiated | State::InitializationMode | State::StepComplete => {}
        State::Terminated => assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK),
        forced => fmu.inst().set_state(forced),
    }
    assert_eq!(fmu.state(), target);
    fmu.log.take();
    Fixture {
        fmu,
        handle,
        handle_state,
        blob,
    }
}

/// What an allowed call with valid arguments returns when the FMU cannot provide the service
/// at all (declared in modelDescription.xml, so a master would not ask).
fn unsupported(func: &str) -> Option<(fmi2Status, &'static str)> {
    match func {
        // providesDirectionalDerivative = "false"
        "fmi2GetDirectionalDerivative" => Some((ERROR, "not supported")),
        // FMI 2.0 §4.2.3: "If a status is required which cannot be retrieved by the slave it
        // returns fmi2Discard." No Integer status kind exists; fmi2PendingStatus exists only
        // while fmi2DoStep is pending, which never happens.
        "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => Some((DISCARD, "status")),
        _ => None,
    }
}

/// Calls `func` on the fixture with valid arguments.
fn call(func: &str, fx: &mut Fixture, state: State) -> fmi2Status {
    let c = fx.fmu.c;
    // Set*: in Instantiated and InitializationMode a parameter (footnotes 1, 2); in StepComplete
    // an input (footnote 3: fixed parameters are not settable there).
    let (real_vr, real_value) = match state {
        State::Instantiated | State::InitializationMode => (vr("v"), 20.0),
        _ => (vr("zeta_1"), 0.001),
    };
    let outs = [vr("F"), vr("sigma_F"), vr("v"), vr("zeta_1")];
    let mut y = [0.0f64; 4];
    let ints = [vr("road_source")];
    let mut iy = [0 as fmi2Integer; 1];
    let mut status: fmi2Status = -1;
    let mut real = f64::NAN;
    let mut boolean: fmi2Boolean = -1;
    let mut string: fmi2String = ptr::null();
    let mut n = 0usize;
    unsafe {
        match func {
            "fmi2SetDebugLogging" => {
                let cats = [c"logStatusError".as_ptr()];
                fmi2SetDebugLogging(c, 1, 1, cats.as_ptr())
            }
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, 10.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, outs.as_ptr(), outs.len(), y.as_mut_ptr()),
            "fmi2GetInteger" => fmi2GetInteger(c, ints.as_ptr(), 1, iy.as_mut_ptr()),
            // No Boolean or String variables: nvr = 0 is the only valid call.
            "fmi2GetBoolean" => fmi2GetBoolean(c, ptr::null(), 0, ptr::null_mut()),
            "fmi2GetString" => fmi2GetString(c, ptr::null(), 0, ptr::null_mut()),
            "fmi2SetReal" => fmi2SetReal(c, &real_vr, 1, &real_value),
            "fmi2SetInteger" => match state {
                State::Instantiated | State::InitializationMode => {
                    fmi2SetInteger(c, ints.as_ptr(), 1, [2].as_ptr())
                }
                // Integer variables are all fixed parameters: only the empty call is valid.
                _ => fmi2SetInteger(c, ptr::null(), 0, ptr::null()),
            },
            "fmi2SetBoolean" => fmi2SetBoolean(c, ptr::null(), 0, ptr::null()),
            "fmi2SetString" => fmi2SetString(c, ptr::null(), 0, ptr::null()),
            "fmi2GetFMUstate" => {
                let mut st: fmi2FMUstate = ptr::null_mut();
                let s = fmi2GetFMUstate(c, &mut st);
                if !st.is_null() {
                    assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
                }
                s
            }
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, fx.handle),
            "fmi2FreeFMUstate" => {
                let s = fmi2FreeFMUstate(c, &mut fx.handle);
                if s == OK {
                    assert!(fx.handle.is_null(), "fmi2FreeFMUstate must set *FMUstate = NULL");
                }
                s
            }
            "fmi2SerializedFMUstateSize" => {
                let s = fmi2SerializedFMUstateSize(c, fx.handle, &mut n);
                if s == OK {
                    assert_eq!(n, fx.blob.len());
                }
                s
            }
            "fmi2SerializeFMUstate" => {
                let mut b = vec![0u8; fx.blob.len()];
                let s = fmi2SerializeFMUstate(c, fx.handle, b.as_mut_ptr() as *mut fmi2Byte, b.len());
                if s == OK {
                    assert_eq!(b, fx.blob);
                }
                s
            }
            "fmi2DeSerializeFMUstate" => {
                let mut st: fmi2FMUstate = ptr::null_mut();
                let s =
                    fmi2DeSerializeFMUstate(c, fx.blob.as_ptr() as *const fmi2Byte, fx.blob.len(), &mut st);
                if !st.is_null() {
                    assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
                }
                s
            }
            "fmi2GetDirectionalDerivative" => {
                let (u, k, dk) = ([vr("F")], [vr("zeta_1")], [1.0]);
                let mut du = [0.0];
                fmi2GetDirectionalDerivative(c, u.as_ptr(), 1, k.as_ptr(), 1, dk.as_ptr(), du.as_mut_ptr())
            }
            "fmi2SetRealInputDerivatives" => {
                let (v, o, d) = ([vr("zeta_1")], [1 as fmi2Integer], [0.1]);
                fmi2SetRealInputDerivatives(c, v.as_ptr(), 1, o.as_ptr(), d.as_ptr())
            }
            // maxOutputDerivativeOrder = 0: the empty call is the valid one.
            "fmi2GetRealOutputDerivatives" => {
                fmi2GetRealOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut())
            }
            "fmi2DoStep" => {
                let t = fx.fmu.inst().time();
                fmi2DoStep(c, t, 1e-3, 1)
            }
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => {
                let s = fmi2GetStatus(c, fmi2DoStepStatus, &mut status);
                if s == OK {
                    assert_eq!(status, OK);
                }
                s
            }
            "fmi2GetRealStatus" => {
                let s = fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut real);
                if s == OK {
                    assert_eq!(real, fx.fmu.inst().time());
                }
                s
            }
            "fmi2GetIntegerStatus" => {
                let mut i: fmi2Integer = 0;
                fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i)
            }
            "fmi2GetBooleanStatus" => {
                let s = fmi2GetBooleanStatus(c, fmi2Terminated, &mut boolean);
                if s == OK {
                    assert_eq!(boolean, 0, "the FMU never asks to terminate");
                }
                s
            }
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2PendingStatus, &mut string),
            other => panic!("no call for {other}"),
        }
    }
}

/// The state the standard moves the slave to after a successful call.
fn next_state(func: &str, before: State, fx: &Fixture) -> State {
    match func {
        "fmi2EnterInitializationMode" => State::InitializationMode,
        "fmi2ExitInitializationMode" | "fmi2DoStep" => State::StepComplete,
        "fmi2Terminate" => State::Terminated,
        "fmi2Reset" => State::Instantiated,
        "fmi2CancelStep" => State::StepCanceled,
        "fmi2SetFMUstate" => fx.handle_state,
        _ => before,
    }
}

#[test]
fn every_function_in_every_state_follows_the_standard() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for (func, _) in TABLE
        .iter()
        .filter(|(f, _)| !matches!(*f, "fmi2FreeInstance" | "fmi2GetTypesPlatform" | "fmi2GetVersion"))
    {
        for state in STATES {
            let mut fx = fixture(state);
            let s = call(func, &mut fx, state);
            let log = fx.fmu.log.take();
            let after = fx.fmu.state();
            let errors: Vec<&str> = log
                .iter()
                .filter(|e| e.status == ERROR)
                .map(|e| e.message.as_str())
                .collect();
            let name = state_name(state);
            let mut fail = |why: String| failures.push(format!("{func} in {name}: {why}"));
            if allowed(func, state) {
                let (want, why) = unsupported(func).unwrap_or((OK, ""));
                if s != want {
                    fail(format!("allowed, expected status {want}, got {s}; log {log:?}"));
                }
                if errors
                    .iter()
                    .any(|m| m.to_lowercase().contains("illegal call sequence"))
                {
                    fail(format!(
                        "allowed, but logged an illegal call sequence: {errors:?}"
                    ));
                }
                if want != OK
                    && !log
                        .iter()
                        .any(|e| e.message.contains(why) && e.message.contains(func))
                {
                    fail(format!(
                        "status {want} without a message naming {func} and '{why}': {log:?}"
                    ));
                }
                let expected = if s == OK {
                    next_state(func, state, &fx)
                } else {
                    state
                };
                if after != expected {
                    fail(format!("moved to {after:?}, the standard says {expected:?}"));
                }
            } else {
                if s != ERROR {
                    fail(format!("forbidden, expected fmi2Error, got {s}"));
                }
                let named = errors.iter().any(|m| {
                    let l = m.to_lowercase();
                    m.contains(func)
                        && l.contains("illegal call sequence")
                        && l.contains(&format!("state {}", name.to_lowercase()))
                });
                if !named {
                    fail(format!(
                        "forbidden, but no error message names the function, 'Illegal call sequence' and 'state {name}': {errors:?}"
                    ));
                }
                if after != state {
                    fail(format!("a refused call changed the state to {after:?}"));
                }
            }
            if !fx.handle.is_null() {
                unsafe { fmi2FreeFMUstate(fx.fmu.c, &mut fx.handle) };
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 30 * 8);
    assert!(
        failures.is_empty(),
        "{} of {checked} cases fail:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn free_instance_is_safe_from_every_state_even_with_fmu_states_left() {
    for state in STATES {
        for leave_state in [false, true] {
            let mut fx = fixture(state);
            if !leave_state && allowed("fmi2FreeFMUstate", state) {
                assert_eq!(unsafe { fmi2FreeFMUstate(fx.fmu.c, &mut fx.handle) }, OK);
            }
            // A second, deserialized state is also left to fmi2FreeInstance.
            let mut st: fmi2FMUstate = ptr::null_mut();
            let s = unsafe {
                fmi2DeSerializeFMUstate(
                    fx.fmu.c,
                    fx.blob.as_ptr() as *const fmi2Byte,
                    fx.blob.len(),
                    &mut st,
                )
            };
            assert_eq!(s == OK, allowed("fmi2DeSerializeFMUstate", state));
            unsafe { fmi2FreeInstance(fx.fmu.c) };
            fx.fmu.c = ptr::null_mut(); // freed: Drop must not free again
                                        // Leaks of the states left behind are caught by the ASan/valgrind runs.
        }
    }
    unsafe { fmi2FreeInstance(ptr::null_mut()) };
}

#[test]
fn version_and_platform_need_no_instance() {
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr(fmi2GetVersion()).to_str(), Ok("2.0"));
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()).to_str(),
            Ok("default")
        );
    }
}

/// The instance stays usable after a refused call: the ordinary sequence still works.
#[test]
fn refused_calls_do_not_spoil_the_instance() {
    let fmu = Fmu2::new("refused");
    unsafe {
        assert_eq!(fmi2DoStep(fmu.c, 0.0, 1e-3, 1), ERROR);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), ERROR);
        assert_eq!(fmi2Terminate(fmu.c), ERROR);
        let mut y = [0.0];
        assert_eq!(fmi2GetReal(fmu.c, [vr("F")].as_ptr(), 1, y.as_mut_ptr()), ERROR);
    }
    assert_eq!(fmu.state(), State::Instantiated);
    fmu.initialize(1, 20.0);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(fmu.c), ERROR);
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), ERROR);
    }
    let reference = Fmu2::new("reference");
    reference.initialize(1, 20.0);
    assert_eq!(drive(&fmu, 1, 0, 50, 1e-3), drive(&reference, 1, 0, 50, 1e-3));
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2DoStep(fmu.c, fmu.time(), 1e-3, 1) }, ERROR);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.initialize(1, 20.0);
}
