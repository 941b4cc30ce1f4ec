//! The one closeness check of the test suites, in its two forms: relative to the expected
//! value ([`assert_close`]) and absolute ([`assert_close_abs`]). `what` names the quantity in the
//! message; `format_args!` gives a lazy one (formatted only on failure).
#![allow(dead_code)]

use std::fmt::Display;

/// Asserts |got − want| ≤ rel · scale, with the scale max(|want|, floor).
///
/// - The comparison is relative to the expected value: `rel` is the accepted relative error.
/// - `floor` is the magnitude below which the quantity counts as zero for this comparison (the
///   size of the terms whose rounding makes a small result, e.g. σ for a mean, the largest
///   input for a sum). Near zero the check is then absolute, rel · floor, instead of demanding
///   a relative accuracy that no finite arithmetic gives. `floor = 0.0`: purely relative.
/// - NaN in either value fails.
#[track_caller]
pub fn assert_close(what: impl Display, got: f64, want: f64, rel: f64, floor: f64) {
    let scale = want.abs().max(floor);
    let err = (got - want).abs();
    assert!(
        err <= rel * scale,
        "{what}: {got} against {want}: |difference| {err:e} > {rel:e} × {scale:e} ({:e} relative)",
        err / scale
    );
}

/// Asserts |got − want| ≤ tol: the absolute form, for a tolerance that is not a fraction of
/// the expected value (a grid spacing, half a quantization step, a multiple of a standard
/// error, a bound on a ratio's deviation from 1 when `got` is the ratio). NaN in either value
/// fails.
#[track_caller]
pub fn assert_close_abs(what: impl Display, got: f64, want: f64, tol: f64) {
    let err = (got - want).abs();
    assert!(
        err <= tol,
        "{what}: {got} against {want}: |difference| {err:e} > {tol:e}"
    );
}

#[test]
fn assert_close_accepts_within_and_rejects_outside_or_nan() {
    assert_close("relative", 1.0 + 0.9e-9, 1.0, 1e-9, 0.0);
    assert_close("near zero, absolute", 1e-17, 0.0, 1e-12, 1e3);
    let fails = |got: f64, want: f64, rel: f64, floor: f64| {
        std::panic::catch_unwind(|| assert_close("x", got, want, rel, floor)).is_err()
    };
    assert!(fails(1.0 + 2e-9, 1.0, 1e-9, 0.0));
    assert!(fails(1e-6, 0.0, 1e-9, 0.0));
    assert!(fails(f64::NAN, 1.0, 1e-9, 0.0));
    assert!(fails(1.0, f64::NAN, 1e-9, 0.0));
}

#[test]
fn assert_close_abs_accepts_within_and_rejects_outside_or_nan() {
    assert_close_abs("absolute", 1e3 + 0.5, 1e3, 0.5);
    assert_close_abs(format_args!("lazy {}", 1), -1e-13, 0.0, 1e-12);
    let fails = |got: f64, want: f64, tol: f64| {
        std::panic::catch_unwind(|| assert_close_abs("x", got, want, tol)).is_err()
    };
    // Absolute: a large expected value does not widen the tolerance.
    assert!(fails(1e9 + 1.0, 1e9, 0.5));
    assert!(fails(-2e-12, 0.0, 1e-12));
    assert!(fails(f64::NAN, 1.0, 1.0));
    assert!(fails(1.0, f64::NAN, 1.0));
    assert!(fails(f64::INFINITY, f64::INFINITY, 1.0));
}
