//! Crossing rates and extremes over a duration (`spectral::extremes`), checked two independent
//! ways: the moments against a brute-force dense solve, and the rates and the expected largest
//! value against counts in long realizations of F (the time series of `realize`).
#![allow(non_snake_case)]

use crate::case_support::on_road;
use crate::close_support::{assert_close, assert_close_abs};
use crate::moments_reference::moments_slow;
use kingpin::model::{Params, F_INDEX};
use kingpin::realize::{Realization, RealizeOptions};
use kingpin::spectral::{Spectral, SpectralMoments, SpectralOptions};

#[test]
fn moments_equal_a_brute_force_reference() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    for (road, v) in [("C", 5.0), ("C", 20.0), ("D", 25.0)] {
        let p = on_road(road, v);
        let fast = spectral.moments(&p.road, v).unwrap();
        let slow = moments_slow(&p, 20.0, 40_000, &[0, 2, 4]);
        for (name, a, b) in [
            ("m0", fast.m0, slow[0]),
            ("m2", fast.m2, slow[1]),
            ("m4", fast.m4, slow[2]),
        ] {
            assert_close(format_args!("{road} {v}: {name}"), a, b, 5e-4, 0.0);
        }
        assert_eq!(fast.sigma(), spectral.sigma_F(&p.road, v).unwrap());
    }
}

/// Up-crossings of `level` in one period of a periodic sampled signal.
fn upcrossings(x: &[f64], level: f64) -> usize {
    (0..x.len())
        .filter(|&i| x[i] < level && x[(i + 1) % x.len()] >= level)
        .count()
}

/// Local maxima in one period of a periodic sampled signal.
fn peaks(x: &[f64]) -> usize {
    let n = x.len();
    (0..n)
        .filter(|&i| x[i] > x[(i + n - 1) % n] && x[i] >= x[(i + 1) % n])
        .count()
}

/// One long period of F (T = 1/df = 1638.4 s, 32 768 lines, dt = 3.1 ms) per seed.
fn long_force(p: &Params, seed: u64) -> (Vec<f64>, f64) {
    let r = Realization::new(
        p,
        &RealizeOptions {
            df: 20.0 / 32_768.0,
            seed,
            ..Default::default()
        },
    )
    .unwrap();
    let n = r.grid_size();
    assert!(n >= 1 << 19, "grid {n}");
    (r.output_values(F_INDEX, n).unwrap(), r.period())
}

fn moments(p: &Params) -> SpectralMoments {
    Spectral::new(p, SpectralOptions::default())
        .unwrap()
        .moments(&p.road, p.v)
        .unwrap()
}

#[test]
fn crossing_and_peak_rates_match_counts_in_long_realizations() {
    for (road, v) in [("C", 20.0), ("B", 5.0)] {
        let p = on_road(road, v);
        let m = moments(&p);
        let sigma = m.sigma();
        let (mut count, mut time) = ([0usize; 4], 0.0);
        for seed in [3, 4] {
            let (f, period) = long_force(&p, seed);
            for (c, level) in count.iter_mut().zip([0.0, sigma, 2.0 * sigma]) {
                *c += upcrossings(&f, level);
            }
            count[3] += peaks(&f);
            time += period;
        }
        let expected = [
            m.upcrossing_rate(0.0) * time,
            m.upcrossing_rate(sigma) * time,
            m.upcrossing_rate(2.0 * sigma) * time,
            m.nu_p() * time,
        ];
        // 20 000-26 000, 12 000-16 000, about 3 000 and 30 000-43 000 events: each tolerance is
        // about three Poisson standard deviations.
        for (i, (name, tol)) in [
            ("zero", 0.015),
            ("1 sigma", 0.02),
            ("2 sigma", 0.05),
            ("peaks", 0.015),
        ]
        .into_iter()
        .enumerate()
        {
            let rel = count[i] as f64 / expected[i] - 1.0;
            println!(
                "{road} {v} m/s {name}: counted {}, Rice {:.0} ({:+.2} %)",
                count[i],
                expected[i],
                100.0 * rel
            );
            assert_close_abs(
                format_args!("{road} {v}: {name}: {} vs {}", count[i], expected[i]),
                rel,
                0.0,
                tol,
            );
        }
    }
}

#[test]
fn expected_largest_value_matches_the_mean_of_segment_maxima() {
    let p = on_road("C", 20.0);
    let m = moments(&p);
    let segments = 32;
    let (mut sum, mut count, mut seg_len) = (0.0, 0, 0.0);
    for seed in [5, 6] {
        let (f, period) = long_force(&p, seed);
        let len = f.len() / segments;
        seg_len = period / segments as f64;
        for s in f.chunks_exact(len) {
            // The largest value and, by symmetry of the Gaussian F, the largest of −F.
            sum += s.iter().copied().fold(f64::MIN, f64::max);
            sum += -s.iter().copied().fold(f64::MAX, f64::min);
            count += 2;
        }
    }
    let mean = sum / count as f64;
    let davenport = m.expected_max(seg_len).unwrap();
    let rel = mean / davenport - 1.0;
    println!(
        "{count} maxima over {seg_len:.1} s: mean {mean:.0} N = {:.3} sigma, Davenport {davenport:.0} N = {:.3} sigma ({:+.2} %)",
        mean / m.sigma(),
        davenport / m.sigma(),
        100.0 * rel
    );
    // The mean of 128 maxima scatters by about 1 %.
    assert_close_abs(format_args!("{mean} vs {davenport}"), rel, 0.0, 0.025);
    // The paper's 3 sigma is far below the largest value of even one 51 s segment.
    assert!(davenport > 3.4 * m.sigma());
}

#[test]
fn formulas_follow_their_definitions() {
    let m = SpectralMoments {
        m0: 4.0,
        m2: 4.0 * (2.0 * std::f64::consts::PI).powi(2),
        m4: 4.0 * (2.0 * std::f64::consts::PI).powi(4) * 4.0,
    };
    // A process with ν_0 = 1 Hz, ν_p = 2 Hz, σ = 2.
    assert_close_abs("nu_0", m.nu_0(), 1.0, 1e-12);
    assert_close_abs("nu_p", m.nu_p(), 2.0, 1e-12);
    assert_close_abs("alpha_2", m.alpha_2(), 0.5, 1e-12);
    assert_close_abs(
        "up-crossing rate of 3 sigma",
        m.upcrossing_rate(2.0 * 3.0),
        (-4.5f64).exp(),
        1e-12,
    );
    // P(max over T ≤ a_p) = exp(−ν_a·T) = 1 − p.
    let a = m.level_exceeded(1000.0, 0.01).unwrap();
    assert_close_abs(
        "P(max over T <= a_p)",
        (-m.upcrossing_rate(a) * 1000.0).exp(),
        0.99,
        1e-12,
    );
    // Too few crossings: no asymptotic answer rather than a wrong one.
    assert_eq!(m.expected_max(2.0), None);
    assert_eq!(m.level_exceeded(0.001, 0.5), None);
}
