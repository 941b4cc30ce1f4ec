//! State-machine fuzzer: random sequences of every export with random arguments (valid, wrong,
//! NULL, NaN/Inf, unknown value references, mutated serialized states, foreign FMU-state
//! pointers), on several instances at once, with injected panics and forced states.
//!
//! After every call an oracle checks: the status is a valid fmi2Status; a call the FMI 2.0 state
//! table forbids returns fmi2Error, logs "Illegal call sequence" and keeps the state; a
//! successful call moves the slave where the standard says; a refused call keeps the state; an
//! injected panic gives fmi2Error and the Error state; every fmi2Error is logged (while error
//! logging is on) with the right instance name; fmi2GetReal never returns a non-finite value.
//! A crash or memory error ends the process (run under AddressSanitizer for the long run, see
//! docs/robustness.md).
//!
//! Short run (part of `cargo test`): `fuzz_short`. Long run: `fuzz_long`, ignored by default,
//! sized by KINGPIN_FUZZ_CALLS and KINGPIN_FUZZ_SEED.

use super::state_table::allowed;
use crate::fmu_harness::*;
use crate::fuzz_support::fmi::*;
use crate::fuzz_support::Rng;
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::fmi2::state_machine::State;
use kingpin::fmi::variables::{table, Causality, VarType};
use std::ffi::CString;
use std::ptr;

