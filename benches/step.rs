//! ns per integrator step at h = 1 ms (median over repeats): the step alone (first-order hold),
//! a full importer step with six inputs and slopes, and the same through road source 2.
//!
//! Usage: step [REPEATS] [SYSTEM_JSON]. Writes the system (A, B, the F row c, d), the input
//! recipe and the first F samples to SYSTEM_JSON so `benches/lsim_baseline.py` solves the same
//! problem with scipy.signal.lsim; `benches/step.sh` runs both and prints the ratio.
//! Prints one JSON line with the medians.
use kingpin::model::{Model, Params, F_INDEX, NZETA};
use kingpin::sim::{RoadSource, Simulator, StepKernel};
use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Instant;

const H: f64 = 1e-3;
/// Steps per timed repeat: short (~0.5 ms) against the scheduler's time slice, so that on a
/// shared machine most repeats run uninterrupted; many repeats, the median reported.
const STEPS: usize = 5_000;
/// Steps whose F is written for the cross-check against lsim.
const CHECK_STEPS: usize = 20_000;
/// Steps of input prepared (the F check runs over CHECK_STEPS of them).
const INPUT_STEPS: usize = CHECK_STEPS;
/// Multi-sine road (amplitude m, frequency Hz, phase rad), delayed per axle by θ_k.
const ROAD: [(f64, f64, f64); 4] = [
    (0.01, 0.7, 0.3),
    (0.004, 2.3, 1.1),
    (0.002, 9.1, 2.0),
    (0.001, 14.7, 0.5),
];

fn road(t: f64) -> f64 {
    ROAD.iter()
        .map(|&(a, f, p)| a * (2.0 * std::f64::consts::PI * f * t + p).sin())
        .sum()
}

/// ζ_k at t_n and the chord slopes to t_{n+1}: the piecewise-linear input lsim(interp=True) uses.
fn inputs(theta: &[f64; NZETA], n: usize) -> (Vec<[f64; NZETA]>, Vec<[f64; NZETA]>) {
    let z: Vec<[f64; NZETA]> = (0..=n)
        .map(|i| std::array::from_fn(|k| road(i as f64 * H - theta[k])))
        .collect();
    let dz = (0..n)
        .map(|i| std::array::from_fn(|k| (z[i + 1][k] - z[i][k]) / H))
        .collect();
    (z, dz)
}

/// (median, minimum).
fn stats(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[0])
}

