//! The H1 estimate of a rig's frequency response matrix from a drive and its response.
//!
//! Welch's method as scipy.signal.csd computes it: segments of `segment` points, 50 % overlap
//! (step segment/2, the last incomplete segment dropped), each segment's mean removed, a
//! periodic Hann window, one-sided bins f_k = k/(segment·dt), k = 0..segment/2. Per bin, over
//! the segments, S_xx = Σ X Xᴴ (drives × drives) and S_yx = Σ Y Xᴴ (responses × drives); then
//!
//! - H1 = S_yx S_xx⁻¹ (responses × drives: as many or more responses than drives), solved by
//!   Cholesky of the Hermitian S_xx;
//! - the multiple coherence of response i, γ²_i = (H_i S_xx H_iᴴ)/S_yy,ii ∈ [0, 1], the share
//!   of its power that the drives explain linearly.
//!
//! A bin where S_xx is singular (a drive without energy there, or two drives that are one)
//! gets H = 0 and γ² = 0. The identified band is the range of bins where the drives' power
//! trace S_xx reaches [`BAND_FRACTION`] of its largest value, DC excluded (each segment's mean
//! is removed, so H at 0 Hz is not identified).

use super::{fail, RigError};
use crate::C64;
use nalgebra::DMatrix;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// The identified band: the bins whose drive power (trace of S_xx) is at least this share of
/// the largest (−30 dB).
pub const BAND_FRACTION: f64 = 1e-3;
/// The default Welch segment length in points.
pub const DEFAULT_SEGMENT: usize = 2048;
/// The relative size, to its largest, of the smallest Cholesky pivot of S_xx below which a
/// bin counts as singular.
pub const SINGULAR_PIVOT: f64 = 1e-7;

/// A named channel of the FRF.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FrfChannel {
    pub name: String,
    pub units: String,
}

/// A frequency response matrix on the one-sided Welch grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Frf {
    /// The sample interval of the drive and response it was estimated from [s].
    pub dt: f64,
    /// Welch segment length in points (the grid is f_k = k/(segment·dt), k = 0..segment/2).
    pub segment: usize,
    /// Segments averaged.
    pub averages: usize,
    /// The identified band [Hz].
    pub band: (f64, f64),
    pub drives: Vec<FrfChannel>,
    pub responses: Vec<FrfChannel>,
    /// The bin frequencies [Hz].
    pub freqs: Vec<f64>,
    /// Per bin, H (responses × drives) in response units per drive unit.
    pub h: Vec<DMatrix<C64>>,
    /// Per bin, the multiple coherence of each response.
    pub coherence: Vec<Vec<f64>>,
}

impl Frf {
    /// The index of the response named `name`.
    pub fn response_index(&self, name: &str) -> Option<usize> {
        self.responses.iter().position(|c| c.name == name)
    }

    /// Whether bin k lies in the identified band.
    pub fn in_band(&self, k: usize) -> bool {
        let f = self.freqs[k];
        f >= self.band.0 - 1e-9 * self.band.1 && f <= self.band.1 * (1.0 + 1e-12)
    }

    /// Checks the shape and values, as a reader or a caller built it: the message names what is
    /// wrong.
    pub fn validate(&self) -> Result<(), RigError> {
        let bins = self.segment / 2 + 1;
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return fail(format!("DELTA_T {} is not a sample interval > 0", self.dt));
        }
        if self.segment < 4 || self.segment % 2 != 0 {
            return fail(format!("SEGMENT {} is not an even length >= 4", self.segment));
        }
        if self.drives.is_empty() || self.responses.is_empty() {
            return fail("no drive or no response channel");
        }
        if self.responses.len() < self.drives.len() {
            return fail(format!(
                "{} responses for {} drives: H1 needs at least as many responses as drives",
                self.responses.len(),
                self.drives.len()
            ));
        }
        if self.freqs.len() != bins || self.h.len() != bins || self.coherence.len() != bins {
            return fail(format!("{bins} frequencies expected (SEGMENT/2 + 1)"));
        }
        let (p, m) = (self.responses.len(), self.drives.len());
        for k in 0..bins {
            if self.h[k].shape() != (p, m) || self.coherence[k].len() != p {
                return fail(format!("frequency {}: not {p} x {m} values", self.freqs[k]));
            }
            if self.h[k].iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
                return fail(format!("frequency {} Hz: H is not a number", self.freqs[k]));
            }
            if let Some(i) = self.coherence[k]
                .iter()
                .position(|g| !(g.is_finite() && (0.0..=1.0 + 1e-9).contains(g)))
            {
                return fail(format!(
                    "frequency {} Hz: the coherence of {} is not in [0, 1]",
                    self.freqs[k], self.responses[i].name
                ));
            }
        }
        let (lo, hi) = self.band;
        if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi) {
            return fail(format!("BAND {lo} {hi} is not a band 0 <= F1 <= F2"));
        }
        Ok(())
    }
}

