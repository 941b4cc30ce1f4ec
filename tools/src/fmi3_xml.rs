//! The FMI 3.0 `modelDescription.xml`, written with quick-xml from the same variable table as
//! the FMI 2.0 one ([`crate::fmi2_xml`]; the version-neutral parts are in
//! [`crate::description`]): the same names, value references, units,
//! start values and dependencies, with the FMI 3 types (Real → Float64, Integer → Int32), the
//! independent variable `time` (value reference 0, which no other variable uses) and
//! dependencies given as value references. The instantiationToken is the FMI 2 GUID: both
//! descriptions come from one table and one binary.
#![allow(non_snake_case)]

use crate::description::{calculated_depends_on, fmt_num, input_dependencies, write_units_logs_experiment};
use kingpin::fmi::fmi3::{type_name, TIME_VR};
use kingpin::fmi::model_description::{MODEL_IDENTIFIER, VERSION};
use kingpin::fmi::variables::{Binding, Causality, Variable};
use kingpin::model::{Model, NZETA};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

pub const PATH: &str = "modelDescription/fmi3/modelDescription.xml";

/// Value references, space-separated (FMI 3 lists dependencies by value reference).
fn join(vrs: &[u32]) -> String {
    vrs.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

fn write(table: &[Variable], model: &Model, token: &str) -> io::Result<String> {
    // The value reference of input zeta_{k+1}.
    let input_vr = |k: usize| {
        table
            .iter()
            .find(|v| v.binding == Binding::Input(k))
            .map(|v| v.vr)
            .expect("every input is in the table")
    };
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = VERSION;
    let tool = format!(
        "kingpin-tools {} (tools/src/fmi3_xml.rs)",
        env!("CARGO_PKG_VERSION")
    );
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("instantiationToken", token),
            (
                "description",
                "Tractor-semitrailer, 9-DOF pitch-plane model: road roughness to the dynamic vertical kingpin force F",
            ),
            ("version", version),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "structured"),
        ])
        .write_inner_content(|w| {
            // Exactly what fmi3/ implements: no event mode, no intermediate update, no early
            // return, no output derivatives, no directional/adjoint derivatives.
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("needsExecutionTool", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    ("providesDirectionalDerivatives", "false"),
                    ("providesAdjointDerivatives", "false"),
                    ("providesPerElementDependencies", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("providesIntermediateUpdate", "false"),
                    ("mightReturnEarlyFromDoStep", "false"),
                    ("canReturnEarlyAfterIntermediateUpdate", "false"),
                    ("hasEventMode", "false"),
                    ("providesEvaluateDiscreteStates", "false"),
                ])
                .write_empty()?;
            write_units_logs_experiment(w, table)?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                w.create_element("Float64")
                    .with_attributes([
                        ("name", "time"),
                        ("valueReference", TIME_VR.to_string().as_str()),
                        ("causality", "independent"),
                        ("variability", "continuous"),
                        ("description", "Simulation time"),
                        ("unit", "s"),
                    ])
                    .write_empty()?;
                for v in table {
                    let vr = v.vr.to_string();
                    let mut attrs: Vec<(&str, String)> = vec![
                        ("name", v.name.to_string()),
                        ("valueReference", vr),
                        ("description", v.description.to_string()),
                        ("causality", v.causality.as_str().into()),
                        ("variability", v.variability.as_str().into()),
                    ];
                    if let Some(init) = v.initial {
                        attrs.push(("initial", init.as_str().into()));
                    }
                    if let Some(u) = v.unit {
                        attrs.push(("unit", u.into()));
                    }
                    if let Some(d) = v.display_unit {
                        attrs.push(("displayUnit", d.into()));
                    }
                    if let Some(s) = v.start {
                        attrs.push(("start", crate::description::start_text(v.ty, s)));
                    }
                    if let Some(m) = v.min {
                        attrs.push(("min", fmt_num(m)));
                    }
                    if let Some(m) = v.max {
                        attrs.push(("max", fmt_num(m)));
                    }
                    w.create_element(type_name(v.ty))
                        .with_attributes(attrs.iter().map(|(a, b)| (*a, b.as_str())))
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("ModelStructure").write_inner_content(|w| {
                let params: Vec<&Variable> = table.iter().filter(|v| v.causality == Causality::Parameter).collect();
                let input_deps = |v: &Variable| -> Vec<u32> {
                    let d = input_dependencies(model, v.binding);
                    (0..NZETA).filter(|&k| d[k]).map(input_vr).collect()
                };
                for v in table.iter().filter(|v| v.causality == Causality::Output) {
                    w.create_element("Output")
                        .with_attributes([
                            ("valueReference", v.vr.to_string().as_str()),
                            ("dependencies", join(&input_deps(v)).as_str()),
                        ])
                        .write_empty()?;
                }
                for v in table {
                    let deps: Vec<u32> = match (v.causality, v.binding) {
                        // As in FMI 2: an output's direct input terms and every parameter
                        // (M, C, K, the road source and the mode).
                        (Causality::Output, _) => {
                            let mut d = input_deps(v);
                            d.extend(params.iter().map(|p| p.vr));
                            d.sort_unstable();
                            d
                        }
                        (Causality::CalculatedParameter, Binding::Calculated(row, _)) => {
                            params.iter().filter(|p| calculated_depends_on(row, p)).map(|p| p.vr).collect()
                        }
                        _ => continue,
                    };
                    w.create_element("InitialUnknown")
                        .with_attributes([
                            ("valueReference", v.vr.to_string().as_str()),
                            ("dependencies", join(&deps).as_str()),
                        ])
                        .write_empty()?;
                }
                Ok(())
            })?;
            Ok(())
        })?;
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
}

/// The FMI 3.0 modelDescription.xml of a variable table, with `token` (the FMI 2 GUID) as
/// instantiationToken.
pub fn generate(table: &[Variable], model: &Model, token: &str) -> String {
    write(table, model, token).expect("writing XML to memory cannot fail")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{fmi2_xml, frozen, table};

    #[test]
    fn same_variables_and_references_as_fmi2() {
        let root = crate::codegen::repo_root();
        let mut list =
            frozen::List::parse(&std::fs::read_to_string(root.join(frozen::PATH)).unwrap()).unwrap();
        let model = kingpin::fmi::variables::default_model();
        let table = frozen::assign(table::build(&model), &mut list, false).unwrap();
        let (guid, xml2) = fmi2_xml::generate(&table, &model);
        let xml3 = generate(&table, &model, &guid);
        assert!(xml3.contains(&format!("instantiationToken=\"{guid}\"")));
        for v in &table {
            let needle = format!(
                "name=\"{}\" valueReference=\"{}\"",
                v.name.replace('\"', "&quot;"),
                v.vr
            );
            assert!(xml3.contains(&needle), "{needle}");
            assert!(xml2.contains(&needle), "{needle}");
        }
        assert!(!table.iter().any(|v| v.vr == TIME_VR));
        assert!(xml3.contains("causality=\"independent\""));
    }
}
