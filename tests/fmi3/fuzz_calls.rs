//! The fuzzer's calls: every FMI 3 function that takes an instance, with random arguments, and
//! what a success of each implies (checked here, where the arguments are known; the state
//! machine and the log are checked in `fuzz.rs`; the FMU-state functions are in
//! `fuzz_fmu_state.rs`).

use super::fuzz::{Fuzzer, Outcome};
use crate::fmu_harness::*;
use crate::fuzz_support::fmi::*;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;
use kingpin::fmi::fmi3::TIME_VR;
use kingpin::fmi::variables::{find, Causality, VarType};
use std::ffi::CStr;
use std::ptr;

type GetFn<T> = unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut T, usize) -> fmi3Status;
type SetFn<T> = unsafe extern "C" fn(fmi3Instance, *const u32, usize, *const T, usize) -> fmi3Status;

/// Whether the standard lets `vr` (of type `ty`) be set in `state`, for this model description
/// (all parameters fixed, initial = exact; no structural parameters): in Instantiated and
/// Initialization Mode the parameters and the inputs (the inputs in Instantiated are the
/// documented leniency of docs/robustness.md), in Step Mode the inputs only (§4.2.1: inputs and
/// tunable parameters). The forced states, which no importer can reach, are not checked.
fn settable(vr: u32, ty: VarType, state: State) -> bool {
    let Some(v) = find(ty, vr) else { return false };
    match state {
        State::Instantiated | State::InitializationMode => {
            matches!(v.causality, Causality::Parameter | Causality::Input)
        }
        State::StepMode => v.causality == Causality::Input,
        State::Terminated => false,
        _ => true,
    }
}

/// Whether `vr` is a variable of type `ty` (Float64: also the independent variable `time`).
fn of_type(vr: u32, ty: VarType) -> bool {
    find(ty, vr).is_some() || (ty == VarType::Real && vr == TIME_VR)
}

impl Fuzzer {
    /// nValues for `n` scalar value references: mostly `n`, sometimes not.
    fn n_values(&mut self, n: usize) -> usize {
        if self.rng.chance(0.9) {
            n
        } else {
            self.rng.pick(&[0, n + 1, n.saturating_sub(1), 2 * n])
        }
    }

    fn refs(&mut self, ty: VarType) -> Vec<u32> {
        let v = &self.vrs;
        match ty {
            VarType::Real => value_refs(&mut self.rng, &v.real, &v.integer),
            VarType::Integer => value_refs(&mut self.rng, &v.integer, &v.real),
            VarType::Boolean => value_refs(&mut self.rng, &v.boolean, &v.real),
        }
    }

    /// Value references for a type this FMU has no variables of: mostly none.
    fn foreign_refs(&mut self) -> Vec<u32> {
        if self.rng.chance(0.5) {
            Vec::new()
        } else {
            self.refs(VarType::Real)
        }
    }

    fn before(&self, slot: usize) -> State {
        self.slots[slot].fmu.inst().state()
    }

    /// Get of a type without variables: a success means an empty call.
    unsafe fn get_none<T>(&mut self, f: GetFn<T>, c: fmi3Instance) -> Outcome {
        let v = self.foreign_refs();
        let nv = self.n_values(v.len());
        let mut buf = vec![0u64; v.len().max(nv).max(1)];
        let p = out_or_null(&mut self.rng, &mut buf) as *mut T;
        let s = f(c, maybe_null(&mut self.rng, &v), v.len(), p, nv);
        self.note = format!("{v:?}, nValues {nv}");
        assert!(
            s != OK || (v.is_empty() && nv == 0),
            "a value of a type the FMU has no variables of: {}",
            self.note
        );
        Outcome::of(s)
    }

