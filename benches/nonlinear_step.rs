//! ns per step of the nonlinear integrator against the linear one at h = 1 ms, both
//! on the generated road that never repeats (road_source 3, the FMU's mode 1 road), in the same
//! run with the repeats interleaved: `Simulator::do_step` + `output(F)`, what fmi2DoStep and
//! fmi2GetReal(F) call (the FMU does not expose the options yet: the FMI edge is being
//! redesigned).
//!
//! Cases: road C at 20 m/s and road D at 25 m/s, the nonlinear set being tire lift-off and
//! bump stops 4 cm in compression / 5 cm in rebound on every axle (the set of the README).
//!
//! usage: nonlinear_step REPEATS [STEPS [CASE]]   (prints JSON; CASE one of lin-C, nl-C, lin-D,
//! nl-D runs only that one, for instruction counts: benches/nonlinear_step_instructions.sh).
//! Arguments starting with `--` (cargo bench appends --bench) are ignored.
use kingpin::model::nonlinear::Nonlinear;
use kingpin::model::{Model, F_INDEX};
use kingpin::sim::{NlStats, Simulator};
use std::hint::black_box;
use std::time::Instant;
#[path = "bench_support/mod.rs"]
mod bench_support;
use bench_support::median;
#[path = "../tests/case_support/mod.rs"]
mod case_support;

const H: f64 = 1e-3;
/// Steps per repeat: 20 s of road, short enough that most repeats stay inside one scheduler
/// time slice on a shared machine.
const N: usize = 20_000;

use case_support::liftoff_and_bump_stops as nonlinear_set;

fn simulator(class: &str, v: f64, nl: &Nonlinear) -> Simulator {
    let params = case_support::on_road(class, v);
    let model = Model::new(&params).unwrap();
    case_support::generated_road_simulator(&params, &model, 7, nl)
}

/// Untimed steps before the timed ones (fixed, so that instruction counts of n and 0 steps
/// differ by exactly n steps).
const WARM_UP: usize = 2000;

/// ns per step over n steps (after [`WARM_UP`] steps), and the nonlinear counters of the timed
/// steps.
fn run(class: &str, v: f64, nl: &Nonlinear, n: usize) -> (f64, NlStats) {
    let mut sim = simulator(class, v, nl);
    let mut sink = 0.0;
    for _ in 0..WARM_UP {
        sim.do_step(H).unwrap();
    }
    let before = sim.nonlinear_stats();
    let t0 = Instant::now();
    for _ in 0..n {
        sim.do_step(black_box(H)).unwrap();
        sink += sim.output(F_INDEX);
    }
    let ns = t0.elapsed().as_secs_f64() / n.max(1) as f64 * 1e9;
    black_box(sink);
    let after = sim.nonlinear_stats();
    let stats = after.since(&before);
    (ns, stats)
}

fn main() {
    let args = bench_support::positional_args();
    let repeats: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(101);
    let steps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(N);
    let (lin, nl) = (Nonlinear::default(), nonlinear_set());
    let cases = [("C", 20.0), ("D", 25.0)];
    if let Some(case) = args.get(2) {
        let (kind, class) = case.split_once('-').expect("CASE is lin-C, nl-C, lin-D or nl-D");
        let &(class, v) = cases.iter().find(|c| c.0 == class).expect("road C or D");
        let set = if kind == "nl" { &nl } else { &lin };
        let (ns, _) = run(class, v, set, steps);
        println!("{{\"case\": \"{case}\", \"steps\": {steps}, \"ns\": {ns:.1}}}");
        return;
    }
    let mut out = Vec::new();
    for (class, v) in cases {
        let (mut l, mut n, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
        let mut stats = NlStats::default();
        for _ in 0..repeats {
            let (a, _) = run(class, v, &lin, steps);
            let (b, s) = run(class, v, &nl, steps);
            l.push(a);
            n.push(b);
            ratios.push(b / a);
            stats = s;
        }
        out.push(format!(
            "\"{class}\": {{\"v\": {v}, \"linear_ns\": {:.1}, \"linear_min_ns\": {:.1}, \"nonlinear_ns\": {:.1}, \"nonlinear_min_ns\": {:.1}, \"ratio\": {:.3}, \"event_steps\": {}, \"newton_per_step\": {:.3}}}",
            median(l.clone()),
            l.iter().cloned().fold(f64::INFINITY, f64::min),
            median(n.clone()),
            n.iter().cloned().fold(f64::INFINITY, f64::min),
            median(ratios),
            stats.event_steps,
            stats.newton_iterations as f64 / stats.steps.max(1) as f64
        ));
    }
    println!(
        "{{{}, \"repeats\": {repeats}, \"steps\": {steps}, \"h\": {H}}}",
        out.join(", ")
    );
}
