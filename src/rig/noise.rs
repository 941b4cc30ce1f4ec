//! The identification drive: band-limited random noise, one channel per actuator.
//!
//! Each channel is a random-phase multisine over the whole duration: every FFT line of the
//! N-point signal with F1 ≤ f ≤ F2 (DC and Nyquist excluded) at the same amplitude and a phase
//! uniform on [0, 2π) from one seeded xoshiro256** stream (channel after channel), so its
//! spectrum is flat in the band and zero outside, and the channels are uncorrelated. The
//! signal is scaled to the RMS asked for over its full-level part, then ramped in and out with
//! raised-cosine tapers so that a rig is not kicked at the start or the end.

use super::{fail, RigError};
use crate::realize::prng::Xoshiro256StarStar;
use crate::C64;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// The most points per channel (2^28, about 3 days at 1 ms).
pub const MAX_POINTS: usize = 1 << 28;

/// What to generate.
#[derive(Debug, Clone, PartialEq)]
pub struct NoiseOptions {
    /// The band [Hz], 0 ≤ f_lo < f_hi ≤ the Nyquist frequency 1/(2 dt).
    pub f_lo: f64,
    pub f_hi: f64,
    /// RMS of every channel over its full-level part (between the tapers).
    pub rms: f64,
    /// Duration [s]: N = round(duration/dt) points.
    pub duration: f64,
    /// Sample interval [s].
    pub dt: f64,
    pub channels: usize,
    pub seed: u64,
    /// Length of each raised-cosine taper [s], 2·taper < duration.
    pub taper: f64,
}

impl NoiseOptions {
    /// The points per channel.
    pub fn points(&self) -> usize {
        (self.duration / self.dt).round() as usize
    }

    /// Refuses what cannot be generated, naming the option.
    pub fn validate(&self) -> Result<(), RigError> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        if !pos(self.dt) {
            return fail(format!("--dt: {} is not a sample interval > 0 s", self.dt));
        }
        if !pos(self.duration) {
            return fail(format!("--duration: {} is not a duration > 0 s", self.duration));
        }
        if !pos(self.rms) {
            return fail(format!("--rms: {} is not an RMS value > 0", self.rms));
        }
        if self.channels == 0 {
            return fail("--channels: at least one channel");
        }
        let nyquist = 0.5 / self.dt;
        if !(self.f_lo.is_finite() && self.f_hi.is_finite() && self.f_lo >= 0.0 && self.f_lo < self.f_hi) {
            return fail(format!(
                "--band: {},{} is not a band 0 <= F1 < F2 in Hz",
                self.f_lo, self.f_hi
            ));
        }
        if self.f_hi > nyquist {
            return fail(format!(
                "--band: F2 = {} Hz is above the Nyquist frequency 1/(2 dt) = {nyquist} Hz",
                self.f_hi
            ));
        }
        let n = self.duration / self.dt;
        if n > MAX_POINTS as f64 {
            return fail(format!(
                "--duration: {} s at dt = {} s is more than {MAX_POINTS} points",
                self.duration, self.dt
            ));
        }
        if !(self.taper.is_finite() && self.taper >= 0.0 && 2.0 * self.taper < self.duration) {
            return fail(format!(
                "--taper: {} s is not a length >= 0 with two tapers shorter than --duration {} s",
                self.taper, self.duration
            ));
        }
        let n = self.points();
        if n < 4 {
            return fail(format!(
                "--duration: {} s is fewer than 4 samples of dt",
                self.duration
            ));
        }
        if lines(self, n).is_empty() {
            return fail(format!(
                "--band: no line of the {} s signal (every 1/duration = {} Hz) lies in {},{} Hz",
                self.duration,
                1.0 / (n as f64 * self.dt),
                self.f_lo,
                self.f_hi
            ));
        }
        Ok(())
    }
}

/// The FFT lines k (0 < k < N/2) whose frequency k/(N dt) lies in the band.
fn lines(o: &NoiseOptions, n: usize) -> std::ops::Range<usize> {
    let df = 1.0 / (n as f64 * o.dt);
    let lo = ((o.f_lo / df - 1e-9).ceil() as usize).max(1);
    let hi = ((o.f_hi / df + 1e-9).floor() as usize).min((n - 1) / 2);
    lo..(hi + 1).max(lo)
}

