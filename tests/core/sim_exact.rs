//! The integrator against independent references: exactness for piecewise-linear roads under
//! any step sequence, a Runge–Kutta solution of the physical second-order equations (37)
//! (M q̈ + C q̇ + K q = Cζ ζ̇ + Kζ ζ, no state-space transformation), rest on a constant road,
//! FMU-state continuation bit for bit, and errors that name what is wrong.
#![allow(non_snake_case)]

use crate::close_support::{assert_close, assert_close_abs};
use kingpin::model::{Model, Params, F_INDEX, NQ, NX, NZETA};
use kingpin::sim::{RoadSignal, RoadSource, SimError, Simulator};
use nalgebra::{SMatrix, SVector};

type Vq = SVector<f64, NQ>;
type V6 = SVector<f64, NZETA>;

/// A road made of straight segments of length `seg` with pseudo-random knots (±2 cm).
struct Polyline {
    seg: f64,
    knots: Vec<[f64; NZETA]>,
}

impl Polyline {
    fn new(seg: f64, n: usize, seed: u64) -> Polyline {
        let mut s = seed;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.04
        };
        Polyline {
            seg,
            knots: (0..=n).map(|_| std::array::from_fn(|_| next())).collect(),
        }
    }
    /// Value and slope at t, on the segment that starts at or before t (the slope of the
    /// segment that begins at t for knot times).
    fn at(&self, t: f64) -> ([f64; NZETA], [f64; NZETA]) {
        let i = ((t / self.seg + 1e-9).floor() as usize).min(self.knots.len() - 2);
        let tau = t - i as f64 * self.seg;
        let (a, b) = (self.knots[i], self.knots[i + 1]);
        let slope: [f64; NZETA] = std::array::from_fn(|k| (b[k] - a[k]) / self.seg);
        (std::array::from_fn(|k| a[k] + slope[k] * tau), slope)
    }
}

fn model() -> Model {
    Model::new(&Params::default()).unwrap()
}

/// Drives `sim` through one segment after another with the given step pattern (which must
/// tile the segment); returns (t, x, F) at every segment boundary.
fn run_pattern(
    model: &Model,
    road: &Polyline,
    pattern: &[f64],
    segments: usize,
) -> Vec<(f64, [f64; NX], f64)> {
    let mut sim = Simulator::builder(model, RoadSource::SixInputs).build().unwrap();
    let mut out = Vec::new();
    for s in 0..segments {
        for &h in pattern {
            let (z, zd) = road.at(sim.time());
            sim.set_inputs(&z).unwrap();
            sim.set_input_derivatives(&zd).unwrap();
            sim.do_step(h).unwrap();
        }
        // Outputs at the boundary, with the inputs of the next segment applied.
        let t = (s + 1) as f64 * road.seg;
        let (z, zd) = road.at(t);
        sim.set_inputs(&z).unwrap();
        sim.set_input_derivatives(&zd).unwrap();
        out.push((sim.time(), sim.state(), sim.output(F_INDEX)));
    }
    out
}

#[test]
fn piecewise_linear_road_is_exact_for_any_step_sequence() {
    let model = model();
    let road = Polyline::new(6e-3, 600, 7);
    let segments = 500; // 3 s
    let reference = run_pattern(&model, &road, &[1e-3; 6], segments);
    let f_max = reference.iter().map(|r| r.2.abs()).fold(0.0, f64::max);
    let x_max = reference
        .iter()
        .flat_map(|r| r.1)
        .map(f64::abs)
        .fold(0.0, f64::max);
    // Three step sizes (cache hits), one 6 ms step, and six sizes cycling through the
    // 4-slot cache (a recomputation on every step).
    for pattern in [
        &[1e-3, 3e-3, 2e-3][..],
        &[6e-3],
        &[0.5e-3, 1.5e-3, 1e-3, 2e-3, 0.25e-3, 0.75e-3],
    ] {
        let run = run_pattern(&model, &road, pattern, segments);
        let mut worst_f: f64 = 0.0;
        let mut worst_x: f64 = 0.0;
        for (a, b) in reference.iter().zip(&run) {
            assert_close_abs(format_args!("times {} vs {}", a.0, b.0), a.0, b.0, 1e-12);
            worst_f = worst_f.max((a.2 - b.2).abs() / f_max);
            for i in 0..NX {
                worst_x = worst_x.max((a.1[i] - b.1[i]).abs() / x_max);
            }
        }
        println!("pattern {pattern:?}: max |ΔF|/max|F| = {worst_f:.2e}, max |Δx|/max|x| = {worst_x:.2e}");
        assert!(
            worst_f < 1e-9 && worst_x < 1e-9,
            "pattern {pattern:?}: {worst_f:e} {worst_x:e}"
        );
    }
    assert!(f_max > 1e3, "the road must excite the model: max |F| = {f_max}");
}

