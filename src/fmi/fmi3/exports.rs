//! The FMI 3.0 C ABI: every function of `fmi3Functions.h`, `#[no_mangle] extern "C"`, in the
//! same binary as FMI 2's (the names do not clash). Only the ABI lives here: the C signatures
//! and types, the logger, pointers, names; the panic guard, the C conversions and the
//! FMU-state functions are shared with FMI 2 (`crate::fmi::adapter`), everything else is the
//! version-neutral slave behind [`Instance`].
//!
//! Co-Simulation without event mode is implemented. The functions of Model Exchange, Scheduled
//! Execution, event mode, clocks and configuration mode exist so that an importer that
//! resolves every symbol loads the binary; they log an error naming the reason and return
//! fmi3Error. As the standard says (§2.3.1), every fmi3Error moves the instance to Terminated,
//! from where fmi3Reset or fmi3SetFMUState continue.
//!
//! Every export is `unsafe`: its pointer arguments are valid only by the importer's contract
//! (`crate::fmi::adapter::ffi`, "The importer's contract"), which each `SAFETY` comment cites.
#![allow(
    non_snake_case,
    non_camel_case_types,
    non_upper_case_globals,
    clippy::missing_safety_doc,
    clippy::too_many_arguments
)]

use super::instance::Instance;
use super::state_machine::mask;
use crate::fmi::adapter::ffi::{c_text, check_guid, cstr, instance, lossy, need, slice, slice_mut};
use crate::fmi::adapter::fmu_states;
use crate::fmi::slave::{Error, LogSink, PreparedMessage, Result, Status};
use std::ffi::{c_char, c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C `bool` (one byte); read as a byte so that any value an importer passes is defined
/// (nonzero is true).
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const c_char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const u8;
pub type fmi3Clock = u8;
/// fmi3Status as returned through the C ABI (an enum of int size).
pub type fmi3Status = c_int;
pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

pub const fmi3OK: fmi3Status = Status::Ok as c_int;
pub const fmi3Warning: fmi3Status = Status::Warning as c_int;
pub const fmi3Discard: fmi3Status = Status::Discard as c_int;
pub const fmi3Error: fmi3Status = Status::Error as c_int;
pub const fmi3Fatal: fmi3Status = Status::Fatal as c_int;

pub type fmi3LogMessageCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Float64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
);
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(fmi3InstanceEnvironment);
pub type fmi3LockPreemptionCallback = unsafe extern "C" fn();
pub type fmi3UnlockPreemptionCallback = unsafe extern "C" fn();

/// The importer's logger; `instanceEnvironment` is passed back unchanged. FMI 3 loggers take
/// the message without printf, but "#" is its escape character (FMI 3.0 §2.3.1: "#<vr>#" names
/// a variable, "##" is a "#"), so the "#" of importer text in a message is doubled.
struct CLogger {
    logger: Option<fmi3LogMessageCallback>,
    env: fmi3InstanceEnvironment,
}

impl LogSink for CLogger {
    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        let category = c_text(category);
        let message = c_text(&message.replace('#', "##"));
        // SAFETY: `logger` is the importer's fmi3LogMessageCallback, valid while the instance
        // lives (given at its instantiation), called with its own `instanceEnvironment`; both
        // strings are NUL-terminated CStrings that outlive the call.
        unsafe { logger(self.env, status as c_int, category.as_ptr(), message.as_ptr()) }
    }

    fn emit_prepared(&self, status: Status, message: &PreparedMessage) {
        let Some(logger) = self.logger else { return };
        // SAFETY: as in `emit`: the prepared strings are NUL-terminated CStrings of the
        // instance.
        unsafe {
            logger(
                self.env,
                status as c_int,
                message.c_category.as_ptr(),
                message.c_plain.as_ptr(),
            )
        }
    }
}

/// Scalar variables only: nValues must equal nValueReferences.
#[inline]
fn scalars(nvr: usize, n_values: usize) -> Result<()> {
    if nvr == n_values {
        return Ok(());
    }
    Err(not_scalars(nvr, n_values))
}

#[cold]
#[inline(never)]
fn not_scalars(nvr: usize, n_values: usize) -> Error {
    Error::new(format!(
        "nValues = {n_values}, but the {nvr} value references are scalars and take {nvr} values"
    ))
}

