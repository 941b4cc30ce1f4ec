//! The fast realization (inverse FFT + Hermite interpolation) against an independent slow
//! reference: the cosine sum Σ_k |c_k|·cos(ω_k t + arg c_k) evaluated directly, with the line
//! coefficients rebuilt here from S_df, the generator's draws and the core's h_F(iω).
#![allow(non_snake_case)]

use crate::case_support::on_road;
use crate::close_support::assert_close_abs;
use kingpin::model::{Params, F_INDEX};
use kingpin::realize::prng::Xoshiro256StarStar;
use kingpin::realize::{irfft, GeneratedRoad, Playback, Realization, RealizeOptions};
use kingpin::road::Excitation;
use kingpin::sim::RoadSignal;
use kingpin::spectral::{Spectral, SpectralOptions, C64};
use std::f64::consts::PI;

/// The force lines H_F(iω_k)·Z_k of the reference road lines, with H_F from the core at any ω.
fn reference_force_lines(p: &Params, road: &[(f64, C64)]) -> Vec<(f64, C64)> {
    let spectral = Spectral::new(
        p,
        SpectralOptions {
            f_max: 20.0,
            n_points: 3,
        },
    )
    .unwrap();
    road.iter().map(|&(w, z)| (w, spectral.h_F(w, p.v) * z)).collect()
}

/// Z_k of the module docs, rebuilt from the definitions: A_k = √(2·S_df·Δω), φ_k = 2π·u_k with
/// two draws per line.
fn reference_road_lines(p: &Params, opts: &RealizeOptions) -> Vec<(f64, C64)> {
    let exc = Excitation {
        road: p.road,
        l_op: p.l_op,
        v: p.v,
    };
    let d_omega = 2.0 * PI * opts.df;
    let mut rng = Xoshiro256StarStar::seed_from_u64(opts.seed);
    let k_max = (opts.f_max / opts.df + 1e-9).floor() as usize;
    (1..=k_max)
        .map(|k| {
            let phase = 2.0 * PI * rng.next_f64();
            rng.next_f64();
            let omega = k as f64 * d_omega;
            (
                omega,
                C64::from_polar((2.0 * exc.S_df(omega) * d_omega).sqrt(), phase),
            )
        })
        .collect()
}

/// Σ_k Re(c_k·e^{iω_k t}) and its time derivative, term by term.
fn cosine_sum(lines: &[(f64, C64)], t: f64) -> (f64, f64) {
    lines.iter().fold((0.0, 0.0), |(y, dy), (w, c)| {
        let e = c * C64::from_polar(1.0, w * t);
        (y + e.re, dy - w * e.im)
    })
}

fn sigma(lines: &[(f64, C64)]) -> f64 {
    (lines.iter().map(|(_, c)| c.norm_sqr()).sum::<f64>() / 2.0).sqrt()
}

/// Off-grid test times spread over several periods, from a fixed integer sequence.
fn test_times(count: usize, span: f64) -> Vec<f64> {
    let mut rng = Xoshiro256StarStar::seed_from_u64(12345);
    (0..count).map(|_| (rng.next_f64() * 2.0 - 0.5) * span).collect()
}