/// RK4 on the physical equations (37) in q, q̇ with ζ, ζ̇ of the polyline. A jump of the held
/// road (zero-order hold) gives the velocity jump M⁻¹Cζ·Δζ of the tire dampers' impulse.
struct Physical {
    m_inv: SMatrix<f64, NQ, NQ>,
    c: SMatrix<f64, NQ, NQ>,
    k: SMatrix<f64, NQ, NQ>,
    c_z: SMatrix<f64, NQ, NZETA>,
    k_z: SMatrix<f64, NQ, NZETA>,
}

impl Physical {
    fn new(model: &Model) -> Physical {
        let m = &model.mats;
        Physical {
            m_inv: m.M.try_inverse().unwrap(),
            c: m.C,
            k: m.K,
            c_z: m.C_zeta,
            k_z: m.K_zeta,
        }
    }
    fn accel(&self, q: &Vq, qd: &Vq, z: &V6, zd: &V6) -> Vq {
        self.m_inv * (self.c_z * zd + self.k_z * z - self.c * qd - self.k * q)
    }
    /// Integrates over [0, h] with ζ(τ) = z + zd·τ.
    fn step(&self, q: &mut Vq, qd: &mut Vq, z: &V6, zd: &V6, h: f64, n: usize) {
        let dt = h / n as f64;
        for i in 0..n {
            let t0 = i as f64 * dt;
            let zt = |t: f64| z + zd * t;
            let (q0, v0) = (*q, *qd);
            let k1 = (v0, self.accel(&q0, &v0, &zt(t0), zd));
            let (q1, v1) = (q0 + k1.0 * (dt / 2.0), v0 + k1.1 * (dt / 2.0));
            let k2 = (v1, self.accel(&q1, &v1, &zt(t0 + dt / 2.0), zd));
            let (q2, v2) = (q0 + k2.0 * (dt / 2.0), v0 + k2.1 * (dt / 2.0));
            let k3 = (v2, self.accel(&q2, &v2, &zt(t0 + dt / 2.0), zd));
            let (q3, v3) = (q0 + k3.0 * dt, v0 + k3.1 * dt);
            let k4 = (v3, self.accel(&q3, &v3, &zt(t0 + dt), zd));
            *q = q0 + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0);
            *qd = v0 + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (dt / 6.0);
        }
    }
}

