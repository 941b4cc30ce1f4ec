//! The time-history files that commands write (realize, drive, simulate, and any later one):
//! one set of rules, one writer (docs/cli.md, "Conventions").
//!
//! - A FILE ending in `.rsp`, `.tim` or `.drv` (any case), or `--format rpc3`, is RPC III;
//!   `--rpc-float` makes it FLOATING_POINT instead of SHORT_INTEGER; any other FILE is CSV
//!   (`--rpc-float` with a CSV file is refused).
//! - Before anything is computed or written, the size is estimated (RPC III exactly, CSV
//!   bounded above); more than [`MAX_BYTES`] is refused unless `--force`.
//! - The file is written to `FILE.partial` and renamed when complete; on any error nothing is
//!   left and an earlier FILE is kept ([`write_atomically`] does the same for the small files
//!   other commands write).
//! - The "wrote …" line names the format, the RPC III data type and the channels.
use crate::numbers::{bytes_text, count_text, time_csv, time_text};
use crate::progress::Progress;
use clap::Args;
use kingpin::io::atomic::stage;
use kingpin::io::rpc3::{self, ChannelInfo, DataType, WriteOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The buffered `FILE.partial` a time history is written into.
type File = std::io::BufWriter<std::fs::File>;

/// The largest file written without `--force`: 1 GB.
pub const MAX_BYTES: u64 = 1_000_000_000;

/// The most bytes of a number in its shortest round-trip form (`-2.2250738585072014e-308`).
pub const NUMBER_BYTES_MAX: u64 = 24;

/// Where and how a command writes its time history.
#[derive(Debug, Args, Clone)]
pub struct TimeHistoryArgs {
    /// The file to write: RPC III for .rsp, .tim or .drv, else CSV (via FILE.partial, renamed
    /// when complete)
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: PathBuf,
    /// Output format: csv or rpc3 [default: rpc3 for .rsp/.tim/.drv, else csv]
    #[arg(long, value_name = "FORMAT", value_parser = parse_format)]
    pub format: Option<Format>,
    /// RPC III with DATA_TYPE FLOATING_POINT instead of 16-bit integers
    #[arg(long = "rpc-float")]
    pub rpc_float: bool,
    /// Write the file even if it would be larger than 1 GB (refused without)
    #[arg(long)]
    pub force: bool,
}

/// The file format of a time history.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Csv,
    Rpc3,
}

fn parse_format(s: &str) -> Result<Format, String> {
    match s {
        "csv" => Ok(Format::Csv),
        "rpc3" => Ok(Format::Rpc3),
        other => Err(format!("{other:?} is not csv or rpc3")),
    }
}

/// What a file will hold, known before it is computed: its channels (t is implicit: the CSV's
/// first column, RPC III's DELTA_T), rows, the most bytes of a CSV row, and the flags that set
/// the row count (for the size message).
pub struct Shape<'a> {
    pub channels: &'a [ChannelInfo],
    pub rows: u64,
    pub dt: f64,
    pub csv_row_bytes: u64,
    pub set_by: String,
}

impl Shape<'_> {
    /// The CSV row bound of the default row format ([`TimeHistory::write_csv_row`]): t, then
    /// every channel in the shortest round-trip form, commas and the line end.
    pub fn default_csv_row_bytes(channels: usize, rows: u64, dt: f64) -> u64 {
        let t = time_csv(rows.saturating_sub(1), dt).len() as u64;
        t + channels as u64 * (NUMBER_BYTES_MAX + 1) + 1
    }
}

impl TimeHistoryArgs {
    /// The format: --format, else the FILE's extension; --rpc-float only with RPC III.
    pub fn format(&self) -> Result<Format, String> {
        let format = self.format.unwrap_or(if rpc3::is_rpc3_path(&self.output) {
            Format::Rpc3
        } else {
            Format::Csv
        });
        if self.rpc_float && format == Format::Csv {
            return Err(format!(
                "--rpc-float: only for RPC III output (--format rpc3, or a FILE ending in .rsp, .tim or .drv), not the CSV file {}",
                self.output.display()
            ));
        }
        Ok(format)
    }

