//! The model against the paper: eq. (74), the section-4.1 misprint, the structure of M, C, K,
//! and the Lagrange assembly against energies written out literally from (3)–(35).
#![allow(non_snake_case)]

use crate::close_support::{assert_close, assert_close_abs};
use kingpin::model::{Model, Params, Preset};

/// Eq. (74), as printed.
const EQ_74: [f64; 9] = [1.28, 1.62, 1.95, 11.01, 11.02, 11.04, 11.04, 11.05, 12.29];

fn round2(x: f64) -> f64 {
    (x * 100.0).round() / 100.0
}

#[test]
fn default_parameters_reproduce_eq_74_to_two_decimals() {
    let f = Model::new(&Params::default()).unwrap().natural_frequencies();
    for (i, (fi, printed)) in f.iter().zip(EQ_74).enumerate() {
        assert_eq!(
            round2(*fi),
            printed,
            "f_{} = {fi} Hz does not round to {printed}",
            i + 1
        );
    }
}

#[test]
fn as_printed_preset_contradicts_eq_74() {
    let f = Model::new(&Preset::PaperAsPrinted.params())
        .unwrap()
        .natural_frequencies();
    let mismatched: Vec<usize> = (0..9).filter(|&i| round2(f[i]) != EQ_74[i]).collect();
    // With k_14..k_16 = 250 000 N/m the three semitrailer wheel-hop modes drop to ~5.2 Hz and
    // the lowest body mode to ~0.84 Hz: (74) cannot come from the data as printed.
    assert!(
        mismatched.len() >= 4,
        "as-printed data match (74) too well: {f:?}"
    );
    assert!(f[0] < 1.0, "f_1 = {}", f[0]);
    assert!(
        f[3..6].iter().all(|&x| (5.0..5.5).contains(&x)),
        "trailer wheel hop: {f:?}"
    );
}

#[test]
fn correction_touches_only_the_trailer_tire_stiffness() {
    let (c, p) = (Params::corrected_paper(), Params::paper_as_printed());
    for f in Params::FIELDS {
        let (a, b) = ((f.get)(&c), (f.get)(&p));
        if ["k_14", "k_15", "k_16"].contains(&f.name) {
            assert_eq!((a, b), (2.5e6, 2.5e5), "{}", f.name);
        } else {
            assert_eq!(a, b, "{} differs between presets", f.name);
        }
    }
}

#[test]
fn mass_and_stiffness_are_symmetric_positive_definite() {
    let m = Model::new(&Params::default()).unwrap().mats;
    for (name, x) in [("M", m.M), ("K", m.K), ("C", m.C)] {
        assert!(
            (x - x.transpose()).norm() <= 1e-12 * x.norm(),
            "{name} not symmetric"
        );
    }
    for (name, x) in [("M", m.M), ("K", m.K)] {
        let ev = x.symmetric_eigenvalues();
        assert!(ev.min() > 0.0, "{name} eigenvalues {ev}");
    }
    assert!(
        m.C.symmetric_eigenvalues().min() > -1e-9 * m.C.norm(),
        "C not semidefinite"
    );
}

// ---- Literal energies, written from the paper's equations, independent of the Row machinery.

struct Coords {
    q: [f64; 9],
    zeta: [f64; 6],
}

/// u_1..u_6 and u_11..u_16 of eqs. (3)–(25), term by term as printed.
fn deflections(p: &Params, c: &Coords) -> ([f64; 6], [f64; 6]) {
    let [z1, z2, zT, z11, z12, z13, z14, z15, z16] = c.q;
    let (L12, LBT, LS3, LT6) = (p.L_1S + p.L_S2, p.L_B4 + p.L_4T, p.L_S2 + p.L_23, p.L_T5 + p.L_56);
    let zS = (z1 * p.L_S2 + z2 * p.L_1S) / L12; // (3)
    let aS = (z2 - z1) / L12; // (4)
    let aT = zT / LBT - aS * p.L_SB / LBT - zS / LBT; // (5), second form
    let (zT_, _z3) = (zT, zS + aS * LS3); // (6)
    let u = [
        z11 + aS * p.L_1S - zS,  // (14)
        z12 - aS * p.L_S2 - zS,  // (15)
        z13 - aS * LS3 - zS,     // (16)
        z14 + aT * p.L_4T - zT_, // (17)
        z15 - aT * p.L_T5 - zT_, // (18)
        z16 - aT * LT6 - zT_,    // (19)
    ];
    let axle = [z11, z12, z13, z14, z15, z16];
    let ut = std::array::from_fn(|i| c.zeta[i] - axle[i]); // (20)–(25)
    (u, ut)
}

/// E_p of (34) as a function of q and ζ.
fn potential(p: &Params, c: &Coords) -> f64 {
    let (u, ut) = deflections(p, c);
    let (k, kt) = (p.k_susp(), p.k_tire());
    0.5 * (0..6)
        .map(|i| k[i] * u[i] * u[i] + kt[i] * ut[i] * ut[i])
        .sum::<f64>()
}

/// E_k of (33), with the velocities in place of the coordinates (the relations are linear).
fn kinetic(p: &Params, qd: [f64; 9]) -> f64 {
    let [z1, z2, zT, ..] = qd;
    let L12 = p.L_1S + p.L_S2;
    let LBT = p.L_B4 + p.L_4T;
    let zS = (z1 * p.L_S2 + z2 * p.L_1S) / L12;
    let aS = (z2 - z1) / L12;
    let aT = zT / LBT - aS * p.L_SB / LBT - zS / LBT;
    let m = p.m_axle();
    0.5 * (p.m_S * zS * zS
        + p.I_S * aS * aS
        + p.m_T * zT * zT
        + p.I_T * aT * aT
        + (0..6).map(|i| m[i] * qd[3 + i] * qd[3 + i]).sum::<f64>())
}

