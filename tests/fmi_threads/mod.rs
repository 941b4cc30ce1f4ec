//! The thread checks of both FMI editions (`tests/fmi2/threads.rs`,
//! `tests/fmi3/threads.rs`): an edition's scenario on 8 threads that start together at a
//! barrier, against serial runs of the same scenario.
use std::sync::{Arc, Barrier};

pub const THREADS: usize = 8;

/// One run of an edition: road_source, speed v and the barrier to wait at before initializing
/// (None: a serial run); returns the bits of everything it read.
pub type Scenario = fn(i32, f64, Option<&Barrier>) -> Vec<u64>;

fn run_parallel(configs: &[(i32, f64)], scenario: Scenario) -> Vec<Vec<u64>> {
    let barrier = Arc::new(Barrier::new(configs.len()));
    let handles: Vec<_> = configs
        .iter()
        .map(|&(source, v)| {
            let b = barrier.clone();
            std::thread::spawn(move || scenario(source, v, Some(&b)))
        })
        .collect();
    handles
        .into_iter()
        .map(|h| h.join().expect("thread panicked"))
        .collect()
}

/// The same scenario on 8 threads at once: each bit-identical to a serial run.
pub fn same_scenario_is_bit_identical(scenario: Scenario, (source, v): (i32, f64)) {
    let serial = scenario(source, v, None);
    let parallel = run_parallel(&[(source, v); THREADS], scenario);
    for (k, p) in parallel.iter().enumerate() {
        assert!(p == &serial, "thread {k} differs from the serial run");
    }
}

/// Different speeds and road sources (1..=`sources` in turn) per thread, each matching its
/// serial run: cross-talk through shared state would show here even where identical scenarios
/// would hide it.
pub fn different_scenarios_match(scenario: Scenario, sources: usize) {
    let configs: Vec<(i32, f64)> = (0..THREADS)
        .map(|k| (1 + (k % sources) as i32, 8.0 + 3.0 * k as f64))
        .collect();
    let parallel = run_parallel(&configs, scenario);
    for (k, &(source, v)) in configs.iter().enumerate() {
        assert!(
            parallel[k] == scenario(source, v, None),
            "thread {k} (road_source {source}, v {v}) differs"
        );
    }
    assert!(
        parallel[0] != parallel[sources],
        "different speeds gave the same results: the check is blind"
    );
}
