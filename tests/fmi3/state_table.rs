//! Every FMI 3.0 Co-Simulation function in every state against the standard's state machine.
//!
//! The table is written from the text of FMI 3.0 (§2.3 "State Machine and Semantics": the
//! "Allowed Function Calls" of each state and of the super state FMU State Settable; §4.2
//! "State Machine for Co-Simulation": Step Mode and Intermediate Update Mode), not from this
//! crate's `fmi3/state_machine.rs`; fmi3Terminate (allowed in super state Initialized, whose
//! states the text does not enumerate) follows the Reference-FMUs mask restricted to CS states.
//!
//! A forbidden call must return fmi3Error, log "`<function>`: Illegal call sequence: called in
//! state `<state>`" and, as every error does (§2.3.1: "If any function called in super state
//! FMU State Settable returns fmi3Error, the FMU enters state Terminated"), move to Terminated.
//! An allowed call with valid arguments succeeds and moves where the standard says; the
//! functions of things this FMU does not have (configuration, event mode, directional
//! derivatives, dependencies) are allowed by the table and then fail with their reason, not
//! with "Illegal call sequence".
//!
//! ConfigurationMode, ReconfigurationMode, EventMode and IntermediateUpdateMode are never
//! entered by this FMU; the test forces them on the instance so that their columns are checked.

use super::support::*;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;
use std::ptr;

const STATES: [State; 8] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepMode,
    State::Terminated,
    State::ConfigurationMode,
    State::ReconfigurationMode,
    State::EventMode,
    State::IntermediateUpdateMode,
];

fn state_name(s: State) -> &'static str {
    match s {
        State::Instantiated => "Instantiated",
        State::InitializationMode => "InitializationMode",
        State::StepMode => "StepMode",
        State::Terminated => "Terminated",
        State::ConfigurationMode => "ConfigurationMode",
        State::ReconfigurationMode => "ReconfigurationMode",
        State::EventMode => "EventMode",
        State::IntermediateUpdateMode => "IntermediateUpdateMode",
    }
}

/// Columns: Instantiated, InitializationMode, StepMode, Terminated, ConfigurationMode,
/// ReconfigurationMode, EventMode, IntermediateUpdateMode.
const TABLE: [(&str, &str); 27] = [
    ("fmi3SetDebugLogging", "x x x x x x x x"),
    ("fmi3Reset", "x x x x x x x x"),
    ("fmi3GetFMUState", "x x x x x x x x"),
    ("fmi3SetFMUState", "x x x x x x x x"),
    ("fmi3FreeFMUState", "x x x x x x x x"),
    ("fmi3SerializedFMUStateSize", "x x x x x x x x"),
    ("fmi3SerializeFMUState", "x x x x x x x x"),
    ("fmi3DeserializeFMUState", "x x x x x x x x"),
    ("fmi3EnterInitializationMode", "x - - - - - - -"),
    ("fmi3ExitInitializationMode", "- x - - - - - -"),
    ("fmi3Terminate", "- - x - - x x -"),
    ("fmi3GetFloat64", "x x x x - - x x"),
    ("fmi3GetInt32", "x x x x - - x x"),
    ("fmi3GetBoolean", "x x x x - - x x"),
    ("fmi3SetFloat64", "x x x - x x x x"),
    ("fmi3SetInt32", "x x x - x x x x"),
    ("fmi3SetBoolean", "x x x - x x x x"),
    ("fmi3EnterConfigurationMode", "x - x - - - x -"),
    ("fmi3ExitConfigurationMode", "- - - - x x - -"),
    ("fmi3EnterEventMode", "- - x - - - - -"),
    ("fmi3EnterStepMode", "- - - - - - x -"),
    ("fmi3DoStep", "- - x - - - - -"),
    ("fmi3GetOutputDerivatives", "- - x x - - - x"),
    ("fmi3GetDirectionalDerivative", "- x x x - - x -"),
    ("fmi3GetNumberOfVariableDependencies", "x x x x - - x x"),
    ("fmi3EvaluateDiscreteStates", "- - - - - - x -"),
    ("fmi3UpdateDiscreteStates", "- - - - - - x -"),
];

/// Allowed by the table, but this FMU does not have the feature: fmi3Error with the reason.
const UNSUPPORTED: [&str; 8] = [
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3EnterEventMode",
    "fmi3EnterStepMode",
    "fmi3GetDirectionalDerivative",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
];

fn allowed(func: &str, s: State) -> bool {
    let row = TABLE.iter().find(|(f, _)| *f == func).expect("in the table").1;
    let col = STATES.iter().position(|&x| x == s).expect("a column");
    row.split_whitespace().nth(col).expect("8 columns") == "x"
}

/// An instance in state `s`: reachable states through the API, the others forced from Step
/// Mode.
fn in_state(s: State) -> Fmu3 {
    let f = Fmu3::new("table");
    match s {
        State::Instantiated => {}
        State::InitializationMode => assert_eq!(f.enter_init(None), OK),
        _ => {
            assert_eq!(f.enter_init(None), OK);
            assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, OK);
            if s == State::Terminated {
                assert_eq!(unsafe { fmi3Terminate(f.c) }, OK);
            } else if s != State::StepMode {
                f.inst().set_state(s);
            }
        }
    }
    assert_eq!(f.inst().state(), s);
    f
}

