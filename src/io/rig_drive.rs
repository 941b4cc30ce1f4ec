//! A drive for the virtual rig (`kingpin rig`), read whole: every channel of an RPC III file
//! (DELTA_T), or every column of a CSV time history after its first column `t` (as realize,
//! drive and simulate write them: uniformly spaced t). Errors name the file and the line,
//! column or channel; a value that is not a finite number is refused where it is.
use super::rpc3;
use std::path::Path;

/// A time history read: its step and its named channels (t is not one).
#[derive(Debug, Clone, PartialEq)]
pub struct TimeChannels {
    pub dt: f64,
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl TimeChannels {
    /// The channel named `name`.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }
}

/// Reads `path`: RPC III by its extension (`.rsp`, `.tim`, `.drv`), else CSV. The error starts
/// with the file's name.
pub fn read(path: &Path) -> Result<TimeChannels, String> {
    if rpc3::is_rpc3_path(path) {
        read_rpc3(path)
    } else {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| format!("{name}: cannot read: {e}"))?;
        parse_csv(&text, &name)
    }
}

fn read_rpc3(path: &Path) -> Result<TimeChannels, String> {
    let f = rpc3::read_file(path).map_err(|e| e.to_string())?;
    let name = path.display();
    if !(f.delta_t.is_finite() && f.delta_t > 0.0) {
        return Err(format!(
            "{name}: DELTA_T = {}: not a time step > 0 in s",
            f.delta_t
        ));
    }
    let mut names = Vec::new();
    let mut columns = Vec::new();
    for (i, c) in f.channels.into_iter().enumerate() {
        if let Some(j) = c.values.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{name}: channel {} ({:?}) point {j}: {} is not a finite number",
                i + 1,
                c.name,
                c.values[j]
            ));
        }
        names.push(c.name);
        columns.push(c.values);
    }
    Ok(TimeChannels {
        dt: f.delta_t,
        names,
        columns,
    })
}

/// Parses a CSV time history: a header `t,NAME,...`, then one row of numbers per line (empty
/// lines skipped). t must be uniformly spaced (each t_j within dt/1000 of t_0 + j·dt) and
/// increasing.
pub fn parse_csv(text: &str, file: &str) -> Result<TimeChannels, String> {
    let mut lines = text.lines().enumerate();
    let Some((_, header)) = lines.next() else {
        return Err(format!(
            "{file}: the file is empty (a header line t,... is expected)"
        ));
    };
    let names: Vec<String> = header
        .split(',')
        .map(|h| h.trim().trim_matches('"').to_string())
        .collect();
    if names[0] != "t" {
        return Err(format!(
            "{file}:1: the first column is {:?}, not t (a time history: t,zeta_1,...)",
            names[0]
        ));
    }
    if names.len() < 2 {
        return Err(format!("{file}:1: no channel after t"));
    }
    let mut t = Vec::new();
    let mut columns = vec![Vec::new(); names.len() - 1];
    for (i, line) in lines {
        let line_no = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let mut fields = line.split(',');
        for (c, name) in names.iter().enumerate() {
            let Some(s) = fields.next() else {
                return Err(format!(
                    "{file}:{line_no}: {} fields, the header has {} (column {name} is missing)",
                    c,
                    names.len()
                ));
            };
            let v: f64 = s
                .trim()
                .parse()
                .map_err(|_| format!("{file}:{line_no}: column {name}: {:?} is not a number", s.trim()))?;
            if !v.is_finite() {
                return Err(format!(
                    "{file}:{line_no}: column {name}: {v} is not a finite number"
                ));
            }
            if c == 0 {
                t.push(v);
            } else {
                columns[c - 1].push(v);
            }
        }
        if fields.next().is_some() {
            return Err(format!(
                "{file}:{line_no}: more fields than the {} of the header",
                names.len()
            ));
        }
    }
    let n = t.len();
    if n < 2 {
        return Err(format!("{file}: {n} rows: a drive needs at least 2"));
    }
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!(
            "{file}: t runs from {} to {} s: not increasing",
            t[0],
            t[n - 1]
        ));
    }
    for (j, &tj) in t.iter().enumerate() {
        let want = t[0] + j as f64 * dt;
        if (tj - want).abs() > 1e-3 * dt {
            return Err(format!(
                "{file}: row {} (t = {tj} s): t is not uniformly spaced (expected {want} s at dt = {dt} s)",
                j + 1
            ));
        }
    }
    Ok(TimeChannels {
        dt,
        names: names[1..].to_vec(),
        columns,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_columns_and_step() {
        let c = parse_csv("t,zeta_1,F\n0.0,1e-3,5\n0.002,2e-3,6\n\n0.004,3e-3,7\n", "d.csv").unwrap();
        assert_eq!(c.names, ["zeta_1", "F"]);
        assert!((c.dt - 0.002).abs() < 1e-15);
        assert_eq!(c.channel("F").unwrap(), [5.0, 6.0, 7.0]);
    }

    #[test]
    fn errors_name_the_line_and_column() {
        let e = parse_csv("t,zeta_1\n0,1\n0.001,NaN\n", "d.csv").unwrap_err();
        assert_eq!(e, "d.csv:3: column zeta_1: NaN is not a finite number");
        let e = parse_csv("t,zeta_1\n0,1\n0.001\n", "d.csv").unwrap_err();
        assert!(e.starts_with("d.csv:3: 1 fields") && e.contains("zeta_1"), "{e}");
        let e = parse_csv("x,zeta_1\n0,1\n", "d.csv").unwrap_err();
        assert!(e.starts_with("d.csv:1:"), "{e}");
        let e = parse_csv("t,zeta_1\n0,1\n0.001,1\n0.003,1\n0.004,1\n", "d.csv").unwrap_err();
        assert!(e.contains("not uniformly spaced"), "{e}");
        let e = parse_csv("t,zeta_1\n0,1\n", "d.csv").unwrap_err();
        assert!(e.contains("1 rows"), "{e}");
    }
}
