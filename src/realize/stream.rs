//! A road that never repeats: streaming weighted overlap-add (WOLA) of independent seeded
//! blocks, for the time-domain integrator (`road_source` 3, `road_generator` 1).
//!
//! # The method (docs/realize.md gives the reasoning)
//! Block m is a line sum with its own seeded phases, x_m(t) = Re Σ_k A_k·e^{i(2πk(t − t_m)/T_b + φ_mk)},
//! k = 1..K_b, over one period T_b, weighted by the sine window w(τ) = sin(πτ/T_b), τ = t − t_m,
//! t_m = (m − 1)·T_b/2. Blocks overlap by half, so every t lies in two windows whose squares
//! sum to one (sin² + cos²): ζ_1(t) = w_m·x_m + w_{m+1}·x_{m+1}.
//! - **Variance exact at every t**: Var ζ_1(t) = (w_m² + w_{m+1}²)·σ² = σ², with
//!   A_k² /2 = ∫ S_df dω over the cell [(k − ½)Δω, (k + ½)Δω] ∩ band ∩ [0, 2π·f_max]: the line
//!   powers sum to the spectral variance whatever the line spacing Δω = 2π/T_b.
//! - **PSD**: each line is smeared by the window's spectrum (main lobe ±1.5/T_b); the block is
//!   long (T_b = n/(12·f_top), 273 s at f_top = 20 Hz) so that this stays far below the road
//!   band's lowest frequency at road speeds (0.2 Hz at 20 m/s).
//! - **Never repeats**: blocks are independent (phases from xoshiro256** seeded per (seed, m)).
//! - **Gaussian** to the same degree as the periodic generator (a random-phase sum of thousands
//!   of lines; exactly with Rayleigh amplitudes), and the weighted sum of two independent
//!   blocks is again one.
//!
//! # Storage
//! The road of axle 1 is kept as values and slopes on the absolute grid t_j = j·δ, δ = T_b/n,
//! in a ring buffer that holds the history the rear axles need (ζ_i(t) = ζ_1(t − θ_i)) and the
//! half block ahead; between grid points it is the cubic Hermite interpolant, as for the
//! periodic generator. The ring's content at any held index is a pure function of (seed, j):
//! after [`StreamingRoad::seek`] (an FMU-state restore) the same blocks are synthesized again in
//! the same order, bit for bit. All buffers and the FFT plan are made in `new`; `advance`,
//! `seek` and `sample` never allocate.
#![allow(non_snake_case)]

use super::irfft::Synthesizer;
use super::lines::{Amplitudes, RealizeOptions};
use super::periodic::hermite;
use super::prng::{SplitMix64, Xoshiro256StarStar};
use super::{RealizeError, SAMPLES_PER_CYCLE};
use crate::model::{Params, NZETA};
use crate::road::Excitation;
use crate::road::RoadSignal;
use crate::C64;
use std::f64::consts::PI;

/// Samples per block (a power of two: the block FFT's size).
pub const BLOCK_SAMPLES: usize = 1 << 16;

/// Extra grid samples held on each side of what the axles need (the Hermite neighbour, the
/// substep that may end a little beyond a communication point).
const MARGIN: i64 = 8;

/// Gauss–Legendre nodes and weights on [−1, 1], 8 points: exact for polynomials of degree 15,
/// ample for S_df on one cell (a power law times the footprint's sinc², smooth inside the band).
const GAUSS8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_2, 0.101_228_536_290_377_06),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_43),
    (-0.525_532_409_916_329, 0.313_706_645_877_886_9),
    (-0.183_434_642_495_649_78, 0.362_683_783_378_361_66),
    (0.183_434_642_495_649_78, 0.362_683_783_378_361_66),
    (0.525_532_409_916_329, 0.313_706_645_877_886_9),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_43),
    (0.960_289_856_497_536_2, 0.101_228_536_290_377_06),
];

/// ∫_a^b f by 8-point Gauss–Legendre (0 for an empty interval).
fn gauss(a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    let (c, r) = (0.5 * (a + b), 0.5 * (b - a));
    r * GAUSS8.iter().map(|&(x, w)| w * f(c + r * x)).sum::<f64>()
}

