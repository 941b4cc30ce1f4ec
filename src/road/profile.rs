//! Measured longitudinal road profiles (read by `io::profile_csv`, `io::profile_ascii` and
//! `io::crg`): a profile
//! from its points ([`ProfileBuilder`]: checked, on a uniform grid or resampled onto one), the
//! one-sided PSD estimate of a profile by Welch's method, and the least-squares fit of eq. (63)
//! to it (docs/roads.md).
//!
//! The estimate follows `scipy.signal.welch(detrend='linear')` exactly (periodic Hann window,
//! 50 % overlap, the least-squares line of each segment removed, so that a constant grade does
//! not enter, density scaling, one-sided; the tail that does not fill a segment is dropped),
//! then converts from the cyclic spatial frequency n [cycle/m] to the
//! angular one Ω = 2πn [rad/m]: S_d(Ω) = G(n)/(2π), so ∫ S_d dΩ = ∫ G dn = σ_z².
#![allow(non_snake_case)]

use super::IsoClass;
use num_complex::Complex;
use std::f64::consts::PI;

/// A longitudinal road profile (the elevation along one wheel track) on a uniform grid: z[i]
/// is the elevation at x0 + i·dx [m].
#[derive(Debug, Clone, PartialEq)]
pub struct LongitudinalProfile {
    pub x0: f64,
    pub dx: f64,
    pub z: Vec<f64>,
}

/// Relative tolerance of the uniform spacing of a profile's points.
pub const SPACING_TOLERANCE: f64 = 1e-6;

/// The largest |x| and |z| a profile may hold [m] (so that no sum of squares overflows).
pub const MAX_ABS: f64 = 1e9;

/// The fewest samples a profile may have.
pub const MIN_SAMPLES: usize = 8;

impl LongitudinalProfile {
    /// Length covered, (N − 1)·dx [m].
    pub fn length(&self) -> f64 {
        (self.z.len().saturating_sub(1)) as f64 * self.dx
    }
}

/// A coordinate of a profile point: finite and within +-[`MAX_ABS`] m; the message names it.
pub fn check_coordinate(name: &str, v: f64) -> Result<f64, String> {
    if !v.is_finite() {
        Err(format!("{name} = {v} is not finite"))
    } else if v.abs() > MAX_ABS {
        Err(format!("{name} = {v} m is outside +-1e9 m"))
    } else {
        Ok(v)
    }
}

/// A profile from its points in order, with the checks of the text readers (`io::profile_csv`,
/// `io::profile_ascii`): x strictly increasing; uniformly spaced, or resampled onto
/// `resample`. Each error is the message alone: the caller names the place (a file's line, an
/// array's index).
#[derive(Debug, Clone)]
pub struct ProfileBuilder {
    resample: Option<f64>,
    xs: Vec<f64>,
    zs: Vec<f64>,
    step0: f64,
}

impl ProfileBuilder {
    /// `resample`: the spacing of the uniform grid to interpolate onto [m] (None: x must be
    /// uniform).
    pub fn new(resample: Option<f64>) -> Result<ProfileBuilder, String> {
        if let Some(d) = resample {
            if !(d.is_finite() && d > 0.0) {
                return Err(format!("--resample {d}: not a spacing > 0 in m"));
            }
        }
        Ok(ProfileBuilder {
            resample,
            xs: Vec::new(),
            zs: Vec::new(),
            step0: 0.0,
        })
    }

    /// The next point [m].
    pub fn push(&mut self, x: f64, z: f64) -> Result<(), String> {
        let (x, z) = (check_coordinate("x", x)?, check_coordinate("z", z)?);
        if let Some(&xp) = self.xs.last() {
            let step = x - xp;
            if step.is_nan() || step <= 0.0 {
                return Err(format!(
                    "x = {x} does not increase (the previous row has x = {xp}): x must be strictly increasing"
                ));
            }
            let step0 = self.step0;
            if self.xs.len() == 1 {
                self.step0 = step;
            } else if self.resample.is_none() && (step - step0).abs() > SPACING_TOLERANCE * step0 {
                return Err(format!(
                    "x = {x}: step {step} m differs from the first step {step0} m by more than 1e-6 relative \
                     (the profile must be uniformly spaced; use --resample DX to interpolate onto a uniform grid)"
                ));
            }
        }
        self.xs.push(x);
        self.zs.push(z);
        Ok(())
    }

