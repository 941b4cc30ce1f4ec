//! Runs the `kingpin` binary of this build: (exit code, stdout, stderr).
//!
//! The binary belongs to the workspace member `cli/` (package kingpin-cli), so Cargo gives this
//! package no `CARGO_BIN_EXE_kingpin`. It lives in the same target directory and profile as this
//! test executable (`target/<profile>/deps/<test>` → `target/<profile>/kingpin`); the first call
//! brings it up to date with `cargo build` (a no-op check when `cargo test` built it already).
#![allow(dead_code)]
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The path of the up-to-date `kingpin` binary of this build profile.
pub fn kingpin_exe() -> &'static Path {
    static EXE: OnceLock<PathBuf> = OnceLock::new();
    EXE.get_or_init(|| {
        let test = std::env::current_exe().unwrap();
        let profile_dir = test.parent().and_then(Path::parent).unwrap().to_path_buf();
        let target_dir = profile_dir.parent().unwrap();
        let profile = match profile_dir.file_name().unwrap().to_str().unwrap() {
            "debug" => "dev",
            other => other,
        };
        let status = Command::new(env!("CARGO"))
            .args([
                "build",
                "--quiet",
                "--locked",
                "-p",
                "kingpin-cli",
                "--bin",
                "kingpin",
            ])
            .args(["--profile", profile])
            .env("CARGO_TARGET_DIR", target_dir)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .status()
            .expect("cannot run cargo to build the kingpin binary");
        assert!(status.success(), "cargo build -p kingpin-cli failed");
        let exe = profile_dir.join(format!("kingpin{}", std::env::consts::EXE_SUFFIX));
        assert!(exe.exists(), "{} is missing after the build", exe.display());
        exe
    })
}

pub fn kingpin(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(kingpin_exe()).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}