/// Compares the sim's generalized coordinates and velocities (outputs "z_1".., "der(z_1)"..)
/// with RK4 on (37), for first-order hold (chord slopes) and zero-order hold (no slopes).
#[test]
fn matches_runge_kutta_on_the_physical_equations() {
    let model = model();
    let phys = Physical::new(&model);
    let road = Polyline::new(10e-3, 200, 3);
    let names = [
        "z_1", "z_2", "z_T", "z_11", "z_12", "z_13", "z_14", "z_15", "z_16",
    ];
    let q_idx: Vec<usize> = names.iter().map(|n| model.output_index(n).unwrap()).collect();
    let v_idx: Vec<usize> = names
        .iter()
        .map(|n| model.output_index(&format!("der({n})")).unwrap())
        .collect();
    let h = 10e-3;
    for foh in [true, false] {
        let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
        let (z0, _) = road.at(0.0);
        // At rest in static equilibrium on the initial road: K·q = Kζ·ζ, q̇ = 0.
        let mut q = model.mats.K.try_inverse().unwrap() * model.mats.K_zeta * V6::from(z0);
        let mut qd = Vq::zeros();
        let mut z_prev = V6::from(z0);
        let (mut worst_q, mut worst_v): (f64, f64) = (0.0, 0.0);
        let (mut q_scale, mut v_scale): (f64, f64) = (0.0, 0.0);
        for n in 0..150 {
            let t = n as f64 * h;
            let (z, zd) = road.at(t);
            let zd = if foh { zd } else { [0.0; NZETA] };
            sim.set_inputs(&z).unwrap();
            sim.set_input_derivatives(&zd).unwrap();
            // The held road jumps at t_n under ZOH: the tire dampers pass an impulse.
            let (zv, zdv) = (V6::from(z), V6::from(zd));
            qd += phys.m_inv * phys.c_z * (zv - z_prev);
            for i in 0..NQ {
                let (sq, sv) = (sim.output(q_idx[i]), sim.output(v_idx[i]));
                worst_q = worst_q.max((sq - q[i]).abs());
                worst_v = worst_v.max((sv - qd[i]).abs());
                q_scale = q_scale.max(q[i].abs());
                v_scale = v_scale.max(qd[i].abs());
            }
            sim.do_step(h).unwrap();
            phys.step(&mut q, &mut qd, &zv, &zdv, h, 200);
            z_prev = zv + zdv * h;
        }
        println!(
            "{}: max |Δq| = {worst_q:.2e} m (of {q_scale:.2e}), max |Δq̇| = {worst_v:.2e} m/s (of {v_scale:.2e})",
            if foh { "FOH" } else { "ZOH" }
        );
        assert!(
            worst_q < 1e-9 * q_scale && worst_v < 1e-9 * v_scale,
            "foh = {foh}"
        );
        assert!(v_scale > 1e-3, "the road must move the vehicle");
    }
}

/// Without the Cζ·ζ̇ term the response to the same road differs by far more than the 1e-9
/// tolerance above: that check would catch a dropped road-velocity term.
#[test]
fn road_velocity_term_matters_for_this_road() {
    let model = model();
    let mut phys = Physical::new(&model);
    let road = Polyline::new(10e-3, 200, 3);
    let run = |phys: &Physical| {
        let (z0, _) = road.at(0.0);
        let mut q = model.mats.K.try_inverse().unwrap() * model.mats.K_zeta * V6::from(z0);
        let mut qd = Vq::zeros();
        for n in 0..100 {
            let (z, zd) = road.at(n as f64 * 10e-3);
            phys.step(&mut q, &mut qd, &V6::from(z), &V6::from(zd), 10e-3, 50);
        }
        qd
    };
    let with = run(&phys);
    phys.c_z *= 0.0;
    let without = run(&phys);
    let rel = (with - without).norm() / with.norm();
    println!("dropping Cζ·ζ̇ changes q̇ by {rel:.2e} (relative)");
    assert!(rel > 1e-3, "{rel:e}");
}

#[test]
fn rests_on_a_constant_uneven_road() {
    let model = model();
    let z = [0.03, -0.01, 0.02, 0.05, -0.02, 0.01];
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    sim.set_inputs(&z).unwrap();
    let x0 = sim.state();
    // Independent of the integrator: q solves K·q = Kζ·ζ, and q̇ = p + N·ζ = 0.
    let q = Vq::from_fn(|i, _| x0[i]);
    let residual = (model.mats.K * q - model.mats.K_zeta * V6::from(z)).norm();
    assert!(
        residual < 1e-9 * (model.mats.K_zeta * V6::from(z)).norm(),
        "{residual:e}"
    );
    let f0 = sim.output(F_INDEX);
    for n in 0..2000 {
        sim.do_step(if n % 2 == 0 { 1e-3 } else { 7e-3 }).unwrap();
    }
    let x1 = sim.state();
    let drift = (0..NX).map(|i| (x1[i] - x0[i]).abs()).fold(0.0, f64::max);
    let scale = x0.iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!(drift < 1e-12 * scale, "drift {drift:e} of {scale:e}");
    assert_close("F at rest", sim.output(F_INDEX), f0, 1e-9, 1.0);
    for (k, &zk) in z.iter().enumerate() {
        let u = model.output_index(&format!("road_{}", k + 1)).unwrap();
        assert_eq!(sim.output(u), zk);
    }
}

