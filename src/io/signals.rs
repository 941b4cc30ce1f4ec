//! Multi-channel time histories read whole, for the rig commands (`frf`, `iterate`): RPC III
//! (`.rsp`, `.tim`, `.drv`, through [`super::rpc3`]) or a CSV with the header `t,NAME,…` and a
//! uniform t. Every value is checked: an error names the file and the channel (and the CSV
//! line) of the first value that is not a number.

use super::rpc3;
use std::fmt;
use std::path::Path;

/// A time history: channels of equal length sampled every `dt`.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    /// The file, for messages.
    pub file: String,
    pub dt: f64,
    pub names: Vec<String>,
    pub units: Vec<String>,
    pub values: Vec<Vec<f64>>,
}

impl Signals {
    pub fn len(&self) -> usize {
        self.values.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The index of the channel named `name`, or the error naming the file and the channels
    /// it has.
    pub fn index(&self, name: &str) -> Result<usize, SignalsError> {
        self.names.iter().position(|n| n == name).ok_or_else(|| {
            SignalsError::new(
                &self.file,
                format!("no channel {name:?} (it has {})", self.names.join(", ")),
            )
        })
    }
}

/// An error of a time-history file: the file and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SignalsError {
    pub file: String,
    /// The 1-based line of a CSV at fault.
    pub line: Option<usize>,
    pub message: String,
}

impl SignalsError {
    pub fn new(file: &str, message: impl Into<String>) -> SignalsError {
        SignalsError {
            file: file.to_string(),
            line: None,
            message: message.into(),
        }
    }

    fn at(file: &str, line: usize, message: impl Into<String>) -> SignalsError {
        SignalsError {
            line: Some(line),
            ..SignalsError::new(file, message)
        }
    }
}

impl fmt::Display for SignalsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{l}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for SignalsError {}

/// Reads `path`: RPC III by its extension, else CSV.
pub fn read_signals(path: &Path) -> Result<Signals, SignalsError> {
    let file = path.display().to_string();
    let s = if rpc3::is_rpc3_path(path) {
        let r = rpc3::read_file(path).map_err(|e| SignalsError::new(&e.file, e.message))?;
        Signals {
            file: file.clone(),
            dt: r.delta_t,
            names: r.channels.iter().map(|c| c.name.clone()).collect(),
            units: r.channels.iter().map(|c| c.units.clone()).collect(),
            values: r.channels.into_iter().map(|c| c.values).collect(),
        }
    } else {
        read_csv(path, &file)?
    };
    if s.names.is_empty() || s.is_empty() {
        return Err(SignalsError::new(&file, "no channel or no point"));
    }
    if !(s.dt.is_finite() && s.dt > 0.0) {
        return Err(SignalsError::new(
            &file,
            format!("DELTA_T {} is not a sample interval > 0", s.dt),
        ));
    }
    for (name, v) in s.names.iter().zip(&s.values) {
        if let Some(j) = v.iter().position(|x| !x.is_finite()) {
            return Err(SignalsError::new(
                &file,
                format!("channel {name}: point {j} is not a number ({})", v[j]),
            ));
        }
    }
    Ok(s)
}

fn read_csv(path: &Path, file: &str) -> Result<Signals, SignalsError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| SignalsError::new(file, format!("cannot read: {e}")))?;
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(SignalsError::new(
            file,
            "the file is empty (a header line t,NAME,... is expected)",
        ));
    };
    let cols: Vec<String> = header
        .split(',')
        .map(|h| h.trim().trim_matches('"').to_string())
        .collect();
    if cols.len() < 2 || cols[0] != "t" {
        return Err(SignalsError::at(
            file,
            1,
            format!("the header must be t,NAME,... (it is {header:?})"),
        ));
    }
    let names = cols[1..].to_vec();
    let mut t = Vec::new();
    let mut values = vec![Vec::new(); names.len()];
    for (i, line) in lines {
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != cols.len() {
            return Err(SignalsError::at(
                file,
                i + 1,
                format!("{} fields, the header has {}", fields.len(), cols.len()),
            ));
        }
        for (c, f) in fields.iter().enumerate() {
            let v: f64 = f.trim().parse().map_err(|_| {
                SignalsError::at(
                    file,
                    i + 1,
                    format!("channel {}: {:?} is not a number", cols[c], f.trim()),
                )
            })?;
            if !v.is_finite() {
                return Err(SignalsError::at(
                    file,
                    i + 1,
                    format!("channel {}: {v} is not a number", cols[c]),
                ));
            }
            if c == 0 {
                t.push(v);
            } else {
                values[c - 1].push(v);
            }
        }
    }
    if t.len() < 2 {
        return Err(SignalsError::new(file, "fewer than 2 rows"));
    }
    let n = t.len();
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err(SignalsError::new(file, "t does not increase"));
    }
    for (j, tj) in t.iter().enumerate() {
        let want = t[0] + j as f64 * dt;
        if (tj - want).abs() > 1e-6 * dt + 1e-12 * tj.abs() {
            return Err(SignalsError::new(
                file,
                format!(
                    "t = {tj} of data row {} is not on the uniform grid of dt = {dt} s",
                    j + 1
                ),
            ));
        }
    }
    Ok(Signals {
        file: file.to_string(),
        dt,
        units: vec![String::new(); names.len()],
        names,
        values,
    })
}
