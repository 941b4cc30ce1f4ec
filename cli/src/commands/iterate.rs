//! `kingpin iterate`: one step of the drive iteration of a rig (MTS RPC's loop): the first drive
//! from the inverse FRF and the target, or the next one from the last drive and its response.
use crate::output::{self, TimeHistoryArgs};
use crate::plot::{self, CurvePanel};
use crate::rig::{parse_names, read, same_dt, same_grid, Columns, Names};
use clap::Args;
use kingpin::io::atomic::{stage, Staged};
use kingpin::io::frf::read_frf;
use kingpin::io::rpc3::ChannelInfo;
use kingpin::io::signals::Signals;
use kingpin::rig::frf::Frf;
use kingpin::rig::inverse::{inverse_bins, InverseFilter, DEFAULT_BETA};
use kingpin::rig::iteration::{damage_ratio, peak, rms_error_ratio, update, DEFAULT_GAIN};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One step of the drive iteration of a rig towards a target response (docs/rig.md)
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "Without --drive and --response: the first drive d_1 = H+ target. With them \
                  (the last drive d_k and the response r_k the rig gave to it): d_(k+1) = d_k + \
                  G H+ (target - r_k). H+ = (H^H H + lambda I)^-1 H^H per frequency of the FRF, \
                  lambda from the coherence (docs/rig.md), zero outside the FRF's band, applied \
                  by overlap-add FFT filtering. Target channels are the FRF's responses, by \
                  name; the drive gets the FRF's drive names and the sample interval of the \
                  target. Prints per response channel the RMS error over the target's RMS \
                  about its mean and the rainflow damage ratio response/target, and per drive \
                  channel its peak against --limit. A drive over a limit is not written without \
                  --force."
)]
pub struct IterateArgs {
    /// The rig's FRF (`kingpin frf`)
    #[arg(long, value_name = "FILE")]
    pub frf: PathBuf,
    /// The target response (RPC III or CSV)
    #[arg(long, value_name = "FILE")]
    pub target: PathBuf,
    /// The last drive d_k played on the rig (with --response)
    #[arg(long, value_name = "FILE", requires = "response")]
    pub drive: Option<PathBuf>,
    /// The response r_k the rig gave to --drive
    #[arg(long, value_name = "FILE", requires = "drive")]
    pub response: Option<PathBuf>,
    /// The response channels iterated on, comma-separated [default: every response of the FRF]
    #[arg(long = "response-channels", value_name = "NAMES", value_parser = parse_names)]
    pub response_channels: Option<Names>,
    /// Gain G of the correction (0 < G <= 1)
    #[arg(long, value_name = "G", default_value_t = DEFAULT_GAIN, allow_negative_numbers = true)]
    pub gain: f64,
    /// Regularization factor beta of lambda (docs/rig.md; 0: the plain least-squares inverse)
    #[arg(long, value_name = "BETA", default_value_t = DEFAULT_BETA, allow_negative_numbers = true)]
    pub reg: f64,
    /// The largest |value| a drive channel may take, in its unit; repeatable
    #[arg(long, value_name = "CHANNEL=VALUE", value_parser = parse_limit)]
    pub limit: Vec<Limit>,
    /// Measure the error and the damage ratio from this time on, in s: a rig starts at rest,
    /// and a target recorded in motion cannot be met while the vehicle settles (the correction
    /// still uses the whole signal)
    #[arg(long, value_name = "S", default_value_t = 0.0, allow_negative_numbers = true)]
    pub settle: f64,
    /// Slope k of the S-N line N dF^k = C of the damage ratio
    #[arg(long, value_name = "K", default_value_t = kingpin::fatigue::DEFAULT_K, allow_negative_numbers = true)]
    pub k: f64,
    /// Append this iteration's row to this CSV (iteration, RMS error ratios, damage ratios,
    /// drive peaks), created with its header if missing
    #[arg(long, value_name = "FILE")]
    pub history: Option<PathBuf>,
    /// Draw the error per iteration (from --history), the target against the last response
    /// and the FRF with its coherence into this directory (PNG and SVG)
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// The next drive: RPC III for .rsp, .tim or .drv, else CSV (via FILE.partial, renamed
    /// when complete)
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: PathBuf,
    /// RPC III with DATA_TYPE FLOATING_POINT instead of 16-bit integers
    #[arg(long = "rpc-float")]
    pub rpc_float: bool,
    /// Write the drive even where a channel exceeds its --limit (or the file would be over 1 GB)
    #[arg(long)]
    pub force: bool,
}

