//! The FMI 2.0 C ABI: every common and Co-Simulation function, `#[no_mangle] extern "C"`.
//! Only the ABI lives here: the C signatures and types, the logger, pointers, names; the panic
//! guard, the C conversions and the FMU-state functions are shared with FMI 3
//! (`crate::fmi::adapter`), everything else is the version-neutral slave behind [`Instance`].
//!
//! Each body checks its pointers, runs inside the guard (`catch_unwind`: no panic crosses into
//! C; the state check) and delegates to the safe [`Instance`]. Errors are logged through the
//! importer's callback with the function name and returned as fmi2Error.
//!
//! Every export is `unsafe`: its pointer arguments are valid only by the importer's contract
//! (`crate::fmi::adapter::ffi`, "The importer's contract"), which each `SAFETY` comment cites.
#![allow(
    non_snake_case,
    non_camel_case_types,
    non_upper_case_globals,
    clippy::missing_safety_doc
)]

use super::instance::Instance;
use super::state_machine::{mask, State};
use crate::fmi::adapter::ffi::{c_text, check_guid, cstr, instance, lossy, need, slice, slice_mut};
use crate::fmi::adapter::fmu_states;
use crate::fmi::slave::{Error, LogSink, PreparedMessage, Result, Status};
use std::ffi::{c_char, c_int, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = u32;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub const FMI2_TRUE: fmi2Boolean = 1;
pub const FMI2_FALSE: fmi2Boolean = 0;
pub type fmi2String = *const c_char;
pub type fmi2Byte = c_char;
/// fmi2Status as returned through the C ABI (an enum of int size).
pub type fmi2Status = c_int;
pub type fmi2Type = c_int;
pub type fmi2StatusKind = c_int;

pub const fmi2OK: fmi2Status = Status::Ok as c_int;
pub const fmi2Warning: fmi2Status = Status::Warning as c_int;
pub const fmi2Discard: fmi2Status = Status::Discard as c_int;
pub const fmi2Error: fmi2Status = Status::Error as c_int;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

pub type fmi2CallbackLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);

#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// The importer's logger; `componentEnvironment` is passed back unchanged.
struct CLogger {
    logger: Option<fmi2CallbackLogger>,
    env: fmi2ComponentEnvironment,
    name: CString,
}

