//! The nonlinear integrator against an independent reference: classical RK4 on the
//! physical second-order equations M q̈ = −C q̇ − K q + Cζ ζ̇ + Kζ ζ + Σ[−r_i ∇u_i + τ_i e_i],
//! with the characteristics written here from the text (not the library's), at a step
//! 64 times smaller (its own convergence is checked against 128 times smaller). Both see the
//! same input, the road sampled every 1 ms and interpolated linearly (the first-order hold the
//! simulator applies), so the comparison measures the integrator alone.
//!
//! Tolerances are the issue's: road D at 25 m/s with lift-off and bump stops that are hit,
//! NRMS of F < 0.1 % at h = 1 ms; a single large bump that lifts the semitrailer wheels off,
//! < 0.5 % NRMS. The linear limit: options off is the linear path bit for bit; options on but
//! never active, 1e-12.
#![allow(non_snake_case)]

use crate::case_support;
use crate::close_support::assert_close;
use kingpin::model::nonlinear::Nonlinear;
use kingpin::model::{kinematics::Row, Model, Params, F_INDEX, NQ, NZETA};
use kingpin::realize::stream::StreamingRoad;
use kingpin::realize::RealizeOptions;
use kingpin::sim::{RoadSignal, RoadSource, Simulator};
use nalgebra::{SMatrix, SVector};

type Vq = SVector<f64, NQ>;

const H: f64 = 1e-3;

/// The road under the six axles at the 1 ms nodes.
struct Sampled {
    z: Vec<[f64; NZETA]>,
}

impl Sampled {
    /// Road class D (or other) at speed v from the streaming generator, seed 12.
    fn generated(class: &str, v: f64, seconds: f64) -> Sampled {
        let params = case_support::on_road(class, v);
        let opts = RealizeOptions {
            seed: 12,
            ..RealizeOptions::default()
        };
        let mut road = StreamingRoad::new(&params, &opts).unwrap();
        let n = (seconds / H).round() as usize;
        let z = (0..=n)
            .map(|j| {
                let t = j as f64 * H;
                road.advance(t);
                std::array::from_fn(|k| road.sample(k, t).0)
            })
            .collect();
        Sampled { z }
    }

    /// A raised-cosine bump of height `height` and length `len` at x0 on a flat road, axle k at
    /// x = v·t − a_k.
    fn bump(params: &Params, height: f64, len: f64, x0: f64, seconds: f64) -> Sampled {
        let a = params.axle_offsets();
        let n = (seconds / H).round() as usize;
        let z = (0..=n)
            .map(|j| {
                let t = j as f64 * H;
                std::array::from_fn(|k| {
                    let s = params.v * t - a[k] - x0;
                    if (0.0..len).contains(&s) {
                        0.5 * height * (1.0 - (2.0 * std::f64::consts::PI * s / len).cos())
                    } else {
                        0.0
                    }
                })
            })
            .collect();
        Sampled { z }
    }

    fn steps(&self) -> usize {
        self.z.len() - 1
    }
    fn slope(&self, j: usize) -> [f64; NZETA] {
        std::array::from_fn(|k| (self.z[j + 1][k] - self.z[j][k]) / H)
    }
}

/// The simulator's F after every step (with the slope of the step just made), and the tire
/// forces.
fn run_sim(model: &Model, nl: &Nonlinear, road: &Sampled) -> (Vec<f64>, Vec<[f64; NZETA]>, Simulator) {
    let (f, n, _, sim) = run_sim_bumps(model, nl, road);
    (f, n, sim)
}

/// As `run_sim`, with the number of steps that end with a bump stop in contact.
fn run_sim_bumps(
    model: &Model,
    nl: &Nonlinear,
    road: &Sampled,
) -> (Vec<f64>, Vec<[f64; NZETA]>, usize, Simulator) {
    let mut sim = Simulator::builder(model, RoadSource::SixInputs)
        .nonlinear(nl)
        .build()
        .unwrap();
    let (mut f, mut n, mut bumps) = (Vec::new(), Vec::new(), 0);
    for j in 0..road.steps() {
        sim.set_inputs(&road.z[j]).unwrap();
        sim.set_input_derivatives(&road.slope(j)).unwrap();
        sim.do_step(H).unwrap();
        f.push(sim.output(F_INDEX));
        let c = sim.contact_forces();
        n.push(c.N);
        bumps += c.B.iter().any(|&b| b != 0.0) as usize;
    }
    (f, n, bumps, sim)
}

