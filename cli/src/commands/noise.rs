//! `kingpin noise`: the band-limited random drive with which a rig's FRF is identified.
use crate::args::{parse_seed, TimeStepArgs, DEFAULT_SEED};
use crate::output::{self, TimeHistoryArgs};
use crate::rig::{parse_band, parse_names, Band, Columns, Names};
use clap::Args;
use kingpin::io::rpc3::ChannelInfo;
use kingpin::rig::noise::{band_noise, NoiseOptions};

/// Band-limited random drive for identifying a rig (docs/rig.md)
#[derive(Debug, Args)]
#[command(
    long_about = None,
    mut_arg("dt", |a| a.help("Sample interval in s")),
    after_help = "Each channel is a random-phase multisine: every line k/duration Hz of the band \
                  at one amplitude, phases from the seeded generator, channel after channel, so \
                  the spectrum is flat in the band and zero outside and the channels are \
                  uncorrelated. --rms is the RMS over the full-level part; raised-cosine tapers \
                  ramp the drive in and out. Then `kingpin frf` identifies the rig from this \
                  drive and its response (docs/rig.md)."
)]
pub struct NoiseArgs {
    /// The band F1,F2 in Hz (0 <= F1 < F2 <= 1/(2 dt))
    #[arg(long, value_name = "F1,F2", value_parser = parse_band, allow_hyphen_values = true)]
    pub band: Band,
    /// RMS of each channel over its full-level part, in the channels' unit
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub rms: f64,
    /// Duration in s
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: f64,
    /// Number of drive channels
    #[arg(long, value_name = "N", default_value_t = 1, allow_negative_numbers = true)]
    pub channels: i64,
    #[command(flatten)]
    pub step: TimeStepArgs,
    /// Length of each taper (start and end) in s [default: 1 s, at most a tenth of --duration]
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub taper: Option<f64>,
    /// The channel names, comma-separated, one per channel [default: zeta_1..zeta_N]
    #[arg(long, value_name = "NAMES", value_parser = parse_names)]
    pub names: Option<Names>,
    /// The channels' unit
    #[arg(long, value_name = "UNIT", default_value = "m")]
    pub units: String,
    /// Seed of the random phases (an integer 0..2147483647, as the FMU's seed)
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SEED, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
    #[command(flatten)]
    pub out: TimeHistoryArgs,
}

pub fn noise(o: &NoiseArgs) -> Result<String, String> {
    if o.channels < 1 {
        return Err(format!(
            "--channels: {} is not a number of channels >= 1",
            o.channels
        ));
    }
    let channels = o.channels as usize;
    let names: Vec<String> = match &o.names {
        Some(n) if n.len() != channels => {
            return Err(format!("--names: {} names for --channels {channels}", n.len()))
        }
        Some(n) => n.clone(),
        None => (1..=channels).map(|k| format!("zeta_{k}")).collect(),
    };
    let opts = NoiseOptions {
        f_lo: o.band.lo,
        f_hi: o.band.hi,
        rms: o.rms,
        duration: o.duration,
        dt: o.step.dt,
        channels,
        seed: o.seed,
        taper: o.taper.unwrap_or_else(|| (o.duration / 10.0).min(1.0)),
    };
    opts.validate().map_err(|e| e.0)?;
    o.out.format()?;
    let values = band_noise(&opts).map_err(|e| e.0)?;
    let info: Vec<ChannelInfo> = names.iter().map(|n| ChannelInfo::new(n, &o.units)).collect();
    let mut cols = Columns::new(info, o.step.dt, values);
    let w = output::write("noise", &o.out, &mut cols, "--duration and --dt")?;
    Ok(format!("{}\n", w.summary()))
}