/// A delayed sine per axle, sampled by the integrator itself (road source 3).
struct SineProfile {
    omega: f64,
    theta: [f64; NZETA],
}

impl RoadSignal for SineProfile {
    fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
        let a = self.omega * (t - self.theta[axle]);
        (0.01 * a.sin(), 0.01 * self.omega * a.cos())
    }
}

/// Road source 3 samples the profile at both ends of a step and holds the chord: the same
/// as feeding those samples and chord slopes through road source 1.
#[test]
fn generated_road_equals_six_inputs_with_chord_slopes() {
    let model = model();
    let theta = model.params.delays();
    let profile = SineProfile {
        omega: 2.0 * std::f64::consts::PI * 3.0,
        theta,
    };
    let mut gen = Simulator::builder(&model, RoadSource::Generated)
        .road_signal(Box::new(SineProfile { ..profile }))
        .build()
        .unwrap();
    let mut six = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    let h = 2e-3;
    for n in 0..2000 {
        let t = six.time();
        let z: [f64; NZETA] = std::array::from_fn(|k| profile.sample(k, t).0);
        let z1: [f64; NZETA] = std::array::from_fn(|k| profile.sample(k, t + h).0);
        six.set_inputs(&z).unwrap();
        six.set_input_derivatives(&std::array::from_fn(|k| (z1[k] - z[k]) / h))
            .unwrap();
        assert_eq!(gen.applied_road(), z, "step {n}");
        six.do_step(h).unwrap();
        gen.do_step(h).unwrap();
        let (a, b) = (gen.output(F_INDEX), six.output(F_INDEX));
        assert_close(format_args!("step {n}: F"), a, b, 1e-12, 1.0);
    }
}

/// Road source 2 with the delays on the step grid: axle k receives axle 1's input from
/// θ_k/h steps earlier, i.e. the same as road source 1 fed with those earlier inputs.
#[test]
fn front_axle_delayed_on_the_grid_equals_six_delayed_inputs() {
    // The axle offsets are multiples of 5 mm: at v = 5 mm per step every θ_k is a whole
    // number of steps (up to the rounding of θ_k = offset/v).
    let h = 1.0 / 1024.0;
    let params = Params {
        v: 0.005 / h,
        ..Params::default()
    };
    let model = Model::new(&params).unwrap();
    let lag = params.delays().map(|t| (t / h).round() as usize);
    for (k, (&d, &n)) in params.delays().iter().zip(&lag).enumerate() {
        assert_close_abs(format_args!("axle {k}"), d / h, n as f64, 1e-9);
    }
    // Zero slope at the start, so the flat road before the start continues smoothly.
    let road = |t: f64| (0.02 * (9.0 * t).cos(), -0.18 * (9.0 * t).sin());
    let mut delayed = Simulator::builder(&model, RoadSource::FrontAxleDelayed)
        .build()
        .unwrap();
    let mut six = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    let mut history = Vec::new();
    let (mut worst_v, mut worst_s, mut worst_f, mut f_max): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
    for n in 0..4000 {
        history.push(road(n as f64 * h));
        let per_axle: [(f64, f64); NZETA] = std::array::from_fn(|k| {
            if n >= lag[k] {
                history[n - lag[k]]
            } else {
                (history[0].0, 0.0)
            }
        });
        delayed
            .set_inputs(&[history[n].0, 0.0, 0.0, 0.0, 0.0, 0.0])
            .unwrap();
        delayed
            .set_input_derivatives(&[history[n].1, 0.0, 0.0, 0.0, 0.0, 0.0])
            .unwrap();
        six.set_inputs(&per_axle.map(|p| p.0)).unwrap();
        six.set_input_derivatives(&per_axle.map(|p| p.1)).unwrap();
        let (a, b) = (delayed.applied_road(), six.applied_road());
        let (sa, sb) = (delayed.applied_road_slopes(), six.applied_road_slopes());
        for k in 0..NZETA {
            worst_v = worst_v.max((a[k] - b[k]).abs());
            worst_s = worst_s.max((sa[k] - sb[k]).abs());
        }
        let (fa, fb) = (delayed.output(F_INDEX), six.output(F_INDEX));
        worst_f = worst_f.max((fa - fb).abs());
        f_max = f_max.max(fb.abs());
        delayed.do_step(h).unwrap();
        six.do_step(h).unwrap();
    }
    println!(
        "max |Δζ| = {worst_v:.2e} m, max |Δζ̇| = {worst_s:.2e} m/s, max |ΔF| = {worst_f:.2e} N of {f_max:.2e}"
    );
    assert!(worst_v < 1e-12 && worst_s < 1e-11, "{worst_v:e} {worst_s:e}");
    assert!(worst_f < 1e-9 * f_max, "{worst_f:e}");
}

