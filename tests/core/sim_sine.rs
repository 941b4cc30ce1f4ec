//! Sine response of the time-domain integrator against the core's frequency response.
//!
//! The road under axle k is sin(ω(t − θ_k)) at two speeds and seven frequencies 0.5–15 Hz,
//! h = 1 ms, through road source 1 (six inputs, delayed sines computed here) and road source 2
//! (ζ_1 only, delayed by the integrator). After the transients (> 30 time constants of the
//! slowest mode) the complex amplitude of F is taken over an integer number of periods.
//!
//! Two references, both from the modal frequency response (`spectral`), independent of the
//! matrix exponential:
//! - H_F(iω) itself (`Spectral::h_F`). With chord slopes (ζ(t_{n+1}) − ζ(t_n))/h, i.e. the
//!   linear interpolation of the sampled road that fmpy's `set_input_derivatives` produces,
//!   the sampled F must match it within 0.1 %. The residual is the interpolation's
//!   own error, ≈ −(ωh)²/12 = −0.07 % at 15 Hz.
//! - The exact response to the *held* input: the hold turns the sine into e^{iωt}·r(t) with r
//!   h-periodic, whose Fourier coefficients c_m are closed-form, so the sampled output is
//!   Σ_k e^{−iωθ_k} [Σ_m c_m·c·(iω_m − A)⁻¹·B_k + d_k + β·d_{v,k}], ω_m = ω + 2πm/h. This holds
//!   for any hold, including the tangent (exact-derivative) slopes whose error against H_F
//!   is +(ωh)²/6 = 0.15 % at 15 Hz; the integrator must reproduce it to ~1e-9.
use kingpin::model::modal::{Modal, Transfer};
use kingpin::model::state_space::StateOutput;
use kingpin::model::{Model, Params, F_INDEX, NZETA};
use kingpin::sim::{RoadSource, Simulator};
use kingpin::spectral::{Spectral, SpectralOptions, C64};
use std::f64::consts::PI;

const H: f64 = 1e-3;
const FREQS: [f64; 7] = [0.5, 1.0, 2.0, 4.0, 8.0, 12.0, 15.0];
const SPEEDS: [f64; 2] = [5.0, 25.0];
/// Fit window: 4 s holds an integer number of periods of every frequency above.
const FIT_STEPS: usize = 4000;
/// Terms m = −M..M of the alias sum. They fall off like 1/m² for the tangent hold (its held
/// signal jumps at every step) and 1/m³ for the chord; the 1/m² tail is added in closed form.
const ALIASES: i32 = 400;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Hold {
    /// dζ/dt(t_n): FMI's extrapolation polynomial with the exact derivative.
    Tangent,
    /// (ζ(t_{n+1}) − ζ(t_n))/h: linear interpolation between the samples.
    Chord,
}

/// Slope factor β of the hold: on step n the complex input e^{iωt} is held as e^{iωt_n}(1 + βτ).
fn beta(hold: Hold, omega: f64) -> C64 {
    match hold {
        Hold::Tangent => C64::new(0.0, omega),
        Hold::Chord => (C64::new(0.0, omega * H).exp() - 1.0) / H,
    }
}

/// c_m = (1/h)∫_0^h (1 + βτ)·e^{−iω_mτ} dτ, in closed form with u = ω_m·h.
fn hold_coefficient(b: C64, omega_m: f64) -> C64 {
    let u = omega_m * H;
    let e = C64::new(0.0, -u).exp();
    let i = C64::new(0.0, 1.0);
    let j0 = (1.0 - e) / (i * u);
    let j1 = (e * (1.0 + i * u) - 1.0) / (u * u);
    j0 + b * H * j1
}

struct Reference {
    spectral: Spectral,
    /// c·(iω − A)⁻¹·B per input: the state part of F, without d and d_v.
    state_part: Transfer,
    out: StateOutput,
    slowest_decay: f64,
}

impl Reference {
    fn new(params: &Params) -> Reference {
        let spectral = Spectral::new(
            params,
            SpectralOptions {
                f_max: 20.0,
                n_points: 3,
            },
        )
        .unwrap();
        let model = &spectral.model;
        let modal = Modal::new(&model.ss.A, &model.ss.B).expect("modal form of the default model");
        let slowest_decay = modal.poles.iter().map(|l| -l.re).fold(f64::INFINITY, f64::min);
        let out = model.ss.output(&model.outputs[F_INDEX].row);
        let state_only = StateOutput {
            d: out.d * 0.0,
            d_v: out.d_v * 0.0,
            ..out
        };
        let state_part = Transfer::new(Some(&modal), &model.ss.A, &model.ss.B, &state_only);
        Reference {
            spectral,
            state_part,
            out,
            slowest_decay,
        }
    }

