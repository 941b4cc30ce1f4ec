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
//!   step_worst scan-lin SECONDS DIR [WARM [GENERATOR]]  the linear model: GENERATOR 1 (the
//!       streaming road, default) or 2 (the periodic generator). Per step the streaming road's
//!       refill units, read from a second StreamingRoad with the same seed advanced to each
//!       step's end in lockstep (its progress is a pure function of the time; the scan checks
//!       bit for bit that it gives the simulator's applied road); each step is classed by the
//!       kind of unit it ran ([`KINDS`]). Writes into DIR the states WARM steps before up to 4
//!       steps of each class (the first unit of its kind in a refill, the last one, two more
//!       spread over the run), named `KIND-R.state`, and `median.state` (a step without a unit
//!       near the middle); prints the class counts as JSON. GENERATOR 2: 5 steps spread over
//!       the run (every step the same work), `none-R.state` and `median.state`.
//!   step_worst replay CASE FILE WARM MEASURE   restores FILE, takes WARM steps, then MEASURE
//!       (0 or 1) more: callgrind's (MEASURE 1) − (MEASURE 0) is that step's instructions.
//!       Checks that the step's work is the recorded one (the replay is that step); CASE `lin`:
//!       that the step's refill units are of the recorded class, from a second road sought to
//!       the step's start and advanced over it, the same work with MEASURE 0 and 1 (it
//!       cancels); CASE `lin-periodic`: the periodic generator, nothing to check.
//!   step_worst steps CASE N    N steps from the start (for the linear modes' replay).
//! Arguments starting with `--` (cargo bench appends --bench) are ignored.
use kingpin::model::nonlinear::Nonlinear;
use kingpin::model::{Model, Params, F_INDEX};
use kingpin::realize::stream::StreamingRoad;
use kingpin::realize::{GeneratedRoad, RealizeOptions};
use kingpin::road::RoadSignal;
use kingpin::sim::{RoadSource, Simulator};
use std::hint::black_box;
use std::io::Write;
#[path = "../tests/case_support/mod.rs"]
mod case_support;

const H: f64 = 1e-3;

const SEED: u64 = 7;

fn params() -> Params {
    case_support::on_road("D", 25.0)
}

fn simulator(case: &str) -> Simulator {
    let params = params();
    let model = Model::new(&params).unwrap();
    let nl = match case {
        "nl" => case_support::liftoff_and_bump_stops(),
        "lin" => Nonlinear::default(),
        "lin-periodic" => {
            let road = GeneratedRoad::new(&params, &options()).expect("valid road");
            return Simulator::builder(&model, RoadSource::Generated)
                .road_signal(Box::new(road))
                .step_size(H)
                .build()
                .expect("valid simulator");
        }
        _ => panic!("CASE is nl, lin or lin-periodic, not {case}"),
    };
    let mut sim = case_support::generated_road_simulator(&params, &model, SEED, &nl);
    // As the FMU: the step matrices of every size a 1 ms step can use, before the first step.
    sim.prepare_step_size(H).unwrap();
    sim
}

fn options() -> RealizeOptions {
    RealizeOptions {
        seed: SEED,
        ..RealizeOptions::default()
    }
}

/// The simulator's streaming road again (`case_support::generated_road_simulator`'s).
fn streaming_road() -> StreamingRoad {
    StreamingRoad::new(&params(), &options()).expect("valid road")
}

/// The classes of a linear step by its refill units: the kind of its one unit
/// (`StreamingRoad::refill_unit_kind`), [`NONE`] without one, [`SEVERAL`] for more than one,
/// plus [`SWITCH`] when the step completed a block and started the next one's refill.
const KINDS: [&str; 7] = [
    "line-draws",
    "column-first-pass",
    "column-second-pass",
    "column-stores",
    "row-first-pass",
    "row-second-pass",
    "row-stores",
];
const NONE: u64 = 7;
const SEVERAL: u64 = 16;
const SWITCH: u64 = 8;

