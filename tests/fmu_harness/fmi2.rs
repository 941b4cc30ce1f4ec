//! FMI 2.0 as the harness calls it.
use super::{guid_c, Edition, Fmu, Handle, Log, OK};
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::fmi2::instance::Fmi2;
use std::ffi::{c_char, c_int, c_void, CStr};

/// The recording logger. Declared without the trailing `...`: the FMU passes pre-formatted
/// text and no variadic arguments, and on x86-64 System V (as for fmpy's ctypes callback) the
/// fixed arguments of a variadic call are passed exactly like those of a non-variadic one.
unsafe extern "C" fn record(
    env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    assert!(
        !name.is_null(),
        "the FMU passed a NULL instance name to the logger"
    );
    Log::record(env, name, status, category, message)
}

/// The recording logger as the variadic `fmi2CallbackLogger`.
pub fn logger() -> fmi2CallbackLogger {
    Fmi2::RECORD
}

/// The callbacks of an instance that logs into `log`.
pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    callbacks_with(Some(logger()), log.env())
}

fn callbacks_with(logger: Option<fmi2CallbackLogger>, env: *mut c_void) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env,
    }
}

impl Edition for Fmi2 {
    type Logger = fmi2CallbackLogger;
    type Keep = Box<fmi2CallbackFunctions>;
    const RECORD: fmi2CallbackLogger = {
        type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
        // SAFETY: see `record`.
        unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record as Fixed) }
    };
    const TIME_VR: Option<u32> = None;
    const INPUT_DERIVATIVES: bool = true;

    fn instantiate(
        name: &CStr,
        logger: Option<Self::Logger>,
        env: *mut c_void,
        logging_on: bool,
    ) -> (Handle, Self::Keep) {
        let cb = Box::new(callbacks_with(logger, env));
        let g = guid_c();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                c"file:///tmp/kingpin/resources".as_ptr(),
                &*cb,
                0,
                logging_on as c_int,
            )
        };
        (c, cb)
    }

    unsafe fn free(c: Handle) {
        fmi2FreeInstance(c)
    }

    fn enter_init(c: Handle, stop: Option<f64>) -> c_int {
        let (defined, t) = stop.map_or((0, 0.0), |t| (1, t));
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, defined, t), OK);
            fmi2EnterInitializationMode(c)
        }
    }

    fn exit_init(c: Handle) -> c_int {
        unsafe { fmi2ExitInitializationMode(c) }
    }

    fn set_reals(c: Handle, vrs: &[u32], values: &[f64]) -> c_int {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    fn get_reals(c: Handle, vrs: &[u32], out: &mut [f64]) -> c_int {
        assert_eq!(vrs.len(), out.len());
        unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    fn set_ints(c: Handle, vrs: &[u32], values: &[i32]) -> c_int {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    fn set_bools(c: Handle, vrs: &[u32], values: &[bool]) -> c_int {
        assert_eq!(vrs.len(), values.len());
        let b: Vec<fmi2Boolean> = values.iter().map(|&x| x as fmi2Boolean).collect();
        unsafe { fmi2SetBoolean(c, vrs.as_ptr(), vrs.len(), b.as_ptr()) }
    }

    fn set_input_derivatives(c: Handle, vrs: &[u32], values: &[f64]) -> c_int {
        assert_eq!(vrs.len(), values.len());
        let order = vec![1; vrs.len()];
        unsafe { fmi2SetRealInputDerivatives(c, vrs.as_ptr(), vrs.len(), order.as_ptr(), values.as_ptr()) }
    }

    fn do_step(c: Handle, t: f64, h: f64) -> c_int {
        unsafe { fmi2DoStep(c, t, h, 1) }
    }

    fn time(c: Handle) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) },
            OK
        );
        t
    }

    fn get_state(c: Handle, st: &mut Handle) -> c_int {
        unsafe { fmi2GetFMUstate(c, st) }
    }

    fn serialize(c: Handle, st: Handle) -> Vec<u8> {
        let mut n = 0usize;
        unsafe {
            assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut n), OK);
            let mut b = vec![0 as fmi2Byte; n];
            assert_eq!(fmi2SerializeFMUstate(c, st, b.as_mut_ptr(), n), OK);
            b.iter().map(|&x| x as u8).collect()
        }
    }
}

impl Fmu<Fmi2> {
    /// One input's derivative (order 1), which must be taken.
    pub fn set_der(&self, name: &str, x: f64) {
        assert_eq!(Fmi2::set_input_derivatives(self.c, &[Self::vr(name)], &[x]), OK);
    }
}