/// The raised-cosine gain of sample j of n: 0 → 1 over the first `m` samples, 1 → 0 over
/// the last `m`.
fn taper_gain(j: usize, n: usize, m: usize) -> f64 {
    let edge = j.min(n - 1 - j);
    if edge >= m {
        1.0
    } else {
        0.5 * (1.0 - (PI * edge as f64 / m as f64).cos())
    }
}

/// The channels of the noise, `channels` vectors of N points each.
pub fn band_noise(o: &NoiseOptions) -> Result<Vec<Vec<f64>>, RigError> {
    o.validate()?;
    let n = o.points();
    let band = lines(o, n);
    let m = (o.taper / o.dt).round() as usize;
    let mut rng = Xoshiro256StarStar::seed_from_u64(o.seed);
    let fft = FftPlanner::<f64>::new().plan_fft_inverse(n);
    let mut out = Vec::with_capacity(o.channels);
    for _ in 0..o.channels {
        let mut spec = vec![C64::new(0.0, 0.0); n];
        for k in band.clone() {
            let z = C64::from_polar(1.0, 2.0 * PI * rng.next_f64());
            spec[k] = z;
            spec[n - k] = z.conj();
        }
        fft.process(&mut spec);
        let mut x: Vec<f64> = spec.iter().map(|z| z.re).collect();
        // RMS over the full-level part (every point when there is no taper).
        let plateau = &x[m.min(n / 2)..n - m.min(n / 2)];
        let rms = (plateau.iter().map(|v| v * v).sum::<f64>() / plateau.len() as f64).sqrt();
        if !(rms.is_finite() && rms > 0.0) {
            return fail("--band: the band holds no energy over the signal");
        }
        let g = o.rms / rms;
        for (j, v) in x.iter_mut().enumerate() {
            *v *= g * taper_gain(j, n, m);
        }
        out.push(x);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> NoiseOptions {
        NoiseOptions {
            f_lo: 2.0,
            f_hi: 40.0,
            rms: 0.01,
            duration: 20.0,
            dt: 0.005,
            channels: 2,
            seed: 1,
            taper: 1.0,
        }
    }

    #[test]
    fn rms_and_taper_and_seed() {
        let o = opts();
        let a = band_noise(&o).unwrap();
        let b = band_noise(&o).unwrap();
        assert_eq!(a, b);
        let c = band_noise(&NoiseOptions { seed: 2, ..o.clone() }).unwrap();
        assert_ne!(a, c);
        let n = o.points();
        assert_eq!(n, 4000);
        let m = 200;
        for x in &a {
            assert_eq!(x[0], 0.0);
            let p = &x[m..n - m];
            let rms = (p.iter().map(|v| v * v).sum::<f64>() / p.len() as f64).sqrt();
            assert!((rms - 0.01).abs() < 1e-12, "{rms}");
        }
        // Independent channels: the normalized correlation at lag 0 is small.
        let dot: f64 = a[0].iter().zip(&a[1]).map(|(x, y)| x * y).sum();
        let n0: f64 = a[0].iter().map(|x| x * x).sum();
        let n1: f64 = a[1].iter().map(|x| x * x).sum();
        assert!(dot.abs() / (n0 * n1).sqrt() < 0.1);
    }

    #[test]
    fn bad_options_name_the_flag() {
        let e = band_noise(&NoiseOptions {
            f_hi: 500.0,
            ..opts()
        })
        .unwrap_err();
        assert!(e.0.starts_with("--band: F2 = 500 Hz is above"), "{e}");
        let e = band_noise(&NoiseOptions {
            rms: f64::NAN,
            ..opts()
        })
        .unwrap_err();
        assert!(e.0.starts_with("--rms:"), "{e}");
        let e = band_noise(&NoiseOptions {
            taper: 10.0,
            ..opts()
        })
        .unwrap_err();
        assert!(e.0.starts_with("--taper:"), "{e}");
    }
}
