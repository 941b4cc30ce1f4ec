//! `kingpin simulate`: the seeded generated road through the time-domain integrator of the FMU
//! (road_source 3), linear and nonlinear side by side (issue 12, docs/nonlinear.md).
//!
//! Both runs see the same road: two road generators from the same seed. The CSV holds the
//! nonlinear run (the linear one when the set has no nonlinear option); stderr the summary of
//! both.
#![allow(non_snake_case)]

use crate::SimulateArgs;
use kingpin::fatigue::rainflow::Rainflow;
use kingpin::fatigue::SnOptions;
use kingpin::model::{Model, Nonlinear, Params, F_INDEX, NZETA};
use kingpin::realize::stream::StreamingRoad;
use kingpin::realize::{GeneratedRoad, RealizeOptions};
use kingpin::sim::{RoadProfile, RoadSource, Simulator};
use std::io::Write;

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
    fn new() -> Stats {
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
            rainflow: Rainflow::new(SnOptions::default(), None).expect("the default S-N line is valid"),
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

fn road(params: &Params, opts: &RealizeOptions, periodic: bool) -> Result<Box<dyn RoadProfile>, String> {
    let e = |e: kingpin::realize::RealizeError| format!("simulate: {e}");
    Ok(if periodic {
        Box::new(GeneratedRoad::new(params, opts).map_err(e)?)
    } else {
        Box::new(StreamingRoad::new(params, opts).map_err(e)?)
    })
}

pub fn simulate(o: &SimulateArgs) -> Result<String, String> {
    let vehicle = o.model.params_for("simulate")?;
    let mut nl = vehicle.nonlinear;
    if o.tire_liftoff {
        nl.tire_liftoff = true;
    }
    let (duration, dt) = (o.duration, o.dt);
    if !(duration.is_finite() && duration > 0.0) {
        return Err(format!(
            "simulate: --duration: {duration} is not a duration > 0 in s"
        ));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!("simulate: --dt: {dt} is not a time step > 0 in s"));
    }
    let steps = (duration / dt * (1.0 + 1e-12)).floor();
    if steps < 1.0 || steps > (1u64 << 31) as f64 {
        return Err(format!(
            "simulate: --duration {duration} / --dt {dt}: {steps} steps (1 to 2^31 are possible)"
        ));
    }
    let steps = steps as u64;
    let mut params = vehicle.params;
    let label = o.road.apply(&mut params, "simulate")?;
    let model = Model::new(&params).map_err(|e| format!("simulate: {e}"))?;
    let opts = RealizeOptions {
        f_max: o.f_max.unwrap_or(vehicle.f_max),
        seed: o.road.seed,
        ..RealizeOptions::default()
    };
    let make = |nl: &Nonlinear| -> Result<Simulator, String> {
        Simulator::new_nonlinear(
            &model,
            RoadSource::Generated,
            Some(road(&params, &opts, o.periodic)?),
            0.0,
            nl,
        )
        .map_err(|e| format!("simulate: {e}"))
    };
    let mut nonlin = make(&nl)?;
    let mut lin = make(&Nonlinear::default())?;
    let F_stat = model.statics.F_stat;
    let (mut s_lin, mut s_nl) = (Stats::new(), Stats::new());

    let path = &o.output;
    let mut partial = path.clone().into_os_string();
    partial.push(".partial");
    let partial = std::path::PathBuf::from(partial);
    let result = (|| -> Result<(), String> {
        let io = |e: std::io::Error| format!("simulate: cannot write {}: {e}", path.display());
        let f = std::fs::File::create(&partial).map_err(io)?;
        let mut w = std::io::BufWriter::with_capacity(1 << 20, f);
        writeln!(w, "{COLUMNS}").map_err(io)?;
        for j in 0..=steps {
            if j > 0 {
                let t = nonlin.time();
                for sim in [&mut nonlin, &mut lin] {
                    sim.do_step(dt)
                        .map_err(|e| format!("simulate: at t = {t} s: {e}"))?;
                }
            }
            let (F, F_lin) = (nonlin.output(F_INDEX), lin.output(F_INDEX));
            if !(F.is_finite() && F_lin.is_finite()) {
                return Err(format!("simulate: F is not finite at t = {} s", nonlin.time()));
            }
            let N = s_nl.add(&nonlin, F, F_stat)?;
            s_lin.add(&lin, F_lin, F_stat)?;
            let t = j as f64 * dt;
            write!(w, "{t:?},{:?},{F:?},{:?}", nonlin.applied_road()[0], F + F_stat).map_err(io)?;
            for n in N {
                write!(w, ",{n:?}").map_err(io)?;
            }
            writeln!(w).map_err(io)?;
        }
        let f = w.into_inner().map_err(|e| io(e.into_error()))?;
        f.sync_all().map_err(io)?;
        std::fs::rename(&partial, path).map_err(io)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&partial);
        return Err(e);
    }
    let options = nl.active_options(&params);
    let (del_lin, del_nl) = (
        s_lin.rainflow.clone().finish(&mut |_| {}).0.del(),
        s_nl.rainflow.clone().finish(&mut |_| {}).0.del(),
    );
    let sn = SnOptions::default();
    let mut e = String::new();
    e.push_str(&format!(
        "kingpin: simulate: road {label} at {} m/s, seed {}, {} s every {dt} s ({}), F_stat = {F_stat:.1} N; nonlinear options: {}\n",
        o.road.speed,
        o.road.seed,
        steps as f64 * dt,
        if o.periodic { "periodic road of realize" } else { "generated road, never repeats" },
        if options.is_empty() { "none (both columns are the linear model)".to_string() } else { options.join(", ") }
    ));
    e.push_str(&format!(
        "kingpin: {:<32} {:>12} {:>12}\n",
        "", "linear", "nonlinear"
    ));
    let mut row = |name: &str, a: String, b: String| {
        e.push_str(&format!("kingpin: {name:<32} {a:>12} {b:>12}\n"));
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
        pct(s_lin.negative, &s_lin),
        pct(s_nl.negative, &s_nl),
    );
    for i in 0..NZETA {
        let share = |s: &Stats| format!("{:.2}", 100.0 * s.off[i] as f64 / s.n as f64);
        row(
            &format!("tire {} off the ground [% of time]", i + 1),
            share(&s_lin),
            share(&s_nl),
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
    eprint!("{e}");
    Ok(format!(
        "wrote {}: {} rows over [0, {}] s every {dt} s\n",
        path.display(),
        steps + 1,
        steps as f64 * dt
    ))
}
