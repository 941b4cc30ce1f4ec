//! FMI 3 instances are independent: 8 threads, each with its own instance, start together at a
//! barrier and give bit-identical results to serial runs, also through an FMU-state round trip;
//! each instance's errors reach its own instanceEnvironment (FMI 3's logger has no instance
//! name). The twin of `tests/fmi2/threads.rs`, whose source scan for global mutable state
//! covers both editions.

use crate::fmi_threads::{different_scenarios_match, same_scenario_is_bit_identical};
use crate::fmu_harness::*;
use kingpin::fmi::fmi3::exports::*;
use std::sync::Barrier;

const STEPS: usize = 1500;
const H: f64 = 1e-3;

/// One scenario: parameters, initialization, a road drive, an FMU state round trip and a
/// refused step; returns the bits of everything it read.
fn scenario(source: i32, v: f64, barrier: Option<&Barrier>) -> Vec<u64> {
    let f = Fmu3::new(&format!("thread v={v}"));
    if let Some(b) = barrier {
        b.wait(); // all threads initialize and step at the same moment
    }
    assert_eq!(f.enter_init(None), OK);
    assert_eq!(f.set_i32("road_source", source), OK);
    assert_eq!(f.set_i32("road_class", 4), OK);
    assert_eq!(f.set("v", v), OK);
    assert_eq!(f.set("k_14", 2.4e6), OK);
    assert_eq!(
        unsafe { fmi3ExitInitializationMode(f.c) },
        OK,
        "{}",
        f.log.last_error()
    );
    let mut bits = drive(&f, source, 0, STEPS / 2, H);
    let st = f.get_state();
    bits.extend(drive(&f, source, STEPS / 2, STEPS / 2, H));
    assert_eq!(unsafe { fmi3SetFMUState(f.c, st) }, OK);
    bits.extend(drive(&f, source, STEPS / 2, STEPS / 4, H));
    let mut st = st;
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut st) }, OK);
    f.log.take();
    assert_eq!(f.do_step(-1.0, H), ERROR);
    let log = f.log.take();
    assert!(
        !log.is_empty() && log.iter().all(|e| e.message.starts_with("fmi3DoStep: ")),
        "{log:?}"
    );
    bits
}

#[test]
fn eight_threads_same_scenario_are_bit_identical_to_a_serial_run() {
    same_scenario_is_bit_identical(scenario, (2, 20.0));
}

#[test]
fn eight_threads_different_scenarios_match_their_serial_runs() {
    different_scenarios_match(scenario, 3);
}
