//! `kingpin rainflow`: the rainflow cycles of a load history (ASTM E1049-85) and its
//! damage-equivalent load.
use crate::args::SnArgs;
use crate::messages::fatigue_error;
use clap::Args;
use kingpin::fatigue::RainflowOptions;
use std::path::PathBuf;

/// Rainflow cycles of a load history (ASTM E1049-85) and its damage-equivalent load
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "FILE is a CSV with a header line (one column is counted, F by default) or an RPC \
                  III file (.rsp, .tim, .drv: the channel of that name). Ranges, not amplitudes; the \
                  residue counts as half cycles; DEL = (sum n_i dF_i^k / N_ref)^(1/k). CSV header: \
                  range,mean,count (count 0.5 for a half cycle; with --bins a BxB range-mean \
                  matrix). The summary (cycles, DEL, largest range) goes to stderr."
)]
pub struct RainflowArgs {
    /// The load history
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Column (CSV) or channel (RPC III) to count
    #[arg(long, value_name = "NAME", default_value = kingpin::io::column::DEFAULT_COLUMN)]
    pub column: String,
    #[command(flatten)]
    pub sn: SnArgs,
    /// Count into a B x B range-mean matrix instead of one row per cycle
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    pub bins: Option<usize>,
    /// Print the cycles as CSV on stdout
    #[arg(long)]
    pub csv: bool,
}

/// `kingpin rainflow`: cycles to stdout as they are counted (--csv), the summary to stderr.
pub fn rainflow(o: &RainflowArgs) -> Result<String, String> {
    let opts = RainflowOptions {
        sn: o.sn.options(),
        bins: o.bins,
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let csv: Option<&mut dyn std::io::Write> = if o.csv { Some(&mut out) } else { None };
    let summary = kingpin::io::column::rainflow_file(&o.file, &o.column, &opts, csv)
        .map_err(|e| fatigue_error(e, Some(&o.file)))?;
    drop(out);
    eprintln!("kingpin rainflow: {}: {summary}", o.file.display());
    // The same numbers for scripts, in the shortest form that reads back to the same double.
    eprintln!(
        "kingpin rainflow: totals: sum_n_sk={} del={} cycles={} max_range={} max_residue={}",
        summary.sum_n_sk,
        summary.del(),
        summary.cycles(),
        summary.max_range,
        summary.max_residue
    );
    Ok(String::new())
}
