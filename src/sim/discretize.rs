//! Exact discretization of ẋ = A·x + B·ζ over one step h with a first-order hold on ζ.
//!
//! With ζ(t_n + τ) = ζ_n + ζ̇_n·τ on [0, h], the augmented state w = [x; ζ; ζ̇] obeys the
//! autonomous system ẇ = E·w with E = [[A, B, 0], [0, 0, I], [0, 0, 0]], so
//! w(t_n + h) = exp(E·h)·w(t_n) exactly. The first NX rows of exp(E·h) are the step matrix
//! G = [Φ | Γ0 | Γ1]:  x_{n+1} = Φ·x_n + Γ0·ζ_n + Γ1·ζ̇_n.
//! Without slopes (ζ̇ = 0) this is the zero-order hold; for piecewise-linear ζ it is exact.
//!
//! The 30×30 exponential is scaling and squaring with the degree-13 Padé approximant (Higham
//! 2005, the algorithm behind nalgebra's and scipy's `expm`), computed in a workspace that is
//! allocated once with the cache: a cache miss recomputes without touching the heap
//! (`tests/sim_alloc.rs`) and within a 64 KB thread stack (`tests/core/sim_exact.rs`; nalgebra's
//! `exp()` needs ~250 KB of stack for this size, too much for an importer's worker thread). The result is then
//! transformed to the modal coordinates of [`Basis`] when there is one, where Φ is block
//! diagonal.
#![allow(non_snake_case)]

use super::basis::Basis;
use crate::model::state_space::StateSpace;
use crate::model::{NX, NZETA};
use nalgebra::SMatrix;

/// Length of the augmented vector w = [x; ζ; ζ̇].
pub const NW: usize = NX + 2 * NZETA;

/// G = [Φ | Γ0 | Γ1], column-major: `g[j]` is column j, the coefficient of w_j.
/// In modal coordinates ([`Basis`]) Φ is block diagonal and only its 2×2 blocks are kept:
/// `g[0][i]`, `g[1][i]` are the coefficients of z_{2b}, z_{2b+1} in row i of block b = i/2;
/// `g[2..NX]` are unused.
pub type StepMatrix = [[f64; NX]; NW];

type Aug = SMatrix<f64, NW, NW>;

/// Matrices of the exponential's evaluation, on the heap.
pub struct Workspace {
    m: Box<[Aug]>,
}

const WORK_MATRICES: usize = 7;

impl Default for Workspace {
    fn default() -> Self {
        Workspace {
            m: vec![Aug::zeros(); WORK_MATRICES].into_boxed_slice(),
        }
    }
}

/// exp(E·h) truncated to its first NX rows, in x coordinates (`basis` None) or transformed to
/// the modal coordinates z = T⁻¹x. None when the result is not finite (h so large that the
/// exponential overflows).
pub fn step_matrix(ss: &StateSpace, basis: Option<&Basis>, h: f64, ws: &mut Workspace) -> Option<StepMatrix> {
    let e = &mut ws.m[0];
    e.fill(0.0);
    for j in 0..NX {
        for i in 0..NX {
            e[(i, j)] = ss.A[(i, j)] * h;
        }
    }
    for j in 0..NZETA {
        for i in 0..NX {
            e[(i, NX + j)] = ss.B[(i, j)] * h;
        }
        e[(NX + j, NX + NZETA + j)] = h;
    }
    let exp = expm(ws)?;
    let mut g = [[0.0; NX]; NW];
    match basis {
        None => {
            for (j, col) in g.iter_mut().enumerate() {
                for (i, gij) in col.iter_mut().enumerate() {
                    *gij = exp[(i, j)];
                }
            }
        }
        Some(b) => {
            let phi: SMatrix<f64, NX, NX> = exp.fixed_view::<NX, NX>(0, 0).into_owned();
            let gamma: SMatrix<f64, NX, { 2 * NZETA }> =
                exp.fixed_view::<NX, { 2 * NZETA }>(0, NX).into_owned();
            let phi_z = b.T_inv * phi * b.T;
            let gamma_z = b.T_inv * gamma;
            for i in 0..NX {
                let first = 2 * (i / 2);
                g[0][i] = phi_z[(i, first)];
                g[1][i] = phi_z[(i, first + 1)];
            }
            for j in 0..2 * NZETA {
                for i in 0..NX {
                    g[NX + j][i] = gamma_z[(i, j)];
                }
            }
        }
    }
    g.iter().flatten().all(|v| v.is_finite()).then_some(g)
}