/// The reference: RK4 in q, q̇ on the physical equations with the characteristics.
struct Reference {
    m_inv: SMatrix<f64, NQ, NQ>,
    c: SMatrix<f64, NQ, NQ>,
    k: SMatrix<f64, NQ, NQ>,
    c_z: SMatrix<f64, NQ, NZETA>,
    k_z: SMatrix<f64, NQ, NZETA>,
    grad_u: [Row; NZETA],
    e: [Row; NZETA],
    z_T: Row,
    m_T: f64,
    k_s: [f64; NZETA],
    c_s: [f64; NZETA],
    k_t: [f64; NZETA],
    c_t: [f64; NZETA],
    N0: [f64; NZETA],
    nl: Nonlinear,
}

impl Reference {
    fn new(model: &Model, nl: &Nonlinear) -> Reference {
        let m = &model.mats;
        let p = &model.params;
        // Static tire loads from the gravity balance of the statics: deflection −z_1i,s.
        let q_s = model.statics.q_s;
        let k_t = p.k_tire();
        let N0: [f64; NZETA] = std::array::from_fn(|i| -k_t[i] * q_s[3 + i]);
        let weight = p.g * (p.m_S + p.m_T + p.m_axle().iter().sum::<f64>());
        assert_close(
            "the static tire loads carry the weight",
            N0.iter().sum::<f64>(),
            weight,
            1e-9,
            0.0,
        );
        Reference {
            m_inv: m.M.try_inverse().unwrap(),
            c: m.C,
            k: m.K,
            c_z: m.C_zeta,
            k_z: m.K_zeta,
            grad_u: std::array::from_fn(|i| model.kin.u_susp(i)),
            e: model.kin.z_axle,
            z_T: model.kin.z_T,
            m_T: p.m_T,
            k_s: p.k_susp(),
            c_s: p.c_susp(),
            k_t,
            c_t: p.c_tire(),
            N0,
            nl: *nl,
        }
    }

    /// Dynamic suspension force S_i (issue §1).
    fn S(&self, i: usize, u: f64, ud: f64) -> f64 {
        let nl = &self.nl;
        let c_reb = nl.c_reb[i].unwrap_or(self.c_s[i]);
        let damper = if ud >= 0.0 { self.c_s[i] * ud } else { c_reb * ud };
        let bump = if u > nl.gap_c[i] {
            nl.k_bs[i] * (u - nl.gap_c[i])
        } else if u < -nl.gap_r[i] {
            nl.k_bs[i] * (u + nl.gap_r[i])
        } else {
            0.0
        };
        self.k_s[i] * u + damper + bump + nl.F_fr[i] * (ud / nl.v_fr).tanh()
    }

    /// Dynamic tire force T_i = N_i − N0_i.
    fn T(&self, i: usize, u1: f64, u1d: f64) -> f64 {
        let lin = self.k_t[i] * u1 + self.c_t[i] * u1d;
        if !self.nl.tire_liftoff {
            return lin;
        }
        let n = if self.N0[i] / self.k_t[i] + u1 > 0.0 {
            (self.N0[i] + lin).max(0.0)
        } else {
            0.0
        };
        n - self.N0[i]
    }

    /// q̈ and F.
    fn accel(&self, q: &Vq, qd: &Vq, z: &[f64; NZETA], zd: &[f64; NZETA]) -> (Vq, f64) {
        // The linear suspension and tire forces are in C, K, Cζ, Kζ; add what the
        // characteristics change.
        let zv = SVector::<f64, NZETA>::from(*z);
        let zdv = SVector::<f64, NZETA>::from(*zd);
        let mut f = self.c_z * zdv + self.k_z * zv - self.c * qd - self.k * q;
        let mut s_trailer = 0.0;
        for i in 0..NZETA {
            let (u, ud) = (self.grad_u[i].dot(q), self.grad_u[i].dot(qd));
            let s = self.S(i, u, ud);
            f -= self.grad_u[i] * (s - self.k_s[i] * u - self.c_s[i] * ud);
            let (u1, u1d) = (z[i] - self.e[i].dot(q), zd[i] - self.e[i].dot(qd));
            f += self.e[i] * (self.T(i, u1, u1d) - self.k_t[i] * u1 - self.c_t[i] * u1d);
            if i >= 3 {
                s_trailer += s;
            }
        }
        let qdd = self.m_inv * f;
        (qdd, self.m_T * self.z_T.dot(&qdd) - s_trailer)
    }