/// The arrays of a Get{Type}, value references and as many values (scalars only), after their
/// NULL checks.
///
/// # Safety
/// `vrs` points to `nvr` value references (for nvr > 0) and `values` to `n_values` writable
/// values (for n_values > 0): the importer's contract.
#[inline(always)]
unsafe fn get_arrays<'a, T: Copy>(
    vrs: *const u32,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> Result<(&'a [u32], &'a mut [T])> {
    need!(vrs, nvr, "valueReferences[]");
    need!(values, n_values, "values[]");
    scalars(nvr, n_values)?;
    // SAFETY: neither is NULL where its length is > 0 (checked above), and the lengths are
    // this function's contract.
    Ok(unsafe { (slice(vrs, nvr), slice_mut(values, n_values)) })
}

/// As [`get_arrays`], for a Set{Type}.
///
/// # Safety
/// As [`get_arrays`], `values` read only.
#[inline(always)]
unsafe fn set_arrays<'a, T>(
    vrs: *const u32,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> Result<(&'a [u32], &'a [T])> {
    need!(vrs, nvr, "valueReferences[]");
    need!(values, n_values, "values[]");
    scalars(nvr, n_values)?;
    // SAFETY: as in `get_arrays`.
    Ok(unsafe { (slice(vrs, nvr), slice(values, n_values)) })
}

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    Instance::guarded(
        instance!(instance),
        "fmi3SetDebugLogging",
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

/// Logs `message` through `logger` for an instance that is not created.
fn refuse_instantiation(
    logger: Option<fmi3LogMessageCallback>,
    env: fmi3InstanceEnvironment,
    message: &str,
) -> fmi3Instance {
    CLogger { logger, env }.emit(Status::Error, "logStatusError", message);
    ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let _ = (instanceName, instantiationToken, resourcePath, visible, loggingOn);
    catch_unwind(AssertUnwindSafe(|| {
        refuse_instantiation(
            logMessage,
            instanceEnvironment,
            "fmi3InstantiateModelExchange: this FMU supports Co-Simulation only (use fmi3InstantiateCoSimulation)",
        )
    }))
    .unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    clockUpdate: Option<fmi3ClockUpdateCallback>,
    lockPreemption: Option<fmi3LockPreemptionCallback>,
    unlockPreemption: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    catch_unwind(AssertUnwindSafe(|| {
        refuse_instantiation(
            logMessage,
            instanceEnvironment,
            "fmi3InstantiateScheduledExecution: this FMU supports Co-Simulation only (use fmi3InstantiateCoSimulation)",
        )
    }))
    .unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    // No intermediate update (providesIntermediateUpdate = false) and no early return
    // (mightReturnEarlyFromDoStep = false): the callback and the variables are never used.
    let _ = (
        visible,
        earlyReturnAllowed,
        requiredIntermediateVariables,
        nRequiredIntermediateVariables,
        intermediateUpdate,
    );
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `instanceName` is NULL or NUL-terminated (the importer's contract).
        let name = unsafe { lossy(instanceName) }.unwrap_or_default();
        let sink = CLogger {
            logger: logMessage,
            env: instanceEnvironment,
        };
        let inst = Instance::new(&name, Box::new(sink), loggingOn != 0);
        let fail = |msg: String| {
            inst.log_error(&format!("fmi3InstantiateCoSimulation: {msg}"));
            ptr::null_mut()
        };
        if instanceName.is_null() || name.is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        if eventModeUsed != 0 {
            return fail(
                "eventModeUsed = fmi3True, but this FMU has no event mode (hasEventMode = false)".into(),
            );
        }
        // SAFETY: `instantiationToken` is NULL or NUL-terminated (the importer's contract).
        if let Err(msg) = unsafe { check_guid(instantiationToken, "instantiationToken", "token") } {
            return fail(msg);
        }
        // SAFETY: `resourcePath` is NULL or NUL-terminated (the importer's contract).
        unsafe { inst.log_instantiated("fmi3InstantiateCoSimulation", resourcePath) };
        inst.into_handle()
    }));
    r.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: `instance` is NULL or a live instance, which the importer gives up with this
    // call (the importer's contract).
    unsafe { Instance::free(instance, "fmi3FreeInstance") }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    // The discretization is exact: a tolerance has nothing to control.
    let _ = (toleranceDefined, tolerance);
    Instance::guarded(
        instance!(instance),
        "fmi3EnterInitializationMode",
        mask::ENTER_INITIALIZATION_MODE,
        |i| i.enter_initialization_mode(startTime, (stopTimeDefined != 0).then_some(stopTime)),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    Instance::guarded(
        instance!(instance),
        "fmi3ExitInitializationMode",
        mask::EXIT_INITIALIZATION_MODE,
        |i| i.exit_initialization_mode(),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3Terminate", mask::TERMINATE, |i| {
        i.terminate()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3Reset", mask::RESET, |i| i.reset())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3GetFloat64", mask::GET, |i| {
        // SAFETY: `valueReferences` holds `nValueReferences` value references and `values`
        // `nValues` writable values (the importer's contract).
        let (vrs, out) = unsafe { get_arrays(valueReferences, nValueReferences, values, nValues) }?;
        i.get_float64(vrs, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3GetInt32", mask::GET, |i| {
        // SAFETY: `valueReferences` holds `nValueReferences` value references and `values`
        // `nValues` writable values (the importer's contract).
        let (vrs, out) = unsafe { get_arrays(valueReferences, nValueReferences, values, nValues) }?;
        i.get_integer(vrs, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3SetFloat64", mask::SET, |i| {
        // SAFETY: `valueReferences` holds `nValueReferences` value references and `values`
        // `nValues` values (the importer's contract).
        let (vrs, values) = unsafe { set_arrays(valueReferences, nValueReferences, values, nValues) }?;
        i.set_float64(vrs, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3SetInt32", mask::SET, |i| {
        // SAFETY: `valueReferences` holds `nValueReferences` value references and `values`
        // `nValues` values (the importer's contract).
        let (vrs, values) = unsafe { set_arrays(valueReferences, nValueReferences, values, nValues) }?;
        i.set_integer(vrs, values)
    })
}

fn no_variables_of_type(ty: &str, vrs: &[u32]) -> Result<()> {
    match vrs.first() {
        None => Ok(()),
        Some(vr) => Err(Error::new(format!(
            "unknown value reference {vr}: this FMU has no {ty} variables"
        ))),
    }
}

/// Get and set of the types this FMU has no variables of (the table has Float64, Int32 and
/// Boolean variables only): an empty call succeeds, any value reference is unknown.
macro_rules! no_variables {
    ($get:ident, $set:ident, $t:ty, $name:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            let _ = values;
            Instance::guarded(instance!(instance), stringify!($get), mask::GET, |_| {
                need!(valueReferences, nValueReferences, "valueReferences[]");
                scalars(nValueReferences, nValues)?;
                // SAFETY: `valueReferences` holds `nValueReferences` value references (the
                // importer's contract), not NULL when nValueReferences > 0 (checked above).
                no_variables_of_type($name, unsafe { slice(valueReferences, nValueReferences) })
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            let _ = values;
            Instance::guarded(instance!(instance), stringify!($set), mask::SET, |_| {
                need!(valueReferences, nValueReferences, "valueReferences[]");
                scalars(nValueReferences, nValues)?;
                // SAFETY: `valueReferences` holds `nValueReferences` value references (the
                // importer's contract), not NULL when nValueReferences > 0 (checked above).
                no_variables_of_type($name, unsafe { slice(valueReferences, nValueReferences) })
            })
        }
    };
}

no_variables!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
no_variables!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
no_variables!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
no_variables!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
no_variables!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
no_variables!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
no_variables!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");
no_variables!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64");

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3GetBoolean", mask::GET, |i| {
        // SAFETY: `valueReferences` holds `nValueReferences` value references and `values`
        // `nValues` writable values (the importer's contract).
        let (vrs, out) = unsafe { get_arrays(valueReferences, nValueReferences, values, nValues) }?;
        for (r, out) in vrs.iter().zip(out) {
            *out = i.get_boolean(*r)? as fmi3Boolean;
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3SetBoolean", mask::SET, |i| {
        // SAFETY: `valueReferences` holds `nValueReferences` value references and `values`
        // `nValues` values (the importer's contract).
        let (vrs, values) = unsafe { set_arrays(valueReferences, nValueReferences, values, nValues) }?;
        // fmi3False is 0 (C's false); any other value is true.
        for (r, x) in vrs.iter().zip(values) {
            i.set_boolean(*r, *x != 0)?;
        }
        Ok(())
    })
}
no_variables!(fmi3GetString, fmi3SetString, fmi3String, "String");

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueSizes, values);
    Instance::guarded(instance!(instance), "fmi3GetBinary", mask::GET, |_| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        scalars(nValueReferences, nValues)?;
        // SAFETY: `valueReferences` holds `nValueReferences` value references (the importer's
        // contract), not NULL when nValueReferences > 0 (checked above).
        no_variables_of_type("Binary", unsafe { slice(valueReferences, nValueReferences) })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueSizes, values);
    Instance::guarded(instance!(instance), "fmi3SetBinary", mask::SET, |_| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        scalars(nValueReferences, nValues)?;
        // SAFETY: `valueReferences` holds `nValueReferences` value references (the importer's
        // contract), not NULL when nValueReferences > 0 (checked above).
        no_variables_of_type("Binary", unsafe { slice(valueReferences, nValueReferences) })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3GetFMUState", mask::FMU_STATE, |i| {
        // SAFETY: `FMUState` is NULL or points to the importer's fmi3FMUState (the importer's
        // contract).
        unsafe { fmu_states::get(i, FMUState) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3SetFMUState", mask::FMU_STATE, |i| {
        fmu_states::set(i, FMUState)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    Instance::guarded(instance!(instance), "fmi3FreeFMUState", mask::FMU_STATE, |i| {
        // SAFETY: `FMUState` is NULL or points to the importer's fmi3FMUState (the importer's
        // contract).
        unsafe { fmu_states::free(i, FMUState) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    Instance::guarded(
        instance!(instance),
        "fmi3SerializedFMUStateSize",
        mask::FMU_STATE,
        |i| {
            // SAFETY: `size` is NULL or writable (the importer's contract).
            unsafe { fmu_states::serialized_size(i, FMUState, size) }
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    Instance::guarded(
        instance!(instance),
        "fmi3SerializeFMUState",
        mask::FMU_STATE,
        |i| {
            // SAFETY: `serializedState` is NULL or points to `size` writable bytes (the importer's
            // contract).
            unsafe { fmu_states::serialize(i, FMUState, serializedState, size) }
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    Instance::guarded(
        instance!(instance),
        "fmi3DeserializeFMUState",
        mask::FMU_STATE,
        |i| {
            // SAFETY: `serializedState` is NULL or points to `size` bytes, `FMUState` is NULL or
            // points to the importer's fmi3FMUState (the importer's contract).
            unsafe { fmu_states::deserialize(i, serializedState, size, FMUState) }
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueReferences, orders, values, nValues);
    Instance::guarded(
        instance!(instance),
        "fmi3GetOutputDerivatives",
        mask::GET_OUTPUT_DERIVATIVES,
        |_| {
            if nValueReferences == 0 {
                return Ok(());
            }
            Err(Error::new("not supported (maxOutputDerivativeOrder = 0)"))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    Instance::guarded_status(instance!(instance), "fmi3DoStep", mask::DO_STEP, |i| {
        need!(eventHandlingNeeded, 1, "eventHandlingNeeded");
        need!(terminateSimulation, 1, "terminateSimulation");
        need!(earlyReturn, 1, "earlyReturn");
        need!(lastSuccessfulTime, 1, "lastSuccessfulTime");
        let r = i.do_step(currentCommunicationPoint, communicationStepSize);
        // Defined also on error: no event, no early return, the time reached.
        // SAFETY: none of the four is NULL (checked above), so each is writable (the
        // importer's contract).
        unsafe {
            *eventHandlingNeeded = 0;
            *terminateSimulation = 0;
            *earlyReturn = 0;
            *lastSuccessfulTime = i.time();
        }
        r.map(|s| s as fmi3Status)
    })
}

// ---- What this FMU does not have: refused after the state check, with the reason ----------

/// Exports each `fn` (its arguments after `instance`) as a function that checks the state
/// against `allowed`, then returns fmi3Error with "`<function>`: `why`".
macro_rules! refused {
    ($allowed:expr, $why:expr; $( fn $name:ident($($arg:ident: $ty:ty),* $(,)?); )+) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
                let _ = ($($arg,)*);
                Instance::guarded(instance!(instance), stringify!($name), $allowed, |_| Err(Error::new($why)))
            }
        )+
    };
}

const NO_EVENT_MODE: &str = "this FMU has no event mode (hasEventMode = false)";
const NO_STRUCTURAL_PARAMETERS: &str = "this FMU has no structural parameters";
const NO_CLOCKS: &str = "this FMU has no clocks";
const CS_ONLY: &str = "a Model Exchange function; this FMU supports Co-Simulation only";
const NO_DEPENDENCIES: &str = "not supported: the dependencies are in modelDescription.xml (ModelStructure)";

refused! { mask::ENTER_EVENT_MODE, NO_EVENT_MODE;
    fn fmi3EnterEventMode();
}
// Only from Event Mode, which this FMU never enters: fmi3ExitInitializationMode goes to Step
// Mode directly.
refused! { mask::ENTER_STEP_MODE, NO_EVENT_MODE;
    fn fmi3EnterStepMode();
}
refused! { mask::DISCRETE_STATES, "this FMU has no event mode (providesEvaluateDiscreteStates = false)";
    fn fmi3EvaluateDiscreteStates();
}
refused! { mask::DISCRETE_STATES, NO_EVENT_MODE;
    fn fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    );
}

refused! { mask::ENTER_CONFIGURATION_MODE, NO_STRUCTURAL_PARAMETERS;
    fn fmi3EnterConfigurationMode();
}
refused! { mask::EXIT_CONFIGURATION_MODE, NO_STRUCTURAL_PARAMETERS;
    fn fmi3ExitConfigurationMode();
}

refused! { mask::CLOCKS, NO_CLOCKS;
    fn fmi3GetClock(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Clock,
    );
    fn fmi3SetClock(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Clock,
    );
    fn fmi3GetIntervalDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        intervals: *mut fmi3Float64,
        qualifiers: *mut fmi3IntervalQualifier,
    );
    fn fmi3GetIntervalFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
        qualifiers: *mut fmi3IntervalQualifier,
    );
    fn fmi3GetShiftDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        shifts: *mut fmi3Float64,
    );
    fn fmi3GetShiftFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
    );
    fn fmi3SetIntervalDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        intervals: *const fmi3Float64,
    );
    fn fmi3SetIntervalFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64,
    );
    fn fmi3SetShiftDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        shifts: *const fmi3Float64,
    );
    fn fmi3SetShiftFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64,
    );
}

