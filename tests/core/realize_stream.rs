//! The streaming road's statistics over many seeds: the variance is the spectral one
//! on average and at every position relative to the block seams (no seam in the statistics),
//! and the hour-to-hour spread of σ is what a Gaussian road of this PSD has.
use crate::close_support::assert_close_abs;
use kingpin::model::Params;
use kingpin::realize::{RealizeOptions, StreamingRoad};
use kingpin::sim::RoadSignal;

const SEEDS: u64 = 16;
const FS: f64 = 200.0; // samples per second: the road's variance sits below 5 Hz
const HOUR: f64 = 3600.0;

fn road(seed: u64) -> StreamingRoad {
    let p = Params {
        v: 20.0,
        ..Params::default()
    };
    StreamingRoad::new(
        &p,
        &RealizeOptions {
            seed,
            ..RealizeOptions::default()
        },
    )
    .unwrap()
}

#[test]
fn variance_is_spectral_on_average_and_flat_across_the_block_seams() {
    let sigma2 = road(0).sigma().powi(2);
    let hop = road(0).hop();
    const BINS: usize = 8;
    let mut per_hour = Vec::new();
    let (mut bin_sum, mut bin_n) = ([0.0; BINS], [0usize; BINS]);
    for seed in 1..=SEEDS {
        let mut r = road(seed);
        let n = (HOUR * FS) as usize;
        let mut sum2 = 0.0;
        for i in 0..n {
            let t = i as f64 / FS;
            r.advance(t);
            let z = r.sample(0, t).0;
            sum2 += z * z;
            let b = ((t / hop).fract() * BINS as f64) as usize;
            bin_sum[b] += z * z;
            bin_n[b] += 1;
        }
        per_hour.push(sum2 / n as f64);
    }
    let mean = per_hour.iter().sum::<f64>() / SEEDS as f64;
    let sd = (per_hour.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (SEEDS - 1) as f64).sqrt();
    let se = sd / (SEEDS as f64).sqrt();
    println!(
        "mean square over 1 h, {SEEDS} seeds: {:+.3}% of the spectral sigma^2 (SE {:.3}%); hour-to-hour SD of sigma {:.2}%",
        100.0 * (mean / sigma2 - 1.0),
        100.0 * se / sigma2,
        50.0 * sd / sigma2
    );
    assert_close_abs("biased variance", mean, sigma2, 3.0 * se);
    // A Gaussian process of this PSD has Var(sigma^2 estimate) = 2/T ∫ S² df / σ⁴ (one-sided in
    // Hz): about 1/(3 f_lo T)·2 for S ∝ f⁻² above f_lo = 0.2 Hz, an SD of sigma near 1.5 %.
    // The blocks' deterministic amplitudes must not make it worse than that.
    assert!(
        50.0 * sd / sigma2 < 2.0,
        "hour-to-hour SD of sigma {:.2}%",
        50.0 * sd / sigma2
    );
    // Position inside the hop: the window squares sum to one everywhere, so no bin may dip.
    // Each bin holds 1/8 of every hop, 16 h in all: its SE is about √8 that of one hour's mean.
    for b in 0..BINS {
        let v = bin_sum[b] / bin_n[b] as f64;
        println!("hop phase {b}/8: {:+.2}%", 100.0 * (v / sigma2 - 1.0));
        assert_close_abs(
            format_args!("bin {b}"),
            v / sigma2,
            1.0,
            3.0 * (8.0f64).sqrt() * se / sigma2,
        );
    }
}
