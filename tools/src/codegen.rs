//! The committed generated files and the check that they match the code. One
//! `fmu-gen write` regenerates all of them from one table:
//!
//! - `modelDescription/modelDescription.xml` (FMI 2.0, [`crate::fmi2_xml`]),
//! - `include/kingpin_fmu.h` (the C header, [`crate::header`]),
//! - `src/fmi/table_gen.rs` (table, index and GUID compiled into the library) and
//!   `src/fmi/vr.rs` (Rust constants, [`crate::rust_source`]),
//! - `modelDescription/value_references.txt` (new variables appended, [`crate::frozen`]).
//!
//! An FMI 3.0 model description is one more writer over the same [`Generated::table`].

use crate::{fmi2_xml, fmi3_xml, frozen, header, rust_source, table};
use kingpin::fmi::variables::{self, Variable};
use std::path::{Path, PathBuf};

/// The repository root (the parent of `tools/`).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tools/ is inside the repository")
        .to_path_buf()
}

/// Everything `fmu-gen write` produces.
#[derive(Debug, Clone)]
pub struct Generated {
    /// The variable table with frozen VRs, sorted by VR.
    pub table: Vec<Variable>,
    pub guid: String,
    /// (path relative to the root, content) of every generated file.
    pub files: Vec<(&'static str, String)>,
}

/// Builds the table and every generated file, reading the frozen list under `root`. With
/// `append`, a variable the list lacks is appended to it (the list is one of the files);
/// without, that is an error telling to run `fmu-gen write`.
pub fn generate(root: &Path, append: bool) -> Result<Generated, String> {
    let list_path = root.join(frozen::PATH);
    let text = std::fs::read_to_string(&list_path).map_err(|e| {
        format!(
            "{}: {e} (the frozen value references are required; it is committed)",
            list_path.display()
        )
    })?;
    let mut list = frozen::List::parse(&text)?;
    let model = variables::default_model();
    let table = frozen::assign(table::build(&model), &mut list, append)?;
    let (guid, xml) = fmi2_xml::generate(&table, &model);
    let files = vec![
        (fmi2_xml::PATH, xml),
        (fmi3_xml::PATH, fmi3_xml::generate(&table, &model, &guid)),
        (header::PATH, header::header(&table, &guid)),
        (rust_source::TABLE_PATH, rust_source::table_source(&table, &guid)),
        (rust_source::VR_PATH, rust_source::vr_source(&table)),
        (frozen::PATH, list.text),
    ];
    Ok(Generated { table, guid, files })
}

/// The generated files under `root` that differ from what the code generates (empty: no drift).
/// An error when the table cannot be built (e.g. a variable missing from the frozen list).
pub fn check(root: &Path) -> Result<Vec<&'static str>, String> {
    let g = generate(root, false)?;
    Ok(g.files
        .into_iter()
        .filter(|(path, content)| std::fs::read_to_string(root.join(path)).ok().as_deref() != Some(content))
        .map(|(path, _)| path)
        .collect())
}