/// Padé 13 coefficients b_0..b_13 (Higham 2005, table 10.4).
const PADE13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];
/// ‖A‖₁ up to which Padé 13 is accurate to double precision without scaling.
const THETA13: f64 = 5.371_920_351_148_152;

/// exp of `ws.m[0]` (overwritten) by scaling and squaring; a reference into the workspace.
/// None if the Padé denominator is singular or the result not finite.
pub fn expm(ws: &mut Workspace) -> Option<&Aug> {
    let [a, a2, a4, a6, u, v, t] = &mut ws.m[..] else {
        unreachable!("the workspace has {WORK_MATRICES} matrices")
    };
    let norm = a.column_iter().map(|c| c.abs().sum()).fold(0.0, f64::max);
    if !norm.is_finite() {
        return None;
    }
    let s = if norm > THETA13 {
        (norm / THETA13).log2().ceil().min(1000.0) as i32
    } else {
        0
    };
    *a *= 2.0_f64.powi(-s);
    a.mul_to(a, a2);
    a2.mul_to(a2, a4);
    a4.mul_to(a2, a6);
    let b = &PADE13;
    let comb = |out: &mut Aug, c6: f64, c4: f64, c2: f64, a6: &Aug, a4: &Aug, a2: &Aug| {
        for ((o, &x6), (&x4, &x2)) in out.iter_mut().zip(a6.iter()).zip(a4.iter().zip(a2.iter())) {
            *o = c6 * x6 + c4 * x4 + c2 * x2;
        }
    };
    // U = A·[A6·(b13·A6 + b11·A4 + b9·A2) + b7·A6 + b5·A4 + b3·A2 + b1·I]
    comb(t, b[13], b[11], b[9], a6, a4, a2);
    a6.mul_to(t, u);
    comb(t, b[7], b[5], b[3], a6, a4, a2);
    *u += &*t;
    for i in 0..NW {
        u[(i, i)] += b[1];
    }
    a.mul_to(u, t);
    // V = A6·(b12·A6 + b10·A4 + b8·A2) + b6·A6 + b4·A4 + b2·A2 + b0·I
    comb(u, b[12], b[10], b[8], a6, a4, a2);
    a6.mul_to(u, v);
    comb(u, b[6], b[4], b[2], a6, a4, a2);
    *v += &*u;
    for i in 0..NW {
        v[(i, i)] += b[0];
    }
    // (V − U)·X = V + U
    for (vv, (uu, tt)) in v.iter_mut().zip(u.iter_mut().zip(t.iter())) {
        let (p, q) = (*vv + *tt, *vv - *tt);
        *uu = p;
        *vv = q;
    }
    if !solve_in_place(v, u) {
        return None;
    }
    let (mut x, mut y) = (u, t);
    for _ in 0..s {
        x.mul_to(x, y);
        std::mem::swap(&mut x, &mut y);
    }
    x.iter().all(|v| v.is_finite()).then_some(&*x)
}

/// Solves Q·X = P in place (X into `p`) by Gaussian elimination with partial pivoting.
fn solve_in_place(q: &mut Aug, p: &mut Aug) -> bool {
    for k in 0..NW {
        let (piv, val) =
            (k..NW)
                .map(|i| (i, q[(i, k)].abs()))
                .fold((k, -1.0), |best, c| if c.1 > best.1 { c } else { best });
        if !(val > 0.0 && val.is_finite()) {
            return false;
        }
        if piv != k {
            q.swap_rows(k, piv);
            p.swap_rows(k, piv);
        }
        let d = q[(k, k)];
        for i in k + 1..NW {
            let f = q[(i, k)] / d;
            if f == 0.0 {
                continue;
            }
            for j in k + 1..NW {
                q[(i, j)] -= f * q[(k, j)];
            }
            for j in 0..NW {
                p[(i, j)] -= f * p[(k, j)];
            }
        }
    }
    for k in (0..NW).rev() {
        for j in 0..NW {
            let mut acc = p[(k, j)];
            for i in k + 1..NW {
                acc -= q[(k, i)] * p[(i, j)];
            }
            p[(k, j)] = acc / q[(k, k)];
        }
    }
    true
}

