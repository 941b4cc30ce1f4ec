//! Single steps of the FMU through the C ABI, replayed from a saved FMU state so that callgrind
//! counts the instructions of one chosen step of a long run (h = 1 ms) without simulating the
//! steps before it under valgrind. The configurations are those of benches/step_latency.rs
//! (road C, v = 20 m/s, seed 7); road source 1 and 2 get the same two-tone road by fmi2SetReal
//! before every step, a function of t, so that the replay sets the same inputs as the native
//! run. A step is fmi2DoStep + fmi2GetReal(F), as timed there (the fmi2SetReal of the inputs
//! is outside it).
//!
//! usage:
//!   fmu_step_replay record CONFIG K WARM FILE
//!     runs steps 0 .. K-WARM-1 natively, saves the FMU state (fmi2GetFMUstate +
//!     fmi2SerializeFMUstate) to FILE, then runs on natively to step K and writes into FILE's
//!     header F after step K-1 and after step K (as bits), so that a replay can check it is
//!     that step.
//!   fmu_step_replay replay CONFIG FILE WARM MEASURE
//!     instantiates and initializes CONFIG, restores FILE's state (fmi2DeSerializeFMUstate +
//!     fmi2SetFMUstate), runs WARM steps (to step K-1), sets the inputs of step K, and with
//!     MEASURE 1 runs step K too. F after the last step run must equal the native run's bit for
//!     bit (else exit 1). The instructions of step K are callgrind(MEASURE 1) -
//!     callgrind(MEASURE 0): benches/fmu_step_replay_instructions.sh.
//!   fmu_step_replay scan CONFIG SECONDS
//!     times every step natively (the thread's CPU time) and prints the 3 slowest steps after
//!     the first 1000 as JSON: candidates for a replay where steps do not do uniform work; also
//!     the number of steps after which a tire is lifted off (lifted_any).
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::vr;
#[path = "fmu_configs/mod.rs"]
mod fmu_configs;
#[path = "../tests/fmu_harness/mod.rs"]
mod fmu_harness;
use fmu_configs::{instance as configured, road_inputs, thread_cpu_ns, two_tone, CONFIGS, H};
use std::hint::black_box;
use std::io::Write;
use std::process::exit;

fn fail(msg: String) -> ! {
    eprintln!("fmu_step_replay: {msg}");
    exit(1)
}

/// An instance of configuration `name`, initialized, with the number of its road inputs.
fn instance(name: &str) -> (fmi2Component, usize) {
    let Some(&(_, source, mode, generator, liftoff)) = CONFIGS.iter().find(|c| c.0 == name) else {
        let names: Vec<&str> = CONFIGS.iter().map(|c| c.0).collect();
        fail(format!("CONFIG {name}: one of {}", names.join(", ")))
    };
    (
        configured(name, source, mode, generator, liftoff),
        road_inputs(source),
    )
}

/// Sets the road inputs of step `n` (t = n h): the two-tone road of benches/step_latency.rs.
fn set_inputs(c: fmi2Component, n_inputs: usize, n: usize) {
    if n_inputs == 0 {
        return;
    }
    let t = n as f64 * H;
    let mut z = [0.0; 6];
    two_tone(t, &mut z[..n_inputs]);
    let inputs: [u32; 6] = std::array::from_fn(|k| vr::KINGPIN_VR_zeta_1 + k as u32);
    let s = unsafe { fmi2SetReal(c, inputs.as_ptr(), n_inputs, z.as_ptr()) };
    if s != fmi2OK {
        fail(format!("fmi2SetReal of the road inputs at step {n}: status {s}"));
    }
}

/// Step `n`: fmi2DoStep from t = n h, then F.
fn step(c: fmi2Component, n: usize) -> f64 {
    let f_vr = [vr::KINGPIN_VR_F];
    let mut y = [0.0];
    unsafe {
        let s = fmi2DoStep(c, n as f64 * H, H, 1);
        if s != fmi2OK && s != fmi2Warning {
            fail(format!("fmi2DoStep failed at step {n}: status {s}"));
        }
        fmi2GetReal(c, f_vr.as_ptr(), 1, y.as_mut_ptr());
    }
    black_box(y[0])
}

