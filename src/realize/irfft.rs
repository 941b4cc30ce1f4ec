//! Line sums on a periodic grid by inverse FFT (rustfft).
//!
//! For line coefficients c_k, k = 0..K < n/2, both transforms evaluate
//! y_j = Re Σ_k c_k·e^{2πi·kj/n}, j = 0..n−1, the sum Σ_k |c_k|·cos(ω_k t_j + arg c_k) on the
//! grid t_j = j·T/n. `values` is a real inverse FFT built from the half-size complex transform
//! of size n/2, which it splits into n/(2b) transforms of size b ≥ 2K when n is a power of two
//! (a drive file sampled far above f_max has K ≪ n/2: smaller plans, less work);
//! `values_and_slopes` packs value and slope into one complex FFT of size n. A
//! [`Synthesizer`] keeps the FFT plans and twiddles of one grid size for many signals.

use crate::C64;
use rustfft::{Fft, FftPlanner};
use std::f64::consts::PI;
use std::sync::Arc;

/// FFT plans for one grid size n (even, ≥ 2), made on first use and then reused.
pub struct Synthesizer {
    n: usize,
    planner: FftPlanner<f64>,
    /// The inverse FFT of `values` and its size.
    half: Option<(usize, Arc<dyn Fft<f64>>)>,
    /// w^k = e^{2πi·k/n}, k < n.
    twiddles: Option<Twiddles>,
    full: Option<Arc<dyn Fft<f64>>>,
    scratch: Vec<C64>,
}

impl std::fmt::Debug for Synthesizer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Synthesizer").field("n", &self.n).finish()
    }
}

impl Synthesizer {
    /// Panics unless n is even and ≥ 2 (callers check grids with `Realization::check_grid`).
    pub fn new(n: usize) -> Synthesizer {
        assert!(n >= 2 && n % 2 == 0, "grid size n = {n} must be even");
        Synthesizer {
            n,
            planner: FftPlanner::new(),
            half: None,
            twiddles: None,
            full: None,
            scratch: Vec::new(),
        }
    }

    /// Grid size n (≥ 2 by construction).
    pub fn grid_size(&self) -> usize {
        self.n
    }

    fn check(&self, coeffs: &[C64]) {
        assert!(
            coeffs.len() <= self.n / 2,
            "{} lines need a grid of more than {} samples",
            coeffs.len(),
            self.n
        );
    }

    fn run(fft: &dyn Fft<f64>, buffer: &mut [C64], scratch: &mut Vec<C64>) {
        scratch.resize(fft.get_inplace_scratch_len(), C64::new(0.0, 0.0));
        fft.process_with_scratch(buffer, scratch);
    }

    /// y_j on the grid (coeffs.len() ≤ n/2; c_0's imaginary part is ignored).
    pub fn values(&mut self, coeffs: &[C64]) -> Vec<f64> {
        self.check(coeffs);
        let (n, m, lines) = (self.n, self.n / 2, coeffs.len());
        // Hermitian spectrum X of y (y_j = Σ_{k<n} X_k·e^{2πi·kj/n}): X_0 = Re c_0, X_k = c_k/2
        // for 0 < k < K = coeffs.len(), zero elsewhere.
        let x = |k: usize| match k {
            0 => C64::new(coeffs.first().map_or(0.0, |c| c.re), 0.0),
            k if k < lines => coeffs[k] * 0.5,
            _ => C64::new(0.0, 0.0),
        };
        let twiddle = self.twiddles.get_or_insert_with(|| Twiddles::new(n, n));
        // z_j = y_2j + i·y_2j+1 has the size-m spectrum Z_k = E_k + i·O_k with
        // E_k = X_k + X̄_{m−k} (even samples) and O_k = w^k·(X_k − X̄_{m−k}) (odd samples),
        // w = e^{2πi/n}. It vanishes for K ≤ k ≤ m − K: only the signed indices |k'| < K,
        // k' ≡ k (mod m), carry lines.
        let z_k = |k: usize| {
            let (xk, xm) = (x(k), x(m - k).conj());
            let odd = twiddle.get(k) * (xk - xm);
            (xk + xm) + C64::new(-odd.im, odd.re)
        };
        let k_lo = lines.max(1).min(m);
        let k_hi = (m + 1).saturating_sub(lines).max(k_lo);
        let band: Vec<(isize, C64)> = (0..k_lo)
            .map(|k| (k as isize, z_k(k)))
            .chain((k_hi..m).map(|k| (k as isize - m as isize, z_k(k))))
            .collect();
        // A band of width 2K − 1 fits a transform of any size b ≥ 2K that divides m: with
        // j = r + R·s (R = m/b), z_j = Σ_k' (Z_k'·w_m^{r·k'})·w_b^{s·k'}, one size-b inverse FFT
        // per r. For a drive file sampled far above f_max (K ≪ m) this plans and runs b-point
        // FFTs instead of one m-point FFT; b ≥ 1024 keeps the per-call overhead small.
        let b = if m.is_power_of_two() {
            (2 * lines).max(1024).next_power_of_two().min(m)
        } else {
            m
        };
        let rows = m / b;
        let planner = &mut self.planner;
        if !matches!(self.half, Some((size, _)) if size == b) {
            self.half = Some((b, planner.plan_fft_inverse(b)));
        }
        let fft = &self.half.as_ref().expect("planned above").1;
        // Row r of `z` holds z_{r+R·s}, s = 0..b; the rows are then read side by side so that
        // y is written in order.
        let mut z = vec![C64::new(0.0, 0.0); m];
        for (r, row) in z.chunks_exact_mut(b).enumerate() {
            for &(k, zk) in &band {
                // w_m^{r·k'} = w^{2·(r·k' mod m)}
                let e = (2 * ((r as isize * k).rem_euclid(m as isize) as usize)) % n;
                row[k.rem_euclid(b as isize) as usize] = zk * twiddle.get(e);
            }
            Self::run(fft.as_ref(), row, &mut self.scratch);
        }
        let mut y = Vec::with_capacity(n);
        for s in 0..b {
            for r in 0..rows {
                let zj = z[r * b + s];
                y.push(zj.re);
                y.push(zj.im);
            }
        }
        y
    }