/// `--limit CHANNEL=VALUE`.
#[derive(Debug, Clone, PartialEq)]
pub struct Limit {
    pub channel: String,
    pub value: f64,
}

fn parse_limit(s: &str) -> Result<Limit, String> {
    let Some((c, v)) = s.rsplit_once('=') else {
        return Err(format!("{s:?} is not CHANNEL=VALUE"));
    };
    match v.trim().parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 && !c.trim().is_empty() => Ok(Limit {
            channel: c.trim().to_string(),
            value: x,
        }),
        _ => Err(format!("{s:?} is not CHANNEL=VALUE with a VALUE > 0")),
    }
}

/// What one call measured and computed.
struct Step {
    iteration: usize,
    /// Per response channel used: (RMS error ratio, damage ratio), with a response only.
    measures: Option<Vec<(f64, f64)>>,
    peaks: Vec<f64>,
}

pub fn iterate(o: &IterateArgs) -> Result<String, String> {
    if !(o.gain.is_finite() && o.gain > 0.0 && o.gain <= 1.0) {
        return Err(format!("--gain: {} is not a gain 0 < G <= 1", o.gain));
    }
    if !(o.reg.is_finite() && o.reg >= 0.0) {
        return Err(format!("--reg: {} is not a factor >= 0", o.reg));
    }
    if !(o.k.is_finite() && o.k > 0.0) {
        return Err(format!("--k: {} is not a slope > 0", o.k));
    }
    let out_args = TimeHistoryArgs {
        output: o.output.clone(),
        format: None,
        rpc_float: o.rpc_float,
        force: o.force,
    };
    out_args.format()?;
    let frf = read_frf(&o.frf).map_err(|e| format!("--frf: {e}"))?;
    let frf_file = o.frf.display().to_string();
    for l in &o.limit {
        if !frf.drives.iter().any(|d| d.name == l.channel) {
            return Err(format!(
                "--limit: {} is no drive channel of {frf_file} (it has {})",
                l.channel,
                frf.drives
                    .iter()
                    .map(|d| d.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    }
    let rows: Vec<usize> = match &o.response_channels {
        None => (0..frf.responses.len()).collect(),
        Some(names) => names
            .iter()
            .map(|n| {
                frf.response_index(n)
                    .ok_or_else(|| format!("--response-channels: {n} is no response channel of {frf_file}"))
            })
            .collect::<Result<_, _>>()?,
    };
    let names: Vec<String> = rows.iter().map(|&i| frf.responses[i].name.clone()).collect();
    let target = read("--target", &o.target)?;
    let ti = channels_of("--target", &target, &names)?;
    if !same_dt(target.dt, frf.dt) {
        return Err(format!(
            "--target: {}: sampled every {} s, the FRF {frf_file} every {} s: one sample rate is needed",
            target.file, target.dt, frf.dt
        ));
    }
    let n = target.len();
    // The first sample of the comparison window (docs/rig.md, "--settle").
    let from = if o.settle.is_finite() && o.settle >= 0.0 {
        (o.settle / target.dt - 1e-9).ceil() as usize
    } else {
        return Err(format!("--settle: {} is not a time >= 0 in s", o.settle));
    };
    if from + 2 > n {
        return Err(format!(
            "--settle: {} s leaves fewer than 2 samples of the target {} ({} s long)",
            o.settle,
            target.file,
            n as f64 * target.dt
        ));
    }
    let bins = inverse_bins(&frf, &rows, o.reg).map_err(|e| format!("--frf: {frf_file}: {e}"))?;
    let filter = InverseFilter::new(&bins, frf.segment);
    let drive_names: Vec<String> = frf.drives.iter().map(|d| d.name.clone()).collect();
    let t: Vec<&[f64]> = ti.iter().map(|&i| target.values[i].as_slice()).collect();

    let (next, measures, response) = match (&o.drive, &o.response) {
        (Some(dp), Some(rp)) => {
            let drive = read("--drive", dp)?;
            let response = read("--response", rp)?;
            same_grid("--drive", &drive, "--response", &response)?;
            same_grid("--target", &target, "--response", &response)?;
            let di = channels_of("--drive", &drive, &drive_names)?;
            let ri = channels_of("--response", &response, &names)?;
            let r: Vec<&[f64]> = ri.iter().map(|&i| response.values[i].as_slice()).collect();
            let e: Vec<Vec<f64>> = t
                .iter()
                .zip(&r)
                .map(|(a, b)| a.iter().zip(b.iter()).map(|(x, y)| x - y).collect())
                .collect();
            let e_refs: Vec<&[f64]> = e.iter().map(Vec::as_slice).collect();
            let c = filter.apply(&e_refs);
            let d: Vec<Vec<f64>> = di.iter().map(|&i| drive.values[i].clone()).collect();
            let mut m = Vec::with_capacity(names.len());
            for (k, name) in names.iter().enumerate() {
                let err = rms_error_ratio(&t[k][from..], &r[k][from..])
                    .map_err(|e| format!("--target: {}: channel {name}: {e}", target.file))?;
                let dmg = damage_ratio(&t[k][from..], &r[k][from..], o.k)
                    .map_err(|e| format!("--target: {}: channel {name}: {e}", target.file))?;
                m.push((err, dmg));
            }
            let rv: Vec<Vec<f64>> = r.iter().map(|x| x.to_vec()).collect();
            (update(&d, &c, o.gain), Some(m), Some(rv))
        }
        _ => (filter.apply(&t), None, None),
    };
    for (name, x) in drive_names.iter().zip(&next) {
        if x.iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "--frf: {frf_file}: the drive channel {name} came out not a number"
            ));
        }
    }
    let peaks: Vec<f64> = next.iter().map(|x| peak(x)).collect();
    let over: Vec<String> = o
        .limit
        .iter()
        .filter_map(|l| {
            let j = drive_names.iter().position(|d| *d == l.channel)?;
            (peaks[j] > l.value).then(|| format!("{} peak {} > {}", l.channel, sig(peaks[j]), l.value))
        })
        .collect();
    if !over.is_empty() && !o.force {
        return Err(format!(
            "--limit: drive channel {}; nothing written (--force writes it anyway, or lower --gain)",
            over.join(", drive channel ")
        ));
    }

    // The history's row and the figures, staged before the drive is written.
    let (history_text, iteration, past) = match &o.history {
        Some(p) => history_rows(p, &names, &drive_names)?,
        None => (None, 0, Vec::new()),
    };
    let step = Step {
        iteration,
        measures,
        peaks,
    };
    let mut staged: Vec<Staged> = Vec::new();
    if let Some(p) = &o.history {
        let text = append_row(history_text, &names, &drive_names, &step, &o.output);
        staged.push(
            stage(p, |w| std::io::Write::write_all(w, text.as_bytes())).map_err(|e| {
                format!(
                    "--history: {}: cannot write: {}",
                    p.display(),
                    e.into_error(|e| e)
                )
            })?,
        );
    }
    let mut plot_files = Vec::new();
    let mut created_dir = None;
    if let Some(dir) = &o.plot {
        let mut errors = past;
        if let Some(m) = &step.measures {
            errors.push((step.iteration, m.iter().map(|x| x.0).collect()));
        }
        let figs = figures(&frf, &rows, &names, &target, &ti, response.as_deref(), &errors);
        for f in &figs {
            let r = plot::render(f, plot::DEFAULT_SIZE).map_err(|e| format!("--plot: {e}"))?;
            plot_files.push((format!("{}.png", r.name), r.png));
            plot_files.push((format!("{}.svg", r.name), r.svg.into_bytes()));
        }
        // The directory is created only now, after every check.
        let created = plot::prepare_out_dir(dir).map_err(|e| e.replacen("--out", "--plot", 1))?;
        if created {
            created_dir = Some(dir.clone());
        }
        for (name, bytes) in &plot_files {
            let path = dir.join(name);
            match stage(&path, |w| std::io::Write::write_all(w, bytes)) {
                Ok(s) => staged.push(s),
                Err(e) => {
                    drop(std::mem::take(&mut staged));
                    if created {
                        let _ = std::fs::remove_dir(dir);
                    }
                    return Err(format!(
                        "--plot: cannot write {}: {}",
                        path.display(),
                        e.into_error(|e| e)
                    ));
                }
            }
        }
    }
    let info: Vec<ChannelInfo> = frf
        .drives
        .iter()
        .map(|d| ChannelInfo::new(&d.name, &d.units))
        .collect();
    let mut cols = Columns::new(info, target.dt, next);
    let written = match output::write("iterate", &out_args, &mut cols, "--target") {
        Ok(w) => w,
        Err(e) => {
            // The staged files go first, then the directory this run created.
            drop(staged);
            if let Some(dir) = created_dir {
                let _ = std::fs::remove_dir(dir);
            }
            return Err(e);
        }
    };
    for s in staged {
        let p = s.path().display().to_string();
        s.commit().map_err(|e| format!("{p}: cannot write: {e}"))?;
    }
    let _ = n;
    Ok(report(o, &step, &names, &drive_names, &written.summary()))
}

/// The indices of `names` in `s`, in that order.
fn channels_of(flag: &str, s: &Signals, names: &[String]) -> Result<Vec<usize>, String> {
    names
        .iter()
        .map(|n| s.index(n).map_err(|e| format!("{flag}: {e}")))
        .collect()
}

/// A number in 6 significant digits.
fn sig(x: f64) -> String {
    format!("{x:.6e}")
        .parse::<f64>()
        .map_or_else(|_| x.to_string(), |v| v.to_string())
}

/// `iteration K: ` when --history numbers the iterations, else nothing.
fn iteration_label(o: &IterateArgs, s: &Step) -> String {
    if o.history.is_some() {
        format!("iteration {}: ", s.iteration)
    } else {
        String::new()
    }
}

fn report(o: &IterateArgs, s: &Step, names: &[String], drives: &[String], wrote: &str) -> String {
    let mut out = String::new();
    match &s.measures {
        Some(m) => {
            let _ = writeln!(
                out,
                "{}response {} to drive {}, target {}, gain {}{}",
                iteration_label(o, s),
                o.response
                    .as_deref()
                    .map_or(String::new(), |p| p.display().to_string()),
                o.drive
                    .as_deref()
                    .map_or(String::new(), |p| p.display().to_string()),
                o.target.display(),
                o.gain,
                if o.settle > 0.0 {
                    format!(", compared from t = {} s", o.settle)
                } else {
                    String::new()
                }
            );
            let _ = writeln!(
                out,
                "{:<16} {:>18} {:>18}",
                "channel",
                "rms_error/target",
                format!("damage_ratio(k={})", o.k)
            );
            for (name, (e, d)) in names.iter().zip(m) {
                let _ = writeln!(out, "{:<16} {:>18.6} {:>18.6}", name, e, d);
            }
        }
        None => {
            let _ = writeln!(
                out,
                "{}first drive H+ target from {}, target {}",
                iteration_label(o, s),
                o.frf.display(),
                o.target.display()
            );
        }
    }
    let _ = writeln!(out, "{:<16} {:>18} {:>18}", "drive", "peak", "limit");
    for (d, p) in drives.iter().zip(&s.peaks) {
        let limit = o
            .limit
            .iter()
            .find(|l| l.channel == *d)
            .map_or("-".to_string(), |l| {
                format!("{}{}", l.value, if *p > l.value { " EXCEEDED" } else { "" })
            });
        let _ = writeln!(out, "{:<16} {:>18.6e} {:>18}", d, p, limit);
    }
    let _ = writeln!(out, "{wrote}");
    out
}

fn history_header(names: &[String], drives: &[String]) -> String {
    let mut h = String::from("iteration,drive_out,rms_error_max");
    for n in names {
        let _ = write!(h, ",rms_error:{n}");
    }
    for n in names {
        let _ = write!(h, ",damage_ratio:{n}");
    }
    for d in drives {
        let _ = write!(h, ",peak:{d}");
    }
    h
}

/// The history so far: its text (None when new), the next iteration number, and the RMS error
/// ratios of its rows.
#[allow(clippy::type_complexity)]
fn history_rows(
    path: &Path,
    names: &[String],
    drives: &[String],
) -> Result<(Option<String>, usize, Vec<(usize, Vec<f64>)>), String> {
    let file = path.display().to_string();
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok((None, 0, Vec::new())),
        Err(e) => return Err(format!("--history: {file}: cannot read: {e}")),
    };
    let header = history_header(names, drives);
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    match lines.next() {
        Some((_, h)) if h.trim_end() == header => {}
        _ => {
            return Err(format!(
                "--history: {file}:1: its header is not that of these channels ({header})"
            ))
        }
    }
    let mut past = Vec::new();
    let mut count = 0;
    for (i, line) in lines {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 3 + 2 * names.len() + drives.len() {
            return Err(format!(
                "--history: {file}:{}: not the header's number of fields",
                i + 1
            ));
        }
        let it: usize = f[0].trim().parse().map_err(|_| {
            format!(
                "--history: {file}:{}: {:?} is not an iteration number",
                i + 1,
                f[0]
            )
        })?;
        let errs: Option<Vec<f64>> = f[3..3 + names.len()]
            .iter()
            .map(|v| v.trim().parse().ok())
            .collect();
        if let Some(e) = errs {
            past.push((it, e));
        }
        count += 1;
    }
    Ok((Some(text), count, past))
}

