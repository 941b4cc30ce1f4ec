//! Worst-case step latency for a hard real-time rig loop: each road source, mode and road
//! generator, linear and nonlinear (tire_liftoff), stepped through the C ABI over a stretch of
//! simulated time at h = 1 ms: fmi2DoStep + fmi2GetReal(F) timed per step. In the same loop
//! an empty interval (two clock reads with nothing between) gives the machine's noise floor.
//! Reports the median, P99.9, P99.999 and maximum step time, the same for the empty interval,
//! and the median over blocks (the streaming road's hop, 136.5 s at 20 m/s: one block refill
//! each) of each block's slowest step. A preemption hits an interval in proportion to its
//! length, so an empty interval of ~30 ns sees far fewer of them than a step of ~300 ns: a third
//! interval in the same loop, a fixed spin calibrated to the median step's length in the first
//! [`WARM_UP`] steps, is the noise floor of an interval as long as a step. The first
//! [`WARM_UP`] steps (the first step plans its step matrices) are left out of the statistics;
//! the first step's time is reported on its own. Road source 1 and 2 get a two-tone road set by
//! fmi2SetReal outside the timed interval. Road C, v = 20 m/s, seed 7.
//!
//! CLOCK `wall` (default) times by the monotonic clock, preemption by other processes
//! included; `cpu` by the thread's CPU time (CLOCK_THREAD_CPUTIME_ID), which leaves out the time
//! the thread was not running, so that on a shared machine the work of the step itself shows.
//!
//! Each configuration runs REPEATS times (fresh instances, the same steps); the statistics are
//! of each step's least time over the repeats, so that a preemption by another process, which
//! rarely hits the same step in every repeat, drops out while the step's own work stays (the
//! first repeat's own statistics are printed too, as `single_run`).
//!
//! usage: step_latency [SECONDS [CLOCK [REPEATS [NAME]]]]   (simulated time per configuration,
//! default 3600; REPEATS default 3; NAME runs only that configuration). One JSON line per
//! configuration.
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::vr;
use kingpin::model::Params;
use kingpin::realize::{RealizeOptions, StreamingRoad};
#[path = "fmu_configs/mod.rs"]
mod fmu_configs;
#[path = "../tests/fmu_harness/mod.rs"]
mod fmu_harness;
use fmu_configs::{instance, road_inputs, thread_cpu_ns, two_tone, CONFIGS, H, V};
use std::hint::black_box;
use std::time::Instant;

/// Steps before the timed ones (1 s): the spin is calibrated on them.
const WARM_UP: usize = 1000;

/// A fixed amount of work: `n` dependent additions the compiler cannot remove.
#[inline(never)]
fn spin(n: u32) -> u64 {
    let mut x = 0u64;
    for i in 0..n {
        x = black_box(x.wrapping_add(i as u64));
    }
    x
}

type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;

/// The q-quantile of sorted values (nearest rank).
fn quantile(sorted: &[u32], q: f64) -> u32 {
    let i = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1;
    sorted[i]
}

fn median_f(mut v: Vec<u32>) -> u32 {
    v.sort_unstable();
    v[v.len() / 2]
}

struct Stats {
    median: u32,
    p999: u32,
    p99999: u32,
    max: u32,
    block_max_median: u32,
}

fn stats(ns: &[u32], steps_per_block: usize) -> Stats {
    let blocks = ns.len() / steps_per_block;
    let block_max: Vec<u32> = (0..blocks.max(1))
        .map(|b| {
            let end = ((b + 1) * steps_per_block).min(ns.len());
            ns[b * steps_per_block..end].iter().copied().max().unwrap_or(0)
        })
        .collect();
    let mut sorted = ns.to_vec();
    sorted.sort_unstable();
    Stats {
        median: quantile(&sorted, 0.5),
        p999: quantile(&sorted, 0.999),
        p99999: quantile(&sorted, 0.99999),
        max: *sorted.last().unwrap(),
        block_max_median: median_f(block_max),
    }
}

/// Spin iterations whose median time is `target` ns (doubling, then scaled).
fn calibrate(target: u32, now: fn(&Instant) -> u64, base: &Instant) -> u32 {
    let time = |n: u32| {
        let v: Vec<u32> = (0..201)
            .map(|_| {
                let t0 = now(base);
                black_box(spin(n));
                (now(base) - t0) as u32
            })
            .collect();
        median_f(v).max(1)
    };
    let mut n = 16u32;
    while time(n) < target && n < 1 << 24 {
        n *= 2;
    }
    ((n as u64 * target as u64) / time(n) as u64).max(1) as u32
}

fn json(s: &Stats) -> String {
    format!(
        "{{\"median\": {}, \"p99_9\": {}, \"p99_999\": {}, \"max\": {}, \"block_max_median\": {}}}",
        s.median, s.p999, s.p99999, s.max, s.block_max_median
    )
}

