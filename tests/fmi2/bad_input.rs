//! Bad arguments through the C ABI: each gets fmi2Error (or NULL from fmi2Instantiate) and a
//! log message that names the problem; nothing crashes; the instance stays usable afterwards
//! (the standard lets a master continue after fmi2Error only via fmi2Reset or fmi2SetFMUstate,
//! but an FMU that refuses an argument without touching its state is the robust choice, and
//! this FMU promises it).
//!
//! Not testable from C or Rust: `nvr` larger than the arrays really are, dangling pointers and
//! FMU states freed twice. C passes no array lengths, so the FMU can only trust `nvr`.

use crate::close_support::assert_close_abs;
use crate::fmu_harness::*;
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::fmi2::state_machine::State;
use std::ffi::{c_char, CString};
use std::ptr;

fn assert_error_names(fmu: &Fmu2, status: fmi2Status, words: &[&str]) {
    assert_eq!(status, ERROR, "expected fmi2Error; log {:?}", fmu.log.take());
    let errors = fmu.log.errors();
    assert!(
        errors.iter().any(|m| words.iter().all(|w| m.contains(w))),
        "no error message contains all of {words:?}: {errors:?}"
    );
    fmu.log.take();
}

/// `fmu` was initialized with (`source`, `v`) and then driven by `drive` from step 0 in steps of
/// 1 ms, with refused calls in between: a fresh instance with only the accepted calls must
/// continue exactly like it, bit for bit.
fn still_usable(fmu: &Fmu2, source: i32, v: f64) {
    assert_eq!(fmu.state(), State::StepComplete);
    let reference = Fmu2::new("reference");
    reference.initialize(source, v);
    let n0 = (fmu.time() / 1e-3).round() as usize;
    drive(&reference, source, 0, n0, 1e-3);
    assert_eq!(reference.time(), fmu.time());
    assert_eq!(
        drive(fmu, source, n0, 20, 1e-3),
        drive(&reference, source, n0, 20, 1e-3)
    );
}

#[test]
fn null_instance_is_refused_by_every_function() {
    let c: fmi2Component = ptr::null_mut();
    let vrs = [vr("F")];
    let mut y = [0.0];
    let mut st: fmi2FMUstate = ptr::null_mut();
    let mut n = 0usize;
    let mut s: fmi2Status = 0;
    let mut r = 0.0;
    let mut i: fmi2Integer = 0;
    let mut b: fmi2Boolean = 0;
    let mut str_: fmi2String = ptr::null();
    unsafe {
        let results = [
            fmi2SetDebugLogging(c, 1, 0, ptr::null()),
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2EnterInitializationMode(c),
            fmi2ExitInitializationMode(c),
            fmi2Terminate(c),
            fmi2Reset(c),
            fmi2GetReal(c, vrs.as_ptr(), 1, y.as_mut_ptr()),
            fmi2GetInteger(c, vrs.as_ptr(), 1, &mut i),
            fmi2GetBoolean(c, vrs.as_ptr(), 1, &mut b),
            fmi2GetString(c, vrs.as_ptr(), 1, &mut str_),
            fmi2SetReal(c, vrs.as_ptr(), 1, y.as_ptr()),
            fmi2SetInteger(c, vrs.as_ptr(), 1, &i),
            fmi2SetBoolean(c, vrs.as_ptr(), 1, &b),
            fmi2SetString(c, vrs.as_ptr(), 1, &str_),
            fmi2GetFMUstate(c, &mut st),
            fmi2SetFMUstate(c, st),
            fmi2FreeFMUstate(c, &mut st),
            fmi2SerializedFMUstateSize(c, st, &mut n),
            fmi2SerializeFMUstate(c, st, ptr::null_mut(), 0),
            fmi2DeSerializeFMUstate(c, ptr::null(), 0, &mut st),
            fmi2GetDirectionalDerivative(c, ptr::null(), 0, ptr::null(), 0, ptr::null(), ptr::null_mut()),
            fmi2SetRealInputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null()),
            fmi2GetRealOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut()),
            fmi2DoStep(c, 0.0, 1e-3, 1),
            fmi2CancelStep(c),
            fmi2GetStatus(c, fmi2DoStepStatus, &mut s),
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r),
            fmi2GetIntegerStatus(c, 0, &mut i),
            fmi2GetBooleanStatus(c, fmi2Terminated, &mut b),
            fmi2GetStringStatus(c, fmi2PendingStatus, &mut str_),
        ];
        assert!(results.iter().all(|&s| s == ERROR), "{results:?}");
        fmi2FreeInstance(c); // a no-op
    }
    assert!(st.is_null());
}