    /// F after every 1 ms step, RK4 with `sub` substeps per step.
    fn run(&self, model: &Model, road: &Sampled, sub: usize) -> Vec<f64> {
        let mut q: Vq = model
            .mats
            .K
            .cholesky()
            .unwrap()
            .solve(&(model.mats.K_zeta * SVector::from(road.z[0])));
        let mut qd = Vq::zeros();
        let dt = H / sub as f64;
        let mut out = Vec::with_capacity(road.steps());
        for j in 0..road.steps() {
            let (z0, s) = (road.z[j], road.slope(j));
            let at = |tau: f64| -> [f64; NZETA] { std::array::from_fn(|k| z0[k] + s[k] * tau) };
            for m in 0..sub {
                let tau = m as f64 * dt;
                let (a1, _) = self.accel(&q, &qd, &at(tau), &s);
                let (q2, v2) = (q + qd * (dt / 2.0), qd + a1 * (dt / 2.0));
                let (a2, _) = self.accel(&q2, &v2, &at(tau + dt / 2.0), &s);
                let (q3, v3) = (q + v2 * (dt / 2.0), qd + a2 * (dt / 2.0));
                let (a3, _) = self.accel(&q3, &v3, &at(tau + dt / 2.0), &s);
                let (q4, v4) = (q + v3 * dt, qd + a3 * dt);
                let (a4, _) = self.accel(&q4, &v4, &at(tau + dt), &s);
                q += (qd + v2 * 2.0 + v3 * 2.0 + v4) * (dt / 6.0);
                qd += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (dt / 6.0);
            }
            out.push(self.accel(&q, &qd, &at(H), &s).1);
        }
        out
    }
}

fn nrms(a: &[f64], reference: &[f64]) -> f64 {
    let num: f64 = a.iter().zip(reference).map(|(x, y)| (x - y).powi(2)).sum();
    let den: f64 = reference.iter().map(|y| y * y).sum();
    (num / den).sqrt()
}

fn share_off(n: &[[f64; NZETA]], i: usize) -> f64 {
    n.iter().filter(|r| r[i] <= 0.0).count() as f64 / n.len() as f64
}

/// Road D at 25 m/s, lift-off and bump stops (gaps that are hit): NRMS of F < 0.1 %.
#[test]
fn road_d_with_liftoff_and_bump_stops_matches_the_reference() {
    let model = Model::new(&Params {
        v: 25.0,
        ..Params::default()
    })
    .unwrap();
    let road = Sampled::generated("D", 25.0, 20.0);
    let mut nl = Nonlinear {
        tire_liftoff: true,
        ..Nonlinear::default()
    };
    for i in 0..NZETA {
        nl.gap_c[i] = 0.025;
        nl.gap_r[i] = 0.03;
    }
    check_against_reference(&model, &nl, &road, 1e-3, "road D 25 m/s, lift-off + bump stops");
}

/// Every option at once, with friction F_fr/v_fr = 5e5 N·s/m (h·F_fr/(v_fr·m_axle) ≈ 0.8–1.2).
#[test]
fn road_d_with_every_option_matches_the_reference() {
    let model = Model::new(&Params {
        v: 25.0,
        ..Params::default()
    })
    .unwrap();
    let road = Sampled::generated("D", 25.0, 10.0);
    let p = &model.params;
    let mut nl = Nonlinear {
        tire_liftoff: true,
        v_fr: 0.002,
        ..Nonlinear::default()
    };
    for i in 0..NZETA {
        nl.gap_c[i] = 0.025;
        nl.gap_r[i] = 0.03;
        nl.c_reb[i] = Some(1.5 * p.c_susp()[i]);
        nl.F_fr[i] = 1000.0;
    }
    check_against_reference(&model, &nl, &road, 1e-3, "road D 25 m/s, every option");
}

/// Friction that is stiff at h = 1 ms: F_fr/v_fr = 2e7 N·s/m, h·F_fr/(v_fr·m_axle) ≈ 33–47 (an
/// explicit treatment of the residual is unstable beyond 2). The issue sets no accuracy here,
/// only stability: no error, no NaN, and far closer to the reference than the linear model.
/// (Measured: NRMS 3.8e-3; the trapezoid is A- but not L-stable, so the stiff friction mode
/// rings; docs/nonlinear.md.)
#[test]
fn stiff_friction_is_stable() {
    let model = Model::new(&Params {
        v: 25.0,
        ..Params::default()
    })
    .unwrap();
    let road = Sampled::generated("D", 25.0, 5.0);
    let nl = Nonlinear {
        tire_liftoff: true,
        F_fr: [2000.0; NZETA],
        v_fr: 1e-4,
        ..Nonlinear::default()
    };
    let reference = Reference::new(&model, &nl);
    let f_ref = reference.run(&model, &road, 64);
    let (f, _, sim) = run_sim(&model, &nl, &road);
    let (f_lin, _, _) = run_sim(&model, &Nonlinear::default(), &road);
    let (e, e_lin) = (nrms(&f, &f_ref), nrms(&f_lin, &f_ref));
    println!(
        "stiff friction: NRMS(F) = {e:.3e}, linear model {e_lin:.3e}; {:?}",
        sim.nonlinear_stats()
    );
    assert!(f.iter().all(|v| v.is_finite()));
    assert!(e < 0.05 * e_lin, "{e:e} vs the linear model's {e_lin:e}");
}

