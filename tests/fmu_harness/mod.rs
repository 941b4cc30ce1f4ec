//! The one harness of the FMU tests: the exported C ABI driven from Rust, generic over the FMI
//! edition. An [`Fmu`] is an instance with a recording logger ([`Log`]), freed on drop, whose
//! variables are named as in the table ([`vr`]); [`Fmu::inst`] reaches the instance behind the
//! handle (to force states the API never enters and to arm the panic hook). What differs
//! between FMI 2 and FMI 3 — the C signatures, the logger, the time, input derivatives — is
//! the [`Edition`] of each ([`fmi2`], [`fmi3`]).
//!
//! Every test binary of the FMI edge includes it (`#[path = "fmu_harness/mod.rs"]`), the
//! allocation-counting ones too: [`initialized_handle`] makes an instance without the harness's
//! own allocations around it.
#![allow(dead_code, unused_imports)]

pub mod fmi2;
pub mod fmi3;

pub use fmi2::{callbacks, logger};
pub use fmi3::log_message;
pub use kingpin::fmi::fmi2::instance::Fmi2;
pub use kingpin::fmi::fmi3::instance::Fmi3;

use kingpin::fmi::adapter::instance::Instance;
use kingpin::fmi::adapter::Standard;
use kingpin::fmi::model_description::guid;
use kingpin::fmi::variables::{self, Causality, VarType};
use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr;

/// The status codes, the same in both editions (fmi2Status / fmi3Status).
pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

/// An instance or FMU-state handle of either edition (both are `void*`).
pub type Handle = *mut c_void;

/// An FMU instance of FMI 2.0.
pub type Fmu2 = Fmu<Fmi2>;
/// An FMU instance of FMI 3.0.
pub type Fmu3 = Fmu<Fmi3>;

/// One logger call.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The instance name the logger was given (FMI 2; FMI 3's logger is not given one).
    pub instance: Option<String>,
    pub status: c_int,
    pub category: String,
    pub message: String,
}

/// Everything the FMU logged, in order; the instance environment points here.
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

    /// The environment pointer the logger is given back.
    pub fn env(&self) -> *mut c_void {
        self as *const Log as *mut c_void
    }

    /// Appends an entry: the common part of both editions' loggers.
    ///
    /// # Safety
    /// `env` is a [`Log::env`] still alive; the strings are NUL-terminated (or NULL for
    /// `name`, which FMI 3 does not pass).
    unsafe fn record(
        env: *mut c_void,
        name: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
    ) {
        assert!(!env.is_null(), "the instance environment was not passed back");
        let log = &*(env as *const Log);
        log.entries.borrow_mut().push(Entry {
            instance: (!name.is_null()).then(|| text(name)),
            status,
            category: text(category),
            message: text(message),
        });
    }
}

unsafe fn text(p: *const c_char) -> String {
    assert!(!p.is_null(), "the FMU passed a NULL string to the logger");
    CStr::from_ptr(p).to_string_lossy().into_owned()
}

/// Value reference of a variable of the table by name.
pub fn vr(name: &str) -> u32 {
    variables::table()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

pub fn guid_c() -> CString {
    CString::new(guid()).unwrap()
}

/// Every Real output and calculated parameter, by name, in table order (the Boolean ones are
/// read with GetBoolean).
pub fn output_names() -> Vec<&'static str> {
    real_outputs().map(|v| &*v.name).collect()
}

/// [`output_names`] as value references.
pub fn output_vrs() -> Vec<u32> {
    real_outputs().map(|v| v.vr).collect()
}

fn real_outputs() -> impl Iterator<Item = &'static variables::Variable> {
    variables::table()
        .iter()
        .filter(|v| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
        .filter(|v| v.ty == VarType::Real)
}

/// One FMI edition's C ABI as the harness calls it: Co-Simulation instances, their values,
/// steps and FMU states. Each call returns the edition's status.
pub trait Edition: Standard + Sized {
    /// The logger callback type.
    type Logger: Copy;
    /// What the master keeps alive beside the instance (FMI 2: the callbacks struct).
    type Keep;
    /// The harness's recording logger (into a [`Log`]).
    const RECORD: Self::Logger;
    /// The value reference of the independent variable `time`, when the edition has one.
    const TIME_VR: Option<u32>;
    /// Whether the edition takes input derivatives (FMI 2: first-order hold).
    const INPUT_DERIVATIVES: bool;

