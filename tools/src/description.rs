//! What every edition's model description says of the table, independent of the FMI version:
//! units, the direct input dependencies of outputs, what calculated parameters depend on,
//! number formatting and the GUID. The FMI 2.0 writer ([`crate::fmi2_xml`]) uses it; an FMI 3.0
//! writer takes the same table and the same pieces.
#![allow(non_snake_case)]

use kingpin::fmi::own::{self, numbered, Feeds, Feedthrough, FmuParams};
use kingpin::fmi::variables::{Binding, Variable};
use kingpin::model::params::Kind;
use kingpin::model::{Model, Params, NZETA};

/// A unit: name, SI base-unit exponents, optional display unit (name, factor).
pub type UnitDef = (
    &'static str,
    &'static [(&'static str, i32)],
    Option<(&'static str, f64)>,
);

/// Units used by the variables (a unit no variable uses is not written).
pub const UNITS: &[UnitDef] = &[
    ("1", &[], None),
    ("Hz", &[("s", -1)], None),
    ("N", &[("kg", 1), ("m", 1), ("s", -2)], None),
    ("N.s/m", &[("kg", 1), ("s", -1)], None),
    ("N/m", &[("kg", 1), ("s", -2)], None),
    ("kg", &[("kg", 1)], None),
    ("kg.m2", &[("kg", 1), ("m", 2)], None),
    ("m", &[("m", 1)], None),
    // The forward speed's display unit (only `v` names it: vertical velocities stay in m/s).
    ("m/s", &[("m", 1), ("s", -1)], Some(("km/h", 3.6))),
    ("m/s2", &[("m", 1), ("s", -2)], None),
    ("m3/rad", &[("m", 3), ("rad", -1)], None),
    ("rad", &[("rad", 1)], None),
    ("rad/m", &[("m", -1), ("rad", 1)], None),
    ("s", &[("s", 1)], None),
];

/// The units `table` uses, in [`UNITS`] order.
pub fn units_used(table: &[Variable]) -> impl Iterator<Item = &'static UnitDef> + '_ {
    UNITS
        .iter()
        .filter(|(name, _, _)| table.iter().any(|v| v.unit == Some(*name)))
}

/// Which inputs an output depends on directly at a communication point (y = c·x + d·ζ + d_v·ζ̇),
/// over every road source: with road_source 2 all six axles are fed from zeta_1, so any
/// direct term also makes the output depend on zeta_1. An FMU output has the direct terms of
/// the core outputs its row names (`own::Feedthrough`).
pub fn input_dependencies(model: &Model, binding: Binding) -> [bool; NZETA] {
    let core = |name: String| {
        model
            .output_index(&name)
            .unwrap_or_else(|| panic!("a feedthrough names the core output {name}"))
    };
    let rows: Vec<usize> = match binding {
        Binding::Output(i) => vec![i],
        Binding::FmuOutput(row, k) => match own::OUTPUTS[row].feedthrough {
            Feedthrough::None => vec![],
            Feedthrough::Of(name) => vec![core(numbered(name, k))],
            Feedthrough::OfEvery(name) => (0..NZETA).map(|j| core(numbered(name, j))).collect(),
        },
        _ => vec![],
    };
    let mut dep = [false; NZETA];
    for i in rows {
        let so = model.ss.output(&model.outputs[i].row);
        for (k, d) in dep.iter_mut().enumerate() {
            *d |= so.d[k] != 0.0 || so.d_v[k] != 0.0;
        }
    }
    if dep.iter().any(|&d| d) {
        dep[0] = true;
    }
    dep
}

/// What a parameter feeds among the calculated values (`own::Feeds`): a model parameter by
/// its kind (M and K: masses, stiffnesses, lengths; g the statics; the rest the spectrum), S_d0
/// the spectrum, an FMU parameter by its row, a nonlinear option only the run.
pub fn feeds(v: &Variable) -> Feeds {
    match v.binding {
        Binding::Param(i) => {
            let f = &Params::FIELDS[i];
            match f.kind {
                Kind::Inertia | Kind::Stiffness | Kind::Length => Feeds::Body,
                _ if f.name == "g" => Feeds::Gravity,
                _ => Feeds::Spectrum,
            }
        }
        Binding::S_d0 => Feeds::Spectrum,
        Binding::FmuParam(i) => FmuParams::FIELDS[i].feeds,
        _ => Feeds::Run,
    }
}

/// Whether calculated parameter `row` depends on parameter `v`.
pub fn calculated_depends_on(row: usize, v: &Variable) -> bool {
    own::CALCULATED[row].from.contains(&feeds(v))
}

