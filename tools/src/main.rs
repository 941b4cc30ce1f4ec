//! `fmu-gen`: writes or checks the committed generated files of the FMU, and writes its
//! documentation page.
//!
//!   fmu-gen write        regenerate modelDescription/modelDescription.xml, include/kingpin_fmu.h,
//!                        src/fmi/table_gen.rs, src/fmi/vr.rs; append new variables to
//!                        modelDescription/value_references.txt (their frozen VRs)
//!   fmu-gen check        exit 1 if any committed file differs from the code, or a variable is
//!                        missing from the frozen list
//!   fmu-gen doc PATH [FIGURE.svg ..]
//!                        write documentation/index.html to PATH, with the given SVG files
//!                        (`kingpin plot` writes them) inline, captioned by their file names
//!   fmu-gen hf SPEED F1,F2,..   print the core's H_F(i·2πf) at speed SPEED [m/s] as CSV
//!                        (f_hz,re,im): the reference the FMU's sine-response test compares with
use kingpin_tools::{codegen, doc_html, frozen};
use std::path::Path;
use std::process::ExitCode;

/// The documentation page with the SVG files `svgs` inline.
fn doc(path: &str, svgs: &[&str]) -> Result<(), String> {
    let figures = svgs
        .iter()
        .map(|f| {
            let text = std::fs::read_to_string(f).map_err(|e| format!("{f}: {e}"))?;
            let name = Path::new(f)
                .file_name()
                .map_or(f.to_string(), |n| n.to_string_lossy().into_owned());
            doc_html::Figure::new(&name, &text)
        })
        .collect::<Result<Vec<_>, String>>()?;
    std::fs::write(path, doc_html::index_html_with_figures(&figures)).map_err(|e| format!("{path}: {e}"))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = codegen::repo_root();
    match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["write"] => match codegen::write(&root) {
            Ok(written) => {
                for path in written {
                    println!("wrote {path}");
                    if path == frozen::PATH {
                        println!("note: new variables were appended to {path} (their frozen VRs): commit it");
                    }
                }
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("fmu-gen: {e}");
                ExitCode::from(2)
            }
        },
        ["check"] => match codegen::check(&root) {
            Ok(stale) if stale.is_empty() => ExitCode::SUCCESS,
            Ok(stale) => {
                for path in stale {
                    eprintln!(
                        "fmu-gen: {path} differs from what the code generates (run `cargo run -p kingpin-tools --bin fmu-gen -- write`)"
                    );
                }
                ExitCode::from(1)
            }
            Err(e) => {
                eprintln!("fmu-gen: {e}");
                ExitCode::from(1)
            }
        },
        ["doc", path, ref svgs @ ..] => match doc(path, svgs) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("fmu-gen: {e}");
                ExitCode::from(2)
            }
        },
        ["hf", speed, freqs] => match hf(speed, freqs) {
            Ok(text) => {
                print!("{text}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("fmu-gen: {e}");
                ExitCode::from(2)
            }
        },
        _ => {
            eprintln!("usage: fmu-gen write | check | doc PATH [FIGURE.svg ..] | hf SPEED F1,F2,..");
            ExitCode::from(2)
        }
    }
}

/// The spectral core's transmittance of F (default parameters), eq. (62).
fn hf(speed: &str, freqs: &str) -> Result<String, String> {
    use kingpin::model::Params;
    use kingpin::spectral::{Spectral, SpectralOptions};
    let v: f64 = speed
        .parse()
        .map_err(|_| format!("speed {speed:?} is not a number"))?;
    let spectral = Spectral::new(
        &Params {
            v,
            ..Params::default()
        },
        SpectralOptions::default(),
    )
    .map_err(|e| e.to_string())?;
    let mut s = String::from("f_hz,re,im\n");
    for f in freqs.split(',') {
        let f: f64 = f
            .trim()
            .parse()
            .map_err(|_| format!("frequency {f:?} is not a number"))?;
        let h = spectral.h_F(2.0 * std::f64::consts::PI * f, v);
        s.push_str(&format!("{f},{:e},{:e}\n", h.re, h.im));
    }
    Ok(s)
}
