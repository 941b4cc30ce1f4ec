//! The inverse of a rig's FRF and its application to long signals.
//!
//! Per bin of the FRF grid, the Tikhonov-regularized inverse
//!
//!   H⁺ = (HᴴH + λ I)⁻¹ Hᴴ   (drives × responses),
//!
//! with the weight set from the coherence: λ = s·(β·(1 − γ²)/γ² + ε), where s = ‖H‖²_F / m
//! is the mean squared gain per drive (m drives), γ² the smallest multiple coherence of the
//! responses used at that bin, β the regularization factor (default 1) and ε = [`FLOOR`].
//! (1 − γ²)/γ² is the noise-to-signal power ratio of the estimate, so a well identified bin
//! (γ² → 1) is inverted almost exactly, as a least-squares solution for a non-square H, and a
//! bin dominated by noise (γ² → 0) is driven ever less, like a Wiener filter. Outside the
//! FRF's identified band, and where γ² ≤ [`MIN_COHERENCE`], H⁺ = 0.
//!
//! The inverse is a FIR filter of `segment` taps per (drive, response) pair: the inverse DFT
//! of H⁺ on the FRF grid, centred (a delay of segment/2 points that the output removes), so
//! that a sinusoid at a bin frequency comes out exactly scaled by H⁺ there; signals of any
//! length are filtered by overlap-add FFT convolution.

use super::frf::Frf;
use super::{fail, RigError};
use crate::C64;
use nalgebra::DMatrix;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// ε of the weight rule: the regularization of a bin of coherence 1, relative to s.
pub const FLOOR: f64 = 1e-6;
/// A bin whose smallest coherence is at most this is not inverted (H⁺ = 0).
pub const MIN_COHERENCE: f64 = 1e-6;
/// The default regularization factor β.
pub const DEFAULT_BETA: f64 = 1.0;

/// The Tikhonov inverse of one bin's `h` (responses × drives) for the coherence `gamma2`.
pub fn tikhonov(h: &DMatrix<C64>, gamma2: f64, beta: f64) -> DMatrix<C64> {
    let (p, m) = h.shape();
    let s = h.iter().map(|z| z.norm_sqr()).sum::<f64>() / m as f64;
    if gamma2.is_nan() || gamma2 <= MIN_COHERENCE || s.is_nan() || s <= 0.0 {
        return DMatrix::zeros(m, p);
    }
    let lambda = s * (beta * (1.0 - gamma2.min(1.0)) / gamma2 + FLOOR);
    let hh = h.adjoint();
    let mut a = &hh * h;
    for d in 0..m {
        a[(d, d)] += C64::new(lambda, 0.0);
    }
    match a.cholesky() {
        Some(c) => c.solve(&hh),
        None => DMatrix::zeros(m, p),
    }
}

/// H⁺ per bin for the responses `rows` of `frf` (in that order), and the checks that it can be
/// inverted: every response used is coherent somewhere in the band.
pub fn inverse_bins(frf: &Frf, rows: &[usize], beta: f64) -> Result<Vec<DMatrix<C64>>, RigError> {
    if !(beta.is_finite() && beta >= 0.0) {
        return fail(format!("--reg: {beta} is not a factor >= 0"));
    }
    let m = frf.drives.len();
    if rows.len() < m {
        return fail(format!(
            "{} target channels for {m} drives: at least as many responses as drives are needed",
            rows.len()
        ));
    }
    for &i in rows {
        let best = (0..frf.freqs.len())
            .filter(|&k| frf.in_band(k))
            .map(|k| frf.coherence[k][i])
            .fold(0.0, f64::max);
        if best.is_nan() || best <= MIN_COHERENCE {
            return fail(format!(
                "response channel {}: its coherence is 0 over the band {} .. {} Hz: the FRF is singular there",
                frf.responses[i].name, frf.band.0, frf.band.1
            ));
        }
    }
    let mut out = Vec::with_capacity(frf.freqs.len());
    let mut any = false;
    for k in 0..frf.freqs.len() {
        if !frf.in_band(k) {
            out.push(DMatrix::zeros(m, rows.len()));
            continue;
        }
        let h = frf.h[k].select_rows(rows);
        let g = rows
            .iter()
            .map(|&i| frf.coherence[k][i])
            .fold(f64::INFINITY, f64::min);
        let inv = tikhonov(&h, g, beta);
        any |= inv.iter().any(|z| *z != C64::new(0.0, 0.0));
        out.push(inv);
    }
    if !any {
        return fail("the FRF is singular at every frequency of its band (coherence 0)");
    }
    Ok(out)
}

