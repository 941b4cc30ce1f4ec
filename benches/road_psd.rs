//! The Welch estimate and the fit of `kingpin road` on an in-memory profile of 2·10⁶ points
//! (100 km at 0.05 m), segments of 4096 samples: `cargo bench --bench road_psd -- REPEATS`
//! prints the median in seconds as JSON (benches/road_psd.sh compares it with scipy).
use kingpin::road::profile;
use std::time::Instant;

fn main() {
    let repeats: usize = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .and_then(|a| a.parse().ok())
        .unwrap_or(7);
    let (n, dx) = (2_000_000, 0.05);
    // A random walk (w = 2) from SplitMix64 uniforms.
    let mut state = 1u64;
    let mut z = Vec::with_capacity(n);
    let mut acc = 0.0;
    for _ in 0..n {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut x = state;
        x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        x ^= x >> 31;
        acc += ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 4.5e-3;
        z.push(acc);
    }
    let band = (
        2.0 * std::f64::consts::PI / 100.0,
        2.0 * std::f64::consts::PI / 0.1,
    );
    let mut times = Vec::new();
    let mut fit = None;
    for _ in 0..repeats.max(1) {
        let t = Instant::now();
        let est = profile::welch(&z, dx, 4096).unwrap();
        fit = Some(profile::fit(&est, band).unwrap());
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let f = fit.unwrap();
    println!(
        "{{\"repeats\": {}, \"rust_s\": {}, \"S_d0\": {}, \"w\": {}}}",
        times.len(),
        times[times.len() / 2],
        f.S_d0,
        f.w
    );
}
