//! Step 2: the `$KD_DEFINITION` block: the data form (`#:`), the channels (`D:`; `U:` lines are
//! virtual, for viewing, and hold no data, as in the C library) and the lateral positions of the
//! long sections.

use super::load::{Keywords, Loaded};
use super::{trunc, At};
use crate::io::ProfileError;

/// The data forms OpenCRG reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Form {
    Lrfi,
    Ldfi,
    Krbi,
    Kdbi,
}

impl Form {
    /// Characters per value and values per line of a text form.
    pub fn text(self) -> Option<(usize, usize)> {
        match self {
            Form::Lrfi => Some((10, 8)),
            Form::Ldfi => Some((20, 4)),
            Form::Krbi | Form::Kdbi => None,
        }
    }

    /// Bytes per value of a binary form.
    pub fn binary(self) -> Option<usize> {
        match self {
            Form::Krbi => Some(4),
            Form::Kdbi => Some(8),
            Form::Lrfi | Form::Ldfi => None,
        }
    }
}

/// How a long section gives its lateral position.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Position {
    /// `long section at v = V`.
    At(f64),
    /// `long section N`: v from long_section_v_right + (N − 1)·long_section_v_increment.
    Number(f64),
}

/// The columns of a data record.
pub(super) struct Channels {
    pub form: Form,
    /// Values per record.
    pub count: usize,
    long: Vec<(usize, Position, At)>,
    pub slope: Option<usize>,
    pub bank: Option<usize>,
    /// Where the data starts (for errors about the definition as a whole).
    data_at: At,
}

/// The long sections across the road.
pub(super) struct Lateral {
    /// Positions v [m], increasing, and the column of each.
    pub v: Vec<f64>,
    pub columns: Vec<usize>,
    /// The road's v range as the C library keeps it (its channel V first/last): the
    /// long sections' first position or long_section_v_right, and long_section_v_left (0 where
    /// missing). The border options and the clipping of the banking apply outside it.
    pub c_range: (f64, f64),
}

enum Kind {
    Long(Position),
    Slope,
    Bank,
    /// `reference line phi` (the heading: x, y only) or a channel OpenCRG does not know.
    Skipped,
}

impl Channels {
    pub fn parse(loaded: &Loaded) -> Result<Channels, ProfileError> {
        let data_at = loaded.data.at.clone();
        let (mut form, mut count, mut long) = (None::<(Form, At)>, 0, Vec::new());
        let (mut slope, mut bank) = (None, None);
        for (line, at) in &loaded.definition {
            let head = line.get(..2).unwrap_or("").to_ascii_uppercase();
            let rest = line.get(2..).unwrap_or("");
            match head.as_str() {
                "#:" => {
                    let f = data_form(rest, at)?;
                    if let Some((g, first)) = &form {
                        if *g != f {
                            return Err(at.err(format!(
                                "a second data format {f:?}: line {} gives {g:?}",
                                first.line.unwrap_or(0)
                            )));
                        }
                    }
                    form = Some((f, at.clone()));
                }
                "U:" => {}
                "D:" => {
                    let column = count;
                    count += 1;
                    match channel(rest, at)? {
                        Kind::Long(p) => long.push((column, p, at.clone())),
                        Kind::Slope => once(&mut slope, column, "reference line slope", at)?,
                        Kind::Bank => once(&mut bank, column, "reference line banking", at)?,
                        Kind::Skipped => {}
                    }
                }
                _ => {
                    return Err(at.err(format!(
                        "unexpected line {:?} in $KD_DEFINITION (`#:`, `U:` or `D:` lines)",
                        trunc(line)
                    )))
                }
            }
        }
        let Some((form, _)) = form else {
            return Err(
                data_at.err("no data format (`#:LRFI`, `#:LDFI`, `#:KRBI` or `#:KDBI`) in $KD_DEFINITION")
            );
        };
        if long.len() < 2 {
            return Err(data_at.err(format!(
                "OpenCRG needs at least two long sections (`D:long section ...`), $KD_DEFINITION defines {}",
                long.len()
            )));
        }
        if let Some((_, _, at)) = long
            .iter()
            .find(|(_, p, _)| matches!(p, Position::At(_)) != matches!(long[0].1, Position::At(_)))
        {
            return Err(at.err("long sections given both by position (`at v = `) and by number: use one"));
        }
        Ok(Channels {
            form,
            count,
            long,
            slope,
            bank,
            data_at,
        })
    }

    /// The positions of the long sections, sorted across the road.
    pub fn lateral(&self, road: &Keywords) -> Result<Lateral, ProfileError> {
        let right = road.get("long_section_v_right")?;
        let left = road.get("long_section_v_left")?.map_or(0.0, |k| k.0);
        let lateral = match self.long[0].1 {
            Position::At(_) => self.by_position(right.map(|k| k.0), left)?,
            Position::Number(_) => self.by_number(right.map_or(0.0, |k| k.0), left, road)?,
        };
        let (c0, c1) = lateral.c_range;
        if c0 > c1 {
            return Err(self.data_at.err(format!(
                "the OpenCRG C library takes the road's v range as [{c0}, {c1}] m (long_section_v_left missing or below the long sections): set long_section_v_right = {} and long_section_v_left = {}",
                lateral.v[0],
                lateral.v[lateral.v.len() - 1]
            )));
        }
        Ok(lateral)
    }