    /// Set of a type without variables; `fill` is each value's bits (a string pointer for
    /// fmi3SetString).
    unsafe fn set_none<T>(&mut self, f: SetFn<T>, c: fmi3Instance, fill: u64) -> Outcome {
        let v = self.foreign_refs();
        let nv = self.n_values(v.len());
        let buf = vec![fill; v.len().max(nv).max(1)];
        let p = maybe_null(&mut self.rng, &buf) as *const T;
        let s = f(c, maybe_null(&mut self.rng, &v), v.len(), p, nv);
        self.note = format!("{v:?}, nValues {nv}");
        assert!(
            s != OK || (v.is_empty() && nv == 0),
            "set a type the FMU has no variables of: {}",
            self.note
        );
        Outcome::of(s)
    }

    /// A clock, interval or shift function: `n` value references and arrays of `n` (or NULL).
    fn clock_args(&mut self) -> (Vec<u32>, Vec<u64>) {
        let v = self.foreign_refs();
        let buf = vec![0u64; v.len().max(1)];
        (v, buf)
    }

    /// Performs `func` on `c` (the instance of `slot`, or NULL) with random arguments.
    pub fn call(&mut self, func: &'static str, slot: usize, c: fmi3Instance) -> Outcome {
        unsafe { self.call_unsafe(func, slot, c) }
    }

