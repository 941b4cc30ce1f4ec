//! State-machine fuzzer of the FMI 3.0 edge, the twin of the FMI 2 one
//! (`tests/fmi2/fuzz.rs`): random sequences of all 70 functions that take an instance
//! (`fuzz_calls.rs`, `fuzz_fmu_state.rs`), with random arguments (valid, wrong, NULL, NaN/Inf, unknown value
//! references, wrong nValues, mutated serialized states and FMI 2 ones, other instances' and junk
//! FMU-state pointers), instantiation (also refused, and of the other interface types) and
//! fmi3FreeInstance, on up to 4 instances, with injected panics and forced states.
//!
//! After every call an oracle written from the standard checks: a valid status (never
//! fmi3Fatal); what the state table (`state_table::expect`, FMI 3.0 §2.3/§4.2) says: a forbidden
//! call returns fmi3Error with "Illegal call sequence", every fmi3Error moves to Terminated
//! (§2.3.1), a success (fmi3OK/fmi3Warning) takes the standard's transition, fmi3Discard keeps the
//! state; an injected panic gives fmi3Error and Terminated; every error is logged naming the
//! function while error logging is on, a warning while warnings are on, and nothing from a
//! category that is off (§2.3.1 loggingOn, fmi3SetDebugLogging); a message reaches only its own
//! instance's environment; per function, what a success implies (values of the right type and
//! finite, scalars, a settable variable in this state, h > 0, not past stopTime, FMU states only
//! of this instance, *FMUState set to NULL by fmi3FreeFMUState, ...). A crash or memory error ends
//! the process (the long run goes under AddressSanitizer, see docs/robustness.md).
//!
//! Short run (part of `cargo test`): `fuzz_short`. Long run: `fuzz_long`, ignored by default,
//! sized by KINGPIN_FUZZ_CALLS and KINGPIN_FUZZ_SEED.

use super::state_table::{expect, functions, next_state, state_name, Expect, STATES};
use crate::fmu_harness::*;
use crate::fuzz_support::fmi::*;
use crate::fuzz_support::Rng;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;
use kingpin::fmi::model_description::LOG_CATEGORIES;
use std::ffi::{c_void, CStr, CString};
use std::ptr;

/// The normal life cycle gets extra weight so that Step Mode is reached often.
const LIFECYCLE: [&str; 8] = [
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3DoStep",
    "fmi3DoStep",
    "fmi3SetFloat64",
    "fmi3GetFloat64",
    "fmi3GetFMUState",
    "fmi3SerializeFMUState",
];

/// The calls that carry an instance on from `state`: every fmi3Error sends it to Terminated
/// (§2.3.1), so without these a random walk would hardly stay in Step Mode; fmi3Reset and
/// fmi3SetFMUState bring it back.
fn onward(state: State) -> &'static [&'static str] {
    match state {
        State::Instantiated => &[
            "fmi3EnterInitializationMode",
            "fmi3EnterInitializationMode",
            "fmi3GetFMUState",
        ],
        State::InitializationMode => &[
            "fmi3ExitInitializationMode",
            "fmi3ExitInitializationMode",
            "fmi3GetFloat64",
        ],
        State::StepMode => &[
            "fmi3DoStep",
            "fmi3DoStep",
            "fmi3DoStep",
            "fmi3GetFloat64",
            "fmi3GetFMUState",
        ],
        _ => &["fmi3Reset", "fmi3SetFMUState", "fmi3SetFMUState"],
    }
}

/// What an FMU state holds that the oracle needs: the state-machine state, and the stopTime
/// (`None` when not known, for a mutated blob the FMU accepted).
#[derive(Debug, Clone, Copy)]
pub(super) struct Held {
    pub state: State,
    pub stop: Option<Option<f64>>,
}

/// Which log categories are on (§2.3.1 loggingOn, fmi3SetDebugLogging); `None`: not known.
#[derive(Debug, Clone, Copy)]
pub(super) struct Logging {
    pub errors: Option<bool>,
    pub warnings: Option<bool>,
    pub calls: Option<bool>,
}

impl Logging {
    fn from_instantiation(logger: bool, logging_on: bool) -> Logging {
        Logging {
            errors: Some(logger),
            warnings: Some(logger && logging_on),
            calls: Some(logger && logging_on),
        }
    }