fn main() {
    // `cargo bench` appends `--bench`: only the positional arguments count.
    let args: Vec<String> = std::env::args().filter(|a| !a.starts_with("--")).collect();
    let arg = |i: usize| args.get(i).cloned();
    let seconds: f64 = arg(1).and_then(|s| s.parse().ok()).unwrap_or(3600.0);
    let clock = arg(2).unwrap_or_else(|| "wall".into());
    let repeats: usize = arg(3).and_then(|s| s.parse().ok()).unwrap_or(3).max(1);
    let only = arg(4);
    let base = Instant::now();
    let now: fn(&Instant) -> u64 = match clock.as_str() {
        "wall" => |b| b.elapsed().as_nanos() as u64,
        "cpu" => |_| thread_cpu_ns(),
        c => panic!("CLOCK {c}: wall or cpu"),
    };
    let do_step: DoStep = black_box(fmi2DoStep);
    let get_real: GetReal = black_box(fmi2GetReal);
    let set_real: SetReal = black_box(fmi2SetReal);
    let params = Params {
        v: V,
        ..Params::default()
    };
    let hop = StreamingRoad::new(
        &params,
        &RealizeOptions {
            seed: 7,
            ..RealizeOptions::default()
        },
    )
    .unwrap()
    .hop();
    let steps = (seconds / H).round() as usize;
    let steps_per_block = ((hop / H).round() as usize).min(steps);
    let steps = steps.max(WARM_UP + steps_per_block);
    let (mut step_ns, mut empty_ns, mut spin_ns) = (vec![0u32; steps], vec![0u32; steps], vec![0u32; steps]);
    let mut cur = [vec![0u32; steps], vec![0u32; steps], vec![0u32; steps]];
    for (name, source, mode, generator, liftoff) in CONFIGS {
        if only.as_deref().is_some_and(|o| o != name) {
            continue;
        }
        let (mut sum, mut spins) = (0.0, 0u32);
        let wall = Instant::now();
        for series in [&mut step_ns, &mut empty_ns, &mut spin_ns] {
            series.fill(u32::MAX);
        }
        let mut single = None;
        for r in 0..repeats {
            let c = instance(name, source, mode, generator, liftoff);
            let inputs: Vec<u32> = (0..6).map(|k| vr::KINGPIN_VR_zeta_1 + k).collect();
            let n_inputs = road_inputs(source);
            let f_vr = [vr::KINGPIN_VR_F];
            let mut y = [0.0];
            let mut z = [0.0; 6];
            unsafe {
                for n in 0..steps {
                    let t = n as f64 * H;
                    if n_inputs > 0 {
                        two_tone(t, &mut z[..n_inputs]);
                        set_real(c, inputs.as_ptr(), n_inputs, z.as_ptr());
                    }
                    let s0 = now(&base);
                    let status = do_step(c, t, H, 1);
                    get_real(c, f_vr.as_ptr(), 1, y.as_mut_ptr());
                    let s1 = now(&base);
                    let e1 = now(&base);
                    cur[0][n] = (s1 - s0).min(u32::MAX as u64) as u32;
                    cur[1][n] = (e1 - s1).min(u32::MAX as u64) as u32;
                    let p0 = now(&base);
                    sum += spin(spins) as f64;
                    cur[2][n] = (now(&base) - p0).min(u32::MAX as u64) as u32;
                    if r == 0 && n + 1 == WARM_UP {
                        spins = calibrate(median_f(cur[0][1..WARM_UP].to_vec()), now, &base);
                    }
                    if status != fmi2OK && status != fmi2Warning {
                        panic!("{name}: fmi2DoStep failed at step {n}");
                    }
                    sum += y[0];
                }
                fmi2FreeInstance(c);
            }
            // Per step the least time over the repeats: a preemption rarely hits the same
            // step of every repeat, the step's own work is in all of them.
            for (series, cur) in [&mut step_ns, &mut empty_ns, &mut spin_ns].into_iter().zip(&cur) {
                for (a, b) in series.iter_mut().zip(cur) {
                    *a = (*a).min(*b);
                }
            }
            if r == 0 {
                single = Some((stats(&cur[0][WARM_UP..], steps_per_block), cur[0][0]));
            }
        }
        black_box(sum);
        let timed = |v: &[u32]| stats(&v[WARM_UP..], steps_per_block);
        let (s, e, p) = (timed(&step_ns), timed(&empty_ns), timed(&spin_ns));
        let bound = 5 * s.median as u64 + p.block_max_median as u64;
        println!(
            "{{\"name\": \"{name}\", \"clock\": \"{clock}\", \"seconds\": {seconds}, \"steps\": {steps}, \"blocks\": {}, \"block_s\": {hop:.3}, \"wall_s\": {:.1}, \"repeats\": {repeats}, \"first_step_ns\": {}, \"single_run\": {}, \"step_ns\": {}, \"empty_ns\": {}, \"spin_ns\": {}, \"spins\": {spins}, \"bound_ns\": {bound}, \"within\": {}}}",
            (steps - WARM_UP) / steps_per_block,
            wall.elapsed().as_secs_f64(),
            single.as_ref().map_or(0, |s| s.1),
            single.as_ref().map_or_else(String::new, |s| json(&s.0)),
            json(&s),
            json(&e),
            json(&p),
            (s.block_max_median as u64) <= bound
        );
    }
}
