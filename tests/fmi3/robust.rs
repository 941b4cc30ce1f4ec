//! Bad input, FMU state and logging against the FMI 3 edge (the FMI 2 suite, tests/fmi2,
//! for the other edition; panics, threads and the fuzzer have modules of their own).
use crate::close_support::assert_close_abs;
use crate::fmu_harness::*;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;
use kingpin::fmi::model_description::guid;
use std::ffi::{c_void, CString};
use std::ptr;

#[test]
fn instantiation_checks_its_arguments_and_logs_why() {
    let log = Box::new(Log::default());
    let env = &*log as *const Log as *mut c_void;
    let name = CString::new("x").unwrap();
    let token = CString::new(guid()).unwrap();
    let bad = CString::new("{wrong}").unwrap();
    let inst = |n: *const i8, t: *const i8, event: u8| unsafe {
        fmi3InstantiateCoSimulation(
            n,
            t,
            ptr::null(),
            0,
            0,
            event,
            0,
            ptr::null(),
            0,
            env,
            Some(log_message),
            None,
        )
    };
    assert!(inst(name.as_ptr(), bad.as_ptr(), 0).is_null());
    assert!(
        log.last_error().contains("instantiationToken"),
        "{}",
        log.last_error()
    );
    assert!(inst(ptr::null(), token.as_ptr(), 0).is_null());
    assert!(log.last_error().contains("instanceName"));
    assert!(inst(name.as_ptr(), token.as_ptr(), 1).is_null());
    assert!(log.last_error().contains("eventModeUsed"));
    let me = unsafe {
        fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            env,
            Some(log_message),
        )
    };
    assert!(me.is_null());
    assert!(log.last_error().contains("Co-Simulation only"));
    // No logger at all: refused quietly, never a crash.
    let none = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            bad.as_ptr(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            env,
            None,
            None,
        )
    };
    assert!(none.is_null());
    let c = inst(name.as_ptr(), token.as_ptr(), 0);
    assert!(!c.is_null());
    unsafe { fmi3FreeInstance(c) };
    assert_eq!(
        unsafe {
            fmi3GetVersion()
                .as_ref()
                .map(|_| std::ffi::CStr::from_ptr(fmi3GetVersion()))
        }
        .unwrap()
        .to_str()
        .unwrap(),
        "3.0"
    );
}

