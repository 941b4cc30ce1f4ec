//! The committed generated files and the check that they match the code:
//! `modelDescription/modelDescription.xml`, `src/fmi/table_gen.rs` (the variable table and GUID
//! compiled into the library), `src/fmi/vr.rs` and `include/kingpin_fmu.h` (cbindgen output of
//! `vr.rs`, made by `build.rs`). `cargo run --bin fmu-gen -- write` regenerates them.

use super::model_description;
use super::variables::{self, c_name, Binding, Calculated, Variable};

pub const XML_PATH: &str = "modelDescription/modelDescription.xml";
/// The FMI 3.0 description (same table, same value references; `model_description3.rs`).
pub const XML3_PATH: &str = "modelDescription/fmi3/modelDescription.xml";
pub const VR_PATH: &str = "src/fmi/vr.rs";
pub const TABLE_PATH: &str = "src/fmi/table_gen.rs";
pub const HEADER_PATH: &str = "include/kingpin_fmu.h";

/// `src/fmi/vr.rs`: one constant per variable.
pub fn vr_source(table: &[Variable]) -> String {
    let mut s = String::from(
        "//! Value references of every FMU variable, for Rust callers and (through cbindgen, see\n\
         //! build.rs) for C/C++ rig software in `include/kingpin_fmu.h`.\n\
         //!\n\
         //! GENERATED from `src/fmi/variables.rs` by `cargo run --bin fmu-gen -- write`; do not edit.\n\
         //! A test fails when this file differs from what the variable table generates.\n\
         #![allow(non_upper_case_globals)]\n",
    );
    for v in table {
        let unit = v.unit.map(|u| format!(" [{u}]")).unwrap_or_default();
        s.push_str(&format!(
            "\n/// {} ({}, {}){}: {}\npub const {}: u32 = {};\n",
            v.name,
            v.causality.as_str(),
            match v.ty {
                variables::VarType::Real => "Real",
                variables::VarType::Integer => "Integer",
            },
            unit,
            v.description,
            c_name(&v.name),
            v.vr
        ));
    }
    s
}

/// The Rust expression of a binding (the generated table names every variant in full).
fn binding_expr(b: Binding) -> String {
    let calc = |c: Calculated| match c {
        Calculated::NaturalFrequency(i) => format!("Calculated::NaturalFrequency({i})"),
        Calculated::F_stat => "Calculated::F_stat".into(),
        Calculated::sigma_F => "Calculated::sigma_F".into(),
        Calculated::F_max => "Calculated::F_max".into(),
        Calculated::F_min => "Calculated::F_min".into(),
        Calculated::DEL_dirlik => "Calculated::DEL_dirlik".into(),
    };
    match b {
        Binding::Param(i) => format!("Binding::Param({i})"),
        Binding::S_d0 => "Binding::S_d0".into(),
        Binding::f_max => "Binding::f_max".into(),
        Binding::df => "Binding::df".into(),
        Binding::k_SN => "Binding::k_SN".into(),
        Binding::N_ref => "Binding::N_ref".into(),
        Binding::T_DEL => "Binding::T_DEL".into(),
        Binding::RoadSource => "Binding::RoadSource".into(),
        Binding::RoadClass => "Binding::RoadClass".into(),
        Binding::Seed => "Binding::Seed".into(),
        Binding::Mode => "Binding::Mode".into(),
        Binding::RoadGenerator => "Binding::RoadGenerator".into(),
        Binding::Input(i) => format!("Binding::Input({i})"),
        Binding::Output(i) => format!("Binding::Output({i})"),
        Binding::F_total => "Binding::F_total".into(),
        Binding::Calculated(c) => format!("Binding::Calculated({})", calc(c)),
    }
}

/// `src/fmi/table_gen.rs`: the table as static data. Debug formatting of strings and f64 gives
/// valid Rust literals that round-trip exactly.
pub fn table_source(table: &[Variable], guid: &str) -> String {
    let mut s = String::from(
        "//! The variable table, its value-reference index and the GUID as static data, so that the\n\
         //! library allocates nothing that outlives an instance (see `variables::table`).\n\
         //!\n\
         //! GENERATED from `src/fmi/variables.rs` by `cargo run --bin fmu-gen -- write`; do not edit.\n\
         //! A test fails when this file differs from what the variable table generates.\n\
         use super::variables::{Binding, Calculated, Causality, Initial, VarType, Variability, Variable};\n\
         use std::borrow::Cow;\n\n",
    );
    s.push_str(&format!("pub const GUID: &str = {guid:?};\n\n"));
    s.push_str(&format!("pub static TABLE: [Variable; {}] = [\n", table.len()));
    for v in table {
        s.push_str(&format!(
            "    Variable {{ name: Cow::Borrowed({:?}), vr: {}, ty: VarType::{:?}, causality: Causality::{:?}, \
             variability: Variability::{:?}, initial: {}, unit: {:?}, display_unit: {:?}, start: {:?}, min: {:?}, \
             max: {:?}, description: Cow::Borrowed({:?}), binding: {} }},\n",
            &*v.name,
            v.vr,
            v.ty,
            v.causality,
            v.variability,
            v.initial.map_or("None".into(), |i| format!("Some(Initial::{i:?})")),
            v.unit,
            v.display_unit,
            v.start,
            v.min,
            v.max,
            &*v.description,
            binding_expr(v.binding),
        ));
    }
    s.push_str("];\n\n");
    let index = variables::index_of(table);
    s.push_str(&format!("pub static INDEX: [u16; {}] = [", index.len()));
    for (i, x) in index.iter().enumerate() {
        s.push_str(if i % 16 == 0 { "\n    " } else { " " });
        s.push_str(&format!("{x},"));
    }
    s.push_str("\n];\n");
    s
}

/// The header cbindgen generated from the committed `vr.rs` at build time.
pub fn header() -> &'static str {
    include_str!(concat!(env!("OUT_DIR"), "/kingpin_fmu.h"))
}

/// (path, expected content) of every committed generated file.
pub fn expected() -> Vec<(&'static str, String)> {
    let table = variables::build_default();
    let (guid, xml) = model_description::generate(&table);
    vec![
        (XML3_PATH, super::model_description3::generate(&table, &guid)),
        (XML_PATH, xml),
        (TABLE_PATH, table_source(&table, &guid)),
        (VR_PATH, vr_source(&table)),
        (HEADER_PATH, header().to_string()),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn committed(path: &str) -> String {
        let full = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
        std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{}: {e}", full.display()))
    }

    #[test]
    fn committed_generated_files_match_the_code() {
        for (path, want) in expected() {
            assert!(
                committed(path) == want,
                "{path} differs from what the code generates: run `cargo run --bin fmu-gen -- write` (twice when vr.rs or table_gen.rs changed) and commit"
            );
        }
    }

    #[test]
    fn header_carries_every_value_reference_and_the_guid() {
        let h = header();
        for v in variables::table() {
            assert!(
                h.contains(&format!("#define {} {}", c_name(&v.name), v.vr)),
                "{} missing in the header",
                v.name
            );
        }
        assert!(h.contains(&format!("#define KINGPIN_GUID \"{}\"", model_description::guid())));
    }

    #[test]
    fn compiled_in_table_is_the_built_table() {
        // Field by field, so that a stale table_gen.rs names the variable that differs.
        let built = variables::build_default();
        assert_eq!(variables::table().len(), built.len());
        for (a, b) in variables::table().iter().zip(&built) {
            assert_eq!(a, b);
        }
        assert_eq!(
            &super::super::table_gen::INDEX[..],
            &variables::index_of(&built)[..]
        );
    }
}
