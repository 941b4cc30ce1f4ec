//! Driving the exported FMI 3.0 C ABI from Rust: instances with a recording logger, value
//! references by name, and the instance behind an `fmi3Instance` (to arm the panic hook).
#![allow(dead_code)]

use kingpin::fmi::fmi2::exports as f2;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::instance::Instance;
use kingpin::fmi::model_description::guid;
use kingpin::fmi::variables;
use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr;

pub const OK: fmi3Status = 0;
pub const WARNING: fmi3Status = 1;
pub const DISCARD: fmi3Status = 2;
pub const ERROR: fmi3Status = 3;

#[derive(Debug, Clone)]
pub struct Entry {
    pub status: c_int,
    pub category: String,
    pub message: String,
}

/// Everything the FMU logged, in order; `instanceEnvironment` points here.
#[derive(Default)]
pub struct Log {
    pub entries: RefCell<Vec<Entry>>,
}

impl Log {
    pub fn take(&self) -> Vec<Entry> {
        std::mem::take(&mut *self.entries.borrow_mut())
    }
    pub fn last_error(&self) -> String {
        self.entries
            .borrow()
            .iter()
            .rev()
            .find(|e| e.status == ERROR)
            .map(|e| e.message.clone())
            .unwrap_or_default()
    }
}

/// The logger: appends to the [`Log`] that `instanceEnvironment` points to.
pub unsafe extern "C" fn record(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    assert!(!env.is_null(), "instanceEnvironment was not passed back");
    assert!(!category.is_null() && !message.is_null());
    let log = &*(env as *const Log);
    log.entries.borrow_mut().push(Entry {
        status,
        category: CStr::from_ptr(category).to_string_lossy().into_owned(),
        message: CStr::from_ptr(message).to_string_lossy().into_owned(),
    });
}

pub fn vr(name: &str) -> u32 {
    if name == "time" {
        return 0;
    }
    variables::table()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// An instance created through fmi3InstantiateCoSimulation, freed on drop.
pub struct Fmu3 {
    pub c: fmi3Instance,
    pub log: Box<Log>,
}

impl Fmu3 {
    pub fn new(name: &str) -> Fmu3 {
        Fmu3::with_logging(name, false)
    }

    pub fn with_logging(name: &str, logging_on: bool) -> Fmu3 {
        let log = Box::new(Log::default());
        let name = CString::new(name).unwrap();
        let token = CString::new(guid()).unwrap();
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
                &*log as *const Log as *mut c_void,
                Some(record),
                None,
            )
        };
        assert!(
            !c.is_null(),
            "fmi3InstantiateCoSimulation failed: {:?}",
            log.take()
        );
        Fmu3 { c, log }
    }

    #[allow(clippy::mut_from_ref)]
    pub fn inst(&self) -> &mut Instance {
        unsafe { &mut *(self.c as *mut Instance) }
    }

    pub fn enter_init(&self, stop: Option<f64>) -> fmi3Status {
        unsafe { fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, stop.is_some() as u8, stop.unwrap_or(0.0)) }
    }

    /// Instantiated → InitializationMode → the parameters → StepMode.
    pub fn initialized(
        name: &str,
        integers: &[(&str, i32)],
        reals: &[(&str, f64)],
        stop: Option<f64>,
    ) -> Fmu3 {
        let f = Fmu3::new(name);
        assert_eq!(f.enter_init(stop), OK);
        for (n, x) in integers {
            assert_eq!(f.set_i32(n, *x), OK, "{n}: {}", f.log.last_error());
        }
        for (n, x) in reals {
            assert_eq!(f.set(n, *x), OK, "{n}: {}", f.log.last_error());
        }
        assert_eq!(
            unsafe { fmi3ExitInitializationMode(f.c) },
            OK,
            "{}",
            f.log.last_error()
        );
        f
    }

    pub fn set(&self, name: &str, x: f64) -> fmi3Status {
        unsafe { fmi3SetFloat64(self.c, &vr(name), 1, &x, 1) }
    }

    pub fn set_i32(&self, name: &str, x: i32) -> fmi3Status {
        unsafe { fmi3SetInt32(self.c, &vr(name), 1, &x, 1) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        let s = unsafe { fmi3GetFloat64(self.c, &vr(name), 1, &mut x, 1) };
        assert_eq!(s, OK, "fmi3GetFloat64({name}): {}", self.log.last_error());
        x
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut ev, mut term, mut early, mut last) = (1u8, 1u8, 1u8, f64::NAN);
        let s = unsafe { fmi3DoStep(self.c, t, h, 1, &mut ev, &mut term, &mut early, &mut last) };
        if s == OK || s == WARNING {
            assert_eq!((ev, term, early), (0, 0, 0));
            assert_eq!(last, t + h);
        }
        s
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut st: fmi3FMUState = ptr::null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(self.c, &mut st) }, OK);
        st
    }

    pub fn serialize(&self, st: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        unsafe {
            assert_eq!(fmi3SerializedFMUStateSize(self.c, st, &mut n), OK);
            let mut b = vec![0u8; n];
            assert_eq!(fmi3SerializeFMUState(self.c, st, b.as_mut_ptr(), n), OK);
            b
        }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) }
    }
}

