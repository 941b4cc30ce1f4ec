//! An initialized FMU instance through the C ABI, for the test binaries that need their own
//! global allocator (and so cannot share `tests/fmi_robust/support.rs`).
#![allow(dead_code)]
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::model_description;
use std::ffi::CString;

/// Instantiated (Co-Simulation), startTime 0 without stopTime, the given Integer and Real
/// parameters set, initialized.
pub fn initialized(
    name: &str,
    logger: Option<fmi2CallbackLogger>,
    integers: &[(u32, i32)],
    reals: &[(u32, f64)],
) -> fmi2Component {
    initialized_with_booleans(name, logger, integers, reals, &[])
}

/// As [`initialized`], with Boolean parameters too (tire_liftoff).
pub fn initialized_with_booleans(
    name: &str,
    logger: Option<fmi2CallbackLogger>,
    integers: &[(u32, i32)],
    reals: &[(u32, f64)],
    booleans: &[(u32, bool)],
) -> fmi2Component {
    let name = CString::new(name).unwrap();
    let guid = CString::new(model_description::guid()).unwrap();
    let cb = fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        for (vr, x) in integers {
            assert_eq!(fmi2SetInteger(c, vr, 1, x), fmi2OK);
        }
        for (vr, x) in reals {
            assert_eq!(fmi2SetReal(c, vr, 1, x), fmi2OK);
        }
        for (vr, x) in booleans {
            let b = *x as fmi2Boolean;
            assert_eq!(fmi2SetBoolean(c, vr, 1, &b), fmi2OK);
        }
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        c
    }
}

/// The same through FMI 3.0: fmi3InstantiateCoSimulation (no logger), fmi3EnterInitializationMode
/// at startTime 0 without stopTime, the parameters, fmi3ExitInitializationMode (Step Mode).
pub fn initialized3(
    name: &str,
    integers: &[(u32, i32)],
    reals: &[(u32, f64)],
) -> kingpin::fmi::fmi3::exports::fmi3Instance {
    use kingpin::fmi::fmi3::exports::*;
    let name = CString::new(name).unwrap();
    let token = CString::new(model_description::guid()).unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        for (vr, x) in integers {
            assert_eq!(fmi3SetInt32(c, vr, 1, x, 1), fmi3OK);
        }
        for (vr, x) in reals {
            assert_eq!(fmi3SetFloat64(c, vr, 1, x, 1), fmi3OK);
        }
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        c
    }
}
