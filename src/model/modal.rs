//! Modal (pole–residue) form of the state-space system, computed once per parameter set.
//!
//! A = V·Λ·V⁻¹ gives (sI − A)⁻¹ = Σ_j v_j·w_j / (s − λ_j), with w_j the rows of V⁻¹. An output
//! y = c·x + d·ζ + d_v·ζ̇ then has H_{y,k}(s) = Σ_j R_jk / (s − λ_j) + d_k + s·d_v,k with
//! residues R_jk = (c·v_j)·(w_j·B)_k: O(n) work per frequency instead of an O(n³) solve.
//!
//! Eigenvalues come from nalgebra's real Schur form ([`schur_poles`], the one place they are
//! computed); eigenvectors by shifted inverse iteration.
//! The decomposition is accepted only if it reproduces the resolvent at test frequencies to
//! 1e-9 relative; otherwise (defective or near-defective A) [`Transfer`] falls back to a dense
//! solve per frequency, slower but exact.

use super::state_space::{MatA, MatB, StateOutput, NX};
use super::NZETA;
use crate::C64;
use nalgebra::{DMatrix, DVector};

/// Poles λ_j and the input-side projections w_j·B.
#[derive(Debug, Clone)]
pub struct Modal {
    pub poles: Vec<C64>,
    kinds: Vec<PoleKind>,
    v: DMatrix<C64>,
    w_b: DMatrix<C64>,
}

/// How a pole enters the real-arithmetic sum of [`Transfer`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PoleKind {
    Real,
    /// Im λ > 0; its conjugate partner is the matching `Lower`.
    Upper,
    Lower,
}

/// Classifies the poles of a real matrix into real ones and conjugate pairs. None if they do
/// not pair up (then the caller uses the dense path).
fn pair_up(poles: &[C64]) -> Option<Vec<PoleKind>> {
    let tol = |l: &C64| 1e-10 * l.norm().max(1.0);
    let kinds: Vec<PoleKind> = poles
        .iter()
        .map(|l| {
            if l.im.abs() <= tol(l) {
                PoleKind::Real
            } else if l.im > 0.0 {
                PoleKind::Upper
            } else {
                PoleKind::Lower
            }
        })
        .collect();
    let mut unmatched: Vec<C64> = poles
        .iter()
        .zip(&kinds)
        .filter(|(_, k)| **k == PoleKind::Lower)
        .map(|(l, _)| *l)
        .collect();
    for (l, k) in poles.iter().zip(&kinds) {
        if *k == PoleKind::Upper {
            let i = unmatched
                .iter()
                .position(|m| (m.conj() - l).norm() <= 1e-8 * l.norm())?;
            unmatched.swap_remove(i);
        }
    }
    unmatched.is_empty().then_some(kinds)
}

/// The eigenvalues of A (the poles of the model) from nalgebra's real Schur form, in Schur
/// order; None when the QR iteration does not converge within [`super::MAX_EIGEN_ITERATIONS`]
/// (nalgebra's default would iterate forever).
pub fn schur_poles(a: &MatA) -> Option<Vec<C64>> {
    let schur = nalgebra::Schur::try_new(*a, f64::EPSILON, super::MAX_EIGEN_ITERATIONS)?;
    let poles: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
    debug_assert_eq!(poles.len(), NX);
    Some(poles)
}

/// Relative accuracy the modal form must reach against the dense resolvent to be used.
const ACCEPT_REL_ERR: f64 = 1e-9;
const MAX_INVERSE_ITERATIONS: usize = 30;

fn complexify(a: &MatA) -> DMatrix<C64> {
    DMatrix::from_fn(NX, NX, |i, j| C64::from(a[(i, j)]))
}

impl Modal {
    /// None when A is (numerically) defective or its eigenvalues do not converge; the caller
    /// then uses the dense path.
    pub fn new(a: &MatA, b: &MatB) -> Option<Modal> {
        Self::from_poles(a, b, &schur_poles(a)?)
    }

