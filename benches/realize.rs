//! Times a 2^22-sample realization of F: a 70-minute drive file at 1 ms (road C, v = 20 m/s,
//! f_max = 20 Hz, df = 1/(2^22·1 ms), 83 886 lines). Each repeat starts from the parameters:
//! model, modal form and seeded road lines, H_F on every line, one real inverse FFT of 2^22.
//! "cold" plans the FFT in every repeat (as a one-off generation does); "warm" reuses one
//! [`Synthesizer`], as numpy reuses its cached plan after the first call.
//! Prints a JSON line with the medians; `benches/realize.sh` times numpy.fft.irfft beside it.
use kingpin::model::F_INDEX;
use kingpin::realize::irfft::Synthesizer;
use kingpin::realize::{Realization, RealizeOptions};
use std::time::Instant;
#[path = "bench_support/mod.rs"]
mod bench_support;
use bench_support::median;
#[path = "../tests/case_support/mod.rs"]
mod case_support;

const N: usize = 1 << 22;
const DT: f64 = 1e-3;

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(9)
        .max(1);
    let p = case_support::on_road("C", 20.0);
    let opts = RealizeOptions {
        df: 1.0 / (N as f64 * DT),
        seed: 7,
        ..Default::default()
    };
    let (mut total, mut setup, mut lines, mut fft, mut warm) = (vec![], vec![], vec![], vec![], vec![]);
    let mut checksum = 0.0;
    let mut synth = Synthesizer::new(N);
    synth.values(&[]);
    for _ in 0..repeats {
        let t0 = Instant::now();
        let r = Realization::new(&p, &opts).expect("valid parameters");
        let f = synth.values(&r.output_coefficients(F_INDEX).expect("finite transmittance"));
        warm.push(t0.elapsed().as_secs_f64());
        checksum += (f.iter().map(|x| x * x).sum::<f64>() / N as f64).sqrt();
        drop(f);
        let t0 = Instant::now();
        let r = Realization::new(&p, &opts).expect("valid parameters");
        let t1 = Instant::now();
        let c = r.output_coefficients(F_INDEX).expect("finite transmittance");
        let t2 = Instant::now();
        let f = Synthesizer::new(N).values(&c);
        let t3 = Instant::now();
        total.push((t3 - t0).as_secs_f64());
        setup.push((t1 - t0).as_secs_f64());
        lines.push((t2 - t1).as_secs_f64());
        fft.push((t3 - t2).as_secs_f64());
        checksum += (f.iter().map(|x| x * x).sum::<f64>() / N as f64).sqrt();
    }
    println!(
        "{{\"n\": {N}, \"lines\": {}, \"repeats\": {repeats}, \"total_s\": {:.6e}, \"setup_s\": {:.6e}, \"lines_s\": {:.6e}, \"fft_s\": {:.6e}, \"warm_s\": {:.6e}, \"sigma_F\": {:.3}}}",
        (opts.f_max / opts.df).floor(),
        median(total),
        median(setup),
        median(lines),
        median(fft),
        median(warm),
        checksum / (2 * repeats) as f64
    );
}