    /// The RPC III data type of --rpc-float.
    pub fn data_type(&self) -> DataType {
        if self.rpc_float {
            DataType::FloatingPoint
        } else {
            DataType::ShortInteger
        }
    }

    fn write_options(&self) -> WriteOptions {
        WriteOptions {
            data_type: self.data_type(),
            time_type: rpc3::time_type_for_path(&self.output),
            ..WriteOptions::default()
        }
    }

    /// The size of the file in bytes: exact for RPC III, bounded above for CSV.
    pub fn estimate_bytes(&self, format: Format, shape: &Shape) -> u64 {
        match format {
            Format::Rpc3 => {
                rpc3::file_size(shape.channels.len(), shape.rows, &self.write_options()).unwrap_or(u64::MAX)
            }
            Format::Csv => {
                let header = 2 + shape
                    .channels
                    .iter()
                    .map(|c| c.name.len() as u64 + 1)
                    .sum::<u64>();
                shape
                    .rows
                    .saturating_mul(shape.csv_row_bytes)
                    .saturating_add(header)
            }
        }
    }

    /// Refuses, before anything is computed or written, a file of more than [`MAX_BYTES`]
    /// without --force: the message names the estimate, the flags that set it and --force.
    pub fn check_size(&self, shape: &Shape) -> Result<(), String> {
        let format = self.format()?;
        let bytes = self.estimate_bytes(format, shape);
        if bytes <= MAX_BYTES || self.force {
            return Ok(());
        }
        let how = match format {
            Format::Csv => format!(
                "CSV: {} rows of at most {} bytes",
                count_text(shape.rows),
                shape.csv_row_bytes
            ),
            Format::Rpc3 => format!(
                "RPC III {}: {} points of {} channels",
                self.data_type().keyword(),
                count_text(shape.rows),
                shape.channels.len()
            ),
        };
        Err(format!(
            "{}: the file would be {} {} ({how}; set by {}); a file over {} needs --force",
            self.output.display(),
            if format == Format::Csv { "up to" } else { "exactly" },
            bytes_text(bytes),
            shape.set_by,
            bytes_text(MAX_BYTES)
        ))
    }
}

/// A time history that can be written: its channels and rows, read in order, from the start
/// again after [`TimeHistory::rewind`] (RPC III reads every row twice: the peaks first).
pub trait TimeHistory {
    /// The channels, in file order, with their units (t is not one).
    fn channels(&self) -> Vec<ChannelInfo>;
    /// The time step [s]: row j is at t = j·dt.
    fn dt(&self) -> f64;
    fn rows(&self) -> u64;
    /// Back to row 0.
    fn rewind(&mut self) -> Result<(), String>;
    /// The values of the next row, one per channel.
    fn next_row(&mut self, row: &mut [f64]) -> Result<(), String>;
    /// The CSV row bound of [`Self::write_csv_row`].
    fn csv_row_bytes(&self) -> u64 {
        Shape::default_csv_row_bytes(self.channels().len(), self.rows(), self.dt())
    }
    /// Row j of the CSV: t as the multiple of dt it is, then the values in the shortest
    /// round-trip form.
    fn write_csv_row(&self, w: &mut dyn Write, j: u64, row: &[f64]) -> std::io::Result<()> {
        w.write_all(time_csv(j, self.dt()).as_bytes())?;
        for x in row {
            write!(w, ",{x:?}")?;
        }
        writeln!(w)
    }
}

/// What was written, for the "wrote …" line.
pub struct Written {
    pub path: PathBuf,
    pub format: Format,
    pub data_type: DataType,
    pub rows: u64,
    pub dt: f64,
    pub channels: Vec<String>,
}

impl Written {
    /// `wrote FILE (RPC III, SHORT_INTEGER, channels zeta_1..zeta_6, F, F_total): N points,
    /// t = 0 .. T s every dt s` (CSV: `(CSV, columns t, …): N rows, …`).
    pub fn summary(&self) -> String {
        let (what, unit) = match self.format {
            Format::Rpc3 => (
                format!(
                    "RPC III, {}, channels {}",
                    self.data_type.keyword(),
                    channel_list(&self.channels)
                ),
                "points",
            ),
            Format::Csv => (
                format!("CSV, columns t, {}", channel_list(&self.channels)),
                "rows",
            ),
        };
        format!(
            "wrote {} ({what}): {} {unit}, t = 0 .. {} s every {} s",
            self.path.display(),
            self.rows,
            time_text(self.rows.saturating_sub(1), self.dt),
            self.dt
        )
    }
}