    /// A Co-Simulation instance; NULL when refused.
    fn instantiate(
        name: &CStr,
        logger: Option<Self::Logger>,
        env: *mut c_void,
        logging_on: bool,
    ) -> (Handle, Self::Keep);
    /// # Safety
    /// `c` is a live instance of this edition; it is gone afterwards.
    unsafe fn free(c: Handle);
    /// Initialization Mode from startTime 0 (FMI 2: fmi2SetupExperiment, which must succeed,
    /// then fmi2EnterInitializationMode).
    fn enter_init(c: Handle, stop: Option<f64>) -> c_int;
    fn exit_init(c: Handle) -> c_int;
    fn set_reals(c: Handle, vrs: &[u32], values: &[f64]) -> c_int;
    fn get_reals(c: Handle, vrs: &[u32], out: &mut [f64]) -> c_int;
    fn set_ints(c: Handle, vrs: &[u32], values: &[i32]) -> c_int;
    fn set_bools(c: Handle, vrs: &[u32], values: &[bool]) -> c_int;
    /// FMI 2's input derivatives (order 1); never called for an edition without them.
    fn set_input_derivatives(c: Handle, vrs: &[u32], values: &[f64]) -> c_int;
    /// A step from t over h (FMI 3: the returned flags are checked on success).
    fn do_step(c: Handle, t: f64, h: f64) -> c_int;
    /// The time of the last successful step.
    fn time(c: Handle) -> f64;
    fn get_state(c: Handle, st: &mut Handle) -> c_int;
    fn serialize(c: Handle, st: Handle) -> Vec<u8>;
}

/// An instance created through the edition's Co-Simulation instantiation, freed on drop.
pub struct Fmu<E: Edition> {
    pub c: Handle,
    pub log: Box<Log>,
    /// The instance name as passed.
    pub name: CString,
    pub keep: E::Keep,
}

impl<E: Edition> Fmu<E> {
    pub fn new(name: &str) -> Self {
        Self::with_logging(name, false)
    }

    pub fn with_logging(name: &str, logging_on: bool) -> Self {
        let log = Box::<Log>::default();
        let name = CString::new(name).unwrap();
        let (c, keep) = E::instantiate(&name, Some(E::RECORD), log.env(), logging_on);
        assert!(!c.is_null(), "instantiation failed: {:?}", log.take());
        Fmu { c, log, name, keep }
    }

    /// Instantiated → Initialization Mode (startTime 0, `stop`) → the parameters → the step
    /// state.
    pub fn initialized(
        name: &str,
        integers: &[(&str, i32)],
        reals: &[(&str, f64)],
        stop: Option<f64>,
    ) -> Self {
        let f = Self::new(name);
        assert_eq!(f.enter_init(stop), OK, "{}", f.log.last_error());
        for (n, x) in integers {
            assert_eq!(f.set_i32(n, *x), OK, "{n}: {}", f.log.last_error());
        }
        for (n, x) in reals {
            assert_eq!(f.set(n, *x), OK, "{n}: {}", f.log.last_error());
        }
        assert_eq!(f.exit_init(), OK, "{}", f.log.last_error());
        f
    }

    /// The instance behind the handle (tests only: the C API never exposes it). `&self` gives
    /// `&mut` on purpose: the handle is a C pointer, and the tests use it as a master would.
    #[allow(clippy::mut_from_ref)]
    pub fn inst(&self) -> &mut Instance<E> {
        unsafe { &mut *(self.c as *mut Instance<E>) }
    }

    pub fn state(&self) -> E::State {
        self.inst().state()
    }

    /// The value reference of `name`, the edition's `time` included.
    pub fn vr(name: &str) -> u32 {
        match E::TIME_VR {
            Some(t) if name == "time" => t,
            _ => vr(name),
        }
    }

    fn vrs(names: &[&str]) -> Vec<u32> {
        names.iter().map(|n| Self::vr(n)).collect()
    }

    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> c_int {
        E::set_reals(self.c, &Self::vrs(names), values)
    }

    pub fn set_ints(&self, names: &[&str], values: &[i32]) -> c_int {
        E::set_ints(self.c, &Self::vrs(names), values)
    }

    pub fn get_reals(&self, names: &[&str]) -> Result<Vec<f64>, String> {
        let vrs = Self::vrs(names);
        let mut out = vec![f64::NAN; vrs.len()];
        match E::get_reals(self.c, &vrs, &mut out) {
            OK => Ok(out),
            s => Err(format!(
                "get of Real values returned {s}: {}",
                self.log.last_error()
            )),
        }
    }

    pub fn set(&self, name: &str, x: f64) -> c_int {
        self.set_reals(&[name], &[x])
    }

    pub fn set_i32(&self, name: &str, x: i32) -> c_int {
        self.set_ints(&[name], &[x])
    }

    pub fn set_bool(&self, name: &str, x: bool) -> c_int {
        E::set_bools(self.c, &[Self::vr(name)], &[x])
    }

