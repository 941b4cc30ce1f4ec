//! `fmu-gen`: writes or checks the committed generated files of the FMU, and writes its
//! documentation page.
//!
//!   fmu-gen write        regenerate modelDescription.xml, src/fmi/table_gen.rs, src/fmi/vr.rs,
//!                        include/kingpin_fmu.h
//!   fmu-gen check        exit 1 if any committed file differs from the code
//!   fmu-gen doc PATH [FIGURE.svg ..]
//!                        write documentation/index.html to PATH, with the given SVG files
//!                        (`kingpin plot` writes them) inline, captioned by their file names
//!   fmu-gen hf SPEED F1,F2,..   print the core's H_F(i·2πf) at speed SPEED [m/s] as CSV
//!                        (f_hz,re,im): the reference the FMU's sine-response test compares with
use kingpin::fmi::{codegen, doc_html};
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
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["write"] => {
            for (path, content) in codegen::expected() {
                let full = root.join(path);
                let old = std::fs::read_to_string(&full).unwrap_or_default();
                if old != content {
                    if let Err(e) = std::fs::write(&full, &content) {
                        eprintln!("fmu-gen: {}: {e}", full.display());
                        return ExitCode::from(2);
                    }
                    println!("wrote {path}");
                    if path == codegen::VR_PATH || path == codegen::XML_PATH {
                        println!("note: {path} changed; rebuild and run `fmu-gen write` again to refresh the header");
                    }
                }
            }
            ExitCode::SUCCESS
        }
        ["check"] => {
            let mut ok = true;
            for (path, content) in codegen::expected() {
                if std::fs::read_to_string(root.join(path)).ok().as_deref() != Some(content.as_str()) {
                    eprintln!("fmu-gen: {path} differs from what the code generates (run `cargo run --bin fmu-gen -- write`)");
                    ok = false;
                }
            }
            if ok {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            }
        }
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