/// Each bad call: fmi3Error, a message naming the function and what is wrong.
#[test]
fn bad_arguments_are_refused_with_the_function_and_the_reason() {
    type Call = Box<dyn Fn(&Fmu3) -> fmi3Status>;
    let cases: Vec<(&str, &str, Call)> = vec![
        (
            "fmi3GetFloat64: valueReferences[] is NULL",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let mut x = 0.0;
                fmi3GetFloat64(f.c, ptr::null(), 1, &mut x, 1)
            }),
        ),
        (
            "fmi3GetFloat64: values[] is NULL",
            "",
            Box::new(|f: &Fmu3| unsafe { fmi3GetFloat64(f.c, &vr("F"), 1, ptr::null_mut(), 1) }),
        ),
        (
            "fmi3GetFloat64: nValues = 2",
            "scalars",
            Box::new(|f: &Fmu3| unsafe {
                let mut x = [0.0; 2];
                fmi3GetFloat64(f.c, &vr("F"), 1, x.as_mut_ptr(), 2)
            }),
        ),
        (
            "fmi3GetFloat64: unknown value reference 99",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let mut x = 0.0;
                fmi3GetFloat64(f.c, &99, 1, &mut x, 1)
            }),
        ),
        (
            "fmi3GetFloat64: value reference 2000 is road_source of type Int32, not Float64",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let mut x = 0.0;
                fmi3GetFloat64(f.c, &2000, 1, &mut x, 1)
            }),
        ),
        (
            "fmi3SetFloat64: value reference 0 is time",
            "independent",
            Box::new(|f: &Fmu3| f.set("time", 1.0)),
        ),
        (
            "fmi3SetFloat64: parameter v has variability fixed",
            "fmi3ExitInitializationMode (state is StepMode)",
            Box::new(|f: &Fmu3| f.set("v", 10.0)),
        ),
        (
            "fmi3SetFloat64: F has causality output",
            "",
            Box::new(|f: &Fmu3| f.set("F", 1.0)),
        ),
        (
            "fmi3SetFloat64: input zeta_2 = inf",
            "",
            Box::new(|f: &Fmu3| f.set("zeta_2", f64::INFINITY)),
        ),
        (
            "fmi3SetInt32: parameter road_source has variability fixed",
            "",
            Box::new(|f: &Fmu3| f.set_i32("road_source", 2)),
        ),
        (
            "fmi3GetBoolean: value reference 1 is zeta_1 of type Float64, not Boolean",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let mut b = 0u8;
                fmi3GetBoolean(f.c, &1, 1, &mut b, 1)
            }),
        ),
        (
            "fmi3DoStep: communicationStepSize = -0.001",
            "",
            Box::new(|f: &Fmu3| f.do_step(0.0, -1e-3)),
        ),
        (
            "fmi3DoStep: currentCommunicationPoint = 5",
            "",
            Box::new(|f: &Fmu3| f.do_step(5.0, 1e-3)),
        ),
        (
            "fmi3DoStep: eventHandlingNeeded is NULL",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let (mut a, mut b, mut c) = (0u8, 0u8, 0.0);
                fmi3DoStep(f.c, 0.0, 1e-3, 0, ptr::null_mut(), &mut a, &mut b, &mut c)
            }),
        ),
        (
            "fmi3GetOutputDerivatives: not supported",
            "maxOutputDerivativeOrder = 0",
            Box::new(|f: &Fmu3| unsafe {
                let mut x = 0.0;
                fmi3GetOutputDerivatives(f.c, &vr("F"), 1, &1, &mut x, 1)
            }),
        ),
        (
            "fmi3SetDebugLogging: categories[0] = \"logFoo\"",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let c = CString::new("logFoo").unwrap();
                let p = [c.as_ptr()];
                fmi3SetDebugLogging(f.c, 1, 1, p.as_ptr())
            }),
        ),
        (
            "fmi3SetFMUState: FMUState 0x",
            "not handed out",
            Box::new(|f: &Fmu3| unsafe {
                let mut x = 0u64;
                fmi3SetFMUState(f.c, &mut x as *mut u64 as fmi3FMUState)
            }),
        ),
        (
            "fmi3DeserializeFMUState: data is not a serialized state",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let junk = [7u8; 40];
                let mut h: fmi3FMUState = ptr::null_mut();
                fmi3DeserializeFMUState(f.c, junk.as_ptr(), junk.len(), &mut h)
            }),
        ),
        (
            "fmi3GetContinuousStates: a Model Exchange function",
            "",
            Box::new(|f: &Fmu3| unsafe {
                let mut x = [0.0; 18];
                fmi3GetContinuousStates(f.c, x.as_mut_ptr(), 18)
            }),
        ),
    ];
    for (want, also, call) in cases {
        let f = Fmu3::initialized("bad", &[], &[], None);
        f.log.take();
        assert_eq!(call(&f), ERROR, "{want}");
        let msg = f.log.last_error();
        assert!(
            msg.starts_with(want) && msg.contains(also),
            "want {want:?} (+ {also:?}), got {msg:?}"
        );
        assert_eq!(f.inst().state(), State::Terminated);
        // Never NaN afterwards: getting F still answers (for debugging, §2.3.1).
        assert!(f.get("F").is_finite());
    }
    // A NULL instance: fmi3Error, no crash.
    assert_eq!(
        unsafe {
            fmi3DoStep(
                ptr::null_mut(),
                0.0,
                1e-3,
                0,
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
            )
        },
        ERROR
    );
}

