//! The stability rule (`kingpin::model::stability`): every pole of A has Re < 0, to a documented
//! tolerance. The undamped vehicle fails it with the paper's eq. (74) frequencies, lightly
//! damped real sets pass, and the poles it reads are those of the quadratic eigenproblem
//! (λ²M + λC + K) v = 0, an independent statement of the model.
use crate::close_support::{assert_close, assert_close_abs};
use kingpin::model::stability::{self, MIN_DAMPING_RATIO};
use kingpin::model::{Matrices, Model, ModelError, Params};
use kingpin::prepared::PreparedModel;
use kingpin::C64;
use nalgebra::DMatrix;

const SUSPENSION: [&str; 6] = ["c_1", "c_2", "c_3", "c_4", "c_5", "c_6"];
const TIRES: [&str; 6] = ["c_11", "c_12", "c_13", "c_14", "c_15", "c_16"];

fn with(base: Params, names: &[&str], value: f64) -> Params {
    let mut p = base;
    for n in names {
        p.set(n, value).unwrap();
    }
    p
}

fn undamped() -> Params {
    with(with(Params::default(), &SUSPENSION, 0.0), &TIRES, 0.0)
}

fn poles(p: &Params) -> Vec<C64> {
    PreparedModel::new(p).unwrap().poles.unwrap()
}

/// max Re λ and the smallest damping ratio −Re λ/|λ|.
fn extremes(p: &Params) -> (f64, f64) {
    let l = poles(p);
    let max_re = l.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max);
    let min_zeta = l.iter().map(|l| -l.re / l.norm()).fold(f64::INFINITY, f64::min);
    (max_re, min_zeta)
}

fn check(p: &Params) -> Result<(), String> {
    let base = Params::default();
    PreparedModel::new(p)
        .unwrap()
        .check_stable(Some((&base, "the corrected preset")))
        .map_err(|e| e.to_string())
}

/// The smallest singular value of λ²M + λC + K relative to its norm: ~1e-16 at an eigenvalue.
fn quadratic_residual(m: &Matrices, l: C64) -> f64 {
    let c = |a: &nalgebra::SMatrix<f64, 9, 9>| DMatrix::from_fn(9, 9, |i, j| C64::from(a[(i, j)]));
    let q = c(&m.M) * (l * l) + c(&m.C) * l + c(&m.K);
    let sv = q.clone().singular_values();
    sv.min() / sv.max()
}

#[test]
fn the_poles_are_those_of_the_quadratic_eigenproblem() {
    for p in [
        Params::default(),
        with(Params::default(), &TIRES, 0.0),
        undamped(),
    ] {
        let model = Model::new(&p).unwrap();
        let l = poles(&p);
        assert_eq!(l.len(), 18);
        for l in l {
            let r = quadratic_residual(&model.mats, l);
            assert!(r < 1e-12, "λ = {l}: residual {r:e}");
        }
    }
}

