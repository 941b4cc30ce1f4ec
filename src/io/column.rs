//! Rainflow of one column of a file (the `kingpin rainflow` input). A CSV is streamed line by
//! line, so memory is the counter's residue, not the file; errors name the line. An RPC III file
//! (`.rsp`, `.tim`, `.drv`) is read with [`super::rpc3`] and counted on its named channel.
#![allow(non_snake_case)]

use super::rpc3;
use crate::fatigue::rainflow::{Cycle, Rainflow, RainflowOptions, RainflowSummary, RangeMeanMatrix, HEADER};
use crate::fatigue::FatigueError;
use std::io::{BufRead, BufReader, Write};
use std::path::Path;

/// The column `kingpin rainflow` reads by default.
pub const DEFAULT_COLUMN: &str = "F";

/// Reads one named column of a CSV with a header line, one value per call.
pub struct ColumnReader<R: BufRead> {
    reader: R,
    column: String,
    index: usize,
    line: u64,
    buf: String,
}

fn io(e: std::io::Error) -> FatigueError {
    FatigueError::Io(e.to_string())
}

impl<R: BufRead> ColumnReader<R> {
    /// Reads the header and finds `column` (exact match after trimming spaces and quotes).
    pub fn new(mut reader: R, column: &str) -> Result<ColumnReader<R>, FatigueError> {
        let mut header = String::new();
        if reader.read_line(&mut header).map_err(io)? == 0 {
            return Err(FatigueError::Csv {
                line: 1,
                message: "the file is empty (a header line is expected)".into(),
            });
        }
        let header = header.trim_end_matches(['\n', '\r']).to_string();
        let index = header
            .split(',')
            .position(|h| h.trim().trim_matches('"') == column)
            .ok_or_else(|| FatigueError::MissingColumn {
                column: column.into(),
                header: header.clone(),
            })?;
        Ok(ColumnReader {
            reader,
            column: column.into(),
            index,
            line: 1,
            buf: String::new(),
        })
    }

    /// The line number of the last value read (1-based; the header is line 1).
    pub fn line(&self) -> u64 {
        self.line
    }

    /// The next value; None at the end. Empty lines are skipped; a missing field, a
    /// non-number, NaN or an infinity is an error naming the line and the column.
    pub fn next_value(&mut self) -> Result<Option<f64>, FatigueError> {
        loop {
            self.buf.clear();
            if self.reader.read_line(&mut self.buf).map_err(io)? == 0 {
                return Ok(None);
            }
            self.line += 1;
            let row = self.buf.trim_end_matches(['\n', '\r']);
            if row.trim().is_empty() {
                continue;
            }
            let bad = |message: String| FatigueError::Csv {
                line: self.line,
                message,
            };
            let field = row.split(',').nth(self.index).ok_or_else(|| {
                bad(format!(
                    "column {:?} (field {}) is missing",
                    self.column,
                    self.index + 1
                ))
            })?;
            let field = field.trim();
            let x: f64 = field
                .parse()
                .map_err(|_| bad(format!("column {:?}: {field:?} is not a number", self.column)))?;
            if !x.is_finite() {
                return Err(bad(format!(
                    "column {:?}: {field:?} is not a finite number",
                    self.column
                )));
            }
            return Ok(Some(x));
        }
    }
}

/// The smallest and largest value of the column (the first pass of a binned count).
pub fn column_limits<R: BufRead>(reader: R, column: &str) -> Result<(f64, f64, u64), FatigueError> {
    let mut r = ColumnReader::new(reader, column)?;
    let (mut lo, mut hi, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0u64);
    while let Some(x) = r.next_value()? {
        lo = lo.min(x);
        hi = hi.max(x);
        n += 1;
    }
    if n == 0 {
        (lo, hi) = (0.0, 0.0);
    }
    Ok((lo, hi, n))
}

/// Rainflow of `column`, streaming. `cycles`: writes the header `range,mean,count` and one row
/// per counted cycle as it is counted. `matrix`: bins every cycle (then write its rows with
/// [`write_rows`]).
pub fn rainflow_reader<R: BufRead>(
    reader: R,
    column: &str,
    opts: &RainflowOptions,
    matrix: Option<RangeMeanMatrix>,
    cycles: Option<&mut dyn Write>,
) -> Result<(RainflowSummary, Option<RangeMeanMatrix>), FatigueError> {
    opts.validate()?;
    let mut r = ColumnReader::new(reader, column)?;
    rainflow_series(
        std::iter::from_fn(|| r.next_value().transpose()),
        opts,
        matrix,
        cycles,
    )
}