fn parse<T: std::str::FromStr>(args: &[String], i: usize, what: &str) -> T {
    let a = args
        .get(i)
        .unwrap_or_else(|| fail(format!("missing argument {what}")));
    a.parse()
        .unwrap_or_else(|_| fail(format!("{what} = {a:?}: not a number")))
}

fn record(config: &str, k: usize, warm: usize, file: &str) {
    if warm == 0 || warm > k {
        fail(format!("WARM = {warm}: between 1 and K = {k}"));
    }
    let (c, n_inputs) = instance(config);
    let start = k - warm;
    for n in 0..start {
        set_inputs(c, n_inputs, n);
        step(c, n);
    }
    let bytes = unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        if fmi2GetFMUstate(c, &mut state) != fmi2OK {
            fail("fmi2GetFMUstate".into());
        }
        let mut size = 0usize;
        if fmi2SerializedFMUstateSize(c, state, &mut size) != fmi2OK {
            fail("fmi2SerializedFMUstateSize".into());
        }
        let mut bytes = vec![0u8; size];
        if fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size) != fmi2OK {
            fail("fmi2SerializeFMUstate".into());
        }
        fmi2FreeFMUstate(c, &mut state);
        bytes
    };
    let mut f = [0.0; 2];
    for n in start..=k {
        set_inputs(c, n_inputs, n);
        let y = step(c, n);
        if n + 1 >= k {
            f[n + 1 - k] = y;
        }
    }
    unsafe { fmi2FreeInstance(c) };
    let header = format!(
        "{k} {warm} {:016x} {:016x} {}\n",
        f[0].to_bits(),
        f[1].to_bits(),
        bytes.len()
    );
    let tmp = format!("{file}.tmp");
    let write = || -> std::io::Result<()> {
        let mut out = std::fs::File::create(&tmp)?;
        out.write_all(header.as_bytes())?;
        out.write_all(&bytes)?;
        out.sync_all()?;
        std::fs::rename(&tmp, file)
    };
    write().unwrap_or_else(|e| fail(format!("{file}: {e}")));
    println!(
        "{{\"config\": \"{config}\", \"step\": {k}, \"warm\": {warm}, \"state_bytes\": {}, \"f\": {:e}}}",
        bytes.len(),
        f[1]
    );
}

fn replay(config: &str, file: &str, warm: usize, measure: bool) {
    let data = std::fs::read(file).unwrap_or_else(|e| fail(format!("{file}: {e}")));
    let nl = data
        .iter()
        .position(|&b| b == b'\n')
        .unwrap_or_else(|| fail(format!("{file}: no header line")));
    let header = std::str::from_utf8(&data[..nl]).unwrap_or_else(|_| fail(format!("{file}:1: not text")));
    let fields: Vec<&str> = header.split(' ').collect();
    let bad = || -> ! {
        fail(format!(
            "{file}:1: header {header:?}: expected K WARM F_BEFORE F_STEP SIZE"
        ))
    };
    if fields.len() != 5 {
        bad()
    }
    let k: usize = fields[0].parse().unwrap_or_else(|_| bad());
    let rec_warm: usize = fields[1].parse().unwrap_or_else(|_| bad());
    let f_bits: Vec<u64> = fields[2..4]
        .iter()
        .map(|s| u64::from_str_radix(s, 16).unwrap_or_else(|_| bad()))
        .collect();
    let size: usize = fields[4].parse().unwrap_or_else(|_| bad());
    let bytes = &data[nl + 1..];
    if bytes.len() != size {
        fail(format!(
            "{file}: {} state bytes, the header says {size}",
            bytes.len()
        ));
    }
    if warm != rec_warm {
        fail(format!(
            "WARM = {warm}, but {file} was recorded {rec_warm} steps before step {k}"
        ));
    }
    let (c, n_inputs) = instance(config);
    unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        if fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, size, &mut state) != fmi2OK {
            fail(format!("{file}: fmi2DeSerializeFMUstate refused the state"));
        }
        if fmi2SetFMUstate(c, state) != fmi2OK {
            fail(format!("{file}: fmi2SetFMUstate refused the state"));
        }
        fmi2FreeFMUstate(c, &mut state);
    }
    let mut y = f64::NAN;
    for n in k - warm..k {
        set_inputs(c, n_inputs, n);
        y = step(c, n);
    }
    set_inputs(c, n_inputs, k);
    let (last, want) = if measure {
        (k, f_bits[1])
    } else {
        (k - 1, f_bits[0])
    };
    if measure {
        y = step(c, k);
    }
    if y.to_bits() != want {
        fail(format!(
            "{file}: F after step {last} is {y:e} in the replay, {:e} in the native run",
            f64::from_bits(want)
        ));
    }
    unsafe { fmi2FreeInstance(c) };
}