    /// As [`Modal::new`], from A's eigenvalues computed elsewhere (`PreparedModel`, one layer up).
    pub fn from_poles(a: &MatA, b: &MatB, poles: &[C64]) -> Option<Modal> {
        let poles: Vec<C64> = poles.to_vec();
        let ac = complexify(a);
        let scale = a.norm().max(1.0);
        let mut v = DMatrix::<C64>::zeros(NX, NX);
        for (j, &lambda) in poles.iter().enumerate() {
            // Shift slightly off λ so the LU stays regular; two solves converge to the vector.
            let shift = lambda + C64::new(1e-11, 1e-11) * scale;
            let mut shifted = ac.clone();
            for i in 0..NX {
                shifted[(i, i)] -= shift;
            }
            let lu = shifted.lu();
            // A start vector with no structure, so no mode is (nearly) orthogonal to it; iterate
            // until the residual ‖A·x − λ·x‖ is at rounding level.
            let mut x = DVector::from_fn(NX, |i, _| {
                C64::new(
                    (0.7 + i as f64 * 0.618).fract() - 0.5,
                    (0.3 + i as f64 * 0.414).fract() - 0.5,
                )
            });
            let mut converged = false;
            for _ in 0..MAX_INVERSE_ITERATIONS {
                x = lu.solve(&x)?;
                let n = x.norm();
                if !n.is_finite() || n == 0.0 {
                    return None;
                }
                x /= C64::from(n);
                if (&ac * &x - &x * lambda).norm() <= 1e-12 * scale {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return None;
            }
            v.set_column(j, &x);
        }
        let w = v.clone().lu().try_inverse()?;
        // Schur's eigenvalues carry ~1e-8 relative error; W·A·V is diagonal to the accuracy of
        // the eigenvectors, so its diagonal is the refined spectrum.
        let wav = &w * &ac * &v;
        let poles: Vec<C64> = (0..NX).map(|j| wav[(j, j)]).collect();
        let bc = DMatrix::from_fn(NX, NZETA, |i, j| C64::from(b[(i, j)]));
        let kinds = pair_up(&poles)?;
        let modal = Modal {
            poles,
            kinds,
            v,
            w_b: w * bc.clone(),
        };
        modal.check(&ac, &bc).then_some(modal)
    }

    /// Compare Σ_j v_j w_j B/(s−λ_j) with (sI − A)⁻¹B at s = 0 and at each pole's frequency.
    fn check(&self, ac: &DMatrix<C64>, bc: &DMatrix<C64>) -> bool {
        let mut freqs: Vec<f64> = self.poles.iter().map(|l| l.im.abs()).collect();
        freqs.push(0.0);
        freqs.iter().all(|&omega| {
            let s = C64::new(0.0, omega);
            let mut m = -ac.clone();
            for i in 0..NX {
                m[(i, i)] += s;
            }
            let Some(exact) = m.lu().solve(bc) else {
                return false;
            };
            let mut approx = DMatrix::<C64>::zeros(NX, NZETA);
            for j in 0..NX {
                let g = (s - self.poles[j]).inv();
                approx += self.v.column(j) * (self.w_b.row(j) * g);
            }
            (approx - &exact).norm() <= ACCEPT_REL_ERR * exact.norm()
        })
    }
}

/// One conjugate pole pair (λ, λ̄) with residues (R, R̄) of a real system, summed into
/// R/(s−λ) + R̄/(s−λ̄) = (β + s·α)/(s² − 2·Re λ·s + |λ|²), α = 2·Re R, β = −2·Re(R·λ̄):
/// one real denominator per pair instead of two complex reciprocals.
#[derive(Debug, Clone, Copy)]
pub struct PolePair {
    mod2: f64,
    two_re: f64,
    alpha: [f64; NZETA],
    beta: [f64; NZETA],
}

/// A real pole with its (real) residues.
#[derive(Debug, Clone, Copy)]
pub struct RealPole {
    lambda: f64,
    r: [f64; NZETA],
}

/// The per-input transmittances H_{y,k}(iω), k = 1..6, of one output.
#[derive(Debug, Clone)]
pub enum Transfer {
    PoleResidue {
        pairs: Vec<PolePair>,
        reals: Vec<RealPole>,
        d: [f64; NZETA],
        d_v: [f64; NZETA],
    },
    /// Fallback: (iωI − A)⁻¹B by dense LU at every frequency.
    Dense {
        a: DMatrix<C64>,
        b: DMatrix<C64>,
        out: StateOutput,
    },
}

impl Transfer {
    pub fn new(modal: Option<&Modal>, a: &MatA, b: &MatB, out: &StateOutput) -> Transfer {
        match modal {
            Some(m) => {
                let (mut pairs, mut reals) = (Vec::new(), Vec::new());
                for (j, &lambda) in m.poles.iter().enumerate() {
                    let cv: C64 = (0..NX).map(|i| m.v[(i, j)] * out.c[i]).sum();
                    let r: [C64; NZETA] = std::array::from_fn(|k| cv * m.w_b[(j, k)]);
                    match m.kinds[j] {
                        PoleKind::Real => reals.push(RealPole {
                            lambda: lambda.re,
                            r: r.map(|x| x.re),
                        }),
                        PoleKind::Upper => pairs.push(PolePair {
                            mod2: lambda.norm_sqr(),
                            two_re: 2.0 * lambda.re,
                            alpha: r.map(|x| 2.0 * x.re),
                            beta: r.map(|x| -2.0 * (x * lambda.conj()).re),
                        }),
                        PoleKind::Lower => {} // carried by its Upper partner
                    }
                }
                Transfer::PoleResidue {
                    pairs,
                    reals,
                    d: out.d.into(),
                    d_v: out.d_v.into(),
                }
            }
            None => Transfer::Dense {
                a: complexify(a),
                b: DMatrix::from_fn(NX, NZETA, |i, j| C64::from(b[(i, j)])),
                out: *out,
            },
        }
    }

