//! Frozen value references: `modelDescription/value_references.txt`, the append-only list of
//! every variable the FMU has ever shipped (name, FMI type, value reference).
//!
//! A VR is part of the FMU's interface: rig software compiles `include/kingpin_fmu.h` in, SSP
//! files and importers store it. So it never comes from a position in a table (a body
//! parameter added at the end of its block would shift S_d0 ... L_max): [`assign`] takes each
//! variable's VR from the list, and gives a variable the list does not hold yet the next VR of
//! its group, appended to the list. Lines are never edited or removed; a retired variable keeps
//! its line, so its VR is never handed out again (`tests/core/value_references.rs` checks all this
//! against the compiled table and the file's git history).

use crate::table::{Draft, Group};
use kingpin::fmi::variables::{VarType, Variable};

pub const PATH: &str = "modelDescription/value_references.txt";

/// The comment block a new list starts with.
pub const HEADER: &str = "\
# Value references of every variable the TractorSemitrailer FMU has ever shipped.
# APPEND-ONLY: never edit or remove a line. A VR is the interface rig software compiles in
# (include/kingpin_fmu.h); a retired variable keeps its line so that its VR is not reused.
# `fmu-gen write` appends new variables (the next VR of their group); commit the new lines.
# Checked by tests/core/value_references.rs (a changed, reused or missing VR fails).
#
# name type vr
";

/// One line of the list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    pub name: String,
    pub ty: VarType,
    pub vr: u32,
}

fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

/// The list as read from its file: the entries and the text (new lines are appended to it).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct List {
    pub entries: Vec<Entry>,
    pub text: String,
}

impl List {
    /// Parses the file's text; an error names the line.
    pub fn parse(text: &str) -> Result<List, String> {
        let mut entries: Vec<Entry> = Vec::new();
        for (i, line) in text.lines().enumerate() {
            let at = || format!("{PATH}:{}", i + 1);
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let f: Vec<&str> = line.split_whitespace().collect();
            let [name, ty, vr] = f[..] else {
                return Err(format!("{}: expected `name type vr`, found {line:?}", at()));
            };
            let ty = match ty {
                "Real" => VarType::Real,
                "Integer" => VarType::Integer,
                "Boolean" => VarType::Boolean,
                _ => return Err(format!("{}: type {ty:?} is not Real, Integer or Boolean", at())),
            };
            let vr: u32 = vr
                .parse()
                .map_err(|_| format!("{}: value reference {vr:?} is not a number", at()))?;
            if let Some(e) = entries.iter().find(|e| e.name == name) {
                return Err(format!(
                    "{}: {name} is listed twice (first with VR {})",
                    at(),
                    e.vr
                ));
            }
            if let Some(e) = entries.iter().find(|e| e.vr == vr) {
                return Err(format!("{}: VR {vr} of {name} is already {}'s", at(), e.name));
            }
            entries.push(Entry {
                name: name.to_string(),
                ty,
                vr,
            });
        }
        Ok(List {
            entries,
            text: text.to_string(),
        })
    }

    /// The entry of `name`.
    pub fn get(&self, name: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.name == name)
    }

    /// The VR a new variable of `group` gets: one past the largest VR the list holds in the
    /// group (retired ones included), or the group's first.
    pub fn next_in(&self, group: Group) -> Result<u32, String> {
        let next = self
            .entries
            .iter()
            .map(|e| e.vr)
            .filter(|vr| (group.first..group.end).contains(vr))
            .max()
            .map_or(group.first, |m| m + 1);
        if next >= group.end {
            return Err(format!(
                "the group of {} ({}..{}) is full",
                group.name,
                group.first,
                group.end - 1
            ));
        }
        Ok(next)
    }

    fn append(&mut self, name: &str, ty: VarType, vr: u32) {
        if !self.text.is_empty() && !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        self.text.push_str(&format!("{name} {} {vr}\n", type_name(ty)));
        self.entries.push(Entry {
            name: name.to_string(),
            ty,
            vr,
        });
    }
}