refused! { mask::VARIABLE_DEPENDENCIES, NO_DEPENDENCIES;
    fn fmi3GetNumberOfVariableDependencies(valueReference: fmi3ValueReference, nDependencies: *mut usize);
    fn fmi3GetVariableDependencies(
        dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut usize,
        independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut usize,
        dependencyKinds: *mut fmi3DependencyKind,
        nDependencies: usize,
    );
}

refused! { mask::DIRECTIONAL_DERIVATIVE, "not supported (providesDirectionalDerivatives = false)";
    fn fmi3GetDirectionalDerivative(
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    );
}
refused! { mask::DIRECTIONAL_DERIVATIVE, "not supported (providesAdjointDerivatives = false)";
    fn fmi3GetAdjointDerivative(
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    );
}

// Model Exchange only: refused in every state (the instance is a Co-Simulation one).
refused! { mask::ANY, CS_ONLY;
    fn fmi3EnterContinuousTimeMode();
    fn fmi3CompletedIntegratorStep(
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
    );
    fn fmi3SetTime(time: fmi3Float64);
    fn fmi3SetContinuousStates(continuousStates: *const fmi3Float64, nContinuousStates: usize);
    fn fmi3GetContinuousStateDerivatives(values: *mut fmi3Float64, n: usize);
    fn fmi3GetEventIndicators(values: *mut fmi3Float64, n: usize);
    fn fmi3GetContinuousStates(values: *mut fmi3Float64, n: usize);
    fn fmi3GetNominalsOfContinuousStates(values: *mut fmi3Float64, n: usize);
    fn fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize);
    fn fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize);
}

refused! { mask::ANY, "a Scheduled Execution function; this FMU supports Co-Simulation only";
    fn fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: fmi3Float64);
}