/// Runs `body` over STEPS steps `repeats` times from the same initial state; ns per step.
fn time_it(
    sim: &mut Simulator,
    repeats: usize,
    mut body: impl FnMut(&mut Simulator, usize) -> f64,
) -> (f64, f64) {
    let mut s0 = vec![0.0; sim.state_len()];
    sim.write_state(&mut s0).unwrap();
    let mut ns = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        sim.read_state(&s0).unwrap();
        let t0 = Instant::now();
        let mut acc = 0.0;
        for n in 0..STEPS {
            acc += body(sim, n);
        }
        ns.push(t0.elapsed().as_secs_f64() * 1e9 / STEPS as f64);
        black_box(acc);
    }
    stats(ns)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let repeats: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(501);
    let json_path = args.next();
    let params = Params::default();
    let model = Model::new(&params).unwrap();
    let theta = params.delays();
    let (z, dz) = inputs(&theta, INPUT_STEPS);

    // 1: do_step alone, FOH (constant non-zero slopes, so all 30 columns are used).
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    sim.set_input_derivatives(&dz[0]).unwrap();
    let do_step = time_it(&mut sim, repeats, |s, _| {
        s.do_step(H).unwrap();
        0.0
    });
    // 1b: the same with the dense x-coordinate step (the fallback without a modal basis).
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs)
        .kernel(StepKernel::Dense)
        .build()
        .unwrap();
    sim.set_input_derivatives(&dz[0]).unwrap();
    let do_step_dense = time_it(&mut sim, repeats, |s, _| {
        s.do_step(H).unwrap();
        0.0
    });
    // 2: what an importer does per step: inputs, slopes, step, read F.
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    let full_six = time_it(&mut sim, repeats, |s, n| {
        s.set_inputs(&z[n]).unwrap();
        s.set_input_derivatives(&dz[n]).unwrap();
        s.do_step(H).unwrap();
        s.output(F_INDEX)
    });
    // 3: the same through road source 2 (delay line, ζ_1 only).
    let mut sim = Simulator::builder(&model, RoadSource::FrontAxleDelayed)
        .build()
        .unwrap();
    let full_delayed = time_it(&mut sim, repeats, |s, n| {
        s.set_inputs(&[z[n][0], 0.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
        s.set_input_derivatives(&[dz[n][0], 0.0, 0.0, 0.0, 0.0, 0.0])
            .unwrap();
        s.do_step(H).unwrap();
        s.output(F_INDEX)
    });

    // 4: a new step size on every step: each one computes a 30×30 exponential (cache miss).
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    let mut miss = Vec::with_capacity(400);
    for i in 0..400 {
        let t0 = Instant::now();
        sim.do_step(H * (1.0 + i as f64 * 1e-6)).unwrap();
        miss.push(t0.elapsed().as_secs_f64() * 1e6);
    }
    assert_eq!(sim.discretizations_computed(), 400);
    let miss = stats(miss);

    if let Some(path) = json_path {
        // F at t_0..t_CHECK of scenario 2, for the lsim cross-check.
        let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
        sim.set_inputs(&z[0]).unwrap();
        let mut f = Vec::with_capacity(CHECK_STEPS + 1);
        let x0: Vec<f64> = sim.state().to_vec();
        f.push(sim.output(F_INDEX));
        for n in 0..CHECK_STEPS {
            sim.set_inputs(&z[n]).unwrap();
            sim.set_input_derivatives(&dz[n]).unwrap();
            sim.do_step(H).unwrap();
            f.push(sim.output(F_INDEX));
        }
        let so = model.ss.output(&model.outputs[F_INDEX].row);
        let mat = |rows: usize, cols: usize, get: &dyn Fn(usize, usize) -> f64| {
            let rs: Vec<String> = (0..rows)
                .map(|i| {
                    let c: Vec<String> = (0..cols).map(|j| format!("{:e}", get(i, j))).collect();
                    format!("[{}]", c.join(","))
                })
                .collect();
            format!("[{}]", rs.join(","))
        };
        let list = |v: &[f64]| {
            format!(
                "[{}]",
                v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(",")
            )
        };
        let mut s = String::new();
        write!(s, "{{\"h\": {H:e}, \"steps\": {CHECK_STEPS}, ").unwrap();
        write!(s, "\"A\": {}, ", mat(18, 18, &|i, j| model.ss.A[(i, j)])).unwrap();
        write!(s, "\"B\": {}, ", mat(18, 6, &|i, j| model.ss.B[(i, j)])).unwrap();
        write!(s, "\"C\": {}, ", list(so.c.as_slice())).unwrap();
        write!(s, "\"D\": {}, ", list(so.d.as_slice())).unwrap();
        write!(s, "\"D_v\": {}, ", list(so.d_v.as_slice())).unwrap();
        write!(s, "\"x0\": {}, ", list(&x0)).unwrap();
        write!(s, "\"theta\": {}, ", list(&theta)).unwrap();
        let road: Vec<String> = ROAD
            .iter()
            .map(|(a, f, p)| format!("[{a:e},{f:e},{p:e}]"))
            .collect();
        write!(s, "\"road\": [{}], ", road.join(",")).unwrap();
        write!(s, "\"F\": {}}}", list(&f)).unwrap();
        std::fs::write(&path, s).unwrap();
    }
    println!(
        "{{\"repeats\": {repeats}, \"steps\": {STEPS}, \"h\": {H}, \
         \"do_step_ns\": {:.2}, \"full_step_six_ns\": {:.2}, \"full_step_delayed_ns\": {:.2}, \
         \"do_step_min_ns\": {:.2}, \"full_step_six_min_ns\": {:.2}, \"full_step_delayed_min_ns\": {:.2}, \
         \"new_h_us\": {:.1}, \"new_h_min_us\": {:.1}, \"do_step_dense_ns\": {:.2}, \"do_step_dense_min_ns\": {:.2}}}",
        do_step.0,
        full_six.0,
        full_delayed.0,
        do_step.1,
        full_six.1,
        full_delayed.1,
        miss.0,
        miss.1,
        do_step_dense.0,
        do_step_dense.1
    );
}
