//! `kingpin simulate`: the seeded generated road through the time-domain integrator of the FMU
//! (road_source 3), linear and nonlinear side by side (docs/nonlinear.md).
//!
//! Both runs see the same road: two road generators from the same seed. The CSV holds the
//! nonlinear run (the linear one when the set has no nonlinear option); stderr the summary of
//! both.
#![allow(non_snake_case)]

use crate::args::{DriveFileArgs, GeneratedRoadArgs, ModelArgs, SnArgs, TimeStepArgs};
use crate::messages::{fatigue_error, prefix, realize_error};
use crate::numbers::time_text;
use crate::output::{self, Shape, TimeHistory};
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::fatigue::rainflow::Rainflow;
use kingpin::fatigue::SnOptions;
use kingpin::io::rpc3::ChannelInfo;
use kingpin::model::{Model, Nonlinear, Params, F_INDEX, NZETA};
use kingpin::realize::stream::StreamingRoad;
use kingpin::realize::{GeneratedRoad, RealizeOptions};
use kingpin::sim::{RoadSignal, RoadSource, Simulator};

/// Time-domain integration of a seeded generated road: linear and nonlinear side by side
#[derive(Debug, Args)]
#[command(
    long_about = None,
    mut_arg("dt", |a| a.help("Time step in s (the communication step; the road is followed in substeps of at most 1/(50 f_top))")),
    after_help = "The road is the FMU's non-repeating generated road (road_source 3) for the seed, \
                  integrated through the FMU's integrator (docs/sim.md), with the nonlinear options \
                  of the vehicle file's [nonlinear] table (docs/nonlinear.md) and --tire-liftoff. \
                  CSV header: t,zeta_1,F,F_total,N_1,N_2,N_3,N_4,N_5,N_6 (the nonlinear run; N_i the \
                  total tire forces); RPC III (a FILE ending in .rsp, .tim or .drv, or --format rpc3): \
                  the same channels, zeta_1 [m] and the forces [N] (the run is made twice: each \
                  channel's peak sets its SHORT_INTEGER scale). stderr: sigma_F, min/max F_total, the share of time each tire is \
                  off the ground (linear: N_i <= 0), bump-stop contacts and the rainflow DEL of F, \
                  linear and nonlinear side by side."
)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub road: GeneratedRoadArgs,
    /// Length of the run in s
    #[arg(long, value_name = "S", default_value_t = 60.0, allow_negative_numbers = true)]
    pub duration: f64,
    #[command(flatten)]
    pub step: TimeStepArgs,
    /// Highest road frequency in Hz [default: 20, or the vehicle file's road.f_max]
    #[arg(long = "f-max", value_name = "HZ", allow_negative_numbers = true)]
    pub f_max: Option<f64>,
    /// The periodic road of `kingpin realize` (one line spectrum, period 1/df) instead of the
    /// road that never repeats: for a linear set F is then realize's F
    #[arg(long)]
    pub periodic: bool,
    /// Tires may lift off (as [nonlinear] tire_liftoff = true in the vehicle file)
    #[arg(long = "tire-liftoff")]
    pub tire_liftoff: bool,
    /// The S-N line of the rainflow DEL in the summary
    #[command(flatten)]
    pub sn: SnArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub file: DriveFileArgs,
}

/// The header of the CSV file.
pub const COLUMNS: &str = "t,zeta_1,F,F_total,N_1,N_2,N_3,N_4,N_5,N_6";

/// Statistics of one run.
struct Stats {
    n: u64,
    sum: f64,
    sum2: f64,
    min_total: f64,
    max_total: f64,
    /// Rows with F_total < 0 (the kingpin pulled down).
    negative: u64,
    off: [u64; NZETA],
    bump_contacts: u64,
    in_bump: [bool; NZETA],
    rainflow: Rainflow,
}

impl Stats {
    /// `sn` is checked (`SnOptions::validate`) before a run starts.
    fn new(sn: SnOptions) -> Stats {
        Stats {
            n: 0,
            sum: 0.0,
            sum2: 0.0,
            min_total: f64::INFINITY,
            max_total: f64::NEG_INFINITY,
            negative: 0,
            off: [0; NZETA],
            bump_contacts: 0,
            in_bump: [false; NZETA],
            rainflow: Rainflow::new(sn, None).expect("the S-N line is checked in prepare"),
        }
    }

