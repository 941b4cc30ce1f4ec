//! `modelDescription.xml`, written with quick-xml from the variable table, and the GUID.
//!
//! The GUID is a hash of the document itself (written with a placeholder GUID), so it changes
//! exactly when the description changes and regeneration is reproducible.
#![allow(non_snake_case)]

use super::variables::{self, Binding, Calculated, Causality, VarType, Variable};
use crate::model::params::Kind;
use crate::model::{Model, Params, NZETA};
use quick_xml::Writer;
use std::io;

pub const MODEL_IDENTIFIER: &str = "TractorSemitrailer";
const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// The log categories the FMU declares and understands in fmi2SetDebugLogging.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusError",
        "Errors: bad arguments, bad parameter values, illegal call sequences",
    ),
    ("logStatusWarning", "Warnings"),
    ("logCalls", "Every FMI function call with its arguments (debug)"),
];

/// A unit: name, SI base-unit exponents, optional display unit (name, factor).
pub(crate) type UnitDef = (
    &'static str,
    &'static [(&'static str, i32)],
    Option<(&'static str, f64)>,
);

/// Units used by the variables.
pub(crate) const UNITS: &[UnitDef] = &[
    ("1", &[], None),
    ("Hz", &[("s", -1)], None),
    ("N", &[("kg", 1), ("m", 1), ("s", -2)], None),
    ("N.s/m", &[("kg", 1), ("s", -1)], None),
    ("N/m", &[("kg", 1), ("s", -2)], None),
    ("kg", &[("kg", 1)], None),
    ("kg.m2", &[("kg", 1), ("m", 2)], None),
    ("m", &[("m", 1)], None),
    ("m/s", &[("m", 1), ("s", -1)], Some(("km/h", 3.6))),
    ("m/s2", &[("m", 1), ("s", -2)], None),
    ("m3/rad", &[("m", 3), ("rad", -1)], None),
    ("rad", &[("rad", 1)], None),
    ("rad/m", &[("m", -1), ("rad", 1)], None),
    ("s", &[("s", 1)], None),
];

/// Which inputs an output depends on directly at a communication point (y = c·x + d·ζ + d_v·ζ̇),
/// over every road source: with road_source 2 all six axles are fed from zeta_1, so any
/// direct term also makes the output depend on zeta_1.
pub fn input_dependencies(model: &Model, binding: Binding) -> [bool; NZETA] {
    let index = match binding {
        Binding::Output(i) => i,
        Binding::F_total => crate::model::F_INDEX,
        _ => return [false; NZETA],
    };
    let so = model.ss.output(&model.outputs[index].row);
    let mut dep: [bool; NZETA] = core::array::from_fn(|k| so.d[k] != 0.0 || so.d_v[k] != 0.0);
    if dep.iter().any(|&d| d) {
        dep[0] = true;
    }
    dep
}

/// Which parameters a calculated parameter depends on.
pub(crate) fn calculated_depends_on(c: Calculated, v: &Variable) -> bool {
    let kind = |i: usize| Params::FIELDS[i].kind;
    let body = |b: Binding| match b {
        Binding::Param(i) => matches!(kind(i), Kind::Inertia | Kind::Stiffness | Kind::Length),
        _ => false,
    };
    match c {
        // Undamped: M and K only.
        Calculated::NaturalFrequency(_) => body(v.binding),
        Calculated::F_stat => body(v.binding) || v.name == "g",
        Calculated::sigma_F => {
            matches!(
                v.binding,
                Binding::Param(_) | Binding::S_d0 | Binding::f_max | Binding::RoadClass
            ) && v.name != "g"
        }
        Calculated::F_max | Calculated::F_min => {
            matches!(
                v.binding,
                Binding::Param(_) | Binding::S_d0 | Binding::f_max | Binding::RoadClass
            )
        }
        Calculated::DEL_dirlik => {
            matches!(
                v.binding,
                Binding::Param(_)
                    | Binding::S_d0
                    | Binding::f_max
                    | Binding::RoadClass
                    | Binding::k_SN
                    | Binding::N_ref
                    | Binding::T_DEL
            ) && v.name != "g"
        }
    }
}

pub(crate) fn fmt_num(x: f64) -> String {
    // Rust's shortest round-trip representation: stable and exact.
    format!("{x}")
}

