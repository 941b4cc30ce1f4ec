//! FMI 3.0 as the harness calls it.
use super::{guid_c, Edition, Handle, Log, OK, WARNING};
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::instance::Fmi3;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::ptr;

/// The recording logger (an `fmi3LogMessageCallback`): appends to the [`Log`] that
/// `instanceEnvironment` points to.
pub unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    Log::record(env, ptr::null(), status, category, message)
}

impl Edition for Fmi3 {
    type Logger = fmi3LogMessageCallback;
    type Keep = ();
    const RECORD: fmi3LogMessageCallback = log_message;
    /// The independent variable of FMI 3's model description.
    const TIME_VR: Option<u32> = Some(0);
    const INPUT_DERIVATIVES: bool = false;

    fn instantiate(
        name: &CStr,
        logger: Option<Self::Logger>,
        env: *mut c_void,
        logging_on: bool,
    ) -> (Handle, ()) {
        let token = guid_c();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                0,
                logging_on as u8,
                0,
                0,
                ptr::null(),
                0,
                env,
                logger,
                None,
            )
        };
        (c, ())
    }

    unsafe fn free(c: Handle) {
        fmi3FreeInstance(c)
    }

    fn enter_init(c: Handle, stop: Option<f64>) -> c_int {
        unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, stop.is_some() as u8, stop.unwrap_or(0.0)) }
    }

    fn exit_init(c: Handle) -> c_int {
        unsafe { fmi3ExitInitializationMode(c) }
    }

    fn set_reals(c: Handle, vrs: &[u32], values: &[f64]) -> c_int {
        unsafe { fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    fn get_reals(c: Handle, vrs: &[u32], out: &mut [f64]) -> c_int {
        unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }
    }

    fn set_ints(c: Handle, vrs: &[u32], values: &[i32]) -> c_int {
        unsafe { fmi3SetInt32(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    fn set_bools(c: Handle, vrs: &[u32], values: &[bool]) -> c_int {
        let b: Vec<fmi3Boolean> = values.iter().map(|&x| x as fmi3Boolean).collect();
        unsafe { fmi3SetBoolean(c, vrs.as_ptr(), vrs.len(), b.as_ptr(), b.len()) }
    }

    fn set_input_derivatives(_: Handle, _: &[u32], _: &[f64]) -> c_int {
        unreachable!("FMI 3 has no input derivatives")
    }

    /// fmi3DoStep; on success no event, no termination, no early return and the last
    /// successful time t + h.
    fn do_step(c: Handle, t: f64, h: f64) -> c_int {
        let (mut ev, mut term, mut early, mut last) = (1u8, 1u8, 1u8, f64::NAN);
        let s = unsafe { fmi3DoStep(c, t, h, 1, &mut ev, &mut term, &mut early, &mut last) };
        if s == OK || s == WARNING {
            assert_eq!((ev, term, early), (0, 0, 0));
            assert_eq!(last, t + h);
        }
        s
    }

    fn time(c: Handle) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi3GetFloat64(c, &0, 1, &mut t, 1) }, OK);
        t
    }

    fn get_state(c: Handle, st: &mut Handle) -> c_int {
        unsafe { fmi3GetFMUState(c, st) }
    }

    fn serialize(c: Handle, st: Handle) -> Vec<u8> {
        let mut n = 0usize;
        unsafe {
            assert_eq!(fmi3SerializedFMUStateSize(c, st, &mut n), OK);
            let mut b = vec![0u8; n];
            assert_eq!(fmi3SerializeFMUState(c, st, b.as_mut_ptr(), n), OK);
            b
        }
    }
}
