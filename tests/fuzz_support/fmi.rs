//! The edition-neutral parts of the FMI state-machine fuzzers (`tests/fmi2/fuzz.rs` for
//! FMI 2, `tests/fmi3/fuzz.rs` for FMI 3). Both editions are one binary over one variable table
//! and one serialized-state format, so the random arguments, the FMU-state handles and blobs,
//! the coverage counters, the call history shown by a failing check, the hang watchdog and the
//! quiet hook for injected panics are the same; the calls, the state table and the transitions
//! stay with each edition.

use super::Rng;
use kingpin::fmi::variables::{table, Causality, VarType};
use std::collections::{BTreeMap, BTreeSet};
use std::ffi::{c_char, c_void};
use std::fmt::Debug;
use std::ptr;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

/// An FMU-state pointer of either edition (`fmi2FMUstate` and `fmi3FMUState` are `void*`).
pub type Handle = *mut c_void;

/// KINGPIN_FUZZ_CALLS (default 1e6) and KINGPIN_FUZZ_SEED (default 1) of the long runs.
pub fn long_run_size() -> (u64, u64) {
    (
        super::env_u64("KINGPIN_FUZZ_CALLS", 1_000_000),
        super::env_u64("KINGPIN_FUZZ_SEED", 1),
    )
}

// Arguments.

/// The value references of each type in the variable table, plus an edition's own extra Real
/// ones (FMI 3's `time`).
pub struct ValueRefs {
    pub real: Vec<u32>,
    pub integer: Vec<u32>,
    pub boolean: Vec<u32>,
    /// The Booleans a master may set (parameters and inputs): the few among the outputs, so
    /// that a set call reaches them however many Boolean outputs the FMU has.
    pub settable_boolean: Vec<u32>,
}

impl ValueRefs {
    pub fn from_table(extra_real: &[u32]) -> ValueRefs {
        let of = |ty: VarType| -> Vec<u32> { table().iter().filter(|v| v.ty == ty).map(|v| v.vr).collect() };
        let mut real = extra_real.to_vec();
        real.extend(of(VarType::Real));
        let settable = |v: &&kingpin::fmi::variables::Variable| {
            matches!(v.causality, Causality::Parameter | Causality::Input)
        };
        ValueRefs {
            real,
            integer: of(VarType::Integer),
            boolean: of(VarType::Boolean),
            settable_boolean: table()
                .iter()
                .filter(|v| v.ty == VarType::Boolean)
                .filter(settable)
                .map(|v| v.vr)
                .collect(),
        }
    }
}

/// 0 to 12 value references: mostly from `own`, some from `other` (a type mismatch), some
/// small numbers (mostly unknown) and some random ones.
pub fn value_refs(rng: &mut Rng, own: &[u32], other: &[u32]) -> Vec<u32> {
    let n = rng.pick(&[0usize, 1, 1, 1, 2, 3, 6, 12]);
    (0..n)
        .map(|_| {
            let r = rng.unit();
            if r < 0.75 {
                own[(rng.next() % own.len() as u64) as usize]
            } else if r < 0.85 {
                other[(rng.next() % other.len() as u64) as usize]
            } else if r < 0.95 {
                rng.below(2100) as u32
            } else {
                rng.next() as u32
            }
        })
        .collect()
}

fn start_of(vr: u32) -> Option<(f64, Causality)> {
    table()
        .iter()
        .find(|v| v.vr == vr)
        .map(|v| (v.start.unwrap_or(0.0), v.causality))
}

/// The name of the variable with value reference `vr`.
pub fn name_of(vr: u32) -> Option<&'static str> {
    table().iter().find(|v| v.vr == vr).map(|v| &*v.name)
}