    /// One Real value, which must be readable.
    pub fn get(&self, name: &str) -> f64 {
        let mut x = [f64::NAN];
        let s = E::get_reals(self.c, &[Self::vr(name)], &mut x);
        assert_eq!(s, OK, "get {name}: {}", self.log.last_error());
        x[0]
    }

    pub fn enter_init(&self, stop: Option<f64>) -> c_int {
        E::enter_init(self.c, stop)
    }

    /// Into Initialization Mode at startTime 0 without stopTime, which must succeed.
    pub fn setup_and_enter(&self) {
        assert_eq!(self.enter_init(None), OK, "{}", self.log.last_error());
    }

    pub fn exit_init(&self) -> c_int {
        E::exit_init(self.c)
    }

    /// Instantiated → the step state with road_source `source` and speed `v`.
    pub fn initialize(&self, source: i32, v: f64) {
        self.setup_and_enter();
        assert_eq!(self.set_ints(&["road_source"], &[source]), OK);
        assert_eq!(self.set_reals(&["v"], &[v]), OK);
        assert_eq!(self.exit_init(), OK, "{:?}", self.log.errors());
        assert_eq!(self.state(), E::AFTER_INITIALIZATION);
    }

    pub fn time(&self) -> f64 {
        E::time(self.c)
    }

    pub fn do_step(&self, t: f64, h: f64) -> c_int {
        E::do_step(self.c, t, h)
    }

    /// GetFMUState that must succeed and hand out a state.
    pub fn get_state(&self) -> Handle {
        let mut st: Handle = ptr::null_mut();
        assert_eq!(E::get_state(self.c, &mut st), OK, "{:?}", self.log.errors());
        assert!(!st.is_null());
        st
    }

    pub fn serialize(&self, st: Handle) -> Vec<u8> {
        E::serialize(self.c, st)
    }
}

impl<E: Edition> Drop for Fmu<E> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: the handle came from the edition's instantiation and is freed only here.
            unsafe { E::free(self.c) };
            self.c = ptr::null_mut();
        }
    }
}

/// A deterministic two-tone road drive: `n` steps of `h` from step `n0` (all six inputs for
/// road_source 1, zeta_1 otherwise; with their slopes where the edition takes them), returning
/// the bits of every Real output after each step. Used wherever two runs must agree bit for
/// bit.
pub fn drive<E: Edition>(fmu: &Fmu<E>, source: i32, n0: usize, n: usize, h: f64) -> Vec<u64> {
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
        assert_eq!(E::set_reals(fmu.c, &inputs, &z), OK);
        if E::INPUT_DERIVATIVES {
            let dz: Vec<f64> = (0..inputs.len())
                .map(|k| 0.07 * (7.0 * t + k as f64).cos() + 0.244 * (61.0 * t).cos())
                .collect();
            assert_eq!(E::set_input_derivatives(fmu.c, &inputs, &dz), OK);
        }
        assert_eq!(fmu.do_step(t, h), OK, "{:?}", fmu.log.errors());
        let s = E::get_reals(fmu.c, &outs, &mut y);
        assert_eq!(s, OK, "{}", fmu.log.last_error());
        assert!(
            y.iter().all(|x| x.is_finite()),
            "non-finite output at step {i}: {y:?}"
        );
        bits.extend(y.iter().map(|x| x.to_bits()));
    }
    bits
}

/// An initialized instance as a bare handle, for the binaries that count allocations: nothing
/// of the harness stays allocated beside it (the caller frees it with the edition's
/// FreeInstance). `logger` gets a NULL environment. Instantiated, startTime 0 without
/// stopTime, the Integer, Real and Boolean parameters set by value reference, initialized.
pub fn initialized_handle<E: Edition>(
    name: &str,
    logger: Option<E::Logger>,
    integers: &[(u32, i32)],
    reals: &[(u32, f64)],
    booleans: &[(u32, bool)],
) -> Handle {
    let name = CString::new(name).unwrap();
    let (c, keep) = E::instantiate(&name, logger, ptr::null_mut(), false);
    assert!(!c.is_null());
    assert_eq!(E::enter_init(c, None), OK);
    for (vr, x) in integers {
        assert_eq!(E::set_ints(c, &[*vr], &[*x]), OK);
    }
    for (vr, x) in reals {
        assert_eq!(E::set_reals(c, &[*vr], &[*x]), OK);
    }
    for (vr, x) in booleans {
        assert_eq!(E::set_bools(c, &[*vr], &[*x]), OK);
    }
    assert_eq!(E::exit_init(c), OK);
    drop(keep);
    c
}
