//! `kingpin compress`: damage-preserving test compression (fatigue editing) of a time
//! history, CSV or RPC III, with the core's `compress` module.
use clap::Args;
use kingpin::compress::{Analysis, CompressError, CompressOptions, Compressed};
use kingpin::io::atomic::{atomic_write, AtomicError};
use kingpin::io::rpc3::{self, ChannelInfo, DataType, TimeType, WriteOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The header keyword of an RPC III output that records the compression.
pub const COMMENT_KEY: &str = "COMMENT";
/// The header keyword (per channel n) of the reference sums n·dF^k an RPC III output keeps.
pub const REFERENCE_KEY: &str = "COMPRESS_REF.CHAN_";

/// Shortens a time history by removing its least damaging windows (fatigue editing)
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "IN and OUT are both CSV (a header line with a time column t and named channels, \
                  uniform t) or both RPC III (.rsp, .tim, .drv). Windows of --window s are cut at \
                  the same instants on every channel, at the upward mean crossings of the first \
                  --channel (else its turning points); the least damaging windows (rainflow, ASTM \
                  E1049-85, residue as half cycles, a cycle belongs to the window of its peak) are \
                  removed while a fresh count of the spliced output keeps >= --keep of sum n dF^k \
                  for every --k and every --channel. Kept windows stay in order, joined by a \
                  raised-cosine crossfade of --crossfade s on every channel whose steps and second \
                  differences stay within the input's. CSV out has the header of IN; RPC III out \
                  the channels, units, DELTA_T, data and time type of IN, a COMMENT and \
                  COMPRESS_REF.CHAN_n (the reference sums: compressing that file again measures \
                  --keep against the original). The report goes to stderr; --csv prints \
                  channel,k,reference,compressed,kept on stdout."
)]
pub struct CompressArgs {
    /// The time history to compress
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The compressed time history (written via OUT.partial, renamed when complete)
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: PathBuf,
    /// Criterion channels whose damage is kept, comma-separated [default: every channel but t]
    #[arg(long, value_name = "NAME", value_delimiter = ',')]
    pub channel: Vec<String>,
    /// Slopes k of the S-N line whose sum n dF^k is kept, comma-separated
    #[arg(
        long,
        value_name = "K,...",
        value_delimiter = ',',
        default_value = "3,5,8",
        allow_negative_numbers = true
    )]
    pub k: Vec<f64>,
    /// Fraction of the damage to keep, in (0, 1]
    #[arg(
        long,
        value_name = "FRACTION",
        default_value_t = 0.95,
        allow_negative_numbers = true
    )]
    pub keep: f64,
    /// Nominal window length in s
    #[arg(long, value_name = "S", default_value_t = 1.0, allow_negative_numbers = true)]
    pub window: f64,
    /// Length of the crossfade at a splice in s
    #[arg(long, value_name = "S", default_value_t = 0.05, allow_negative_numbers = true)]
    pub crossfade: f64,
    /// Print the damage kept per channel and k as CSV on stdout
    #[arg(long)]
    pub csv: bool,
    /// Also report the duration against the damage kept for keep = 0.80, 0.85, ..., 1.00
    #[arg(long)]
    pub curve: bool,
}

/// A time history read: channels (without t), their names and units, the step and how it was
/// stored.
pub struct History {
    pub names: Vec<String>,
    pub units: Vec<String>,
    pub channels: Vec<Vec<f64>>,
    pub dt: f64,
    pub kind: Kind,
}

/// How the history was stored, to write the output the same way.
pub enum Kind {
    Csv {
        header: String,
        /// Index of the t column among the columns.
        t_column: usize,
        t0: f64,
        /// Decimals of t in the file (None: shortest form).
        t_decimals: Option<usize>,
    },
    Rpc3 {
        data_type: DataType,
        time_type: TimeType,
        pts_per_frame: usize,
        frames_per_group: usize,
        header: Vec<(String, String)>,
    },
}

/// Reads IN.
pub fn read_history(path: &Path) -> Result<History, String> {
    if rpc3::is_rpc3_path(path) {
        read_rpc3(path)
    } else {
        read_csv(path)
    }
}

fn read_rpc3(path: &Path) -> Result<History, String> {
    let f = rpc3::read_file(path).map_err(|e| e.to_string())?;
    let time_type = match f.get("TIME_TYPE") {
        Some("DRIVE") => TimeType::Drive,
        _ => TimeType::Response,
    };
    let ppf = f.pts_per_frame.max(1);
    let fpg = if f.pts_per_group % ppf == 0 {
        (f.pts_per_group / ppf).max(1)
    } else {
        1
    };
    Ok(History {
        names: f.channels.iter().map(|c| c.name.clone()).collect(),
        units: f.channels.iter().map(|c| c.units.clone()).collect(),
        channels: f.channels.iter().map(|c| c.values.clone()).collect(),
        dt: f.delta_t,
        kind: Kind::Rpc3 {
            data_type: f.data_type,
            time_type,
            pts_per_frame: ppf,
            frames_per_group: fpg,
            header: f.header.clone(),
        },
    })
}