#[test]
fn stop_time_is_a_limit_and_the_parameters_are_checked_at_exit_initialization_mode() {
    let f = Fmu3::initialized("stop", &[], &[], Some(0.01));
    for n in 0..10 {
        assert_eq!(f.do_step(n as f64 * 1e-3, 1e-3), OK);
    }
    assert_eq!(f.do_step(0.01, 1e-3), ERROR);
    assert!(
        f.log.last_error().contains("past stopTime = 0.01"),
        "{}",
        f.log.last_error()
    );
    let g = Fmu3::new("cross");
    assert_eq!(g.enter_init(None), OK);
    assert_eq!(g.set("L_min", 5.0), OK);
    assert_eq!(g.set("L_max", 1.0), OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(g.c) }, ERROR);
    assert!(
        g.log.last_error().starts_with("fmi3ExitInitializationMode: ")
            && g.log.last_error().contains("L_min")
    );
}

/// The stability rule at fmi3ExitInitializationMode: every c_i = 0 is refused with the rule's
/// message (the parameters changed from the default start values); the set with its
/// suspension dampers (tires undamped) runs.
#[test]
fn an_undamped_vehicle_is_refused_at_exit_initialization() {
    const DAMPERS: [&str; 12] = [
        "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_11", "c_12", "c_13", "c_14", "c_15", "c_16",
    ];
    let f = Fmu3::new("undamped");
    assert_eq!(f.enter_init(None), OK);
    for n in DAMPERS {
        assert_eq!(f.set(n, 0.0), OK);
    }
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, ERROR);
    assert_eq!(
        f.log.last_error(),
        "fmi3ExitInitializationMode: the model is unstable (poles with Re >= 0: the 1.28, 1.62, \
         1.95, 11.01, 11.02, 11.04, 11.04, 11.05, 12.29 Hz modes are undamped, damping ratio < \
         1e-9); changed from the FMU's default start values: c_1, c_2, c_3, c_4, c_5, c_6, c_11, \
         c_12, c_13, c_14, c_15, c_16"
    );
    // FMI 3 ends every error in Terminated; fmi3Reset restores the default start values.
    assert_eq!(f.inst().state(), State::Terminated);
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    assert_eq!(f.enter_init(None), OK);
    for n in &DAMPERS[6..] {
        assert_eq!(f.set(n, 0.0), OK);
    }
    assert_eq!(f.set_i32("road_source", 1), OK);
    assert_eq!(
        unsafe { fmi3ExitInitializationMode(f.c) },
        OK,
        "{}",
        f.log.last_error()
    );
    drive(&f, 1, 0, 200, 1e-3);
    assert_close_abs("F within F_stat", f.get("F"), 0.0, f.get("F_stat"));
}

#[test]
fn fmu_state_round_trips_continue_bit_for_bit_and_fmi2_states_are_refused() {
    for ints in [
        vec![("road_source", 1)],
        vec![("road_source", 3)],
        vec![("road_source", 3), ("mode", 2)],
    ] {
        let f = Fmu3::initialized("a", &ints, &[], None);
        let mut t = 0.0;
        let run = |f: &Fmu3, t: &mut f64, n: usize| -> Vec<u64> {
            let mut v = Vec::new();
            for k in 0..n {
                assert_eq!(f.set("zeta_1", 0.01 * (*t * 7.0).sin()), OK);
                assert_eq!(f.do_step(*t, [1e-3, 3e-3][k % 2]), OK);
                *t += [1e-3, 3e-3][k % 2];
                v.push(f.get("F").to_bits());
                v.push(f.get("z_T").to_bits());
            }
            v
        };
        run(&f, &mut t, 50);
        let s = f.get_state();
        let blob = f.serialize(s);
        let t0 = t;
        let first = run(&f, &mut t, 50);
        assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, OK);
        t = t0;
        assert_eq!(run(&f, &mut t, 50), first);
        let g = Fmu3::new("b");
        let mut h: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            unsafe { fmi3DeserializeFMUState(g.c, blob.as_ptr(), blob.len(), &mut h) },
            OK
        );
        assert_eq!(unsafe { fmi3SetFMUState(g.c, h) }, OK);
        assert_eq!(g.inst().state(), State::StepMode);
        t = t0;
        assert_eq!(run(&g, &mut t, 50), first);
        assert_eq!(g.get("time"), t);
    }
    // A state serialized by the FMI 2 edition carries an FMI 2 state code.
    let a = Fmu2::initialized("fmi2", &[], &[], None);
    let mut s2: kingpin::fmi::fmi2::exports::fmi2FMUstate = ptr::null_mut();
    let blob = unsafe {
        use kingpin::fmi::fmi2::exports::*;
        assert_eq!(fmi2GetFMUstate(a.c, &mut s2), fmi2OK);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(a.c, s2, &mut n), fmi2OK);
        let mut b = vec![0 as fmi2Byte; n];
        assert_eq!(fmi2SerializeFMUstate(a.c, s2, b.as_mut_ptr(), n), fmi2OK);
        b.iter().map(|&x| x as u8).collect::<Vec<u8>>()
    };
    let g = Fmu3::new("c");
    let mut h: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, blob.as_ptr(), blob.len(), &mut h) },
        ERROR
    );
    assert!(
        g.log.last_error().contains("invalid state code"),
        "{}",
        g.log.last_error()
    );
}

