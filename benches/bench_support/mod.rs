//! What the timing benches share (included with `#[path]`): their arguments and the median of
//! the repeats.
#![allow(dead_code)]

/// The arguments after the program's name, without those starting with `--` (`cargo bench`
/// appends `--bench`).
pub fn positional_args() -> Vec<String> {
    std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect()
}

/// The median of the times `t` (of an even count, the upper of the two middle ones).
pub fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}