/// Channel names with runs such as `zeta_1, zeta_2, …, zeta_6` as `zeta_1..zeta_6`.
pub fn channel_list(names: &[String]) -> String {
    let split = |n: &str| -> Option<(String, u64)> {
        let (stem, k) = n.rsplit_once('_')?;
        Some((stem.to_string(), k.parse().ok()?))
    };
    let mut parts: Vec<String> = Vec::new();
    let mut i = 0;
    while i < names.len() {
        let mut j = i;
        if let Some((stem, k)) = split(&names[i]) {
            while j + 1 < names.len() && split(&names[j + 1]) == Some((stem.clone(), k + (j + 1 - i) as u64))
            {
                j += 1;
            }
        }
        if j >= i + 2 {
            parts.push(format!("{}..{}", names[i], names[j]));
        } else {
            parts.extend(names[i..=j].iter().cloned());
        }
        i = j + 1;
    }
    parts.join(", ")
}

/// Writes `history` to the file of `args` in its format (checked against the size limit
/// first, with `set_by` naming the flags that set its length), with progress on stderr.
pub fn write(
    command: &str,
    args: &TimeHistoryArgs,
    history: &mut dyn TimeHistory,
    set_by: &str,
) -> Result<Written, String> {
    let format = args.format()?;
    let channels = history.channels();
    let shape = Shape {
        channels: &channels,
        rows: history.rows(),
        dt: history.dt(),
        csv_row_bytes: history.csv_row_bytes(),
        set_by: set_by.to_string(),
    };
    args.check_size(&shape)?;
    let path = &args.output;
    // Written and synced, the progress finished, then renamed.
    let mut progress = None;
    let staged = stage(path, |w| {
        progress = Some(match format {
            Format::Csv => write_csv(command, path, w, history)?,
            Format::Rpc3 => write_rpc3(command, path, w, args, history)?,
        });
        Ok(())
    })
    .map_err(|e| e.into_error(|e| cannot_write(path, e)))?;
    if let Some(p) = progress {
        p.finish();
    }
    staged.commit().map_err(|e| cannot_write(path, e))?;
    Ok(Written {
        path: path.clone(),
        format,
        data_type: args.data_type(),
        rows: history.rows(),
        dt: history.dt(),
        channels: channels.iter().map(|c| c.name.clone()).collect(),
    })
}

/// Writes `contents` to `FILE.partial` and renames it to `path` when complete: a failed write
/// never leaves a half-written file under the requested name, nor destroys an earlier one.
pub fn write_atomically(path: &Path, contents: &[u8]) -> Result<(), String> {
    kingpin::io::atomic::atomic_write(path, |w| w.write_all(contents))
        .map_err(|e| format!("{}: cannot write: {}", path.display(), e.into_error(|e| e)))
}

/// The error of a failed write, naming the file the user asked for (FILE.partial is ours).
fn cannot_write(path: &Path, e: std::io::Error) -> String {
    format!("{}: cannot write: {e}", path.display())
}

fn write_csv(command: &str, path: &Path, w: &mut File, h: &mut dyn TimeHistory) -> Result<Progress, String> {
    let io = |e| cannot_write(path, e);
    let names: Vec<String> = h.channels().into_iter().map(|c| c.name).collect();
    writeln!(w, "t,{}", names.join(",")).map_err(io)?;
    let rows = h.rows();
    let mut progress = Progress::new(command, "rows", rows, 1);
    let mut row = vec![0.0; names.len()];
    h.rewind()?;
    for j in 0..rows {
        h.next_row(&mut row)?;
        h.write_csv_row(w, j, &row).map_err(io)?;
        if (j + 1) % (1 << 16) == 0 {
            progress.update(j + 1);
        }
    }
    Ok(progress)
}