    fn by_position(&self, right: Option<f64>, left: f64) -> Result<Lateral, ProfileError> {
        let mut sections: Vec<(f64, usize, &At)> = self
            .long
            .iter()
            .map(|(c, p, at)| match p {
                Position::At(v) | Position::Number(v) => (*v, *c, at),
            })
            .collect();
        sections.sort_by(|a, b| a.0.total_cmp(&b.0));
        let steps: Vec<f64> = sections.windows(2).map(|w| w[1].0 - w[0].0).collect();
        if let Some(k) = steps.iter().position(|&d| d < 1e-6) {
            return Err(sections[k + 1].2.err(format!(
                "long sections at v = {} m and v = {} m: closer than 1e-6 m",
                sections[k].0,
                sections[k + 1].0
            )));
        }
        let (lo, hi) = steps
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), &d| (lo.min(d), hi.max(d)));
        // The C library takes the first position as the road's right edge only if the spacing
        // is even (within 1e-3); else long_section_v_right (0 where missing).
        let c0 = if (hi - lo) / lo < 1e-3 {
            sections[0].0
        } else {
            right.unwrap_or(0.0)
        };
        Ok(Lateral {
            v: sections.iter().map(|s| s.0).collect(),
            columns: sections.iter().map(|s| s.1).collect(),
            c_range: (c0, left),
        })
    }

    fn by_number(&self, right: f64, left: f64, road: &Keywords) -> Result<Lateral, ProfileError> {
        let mut sections: Vec<(f64, usize, &At)> = self
            .long
            .iter()
            .map(|(c, p, at)| match p {
                Position::At(n) | Position::Number(n) => (*n, *c, at),
            })
            .collect();
        sections.sort_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((n, _, at)) = sections
            .iter()
            .enumerate()
            .find(|(i, s)| s.0 != (i + 1) as f64)
            .map(|(_, s)| s)
        {
            return Err(at.err(format!(
                "long section {n}: long sections given by number must be numbered 1 to {}",
                sections.len()
            )));
        }
        let Some((inc, inc_at)) = road.get("long_section_v_increment")? else {
            return Err(self.data_at.err(
                "long_section_v_increment is missing: long sections given by number need it (the OpenCRG C library would take 0.01 m, the MATLAB reader too)",
            ));
        };
        if inc < 1e-6 {
            return Err(inc_at.err(format!(
                "long_section_v_increment = {inc}: must be at least 1e-6 m"
            )));
        }
        Ok(Lateral {
            v: (0..sections.len()).map(|i| right + i as f64 * inc).collect(),
            columns: sections.iter().map(|s| s.1).collect(),
            c_range: (right, left),
        })
    }
}

fn data_form(rest: &str, at: &At) -> Result<Form, ProfileError> {
    let word = rest.split_whitespace().next().unwrap_or("").to_ascii_uppercase();
    match word.as_str() {
        "LRFI" => Ok(Form::Lrfi),
        "LDFI" => Ok(Form::Ldfi),
        "KRBI" => Ok(Form::Krbi),
        "KDBI" => Ok(Form::Kdbi),
        other => Err(at.err(format!(
            "data format {other:?} is not one of LRFI, LDFI, KRBI, KDBI (the forms OpenCRG reads)"
        ))),
    }
}

fn once(slot: &mut Option<usize>, column: usize, name: &str, at: &At) -> Result<(), ProfileError> {
    if slot.replace(column).is_some() {
        return Err(at.err(format!("a second `{name}` channel")));
    }
    Ok(())
}

/// One `D:name,unit` line.
fn channel(def: &str, at: &At) -> Result<Kind, ProfileError> {
    let (name, unit) = match def.split_once(',') {
        Some((n, u)) => (n.trim(), Some(u.trim())),
        None => (def.trim(), None),
    };
    let lower = name.to_ascii_lowercase();
    if let Some(rest) = lower.strip_prefix("long section") {
        if unit != Some("m") {
            return Err(at.err(format!(
                "`D:{}`: the unit of a long section is m, not {:?}",
                trunc(def.trim()),
                unit.unwrap_or("")
            )));
        }
        let rest = rest.trim_start();
        let (text, position): (&str, fn(f64) -> Position) = match rest.strip_prefix("at v") {
            Some(r) => match r.trim_start().strip_prefix('=') {
                Some(v) => (v, Position::At),
                None => return Err(at.err(format!("`D:{}`: no `=` after `at v`", trunc(def.trim())))),
            },
            None => (rest, Position::Number),
        };
        return match text.trim().parse::<f64>().ok().filter(|v| v.is_finite()) {
            Some(v) => Ok(Kind::Long(position(v))),
            None => Err(at.err(format!(
                "`D:{}`: {:?} is not a position in m or a long section number",
                trunc(def.trim()),
                trunc(text.trim())
            ))),
        };
    }
    let Some(what) = lower.strip_prefix("reference line") else {
        return Ok(Kind::Skipped);
    };
    let (kind, want) = match what.trim() {
        "slope" => (Kind::Slope, "m/m"),
        "banking" => (Kind::Bank, "m/m"),
        "phi" => (Kind::Skipped, "rad"),
        w @ ("x" | "y" | "u") => {
            return Err(at.err(format!(
                "`D:reference line {w}`: a reference line given point by point is not supported; kingpin needs u = reference_line_start_u + i·reference_line_increment"
            )))
        }
        w => {
            return Err(at.err(format!(
                "unknown channel `reference line {}` (OpenCRG has slope, banking, phi, x, y, u)",
                trunc(w)
            )))
        }
    };
    if unit != Some(want) {
        return Err(at.err(format!(
            "`D:{}`: the unit is {want}, not {:?}",
            trunc(def.trim()),
            unit.unwrap_or("")
        )));
    }
    Ok(kind)
}
