//! `modelDescription.xml` of FMI 2.0 Co-Simulation, written with quick-xml from the variable
//! table (the version-neutral parts are in [`crate::description`]).
//!
//! The GUID is a hash of the document itself (written with a placeholder GUID), so it changes
//! exactly when the description changes and regeneration is reproducible.

use crate::description::{
    calculated_depends_on, fmt_num, guid_of, input_dependencies, join, start_text,
    write_units_logs_experiment, GUID_PLACEHOLDER,
};
use kingpin::fmi::model_description::{MODEL_IDENTIFIER, VERSION};
use kingpin::fmi::variables::{Binding, Causality, VarType, Variable};
use kingpin::model::{Model, NZETA};
use quick_xml::Writer;
use std::io;

pub const PATH: &str = "modelDescription/modelDescription.xml";

/// The document for `table` (sorted by VR) with the GUID `guid`.
pub fn write(table: &[Variable], model: &Model, guid: &str) -> io::Result<String> {
    // The 1-based index of input zeta_{k+1} in the document.
    let input_index = |k: usize| {
        table
            .iter()
            .position(|v| v.binding == Binding::Input(k))
            .map(|i| i + 1)
            .expect("every input is in the table")
    };
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(quick_xml::events::Event::Decl(quick_xml::events::BytesDecl::new(
        "1.0",
        Some("UTF-8"),
        None,
    )))?;
    let version = VERSION;
    let tool = format!("kingpin {version} (fmu-gen, tools/src/fmi2_xml.rs)");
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
            write_units_logs_experiment(w, table)?;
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
                            attrs.push(("start", start_text(v.ty, s)));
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
                            VarType::Boolean => "Boolean",
                        };
                        w.create_element(tag).with_attributes(attrs.iter().map(|(a, b)| (*a, b.as_str()))).write_empty()?;
                        Ok(())
                    })?;
                }
                Ok(())
            })?;
            w.create_element("ModelStructure").write_inner_content(|w| {
                let params: Vec<(usize, &Variable)> = table
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.causality == Causality::Parameter)
                    .map(|(i, v)| (i + 1, v))
                    .collect();
                let outputs: Vec<(usize, &Variable)> =
                    table.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, v)| (i + 1, v)).collect();
                let input_deps = |v: &Variable| -> Vec<usize> {
                    let d = input_dependencies(model, v.binding);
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
                            (Causality::CalculatedParameter, Binding::Calculated(row, _)) => {
                                params.iter().filter(|(_, p)| calculated_depends_on(row, p)).map(|(j, _)| *j).collect()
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

/// The GUID and the complete FMI 2.0 modelDescription.xml of a variable table. The GUID is a
/// hash of the document written with a placeholder GUID, so any change to the description
/// changes it.
pub fn generate(table: &[Variable], model: &Model) -> (String, String) {
    let draft = write(table, model, GUID_PLACEHOLDER).expect("writing XML to memory cannot fail");
    let guid = guid_of(&draft);
    let xml = write(table, model, &guid).expect("writing XML to memory cannot fail");
    (guid, xml)
}
