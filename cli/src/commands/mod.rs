//! The subcommands, one module each: its flags (the `Args` struct clap reads), the function
//! that computes its result as typed rows (for the CLI and for other callers, such as a
//! Python binding, that parse the same flags), and the text it prints. Each command returns
//! its stdout text, or the message of an error (which names the flag or parameter) for stderr.
//!
//! The flag groups that several commands share are in [`crate::args`].
#![allow(non_snake_case)]

pub mod analyze;
pub mod drive;
pub mod extremes;
pub mod fatigue;
pub mod frequencies;
pub mod realize;
pub mod road;
pub mod simulate;
pub mod spectra;

use crate::args::GridArgs;
use crate::messages::fatigue_error;
use crate::numbers::label_width;
use crate::output::write_atomically;
use crate::{Command, ParamsArgs, PlotArgs, RainflowArgs};
use kingpin::fatigue::spectral::csv_number;
use kingpin::fatigue::RainflowOptions;
use kingpin::fatigue::SnOptions;
use kingpin::model::Preset;
use std::path::Path;

/// Runs `cmd`: its stdout text, or the error message for stderr.
pub fn run(cmd: &Command) -> Result<String, String> {
    match cmd {
        Command::Frequencies(a) => frequencies::frequencies(a),
        Command::Analyze(a) => analyze::analyze(a),
        Command::Spectra(a) => spectra::spectra(a),
        Command::Extremes(a) => extremes::extremes(a),
        Command::Realize(a) => realize::realize(a),
        Command::Road(a) => road::road(a),
        Command::Drive(a) => drive::drive(a),
        Command::Simulate(a) => simulate::simulate(a),
        Command::Params(a) => params(a),
        Command::Rainflow(a) => rainflow(a),
        Command::Fatigue(a) => fatigue::fatigue(a),
        Command::Mission(a) => mission(a),
        Command::Plot(a) => plot(a),
    }
}

/// `kingpin mission`: per segment hours, DEL and damage share; the life DEL and the rig hours.
fn mission(o: &crate::MissionArgs) -> Result<String, String> {
    use crate::mission::{
        evaluate, Mission, TimeDomain, HEADER, SUMMARY_HEADER, TIME_DOMAIN_COLUMNS,
        TIME_DOMAIN_SUMMARY_COLUMNS,
    };
    let sn = o.sn.options();
    sn.validate().map_err(|e| fatigue_error(e, None))?;
    o.grid.validate()?;
    if let Some(h) = o.td_hours.filter(|h| !(h.is_finite() && *h > 0.0)) {
        return Err(format!("--td-hours: {h} is not a duration > 0 in h"));
    }
    if !(o.td_duration.is_finite() && o.td_duration > 0.0) {
        return Err(format!(
            "--td-duration: {} is not a duration > 0 in s",
            o.td_duration
        ));
    }
    let td = o.time_domain.then_some(TimeDomain {
        // --td-hours, the old spelling in hours, stays for scripts.
        seconds: o.td_hours.map_or(o.td_duration, |h| h * 3600.0),
        seed: o.seed,
    });
    let m = Mission::load(&o.file)?;
    let r = evaluate(&m, sn, &o.grid, td.as_ref()).map_err(|e| format!("{}: {e}", o.file.display()))?;
    let opt = |x: Option<f64>| x.map_or(String::new(), csv_number);
    if let Some(path) = &o.summary_csv {
        let rig_text = r.rig.map_or(",".to_string(), |(seg, hours)| {
            format!("{seg},{}", csv_number(hours))
        });
        let mut row = format!(
            "{SUMMARY_HEADER}{}\n{},{},{rig_text}",
            if td.is_some() {
                format!(",{TIME_DOMAIN_SUMMARY_COLUMNS}")
            } else {
                String::new()
            },
            csv_number(m.life_km),
            csv_number(r.del_life),
        );
        if let Some((del, rig)) = r.rainflow {
            row.push_str(&format!(",{},{}", csv_number(del), opt(rig)));
        }
        row.push('\n');
        write_atomically(path, row.as_bytes()).map_err(|e| format!("--summary-csv: {e}"))?;
    }
    eprintln!(
        "kingpin mission: life {} km in {:.1} h: DEL_life = {:.1} N (Dirlik, k = {}, N_ref = {})",
        m.life_km,
        r.segments.iter().map(|s| s.hours).sum::<f64>(),
        r.del_life,
        sn.k,
        sn.n_ref
    );
    if let Some((del, _)) = r.rainflow {
        eprintln!(
            "kingpin mission: DEL_life = {del:.1} N by rainflow of the time-domain series ({:.1} s counted)",
            r.segments
                .iter()
                .filter_map(|s| s.rainflow.as_ref().map(|x| x.seconds))
                .sum::<f64>()
        );
    }
    match (r.rig, &m.rig) {
        (Some((seg, hours)), Some(rig)) => {
            eprintln!(
                "kingpin mission: the rig replays segment {seg} scaled by {}: {hours:.2} h give the life damage",
                rig.scale
            );
            if let Some((_, Some(h))) = r.rainflow {
                eprintln!("kingpin mission: by rainflow of the time-domain series: {h:.2} h");
            }
        }
        _ => eprintln!("kingpin mission: no [rig] table: no rig duration"),
    }
    let mut s = String::new();
    if o.csv {
        s.push_str(HEADER);
        if td.is_some() {
            s.push(',');
            s.push_str(TIME_DOMAIN_COLUMNS);
        }
        s.push('\n');
        for (i, g) in r.segments.iter().enumerate() {
            s.push_str(&format!(
                "{},{},{},{},{},{},{}",
                i + 1,
                crate::roads::csv_field(&g.label),
                csv_number(g.v),
                crate::roads::csv_field(&g.vehicle),
                csv_number(g.hours),
                csv_number(g.del_dirlik),
                csv_number(g.damage_share)
            ));
            if let Some(x) = &g.rainflow {
                s.push_str(&format!(
                    ",{},{},{}",
                    csv_number(x.del),
                    csv_number(x.damage_share),
                    csv_number(x.seconds)
                ));
            }
            s.push('\n');
        }
    } else {
        let w = label_width("road", r.segments.iter().map(|g| g.label.as_str()));
        let wv = label_width("vehicle   ", r.segments.iter().map(|g| g.vehicle.as_str()));
        s.push_str(&format!(
            "segment  {:<w$}  v [m/s]  {:<wv$}     hours  DEL_dirlik [N]  damage share",
            "road", "vehicle"
        ));
        if td.is_some() {
            s.push_str("  DEL_rainflow [N]  share (rainflow)");
        }
        s.push('\n');
        for (i, g) in r.segments.iter().enumerate() {
            s.push_str(&format!(
                "{:>7}  {:<w$}  {:>7}  {:<wv$}  {:>8.1}  {:>14.1}  {:>12.4}",
                i + 1,
                g.label,
                g.v,
                g.vehicle,
                g.hours,
                g.del_dirlik,
                g.damage_share
            ));
            if let Some(x) = &g.rainflow {
                s.push_str(&format!("  {:>16.1}  {:>16.4}", x.del, x.damage_share));
            }
            s.push('\n');
        }
    }
    Ok(s)
}

