//! Profiles synthesized in the tests, independently of the crate's generator and its Welch code:
//! a sum of cosines with random phases on the PSD of eq. (63), summed by an inverse FFT.
#![allow(dead_code)]
use rand_xoshiro::rand_core::{RngCore, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use rustfft::num_complex::Complex;
use std::f64::consts::PI;
use std::path::PathBuf;

/// N samples every dx of z(x) = Σ_k A_k cos(2π n_k x + φ_k), n_k = k/(N dx), for the k with
/// Ω_k = 2π n_k in `band` [rad/m] (and 0 < k < N/2), A_k = √(2 G(n_k) Δn) with the cyclic
/// one-sided PSD G(n) = 2π·S_d0·(2πn)^(−w) [m³] (S_d in m³/rad over Ω = 2πn at Ω_0 = 1 rad/m),
/// so that Σ A_k²/2 = ∫ G dn = ∫ S_d dΩ over the band.
pub fn synthesize_band(s_d0: f64, w: f64, n: usize, dx: f64, seed: u64, band: (f64, f64)) -> Vec<f64> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let dn = 1.0 / (n as f64 * dx);
    let mut spec = vec![Complex::new(0.0, 0.0); n];
    for k in 1..n / 2 {
        let nk = k as f64 * dn;
        let phi = 2.0 * PI * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let omega = 2.0 * PI * nk;
        if omega < band.0 || omega > band.1 {
            continue;
        }
        let g = 2.0 * PI * s_d0 * omega.powf(-w);
        let a = (2.0 * g * dn).sqrt();
        spec[k] = Complex::from_polar(a / 2.0, phi);
        spec[n - k] = spec[k].conj();
    }
    let mut planner = rustfft::FftPlanner::<f64>::new();
    planner.plan_fft_inverse(n).process(&mut spec);
    spec.iter().map(|c| c.re).collect()
}

/// [`synthesize_band`] over every k.
pub fn synthesize(s_d0: f64, w: f64, n: usize, dx: f64, seed: u64) -> Vec<f64> {
    synthesize_band(s_d0, w, n, dx, seed, (0.0, f64::INFINITY))
}

pub fn tmp(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let stem = exe.file_stem().unwrap().to_string_lossy().into_owned();
    let dir = std::env::temp_dir().join(format!("kingpin-{stem}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Writes `x,z` with x = i·dx.
pub fn write_profile(name: &str, z: &[f64], dx: f64) -> PathBuf {
    let path = tmp(name);
    let mut s = String::from("x,z\n");
    for (i, zi) in z.iter().enumerate() {
        s.push_str(&format!("{:?},{zi:?}\n", i as f64 * dx));
    }
    std::fs::write(&path, s).unwrap();
    path
}