fn append_row(text: Option<String>, names: &[String], drives: &[String], s: &Step, out: &Path) -> String {
    let mut t = text.unwrap_or_else(|| format!("{}\n", history_header(names, drives)));
    if !t.ends_with('\n') {
        t.push('\n');
    }
    let _ = write!(
        t,
        "{},{}",
        s.iteration,
        out.display().to_string().replace(',', "_")
    );
    match &s.measures {
        Some(m) => {
            let max = m.iter().map(|x| x.0).fold(0.0, f64::max);
            let _ = write!(t, ",{max:?}");
            for x in m {
                let _ = write!(t, ",{:?}", x.0);
            }
            for x in m {
                let _ = write!(t, ",{:?}", x.1);
            }
        }
        None => {
            t.push_str(&",".repeat(1 + 2 * names.len()));
        }
    }
    for p in &s.peaks {
        let _ = write!(t, ",{p:?}");
    }
    t.push('\n');
    t
}

/// At most this many panels of responses in one figure.
const MAX_PANELS: usize = 4;
/// Seconds of target and response shown, from the middle of the signal.
const RESPONSE_SECONDS: f64 = 5.0;

fn figures(
    frf: &Frf,
    rows: &[usize],
    names: &[String],
    target: &Signals,
    ti: &[usize],
    response: Option<&[Vec<f64>]>,
    errors: &[(usize, Vec<f64>)],
) -> Vec<plot::Figure> {
    let mut figs = Vec::new();
    if !errors.is_empty() {
        let last = errors.iter().map(|e| e.0).max().unwrap_or(1).max(1) as f64;
        let curves = names
            .iter()
            .enumerate()
            .map(|(c, n)| (n.clone(), errors.iter().map(|(k, e)| (*k as f64, e[c])).collect()))
            .collect();
        figs.push(plot::curves_figure(
            "iterate_error",
            "Drive iteration: RMS error over the target's RMS per iteration".into(),
            vec![CurvePanel {
                x_label: "iteration".into(),
                x_range: (0.0, last),
                x_log: false,
                y_label: "rms error / rms target [-]".into(),
                y_range: None,
                y_log: true,
                curves,
                note: None,
            }],
        ));
    }
    if let Some(r) = response {
        let n = target.len();
        let w = ((RESPONSE_SECONDS / target.dt) as usize).min(n);
        let a = (n - w) / 2;
        let panels = names
            .iter()
            .enumerate()
            .take(MAX_PANELS)
            .map(|(c, name)| {
                let pts = |x: &[f64]| {
                    (a..a + w)
                        .map(|j| (j as f64 * target.dt, x[j]))
                        .collect::<Vec<_>>()
                };
                CurvePanel {
                    x_label: "t [s]".into(),
                    x_range: (a as f64 * target.dt, (a + w) as f64 * target.dt),
                    x_log: false,
                    y_label: format!("{name} [{}]", {
                        let u = &target.units[ti[c]];
                        if u.is_empty() {
                            frf.responses[rows[c]].units.clone()
                        } else {
                            u.clone()
                        }
                    }),
                    y_range: None,
                    y_log: false,
                    curves: vec![
                        ("target".into(), pts(&target.values[ti[c]])),
                        ("response".into(), pts(&r[c])),
                    ],
                    note: None,
                }
            })
            .collect();
        figs.push(plot::curves_figure(
            "iterate_response",
            "Drive iteration: target and last response".into(),
            panels,
        ));
    }
    let f_hi = (frf.band.1 * 1.25).min(*frf.freqs.last().unwrap_or(&1.0));
    let ks: Vec<usize> = (1..frf.freqs.len()).filter(|&k| frf.freqs[k] <= f_hi).collect();
    let unit = |u: &str| {
        if u.is_empty() {
            "-".to_string()
        } else {
            u.to_string()
        }
    };
    // One panel per response; the curves (one per drive) are named in the first panel's legend.
    let panels: Vec<CurvePanel> = rows
        .iter()
        .take(MAX_PANELS)
        .map(|&i| CurvePanel {
            x_label: "f [Hz]".into(),
            x_range: (0.0, f_hi),
            x_log: false,
            y_label: format!(
                "|H| of {} [{}/{}]",
                frf.responses[i].name,
                unit(&frf.responses[i].units),
                unit(&frf.drives[0].units)
            ),
            y_range: None,
            y_log: true,
            curves: frf
                .drives
                .iter()
                .enumerate()
                .map(|(j, d)| {
                    (
                        format!("from {}", d.name),
                        ks.iter()
                            .map(|&k| (frf.freqs[k], frf.h[k][(i, j)].norm()))
                            .collect(),
                    )
                })
                .collect(),
            note: None,
        })
        .collect();
    figs.push(plot::curves_figure(
        "iterate_frf",
        format!(
            "Rig FRF |H| (H1, {} averages), band {:.2} .. {:.2} Hz",
            frf.averages, frf.band.0, frf.band.1
        ),
        panels,
    ));
    figs.push(plot::curves_figure(
        "iterate_coherence",
        "Rig FRF: multiple coherence of each response".into(),
        vec![CurvePanel {
            x_label: "f [Hz]".into(),
            x_range: (0.0, f_hi),
            x_log: false,
            y_label: "coherence [-]".into(),
            y_range: Some((0.0, 1.05)),
            y_log: false,
            curves: rows
                .iter()
                .map(|&i| {
                    (
                        frf.responses[i].name.clone(),
                        ks.iter().map(|&k| (frf.freqs[k], frf.coherence[k][i])).collect(),
                    )
                })
                .collect(),
            note: None,
        }],
    ));
    figs
}
