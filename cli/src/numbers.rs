//! How numbers are printed (docs/cli.md, "Conventions"): a time as the multiple of the step
//! that it is, sizes in SI units, and the width of a table's label column.

/// t = j·dt as the decimal multiple of dt's shortest decimal form: `99.984`, never the
/// `99.98400000000001` of the product in floating point. Exact: the digits of dt times j in
/// integer arithmetic (the shortest form of j·dt in floating point where that overflows).
pub fn time_text(j: u64, dt: f64) -> String {
    exact_multiple(j, dt).unwrap_or_else(|| format!("{}", j as f64 * dt))
}

/// [`time_text`] in the form of a CSV number column: with a decimal point (`0.0`, `600.0`),
/// as the shortest round-trip form of Rust prints whole numbers.
pub fn time_csv(j: u64, dt: f64) -> String {
    let mut s = time_text(j, dt);
    if !s.contains(['.', 'e', 'i', 'N']) {
        s.push_str(".0");
    }
    s
}

fn exact_multiple(j: u64, dt: f64) -> Option<String> {
    if !(dt.is_finite() && dt > 0.0) {
        return None;
    }
    // dt = digits × 10^(exp − decimals of the mantissa), from its shortest form "d.ddde±x".
    let sci = format!("{dt:e}");
    let (mantissa, exp) = sci.split_once('e')?;
    let exp: i32 = exp.parse().ok()?;
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits: u128 = format!("{int}{frac}").parse().ok()?;
    let scale = exp - frac.len() as i32;
    let n = digits.checked_mul(j as u128)?;
    let text = if scale >= 0 {
        let pow = 10u128.checked_pow(scale as u32)?;
        n.checked_mul(pow)?.to_string()
    } else {
        let places = (-scale) as usize;
        let s = format!("{n:0>width$}", width = places + 1);
        let (i, f) = s.split_at(s.len() - places);
        let f = f.trim_end_matches('0');
        if f.is_empty() {
            i.to_string()
        } else {
            format!("{i}.{f}")
        }
    };
    (text.len() <= 40).then_some(text)
}

/// A byte count in SI units, 3 significant digits: `1.23 GB`, `512 MB`.
pub fn bytes_text(bytes: u64) -> String {
    let b = bytes as f64;
    for (unit, size) in [("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)] {
        if b >= size {
            return format!("{} {unit}", significant(b / size));
        }
    }
    format!("{bytes} B")
}

fn significant(x: f64) -> String {
    let decimals = if x >= 100.0 {
        0
    } else if x >= 10.0 {
        1
    } else {
        2
    };
    format!("{x:.decimals$}")
}

/// A count with thin groups of three digits for the eye: `3 600 000`.
pub fn count_text(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// The width of a text table's first column: its header or its longest label, so that long
/// labels such as `profile(NAME)` keep the columns aligned (and the default labels A..H keep
/// the width of the header `road`).
pub fn label_width<'a>(header: &str, labels: impl IntoIterator<Item = &'a str>) -> usize {
    labels
        .into_iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(0)
        .max(header.chars().count())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_time_is_the_multiple_of_its_step() {
        assert_eq!(99984.0 * 0.001, 99.98400000000001);
        assert_eq!(time_text(99_984, 0.001), "99.984");
        assert_eq!(time_text(0, 0.001), "0");
        assert_eq!(time_text(3, 0.1), "0.3");
        assert_eq!(time_text(600_000, 0.001), "600");
        assert_eq!(time_text(7, 2.5e-4), "0.00175");
        assert_eq!(time_text(3, 20.0), "60");
        assert_eq!(time_text(12, 1.0 / 3.0), "3.9999999999999996");
        assert_eq!(time_csv(0, 0.001), "0.0");
        assert_eq!(time_csv(3, 0.1), "0.3");
        assert_eq!(time_csv(1000, 0.001), "1.0");
    }

    #[test]
    fn every_exact_time_reads_back_as_the_nearest_double_of_the_product() {
        for dt in [0.001, 0.0005, 0.02, 0.1, 1e-5, 0.004] {
            for j in [1u64, 7, 999, 12_345, 3_600_000, 1 << 40] {
                let t: f64 = time_text(j, dt).parse().unwrap();
                let exact = j as f64 * dt;
                assert!(
                    (t - exact).abs() <= 2.0 * f64::EPSILON * exact,
                    "{j} x {dt}: {t} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn sizes_and_counts_are_readable() {
        assert_eq!(bytes_text(999), "999 B");
        assert_eq!(bytes_text(1_234_567_890), "1.23 GB");
        assert_eq!(bytes_text(16_000_000_000), "16.0 GB");
        assert_eq!(bytes_text(512_000_000), "512 MB");
        assert_eq!(count_text(3_600_000), "3 600 000");
        assert_eq!(count_text(999), "999");
    }

    #[test]
    fn the_label_column_is_as_wide_as_its_longest_label() {
        assert_eq!(label_width("road", ["B", "C"]), 4);
        assert_eq!(label_width("road", ["profile(road.csv)"]), 17);
    }
}
