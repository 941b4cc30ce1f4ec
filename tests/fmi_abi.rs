//! The C ABI edge on bad pointers and odd call sequences: errors, never crashes.
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::{model_description, vr};
use std::ffi::CString;
use std::ptr::{null, null_mut};

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

fn instantiate(name: &str, ty: fmi2Type, guid: &str, cb: *const fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    unsafe { fmi2Instantiate(name.as_ptr(), ty, guid.as_ptr(), null(), cb, 0, 0) }
}

#[test]
fn instantiate_refuses_bad_requests() {
    let cb = callbacks();
    let g = model_description::guid();
    assert!(instantiate("x", fmi2ModelExchange, g, &cb).is_null());
    assert!(instantiate("x", 7, g, &cb).is_null());
    assert!(instantiate("x", fmi2CoSimulation, "{wrong}", &cb).is_null());
    assert!(instantiate("", fmi2CoSimulation, g, &cb).is_null());
    assert!(instantiate("x", fmi2CoSimulation, g, null()).is_null());
    unsafe {
        assert!(fmi2Instantiate(null(), fmi2CoSimulation, null(), null(), &cb, 0, 0).is_null());
    }
    let c = instantiate("x", fmi2CoSimulation, g, &cb);
    assert!(!c.is_null());
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn null_pointers_are_errors_not_crashes() {
    let cb = callbacks();
    let c = instantiate("x", fmi2CoSimulation, model_description::guid(), &cb);
    unsafe {
        assert_eq!(fmi2DoStep(null_mut(), 0.0, 1e-3, 1), fmi2Error);
        assert_eq!(fmi2GetReal(null_mut(), null(), 0, null_mut()), fmi2Error);
        fmi2FreeInstance(null_mut());
        assert_eq!(fmi2SetReal(c, null(), 1, null()), fmi2Error);
        assert_eq!(fmi2SetReal(c, null(), 0, null()), fmi2OK); // nvr = 0: nothing to read
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        let vr_f = vr::KINGPIN_VR_F;
        assert_eq!(fmi2GetReal(c, &vr_f, 1, null_mut()), fmi2Error);
        let mut y = 0.0;
        // Outputs are available in Initialization Mode (built on demand).
        assert_eq!(fmi2GetReal(c, &vr_f, 1, &mut y), fmi2OK);
        assert_eq!(fmi2GetFMUstate(c, null_mut()), fmi2Error);
        assert_eq!(fmi2SetFMUstate(c, null_mut()), fmi2Error);
        let mut bogus = [0u64; 64];
        assert_eq!(fmi2SetFMUstate(c, bogus.as_mut_ptr() as fmi2FMUstate), fmi2Error);
        let mut none: fmi2FMUstate = null_mut();
        assert_eq!(fmi2FreeFMUstate(c, &mut none), fmi2OK);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, null_mut(), &mut size), fmi2Error);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(c, null(), 10, &mut s), fmi2Error);
        assert!(s.is_null());
        let junk = [1 as fmi2Byte; 16];
        assert_eq!(
            fmi2DeSerializeFMUstate(c, junk.as_ptr(), junk.len(), &mut s),
            fmi2Error
        );
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, null_mut()), fmi2Error);
        let mut st = -1;
        // FMI 2.0 §4.2.3: a status the slave cannot provide gives fmi2Discard.
        assert_eq!(fmi2GetStatus(c, fmi2PendingStatus, &mut st), fmi2Discard);
        let mut b = 1;
        assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut b), fmi2OK);
        assert_eq!(b, 0);
        let mut t = -1.0;
        assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert_eq!(t, 0.0);
        assert_eq!(fmi2CancelStep(c), fmi2Error); // never StepInProgress
        let unknown = 9999u32;
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(c, &unknown, 1, &mut v), fmi2Error);
        assert_eq!(fmi2GetBoolean(c, &unknown, 1, null_mut()), fmi2Error);
        assert_eq!(fmi2GetString(c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            fmi2Error
        );
        assert_eq!(fmi2Terminate(c), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Error); // illegal after fmi2Terminate
        assert_eq!(fmi2Reset(c), fmi2OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn version_and_platform() {
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
    }
}

/// FMI's `min` is inclusive (value >= min). Every Real parameter the FMU refuses at 0 must
/// declare a min above 0 (the issue: `v` declared min="0" and refused 0), and the declared min
/// itself must be accepted.
#[test]
fn declared_min_of_every_real_parameter_is_what_the_setter_accepts() {
    use kingpin::fmi::variables::{self, Causality, VarType};
    let cb = callbacks();
    let mut checked = 0;
    for v in variables::table() {
        if v.causality != Causality::Parameter || v.ty != VarType::Real {
            continue;
        }
        let c = instantiate("min", fmi2CoSimulation, model_description::guid(), &cb);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            let zero = fmi2SetReal(c, &v.vr, 1, &0.0);
            match v.min {
                Some(m) => {
                    assert_eq!(
                        fmi2SetReal(c, &v.vr, 1, &m),
                        fmi2OK,
                        "{} = its declared min {m:e}",
                        v.name
                    );
                    assert_eq!(
                        zero == fmi2OK,
                        m <= 0.0,
                        "{} = 0: the FMU says {zero}, the declared min is {m:e}",
                        v.name
                    );
                }
                None => assert_eq!(zero, fmi2OK, "{} refuses 0 but declares no min", v.name),
            }
            fmi2FreeInstance(c);
        }
        checked += 1;
    }
    assert!(checked > 50, "only {checked} Real parameters");
}
