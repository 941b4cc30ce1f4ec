//! Seeding: the generator is the published algorithm (reference vectors of its authors, and an
//! independent implementation), a seed reproduces its realization bit for bit, and different
//! seeds give uncorrelated realizations.
#![allow(non_snake_case)]

use crate::close_support::assert_close_abs;
use kingpin::model::{Params, F_INDEX};
use kingpin::realize::prng::{SplitMix64, Xoshiro256StarStar};
use kingpin::realize::{GeneratedRoad, Playback, Realization, RealizeOptions};
use kingpin::sim::RoadSignal;
use rand_xoshiro::rand_core::{RngCore, SeedableRng};

#[test]
fn splitmix64_matches_the_reference_implementation() {
    // splitmix64.c by S. Vigna, as quoted in the rand_xoshiro test suite.
    let expected: [u64; 10] = [
        1985237415132408290,
        2979275885539914483,
        13511426838097143398,
        8488337342461049707,
        15141737807933549159,
        17093170987380407015,
        16389528042912955399,
        13177319091862933652,
        10841969400225389492,
        17094824097954834098,
    ];
    let mut rng = SplitMix64::new(1477776061723855037);
    for e in expected {
        assert_eq!(rng.next_u64(), e);
    }
}

#[test]
fn xoshiro256starstar_matches_the_reference_implementation() {
    // xoshiro256starstar.c by D. Blackman and S. Vigna from the state {1, 2, 3, 4}.
    let expected: [u64; 10] = [
        11520,
        0,
        1509978240,
        1215971899390074240,
        1216172134540287360,
        607988272756665600,
        16172922978634559625,
        8476171486693032832,
        10595114339597558777,
        2904607092377533576,
    ];
    let mut rng = Xoshiro256StarStar::from_state([1, 2, 3, 4]);
    for e in expected {
        assert_eq!(rng.next_u64(), e);
    }
}

#[test]
fn seeding_matches_an_independent_implementation() {
    for seed in [0u64, 1, 7, 42, u64::MAX, 0x9E37_79B9_7F4A_7C15] {
        let mut ours = Xoshiro256StarStar::seed_from_u64(seed);
        let mut theirs = rand_xoshiro::Xoshiro256StarStar::seed_from_u64(seed);
        for _ in 0..1000 {
            let x = theirs.next_u64();
            let mut copy = ours.clone();
            assert_eq!(ours.next_u64(), x, "seed {seed}");
            assert_eq!(copy.next_f64(), (x >> 11) as f64 / 9007199254740992.0);
        }
    }
}

fn bits(x: f64) -> u64 {
    x.to_bits()
}

#[test]
fn the_same_seed_gives_identical_bits() {
    let p = Params::default();
    let opts = RealizeOptions {
        seed: 7,
        ..Default::default()
    };
    let (a, b) = (
        Realization::new(&p, &opts).unwrap(),
        Realization::new(&p, &opts).unwrap(),
    );
    for (za, zb) in a.lines().coeffs().iter().zip(b.lines().coeffs()) {
        assert_eq!((bits(za.re), bits(za.im)), (bits(zb.re), bits(zb.im)));
    }
    let (pa, pb) = (
        Playback::from_realization(&a).unwrap(),
        Playback::from_realization(&b).unwrap(),
    );
    let (ra, rb) = (
        GeneratedRoad::new(&p, &opts).unwrap(),
        GeneratedRoad::new(&p, &opts).unwrap(),
    );
    for i in 0..pa.len() {
        let (sa, sb) = (pa.signal(i).unwrap(), pb.signal(i).unwrap());
        for j in 0..sa.len() {
            assert_eq!(
                bits(sa.grid_value(j)),
                bits(sb.grid_value(j)),
                "output {i}, sample {j}"
            );
            assert_eq!(
                bits(sa.grid_slope(j)),
                bits(sb.grid_slope(j)),
                "output {i}, sample {j}"
            );
        }
    }
    for axle in 0..6 {
        for t in [0.0, 0.123, 17.5, 51.0, 1e4] {
            let (x, y) = (ra.sample(axle, t), rb.sample(axle, t));
            assert_eq!((bits(x.0), bits(x.1)), (bits(y.0), bits(y.1)));
        }
    }
    // A change of seed changes the realization.
    let c = Realization::new(
        &p,
        &RealizeOptions {
            seed: 8,
            ..Default::default()
        },
    )
    .unwrap();
    assert_ne!(bits(c.lines().coeffs()[100].re), bits(a.lines().coeffs()[100].re));
}

