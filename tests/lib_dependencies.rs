//! The library (rlib and the cdylib FMU binary) depends on none of the command line's crates
//! (the argument parser and the file readers belong to the workspace member `cli/` only) and
//! none of the generator's (the XML writer belongs to `tools/`, package kingpin-tools) and none
//! of the Python package's (PyO3 and rust-numpy belong to `python/`, package kingpin-python).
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

/// Crates of the generator `fmu-gen` (modelDescription.xml, the C header): not in the FMU binary.
const GENERATOR_ONLY: [&str; 2] = ["quick-xml", "cbindgen"];

#[test]
fn the_library_has_no_generator_dependency() {
    let lib = normal_dependencies("kingpin");
    for name in GENERATOR_ONLY {
        assert!(
            !lib.iter().any(|d| d == name),
            "the kingpin library (the FMU's cdylib) depends on {name}: {lib:?}"
        );
    }
}

/// Crates of the Python package (the extension module kingpin._kingpin): neither in the FMU
/// binary nor in the CLI.
const PYTHON_ONLY: [&str; 6] = [
    "pyo3",
    "pyo3-ffi",
    "pyo3-macros",
    "pyo3-build-config",
    "numpy",
    "ndarray",
];

#[test]
fn the_library_and_the_cli_have_no_python_dependency() {
    for package in ["kingpin", "kingpin-cli"] {
        let deps = normal_dependencies(package);
        for name in PYTHON_ONLY {
            assert!(
                !deps.iter().any(|d| d == name),
                "{package} (the FMU's cdylib or the CLI) depends on {name}: {deps:?}"
            );
        }
    }
}

#[test]
fn the_check_sees_the_python_dependencies_where_they_are() {
    // The same query on the Python package finds PyO3 and rust-numpy, so the check above can fail.
    let py = normal_dependencies("kingpin-python");
    for name in ["kingpin", "kingpin-cli", "pyo3", "numpy"] {
        assert!(py.iter().any(|d| d == name), "{name} not in {py:?}");
    }
}

#[test]
fn the_library_has_no_build_script_and_no_build_dependency() {
    // The C header is written by fmu-gen, not generated at build time (cbindgen, build.rs).
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    assert!(!root.join("build.rs").exists(), "build.rs is back");
    let out = Command::new(env!("CARGO"))
        .args([
            "tree", "--locked", "-e", "build", "--prefix", "none", "--format", "{p}", "-p", "kingpin",
        ])
        .current_dir(root)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let packages: Vec<&str> = text.lines().filter_map(|l| l.split_whitespace().next()).collect();
    assert_eq!(packages, ["kingpin"], "build dependencies of kingpin: {text}");
}

#[test]
fn the_check_sees_the_generator_dependencies_where_they_are() {
    // The same query on the generator finds the XML writer, so the check above can fail.
    let tools = normal_dependencies("kingpin-tools");
    for name in ["kingpin", "quick-xml"] {
        assert!(tools.iter().any(|d| d == name), "{name} not in {tools:?}");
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
