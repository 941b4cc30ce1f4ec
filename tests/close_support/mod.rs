//! The one closeness check of the test suites.
#![allow(dead_code)]

/// Asserts |got − want| ≤ rel · scale, with the scale max(|want|, floor).
///
/// - The comparison is relative to the expected value: `rel` is the accepted relative error.
/// - `floor` is the magnitude below which the quantity counts as zero for this comparison (the
///   size of the terms whose rounding makes a small result, e.g. σ for a mean, the largest
///   input for a sum). Near zero the check is then absolute, rel · floor, instead of demanding
///   a relative accuracy that no finite arithmetic gives. `floor = 0.0`: purely relative.
/// - NaN in either value fails.
#[track_caller]
pub fn assert_close(what: &str, got: f64, want: f64, rel: f64, floor: f64) {
    let scale = want.abs().max(floor);
    let err = (got - want).abs();
    assert!(
        err <= rel * scale,
        "{what}: {got} against {want}: |difference| {err:e} > {rel:e} × {scale:e} ({:e} relative)",
        err / scale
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