    fn held(&self, hold: Hold, omega: f64, theta: &[f64; NZETA]) -> C64 {
        let b = beta(hold, omega);
        let omega_s = 2.0 * PI / H;
        let term = |m: i32| {
            let w = omega + m as f64 * omega_s;
            let c = hold_coefficient(b, w);
            self.state_part.eval(w).map(|g| c * g)
        };
        let mut per_input = [C64::new(0.0, 0.0); NZETA];
        for m in -ALIASES..=ALIASES {
            let t = term(m);
            for k in 0..NZETA {
                per_input[k] += t[k];
            }
        }
        // Σ_{|m|>M} C/m² ≈ (term_M + term_−M)·(M − ½), leaving an O(1/M²) remainder.
        let (last_pos, last_neg) = (term(ALIASES), term(-ALIASES));
        for k in 0..NZETA {
            per_input[k] += (last_pos[k] + last_neg[k]) * (ALIASES as f64 - 0.5);
        }
        (0..NZETA)
            .map(|k| {
                (per_input[k] + self.out.d[k] + b * self.out.d_v[k]) * C64::from_polar(1.0, -omega * theta[k])
            })
            .sum()
    }
}

/// Complex amplitude Y of F, F_n = Im(Y·e^{iωt_n}), read after the inputs at t_n are set.
fn simulate(model: &Model, source: RoadSource, hold: Hold, omega: f64, settle: f64) -> C64 {
    let theta = model.params.delays();
    let mut sim = Simulator::builder(model, source).build().unwrap();
    let n_settle = (settle / H).ceil() as usize;
    let mut acc = C64::new(0.0, 0.0);
    for n in 0..n_settle + FIT_STEPS {
        let t = n as f64 * H;
        let road = |k: usize, t: f64| (omega * (t - theta[k])).sin();
        let z: [f64; NZETA] = std::array::from_fn(|k| road(k, t));
        let zd: [f64; NZETA] = std::array::from_fn(|k| match hold {
            Hold::Tangent => omega * (omega * (t - theta[k])).cos(),
            Hold::Chord => (road(k, t + H) - z[k]) / H,
        });
        sim.set_inputs(&z).unwrap();
        sim.set_input_derivatives(&zd).unwrap();
        if n >= n_settle {
            acc += sim.output(F_INDEX) * C64::from_polar(1.0, -omega * t);
        }
        sim.do_step(H).unwrap();
    }
    acc * C64::new(0.0, 2.0 / FIT_STEPS as f64)
}

#[test]
fn sine_response_matches_the_frequency_response() {
    println!(
        "{:>5} {:>5} {:>7} {:>2} | {:>12} {:>9} {:>9} | {:>10}",
        "v", "f Hz", "hold", "rs", "|H_F| N/m", "amp err", "phase err", "vs held"
    );
    let mut worst_raw: f64 = 0.0;
    let mut worst_held = [0.0_f64; 2];
    for v in SPEEDS {
        let params = Params {
            v,
            ..Params::default()
        };
        let reference = Reference::new(&params);
        let model = Model::new(&params).unwrap();
        let theta = params.delays();
        let theta_max = theta.iter().fold(0.0_f64, |a, &b| a.max(b));
        // The last axle starts moving at θ_max; then 30 time constants of the slowest mode.
        let settle = theta_max + 30.0 / reference.slowest_decay;
        for f in FREQS {
            let omega = 2.0 * PI * f;
            let h_f = reference.spectral.h_F(omega, v);
            for hold in [Hold::Chord, Hold::Tangent] {
                let held = reference.held(hold, omega, &theta);
                for (si, source) in [RoadSource::SixInputs, RoadSource::FrontAxleDelayed]
                    .into_iter()
                    .enumerate()
                {
                    let y = simulate(&model, source, hold, omega, settle);
                    let raw = y / h_f - 1.0;
                    let vs_held = (y / held - 1.0).norm();
                    println!(
                        "{v:5.1} {f:5.1} {:>7} {:>2} | {:12.1} {:+9.2e} {:+9.2e} | {vs_held:10.2e}",
                        format!("{hold:?}"),
                        source.code(),
                        h_f.norm(),
                        y.norm() / h_f.norm() - 1.0,
                        (y / h_f).arg()
                    );
                    worst_held[si] = worst_held[si].max(vs_held);
                    if hold == Hold::Chord {
                        worst_raw = worst_raw.max(raw.norm());
                        assert!(
                            raw.norm() < 1e-3,
                            "v = {v}, f = {f} Hz, road_source {}: F deviates {:.3e} from H_F",
                            source.code(),
                            raw.norm()
                        );
                    }
                }
            }
        }
    }
    println!(
        "worst |Y/H_F − 1| (chord): {worst_raw:.2e}; worst |Y/Y_held − 1|: source 1 {:.2e}, source 2 {:.2e}",
        worst_held[0], worst_held[1]
    );
    // Source 1 is the exact discretization alone; source 2 adds the delay line's cubic
    // interpolation between samples (at most (ωh)⁴·0.023 = 1.8e-6 of the road at 15 Hz).
    assert!(
        worst_held[0] < 1e-10,
        "source 1 vs the held-input response: {:.3e}",
        worst_held[0]
    );
    assert!(
        worst_held[1] < 2e-6,
        "source 2 vs the held-input response: {:.3e}",
        worst_held[1]
    );
    // The chord hold's residual against H_F is the interpolation error itself: it must show.
    assert!(worst_raw > 1e-4, "suspiciously exact: {worst_raw:.3e}");
}