/// x ← Φ·x + Γ0·ζ + Γ1·ζ̇ (dense) or z ← Φ_z·z + Γ0_z·ζ + Γ1_z·ζ̇ (`modal`, block-diagonal Φ_z).
/// Column-wise accumulation: each column is NX contiguous values, so the inner loop is
/// fixed-length and vectorizes; the slope columns are skipped under ZOH (`foh` false).
#[inline]
pub fn advance(
    g: &StepMatrix,
    x: &mut [f64; NX],
    zeta: &[f64; NZETA],
    zeta_dot: &[f64; NZETA],
    foh: bool,
    modal: bool,
) {
    let mut acc = [0.0; NX];
    if modal {
        for b in 0..NX / 2 {
            let (z0, z1) = (x[2 * b], x[2 * b + 1]);
            for i in 2 * b..2 * b + 2 {
                acc[i] = g[0][i] * z0 + g[1][i] * z1;
            }
        }
    } else {
        for j in 0..NX {
            axpy(&mut acc, &g[j], x[j]);
        }
    }
    for j in 0..NZETA {
        axpy(&mut acc, &g[NX + j], zeta[j]);
    }
    if foh {
        for j in 0..NZETA {
            axpy(&mut acc, &g[NX + NZETA + j], zeta_dot[j]);
        }
    }
    *x = acc;
}

#[inline(always)]
fn axpy(acc: &mut [f64; NX], col: &[f64; NX], w: f64) {
    for i in 0..NX {
        acc[i] += col[i] * w;
    }
}

/// Number of step sizes whose discretization is kept (LRU), besides the pinned ones.
pub const CACHE_SLOTS: usize = 4;

#[derive(Clone)]
struct Slot {
    /// Bit pattern of h; 0 (h = +0.0, never a valid step) marks an empty slot.
    h_bits: u64,
    last_use: u64,
    g: StepMatrix,
}

const EMPTY: Slot = Slot {
    h_bits: 0,
    last_use: 0,
    g: [[0.0; NX]; NW],
};

/// Step matrices for the last few step sizes and for the sizes pinned before the run
/// ([`StepCache::pin`]), on the heap from construction: a variable step size costs one
/// exponential per new h and never allocates; a pinned size is never evicted.
pub struct StepCache {
    /// The pinned sizes first (`slots[..pinned]`), then the [`CACHE_SLOTS`] LRU slots.
    slots: Box<[Slot]>,
    pinned: usize,
    clock: u64,
    misses: u64,
    work: Workspace,
}

impl Default for StepCache {
    fn default() -> Self {
        StepCache {
            slots: vec![EMPTY; CACHE_SLOTS].into_boxed_slice(),
            pinned: 0,
            clock: 0,
            misses: 0,
            work: Workspace::default(),
        }
    }
}

impl StepCache {
    /// The step matrix for h (> 0, finite: the caller validates), computed on a miss into the
    /// least recently used unpinned slot. None if exp(E·h) is not finite.
    pub fn get(&mut self, ss: &StateSpace, basis: Option<&Basis>, h: f64) -> Option<&StepMatrix> {
        self.clock += 1;
        let bits = h.to_bits();
        let idx = match self.slots.iter().position(|s| s.h_bits == bits) {
            Some(i) => i,
            None => {
                let g = step_matrix(ss, basis, h, &mut self.work)?;
                self.misses += 1;
                let i = (self.pinned..self.slots.len())
                    .min_by_key(|&i| self.slots[i].last_use)
                    .unwrap_or(self.pinned);
                self.slots[i].h_bits = bits;
                self.slots[i].g = g;
                i
            }
        };
        let slot = &mut self.slots[idx];
        slot.last_use = self.clock;
        Some(&slot.g)
    }

    /// Computes the step matrices of `sizes` (> 0, finite, distinct) now and keeps them for
    /// good: `get` of one of them never computes, and no later size evicts them. Replaces the
    /// sizes pinned before and empties the LRU slots. Allocates (once per call): for the
    /// preparation of a run, never in a step. None (nothing pinned) if an exponential is not
    /// finite.
    pub fn pin(&mut self, ss: &StateSpace, basis: Option<&Basis>, sizes: &[f64]) -> Option<()> {
        let mut slots = vec![EMPTY; sizes.len() + CACHE_SLOTS].into_boxed_slice();
        for (slot, &h) in slots.iter_mut().zip(sizes) {
            slot.g = step_matrix(ss, basis, h, &mut self.work)?;
            slot.h_bits = h.to_bits();
            self.misses += 1;
        }
        self.slots = slots;
        self.pinned = sizes.len();
        Some(())
    }