/// A single 12 cm bump at 20 m/s that throws the semitrailer wheels off the ground: < 0.5 %.
#[test]
fn single_bump_that_lifts_the_semitrailer_wheels_matches_the_reference() {
    let params = Params::default();
    let model = Model::new(&params).unwrap();
    let road = Sampled::bump(&params, 0.12, 0.6, 1.0, 2.0);
    let nl = Nonlinear {
        tire_liftoff: true,
        ..Nonlinear::default()
    };
    let (_, n, _) = check_against_reference(&model, &nl, &road, 5e-3, "single bump, lift-off");
    for i in 3..NZETA {
        let off = share_off(&n, i);
        assert!(
            off > 0.0,
            "semitrailer wheel {} must lift off (share off {off})",
            i + 1
        );
    }
}

fn check_against_reference(
    model: &Model,
    nl: &Nonlinear,
    road: &Sampled,
    tol: f64,
    what: &str,
) -> (Vec<f64>, Vec<[f64; NZETA]>, Simulator) {
    let reference = Reference::new(model, nl);
    let f_ref = reference.run(model, road, 64);
    let f_ref2 = reference.run(model, road, 128);
    let ref_err = nrms(&f_ref, &f_ref2);
    let (f, n, bumps, sim) = run_sim_bumps(model, nl, road);
    let e = nrms(&f, &f_ref);
    let stats = sim.nonlinear_stats();
    let off: Vec<String> = (0..NZETA)
        .map(|i| format!("{:.2}%", 100.0 * share_off(&n, i)))
        .collect();
    let (f_lin, _, _) = run_sim(model, &Nonlinear::default(), road);
    println!(
        "{what}: NRMS(F) = {:.3e} (reference RK4 h/64 vs h/128: {ref_err:.1e}); linear model vs reference {:.3e}; off the ground {off:?}; steps with a bump stop in contact {bumps}; {stats:?}",
        e,
        nrms(&f_lin, &f_ref)
    );
    assert!(sim.is_nonlinear());
    if nl.gap_c.iter().any(|g| g.is_finite()) {
        assert!(bumps > 0, "{what}: the bump stops must be hit");
    }
    assert!(
        ref_err < tol / 20.0,
        "{what}: the reference itself is not converged: {ref_err:e}"
    );
    assert!(e < tol, "{what}: NRMS of F = {e:e} >= {tol:e}");
    assert!(f.iter().all(|v| v.is_finite()));
    (f, n, sim)
}

/// Options off: the linear simulator, bit for bit. Options on that never act: 1e-12.
#[test]
fn linear_limit() {
    let model = Model::new(&Params::default()).unwrap();
    let road = Sampled::generated("C", 20.0, 5.0);
    let (f_lin, n_lin, _) = run_sim(&model, &Nonlinear::default(), &road);
    let mut plain = Simulator::builder(&model, RoadSource::SixInputs).build().unwrap();
    for (j, f) in f_lin.iter().enumerate() {
        plain.set_inputs(&road.z[j]).unwrap();
        plain.set_input_derivatives(&road.slope(j)).unwrap();
        plain.do_step(H).unwrap();
        assert_eq!(plain.output(F_INDEX).to_bits(), f.to_bits(), "step {j}");
    }
    // c_reb = c is the symmetric damper: still linear.
    let sym = Nonlinear {
        c_reb: std::array::from_fn(|i| Some(model.params.c_susp()[i])),
        ..Nonlinear::default()
    };
    assert!(!Simulator::builder(&model, RoadSource::SixInputs)
        .nonlinear(&sym)
        .build()
        .unwrap()
        .is_nonlinear());
    // Lift-off and far bump stops on road C at 20 m/s: the nonlinear path, never active.
    let mut idle = Nonlinear {
        tire_liftoff: true,
        ..Nonlinear::default()
    };
    idle.gap_c = [0.5; NZETA];
    idle.gap_r = [0.5; NZETA];
    let (f_nl, n_nl, sim) = run_sim(&model, &idle, &road);
    assert!(sim.is_nonlinear());
    assert!(
        n_lin.iter().flatten().all(|&n| n > 0.0),
        "road C must not lift a wheel"
    );
    let scale = f_lin.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let worst = f_lin
        .iter()
        .zip(&f_nl)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / scale;
    let worst_n = n_lin
        .iter()
        .flatten()
        .zip(n_nl.iter().flatten())
        .map(|(a, b)| ((a - b) / a).abs())
        .fold(0.0, f64::max);
    println!("idle options: max |ΔF|/max|F| = {worst:.1e}, max |ΔN/N| = {worst_n:.1e}");
    assert!(worst <= 1e-12 && worst_n <= 1e-12, "{worst:e} {worst_n:e}");
}

