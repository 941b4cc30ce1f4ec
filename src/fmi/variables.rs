//! The one table of FMU variables, as the runtime reads it: the compiled-in static table
//! (`table_gen.rs`: names, value references, causality, units, start values) and an O(1)
//! lookup by value reference.
//!
//! The table is built from the core's tables (`Params::FIELDS`, `Model::outputs`,
//! `Nonlinear::FIELDS`) and the FMU's own ([`super::own`]) by the generator `fmu-gen` of the
//! workspace member `tools/` (package kingpin-tools), which also writes `modelDescription.xml`,
//! `include/kingpin_fmu.h`, `vr.rs` and the documentation from it. The library does not depend
//! on the generator: it only reads the data the generator wrote.
//!
//! Value references are frozen: the generator takes each one from the append-only list
//! `modelDescription/value_references.txt` (name, type, VR of every variable ever shipped), never
//! from a position in a table (`tests/core/value_references.rs`).
#![allow(non_snake_case, non_camel_case_types)]

use crate::model::{Model, Params};

pub use super::variable::{Binding, Causality, Initial, VarType, Variability, Variable};

/// The compiled-in table (`table_gen::TABLE`, written by `fmu-gen write`), sorted by value
/// reference. Static data, so that the library holds no heap memory of its own (nothing is left
/// behind when a host unloads it). kingpin-tools' drift test checks that it is what the
/// generator builds from the model.
pub fn table() -> &'static [Variable] {
    &super::table_gen::TABLE
}

/// The model of the default parameter set.
pub fn default_model() -> Model {
    Model::new(&Params::default()).expect("the default parameter set is valid")
}

/// Looks a variable up by value reference and type.
pub fn find(ty: VarType, vr: u32) -> Option<&'static Variable> {
    Lookup::get().find(ty, vr)
}

/// O(1) value-reference lookup: a dense index over 0..=max vr into the table.
#[derive(Debug, Clone, Copy)]
pub struct Lookup {
    table: &'static [Variable],
    index: &'static [u16],
}

impl Lookup {
    pub fn get() -> Lookup {
        Lookup {
            table: table(),
            index: &super::table_gen::INDEX,
        }
    }

    #[inline]
    pub fn find(&self, ty: VarType, vr: u32) -> Option<&'static Variable> {
        let i = *self.index.get(vr as usize)?;
        self.table.get(i as usize).filter(|v| v.ty == ty)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_and_references_are_unique() {
        let t = table();
        let names: HashSet<_> = t.iter().map(|v| &*v.name).collect();
        let vrs: HashSet<_> = t.iter().map(|v| v.vr).collect();
        assert_eq!(names.len(), t.len());
        assert_eq!(vrs.len(), t.len());
    }

    #[test]
    fn issue_variable_names_are_all_present() {
        let names: HashSet<_> = table().iter().map(|v| v.name.clone()).collect();
        let mut want: Vec<String> = "m_S m_T I_S I_T L_1S L_S2 L_23 L_SB L_B4 L_4T L_T5 L_56 l_op g v \
            road_source road_class S_d0 Omega_0 w L_min L_max f_max seed df mode F F_total \
            z_1 z_2 z_T z_S alpha_S alpha_T z_B F_stat sigma_F F_max F_min"
            .split_whitespace()
            .map(String::from)
            .collect();
        for i in 1..=6 {
            for pat in [
                "m_1{}",
                "k_{}",
                "k_1{}",
                "c_{}",
                "c_1{}",
                "zeta_{}",
                "road_{}",
                "u_{}",
                "u_1{}",
                "z_1{}",
                "der(z_1{})",
            ] {
                want.push(pat.replace("{}", &i.to_string()));
            }
        }
        for i in 1..=9 {
            want.push(format!("f_{i}"));
        }
        for n in ["der(z_1)", "der(z_2)", "der(z_T)"] {
            want.push(n.into());
        }
        for w in &want {
            assert!(names.contains(w.as_str()), "variable {w} is missing");
        }
    }

    #[test]
    fn references_follow_the_documented_bases() {
        let by_name = |n: &str| table().iter().find(|v| v.name == n).unwrap().vr;
        assert_eq!(by_name("zeta_1"), 1);
        assert_eq!(by_name("F"), 100);
        assert_eq!(by_name("F_total"), 200);
        assert_eq!(by_name("f_1"), 301);
        assert_eq!(by_name("F_min"), 313);
        assert_eq!(by_name("DEL_dirlik"), 314);
        assert_eq!(by_name("df"), 1101);
        assert_eq!(by_name("k_SN"), 1102);
        assert_eq!(by_name("N_ref"), 1103);
        assert_eq!(by_name("T_DEL"), 1104);
        assert_eq!(by_name("m_S"), 1000);
        assert_eq!(by_name("f_max"), 1100);
        assert_eq!(by_name("road_source"), 2000);
        assert_eq!(by_name("mode"), 2003);
    }
}