fn drive(sim: &mut Simulator, n0: usize, n: usize, h: impl Fn(usize) -> f64) -> Vec<u64> {
    let mut bits = Vec::new();
    for i in n0..n0 + n {
        let t = sim.time();
        let z = (5.0 * t).sin() * 0.01 + (31.0 * t).cos() * 0.002;
        let zd = 5.0 * (5.0 * t).cos() * 0.01 - 31.0 * (31.0 * t).sin() * 0.002;
        sim.set_inputs(&[z, 0.5 * z, -z, z, 0.2 * z, z]).unwrap();
        sim.set_input_derivatives(&[zd, 0.5 * zd, -zd, zd, 0.2 * zd, zd])
            .unwrap();
        sim.do_step(h(i)).unwrap();
        bits.extend(sim.state().map(f64::to_bits));
        bits.extend((0..sim.output_count()).map(|o| sim.output(o).to_bits()));
        bits.push(sim.time().to_bits());
    }
    bits
}

#[test]
fn state_restore_continues_bit_for_bit() {
    let model = model();
    let fast = Params {
        v: 25.0,
        ..Params::default()
    };
    let fast_model = Model::new(&fast).unwrap();
    let theta_max = fast.delays().iter().fold(0.0_f64, |a, &b| a.max(b));
    // Road source 2 with steps 3× finer than the history resolution: the ring decimates and
    // wraps around before the state is taken.
    let delayed_h = theta_max / 8184.0 / 3.0;
    type StepSizes = Box<dyn Fn(usize) -> f64>;
    let cases: Vec<(RoadSource, &Model, StepSizes, usize)> = vec![
        (
            RoadSource::SixInputs,
            &model,
            Box::new(|i| if i % 3 == 0 { 1e-3 } else { 2.5e-3 }),
            500,
        ),
        (
            RoadSource::FrontAxleDelayed,
            &model,
            Box::new(|i| if i % 5 == 0 { 4e-3 } else { 1e-3 }),
            1500,
        ),
        (
            RoadSource::FrontAxleDelayed,
            &fast_model,
            Box::new(move |_| delayed_h),
            30000,
        ),
        (RoadSource::Generated, &model, Box::new(|_| 1e-3), 500),
    ];
    for (source, model, h, n0) in cases {
        let profile = || -> Box<dyn RoadSignal> {
            Box::new(SineProfile {
                omega: 20.0,
                theta: model.params.delays(),
            })
        };
        let mut sim = Simulator::builder(model, source)
            .road_signal(profile())
            .build()
            .unwrap();
        drive(&mut sim, 0, n0, &h);
        let mut saved = vec![0.0; sim.state_len()];
        sim.write_state(&mut saved).unwrap();
        let first = drive(&mut sim, n0, 700, &h);
        // Into the same instance, and into a fresh one built with the same configuration.
        sim.read_state(&saved).unwrap();
        assert_eq!(drive(&mut sim, n0, 700, &h), first, "{source:?}: same instance");
        let mut other = Simulator::builder(model, source)
            .road_signal(profile())
            .build()
            .unwrap();
        other.read_state(&saved).unwrap();
        assert_eq!(
            drive(&mut other, n0, 700, &h),
            first,
            "{source:?}: fresh instance"
        );
    }
}

fn bad(e: SimError, needle: &str) {
    let msg = e.to_string();
    assert!(msg.contains(needle), "'{msg}' should name '{needle}'");
}