/// The periodic Hann window of `n` points (scipy's get_window('hann', n)).
pub fn hann(n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| 0.5 - 0.5 * (2.0 * PI * j as f64 / n as f64).cos())
        .collect()
}

/// The cross-spectral sums of one bin over the segments: S_xx (m × m), S_yx (p × m), diag S_yy.
struct BinSums {
    sxx: DMatrix<C64>,
    syx: DMatrix<C64>,
    syy: Vec<f64>,
}

/// The Welch sums of every bin, segment by segment (the memory is one segment's spectra), and
/// the number of segments. `xs` holds the m drives, then the responses.
fn welch_sums(xs: &[&[f64]], m: usize, segment: usize) -> (Vec<BinSums>, usize) {
    let n = xs[0].len();
    let p = xs.len() - m;
    let step = segment / 2;
    let bins = segment / 2 + 1;
    let w = hann(segment);
    let fft = FftPlanner::<f64>::new().plan_fft_forward(segment);
    let mut sums: Vec<BinSums> = (0..bins)
        .map(|_| BinSums {
            sxx: DMatrix::zeros(m, m),
            syx: DMatrix::zeros(p, m),
            syy: vec![0.0; p],
        })
        .collect();
    let mut spec = vec![vec![C64::new(0.0, 0.0); segment]; xs.len()];
    let mut start = 0;
    let mut averages = 0;
    while start + segment <= n {
        for (x, buf) in xs.iter().zip(spec.iter_mut()) {
            let s = &x[start..start + segment];
            let mean = s.iter().sum::<f64>() / segment as f64;
            for (j, b) in buf.iter_mut().enumerate() {
                *b = C64::new((s[j] - mean) * w[j], 0.0);
            }
            fft.process(buf);
        }
        for (k, sum) in sums.iter_mut().enumerate() {
            for a in 0..m {
                let xa = spec[a][k];
                for (b, xb) in spec[..m].iter().enumerate() {
                    sum.sxx[(a, b)] += xa * xb[k].conj();
                }
                for i in 0..p {
                    sum.syx[(i, a)] += spec[m + i][k] * xa.conj();
                }
            }
            for (i, v) in sum.syy.iter_mut().enumerate() {
                *v += spec[m + i][k].norm_sqr();
            }
        }
        averages += 1;
        start += step;
    }
    (sums, averages)
}

/// H1 and the multiple coherence of `responses` to `drives` (each a channel of equal length,
/// sampled every `dt`).
pub fn h1(
    drives: &[&[f64]],
    drive_channels: Vec<FrfChannel>,
    responses: &[&[f64]],
    response_channels: Vec<FrfChannel>,
    dt: f64,
    segment: usize,
) -> Result<Frf, RigError> {
    let (m, p) = (drives.len(), responses.len());
    if m == 0 || p == 0 {
        return fail("no drive or no response channel");
    }
    if p < m {
        return fail(format!(
            "{p} response channels for {m} drive channels: H1 needs at least as many responses as drives"
        ));
    }
    if segment < 4 || segment % 2 != 0 {
        return fail(format!("segment: {segment} is not an even number of points >= 4"));
    }
    let n = drives[0].len();
    if let Some(x) = drives.iter().chain(responses).find(|x| x.len() != n) {
        return fail(format!("channels of {} and {n} points", x.len()));
    }
    if n < segment {
        return fail(format!(
            "segment: {segment} points is longer than the {n} points of the signals"
        ));
    }
    for (x, c) in drives.iter().zip(&drive_channels) {
        let first = x[0];
        if x.iter().all(|v| *v == first) {
            return fail(format!(
                "drive channel {}: constant, nothing can be identified from it",
                c.name
            ));
        }
    }
    let bins = segment / 2 + 1;
    let mut all: Vec<&[f64]> = drives.to_vec();
    all.extend_from_slice(responses);
    let (sums, averages) = welch_sums(&all, m, segment);
    let mut h = Vec::with_capacity(bins);
    let mut coherence = Vec::with_capacity(bins);
    let mut trace = Vec::with_capacity(bins);
    for BinSums { sxx, syx, syy } in &sums {
        trace.push((0..m).map(|a| sxx[(a, a)].re).sum::<f64>());
        let (hk, gk) = solve_bin(sxx, syx, syy);
        h.push(hk);
        coherence.push(gk);
    }
    let top = trace.iter().cloned().fold(0.0, f64::max);
    let df = 1.0 / (segment as f64 * dt);
    // DC is never identified: each segment's mean is removed.
    let inside: Vec<usize> = (1..bins).filter(|&k| trace[k] >= BAND_FRACTION * top).collect();
    let band = match (inside.first(), inside.last()) {
        (Some(&a), Some(&b)) => (a as f64 * df, b as f64 * df),
        _ => return fail("the drives hold no energy"),
    };
    Ok(Frf {
        dt,
        segment,
        averages,
        band,
        drives: drive_channels,
        responses: response_channels,
        freqs: (0..bins).map(|k| k as f64 * df).collect(),
        h,
        coherence,
    })
}

