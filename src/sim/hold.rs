//! The inputs as a caller sets them: road heights ζ_k and their first-order-hold slopes ζ̇_k,
//! held as ζ_k(t_n + τ) = ζ_k + ζ̇_k·τ over a step.
use super::SimError;
use crate::model::NZETA;

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Hold {
    pub zeta: [f64; NZETA],
    pub zeta_dot: [f64; NZETA],
}

impl Hold {
    /// The held polynomial at the end of a step of h: ζ + ζ̇·h ([`ends`]).
    #[inline]
    pub fn ends(&self, h: f64) -> Result<[f64; NZETA], SimError> {
        ends(&self.zeta, &self.zeta_dot, h)
    }

    /// True when some slope is not zero (a first-order hold is in force).
    #[inline]
    pub fn has_slopes(&self) -> bool {
        self.zeta_dot.iter().any(|&d| d != 0.0)
    }
}

/// The held polynomial at the end of a step of h: ζ + ζ̇·h. A huge slope times the step must
/// not run an input out of range: the error names the first input that would.
#[inline]
pub fn ends(zeta: &[f64; NZETA], zeta_dot: &[f64; NZETA], h: f64) -> Result<[f64; NZETA], SimError> {
    let ends: [f64; NZETA] = std::array::from_fn(|k| zeta[k] + zeta_dot[k] * h);
    if all_finite(&ends) {
        return Ok(ends);
    }
    Err(runs_out(&ends, zeta_dot, h))
}

#[cold]
#[inline(never)]
fn runs_out(ends: &[f64; NZETA], zeta_dot: &[f64; NZETA], h: f64) -> SimError {
    let k = ends.iter().position(|e| !e.is_finite()).unwrap_or(0);
    SimError::BadStep(format!(
        "input zeta_{} would reach {} at the end of the step (derivative {} m/s over h = {h} s)",
        k + 1,
        ends[k],
        zeta_dot[k]
    ))
}

/// Every value is finite (no branch per value): x·0 is ±0 for a finite x and NaN for ±∞ and
/// NaN, and a sum of ±0 is ±0 while a NaN stays NaN, so the sums are 0 exactly when all six
/// values are finite (the same answer as `is_finite` for each; the test below checks the
/// special values). Packed: two lanes of three products each.
#[inline]
pub fn all_finite(x: &[f64; NZETA]) -> bool {
    let lane = |j: usize| x[j] * 0.0 + x[j + 2] * 0.0 + x[j + 4] * 0.0;
    lane(0) + lane(1) == 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_finite_is_is_finite_for_every_value() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.5e-300,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for a in specials {
            for k in 0..NZETA {
                for b in specials {
                    let mut x = [a; NZETA];
                    x[k] = b;
                    let want = x.iter().all(|v| v.is_finite());
                    assert_eq!(all_finite(&x), want, "{x:?}");
                }
            }
        }
        // Finite values whose sum would overflow are still finite.
        assert!(all_finite(&[f64::MAX; NZETA]));
    }
}
