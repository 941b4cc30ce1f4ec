//! `kingpin frequencies`: the natural frequencies of the undamped model, eqs. (71)-(74).
use crate::args::{CsvArgs, ModelArgs};
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::model::Model;

/// Natural frequencies of the undamped model, eqs. (71)-(74)
#[derive(Debug, Args)]
#[command(long_about = None, after_help = "CSV header: mode,f_hz")]
pub struct FrequenciesArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub output: CsvArgs,
}

/// The CSV header of `kingpin frequencies`.
pub const FREQUENCIES_HEADER: &str = "mode,f_hz";

/// The natural frequencies f_1..f_9 [Hz] of the undamped model, eqs. (71)-(74) (M and K alone,
/// so any valid set has them, stable or not).
pub fn natural_frequencies(v: &Vehicle) -> Result<Vec<f64>, String> {
    let model = Model::new(&v.params).map_err(|e| e.to_string())?;
    Ok(model.natural_frequencies().to_vec())
}

pub fn frequencies(o: &FrequenciesArgs) -> Result<String, String> {
    let v = o.model.vehicle()?;
    o.model.note_if_unstable(
        "frequencies",
        &v,
        "the natural frequencies of eqs. (71)-(73) are those of M and K alone, but every command that computes a response refuses this set",
    );
    Ok(frequencies_text(&natural_frequencies(&v)?, &o.output))
}

/// The text table (`f_i = ... Hz`) or the CSV of `f`.
fn frequencies_text(f: &[f64], output: &CsvArgs) -> String {
    let mut s = String::new();
    if output.csv {
        s.push_str(FREQUENCIES_HEADER);
        s.push('\n');
        for (i, fi) in f.iter().enumerate() {
            if output.full_precision {
                s.push_str(&format!("{},{fi:?}\n", i + 1));
            } else {
                s.push_str(&format!("{},{fi:.6}\n", i + 1));
            }
        }
    } else {
        for (i, fi) in f.iter().enumerate() {
            s.push_str(&format!("f_{} = {fi:.2} Hz\n", i + 1));
        }
    }
    s
}