    fn add(&mut self, sim: &Simulator, F: f64, F_stat: f64) -> Result<[f64; NZETA], String> {
        let c = sim.contact_forces();
        self.n += 1;
        self.sum += F;
        self.sum2 += F * F;
        self.min_total = self.min_total.min(F + F_stat);
        self.max_total = self.max_total.max(F + F_stat);
        self.negative += (F + F_stat < 0.0) as u64;
        for i in 0..NZETA {
            if c.N[i] <= 0.0 {
                self.off[i] += 1;
            }
            let touching = c.B[i] != 0.0;
            if touching && !self.in_bump[i] {
                self.bump_contacts += 1;
            }
            self.in_bump[i] = touching;
        }
        self.rainflow.push(F, &mut |_| {}).map_err(|e| e.to_string())?;
        Ok(c.N)
    }

    fn sigma(&self) -> f64 {
        let n = self.n as f64;
        let mean = self.sum / n;
        (self.sum2 / n - mean * mean).max(0.0).sqrt()
    }
}

fn road(params: &Params, opts: &RealizeOptions, periodic: bool) -> Result<Box<dyn RoadSignal>, String> {
    // The road's options are the flags' (--f-max, --seed), named as flags.
    let e = realize_error;
    Ok(if periodic {
        Box::new(GeneratedRoad::new(params, opts).map_err(e)?)
    } else {
        Box::new(StreamingRoad::new(params, opts).map_err(e)?)
    })
}

/// The two runs on one road (two generators from the same seed), as a time history of the
/// nonlinear one: ζ_1, F, F_total, N_1..N_6. Rewinding starts both again from t = 0 (the RPC
/// III writer reads every row twice), so the statistics are those of one pass.
pub struct Run {
    model: Model,
    /// The road's label (`C`, `psd(1.6e-5,2)`).
    pub label: String,
    params: Params,
    opts: RealizeOptions,
    periodic: bool,
    nl: Nonlinear,
    sn: SnOptions,
    steps: u64,
    dt: f64,
    nonlin: Simulator,
    lin: Simulator,
    s_lin: Stats,
    s_nl: Stats,
    j: u64,
}

/// A simulator at t = 0 on the generated road of `opts`.
fn simulator(
    model: &Model,
    params: &Params,
    opts: &RealizeOptions,
    periodic: bool,
    nl: &Nonlinear,
) -> Result<Simulator, String> {
    let road = road(params, opts, periodic)?;
    Simulator::builder(model, RoadSource::Generated)
        .road_signal(road)
        .nonlinear(nl)
        .build()
        .map_err(|e| e.to_string())
}

/// One row of the nonlinear run: the road under each axle, F, F_total and the tire forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// ζ_1..ζ_6 [m].
    pub zeta: [f64; NZETA],
    /// Dynamic kingpin force [N].
    pub F: f64,
    /// F_stat + F [N].
    pub F_total: f64,
    /// Total tire forces N_1..N_6 [N].
    pub N: [f64; NZETA],
}

/// The statistics of one run (the stderr summary's column).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    /// Standard deviation of F over the rows [N].
    pub sigma_F: f64,
    pub F_total_min: f64,
    pub F_total_max: f64,
    /// Share of the rows with F_total < 0.
    pub F_total_negative_share: f64,
    /// Share of the rows with N_i <= 0, per tire.
    pub liftoff_share: [f64; NZETA],
    pub bump_stop_contacts: u64,
    /// Rainflow DEL of F at the S-N line of --k and --n-ref (default k = 5, N_ref = 1e6) [N].
    pub DEL: f64,
}

impl Stats {
    fn summary(&self) -> RunSummary {
        let n = self.n as f64;
        RunSummary {
            sigma_F: self.sigma(),
            F_total_min: self.min_total,
            F_total_max: self.max_total,
            F_total_negative_share: self.negative as f64 / n,
            liftoff_share: self.off.map(|k| k as f64 / n),
            bump_stop_contacts: self.bump_contacts,
            DEL: self.rainflow.clone().finish(&mut |_| {}).0.del(),
        }
    }
}