/// The seed of block m's phases: SplitMix64 of the mixed seed xor m, so that every (seed, m)
/// starts its own xoshiro256** stream.
fn block_seed(seed: u64, m: i64) -> u64 {
    let mixed = SplitMix64::new(seed).next_u64();
    SplitMix64::new(mixed ^ m as u64).next_u64()
}

fn floor_div(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

/// The non-repeating road under the six axles (see the module docs).
pub struct StreamingRoad {
    /// A_k, k = 0..=K_b (A_0 = 0).
    amplitudes: Vec<f64>,
    seed: u64,
    rayleigh: bool,
    /// Block length n (samples) and grid step δ [s].
    n: usize,
    dt: f64,
    /// The highest frequency with road power, min(f_max, v/L_min) [Hz].
    f_top: f64,
    theta: [f64; NZETA],
    theta_max: f64,
    synth: Synthesizer,
    /// Line coefficients of the block being made (K_b + 1).
    coeffs: Vec<C64>,
    /// The block's values and δ·slopes over its period (n).
    block: Vec<C64>,
    /// Per l = 0..=n/2: (w(l·δ), δ·w′(l·δ)); the second half by symmetry.
    window: Vec<(f64, f64)>,
    /// Values and δ·slopes of ζ_1 at global index j, at ring[j mod len]; len is a multiple of
    /// n/2, so every half block is contiguous in the ring.
    ring: Vec<C64>,
    /// The last block added; samples j < last·n/2 are complete.
    last: i64,
    /// The lowest global index still held.
    valid_lo: i64,
}

impl std::fmt::Debug for StreamingRoad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StreamingRoad")
            .field("lines", &(self.amplitudes.len() - 1))
            .field("block_length_s", &self.block_length())
            .field("last_block", &self.last)
            .finish()
    }
}

impl StreamingRoad {
    /// From the parameters (road, l_op, v, geometry) and the options (f_max, seed, amplitudes;
    /// df is not used: the blocks set their own line spacing). Positioned at t = 0.
    pub fn new(params: &Params, opts: &RealizeOptions) -> Result<StreamingRoad, RealizeError> {
        params.validate()?;
        let bad = |name, message: String| Err(RealizeError::Option { name, message });
        if !(opts.f_max.is_finite() && opts.f_max > 0.0) {
            return bad("f_max", format!("{} Hz must be a finite number > 0", opts.f_max));
        }
        let excitation = Excitation {
            road: params.road,
            l_op: params.l_op,
            v: params.v,
        };
        let (lo, hi) = excitation.omega_band();
        let omega_max = 2.0 * PI * opts.f_max;
        let omega_top = hi.min(omega_max);
        if lo >= omega_top {
            return bad(
                "v",
                format!(
                    "the road band {:.6}..{:.6} Hz (wavelengths {}..{} m at v = {} m/s) lies above f_max = {} Hz",
                    lo / (2.0 * PI),
                    hi / (2.0 * PI),
                    params.road.L_min,
                    params.road.L_max,
                    params.v,
                    opts.f_max
                ),
            );
        }
        let n = BLOCK_SAMPLES;
        let f_top = omega_top / (2.0 * PI);
        let block_length = n as f64 / (SAMPLES_PER_CYCLE as f64 * f_top);
        let dt = block_length / n as f64;
        let d_omega = 2.0 * PI / block_length;
        // Cells up to the one holding omega_top: (K_b + ½)·Δω ≥ omega_top.
        let k_b = ((omega_top / d_omega - 0.5).ceil().max(1.0)) as usize;
        let amplitudes: Vec<f64> = (0..=k_b)
            .map(|k| {
                if k == 0 {
                    return 0.0;
                }
                let a = ((k as f64 - 0.5) * d_omega).max(lo);
                let b = ((k as f64 + 0.5) * d_omega).min(omega_top);
                (2.0 * gauss(a, b, |w| excitation.S_df(w))).sqrt()
            })
            .collect();
        if amplitudes.iter().any(|a| !a.is_finite()) || amplitudes.iter().all(|&a| a == 0.0) {
            return bad(
                "S_d0",
                "the road spectrum has no finite power in the band".to_string(),
            );
        }
        let theta = params.delays();
        let theta_max = theta.iter().cloned().fold(0.0, f64::max);
        let half = (n / 2) as i64;
        let span = (theta_max / dt).ceil() as i64 + 2 * MARGIN + 2;
        let ring_len = ((floor_div(span + half - 1, half) + 3) * half) as usize;
        let mut synth = Synthesizer::new(n);
        synth.prepare_values_and_slopes();
        let window = (0..=n / 2)
            .map(|l| {
                let x = PI * l as f64 / n as f64;
                (x.sin(), PI / n as f64 * x.cos())
            })
            .collect();
        let mut road = StreamingRoad {
            amplitudes,
            seed: opts.seed,
            rayleigh: opts.amplitudes == Amplitudes::Rayleigh,
            n,
            dt,
            f_top,
            theta,
            theta_max,
            synth,
            coeffs: vec![C64::new(0.0, 0.0); k_b + 1],
            block: vec![C64::new(0.0, 0.0); n],
            window,
            ring: vec![C64::new(0.0, 0.0); ring_len],
            last: 0,
            valid_lo: 0,
        };
        road.seek(0.0);
        Ok(road)
    }