    /// fmi3Reset "goes into the same state as if fmi3Instantiate would have been called": the
    /// categories are either kept or back to those of the instantiation, so only what both
    /// agree on is known.
    pub fn after_reset(self, at_instantiation: Logging) -> Logging {
        let agree = |a: Option<bool>, b: Option<bool>| if a == b { a } else { None };
        Logging {
            errors: agree(self.errors, at_instantiation.errors),
            warnings: agree(self.warnings, at_instantiation.warnings),
            calls: agree(self.calls, at_instantiation.calls),
        }
    }
}

pub(super) struct Slot {
    pub fmu: Fmu3,
    /// FMU states handed out by this instance, with what they hold.
    pub states: Vec<(fmi3FMUState, Held)>,
    pub history: History,
    pub logging: Logging,
    pub logging_at_instantiation: Logging,
    /// The stopTime of the current experiment (`Some(None)`: none; `None`: not known).
    pub stop: Option<Option<f64>>,
    pub early_return_allowed: bool,
}

pub(super) struct Fuzzer {
    pub rng: Rng,
    pub slots: Vec<Slot>,
    pub blobs: Blobs<Held>,
    /// A state serialized by the FMI 2 edition: FMI 3 must refuse it.
    pub fmi2_blob: Vec<u8>,
    pub stats: Stats,
    pub vrs: ValueRefs,
    pub junk: Box<[u64; 16]>,
    next_name: u64,
    /// Arguments of the current call, for the history printed when a check fails.
    pub note: String,
}

/// What a call returned, and where a success moves the instance when that is not the table's
/// transition (fmi3SetFMUState: the state the FMU state holds).
pub(super) struct Outcome {
    pub status: fmi3Status,
    pub next: Option<State>,
}

impl Outcome {
    pub fn of(status: fmi3Status) -> Outcome {
        Outcome { status, next: None }
    }
}

/// The states the FMU never enters by itself; the fuzzer forces them, as the state table does.
const FORCED: [State; 4] = [
    State::ConfigurationMode,
    State::ReconfigurationMode,
    State::EventMode,
    State::IntermediateUpdateMode,
];

unsafe extern "C" fn never_called(
    _: *mut c_void,
    _: f64,
    _: u8,
    _: u8,
    _: u8,
    _: u8,
    _: *mut u8,
    _: *mut f64,
) {
    eprintln!("intermediateUpdate called by an FMU with providesIntermediateUpdate = false");
    std::process::abort();
}

impl Fuzzer {
    /// A state pointer for `slot`: its own (mostly), NULL, another instance's, or junk.
    pub fn state_arg(&mut self, slot: usize) -> (fmi3FMUState, bool) {
        let junk = self.junk.as_mut_ptr() as fmi3FMUState;
        state_arg(
            &mut self.rng,
            slot,
            self.slots.iter().map(|s| s.states.as_slice()),
            junk,
        )
    }