#[test]
fn null_arrays_with_nvr_above_zero_are_refused_and_nvr_zero_with_null_is_fine() {
    let fmu = Fmu2::new("nulls");
    fmu.initialize(1, 20.0);
    let vrs = [vr("zeta_1")];
    let vals = [0.0];
    let mut out = [0.0];
    let mut iout = [0 as fmi2Integer];
    let ord = [1 as fmi2Integer];
    let c = fmu.c;
    unsafe {
        assert_error_names(
            &fmu,
            fmi2GetReal(c, ptr::null(), 1, out.as_mut_ptr()),
            &["fmi2GetReal", "vr"],
        );
        assert_error_names(
            &fmu,
            fmi2GetReal(c, vrs.as_ptr(), 1, ptr::null_mut()),
            &["fmi2GetReal", "value"],
        );
        assert_error_names(
            &fmu,
            fmi2SetReal(c, ptr::null(), 1, vals.as_ptr()),
            &["fmi2SetReal", "vr"],
        );
        assert_error_names(
            &fmu,
            fmi2SetReal(c, vrs.as_ptr(), 1, ptr::null()),
            &["fmi2SetReal", "value"],
        );
        let ivr = [vr("road_source")];
        assert_error_names(
            &fmu,
            fmi2GetInteger(c, ivr.as_ptr(), 1, ptr::null_mut()),
            &["fmi2GetInteger", "value"],
        );
        assert_error_names(
            &fmu,
            fmi2GetInteger(c, ptr::null(), 1, iout.as_mut_ptr()),
            &["fmi2GetInteger", "vr"],
        );
        assert_error_names(
            &fmu,
            fmi2SetInteger(c, ptr::null(), 1, iout.as_ptr()),
            &["fmi2SetInteger", "vr"],
        );
        assert_error_names(
            &fmu,
            fmi2SetInteger(c, ivr.as_ptr(), 1, ptr::null()),
            &["fmi2SetInteger", "value"],
        );
        assert_error_names(
            &fmu,
            fmi2GetBoolean(c, ptr::null(), 1, ptr::null_mut()),
            &["fmi2GetBoolean", "vr"],
        );
        assert_error_names(
            &fmu,
            fmi2SetString(c, ptr::null(), 2, ptr::null()),
            &["fmi2SetString", "vr"],
        );
        assert_error_names(
            &fmu,
            fmi2SetRealInputDerivatives(c, vrs.as_ptr(), 1, ptr::null(), vals.as_ptr()),
            &["fmi2SetRealInputDerivatives", "order"],
        );
        assert_error_names(
            &fmu,
            fmi2SetRealInputDerivatives(c, vrs.as_ptr(), 1, ord.as_ptr(), ptr::null()),
            &["fmi2SetRealInputDerivatives", "value"],
        );
        assert_error_names(
            &fmu,
            fmi2SetDebugLogging(c, 1, 2, ptr::null()),
            &["fmi2SetDebugLogging", "categories"],
        );
        let cats: [*const c_char; 2] = [c"logCalls".as_ptr(), ptr::null()];
        assert_error_names(
            &fmu,
            fmi2SetDebugLogging(c, 1, 2, cats.as_ptr()),
            &["fmi2SetDebugLogging", "categories[1]"],
        );
        let cats = [c"logEverything".as_ptr()];
        assert_error_names(
            &fmu,
            fmi2SetDebugLogging(c, 1, 1, cats.as_ptr()),
            &["logEverything"],
        );
        assert_error_names(
            &fmu,
            fmi2GetStatus(c, fmi2DoStepStatus, ptr::null_mut()),
            &["fmi2GetStatus", "value"],
        );
        assert_error_names(
            &fmu,
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, ptr::null_mut()),
            &["fmi2GetRealStatus", "value"],
        );
        assert_error_names(
            &fmu,
            fmi2GetBooleanStatus(c, fmi2Terminated, ptr::null_mut()),
            &["fmi2GetBooleanStatus", "value"],
        );
        // FMU-state pointers.
        assert_error_names(
            &fmu,
            fmi2GetFMUstate(c, ptr::null_mut()),
            &["fmi2GetFMUstate", "FMUstate"],
        );
        assert_error_names(
            &fmu,
            fmi2SetFMUstate(c, ptr::null_mut()),
            &["fmi2SetFMUstate", "FMUstate"],
        );
        let mut n = 0usize;
        assert_error_names(
            &fmu,
            fmi2SerializedFMUstateSize(c, ptr::null_mut(), &mut n),
            &["fmi2SerializedFMUstateSize", "FMUstate"],
        );
        let mut st: fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut st), OK);
        assert_error_names(
            &fmu,
            fmi2SerializedFMUstateSize(c, st, ptr::null_mut()),
            &["fmi2SerializedFMUstateSize", "size"],
        );
        assert_error_names(
            &fmu,
            fmi2SerializeFMUstate(c, st, ptr::null_mut(), 100),
            &["fmi2SerializeFMUstate", "serializedState"],
        );
        let mut buf = [0 as fmi2Byte; 16];
        assert_error_names(
            &fmu,
            fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), buf.len()),
            &["fmi2SerializeFMUstate", "size"],
        );
        let mut other: fmi2FMUstate = ptr::null_mut();
        assert_error_names(
            &fmu,
            fmi2DeSerializeFMUstate(c, ptr::null(), 10, &mut other),
            &["fmi2DeSerializeFMUstate", "serializedState"],
        );
        assert_error_names(
            &fmu,
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), buf.len(), ptr::null_mut()),
            &["fmi2DeSerializeFMUstate", "FMUstate"],
        );
        assert!(other.is_null());
        // Freeing a NULL state is a no-op, as free(NULL) is.
        let mut none: fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2FreeFMUstate(c, &mut none), OK);
        assert_eq!(fmi2FreeFMUstate(c, ptr::null_mut()), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);

        // nvr = 0 with NULL arrays is a valid empty call.
        assert_eq!(fmi2GetReal(c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(fmi2SetReal(c, ptr::null(), 0, ptr::null()), OK);
        assert_eq!(fmi2GetInteger(c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(fmi2SetInteger(c, ptr::null(), 0, ptr::null()), OK);
        assert_eq!(fmi2GetBoolean(c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(fmi2SetBoolean(c, ptr::null(), 0, ptr::null()), OK);
        assert_eq!(fmi2GetString(c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(fmi2SetString(c, ptr::null(), 0, ptr::null()), OK);
        assert_eq!(
            fmi2SetRealInputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null()),
            OK
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut()),
            OK
        );
        assert_eq!(fmi2SetDebugLogging(c, 0, 0, ptr::null()), OK);
    }
    still_usable(&fmu, 1, 20.0);
}

#[test]
fn unknown_and_mistyped_value_references_are_named() {
    let fmu = Fmu2::new("vrs");
    fmu.initialize(1, 20.0);
    let c = fmu.c;
    let mut y = [0.0; 2];
    let mut iy = [0 as fmi2Integer; 1];
    let mut b = [0 as fmi2Boolean; 1];
    let mut s = [ptr::null::<c_char>(); 1];
    // Past the end of each run of value references (the next one a new variable of that group
    // would take: computed, so that adding one moves the probe), the ends of the groups, and
    // far off.
    let known: Vec<u32> = kingpin::fmi::variables::table().iter().map(|v| v.vr).collect();
    let past_runs = known.iter().map(|r| r + 1).filter(|r| !known.contains(r));
    let unknown: Vec<u32> = [0u32, 99, 999, 1099, 1999, 123_456, u32::MAX]
        .into_iter()
        .chain(past_runs)
        .collect();
    assert!(
        unknown.len() >= 13 && unknown.iter().all(|r| !known.contains(r)),
        "{unknown:?}"
    );
    unsafe {
        for bad in unknown {
            assert_error_names(
                &fmu,
                fmi2GetReal(c, [bad].as_ptr(), 1, y.as_mut_ptr()),
                &["fmi2GetReal", &bad.to_string()],
            );
            assert_error_names(
                &fmu,
                fmi2SetReal(c, [bad].as_ptr(), 1, [0.0].as_ptr()),
                &["fmi2SetReal", &bad.to_string()],
            );
            assert_error_names(
                &fmu,
                fmi2GetInteger(c, [bad].as_ptr(), 1, iy.as_mut_ptr()),
                &[&bad.to_string()],
            );
            assert_error_names(
                &fmu,
                fmi2GetBoolean(c, [bad].as_ptr(), 1, b.as_mut_ptr()),
                &[&bad.to_string()],
            );
            assert_error_names(
                &fmu,
                fmi2GetString(c, [bad].as_ptr(), 1, s.as_mut_ptr()),
                &[&bad.to_string()],
            );
            assert_error_names(
                &fmu,
                fmi2SetBoolean(c, [bad].as_ptr(), 1, [1].as_ptr()),
                &[&bad.to_string()],
            );
            assert_error_names(
                &fmu,
                fmi2SetString(c, [bad].as_ptr(), 1, [c"x".as_ptr()].as_ptr()),
                &[&bad.to_string()],
            );
        }
        // A Real read as Integer and the other way round: the message names the variable.
        assert_error_names(
            &fmu,
            fmi2GetInteger(c, [vr("F")].as_ptr(), 1, iy.as_mut_ptr()),
            &["F", "Real"],
        );
        assert_error_names(
            &fmu,
            fmi2GetReal(c, [vr("road_source")].as_ptr(), 1, y.as_mut_ptr()),
            &["road_source", "Integer"],
        );
        // A bad reference after a good one: still an error naming the bad one.
        assert_error_names(
            &fmu,
            fmi2GetReal(c, [vr("F"), 4242].as_ptr(), 2, y.as_mut_ptr()),
            &["4242"],
        );
    }
    still_usable(&fmu, 1, 20.0);
}

#[test]
fn variables_that_cannot_be_set_are_named() {
    let fmu = Fmu2::new("fixed");
    // Calculated parameters and outputs: never settable, in any state.
    for (name, kind) in [
        ("sigma_F", "calculatedParameter"),
        ("f_1", "calculatedParameter"),
        ("F", "output"),
        ("F_total", "output"),
        ("z_T", "output"),
    ] {
        assert_error_names(&fmu, fmu.set_reals(&[name], &[1.0]), &["fmi2SetReal", name, kind]);
    }
    fmu.initialize(2, 20.0);
    let before = fmu.get_reals(&["v", "m_S", "sigma_F"]).unwrap();
    // Fixed parameters after fmi2ExitInitializationMode.
    for name in ["v", "m_S", "k_14", "L_4T", "S_d0", "f_max"] {
        assert_error_names(
            &fmu,
            fmu.set_reals(&[name], &[1.0]),
            &["fmi2SetReal", name, "fixed"],
        );
    }
    for name in ["road_source", "road_class", "seed", "mode"] {
        assert_error_names(
            &fmu,
            fmu.set_ints(&[name], &[1]),
            &["fmi2SetInteger", name, "fixed"],
        );
    }
    for (name, kind) in [("sigma_F", "calculatedParameter"), ("F", "output")] {
        assert_error_names(&fmu, fmu.set_reals(&[name], &[1.0]), &[name, kind]);
    }
    assert_eq!(
        fmu.get_reals(&["v", "m_S", "sigma_F"]).unwrap(),
        before,
        "a refused set changed a value"
    );
    // Derivatives only for inputs, order 1 only.
    unsafe {
        assert_error_names(
            &fmu,
            fmi2SetRealInputDerivatives(fmu.c, [vr("v")].as_ptr(), 1, [1].as_ptr(), [1.0].as_ptr()),
            &["v", "parameter"],
        );
        assert_error_names(
            &fmu,
            fmi2SetRealInputDerivatives(fmu.c, [vr("zeta_1")].as_ptr(), 1, [2].as_ptr(), [1.0].as_ptr()),
            &["zeta_1", "order 2"],
        );
        assert_error_names(
            &fmu,
            fmi2SetRealInputDerivatives(fmu.c, [vr("zeta_1")].as_ptr(), 1, [0].as_ptr(), [1.0].as_ptr()),
            &["zeta_1", "order 0"],
        );
        // maxOutputDerivativeOrder = 0
        let mut d = [0.0];
        assert_error_names(
            &fmu,
            fmi2GetRealOutputDerivatives(fmu.c, [vr("F")].as_ptr(), 1, [1].as_ptr(), d.as_mut_ptr()),
            &["fmi2GetRealOutputDerivatives", "not supported"],
        );
    }
    still_usable(&fmu, 2, 20.0);
}

/// Each bad value is refused at fmi2SetReal/fmi2SetInteger, naming the parameter; the instance
/// then initializes with the values it had.
#[test]
fn bad_parameter_values_are_refused_by_name() {
    let real_cases: &[(&str, f64, &str)] = &[
        ("m_S", 0.0, "> 0"),
        ("m_S", -1.0, "> 0"),
        ("m_S", f64::NAN, "finite"),
        ("m_S", f64::INFINITY, "finite"),
        ("I_T", 0.0, "> 0"),
        ("m_11", -5.0, "> 0"),
        ("k_1", 0.0, "> 0"),
        ("k_14", -2.5e6, "> 0"),
        ("c_1", -1.0, ">= 0"),
        ("c_14", f64::NEG_INFINITY, "finite"),
        ("v", 0.0, "> 0"),
        ("v", -20.0, "> 0"),
        ("v", f64::NAN, "finite"),
        ("g", 0.0, "> 0"),
        ("l_op", 0.0, "> 0"),
        ("L_4T", f64::NAN, "finite"),
        ("S_d0", -1e-6, ">= 0"),
        ("Omega_0", 0.0, "> 0"),
        ("w", f64::NAN, "finite"),
        ("L_min", -1.0, "> 0"),
        ("f_max", 0.0, "> 0"),
        ("f_max", -20.0, "> 0"),
        ("df", 0.0, "> 0"),
        ("df", f64::NAN, "finite"),
        ("k_SN", 0.0, "> 0"),
        ("k_SN", -5.0, "> 0"),
        ("N_ref", 0.0, "> 0"),
        ("N_ref", f64::INFINITY, "finite"),
        ("T_DEL", -3600.0, "> 0"),
        ("T_DEL", f64::NAN, "finite"),
    ];
    let fmu = Fmu2::new("params");
    fmu.setup_and_enter();
    let before = fmu
        .get_reals(&real_cases.iter().map(|c| c.0).collect::<Vec<_>>())
        .unwrap();
    for &(name, x, why) in real_cases {
        assert_error_names(&fmu, fmu.set_reals(&[name], &[x]), &["fmi2SetReal", name, why]);
    }
    let int_cases: &[(&str, i32)] = &[
        ("road_source", 0),
        ("road_source", 4),
        ("road_source", -1),
        ("road_class", 0),
        ("road_class", 9),
        ("mode", 0),
        ("mode", 3),
        ("seed", -1),
        ("road_source", i32::MIN),
    ];
    for &(name, x) in int_cases {
        assert_error_names(
            &fmu,
            fmu.set_ints(&[name], &[x]),
            &["fmi2SetInteger", name, &x.to_string()],
        );
    }
    let after = fmu
        .get_reals(&real_cases.iter().map(|c| c.0).collect::<Vec<_>>())
        .unwrap();
    assert_eq!(
        before.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        "a refused value was stored"
    );
    assert_eq!(fmu.set_ints(&["road_source"], &[1]), OK);
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    still_usable(&fmu, 1, 20.0);
}

/// Values that are fine alone but not together are refused at fmi2ExitInitializationMode,
/// which names the parameters and stays in InitializationMode so that they can be corrected.
#[test]
fn singular_geometry_and_empty_band_are_named_at_exit_initialization() {
    let cases: &[(&[&str], &[f64], &[&str])] = &[
        // L_12 = L_1S + L_S2 = 0: the kinematics divide by it.
        (&["L_1S", "L_S2"], &[1.5, -1.5], &["L_12", "L_1S", "L_S2"]),
        // L_BT = L_B4 + L_4T = 0.
        (&["L_B4", "L_4T"], &[2.0, -2.0], &["L_BT", "L_B4", "L_4T"]),
        (&["L_min", "L_max"], &[5.0, 1.0], &["L_min", "L_max"]),
        (&["L_min", "L_max"], &[3.0, 3.0], &["L_min", "L_max"]),
    ];
    for &(names, values, words) in cases {
        let fmu = Fmu2::new("geometry");
        fmu.setup_and_enter();
        let good = fmu.get_reals(names).unwrap();
        assert_eq!(fmu.set_reals(names, values), OK, "{:?}", fmu.log.errors());
        assert_error_names(
            &fmu,
            fmu.exit_init(),
            &[&["fmi2ExitInitializationMode"], words].concat(),
        );
        assert_eq!(fmu.state(), State::InitializationMode);
        // Outputs and calculated parameters cannot be computed either, and say why.
        let r = fmu.get_reals(&["sigma_F"]);
        assert!(r.is_err(), "sigma_F computed for a singular model: {r:?}");
        assert!(fmu.log.last_error().contains(words[0]), "{:?}", fmu.log.errors());
        assert_eq!(fmu.set_reals(names, &good), OK);
        assert_eq!(fmu.set_ints(&["road_source"], &[1]), OK);
        assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
        still_usable(&fmu, 1, 20.0);
    }
}

const DAMPERS: [&str; 12] = [
    "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_11", "c_12", "c_13", "c_14", "c_15", "c_16",
];

/// What the stability rule says of every c_i = 0 (the paper's eq. (74) frequencies).
const UNDAMPED: &str = "the model is unstable (poles with Re >= 0: the 1.28, 1.62, 1.95, 11.01, \
     11.02, 11.04, 11.04, 11.05, 12.29 Hz modes are undamped, damping ratio < 1e-9); changed from \
     the FMU's default start values: c_1, c_2, c_3, c_4, c_5, c_6, c_11, c_12, c_13, c_14, c_15, \
     c_16";

/// An undamped vehicle (every c_i = 0, each a legal value) breaks the stability rule: refused
/// at fmi2ExitInitializationMode with the rule's message, which stays in InitializationMode; a
/// calculated parameter says the same. With the suspension dampers back (tires undamped) it runs.
#[test]
fn an_undamped_vehicle_is_refused_at_exit_initialization() {
    let fmu = Fmu2::new("undamped");
    fmu.setup_and_enter();
    let good = fmu.get_reals(&DAMPERS).unwrap();
    assert_eq!(fmu.set_reals(&DAMPERS, &[0.0; 12]), OK, "{:?}", fmu.log.errors());
    assert_eq!(fmu.exit_init(), ERROR);
    assert_eq!(
        fmu.log.last_error(),
        format!("fmi2ExitInitializationMode: {UNDAMPED}")
    );
    assert_eq!(fmu.state(), State::InitializationMode);
    assert!(fmu.get_reals(&["sigma_F"]).is_err());
    assert_eq!(fmu.log.last_error(), format!("fmi2GetReal(sigma_F): {UNDAMPED}"));
    assert_eq!(fmu.set_reals(&DAMPERS[..6], &good[..6]), OK);
    assert_eq!(fmu.set_ints(&["road_source"], &[1]), OK);
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    drive(&fmu, 1, 0, 200, 1e-3);
    let f = fmu.get_reals(&["F", "F_stat"]).unwrap();
    assert_close_abs(format_args!("F within F_stat: {f:?}"), f[0], 0.0, f[1]);
}

/// Lightly damped sets are stable and run: every c_i = 1 N.s/m (damping ratio 7.5e-6).
#[test]
fn a_lightly_damped_vehicle_runs() {
    let fmu = Fmu2::new("light");
    fmu.setup_and_enter();
    assert_eq!(fmu.set_reals(&DAMPERS, &[1.0; 12]), OK);
    assert_eq!(fmu.set_ints(&["road_source"], &[1]), OK);
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    drive(&fmu, 1, 0, 20, 1e-3);
}

#[test]
fn step_size_and_communication_point_are_checked() {
    let fmu = Fmu2::new("steps");
    fmu.initialize(1, 20.0);
    drive(&fmu, 1, 0, 10, 1e-3);
    let t = fmu.time();
    for h in [0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_error_names(&fmu, fmu.do_step(t, h), &["fmi2DoStep", "communicationStepSize"]);
        assert_eq!(fmu.state(), State::StepComplete);
        assert_eq!(fmu.time(), t);
    }
    for tc in [t + 1e-3, t - 1e-3, 0.0, -t, t + 1e-6, f64::NAN, f64::INFINITY] {
        assert_error_names(
            &fmu,
            fmu.do_step(tc, 1e-3),
            &["fmi2DoStep", "currentCommunicationPoint"],
        );
        assert_eq!(fmu.time(), t);
    }
    // Rounding noise of a master that accumulates t += h is accepted; the FMU then adopts the
    // master's clock, so the noise does not accumulate inside the FMU.
    let noisy = t + 4.0 * f64::EPSILON;
    assert_eq!(fmu.do_step(noisy, 1e-3), OK, "{:?}", fmu.log.errors());
    assert_eq!(fmu.time(), noisy + 1e-3);
    let noisy = fmu.time() - 3e-12;
    assert_eq!(fmu.do_step(noisy, 1e-3), OK, "{:?}", fmu.log.errors());
    // Variable step sizes are declared (canHandleVariableCommunicationStepSize).
    for h in [1e-4, 5e-3, 1e-3, 0.05] {
        assert_eq!(fmu.do_step(fmu.time(), h), OK, "{:?}", fmu.log.errors());
    }
    assert!(fmu
        .get_reals(&output_names())
        .unwrap()
        .iter()
        .all(|x| x.is_finite()));
}

/// The rig's six-value sets take the batch path: a bad value anywhere in the six,
/// a bad order or a non-input among them is still refused by name, with the result of setting
/// one value at a time (the values before the bad one stay set, the bad one and those after it
/// are not stored); a permuted batch stores each value under its own input.
#[test]
fn six_value_batches_are_checked_like_single_values() {
    let fmu = Fmu2::new("batch");
    fmu.initialize(1, 20.0);
    drive(&fmu, 1, 0, 5, 1e-3);
    let names = ["zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6"];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let base: Vec<f64> = (0..6).map(|j| 5e-4 * (j + 1) as f64).collect();
    for k in 0..6 {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(fmu.set_reals(&names, &base), fmi2OK);
            let mut v = [0.002; 6];
            v[k] = x;
            assert_error_names(&fmu, fmu.set_reals(&names, &v), &["fmi2SetReal", names[k]]);
            let want: Vec<f64> = (0..6).map(|j| if j < k { 0.002 } else { base[j] }).collect();
            assert_eq!(fmu.get_reals(&names).unwrap(), want, "bad value at {k}");
            unsafe {
                assert_error_names(
                    &fmu,
                    fmi2SetRealInputDerivatives(fmu.c, vrs.as_ptr(), 6, [1; 6].as_ptr(), v.as_ptr()),
                    &["fmi2SetRealInputDerivatives", names[k]],
                );
            }
        }
        let mut order = [1; 6];
        order[k] = 2;
        unsafe {
            assert_error_names(
                &fmu,
                fmi2SetRealInputDerivatives(fmu.c, vrs.as_ptr(), 6, order.as_ptr(), [0.1; 6].as_ptr()),
                &["fmi2SetRealInputDerivatives", names[k]],
            );
        }
    }
    // A parameter among six value references takes the general path and is refused by name.
    assert_eq!(fmu.set_reals(&names, &base), fmi2OK);
    let mut mixed = names;
    mixed[4] = "m_S";
    assert_error_names(&fmu, fmu.set_reals(&mixed, &[0.001; 6]), &["fmi2SetReal", "m_S"]);
    let want: Vec<f64> = (0..6).map(|j| if j < 4 { 0.001 } else { base[j] }).collect();
    assert_eq!(fmu.get_reals(&names).unwrap(), want);
    // A permuted batch stores each value under its own input.
    let perm = ["zeta_6", "zeta_2", "zeta_4", "zeta_1", "zeta_5", "zeta_3"];
    let vals = [0.006, 0.002, 0.004, 0.001, 0.005, 0.003];
    assert_eq!(fmu.set_reals(&perm, &vals), fmi2OK);
    assert_eq!(
        fmu.get_reals(&names).unwrap(),
        vec![0.001, 0.002, 0.003, 0.004, 0.005, 0.006]
    );
}

#[test]
fn non_finite_inputs_are_refused_by_name_and_not_stored() {
    let fmu = Fmu2::new("inputs");
    fmu.initialize(1, 20.0);
    drive(&fmu, 1, 0, 5, 1e-3);
    let before = fmu.get_reals(&["zeta_3"]).unwrap();
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -f64::NAN] {
        assert_error_names(&fmu, fmu.set_reals(&["zeta_3"], &[x]), &["fmi2SetReal", "zeta_3"]);
        unsafe {
            assert_error_names(
                &fmu,
                fmi2SetRealInputDerivatives(fmu.c, [vr("zeta_4")].as_ptr(), 1, [1].as_ptr(), [x].as_ptr()),
                &["fmi2SetRealInputDerivatives", "zeta_4"],
            );
        }
    }
    assert_eq!(fmu.get_reals(&["zeta_3"]).unwrap(), before);
    // Parameters and inputs refused in setupExperiment, too.
    let fresh = Fmu2::new("setup");
    unsafe {
        assert_error_names(
            &fresh,
            fmi2SetupExperiment(fresh.c, 0, 0.0, f64::NAN, 0, 0.0),
            &["startTime"],
        );
        assert_error_names(
            &fresh,
            fmi2SetupExperiment(fresh.c, 0, 0.0, 1.0, 1, 0.5),
            &["stopTime"],
        );
        assert_error_names(
            &fresh,
            fmi2SetupExperiment(fresh.c, 0, 0.0, 0.0, 1, f64::INFINITY),
            &["stopTime"],
        );
        assert_eq!(fmi2SetupExperiment(fresh.c, 1, 1e-4, 0.0, 1, 10.0), OK);
    }
    still_usable(&fmu, 1, 20.0);
}

fn instantiate(
    name: *const c_char,
    ty: fmi2Type,
    guid: *const c_char,
    resources: *const c_char,
    with_callbacks: bool,
    logging_on: bool,
) -> (fmi2Component, Vec<Entry>, Box<Log>) {
    // The log must outlive the instance: it is the logger's componentEnvironment.
    let log = Box::<Log>::default();
    let cb = callbacks(&log);
    let c = unsafe {
        fmi2Instantiate(
            name,
            ty,
            guid,
            resources,
            if with_callbacks { &cb } else { ptr::null() },
            0,
            logging_on as i32,
        )
    };
    let entries = log.take();
    (c, entries, log)
}

#[test]
fn wrong_guid_type_name_or_callbacks_give_null_and_say_why() {
    let g = guid_c();
    let name = c"inst".as_ptr();
    let res = c"file:///tmp/r".as_ptr();
    let cases: &[(*const c_char, fmi2Type, *const c_char, &[&str])] = &[
        (
            name,
            fmi2CoSimulation,
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            &["fmuGUID", "does not match"],
        ),
        (name, fmi2CoSimulation, c"".as_ptr(), &["fmuGUID"]),
        (name, fmi2CoSimulation, ptr::null(), &["fmuGUID", "NULL"]),
        (name, fmi2ModelExchange, g.as_ptr(), &["fmuType", "Co-Simulation"]),
        (name, 2, g.as_ptr(), &["fmuType", "2"]),
        (name, -1, g.as_ptr(), &["fmuType", "-1"]),
        (ptr::null(), fmi2CoSimulation, g.as_ptr(), &["instanceName"]),
        (c"".as_ptr(), fmi2CoSimulation, g.as_ptr(), &["instanceName"]),
    ];
    for &(n, ty, gu, words) in cases {
        let (c, log, _keep) = instantiate(n, ty, gu, res, true, false);
        assert!(c.is_null(), "instantiated despite {words:?}");
        assert!(
            log.iter().any(|e| e.status == ERROR
                && e.message.contains("fmi2Instantiate")
                && words.iter().all(|w| e.message.contains(w))),
            "no error naming {words:?}: {log:?}"
        );
    }
    // No callbacks at all: NULL, and nothing to log through.
    let (c, _, _keep) = instantiate(name, fmi2CoSimulation, g.as_ptr(), res, false, false);
    assert!(c.is_null());
    // The GUID must match exactly (a prefix or different case is another model).
    let upper = CString::new(kingpin::fmi::model_description::guid().to_uppercase()).unwrap();
    if upper != g {
        assert!(
            instantiate(name, fmi2CoSimulation, upper.as_ptr(), res, true, false)
                .0
                .is_null()
        );
    }
}

#[test]
fn odd_resource_locations_are_accepted_because_no_resources_are_needed() {
    let g = guid_c();
    let long = CString::new(format!("file:///{}", "a/".repeat(50_000))).unwrap();
    let non_utf8 = CString::new(vec![b'f', b'i', b'l', b'e', b':', 0xff, 0xfe, b'%']).unwrap();
    let locations: Vec<*const c_char> = vec![
        ptr::null(),
        c"".as_ptr(),
        c"not a URI".as_ptr(),
        c"/tmp/plain/path".as_ptr(),
        c"file:///tmp/with%20space/resources".as_ptr(),
        c"file:///C:/Program%20Files/x/resources/".as_ptr(),
        c"file://host/share/r".as_ptr(),
        c"http://example.com/resources".as_ptr(),
        c"%s%s%s%n%n".as_ptr(),
        long.as_ptr(),
        non_utf8.as_ptr(),
    ];
    for loc in locations {
        for logging_on in [false, true] {
            let (c, log, keep) = instantiate(
                c"res %d".as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                loc,
                true,
                logging_on,
            );
            assert!(!c.is_null(), "refused resource location: {log:?}");
            assert!(log.iter().all(|e| e.status != ERROR), "{log:?}");
            if logging_on {
                assert!(
                    log.iter().any(|e| e.message.contains("fmi2Instantiate")),
                    "{log:?}"
                );
            }
            unsafe {
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
                assert_eq!(fmi2ExitInitializationMode(c), OK);
                assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), OK);
                fmi2FreeInstance(c);
            }
            drop(keep);
        }
    }
}