const FUNCS: [&str; 30] = [
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The normal life cycle gets extra weight so that deep states are reached often.
const LIFECYCLE: [&str; 8] = [
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2DoStep",
    "fmi2DoStep",
    "fmi2SetReal",
    "fmi2GetReal",
    "fmi2SetRealInputDerivatives",
];

struct Slot {
    fmu: Fmu2,
    /// FMU states handed out by this instance, with the state-machine state they hold.
    states: Vec<(fmi2FMUstate, State)>,
    history: History,
    /// Whether error messages are expected (None after a refused fmi2SetDebugLogging, which
    /// may have applied some categories).
    errors_logged: Option<bool>,
}

struct Fuzzer {
    rng: Rng,
    slots: Vec<Slot>,
    /// Serialized states seen, with the state they hold.
    blobs: Blobs<State>,
    stats: Stats,
    vrs: ValueRefs,
    junk: Box<[u64; 16]>,
    next_name: u64,
    /// Arguments of the current call, for the history printed when a check fails.
    note: String,
}

impl Fuzzer {
    fn vrs(&mut self, ty: VarType) -> Vec<u32> {
        let v = &self.vrs;
        match ty {
            VarType::Real => value_refs(&mut self.rng, &v.real, &v.integer),
            // (Booleans are not fuzzed: fmi_nonlinear covers their get/set.)
            VarType::Integer | VarType::Boolean => value_refs(&mut self.rng, &v.integer, &v.real),
        }
    }

    fn real_for(&mut self, vr: u32) -> f64 {
        real_for(&mut self.rng, vr)
    }

    /// A state pointer for `slot`: its own (mostly), NULL, another instance's, or junk.
    fn state_arg(&mut self, slot: usize) -> (fmi2FMUstate, bool) {
        let junk = self.junk.as_mut_ptr() as fmi2FMUstate;
        state_arg(
            &mut self.rng,
            slot,
            self.slots.iter().map(|s| s.states.as_slice()),
            junk,
        )
    }

    fn maybe_null<T>(&mut self, v: &[T]) -> *const T {
        maybe_null(&mut self.rng, v)
    }

    fn instantiate(&mut self) {
        let g = guid_c();
        let bad_guid = self.rng.chance(0.05);
        let guid = if bad_guid {
            CString::new("{wrong}").unwrap()
        } else {
            g
        };
        let null_guid = self.rng.chance(0.02);
        let ty = if self.rng.chance(0.05) {
            self.rng.pick(&[0, 2, -7])
        } else {
            fmi2CoSimulation
        };
        let null_name = self.rng.chance(0.02);
        let null_cb = self.rng.chance(0.02);
        let name = format!("fuzz{} %s%%{}", self.next_name, self.rng.below(100));
        self.next_name += 1;
        let res = self.rng.pick(&[
            c"file:///tmp/a%20b/resources".as_ptr(),
            c"".as_ptr(),
            c"relative/path".as_ptr(),
            ptr::null(),
        ]);
        let logging_on = self.rng.chance(0.3);
        let log = Box::<Log>::default();
        let cb = Box::new(callbacks(&log));
        let cname = CString::new(name).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                if null_name { ptr::null() } else { cname.as_ptr() },
                ty,
                if null_guid { ptr::null() } else { guid.as_ptr() },
                res,
                if null_cb { ptr::null() } else { &*cb },
                0,
                logging_on as i32,
            )
        };
        let valid = !(bad_guid || null_guid || ty != fmi2CoSimulation || null_name || null_cb);
        self.stats.calls += 1;
        assert_eq!(!c.is_null(), valid, "fmi2Instantiate validity");
        if c.is_null() {
            self.stats.refused_instantiations += 1;
            if !null_cb {
                assert!(
                    log.errors().iter().any(|m| m.contains("fmi2Instantiate")),
                    "refusal not logged"
                );
            }
            return;
        }
        self.stats.instances += 1;
        let fmu = Fmu2 {
            c,
            log,
            name: cname,
            keep: cb,
        };
        assert_eq!(fmu.state(), State::Instantiated);
        fmu.log.take();
        self.slots.push(Slot {
            fmu,
            states: Vec::new(),
            history: History::default(),
            errors_logged: Some(true),
        });
    }

    fn free_instance(&mut self, slot: usize) {
        let mut s = self.slots.swap_remove(slot);
        s.fmu.inst().panic_in = None;
        // Half of the time the states are freed first, otherwise fmi2FreeInstance must.
        if self.rng.chance(0.5) {
            for (mut st, _) in s.states.drain(..) {
                assert_eq!(
                    unsafe { fmi2FreeFMUstate(s.fmu.c, &mut st) } == OK,
                    allowed("fmi2FreeFMUstate", s.fmu.state())
                );
            }
        }
        if self.rng.chance(0.01) {
            s.fmu.inst().panic_in = Some("fmi2FreeInstance");
            self.stats.panics += 1;
        }
        self.stats.calls += 1;
        drop(s); // fmi2FreeInstance
    }

    /// Performs `func` on `slot` with random arguments; returns the status and, for calls
    /// whose success moves the state machine, the state the standard expects afterwards.
    fn call(&mut self, func: &'static str, slot: usize, null_instance: bool) -> (fmi2Status, Option<State>) {
        let c = if null_instance {
            ptr::null_mut()
        } else {
            self.slots[slot].fmu.c
        };
        unsafe {
            match func {
                "fmi2SetDebugLogging" => {
                    let names = categories(&mut self.rng, &[]);
                    let n = names.len();
                    let on = self.rng.chance(0.6);
                    let s = fmi2SetDebugLogging(c, on as i32, n, self.maybe_null(&names));
                    let sl = &mut self.slots[slot];
                    let armed = sl.fmu.inst().panic_in == Some(func);
                    // A refused fmi2SetDebugLogging changes nothing (all names are checked before
                    // any is applied).
                    if !c.is_null() && !armed && s == OK {
                        let has_errors = names
                            .iter()
                            .any(|&p| std::ffi::CStr::from_ptr(p).to_bytes() == b"logStatusError");
                        if n == 0 && on {
                            sl.errors_logged = Some(true);
                        } else if has_errors {
                            sl.errors_logged = Some(on);
                        }
                    }
                    (s, None)
                }
                "fmi2SetupExperiment" => {
                    let start = if self.rng.chance(0.9) {
                        self.rng.pick(&[0.0, 0.0, 1.5, -2.0])
                    } else {
                        self.real_for(u32::MAX)
                    };
                    let stop_defined = self.rng.chance(0.5);
                    let stop = if self.rng.chance(0.8) {
                        start + 10.0
                    } else {
                        self.real_for(u32::MAX)
                    };
                    self.note = format!("start {start:e}, stop {stop:e} defined {stop_defined}");
                    (
                        fmi2SetupExperiment(
                            c,
                            self.rng.chance(0.5) as i32,
                            1e-4,
                            start,
                            stop_defined as i32,
                            stop,
                        ),
                        None,
                    )
                }
                "fmi2EnterInitializationMode" => {
                    (fmi2EnterInitializationMode(c), Some(State::InitializationMode))
                }
                "fmi2ExitInitializationMode" => {
                    if std::env::var_os("KINGPIN_FUZZ_TRACE").is_some()
                        && !c.is_null()
                        && self.slots[slot].fmu.inst().panic_in.is_none()
                        && self.slots[slot].fmu.state() == State::InitializationMode
                    {
                        let f = &self.slots[slot].fmu;
                        let names: Vec<&str> = table()
                            .iter()
                            .filter(|v| v.causality == Causality::Parameter && v.ty == VarType::Real)
                            .map(|v| &*v.name)
                            .collect();
                        eprintln!(
                            "exit init in {:?} with {:?}",
                            f.state(),
                            f.get_reals(&names).map(|v| names
                                .iter()
                                .zip(v)
                                .map(|(n, x)| format!("{n}={x:e}"))
                                .collect::<Vec<_>>()
                                .join(" "))
                        );
                    }
                    (fmi2ExitInitializationMode(c), Some(State::StepComplete))
                }
                "fmi2Terminate" => (fmi2Terminate(c), Some(State::Terminated)),
                "fmi2Reset" => (fmi2Reset(c), Some(State::Instantiated)),
                "fmi2GetReal" => {
                    let v = self.vrs(VarType::Real);
                    let mut out = vec![f64::NAN; v.len()];
                    let p = if self.rng.chance(0.03) {
                        ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let s = fmi2GetReal(c, self.maybe_null(&v), v.len(), p);
                    if s == OK && !v.iter().zip(&out).all(|(&r, &x)| valid_real_output(r, x)) {
                        let f = &self.slots[slot].fmu;
                        let names: Vec<&str> = table()
                            .iter()
                            .filter(|v| v.causality == Causality::Parameter && v.ty == VarType::Real)
                            .map(|v| &*v.name)
                            .collect();
                        let params = f.get_reals(&names).map(|x| {
                            names
                                .iter()
                                .zip(x)
                                .map(|(n, x)| format!("{n}={x:e}"))
                                .collect::<Vec<_>>()
                                .join(" ")
                        });
                        let ints = ["road_source", "road_class", "seed", "mode", "road_generator"].map(|n| {
                            let mut i = 0;
                            fmi2GetInteger(c, [vr(n)].as_ptr(), 1, &mut i);
                            format!("{n}={i}")
                        });
                        let h = &self.slots[slot].history;
                        panic!(
                            "fmi2GetReal returned {out:?} for {v:?} in {:?}; parameters {params:?} {ints:?}; last calls on this instance:\n  {}",
                            f.state(),
                            h.last(60)
                        );
                    }
                    (s, None)
                }
                "fmi2GetInteger" => {
                    let v = self.vrs(VarType::Integer);
                    let mut out = vec![0; v.len()];
                    let p = if self.rng.chance(0.03) {
                        ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    (fmi2GetInteger(c, self.maybe_null(&v), v.len(), p), None)
                }
                "fmi2GetBoolean" => {
                    let v = self.vrs(VarType::Integer);
                    let mut out = vec![0; v.len()];
                    (
                        fmi2GetBoolean(c, self.maybe_null(&v), v.len(), out.as_mut_ptr()),
                        None,
                    )
                }
                "fmi2GetString" => {
                    let v = self.vrs(VarType::Integer);
                    let mut out = vec![ptr::null(); v.len()];
                    (
                        fmi2GetString(c, self.maybe_null(&v), v.len(), out.as_mut_ptr()),
                        None,
                    )
                }
                "fmi2SetReal" => {
                    let v = self.vrs(VarType::Real);
                    let x: Vec<f64> = v.iter().map(|&r| self.real_for(r)).collect();
                    self.note = format!("{v:?}, {x:?}");
                    (
                        fmi2SetReal(c, self.maybe_null(&v), v.len(), self.maybe_null(&x)),
                        None,
                    )
                }
                "fmi2SetInteger" => {
                    let v = self.vrs(VarType::Integer);
                    let x: Vec<i32> = v.iter().map(|_| int_for(&mut self.rng)).collect();
                    self.note = format!("{v:?}, {x:?}");
                    (
                        fmi2SetInteger(c, self.maybe_null(&v), v.len(), self.maybe_null(&x)),
                        None,
                    )
                }
                "fmi2SetBoolean" => {
                    let v = self.vrs(VarType::Integer);
                    let x = vec![1; v.len()];
                    (fmi2SetBoolean(c, self.maybe_null(&v), v.len(), x.as_ptr()), None)
                }
                "fmi2SetString" => {
                    let v = self.vrs(VarType::Integer);
                    let x = vec![c"s".as_ptr(); v.len()];
                    (fmi2SetString(c, self.maybe_null(&v), v.len(), x.as_ptr()), None)
                }
                "fmi2GetFMUstate" => {
                    let before = self.slots[slot].fmu.state();
                    let (mut st, own) = if self.rng.chance(0.5) {
                        (ptr::null_mut(), false)
                    } else {
                        self.state_arg(slot)
                    };
                    let was = st;
                    let s = if self.rng.chance(0.02) {
                        fmi2GetFMUstate(c, ptr::null_mut())
                    } else {
                        fmi2GetFMUstate(c, &mut st)
                    };
                    assert!(
                        s != OK || was.is_null() || own,
                        "fmi2GetFMUstate accepted a foreign state"
                    );
                    record_handed_out(&mut self.slots[slot].states, func, s == OK, was, st, || before);
                    (s, None)
                }
                "fmi2SetFMUstate" => {
                    let (st, own) = self.state_arg(slot);
                    let target = self.slots[slot].states.iter().find(|x| x.0 == st).map(|x| x.1);
                    let s = fmi2SetFMUstate(c, st);
                    if s == OK {
                        assert!(own, "fmi2SetFMUstate accepted a state it did not hand out");
                    }
                    (s, target)
                }
                "fmi2FreeFMUstate" => {
                    let (mut st, own) = self.state_arg(slot);
                    let was = st;
                    let outer_null = self.rng.chance(0.03);
                    let s = if outer_null {
                        fmi2FreeFMUstate(c, ptr::null_mut())
                    } else {
                        fmi2FreeFMUstate(c, &mut st)
                    };
                    record_freed(
                        &mut self.slots[slot].states,
                        func,
                        s == OK,
                        outer_null,
                        (was, st, own),
                    );
                    (s, None)
                }
                "fmi2SerializedFMUstateSize" => {
                    let (st, _) = self.state_arg(slot);
                    let mut n = 0usize;
                    let p = if self.rng.chance(0.03) {
                        ptr::null_mut()
                    } else {
                        &mut n as *mut usize
                    };
                    (fmi2SerializedFMUstateSize(c, st, p), None)
                }
                "fmi2SerializeFMUstate" => {
                    let (st, own) = self.state_arg(slot);
                    let target = self.slots[slot].states.iter().find(|x| x.0 == st).map(|x| x.1);
                    let mut n = 0usize;
                    let fine = own && allowed(func, self.slots[slot].fmu.state());
                    if !c.is_null() && fine && self.slots[slot].fmu.inst().panic_in.is_none() {
                        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut n), OK);
                    }
                    if self.rng.chance(0.1) {
                        n = self.rng.below(1000);
                    }
                    let mut buf = vec![0 as fmi2Byte; n];
                    let p = if self.rng.chance(0.03) {
                        ptr::null_mut()
                    } else {
                        buf.as_mut_ptr()
                    };
                    let s = fmi2SerializeFMUstate(c, st, p, n);
                    if s == OK {
                        let b: Vec<u8> = buf.iter().map(|&x| x as u8).collect();
                        let holds = target.expect("serialized a state the instance handed out");
                        self.blobs.keep(&mut self.rng, b, holds);
                    }
                    (s, None)
                }
                "fmi2DeSerializeFMUstate" => {
                    let (b, holds) = self.blobs.pick(&mut self.rng);
                    let (mut st, _) = if self.rng.chance(0.6) {
                        (ptr::null_mut(), false)
                    } else {
                        self.state_arg(slot)
                    };
                    let was = st;
                    let p = if self.rng.chance(0.03) {
                        ptr::null()
                    } else {
                        b.as_ptr() as *const fmi2Byte
                    };
                    let s = fmi2DeSerializeFMUstate(c, p, b.len(), &mut st);
                    // A mutated blob that still passes every check holds what its header says.
                    let holds = || holds.unwrap_or_else(|| State::from_bit(state_code(&b)).unwrap());
                    record_handed_out(&mut self.slots[slot].states, func, s == OK, was, st, holds);
                    (s, None)
                }
                "fmi2GetDirectionalDerivative" => {
                    let u = self.vrs(VarType::Real);
                    let k = self.vrs(VarType::Real);
                    let dk = vec![1.0; k.len()];
                    let mut du = vec![0.0; u.len()];
                    (
                        fmi2GetDirectionalDerivative(
                            c,
                            u.as_ptr(),
                            u.len(),
                            k.as_ptr(),
                            k.len(),
                            dk.as_ptr(),
                            du.as_mut_ptr(),
                        ),
                        None,
                    )
                }
                "fmi2SetRealInputDerivatives" => {
                    let v = self.vrs(VarType::Real);
                    let o: Vec<i32> = v.iter().map(|_| self.rng.pick(&[1, 1, 1, 1, 0, 2, -1])).collect();
                    let x: Vec<f64> = v.iter().map(|&r| self.real_for(r)).collect();
                    self.note = format!("{v:?}, {o:?}, {x:?}");
                    (
                        fmi2SetRealInputDerivatives(
                            c,
                            self.maybe_null(&v),
                            v.len(),
                            self.maybe_null(&o),
                            self.maybe_null(&x),
                        ),
                        None,
                    )
                }
                "fmi2GetRealOutputDerivatives" => {
                    let v = self.vrs(VarType::Real);
                    let o = vec![1; v.len()];
                    let mut x = vec![0.0; v.len()];
                    (
                        fmi2GetRealOutputDerivatives(c, v.as_ptr(), v.len(), o.as_ptr(), x.as_mut_ptr()),
                        None,
                    )
                }
                "fmi2DoStep" => {
                    let now = self.slots[slot].fmu.inst().time();
                    let (t, h) = step_args(&mut self.rng, now);
                    self.note = format!("t {t:e} (FMU {now:e}), h {h:e}");
                    (
                        fmi2DoStep(c, t, h, self.rng.chance(0.5) as i32),
                        Some(State::StepComplete),
                    )
                }
                "fmi2CancelStep" => (fmi2CancelStep(c), Some(State::StepCanceled)),
                "fmi2GetStatus" => {
                    let mut v: fmi2Status = -1;
                    let kind = self.rng.pick(&[0, 0, 1, 2, 3, 17, -1]);
                    let p = if self.rng.chance(0.03) {
                        ptr::null_mut()
                    } else {
                        &mut v as *mut fmi2Status
                    };
                    (fmi2GetStatus(c, kind, p), None)
                }
                "fmi2GetRealStatus" => {
                    let mut v = 0.0;
                    let kind = self.rng.pick(&[2, 2, 0, 1, 3, 99]);
                    let p = if self.rng.chance(0.03) {
                        ptr::null_mut()
                    } else {
                        &mut v as *mut f64
                    };
                    (fmi2GetRealStatus(c, kind, p), None)
                }
                "fmi2GetIntegerStatus" => {
                    let mut v = 0;
                    (
                        fmi2GetIntegerStatus(c, self.rng.pick(&[0, 1, 2, 3]), &mut v),
                        None,
                    )
                }
                "fmi2GetBooleanStatus" => {
                    let mut v = 0;
                    let kind = self.rng.pick(&[3, 3, 0, 1, 2, -5]);
                    let p = if self.rng.chance(0.03) {
                        ptr::null_mut()
                    } else {
                        &mut v as *mut i32
                    };
                    (fmi2GetBooleanStatus(c, kind, p), None)
                }
                "fmi2GetStringStatus" => {
                    let mut v: fmi2String = ptr::null();
                    (fmi2GetStringStatus(c, self.rng.pick(&[1, 0, 2, 3]), &mut v), None)
                }
                other => panic!("no call for {other}"),
            }
        }
    }
}