    /// T_b [s]: the period of one block's lines, twice the hop.
    pub fn block_length(&self) -> f64 {
        self.n as f64 * self.dt
    }

    /// The hop T_b/2 [s]: a new block starts every hop.
    pub fn hop(&self) -> f64 {
        0.5 * self.block_length()
    }

    /// Grid step δ [s].
    pub fn step(&self) -> f64 {
        self.dt
    }

    /// Lines per block, K_b.
    pub fn line_count(&self) -> usize {
        self.amplitudes.len() - 1
    }

    /// The line amplitudes A_k, k = 0..=K_b [m].
    pub fn amplitudes(&self) -> &[f64] {
        &self.amplitudes
    }

    /// σ of ζ_1, √(Σ A_k²/2) [m]: the spectral σ of the road (each cell's power is exact).
    pub fn sigma(&self) -> f64 {
        (self.amplitudes.iter().map(|a| a * a).sum::<f64>() / 2.0).sqrt()
    }

    /// Block m's phase of line k and Rayleigh factor, k = 1..=K_b in order (two draws per
    /// line, as the periodic generator).
    fn fill_coeffs(&mut self, m: i64) {
        let mut rng = Xoshiro256StarStar::seed_from_u64(block_seed(self.seed, m));
        for (k, c) in self.coeffs.iter_mut().enumerate().skip(1) {
            let u_phase = rng.next_f64();
            let u_amp = rng.next_f64();
            let mut a = self.amplitudes[k];
            if self.rayleigh {
                a *= (-(1.0 - u_amp).ln()).sqrt();
            }
            *c = C64::from_polar(a, 2.0 * PI * u_phase);
        }
    }

    /// Synthesizes block m and adds it: its first half onto the pending half of block m − 1,
    /// its second half as the new pending half.
    fn add_block(&mut self, m: i64) {
        self.fill_coeffs(m);
        self.synth.values_and_slopes_into(&self.coeffs, &mut self.block);
        let half = self.n / 2;
        let len = self.ring.len() as i64;
        // Block m starts at global index (m − 1)·half; both halves are contiguous in the ring.
        let start = (m - 1) * half as i64;
        let first = start.rem_euclid(len) as usize;
        let second = (start + half as i64).rem_euclid(len) as usize;
        let (n, window) = (self.n, &self.window);
        // τ-window (w, δ·w′) at block index l; w(T_b − τ) = w(τ), w′(T_b − τ) = −w′(τ).
        let weighted = |l: usize, y: C64| {
            let (w, dw) = if l <= half {
                window[l]
            } else {
                let (w, dw) = window[n - l];
                (w, -dw)
            };
            // (w·y)′·δ = δ·w′·y + w·δ·y′
            C64::new(w * y.re, dw * y.re + w * y.im)
        };
        for (l, r) in self.ring[first..first + half].iter_mut().enumerate() {
            *r += weighted(l, self.block[l]);
        }
        for (l, r) in self.ring[second..second + half].iter_mut().enumerate() {
            *r = weighted(half + l, self.block[half + l]);
        }
        self.last = m;
        self.valid_lo = self.valid_lo.max((m + 1) * half as i64 - len);
    }