/// A value to set `vr` to: mostly a small input or a scaled start value, else a special one
/// (signed zeros, ±1, 2, tiny, huge, NaN, ±Inf, random bits).
pub fn real_for(rng: &mut Rng, vr: u32) -> f64 {
    let r = rng.unit();
    match start_of(vr) {
        Some((_, Causality::Input)) if r < 0.8 => 0.05 * (2.0 * rng.unit() - 1.0),
        Some((s, _)) if r < 0.7 => s * (0.5 + 1.5 * rng.unit()),
        _ => {
            let random = f64::from_bits(rng.next());
            rng.pick(&[
                0.0,
                -0.0,
                1.0,
                -1.0,
                2.0,
                1e-300,
                -1e-300,
                1e300,
                f64::MIN_POSITIVE,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                random,
            ])
        }
    }
}

/// currentCommunicationPoint and communicationStepSize of a step of an instance at time `now`:
/// mostly `now` (else rounding noise or a random time) and a usual step (else zero, negative,
/// NaN, Inf, tiny, huge or random).
pub fn step_args(rng: &mut Rng, now: f64) -> (f64, f64) {
    let r = rng.unit();
    let t = if r < 0.85 {
        now
    } else if r < 0.92 {
        now + now.abs().max(1.0) * 1e-12 * (2.0 * rng.unit() - 1.0)
    } else {
        real_for(rng, u32::MAX)
    };
    let h = if rng.chance(0.85) {
        rng.pick(&[1e-3, 1e-3, 2e-3, 1e-4, 1e-2, 0.1])
    } else {
        let random = real_for(rng, u32::MAX);
        rng.pick(&[0.0, -1e-3, f64::NAN, f64::INFINITY, 1e-300, 10.0, random])
    };
    (t, h)
}

/// What a fuzzer does next with its `n` instances (at most 4): instantiate one, free instance
/// `k`, or call a function on instance `k`.
pub enum Next {
    Instantiate,
    Free(usize),
    Call(usize),
}

pub fn next(rng: &mut Rng, n: usize) -> Next {
    if n == 0 || (n < 4 && rng.chance(0.004)) {
        return Next::Instantiate;
    }
    let k = rng.below(n);
    if rng.chance(0.002) {
        Next::Free(k)
    } else {
        Next::Call(k)
    }
}

/// An Integer value: mostly a valid choice of the FMU's enumerations, else out of range.
pub fn int_for(rng: &mut Rng) -> i32 {
    if rng.chance(0.8) {
        rng.pick(&[1, 1, 2, 2, 3, 4, 0, 8])
    } else {
        let random = rng.next() as i32;
        rng.pick(&[-1, 9, i32::MIN, i32::MAX, random])
    }
}

/// 0 to 3 category names for fmi?SetDebugLogging: the model description's (`logCalls` twice as
/// often), empty, unknown, `extra`, not UTF-8 or NULL.
pub fn categories(rng: &mut Rng, extra: &[*const c_char]) -> Vec<*const c_char> {
    let n = rng.pick(&[0usize, 0, 1, 1, 2, 3]);
    let mut names = vec![
        c"logStatusError".as_ptr(),
        c"logStatusWarning".as_ptr(),
        c"logCalls".as_ptr(),
        c"logCalls".as_ptr(),
        c"".as_ptr(),
        c"logAll".as_ptr(),
    ];
    names.extend(extra);
    names.extend([c"\xffx".as_ptr(), ptr::null()]);
    (0..n).map(|_| rng.pick(&names)).collect()
}

/// The array or (3 %) NULL, for an input array argument.
pub fn maybe_null<T>(rng: &mut Rng, v: &[T]) -> *const T {
    if rng.chance(0.03) {
        ptr::null()
    } else {
        v.as_ptr()
    }
}

/// The array or (3 %) NULL, for an output argument.
pub fn out_or_null<T>(rng: &mut Rng, v: &mut [T]) -> *mut T {
    if rng.chance(0.03) {
        ptr::null_mut()
    } else {
        v.as_mut_ptr()
    }
}

/// What a successful get of a Real may return: a finite number, or +inf for a bump-stop gap
/// (its "no stop" value).
pub fn valid_real_output(vr: u32, x: f64) -> bool {
    x.is_finite() || (x == f64::INFINITY && name_of(vr).is_some_and(|n| n.starts_with("gap_")))
}

// FMU states.