fn write_rpc3(
    command: &str,
    path: &Path,
    w: &mut File,
    args: &TimeHistoryArgs,
    h: &mut dyn TimeHistory,
) -> Result<Progress, String> {
    let (channels, rows, dt) = (h.channels(), h.rows(), h.dt());
    let mut progress = Progress::new(command, "points", rows, 2);
    let mut failed: Option<String> = None;
    let written = rpc3::write(
        w,
        &path.display().to_string(),
        dt,
        &channels,
        rows,
        &args.write_options(),
        |j, row| {
            if failed.is_none() {
                let r = if j == 0 { h.rewind() } else { Ok(()) }.and_then(|()| h.next_row(row));
                failed = r.err();
            }
            if failed.is_some() {
                row.fill(0.0);
            }
        },
        |done, _| progress.update(done),
    );
    if let Some(e) = failed {
        return Err(e);
    }
    written.map_err(|e| e.to_string())?;
    Ok(progress)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(file: &str, force: bool) -> TimeHistoryArgs {
        TimeHistoryArgs {
            output: PathBuf::from(file),
            format: None,
            rpc_float: false,
            force,
        }
    }

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn channel_runs_are_ranges() {
        let drive = names(&[
            "zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total",
        ]);
        assert_eq!(channel_list(&drive), "zeta_1..zeta_6, F, F_total");
        let sim = names(&["zeta_1", "F", "F_total", "N_1", "N_2", "N_3", "N_4", "N_5", "N_6"]);
        assert_eq!(channel_list(&sim), "zeta_1, F, F_total, N_1..N_6");
        assert_eq!(channel_list(&names(&["a_1", "a_2"])), "a_1, a_2");
    }

    /// The realize file of --duration 1e6 --dt 1e-3: 10^9 rows of 8 channels.
    fn huge(channels: &[ChannelInfo]) -> Shape<'_> {
        Shape {
            channels,
            rows: 1_000_000_000,
            dt: 1e-3,
            csv_row_bytes: Shape::default_csv_row_bytes(channels.len(), 1_000_000_000, 1e-3),
            set_by: "--duration 1000000 s and --dt 0.001 s".into(),
        }
    }

    #[test]
    fn the_estimate_bounds_the_csv_and_is_the_rpc3_size() {
        let ch: Vec<ChannelInfo> = (1..=8)
            .map(|i| ChannelInfo::new(&format!("c_{i}"), "m"))
            .collect();
        let shape = huge(&ch);
        // t up to "999999.999" plus ".0"-free text, eight numbers of at most 24 bytes.
        assert_eq!(shape.csv_row_bytes, 10 + 8 * 25 + 1);
        let csv = args("x.csv", false).estimate_bytes(Format::Csv, &shape);
        assert!(csv >= 1_000_000_000 * 211, "{csv}");
        let rpc = args("x.rsp", false).estimate_bytes(Format::Rpc3, &shape);
        let frames = 1_000_000_000u64.div_ceil(1024);
        // 3 + 17 + 6·8 header entries, four to a 512-byte record.
        assert_eq!(rpc, 17 * 512 + frames * 1024 * 8 * 2);
    }

    #[test]
    fn more_than_a_gigabyte_needs_force_and_names_what_sets_it() {
        let ch = [ChannelInfo::new("F", "N")];
        let shape = huge(&ch);
        let e = args("x.rsp", false).check_size(&shape).unwrap_err();
        assert!(e.starts_with("x.rsp: the file would be exactly 2.00 GB"), "{e}");
        assert!(
            e.contains("--duration") && e.contains("--dt") && e.contains("--force"),
            "{e}"
        );
        assert!(args("x.rsp", true).check_size(&shape).is_ok());
        let small = Shape {
            rows: 1000,
            ..huge(&ch)
        };
        assert!(args("x.csv", false).check_size(&small).is_ok());
        // At the limit in RPC III: the whole frames of one 2-byte channel that fit after the
        // header (3 + 17 + 6 entries: 7 records) fit, one point more does not.
        let frames = (MAX_BYTES - 7 * 512) / 2048;
        let fits = Shape {
            rows: frames * 1024,
            ..huge(&ch)
        };
        assert!(args("x.rsp", false).check_size(&fits).is_ok());
        let over = Shape {
            rows: frames * 1024 + 1,
            ..huge(&ch)
        };
        assert!(args("x.rsp", false).check_size(&over).is_err());
    }
}