fn class_name(code: u64) -> String {
    let base = match code & !SWITCH {
        k if (k as usize) < KINDS.len() => KINDS[k as usize].to_string(),
        NONE => "none".into(),
        _ => "several".into(),
    };
    if code & SWITCH != 0 {
        format!("switch+{base}")
    } else {
        base
    }
}

/// (class, the first unit's index in its refill) of a step from the road's refill progress
/// before and after it.
fn classify(road: &StreamingRoad, before: (i64, usize, usize), after: (i64, usize, usize)) -> (u64, u64) {
    let ((m0, d0, units), (m1, d1, _)) = (before, after);
    let (ran, first, switch) = if m1 == m0 {
        (d1 - d0, d0, false)
    } else {
        // The rest of block m0, whole blocks between, then d1 units of block m1.
        let whole = (m1 - m0 - 1) as usize * units;
        (units - d0 + whole + d1, if d0 < units { d0 } else { 0 }, true)
    };
    let base = match ran {
        0 => NONE,
        1 => road.refill_unit_kind(first).unwrap() as u64,
        _ => SEVERAL,
    };
    (base | if switch { SWITCH } else { 0 }, first as u64)
}

#[inline(never)]
fn step(sim: &mut Simulator) -> f64 {
    sim.do_step(black_box(H)).unwrap();
    sim.output(F_INDEX)
}

fn write_state(path: &str, head: &[u64], state: &[f64]) {
    let mut f = std::fs::File::create(path).unwrap();
    let head: Vec<String> = head.iter().map(u64::to_string).collect();
    writeln!(f, "{}", head.join(" ")).unwrap();
    for v in state {
        writeln!(f, "{:016x}", v.to_bits()).unwrap();
    }
}

