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
//! The other functions are covered too: the standard's rows for fmi3Get{VariableType} and
//! fmi3Set{VariableType} hold for every variable type ([`SAME_ROW`]); the Model Exchange and
//! Scheduled Execution functions are never allowed in a Co-Simulation instance
//! ([`OTHER_INTERFACE`]); the clock functions ([`CLOCKS`]) are refused in every state, as the FMU
//! has no clocks. [`expect`] says what each call must do; the fuzzer (`fuzz.rs`) uses it too.
//!
//! ConfigurationMode, ReconfigurationMode, EventMode and IntermediateUpdateMode are never
//! entered by this FMU; the test forces them on the instance so that their columns are checked.

use super::calls::valid_call;
use crate::fmu_harness::*;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;

pub const STATES: [State; 8] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepMode,
    State::Terminated,
    State::ConfigurationMode,
    State::ReconfigurationMode,
    State::EventMode,
    State::IntermediateUpdateMode,
];

/// Name of a state as the test expects to see it in messages (independent of `State::name`).
pub fn state_name(s: State) -> &'static str {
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

/// Functions whose row is another's: §2.2.6.2 has one fmi3Get{VariableType} and one
/// fmi3Set{VariableType} for all types, the adjoint derivative is allowed where the directional
/// one is, and fmi3GetVariableDependencies where fmi3GetNumberOfVariableDependencies is.
pub const SAME_ROW: [(&str, &str); 22] = [
    ("fmi3GetFloat32", "fmi3GetFloat64"),
    ("fmi3GetInt8", "fmi3GetFloat64"),
    ("fmi3GetUInt8", "fmi3GetFloat64"),
    ("fmi3GetInt16", "fmi3GetFloat64"),
    ("fmi3GetUInt16", "fmi3GetFloat64"),
    ("fmi3GetUInt32", "fmi3GetFloat64"),
    ("fmi3GetInt64", "fmi3GetFloat64"),
    ("fmi3GetUInt64", "fmi3GetFloat64"),
    ("fmi3GetString", "fmi3GetFloat64"),
    ("fmi3GetBinary", "fmi3GetFloat64"),
    ("fmi3SetFloat32", "fmi3SetFloat64"),
    ("fmi3SetInt8", "fmi3SetFloat64"),
    ("fmi3SetUInt8", "fmi3SetFloat64"),
    ("fmi3SetInt16", "fmi3SetFloat64"),
    ("fmi3SetUInt16", "fmi3SetFloat64"),
    ("fmi3SetUInt32", "fmi3SetFloat64"),
    ("fmi3SetInt64", "fmi3SetFloat64"),
    ("fmi3SetUInt64", "fmi3SetFloat64"),
    ("fmi3SetString", "fmi3SetFloat64"),
    ("fmi3SetBinary", "fmi3SetFloat64"),
    ("fmi3GetAdjointDerivative", "fmi3GetDirectionalDerivative"),
    (
        "fmi3GetVariableDependencies",
        "fmi3GetNumberOfVariableDependencies",
    ),
];

/// Functions of Model Exchange ("This function can only be called in Model Exchange") and of
/// Scheduled Execution: never allowed in a Co-Simulation instance.
pub const OTHER_INTERFACE: [&str; 11] = [
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3ActivateModelPartition",
];

/// The clock functions. The FMU has no clocks, so every call is refused; which of them the
/// standard allows in Initialization or Event Mode depends on the clock type (§2.2, Clocks), so
/// only the refusal is checked, not whether it says "Illegal call sequence".
pub const CLOCKS: [&str; 10] = [
    "fmi3GetClock",
    "fmi3SetClock",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
];

/// Allowed by the table, but this FMU does not have the feature: fmi3Error with the reason.
const UNSUPPORTED: [&str; 10] = [
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3EnterEventMode",
    "fmi3EnterStepMode",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
];

/// Every FMI 3 function that takes an instance (all but fmi3GetVersion, the three
/// fmi3Instantiate* and fmi3FreeInstance).
pub fn functions() -> Vec<&'static str> {
    TABLE
        .iter()
        .map(|(f, _)| *f)
        .chain(SAME_ROW.iter().map(|(f, _)| *f))
        .chain(OTHER_INTERFACE)
        .chain(CLOCKS)
        .collect()
}

/// Whether the standard's table allows `func` (of [`TABLE`] or [`SAME_ROW`]) in `s`.
pub fn allowed(func: &str, s: State) -> bool {
    let func = SAME_ROW.iter().find(|(f, _)| *f == func).map_or(func, |(_, g)| g);
    let row = TABLE.iter().find(|(f, _)| *f == func).expect("in the table").1;
    let col = STATES.iter().position(|&x| x == s).expect("a column");
    row.split_whitespace().nth(col).expect("8 columns") == "x"
}

/// What a call of `func` in state `s` must do. Every fmi3Error moves to Terminated (§2.3.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expect {
    /// Allowed: with valid arguments it succeeds and moves as [`next_state`] says.
    Allowed,
    /// Forbidden by the table: fmi3Error, "`<function>`: Illegal call sequence".
    Illegal,
    /// Allowed, but the FMU does not have the feature: fmi3Error with the reason.
    Unsupported,
    /// A function of another interface type or a clock function: fmi3Error naming the
    /// function, whatever the state.
    Refused,
}

pub fn expect(func: &str, s: State) -> Expect {
    if OTHER_INTERFACE.contains(&func) || CLOCKS.contains(&func) {
        Expect::Refused
    } else if !allowed(func, s) {
        Expect::Illegal
    } else if UNSUPPORTED.contains(&func) {
        Expect::Unsupported
    } else {
        Expect::Allowed
    }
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

/// Where an allowed, supported call leaves the instance.
pub fn next_state(func: &str, s: State) -> State {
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
    let funcs = functions();
    assert_eq!(funcs.len(), 70);
    for &func in &funcs {
        for s in STATES {
            let f = in_state(s);
            let handle = f.get_state();
            let blob = f.serialize(handle);
            f.log.take();
            let status = unsafe { valid_call(f.c, f.inst().time(), func, handle, &blob) };
            let after = f.inst().state();
            let msg = f.log.last_error();
            let illegal = format!("{func}: Illegal call sequence: called in state {}", state_name(s));
            let refused =
                status == ERROR && msg.starts_with(&format!("{func}: ")) && after == State::Terminated;
            let ok = match expect(func, s) {
                Expect::Illegal => refused && msg.starts_with(&illegal),
                Expect::Unsupported => refused && !msg.contains("Illegal call sequence"),
                Expect::Refused => refused,
                Expect::Allowed => (status == OK || status == WARNING) && after == next_state(func, s),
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
    assert_eq!(checked, funcs.len() * STATES.len());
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

/// fmi3FreeInstance from every state, with FMU states left over: it frees them ("all the
/// allocated memory", §2.3.1; the sanitizer and valgrind runs would see a leak).
#[test]
fn free_instance_is_safe_from_every_state_even_with_fmu_states_left() {
    for s in STATES {
        let f = in_state(s);
        let _ = f.get_state();
        let _ = f.get_state();
        drop(f); // fmi3FreeInstance
    }
}