#[test]
fn inverse_ffts_equal_direct_sums() {
    let mut rng = Xoshiro256StarStar::seed_from_u64(99);
    // Line counts from one line to the full n/2: only the signed band |k'| < K of the
    // half-size spectrum is filled, and it is split into m/b transforms of size b ≥ 2K
    // (b ≥ 1024), so n = 8192 runs 4, 2 and 1 transforms (K = 512 fills b = 1024 up to
    // one bin); every edge must be right.
    let small = [8usize, 64, 250, 1024].into_iter().flat_map(|n| {
        [1, 2, 3, n / 4, n / 2 - 1, n / 2]
            .into_iter()
            .map(move |lines| (n, lines))
    });
    let split = [1, 3, 512, 513, 1024, 1025].map(|lines| (8192, lines));
    let cases = small.chain(split);
    for (n, lines) in cases {
        let coeffs: Vec<C64> = (0..lines)
            .map(|_| C64::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5))
            .collect();
        let values = irfft::values(&coeffs, n);
        let packed = irfft::values_and_slopes(&coeffs, n);
        for j in 0..n {
            let (mut y, mut hdy) = (coeffs[0].re, 0.0);
            for (k, c) in coeffs.iter().enumerate().skip(1) {
                let a = 2.0 * PI * (k * j % n) as f64 / n as f64;
                let e = c * C64::from_polar(1.0, a);
                y += e.re;
                hdy -= 2.0 * PI * k as f64 / n as f64 * e.im;
            }
            assert_close_abs(
                format_args!("n = {n}, j = {j}: {} vs {y}", values[j]),
                values[j],
                y,
                1e-12 * lines as f64,
            );
            assert_close_abs(
                format_args!("n = {n}, j = {j}: {} vs {y}", packed[j].re),
                packed[j].re,
                y,
                1e-12 * lines as f64,
            );
            assert_close_abs(
                format_args!("slope n = {n}, j = {j}: {} vs {hdy}", packed[j].im),
                packed[j].im,
                hdy,
                1e-11 * lines as f64,
            );
        }
    }
}

#[test]
fn road_and_force_on_the_grid_equal_the_direct_cosine_sum() {
    let p = on_road("C", 20.0);
    let opts = RealizeOptions {
        seed: 7,
        ..Default::default()
    };
    let r = Realization::new(&p, &opts).unwrap();
    let n = r.grid_size();
    let road = reference_road_lines(&p, &opts);
    let force = reference_force_lines(&p, &road);
    let zeta = r.road_signal(0, n).unwrap();
    let f_values = r.output_values(F_INDEX, n).unwrap();
    let f_signal = r.output_signal(F_INDEX, n).unwrap();
    let (s_road, s_force) = (sigma(&road), sigma(&force));
    let mut worst = [0.0f64; 3];
    for j in (0..n).step_by(n / 97) {
        let t = j as f64 * r.period() / n as f64;
        let (z_ref, dz_ref) = cosine_sum(&road, t);
        let (f_ref, _) = cosine_sum(&force, t);
        worst[0] = worst[0].max((zeta.grid_value(j) - z_ref).abs() / s_road);
        worst[1] = worst[1].max((f_values[j] - f_ref).abs() / s_force);
        worst[2] = worst[2].max((f_signal.grid_value(j) - f_ref).abs() / s_force);
        let s_slope = sigma(&road.iter().map(|&(w, z)| (w, z * w)).collect::<Vec<_>>());
        assert_close_abs(
            format_args!("slope at t = {t}"),
            zeta.grid_slope(j),
            dz_ref,
            1e-9 * s_slope,
        );
    }
    println!(
        "grid n = {n}: max |fast - direct| / sigma: zeta_1 {:.1e}, F (values) {:.1e}, F (signal) {:.1e}",
        worst[0], worst[1], worst[2]
    );
    assert!(worst.iter().all(|&e| e < 1e-9), "{worst:?}");
}

#[test]
fn interpolation_off_the_grid_is_within_half_a_percent_of_sigma() {
    for (road_class, v) in [("C", 20.0), ("B", 5.0), ("D", 25.0)] {
        let p = on_road(road_class, v);
        let opts = RealizeOptions {
            seed: 3,
            ..Default::default()
        };
        let r = Realization::new(&p, &opts).unwrap();
        let road = reference_road_lines(&p, &opts);
        let force = reference_force_lines(&p, &road);
        let generated = GeneratedRoad::from_realization(&r).unwrap();
        let playback = Playback::from_realization(&r).unwrap();
        let theta = p.delays();
        let road_slope: Vec<(f64, C64)> = road.iter().map(|&(w, z)| (w, z * w)).collect();
        let (s_z, s_dz, s_f) = (sigma(&road), sigma(&road_slope), sigma(&force));
        let (mut e_z, mut e_dz, mut e_f) = (0.0f64, 0.0f64, 0.0f64);
        for t in test_times(400, r.period()) {
            for (axle, th) in theta.iter().enumerate() {
                let (z, dz) = generated.sample(axle, t);
                let (z_ref, dz_ref) = cosine_sum(&road, t - th);
                e_z = e_z.max((z - z_ref).abs() / s_z);
                e_dz = e_dz.max((dz - dz_ref).abs() / s_dz);
            }
            e_f = e_f.max((playback.output(F_INDEX, t) - cosine_sum(&force, t).0).abs() / s_f);
        }
        println!("road {road_class}, v = {v}: max off-grid error / sigma: zeta {e_z:.1e}, dzeta/dt {e_dz:.1e}, F {e_f:.1e}");
        assert!(e_z < 5e-3 && e_dz < 5e-3 && e_f < 5e-3, "{e_z} {e_dz} {e_f}");
    }
}

