//! `kingpin params`: the complete parameter set as a TOML vehicle file, or as an SSP 1.0
//! parameter-values file.
use crate::args::ModelArgs;
use crate::output::write_atomically;
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::model::Preset;
use std::path::{Path, PathBuf};

/// Prints the complete parameter set as a TOML vehicle file, or writes it as SSP 1.0
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "The TOML has one key per paper symbol with the FMU's parameter names (m_S, m_T, I_S, \
                  I_T, m_11 .. L_56, v, g), each with its unit and meaning in a comment, and the road \
                  and band keys (S_d0, Omega_0, w, L_min, L_max, l_op, f_max) in the [road] table. \
                  Edit it, keep only the keys you change, and pass it to any command with --vehicle."
)]
pub struct ParamsArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Write an SSP 1.0 parameter-values file (ssv:ParameterSet, the FMU's names and units)
    /// instead of printing TOML
    #[arg(long, value_name = "OUT.ssv")]
    pub ssv: Option<PathBuf>,
}

pub fn params(o: &ParamsArgs) -> Result<String, String> {
    let v = o.model.vehicle()?;
    o.model.note_if_unstable(
        "params",
        &v,
        "the FMU refuses this set at initialization, and every command that computes a response refuses it",
    );
    let Some(path) = &o.ssv else {
        return Ok(v.to_toml());
    };
    let name = ssv_name(&o.model, &v);
    let doc = crate::ssv::to_ssv(&v, &name);
    write_atomically(path, doc.as_bytes()).map_err(|e| format!("--ssv: {e}"))?;
    Ok(format!(
        "wrote {}: SSP 1.0 parameter set {name:?}, {} parameters\n",
        path.display(),
        crate::ssv::parameters(&v).len()
    ))
}

/// The name of the SSP parameter set: the vehicle file's stem, else the preset's name.
fn ssv_name(model: &ModelArgs, v: &Vehicle) -> String {
    model
        .vehicle
        .as_deref()
        .and_then(Path::file_stem)
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| {
            Preset::NAMES
                .iter()
                .find(|(_, p)| *p == v.base)
                .unwrap()
                .0
                .to_string()
        })
}
