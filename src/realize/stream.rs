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
//! the same order, bit for bit. All buffers and the FFT plans are made in `new`; `advance`,
//! `seek` and `sample` never allocate.
//!
//! # Bounded work per step
//! A block's synthesis (its K_b line draws and one n-point inverse FFT) is split into units of
//! small, fixed work, none of them a whole FFT:
//! - 16 line draws (the phases' cos and sin by an inline polynomial, [`cos_sin_turns`]);
//! - the FFT in three levels: the four-step n = N1·N2 (256 × 256), N2 column sub-FFTs with the
//!   twiddles w^{k2·n1} and N1 row sub-FFTs, each row windowed straight into the ring; each
//!   256-point sub-FFT again four-step, 16 × 16: a first pass of 16 rustfft 16-point FFTs (with
//!   the gather of its strided inputs and the twiddles e^{2πi·b·c/256}), then a second pass of
//!   16, 4 FFTs per unit;
//! - a sub-FFT's 256 strided stores (each to a cold cache line), 8 per unit.
//!
//! The units of block m are spread evenly over the hop before block m is needed, as a pure
//! function of the grid index the front axle needs (`units_due`): at h = 1 ms a step does at most
//! one unit. A step that needs the block before its units were due (a step longer than the hop's
//! share of one unit, see docs/realize.md) does the rest at once. `seek` rebuilds the ring and
//! the next block's refill as far as the streaming road has it, so a restore continues bit for
//! bit.
#![allow(non_snake_case)]

use super::lines::{Amplitudes, RealizeOptions};
use super::periodic::hermite;
use super::prng::{SplitMix64, Xoshiro256StarStar};
use super::{RealizeError, SAMPLES_PER_CYCLE};
use crate::model::{Params, NZETA};
use crate::road::Excitation;
use crate::road::RoadSignal;
use crate::C64;
use rustfft::{Fft, FftPlanner};
use std::f64::consts::PI;
use std::sync::Arc;

/// Samples per block (a power of two: the block FFT's size).
pub const BLOCK_SAMPLES: usize = 1 << 16;

/// The block FFT as N1 × N2 sub-FFTs (four-step): N1·N2 = [`BLOCK_SAMPLES`].
const N1: usize = 256;
const N2: usize = BLOCK_SAMPLES / N1;

/// Each 256-point sub-FFT is again a four-step FFT, 16 × 16: [`M`]-point FFTs in two passes
/// with twiddles between them. The block FFT is thus three levels of small FFTs.
const M: usize = 16;
const _: () = assert!(N1 == M * M && N2 == M * M);

/// M-point FFTs per unit (of one pass of a sub-FFT).
const FFTS_PER_UNIT: usize = 4;
/// Units per pass of a sub-FFT.
const PASS_UNITS: usize = M / FFTS_PER_UNIT;

/// Lines drawn per unit of refill work.
const LINES_PER_UNIT: usize = 16;

/// Strided stores per unit: a sub-FFT's 256 outputs go to 256 cache lines (a stride of 4 kB in
/// `work` and in the ring), cold between steps, so they are written 8 per unit.
const STORES_PER_UNIT: usize = 8;
/// Units per sub-FFT: its two passes, then its stores.
const PER_SUB_FFT: usize = 2 * PASS_UNITS + N1 / STORES_PER_UNIT;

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

/// 1/k!, k = 0..=18.
const INV_FACTORIAL: [f64; 19] = {
    let mut f = [1.0; 19];
    let mut k = 1;
    while k < 19 {
        f[k] = f[k - 1] / k as f64;
        k += 1;
    }
    f
};