impl Run {
    fn simulator(&self, nl: &Nonlinear) -> Result<Simulator, String> {
        simulator(&self.model, &self.params, &self.opts, self.periodic, nl)
    }

    /// Rows t_j = j dt, j = 0 ..= steps.
    pub fn rows(&self) -> u64 {
        self.steps + 1
    }

    /// The communication step [s].
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The next row of the nonlinear run (the linear one advances beside it).
    pub fn step(&mut self) -> Result<Row, String> {
        let at = || time_text(self.j.saturating_sub(1), self.dt);
        if self.j > 0 {
            for sim in [&mut self.nonlin, &mut self.lin] {
                sim.do_step(self.dt)
                    .map_err(|e| format!("at t = {} s: {e}", at()))?;
            }
        }
        let (F, F_lin) = (self.nonlin.output(F_INDEX), self.lin.output(F_INDEX));
        if !(F.is_finite() && F_lin.is_finite()) {
            return Err(format!("F is not finite at t = {} s", time_text(self.j, self.dt)));
        }
        let F_stat = self.model.statics.F_stat;
        let N = self.s_nl.add(&self.nonlin, F, F_stat)?;
        self.s_lin.add(&self.lin, F_lin, F_stat)?;
        self.j += 1;
        Ok(Row {
            zeta: self.nonlin.applied_road(),
            F,
            F_total: F + F_stat,
            N,
        })
    }

    /// The statistics of the rows so far: (linear, nonlinear).
    pub fn summary(&self) -> (RunSummary, RunSummary) {
        (self.s_lin.summary(), self.s_nl.summary())
    }

    /// The nonlinear options in force (empty: both runs are the linear model).
    pub fn active_options(&self) -> Vec<String> {
        self.nl.active_options(&self.params)
    }
}

/// The channels of the file (after t): the CSV's columns, RPC III's channels.
fn channels() -> Vec<ChannelInfo> {
    COLUMNS
        .split(',')
        .skip(1)
        .map(|name| ChannelInfo::new(name, if name == "zeta_1" { "m" } else { "N" }))
        .collect()
}

impl TimeHistory for Run {
    fn channels(&self) -> Vec<ChannelInfo> {
        channels()
    }
    fn dt(&self) -> f64 {
        self.dt
    }
    fn rows(&self) -> u64 {
        self.steps + 1
    }
    fn rewind(&mut self) -> Result<(), String> {
        self.nonlin = self.simulator(&self.nl)?;
        self.lin = self.simulator(&Nonlinear::default())?;
        (self.s_lin, self.s_nl, self.j) = (Stats::new(self.sn), Stats::new(self.sn), 0);
        Ok(())
    }
    fn next_row(&mut self, row: &mut [f64]) -> Result<(), String> {
        let r = self.step()?;
        row[..3].copy_from_slice(&[r.zeta[0], r.F, r.F_total]);
        row[3..].copy_from_slice(&r.N);
        Ok(())
    }
}

/// The runs of `kingpin simulate` at t = 0, after the command's checks; `check_rows` sees the
/// row count before anything is computed (the CLI's file size limit). `vehicle` is the
/// checked parameter set (`ModelArgs::params_for`).
pub fn prepare(
    o: &SimulateArgs,
    vehicle: &Vehicle,
    check_rows: &mut dyn FnMut(u64) -> Result<(), String>,
) -> Result<Run, String> {
    let mut nl = vehicle.nonlinear;
    if o.tire_liftoff {
        nl.tire_liftoff = true;
    }
    let duration = o.duration;
    if !(duration.is_finite() && duration > 0.0) {
        return Err(format!("--duration: {duration} is not a duration > 0 in s"));
    }
    let dt = o.step.checked()?;
    let steps = (duration / dt * (1.0 + 1e-12)).floor();
    if steps < 1.0 || steps > (1u64 << 31) as f64 {
        return Err(format!(
            "--duration {duration} / --dt {dt}: {steps} steps (1 to 2^31 are possible)"
        ));
    }
    let steps = steps as u64;
    let sn = o.sn.options();
    sn.validate().map_err(|e| fatigue_error(e, None))?;
    check_rows(steps + 1)?;
    let mut params = vehicle.params;
    let label = o.road.apply(&mut params, "simulate")?;
    let model = Model::new(&params).map_err(|e| e.to_string())?;
    let opts = RealizeOptions {
        f_max: o.f_max.unwrap_or(vehicle.f_max),
        seed: o.road.seed,
        ..RealizeOptions::default()
    };
    Ok(Run {
        nonlin: simulator(&model, &params, &opts, o.periodic, &nl)?,
        lin: simulator(&model, &params, &opts, o.periodic, &Nonlinear::default())?,
        model,
        label,
        params,
        opts,
        periodic: o.periodic,
        nl,
        sn,
        steps,
        dt,
        s_lin: Stats::new(sn),
        s_nl: Stats::new(sn),
        j: 0,
    })
}