fn read_csv(path: &Path) -> Result<History, String> {
    let file = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{file}: cannot read: {e}"))?;
    let mut lines = text.lines().enumerate();
    let header = match lines.next() {
        Some((_, h)) if !h.trim().is_empty() => h.to_string(),
        _ => return Err(format!("{file}:1: the file is empty (a header line is expected)")),
    };
    let cols: Vec<String> = header
        .split(',')
        .map(|h| h.trim().trim_matches('"').to_string())
        .collect();
    let t_column = cols
        .iter()
        .position(|c| c == "t")
        .ok_or_else(|| format!("{file}:1: no time column t in the header {header:?}"))?;
    if cols.len() < 2 {
        return Err(format!("{file}:1: no channel besides t in the header {header:?}"));
    }
    let mut t = Vec::new();
    let mut channels: Vec<Vec<f64>> = vec![Vec::new(); cols.len() - 1];
    let mut t_decimals = None;
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let n = i + 1;
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != cols.len() {
            return Err(format!(
                "{file}:{n}: {} fields, the header has {}",
                fields.len(),
                cols.len()
            ));
        }
        let mut c = 0;
        for (j, field) in fields.iter().enumerate() {
            let field = field.trim();
            let x: f64 = field
                .parse()
                .map_err(|_| format!("{file}:{n}: column {}: {field:?} is not a number", cols[j]))?;
            if !x.is_finite() {
                return Err(format!(
                    "{file}:{n}: column {}: {field:?} is not a finite number",
                    cols[j]
                ));
            }
            if j == t_column {
                if t.is_empty() && !field.contains(['e', 'E']) {
                    t_decimals = Some(field.split_once('.').map_or(0, |(_, d)| d.len()));
                }
                t.push((x, n));
            } else {
                channels[c].push(x);
                c += 1;
            }
        }
    }
    if t.len() < 2 {
        return Err(format!(
            "{file}: {} rows of data; a time history needs at least 2",
            t.len()
        ));
    }
    let (t0, tn) = (t[0].0, t[t.len() - 1].0);
    let dt = (tn - t0) / (t.len() - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err(format!("{file}: t does not increase (t = {t0} .. {tn})"));
    }
    // Uniform to 1 % of a step (a rig's own software may print few decimals).
    for (i, &(ti, n)) in t.iter().enumerate() {
        let expected = t0 + i as f64 * dt;
        if (ti - expected).abs() > 0.01 * dt {
            return Err(format!(
                "{file}:{n}: t = {ti} is not on the uniform grid t0 + i*dt = {expected} (dt = {dt} s): the time steps are not uniform"
            ));
        }
    }
    let names: Vec<String> = cols
        .iter()
        .enumerate()
        .filter(|(j, _)| *j != t_column)
        .map(|(_, c)| c.clone())
        .collect();
    Ok(History {
        units: vec![String::new(); names.len()],
        names,
        channels,
        dt,
        kind: Kind::Csv {
            header,
            t_column,
            t0,
            t_decimals,
        },
    })
}

/// The reference sums recorded in an RPC III header by an earlier compression, merged with
/// the input's own where a channel or k is not recorded.
fn recorded_reference(
    h: &History,
    criteria: &[usize],
    ks: &[f64],
    own: &[Vec<f64>],
) -> Option<Vec<Vec<f64>>> {
    let Kind::Rpc3 { header, .. } = &h.kind else {
        return None;
    };
    let mut any = false;
    let mut reference = own.to_vec();
    for (ci, &c) in criteria.iter().enumerate() {
        let key = format!("{REFERENCE_KEY}{}", c + 1);
        let Some((_, v)) = header.iter().find(|(k, _)| *k == key) else {
            continue;
        };
        for pair in v.split_whitespace() {
            let Some((k, s)) = pair.split_once(':') else {
                continue;
            };
            let (Ok(k), Ok(s)) = (k.parse::<f64>(), s.parse::<f64>()) else {
                continue;
            };
            if let Some(j) = ks.iter().position(|&kk| kk == k) {
                if s.is_finite() && s >= 0.0 {
                    reference[ci][j] = s;
                    any = true;
                }
            }
        }
    }
    any.then_some(reference)
}

