//! `kingpin extremes`: the crossing rates of F and its largest value over a test duration
//! (Rice, Davenport) for every road x speed; with `--tire-liftoff` the linear model's tire
//! lift-off check per axle instead.
#![allow(non_snake_case)]

use crate::args::{parse_speeds, CsvArgs, GridArgs, ModelArgs, RoadArgs, Speeds};
use crate::messages::{spectral_error, warn};
use crate::numbers::label_width;
use crate::roads::{csv_field, NamedRoad};
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::spectral::Spectral;

/// Crossing rates of F and its largest value over a test duration (Rice, Davenport)
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "From the spectral moments m0, m2, m4 of S_F. CSV header:\n\
                  road,v,sigma_F,nu_0,nu_p,alpha_2,upcrossings_3sigma_per_h,duration,expected_max_F,\
                  max_F_1pct,F_total_max,F_total_min"
)]
pub struct ExtremesArgs {
    #[command(flatten)]
    pub road: RoadArgs,
    /// Speeds in m/s, comma-separated
    #[arg(long, alias = "speed", value_name = "V,...", default_value = "5,10,15,20,25", value_parser = parse_speeds, allow_negative_numbers = true)]
    pub speeds: Speeds,
    /// Duration of the test in s
    #[arg(
        long,
        value_name = "S",
        default_value_t = 3600.0,
        allow_negative_numbers = true
    )]
    pub duration: f64,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub output: CsvArgs,
    /// Per axle instead: the probability that the linear dynamic tire force exceeds the static
    /// load (the wheel would lift off) and the Rice rate of those events per hour; warns where
    /// the linear model is not valid
    #[arg(long = "tire-liftoff", alias = "lift-off")]
    pub tire_liftoff: bool,
}

/// A row of `kingpin extremes` (its --csv columns).
#[derive(Debug, Clone, PartialEq)]
pub struct ExtremesRow {
    pub road: String,
    pub v: f64,
    pub sigma_F: f64,
    pub nu_0: f64,
    pub nu_p: f64,
    pub alpha_2: f64,
    pub upcrossings_3sigma_per_h: f64,
    pub duration: f64,
    pub expected_max_F: f64,
    pub max_F_1pct: f64,
    pub F_total_max: f64,
    pub F_total_min: f64,
}

impl ExtremesRow {
    /// The numbers of the row, in the order of [`EXTREMES_HEADER`] after the road.
    pub fn values(&self) -> [f64; 11] {
        [
            self.v,
            self.sigma_F,
            self.nu_0,
            self.nu_p,
            self.alpha_2,
            self.upcrossings_3sigma_per_h,
            self.duration,
            self.expected_max_F,
            self.max_F_1pct,
            self.F_total_max,
            self.F_total_min,
        ]
    }
}

/// The --csv header of `kingpin extremes`.
pub const EXTREMES_HEADER: &str = "road,v,sigma_F,nu_0,nu_p,alpha_2,upcrossings_3sigma_per_h,duration,expected_max_F,max_F_1pct,F_total_max,F_total_min";

/// A row of `kingpin extremes --tire-liftoff` (its --csv columns).
#[derive(Debug, Clone, PartialEq)]
pub struct LiftoffRow {
    pub road: String,
    pub v: f64,
    /// 1-based.
    pub axle: usize,
    pub N0: f64,
    pub sigma_T: f64,
    pub p_liftoff: f64,
    pub liftoffs_per_h: f64,
    pub liftoffs_in_duration: f64,
}

impl LiftoffRow {
    /// The numbers of the row, in the order of [`LIFTOFF_HEADER`] after the road (the axle as a
    /// number).
    pub fn values(&self) -> [f64; 7] {
        [
            self.v,
            self.axle as f64,
            self.N0,
            self.sigma_T,
            self.p_liftoff,
            self.liftoffs_per_h,
            self.liftoffs_in_duration,
        ]
    }
}

/// The --csv header of `kingpin extremes --tire-liftoff`.
pub const LIFTOFF_HEADER: &str = "road,v,axle,N0,sigma_T,p_liftoff,liftoffs_per_h,liftoffs_in_duration";

/// The table of `kingpin extremes`: the extremes of F, or with --tire-liftoff the tires'.
#[derive(Debug, Clone, PartialEq)]
pub enum ExtremesTable {
    Extremes(Vec<ExtremesRow>),
    Liftoff(Vec<LiftoffRow>),
}

