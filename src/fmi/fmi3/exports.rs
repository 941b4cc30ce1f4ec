//! The FMI 3.0 C ABI: every function of `fmi3Functions.h`, `#[no_mangle] extern "C"`, in the
//! same binary as FMI 2's (the names do not clash). Only the ABI lives here: pointers, panic
//! guard, state check, names; everything else is the version-neutral slave behind
//! [`Instance`].
//!
//! Co-Simulation without event mode is implemented. The functions of Model Exchange, Scheduled
//! Execution, event mode, clocks and configuration mode exist so that an importer that
//! resolves every symbol loads the binary; they log an error naming the reason and return
//! fmi3Error. As the standard says (§2.3.1), every fmi3Error moves the instance to Terminated,
//! from where fmi3Reset or fmi3SetFMUState continue.
#![allow(
    non_snake_case,
    non_camel_case_types,
    non_upper_case_globals,
    clippy::missing_safety_doc,
    clippy::too_many_arguments
)]

use super::instance::Instance;
use super::state_machine::{mask, State};
use crate::fmi::fmu_state;
use crate::fmi::model_description::guid;
use crate::fmi::slave::{Error, LogSink, PreparedMessage, Result, Snapshot, Status};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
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

fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs removed")
}

impl LogSink for CLogger {
    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        let category = c_text(category);
        let message = c_text(&message.replace('#', "##"));
        // SAFETY: the importer promised a valid logger for the instance's lifetime; the
        // strings are NUL-terminated and outlive the call.
        unsafe { logger(self.env, status as c_int, category.as_ptr(), message.as_ptr()) }
    }

    fn emit_prepared(&self, status: Status, message: &PreparedMessage) {
        let Some(logger) = self.logger else { return };
        // SAFETY: as in `emit`.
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

unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

/// A slice from a C array, empty when n == 0 (the pointer may then be NULL).
unsafe fn slice<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if n == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(p, n)
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 {
        &mut []
    } else {
        std::slice::from_raw_parts_mut(p, n)
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> &str {
    p.downcast_ref::<&str>()
        .copied()
        .or_else(|| p.downcast_ref::<String>().map(|s| s.as_str()))
        .unwrap_or("(no message)")
}

/// Runs `f` on the instance behind `c` after the state check, inside a panic guard. Any error
/// (also an illegal call) is logged with the function name and moves the instance to
/// Terminated (FMI 3.0 §2.3.1).
#[inline(always)]
unsafe fn guarded(
    c: fmi3Instance,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> Result<fmi3Status>,
) -> fmi3Status {
    if c.is_null() {
        return fmi3Error;
    }
    let inst = &mut *(c as *mut Instance);
    let r = catch_unwind(AssertUnwindSafe(|| {
        if inst.panic_in.is_some() && inst.panic_in == Some(func) {
            panic!("injected panic in {func}");
        }
        if inst.log_calls() {
            log_call(inst, func);
        }
        inst.check_state(allowed)?;
        f(inst)
    }));
    match r {
        Ok(Ok(status)) => status,
        Ok(Err(e)) => report_error(inst, func, e),
        Err(p) => report_panic(inst, func, p),
    }
}

#[cold]
#[inline(never)]
fn log_call(inst: &Instance, func: &str) {
    inst.log(Status::Ok, "logCalls", func);
}

#[cold]
#[inline(never)]
fn report_error(inst: &mut Instance, func: &str, e: Error) -> fmi3Status {
    inst.set_state(State::Terminated);
    inst.log_error(&e.render(func));
    fmi3Error
}

#[cold]
#[inline(never)]
fn report_panic(inst: &mut Instance, func: &str, p: Box<dyn std::any::Any + Send>) -> fmi3Status {
    let msg = format!(
        "{func}: internal error (panic: {}); the instance is Terminated (fmi3Reset or fmi3SetFMUState to continue)",
        panic_text(p.as_ref())
    );
    let _ = catch_unwind(AssertUnwindSafe(|| {
        inst.set_state(State::Terminated);
        inst.log_error(&msg);
    }));
    fmi3Error
}

unsafe fn guarded_ok(
    c: fmi3Instance,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> Result<()>,
) -> fmi3Status {
    guarded(c, func, allowed, |i| f(i).map(|()| fmi3OK))
}

/// Returns the error from the enclosing closure when a pointer is NULL but needed.
macro_rules! need {
    ($p:expr, $n:expr, $what:literal) => {
        if $n > 0 && $p.is_null() {
            return Err(null_pointer(concat!($what, " is NULL")));
        }
    };
}

#[cold]
#[inline(never)]
fn null_pointer(message: &'static str) -> Error {
    Error::new(message)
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
    guarded_ok(instance, "fmi3SetDebugLogging", mask::SET_DEBUG_LOGGING, |i| {
        need!(categories, nCategories, "categories");
        let cats: Vec<Option<&str>> = slice(categories, nCategories).iter().map(|&p| cstr(p)).collect();
        i.set_debug_logging(loggingOn != 0, &cats)
    })
}

/// Logs `message` through `logger` for an instance that is not created.
unsafe fn refuse_instantiation(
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
        let name = if instanceName.is_null() {
            String::new()
        } else {
            CStr::from_ptr(instanceName).to_string_lossy().into_owned()
        };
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
        match cstr(instantiationToken) {
            Some(g) if g == guid() => {}
            g => {
                return fail(format!(
                    "instantiationToken = {:?} does not match the token {} of this binary (modelDescription.xml and binary from different builds?)",
                    g.unwrap_or("NULL"),
                    guid()
                ))
            }
        }
        if inst.log_calls() {
            let loc = if resourcePath.is_null() {
                "NULL".into()
            } else {
                CStr::from_ptr(resourcePath).to_string_lossy()
            };
            inst.log(
                Status::Ok,
                "logCalls",
                &format!("fmi3InstantiateCoSimulation: {name}, resources at {loc}"),
            );
        }
        Box::into_raw(Box::new(inst)) as fmi3Instance
    }));
    r.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    if instance.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let inst = Box::from_raw(instance as *mut Instance);
        if inst.panic_in == Some("fmi3FreeInstance") {
            panic!("injected panic in fmi3FreeInstance"); // unwinding drops `inst`
        }
        drop(inst)
    }));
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
    guarded_ok(
        instance,
        "fmi3EnterInitializationMode",
        mask::ENTER_INITIALIZATION_MODE,
        |i| i.enter_initialization_mode(startTime, (stopTimeDefined != 0).then_some(stopTime)),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    guarded_ok(
        instance,
        "fmi3ExitInitializationMode",
        mask::EXIT_INITIALIZATION_MODE,
        |i| i.exit_initialization_mode(),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    guarded_ok(instance, "fmi3EnterEventMode", mask::ENTER_EVENT_MODE, |_| {
        Err(Error::new("this FMU has no event mode (hasEventMode = false)"))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    guarded_ok(instance, "fmi3Terminate", mask::TERMINATE, |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    guarded_ok(instance, "fmi3Reset", mask::RESET, |i| i.reset())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    guarded_ok(instance, "fmi3GetFloat64", mask::GET, |i| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        need!(values, nValues, "values[]");
        scalars(nValueReferences, nValues)?;
        i.get_float64(
            slice(valueReferences, nValueReferences),
            slice_mut(values, nValues),
        )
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
    guarded_ok(instance, "fmi3GetInt32", mask::GET, |i| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        need!(values, nValues, "values[]");
        scalars(nValueReferences, nValues)?;
        i.get_int32(
            slice(valueReferences, nValueReferences),
            slice_mut(values, nValues),
        )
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
    guarded_ok(instance, "fmi3SetFloat64", mask::SET, |i| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        need!(values, nValues, "values[]");
        scalars(nValueReferences, nValues)?;
        i.set_float64(slice(valueReferences, nValueReferences), slice(values, nValues))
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
    guarded_ok(instance, "fmi3SetInt32", mask::SET, |i| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        need!(values, nValues, "values[]");
        scalars(nValueReferences, nValues)?;
        i.set_int32(slice(valueReferences, nValueReferences), slice(values, nValues))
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
            guarded_ok(instance, stringify!($get), mask::GET, |_| {
                need!(valueReferences, nValueReferences, "valueReferences[]");
                scalars(nValueReferences, nValues)?;
                no_variables_of_type($name, slice(valueReferences, nValueReferences))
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
            guarded_ok(instance, stringify!($set), mask::SET, |_| {
                need!(valueReferences, nValueReferences, "valueReferences[]");
                scalars(nValueReferences, nValues)?;
                no_variables_of_type($name, slice(valueReferences, nValueReferences))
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
    guarded_ok(instance, "fmi3GetBoolean", mask::GET, |i| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        need!(values, nValues, "values[]");
        scalars(nValueReferences, nValues)?;
        let vrs = slice(valueReferences, nValueReferences);
        for (r, out) in vrs.iter().zip(slice_mut(values, nValues)) {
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
    guarded_ok(instance, "fmi3SetBoolean", mask::SET, |i| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        need!(values, nValues, "values[]");
        scalars(nValueReferences, nValues)?;
        let vrs = slice(valueReferences, nValueReferences);
        // fmi3False is 0 (C's false); any other value is true.
        for (r, x) in vrs.iter().zip(slice(values, nValues)) {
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
    guarded_ok(instance, "fmi3GetBinary", mask::GET, |_| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        scalars(nValueReferences, nValues)?;
        no_variables_of_type("Binary", slice(valueReferences, nValueReferences))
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
    guarded_ok(instance, "fmi3SetBinary", mask::SET, |_| {
        need!(valueReferences, nValueReferences, "valueReferences[]");
        scalars(nValueReferences, nValues)?;
        no_variables_of_type("Binary", slice(valueReferences, nValueReferences))
    })
}

/// A function for something this FMU does not have: fmi3Error with the reason, after the
/// state check of the standard.
unsafe fn not_supported(
    instance: fmi3Instance,
    func: &'static str,
    allowed: u32,
    why: &'static str,
) -> fmi3Status {
    guarded_ok(instance, func, allowed, |_| Err(Error::new(why)))
}

const NO_CLOCKS: &str = "this FMU has no clocks";
const CS_ONLY: &str = "a Model Exchange function; this FMU supports Co-Simulation only";

#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, values);
    not_supported(instance, "fmi3GetClock", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, values);
    not_supported(instance, "fmi3SetClock", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    let _ = (valueReference, nDependencies);
    not_supported(
        instance,
        "fmi3GetNumberOfVariableDependencies",
        mask::VARIABLE_DEPENDENCIES,
        "not supported: the dependencies are in modelDescription.xml (ModelStructure)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    let _ = (
        dependent,
        elementIndicesOfDependent,
        independents,
        elementIndicesOfIndependents,
        dependencyKinds,
        nDependencies,
    );
    not_supported(
        instance,
        "fmi3GetVariableDependencies",
        mask::VARIABLE_DEPENDENCIES,
        "not supported: the dependencies are in modelDescription.xml (ModelStructure)",
    )
}

/// Index in `i.fmu_states` of the state behind `s`; the pointer is compared, never
/// dereferenced.
fn own_state(i: &Instance, s: fmi3FMUState) -> Result<usize> {
    if s.is_null() {
        return Err(Error::new("FMUState is NULL"));
    }
    i.fmu_states
        .iter()
        .position(|b| ptr::eq(&**b, s as *const Snapshot))
        .ok_or_else(|| {
            Error::new(format!(
                "FMUState {s:p} was not handed out by this instance (already freed, from another instance, or not an FMU state)"
            ))
        })
}

fn keep_state(i: &mut Instance, snapshot: Snapshot) -> fmi3FMUState {
    let b = Box::new(snapshot);
    let handle = &*b as *const Snapshot as fmi3FMUState;
    i.fmu_states.push(b);
    handle
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    guarded_ok(instance, "fmi3GetFMUState", mask::FMU_STATE, |i| {
        need!(FMUState, 1, "FMUState");
        if (*FMUState).is_null() {
            let snapshot = i.snapshot(None).expect("a new snapshot");
            *FMUState = keep_state(i, snapshot);
        } else {
            // An earlier state is overwritten in place (no allocation).
            let k = own_state(i, *FMUState)?;
            let mut b = i.fmu_states.swap_remove(k);
            i.snapshot(Some(&mut b));
            i.fmu_states.push(b);
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    guarded_ok(instance, "fmi3SetFMUState", mask::FMU_STATE, |i| {
        let k = own_state(i, FMUState)?;
        let b = i.fmu_states.swap_remove(k);
        let r = i.restore(&b);
        i.fmu_states.push(b);
        r
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    guarded_ok(instance, "fmi3FreeFMUState", mask::FMU_STATE, |i| {
        if FMUState.is_null() || (*FMUState).is_null() {
            return Ok(());
        }
        let k = own_state(i, *FMUState)?;
        drop(i.fmu_states.swap_remove(k));
        *FMUState = ptr::null_mut();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    guarded_ok(instance, "fmi3SerializedFMUStateSize", mask::FMU_STATE, |i| {
        need!(size, 1, "size");
        let k = own_state(i, FMUState)?;
        *size = fmu_state::serialize(&i.fmu_states[k]).len();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    guarded_ok(instance, "fmi3SerializeFMUState", mask::FMU_STATE, |i| {
        let k = own_state(i, FMUState)?;
        let bytes = fmu_state::serialize(&i.fmu_states[k]);
        need!(serializedState, 1, "serializedState");
        if size != bytes.len() {
            return Err(Error::new(format!(
                "size = {size}, but the state needs {} bytes (fmi3SerializedFMUStateSize)",
                bytes.len()
            )));
        }
        ptr::copy_nonoverlapping(bytes.as_ptr(), serializedState, size);
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    guarded_ok(instance, "fmi3DeserializeFMUState", mask::FMU_STATE, |i| {
        need!(FMUState, 1, "FMUState");
        need!(serializedState, 1, "serializedState");
        let reuse = if (*FMUState).is_null() {
            None
        } else {
            Some(own_state(i, *FMUState)?)
        };
        let snapshot = fmu_state::deserialize(slice(serializedState, size), |b| State::from_bit(b).is_some())
            .map_err(Error::new)?;
        match reuse {
            None => *FMUState = keep_state(i, snapshot),
            Some(k) => *i.fmu_states[k] = snapshot,
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let _ = (
        unknowns,
        nUnknowns,
        knowns,
        nKnowns,
        seed,
        nSeed,
        sensitivity,
        nSensitivity,
    );
    not_supported(
        instance,
        "fmi3GetDirectionalDerivative",
        mask::DIRECTIONAL_DERIVATIVE,
        "not supported (providesDirectionalDerivatives = false)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let _ = (
        unknowns,
        nUnknowns,
        knowns,
        nKnowns,
        seed,
        nSeed,
        sensitivity,
        nSensitivity,
    );
    not_supported(
        instance,
        "fmi3GetAdjointDerivative",
        mask::DIRECTIONAL_DERIVATIVE,
        "not supported (providesAdjointDerivatives = false)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    not_supported(
        instance,
        "fmi3EnterConfigurationMode",
        mask::ENTER_CONFIGURATION_MODE,
        "this FMU has no structural parameters",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    not_supported(
        instance,
        "fmi3ExitConfigurationMode",
        mask::EXIT_CONFIGURATION_MODE,
        "this FMU has no structural parameters",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, intervals, qualifiers);
    not_supported(instance, "fmi3GetIntervalDecimal", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (
        valueReferences,
        nValueReferences,
        counters,
        resolutions,
        qualifiers,
    );
    not_supported(instance, "fmi3GetIntervalFraction", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, shifts);
    not_supported(instance, "fmi3GetShiftDecimal", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    not_supported(instance, "fmi3GetShiftFraction", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, intervals);
    not_supported(instance, "fmi3SetIntervalDecimal", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    not_supported(instance, "fmi3SetIntervalFraction", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, shifts);
    not_supported(instance, "fmi3SetShiftDecimal", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    not_supported(instance, "fmi3SetShiftFraction", mask::CLOCKS, NO_CLOCKS)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    not_supported(
        instance,
        "fmi3EvaluateDiscreteStates",
        mask::DISCRETE_STATES,
        "this FMU has no event mode (providesEvaluateDiscreteStates = false)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = (
        discreteStatesNeedUpdate,
        terminateSimulation,
        nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged,
        nextEventTimeDefined,
        nextEventTime,
    );
    not_supported(
        instance,
        "fmi3UpdateDiscreteStates",
        mask::DISCRETE_STATES,
        "this FMU has no event mode (hasEventMode = false)",
    )
}

// Model Exchange only: refused in every state (the instance is a Co-Simulation one).

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    not_supported(instance, "fmi3EnterContinuousTimeMode", mask::ANY, CS_ONLY)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let _ = (
        noSetFMUStatePriorToCurrentPoint,
        enterEventMode,
        terminateSimulation,
    );
    not_supported(instance, "fmi3CompletedIntegratorStep", mask::ANY, CS_ONLY)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    let _ = time;
    not_supported(instance, "fmi3SetTime", mask::ANY, CS_ONLY)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let _ = (continuousStates, nContinuousStates);
    not_supported(instance, "fmi3SetContinuousStates", mask::ANY, CS_ONLY)
}

macro_rules! me_array_function {
    ($name:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            values: *mut fmi3Float64,
            n: usize,
        ) -> fmi3Status {
            let _ = (values, n);
            not_supported(instance, stringify!($name), mask::ANY, CS_ONLY)
        }
    };
}

me_array_function!(fmi3GetContinuousStateDerivatives);
me_array_function!(fmi3GetEventIndicators);
me_array_function!(fmi3GetContinuousStates);
me_array_function!(fmi3GetNominalsOfContinuousStates);

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    let _ = nEventIndicators;
    not_supported(instance, "fmi3GetNumberOfEventIndicators", mask::ANY, CS_ONLY)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    let _ = nContinuousStates;
    not_supported(instance, "fmi3GetNumberOfContinuousStates", mask::ANY, CS_ONLY)
}

// Co-Simulation.

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    // Only from Event Mode, which this FMU never enters: fmi3ExitInitializationMode goes to
    // Step Mode directly.
    not_supported(
        instance,
        "fmi3EnterStepMode",
        mask::ENTER_STEP_MODE,
        "this FMU has no event mode (hasEventMode = false)",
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
    guarded_ok(
        instance,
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
    guarded(instance, "fmi3DoStep", mask::DO_STEP, |i| {
        need!(eventHandlingNeeded, 1, "eventHandlingNeeded");
        need!(terminateSimulation, 1, "terminateSimulation");
        need!(earlyReturn, 1, "earlyReturn");
        need!(lastSuccessfulTime, 1, "lastSuccessfulTime");
        let r = i.do_step(currentCommunicationPoint, communicationStepSize);
        // Defined also on error: no event, no early return, the time reached.
        *eventHandlingNeeded = 0;
        *terminateSimulation = 0;
        *earlyReturn = 0;
        *lastSuccessfulTime = i.time();
        r.map(|s| s as fmi3Status)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    let _ = (clockReference, activationTime);
    not_supported(
        instance,
        "fmi3ActivateModelPartition",
        mask::ANY,
        "a Scheduled Execution function; this FMU supports Co-Simulation only",
    )
}