/// An initialized FMI 2 instance (no logger).
pub struct Fmu2(pub f2::fmi2Component, Box<f2::fmi2CallbackFunctions>);

impl Fmu2 {
    pub fn initialized(integers: &[(&str, i32)], reals: &[(&str, f64)], stop: Option<f64>) -> Fmu2 {
        let cb = Box::new(f2::fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let name = CString::new("fmi2").unwrap();
        let g = CString::new(guid()).unwrap();
        unsafe {
            let c = f2::fmi2Instantiate(
                name.as_ptr(),
                f2::fmi2CoSimulation,
                g.as_ptr(),
                std::ptr::null(),
                &*cb,
                0,
                0,
            );
            assert!(!c.is_null());
            let (d, t) = stop.map_or((0, 0.0), |t| (1, t));
            assert_eq!(f2::fmi2SetupExperiment(c, 0, 0.0, 0.0, d, t), f2::fmi2OK);
            assert_eq!(f2::fmi2EnterInitializationMode(c), f2::fmi2OK);
            for (n, x) in integers {
                assert_eq!(f2::fmi2SetInteger(c, &vr(n), 1, x), f2::fmi2OK);
            }
            for (n, x) in reals {
                assert_eq!(f2::fmi2SetReal(c, &vr(n), 1, x), f2::fmi2OK);
            }
            assert_eq!(f2::fmi2ExitInitializationMode(c), f2::fmi2OK);
            Fmu2(c, cb)
        }
    }
    pub fn set(&self, n: &str, x: f64) {
        unsafe { assert_eq!(f2::fmi2SetReal(self.0, &vr(n), 1, &x), f2::fmi2OK) }
    }
    pub fn set_der(&self, n: &str, x: f64) {
        unsafe {
            assert_eq!(
                f2::fmi2SetRealInputDerivatives(self.0, &vr(n), 1, &1, &x),
                f2::fmi2OK
            )
        }
    }
    pub fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { f2::fmi2DoStep(self.0, t, h, 1) }
    }
    pub fn get(&self, n: &str) -> f64 {
        let mut x = 0.0;
        unsafe { assert_eq!(f2::fmi2GetReal(self.0, &vr(n), 1, &mut x), f2::fmi2OK) };
        x
    }
}

impl Drop for Fmu2 {
    fn drop(&mut self) {
        unsafe { f2::fmi2FreeInstance(self.0) }
    }
}

/// Every Real output and calculated parameter (the Boolean contact_i are read with
/// fmi3GetBoolean).
pub fn output_vrs() -> Vec<u32> {
    use variables::{Causality, VarType};
    variables::table()
        .iter()
        .filter(|v| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
        .filter(|v| v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// A deterministic two-tone road drive: `n` steps of `h` from step `n0` (all six inputs for
/// road_source 1, zeta_1 otherwise), returning the bits of every output after each step. Used
/// wherever two runs must agree bit for bit.
pub fn drive(f: &Fmu3, source: i32, n0: usize, n: usize, h: f64) -> Vec<u64> {
    let inputs: Vec<u32> = if source == 1 {
        (1..=6).map(|k| vr(&format!("zeta_{k}"))).collect()
    } else {
        vec![vr("zeta_1")]
    };
    let outs = output_vrs();
    let mut y = vec![f64::NAN; outs.len()];
    let mut bits = Vec::with_capacity(n * outs.len());
    for i in n0..n0 + n {
        let t = i as f64 * h;
        let z: Vec<f64> = (0..inputs.len())
            .map(|k| 0.01 * (7.0 * t + k as f64).sin() + 0.004 * (61.0 * t).sin())
            .collect();
        unsafe {
            assert_eq!(
                fmi3SetFloat64(f.c, inputs.as_ptr(), inputs.len(), z.as_ptr(), z.len()),
                OK
            );
        }
        assert_eq!(f.do_step(t, h), OK, "{}", f.log.last_error());
        let s = unsafe { fmi3GetFloat64(f.c, outs.as_ptr(), outs.len(), y.as_mut_ptr(), y.len()) };
        assert_eq!(s, OK, "{}", f.log.last_error());
        assert!(
            y.iter().all(|x| x.is_finite()),
            "non-finite output at step {i}: {y:?}"
        );
        bits.extend(y.iter().map(|x| x.to_bits()));
    }
    bits
}
