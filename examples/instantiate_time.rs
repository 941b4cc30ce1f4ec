//! Time from fmi2Instantiate to the end of fmi2ExitInitializationMode (model, calculated
//! parameters, engine), median of REPEATS, per road source and mode: what "one prepared model"
//! (built once at initialization, not per call) saves.
//!
//! usage: cargo run --release --example instantiate_time [REPEATS [ONLY]]
//! (ONLY: one scenario, 0..4; `valgrind --tool=callgrind` of `1 ONLY` counts its instructions).
//! Scenario 4 is the nonlinear model (lift-off, bump stops 4 cm / 5 cm) on the streaming road,
//! whose initialization includes the step matrices of every substep size of the announced
//! step (docs/nonlinear.md, "Work budget").
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::model_description::guid;
use kingpin::fmi::variables;
use std::ffi::CString;
use std::time::Instant;

fn vr(name: &str) -> u32 {
    variables::table().iter().find(|v| v.name == name).unwrap().vr
}

fn main() {
    let repeats: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(9);
    // Optional: only scenario ONLY (0..4), e.g. for an instruction count under callgrind.
    let only: Option<usize> = std::env::args().nth(2).and_then(|s| s.parse().ok());
    let name = CString::new("timing").unwrap();
    let g = CString::new(guid()).unwrap();
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let gaps: Vec<(String, f64)> = (1..=6)
        .flat_map(|i| [(format!("gap_c_{i}"), 0.04), (format!("gap_r_{i}"), 0.05)])
        .collect();
    for (k, (what, ints, nonlinear)) in [
        ("road_source 1", vec![("road_source", 1)], false),
        ("road_source 3, streaming road", vec![("road_source", 3)], false),
        (
            "road_source 3, periodic road",
            vec![("road_source", 3), ("road_generator", 2)],
            false,
        ),
        (
            "road_source 3, mode 2",
            vec![("road_source", 3), ("mode", 2)],
            false,
        ),
        (
            "road_source 3, streaming, nonlinear",
            vec![("road_source", 3)],
            true,
        ),
    ]
    .into_iter()
    .enumerate()
    {
        if only.is_some_and(|o| o != k) {
            continue;
        }
        let mut times = Vec::new();
        for _ in 0..repeats {
            let t0 = Instant::now();
            unsafe {
                let c = fmi2Instantiate(
                    name.as_ptr(),
                    fmi2CoSimulation,
                    g.as_ptr(),
                    std::ptr::null(),
                    &cb,
                    0,
                    0,
                );
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
                for (n, x) in &ints {
                    assert_eq!(fmi2SetInteger(c, &vr(n), 1, x), fmi2OK);
                }
                if nonlinear {
                    assert_eq!(fmi2SetBoolean(c, &vr("tire_liftoff"), 1, &1), fmi2OK);
                    for (n, x) in &gaps {
                        assert_eq!(fmi2SetReal(c, &vr(n), 1, x), fmi2OK);
                    }
                }
                assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
                times.push(t0.elapsed().as_secs_f64() * 1e3);
                fmi2FreeInstance(c);
            }
        }
        times.sort_by(f64::total_cmp);
        println!("{what:32} {:8.2} ms (median of {repeats})", times[repeats / 2]);
    }
}