/// An FMU-state argument for instance `slot`, of the instances that handed out `states` (each
/// with what it holds): mostly one of its own, else NULL, another instance's, the junk buffer
/// `junk` or a wild address. Returns the pointer and whether it is the instance's own.
pub fn state_arg<'a, T: 'a>(
    rng: &mut Rng,
    slot: usize,
    states: impl Iterator<Item = &'a [(Handle, T)]> + Clone,
    junk: Handle,
) -> (Handle, bool) {
    let own = states.clone().nth(slot).expect("the instance");
    let others: Vec<Handle> = states
        .enumerate()
        .filter(|(i, _)| *i != slot)
        .flat_map(|(_, s)| s.iter().map(|x| x.0))
        .collect();
    let r = rng.unit();
    if r < 0.8 && !own.is_empty() {
        (own[rng.below(own.len())].0, true)
    } else if r < 0.87 {
        (ptr::null_mut(), false)
    } else if r < 0.94 {
        if others.is_empty() {
            (ptr::null_mut(), false)
        } else {
            (others[rng.below(others.len())], false)
        }
    } else if r < 0.97 {
        (junk, false)
    } else {
        ((16 + 8 * rng.below(1 << 20)) as Handle, false)
    }
}

/// After fmi?GetFMUState or fmi?DeserializeFMUState(&h), `h` being `was` on entry and `now`
/// after: a success hands out `now`, holding `holds()`: a new handle (from NULL) or the one
/// passed, overwritten in place, never one the instance did not hand out; a refusal leaves the
/// pointer as it was.
pub fn record_handed_out<T>(
    own: &mut Vec<(Handle, T)>,
    func: &str,
    ok: bool,
    was: Handle,
    now: Handle,
    holds: impl FnOnce() -> T,
) {
    if !ok {
        assert_eq!(now, was, "a refused {func} changed the pointer");
        return;
    }
    let holds = holds();
    match own.iter_mut().find(|x| x.0 == now) {
        Some(x) => x.1 = holds,
        None => {
            assert!(was.is_null(), "{func} wrote into a state it did not hand out");
            own.push((now, holds));
        }
    }
}

/// After fmi?FreeFMUState(&h) (or with NULL, `outer_null`), `h` being `was` on entry and `now`
/// after: a success on a handle frees one the instance handed out and sets it to NULL; a
/// refusal leaves the pointer as it was.
pub fn record_freed<T>(
    own: &mut Vec<(Handle, T)>,
    func: &str,
    ok: bool,
    outer_null: bool,
    (was, now, is_own): (Handle, Handle, bool),
) {
    if ok && !outer_null && !was.is_null() {
        assert!(is_own, "{func} freed a state it did not hand out");
        assert!(now.is_null(), "{func} did not set *FMUState = NULL");
        own.retain(|x| x.0 != was);
    } else if !ok {
        assert_eq!(now, was, "a refused {func} changed the pointer");
    }
}

/// What `h` holds, if `own` has it.
pub fn held<T: Copy>(own: &[(Handle, T)], h: Handle) -> Option<T> {
    own.iter().find(|x| x.0 == h).map(|x| x.1)
}

/// Serialized states seen (at most 8), with what each holds.
pub struct Blobs<T>(Vec<(Vec<u8>, T)>);

impl<T: Clone> Blobs<T> {
    pub fn new() -> Blobs<T> {
        Blobs(Vec::new())
    }

    pub fn keep(&mut self, rng: &mut Rng, bytes: Vec<u8>, holds: T) {
        if self.0.len() < 8 {
            self.0.push((bytes, holds));
        } else {
            let i = rng.below(8);
            self.0[i] = (bytes, holds);
        }
    }