impl LogSink for CLogger {
    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        let category = c_text(category);
        // Pre-formatted: the importer may run the text through printf, so '%' is escaped.
        let message = c_text(&message.replace('%', "%%"));
        // SAFETY: `logger` is the importer's fmi2CallbackLogger, valid while the instance
        // lives (FMI 2.0 §2.1.5), given back its own `componentEnvironment`; the three strings
        // are NUL-terminated CStrings that outlive the call, and '%' is escaped for its printf.
        unsafe {
            logger(
                self.env,
                self.name.as_ptr(),
                status as c_int,
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }

    fn emit_prepared(&self, status: Status, message: &PreparedMessage) {
        let Some(logger) = self.logger else { return };
        // SAFETY: as in `emit`: the prepared strings are NUL-terminated CStrings of the
        // instance, '%' escaped.
        unsafe {
            logger(
                self.env,
                self.name.as_ptr(),
                status as c_int,
                message.c_category.as_ptr(),
                message.c_text.as_ptr(),
            )
        }
    }
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `functions` is NULL or points to the importer's fmi2CallbackFunctions
        // (FMI 2.0 §2.1.5); its two fields are copied out here.
        let (logger, env) = match unsafe { functions.as_ref() } {
            Some(f) => (f.logger, f.componentEnvironment),
            None => (None, ptr::null_mut()),
        };
        // A name that is not UTF-8 is kept (lossily), not mistaken for a missing one.
        // SAFETY: `instanceName` is NULL or NUL-terminated (the importer's contract).
        let name = unsafe { lossy(instanceName) }.unwrap_or_default();
        let name = name.as_ref();
        let sink = CLogger {
            logger,
            env,
            name: c_text(name),
        };
        let inst = Instance::new(name, Box::new(sink), loggingOn != 0);
        let fail = |msg: String| {
            inst.log_error(&format!("fmi2Instantiate: {msg}"));
            ptr::null_mut()
        };
        if instanceName.is_null() || name.is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        if functions.is_null() {
            return fail("functions is NULL".into());
        }
        match fmuType {
            fmi2CoSimulation => {}
            fmi2ModelExchange => {
                return fail(
                    "this FMU supports Co-Simulation only; fmuType = fmi2ModelExchange is refused".into(),
                )
            }
            other => {
                return fail(format!(
                    "fmuType = {other} is neither fmi2ModelExchange nor fmi2CoSimulation"
                ))
            }
        }
        // SAFETY: `fmuGUID` is NULL or NUL-terminated (the importer's contract).
        if let Err(msg) = unsafe { check_guid(fmuGUID, "fmuGUID", "GUID") } {
            return fail(msg);
        }
        // The resource location is not needed (no resources); it may be NULL or any URI.
        // SAFETY: `fmuResourceLocation` is NULL or NUL-terminated (the importer's contract).
        unsafe { inst.log_instantiated("fmi2Instantiate", fmuResourceLocation) };
        inst.into_handle()
    }));
    r.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: `c` is NULL or a live instance, which the importer gives up with this call
    // (FMI 2.0 §2.1.5).
    unsafe { Instance::free(c, "fmi2FreeInstance") }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    Instance::guarded(
        instance!(c),
        "fmi2SetDebugLogging",
        mask::SET_DEBUG_LOGGING,
        |i| {
            need!(categories, nCategories, "categories");
            // SAFETY: `categories` holds `nCategories` strings (the importer's contract), and it is
            // not NULL when nCategories > 0 (checked above).
            let cats: Vec<Option<&str>> = unsafe { slice(categories, nCategories) }
                .iter()
                .map(|&p| {
                    // SAFETY: each category is NULL or NUL-terminated (the importer's contract).
                    unsafe { cstr(p) }
                })
                .collect();
            i.set_debug_logging(loggingOn != 0, &cats)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    // The discretization is exact: a tolerance has nothing to control.
    let _ = (toleranceDefined, tolerance);
    Instance::guarded(instance!(c), "fmi2SetupExperiment", mask::SETUP_EXPERIMENT, |i| {
        i.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    Instance::guarded(
        instance!(c),
        "fmi2EnterInitializationMode",
        mask::ENTER_INITIALIZATION_MODE,
        |i| i.enter_initialization_mode(),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    Instance::guarded(
        instance!(c),
        "fmi2ExitInitializationMode",
        mask::EXIT_INITIALIZATION_MODE,
        |i| i.exit_initialization_mode(),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2Terminate", mask::TERMINATE, |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2Reset", mask::RESET, |i| i.reset())
}

/// The arrays of a get, `nvr` value references and as many values, after their NULL checks.
///
/// # Safety
/// For nvr > 0, `vr` points to nvr value references and `value` to nvr writable values
/// (the importer's contract).
#[inline(always)]
unsafe fn get_arrays<'a, T: Copy>(
    vr: *const u32,
    nvr: usize,
    value: *mut T,
) -> Result<(&'a [u32], &'a mut [T])> {
    need!(vr, nvr, "vr[]");
    need!(value, nvr, "value[]");
    // SAFETY: for nvr > 0 neither is NULL (checked above), and they hold nvr values (this
    // function's contract).
    Ok(unsafe { (slice(vr, nvr), slice_mut(value, nvr)) })
}

/// As [`get_arrays`], for a set.
///
/// # Safety
/// For nvr > 0, `vr` and `value` point to nvr values (the importer's contract).
#[inline(always)]
unsafe fn set_arrays<'a, T>(vr: *const u32, nvr: usize, value: *const T) -> Result<(&'a [u32], &'a [T])> {
    need!(vr, nvr, "vr[]");
    need!(value, nvr, "value[]");
    // SAFETY: as in `get_arrays`.
    Ok(unsafe { (slice(vr, nvr), slice(value, nvr)) })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2GetReal", mask::GET, |i| {
        // SAFETY: `vr` and `value` hold `nvr` values, `value` writable (the importer's
        // contract, FMI 2.0 §2.1.7).
        let (vrs, out) = unsafe { get_arrays(vr, nvr, value) }?;
        i.get_real(vrs, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2GetInteger", mask::GET, |i| {
        // SAFETY: `vr` and `value` hold `nvr` values, `value` writable (the importer's
        // contract, FMI 2.0 §2.1.7).
        let (vrs, out) = unsafe { get_arrays(vr, nvr, value) }?;
        i.get_integer(vrs, out)
    })
}

fn no_variables_of_type(func: &str, ty: &str, vrs: &[u32]) -> Result<()> {
    match vrs.first() {
        None => Ok(()),
        Some(vr) => Err(Error::new(format!(
            "{func}: unknown value reference {vr}: this FMU has no {ty} variables"
        ))),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2GetBoolean", mask::GET, |i| {
        // SAFETY: `vr` and `value` hold `nvr` values, `value` writable (the importer's
        // contract, FMI 2.0 §2.1.7).
        let (vrs, out) = unsafe { get_arrays(vr, nvr, value) }?;
        for (r, out) in vrs.iter().zip(out) {
            *out = if i.get_boolean(*r)? { FMI2_TRUE } else { FMI2_FALSE };
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = value;
    Instance::guarded(instance!(c), "fmi2GetString", mask::GET, |_| {
        need!(vr, nvr, "vr[]");
        // SAFETY: `vr` holds `nvr` value references (the importer's contract), and it is not
        // NULL when nvr > 0 (checked above).
        no_variables_of_type("fmi2GetString", "String", unsafe { slice(vr, nvr) })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2SetReal", mask::SET_REAL, |i| {
        // SAFETY: `vr` and `value` hold `nvr` values (the importer's contract, FMI 2.0 §2.1.7).
        let (vrs, values) = unsafe { set_arrays(vr, nvr, value) }?;
        i.set_real(vrs, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2SetInteger", mask::SET_INTEGER, |i| {
        // SAFETY: `vr` and `value` hold `nvr` values (the importer's contract, FMI 2.0 §2.1.7).
        let (vrs, values) = unsafe { set_arrays(vr, nvr, value) }?;
        i.set_integer(vrs, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2SetBoolean", mask::SET_INTEGER, |i| {
        // SAFETY: `vr` and `value` hold `nvr` values (the importer's contract, FMI 2.0 §2.1.7).
        let (vrs, values) = unsafe { set_arrays(vr, nvr, value) }?;
        // fmi2False is 0; any other value is true (C's convention; fmi2True is 1).
        for (r, x) in vrs.iter().zip(values) {
            i.set_boolean(*r, *x != FMI2_FALSE)?;
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let _ = value;
    Instance::guarded(instance!(c), "fmi2SetString", mask::SET_OTHER, |_| {
        need!(vr, nvr, "vr[]");
        // SAFETY: `vr` holds `nvr` value references (the importer's contract), and it is not
        // NULL when nvr > 0 (checked above).
        no_variables_of_type("fmi2SetString", "String", unsafe { slice(vr, nvr) })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2GetFMUstate", mask::FMU_STATE, |i| {
        // SAFETY: `FMUstate` is NULL or points to the importer's fmi2FMUstate (FMI 2.0 §2.1.8).
        unsafe { fmu_states::get(i, FMUstate) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2SetFMUstate", mask::FMU_STATE, |i| {
        fmu_states::set(i, FMUstate)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2FreeFMUstate", mask::FMU_STATE, |i| {
        // SAFETY: `FMUstate` is NULL or points to the importer's fmi2FMUstate (FMI 2.0 §2.1.8).
        unsafe { fmu_states::free(i, FMUstate) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2SerializedFMUstateSize", mask::FMU_STATE, |i| {
        // SAFETY: `size` is NULL or writable (the importer's contract).
        unsafe { fmu_states::serialized_size(i, FMUstate, size) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2SerializeFMUstate", mask::FMU_STATE, |i| {
        // SAFETY: `serializedState` is NULL or points to `size` writable bytes (FMI 2.0
        // §2.1.8).
        unsafe { fmu_states::serialize(i, FMUstate, serializedState as *mut u8, size) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    Instance::guarded(instance!(c), "fmi2DeSerializeFMUstate", mask::FMU_STATE, |i| {
        // SAFETY: `serializedState` is NULL or points to `size` bytes, `FMUstate` is NULL or
        // points to the importer's fmi2FMUstate (FMI 2.0 §2.1.8).
        unsafe { fmu_states::deserialize(i, serializedState as *const u8, size, FMUstate) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown);
    Instance::guarded(
        instance!(c),
        "fmi2GetDirectionalDerivative",
        mask::GET_DIRECTIONAL_DERIVATIVE,
        |_| {
            Err(Error::new(
                "not supported (providesDirectionalDerivative = false)",
            ))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    Instance::guarded(
        instance!(c),
        "fmi2SetRealInputDerivatives",
        mask::SET_REAL_INPUT_DERIVATIVES,
        |i| {
            need!(vr, nvr, "vr[]");
            need!(order, nvr, "order[]");
            need!(value, nvr, "value[]");
            // SAFETY: the three arrays hold `nvr` values each (the importer's contract), and
            // none is NULL when nvr > 0 (checked above).
            let (vrs, orders, values) = unsafe { (slice(vr, nvr), slice(order, nvr), slice(value, nvr)) };
            i.set_real_input_derivatives(vrs, orders, values)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, order, value);
    Instance::guarded(
        instance!(c),
        "fmi2GetRealOutputDerivatives",
        mask::GET_REAL_OUTPUT_DERIVATIVES,
        |_| {
            if nvr == 0 {
                return Ok(());
            }
            Err(Error::new("not supported (maxOutputDerivativeOrder = 0)"))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    Instance::guarded_status(instance!(c), "fmi2DoStep", mask::DO_STEP, |i| {
        i.do_step(currentCommunicationPoint, communicationStepSize)
            .map(|s| s as fmi2Status)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // fmi2DoStep never returns fmi2Pending, so the state check always refuses this call.
    Instance::guarded(instance!(c), "fmi2CancelStep", mask::CANCEL_STEP, |i| {
        i.set_state(State::StepCanceled);
        Ok(())
    })
}

/// A status the slave cannot provide: fmi2Discard (FMI 2.0 §4.2.3: "If a status is required
/// which cannot be retrieved by the slave it returns fmi2Discard"); a value that is no
/// fmi2StatusKind at all is a bad argument: fmi2Error.
fn unsupported_kind(i: &Instance, func: &str, kind: fmi2StatusKind, what: &str) -> Result<fmi2Status> {
    if !(fmi2DoStepStatus..=fmi2Terminated).contains(&kind) {
        return Err(Error::new(format!(
            "status kind {kind} is not an fmi2StatusKind (0..=3)"
        )));
    }
    i.log(
        Status::Discard,
        "logStatusWarning",
        &format!("{func}: status kind {kind} is not available ({what})"),
    );
    Ok(fmi2Discard)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    Instance::guarded_status(instance!(c), F, mask::GET_STATUS, |i| {
        need!(value, 1, "value");
        match s {
            // Steps complete synchronously: this is the status the last fmi2DoStep returned.
            fmi2DoStepStatus => {
                // SAFETY: `value` is not NULL (checked above), so it is writable (the importer's
                // contract).
                unsafe { *value = i.last_step_status() as fmi2Status };
                Ok(fmi2OK)
            }
            k => unsupported_kind(i, F, k, "fmi2GetStatus takes fmi2DoStepStatus"),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    Instance::guarded_status(instance!(c), F, mask::GET_STATUS, |i| {
        need!(value, 1, "value");
        match s {
            fmi2LastSuccessfulTime => {
                // SAFETY: as in fmi2GetStatus.
                unsafe { *value = i.time() };
                Ok(fmi2OK)
            }
            k => unsupported_kind(i, F, k, "fmi2GetRealStatus takes fmi2LastSuccessfulTime"),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    let _ = value;
    Instance::guarded_status(instance!(c), F, mask::GET_STATUS, |i| {
        unsupported_kind(i, F, s, "FMI 2.0 defines no Integer status")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    Instance::guarded_status(instance!(c), F, mask::GET_STATUS, |i| {
        need!(value, 1, "value");
        match s {
            // The FMU never asks to end the simulation.
            fmi2Terminated => {
                // SAFETY: as in fmi2GetStatus.
                unsafe { *value = 0 };
                Ok(fmi2OK)
            }
            k => unsupported_kind(i, F, k, "fmi2GetBooleanStatus takes fmi2Terminated"),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    let _ = value;
    Instance::guarded_status(instance!(c), F, mask::GET_STATUS, |i| {
        unsupported_kind(
            i,
            F,
            s,
            "fmi2PendingStatus exists only after fmi2DoStep returned fmi2Pending, which never happens",
        )
    })
}
