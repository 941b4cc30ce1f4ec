//! The worst step of the nonlinear integrator, found by its work units and replayed for
//! callgrind (benches/step_worst_instructions.sh, docs/nonlinear.md "Work budget").
//!
//! The setup of benches/nonlinear_step.rs: `Simulator::do_step` + `output(F)` at h = 1 ms on
//! the streaming road (road_source 3, seed 7), road D at 25 m/s, lift-off and bump stops
//! 4 cm / 5 cm on every axle (`nl`), or the linear model (`lin`), with the step matrices of
//! h prepared in `build` as the FMU prepares its announced step size
//! (`SimulatorBuilder::step_size`: every size a nonlinear step of h can use).
//!
//! usage:
//!   step_worst scan SECONDS DIR [WARM]  runs SECONDS of road natively: per step the work
//!       units (`Simulator::last_step_work`); prints their maximum, median, percentiles and
//!       the counters as JSON, and writes into DIR the state WARM steps (default 2000) before
//!       the step of the most work (`max.state`), the next two (`max2.state`, `max3.state`) and
//!       one step of the median work near the middle (`median.state`) and the step of the most
//!       work without a halving or an exponential (`plain.state`), each with the step's index
//!       and work.
//!   step_worst replay CASE FILE WARM MEASURE   restores FILE, takes WARM steps, then MEASURE
//!       (0 or 1) more: callgrind's (MEASURE 1) − (MEASURE 0) is that step's instructions.
//!       Checks that the step's work is the recorded one (the replay is that step).
//!   step_worst steps CASE N    N steps from the start (for the linear modes' replay).
//! Arguments starting with `--` (cargo bench appends --bench) are ignored.
use kingpin::model::nonlinear::Nonlinear;
use kingpin::model::{Model, F_INDEX};
use kingpin::sim::Simulator;
use std::hint::black_box;
use std::io::Write;
#[path = "../tests/case_support/mod.rs"]
mod case_support;

const H: f64 = 1e-3;

fn simulator(case: &str) -> Simulator {
    let params = case_support::on_road("D", 25.0);
    let model = Model::new(&params).unwrap();
    let nl = match case {
        "nl" => case_support::liftoff_and_bump_stops(),
        "lin" => Nonlinear::default(),
        _ => panic!("CASE is nl or lin, not {case}"),
    };
    let mut sim = case_support::generated_road_simulator(&params, &model, 7, &nl);
    // As the FMU: the step matrices of every size a 1 ms step can use, before the first step.
    sim.prepare_step_size(H).unwrap();
    sim
}

#[inline(never)]
fn step(sim: &mut Simulator) -> f64 {
    sim.do_step(black_box(H)).unwrap();
    sim.output(F_INDEX)
}

fn write_state(path: &str, index: usize, work: u64, state: &[f64]) {
    let mut f = std::fs::File::create(path).unwrap();
    writeln!(f, "{index} {work}").unwrap();
    for v in state {
        writeln!(f, "{:016x}", v.to_bits()).unwrap();
    }
}

fn read_state(path: &str) -> (usize, u64, Vec<f64>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut lines = text.lines();
    let head: Vec<u64> = lines
        .next()
        .unwrap()
        .split(' ')
        .map(|s| s.parse().unwrap())
        .collect();
    let state = lines
        .map(|l| f64::from_bits(u64::from_str_radix(l, 16).unwrap()))
        .collect();
    (head[0] as usize, head[1], state)
}