/// Rainflow of a series of samples (an error item stops the count and is returned), with the
/// outputs of [`rainflow_reader`].
pub fn rainflow_series(
    series: impl IntoIterator<Item = Result<f64, FatigueError>>,
    opts: &RainflowOptions,
    matrix: Option<RangeMeanMatrix>,
    mut cycles: Option<&mut dyn Write>,
) -> Result<(RainflowSummary, Option<RangeMeanMatrix>), FatigueError> {
    opts.validate()?;
    let mut rf = Rainflow::new(opts.sn, matrix)?;
    let mut write_err: Option<std::io::Error> = None;
    if let Some(w) = cycles.as_mut() {
        writeln!(w, "{HEADER}").map_err(io)?;
    }
    let mut each = |c: &Cycle| {
        if let (Some(w), None) = (cycles.as_mut(), &write_err) {
            if let Err(e) = writeln!(w, "{}", c.csv_row()) {
                write_err = Some(e);
            }
        }
    };
    for x in series {
        rf.push(x?, &mut each)?;
    }
    let out = rf.finish(&mut each);
    if let Some(e) = write_err {
        return Err(io(e));
    }
    Ok(out)
}

/// Writes `range,mean,count` and the rows.
pub fn write_rows(mut w: impl Write, rows: &[Cycle]) -> Result<(), FatigueError> {
    writeln!(w, "{HEADER}").map_err(io)?;
    for c in rows {
        writeln!(w, "{}", c.csv_row()).map_err(io)?;
    }
    w.flush().map_err(io)
}

/// `kingpin rainflow FILE [--column NAME] [--k K] [--n-ref N] [--bins B] [--csv]` in one
/// call: with `csv` the rows go to `out` (one row per cycle, or with bins the B×B matrix;
/// binning reads the file twice, first for its limits). The summary (stderr) is the Display
/// of the result.
pub fn rainflow_file(
    path: &Path,
    column: &str,
    opts: &RainflowOptions,
    csv: Option<&mut dyn Write>,
) -> Result<RainflowSummary, FatigueError> {
    opts.validate()?;
    if rpc3::is_rpc3_path(path) {
        return rainflow_rpc3(path, column, opts, csv);
    }
    let open = || {
        std::fs::File::open(path)
            .map(BufReader::new)
            .map_err(|e| FatigueError::Io(format!("{}: cannot read: {e}", path.display())))
    };
    match opts.bins {
        None => Ok(rainflow_reader(open()?, column, opts, None, csv)?.0),
        Some(b) => {
            let (lo, hi, _) = column_limits(open()?, column)?;
            let m = RangeMeanMatrix::for_signal(b, lo, hi)?;
            let (s, m) = rainflow_reader(open()?, column, opts, Some(m), None)?;
            if let (Some(w), Some(m)) = (csv, m) {
                write_rows(w, &m.rows())?;
            }
            Ok(s)
        }
    }
}

/// [`rainflow_file`] of the channel named `column` of an RPC III file, streamed one group of
/// points at a time ([`rpc3::ChannelStream`]; binning reads the channel twice).
fn rainflow_rpc3(
    path: &Path,
    column: &str,
    opts: &RainflowOptions,
    csv: Option<&mut dyn Write>,
) -> Result<RainflowSummary, FatigueError> {
    use rpc3::{read_header, ChannelStream};
    let io = |e: rpc3::Rpc3Error| FatigueError::Io(e.to_string());
    let header = read_header(path).map_err(io)?;
    let Some(channel) = header.channels.iter().position(|c| c.name == column) else {
        let names: Vec<&str> = header.channels.iter().map(|c| c.name.as_str()).collect();
        return Err(FatigueError::MissingColumn {
            column: column.to_string(),
            header: names.join(","),
        });
    };
    let series = || ChannelStream::open(path, channel).map(|s| s.map(move |x| x.map_err(io)));
    match opts.bins {
        None => Ok(rainflow_series(series().map_err(io)?, opts, None, csv)?.0),
        Some(b) => {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for x in series().map_err(io)? {
                let x = x?;
                lo = lo.min(x);
                hi = hi.max(x);
            }
            let m = RangeMeanMatrix::for_signal(b, lo, hi)?;
            let (s, m) = rainflow_series(series().map_err(io)?, opts, Some(m), None)?;
            if let (Some(w), Some(m)) = (csv, m) {
                write_rows(w, &m.rows())?;
            }
            Ok(s)
        }
    }
}
