//! Every kind of bad parameter is rejected, and the error names the parameter.
use kingpin::model::params::Kind;
use kingpin::model::{Model, ParamError, Params};

fn error_for(name: &str, value: f64) -> String {
    let mut p = Params::default();
    p.set(name, value).unwrap();
    let e = p.validate().expect_err(&format!("{name} = {value} accepted"));
    // Model::new refuses the same set with the same message.
    assert_eq!(Model::new(&p).unwrap_err().to_string(), e.to_string());
    e.to_string()
}

#[test]
fn non_finite_values_are_rejected_for_every_parameter() {
    for f in Params::FIELDS {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let msg = error_for(f.name, bad);
            assert!(
                msg.contains(&format!("parameter {} ", f.name)) && msg.contains("finite"),
                "{msg}"
            );
        }
    }
}

#[test]
fn masses_inertias_stiffnesses_and_positive_quantities_must_be_positive() {
    for f in Params::FIELDS
        .iter()
        .filter(|f| matches!(f.kind, Kind::Inertia | Kind::Stiffness | Kind::Positive))
    {
        for bad in [0.0, -1.0, -0.0] {
            let msg = error_for(f.name, bad);
            assert!(
                msg.contains(&format!("parameter {} ", f.name)) && msg.contains("> 0"),
                "{msg}"
            );
        }
    }
    for name in ["m_S", "I_T", "k_14", "v", "l_op", "g", "S_d0", "L_min"] {
        assert!(Params::FIELDS
            .iter()
            .any(|f| f.name == name && f.kind != Kind::Length && f.kind != Kind::Damping));
    }
}

#[test]
fn damping_may_be_zero_but_not_negative() {
    for f in Params::FIELDS.iter().filter(|f| f.kind == Kind::Damping) {
        let mut p = Params::default();
        (f.set)(&mut p, 0.0);
        assert!(p.validate().is_ok(), "{} = 0 rejected", f.name);
        let msg = error_for(f.name, -1.0);
        assert!(
            msg.contains(&format!("parameter {} ", f.name)) && msg.contains(">= 0"),
            "{msg}"
        );
    }
    assert_eq!(
        Params::FIELDS.iter().filter(|f| f.kind == Kind::Damping).count(),
        12
    );
}

#[test]
fn singular_geometry_is_rejected() {
    let mut p = Params::default();
    p.L_1S = -p.L_S2;
    let e = p.validate().unwrap_err();
    assert!(
        matches!(e, ParamError::SingularGeometry { name: "L_12", .. }),
        "{e}"
    );
    assert!(e.to_string().contains("L_12 = L_1S + L_S2"), "{e}");

    let mut p = Params::default();
    p.L_4T = -p.L_B4;
    let e = p.validate().unwrap_err();
    assert!(e.to_string().contains("L_BT = L_B4 + L_4T"), "{e}");

    // Negative lengths as such are legal: the paper's L_4T is −1.047 m.
    assert!(Params::default().L_4T < 0.0 && Params::default().validate().is_ok());
}

#[test]
fn empty_wavelength_band_is_rejected() {
    let mut p = Params::default();
    p.road.L_min = 200.0;
    let msg = p.validate().unwrap_err().to_string();
    assert!(msg.contains("L_min") && msg.contains("L_max"), "{msg}");
}

#[test]
fn unknown_names_are_rejected_by_name() {
    let mut p = Params::default();
    assert_eq!(
        p.set("k_17", 1.0).unwrap_err(),
        ParamError::UnknownParameter("k_17".into())
    );
    assert!(p.get("m_X").unwrap_err().to_string().contains("\"m_X\""));
}

#[test]
fn every_paper_symbol_is_a_named_parameter() {
    let mut names: Vec<String> = [
        "m_S", "m_T", "I_S", "I_T", "L_1S", "L_S2", "L_23", "L_SB", "L_B4", "L_4T", "L_T5", "L_56", "v",
        "l_op", "g",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for i in 1..=6 {
        names.extend([
            format!("m_1{i}"),
            format!("k_{i}"),
            format!("k_1{i}"),
            format!("c_{i}"),
            format!("c_1{i}"),
        ]);
    }
    for n in &names {
        assert!(Params::field(n).is_some(), "{n} missing");
    }
    assert_eq!(
        Params::FIELDS.len(),
        names.len() + 5,
        "road: S_d0 Omega_0 w L_min L_max"
    );
}
