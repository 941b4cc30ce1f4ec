//! The CSV road profile: a header `x,z`, then one `x,z` pair per line in metres, on a uniform
//! grid or resampled onto one (docs/roads.md). Errors name `file:line`.

use super::ProfileError;
use crate::road::profile::{LongitudinalProfile, MAX_ABS, MIN_SAMPLES};

/// Relative tolerance of the uniform spacing of a CSV profile.
pub const SPACING_TOLERANCE: f64 = 1e-6;

/// Reads a CSV profile: a header `x,z`, then one `x,z` pair per line (metres), x strictly
/// increasing. Without `resample`, x must be uniformly spaced (every step within 1e-6
/// relative of the first); with `resample = Some(dx)`, the profile is interpolated
/// linearly onto x0, x0 + dx, … ≤ x_last instead. Blank lines and lines starting with `#`
/// are skipped. `file` names the source in errors.
pub fn from_csv(text: &str, file: &str, resample: Option<f64>) -> Result<LongitudinalProfile, ProfileError> {
    let err = |line: Option<usize>, message: String| ProfileError {
        file: file.to_string(),
        line,
        message,
    };
    if let Some(d) = resample {
        if !(d.is_finite() && d > 0.0) {
            return Err(err(None, format!("--resample {d}: not a spacing > 0 in m")));
        }
    }
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((hl, header)) = lines.next() else {
        return Err(err(
            None,
            "empty file: expected the header `x,z` and at least 8 rows".into(),
        ));
    };
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    if cols != ["x", "z"] {
        return Err(err(
            Some(hl),
            format!("the header is {header:?}, expected exactly `x,z`"),
        ));
    }
    let mut xs: Vec<f64> = Vec::new();
    let mut zs: Vec<f64> = Vec::new();
    let mut step0 = 0.0;
    for (ln, line) in lines {
        // One comma, found bytewise (a line is short: an iterator per line costs more).
        let bytes = line.as_bytes();
        let comma = bytes.iter().position(|&c| c == b',');
        let (a, b) = match comma {
            Some(k) if !bytes[k + 1..].contains(&b',') => (&line[..k], &line[k + 1..]),
            _ => return Err(err(Some(ln), format!("expected two fields x,z, found {line:?}"))),
        };
        let num = |s: &str, name: &str| -> Result<f64, ProfileError> {
            let v: f64 = s
                .trim_ascii()
                .parse()
                .map_err(|_| err(Some(ln), format!("{name} = {:?} is not a number", s.trim())))?;
            if !v.is_finite() {
                Err(err(Some(ln), format!("{name} = {v} is not finite")))
            } else if v.abs() > MAX_ABS {
                Err(err(Some(ln), format!("{name} = {v} m is outside +-1e9 m")))
            } else {
                Ok(v)
            }
        };
        let (x, z) = (num(a, "x")?, num(b, "z")?);
        if let Some(&xp) = xs.last() {
            let step = x - xp;
            if step.is_nan() || step <= 0.0 {
                return Err(err(
                    Some(ln),
                    format!("x = {x} does not increase (the previous row has x = {xp}): x must be strictly increasing"),
                ));
            }
            if xs.len() == 1 {
                step0 = step;
            } else if resample.is_none() && (step - step0).abs() > SPACING_TOLERANCE * step0 {
                return Err(err(
                    Some(ln),
                    format!(
                        "x = {x}: step {step} m differs from the first step {step0} m by more than 1e-6 relative \
                         (the profile must be uniformly spaced; use --resample DX to interpolate onto a uniform grid)"
                    ),
                ));
            }
        }
        xs.push(x);
        zs.push(z);
    }
    if xs.len() < MIN_SAMPLES {
        return Err(err(
            None,
            format!(
                "only {} data rows: a profile needs at least {MIN_SAMPLES}",
                xs.len()
            ),
        ));
    }
    let x0 = xs[0];
    let span = xs[xs.len() - 1] - x0;
    let mean_step = span / (xs.len() - 1) as f64;
    if !(span.is_finite() && mean_step.is_normal()) {
        return Err(err(
            None,
            format!(
                "x spans {x0} .. {} m: the length and the step must be finite numbers > 0",
                xs[xs.len() - 1]
            ),
        ));
    }
    match resample {
        // The mean step over the whole profile: exact for an x written with rounding.
        None => Ok(LongitudinalProfile {
            x0,
            dx: mean_step,
            z: zs,
        }),
        Some(d) => {
            let n = (span / d * (1.0 + 1e-12)).floor() as usize + 1;
            if n < MIN_SAMPLES {
                return Err(err(
                    None,
                    format!("--resample {d}: gives {n} samples over {span} m: a profile needs at least {MIN_SAMPLES}"),
                ));
            }
            if n > 1 << 31 {
                return Err(err(
                    None,
                    format!("--resample {d}: gives {n} samples over {span} m: too many"),
                ));
            }
            let mut z = Vec::with_capacity(n);
            let mut j = 0;
            for i in 0..n {
                let x = (x0 + i as f64 * d).min(xs[xs.len() - 1]);
                while j + 2 < xs.len() && xs[j + 1] < x {
                    j += 1;
                }
                let t = ((x - xs[j]) / (xs[j + 1] - xs[j])).clamp(0.0, 1.0);
                z.push(zs[j] + t * (zs[j + 1] - zs[j]));
            }
            Ok(LongitudinalProfile { x0, dx: d, z })
        }
    }
}

/// Reads a CSV profile file (see [`from_csv`]).
pub fn read_csv(path: &std::path::Path, resample: Option<f64>) -> Result<LongitudinalProfile, ProfileError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ProfileError {
        file: file.clone(),
        line: None,
        message: format!("cannot read: {e}"),
    })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        ProfileError {
            file: file.clone(),
            line: Some(line),
            message: "not UTF-8 text".into(),
        }
    })?;
    from_csv(&text, &file, resample)
}