/// A number as an attribute value: Rust's shortest round-trip representation (stable and
/// exact), in exponent form below 1e-6 (so the smallest positive normal double is
/// `2.2250738585072014e-308`, not 300 zeros).
///
/// +inf is written `INF`, the XML Schema `xs:double` spelling that FMI's `start` attribute
/// (type xs:double) admits: a gap's start value, "no bump stop" (docs/fmu.md).
pub fn fmt_num(x: f64) -> String {
    if x == f64::INFINITY {
        "INF".into()
    } else if x == f64::NEG_INFINITY {
        "-INF".into()
    } else if x != 0.0 && x.abs() < 1e-6 {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A start value as the XML writes it: `true`/`false` for a Boolean, else [`fmt_num`].
pub fn start_text(ty: kingpin::fmi::variables::VarType, x: f64) -> String {
    match ty {
        kingpin::fmi::variables::VarType::Boolean => (if x != 0.0 { "true" } else { "false" }).into(),
        _ => fmt_num(x),
    }
}

/// Space-separated indices.
pub fn join(ix: &[usize]) -> String {
    ix.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

/// The placeholder the document is first written with; its hash is the GUID.
pub const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// The GUID of a document written with [`GUID_PLACEHOLDER`]: two FNV-1a hashes of it, so it
/// changes exactly when the description changes and regeneration is reproducible.
pub fn guid_of(draft: &str) -> String {
    use kingpin::fmi::model_description::fnv1a64;
    let h1 = fnv1a64(draft.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let h2 = fnv1a64(draft.as_bytes(), 0x6c62_272e_07bb_0142);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        h1 >> 32,
        (h1 >> 16) & 0xffff,
        h1 & 0xffff,
        h2 >> 48,
        h2 & 0xffff_ffff_ffff
    )
}

/// `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>`: the same elements, in the
/// same order, in both editions' modelDescription.xml.
pub fn write_units_logs_experiment<W: std::io::Write>(
    w: &mut quick_xml::Writer<W>,
    table: &[Variable],
) -> std::io::Result<()> {
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for (name, base, display) in units_used(table) {
            w.create_element("Unit")
                .with_attribute(("name", *name))
                .write_inner_content(|w| {
                    let exps: Vec<(String, String)> =
                        base.iter().map(|(u, e)| (u.to_string(), e.to_string())).collect();
                    w.create_element("BaseUnit")
                        .with_attributes(exps.iter().map(|(a, b)| (a.as_str(), b.as_str())))
                        .write_empty()?;
                    if let Some((d, factor)) = display {
                        w.create_element("DisplayUnit")
                            .with_attributes([("name", *d), ("factor", fmt_num(*factor).as_str())])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, desc) in kingpin::fmi::model_description::LOG_CATEGORIES {
            w.create_element("Category")
                .with_attributes([("name", name), ("description", desc)])
                .write_empty()?;
        }
        Ok(())
    })?;
    let step = kingpin::fmi::model_description::DEFAULT_STEP_SIZE.to_string();
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", "0"),
            ("stopTime", "10"),
            ("stepSize", step.as_str()),
        ])
        .write_empty()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use kingpin::fmi::variables;

    #[test]
    fn direct_feedthrough_matches_the_output_rows() {
        let model = variables::default_model();
        let idx = |n: &str| Binding::Output(model.output_index(n).unwrap());
        // Positions and velocities of the masses are states: no direct term.
        assert_eq!(input_dependencies(&model, idx("z_T")), [false; 6]);
        // q̇ = p + N·ζ: an axle velocity has the direct term of its own tire damper.
        assert_eq!(
            input_dependencies(&model, idx("der(z_14)")),
            [true, false, false, true, false, false]
        );
        // The tire deflection of axle 4 is zeta_4 - z_14 (and zeta_1 through road_source 2).
        assert_eq!(
            input_dependencies(&model, idx("u_14")),
            [true, false, false, true, false, false]
        );
        assert_eq!(
            input_dependencies(&model, idx("road_3")),
            [true, false, true, false, false, false]
        );
    }

    #[test]
    fn numbers_round_trip_and_tiny_ones_use_an_exponent() {
        for x in [0.0, 20.0, 16e-6, 20.0 / 1025.0, 2.5e6, f64::MIN_POSITIVE, 1e-7] {
            assert_eq!(fmt_num(x).parse::<f64>().unwrap(), x, "{x}");
        }
        assert_eq!(fmt_num(f64::MIN_POSITIVE), "2.2250738585072014e-308");
        assert_eq!(fmt_num(20.0), "20");
    }

    #[test]
    fn the_guid_follows_the_document() {
        let a = guid_of("<a/>");
        assert_eq!(a.len(), 38);
        assert_ne!(a, guid_of("<b/>"));
        assert_eq!(a, guid_of("<a/>"));
    }
}