#[test]
fn every_output_plays_back_its_own_transmittance_and_the_road_agrees() {
    let p = on_road("C", 15.0);
    let opts = RealizeOptions {
        seed: 21,
        ..Default::default()
    };
    let r = Realization::new(&p, &opts).unwrap();
    let playback = Playback::from_realization(&r).unwrap();
    let generated = GeneratedRoad::from_realization(&r).unwrap();
    let model = r.model();
    assert_eq!(playback.len(), model.outputs.len());
    let road = reference_road_lines(&p, &opts);
    let spectral = Spectral::new(
        &p,
        SpectralOptions {
            f_max: 20.0,
            n_points: 3,
        },
    )
    .unwrap();
    let theta = p.delays();
    let times = test_times(60, r.period());
    for (index, out) in model.outputs.iter().enumerate() {
        // The output's per-input transmittances from the core, combined with the delays (57).
        let transfer = spectral.transfer(index);
        let lines: Vec<(f64, C64)> = road
            .iter()
            .map(|&(w, z)| (w, kingpin::spectral::six_input(&transfer.eval(w), w, &theta) * z))
            .collect();
        let s = sigma(&lines);
        for &t in &times {
            let err = (playback.output(index, t) - cosine_sum(&lines, t).0).abs();
            assert!(err < 5e-3 * s, "{}: t = {t}: error {err}, sigma {s}", out.name);
        }
    }
    // road_i of the playback (mode 2) is the generated road under axle i (mode 1's input).
    for axle in 0..6 {
        let index = model.output_index(&format!("road_{}", axle + 1)).unwrap();
        for &t in &times {
            let (z, _) = generated.sample(axle, t);
            assert_close_abs(
                format_args!("axle {axle}, t = {t}"),
                playback.output(index, t),
                z,
                1e-12,
            );
        }
    }
    // Out-of-range indices give NaN, never a panic.
    assert!(playback.output(model.outputs.len(), 1.0).is_nan());
    assert!(generated.sample(6, 1.0).0.is_nan());
}

#[test]
fn realizations_repeat_with_the_period_one_over_df() {
    let p = on_road("D", 10.0);
    let opts = RealizeOptions {
        seed: 4,
        df: 0.05,
        ..Default::default()
    };
    let r = Realization::new(&p, &opts).unwrap();
    assert_close_abs("period", r.period(), 20.0, 1e-12);
    let playback = Playback::from_realization(&r).unwrap();
    let generated = GeneratedRoad::from_realization(&r).unwrap();
    let s = playback.signal(F_INDEX).unwrap().rms();
    for t in test_times(50, 20.0) {
        for m in [-3.0, 1.0, 7.0] {
            let shifted = t + m * r.period();
            assert_close_abs(
                "F a whole number of periods later",
                playback.output(F_INDEX, shifted),
                playback.output(F_INDEX, t),
                1e-9 * s,
            );
            let (a, b) = (generated.sample(3, shifted), generated.sample(3, t));
            assert_close_abs(
                "road a whole number of periods later",
                a.0,
                b.0,
                1e-9 * a.0.abs().max(1e-3),
            );
        }
    }
}
