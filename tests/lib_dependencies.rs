//! The library (rlib and the cdylib FMU binary) depends on none of the command line's crates:
//! the argument parser and the file readers belong to the workspace member `cli/` only.
use std::process::Command;

/// The names of the packages in the normal (non-dev, non-build) dependency tree of `package`.
fn normal_dependencies(package: &str) -> Vec<String> {
    let out = Command::new(env!("CARGO"))
        .args(["tree", "--locked", "-e", "normal", "--prefix", "none"])
        .args(["--format", "{p}", "-p", package])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "cargo tree -p {package}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut names: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect();
    names.sort();
    names.dedup();
    names
}

const CLI_ONLY: [&str; 11] = [
    "clap",
    "clap_builder",
    "clap_derive",
    "toml",
    "serde",
    "strsim",
    // `kingpin plot` only: the FMU draws no pictures (its documentation gets the CLI's SVGs).
    "plotters",
    "plotters-bitmap",
    "plotters-svg",
    "ab_glyph",
    "png",
];

/// Crates that look up fonts on the system (fontconfig and friends): none anywhere, so the
/// figures cannot depend on what a machine has installed.
const SYSTEM_FONT_CRATES: [&str; 5] = [
    "font-kit",
    "yeslogic-fontconfig-sys",
    "servo-fontconfig",
    "servo-fontconfig-sys",
    "dwrote",
];

#[test]
fn the_library_has_no_cli_dependency() {
    let lib = normal_dependencies("kingpin");
    assert!(lib.contains(&"nalgebra".to_string()), "{lib:?}");
    for name in CLI_ONLY {
        assert!(
            !lib.iter().any(|d| d == name),
            "the kingpin library depends on {name}: {lib:?}"
        );
    }
}

#[test]
fn the_check_sees_the_cli_dependencies_where_they_are() {
    // The same query on the CLI package finds its parser, so the check above can fail.
    let cli = normal_dependencies("kingpin-cli");
    for name in ["kingpin", "clap", "plotters", "ab_glyph"] {
        assert!(cli.iter().any(|d| d == name), "{name} not in {cli:?}");
    }
}

#[test]
fn nothing_reads_system_fonts() {
    for package in ["kingpin", "kingpin-cli"] {
        let deps = normal_dependencies(package);
        for name in SYSTEM_FONT_CRATES {
            assert!(
                !deps.iter().any(|d| d == name),
                "{package} depends on {name}: {deps:?}"
            );
        }
    }
}