fn scan(seconds: f64, dir: &str, warm: usize) {
    let n = (seconds / H).round() as usize;
    let mut sim = simulator("nl");
    let mut work = Vec::with_capacity(n);
    // Steps with neither a halving nor an exponential: sizes h and h/4 only (with h prepared,
    // no step computes an exponential).
    let mut plain = Vec::with_capacity(n);
    let mut sink = 0.0;
    let mut before = sim.nonlinear_stats();
    for _ in 0..n {
        sink += step(&mut sim);
        work.push(sim.last_step_work());
        let now = sim.nonlinear_stats();
        let d = now.since(&before);
        plain.push(d.halvings == 0 && d.exponentials == 0);
        before = now;
    }
    black_box(sink);
    let stats = sim.nonlinear_stats();
    // The statistics are of the steps after the first (before the preparation of h, the
    // first step computed the exponentials of h: free in the budget, but not in time).
    let body = &work[1..];
    let mut sorted = body.to_vec();
    sorted.sort_unstable();
    let pct = |p: f64| sorted[((p * (sorted.len() - 1) as f64).round() as usize).min(sorted.len() - 1)];
    let median = pct(0.5);
    // The three steps of the most work (ties: the earliest), at least WARM steps in.
    let mut order: Vec<usize> = (warm + 1..n).collect();
    order.sort_by(|&a, &b| work[b].cmp(&work[a]).then(a.cmp(&b)));
    let top: Vec<usize> = order.iter().take(3).cloned().collect();
    let mid = (n / 2..n).find(|&i| work[i] == median).unwrap();
    let max_plain = *order.iter().find(|&&i| plain[i]).unwrap();
    let mut hist = std::collections::BTreeMap::new();
    for &w in body {
        *hist.entry(w).or_insert(0u64) += 1;
    }
    // Second pass: the states WARM steps before the chosen steps.
    let mut wanted: Vec<(usize, String)> = top
        .iter()
        .enumerate()
        .map(|(r, &i)| {
            (
                i,
                if r == 0 {
                    "max".into()
                } else {
                    format!("max{}", r + 1)
                },
            )
        })
        .collect();
    wanted.push((mid, "median".into()));
    wanted.push((max_plain, "plain".into()));
    let mut sim = simulator("nl");
    let mut state = vec![0.0; sim.state_len()];
    for i in 0..n {
        for (k, name) in &wanted {
            if *k == i + warm {
                sim.write_state(&mut state).unwrap();
                write_state(&format!("{dir}/{name}.state"), *k, work[*k], &state);
            }
        }
        if wanted.iter().all(|(k, _)| *k < i + warm) {
            break;
        }
        step(&mut sim);
    }
    let hist: Vec<String> = hist.iter().map(|(w, c)| format!("\"{w}\": {c}")).collect();
    println!(
        "{{\"steps\": {n}, \"h\": {H}, \"first_step_work\": {}, \"max_work\": {}, \"max_step\": {}, \"top\": {top:?}, \"top_work\": {:?}, \"median_work\": {median}, \"median_step\": {mid}, \"max_plain_work\": {}, \"max_plain_step\": {max_plain}, \"p99\": {}, \"p99_9\": {}, \"p99_99\": {}, \"p99_999\": {}, \"mean_work\": {:.4}, \"work_histogram\": {{{}}}, \"stats\": {{\"steps\": {}, \"trials\": {}, \"newton_iterations\": {}, \"event_steps\": {}, \"halvings\": {}, \"unconverged\": {}, \"evaluations\": {}, \"factorizations\": {}, \"exponentials\": {}, \"work\": {}}}}}",
        work[0],
        sorted[sorted.len() - 1],
        top[0],
        top.iter().map(|&i| work[i]).collect::<Vec<_>>(),
        work[max_plain],
        pct(0.99),
        pct(0.999),
        pct(0.9999),
        pct(0.99999),
        body.iter().sum::<u64>() as f64 / body.len() as f64,
        hist.join(", "),
        stats.steps,
        stats.trials,
        stats.newton_iterations,
        stats.event_steps,
        stats.halvings,
        stats.unconverged,
        stats.evaluations,
        stats.factorizations,
        stats.exponentials,
        stats.work,
    );
}

fn replay(case: &str, file: &str, warm: usize, measure: usize) {
    let (index, want, state) = read_state(file);
    let mut sim = simulator(case);
    sim.read_state(&state).unwrap();
    let mut sink = 0.0;
    for _ in 0..warm {
        sink += step(&mut sim);
    }
    for _ in 0..measure {
        sink += step(&mut sim);
        if case == "nl" {
            let got = sim.last_step_work();
            assert_eq!(
                got, want,
                "step {index}: the replay's work {got} is not the scan's {want}"
            );
        }
    }
    black_box(sink);
    println!("{{\"step\": {index}, \"work\": {want}, \"measured\": {measure}}}");
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let arg = |i: usize| args.get(i).map(String::as_str).unwrap_or("");
    match arg(0) {
        "scan" => scan(
            arg(1).parse().expect("SECONDS"),
            arg(2),
            arg(3).parse().unwrap_or(2000),
        ),
        "replay" => replay(
            arg(1),
            arg(2),
            arg(3).parse().expect("WARM"),
            arg(4).parse().expect("MEASURE 0 or 1"),
        ),
        "steps" => {
            let mut sim = simulator(arg(1));
            let n: usize = arg(2).parse().expect("N");
            let mut sink = 0.0;
            for _ in 0..n {
                sink += step(&mut sim);
            }
            black_box(sink);
        }
        _ => {
            panic!("usage: step_worst scan SECONDS DIR [WARM] | replay CASE FILE WARM MEASURE | steps CASE N")
        }
    }
}