    /// fmi3InstantiateCoSimulation with random arguments (now and then the other interface
    /// types, which this FMU refuses).
    fn instantiate(&mut self) {
        self.stats.calls += 1;
        let log = Box::<Log>::default();
        let env = &*log as *const Log as *mut c_void;
        let with_logger = !self.rng.chance(0.02);
        let logger = with_logger.then_some(log_message as fmi3LogMessageCallback);
        let token = guid_c();
        let wrong = CString::new("{wrong}").unwrap();
        let name = CString::new(format!("fuzz3 {} %s#{}#", self.next_name, self.rng.below(100))).unwrap();
        self.next_name += 1;
        let name_arg = if self.rng.chance(0.05) {
            self.rng.pick(&[c"".as_ptr(), ptr::null()])
        } else {
            name.as_ptr()
        };
        let token_arg = if self.rng.chance(0.05) {
            self.rng.pick(&[wrong.as_ptr(), ptr::null()])
        } else {
            token.as_ptr()
        };
        let resources = self.rng.pick(&[
            c"file:///tmp/a%20b/resources".as_ptr(),
            c"".as_ptr(),
            c"relative/path".as_ptr(),
            ptr::null(),
        ]);
        let logging_on = self.rng.chance(0.3);
        let (visible, event_mode, early) =
            (self.rng.chance(0.5), self.rng.chance(0.05), self.rng.chance(0.3));
        let required = [vr("zeta_1")];
        let (req, n_req) = if self.rng.chance(0.5) {
            (ptr::null(), 0)
        } else {
            (required.as_ptr(), 0)
        };
        let update = self
            .rng
            .chance(0.5)
            .then_some(never_called as fmi3IntermediateUpdateCallback);
        let kind = self.rng.below(50);
        let c = unsafe {
            match kind {
                0 => fmi3InstantiateModelExchange(
                    name_arg,
                    token_arg,
                    resources,
                    visible as u8,
                    logging_on as u8,
                    env,
                    logger,
                ),
                1 => fmi3InstantiateScheduledExecution(
                    name_arg,
                    token_arg,
                    resources,
                    visible as u8,
                    logging_on as u8,
                    env,
                    logger,
                    None,
                    None,
                    None,
                ),
                _ => fmi3InstantiateCoSimulation(
                    name_arg,
                    token_arg,
                    resources,
                    visible as u8,
                    logging_on as u8,
                    event_mode as u8,
                    early as u8,
                    req,
                    n_req,
                    env,
                    logger,
                    update,
                ),
            }
        };
        // §2.3.1: a name, the token of this binary; eventModeUsed needs hasEventMode.
        let valid = kind >= 2 && name_arg == name.as_ptr() && token_arg == token.as_ptr() && !event_mode;
        let entries = log.take();
        assert!(
            entries.iter().all(|e| !e.message.replace("##", "").contains('#')),
            "an unescaped '#': {entries:?}"
        );
        assert_eq!(
            !c.is_null(),
            valid,
            "instantiation (kind {kind}, event mode {event_mode}): {entries:?}"
        );
        if c.is_null() {
            self.stats.refused_instantiations += 1;
            // A NULL return counts as fmi3Error for logging (§2.2.4).
            if with_logger {
                assert!(
                    entries
                        .iter()
                        .any(|e| e.status == ERROR && e.message.starts_with("fmi3Instantiate")),
                    "refusal not logged: {entries:?}"
                );
            }
            return;
        }
        self.stats.instances += 1;
        let fmu = Fmu3 {
            c,
            log,
            name,
            keep: (),
        };
        assert_eq!(fmu.inst().state(), State::Instantiated);
        let logging = Logging::from_instantiation(with_logger, logging_on);
        self.slots.push(Slot {
            fmu,
            states: Vec::new(),
            history: History::default(),
            logging,
            logging_at_instantiation: logging,
            stop: Some(None),
            early_return_allowed: early,
        });
    }

    fn free_instance(&mut self, slot: usize) {
        let mut s = self.slots.swap_remove(slot);
        s.fmu.inst().panic_in = None;
        // Half of the time the states are freed first, otherwise fmi3FreeInstance must (FMU
        // state functions are allowed in every state).
        if self.rng.chance(0.5) {
            for (mut st, _) in s.states.drain(..) {
                assert_eq!(unsafe { fmi3FreeFMUState(s.fmu.c, &mut st) }, OK);
                assert!(st.is_null());
            }
        }
        if self.rng.chance(0.01) {
            s.fmu.inst().panic_in = Some("fmi3FreeInstance");
            self.stats.panics += 1;
        }
        self.stats.calls += 1;
        drop(s); // fmi3FreeInstance
    }

    /// Calls without an instance: fmi3GetVersion, and any function with a NULL instance.
    fn without_instance(&mut self, func: &'static str, slot: usize) {
        self.stats.calls += 1;
        if self.rng.chance(0.2) {
            let v = unsafe { CStr::from_ptr(fmi3GetVersion()) };
            assert_eq!(v.to_str(), Ok("3.0"));
            return;
        }
        let s = self.call(func, slot, ptr::null_mut()).status;
        assert_eq!(s, ERROR, "{func} with a NULL instance");
        for sl in &self.slots {
            assert!(sl.fmu.log.take().is_empty(), "{func} with a NULL instance logged");
        }
    }

