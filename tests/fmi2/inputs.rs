//! The inputs read back as set (FMI 2.0 §2.1.7: fmi2GetReal of an input returns the value set),
//! wherever the FMU keeps them: before the integrator exists, in it, across a parameter change
//! that rebuilds it, across a step (the first-order hold moves them to ζ + ζ̇·h, then the
//! derivatives expire), and across an FMU-state round trip. Where a road source applies an
//! input, the applied road output `road_k` is that same input: one copy, which a set refused
//! partway cannot split.
use crate::fmu_harness::*;
use kingpin::fmi::fmi2::exports::*;

const INPUTS: [&str; 6] = ["zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6"];
const A: [f64; 6] = [0.011, -0.007, 0.023, 0.002, -0.019, 0.005];
const D: [f64; 6] = [0.4, -0.25, 0.1, 0.0, 1.5, -0.8];
const H: f64 = 1e-3;

fn set_derivatives(fmu: &Fmu2, d: &[f64; 6]) -> fmi2Status {
    let vrs: Vec<u32> = INPUTS.iter().map(|n| vr(n)).collect();
    unsafe { fmi2SetRealInputDerivatives(fmu.c, vrs.as_ptr(), 6, [1; 6].as_ptr(), d.as_ptr()) }
}

fn inputs(fmu: &Fmu2) -> Vec<f64> {
    fmu.get_reals(&INPUTS).unwrap()
}

/// (mode, road_source): every road source of mode 1 and mode 2's playback.
const CASES: [(i32, i32); 4] = [(1, 1), (1, 2), (1, 3), (2, 3)];

#[test]
fn inputs_read_back_as_set_in_every_road_source_and_mode() {
    for (mode, source) in CASES {
        let case = format!("mode {mode}, road_source {source}");
        let fmu = Fmu2::new("inputs");
        fmu.setup_and_enter();
        assert_eq!(fmu.set_ints(&["mode", "road_source"], &[mode, source]), OK);
        assert_eq!(fmu.set_reals(&INPUTS, &A.map(|a| -a)), OK, "{case}");
        assert_eq!(inputs(&fmu), A.map(|a| -a), "{case}: set in Initialization Mode");
        // An output builds the integrator, which takes the inputs set so far and those set
        // next; a parameter change then drops it, and the inputs must outlive it.
        fmu.get_reals(&["F"]).unwrap();
        assert_eq!(fmu.set_reals(&INPUTS, &A), OK, "{case}");
        assert_eq!(set_derivatives(&fmu, &D), OK, "{case}");
        assert_eq!(inputs(&fmu), A, "{case}: set with an integrator");
        assert_eq!(fmu.set_reals(&["v"], &[15.0]), OK);
        assert_eq!(inputs(&fmu), A, "{case}: after a parameter change");
        assert_eq!(fmu.exit_init(), OK, "{case}: {:?}", fmu.log.errors());
        assert_eq!(inputs(&fmu), A, "{case}: after fmi2ExitInitializationMode");

        // One step holds each input along its own slope, used by the road source or not.
        assert_eq!(fmu.do_step(0.0, H), OK, "{case}");
        let held: Vec<f64> = (0..6).map(|k| A[k] + D[k] * H).collect();
        assert_eq!(inputs(&fmu), held, "{case}: after a step with derivatives");
        // The derivatives were for that step only.
        assert_eq!(fmu.do_step(H, H), OK, "{case}");
        assert_eq!(inputs(&fmu), held, "{case}: after a step without derivatives");

        // A state round trip restores the inputs with everything else.
        let s = fmu.get_state();
        assert_eq!(fmu.set_reals(&INPUTS, &[0.0; 6]), OK);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, OK, "{case}");
        assert_eq!(inputs(&fmu), held, "{case}: after fmi2SetFMUstate");
        let mut s = s;
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, OK);
    }
}

#[test]
fn the_applied_road_is_the_input_where_the_road_source_applies_it() {
    for source in [1, 2] {
        let applied = if source == 1 { 6 } else { 1 };
        let roads: Vec<String> = (1..=applied).map(|k| format!("road_{k}")).collect();
        let roads: Vec<&str> = roads.iter().map(String::as_str).collect();
        let fmu = Fmu2::new("applied");
        fmu.initialize(source, 20.0);
        let mut t = 0.0;
        for n in 0..40 {
            let x = 0.01 * (n as f64 * 0.37).sin();
            // Every third set is refused partway: the values before the bad one stay set.
            let vals = [x, -x, 2.0 * x, if n % 3 == 0 { f64::NAN } else { x }, x, 0.5 * x];
            let status = fmu.set_reals(&INPUTS, &vals);
            assert_eq!(status == OK, n % 3 != 0, "step {n}");
            if n % 2 == 0 {
                assert_eq!(set_derivatives(&fmu, &D), OK);
            }
            let set = inputs(&fmu);
            let road = fmu.get_reals(&roads).unwrap();
            assert_eq!(
                road,
                set[..applied],
                "road_source {source}, step {n}: before the step"
            );
            assert_eq!(fmu.do_step(t, H), OK, "{:?}", fmu.log.errors());
            t += H;
            let (set, road) = (inputs(&fmu), fmu.get_reals(&roads).unwrap());
            assert_eq!(
                road,
                set[..applied],
                "road_source {source}, step {n}: after the step"
            );
        }
    }
}

/// With tire lift-off F depends on the road directly (the tire forces' residual), so a set
/// after a step changes F. Read at once, it must be what an instance built afresh from the
/// same state computes (an FMU state carried over by serialization), not the F of the step.
#[test]
fn an_output_read_after_a_set_is_evaluated_for_the_new_inputs() {
    let fmu = Fmu2::new("nonlinear");
    fmu.setup_and_enter();
    assert_eq!(fmu.set_ints(&["road_source"], &[1]), OK);
    let on = [1];
    let lift_off = unsafe { fmi2SetBoolean(fmu.c, [vr("tire_liftoff")].as_ptr(), 1, on.as_ptr()) };
    assert_eq!(lift_off, OK, "{:?}", fmu.log.errors());
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    let mut t = 0.0;
    for n in 0..50 {
        let x = 0.02 * (n as f64 * 0.3).sin();
        assert_eq!(fmu.set_reals(&INPUTS, &[x; 6]), OK);
        assert_eq!(fmu.do_step(t, H), OK, "{:?}", fmu.log.errors());
        t += H;
    }
    let after_step = fmu.get_reals(&["F"]).unwrap()[0];
    // A road that throws the wheels up: the tires carry the difference at once.
    assert_eq!(fmu.set_reals(&INPUTS, &[0.08; 6]), OK);
    let after_set = fmu.get_reals(&["F"]).unwrap()[0];
    assert_ne!(after_set, after_step, "the set must change F with lift-off on");

    let st = fmu.get_state();
    let mut n = 0usize;
    let mut blob = Vec::new();
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, st, &mut n), OK);
        blob.resize(n, 0u8);
        assert_eq!(
            fmi2SerializeFMUstate(fmu.c, st, blob.as_mut_ptr() as *mut fmi2Byte, n),
            OK
        );
    }
    let fresh = Fmu2::new("fresh");
    fresh.setup_and_enter();
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr() as *const fmi2Byte, n, &mut restored),
            OK
        );
        assert_eq!(fmi2SetFMUstate(fresh.c, restored), OK, "{:?}", fresh.log.errors());
    }
    assert_eq!(fresh.get_reals(&["F"]).unwrap()[0], after_set);
    let mut st = st;
    unsafe {
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut st), OK);
        assert_eq!(fmi2FreeFMUstate(fresh.c, &mut restored), OK);
    }
}