    /// Whether the step matrix of h is cached (a `get` of h computes nothing).
    pub fn contains(&self, h: f64) -> bool {
        let bits = h.to_bits();
        self.slots.iter().any(|s| s.h_bits == bits)
    }

    /// How many exponentials have been computed (cache misses and pinned sizes) so far.
    pub fn misses(&self) -> u64 {
        self.misses
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Model, Params};
    use nalgebra::{SMatrix, SVector};

    type MatX = SMatrix<f64, NX, NX>;
    type MatXZ = SMatrix<f64, NX, NZETA>;

    fn blocks(g: &StepMatrix) -> (MatX, MatXZ, MatXZ) {
        let phi = MatX::from_fn(|i, j| g[j][i]);
        let g0 = MatXZ::from_fn(|i, j| g[NX + j][i]);
        let g1 = MatXZ::from_fn(|i, j| g[NX + NZETA + j][i]);
        (phi, g0, g1)
    }

    /// Γ0 = A⁻¹(Φ − I)B and Γ1 = A⁻¹(Γ0 − h·B) follow from integrating e^{A(h−s)}·B·(1, s) by
    /// parts; A is invertible (K positive definite). Independent of the augmented exponential.
    #[test]
    fn gammas_satisfy_the_integral_identities() {
        let model = Model::new(&Params::default()).unwrap();
        let ss = &model.ss;
        let lu = ss.A.lu();
        for h in [1e-4, 1e-3, 3.7e-3, 0.05, 0.5] {
            let (phi, g0, g1) = blocks(&step_matrix(ss, None, h, &mut Workspace::default()).unwrap());
            let g0_ref = lu.solve(&((phi - MatX::identity()) * ss.B)).unwrap();
            let g1_ref = lu.solve(&(g0 - ss.B * h)).unwrap();
            let e0 = (g0 - g0_ref).norm() / g0_ref.norm();
            let e1 = (g1 - g1_ref).norm() / g1_ref.norm();
            eprintln!("h = {h}: rel. errors Γ0 {e0:e}, Γ1 {e1:e}");
            assert!(
                e0 < 1e-11 && e1 < 1e-9,
                "h = {h}: rel. errors Γ0 {e0:e}, Γ1 {e1:e}"
            );
        }
    }

    /// Φ(h1)·Φ(h2) = Φ(h1 + h2): the semigroup property of the exact flow.
    #[test]
    fn phi_is_a_semigroup() {
        let model = Model::new(&Params::default()).unwrap();
        let (p1, _, _) = blocks(&step_matrix(&model.ss, None, 1e-3, &mut Workspace::default()).unwrap());
        let (p3, _, _) = blocks(&step_matrix(&model.ss, None, 3e-3, &mut Workspace::default()).unwrap());
        let err = (p1 * p1 * p1 - p3).norm() / p3.norm();
        eprintln!("semigroup {err:e}");
        assert!(err < 1e-13, "{err:e}");
    }

    #[test]
    fn advance_matches_dense_product() {
        let model = Model::new(&Params::default()).unwrap();
        let g = step_matrix(&model.ss, None, 2e-3, &mut Workspace::default()).unwrap();
        let (phi, g0, g1) = blocks(&g);
        let x0: [f64; NX] = std::array::from_fn(|i| (i as f64 * 0.37).sin());
        let z0: [f64; NZETA] = std::array::from_fn(|i| 0.01 * (i as f64 + 1.0));
        let zd: [f64; NZETA] = std::array::from_fn(|i| 0.1 * (i as f64 - 2.5));
        let want = phi * SVector::from(x0) + g0 * SVector::from(z0) + g1 * SVector::from(zd);
        let mut x = x0;
        advance(&g, &mut x, &z0, &zd, true, false);
        let err = (SVector::from(x) - want).norm() / want.norm();
        assert!(err < 1e-14, "{err:e}");
        // The modal kernel: z = T⁻¹x, step, back.
        let basis = Basis::new(&model.ss.A).unwrap();
        let gz = step_matrix(&model.ss, Some(&basis), 2e-3, &mut Workspace::default()).unwrap();
        let mut z: [f64; NX] = (basis.T_inv * SVector::from(x0)).into();
        advance(&gz, &mut z, &zd.map(|_| 0.0), &zd, false, true);
        let mut x_zoh = x0;
        advance(&g, &mut x_zoh, &zd.map(|_| 0.0), &zd, false, false);
        let err = (basis.T * SVector::from(z) - SVector::from(x_zoh)).norm() / SVector::from(x_zoh).norm();
        assert!(err < 1e-13, "modal vs dense, free response: {err:e}");
        let mut z: [f64; NX] = (basis.T_inv * SVector::from(x0)).into();
        advance(&gz, &mut z, &z0, &zd, true, true);
        let err = (basis.T * SVector::from(z) - want).norm() / want.norm();
        assert!(err < 1e-13, "modal vs dense, FOH: {err:e}");
    }