/// A matrix of FIR filters (drives × responses) applied by overlap-add.
pub struct InverseFilter {
    m: usize,
    p: usize,
    taps: usize,
    nfft: usize,
    /// The spectra of the zero-padded filters, [drive][response][nfft bins].
    spectra: Vec<Vec<Vec<C64>>>,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
}

impl InverseFilter {
    /// The filters of `bins` (H⁺ on the one-sided grid of `segment` points).
    pub fn new(bins: &[DMatrix<C64>], segment: usize) -> InverseFilter {
        let (m, p) = bins[0].shape();
        let taps = segment;
        let nfft = (2 * taps).next_power_of_two();
        let mut planner = FftPlanner::<f64>::new();
        let ifft_taps = planner.plan_fft_inverse(taps);
        let forward = planner.plan_fft_forward(nfft);
        let inverse = planner.plan_fft_inverse(nfft);
        let mut spectra = vec![vec![Vec::new(); p]; m];
        for (j, row) in spectra.iter_mut().enumerate() {
            for (i, spec) in row.iter_mut().enumerate() {
                // The Hermitian spectrum of the real impulse response.
                let mut full = vec![C64::new(0.0, 0.0); taps];
                for (k, b) in bins.iter().enumerate() {
                    let z = b[(j, i)];
                    if k == 0 || 2 * k == taps {
                        full[k] = C64::new(z.re, 0.0);
                    } else {
                        full[k] = z;
                        full[taps - k] = z.conj();
                    }
                }
                ifft_taps.process(&mut full);
                // Centred at taps/2, zero-padded to nfft.
                let mut g = vec![C64::new(0.0, 0.0); nfft];
                for (q, v) in g.iter_mut().take(taps).enumerate() {
                    *v = C64::new(full[(q + taps / 2) % taps].re / taps as f64, 0.0);
                }
                forward.process(&mut g);
                *spec = g;
            }
        }
        InverseFilter {
            m,
            p,
            taps,
            nfft,
            spectra,
            forward,
            inverse,
        }
    }

