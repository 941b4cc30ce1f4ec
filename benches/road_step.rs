//! ns per step of the internal road (road_source 3, mode 1) at h = 1 ms through the C ABI:
//! fmi2DoStep + fmi2GetReal(F) over 10^6 steps (1000 s of simulated time), the streaming road
//! (road_generator 1) against the periodic generator (road_generator 2) in the same run, repeats
//! interleaved. The streaming road's mean includes its block refills: one block every 136.5 s,
//! each spread in small units over the steps of the hop before it (about seven blocks' work in
//! the run). Also the slowest single step of each over all repeats, as one run's wall clock:
//! with the refill spread that is a preemption or a cold cache, not a refill; the worst case
//! per step, with the noise taken out, is benches/step_latency.rs.
//!
//! usage: road_step REPEATS [STEPS [GENERATOR]]   (prints JSON; GENERATOR 1 or 2 runs only that
//! one, for instruction counts: benches/road_step_instructions.sh)
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::vr;
#[path = "../tests/fmu_harness/mod.rs"]
mod fmu_harness;
use fmu_harness::{initialized_handle, Fmi2};
use std::hint::black_box;
use std::time::Instant;

const H: f64 = 1e-3;
/// Steps per repeat (the second argument overrides it, e.g. for callgrind).
const N: usize = 1_000_000;

type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn instance(generator: i32) -> fmi2Component {
    initialized_handle::<Fmi2>(
        "bench",
        None,
        &[
            (vr::KINGPIN_VR_road_source, 3),
            (vr::KINGPIN_VR_road_generator, generator),
            (vr::KINGPIN_VR_seed, 7),
        ],
        &[(vr::KINGPIN_VR_v, 20.0)],
        &[],
    )
}

/// (ns per step over n steps, slowest step in µs).
fn run(generator: i32, n_steps: usize, do_step: DoStep, get_real: GetReal) -> (f64, f64) {
    let c = instance(generator);
    let f_vr = [vr::KINGPIN_VR_F];
    let mut y = [0.0];
    let mut slowest = 0.0f64;
    let t0 = Instant::now();
    unsafe {
        for n in 0..n_steps {
            let s0 = Instant::now();
            let status = do_step(c, n as f64 * H, H, 1);
            slowest = slowest.max(s0.elapsed().as_secs_f64());
            if status != fmi2OK && status != fmi2Warning {
                panic!("fmi2DoStep failed at step {n}");
            }
            get_real(c, f_vr.as_ptr(), 1, y.as_mut_ptr());
        }
    }
    let per_step = t0.elapsed().as_secs_f64() / n_steps as f64;
    black_box(y);
    unsafe { fmi2FreeInstance(c) };
    (per_step * 1e9, slowest * 1e6)
}

fn main() {
    let arg = |i: usize| std::env::args().nth(i).and_then(|s| s.parse().ok());
    let repeats: usize = arg(1).unwrap_or(5);
    let steps: usize = arg(2).unwrap_or(N);
    // Through pointers the compiler cannot see into: a real C-ABI call per function.
    let do_step: DoStep = black_box(fmi2DoStep);
    let get_real: GetReal = black_box(fmi2GetReal);
    if let Some(generator) = arg(3) {
        let (ns, _) = run(generator as i32, steps, do_step, get_real);
        println!("{{\"generator\": {generator}, \"steps\": {steps}, \"ns\": {ns:.1}}}");
        return;
    }
    let (mut streaming, mut periodic, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    let (mut slow_s, mut slow_p) = (0.0f64, 0.0f64);
    for _ in 0..repeats {
        let (p, sp) = run(2, steps, do_step, get_real);
        let (s, ss) = run(1, steps, do_step, get_real);
        periodic.push(p);
        streaming.push(s);
        ratios.push(s / p);
        slow_s = slow_s.max(ss);
        slow_p = slow_p.max(sp);
    }
    println!(
        "{{\"streaming_ns\": {:.1}, \"periodic_ns\": {:.1}, \"ratio\": {:.3}, \"slowest_streaming_us\": {slow_s:.0}, \"slowest_periodic_us\": {slow_p:.0}, \"repeats\": {repeats}, \"steps\": {steps}, \"h\": {H}}}",
        median(streaming),
        median(periodic),
        median(ratios)
    );
}