fn scan(config: &str, seconds: f64) {
    let steps = (seconds / H).round() as usize;
    let (c, n_inputs) = instance(config);
    let mut ns = Vec::with_capacity(steps);
    let lifted_vr = [vr::KINGPIN_VR_lifted_any];
    let (mut lifted, mut lifted_steps) = ([0 as fmi2Boolean], 0usize);
    for n in 0..steps {
        set_inputs(c, n_inputs, n);
        let t0 = thread_cpu_ns();
        step(c, n);
        ns.push(thread_cpu_ns() - t0);
        unsafe { fmi2GetBoolean(c, lifted_vr.as_ptr(), 1, lifted.as_mut_ptr()) };
        lifted_steps += (lifted[0] != 0) as usize;
    }
    unsafe { fmi2FreeInstance(c) };
    let mut idx: Vec<usize> = (1000.min(steps)..steps).collect();
    idx.sort_by_key(|&n| std::cmp::Reverse(ns[n]));
    let top: Vec<String> = idx.iter().take(3).map(|&n| format!("[{n}, {}]", ns[n])).collect();
    let mut sorted: Vec<u64> = idx.iter().map(|&n| ns[n]).collect();
    sorted.sort_unstable();
    let median = sorted.get(sorted.len() / 2).copied().unwrap_or(0);
    println!(
        "{{\"config\": \"{config}\", \"steps\": {steps}, \"median_ns\": {median}, \"lifted_steps\": {lifted_steps}, \"slowest\": [{}]}}",
        top.join(", ")
    );
}

fn main() {
    // `cargo bench` appends `--bench`: only the positional arguments count.
    let args: Vec<String> = std::env::args().filter(|a| !a.starts_with("--")).collect();
    match args.get(1).map(String::as_str) {
        Some("record") => record(
            args.get(2).map_or("", String::as_str),
            parse(&args, 3, "K"),
            parse(&args, 4, "WARM"),
            args.get(5).map_or_else(|| fail("missing argument FILE".into()), String::as_str),
        ),
        Some("replay") => {
            let measure: u8 = parse(&args, 5, "MEASURE");
            if measure > 1 {
                fail(format!("MEASURE = {measure}: 0 or 1"));
            }
            replay(
                args.get(2).map_or("", String::as_str),
                args.get(3).map_or_else(|| fail("missing argument FILE".into()), String::as_str),
                parse(&args, 4, "WARM"),
                measure == 1,
            )
        }
        Some("scan") => scan(args.get(2).map_or("", String::as_str), parse(&args, 3, "SECONDS")),
        _ => fail(
            "usage: fmu_step_replay record CONFIG K WARM FILE | replay CONFIG FILE WARM MEASURE | scan CONFIG SECONDS"
                .into(),
        ),
    }
}