    /// The profile of the points (at least [`MIN_SAMPLES`]).
    pub fn finish(self) -> Result<LongitudinalProfile, String> {
        let (xs, zs) = (self.xs, self.zs);
        if xs.len() < MIN_SAMPLES {
            return Err(format!(
                "only {} data rows: a profile needs at least {MIN_SAMPLES}",
                xs.len()
            ));
        }
        let x0 = xs[0];
        let span = xs[xs.len() - 1] - x0;
        let mean_step = span / (xs.len() - 1) as f64;
        if !(span.is_finite() && mean_step.is_normal()) {
            return Err(format!(
                "x spans {x0} .. {} m: the length and the step must be finite numbers > 0",
                xs[xs.len() - 1]
            ));
        }
        match self.resample {
            // The mean step over the whole profile: exact for an x written with rounding.
            None => Ok(LongitudinalProfile {
                x0,
                dx: mean_step,
                z: zs,
            }),
            Some(d) => {
                let n = (span / d * (1.0 + 1e-12)).floor() as usize + 1;
                if n < MIN_SAMPLES {
                    return Err(format!(
                        "--resample {d}: gives {n} samples over {span} m: a profile needs at least {MIN_SAMPLES}"
                    ));
                }
                if n > 1 << 31 {
                    return Err(format!(
                        "--resample {d}: gives {n} samples over {span} m: too many"
                    ));
                }
                let mut z = Vec::with_capacity(n);
                let mut j = 0;
                for i in 0..n {
                    let x = (x0 + i as f64 * d).min(xs[xs.len() - 1]);
                    while j + 2 < xs.len() && xs[j + 1] < x {
                        j += 1;
                    }
                    let t = ((x - xs[j]) / (xs[j + 1] - xs[j])).clamp(0.0, 1.0);
                    z.push(zs[j] + t * (zs[j + 1] - zs[j]));
                }
                Ok(LongitudinalProfile { x0, dx: d, z })
            }
        }
    }
}

/// The one-sided PSD estimate of a profile.
#[derive(Debug, Clone, PartialEq)]
pub struct PsdEstimate {
    /// Ω_k = 2π·k/(nperseg·dx) for k = 0 … nperseg/2 [rad/m].
    pub omega: Vec<f64>,
    /// S_d(Ω_k) [m³/rad].
    pub s: Vec<f64>,
    /// Samples per segment.
    pub nperseg: usize,
    /// Number of segments averaged.
    pub segments: usize,
    pub dx: f64,
}

/// The least-squares line of `z` over its index: (its value at the centre (n − 1)/2, i.e. the
/// mean, and its slope per sample). `z[i] − mean − slope·(i − (n − 1)/2)` is `z` detrended as
/// `scipy.signal.detrend(type='linear')` does.
pub fn linear_trend(z: &[f64]) -> (f64, f64) {
    let n = z.len() as f64;
    let mean = z.iter().sum::<f64>() / n;
    if z.len() < 2 {
        return (mean, 0.0);
    }
    let centre = 0.5 * (n - 1.0);
    let moment: f64 = z
        .iter()
        .enumerate()
        .map(|(i, &v)| (i as f64 - centre) * (v - mean))
        .sum();
    // Σ (i − centre)² = n(n² − 1)/12.
    (mean, moment / (n * (n * n - 1.0) / 12.0))
}

impl LongitudinalProfile {
    /// The profile with its least-squares line removed (a constant grade, a survey height).
    pub fn without_trend(&self) -> LongitudinalProfile {
        let (mean, slope) = linear_trend(&self.z);
        let centre = 0.5 * (self.z.len() as f64 - 1.0);
        let z = self
            .z
            .iter()
            .enumerate()
            .map(|(i, &v)| v - mean - slope * (i as f64 - centre))
            .collect();
        LongitudinalProfile {
            x0: self.x0,
            dx: self.dx,
            z,
        }
    }
}