#[test]
fn logging_off_means_errors_only() {
    // A periodic road that wraps: with loggingOn = false the warning is not logged (FMI 3.0:
    // the logger is called for errors only), the status still says fmi3Warning.
    let reals = [("df", 10.0)];
    let quiet = Fmu3::initialized(
        "quiet",
        &[("road_source", 3), ("road_generator", 2)],
        &reals,
        None,
    );
    let mut t = 0.0;
    let mut warned = 0;
    for _ in 0..150 {
        let s = quiet.do_step(t, 1e-3);
        assert!(s == OK || s == WARNING);
        warned += (s == WARNING) as usize;
        t += 1e-3;
    }
    assert_eq!(warned, 1);
    assert!(quiet.log.take().is_empty());
    let loud = Fmu3::with_logging("loud", true);
    assert_eq!(loud.enter_init(None), OK);
    assert!(loud.log.take().iter().any(|e| e.category == "logCalls"));
    assert_eq!(unsafe { fmi3SetDebugLogging(loud.c, 0, 0, ptr::null()) }, OK);
    loud.log.take();
    assert_eq!(loud.set("m_S", 2e4), OK);
    assert!(loud.log.take().is_empty());
}

/// A NULL instance: every function returns fmi3Error without a crash (there is nothing to log
/// through), and fmi3FreeInstance(NULL) is ignored (§2.3.1).
#[test]
fn null_instance_is_refused_by_every_function() {
    use super::calls::valid_call;
    use super::state_table::functions;
    for func in functions() {
        let s = unsafe { valid_call(ptr::null_mut(), 0.0, func, ptr::null_mut(), &[]) };
        assert_eq!(s, ERROR, "{func} with a NULL instance");
    }
    unsafe { fmi3FreeInstance(ptr::null_mut()) };
}

/// FMI 3.0 §2.3.1 (logMessage): "#" is the escape character of messages ("#<valueReference>#"
/// names a variable, "##" is a "#"). Text from the importer (instance name, category, token)
/// must therefore reach the logger with every "#" doubled, or an importer reads "#1#" in an
/// instance name as variable 1.
#[test]
fn hash_signs_from_the_importer_are_escaped_in_messages() {
    let f = Fmu3::with_logging("rig #1# #", true);
    let calls = f.log.take();
    assert!(
        calls.iter().any(|e| e.message.contains("rig ##1## ##")),
        "{calls:?}"
    );
    let bad = CString::new("log#2#").unwrap();
    let p = [bad.as_ptr()];
    assert_eq!(unsafe { fmi3SetDebugLogging(f.c, 1, 1, p.as_ptr()) }, ERROR);
    assert!(
        f.log.last_error().contains("\"log##2##\""),
        "{}",
        f.log.last_error()
    );
    for e in f.log.take() {
        assert!(!e.message.replace("##", "").contains('#'), "{e:?}");
    }
}