pub fn simulate(o: &SimulateArgs) -> Result<String, String> {
    let vehicle = o.model.params_for("simulate")?;
    let set_by = format!("--duration {} s and --dt {} s", o.duration, o.step.dt);
    let columns = channels();
    let mut run = prepare(o, &vehicle, &mut |rows| {
        o.file.check_size(&Shape {
            channels: &columns,
            rows,
            dt: o.step.dt,
            csv_row_bytes: Shape::default_csv_row_bytes(columns.len(), rows, o.step.dt),
            set_by: set_by.clone(),
        })
    })?;
    let written = output::write("simulate", &o.file, &mut run, &set_by)?;
    eprint!("{}", summary(o, &run, &run.label));
    Ok(format!("{}\n", written.summary()))
}

/// The stderr summary of both runs, side by side.
fn summary(o: &SimulateArgs, run: &Run, label: &str) -> String {
    let (s_lin, s_nl) = (&run.s_lin, &run.s_nl);
    let F_stat = run.model.statics.F_stat;
    let options = run.nl.active_options(&run.params);
    let (del_lin, del_nl) = (
        s_lin.rainflow.clone().finish(&mut |_| {}).0.del(),
        s_nl.rainflow.clone().finish(&mut |_| {}).0.del(),
    );
    let sn = run.sn;
    let p = prefix(Some("simulate"));
    let mut e = String::new();
    e.push_str(&format!(
        "{p}road {label} at {} m/s, seed {}, {} s every {} s ({}), F_stat = {F_stat:.1} N; nonlinear options: {}\n",
        o.road.speed,
        o.road.seed,
        time_text(run.steps, run.dt),
        run.dt,
        if o.periodic { "periodic road of realize" } else { "generated road, never repeats" },
        if options.is_empty() { "none (both columns are the linear model)".to_string() } else { options.join(", ") }
    ));
    e.push_str(&format!("{p}{:<32} {:>12} {:>12}\n", "", "linear", "nonlinear"));
    let mut row = |name: &str, a: String, b: String| {
        e.push_str(&format!("{p}{name:<32} {a:>12} {b:>12}\n"));
    };
    row(
        "sigma_F [N]",
        format!("{:.1}", s_lin.sigma()),
        format!("{:.1}", s_nl.sigma()),
    );
    row(
        "F_total min [N]",
        format!("{:.1}", s_lin.min_total),
        format!("{:.1}", s_nl.min_total),
    );
    row(
        "F_total max [N]",
        format!("{:.1}", s_lin.max_total),
        format!("{:.1}", s_nl.max_total),
    );
    let pct = |n: u64, s: &Stats| format!("{:.3}", 100.0 * n as f64 / s.n as f64);
    row(
        "F_total < 0 [% of time]",
        pct(s_lin.negative, s_lin),
        pct(s_nl.negative, s_nl),
    );
    for i in 0..NZETA {
        let share = |s: &Stats| format!("{:.2}", 100.0 * s.off[i] as f64 / s.n as f64);
        row(
            &format!("tire {} off the ground [% of time]", i + 1),
            share(s_lin),
            share(s_nl),
        );
    }
    row(
        "bump-stop contacts",
        s_lin.bump_contacts.to_string(),
        s_nl.bump_contacts.to_string(),
    );
    row(
        &format!("DEL of F [N] (k = {}, N_ref = {:e})", sn.k, sn.n_ref),
        format!("{del_lin:.1}"),
        format!("{del_nl:.1}"),
    );
    e
}