fn flag_error(e: CompressError, input: &Path, h: &History, window: usize) -> String {
    match e {
        CompressError::Option { name, message } => {
            let flag = match name {
                "window" => "--window",
                "crossfade" => "--crossfade",
                "k" => "--k",
                "keep" => "--keep",
                "channel" => "--channel",
                other => other,
            };
            format!("{flag}: {message}")
        }
        CompressError::NotFinite {
            channel,
            index,
            value,
        } => format!(
            "{}: channel {}, point {index}: {value} is not a finite number",
            input.display(),
            h.names[channel]
        ),
        CompressError::TooShort { samples, .. } => format!(
            "{}: {samples} points ({} s) are too short: at least two windows of --window ({} s) are needed",
            input.display(),
            samples as f64 * h.dt,
            window as f64 * h.dt
        ),
    }
}

/// The options in samples, the flags checked.
fn options(o: &CompressArgs, dt: f64) -> Result<CompressOptions, String> {
    if !(o.keep.is_finite() && o.keep > 0.0 && o.keep <= 1.0) {
        return Err(format!("--keep: {} must be within (0, 1]", o.keep));
    }
    if !(o.window.is_finite() && o.window > 0.0) {
        return Err(format!("--window: {} s must be a finite number > 0", o.window));
    }
    if !(o.crossfade.is_finite() && o.crossfade > 0.0) {
        return Err(format!(
            "--crossfade: {} s must be a finite number > 0",
            o.crossfade
        ));
    }
    let window = (o.window / dt).round();
    if window < 16.0 {
        return Err(format!(
            "--window: {} s is {window} steps of {dt} s; at least 16 are needed",
            o.window
        ));
    }
    let half = (0.5 * o.crossfade / dt).round().max(1.0);
    if 2.0 * half > (window / 8.0).floor() {
        return Err(format!(
            "--crossfade: {} s must be at most an eighth of --window ({} s)",
            o.crossfade, o.window
        ));
    }
    Ok(CompressOptions {
        window: window as usize,
        crossfade: 2 * half as usize,
        ks: o.k.clone(),
        keep: o.keep,
    })
}

/// Reads, compresses and writes; the report lines for stderr and the stdout text.
pub fn compress(o: &CompressArgs) -> Result<String, String> {
    if rpc3::is_rpc3_path(&o.input) != rpc3::is_rpc3_path(&o.output) {
        return Err(format!(
            "-o: {} and IN {} must both be RPC III (.rsp, .tim, .drv) or both CSV",
            o.output.display(),
            o.input.display()
        ));
    }
    // Where OUT goes must exist before anything is computed.
    let dir = match o.output.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !dir.is_dir() {
        return Err(format!(
            "{}: cannot write: no directory {}",
            o.output.display(),
            dir.display()
        ));
    }
    let h = read_history(&o.input)?;
    let opts = options(o, h.dt)?;
    let criteria: Vec<usize> = if o.channel.is_empty() {
        (0..h.names.len()).collect()
    } else {
        o.channel
            .iter()
            .map(|name| {
                h.names.iter().position(|n| n == name).ok_or_else(|| {
                    format!(
                        "--channel: no channel {name:?} in {} (channels: {})",
                        o.input.display(),
                        h.names.join(", ")
                    )
                })
            })
            .collect::<Result<_, _>>()?
    };
    let analysis =
        Analysis::new(&h.channels, &criteria, &opts).map_err(|e| flag_error(e, &o.input, &h, opts.window))?;
    let reference = recorded_reference(&h, &criteria, &opts.ks, analysis.own_sums());
    let c = analysis
        .compress(o.keep, reference.as_deref())
        .map_err(|e| flag_error(e, &o.input, &h, opts.window))?;
    write_history(&o.output, &h, &c, &criteria, &opts)?;
    report(o, &h, &c, &criteria, &opts);
    if o.curve {
        for i in 0..=4 {
            let keep = 0.80 + 0.05 * i as f64;
            let k = analysis
                .compress(keep.min(1.0), reference.as_deref())
                .map_err(|e| flag_error(e, &o.input, &h, opts.window))?;
            eprintln!(
                "kingpin compress: curve: keep {keep:.2}: {:.3} s (ratio {:.3}), damage kept {}",
                k.len() as f64 * h.dt,
                analysis.len() as f64 / k.len() as f64,
                worst_kept(&k)
            );
        }
    }
    let mut out = String::new();
    if o.csv {
        out.push_str("channel,k,reference,compressed,kept\n");
        let kept = c.kept_fraction();
        for (ci, &ch) in criteria.iter().enumerate() {
            for (j, k) in opts.ks.iter().enumerate() {
                out.push_str(&format!(
                    "{},{k},{},{},{}\n",
                    h.names[ch], c.reference[ci][j], c.sums[ci][j], kept[ci][j]
                ));
            }
        }
    }
    Ok(out)
}

/// The smallest damage fraction kept over channels and k.
fn worst_kept(c: &Compressed) -> String {
    let w = c
        .kept_fraction()
        .iter()
        .flatten()
        .copied()
        .fold(f64::INFINITY, f64::min);
    format!("{w:.4} (smallest over channels and k)")
}