/// Writes every generated file under `root` that changed; returns their paths.
pub fn write(root: &Path) -> Result<Vec<&'static str>, String> {
    let g = generate(root, true)?;
    let mut written = Vec::new();
    for (path, content) in g.files {
        let full = root.join(path);
        if std::fs::read_to_string(&full).ok().as_deref() != Some(content.as_str()) {
            std::fs::write(&full, &content).map_err(|e| format!("{}: {e}", full.display()))?;
            written.push(path);
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rust_source::{c_name, index_of};
    use std::collections::HashSet;

    const RUN: &str = "run `cargo run -p kingpin-tools --bin fmu-gen -- write` and commit";

    #[test]
    fn committed_generated_files_match_the_code() {
        let stale = check(&repo_root()).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            stale.is_empty(),
            "{stale:?} differ from what the code generates: {RUN}"
        );
    }

    /// A scratch copy of the generated files (they are all `check` reads).
    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("kingpin-tools-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        for (path, content) in generate(&repo_root(), false).unwrap().files {
            let full = dir.join(path);
            std::fs::create_dir_all(full.parent().unwrap()).unwrap();
            std::fs::write(full, content).unwrap();
        }
        dir
    }

    #[test]
    fn the_check_fails_on_drift_and_write_repairs_it() {
        let dir = scratch("drift");
        assert_eq!(check(&dir).unwrap(), Vec::<&str>::new());
        for path in [
            fmi2_xml::PATH,
            header::PATH,
            rust_source::TABLE_PATH,
            rust_source::VR_PATH,
        ] {
            let full = dir.join(path);
            let text = std::fs::read_to_string(&full).unwrap();
            std::fs::write(&full, text.replacen("1", "2", 1)).unwrap();
            assert_eq!(check(&dir).unwrap(), [path], "an edit of {path} is drift");
            assert_eq!(write(&dir).unwrap(), [path]);
            assert_eq!(check(&dir).unwrap(), Vec::<&str>::new());
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_variable_missing_from_the_frozen_list_fails_the_check_and_write_appends_it() {
        let dir = scratch("missing");
        let list = dir.join(frozen::PATH);
        let text = std::fs::read_to_string(&list).unwrap();
        // Drop m_T's line: as if m_T were a new parameter.
        let dropped: String = text
            .lines()
            .filter(|l| !l.starts_with("m_T "))
            .map(|l| format!("{l}\n"))
            .collect();
        assert_ne!(dropped, text);
        std::fs::write(&list, &dropped).unwrap();
        let e = check(&dir).unwrap_err();
        assert!(e.contains("m_T") && e.contains("fmu-gen -- write"), "{e}");
        write(&dir).unwrap();
        let after = std::fs::read_to_string(&list).unwrap();
        assert!(after.starts_with(&dropped), "write only appends");
        // One past the largest model-parameter VR of the list; no other variable moves.
        let largest = frozen::List::parse(&dropped)
            .unwrap()
            .entries
            .iter()
            .map(|e| e.vr)
            .filter(|vr| (1000..1100).contains(vr))
            .max()
            .unwrap();
        assert_eq!(&after[dropped.len()..], format!("m_T Real {}\n", largest + 1));
        assert_eq!(check(&dir).unwrap(), Vec::<&str>::new());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn compiled_in_table_is_the_built_table() {
        // Field by field, so that a stale table_gen.rs names the variable that differs.
        let g = generate(&repo_root(), false).unwrap();
        assert_eq!(variables::table().len(), g.table.len());
        for (a, b) in variables::table().iter().zip(&g.table) {
            assert_eq!(a, b, "{RUN}");
        }
        assert_eq!(&kingpin::fmi::table_gen::INDEX[..], &index_of(&g.table)[..]);
        assert_eq!(kingpin::fmi::model_description::guid(), g.guid, "{RUN}");
    }

    #[test]
    fn the_header_holds_only_defines_for_every_vr_the_guid_and_the_identifier() {
        let g = generate(&repo_root(), false).unwrap();
        let h = &g.files.iter().find(|(p, _)| *p == header::PATH).unwrap().1;
        // Outside comments, every line is a preprocessor directive of the include guard or a #define.
        let mut in_comment = false;
        let mut macros = HashSet::new();
        for line in h.lines() {
            let t = line.trim();
            let code = if in_comment || t.starts_with("/*") || t.starts_with('*') {
                in_comment = !t.ends_with("*/");
                ""
            } else {
                t
            };
            if code.is_empty() {
                continue;
            }
            let words: Vec<&str> = code.split_whitespace().collect();
            match words[0] {
                "#define" => assert!(macros.insert(words[1].to_string()), "{} defined twice", words[1]),
                "#ifndef" | "#endif" => {}
                _ => panic!("not a #define: {line:?}"),
            }
        }
        let mut want: HashSet<String> = g.table.iter().map(|v| c_name(&v.name)).collect();
        assert_eq!(want.len(), g.table.len(), "two variables share a C name");
        for v in &g.table {
            assert!(
                h.contains(&format!("\n#define {} {}\n", c_name(&v.name), v.vr)),
                "{}",
                v.name
            );
        }
        want.extend(["KINGPIN_FMU_H", "KINGPIN_MODEL_IDENTIFIER", "KINGPIN_GUID"].map(String::from));
        assert_eq!(macros, want);
        assert!(h.contains(&format!("#define KINGPIN_GUID \"{}\"\n", g.guid)));
        assert!(h.contains("#define KINGPIN_MODEL_IDENTIFIER \"TractorSemitrailer\"\n"));
    }

    #[test]
    fn the_document_carries_the_guid_it_is_the_hash_of() {
        let g = generate(&repo_root(), false).unwrap();
        let xml = &g.files[0].1;
        assert!(xml.contains(&format!("guid=\"{}\"", g.guid)));
        let draft = xml.replace(&g.guid, crate::description::GUID_PLACEHOLDER);
        assert_eq!(crate::description::guid_of(&draft), g.guid);
    }

    #[test]
    fn only_the_forward_speed_is_displayed_in_km_per_h() {
        let g = generate(&repo_root(), false).unwrap();
        let shown: Vec<&str> = g
            .table
            .iter()
            .filter(|v| v.display_unit.is_some())
            .map(|v| &*v.name)
            .collect();
        assert_eq!(shown, ["v"]);
        let v = g.table.iter().find(|v| v.name == "v").unwrap();
        assert_eq!((v.unit, v.display_unit), (Some("m/s"), Some("km/h")));
        // The vertical velocities share the unit, not the display unit.
        let der = g.table.iter().find(|v| v.name == "der(z_14)").unwrap();
        assert_eq!((der.unit, der.display_unit), (Some("m/s"), None));
    }
}