    unsafe fn call_unsafe(&mut self, func: &'static str, slot: usize, c: fmi3Instance) -> Outcome {
        let before = self.before(slot);
        match func {
            "fmi3SetDebugLogging" => self.set_debug_logging(slot, c),
            "fmi3EnterInitializationMode" => {
                let start = if self.rng.chance(0.9) {
                    self.rng.pick(&[0.0, 0.0, 1.5, -2.0])
                } else {
                    real_for(&mut self.rng, u32::MAX)
                };
                let stop_defined = self.rng.chance(0.5);
                let stop = if self.rng.chance(0.8) {
                    start + 10.0
                } else {
                    real_for(&mut self.rng, u32::MAX)
                };
                let tolerance = self.rng.pick(&[1e-4, 0.0, -1.0, f64::NAN]);
                self.note = format!("start {start:e}, stop {stop:e} defined {stop_defined}");
                let s = fmi3EnterInitializationMode(
                    c,
                    self.rng.chance(0.5) as u8,
                    tolerance,
                    start,
                    stop_defined as u8,
                    stop,
                );
                if s == OK {
                    self.slots[slot].stop = Some(stop_defined.then_some(stop));
                }
                Outcome::of(s)
            }
            "fmi3ExitInitializationMode" => Outcome::of(fmi3ExitInitializationMode(c)),
            "fmi3EnterEventMode" => Outcome::of(fmi3EnterEventMode(c)),
            "fmi3Terminate" => Outcome::of(fmi3Terminate(c)),
            "fmi3Reset" => {
                let s = fmi3Reset(c);
                if s == OK {
                    let sl = &mut self.slots[slot];
                    sl.stop = Some(None);
                    sl.logging = sl.logging.after_reset(sl.logging_at_instantiation);
                }
                Outcome::of(s)
            }
            "fmi3GetFloat64" => {
                let v = self.refs(VarType::Real);
                let nv = self.n_values(v.len());
                let mut out = vec![f64::NAN; v.len().max(nv)];
                let p = out_or_null(&mut self.rng, &mut out);
                let s = fmi3GetFloat64(c, maybe_null(&mut self.rng, &v), v.len(), p, nv);
                self.note = format!("{v:?}, nValues {nv}");
                if s == OK || s == WARNING {
                    assert_eq!(nv, v.len(), "fmi3GetFloat64 accepted nValues {nv} for {v:?}");
                    let time = self.slots[slot].fmu.inst().time();
                    for (&r, &x) in v.iter().zip(&out) {
                        assert!(of_type(r, VarType::Real), "fmi3GetFloat64 of value reference {r}");
                        let fine = if r == TIME_VR {
                            x == time
                        } else {
                            valid_real_output(r, x)
                        };
                        assert!(
                            fine,
                            "fmi3GetFloat64 returned {out:?} for {v:?} in {before:?}; last calls:\n  {}",
                            self.slots[slot].history.last(60)
                        );
                    }
                }
                Outcome::of(s)
            }
            "fmi3GetInt32" => {
                let v = self.refs(VarType::Integer);
                let nv = self.n_values(v.len());
                let mut out = vec![0i32; v.len().max(nv)];
                let p = out_or_null(&mut self.rng, &mut out);
                let s = fmi3GetInt32(c, maybe_null(&mut self.rng, &v), v.len(), p, nv);
                self.note = format!("{v:?}, nValues {nv}");
                if s == OK || s == WARNING {
                    assert_eq!(nv, v.len(), "fmi3GetInt32 accepted nValues {nv}");
                    assert!(
                        v.iter().all(|&r| of_type(r, VarType::Integer)),
                        "fmi3GetInt32 of {v:?}"
                    );
                }
                Outcome::of(s)
            }
            "fmi3GetBoolean" => {
                let v = self.refs(VarType::Boolean);
                let nv = self.n_values(v.len());
                let mut out = vec![0xaau8; v.len().max(nv)];
                let p = out_or_null(&mut self.rng, &mut out);
                let s = fmi3GetBoolean(c, maybe_null(&mut self.rng, &v), v.len(), p, nv);
                self.note = format!("{v:?}, nValues {nv}");
                if s == OK || s == WARNING {
                    assert_eq!(nv, v.len(), "fmi3GetBoolean accepted nValues {nv}");
                    assert!(
                        v.iter().all(|&r| of_type(r, VarType::Boolean)),
                        "fmi3GetBoolean of {v:?}"
                    );
                    assert!(
                        out[..nv].iter().all(|&b| b <= 1),
                        "fmi3GetBoolean returned {out:?}"
                    );
                }
                Outcome::of(s)
            }
            "fmi3SetFloat64" => {
                let v = self.refs(VarType::Real);
                let x: Vec<f64> = v.iter().map(|&r| real_for(&mut self.rng, r)).collect();
                self.set_checked(c, v, x, VarType::Real, before, |c, r, n, x, m| {
                    fmi3SetFloat64(c, r, n, x, m)
                })
            }
            "fmi3SetInt32" => {
                let v = self.refs(VarType::Integer);
                let x: Vec<i32> = v.iter().map(|_| int_for(&mut self.rng)).collect();
                self.set_checked(c, v, x, VarType::Integer, before, |c, r, n, x, m| {
                    fmi3SetInt32(c, r, n, x, m)
                })
            }
            "fmi3SetBoolean" => {
                // Mostly the settable ones, some outputs (refused by causality), some others.
                let v = value_refs(&mut self.rng, &self.vrs.settable_boolean, &self.vrs.boolean);
                let x: Vec<u8> = v.iter().map(|_| self.rng.pick(&[0u8, 1, 1, 2, 255])).collect();
                self.set_checked(c, v, x, VarType::Boolean, before, |c, r, n, x, m| {
                    fmi3SetBoolean(c, r, n, x, m)
                })
            }
            "fmi3GetFloat32" => self.get_none(fmi3GetFloat32, c),
            "fmi3GetInt8" => self.get_none(fmi3GetInt8, c),
            "fmi3GetUInt8" => self.get_none(fmi3GetUInt8, c),
            "fmi3GetInt16" => self.get_none(fmi3GetInt16, c),
            "fmi3GetUInt16" => self.get_none(fmi3GetUInt16, c),
            "fmi3GetUInt32" => self.get_none(fmi3GetUInt32, c),
            "fmi3GetInt64" => self.get_none(fmi3GetInt64, c),
            "fmi3GetUInt64" => self.get_none(fmi3GetUInt64, c),
            "fmi3GetString" => self.get_none(fmi3GetString, c),
            "fmi3SetFloat32" => self.set_none(fmi3SetFloat32, c, 0),
            "fmi3SetInt8" => self.set_none(fmi3SetInt8, c, 0),
            "fmi3SetUInt8" => self.set_none(fmi3SetUInt8, c, 0),
            "fmi3SetInt16" => self.set_none(fmi3SetInt16, c, 0),
            "fmi3SetUInt16" => self.set_none(fmi3SetUInt16, c, 0),
            "fmi3SetUInt32" => self.set_none(fmi3SetUInt32, c, 0),
            "fmi3SetInt64" => self.set_none(fmi3SetInt64, c, 0),
            "fmi3SetUInt64" => self.set_none(fmi3SetUInt64, c, 0),
            "fmi3SetString" => self.set_none(fmi3SetString, c, c"s".as_ptr() as u64),
            "fmi3GetBinary" => {
                let v = self.foreign_refs();
                let nv = self.n_values(v.len());
                let mut sizes = vec![0usize; v.len().max(nv).max(1)];
                let mut values = vec![ptr::null::<u8>(); sizes.len()];
                let s = fmi3GetBinary(
                    c,
                    maybe_null(&mut self.rng, &v),
                    v.len(),
                    sizes.as_mut_ptr(),
                    values.as_mut_ptr(),
                    nv,
                );
                assert!(s != OK || (v.is_empty() && nv == 0), "fmi3GetBinary of {v:?}");
                Outcome::of(s)
            }
            "fmi3SetBinary" => {
                let v = self.foreign_refs();
                let nv = self.n_values(v.len());
                let bytes = [1u8, 2, 3];
                let sizes = vec![bytes.len(); v.len().max(nv).max(1)];
                let values = vec![bytes.as_ptr(); sizes.len()];
                let s = fmi3SetBinary(
                    c,
                    maybe_null(&mut self.rng, &v),
                    v.len(),
                    sizes.as_ptr(),
                    values.as_ptr(),
                    nv,
                );
                assert!(s != OK || (v.is_empty() && nv == 0), "fmi3SetBinary of {v:?}");
                Outcome::of(s)
            }
            "fmi3GetClock" => {
                let (v, mut b) = self.clock_args();
                Outcome::of(fmi3GetClock(c, v.as_ptr(), v.len(), b.as_mut_ptr() as *mut u8))
            }
            "fmi3SetClock" => {
                let (v, b) = self.clock_args();
                Outcome::of(fmi3SetClock(c, v.as_ptr(), v.len(), b.as_ptr() as *const u8))
            }
            "fmi3GetIntervalDecimal" => {
                let (v, mut b) = self.clock_args();
                let mut q = vec![0i32; b.len()];
                Outcome::of(fmi3GetIntervalDecimal(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_mut_ptr() as *mut f64,
                    q.as_mut_ptr(),
                ))
            }
            "fmi3GetIntervalFraction" => {
                let (v, mut b) = self.clock_args();
                let (mut r, mut q) = (b.clone(), vec![0i32; b.len()]);
                Outcome::of(fmi3GetIntervalFraction(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_mut_ptr(),
                    r.as_mut_ptr(),
                    q.as_mut_ptr(),
                ))
            }
            "fmi3GetShiftDecimal" => {
                let (v, mut b) = self.clock_args();
                Outcome::of(fmi3GetShiftDecimal(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_mut_ptr() as *mut f64,
                ))
            }
            "fmi3GetShiftFraction" => {
                let (v, mut b) = self.clock_args();
                let mut r = b.clone();
                Outcome::of(fmi3GetShiftFraction(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_mut_ptr(),
                    r.as_mut_ptr(),
                ))
            }
            "fmi3SetIntervalDecimal" => {
                let (v, b) = self.clock_args();
                Outcome::of(fmi3SetIntervalDecimal(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_ptr() as *const f64,
                ))
            }
            "fmi3SetIntervalFraction" => {
                let (v, b) = self.clock_args();
                Outcome::of(fmi3SetIntervalFraction(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_ptr(),
                    b.as_ptr(),
                ))
            }
            "fmi3SetShiftDecimal" => {
                let (v, b) = self.clock_args();
                Outcome::of(fmi3SetShiftDecimal(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_ptr() as *const f64,
                ))
            }
            "fmi3SetShiftFraction" => {
                let (v, b) = self.clock_args();
                Outcome::of(fmi3SetShiftFraction(
                    c,
                    v.as_ptr(),
                    v.len(),
                    b.as_ptr(),
                    b.as_ptr(),
                ))
            }
            "fmi3GetNumberOfVariableDependencies" => {
                let r = self.rng.pick(&[vr("F"), vr("zeta_1"), 99_999]);
                let mut n = 0usize;
                let p = out_or_null(&mut self.rng, std::slice::from_mut(&mut n));
                Outcome::of(fmi3GetNumberOfVariableDependencies(c, r, p))
            }
            "fmi3GetVariableDependencies" => {
                let n = self.rng.pick(&[0usize, 1, 6]);
                let (mut e, mut i, mut d) =
                    (vec![0usize; n.max(1)], vec![0u32; n.max(1)], vec![0i32; n.max(1)]);
                let mut f = e.clone();
                Outcome::of(fmi3GetVariableDependencies(
                    c,
                    vr("F"),
                    e.as_mut_ptr(),
                    i.as_mut_ptr(),
                    f.as_mut_ptr(),
                    d.as_mut_ptr(),
                    n,
                ))
            }
            "fmi3GetFMUState"
            | "fmi3SetFMUState"
            | "fmi3FreeFMUState"
            | "fmi3SerializedFMUStateSize"
            | "fmi3SerializeFMUState"
            | "fmi3DeserializeFMUState" => self.fmu_state_call(func, slot, c, before),
            "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
                let u = self.refs(VarType::Real);
                let k = self.refs(VarType::Real);
                let seed = vec![1.0; k.len().max(1)];
                let mut out = vec![0.0; u.len().max(1)];
                let f = if func == "fmi3GetDirectionalDerivative" {
                    fmi3GetDirectionalDerivative
                } else {
                    fmi3GetAdjointDerivative
                };
                Outcome::of(f(
                    c,
                    u.as_ptr(),
                    u.len(),
                    k.as_ptr(),
                    k.len(),
                    seed.as_ptr(),
                    k.len(),
                    out.as_mut_ptr(),
                    u.len(),
                ))
            }
            "fmi3EnterConfigurationMode" => Outcome::of(fmi3EnterConfigurationMode(c)),
            "fmi3ExitConfigurationMode" => Outcome::of(fmi3ExitConfigurationMode(c)),
            "fmi3EvaluateDiscreteStates" => Outcome::of(fmi3EvaluateDiscreteStates(c)),
            "fmi3UpdateDiscreteStates" => {
                let mut b = [0u8; 5];
                let mut t = 0.0;
                let [p0, p1, p2, p3, p4] = b.each_mut().map(|x| x as *mut u8);
                let pt = out_or_null(&mut self.rng, std::slice::from_mut(&mut t));
                Outcome::of(fmi3UpdateDiscreteStates(c, p0, p1, p2, p3, p4, pt))
            }
            "fmi3EnterStepMode" => Outcome::of(fmi3EnterStepMode(c)),
            "fmi3GetOutputDerivatives" => {
                let v = self.refs(VarType::Real);
                let orders: Vec<i32> = v.iter().map(|_| self.rng.pick(&[1, 1, 0, 2, -1])).collect();
                let nv = self.n_values(v.len());
                let mut out = vec![0.0; v.len().max(nv).max(1)];
                let s = fmi3GetOutputDerivatives(
                    c,
                    maybe_null(&mut self.rng, &v),
                    v.len(),
                    maybe_null(&mut self.rng, &orders),
                    out.as_mut_ptr(),
                    nv,
                );
                // maxOutputDerivativeOrder = 0: no output has a derivative to give.
                assert!(s != OK || v.is_empty(), "fmi3GetOutputDerivatives of {v:?}");
                Outcome::of(s)
            }
            "fmi3DoStep" => self.do_step(slot, c),
            "fmi3EnterContinuousTimeMode" => Outcome::of(fmi3EnterContinuousTimeMode(c)),
            "fmi3CompletedIntegratorStep" => {
                let (mut a, mut b) = (0u8, 0u8);
                Outcome::of(fmi3CompletedIntegratorStep(
                    c,
                    self.rng.chance(0.5) as u8,
                    &mut a,
                    &mut b,
                ))
            }
            "fmi3SetTime" => Outcome::of(fmi3SetTime(c, real_for(&mut self.rng, u32::MAX))),
            "fmi3SetContinuousStates" => {
                let x = vec![0.0; 18];
                let n = self.rng.pick(&[0usize, 18]);
                Outcome::of(fmi3SetContinuousStates(c, maybe_null(&mut self.rng, &x), n))
            }
            "fmi3GetContinuousStateDerivatives"
            | "fmi3GetEventIndicators"
            | "fmi3GetContinuousStates"
            | "fmi3GetNominalsOfContinuousStates" => {
                let mut x = vec![0.0; 18];
                let n = self.rng.pick(&[0usize, 18]);
                let p = out_or_null(&mut self.rng, &mut x);
                let f = match func {
                    "fmi3GetContinuousStateDerivatives" => fmi3GetContinuousStateDerivatives,
                    "fmi3GetEventIndicators" => fmi3GetEventIndicators,
                    "fmi3GetContinuousStates" => fmi3GetContinuousStates,
                    _ => fmi3GetNominalsOfContinuousStates,
                };
                Outcome::of(f(c, p, n))
            }
            "fmi3GetNumberOfEventIndicators" | "fmi3GetNumberOfContinuousStates" => {
                let mut n = 0usize;
                let p = out_or_null(&mut self.rng, std::slice::from_mut(&mut n));
                let f = if func == "fmi3GetNumberOfEventIndicators" {
                    fmi3GetNumberOfEventIndicators
                } else {
                    fmi3GetNumberOfContinuousStates
                };
                Outcome::of(f(c, p))
            }
            "fmi3ActivateModelPartition" => {
                let t = self.slots[slot].fmu.inst().time();
                Outcome::of(fmi3ActivateModelPartition(c, self.rng.below(4000) as u32, t))
            }
            other => panic!("no call for {other}"),
        }
    }

    /// fmi3Set{Float64,Int32,Boolean}: a success means scalars of the type, each settable in
    /// the state the call was made in.
    unsafe fn set_checked<T: std::fmt::Debug + Clone>(
        &mut self,
        c: fmi3Instance,
        v: Vec<u32>,
        mut x: Vec<T>,
        ty: VarType,
        before: State,
        f: impl Fn(fmi3Instance, *const u32, usize, *const T, usize) -> fmi3Status,
    ) -> Outcome {
        let nv = self.n_values(v.len());
        if let Some(last) = x.last().cloned() {
            x.resize(nv.max(x.len()), last);
        }
        self.note = format!("{v:?}, {x:?}, nValues {nv}");
        let s = f(
            c,
            maybe_null(&mut self.rng, &v),
            v.len(),
            maybe_null(&mut self.rng, &x),
            nv,
        );
        if s == OK || s == WARNING {
            assert_eq!(nv, v.len(), "set accepted nValues {nv}: {}", self.note);
            for &r in &v {
                assert!(
                    settable(r, ty, before),
                    "set value reference {r} in {before:?}: {}",
                    self.note
                );
            }
        }
        Outcome::of(s)
    }

    unsafe fn set_debug_logging(&mut self, slot: usize, c: fmi3Instance) -> Outcome {
        let names = categories(&mut self.rng, &[c"log#1#".as_ptr()]);
        let n = names.len();
        let on = self.rng.chance(0.6);
        let p = if n == 0 && self.rng.chance(0.5) {
            ptr::null()
        } else {
            maybe_null(&mut self.rng, &names)
        };
        let s = fmi3SetDebugLogging(c, on as u8, n, p);
        if s != OK {
            // A refused call changes nothing: every name is checked before any is applied.
            return Outcome::of(s);
        }
        let texts: Vec<Option<&str>> = names
            .iter()
            .map(|&q| (!q.is_null()).then(|| CStr::from_ptr(q).to_str().ok()).flatten())
            .collect();
        let known = kingpin::fmi::model_description::LOG_CATEGORIES.map(|(n, _)| n);
        assert!(
            n == 0 || (!p.is_null() && texts.iter().all(|t| t.is_some_and(|t| known.contains(&t)))),
            "fmi3SetDebugLogging accepted the categories {texts:?}"
        );
        let sl = &mut self.slots[slot];
        if sl.logging_at_instantiation.errors == Some(false) {
            return Outcome::of(s); // no logger: nothing is ever logged
        }
        let l = &mut sl.logging;
        if n == 0 {
            // "loggingOn applies to all log categories"; errors are logged regardless.
            l.calls = Some(on);
            l.warnings = Some(on);
            if on {
                l.errors = Some(true);
            }
        }
        for t in texts.into_iter().flatten() {
            match t {
                "logStatusError" => l.errors = Some(on),
                "logStatusWarning" => l.warnings = Some(on),
                _ => l.calls = Some(on),
            }
        }
        Outcome::of(s)
    }

    unsafe fn do_step(&mut self, slot: usize, c: fmi3Instance) -> Outcome {
        let now = self.slots[slot].fmu.inst().time();
        let (t, h) = step_args(&mut self.rng, now);
        self.note = format!("t {t:e} (FMU {now:e}), h {h:e}");
        let (mut event, mut terminate, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        let pe = out_or_null(&mut self.rng, std::slice::from_mut(&mut event));
        let pt = out_or_null(&mut self.rng, std::slice::from_mut(&mut terminate));
        let pr = out_or_null(&mut self.rng, std::slice::from_mut(&mut early));
        let pl = out_or_null(&mut self.rng, std::slice::from_mut(&mut last));
        let s = fmi3DoStep(c, t, h, self.rng.chance(0.5) as u8, pe, pt, pr, pl);
        if s == OK || s == WARNING {
            let sl = &self.slots[slot];
            let time = sl.fmu.inst().time();
            // communicationStepSize must be > 0 (§4.2.1); illegal arguments give fmi3Error.
            assert!(
                h > 0.0 && h.is_finite() && t.is_finite(),
                "fmi3DoStep accepted {}",
                self.note
            );
            // eventHandlingNeeded only with eventModeUsed; earlyReturn only if allowed.
            assert_eq!(event, 0, "eventHandlingNeeded without event mode: {}", self.note);
            assert!(
                early == 0 || sl.early_return_allowed,
                "earlyReturn not allowed: {}",
                self.note
            );
            assert!(terminate <= 1, "terminateSimulation = {terminate}");
            assert_eq!(
                last.to_bits(),
                time.to_bits(),
                "lastSuccessfulTime is not the FMU's time"
            );
            // The step goes from the communication point t (within the FMU's tolerance of its
            // time) to at most t + h, and forward: t + h == t is refused (below resolution).
            assert!(
                t < time && time <= t + h,
                "fmi3DoStep ended at {time:e}: {}",
                self.note
            );
            // "If the environment tries to compute past stopTime, the FMU has to return fmi3Error."
            if let Some(Some(stop)) = sl.stop {
                assert!(
                    t + h <= stop + 1e-6 * stop.abs().max(1.0),
                    "fmi3DoStep computed past stopTime {stop}: {}",
                    self.note
                );
            }
        }
        Outcome::of(s)
    }
}
