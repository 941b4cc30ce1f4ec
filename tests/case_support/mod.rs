//! The load cases that benches and tests share (included with `#[path]`), so that each one is
//! built in one place: the hour of road C that the rainflow and compression benches count, and
//! the simulator on the generated road that never repeats (road_source 3).
#![allow(dead_code)]
use kingpin::model::nonlinear::Nonlinear;
use kingpin::model::{Model, Params};
use kingpin::realize::stream::StreamingRoad;
use kingpin::realize::{Realization, RealizeOptions};
use kingpin::road::IsoClass;
use kingpin::sim::{RoadSource, Simulator};

/// The default parameter set on the road of ISO class `class` ("A".."H") at `v` m/s.
pub fn on_road(class: &str, v: f64) -> Params {
    Params {
        road: IsoClass::from_letter(class).expect("an ISO road class").road(),
        v,
        ..Params::default()
    }
}

/// Lift-off and bump stops at 4 cm (compression) / 5 cm (rebound) on every axle: the nonlinear
/// set of the README, the nonlinear benches and the work-budget tests.
pub fn liftoff_and_bump_stops() -> Nonlinear {
    Nonlinear {
        tire_liftoff: true,
        gap_c: [0.04; kingpin::model::NZETA],
        gap_r: [0.05; kingpin::model::NZETA],
        ..Nonlinear::default()
    }
}

/// The realization of road C at 20 m/s from `seed` with df = 1/3600 Hz: an hour before it
/// repeats (3.6·10⁶ samples at 1 kHz).
pub fn road_c_hour(seed: u64) -> Realization {
    let opts = RealizeOptions {
        df: 1.0 / 3600.0,
        seed,
        ..Default::default()
    };
    Realization::new(&on_road("C", 20.0), &opts).expect("valid realization")
}

/// `model` (built from `params`) on the generated road of `params` that never repeats, streamed
/// from `seed` (the FMU's road_source 3, mode 1), with the nonlinear options `nl`.
pub fn generated_road_simulator(params: &Params, model: &Model, seed: u64, nl: &Nonlinear) -> Simulator {
    let road = StreamingRoad::new(
        params,
        &RealizeOptions {
            seed,
            ..RealizeOptions::default()
        },
    )
    .expect("valid road");
    Simulator::builder(model, RoadSource::Generated)
        .road_signal(Box::new(road))
        .nonlinear(nl)
        .build()
        .expect("valid simulator")
}
