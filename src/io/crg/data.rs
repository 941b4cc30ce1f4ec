//! Step 3: the data records, in the form `#:` gives.
//!
//! - `LRFI`, `LDFI` (text): 10 or 20 characters per value, at most 8 or 4 values per line, each
//!   record on a new line; a placeholder with a leading `*` is NaN (`**unused**` is 0 in LRFI,
//!   as in the C library). Every record is read; `reference_line_end_u`, if set, must agree.
//! - `KRBI`, `KDBI` (binary): big-endian float32 / float64 from the byte after the `$$$$` line,
//!   one record after the other; `reference_line_end_u` gives how many. What follows the last
//!   record must be whole values (the NaN padding to 80 bytes) and an optional line end: a file
//!   whose line ends were converted (CR LF to LF) has lost bytes and is refused.

use super::channels::{Channels, Form};
use super::load::{Data, Lines};
use super::{trunc, At};
use crate::io::ProfileError;

/// `count` records of `width` values; a text record's first line for errors.
pub(super) struct Records {
    values: Vec<f64>,
    width: usize,
    pub count: usize,
    lines: Vec<usize>,
}

impl Records {
    pub fn value(&self, record: usize, column: usize) -> f64 {
        self.values[record * self.width + column]
    }

    /// The line where record `i` (0-based) starts; None for binary data.
    pub fn line(&self, i: usize) -> Option<usize> {
        self.lines.get(i).copied()
    }
}

/// `expected`: the number of records that `reference_line_end_u` gives, and its line.
pub(super) fn decode(
    data: &Data,
    ch: &Channels,
    expected: Option<(usize, At)>,
) -> Result<Records, ProfileError> {
    let records = match (ch.form.text(), ch.form.binary()) {
        (Some((width, per_line)), _) => text(data, ch.count, width, per_line)?,
        (_, Some(size)) => binary(data, ch, size, expected.as_ref())?,
        (None, None) => unreachable!("every form is text or binary"),
    };
    if let Some((n, at)) = expected {
        if n != records.count {
            return Err(at.err(format!(
                "reference_line_end_u gives {n} records, the data holds {} (truncated, or the wrong end?)",
                records.count
            )));
        }
    }
    Ok(records)
}

fn binary(
    data: &Data,
    ch: &Channels,
    size: usize,
    expected: Option<&(usize, At)>,
) -> Result<Records, ProfileError> {
    let Some(&(n, _)) = expected else {
        return Err(data.at.err(format!(
            "{:?} data needs reference_line_end_u: it gives the number of records",
            ch.form
        )));
    };
    let bytes = &data.bytes[data.offset..];
    let record = size * ch.count;
    let need = n.checked_mul(record).filter(|&b| b <= bytes.len()).ok_or_else(|| {
        data.at.err(format!(
            "truncated: reference_line_end_u gives {n} records of {} values ({size} bytes each), the data holds {} bytes ({} whole records)",
            ch.count,
            bytes.len(),
            bytes.len() / record
        ))
    })?;
    let rest = &bytes[need..];
    let rest = rest
        .strip_suffix(b"\r\n")
        .or_else(|| rest.strip_suffix(b"\n"))
        .unwrap_or(rest);
    if rest.len() % size != 0 {
        return Err(data.at.err(format!(
            "the {} bytes after the last record are not whole {size}-byte values (OpenCRG pads with NaN to 80 bytes): bytes are missing or extra, e.g. after a conversion of line ends (CR LF to LF) that treated the binary file as text; use an unconverted copy",
            bytes.len() - need
        )));
    }
    let values = bytes[..need]
        .chunks_exact(size)
        .map(|c| match ch.form {
            Form::Krbi => f32::from_be_bytes([c[0], c[1], c[2], c[3]]) as f64,
            _ => f64::from_be_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]),
        })
        .collect();
    Ok(Records {
        values,
        width: ch.count,
        count: n,
        lines: Vec::new(),
    })
}

fn text(data: &Data, count: usize, width: usize, per_line: usize) -> Result<Records, ProfileError> {
    let mut values = Vec::new();
    let mut lines = Vec::new();
    let mut filled = 0;
    for (no, raw) in Lines::new(&data.bytes, data.offset, data.at.line.unwrap_or(0)) {
        let at = data.at.line(no);
        if !raw.is_ascii() {
            return Err(at.err("data line is not text (binary data under a text format?)"));
        }
        let line = std::str::from_utf8(raw).unwrap_or("").trim_end();
        if filled == 0 && line.trim_start().is_empty() {
            continue;
        }
        if filled == 0 {
            lines.push(no);
        }
        let record = lines.len();
        let k = per_line.min(count - filled);
        if line.len() > k * width || line.len() <= (k - 1) * width {
            return Err(at.err(format!(
                "{} characters where record {record} needs {k} values of {width} characters on this line ({count} values per record, at most {per_line} per line){}",
                line.len(),
                if line.len() < k * width { ": the record ends early" } else { "" }
            )));
        }
        let padded = format!("{line:<w$}", w = k * width);
        for field in padded.as_bytes().chunks(width) {
            let field = std::str::from_utf8(field).unwrap_or("");
            values.push(text_value(field, width).map_err(|m| {
                at.err(format!(
                    "record {record}, value {}: {m}",
                    values.len() % count + 1
                ))
            })?);
        }
        filled = (filled + k) % count;
    }
    if filled != 0 {
        let at = data.at.line(*lines.last().unwrap_or(&0));
        return Err(at.err(format!(
            "truncated: record {} (from this line) ends after {filled} of its {count} values",
            lines.len()
        )));
    }
    Ok(Records {
        count: values.len() / count,
        values,
        width: count,
        lines,
    })
}

/// One text field (exactly `width` characters).
fn text_value(field: &str, width: usize) -> Result<f64, String> {
    let t = field.trim();
    if t.is_empty() {
        return Err("an empty field".into());
    }
    if t.starts_with('*') {
        return Ok(if width == 10 && field == "**unused**" {
            0.0
        } else {
            f64::NAN
        });
    }
    if t.contains(['d', 'D']) {
        return Err(format!(
            "{:?}: a Fortran D exponent (the OpenCRG C library reads 1.0D-3 as 1.0); write E",
            trunc(t)
        ));
    }
    t.bytes()
        .all(|c| c.is_ascii_digit() || b"+-.eE".contains(&c))
        .then(|| t.parse::<f64>().ok())
        .flatten()
        .filter(|x| x.is_finite())
        .ok_or_else(|| {
            format!(
                "{:?} is not a number (a NaN is a placeholder with a leading `*`)",
                trunc(t)
            )
        })
}