impl Fuzz for Fuzzer {
    fn with_seed(seed: u64) -> Fuzzer {
        Fuzzer {
            rng: Rng::new(seed),
            slots: Vec::new(),
            blobs: Blobs::new(),
            stats: Stats::default(),
            vrs: ValueRefs::from_table(&[]),
            junk: Box::new([0u64; 16]),
            next_name: 0,
            note: String::new(),
        }
    }

    fn step(&mut self) {
        let slot = match next(&mut self.rng, self.slots.len()) {
            Next::Instantiate => return self.instantiate(),
            Next::Free(k) => return self.free_instance(k),
            Next::Call(k) => k,
        };
        if self.rng.chance(0.002) {
            let forced = self.rng.pick(&[
                State::StepFailed,
                State::StepCanceled,
                State::StepInProgress,
                State::Error,
            ]);
            self.slots[slot].fmu.inst().set_state(forced);
            self.stats.forced += 1;
            return;
        }
        if self.rng.chance(0.002) {
            let f = self.rng.pick(&FUNCS);
            self.slots[slot].fmu.inst().panic_in = Some(f);
            self.stats.panics += 1;
        }
        let func = if self.rng.chance(0.5) {
            self.rng.pick(&LIFECYCLE)
        } else {
            self.rng.pick(&FUNCS)
        };
        if self.rng.chance(0.005) {
            // NULL instance: refused, and nothing to log through.
            let (s, _) = self.call(func, slot, true);
            self.slots[slot].fmu.log.take();
            self.stats.calls += 1;
            assert_eq!(s, ERROR, "{func} with a NULL instance");
            return;
        }
        let before = self.slots[slot].fmu.state();
        let armed = self.slots[slot].fmu.inst().panic_in == Some(func);
        self.note.clear();
        let (s, next) = self.call(func, slot, false);
        let sl = &mut self.slots[slot];
        sl.history
            .push(format!("{func}({}) in {before:?} -> {s}", self.note));
        let history = &sl.history;
        let after = sl.fmu.state();
        let log = sl.fmu.log.take();
        self.stats.count(func, before.name(), s);
        let ctx = || context(func, &before, s, &after, &log, history);
        assert!((0..=3).contains(&s), "invalid status: {}", ctx());
        let name = sl.fmu.name.to_str().unwrap();
        assert!(
            log.iter().all(|e| e.instance.as_deref() == Some(name)),
            "wrong instance name: {}",
            ctx()
        );
        assert!(
            log.iter()
                .all(|e| ["logStatusError", "logStatusWarning", "logCalls"].contains(&e.category.as_str())),
            "unknown category: {}",
            ctx()
        );
        let errors: Vec<&str> = log
            .iter()
            .filter(|e| e.status == ERROR)
            .map(|e| e.message.as_str())
            .collect();
        if armed {
            sl.fmu.inst().panic_in = None;
            assert_eq!(s, ERROR, "injected panic: {}", ctx());
            assert_eq!(after, State::Error, "injected panic: {}", ctx());
            if sl.errors_logged == Some(true) {
                assert!(
                    errors.iter().any(|m| m.contains("panic")),
                    "panic not logged: {}",
                    ctx()
                );
            }
            return;
        }
        if !allowed(func, before) {
            assert_eq!(s, ERROR, "forbidden call accepted: {}", ctx());
            assert_eq!(after, before, "forbidden call changed the state: {}", ctx());
            if sl.errors_logged == Some(true) {
                assert!(
                    errors
                        .iter()
                        .any(|m| m.contains(func) && m.contains("Illegal call sequence")),
                    "forbidden call not logged: {}",
                    ctx()
                );
            }
            return;
        }
        match s {
            OK => {
                let expected = next.unwrap_or(before);
                assert_eq!(after, expected, "wrong transition: {}", ctx());
            }
            ERROR => {
                // Only an internal failure of the integrator may end in Error.
                assert!(
                    after == before || (func == "fmi2DoStep" && after == State::Error),
                    "refused call changed the state: {}",
                    ctx()
                );
                if sl.errors_logged == Some(true) {
                    assert!(
                        errors.iter().any(|m| m.contains(func)),
                        "fmi2Error without a message naming {func}: {}",
                        ctx()
                    );
                }
            }
            _ => assert_eq!(after, before, "{}", ctx()),
        }
        self.stats.max_time = self.stats.max_time.max(sl.fmu.inst().time());
    }

