//! The realization reproduces the spectral analysis: Fig. 14 (σ_F from the time series against
//! σ_F from the PSD integral of the core) and the road periodogram against the target PSD.
#![allow(non_snake_case)]

use crate::case_support::on_road;
use crate::close_support::assert_close_abs;
use kingpin::model::{Params, F_INDEX};
use kingpin::realize::{Amplitudes, Realization, RealizeOptions};
use kingpin::road::Excitation;
use kingpin::spectral::{Spectral, SpectralOptions, C64};
use rustfft::FftPlanner;

/// σ of a sampled period: the root mean square of the samples (they have no mean).
fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

#[test]
fn fig14_sigma_of_the_force_realization_matches_the_spectral_sigma() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    println!("road  v [m/s]  3 sigma_F spectral [N]  3 sigma_F realization [N]  difference");
    let mut worst = 0.0f64;
    for road in ["B", "C", "D"] {
        for v in [5.0, 10.0, 15.0, 20.0, 25.0] {
            let p = on_road(road, v);
            let sigma_spectral = spectral.sigma_F(&p.road, v).unwrap();
            let r = Realization::new(
                &p,
                &RealizeOptions {
                    seed: 2024,
                    ..Default::default()
                },
            )
            .unwrap();
            let f = r.output_values(F_INDEX, r.grid_size()).unwrap();
            let sigma_realized = rms(&f);
            let rel = sigma_realized / sigma_spectral - 1.0;
            worst = worst.max(rel.abs());
            println!(
                "{road}     {v:>5}  {:>22.1}  {:>25.1}  {:+.3} %",
                3.0 * sigma_spectral,
                3.0 * sigma_realized,
                100.0 * rel
            );
            assert_close_abs(
                format_args!("road {road}, v = {v}: {sigma_realized} vs {sigma_spectral}"),
                rel,
                0.0,
                0.01,
            );
        }
    }
    println!("worst |difference| = {:.3} %", 100.0 * worst);
}

#[test]
fn road_periodogram_equals_the_target_psd_on_the_lines() {
    for (road, v) in [("C", 20.0), ("B", 5.0), ("D", 25.0)] {
        let p = on_road(road, v);
        let opts = RealizeOptions {
            seed: 11,
            ..Default::default()
        };
        let r = Realization::new(&p, &opts).unwrap();
        let n = r.grid_size();
        let zeta = r.road_signal(0, n).unwrap();
        // Forward DFT of the samples (a different transform from the generator's inverse one).
        let mut x: Vec<C64> = (0..n).map(|j| C64::new(zeta.grid_value(j), 0.0)).collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut x);
        let exc = Excitation {
            road: p.road,
            l_op: p.l_op,
            v,
        };
        let d_omega = 2.0 * std::f64::consts::PI * opts.df;
        // One-sided periodogram per rad/s: line amplitude a_k = 2|X_k|/N, P_k = a_k²/(2·Δω).
        let periodogram = |k: usize| (2.0 * x[k].norm() / n as f64).powi(2) / (2.0 * d_omega);
        let target_max = (1..=r.lines().k_max())
            .map(|k| exc.S_df(k as f64 * d_omega))
            .fold(0.0, f64::max);
        let mut in_band = 0;
        for k in 1..n / 2 {
            let target = if k <= r.lines().k_max() {
                exc.S_df(k as f64 * d_omega)
            } else {
                0.0
            };
            let got = periodogram(k);
            if target > 0.0 {
                in_band += 1;
                // Relative 1e-9, or FFT rounding (~1e-24 of the largest line) near the zeros
                // of the footprint filter.
                let tol = 1e-9 * target + 1e-20 * target_max;
                assert_close_abs(
                    format_args!("road {road} v {v} line {k}: {got} vs {target}"),
                    got,
                    target,
                    tol,
                );
            } else {
                assert!(
                    got < 1e-20 * target_max,
                    "road {road} v {v}: bin {k} outside the band holds {got}"
                );
            }
        }
        println!("road {road}, v = {v}: periodogram = S_df on {in_band} lines to 1e-9 (relative), zero on the other {} bins", n / 2 - 1 - in_band);
        assert!(in_band > 900, "only {in_band} lines in the band");
    }
}

#[test]
fn rayleigh_amplitudes_keep_the_mean_square() {
    // E[σ²] over seeds equals the deterministic σ²; with A_k² scaled by Exp(1) factors the
    // standard error of the seed-average of σ² is √(Σ_k (A_k²/2)²)/√seeds.
    let p = on_road("C", 20.0);
    let det = Realization::new(&p, &RealizeOptions::default()).unwrap();
    let var_det = det.lines().sigma().powi(2);
    let sd_one = (det
        .lines()
        .coeffs()
        .iter()
        .map(|z| (z.norm_sqr() / 2.0).powi(2))
        .sum::<f64>())
    .sqrt();
    let seeds = 64;
    let mean_var = (0..seeds)
        .map(|seed| {
            let opts = RealizeOptions {
                seed,
                amplitudes: Amplitudes::Rayleigh,
                ..Default::default()
            };
            Realization::new(&p, &opts).unwrap().lines().sigma().powi(2)
        })
        .sum::<f64>()
        / seeds as f64;
    let z = (mean_var - var_det) / (sd_one / (seeds as f64).sqrt());
    println!(
        "Rayleigh: mean sigma^2 / deterministic = {:.4}, z = {z:.2}",
        mean_var / var_det
    );
    assert_close_abs(format_args!("z = {z}"), z, 0.0, 4.0);
    // And the amplitudes are random: σ differs between seeds, the phases do not change.
    let a = Realization::new(
        &p,
        &RealizeOptions {
            seed: 5,
            amplitudes: Amplitudes::Rayleigh,
            ..Default::default()
        },
    )
    .unwrap();
    let b = Realization::new(
        &p,
        &RealizeOptions {
            seed: 5,
            ..Default::default()
        },
    )
    .unwrap();
    assert!((a.lines().sigma() / b.lines().sigma() - 1.0).abs() > 1e-6);
    for (za, zb) in a.lines().coeffs().iter().zip(b.lines().coeffs()) {
        if zb.norm() > 0.0 {
            assert!((za / za.norm() - zb / zb.norm()).norm() < 1e-12, "{za} vs {zb}");
        }
    }
}