fn join(ix: &[usize]) -> String {
    ix.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

fn write(table: &[Variable], guid: &str) -> io::Result<String> {
    let model = variables::default_model();
    let index_of = |vr: u32, ty: VarType| {
        table
            .iter()
            .position(|v| v.vr == vr && v.ty == ty)
            .map(|i| i + 1)
            .unwrap()
    };
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(quick_xml::events::Event::Decl(quick_xml::events::BytesDecl::new(
        "1.0",
        Some("UTF-8"),
        None,
    )))?;
    let version = env!("CARGO_PKG_VERSION");
    let tool = format!("kingpin {version} (src/fmi/model_description.rs)");
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", guid),
            (
                "description",
                "Tractor-semitrailer, 9-DOF pitch-plane model: road roughness to the dynamic vertical kingpin force F",
            ),
            ("version", version),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("needsExecutionTool", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canInterpolateInputs", "true"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("canRunAsynchronuously", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("providesDirectionalDerivative", "false"),
                ])
                .write_empty()?;
            w.create_element("UnitDefinitions").write_inner_content(|w| {
                for (name, base, display) in UNITS {
                    if !table.iter().any(|v| v.unit == Some(*name)) {
                        continue;
                    }
                    w.create_element("Unit").with_attribute(("name", *name)).write_inner_content(|w| {
                        let exps: Vec<(String, String)> = base.iter().map(|(u, e)| (u.to_string(), e.to_string())).collect();
                        w.create_element("BaseUnit").with_attributes(exps.iter().map(|(a, b)| (a.as_str(), b.as_str()))).write_empty()?;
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
                for (name, desc) in LOG_CATEGORIES {
                    w.create_element("Category").with_attributes([("name", name), ("description", desc)]).write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("DefaultExperiment")
                .with_attributes([("startTime", "0"), ("stopTime", "10"), ("stepSize", "0.001")])
                .write_empty()?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                for (i, v) in table.iter().enumerate() {
                    w.write_event(quick_xml::events::Event::Comment(quick_xml::events::BytesText::new(&format!(
                        " index {}, vr {} ",
                        i + 1,
                        v.vr
                    ))))?;
                    let vr = v.vr.to_string();
                    let mut sv = w.create_element("ScalarVariable").with_attributes([
                        ("name", &*v.name),
                        ("valueReference", vr.as_str()),
                        ("description", &*v.description),
                        ("causality", v.causality.as_str()),
                        ("variability", v.variability.as_str()),
                    ]);
                    if let Some(init) = v.initial {
                        sv = sv.with_attribute(("initial", init.as_str()));
                    }
                    sv.write_inner_content(|w| {
                        let mut attrs: Vec<(&str, String)> = Vec::new();
                        if let Some(u) = v.unit {
                            attrs.push(("unit", u.into()));
                        }
                        if let Some(d) = v.display_unit {
                            attrs.push(("displayUnit", d.into()));
                        }
                        if let Some(s) = v.start {
                            attrs.push(("start", fmt_num(s)));
                        }
                        if let Some(m) = v.min {
                            attrs.push(("min", fmt_num(m)));
                        }
                        if let Some(m) = v.max {
                            attrs.push(("max", fmt_num(m)));
                        }
                        let tag = match v.ty {
                            VarType::Real => "Real",
                            VarType::Integer => "Integer",
                        };
                        w.create_element(tag).with_attributes(attrs.iter().map(|(a, b)| (*a, b.as_str()))).write_empty()?;
                        Ok(())
                    })?;
                }
                Ok(())
            })?;
            w.create_element("ModelStructure").write_inner_content(|w| {
                let input_index = |k: usize| index_of(variables::vr_base::INPUT + k as u32, VarType::Real);
                let params: Vec<(usize, &Variable)> = table
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.causality == Causality::Parameter)
                    .map(|(i, v)| (i + 1, v))
                    .collect();
                let outputs: Vec<(usize, &Variable)> =
                    table.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, v)| (i + 1, v)).collect();
                let input_deps = |v: &Variable| -> Vec<usize> {
                    let d = input_dependencies(&model, v.binding);
                    (0..NZETA).filter(|&k| d[k]).map(input_index).collect()
                };
                w.create_element("Outputs").write_inner_content(|w| {
                    for (i, v) in &outputs {
                        let deps = join(&input_deps(v));
                        w.create_element("Unknown")
                            .with_attributes([("index", i.to_string().as_str()), ("dependencies", deps.as_str())])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
                w.create_element("InitialUnknowns").write_inner_content(|w| {
                    for (i, v) in table.iter().enumerate() {
                        let deps: Vec<usize> = match (v.causality, v.binding) {
                            // At the start an output is its direct input terms (depending on
                            // every parameter through M, C, K, the road source and the mode).
                            (Causality::Output, _) => {
                                let mut d = input_deps(v);
                                d.extend(params.iter().map(|(j, _)| *j));
                                d.sort_unstable();
                                d
                            }
                            (Causality::CalculatedParameter, Binding::Calculated(c)) => {
                                params.iter().filter(|(_, p)| calculated_depends_on(c, p)).map(|(j, _)| *j).collect()
                            }
                            _ => continue,
                        };
                        let deps = join(&deps);
                        w.create_element("Unknown")
                            .with_attributes([("index", (i + 1).to_string().as_str()), ("dependencies", deps.as_str())])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
                Ok(())
            })?;
            Ok(())
        })?;
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
}

/// The GUID and the complete modelDescription.xml of a variable table. The GUID is a hash of
/// the document written with a placeholder GUID, so any change to the description changes it.
pub fn generate(table: &[Variable]) -> (String, String) {
    let draft = write(table, GUID_PLACEHOLDER).expect("writing XML to memory cannot fail");
    let h1 = fnv1a64(draft.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let h2 = fnv1a64(draft.as_bytes(), 0x6c62_272e_07bb_0142);
    let guid = format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        h1 >> 32,
        (h1 >> 16) & 0xffff,
        h1 & 0xffff,
        h2 >> 48,
        h2 & 0xffff_ffff_ffff
    );
    let xml = write(table, &guid).expect("writing XML to memory cannot fail");
    (guid, xml)
}

/// The GUID that fmi2Instantiate accepts: compiled in with the table (`table_gen.rs`).
pub fn guid() -> &'static str {
    super::table_gen::GUID
}

/// The complete modelDescription.xml, generated from the default variable table.
pub fn xml() -> String {
    generate(&variables::build_default()).1
}

/// FNV-1a, 64 bit, with a chosen offset basis (deterministic across platforms and runs).
pub fn fnv1a64(bytes: &[u8], basis: u64) -> u64 {
    let mut h = basis;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_stable_and_in_the_document() {
        let (g, x) = generate(&variables::build_default());
        assert_eq!(g.len(), 38);
        assert_eq!(
            g,
            guid(),
            "the compiled-in GUID is stale: run `cargo run --bin fmu-gen -- write`"
        );
        assert!(x.contains(&format!("guid=\"{g}\"")));
        assert_eq!(write(variables::table(), &g).unwrap(), x);
    }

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
}