/// Pearson correlation of two equally long series.
fn corr(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let syy: f64 = y.iter().map(|b| (b - my).powi(2)).sum();
    sxy / (sxx * syy).sqrt()
}

#[test]
fn neighbouring_seeds_give_uncorrelated_draws() {
    // For independent uniform streams of length L the sample correlation has sd 1/√L.
    let l = 1 << 16;
    for seed in 0..8u64 {
        let draw = |s: u64| {
            let mut r = Xoshiro256StarStar::seed_from_u64(s);
            (0..l).map(|_| r.next_f64()).collect::<Vec<_>>()
        };
        let c = corr(&draw(seed), &draw(seed + 1));
        assert_close_abs(
            format_args!("seeds {seed}, {}: corr {c}", seed + 1),
            c,
            0.0,
            5.0 / (l as f64).sqrt(),
        );
    }
}

#[test]
fn different_seeds_give_uncorrelated_realizations() {
    // Two realizations with the same amplitudes |c_k| and independent uniform phases have,
    // over a period, corr = Σ_k w_k·cos(φ_k − φ′_k) with w_k = |c_k|²/Σ|c|²: mean 0 and
    // sd = √(Σ w_k²/2) — set by the effective number of lines 1/Σw², not by the sample count
    // (the samples of one realization are strongly correlated). Each pair gets |z| < 5, and
    // over 12 pairs the mean of z² (expected 1) stays below 3.
    let p = Params::default();
    let base = Realization::new(&p, &RealizeOptions::default()).unwrap();
    let n = base.grid_size();
    for (name, signal) in [("zeta_1", None), ("F", Some(F_INDEX))] {
        let series = |seed: u64| {
            let r = Realization::new(
                &p,
                &RealizeOptions {
                    seed,
                    ..Default::default()
                },
            )
            .unwrap();
            match signal {
                None => {
                    let s = r.road_signal(0, n).unwrap();
                    (0..n).map(|j| s.grid_value(j)).collect::<Vec<_>>()
                }
                Some(i) => r.output_values(i, n).unwrap(),
            }
        };
        let w: Vec<f64> = match signal {
            None => base.lines().coeffs().iter().map(|z| z.norm_sqr()).collect(),
            Some(i) => base
                .output_coefficients(i)
                .unwrap()
                .iter()
                .map(|z| z.norm_sqr())
                .collect(),
        };
        let total: f64 = w.iter().sum();
        let sd = (w.iter().map(|x| (x / total).powi(2)).sum::<f64>() / 2.0).sqrt();
        let mut z2 = 0.0;
        let pairs = 12;
        for pair in 0..pairs {
            let c = corr(&series(2 * pair + 100), &series(2 * pair + 101));
            let z = c / sd;
            assert_close_abs(
                format_args!(
                    "{name}: seeds {}, {}: corr {c}, sd {sd}",
                    2 * pair + 100,
                    2 * pair + 101
                ),
                z,
                0.0,
                5.0,
            );
            z2 += z * z;
        }
        z2 /= pairs as f64;
        println!(
            "{name}: effective lines {:.0}, sd of corr {sd:.4}, mean z^2 over {pairs} pairs {z2:.2}",
            0.5 / (sd * sd)
        );
        assert!(z2 < 3.0, "{name}: mean z^2 = {z2}");
    }
}