/// The rows of `kingpin extremes` (the table of its --csv): one per road x speed (x axle with
/// --tire-liftoff), road-major. `vehicle` is the checked parameter set
/// ([`ModelArgs::params_for`]); `warning` receives each of the command's warnings as it arises.
pub fn extremes_rows(
    o: &ExtremesArgs,
    vehicle: &Vehicle,
    warning: &mut dyn FnMut(String),
) -> Result<ExtremesTable, String> {
    check_duration(o.duration)?;
    let params = vehicle.params;
    let spectral = Spectral::new(&params, o.grid.spectral_options(vehicle)).map_err(spectral_error)?;
    let roads = o.road.roads(&params.road)?;
    if o.tire_liftoff {
        return lift_off_rows(&spectral, &roads, &o.speeds, o.duration, warning).map(ExtremesTable::Liftoff);
    }
    let mut rows = Vec::new();
    for road in &roads {
        for &v in &o.speeds {
            let row = extremes_row(&spectral, road, v, o.duration)?;
            if row.F_total_min < 0.0 {
                warning(format!(
                    "road {} at {v} m/s: the expected largest dynamic force over {} s \
                     ({:.0} N) exceeds F_stat = {:.0} N: the kingpin would lift off, where the linear model is not valid",
                    road.label, row.duration, row.expected_max_F, spectral.model.statics.F_stat
                ));
            }
            rows.push(row);
        }
    }
    Ok(ExtremesTable::Extremes(rows))
}

fn check_duration(duration: f64) -> Result<(), String> {
    if !(duration.is_finite() && duration > 0.0) {
        return Err(format!("--duration: {duration} is not a duration > 0 in s"));
    }
    Ok(())
}

/// The rates and extremes of F at `road` and speed `v` over `duration` s, from the spectral
/// moments of S_F (`spectral::extremes`).
fn extremes_row(spectral: &Spectral, road: &NamedRoad, v: f64, duration: f64) -> Result<ExtremesRow, String> {
    let F_stat = spectral.model.statics.F_stat;
    let m = spectral.moments_psd(&road.psd, v).map_err(spectral_error)?;
    let too_short = || {
        format!(
            "--duration: {duration} s holds only {:.2} zero up-crossings of F at road {} and {v} m/s; \
             the extreme-value formulas need several (use a longer duration)",
            m.nu_0() * duration,
            road.label
        )
    };
    let e_max = m.expected_max(duration).ok_or_else(too_short)?;
    let a_1pct = m.level_exceeded(duration, 0.01).ok_or_else(too_short)?;
    Ok(ExtremesRow {
        road: road.label.clone(),
        v,
        sigma_F: m.sigma(),
        nu_0: m.nu_0(),
        nu_p: m.nu_p(),
        alpha_2: m.alpha_2(),
        upcrossings_3sigma_per_h: m.upcrossing_rate(3.0 * m.sigma()) * 3600.0,
        duration,
        expected_max_F: e_max,
        max_F_1pct: a_1pct,
        F_total_max: F_stat + e_max,
        F_total_min: F_stat - e_max,
    })
}

/// `extremes --tire-liftoff`: per road, speed and axle the linear model's lift-off check; a
/// warning for the axle that lifts off most often (at least once in `duration`), if any.
fn lift_off_rows(
    spectral: &Spectral,
    roads: &[NamedRoad],
    speeds: &[f64],
    duration: f64,
    warning: &mut dyn FnMut(String),
) -> Result<Vec<LiftoffRow>, String> {
    let mut rows = Vec::new();
    for road in roads {
        for &v in speeds {
            let checks = spectral.tire_liftoff_psd(&road.psd, v).map_err(spectral_error)?;
            let mut worst: Option<(usize, f64)> = None;
            for (i, c) in checks.iter().enumerate() {
                let (per_h, n) = (c.rate * 3600.0, c.rate * duration);
                rows.push(LiftoffRow {
                    road: road.label.clone(),
                    v,
                    axle: i + 1,
                    N0: c.N0,
                    sigma_T: c.moments.sigma(),
                    p_liftoff: c.probability,
                    liftoffs_per_h: per_h,
                    liftoffs_in_duration: n,
                });
                if n >= 1.0 && worst.map_or(true, |(_, m)| n > m) {
                    worst = Some((i, n));
                }
            }
            if let Some((i, n)) = worst {
                warning(format!(
                    "road {} at {v} m/s: the linear tire force of axle {} falls below zero about {n:.0} times in {duration} s \
                     (P = {:.2e}): the wheels lift off, where the linear model is not valid; use `kingpin simulate --tire-liftoff`",
                    road.label,
                    i + 1,
                    checks[i].probability
                ));
            }
        }
    }
    Ok(rows)
}