    /// Complete samples are j < last·n/2.
    fn complete_end(&self) -> i64 {
        self.last * (self.n / 2) as i64
    }

    fn index(&self, t: f64) -> i64 {
        (t / self.dt).floor() as i64
    }

    /// Rebuilds the ring for the axles at time t (any t: start, FMU-state restore).
    pub fn seek(&mut self, t: f64) {
        let half = (self.n / 2) as i64;
        let j_lo = self.index(t - self.theta_max) - MARGIN;
        let j_hi = self.index(t) + 1 + MARGIN;
        let m_a = floor_div(j_lo, half);
        let m_b = floor_div(j_hi, half) + 1;
        // The first block's first half has no predecessor: it is incomplete and never read.
        self.valid_lo = i64::MIN;
        for m in m_a..=m_b {
            self.add_block(m);
        }
        self.valid_lo = self.valid_lo.max(m_a * half);
    }

    /// Makes the road available up to time t for the front axle (and t − θ_i for the others):
    /// adds the blocks that start before it. Amortized: one block FFT per hop T_b/2.
    pub fn advance(&mut self, t: f64) {
        let need = self.index(t) + 1 + MARGIN;
        if need < self.complete_end() {
            return;
        }
        let half = (self.n / 2) as i64;
        let blocks = floor_div(need - self.complete_end(), half) + 1;
        if blocks as usize > self.ring.len() / self.n {
            self.seek(t);
            return;
        }
        for _ in 0..blocks {
            self.add_block(self.last + 1);
        }
    }

    /// (ζ_1(s), dζ_1/dt(s)) for a held s; NaN outside the held range.
    #[inline]
    pub fn front(&self, s: f64) -> (f64, f64) {
        let u = s / self.dt;
        if !u.is_finite() {
            return (f64::NAN, f64::NAN);
        }
        // floor without the libm call (the x86-64 baseline has no rounding instruction);
        // exact for the |u| < 2^53 of any held time.
        let mut j = u as i64;
        if j as f64 > u {
            j -= 1;
        }
        if !(j >= self.valid_lo && j + 1 < self.complete_end()) {
            return (f64::NAN, f64::NAN);
        }
        let len = self.ring.len();
        let i = j.rem_euclid(len as i64) as usize;
        let i1 = if i + 1 == len { 0 } else { i + 1 };
        let (value, d) = hermite(self.ring[i], self.ring[i1], u - j as f64);
        (value, d / self.dt)
    }
}

