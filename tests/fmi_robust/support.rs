//! Driving the exported C ABI from Rust: instances with a recording logger, value references by
//! name, and direct access to the instance behind an `fmi2Component` (to force states the API
//! never enters and to arm the panic hook).
#![allow(dead_code)]

use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::fmi2::instance::Instance;
use kingpin::fmi::fmi2::state_machine::State;
use kingpin::fmi::model_description::guid;
use kingpin::fmi::variables;
use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr;

pub const OK: fmi2Status = 0;
pub const WARNING: fmi2Status = 1;
pub const DISCARD: fmi2Status = 2;
pub const ERROR: fmi2Status = 3;
pub const FATAL: fmi2Status = 4;

/// One logger call.
#[derive(Debug, Clone)]
pub struct Entry {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    pub message: String,
}

/// Everything the FMU logged, in order; `componentEnvironment` points here.
#[derive(Default)]
pub struct Log {
    pub entries: RefCell<Vec<Entry>>,
}

impl Log {
    pub fn take(&self) -> Vec<Entry> {
        std::mem::take(&mut *self.entries.borrow_mut())
    }
    pub fn errors(&self) -> Vec<String> {
        self.entries
            .borrow()
            .iter()
            .filter(|e| e.status == ERROR)
            .map(|e| e.message.clone())
            .collect()
    }
    pub fn last_error(&self) -> String {
        self.errors().pop().unwrap_or_default()
    }
}

unsafe fn text(p: *const c_char) -> String {
    assert!(!p.is_null(), "the FMU passed a NULL string to the logger");
    CStr::from_ptr(p).to_string_lossy().into_owned()
}

/// The logger. Declared without the trailing `...`: the FMU passes pre-formatted text and no
/// variadic arguments, and on x86-64 System V (as for fmpy's ctypes callback) the fixed
/// arguments of a variadic call are passed exactly like those of a non-variadic one.
unsafe extern "C" fn record(
    env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    assert!(!env.is_null(), "componentEnvironment was not passed back");
    let log = &*(env as *const Log);
    log.entries.borrow_mut().push(Entry {
        instance: text(name),
        status,
        category: text(category),
        message: text(message),
    });
}

pub fn logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see `record`.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record as Fixed) }
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

pub fn guid_c() -> CString {
    CString::new(guid()).unwrap()
}

/// Value reference of a variable by name.
pub fn vr(name: &str) -> u32 {
    variables::table()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// An instance created through fmi2Instantiate, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub cb: Box<fmi2CallbackFunctions>,
    pub name: CString,
}

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        Fmu::with_logging(name, false)
    }

    pub fn with_logging(name: &str, logging_on: bool) -> Fmu {
        let log = Box::<Log>::default();
        let cb = Box::new(callbacks(&log));
        let name = CString::new(name).unwrap();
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
        assert!(!c.is_null(), "fmi2Instantiate failed: {:?}", log.take());
        Fmu { c, log, cb, name }
    }

    /// The instance behind the handle (tests only: the C API never exposes it). `&self` gives
    /// `&mut` on purpose: the handle is a C pointer, and the tests use it as a master would.
    #[allow(clippy::mut_from_ref)]
    pub fn inst(&self) -> &mut Instance {
        unsafe { &mut *(self.c as *mut Instance) }
    }

    pub fn state(&self) -> State {
        self.inst().state()
    }

    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_ints(&self, names: &[&str], values: &[i32]) -> fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        unsafe { fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_reals(&self, names: &[&str]) -> Result<Vec<f64>, String> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![f64::NAN; vrs.len()];
        match unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) } {
            OK => Ok(out),
            s => Err(format!("fmi2GetReal returned {s}: {}", self.log.last_error())),
        }
    }

    pub fn setup_and_enter(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
        }
    }

    pub fn exit_init(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// Instantiated -> StepComplete with road_source `source` and speed `v`.
    pub fn initialize(&self, source: i32, v: f64) {
        self.setup_and_enter();
        assert_eq!(self.set_ints(&["road_source"], &[source]), OK);
        assert_eq!(self.set_reals(&["v"], &[v]), OK);
        assert_eq!(self.exit_init(), OK, "{:?}", self.log.errors());
        assert_eq!(self.state(), State::StepComplete);
    }

    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            OK
        );
        t
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        if !self.c.is_null() {
            unsafe { fmi2FreeInstance(self.c) };
            self.c = ptr::null_mut();
        }
    }
}

/// Every Real output, every calculated parameter, by name (in table order; the Boolean
/// contact_i are read with fmi2GetBoolean).
pub fn output_names() -> Vec<&'static str> {
    use kingpin::fmi::variables::{Causality, VarType};
    variables::table()
        .iter()
        .filter(|v| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
        .filter(|v| v.ty == VarType::Real)
        .map(|v| &*v.name)
        .collect()
}

/// A deterministic two-tone road drive: `n` steps of `h` from step `n0`, returning the bits of
/// every output after each step. Used wherever two runs must agree bit for bit.
pub fn drive(fmu: &Fmu, source: i32, n0: usize, n: usize, h: f64) -> Vec<u64> {
    let inputs: Vec<&str> = if source == 1 {
        vec!["zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6"]
    } else {
        vec!["zeta_1"]
    };
    let in_vrs: Vec<u32> = inputs.iter().map(|n| vr(n)).collect();
    let outs = output_names();
    let order = vec![1; in_vrs.len()];
    let mut bits = Vec::with_capacity(n * outs.len());
    for i in n0..n0 + n {
        let t = i as f64 * h;
        let z: Vec<f64> = (0..in_vrs.len())
            .map(|k| 0.01 * (7.0 * t + k as f64).sin() + 0.004 * (61.0 * t).sin())
            .collect();
        let dz: Vec<f64> = (0..in_vrs.len())
            .map(|k| 0.07 * (7.0 * t + k as f64).cos() + 0.244 * (61.0 * t).cos())
            .collect();
        unsafe {
            assert_eq!(fmi2SetReal(fmu.c, in_vrs.as_ptr(), in_vrs.len(), z.as_ptr()), OK);
            assert_eq!(
                fmi2SetRealInputDerivatives(
                    fmu.c,
                    in_vrs.as_ptr(),
                    in_vrs.len(),
                    order.as_ptr(),
                    dz.as_ptr()
                ),
                OK
            );
        }
        assert_eq!(fmu.do_step(t, h), OK, "{:?}", fmu.log.errors());
        let y = fmu.get_reals(&outs).unwrap();
        assert!(
            y.iter().all(|x| x.is_finite()),
            "non-finite output at step {i}: {y:?}"
        );
        bits.extend(y.iter().map(|x| x.to_bits()));
    }
    bits
}

/// fmi2GetFMUstate that must succeed and hand out a state.
pub fn get_state(fmu: &Fmu) -> fmi2FMUstate {
    let mut st: fmi2FMUstate = ptr::null_mut();
    assert_eq!(
        unsafe { fmi2GetFMUstate(fmu.c, &mut st) },
        OK,
        "{:?}",
        fmu.log.errors()
    );
    assert!(!st.is_null());
    st
}