#[test]
fn log_text_is_passed_through_safely() {
    // '%' in names and values must reach a printf-style logger escaped; NULs cannot occur.
    let fmu = Fmu2::new("pct %s %n");
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, cats.as_ptr()) }, OK);
    let bad = CString::new("log%s%n").unwrap();
    let cats = [bad.as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, cats.as_ptr()) }, ERROR);
    let log = fmu.log.take();
    assert!(
        log.iter().all(|e| e.instance.as_deref() == Some("pct %s %n")),
        "{log:?}"
    );
    let err = log.iter().find(|e| e.status == ERROR).expect("an error");
    assert!(
        err.message.contains("log%%s%%n"),
        "'%' not escaped: {}",
        err.message
    );
    assert!(!err.message.replace("%%", "").contains('%'), "{}", err.message);
}

/// Values that pass the per-parameter checks but are numerically absurd (found by the fuzzer:
/// a 1e-137 kg axle mass hung the eigenvalue solver; c_15 = 1e300 gave NaN outputs). Whatever
/// the FMU does with them, it ends in a clear error or in finite numbers, never in a hang or NaN.
#[test]
fn numerically_absurd_parameters_give_errors_or_finite_numbers_never_nan() {
    let outs = output_names();
    let cases: &[(&str, f64)] = &[
        ("m_12", 1e-137),
        ("m_S", 1e300),
        ("c_15", 1e300),
        ("k_1", 1e300),
        ("k_14", 1e-300),
        ("I_T", 1e-300),
        ("L_23", 1e300),
        ("L_SB", 1e-200),
        ("v", 1e300),
        ("v", 1e-300),
        ("w", 1e300),
        ("w", -1e3),
        ("l_op", 1e300),
        ("Omega_0", 1e-300),
        ("L_max", 1e300),
        ("f_max", 1e300),
        ("f_max", 1e-300),
    ];
    for &(name, x) in cases {
        for source in [1, 2] {
            let fmu = Fmu2::new("absurd");
            fmu.setup_and_enter();
            assert_eq!(fmu.set_ints(&["road_source"], &[source]), OK);
            assert_eq!(
                fmu.set_reals(&[name], &[x]),
                OK,
                "{name} = {x}: {:?}",
                fmu.log.errors()
            );
            // In InitializationMode outputs may be read: finite, or an error.
            for o in &outs {
                if let Ok(y) = fmu.get_reals(&[o]) {
                    assert!(y[0].is_finite(), "{name} = {x}: {o} = {}", y[0]);
                }
            }
            if fmu.exit_init() != OK {
                assert!(!fmu.log.last_error().is_empty());
                continue;
            }
            for (i, h) in [1e-3, 1e-2, 1.0, 1e3, 1e300].into_iter().enumerate() {
                let t = fmu.time();
                let z = [0.01 * (i as f64 + 1.0)];
                assert_eq!(fmu.set_reals(&["zeta_1"], &z), OK);
                match fmu.do_step(t, h) {
                    OK => {
                        let y = fmu
                            .get_reals(&outs)
                            .unwrap_or_else(|e| panic!("{name} = {x}, h = {h}: {e}"));
                        assert!(y.iter().all(|v| v.is_finite()), "{name} = {x}, h = {h}: {y:?}");
                    }
                    s => {
                        assert_eq!(s, ERROR);
                        assert!(
                            fmu.log.last_error().contains("fmi2DoStep"),
                            "{:?}",
                            fmu.log.errors()
                        );
                        break;
                    }
                }
            }
        }
    }
}