    fn stats(&self) -> &Stats {
        &self.stats
    }

    fn finish(mut self) -> Stats {
        while !self.slots.is_empty() {
            self.free_instance(0);
        }
        self.stats
    }
}

pub fn run(seed: u64, calls: u64) -> Stats {
    crate::fuzz_support::fmi::run::<Fuzzer>("fmi2 fuzz", seed, calls)
}

/// Every (function, state) pair of the table.
const PAIRS: usize = FUNCS.len() * 8;

fn report(seed: u64, s: &Stats) {
    eprintln!("{}", s.summary("fmi2 fuzz", seed, PAIRS));
}

#[test]
fn fuzz_short() {
    for seed in [1u64, 2, 3] {
        let s = run(seed, 15_000);
        report(seed, &s);
        // The run must reach the interesting places, or it proves little.
        for f in FUNCS {
            if !matches!(
                f,
                "fmi2GetDirectionalDerivative"
                    | "fmi2GetIntegerStatus"
                    | "fmi2GetStringStatus"
                    | "fmi2CancelStep"
            ) {
                assert!(s.ok(f) > 0, "seed {seed}: {f} never succeeded");
            }
        }
        for st in [
            "Instantiated",
            "InitializationMode",
            "StepComplete",
            "Terminated",
            "Error",
        ] {
            assert!(
                s.covered.iter().any(|(_, x)| *x == st),
                "seed {seed}: state {st} never reached"
            );
        }
        assert!(
            s.by_status[0] > s.calls / 5 && s.by_status[3] > s.calls / 10,
            "seed {seed}: lopsided statuses"
        );
    }
}

/// The long run: KINGPIN_FUZZ_CALLS calls (default 1e6) from KINGPIN_FUZZ_SEED (default 1).
#[test]
#[ignore]
fn fuzz_long() {
    long_run("fmi2 fuzz", PAIRS, run);
}

/// Negative control for the sanitizer runs (see `free_twice`): under AddressSanitizer with
/// KINGPIN_SANITIZER=1 this test must be reported ("attempting double-free");
/// `--include-ignored` alone frees the instance once.
#[test]
#[ignore]
fn sanitizer_control_double_free() {
    let fmu = Fmu2::new("control");
    unsafe { free_twice(fmu.c, fmi2FreeInstance) };
    std::mem::forget(fmu);
}