/// Rates and extremes over a duration for every road × speed (`spectral::extremes`).
pub fn extremes(o: &ExtremesArgs) -> Result<String, String> {
    check_duration(o.duration)?;
    let vehicle = o.model.params_for("extremes")?;
    Ok(match extremes_rows(o, &vehicle, &mut |w| warn("extremes", &w))? {
        ExtremesTable::Extremes(rows) => extremes_text(&rows, &o.output),
        ExtremesTable::Liftoff(rows) => lift_off_text(&rows, &o.output),
    })
}

/// The text table or the CSV of `rows`.
fn extremes_text(rows: &[ExtremesRow], output: &CsvArgs) -> String {
    let (csv, full) = (output.csv, output.full_precision);
    let w = label_width("road", rows.iter().map(|r| r.road.as_str()));
    let mut s = if csv {
        format!("{EXTREMES_HEADER}\n")
    } else {
        format!("{:<w$}  v [m/s]  sigma_F [N]  nu_0 [Hz]  nu_p [Hz]  alpha_2  3sigma up/h  E[max F] [N]  1% level [N]  F_total max/min [N]\n", "road")
    };
    for r in rows {
        let letter = if csv { csv_field(&r.road) } else { r.road.clone() };
        let values = r.values();
        let [v, sigma, nu_0, nu_p, alpha_2, per_h, duration, e_max, a_1pct, hi, lo] = values;
        if full {
            s.push_str(&letter);
            for x in values {
                s.push_str(&format!(",{x:?}"));
            }
            s.push('\n');
        } else if csv {
            s.push_str(&format!(
                "{letter},{v},{sigma:.6},{nu_0:.6},{nu_p:.6},{alpha_2:.6},{per_h:.6},{duration},{e_max:.6},{a_1pct:.6},{hi:.6},{lo:.6}\n"
            ));
        } else {
            s.push_str(&format!(
                "{letter:<w$}  {v:>7}  {sigma:>11.1}  {nu_0:>9.3}  {nu_p:>9.3}  {alpha_2:>7.3}  {per_h:>11.1}  {e_max:>12.1}  {a_1pct:>12.1}  {hi:>9.1} / {lo:.1}\n"
            ));
        }
    }
    s
}

/// The text table or the CSV of `extremes --tire-liftoff`.
fn lift_off_text(rows: &[LiftoffRow], output: &CsvArgs) -> String {
    let (csv, full) = (output.csv, output.full_precision);
    let w = label_width("road", rows.iter().map(|r| r.road.as_str()));
    let mut s = if csv {
        format!("{LIFTOFF_HEADER}\n")
    } else {
        format!(
            "{:<w$}  v [m/s]  axle  N0 [N]    sigma_T [N]  P(N < 0)   lift-offs/h  in duration\n",
            "road"
        )
    };
    for r in rows {
        let label = if csv { csv_field(&r.road) } else { r.road.clone() };
        let (v, per_h, n) = (r.v, r.liftoffs_per_h, r.liftoffs_in_duration);
        if full {
            s.push_str(&format!(
                "{label},{v:?},{},{:?},{:?},{:?},{per_h:?},{n:?}\n",
                r.axle, r.N0, r.sigma_T, r.p_liftoff
            ));
        } else if csv {
            s.push_str(&format!(
                "{label},{v},{},{:.6},{:.6},{:.6e},{per_h:.6},{n:.6}\n",
                r.axle, r.N0, r.sigma_T, r.p_liftoff
            ));
        } else {
            s.push_str(&format!(
                "{label:<w$}  {v:>7}  {:>4}  {:>8.1}  {:>11.1}  {:>9.3e}  {per_h:>11.1}  {n:>11.2}\n",
                r.axle, r.N0, r.sigma_T, r.p_liftoff
            ));
        }
    }
    s
}