/// Gives every draft its frozen VR and returns the table sorted by VR. A variable the list does
/// not hold gets the next VR of its group and is appended to `list` (when `append` is false,
/// that is an error instead, telling to run `fmu-gen write`). A listed name with another type
/// is an error: a shipped variable cannot change its type (give it a new name).
pub fn assign(drafts: Vec<Draft>, list: &mut List, append: bool) -> Result<Vec<Variable>, String> {
    let mut table = Vec::with_capacity(drafts.len());
    for Draft { group, mut var } in drafts {
        match list.get(&var.name) {
            Some(e) if e.ty != var.ty => {
                return Err(format!(
                    "{} is listed in {PATH} as {} (VR {}) but the table makes it {}: a shipped \
                     variable keeps its type; give the new one another name",
                    var.name,
                    type_name(e.ty),
                    e.vr,
                    type_name(var.ty)
                ))
            }
            Some(e) => var.vr = e.vr,
            None => {
                let vr = list.next_in(group)?;
                if !append {
                    return Err(format!(
                        "{} ({}) is not in {PATH}: run `cargo run -p kingpin-tools --bin fmu-gen -- write`, \
                         which appends `{} {} {vr}`, and commit the list",
                        var.name,
                        type_name(var.ty),
                        var.name,
                        type_name(var.ty)
                    ));
                }
                list.append(&var.name, var.ty, vr);
                var.vr = vr;
            }
        }
        table.push(var);
    }
    table.sort_by_key(|v| v.vr);
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{group, UNASSIGNED};
    use kingpin::fmi::variables::{Binding, Causality, Variability};
    use std::borrow::Cow;

    fn draft(name: &'static str, group: Group, ty: VarType) -> Draft {
        Draft {
            group,
            var: Variable {
                name: Cow::Borrowed(name),
                vr: UNASSIGNED,
                ty,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: None,
                unit: None,
                display_unit: None,
                start: None,
                min: None,
                max: None,
                description: Cow::Borrowed(""),
                binding: Binding::S_d0,
            },
        }
    }

    fn list(text: &str) -> List {
        List::parse(&format!("{HEADER}{text}")).unwrap()
    }

    fn vrs(t: &[Variable]) -> Vec<(&str, u32)> {
        t.iter().map(|v| (&*v.name, v.vr)).collect()
    }

    #[test]
    fn a_parameter_added_inside_its_block_shifts_nothing() {
        // The hazard of positional VRs: a new body parameter before S_d0 ... L_max.
        let mut l = list("m_S Real 1000\nL_56 Real 1001\nS_d0 Real 1002\nL_max Real 1003\n");
        let p = group::PARAM;
        let drafts = ["m_S", "L_56", "m_new", "S_d0", "L_max"].map(|n| draft(n, p, VarType::Real));
        let t = assign(drafts.to_vec(), &mut l, true).unwrap();
        assert_eq!(
            vrs(&t),
            [
                ("m_S", 1000),
                ("L_56", 1001),
                ("S_d0", 1002),
                ("L_max", 1003),
                ("m_new", 1004)
            ]
        );
        assert!(
            l.text.ends_with("L_max Real 1003\nm_new Real 1004\n"),
            "{}",
            l.text
        );
        // Appending is idempotent: the second run finds it listed.
        let again = assign(drafts.to_vec(), &mut l.clone(), false).unwrap();
        assert_eq!(again, t);
    }

    #[test]
    fn a_retired_vr_is_never_handed_out_again() {
        // F_old (201) is no longer in the table; the new FMU output gets 202, not 201.
        let mut l = list("F_total Real 200\nF_old Real 201\n");
        let t = assign(
            vec![
                draft("F_total", group::FMU_OUTPUT, VarType::Real),
                draft("F_new", group::FMU_OUTPUT, VarType::Real),
            ],
            &mut l,
            true,
        )
        .unwrap();
        assert_eq!(vrs(&t), [("F_total", 200), ("F_new", 202)]);
    }

    #[test]
    fn an_empty_group_starts_at_its_first_vr_and_a_full_one_is_an_error() {
        let mut l = list("zeta_1 Real 1\n");
        let t = assign(vec![draft("f_1", group::CALCULATED, VarType::Real)], &mut l, true).unwrap();
        assert_eq!(vrs(&t), [("f_1", 301)]);
        let mut l = list("last Real 99\n");
        let e = assign(vec![draft("x", group::INPUT, VarType::Real)], &mut l, true).unwrap_err();
        assert!(e.contains("inputs") && e.contains("full"), "{e}");
    }

    #[test]
    fn without_append_a_missing_variable_names_the_line_to_add() {
        let mut l = list("m_S Real 1000\n");
        let e = assign(vec![draft("m_X", group::PARAM, VarType::Real)], &mut l, false).unwrap_err();
        assert!(
            e.contains("m_X Real 1001") && e.contains("fmu-gen -- write"),
            "{e}"
        );
        assert_eq!(l.entries.len(), 1);
    }

    #[test]
    fn a_shipped_name_cannot_change_its_type() {
        let mut l = list("seed Integer 2002\n");
        let e = assign(vec![draft("seed", group::FMU_PARAM, VarType::Real)], &mut l, true).unwrap_err();
        assert!(
            e.contains("seed") && e.contains("Integer") && e.contains("another name"),
            "{e}"
        );
    }

    #[test]
    fn bad_lists_are_refused_with_the_line() {
        for (text, want) in [
            ("a Real\n", "expected `name type vr`"),
            ("a Bool 3\n", "not Real, Integer or Boolean"),
            ("a Real x\n", "not a number"),
            ("a Real 1\na Integer 2\n", "listed twice"),
            ("a Real 1\nb Integer 1\n", "already a's"),
        ] {
            let e = List::parse(text).unwrap_err();
            assert!(e.contains(want) && e.contains(PATH), "{text:?}: {e}");
        }
        let e = List::parse("# c\na Real 1\nb Real 1\n").unwrap_err();
        assert!(e.contains(":3:"), "{e}");
    }
}