/// H = S_yx S_xx⁻¹ and the multiple coherences of one bin; zeros where S_xx is singular.
fn solve_bin(sxx: &DMatrix<C64>, syx: &DMatrix<C64>, syy: &[f64]) -> (DMatrix<C64>, Vec<f64>) {
    let (p, m) = syx.shape();
    let zero = || (DMatrix::<C64>::zeros(p, m), vec![0.0; p]);
    let Some(chol) = sxx.clone().cholesky() else {
        return zero();
    };
    let l = chol.l_dirty();
    let piv: Vec<f64> = (0..m).map(|a| l[(a, a)].re).collect();
    let (lo, hi) = piv
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), v| (lo.min(*v), hi.max(*v)));
    if lo.is_nan() || lo <= SINGULAR_PIVOT * hi {
        return zero();
    }
    // S_xx Z = S_yxᴴ, H = Zᴴ (S_xx is Hermitian).
    let z = chol.solve(&syx.adjoint());
    let hk = z.adjoint();
    let g = (0..p)
        .map(|i| {
            if syy[i] <= 0.0 {
                return 0.0;
            }
            let explained: C64 = (0..m).map(|a| hk[(i, a)] * syx[(i, a)].conj()).sum();
            (explained.re / syy[i]).clamp(0.0, 1.0)
        })
        .collect();
    (hk, g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::realize::prng::Xoshiro256StarStar;

    fn chan(name: &str) -> FrfChannel {
        FrfChannel {
            name: name.into(),
            units: "m".into(),
        }
    }

    #[test]
    fn a_known_fir_is_recovered_with_unit_coherence() {
        // y[n] = 0.5 x[n] + 0.3 x[n-1]: H(f) = 0.5 + 0.3 e^{-i 2π f dt}.
        let mut rng = Xoshiro256StarStar::seed_from_u64(3);
        let x: Vec<f64> = (0..20000).map(|_| rng.next_f64() - 0.5).collect();
        let y: Vec<f64> = (0..x.len())
            .map(|j| 0.5 * x[j] + if j > 0 { 0.3 * x[j - 1] } else { 0.0 })
            .collect();
        let dt = 0.01;
        let f = h1(&[&x], vec![chan("x")], &[&y], vec![chan("y")], dt, 256).unwrap();
        assert_eq!(f.averages, (20000 - 256) / 128 + 1);
        for k in 1..f.freqs.len() - 1 {
            let w = 2.0 * PI * f.freqs[k] * dt;
            let want = C64::new(0.5, 0.0) + C64::from_polar(0.3, -w);
            // Leakage of the one-sample delay across the window: small, not zero.
            assert!((f.h[k][(0, 0)] - want).norm() < 5e-3, "{k}");
            assert!(f.coherence[k][0] > 0.999, "{k}");
        }
    }

    #[test]
    fn a_constant_drive_is_refused_by_name() {
        let x = vec![1.0; 1000];
        let e = h1(&[&x], vec![chan("z_1")], &[&x], vec![chan("y")], 0.01, 64).unwrap_err();
        assert!(e.0.contains("drive channel z_1: constant"), "{e}");
    }
}