/// `kingpin rainflow`: cycles to stdout as they are counted (--csv), the summary to stderr.
fn rainflow(o: &RainflowArgs) -> Result<String, String> {
    let opts = RainflowOptions {
        sn: o.sn.options(),
        bins: o.bins,
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let csv: Option<&mut dyn std::io::Write> = if o.csv { Some(&mut out) } else { None };
    let summary = kingpin::fatigue::csv::rainflow_file(&o.file, &o.column, &opts, csv)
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

fn params(o: &ParamsArgs) -> Result<String, String> {
    let v = o.model.vehicle()?;
    o.model.note_if_unstable(
        "params",
        &v,
        "the FMU refuses this set at initialization, and every command that computes a response refuses it",
    );
    let Some(path) = &o.ssv else {
        return Ok(v.to_toml());
    };
    let name = o
        .model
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
        });
    let doc = crate::ssv::to_ssv(&v, &name);
    write_atomically(path, doc.as_bytes()).map_err(|e| format!("--ssv: {e}"))?;
    Ok(format!(
        "wrote {}: SSP 1.0 parameter set {name:?}, {} parameters\n",
        path.display(),
        crate::ssv::parameters(&v).len()
    ))
}

/// The figures of `kingpin plot`, PNG and SVG, written into --out all or nothing.
fn plot(o: &PlotArgs) -> Result<String, String> {
    if o.speeds.len() > crate::plot::MAX_SPEEDS {
        return Err(format!(
            "--speeds: {} speeds given, at most {} (one colour each)",
            o.speeds.len(),
            crate::plot::MAX_SPEEDS
        ));
    }
    let vehicle = o.model.params_for("plot")?;
    // The mission is read and evaluated before --out is touched: a bad file writes nothing.
    let mission = match &o.mission {
        Some(path) => {
            use crate::mission::{evaluate, Mission};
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
            let r =
                evaluate(&m, sn, &grid, None).map_err(|e| format!("--mission: {}: {e}", path.display()))?;
            Some(crate::plot::MissionPlot::new(path, sn, &r))
        }
        None => None,
    };
    let created = crate::plot::prepare_out_dir(&o.out)?;
    let input = crate::plot::PlotInput {
        params: vehicle.params,
        f_max: vehicle.f_max,
        road: o.road,
        speeds: o.speeds.clone(),
        seed: o.seed,
        mission,
    };
    let result = (|| {
        let figures = crate::plot::figures(&input)?;
        let mut files = Vec::new();
        let mut s = String::new();
        for fig in &figures {
            let r = crate::plot::render(fig, o.size)?;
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
        crate::plot::write_all(&o.out, &files, created)?;
        Ok(s)
    })();
    if result.is_err() && created {
        let _ = std::fs::remove_dir(&o.out);
    }
    result
}
