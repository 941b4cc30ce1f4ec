//! Times streaming rainflow counting (ASTM E1049-85, `kingpin::fatigue`) of one hour of F at
//! 1 kHz, 3.6·10⁶ samples (road C, v = 20 m/s, a realization with df = 1/3600 Hz), with the
//! accumulators of `kingpin rainflow` (Σ n·ΔF^k, counts, largest range): "count" feeds the
//! whole series and keeps nothing per cycle; "collect" also stores every cycle (range, mean,
//! count) in a Vec, like the arrays the Python packages return.
//! Beside it, the spectral DEL table (roads B, C, D × 5 speeds × 3 methods, `fatigue_table`)
//! against the σ_F table (`Spectral::analyze`) on the same prepared model.
//! Usage: rainflow REPEATS FILE: writes the series as raw little-endian f64 to FILE (for
//! benches/rainflow_baseline.py) and prints a JSON line with the medians.
use kingpin::fatigue::rainflow::Rainflow;
use kingpin::fatigue::spectral::{fatigue_table, FatigueOptions};
use kingpin::fatigue::SnOptions;
use kingpin::model::{Params, F_INDEX};
use kingpin::road::IsoClass;
use kingpin::spectral::{Spectral, SpectralOptions};
use std::io::Write;
use std::time::Instant;
#[path = "bench_support/mod.rs"]
mod bench_support;
use bench_support::median;
#[path = "../tests/case_support/mod.rs"]
mod case_support;

const N: usize = 3_600_000;

fn main() {
    let args = bench_support::positional_args();
    let repeats: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(9).max(1);
    let f = case_support::road_c_hour(7)
        .output_values(F_INDEX, N)
        .expect("valid realization");
    if let Some(path) = args.get(1) {
        let mut w = std::io::BufWriter::new(std::fs::File::create(path).expect("writable FILE"));
        for x in &f {
            w.write_all(&x.to_le_bytes()).unwrap();
        }
        w.flush().unwrap();
    }
    let sn = SnOptions::default();
    let (mut count_s, mut collect_s) = (vec![], vec![]);
    let mut summary = None;
    let mut n_cycles = 0;
    for _ in 0..repeats {
        let t0 = Instant::now();
        let mut rf = Rainflow::new(sn, None).unwrap();
        rf.push_slice(&f, &mut |_| {}).unwrap();
        let (s, _) = rf.finish(&mut |_| {});
        count_s.push(t0.elapsed().as_secs_f64());
        summary = Some(s);
        let t0 = Instant::now();
        let mut cycles = Vec::with_capacity(1024);
        let mut rf = Rainflow::new(sn, None).unwrap();
        rf.push_slice(&f, &mut |c| cycles.push(*c)).unwrap();
        rf.finish(&mut |c| cycles.push(*c));
        collect_s.push(t0.elapsed().as_secs_f64());
        n_cycles = std::hint::black_box(cycles).len();
    }
    let s = summary.unwrap();
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    let roads: Vec<_> = ["B", "C", "D"]
        .iter()
        .map(|l| IsoClass::from_letter(l).unwrap())
        .collect();
    let labelled: Vec<_> = roads.iter().map(|r| (r.letter().to_string(), r.road())).collect();
    let plain: Vec<_> = roads.iter().map(|r| r.road()).collect();
    let speeds = [5.0, 10.0, 15.0, 20.0, 25.0];
    let (mut sigma_s, mut del_s) = (vec![], vec![]);
    for _ in 0..repeats.max(15) {
        let t0 = Instant::now();
        std::hint::black_box(spectral.analyze(&plain, &speeds).unwrap());
        sigma_s.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        std::hint::black_box(
            fatigue_table(&spectral, &labelled, &speeds, &FatigueOptions::default()).unwrap(),
        );
        del_s.push(t0.elapsed().as_secs_f64());
    }
    println!(
        "{{\"n\": {N}, \"repeats\": {repeats}, \"count_s\": {:e}, \"collect_s\": {:e}, \"sigma_table_s\": {:e}, \"del_table_s\": {:e}, \"rows\": {n_cycles}, \"cycles\": {}, \"sum_n_sk\": {:e}, \"max_residue\": {}}}",
        median(count_s),
        median(collect_s),
        median(sigma_s),
        median(del_s),
        s.cycles(),
        s.sum_n_sk,
        s.max_residue
    );
}