/// Generated road (road source 3) through the nonlinear step: the same substeps and chords.
#[test]
fn generated_source_runs_nonlinear_and_linear_limit_holds() {
    let params = case_support::on_road("D", 25.0);
    let model = Model::new(&params).unwrap();
    let make = |nl: &Nonlinear| case_support::generated_road_simulator(&params, &model, 3, nl);
    let mut lin = make(&Nonlinear::default());
    let mut off = make(&Nonlinear {
        tire_liftoff: true,
        ..Nonlinear::default()
    });
    let (mut min_lin, mut min_nl) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..5000 {
        lin.do_step(H).unwrap();
        off.do_step(H).unwrap();
        min_lin = min_lin.min(
            lin.contact_forces()
                .N
                .iter()
                .cloned()
                .fold(f64::INFINITY, f64::min),
        );
        min_nl = min_nl.min(
            off.contact_forces()
                .N
                .iter()
                .cloned()
                .fold(f64::INFINITY, f64::min),
        );
        assert!(off.output(F_INDEX).is_finite());
    }
    println!("generated road D 25 m/s: min N linear {min_lin:.0} N, nonlinear {min_nl:.0} N");
    assert!(
        min_lin < 0.0,
        "the linear tire force must go negative on road D at 25 m/s"
    );
    assert!(min_nl >= 0.0, "with lift-off the tire force is never negative");
}

/// A characteristic that blows the state up ends in an error with a message, not in NaN.
#[test]
fn divergence_is_an_error() {
    let model = Model::new(&Params::default()).unwrap();
    let nl = Nonlinear {
        gap_c: [0.0; NZETA],
        gap_r: [0.0; NZETA],
        k_bs: [1e300; NZETA],
        ..Nonlinear::default()
    };
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs)
        .nonlinear(&nl)
        .build()
        .unwrap();
    let mut err = None;
    for j in 0..1000 {
        let t = j as f64 * H;
        sim.set_inputs(&[0.05 * (30.0 * t).sin(); NZETA]).unwrap();
        sim.set_input_derivatives(&[1.5 * (30.0 * t).cos(); NZETA])
            .unwrap();
        match sim.do_step(H) {
            Ok(()) => assert!(sim.output(F_INDEX).is_finite(), "step {j}: F not finite"),
            Err(e) => {
                err = Some(e.to_string());
                break;
            }
        }
    }
    let err = err.expect("k_bs = 1e300 must fail");
    println!("{err}");
    assert!(err.contains("diverged") && err.contains("t = "), "{err}");
}

/// Invalid options are refused by name when the simulator is built.
#[test]
fn invalid_options_are_refused_by_name() {
    let model = Model::new(&Params::default()).unwrap();
    let mut nl = Nonlinear::default();
    nl.k_bs[3] = 0.0;
    let e = Simulator::builder(&model, RoadSource::SixInputs)
        .nonlinear(&nl)
        .build()
        .err()
        .unwrap();
    assert!(e.to_string().contains("k_bs_4"), "{e}");
    let nl = Nonlinear {
        v_fr: -1.0,
        ..Nonlinear::default()
    };
    let e = Simulator::builder(&model, RoadSource::SixInputs)
        .nonlinear(&nl)
        .build()
        .err()
        .unwrap();
    assert!(e.to_string().contains("v_fr"), "{e}");
}

/// Road D at 25 m/s with lift-off and bump stops 2.5 cm / 3 cm (the stops are hit in a third
/// of the steps): per step its work units and the state before it.
struct Worked {
    f: Vec<f64>,
    work: Vec<u64>,
    stats: Vec<kingpin::sim::NlStats>,
}