impl RoadSignal for StreamingRoad {
    /// (ζ_axle(t) [m], dζ_axle/dt [m/s]) = ζ_1 at t − θ_axle; NaN for an axle index outside
    /// 0..6 or a time the ring does not hold (before `advance(t)`).
    fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
        match self.theta.get(axle) {
            Some(theta) => self.front(t - theta),
            None => (f64::NAN, f64::NAN),
        }
    }

    fn advance(&mut self, t: f64) {
        StreamingRoad::advance(self, t)
    }

    fn seek(&mut self, t: f64) {
        StreamingRoad::seek(self, t)
    }

    fn top_frequency(&self) -> Option<f64> {
        Some(self.f_top)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> Params {
        Params {
            v: 20.0,
            ..Params::default()
        }
    }

    fn road(seed: u64) -> StreamingRoad {
        let p = params();
        let opts = RealizeOptions {
            seed,
            ..RealizeOptions::default()
        };
        StreamingRoad::new(&p, &opts).unwrap()
    }

    /// ζ_1 at grid index j summed directly from the definition: the two blocks covering it,
    /// every line by its own cosine (no FFT, no ring, no Hermite); the phase 2π·k·l/n is
    /// reduced exactly in integers.
    fn direct(r: &StreamingRoad, j: i64) -> f64 {
        let n = r.n as i64;
        let half = n / 2;
        let m1 = j.div_euclid(half) + 1;
        let mut y = 0.0;
        for m in [m1 - 1, m1] {
            let l = j - (m - 1) * half;
            let mut rng = Xoshiro256StarStar::seed_from_u64(block_seed(r.seed, m));
            let mut x = 0.0;
            for (k, a) in r.amplitudes.iter().enumerate().skip(1) {
                let phase = 2.0 * PI * rng.next_f64();
                let _ = rng.next_f64();
                let kl = (k as i64 * l).rem_euclid(n);
                x += a * (2.0 * PI * kl as f64 / n as f64 + phase).cos();
            }
            y += (PI * l as f64 / n as f64).sin() * x;
        }
        y
    }

    #[test]
    fn ring_equals_the_direct_sum_on_the_grid_and_across_block_seams() {
        let mut r = road(7);
        let sigma = r.sigma();
        let hop = r.hop();
        // Grid points near t = 0, inside the first hop, around the first seams.
        for &t in &[0.0, 1.0, hop - 0.2, hop + 0.3, 2.0 * hop + 10.0, 3.0 * hop - 0.01] {
            r.advance(t);
            let j = (t / r.dt).round();
            let tj = j * r.dt;
            let (y, _) = r.front(tj);
            let want = direct(&r, j as i64);
            assert!(
                (y - want).abs() < 1e-12 * sigma,
                "t = {tj}: ring {y} direct {want}"
            );
        }
    }

    #[test]
    fn same_seed_same_road_bit_for_bit_and_seek_continues_exactly() {
        let (mut a, mut b) = (road(3), road(3));
        let hop = a.hop();
        let mut t = 0.0;
        let mut seen = Vec::new();
        while t < 3.2 * hop {
            a.advance(t);
            b.advance(t);
            let x = a.sample(5, t);
            assert_eq!(x.0.to_bits(), b.sample(5, t).0.to_bits());
            seen.push((t, a.sample(0, t), x));
            t += 0.0137;
        }
        // A fresh road positioned mid-block and one positioned at a block boundary give the
        // same values as the road that streamed there.
        for t0 in [1.5 * hop + 0.05, 2.0 * hop] {
            let mut c = road(3);
            c.seek(t0);
            for &(t, x0, x5) in seen.iter().filter(|(t, _, _)| *t >= t0 && *t < t0 + 0.5 * hop) {
                c.advance(t);
                assert_eq!(c.sample(0, t).0.to_bits(), x0.0.to_bits(), "t = {t}");
                assert_eq!(c.sample(0, t).1.to_bits(), x0.1.to_bits(), "t = {t}");
                assert_eq!(c.sample(5, t).0.to_bits(), x5.0.to_bits(), "t = {t}");
            }
        }
        assert_ne!(road(4).sample(0, 1.0), a.sample(0, 1.0));
    }

    #[test]
    fn cell_powers_sum_to_the_band_integral() {
        let r = road(1);
        let p = params();
        let e = Excitation {
            road: p.road,
            l_op: p.l_op,
            v: p.v,
        };
        // Independent: a fine midpoint sum over the band ∩ [0, 40π] rad/s.
        let (lo, hi) = e.omega_band();
        let hi = hi.min(40.0 * PI);
        let n = 2_000_000;
        let dw = (hi - lo) / n as f64;
        let var: f64 = (0..n).map(|i| e.S_df(lo + (i as f64 + 0.5) * dw) * dw).sum();
        let rel = (r.sigma() / var.sqrt() - 1.0).abs();
        assert!(rel < 1e-6, "sigma {} vs {} (rel {rel:e})", r.sigma(), var.sqrt());
    }

    #[test]
    fn rear_axles_see_the_front_road_delayed() {
        let mut r = road(9);
        let p = params();
        let theta = p.delays();
        let t = 5.0;
        r.advance(t);
        for (i, th) in theta.iter().enumerate() {
            assert_eq!(r.sample(i, t), r.front(t - th));
        }
        assert!(r.sample(6, t).0.is_nan());
        // Not yet synthesized: NaN, never a stale value.
        assert!(r.front(t + r.block_length()).0.is_nan());
    }
}
