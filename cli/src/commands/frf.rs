//! `kingpin frf`: the H1 estimate of a rig's frequency response matrix from a drive and the
//! response it gave, with the multiple coherence of every response.
use crate::rig::{parse_names, read, same_grid, select, Names};
use clap::Args;
use kingpin::io::atomic::stage;
use kingpin::io::frf::write_frf;
use kingpin::rig::frf::{h1, Frf, FrfChannel, DEFAULT_SEGMENT};
use std::fmt::Write as _;
use std::path::PathBuf;

/// H1 frequency response matrix of a rig from a drive and its response (docs/rig.md)
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "Welch cross-spectra (periodic Hann window, 50 % overlap, each segment's mean \
                  removed), H1 = S_yx S_xx^-1 per frequency for as many or more responses than \
                  drives, and the multiple coherence of each response. DRIVE and RESPONSE are \
                  RPC III (.rsp, .tim, .drv) or CSV (t,NAME,...) of one sample rate and length. \
                  The .frf file is text (docs/rig.md, \"The .frf format\")."
)]
pub struct FrfArgs {
    /// The drive played on the rig (e.g. from `kingpin noise`)
    #[arg(long, value_name = "FILE")]
    pub drive: PathBuf,
    /// The response the rig gave to it
    #[arg(long, value_name = "FILE")]
    pub response: PathBuf,
    /// The drive channels, comma-separated [default: every channel of --drive]
    #[arg(long = "drive-channels", value_name = "NAMES", value_parser = parse_names)]
    pub drive_channels: Option<Names>,
    /// The response channels, comma-separated [default: every channel of --response]
    #[arg(long = "response-channels", value_name = "NAMES", value_parser = parse_names)]
    pub response_channels: Option<Names>,
    /// Welch segment length in points (even; the resolution is 1/(N dt) Hz)
    #[arg(long = "segment-points", value_name = "N", default_value_t = DEFAULT_SEGMENT as i64, allow_negative_numbers = true)]
    pub segment_points: i64,
    /// The .frf file to write
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: PathBuf,
    /// Also write the FRF as CSV for plotting: f, then |H| and its phase in degrees per
    /// response and drive, then the coherence per response
    #[arg(long = "csv-out", value_name = "FILE")]
    pub csv_out: Option<PathBuf>,
}

/// The CSV export of `frf`.
pub fn frf_csv(frf: &Frf) -> String {
    let mut s = String::from("f");
    for r in &frf.responses {
        for d in &frf.drives {
            let _ = write!(s, ",mag:{}/{},phase_deg:{}/{}", r.name, d.name, r.name, d.name);
        }
    }
    for r in &frf.responses {
        let _ = write!(s, ",coh:{}", r.name);
    }
    s.push('\n');
    for k in 0..frf.freqs.len() {
        let _ = write!(s, "{:?}", frf.freqs[k]);
        for i in 0..frf.responses.len() {
            for j in 0..frf.drives.len() {
                let z = frf.h[k][(i, j)];
                let _ = write!(s, ",{:?},{:?}", z.norm(), z.arg().to_degrees());
            }
        }
        for g in &frf.coherence[k] {
            let _ = write!(s, ",{g:?}");
        }
        s.push('\n');
    }
    s
}

pub fn frf(o: &FrfArgs) -> Result<String, String> {
    if o.segment_points < 4 || o.segment_points % 2 != 0 {
        return Err(format!(
            "--segment-points: {} is not an even number of points >= 4",
            o.segment_points
        ));
    }
    let segment = o.segment_points as usize;
    let drive = read("--drive", &o.drive)?;
    let response = read("--response", &o.response)?;
    same_grid("--drive", &drive, "--response", &response)?;
    let di = select("--drive", &drive, o.drive_channels.as_deref())?;
    let ri = select("--response", &response, o.response_channels.as_deref())?;
    if segment > drive.len() {
        return Err(format!(
            "--segment-points: {segment} points is longer than the {} points of {}",
            drive.len(),
            drive.file
        ));
    }
    let chans = |s: &kingpin::io::signals::Signals, idx: &[usize]| -> Vec<FrfChannel> {
        idx.iter()
            .map(|&i| FrfChannel {
                name: s.names[i].clone(),
                units: s.units[i].clone(),
            })
            .collect()
    };
    let x: Vec<&[f64]> = di.iter().map(|&i| drive.values[i].as_slice()).collect();
    let y: Vec<&[f64]> = ri.iter().map(|&i| response.values[i].as_slice()).collect();
    let frf = h1(
        &x,
        chans(&drive, &di),
        &y,
        chans(&response, &ri),
        drive.dt,
        segment,
    )
    .map_err(|e| format!("--drive: {}: {e}", drive.file))?;
    // Both files complete before either is renamed.
    let csv = o
        .csv_out
        .as_ref()
        .map(|p| {
            stage(p, |w| std::io::Write::write_all(w, frf_csv(&frf).as_bytes())).map_err(|e| {
                format!(
                    "--csv-out: {}: cannot write: {}",
                    p.display(),
                    e.into_error(|e| e)
                )
            })
        })
        .transpose()?;
    write_frf(&o.output, &frf)?;
    if let Some(s) = csv {
        let p = s.path().to_path_buf();
        s.commit()
            .map_err(|e| format!("--csv-out: {}: cannot write: {e}", p.display()))?;
    }
    let mut out = String::new();
    let names = |c: &[FrfChannel]| c.iter().map(|c| c.name.clone()).collect::<Vec<_>>().join(", ");
    let _ = writeln!(
        out,
        "wrote {} (FRF H1, {} drives: {}; {} responses: {}): {} frequencies every {} Hz, {} averages of {} points, band {} .. {} Hz",
        o.output.display(),
        frf.drives.len(),
        names(&frf.drives),
        frf.responses.len(),
        names(&frf.responses),
        frf.freqs.len(),
        frf.freqs[1],
        frf.averages,
        frf.segment,
        frf.band.0,
        frf.band.1
    );
    let _ = writeln!(
        out,
        "{:<16} {:>14} {:>14}",
        "response", "mean_coh_band", "min_coh_band"
    );
    for (i, r) in frf.responses.iter().enumerate() {
        let band: Vec<f64> = (0..frf.freqs.len())
            .filter(|&k| frf.in_band(k))
            .map(|k| frf.coherence[k][i])
            .collect();
        let mean = band.iter().sum::<f64>() / band.len().max(1) as f64;
        let min = band.iter().cloned().fold(f64::INFINITY, f64::min);
        let _ = writeln!(out, "{:<16} {:>14.6} {:>14.6}", r.name, mean, min);
    }
    if let Some(p) = &o.csv_out {
        let _ = writeln!(out, "wrote {} (CSV, f, |H|, phase, coherence)", p.display());
    }
    Ok(out)
}