    /// Bytes to deserialize and what they hold: a blob seen as it is, or mutated (truncated, bits
    /// flipped, bytes appended or replaced) or random bytes, which hold nothing known.
    pub fn pick(&self, rng: &mut Rng) -> (Vec<u8>, Option<T>) {
        if self.0.is_empty() || rng.chance(0.05) {
            let n = rng.below(700);
            return ((0..n).map(|_| rng.next() as u8).collect(), None);
        }
        let (mut b, holds) = self.0[rng.below(self.0.len())].clone();
        match rng.below(6) {
            0 | 1 => return (b, Some(holds)),
            2 => {
                let n = rng.below(b.len());
                b.truncate(n);
            }
            3 => {
                for _ in 0..1 + rng.below(4) {
                    let i = rng.below(b.len());
                    b[i] ^= 1 << rng.below(8);
                }
            }
            4 => {
                for _ in 0..1 + rng.below(16) {
                    b.push(rng.next() as u8);
                }
            }
            _ => {
                let i = rng.below(b.len());
                b[i] = rng.next() as u8;
            }
        }
        (b, None)
    }
}

/// The state-machine code in the header of a serialized state (bytes 20..24, see
/// `src/fmi/fmu_state.rs`), for a mutated blob the FMU accepted.
pub fn state_code(blob: &[u8]) -> u32 {
    u32::from_le_bytes(blob[20..24].try_into().expect("a header"))
}

// Checks and coverage.

/// The last calls on one instance with their arguments and statuses, shown when a check fails.
#[derive(Default)]
pub struct History(Vec<String>);

impl History {
    pub fn push(&mut self, line: String) {
        if self.0.len() >= 400 {
            self.0.drain(..200);
        }
        self.0.push(line);
    }

    pub fn last(&self, n: usize) -> String {
        self.0[self.0.len().saturating_sub(n)..].join("\n  ")
    }
}

/// What a failing check prints: the call, the states around it, the log and the history.
pub fn context(
    func: &str,
    before: &dyn Debug,
    status: i32,
    after: &dyn Debug,
    log: &dyn Debug,
    history: &History,
) -> String {
    format!(
        "{func} in {before:?} -> {status}, now {after:?}; log {log:?}\nlast calls on this instance:\n  {}",
        history.last(40)
    )
}

#[derive(Default)]
pub struct Stats {
    pub calls: u64,
    pub by_status: [u64; 6],
    pub instances: u64,
    pub refused_instantiations: u64,
    pub panics: u64,
    pub forced: u64,
    /// The (function, state) pairs called.
    pub covered: BTreeSet<(&'static str, &'static str)>,
    /// Per function, the calls by status (index = status).
    pub by_func: BTreeMap<&'static str, [u64; 6]>,
    pub max_time: f64,
}

impl Stats {
    /// One call of `func` in `state` that returned `status`.
    pub fn count(&mut self, func: &'static str, state: &'static str, status: i32) {
        let k = status.clamp(0, 5) as usize;
        self.calls += 1;
        self.by_status[k] += 1;
        self.covered.insert((func, state));
        self.by_func.entry(func).or_default()[k] += 1;
    }

    /// How often `func` returned OK.
    pub fn ok(&self, func: &str) -> u64 {
        self.by_func.get(func).map_or(0, |s| s[0])
    }

    /// One line: instances, panics, forced states, statuses, coverage.
    pub fn summary(&self, label: &str, seed: u64, pairs: usize) -> String {
        let other = self.by_status[4] + self.by_status[5];
        format!(
            "{label} seed {seed}: {} calls, {} instances ({} refused instantiations), {} injected panics, {} forced states; \
             status OK {} / Warning {} / Discard {} / Error {}{}; {} of {pairs} (function, state) pairs covered; max FMU time {:.3e} s",
            self.calls,
            self.instances,
            self.refused_instantiations,
            self.panics,
            self.forced,
            self.by_status[0],
            self.by_status[1],
            self.by_status[2],
            self.by_status[3],
            if other > 0 { format!(" / other {other}") } else { String::new() },
            self.covered.len(),
            self.max_time
        )
    }

    /// One line per function: its calls, statuses and the states it was called in.
    pub fn per_function(&self) -> String {
        self.by_func
            .iter()
            .map(|(f, s)| {
                let states = self.covered.iter().filter(|(g, _)| g == f).count();
                format!(
                    "  {f:<38} {:>8} calls: OK {} / Warning {} / Discard {} / Error {}; in {states} states",
                    s.iter().sum::<u64>(),
                    s[0],
                    s[1],
                    s[2],
                    s[3]
                )
            })
            .collect::<Vec<_>>()
            .join("\n")
    }
}