    /// (y_j, h·y′_j) packed as re and im, h = T/n the grid step: y′ is the slope
    /// Re Σ iω_k c_k·e^{iω_k t}, so h·y′ has the coefficients i·(2πk/n)·c_k whatever the period.
    pub fn values_and_slopes(&mut self, coeffs: &[C64]) -> Vec<C64> {
        let mut z = vec![C64::new(0.0, 0.0); self.n];
        self.values_and_slopes_into(coeffs, &mut z);
        z
    }

    /// Plans the transform of `values_and_slopes_into` and sizes its scratch, so that the calls
    /// after this one allocate nothing.
    pub fn prepare_values_and_slopes(&mut self) {
        let (n, planner) = (self.n, &mut self.planner);
        let fft = self.full.get_or_insert_with(|| planner.plan_fft_inverse(n));
        let len = fft.get_inplace_scratch_len();
        self.scratch.resize(len, C64::new(0.0, 0.0));
    }

    /// [`Self::values_and_slopes`] into `z` (length n); allocation-free once prepared.
    pub fn values_and_slopes_into(&mut self, coeffs: &[C64], z: &mut [C64]) {
        self.check(coeffs);
        let n = self.n;
        assert_eq!(z.len(), n, "output buffer of {} for a grid of {n}", z.len());
        // z = y + i·h·y′: Z_k = (a_k + i·b_k)/2, Z_{n−k} = (ā_k + i·b̄_k)/2 with b_k = iσ_k·a_k,
        // σ_k = 2πk/n, so Z_k = a_k·(1 − σ_k)/2 and Z_{n−k} = ā_k·(1 + σ_k)/2.
        z.fill(C64::new(0.0, 0.0));
        if let Some(c0) = coeffs.first() {
            z[0] = C64::new(c0.re, 0.0);
        }
        for (k, c) in coeffs.iter().enumerate().skip(1) {
            let sigma = 2.0 * PI * k as f64 / n as f64;
            z[k] = c * (0.5 * (1.0 - sigma));
            z[n - k] = c.conj() * (0.5 * (1.0 + sigma));
        }
        self.prepare_values_and_slopes();
        let fft = self.full.as_ref().expect("planned by prepare_values_and_slopes");
        Self::run(fft.as_ref(), z, &mut self.scratch);
    }
}

/// One-shot [`Synthesizer::values`].
pub fn values(coeffs: &[C64], n: usize) -> Vec<f64> {
    Synthesizer::new(n).values(coeffs)
}

/// One-shot [`Synthesizer::values_and_slopes`].
pub fn values_and_slopes(coeffs: &[C64], n: usize) -> Vec<C64> {
    Synthesizer::new(n).values_and_slopes(coeffs)
}

/// w^k = e^{2πi·k/n} for k < count as hi[k / b]·lo[k % b]: two tables of ~√count entries
/// instead of count sin/cos calls, with ~1 ulp extra rounding.
struct Twiddles {
    block: usize,
    lo: Vec<C64>,
    hi: Vec<C64>,
}

impl Twiddles {
    fn new(n: usize, count: usize) -> Twiddles {
        let block = (count as f64).sqrt().ceil().max(1.0) as usize;
        let w = |k: usize| C64::from_polar(1.0, 2.0 * PI * k as f64 / n as f64);
        let lo = (0..block).map(w).collect();
        let hi = (0..count.div_ceil(block)).map(|a| w(a * block)).collect();
        Twiddles { block, lo, hi }
    }

    fn get(&self, k: usize) -> C64 {
        self.hi[k / self.block] * self.lo[k % self.block]
    }
}