    /// The oracle after a call of `func` on `slot` (see the module comment).
    fn check(
        &mut self,
        func: &'static str,
        slot: usize,
        before: State,
        armed: bool,
        logging: Logging,
        out: Outcome,
    ) {
        let s = out.status;
        for (i, other) in self.slots.iter().enumerate() {
            if i != slot {
                let stray = other.fmu.log.take();
                assert!(
                    stray.is_empty(),
                    "{func} on instance {slot} logged to instance {i}: {stray:?}"
                );
            }
        }
        let sl = &mut self.slots[slot];
        sl.history
            .push(format!("{func}({}) in {before:?} -> {s}", self.note));
        let after = sl.fmu.inst().state();
        let log = sl.fmu.log.take();
        self.stats.count(func, state_name(before), s);
        let history = &sl.history;
        let ctx = || context(func, &before, s, &after, &log, history);
        assert!(
            matches!(s, OK | WARNING | DISCARD | ERROR),
            "invalid status: {}",
            ctx()
        );
        let known = LOG_CATEGORIES.map(|(n, _)| n);
        for e in &log {
            assert!(
                known.contains(&e.category.as_str()),
                "unknown category: {}",
                ctx()
            );
            // "#" is the messages' escape character (§2.3.1); this FMU references no variable
            // as "#<vr>#", so every "#" (from importer text) must come doubled.
            assert!(
                !e.message.replace("##", "").contains('#'),
                "an unescaped '#': {}",
                ctx()
            );
            let on = match e.category.as_str() {
                "logStatusError" => {
                    assert_eq!(e.status, ERROR, "{}", ctx());
                    continue;
                }
                "logStatusWarning" => logging.warnings,
                _ => logging.calls,
            };
            assert!(on != Some(false), "logged from a category that is off: {}", ctx());
        }
        let errors: Vec<&str> = log
            .iter()
            .filter(|e| e.status == ERROR)
            .map(|e| e.message.as_str())
            .collect();
        let error_logged =
            |what: &dyn Fn(&str) -> bool| logging.errors != Some(true) || errors.iter().any(|m| what(m));
        if armed {
            sl.fmu.inst().panic_in = None;
            assert_eq!(s, ERROR, "injected panic: {}", ctx());
            assert_eq!(after, State::Terminated, "injected panic: {}", ctx());
            let panic = format!("{func}: internal error (panic");
            assert!(
                error_logged(&|m| m.starts_with(&panic)),
                "panic not logged: {}",
                ctx()
            );
            return;
        }
        // "<function>: <why>", or "<function>(<variable>): <why>".
        let named = |m: &str| {
            m.strip_prefix(func)
                .is_some_and(|r| r.starts_with(": ") || r.starts_with('('))
        };
        let refused = |illegal: Option<bool>| {
            assert_eq!(s, ERROR, "not refused: {}", ctx());
            assert_eq!(
                after,
                State::Terminated,
                "an fmi3Error did not move to Terminated: {}",
                ctx()
            );
            let why = |m: &str| {
                named(m)
                    && match illegal {
                        Some(true) => m.starts_with(&format!(
                            "{func}: Illegal call sequence: called in state {}",
                            state_name(before)
                        )),
                        Some(false) => !m.contains("Illegal call sequence"),
                        None => true,
                    }
            };
            assert!(error_logged(&why), "refusal not logged as expected: {}", ctx());
        };
        match expect(func, before) {
            Expect::Illegal => refused(Some(true)),
            Expect::Unsupported => refused(Some(false)),
            Expect::Refused => refused(None),
            Expect::Allowed => match s {
                OK | WARNING => {
                    let want = out.next.unwrap_or_else(|| next_state(func, before));
                    assert_eq!(after, want, "wrong transition: {}", ctx());
                    if s == WARNING && logging.warnings == Some(true) {
                        assert!(
                            log.iter().any(|e| e.status == WARNING),
                            "fmi3Warning without a message: {}",
                            ctx()
                        );
                    }
                }
                DISCARD => assert_eq!(after, before, "fmi3Discard changed the state: {}", ctx()),
                _ => refused(None),
            },
        }
        self.stats.max_time = self.stats.max_time.max(sl.fmu.inst().time());
    }
}

/// The bytes of an FMU state serialized by the FMI 2 edition of the same binary.
fn fmi2_serialized_state() -> Vec<u8> {
    use kingpin::fmi::fmi2::exports::*;
    let a = Fmu2::initialized("fmi2", &[], &[], None);
    unsafe {
        let mut st: fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a.c, &mut st), fmi2OK);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(a.c, st, &mut n), fmi2OK);
        let mut b = vec![0 as fmi2Byte; n];
        assert_eq!(fmi2SerializeFMUstate(a.c, st, b.as_mut_ptr(), n), fmi2OK);
        b.iter().map(|&x| x as u8).collect()
    }
}