    pub fn is_modal(&self) -> bool {
        matches!(self, Transfer::PoleResidue { .. })
    }

    /// H_{y,k}(iω) for k = 1..6.
    pub fn eval(&self, omega: f64) -> [C64; NZETA] {
        let s = C64::new(0.0, omega);
        match self {
            Transfer::PoleResidue { pairs, reals, d, d_v } => {
                let mut re = *d;
                let mut im: [f64; NZETA] = std::array::from_fn(|k| omega * d_v[k]);
                for p in pairs {
                    // 1/D with D = (|λ|² − ω²) − i·2·Re λ·ω.
                    let (da, db) = (p.mod2 - omega * omega, -p.two_re * omega);
                    let inv = 1.0 / (da * da + db * db);
                    let (ia, ib) = (da * inv, -db * inv);
                    for k in 0..NZETA {
                        // (β + iωα)·(ia + i·ib)
                        let (nr, ni) = (p.beta[k], omega * p.alpha[k]);
                        re[k] += nr * ia - ni * ib;
                        im[k] += nr * ib + ni * ia;
                    }
                }
                for p in reals {
                    let g = (s - p.lambda).inv();
                    for k in 0..NZETA {
                        re[k] += p.r[k] * g.re;
                        im[k] += p.r[k] * g.im;
                    }
                }
                std::array::from_fn(|k| C64::new(re[k], im[k]))
            }
            Transfer::Dense { a, b, out } => {
                let mut m = -a.clone();
                for i in 0..NX {
                    m[(i, i)] += s;
                }
                // A is Hurwitz for positive damping, and even undamped it is singular only at
                // an eigenfrequency; return NaN there rather than panic.
                let Some(x) = m.lu().solve(b) else {
                    return [C64::new(f64::NAN, f64::NAN); NZETA];
                };
                std::array::from_fn(|k| {
                    let cx: C64 = (0..NX).map(|i| x[(i, k)] * out.c[i]).sum();
                    cx + out.d[k] + s * out.d_v[k]
                })
            }
        }
    }
}
