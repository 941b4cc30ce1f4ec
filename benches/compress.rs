//! Times `kingpin compress`'s numerics (`kingpin::compress`: windows, the indexed rainflow
//! count, the search with its fresh recounts, the splices and the output) on one hour at
//! 1 kHz of 8 channels, 3.6·10⁶ samples each: the first 8 outputs of the model (F first) on a
//! realization of road C at 20 m/s with df = 1/3600 Hz, every channel a criterion, k = 3, 5, 8,
//! keep 0.95, 1 s windows, 0.05 s crossfades (the command's defaults).
//! Usage: compress REPEATS: prints a JSON line with the median and the result.
use kingpin::compress::{Analysis, CompressOptions};
use std::time::Instant;
#[path = "bench_support/mod.rs"]
mod bench_support;
use bench_support::median;
#[path = "../tests/case_support/mod.rs"]
mod case_support;

const N: usize = 3_600_000;
const CHANNELS: usize = 8;

fn main() {
    let args = bench_support::positional_args();
    let repeats: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(5).max(1);
    let r = case_support::road_c_hour(7);
    let channels: Vec<Vec<f64>> = (0..CHANNELS)
        .map(|i| r.output_values(i, N).expect("an output"))
        .collect();
    let criteria: Vec<usize> = (0..CHANNELS).collect();
    let copts = CompressOptions {
        window: 1000,
        crossfade: 50,
        ks: vec![3.0, 5.0, 8.0],
        keep: 0.95,
    };
    let mut times = Vec::new();
    let mut result = (0, 0, 0.0f64);
    for _ in 0..repeats {
        let t0 = Instant::now();
        let a = Analysis::new(&channels, &criteria, &copts).expect("valid input");
        let c = a.compress(copts.keep, None).expect("compressed");
        times.push(t0.elapsed().as_secs_f64());
        let worst = c
            .kept_fraction()
            .iter()
            .flatten()
            .copied()
            .fold(f64::INFINITY, f64::min);
        result = (c.len(), c.splices.len(), worst);
    }
    println!(
        "{{\"n\":{N},\"channels\":{CHANNELS},\"repeats\":{repeats},\"median_s\":{},\"min_s\":{},\"max_s\":{},\"out\":{},\"splices\":{},\"worst_kept\":{}}}",
        median(times.clone()),
        times.iter().copied().fold(f64::INFINITY, f64::min),
        times.iter().copied().fold(0.0, f64::max),
        result.0,
        result.1,
        result.2
    );
}
