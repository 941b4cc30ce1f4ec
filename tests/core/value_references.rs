//! Frozen value references: `modelDescription/value_references.txt` lists every variable the
//! FMU has ever shipped (name, type, VR) and is append-only. The compiled-in table must agree
//! with it, no VR may serve two names, and no committed line may change (git history).
use kingpin::fmi::variables::{self, VarType};
use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

const LIST: &str = "modelDescription/value_references.txt";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The data lines (name, type, vr) of a version of the list, with their line numbers.
fn parse(text: &str, what: &str) -> Vec<(usize, String, String, u32)> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .map(|(i, l)| {
            let f: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(f.len(), 3, "{what}:{}: expected `name type vr`: {l:?}", i + 1);
            let vr = f[2]
                .parse()
                .unwrap_or_else(|_| panic!("{what}:{}: VR {:?} is not a number", i + 1, f[2]));
            (i + 1, f[0].to_string(), f[1].to_string(), vr)
        })
        .collect()
}

fn committed() -> Vec<(usize, String, String, u32)> {
    let text = std::fs::read_to_string(root().join(LIST)).unwrap_or_else(|e| panic!("{LIST}: {e}"));
    parse(&text, LIST)
}

fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

#[test]
fn every_variable_of_the_table_has_its_listed_vr() {
    let list: HashMap<String, (String, u32)> = committed()
        .into_iter()
        .map(|(_, n, t, vr)| (n, (t, vr)))
        .collect();
    for v in variables::table() {
        let ty = type_name(v.ty);
        match list.get(&*v.name) {
            None => panic!(
                "{} ({ty}, VR {}) is missing from {LIST}: append it (`cargo run -p kingpin-tools --bin \
                 fmu-gen -- write` appends new variables with the next VR of their group) and commit \
                 the list; a shipped line is never removed (restore `{} {ty} {}`)",
                v.name, v.vr, v.name, v.vr
            ),
            Some((t, vr)) => {
                assert_eq!(
                    t, ty,
                    "{} was shipped as {t}; a variable never changes its type",
                    v.name
                );
                assert_eq!(
                    *vr, v.vr,
                    "the VR of {} changed from {vr} (shipped, {LIST}) to {}: a shipped VR never changes",
                    v.name, v.vr
                );
            }
        }
    }
}

#[test]
fn no_vr_serves_two_names() {
    let mut by_type: HashMap<(String, u32), String> = HashMap::new();
    let mut any: HashMap<u32, String> = HashMap::new();
    let mut names: HashMap<String, usize> = HashMap::new();
    for (line, name, ty, vr) in committed() {
        if let Some(first) = names.insert(name.clone(), line) {
            panic!("{LIST}:{line}: {name} is listed twice (first on line {first})");
        }
        if let Some(other) = by_type.insert((ty.clone(), vr), name.clone()) {
            panic!("{LIST}:{line}: {ty} VR {vr} of {name} is already {other}'s: a VR is never reused");
        }
        // FMI 3.0 wants VRs unique across all types; the groups keep them apart.
        if let Some(other) = any.insert(vr, name.clone()) {
            panic!("{LIST}:{line}: VR {vr} of {name} is already {other}'s (another type): FMI 3.0 needs it unique");
        }
    }
}

#[test]
fn the_list_only_ever_grew() {
    // Every committed version of the list is a prefix (in data lines) of the current one.
    let git = |args: &[&str]| {
        Command::new("git")
            .args(args)
            .current_dir(root())
            .output()
            .ok()
            .filter(|o| o.status.success())
    };
    let Some(log) = git(&["log", "--format=%H", "--", LIST]) else {
        // Only outside a git checkout (a source tarball); CI always runs in one.
        assert!(
            std::env::var_os("CI").is_none(),
            "CI: git history of {LIST} not readable"
        );
        eprintln!("note: not a git checkout: the append-only history check of {LIST} did not run");
        return;
    };
    let now = committed();
    for commit in String::from_utf8(log.stdout).unwrap().lines() {
        let old = git(&["show", &format!("{commit}:{LIST}")]).expect("git show of a listed commit");
        let old = parse(
            &String::from_utf8(old.stdout).unwrap(),
            &format!("{commit}:{LIST}"),
        );
        for (i, (line, name, ty, vr)) in old.iter().enumerate() {
            let cur = now.get(i).map(|(_, n, t, v)| (n, t, v));
            assert!(
                cur == Some((name, ty, vr)),
                "{LIST} is append-only: commit {commit} has `{name} {ty} {vr}` (line {line}) as data line {}, \
                 now {cur:?}; restore it and append new variables at the end",
                i + 1
            );
        }
    }
}

/// FMI 3 declares the independent variable `time` at its own VR, outside the table: it is
/// listed, so that no variable is ever given that VR.
#[test]
fn the_fmi3_time_vr_is_frozen() {
    let listed: Vec<_> = committed()
        .into_iter()
        .filter(|(_, name, _, _)| name == "time")
        .collect();
    assert_eq!(listed.len(), 1, "{LIST} lists `time` once: {listed:?}");
    assert_eq!(listed[0].3, kingpin::fmi::fmi3::TIME_VR, "{LIST}:{}", listed[0].0);
    assert!(!variables::table()
        .iter()
        .any(|v| v.vr == kingpin::fmi::fmi3::TIME_VR));
}