/// R of (35): the same deflection map applied to velocities, with damping coefficients.
fn dissipation(p: &Params, c: &Coords) -> f64 {
    let (u, ut) = deflections(p, c);
    let (cs, ct) = (p.c_susp(), p.c_tire());
    0.5 * (0..6)
        .map(|i| cs[i] * u[i] * u[i] + ct[i] * ut[i] * ut[i])
        .sum::<f64>()
}

/// Second derivative of a quadratic form by central differences (exact up to rounding).
fn hessian(f: &dyn Fn(&[f64]) -> f64, n: usize, i: usize, j: usize) -> f64 {
    let h = 1e-3;
    let at = |di: f64, dj: f64| {
        let mut x = vec![0.0; n];
        x[i] += di;
        x[j] += dj;
        f(&x)
    };
    (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4.0 * h * h)
}

#[test]
fn assembly_matches_lagrange_equations_of_the_literal_energies() {
    let p = Params::default();
    let m = Model::new(&p).unwrap().mats;
    let split = |x: &[f64]| Coords {
        q: std::array::from_fn(|i| x[i]),
        zeta: std::array::from_fn(|i| x[9 + i]),
    };
    let ep = |x: &[f64]| potential(&p, &split(x));
    let ek = |x: &[f64]| kinetic(&p, std::array::from_fn(|i| x[i]));
    let r = |x: &[f64]| dissipation(&p, &split(x));
    let (sm, sk, sc) = (m.M.norm(), m.K.norm(), m.C.norm());
    for i in 0..9 {
        for j in 0..9 {
            assert_close_abs(
                format_args!("M[{i},{j}]"),
                m.M[(i, j)],
                hessian(&ek, 15, i, j),
                1e-6 * sm,
            );
            assert_close_abs(
                format_args!("K[{i},{j}]"),
                m.K[(i, j)],
                hessian(&ep, 15, i, j),
                1e-6 * sk,
            );
            assert_close_abs(
                format_args!("C[{i},{j}]"),
                m.C[(i, j)],
                hessian(&r, 15, i, j),
                1e-6 * sc,
            );
        }
        for k in 0..6 {
            // Lagrange: the ζ forcing is −∂²E_p/∂q_i∂ζ_k, moved to the right-hand side of (37).
            assert_close_abs(
                format_args!("K_zeta[{i},{k}]"),
                m.K_zeta[(i, k)],
                -hessian(&ep, 15, i, 9 + k),
                1e-6 * sk,
            );
            assert_close_abs(
                format_args!("C_zeta[{i},{k}]"),
                m.C_zeta[(i, k)],
                -hessian(&r, 15, i, 9 + k),
                1e-6 * sc,
            );
        }
    }
}

#[test]
fn matrices_follow_the_parameters() {
    let base = Model::new(&Params::default()).unwrap().mats;
    let mut p = Params::default();
    p.L_SB += 0.5;
    p.m_T *= 1.1;
    let changed = Model::new(&p).unwrap().mats;
    assert!((changed.M - base.M).norm() > 1e-3 * base.M.norm());
    assert!((changed.K - base.K).norm() > 1e-3 * base.K.norm());
    // Tire rows of K_zeta depend only on the tire stiffness.
    assert_eq!(changed.K_zeta, base.K_zeta);
}

#[test]
fn delays_follow_eqs_26_to_30() {
    let p = Params {
        v: 20.0,
        ..Params::default()
    };
    let t = p.delays();
    let expect = [
        0.0,
        (p.L_1S + p.L_S2) / 20.0,
        (p.L_1S + p.L_S2 + p.L_23) / 20.0,
        (p.L_1S + p.L_SB + p.L_B4) / 20.0,
        (p.L_1S + p.L_SB + p.L_B4 + p.L_4T + p.L_T5) / 20.0,
        (p.L_1S + p.L_SB + p.L_B4 + p.L_4T + p.L_T5 + p.L_56) / 20.0,
    ];
    for k in 0..6 {
        assert_close_abs(format_args!("theta_{}", k + 1), t[k], expect[k], 1e-15);
    }
}

#[test]
fn static_load_balances_the_weight() {
    let p = Params::default();
    let model = Model::new(&p).unwrap();
    let q_s = model.statics.q_s;
    // Sum of the six tire forces k_1i·(0 − z_1i) carries the whole weight.
    let kt = p.k_tire();
    let tires: f64 = (0..6).map(|i| -kt[i] * q_s[3 + i]).sum();
    let weight = p.g * (p.m_S + p.m_T + p.m_axle().iter().sum::<f64>());
    assert_close("tire loads against the weight", tires, weight, 1e-9, 0.0);
    // Semitrailer moments about B: F_stat acts at B, weight at T, suspensions at 4, 5, 6.
    let k = p.k_susp();
    let kin = &model.kin;
    let arm = [
        p.L_B4,
        p.L_B4 + p.L_4T + p.L_T5,
        p.L_B4 + p.L_4T + p.L_T5 + p.L_56,
    ];
    let moment: f64 = (3..6)
        .map(|i| k[i] * kin.u_susp(i).dot(&q_s) * arm[i - 3])
        .sum::<f64>()
        - p.m_T * p.g * (p.L_B4 + p.L_4T);
    assert_close_abs(
        format_args!("trailer moment about B = {moment}"),
        moment,
        0.0,
        1e-6 * p.m_T * p.g,
    );
    let F = model.statics.F_stat;
    assert!(F > 0.0 && F < p.m_T * p.g, "F_stat = {F}");
}
