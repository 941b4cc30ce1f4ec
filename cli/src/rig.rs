//! What the rig commands (`noise`, `frf`, `iterate`) share: their time histories in memory, the
//! readers of their input files (each error prefixed by the flag that named the file), the
//! checks that two files are on one time grid, and the parsers of their list flags.
use crate::output::TimeHistory;
use kingpin::io::rpc3::ChannelInfo;
use kingpin::io::signals::{read_signals, Signals};
use std::path::Path;

/// Channels held in memory, written by [`crate::output::write`].
pub struct Columns {
    pub channels: Vec<ChannelInfo>,
    pub dt: f64,
    pub values: Vec<Vec<f64>>,
    row: usize,
}

impl Columns {
    pub fn new(channels: Vec<ChannelInfo>, dt: f64, values: Vec<Vec<f64>>) -> Columns {
        Columns {
            channels,
            dt,
            values,
            row: 0,
        }
    }
}

impl TimeHistory for Columns {
    fn channels(&self) -> Vec<ChannelInfo> {
        self.channels.clone()
    }
    fn dt(&self) -> f64 {
        self.dt
    }
    fn rows(&self) -> u64 {
        self.values.first().map_or(0, Vec::len) as u64
    }
    fn rewind(&mut self) -> Result<(), String> {
        self.row = 0;
        Ok(())
    }
    fn next_row(&mut self, row: &mut [f64]) -> Result<(), String> {
        for (r, v) in row.iter_mut().zip(&self.values) {
            *r = v[self.row];
        }
        self.row += 1;
        Ok(())
    }
}

/// Reads the time history that `flag` names: `FLAG: FILE[:LINE]: why` on error.
pub fn read(flag: &str, path: &Path) -> Result<Signals, String> {
    read_signals(path).map_err(|e| format!("{flag}: {e}"))
}

/// The indices of `names` in `s` (every channel without names): an unknown name is refused
/// with the file and the channels it has.
pub fn select(flag: &str, s: &Signals, names: Option<&[String]>) -> Result<Vec<usize>, String> {
    match names {
        None => Ok((0..s.names.len()).collect()),
        Some(names) => names
            .iter()
            .map(|n| s.index(n).map_err(|e| format!("{flag}: {e}")))
            .collect(),
    }
}

/// Whether two sample intervals are one (to 1e-9, as printed in a CSV's t column).
pub fn same_dt(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// Refuses `b` (of `flag_b`) unless it has the sample interval and length of `a`.
pub fn same_grid(flag_a: &str, a: &Signals, flag_b: &str, b: &Signals) -> Result<(), String> {
    if !same_dt(a.dt, b.dt) {
        return Err(format!(
            "{flag_b}: {}: sampled every {} s, {flag_a} {} every {} s: one sample rate is needed",
            b.file, b.dt, a.file, a.dt
        ));
    }
    if a.len() != b.len() {
        return Err(format!(
            "{flag_b}: {}: {} points per channel, {flag_a} {} has {}: one length is needed",
            b.file,
            b.len(),
            a.file,
            a.len()
        ));
    }
    Ok(())
}

/// Comma-separated channel names, parsed whole (an alias, so clap does not take them as
/// repeated flags).
pub type Names = Vec<String>;

/// A comma-separated list of channel names.
pub fn parse_names(s: &str) -> Result<Names, String> {
    let names: Vec<String> = s.split(',').map(|n| n.trim().to_string()).collect();
    if names.iter().any(String::is_empty) {
        return Err(format!("{s:?}: an empty channel name"));
    }
    let mut sorted = names.clone();
    sorted.sort();
    sorted.dedup();
    if sorted.len() != names.len() {
        return Err(format!("{s:?}: a channel named twice"));
    }
    Ok(names)
}

/// A number of a list flag: finite.
pub fn parse_number(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("{s:?} is not a number")),
    }
}

/// `F1,F2` in Hz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    pub lo: f64,
    pub hi: f64,
}

pub fn parse_band(s: &str) -> Result<Band, String> {
    let v: Vec<&str> = s.split(',').collect();
    let [a, b] = v[..] else {
        return Err(format!("{s:?} is not F1,F2 in Hz"));
    };
    let (lo, hi) = (parse_number(a)?, parse_number(b)?);
    if !(0.0 <= lo && lo < hi) {
        return Err(format!("{s:?} is not a band 0 <= F1 < F2 in Hz"));
    }
    Ok(Band { lo, hi })
}