/// Calls `func` with valid arguments; returns its status.
unsafe fn call(f: &Fmu3, func: &str, handle: fmi3FMUState, blob: &[u8]) -> fmi3Status {
    let c = f.c;
    let zeta = vr("zeta_1");
    let fv = vr("F");
    let mut x = 0.0;
    let mut i = 0i32;
    let mut b = 0u8;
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
        "fmi3SerializedFMUStateSize" => {
            let mut n = 0;
            fmi3SerializedFMUStateSize(c, handle, &mut n)
        }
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
        "fmi3GetFloat64" => fmi3GetFloat64(c, &fv, 1, &mut x, 1),
        "fmi3GetInt32" => fmi3GetInt32(c, &vr("road_source"), 1, &mut i, 1),
        "fmi3GetBoolean" => fmi3GetBoolean(c, ptr::null(), 0, &mut b, 0),
        "fmi3SetFloat64" => fmi3SetFloat64(c, &zeta, 1, &0.01, 1),
        // Every Int32 variable is a fixed parameter: an empty call is the valid one in all states.
        "fmi3SetInt32" => fmi3SetInt32(c, ptr::null(), 0, ptr::null(), 0),
        "fmi3SetBoolean" => fmi3SetBoolean(c, ptr::null(), 0, ptr::null(), 0),
        "fmi3EnterConfigurationMode" => fmi3EnterConfigurationMode(c),
        "fmi3ExitConfigurationMode" => fmi3ExitConfigurationMode(c),
        "fmi3EnterEventMode" => fmi3EnterEventMode(c),
        "fmi3EnterStepMode" => fmi3EnterStepMode(c),
        "fmi3DoStep" => {
            let t = f.inst().time();
            let (mut e, mut tm, mut er, mut last) = (0u8, 0u8, 0u8, 0.0);
            fmi3DoStep(c, t, 1e-3, 1, &mut e, &mut tm, &mut er, &mut last)
        }
        "fmi3GetOutputDerivatives" => {
            fmi3GetOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut(), 0)
        }
        "fmi3GetDirectionalDerivative" => {
            fmi3GetDirectionalDerivative(c, &fv, 1, &zeta, 1, &1.0, 1, &mut x, 1)
        }
        "fmi3GetNumberOfVariableDependencies" => {
            let mut n = 0;
            fmi3GetNumberOfVariableDependencies(c, fv, &mut n)
        }
        "fmi3EvaluateDiscreteStates" => fmi3EvaluateDiscreteStates(c),
        "fmi3UpdateDiscreteStates" => {
            let (mut a, mut bb, mut cc, mut d, mut e) = (0u8, 0u8, 0u8, 0u8, 0u8);
            let mut t = 0.0;
            fmi3UpdateDiscreteStates(c, &mut a, &mut bb, &mut cc, &mut d, &mut e, &mut t)
        }
        other => panic!("no call for {other}"),
    }
}

/// Where an allowed, supported call leaves the instance.
fn next_state(func: &str, s: State) -> State {
    match func {
        "fmi3Reset" => State::Instantiated,
        "fmi3EnterInitializationMode" => State::InitializationMode,
        "fmi3ExitInitializationMode" => State::StepMode,
        "fmi3Terminate" => State::Terminated,
        _ => s,
    }
}

#[test]
fn every_function_in_every_state_follows_the_standard() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for (func, _) in TABLE {
        for s in STATES {
            let f = in_state(s);
            let handle = f.get_state();
            let blob = f.serialize(handle);
            f.log.take();
            let status = unsafe { call(&f, func, handle, &blob) };
            let after = f.inst().state();
            let msg = f.log.last_error();
            let illegal = format!("{func}: Illegal call sequence: called in state {}", state_name(s));
            let ok = if !allowed(func, s) {
                status == ERROR && msg.starts_with(&illegal) && after == State::Terminated
            } else if UNSUPPORTED.contains(&func) {
                status == ERROR
                    && msg.starts_with(&format!("{func}: "))
                    && !msg.contains("Illegal call sequence")
                    && after == State::Terminated
            } else {
                (status == OK || status == WARNING) && after == next_state(func, s)
            };
            if !ok {
                failures.push(format!(
                    "{func} in {}: status {status}, now {}, log {msg:?}",
                    state_name(s),
                    state_name(after)
                ));
            }
            checked += 1;
        }
    }
    assert_eq!(checked, TABLE.len() * STATES.len());
    assert!(
        failures.is_empty(),
        "{} of {checked} cases:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn an_error_moves_to_terminated_and_reset_or_set_fmu_state_continue() {
    let f = Fmu3::initialized("err", &[], &[], None);
    let good = f.get_state();
    // A refused input (NaN) is an fmi3Error: Terminated, where getting is still allowed.
    assert_eq!(f.set("zeta_1", f64::NAN), ERROR);
    assert!(
        f.log.last_error().contains("fmi3SetFloat64: input zeta_1 = NaN"),
        "{}",
        f.log.last_error()
    );
    assert_eq!(f.inst().state(), State::Terminated);
    let _ = f.get("F");
    assert_eq!(f.do_step(0.0, 1e-3), ERROR);
    // Back to the saved state: Step Mode again.
    assert_eq!(unsafe { fmi3SetFMUState(f.c, good) }, OK);
    assert_eq!(f.inst().state(), State::StepMode);
    assert_eq!(f.do_step(0.0, 1e-3), OK);
    // fmi3Reset: Instantiated, parameters at their defaults.
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    assert_eq!(f.inst().state(), State::Instantiated);
}