    /// Against nalgebra's independent implementation (with its lower-degree shortcuts and
    /// backward-error correction), over norms from tiny to heavy scaling.
    #[test]
    fn expm_matches_nalgebra() {
        let mut ws = Workspace::default();
        let model = Model::new(&Params::default()).unwrap();
        for h in [1e-9, 1e-5, 1e-3, 0.02, 0.3, 7.0] {
            let mut e = Aug::zeros();
            e.fixed_view_mut::<NX, NX>(0, 0).copy_from(&(model.ss.A * h));
            e.fixed_view_mut::<NX, NZETA>(0, NX).copy_from(&(model.ss.B * h));
            for j in 0..NZETA {
                e[(NX + j, NX + NZETA + j)] = h;
            }
            // A general matrix too: no structure, both signs.
            let r = Aug::from_fn(|i, j| ((i * 31 + j * 17) % 13) as f64 / 13.0 - 0.45) * h.sqrt();
            for m in [e, r] {
                ws.m[0] = m;
                let mine = *expm(&mut ws).unwrap();
                let theirs = m.exp();
                let err = (mine - theirs).norm() / theirs.norm();
                // Two correct implementations differ by the conditioning of exp: ~1e-13 once
                // the stiff vehicle matrix needs squarings (‖A‖·h > 5), ~1e-16 below.
                assert!(err < 1e-12, "h = {h}: {err:e}");
            }
        }
    }

    #[test]
    fn cache_evicts_least_recently_used() {
        let model = Model::new(&Params::default()).unwrap();
        let mut c = StepCache::default();
        for h in [1e-3, 2e-3, 3e-3, 4e-3, 1e-3, 5e-3] {
            c.get(&model.ss, None, h).unwrap();
        }
        assert_eq!(c.misses(), 5); // 1e-3 was a hit; 5e-3 evicted 2e-3
        c.get(&model.ss, None, 1e-3).unwrap();
        c.get(&model.ss, None, 4e-3).unwrap();
        assert_eq!(c.misses(), 5);
        c.get(&model.ss, None, 2e-3).unwrap();
        assert_eq!(c.misses(), 6);
    }

    /// Pinned sizes are never evicted, whatever the LRU slots see; their matrices are those
    /// of an unpinned `get`, bit for bit.
    #[test]
    fn pinned_sizes_stay() {
        let model = Model::new(&Params::default()).unwrap();
        let mut c = StepCache::default();
        let pinned = [1e-3, 5e-4, 2.5e-4];
        c.pin(&model.ss, None, &pinned).unwrap();
        assert_eq!(c.misses(), 3);
        for i in 0..20 {
            c.get(&model.ss, None, 1e-2 + i as f64 * 1e-3).unwrap();
        }
        assert_eq!(c.misses(), 23);
        let mut fresh = StepCache::default();
        for h in pinned {
            assert!(c.contains(h));
            let g = *c.get(&model.ss, None, h).unwrap();
            let want = *fresh.get(&model.ss, None, h).unwrap();
            assert!(g
                .iter()
                .flatten()
                .zip(want.iter().flatten())
                .all(|(a, b)| a.to_bits() == b.to_bits()));
        }
        assert_eq!(c.misses(), 23, "the pinned sizes were hits");
        // The LRU slots still work beside them: 4 sizes kept, the fifth evicts the oldest.
        for h in [2e-3, 3e-3, 4e-3, 6e-3, 2e-3] {
            c.get(&model.ss, None, h).unwrap();
        }
        assert_eq!(c.misses(), 27);
    }
}