/// Welch's one-sided PSD of `z` sampled every `dx` [m], in m³/rad over Ω [rad/m]: periodic
/// Hann window of `nperseg` samples (even, ≥ 8), 50 % overlap, each segment's least-squares
/// line removed. None if `z` is shorter than one segment or nperseg is odd or < 8.
pub fn welch(z: &[f64], dx: f64, nperseg: usize) -> Option<PsdEstimate> {
    if nperseg < 8 || nperseg % 2 != 0 || z.len() < nperseg || dx.is_nan() || dx <= 0.0 {
        return None;
    }
    let step = nperseg / 2;
    let segments = (z.len() - nperseg) / step + 1;
    let win: Vec<f64> = (0..nperseg)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / nperseg as f64).cos())
        .collect();
    let win_sq: f64 = win.iter().map(|w| w * w).sum();
    let nf = nperseg / 2 + 1;
    let mut acc = vec![0.0; nf];
    let mut planner = rustfft::FftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(nperseg);
    let mut buf = vec![Complex::new(0.0, 0.0); nperseg];
    let mut scratch = vec![Complex::new(0.0, 0.0); fft.get_inplace_scratch_len()];
    let centre = 0.5 * (nperseg as f64 - 1.0);
    let win = &win;
    // Segment s detrended and windowed, sample i.
    let detrended = |s: usize| {
        let seg = &z[s * step..s * step + nperseg];
        let (mean, slope) = linear_trend(seg);
        move |i: usize| (seg[i] - mean - slope * (i as f64 - centre)) * win[i]
    };
    // Two real segments a, b per complex FFT of a + i·b: with X = FFT(a + i·b),
    // |A_k|² + |B_k|² = (|X_k|² + |X_{N−k}|²)/2 exactly (an odd last segment goes with b = 0).
    for pair in (0..segments).step_by(2) {
        let a = detrended(pair);
        if pair + 1 < segments {
            let b = detrended(pair + 1);
            for (i, c) in buf.iter_mut().enumerate() {
                *c = Complex::new(a(i), b(i));
            }
        } else {
            for (i, c) in buf.iter_mut().enumerate() {
                *c = Complex::new(a(i), 0.0);
            }
        }
        fft.process_with_scratch(&mut buf, &mut scratch);
        for (k, a) in acc.iter_mut().enumerate() {
            *a += 0.5 * (buf[k].norm_sqr() + buf[(nperseg - k) % nperseg].norm_sqr());
        }
    }
    // Density in m²/(cycle/m) = m³: |X|²·dx/Σw², doubled except at 0 and Nyquist; then /2π.
    let scale = dx / win_sq / segments as f64 / (2.0 * PI);
    let s = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let one_sided = if k == 0 || k == nf - 1 { 1.0 } else { 2.0 };
            a * scale * one_sided
        })
        .collect();
    let omega = (0..nf).map(|k| bin_omega(k, nperseg, dx)).collect();
    Some(PsdEstimate {
        omega,
        s,
        nperseg,
        segments,
        dx,
    })
}

/// Ω of Welch bin k of a segment of `nperseg` samples every `dx` [rad/m].
fn bin_omega(k: usize, nperseg: usize, dx: f64) -> f64 {
    2.0 * PI * k as f64 / (nperseg as f64 * dx)
}

/// The default Welch segment: 2^12 samples, or the largest power of two a profile of `n`
/// samples holds.
pub const DEFAULT_SEGMENT_SAMPLES: usize = 4096;

/// The samples per Welch segment by default for a profile of `n` samples.
pub fn default_segment(n: usize) -> usize {
    let mut p = DEFAULT_SEGMENT_SAMPLES;
    while p > n {
        p /= 2;
    }
    p
}

/// The lowest Welch bin taken as resolved: below it the Hann window's main lobe (±2 bins)
/// mixes in the removed mean and the wavelengths longer than a segment.
pub const FIRST_RESOLVED_BIN: usize = 4;

/// The highest resolved Ω as a fraction of the Nyquist Ω = π/dx (anti-aliasing of real
/// profilometers rolls off below Nyquist).
pub const NYQUIST_FRACTION: f64 = 0.8;

impl PsdEstimate {
    /// [Ω_lo, Ω_hi] the estimate resolves: bin 4 up to 0.8 of the Nyquist Ω [rad/m].
    pub fn resolved_band(&self) -> (f64, f64) {
        resolved_band(self.nperseg, self.dx)
    }
}

/// [Ω_lo, Ω_hi] a Welch segment of `nperseg` samples every `dx` resolves: bin 4 up to 0.8 of
/// the Nyquist Ω [rad/m].
pub fn resolved_band(nperseg: usize, dx: f64) -> (f64, f64) {
    (
        bin_omega(FIRST_RESOLVED_BIN, nperseg, dx),
        NYQUIST_FRACTION * PI / dx,
    )
}

/// The Welch bins a fit of eq. (63) takes: those a segment resolves inside a band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitBins {
    /// The resolved band ∩ the band asked for [rad/m].
    pub band: (f64, f64),
    /// The first bin in it.
    pub first: usize,
    /// How many bins, from `first` on.
    pub count: usize,
}