    /// The drives (m channels) of the responses `e` (p channels of equal length): each drive is
    /// Σ_i h⁺_ji ∗ (e_i − mean e_i), delay-compensated, as long as the inputs. The mean is not
    /// in the band (H⁺(0) = 0) and is removed first, so that it does not enter as a step at the
    /// ends of the signal.
    pub fn apply(&self, e: &[&[f64]]) -> Vec<Vec<f64>> {
        assert_eq!(e.len(), self.p, "one input per response of the filter");
        let n = e[0].len();
        let means: Vec<f64> = e
            .iter()
            .map(|x| x.iter().sum::<f64>() / n.max(1) as f64)
            .collect();
        let block = self.nfft - self.taps;
        let half = self.taps / 2;
        let mut y = vec![vec![0.0; n + self.nfft]; self.m];
        let mut inputs = vec![vec![C64::new(0.0, 0.0); self.nfft]; self.p];
        let mut acc = vec![C64::new(0.0, 0.0); self.nfft];
        let mut start = 0;
        while start < n {
            let len = block.min(n - start);
            for ((buf, x), mean) in inputs.iter_mut().zip(e).zip(&means) {
                buf.iter_mut().for_each(|v| *v = C64::new(0.0, 0.0));
                for (b, v) in buf.iter_mut().zip(&x[start..start + len]) {
                    *b = C64::new(*v - mean, 0.0);
                }
                self.forward.process(buf);
            }
            for (j, out) in y.iter_mut().enumerate() {
                acc.iter_mut().for_each(|v| *v = C64::new(0.0, 0.0));
                for (i, buf) in inputs.iter().enumerate() {
                    for ((a, g), x) in acc.iter_mut().zip(&self.spectra[j][i]).zip(buf) {
                        *a += g * x;
                    }
                }
                self.inverse.process(&mut acc);
                for (o, a) in out[start..start + self.nfft].iter_mut().zip(&acc) {
                    *o += a.re / self.nfft as f64;
                }
            }
            start += len;
        }
        y.into_iter().map(|v| v[half..half + n].to_vec()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn tikhonov_of_a_scalar_is_the_regularized_reciprocal() {
        let h = DMatrix::from_element(1, 1, C64::new(3.0, -4.0));
        let g = 0.8;
        let lambda = 25.0 * ((1.0 - g) / g + FLOOR);
        let want = h[(0, 0)].conj() / (25.0 + lambda);
        let got = tikhonov(&h, g, 1.0)[(0, 0)];
        assert!((got - want).norm() < 1e-15, "{got} {want}");
        assert_eq!(tikhonov(&h, 0.0, 1.0)[(0, 0)], C64::new(0.0, 0.0));
    }

    fn first_order_inverse(seg: usize) -> Vec<DMatrix<C64>> {
        (0..=seg / 2)
            .map(|k| {
                let w = 2.0 * PI * k as f64 / seg as f64;
                let h = C64::new(1.0, 0.0) - C64::from_polar(0.5, -w);
                DMatrix::from_element(1, 1, C64::new(1.0, 0.0) / h)
            })
            .collect()
    }

    #[test]
    fn a_bin_sinusoid_is_scaled_by_the_filter() {
        let seg = 64;
        let bins = first_order_inverse(seg);
        let f = InverseFilter::new(&bins, seg);
        let k = 5;
        // 16 whole periods of 64 points: zero mean, so the mean removal changes nothing.
        let x: Vec<f64> = (0..1024)
            .map(|j| (2.0 * PI * k as f64 * j as f64 / seg as f64).cos())
            .collect();
        let d = &f.apply(&[&x])[0];
        let z = bins[k][(0, 0)];
        for (j, v) in d.iter().enumerate().take(800).skip(200) {
            let w = 2.0 * PI * k as f64 * j as f64 / seg as f64;
            let want = z.norm() * (w + z.arg()).cos();
            assert!((v - want).abs() < 1e-12, "{j}: {v} {want}");
        }
    }

    #[test]
    fn overlap_add_equals_the_direct_convolution_with_the_centred_impulse_response() {
        let seg = 32;
        let bins = first_order_inverse(seg);
        let f = InverseFilter::new(&bins, seg);
        // The impulse response by a naive inverse DFT of the Hermitian spectrum, centred.
        let g: Vec<f64> = (0..seg)
            .map(|q| {
                let m = q as f64 - (seg / 2) as f64;
                (0..seg)
                    .map(|k| {
                        let z = if k <= seg / 2 {
                            bins[k][(0, 0)]
                        } else {
                            bins[seg - k][(0, 0)].conj()
                        };
                        let z = if k == 0 || 2 * k == seg {
                            C64::new(z.re, 0.0)
                        } else {
                            z
                        };
                        (z * C64::from_polar(1.0, 2.0 * PI * k as f64 * m / seg as f64)).re
                    })
                    .sum::<f64>()
                    / seg as f64
            })
            .collect();
        // A zero-mean input over several blocks.
        let n = 500;
        let mut x: Vec<f64> = (0..n).map(|j| ((j * 7919) % 101) as f64 / 50.0 - 1.0).collect();
        let mean = x.iter().sum::<f64>() / n as f64;
        x.iter_mut().for_each(|v| *v -= mean);
        let d = &f.apply(&[&x])[0];
        for (j, v) in d.iter().enumerate() {
            let want: f64 = (0..seg)
                .filter_map(|q| {
                    let i = (j + seg / 2).checked_sub(q)?;
                    x.get(i).map(|xi| g[q] * xi)
                })
                .sum();
            assert!((v - want).abs() < 1e-12, "{j}: {v} {want}");
        }
    }
}