#[test]
fn bad_state_is_rejected_and_changes_nothing() {
    let model = model();
    let mut sim = Simulator::builder(&model, RoadSource::FrontAxleDelayed)
        .build()
        .unwrap();
    drive(&mut sim, 0, 100, |_| 1e-3);
    let mut s = vec![0.0; sim.state_len()];
    sim.write_state(&mut s).unwrap();
    let before = sim.state();
    bad(sim.read_state(&s[1..]).unwrap_err(), "expected");
    let mut corrupt = s.clone();
    corrupt[10] = f64::NAN;
    bad(sim.read_state(&corrupt).unwrap_err(), "corrupt");
    let mut corrupt = s.clone();
    let last = corrupt.len() - 3 * 8192 + 3 * 50; // a history time inside the live range
    corrupt[last] = 1e9;
    bad(sim.read_state(&corrupt).unwrap_err(), "delay line");
    let other = Model::new(&Params {
        m_T: 20000.0,
        ..Params::default()
    })
    .unwrap();
    let mut sim2 = Simulator::builder(&other, RoadSource::FrontAxleDelayed)
        .build()
        .unwrap();
    bad(sim2.read_state(&s).unwrap_err(), "other parameters");
    let six = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    let mut s6 = vec![0.0; six.state_len()];
    six.write_state(&mut s6).unwrap();
    bad(sim.read_state(&s6).unwrap_err(), "expected");
    assert_eq!(sim.state(), before);
    assert!(sim.write_state(&mut s6).is_err());
}

#[test]
fn bad_arguments_are_rejected_with_their_names() {
    let model = model();
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    sim.set_inputs(&[0.01; NZETA]).unwrap();
    sim.do_step(1e-3).unwrap();
    let (x, t) = (sim.state(), sim.time());
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY, 1e-300] {
        bad(sim.do_step(h).unwrap_err(), "communicationStepSize = ");
    }
    bad(sim.do_step(1e300).unwrap_err(), "too large");
    bad(
        sim.set_inputs(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]).unwrap_err(),
        "input zeta_3",
    );
    bad(
        sim.set_input_derivatives(&[0.0, f64::INFINITY, 0.0, 0.0, 0.0, 0.0])
            .unwrap_err(),
        "derivative of input zeta_2",
    );
    assert_eq!(
        (sim.state(), sim.time()),
        (x, t),
        "a rejected call changes nothing"
    );
    assert_eq!(sim.applied_road(), [0.01; NZETA]);
    assert!(sim.output(sim.output_count()).is_nan());
    bad(sim.try_output(sim.output_count()).unwrap_err(), "output index");

    let mut delayed = Simulator::builder(&model, RoadSource::FrontAxleDelayed)
        .build()
        .unwrap();
    bad(
        delayed
            .set_inputs(&[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0])
            .unwrap_err(),
        "input zeta_1",
    );
    // Road source 2 applies only ζ_1, but an input is a number whether it is used or not.
    bad(
        delayed
            .set_inputs(&[0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0])
            .unwrap_err(),
        "input zeta_2",
    );

    bad(
        Simulator::builder(&model, RoadSource::Generated)
            .build()
            .err()
            .unwrap(),
        "road profile",
    );
    bad(
        Simulator::builder(&model, RoadSource::SixInputs)
            .start_time(f64::NAN)
            .build()
            .err()
            .unwrap(),
        "t_start",
    );
    struct NanRoad;
    impl RoadSignal for NanRoad {
        fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
            (if axle == 4 && t > 0.0105 { f64::NAN } else { 0.0 }, 0.0)
        }
    }
    let mut gen = Simulator::builder(&model, RoadSource::Generated)
        .road_signal(Box::new(NanRoad))
        .build()
        .unwrap();
    while gen.time() < 0.0095 {
        gen.do_step(1e-3).unwrap();
    }
    bad(gen.do_step(1e-3).unwrap_err(), "road profile zeta_5");

    // Axle 3 ahead of axle 1: a negative delay cannot be realized.
    let odd = Params {
        L_23: -5.0,
        ..Params::default()
    };
    let odd_model = Model::new(&odd).unwrap();
    bad(
        Simulator::builder(&odd_model, RoadSource::FrontAxleDelayed)
            .build()
            .err()
            .unwrap(),
        "theta_3",
    );
    Simulator::builder(&odd_model, RoadSource::SixInputs)
        .build()
        .unwrap();
}

