//! A periodic signal stored as values and slopes on a uniform grid, evaluated at any t by cubic
//! Hermite interpolation. Evaluation never allocates.

use super::irfft::Synthesizer;
use crate::C64;

/// The cubic Hermite interpolant on s ∈ [0, 1) between grid points a and b, each packed as
/// re = y, im = h·y′ (h the grid step): (y(s), h·y′(s)).
#[inline]
pub fn hermite(a: C64, b: C64, s: f64) -> (f64, f64) {
    let (p0, m0, p1, m1) = (a.re, a.im, b.re, b.im);
    let s2 = s * s;
    let s3 = s2 * s;
    let value = (2.0 * s3 - 3.0 * s2 + 1.0) * p0
        + (s3 - 2.0 * s2 + s) * m0
        + (3.0 * s2 - 2.0 * s3) * p1
        + (s3 - s2) * m1;
    let d = (6.0 * s2 - 6.0 * s) * (p0 - p1) + (3.0 * s2 - 4.0 * s + 1.0) * m0 + (3.0 * s2 - 2.0 * s) * m1;
    (value, d)
}

#[derive(Debug, Clone)]
pub struct PeriodicSignal {
    period: f64,
    /// Grid step h = T/n [s].
    h: f64,
    /// Per grid point: re = y(t_j), im = h·y′(t_j).
    grid: Vec<C64>,
}

impl PeriodicSignal {
    /// The line sum y(t) = Re Σ_k c_k·e^{2πi·k·t/T} on the synthesizer's n grid points
    /// (n even, > 2·K).
    pub fn from_lines(coeffs: &[C64], period: f64, synth: &mut Synthesizer) -> PeriodicSignal {
        PeriodicSignal {
            period,
            h: period / synth.grid_size() as f64,
            grid: synth.values_and_slopes(coeffs),
        }
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    /// Grid step [s].
    pub fn step(&self) -> f64 {
        self.h
    }

    pub fn len(&self) -> usize {
        self.grid.len()
    }

    pub fn is_empty(&self) -> bool {
        self.grid.is_empty()
    }

    /// y(t_j) at grid point j.
    pub fn grid_value(&self, j: usize) -> f64 {
        self.grid[j].re
    }

    /// y′(t_j) at grid point j.
    pub fn grid_slope(&self, j: usize) -> f64 {
        self.grid[j].im / self.h
    }

    /// (y(t), y′(t)) for any t (periodic continuation; NaN for non-finite t).
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64) {
        let n = self.grid.len();
        // Reduce in grid units first: rem_euclid is exact, so a long time loses nothing but
        // the rounding of t itself.
        let u = (t / self.h).rem_euclid(n as f64);
        let j0 = u.floor();
        let s = u - j0;
        let j = (j0 as usize) % n;
        let j1 = if j + 1 == n { 0 } else { j + 1 };
        let (value, d) = hermite(self.grid[j], self.grid[j1], s);
        (value, d / self.h)
    }

    /// σ over one period from the grid values (the mean square of the samples: exact for a
    /// band-limited line sum on a grid of more than 2·K points).
    pub fn rms(&self) -> f64 {
        (self.grid.iter().map(|z| z.re * z.re).sum::<f64>() / self.grid.len() as f64).sqrt()
    }
}