fn budget_case() -> (Model, Nonlinear, Sampled) {
    let model = Model::new(&Params {
        v: 25.0,
        ..Params::default()
    })
    .unwrap();
    let road = Sampled::generated("D", 25.0, 10.0);
    let nl = Nonlinear {
        tire_liftoff: true,
        gap_c: [0.025; NZETA],
        gap_r: [0.03; NZETA],
        ..Nonlinear::default()
    };
    (model, nl, road)
}

fn budget_sim(model: &Model, nl: &Nonlinear, budget: u64) -> Simulator {
    Simulator::builder(model, RoadSource::SixInputs)
        .nonlinear(nl)
        .nonlinear_step_budget(budget)
        .build()
        .unwrap()
}

fn worked(model: &Model, nl: &Nonlinear, road: &Sampled) -> Worked {
    let mut sim = budget_sim(model, nl, 0);
    let mut w = Worked {
        f: Vec::new(),
        work: Vec::new(),
        stats: vec![sim.nonlinear_stats()],
    };
    for j in 0..road.steps() {
        sim.set_inputs(&road.z[j]).unwrap();
        sim.set_input_derivatives(&road.slope(j)).unwrap();
        sim.do_step(H).unwrap();
        w.f.push(sim.output(F_INDEX));
        w.work.push(sim.last_step_work());
        w.stats.push(sim.nonlinear_stats());
    }
    w
}

/// The structural worst case of one nonlinear step, counted by hand from `step_rec`: one try,
/// 4 event substeps, each a binary tree of 6 halvings (1 + 2 + ... + 64 = 127 trials); per
/// trial 1 evaluation + 30 Newton iterations of an evaluation and a factorization; the best
/// iterate re-evaluated in each of the 4·64 trials at the smallest substep.
#[test]
fn the_structural_worst_case_of_a_step() {
    use kingpin::sim::nonlinear::{MAX_STEP_WORK, MAX_TRIALS};
    assert_eq!(MAX_TRIALS, 509);
    assert_eq!(MAX_STEP_WORK, 509 * 61 + 256);
}

/// The work units count what the counters count: per step evaluations (one per trial, one
/// per Newton iteration, one per accepted unconverged trial) + factorizations + 256 per
/// exponential; the trials follow from the event steps and halvings (4 and 2 more each); a
/// step without contact is 2 units (one evaluation at the start, one converged Newton
/// iteration, docs/benchmarks.md "1.00 Newton iterations").
#[test]
fn work_units_are_the_counted_work() {
    let (model, nl, road) = budget_case();
    let w = worked(&model, &nl, &road);
    let (mut smooth, mut events) = (0, 0);
    for j in 0..w.work.len() {
        let d = w.stats[j + 1].since(&w.stats[j]);
        assert_eq!(d.steps, 1);
        assert_eq!(
            d.trials,
            1 + 4 * d.event_steps + 2 * d.halvings,
            "step {j}: {d:?}"
        );
        assert_eq!(
            d.evaluations,
            d.trials + d.newton_iterations + d.unconverged,
            "step {j}"
        );
        assert!(d.factorizations < d.newton_iterations.max(1), "step {j}: {d:?}");
        assert_eq!(
            w.work[j],
            d.evaluations + d.factorizations + 256 * d.exponentials,
            "step {j}: {d:?}"
        );
        assert_eq!(w.work[j], d.work);
        if d.trials == 1 && d.newton_iterations == 1 {
            assert_eq!(w.work[j], 2);
            smooth += 1;
        }
        events += d.event_steps;
        assert!(w.work[j] <= MAX_STEP_WORK + 3 * 256 * d.trials, "step {j}");
    }
    use kingpin::sim::nonlinear::MAX_STEP_WORK;
    assert!(
        events > 100 && smooth > 1000,
        "{events} event steps, {smooth} smooth steps"
    );
}