/// The one rule of what a profile resolves (`kingpin road`, every `--profile` user and
/// `kingpin drive`): a Welch segment of `nperseg` samples every `dx` resolves the bins of
/// [`resolved_band`]; inside `band` (the vehicle's [2π/L_max, 2π/L_min]) at least
/// [`MIN_FIT_BINS`] of them must remain. Err says what the profile resolves and what is left.
pub fn fit_bins(nperseg: usize, dx: f64, band: (f64, f64)) -> Result<FitBins, String> {
    let (r_lo, r_hi) = resolved_band(nperseg, dx);
    let (lo, hi) = (band.0.max(r_lo), band.1.min(r_hi));
    let inside = |k: &usize| {
        let o = bin_omega(*k, nperseg, dx);
        o >= lo && o <= hi
    };
    let first = (0..=nperseg / 2).find(inside).unwrap_or(0);
    let count = (first..=nperseg / 2).take_while(inside).count();
    if count < MIN_FIT_BINS {
        return Err(format!(
            "the profile resolves Omega in [{r_lo:.4}, {r_hi:.4}] rad/m (wavelengths {:.3} .. {:.3} m with {nperseg} samples per \
             segment), which leaves {count} Welch bins in the band [{:.4}, {:.4}] rad/m of L_min, L_max; a fit needs {MIN_FIT_BINS}: \
             the profile is too short or too coarse for the band",
            2.0 * PI / r_hi,
            2.0 * PI / r_lo,
            band.0,
            band.1
        ));
    }
    Ok(FitBins {
        band: (lo, hi),
        first,
        count,
    })
}

/// Least-squares fit of eq. (63), log S_d = log S_d0 − w·log(Ω/Ω_0), to an estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PsdFit {
    pub S_d0: f64,
    pub Omega_0: f64,
    pub w: f64,
    /// The Ω band fitted [rad/m].
    pub band: (f64, f64),
    /// Welch bins inside it.
    pub bins: usize,
}

impl PsdFit {
    pub fn S_d(&self, Omega: f64) -> f64 {
        self.S_d0 * (self.Omega_0 / Omega).powf(self.w)
    }

    /// The ISO 8608 class of S_d0 (class k spans [4^(k−1.5), 4^(k−0.5)]·10⁻⁶ m³/rad around
    /// its mean 4^(k−1)·10⁻⁶), clamped to A..H; the bool is false when S_d0 lies beyond
    /// A or H.
    pub fn iso_class(&self) -> (IsoClass, bool) {
        iso_class_of(self.S_d0 * self.Omega_0.powf(self.w))
    }
}

/// The ISO 8608 class of S_d(Ω_0 = 1 rad/m), see [`PsdFit::iso_class`].
pub fn iso_class_of(S_d0: f64) -> (IsoClass, bool) {
    let k = ((S_d0 / 1e-6).log(4.0) + 1.0).round();
    let inside = (1.0..=8.0).contains(&k);
    let k = if k.is_nan() { 1 } else { k.clamp(1.0, 8.0) as i64 };
    (IsoClass::from_index(k).unwrap(), inside)
}

/// The fewest Welch bins a fit may use.
pub const MIN_FIT_BINS: usize = 5;

/// Fits eq. (63) at Ω_0 = 1 rad/m over the bins of `est` inside `band` ∩ the resolved band,
/// each bin weighted by 1/Ω (equal weight per octave, as the ISO 8608 octave bands have):
/// Err(message) when fewer than 5 bins remain or a bin is not positive.
pub fn fit(est: &PsdEstimate, band: (f64, f64)) -> Result<PsdFit, String> {
    let FitBins {
        band: (lo, hi),
        first,
        count: bins,
    } = fit_bins(est.nperseg, est.dx, band).map_err(|e| e + " (a longer profile or --segment)")?;
    let (mut sw, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&o, &s) in est.omega.iter().zip(&est.s).skip(first).take(bins) {
        if s.is_nan() || s <= 0.0 {
            return Err(format!(
                "the PSD estimate is {s} at Omega = {o} rad/m: a log-log fit needs S_d > 0"
            ));
        }
        let (x, y, wt) = (o.ln(), s.ln(), 1.0 / o);
        sw += wt;
        sx += wt * x;
        sy += wt * y;
        sxx += wt * x * x;
        sxy += wt * x * y;
    }
    let (mx, my) = (sx / sw, sy / sw);
    let slope = (sxy / sw - mx * my) / (sxx / sw - mx * mx);
    let intercept = my - slope * mx;
    if !(slope.is_finite() && intercept.exp().is_normal()) {
        return Err(format!(
            "the log-log fit over {bins} bins in [{lo}, {hi}] rad/m gives no finite S_d0 and w (a flat or degenerate profile)"
        ));
    }
    Ok(PsdFit {
        S_d0: intercept.exp(),
        Omega_0: 1.0,
        w: -slope,
        band: (lo, hi),
        bins,
    })
}
