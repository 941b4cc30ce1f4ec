//! `kingpin plot`: Figs. 7-14 of the paper and the damage Figs. 15-16 as PNG and SVG files,
//! written into --out all or nothing (the figures and their drawing are [`crate::plot`]).
use crate::args::{parse_one_road, parse_seed, parse_speeds, GridArgs, ModelArgs, Speeds, DEFAULT_SEED};
use crate::messages::fatigue_error;
use crate::mission::{evaluate, DefaultVehicle, Mission};
use crate::plot::{self, MissionPlot, PlotInput};
use clap::Args;
use kingpin::fatigue::SnOptions;
use kingpin::road::IsoClass;
use std::path::{Path, PathBuf};

/// Writes Figs. 7-14 of the paper and the damage Figs. 15-16 as PNG and SVG files
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "Files (each NAME.png and NAME.svg): fig07_iso_classes (S_d of the ISO 8608 classes, log-log), \
                  fig08_footprint (|H_op|^2), fig09_S_df, fig10_H_F (|H_F|), fig11_S_F (for each speed, \
                  against f in Hz), fig12_3sigma_speed (3 sigma_F against v, roads B, C, D and --road), \
                  fig13_F_t (the first 5 s of the realization of --seed), fig14_3sigma_check (3 sigma_F: \
                  spectral against that realization), fig15_rainflow_matrix (rainflow range-mean matrix of \
                  the whole period of that realization at the first speed, 32x32 cells coloured by cycle count, \
                  log scale), fig16_mission_damage (only with --mission: the damage share of each segment, \
                  Dirlik at --k, as kingpin mission). The font is embedded; nothing is read from \
                  the system. Each file is written as NAME.partial and renamed when all are complete."
)]
pub struct PlotArgs {
    /// Directory to write the figures into (created if missing; its parent must exist)
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    #[command(flatten)]
    pub model: ModelArgs,
    /// ISO 8608 road class A..H of Figs. 9, 11, 13 and 14
    #[arg(long, value_name = "CLASS", default_value = "C", value_parser = parse_one_road)]
    pub road: IsoClass,
    /// Speeds in m/s, comma-separated (at most 10)
    #[arg(long, alias = "speed", value_name = "V,...", default_value = "5,10,15,20,25", value_parser = parse_speeds, allow_negative_numbers = true)]
    pub speeds: Speeds,
    /// Seed of the realization of Figs. 13-14
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SEED, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
    /// Figure size in pixels, WIDTHxHEIGHT (600x400 .. 4000x4000)
    #[arg(long, value_name = "WxH", default_value = "1000x700", value_parser = parse_size, allow_negative_numbers = true)]
    pub size: (u32, u32),
    /// Mission profile (as kingpin mission) whose damage shares Fig. 16 shows; without it Fig. 16
    /// is not written
    #[arg(long, value_name = "FILE")]
    pub mission: Option<PathBuf>,
    /// Slope k of the S-N line N dF^k = C for Fig. 16 (with --mission)
    #[arg(long, value_name = "K", default_value_t = kingpin::fatigue::DEFAULT_K, allow_negative_numbers = true, requires = "mission")]
    pub k: f64,
    /// Cycles N_ref of the life DEL in Fig. 16's title (with --mission)
    #[arg(long = "n-ref", value_name = "N", default_value_t = kingpin::fatigue::DEFAULT_N_REF, allow_negative_numbers = true, requires = "mission")]
    pub n_ref: f64,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || {
        format!(
            "{s:?} is not WIDTHxHEIGHT in pixels between {}x{} and {max}x{max}",
            plot::MIN_SIZE.0,
            plot::MIN_SIZE.1,
            max = plot::MAX_SIZE
        )
    };
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if w < plot::MIN_SIZE.0 || h < plot::MIN_SIZE.1 || w > plot::MAX_SIZE || h > plot::MAX_SIZE {
        return Err(bad());
    }
    Ok((w, h))
}

/// The figures of `kingpin plot`, PNG and SVG, written into --out all or nothing.
pub fn plot(o: &PlotArgs) -> Result<String, String> {
    if o.speeds.len() > plot::MAX_SPEEDS {
        return Err(format!(
            "--speeds: {} speeds given, at most {} (one colour each)",
            o.speeds.len(),
            plot::MAX_SPEEDS
        ));
    }
    let vehicle = o.model.params_for("plot")?;
    // The mission is read and evaluated before --out is touched: a bad file writes nothing.
    let mission = o.mission.as_ref().map(|path| mission_plot(o, path)).transpose()?;
    let created = plot::prepare_out_dir(&o.out)?;
    let input = PlotInput {
        params: vehicle.params,
        f_max: vehicle.f_max,
        road: o.road,
        speeds: o.speeds.clone(),
        seed: o.seed,
        mission,
    };
    let result = write_figures(o, &input, created);
    if result.is_err() && created {
        let _ = std::fs::remove_dir(&o.out);
    }
    result
}

/// The damage shares of the --mission file for Fig. 16, Dirlik at --k.
fn mission_plot(o: &PlotArgs, path: &Path) -> Result<MissionPlot, String> {
    let sn = SnOptions {
        k: o.k,
        n_ref: o.n_ref,
    };
    sn.validate().map_err(|e| fatigue_error(e, None))?;
    let grid = GridArgs {
        f_max: None,
        points: None,
    };
    let m = Mission::load(path).map_err(|e| format!("--mission: {e}"))?;
    let r = evaluate(&m, &DefaultVehicle::corrected(), sn, &grid, None)
        .map_err(|e| format!("--mission: {}: {e}", path.display()))?;
    Ok(MissionPlot::new(path, sn, &r))
}

/// Computes and renders every figure, then writes them all into --out: the "wrote" lines.
fn write_figures(o: &PlotArgs, input: &PlotInput, created: bool) -> Result<String, String> {
    let figures = plot::figures(input)?;
    let mut files = Vec::new();
    let mut s = String::new();
    for fig in &figures {
        let r = plot::render(fig, o.size)?;
        s.push_str(&format!(
            "wrote {}.png, .svg ({}x{} px): {}\n",
            o.out.join(r.name).display(),
            o.size.0,
            o.size.1,
            r.title
        ));
        files.push((format!("{}.png", r.name), r.png));
        files.push((format!("{}.svg", r.name), r.svg.into_bytes()));
    }
    plot::write_all(&o.out, &files, created)?;
    Ok(s)
}