/// Every (function, state) pair.
fn pairs() -> usize {
    functions().len() * STATES.len()
}

impl Fuzz for Fuzzer {
    fn with_seed(seed: u64) -> Fuzzer {
        Fuzzer {
            rng: Rng::new(seed),
            slots: Vec::new(),
            blobs: Blobs::new(),
            fmi2_blob: fmi2_serialized_state(),
            stats: Stats::default(),
            vrs: ValueRefs::from_table(&[kingpin::fmi::fmi3::TIME_VR]),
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
        let all = functions();
        // A forced state is left by the first error, so any function is called in it at once.
        let forced = self.rng.chance(0.015);
        if forced {
            let state = self.rng.pick(&FORCED);
            self.slots[slot].fmu.inst().set_state(state);
            self.stats.forced += 1;
        }
        if self.rng.chance(0.002) {
            let f = self.rng.pick(&all);
            self.slots[slot].fmu.inst().panic_in = Some(f);
            self.stats.panics += 1;
        }
        let before = self.slots[slot].fmu.inst().state();
        let func = match self.rng.below(20) {
            _ if forced => self.rng.pick(&all),
            0..=6 => self.rng.pick(onward(before)),
            7..=9 => self.rng.pick(&LIFECYCLE),
            _ => self.rng.pick(&all),
        };
        if self.rng.chance(0.005) {
            self.without_instance(func, slot);
            return;
        }
        let armed = self.slots[slot].fmu.inst().panic_in == Some(func);
        // The categories in force during the call (fmi3SetDebugLogging changes them after).
        let logging = self.slots[slot].logging;
        self.note.clear();
        let c = self.slots[slot].fmu.c;
        let out = self.call(func, slot, c);
        self.check(func, slot, before, armed, logging, out);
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
    crate::fuzz_support::fmi::run::<Fuzzer>("fmi3 fuzz", seed, calls)
}

/// Functions that never succeed: those of things the FMU does not have.
fn never_ok(func: &str) -> bool {
    use super::state_table::{CLOCKS, OTHER_INTERFACE};
    OTHER_INTERFACE.contains(&func)
        || CLOCKS.contains(&func)
        || matches!(
            func,
            "fmi3EnterConfigurationMode"
                | "fmi3ExitConfigurationMode"
                | "fmi3EnterEventMode"
                | "fmi3EnterStepMode"
                | "fmi3GetDirectionalDerivative"
                | "fmi3GetAdjointDerivative"
                | "fmi3GetNumberOfVariableDependencies"
                | "fmi3GetVariableDependencies"
                | "fmi3EvaluateDiscreteStates"
                | "fmi3UpdateDiscreteStates"
        )
}

#[test]
fn fuzz_short() {
    let mut covered = std::collections::BTreeSet::new();
    for seed in [1u64, 2, 3] {
        let s = run(seed, 12_000);
        eprintln!("{}", s.summary("fmi3 fuzz", seed, pairs()));
        // The run must reach the interesting places, or it proves little.
        for f in functions() {
            if !never_ok(f) {
                assert!(s.ok(f) > 0, "seed {seed}: {f} never succeeded");
            }
        }
        for st in STATES {
            assert!(
                s.covered.iter().any(|(_, x)| *x == state_name(st)),
                "seed {seed}: state {st:?} never reached"
            );
        }
        assert!(
            s.by_status[0] > s.calls / 5 && s.by_status[3] > s.calls / 5,
            "seed {seed}: lopsided statuses"
        );
        covered.extend(s.covered);
    }
    assert!(
        covered.len() * 10 >= pairs() * 9,
        "the three seeds covered {} of {} (function, state) pairs",
        covered.len(),
        pairs()
    );
}

/// The long run: KINGPIN_FUZZ_CALLS calls (default 1e6) from KINGPIN_FUZZ_SEED (default 1).
#[test]
#[ignore]
fn fuzz_long() {
    long_run("fmi3 fuzz", pairs(), run);
}

/// Negative control for the sanitizer run (see `free_twice`).
#[test]
#[ignore]
fn sanitizer_control_double_free() {
    let fmu = Fmu3::new("control");
    unsafe { free_twice(fmu.c, fmi3FreeInstance) };
    std::mem::forget(fmu);
}