/// A budget below a step's work stops that step with an error naming the budget and the time;
/// the simulator is as before the step (same state, finite outputs), and the step retried
/// without the budget continues the unbudgeted run bit for bit. A budget of the largest work
/// changes nothing.
#[test]
fn a_step_beyond_the_budget_is_an_error_and_changes_nothing() {
    let (model, nl, road) = budget_case();
    let w = worked(&model, &nl, &road);
    let max = *w.work.iter().max().unwrap();
    assert!(max > 10, "{max}");
    // Budget = the largest work: the same run, bit for bit.
    let mut sim = budget_sim(&model, &nl, max);
    for j in 0..road.steps() {
        sim.set_inputs(&road.z[j]).unwrap();
        sim.set_input_derivatives(&road.slope(j)).unwrap();
        sim.do_step(H).unwrap();
        assert_eq!(sim.output(F_INDEX).to_bits(), w.f[j].to_bits(), "step {j}");
    }
    // A budget of 10: the first step of more work fails, exactly there.
    let budget = 10;
    let first = w.work.iter().position(|&u| u > budget).unwrap();
    let mut sim = budget_sim(&model, &nl, budget);
    assert_eq!(sim.nonlinear_step_budget(), budget);
    let mut state = vec![0.0; sim.state_len()];
    let mut after = vec![0.0; sim.state_len()];
    for j in 0..road.steps() {
        sim.set_inputs(&road.z[j]).unwrap();
        sim.set_input_derivatives(&road.slope(j)).unwrap();
        sim.write_state(&mut state).unwrap();
        let outputs: Vec<u64> = (0..sim.output_count()).map(|k| sim.output(k).to_bits()).collect();
        let t = sim.time();
        match sim.do_step(H) {
            Ok(()) => {
                assert!(j < first, "step {j} of work {} > {budget} succeeded", w.work[j]);
                assert_eq!(sim.output(F_INDEX).to_bits(), w.f[j].to_bits(), "step {j}");
            }
            Err(e) => {
                assert_eq!(j, first, "{e}: work {:?}", &w.work[..=j.max(first)]);
                let e = e.to_string();
                assert!(
                    e.contains("nonlinear_step_budget = 10") && e.contains(&format!("t = {t} s")),
                    "{e}"
                );
                assert!(sim.last_step_work() <= budget, "the work up to the budget");
                sim.write_state(&mut after).unwrap();
                assert_eq!(
                    state.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                    after.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
                );
                let again: Vec<u64> = (0..sim.output_count()).map(|k| sim.output(k).to_bits()).collect();
                assert_eq!(outputs, again, "the outputs are those before the step");
                assert!(sim.output(F_INDEX).is_finite());
                // Retried without the budget, the step is the unbudgeted run's.
                sim.set_nonlinear_step_budget(0);
                sim.do_step(H).unwrap();
                assert_eq!(sim.last_step_work(), w.work[j]);
                assert_close("F after the retried step", sim.output(F_INDEX), w.f[j], 1e-9, 1.0);
                return;
            }
        }
    }
    panic!("no step failed");
}

/// Road source 3 (the streaming road of the FMU and of benches/step_worst.rs): the budget
/// error leaves the time and the road as before the step, and the retried step goes on.
#[test]
fn budget_on_the_generated_road() {
    let params = case_support::on_road("D", 25.0);
    let model = Model::new(&params).unwrap();
    let build = |budget| {
        let nl = case_support::liftoff_and_bump_stops();
        let mut sim = case_support::generated_road_simulator(&params, &model, 7, &nl);
        sim.set_nonlinear_step_budget(budget);
        sim
    };
    let (mut free, mut tight) = (build(0), build(6));
    for j in 0..20_000 {
        let (t, road) = (free.time(), free.applied_road());
        free.do_step(H).unwrap();
        match tight.do_step(H) {
            Ok(()) => assert_eq!(tight.output(F_INDEX).to_bits(), free.output(F_INDEX).to_bits()),
            Err(e) => {
                assert!(free.last_step_work() > 6, "step {j}: {e}");
                assert!(e.to_string().contains("nonlinear_step_budget = 6"), "{e}");
                assert_eq!(tight.time(), t);
                assert_eq!(tight.applied_road(), road);
                tight.set_nonlinear_step_budget(0);
                tight.do_step(H).unwrap();
                assert_close(
                    "F after the retry",
                    tight.output(F_INDEX),
                    free.output(F_INDEX),
                    1e-9,
                    1.0,
                );
                return;
            }
        }
    }
    panic!("no step of road D at 25 m/s took more than 6 work units");
}