fn report(o: &CompressArgs, h: &History, c: &Compressed, criteria: &[usize], opts: &CompressOptions) {
    let n_in = h.channels[0].len();
    let (t_in, t_out) = (n_in as f64 * h.dt, c.len() as f64 * h.dt);
    eprintln!(
        "kingpin compress: {}: {t_in:.3} s -> {t_out:.3} s (ratio {:.3}, {:.3} s saved), {} of {} windows kept, {} splices",
        o.input.display(),
        n_in as f64 / c.len() as f64,
        t_in - t_out,
        c.kept.len(),
        c.windows,
        c.splices.len()
    );
    let kept = c.kept_fraction();
    for (ci, &ch) in criteria.iter().enumerate() {
        let parts: Vec<String> = opts
            .ks
            .iter()
            .enumerate()
            .map(|(j, k)| format!("k={k} {:.4}", kept[ci][j]))
            .collect();
        eprintln!(
            "kingpin compress: damage kept: {}: {}",
            h.names[ch],
            parts.join(", ")
        );
    }
    for (ch, name) in h.names.iter().enumerate() {
        eprintln!(
            "kingpin compress: splices: {name}: largest |dx| {:.6e} (the input's largest step {:.6e}), largest |d2x| {:.6e} (input {:.6e})",
            c.splice_step[ch], c.input_step[ch], c.splice_step2[ch], c.input_step2[ch]
        );
    }
}

fn write_history(
    path: &Path,
    h: &History,
    c: &Compressed,
    criteria: &[usize],
    opts: &CompressOptions,
) -> Result<(), String> {
    let n = c.len();
    match &h.kind {
        Kind::Csv {
            header,
            t_column,
            t0,
            t_decimals,
        } => atomic_write(path, |w| -> std::io::Result<()> {
            writeln!(w, "{header}")?;
            let mut row = String::new();
            for i in 0..n {
                row.clear();
                let mut ch = 0;
                for j in 0..=h.channels.len() {
                    if j > 0 {
                        row.push(',');
                    }
                    if j == *t_column {
                        let t = t0 + i as f64 * h.dt;
                        match t_decimals {
                            Some(d) => row.push_str(&format!("{t:.d$}", d = *d)),
                            None => row.push_str(&format!("{t:e}")),
                        }
                    } else {
                        row.push_str(&format!("{}", c.channels[ch][i]));
                        ch += 1;
                    }
                }
                row.push('\n');
                w.write_all(row.as_bytes())?;
            }
            Ok(())
        })
        .map_err(|e| match e {
            AtomicError::Content(e) | AtomicError::Write(e) => {
                format!("{}: cannot write: {e}", path.display())
            }
            AtomicError::Rename(e) => {
                format!("{}: cannot rename the complete file to it: {e}", path.display())
            }
        }),
        Kind::Rpc3 {
            data_type,
            time_type,
            pts_per_frame,
            frames_per_group,
            ..
        } => {
            let infos: Vec<ChannelInfo> = h
                .names
                .iter()
                .zip(&h.units)
                .map(|(n, u)| ChannelInfo::new(n, u))
                .collect();
            let wopts = WriteOptions {
                data_type: *data_type,
                time_type: *time_type,
                pts_per_frame: *pts_per_frame,
                frames_per_group: *frames_per_group,
            };
            let ks: Vec<String> = opts.ks.iter().map(|k| k.to_string()).collect();
            let mut comment = format!(
                "kingpin compress: {} s -> {} s, keep {}, k {}, window {} s",
                rpc3::format_real(h.channels[0].len() as f64 * h.dt),
                rpc3::format_real(n as f64 * h.dt),
                opts.keep,
                ks.join(","),
                rpc3::format_real(opts.window as f64 * h.dt),
            );
            comment.truncate(rpc3::VALUE);
            let mut extra = vec![(COMMENT_KEY.to_string(), comment)];
            for (ci, &ch) in criteria.iter().enumerate() {
                let v: Vec<String> = opts
                    .ks
                    .iter()
                    .zip(&c.reference[ci])
                    .map(|(k, s)| format!("{k}:{s:e}"))
                    .collect();
                let v = v.join(" ");
                // A value longer than a header entry is not recorded (many k).
                if v.len() <= rpc3::VALUE {
                    extra.push((format!("{REFERENCE_KEY}{}", ch + 1), v));
                }
            }
            rpc3::write_file_with_entries(
                path,
                h.dt,
                &infos,
                n as u64,
                &wopts,
                &extra,
                |j, row| {
                    for (x, ch) in row.iter_mut().zip(&c.channels) {
                        *x = ch[j as usize];
                    }
                },
                |_, _| {},
            )
            .map_err(|e| e.to_string())
        }
    }
}