#[test]
fn step_size_cache_recomputes_only_new_sizes() {
    let model = model();
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    for _ in 0..100 {
        sim.do_step(1e-3).unwrap();
        sim.do_step(2e-3).unwrap();
    }
    assert_eq!(sim.discretizations_computed(), 2);
    assert!(sim.is_modal(), "the default model steps in modal coordinates");
}

/// Wherever the modal basis is accepted, the modal step equals the dense x-coordinate step
/// (the fallback for a defective or ill-conditioned A), in every road source. Undamped,
/// heavily overdamped and lightly loaded variants of the vehicle.
#[test]
fn modal_step_equals_dense_step_across_parameters() {
    use kingpin::sim::StepKernel;
    let base = Params::default();
    let mut variants = vec![("default", base), ("printed", Params::paper_as_printed())];
    let mut undamped = base;
    for f in [
        "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_11", "c_12", "c_13", "c_14", "c_15", "c_16",
    ] {
        undamped.set(f, 0.0).unwrap();
    }
    variants.push(("undamped", undamped));
    let mut overdamped = base;
    for (f, c) in [
        ("c_1", 3e5),
        ("c_2", 6e5),
        ("c_11", 2e5),
        ("c_14", 2e5),
        ("c_15", 1e5),
    ] {
        overdamped.set(f, c).unwrap();
    }
    variants.push(("overdamped", overdamped));
    variants.push((
        "light semitrailer",
        Params {
            m_T: 3000.0,
            I_T: 20000.0,
            ..base
        },
    ));
    let road = Polyline::new(5e-3, 1000, 11);
    let h = 2.5e-3;
    for (name, p) in variants {
        let model = Model::new(&p).unwrap();
        for source in [RoadSource::SixInputs, RoadSource::FrontAxleDelayed] {
            let make = |k| Simulator::builder(&model, source).kernel(k).build().unwrap();
            let (mut modal, mut dense) = (make(StepKernel::Auto), make(StepKernel::Dense));
            assert!(!dense.is_modal());
            let (mut worst, mut scale): (f64, f64) = (0.0, 0.0);
            for n in 0..1600 {
                let (z, zd) = road.at(n as f64 * h);
                for sim in [&mut modal, &mut dense] {
                    sim.set_inputs(&z).unwrap();
                    sim.set_input_derivatives(&zd).unwrap();
                    sim.do_step(h).unwrap();
                }
                for o in 0..modal.output_count() {
                    worst = worst.max((modal.output(o) - dense.output(o)).abs());
                    scale = scale.max(dense.output(o).abs());
                }
            }
            let (xm, xd) = (modal.state(), dense.state());
            let err = (0..NX).map(|i| (xm[i] - xd[i]).powi(2)).sum::<f64>().sqrt();
            let norm = xd.iter().map(|v| v * v).sum::<f64>().sqrt();
            println!(
                "{name:>18} source {}: modal {}, |Δx|/|x| = {:.1e}, max |Δy| = {:.1e} of {scale:.1e}",
                source.code(),
                modal.is_modal(),
                err / norm,
                worst
            );
            assert!(
                err < 1e-10 * norm && worst < 1e-10 * scale,
                "{name}: {:e} {worst:e}",
                err / norm
            );
        }
    }
}

/// An FMU instance may move between importer threads.
#[test]
fn simulator_is_send() {
    fn check<T: Send>() {}
    check::<Simulator>();
}

/// A new step size (a 30×30 exponential) fits in a small worker-thread stack.
#[test]
fn new_step_sizes_fit_a_64_kb_stack() {
    let model = model();
    let mut sim = Box::new(
        Simulator::builder(&model, RoadSource::FrontAxleDelayed)
            .build()
            .unwrap(),
    );
    let worker = std::thread::Builder::new().stack_size(64 * 1024).spawn(move || {
        for i in 0..20 {
            sim.do_step(1e-3 * (1.0 + 0.1 * i as f64)).unwrap();
        }
        sim.discretizations_computed()
    });
    assert_eq!(worker.unwrap().join().unwrap(), 20);
}