#[test]
fn real_vehicles_pass_with_their_measured_damping() {
    // (set, max Re λ [1/s] at most, smallest damping ratio at least), as measured
    // (printed in the test output); each far from the threshold of 1e-9.
    let light = |c| with(with(Params::default(), &SUSPENSION, c), &TIRES, c);
    let cases = [
        ("corrected", Params::default(), -3.0, 0.3),
        ("paper as printed", Params::paper_as_printed(), -0.5, 0.1),
        (
            "tire dampers c_11..c_16 = 0",
            with(Params::default(), &TIRES, 0.0),
            -3.0,
            0.3,
        ),
        (
            "suspension dampers c_1..c_6 = 0",
            with(Params::default(), &SUSPENSION, 0.0),
            -2e-3,
            2e-4,
        ),
        ("every c_i = 1 N.s/m", light(1.0), -7e-5, 7e-6),
        ("every c_i = 1e-3 N.s/m", light(1e-3), -7e-8, 7e-9),
    ];
    for (name, p, re, zeta) in cases {
        let (max_re, min_zeta) = extremes(&p);
        println!("{name:>32}: max Re = {max_re:+.4e} 1/s, smallest damping ratio {min_zeta:.3e}");
        assert!(max_re <= re && min_zeta >= zeta, "{name}");
        check(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn the_undamped_vehicle_fails_with_the_frequencies_of_eq_74() {
    let p = undamped();
    let (max_re, _) = extremes(&p);
    println!("undamped: max Re = {max_re:+.4e} 1/s");
    // Rounding of either sign, far below the tolerance.
    assert_close_abs("max Re of the undamped poles", max_re, 0.0, 1e-11);
    let e = check(&p).unwrap_err();
    assert_eq!(
        e,
        "the model is unstable (poles with Re >= 0: the 1.28, 1.62, 1.95, 11.01, 11.02, 11.04, \
         11.04, 11.05, 12.29 Hz modes are undamped, damping ratio < 1e-9); changed from the \
         corrected preset: c_1, c_2, c_3, c_4, c_5, c_6, c_11, c_12, c_13, c_14, c_15, c_16"
    );
    // The modes' frequencies are eqs. (71)-(73) of M and K (the symmetric solver), not only
    // to the printed digits.
    let model = PreparedModel::new(&p).unwrap();
    let Err(ModelError::Unstable(u)) = model.check_stable(None) else {
        panic!("accepted")
    };
    let f = model.model.natural_frequencies();
    assert_eq!(u.modes.len(), 9);
    for (m, f) in u.modes.iter().zip(f) {
        assert!(!m.growing, "{} Hz grows", m.f_hz);
        assert_close("mode frequency", m.f_hz, f, 1e-9, 0.0);
    }
    // Without a base, no list of changes.
    assert!(!model
        .check_stable(None)
        .unwrap_err()
        .to_string()
        .contains("changed"));
}

#[test]
fn one_damper_leaves_the_decoupled_modes_undamped() {
    // Only c_1: the semitrailer axles' antiphase hop moves no tractor damper.
    let p = with(undamped(), &["c_1"], 23225.0);
    let e = check(&p).unwrap_err();
    assert!(e.contains("11.04") && e.contains("undamped"), "{e}");
    assert!(
        e.ends_with(
            "changed from the corrected preset: c_2, c_3, c_4, c_5, c_6, c_11, c_12, c_13, c_14, c_15, c_16"
        ),
        "{e}"
    );
}

#[test]
fn the_threshold_is_a_damping_ratio_of_1e_9() {
    // At small c the damping ratio is proportional to c: every c_i = 1e-3 N.s/m gives
    // ζ_min = 7.5e-9 (passes), 1e-4 gives 7.5e-10 and 1e-6 gives 7.5e-12 (numerically undamped).
    let light = |c| with(with(Params::default(), &SUSPENSION, c), &TIRES, c);
    let z3 = extremes(&light(1e-3)).1;
    let z4 = extremes(&light(1e-4)).1;
    assert_close_abs(format_args!("{z3:e} {z4:e}"), z4 / z3, 0.1, 1e-3);
    assert!(z3 > MIN_DAMPING_RATIO && z4 < MIN_DAMPING_RATIO);
    assert!(check(&light(1e-3)).is_ok());
    for c in [1e-4, 1e-6, 1e-9] {
        let e = check(&light(c)).unwrap_err();
        assert!(e.contains("undamped"), "{c}: {e}");
    }
}

#[test]
fn the_rule_on_given_poles() {
    let z = |re, im| C64::new(re, im);
    let pair = |re, im| [z(re, im), z(re, -im)];
    // ζ = 1.25e-9 at |λ| = 8 rad/s: damped where ε‖A‖ is small, rounding where ‖A‖ = 1e9.
    assert!(stability::check(&pair(-1e-8, 8.0), 1e4).is_ok());
    assert!(stability::check(&pair(-1e-8, 8.0), 1e9).is_err());
    assert!(stability::check(&pair(-0.7e-8, 8.0), 1e4).is_err());
    // Growing, zero and NaN poles fail; a conjugate pair is one mode; real poles count.
    let e = stability::check(&pair(0.5, 8.0), 1e4).unwrap_err();
    assert_eq!(e.modes.len(), 1);
    assert!(e.modes[0].growing);
    assert!(
        e.to_string()
            .contains("a pole with Re >= 0: the 1.28 Hz mode is growing"),
        "{e}"
    );
    assert!(stability::check(&[z(0.0, 0.0)], 1e4).is_err());
    assert!(stability::check(&[z(f64::NAN, 0.0)], 1e4).is_err());
    assert!(stability::check(&[z(-2.0, 0.0), z(-1e-3, 0.0)], 1e4).is_ok());
}

#[test]
fn only_the_parameters_of_m_c_and_k_are_named() {
    let mut p = undamped();
    p.v = 30.0;
    p.road.S_d0 = 1e-3;
    p.m_T = 30000.0;
    p.L_4T = -0.9;
    assert_eq!(
        stability::changed_model_parameters(&p, &Params::default()),
        [
            "m_T", "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_11", "c_12", "c_13", "c_14", "c_15", "c_16",
            "L_4T"
        ]
    );
}