#[test]
fn a_name_that_is_not_utf8_is_kept_not_refused() {
    let g = guid_c();
    let name = CString::new(vec![b'r', b'i', b'g', 0xff, b'1']).unwrap();
    let (c, log, keep) = instantiate(
        name.as_ptr(),
        fmi2CoSimulation,
        g.as_ptr(),
        ptr::null(),
        true,
        false,
    );
    assert!(!c.is_null(), "{log:?}");
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), ERROR);
    }
    let log = keep.take();
    assert!(
        log.iter().any(|e| e.instance.as_deref() == Some("rig\u{fffd}1")),
        "{log:?}"
    );
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_refused_set_debug_logging_changes_nothing() {
    let fmu = Fmu2::new("logging");
    let cats = [c"logCalls".as_ptr(), c"logNonsense".as_ptr()];
    assert_error_names(
        &fmu,
        unsafe { fmi2SetDebugLogging(fmu.c, 1, 2, cats.as_ptr()) },
        &["categories[1]", "logNonsense"],
    );
    unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) };
    assert!(
        fmu.log.take().is_empty(),
        "logCalls was switched on by a refused call"
    );
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, cats.as_ptr()) }, OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert!(fmu.log.take().iter().any(|e| e.category == "logCalls"));
}

#[test]
fn a_step_below_the_time_resolution_is_refused() {
    let fmu = Fmu2::new("resolution");
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 1e20, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
    }
    assert_eq!(fmu.exit_init(), OK);
    assert_error_names(
        &fmu,
        fmu.do_step(1e20, 1e-3),
        &["communicationStepSize", "resolution"],
    );
    assert_eq!(fmu.do_step(1e20, 1e5), OK, "{:?}", fmu.log.errors());
    assert_eq!(fmu.time(), 1e20 + 1e5);

    // The master's communication point counts, not the integrator's time: at FMU time 0 a
    // point of 3e-13 matches within the tolerance, and 3e-13 + 1e-300 == 3e-13 would not move
    // the time although 0 + 1e-300 would (the FMI 3 fuzzer found the integrator's time used).
    let at_zero = Fmu2::new("resolution at 0");
    at_zero.initialize(1, 20.0);
    assert_error_names(
        &at_zero,
        at_zero.do_step(3e-13, 1e-300),
        &["communicationStepSize", "resolution"],
    );
    assert_eq!(at_zero.time(), 0.0);
    assert_eq!(at_zero.do_step(3e-13, 1e-3), OK, "{:?}", at_zero.log.errors());
}