/// (cos 2πu, sin 2πu) for 0 ≤ u < 1 without libm, inline and without tables: a refill's first
/// line draws run with cold caches (the last ones were a hop earlier), and libm's sin and cos
/// with their tables made that unit the slowest of the refill. The quarter turn q nearest u
/// takes out u − q/4 exactly; on |x| ≤ π/4 the Taylor series to x^17 (sine) and x^18 (cosine)
/// leave less than x^19/19! < 1e-19; within a few ulp of libm.
#[inline]
fn cos_sin_turns(u: f64) -> (f64, f64) {
    // u ≥ 0: the cast truncates, i.e. floors (no libm call on the x86-64 baseline).
    let q = (4.0 * u + 0.5) as i64;
    let x = 2.0 * PI * (u - 0.25 * q as f64);
    let x2 = x * x;
    // Horner in x²: sin x = x·Σ_j (−x²)^j/(2j + 1)!, cos x = Σ_j (−x²)^j/(2j)!.
    let (mut s, mut c) = (INV_FACTORIAL[17], INV_FACTORIAL[18]);
    for j in (0..8).rev() {
        s = INV_FACTORIAL[2 * j + 1] - x2 * s;
    }
    for j in (0..9).rev() {
        c = INV_FACTORIAL[2 * j] - x2 * c;
    }
    let s = x * s;
    match q & 3 {
        0 => (c, s),
        1 => (-s, c),
        2 => (-c, -s),
        _ => (s, -c),
    }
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
    /// The inverse M-point FFT and its scratch.
    fft: Arc<dyn Fft<f64>>,
    scratch: Vec<C64>,
    /// The first pass's inputs, [`FFTS_PER_UNIT`] gathered sequences of M (then their FFTs).
    gather: Vec<C64>,
    /// The sub-FFT being made (N1 = M²): after the first pass, b·c-twiddled FFT c of input
    /// sequence b at [c·M + b]; after the second pass in place, output c + M·d at [c·M + d].
    sub: Vec<C64>,
    /// e^{2πi·e/N1}, e < N1: the twiddles between a sub-FFT's passes.
    sub_twiddles: Vec<C64>,
    /// e^{2πi·e/n}, e < n: the four-step twiddles w^{k2·n1}.
    twiddles: Vec<C64>,
    /// Line coefficients c_k of the block being made, k = 0..=K_b, at [`Self::coeff_index`].
    coeffs: Vec<C64>,
    /// The four-step's intermediate: after the column unit k2, row n1 holds
    /// w^{k2·n1}·Σ_{k1} Z_{k1·N2+k2}·e^{2πi·k1·n1/N1} at [n1·N2 + k2]; a row unit transforms its
    /// row in place into the block's samples l = n1 + N1·n2.
    work: Vec<C64>,
    /// The block being made (last + 1), its units done and its phase generator.
    refill: Refill,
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

/// Where the refill of one block stands: the units done of [`StreamingRoad::units`] (line
/// draws, then N2 column sub-FFTs, then N1 row sub-FFTs that write the ring).
#[derive(Clone)]
struct Refill {
    m: i64,
    done: usize,
    rng: Xoshiro256StarStar,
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
        let fft = FftPlanner::new().plan_fft_inverse(M);
        let scratch_len = fft.get_inplace_scratch_len();
        let twiddles = (0..n)
            .map(|e| C64::from_polar(1.0, 2.0 * PI * e as f64 / n as f64))
            .collect();
        let sub_twiddles = (0..N1)
            .map(|e| C64::from_polar(1.0, 2.0 * PI * e as f64 / N1 as f64))
            .collect();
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
            fft,
            scratch: vec![C64::new(0.0, 0.0); scratch_len],
            gather: vec![C64::new(0.0, 0.0); FFTS_PER_UNIT * M],
            sub: vec![C64::new(0.0, 0.0); N1],
            sub_twiddles,
            twiddles,
            coeffs: vec![C64::new(0.0, 0.0); N2 * (k_b / N2 + 1)],
            work: vec![C64::new(0.0, 0.0); n],
            refill: Refill {
                m: 1,
                done: 0,
                rng: Xoshiro256StarStar::seed_from_u64(0),
            },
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

    /// Diagnostic (read only, no effect on the road): the block being made, its refill units
    /// done and the units per block. After `advance(t)` or `seek(t)` it is a pure function of t,
    /// so a second road with the same parameters, advanced to the same times, has the same
    /// progress (benches/step_worst.rs finds the steps of each kind of unit with it).
    pub fn refill_progress(&self) -> (i64, usize, usize) {
        (self.refill.m, self.refill.done, self.units())
    }

    /// Diagnostic: the kind of refill unit u < [`Self::refill_progress`]'s units per block, as
    /// `work_until` dispatches it: 0 line draws, then per sub-FFT 1, 2, 3 for a column's first
    /// pass, second pass and stores, 4, 5, 6 for a row's; `None` beyond the block's units.
    pub fn refill_unit_kind(&self, u: usize) -> Option<usize> {
        let c = self.coeff_units();
        let pass = |part: usize| (part / PASS_UNITS).min(2);
        if u >= self.units() {
            None
        } else if u < c {
            Some(0)
        } else if u < c + N2 * PER_SUB_FFT {
            Some(1 + pass((u - c) % PER_SUB_FFT))
        } else {
            Some(4 + pass((u - c - N2 * PER_SUB_FFT) % PER_SUB_FFT))
        }
    }

    /// Units of refill work per block: ⌈K_b/16⌉ line draws, then per column and per row sub-FFT
    /// its two passes of 16 M-point FFTs, 4 per unit, and its stores in 32 parts.
    fn units(&self) -> usize {
        self.coeff_units() + (N2 + N1) * PER_SUB_FFT
    }

    fn coeff_units(&self) -> usize {
        self.line_count().div_ceil(LINES_PER_UNIT)
    }

    /// Starts the refill of block m (no work yet).
    fn start_refill(&mut self, m: i64) {
        self.refill = Refill {
            m,
            done: 0,
            rng: Xoshiro256StarStar::seed_from_u64(block_seed(self.seed, m)),
        };
    }

    /// Line u·16 + 1 ..= (u + 1)·16 of block m: phase and Rayleigh factor, k = 1..=K_b in order
    /// (two draws per line, as the periodic generator).
    fn draw_lines(&mut self, u: usize) {
        let k_b = self.line_count();
        let (k0, k1) = (
            1 + u * LINES_PER_UNIT,
            (1 + (u + 1) * LINES_PER_UNIT).min(k_b + 1),
        );
        let rng = &mut self.refill.rng;
        for k in k0..k1 {
            let u_phase = rng.next_f64();
            let u_amp = rng.next_f64();
            let mut a = self.amplitudes[k];
            if self.rayleigh {
                a *= (-(1.0 - u_amp).ln()).sqrt();
            }
            let (cos, sin) = cos_sin_turns(u_phase);
            self.coeffs[Self::coeff_index(k_b, k)] = C64::new(a * cos, a * sin);
        }
    }

    /// Where line k's coefficient is in `coeffs`: by k mod N2, then k div N2, so that the lines
    /// one column sub-FFT reads, k ≡ ±k2 (mod N2), lie together (two runs of ⌈(K_b + 1)/N2⌉)
    /// instead of one cache line and page each.
    #[inline]
    fn coeff_index(k_b: usize, k: usize) -> usize {
        (k % N2) * (k_b / N2 + 1) + k / N2
    }

    /// Z_k of the packed value-and-slope spectrum (z = y + i·δ·y′): with σ_k = 2πk/n,
    /// Z_k = c_k·(1 − σ_k)/2 and Z_{n−k} = c̄_k·(1 + σ_k)/2 for 1 ≤ k ≤ K_b, Z_0 = Re c_0, zero
    /// elsewhere (as `irfft::Synthesizer::values_and_slopes`).
    #[inline]
    fn spectrum(&self, k: usize) -> C64 {
        let (n, k_b) = (self.n, self.line_count());
        if k == 0 {
            C64::new(self.coeffs[Self::coeff_index(k_b, 0)].re, 0.0)
        } else if k <= k_b {
            let sigma = 2.0 * PI * k as f64 / n as f64;
            self.coeffs[Self::coeff_index(k_b, k)] * (0.5 * (1.0 - sigma))
        } else if k >= n - k_b {
            let k = n - k;
            let sigma = 2.0 * PI * k as f64 / n as f64;
            self.coeffs[Self::coeff_index(k_b, k)].conj() * (0.5 * (1.0 + sigma))
        } else {
            C64::new(0.0, 0.0)
        }
    }

    /// Unit g of a sub-FFT's first pass: the M-point FFTs of the input sequences
    /// b = 4g .. 4g + 3 gathered into `gather` (x_b[a] = x[M·a + b], a < M), times the twiddles
    /// e^{2πi·b·c/N1}, into `sub` at [c·M + b].
    ///
    /// With input index M·a + b and output index c + M·d (a, b, c, d < M), the N1-point inverse
    /// FFT is X[c + M·d] = Σ_b e^{2πi·b·d/M}·e^{2πi·b·c/N1}·Σ_a x[M·a + b]·e^{2πi·a·c/M}.
    fn first_pass(&mut self, g: usize) {
        self.fft.process_with_scratch(&mut self.gather, &mut self.scratch);
        for (i, y) in self.gather.chunks_exact(M).enumerate() {
            let b = g * FFTS_PER_UNIT + i;
            for (c, y) in y.iter().enumerate() {
                self.sub[c * M + b] = y * self.sub_twiddles[b * c];
            }
        }
    }

    /// Unit g of a sub-FFT's second pass: the M-point FFTs over b of the rows c = 4g .. 4g + 3
    /// of `sub`, in place, giving the outputs X[c + M·d] at [c·M + d].
    fn second_pass(&mut self, g: usize) {
        let rows = &mut self.sub[g * FFTS_PER_UNIT * M..(g + 1) * FFTS_PER_UNIT * M];
        self.fft.process_with_scratch(rows, &mut self.scratch);
    }

    /// Output i < N1 of the sub-FFT after its second pass.
    #[inline]
    fn sub_output(&self, i: usize) -> C64 {
        self.sub[(i % M) * M + i / M]
    }

    /// Column k2 of the four-step inverse FFT, z_{n1+N1·n2} = Σ_{k2} e^{2πi·k2·n2/N2}·w^{k2·n1}·
    /// Σ_{k1} Z_{k1·N2+k2}·e^{2πi·k1·n1/N1} (w = e^{2πi/n}), the inner sum over k1: unit g of
    /// its first pass gathers Z_{(M·a + b)·N2 + k2} for its sequences b.
    fn column_first_pass(&mut self, k2: usize, g: usize) {
        for i in 0..FFTS_PER_UNIT {
            let b = g * FFTS_PER_UNIT + i;
            for a in 0..M {
                self.gather[i * M + a] = self.spectrum((M * a + b) * N2 + k2);
            }
        }
        self.first_pass(g);
    }

    /// Stores `part` (8 values) of column k2's sub-FFT with their twiddles into row n1 of
    /// `work` at column k2.
    fn column_store(&mut self, k2: usize, part: usize) {
        for n1 in part * STORES_PER_UNIT..(part + 1) * STORES_PER_UNIT {
            self.work[n1 * N2 + k2] = self.sub_output(n1) * self.twiddles[(k2 * n1) % self.n];
        }
    }

    /// Row n1: the outer sum over k2, giving the block's samples l = n1 + N1·n2, which
    /// [`Self::row_store`] windows into the ring: the first half (l < n/2) onto the pending half
    /// of block m − 1, the second half as the new pending half. Unit g of its first pass
    /// gathers row entries M·a + b for its sequences b.
    fn row_first_pass(&mut self, n1: usize, g: usize) {
        if n1 == 0 && g == 0 {
            // The second half overwrites samples j − len: no longer held.
            let half = (self.n / 2) as i64;
            self.valid_lo = self
                .valid_lo
                .max((self.refill.m + 1) * half - self.ring.len() as i64);
        }
        let row = &self.work[n1 * N2..(n1 + 1) * N2];
        for i in 0..FFTS_PER_UNIT {
            let b = g * FFTS_PER_UNIT + i;
            for a in 0..M {
                self.gather[i * M + a] = row[M * a + b];
            }
        }
        self.first_pass(g);
    }

    /// Stores `part` (8 samples) of row n1 into the ring.
    fn row_store(&mut self, n1: usize, part: usize) {
        let m = self.refill.m;
        let half = self.n / 2;
        let len = self.ring.len() as i64;
        // Block m starts at global index (m − 1)·half.
        let start = (m - 1) * half as i64;
        let n = self.n;
        for n2 in part * STORES_PER_UNIT..(part + 1) * STORES_PER_UNIT {
            let y = self.sub_output(n2);
            let l = n1 + N1 * n2;
            // τ-window (w, δ·w′) at block index l; w(T_b − τ) = w(τ), w′(T_b − τ) = −w′(τ).
            let (w, dw) = if l <= half {
                self.window[l]
            } else {
                let (w, dw) = self.window[n - l];
                (w, -dw)
            };
            // (w·y)′·δ = δ·w′·y + w·δ·y′
            let value = C64::new(w * y.re, dw * y.re + w * y.im);
            let r = &mut self.ring[(start + l as i64).rem_euclid(len) as usize];
            if l < half {
                *r += value;
            } else {
                *r = value;
            }
        }
    }

    /// Does the refill's units up to `target` (at most [`Self::units`]).
    fn work_until(&mut self, target: usize) {
        let c = self.coeff_units();
        while self.refill.done < target {
            let u = self.refill.done;
            if u < c {
                self.draw_lines(u);
            } else if u < c + N2 * PER_SUB_FFT {
                let (k2, part) = ((u - c) / PER_SUB_FFT, (u - c) % PER_SUB_FFT);
                match part {
                    p if p < PASS_UNITS => self.column_first_pass(k2, p),
                    p if p < 2 * PASS_UNITS => self.second_pass(p - PASS_UNITS),
                    p => self.column_store(k2, p - 2 * PASS_UNITS),
                }
            } else {
                let v = u - c - N2 * PER_SUB_FFT;
                let (n1, part) = (v / PER_SUB_FFT, v % PER_SUB_FFT);
                match part {
                    p if p < PASS_UNITS => self.row_first_pass(n1, p),
                    p if p < 2 * PASS_UNITS => self.second_pass(p - PASS_UNITS),
                    p => self.row_store(n1, p - 2 * PASS_UNITS),
                }
            }
            self.refill.done += 1;
        }
    }

    /// Completes the refill (all units left at once) and adds its block; starts the next one.
    fn finish_refill(&mut self) {
        self.work_until(self.units());
        self.last = self.refill.m;
        self.start_refill(self.last + 1);
    }

    /// The units of block last + 1 due when the front axle needs grid index `need`: its work
    /// is spread evenly over the hop before it is needed, need ∈ [(last − 1)·n/2, last·n/2),
    /// the last unit due at the hop's last grid index (a pure function of `need`).
    fn units_due(&self, need: i64) -> usize {
        let half = (self.n / 2) as i64;
        let d = need - (self.last - 1) * half;
        if d < 0 {
            return 0;
        }
        let units = self.units() as i64;
        ((d + 1) * units / half).min(units) as usize
    }

    /// Complete samples are j < last·n/2.
    fn complete_end(&self) -> i64 {
        self.last * (self.n / 2) as i64
    }

    fn index(&self, t: f64) -> i64 {
        (t / self.dt).floor() as i64
    }

    /// Rebuilds the ring for the axles at time t (any t: start, FMU-state restore), with the
    /// refill of the next block as far as a road that streamed to t has it, so that the road
    /// continues bit for bit.
    pub fn seek(&mut self, t: f64) {
        let half = (self.n / 2) as i64;
        let j_lo = self.index(t - self.theta_max) - MARGIN;
        let j_hi = self.index(t) + 1 + MARGIN;
        let m_a = floor_div(j_lo, half);
        let m_b = floor_div(j_hi, half) + 1;
        // The first block's first half has no predecessor: it is incomplete and never read.
        self.valid_lo = i64::MIN;
        self.start_refill(m_a);
        for _ in m_a..=m_b {
            self.finish_refill();
        }
        self.valid_lo = self.valid_lo.max(m_a * half);
        self.work_until(self.units_due(j_hi));
    }

    /// Makes the road available up to time t for the front axle (and t − θ_i for the others).
    /// Deterministic work per call: the next block's refill units that are due (at h = 1 ms
    /// and f_top = 20 Hz at most one sub-FFT), and a block's remaining units at once when it
    /// is needed before they were due (a step longer than the spread allows).
    pub fn advance(&mut self, t: f64) {
        let need = self.index(t) + 1 + MARGIN;
        if need >= self.complete_end() {
            let half = (self.n / 2) as i64;
            let blocks = floor_div(need - self.complete_end(), half) + 1;
            if blocks as usize > self.ring.len() / self.n {
                self.seek(t);
                return;
            }
            for _ in 0..blocks {
                self.finish_refill();
            }
        }
        self.work_until(self.units_due(need));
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

    /// Today's road before the work was split: block m by one n-point inverse FFT of the
    /// packed spectrum (`irfft::values_and_slopes`, another code path), windowed and overlapped.
    fn one_fft_block(r: &StreamingRoad, m: i64) -> Vec<C64> {
        let mut rng = Xoshiro256StarStar::seed_from_u64(block_seed(r.seed, m));
        let mut coeffs = vec![C64::new(0.0, 0.0); r.amplitudes.len()];
        for (c, &a) in coeffs.iter_mut().zip(&r.amplitudes).skip(1) {
            let (u_phase, _) = (rng.next_f64(), rng.next_f64());
            *c = C64::from_polar(a, 2.0 * PI * u_phase);
        }
        let y = super::super::irfft::values_and_slopes(&coeffs, r.n);
        (0..r.n)
            .map(|l| {
                let x = PI * l as f64 / r.n as f64;
                let (w, dw) = (x.sin(), PI / r.n as f64 * x.cos());
                C64::new(w * y[l].re, dw * y[l].re + w * y[l].im)
            })
            .collect()
    }

    #[test]
    fn split_refill_is_the_one_fft_road_to_rounding_values_and_slopes() {
        let mut r = road(11);
        let sigma = r.sigma();
        let half = (r.n / 2) as i64;
        let blocks: Vec<Vec<C64>> = (1..=4).map(|m| one_fft_block(&r, m)).collect();
        // Every grid index of three halves (two seams), values and δ·slopes; the slope scale is
        // the line sum's largest σ_k = 2π·K_b/n times σ.
        let (mut worst, mut worst_slope) = (0.0f64, 0.0f64);
        for j in half..4 * half {
            r.advance((j - MARGIN) as f64 * r.dt);
            let m = j / half + 1;
            let (a, b) = (&blocks[(m - 2) as usize], &blocks[(m - 1) as usize]);
            let want = a[(j - (m - 2) * half) as usize] + b[(j - (m - 1) * half) as usize];
            let got = r.ring[j.rem_euclid(r.ring.len() as i64) as usize];
            worst = worst.max((got.re - want.re).abs());
            worst_slope = worst_slope.max((got.im - want.im).abs());
        }
        let slope_scale = 2.0 * PI * r.line_count() as f64 / r.n as f64 * sigma;
        assert!(worst < 1e-12 * sigma, "value {worst:e} vs sigma {sigma:e}");
        assert!(worst_slope < 1e-12 * slope_scale, "slope {worst_slope:e}");
        assert!(
            worst > 0.0,
            "a different FFT order should round differently somewhere"
        );
    }

    #[test]
    fn at_one_millisecond_a_step_does_at_most_one_unit_and_finishes_before_the_block_is_needed() {
        let mut r = road(5);
        let units = r.units();
        let mut t = 0.0;
        let (mut before, mut last) = (r.refill.done, r.last);
        let mut busy_steps = 0;
        while t < 2.5 * r.hop() {
            t += 1e-3;
            r.advance(t);
            if r.last != last {
                // The block was complete when it was needed: nothing was left for this step.
                assert_eq!(before, units, "t = {t}: {before} of {units} units done");
                assert_eq!(r.last, last + 1);
                (before, last) = (0, r.last);
            }
            assert!(
                r.refill.done - before <= 1,
                "t = {t}: {} units",
                r.refill.done - before
            );
            busy_steps += r.refill.done - before;
            before = r.refill.done;
        }
        assert!(busy_steps > 2 * units, "{busy_steps}");
    }

    #[test]
    fn a_seek_in_every_kind_of_refill_unit_continues_bit_for_bit() {
        let mut a = road(3);
        let hop = a.hop();
        let half = (a.n / 2) as i64;
        let units = a.units();
        let c = a.coeff_units();
        let rows = c + N2 * PER_SUB_FFT;
        // Units done of block 3's refill (in the hop after the first block was needed) where a
        // second road seeks: in the line draws; in a column's first pass, second pass and
        // stores; the same in a row; half done (in the columns) and three quarters (in the rows).
        let mut targets = vec![
            c / 2,
            c + 5 * PER_SUB_FFT + 1,
            c + 7 * PER_SUB_FFT + PASS_UNITS + 2,
            c + 9 * PER_SUB_FFT + 2 * PASS_UNITS + 3,
            units / 2,
            rows + 1,
            rows + 3 * PER_SUB_FFT + PASS_UNITS + 2,
            rows + 100 * PER_SUB_FFT + 2 * PASS_UNITS + 7,
            3 * units / 4,
        ];
        targets.sort_unstable();
        // The earliest time with u units due: d + 1 = ⌈u·half/units⌉ grid indices into the hop.
        let mut seeks: Vec<(f64, usize)> = targets
            .iter()
            .map(|&u| {
                let d = ((u * half as usize).div_ceil(units)) as i64 - 1;
                ((d + half - 1 - MARGIN) as f64 * a.dt + 0.3e-3, u)
            })
            .collect();
        seeks.reverse();
        let mut restored: Vec<StreamingRoad> = Vec::new();
        let mut step = 0;
        loop {
            let mut t = step as f64 * 1e-3;
            if let Some(&(t_seek, u)) = seeks.last() {
                if t >= t_seek {
                    t = t_seek;
                    seeks.pop();
                    a.advance(t);
                    let (done, m) = (a.refill.done, a.refill.m);
                    assert_eq!((done, m), (u, 3), "{done} of {units} units done");
                    let mut b = road(3);
                    b.seek(t);
                    assert_eq!((b.refill.done, b.refill.m, b.last), (done, m, a.last));
                    restored.push(b);
                    continue;
                }
            }
            if t >= 2.2 * hop {
                break;
            }
            a.advance(t);
            for b in &mut restored {
                b.advance(t);
                for axle in [0, 5] {
                    let (x, y) = (a.sample(axle, t), b.sample(axle, t));
                    assert_eq!(x.0.to_bits(), y.0.to_bits(), "t = {t}");
                    assert_eq!(x.1.to_bits(), y.1.to_bits(), "t = {t}");
                }
            }
            step += 1;
        }
        assert_eq!(restored.len(), targets.len());
        assert!(a.last >= 3, "the block was completed and read");
    }

    #[test]
    fn refill_unit_kinds_count_the_units_of_each_kind() {
        let r = road(2);
        let (_, _, units) = r.refill_progress();
        let mut counts = [0usize; 7];
        for u in 0..units {
            counts[r.refill_unit_kind(u).unwrap()] += 1;
        }
        // Independent of the dispatch: ⌈K_b/16⌉ line draws; per sub-FFT (256 columns, 256 rows)
        // 16 FFTs 4 per unit in each pass and 256 stores 8 per unit.
        let lines = r.line_count().div_ceil(16);
        assert_eq!(counts, [lines, 1024, 1024, 8192, 1024, 1024, 8192]);
        assert_eq!(r.refill_unit_kind(units), None);
        assert_eq!(r.refill_unit_kind(lines - 1), Some(0));
        assert_eq!(r.refill_unit_kind(lines), Some(1));
        assert_eq!(r.refill_unit_kind(lines + 4), Some(2));
        assert_eq!(r.refill_unit_kind(lines + 8), Some(3));
        assert_eq!(r.refill_unit_kind(lines + 40), Some(1));
        assert_eq!(r.refill_unit_kind(units - 1), Some(6));
        assert_eq!(r.refill_unit_kind(units - 40), Some(4));
    }

    #[test]
    fn cos_sin_turns_is_libm_to_a_few_ulp() {
        let mut rng = Xoshiro256StarStar::seed_from_u64(1);
        // Random turns, and the quadrant edges and the ends of [0, 1).
        let edges = [
            0.0,
            0.125,
            0.25,
            0.375,
            0.5,
            0.625,
            0.75,
            0.875,
            1.0 - f64::EPSILON / 2.0,
        ];
        let us = (0..100_000).map(|_| rng.next_f64()).chain(edges);
        let mut worst = 0.0f64;
        for u in us {
            let (c, s) = cos_sin_turns(u);
            let x = 2.0 * PI * u;
            worst = worst.max((c - x.cos()).abs()).max((s - x.sin()).abs());
        }
        // 2πu rounds to half an ulp of 2π (4.4e-16), libm's reduction is exact.
        assert!(worst < 1.5e-15, "{worst:e}");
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
/// Diagnostic, not a check (`cargo test --profile ci-test --lib unit_costs -- --ignored
/// --nocapture`): the time of each kind of refill unit with the caches flushed before it (16 MB
/// touched), a pessimistic stand-in for the steps in between.
#[cfg(test)]
mod unit_costs {
    use super::*;

    #[test]
    #[ignore]
    fn unit_costs_with_cold_caches() {
        let p = Params {
            v: 20.0,
            ..Params::default()
        };
        let mut r = StreamingRoad::new(&p, &RealizeOptions::default()).unwrap();
        let mut junk = vec![0u8; 16 << 20];
        let c = r.coeff_units();
        let names = [
            "16 line draws",
            "column first pass (gather, 4 16-point FFTs, twiddles)",
            "column second pass (4 16-point FFTs)",
            "column stores",
            "row first pass (gather, 4 16-point FFTs, twiddles)",
            "row second pass (4 16-point FFTs)",
            "row stores",
        ];
        let mut kinds: Vec<Vec<u128>> = vec![Vec::new(); names.len()];
        r.start_refill(r.last + 1);
        for u in 0..r.units() {
            for (i, b) in junk.iter_mut().enumerate().step_by(64) {
                *b = b.wrapping_add(i as u8);
            }
            let t0 = std::time::Instant::now();
            r.work_until(u + 1);
            let dt = t0.elapsed().as_nanos();
            // 0 for the line draws, then per sub-FFT 0, 1, 2 for its first pass, second pass
            // and stores, offset 1 for the columns and 4 for the rows.
            let pass = |part: usize| (part / PASS_UNITS).min(2);
            let kind = match u.checked_sub(c) {
                None => 0,
                Some(v) if v < N2 * PER_SUB_FFT => 1 + pass(v % PER_SUB_FFT),
                Some(v) => 4 + pass((v - N2 * PER_SUB_FFT) % PER_SUB_FFT),
            };
            kinds[kind].push(dt);
        }
        for (name, mut v) in names.iter().zip(kinds) {
            v.sort_unstable();
            let q = |f: f64| v[((v.len() - 1) as f64 * f) as usize];
            println!(
                "{name}: {} units, ns median {} P90 {} max {}",
                v.len(),
                q(0.5),
                q(0.9),
                q(1.0)
            );
        }
        std::hint::black_box(&junk);
    }
}