fn read_state(path: &str) -> (Vec<u64>, Vec<f64>) {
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
    (head, state)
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
                write_state(&format!("{dir}/{name}.state"), &[*k as u64, work[*k]], &state);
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

/// Saves into `dir` the states `warm` steps before the steps `wanted` (index, name, header).
fn save_states(case: &str, dir: &str, warm: usize, wanted: &[(usize, String, Vec<u64>)]) {
    let mut sim = simulator(case);
    let mut state = vec![0.0; sim.state_len()];
    let last = wanted.iter().map(|w| w.0).max().unwrap();
    for i in 0..=last - warm {
        for (k, name, head) in wanted {
            if *k == i + warm {
                sim.write_state(&mut state).unwrap();
                write_state(&format!("{dir}/{name}.state"), head, &state);
            }
        }
        step(&mut sim);
    }
}

fn scan_lin(seconds: f64, dir: &str, warm: usize, generator: u32) {
    let n = (seconds / H).round() as usize;
    let case = match generator {
        1 => "lin",
        2 => "lin-periodic",
        _ => panic!("GENERATOR is 1 (streaming) or 2 (periodic), not {generator}"),
    };
    let mut sim = simulator(case);
    let mut wanted: Vec<(usize, String, Vec<u64>)> = Vec::new();
    let mut sink = 0.0;
    if generator == 2 {
        for _ in 0..n {
            sink += step(&mut sim);
        }
        black_box(sink);
        for r in 0..5 {
            let k = warm + 1 + r * (n - warm - 2) / 4;
            wanted.push((k, format!("none-{r}"), vec![k as u64, NONE, 0]));
        }
        let mid = n / 2;
        wanted.push((mid, "median".into(), vec![mid as u64, NONE, 0]));
        save_states(case, dir, warm, &wanted);
        println!("{{\"case\": \"{case}\", \"steps\": {n}, \"h\": {H}, \"classes\": {{\"none\": {n}}}}}");
        return;
    }
    // The lockstep copy: advanced to every step's end as the simulator's road is.
    let mut road = streaming_road();
    let mut class = Vec::with_capacity(n);
    let mut unit = Vec::with_capacity(n);
    let mut block = Vec::with_capacity(n);
    for i in 0..n {
        let before = road.refill_progress();
        sink += step(&mut sim);
        let t = sim.time();
        road.advance(t);
        let (z, zd) = (sim.applied_road(), sim.applied_road_slopes());
        for k in 0..z.len() {
            let (y, yd) = road.sample(k, t);
            assert!(
                y.to_bits() == z[k].to_bits() && yd.to_bits() == zd[k].to_bits(),
                "step {i}, axle {}: the lockstep road ({y}, {yd}) is not the simulator's ({}, {})",
                k + 1,
                z[k],
                zd[k]
            );
        }
        let after = road.refill_progress();
        let (c, u) = classify(&road, before, after);
        class.push(c);
        unit.push(u);
        block.push(before.0);
    }
    black_box(sink);
    let mut counts = std::collections::BTreeMap::new();
    for &c in &class[1..] {
        *counts.entry(c).or_insert(0usize) += 1;
    }
    for &c in counts.keys() {
        let steps: Vec<usize> = (warm + 1..n).filter(|&i| class[i] == c).collect();
        if steps.is_empty() {
            continue;
        }
        // The first unit of the kind in a refill (the earliest such step) and the last one (the
        // latest), and two more spread over the run.
        let umin = steps.iter().map(|&i| unit[i]).min().unwrap();
        let umax = steps.iter().map(|&i| unit[i]).max().unwrap();
        let first = *steps.iter().find(|&&i| unit[i] == umin).unwrap();
        let last = *steps.iter().rev().find(|&&i| unit[i] == umax).unwrap();
        let mut pick = vec![first, steps[steps.len() / 3], steps[2 * steps.len() / 3], last];
        pick.dedup();
        pick.sort_unstable();
        pick.dedup();
        for (r, &k) in pick.iter().enumerate() {
            wanted.push((k, format!("{}-{r}", class_name(c)), vec![k as u64, c, unit[k]]));
        }
    }
    let mid = (n / 2..n).find(|&i| class[i] == NONE).unwrap();
    wanted.push((mid, "median".into(), vec![mid as u64, NONE, unit[mid]]));
    save_states(case, dir, warm, &wanted);
    let counts: Vec<String> = counts
        .iter()
        .map(|(&c, k)| format!("\"{}\": {k}", class_name(c)))
        .collect();
    let (_, _, units) = road.refill_progress();
    println!(
        "{{\"case\": \"{case}\", \"steps\": {n}, \"h\": {H}, \"units_per_block\": {units}, \"blocks\": {}, \"classes\": {{{}}}}}",
        block[n - 1] - block[0] + 1,
        counts.join(", ")
    );
}

fn replay(case: &str, file: &str, warm: usize, measure: usize) {
    let (head, state) = read_state(file);
    let (index, want) = (head[0] as usize, head[1]);
    let mut sim = simulator(case);
    sim.read_state(&state).unwrap();
    let mut sink = 0.0;
    for _ in 0..warm {
        sink += step(&mut sim);
    }
    let t_start = sim.time();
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
    if case == "lin" {
        // The same work with MEASURE 0 and 1: a road at the step's start, advanced over it.
        let mut road = streaming_road();
        road.seek(t_start);
        let before = road.refill_progress();
        road.advance(t_start + H);
        let (got, u) = classify(&road, before, road.refill_progress());
        assert_eq!(
            (got, u),
            (want, head[2]),
            "step {index}: the replay's refill unit ({}, unit {u}) is not the scan's ({}, unit {})",
            class_name(got),
            class_name(want),
            head[2]
        );
    }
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
        "scan-lin" => scan_lin(
            arg(1).parse().expect("SECONDS"),
            arg(2),
            arg(3).parse().unwrap_or(2000),
            arg(4).parse().unwrap_or(1),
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
            panic!("usage: step_worst scan SECONDS DIR [WARM] | scan-lin SECONDS DIR [WARM [GENERATOR]] | replay CASE FILE WARM MEASURE | steps CASE N")
        }
    }
}