/// The fuzzer of one edition, as [`run`] drives it.
pub trait Fuzz {
    fn with_seed(seed: u64) -> Self;
    /// One call (or instantiation, or fmi?FreeInstance) and its checks.
    fn step(&mut self);
    fn stats(&self) -> &Stats;
    /// Frees what is left; the counters.
    fn finish(self) -> Stats;
}

/// `calls` calls of fuzzer `F` from `seed`, under the hang watchdog.
pub fn run<F: Fuzz>(label: &str, seed: u64, calls: u64) -> Stats {
    quiet_injected_panics();
    watched(&format!("{label} seed {seed}"), |progress| {
        let mut f = F::with_seed(seed);
        while f.stats().calls < calls {
            f.step();
            progress(f.stats().calls);
        }
        f.finish()
    })
}

/// The long run of a fuzzer: KINGPIN_FUZZ_CALLS calls from KINGPIN_FUZZ_SEED; prints the
/// summary, the calls and statuses per function, and the time.
pub fn long_run(label: &str, pairs: usize, run: impl FnOnce(u64, u64) -> Stats) {
    let (calls, seed) = long_run_size();
    let t0 = std::time::Instant::now();
    let s = run(seed, calls);
    eprintln!("{}", s.summary(label, seed, pairs));
    eprintln!("{}", s.per_function());
    eprintln!(
        "fuzz_long: {} calls in {:.1} s, 0 crashes",
        s.calls,
        t0.elapsed().as_secs_f64()
    );
}

/// The sanitizers' negative control: frees the instance `c` twice with `free`, a C programming
/// error the FMU cannot detect, which AddressSanitizer must report ("attempting double-free");
/// it shows that the sanitizer sees the FMU's own allocations. Without a sanitizer that is
/// undefined behaviour, so unless KINGPIN_SANITIZER=1 says the binary is instrumented the
/// instance is freed once.
pub unsafe fn free_twice(c: Handle, free: unsafe extern "C" fn(Handle)) {
    free(c);
    if std::env::var("KINGPIN_SANITIZER").as_deref() == Ok("1") {
        free(c);
    } else {
        eprintln!("sanitizer_control_double_free: KINGPIN_SANITIZER=1 not set: freed once (a double free is undefined behaviour without a sanitizer)");
    }
}

/// Longest a single call may take before the fuzzer calls it a hang (a hang in the host
/// process is as bad as a crash; the eigenvalue solvers once looped forever).
pub const HANG_SECONDS: u64 = 60;

/// Runs `body`, which reports how many calls it has made through its argument; aborts the
/// process when that count stands still for [`HANG_SECONDS`].
pub fn watched<R>(label: &str, body: impl FnOnce(&dyn Fn(u64)) -> R) -> R {
    let progress = Arc::new(AtomicU64::new(0));
    let done = Arc::new(AtomicBool::new(false));
    let watchdog = {
        let (progress, done, label) = (progress.clone(), done.clone(), label.to_string());
        std::thread::spawn(move || {
            let (mut last, mut still) = (u64::MAX, 0);
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(std::time::Duration::from_millis(200));
                let now = progress.load(Ordering::Relaxed);
                still = if now == last { still + 1 } else { 0 };
                last = now;
                if still * 200 > HANG_SECONDS * 1000 {
                    eprintln!("{label}: call {now} has not returned for {HANG_SECONDS} s: hang");
                    std::process::abort();
                }
            }
        })
    };
    let r = body(&|n| progress.store(n, Ordering::Relaxed));
    done.store(true, Ordering::Relaxed);
    watchdog.join().unwrap();
    r
}

/// Silences the default panic message for panics injected on purpose (payload starting with
/// "injected panic"); every other panic is reported as usual.
pub fn quiet_injected_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let p = info.payload();
            let msg = p
                .downcast_ref::<&str>()
                .copied()
                .or_else(|| p.downcast_ref::<String>().map(|s| s.as_str()))
                .unwrap_or("");
            if !msg.starts_with("injected panic") {
                default(info);
            }
        }));
    });
}