/// A SetRealInputDerivatives call refused at its second value keeps the first, as SetReal does
/// with values, and the integrator applies exactly what the instance then reports: the run
/// equals one where only the first derivative was set (it once kept the slope in the instance
/// but not in the integrator, so the inputs reported and the road applied drifted apart).
#[test]
fn a_partly_refused_derivative_call_keeps_instance_and_integrator_consistent() {
    let run = |bad: bool| -> (Vec<f64>, fmi2Status) {
        let fmu = Fmu2::new(if bad { "partial" } else { "whole" });
        fmu.initialize(1, 20.0);
        let vrs = [vr("zeta_1"), vr("zeta_2")];
        let ord = [1, 1];
        let vals = [0.05, if bad { f64::NAN } else { 0.0 }];
        let n = if bad { 2 } else { 1 };
        let status =
            unsafe { fmi2SetRealInputDerivatives(fmu.c, vrs.as_ptr(), n, ord.as_ptr(), vals.as_ptr()) };
        assert_eq!(fmu.do_step(0.0, 1e-2), OK);
        (fmu.get_reals(&["F", "zeta_1", "zeta_2", "z_1"]).unwrap(), status)
    };
    let (partial, status) = run(true);
    let (whole, ok) = run(false);
    assert_eq!((status, ok), (ERROR, OK));
    // zeta_1 = 0.05 m/s · 0.01 s at the end of the step in both.
    assert_close_abs(format_args!("{partial:?}"), partial[1], 5e-4, 1e-15);
    assert_eq!(
        partial, whole,
        "F, zeta_1, zeta_2, z_1: partly refused call against the first value alone"
    );
    assert_ne!(whole[0], 0.0, "the slope moves F");
}