/// `SimulatorBuilder::step_size`: the step matrices of every size a nonlinear step of h can
/// use (its event substeps and halvings) computed in `build`. On a road with event steps and
/// halvings (bump stops 2.5 cm / 3 cm; stiff friction) the run computes no exponential, and its
/// F is bit for bit the unprepared run's (the same matrices, computed earlier). Each step's work
/// is the unprepared step's less 256 per exponential that one computed.
#[test]
fn a_prepared_step_size_leaves_no_exponential_to_the_run() {
    let (model, bumps, road) = budget_case();
    let friction = Nonlinear {
        tire_liftoff: true,
        F_fr: [2000.0; NZETA],
        v_fr: 1e-4,
        ..Nonlinear::default()
    };
    let (mut events, mut halvings, mut exps_unprepared) = (0, 0, 0);
    for nl in [bumps, friction] {
        let build = |h: Option<f64>| {
            let b = Simulator::builder(&model, RoadSource::SixInputs).nonlinear(&nl);
            match h {
                Some(h) => b.step_size(h),
                None => b,
            }
            .build()
            .unwrap()
        };
        let (mut plain, mut prepared) = (build(None), build(Some(H)));
        assert_eq!(plain.discretizations_computed(), 0);
        let pinned = prepared.discretizations_computed();
        assert_eq!(pinned, 9, "h·2^-k, k = 0..=8");
        for j in 0..road.steps() {
            let before = (plain.nonlinear_stats(), prepared.nonlinear_stats());
            for sim in [&mut plain, &mut prepared] {
                sim.set_inputs(&road.z[j]).unwrap();
                sim.set_input_derivatives(&road.slope(j)).unwrap();
                sim.do_step(H).unwrap();
            }
            assert_eq!(
                prepared.output(F_INDEX).to_bits(),
                plain.output(F_INDEX).to_bits(),
                "step {j}"
            );
            let (dp, dq) = (
                plain.nonlinear_stats().since(&before.0),
                prepared.nonlinear_stats().since(&before.1),
            );
            assert_eq!(dq.exponentials, 0, "step {j}: {dq:?}");
            assert_eq!(
                prepared.last_step_work(),
                plain.last_step_work() - 256 * dp.exponentials,
                "step {j}"
            );
        }
        assert_eq!(
            prepared.discretizations_computed(),
            pinned,
            "no exponential in the run"
        );
        let s = prepared.nonlinear_stats();
        println!("prepared: {s:?}; unprepared: {:?}", plain.nonlinear_stats());
        events += s.event_steps;
        halvings += s.halvings;
        exps_unprepared += plain.nonlinear_stats().exponentials;
    }
    assert!(
        events > 100 && halvings > 0,
        "{events} event steps, {halvings} halvings"
    );
    assert!(
        exps_unprepared > 0,
        "the unprepared runs compute substep sizes' exponentials"
    );
}

/// A step size other than the prepared one works as before (its matrices computed in the
/// steps that need them, the first step of a new size free in the budget), and evicts none of
/// the prepared sizes: back at h, no exponential. Road source 3 prepares the road substep of
/// h (2 substeps of 1 ms for h = 2 ms), not h. A preparation of a bad h is refused by name.
#[test]
fn a_changed_step_size_costs_its_own_exponentials_and_keeps_the_prepared_ones() {
    let (model, nl, road) = budget_case();
    let mut sim = Simulator::builder(&model, RoadSource::SixInputs)
        .nonlinear(&nl)
        .step_size(H)
        .build()
        .unwrap();
    let pinned = sim.discretizations_computed();
    let sizes = [H, 2.0 * H, 0.7 * H, 1.3 * H, 0.9 * H, 1.1 * H, H];
    for j in 0..road.steps() {
        let h = sizes[(j / 200) % sizes.len()];
        sim.set_inputs(&road.z[j]).unwrap();
        sim.set_input_derivatives(&road.slope(j)).unwrap();
        let (d0, s0) = (sim.discretizations_computed(), sim.nonlinear_stats());
        sim.do_step(h).unwrap();
        if h == H {
            assert_eq!(sim.discretizations_computed(), d0, "step {j} of the prepared h");
            assert_eq!(sim.nonlinear_stats().since(&s0).exponentials, 0);
        }
    }
    assert!(
        sim.discretizations_computed() > pinned + 5,
        "the other sizes computed theirs"
    );

    let params = case_support::on_road("D", 25.0);
    let model = Model::new(&params).unwrap();
    let stream = StreamingRoad::new(&params, &RealizeOptions::default()).unwrap();
    let mut sim = Simulator::builder(&model, RoadSource::Generated)
        .road_signal(Box::new(stream))
        .nonlinear(&nl)
        .step_size(2.0 * H)
        .build()
        .unwrap();
    let pinned = sim.discretizations_computed();
    for _ in 0..5000 {
        sim.do_step(2.0 * H).unwrap();
    }
    let s = sim.nonlinear_stats();
    assert!(s.event_steps > 10 && s.steps == 10_000, "{s:?}");
    assert_eq!(sim.discretizations_computed(), pinned, "{s:?}");
    assert_eq!(s.exponentials, 0);
    for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        let e = sim.prepare_step_size(bad).unwrap_err().to_string();
        assert!(e.contains("step size h") && e.contains("> 0"), "{e}");
    }
}
