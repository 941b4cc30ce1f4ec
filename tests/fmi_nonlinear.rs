//! The nonlinear model through the FMU's C ABI (FMI 2.0 and 3.0): the parameters
//! (tire_liftoff, gaps, k_bs, c_reb, F_fr, v_fr), the outputs N_i, B_i, contact_i, lifted_any, mode 1
//! against the core's `Simulator::new_nonlinear`, mode 2's refusal, bad values, divergence and
//! the FMU state (docs/fmu.md, docs/nonlinear.md).
#![allow(non_snake_case)]

#[path = "close_support/mod.rs"]
mod close_support;
#[path = "fmu_harness/mod.rs"]
mod fmu_harness;

use close_support::{assert_close, assert_close_abs};
use fmu_harness::{vr, Fmu2, ERROR, OK};
use kingpin::fmi::fmi2::exports::*;
use kingpin::model::{Model, Nonlinear, Params, F_INDEX, NZETA};
use kingpin::realize::{Amplitudes, RealizeOptions, StreamingRoad};
use kingpin::road::IsoClass;
use kingpin::sim::{RoadSource, Simulator};

const H: f64 = 1e-3;

fn set_bool(fmu: &Fmu2, name: &str, x: bool) -> fmi2Status {
    let r = vr(name);
    let v: fmi2Boolean = x as fmi2Boolean;
    unsafe { fmi2SetBoolean(fmu.c, &r, 1, &v) }
}

fn get_bools(fmu: &Fmu2, names: &[String]) -> Vec<bool> {
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut out = vec![-1 as fmi2Boolean; vrs.len()];
    let s = unsafe { fmi2GetBoolean(fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
    assert_eq!(s, OK, "{:?}", fmu.log.errors());
    out.iter()
        .map(|&b| {
            assert!(b == 0 || b == 1, "fmi2GetBoolean wrote {b}");
            b == 1
        })
        .collect()
}

fn names(prefix: &str) -> Vec<String> {
    (1..=NZETA).map(|k| format!("{prefix}{k}")).collect()
}

fn reals(fmu: &Fmu2, names: &[String]) -> Vec<f64> {
    let n: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    fmu.get_reals(&n).unwrap()
}

/// Road D at 25 m/s on the internal streaming road (road_source 3, seed 1), in an instance.
fn road_d(liftoff: bool, extra: &[(&str, f64)]) -> Fmu2 {
    let fmu = Fmu2::new("nonlinear");
    fmu.setup_and_enter();
    assert_eq!(fmu.set_ints(&["road_source", "road_class"], &[3, 4]), OK);
    assert_eq!(fmu.set_reals(&["v"], &[25.0]), OK);
    assert_eq!(
        set_bool(&fmu, "tire_liftoff", liftoff),
        OK,
        "{:?}",
        fmu.log.errors()
    );
    for (n, x) in extra {
        assert_eq!(fmu.set_reals(&[n], &[*x]), OK, "{n}: {:?}", fmu.log.errors());
    }
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    fmu
}

/// The same run in the core, built here from the documented defaults of the FMU (seed 1,
/// f_max 20 Hz, df = 20/1025 Hz, class D from road_class 4), not from the FMU's builders.
fn core_road_d(nl: &Nonlinear) -> Simulator {
    let mut p = Params {
        v: 25.0,
        ..Params::default()
    };
    p.road.S_d0 = IsoClass::from_index(4).unwrap().S_d0();
    let model = Model::new(&p).unwrap();
    let opts = RealizeOptions {
        f_max: 20.0,
        df: 20.0 / 1025.0,
        seed: 1,
        amplitudes: Amplitudes::Deterministic,
    };
    let road = StreamingRoad::new(&p, &opts).unwrap();
    Simulator::builder(&model, RoadSource::Generated)
        .road_signal(Box::new(road))
        .nonlinear(nl)
        .build()
        .unwrap()
}

/// Road D at 25 m/s with lift-off on. F of the FMU is the core's nonlinear
/// simulator's; every tire force is >= 0; tires lift off (contact_i false) and contact_i is
/// N_i > 0.
#[test]
fn road_d_with_liftoff_is_the_core_nonlinear_run() {
    let fmu = road_d(true, &[]);
    let nl = Nonlinear {
        tire_liftoff: true,
        ..Nonlinear::default()
    };
    let mut sim = core_road_d(&nl);
    assert!(sim.is_nonlinear());
    let (n_names, c_names) = (names("N_"), names("contact_"));
    let (mut max_f, mut max_diff, mut max_n_diff) = (0.0f64, 0.0f64, 0.0f64);
    let mut off = [0usize; NZETA];
    let steps = 10_000;
    for j in 0..steps {
        assert_eq!(fmu.do_step(j as f64 * H, H), OK, "{:?}", fmu.log.errors());
        sim.do_step(H).unwrap();
        let F = fmu.get_reals(&["F"]).unwrap()[0];
        let F_core = sim.output(F_INDEX);
        max_f = max_f.max(F_core.abs());
        max_diff = max_diff.max((F - F_core).abs());
        let N = reals(&fmu, &n_names);
        let contact = get_bools(&fmu, &c_names);
        let core = sim.contact_forces();
        for i in 0..NZETA {
            assert!(N[i] >= 0.0, "t = {}: N_{} = {}", (j + 1) as f64 * H, i + 1, N[i]);
            assert_eq!(contact[i], N[i] > 0.0, "contact_{} at N = {}", i + 1, N[i]);
            max_n_diff = max_n_diff.max((N[i] - core.N[i]).abs() / core.N[i].abs().max(1e4));
            off[i] += !contact[i] as usize;
        }
    }
    println!("max |F| {max_f:.1} N, max |F_fmu - F_core| {max_diff:e} N, N rel. {max_n_diff:e}; steps off the ground {off:?}");
    assert!(max_f > 1e4, "road D at 25 m/s excites F: {max_f}");
    assert!(
        max_diff <= 1e-12 * max_f,
        "F differs by {max_diff:e} N (max |F| {max_f})"
    );
    assert!(max_n_diff <= 1e-12, "N_i differ by {max_n_diff:e} of the load");
    assert!(
        off.iter().any(|&n| n > 0),
        "road D at 25 m/s lifts a wheel off: {off:?}"
    );
}

/// lifted_any, true while any tire is off the ground: on road D at 25 m/s with lift-off it is
/// "some N_i <= 0" and "some contact_i false" at every step, and true at some; without
/// lift-off it is false at every step, also where the bilateral linear tire pulls (N_i < 0).
#[test]
fn lifted_any_is_some_tire_off_the_ground() {
    let (n_names, c_names) = (names("N_"), names("contact_"));
    let lifted = ["lifted_any".to_string()];
    let steps = 10_000;
    let fmu = road_d(true, &[]);
    let mut lifted_steps = 0;
    for j in 0..steps {
        assert_eq!(fmu.do_step(j as f64 * H, H), OK, "{:?}", fmu.log.errors());
        let t = (j + 1) as f64 * H;
        let any = get_bools(&fmu, &lifted)[0];
        let N = reals(&fmu, &n_names);
        let contact = get_bools(&fmu, &c_names);
        assert_eq!(
            any,
            N.iter().any(|&n| n <= 0.0),
            "t = {t}: lifted_any {any}, N {N:?}"
        );
        assert_eq!(
            any,
            contact.contains(&false),
            "t = {t}: lifted_any {any}, contact {contact:?}"
        );
        lifted_steps += any as usize;
    }
    assert!(
        lifted_steps > 0,
        "road D at 25 m/s lifts a wheel off: lifted_any never true"
    );
    let fmu = road_d(false, &[]);
    let mut pulled_steps = 0;
    for j in 0..steps {
        assert_eq!(fmu.do_step(j as f64 * H, H), OK, "{:?}", fmu.log.errors());
        let t = (j + 1) as f64 * H;
        assert!(
            !get_bools(&fmu, &lifted)[0],
            "t = {t}: lifted_any without tire_liftoff"
        );
        pulled_steps += reals(&fmu, &n_names).iter().any(|&n| n < 0.0) as usize;
    }
    println!(
        "lifted_any true at {lifted_steps} of {steps} steps with lift-off; linear N_i < 0 at {pulled_steps}"
    );
    assert!(
        pulled_steps > 0,
        "the linear tire pulls somewhere on road D at 25 m/s, where lifted_any stays false"
    );
}

/// Every option at its default: N_i is the linear tire force N0_i + k_1i·u_1i + c_1i·u̇_1i,
/// contact_i is true, B_i is 0. Checked against the FMU's own other outputs: with a held
/// input (road_source 1, no derivatives) u̇_1i = −der(z_1i); at rest the loads are the weight.
#[test]
fn defaults_give_the_linear_tire_forces_and_no_bump_stop() {
    let fmu = Fmu2::new("linear");
    fmu.setup_and_enter();
    assert_eq!(fmu.exit_init(), OK);
    let p = Params::default();
    let weight = p.g * (p.m_S + p.m_T + p.m_axle().iter().sum::<f64>());
    let N = reals(&fmu, &names("N_"));
    let total: f64 = N.iter().sum();
    assert_close("sum N0 against the weight", total, weight, 1e-9, 0.0);
    let zeta: Vec<u32> = (1..=6).map(|k| vr(&format!("zeta_{k}"))).collect();
    let (k1, c1) = (p.k_tire(), p.c_tire());
    for j in 0..2000 {
        let t = j as f64 * H;
        let z = [0.03 * (9.0 * t).sin(); NZETA];
        unsafe { assert_eq!(fmi2SetReal(fmu.c, zeta.as_ptr(), NZETA, z.as_ptr()), OK) };
        assert_eq!(fmu.do_step(t, H), OK);
        let N_now = reals(&fmu, &names("N_"));
        let u1 = reals(&fmu, &names("u_1"));
        let dz: Vec<String> = (1..=6).map(|k| format!("der(z_1{k})")).collect();
        let dz = reals(&fmu, &dz);
        for i in 0..NZETA {
            let want = N[i] + k1[i] * u1[i] - c1[i] * dz[i];
            assert_close_abs(
                format_args!(
                    "t = {t}: N_{} = {} but N0 + k u1 + c du1 = {want}",
                    i + 1,
                    N_now[i]
                ),
                N_now[i],
                want,
                1e-9 * N[i],
            );
        }
        assert!(reals(&fmu, &names("B_")).iter().all(|&b| b == 0.0));
        assert!(get_bools(&fmu, &names("contact_")).iter().all(|&c| c));
    }
}

/// The defaults as the model description declares them, read back through the getters:
/// gaps +inf, k_bs 5e6, c_reb_i = c_i (and following c_i while not set), F_fr 0, v_fr 0.01,
/// tire_liftoff false.
#[test]
fn defaults_read_back_and_c_reb_follows_c_until_set() {
    let fmu = Fmu2::new("defaults");
    fmu.setup_and_enter();
    assert_eq!(get_bools(&fmu, &["tire_liftoff".into()]), [false]);
    assert!(reals(&fmu, &names("gap_c_")).iter().all(|&g| g == f64::INFINITY));
    assert!(reals(&fmu, &names("gap_r_")).iter().all(|&g| g == f64::INFINITY));
    assert!(reals(&fmu, &names("k_bs_")).iter().all(|&k| k == 5e6));
    assert!(reals(&fmu, &names("F_fr_")).iter().all(|&f| f == 0.0));
    assert_eq!(fmu.get_reals(&["v_fr"]).unwrap(), [0.01]);
    assert_eq!(reals(&fmu, &names("c_reb_")), reals(&fmu, &names("c_")));
    assert_eq!(fmu.set_reals(&["c_3"], &[31000.0]), OK);
    assert_eq!(
        fmu.get_reals(&["c_reb_3"]).unwrap(),
        [31000.0],
        "unset c_reb_3 follows c_3"
    );
    assert_eq!(fmu.set_reals(&["c_reb_3"], &[20000.0]), OK);
    assert_eq!(fmu.set_reals(&["c_3"], &[32000.0]), OK);
    assert_eq!(
        fmu.get_reals(&["c_reb_3"]).unwrap(),
        [20000.0],
        "a set c_reb_3 is kept"
    );
    // +inf switches a bump stop off again.
    assert_eq!(fmu.set_reals(&["gap_c_2"], &[0.02]), OK);
    assert_eq!(fmu.set_reals(&["gap_c_2"], &[f64::INFINITY]), OK);
    assert_eq!(fmu.get_reals(&["gap_c_2"]).unwrap(), [f64::INFINITY]);
    assert_eq!(set_bool(&fmu, "tire_liftoff", true), OK);
    assert_eq!(get_bools(&fmu, &["tire_liftoff".into()]), [true]);
}

/// Bad values are refused at once, by name, through the logger; the parameter keeps its value.
#[test]
fn bad_values_are_refused_by_name() {
    let fmu = Fmu2::new("bad");
    fmu.setup_and_enter();
    for (name, x) in [
        ("gap_c_3", -0.01),
        ("gap_r_1", -1e-9),
        ("gap_c_1", f64::NAN),
        ("gap_r_6", f64::NEG_INFINITY),
        ("k_bs_2", 0.0),
        ("k_bs_5", -5e6),
        ("k_bs_4", f64::INFINITY),
        ("k_bs_1", f64::NAN),
        ("v_fr", 0.0),
        ("v_fr", -0.01),
        ("v_fr", f64::NAN),
        ("c_reb_4", -1.0),
        ("c_reb_2", f64::NAN),
        ("F_fr_6", -100.0),
        ("F_fr_1", f64::INFINITY),
    ] {
        let before = fmu.get_reals(&[name]).unwrap()[0];
        assert_eq!(fmu.set_reals(&[name], &[x]), ERROR, "{name} = {x} was accepted");
        let e = fmu.log.last_error();
        assert!(e.contains(name) && e.contains("fmi2SetReal"), "{name} = {x}: {e}");
        let after = fmu.get_reals(&[name]).unwrap()[0];
        assert!(
            after == before || (after.is_nan() && before.is_nan()),
            "{name} changed to {after}"
        );
    }
    // A Boolean is not a Real, nor the other way round.
    let r = vr("tire_liftoff");
    assert_eq!(unsafe { fmi2SetReal(fmu.c, &r, 1, &1.0) }, ERROR);
    assert!(
        fmu.log.last_error().contains("tire_liftoff"),
        "{}",
        fmu.log.last_error()
    );
    let r = vr("v_fr");
    assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &r, 1, &1) }, ERROR);
    assert!(fmu.log.last_error().contains("v_fr"), "{}", fmu.log.last_error());
    // The outputs cannot be set.
    let r = vr("contact_2");
    assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &r, 1, &0) }, ERROR);
    assert!(
        fmu.log.last_error().contains("contact_2"),
        "{}",
        fmu.log.last_error()
    );
    // Fixed: not after initialization.
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(set_bool(&fmu, "tire_liftoff", true), ERROR);
    assert!(
        fmu.log.last_error().contains("tire_liftoff"),
        "{}",
        fmu.log.last_error()
    );
}

/// Mode 2 (spectral playback) is the linear model: a nonlinear set is refused at
/// ExitInitializationMode with a message naming every option that is on; the instance stays
/// in Initialization Mode, and switching the options off lets it go on.
#[test]
fn mode_2_refuses_a_nonlinear_set_naming_the_options() {
    let fmu = Fmu2::new("mode2");
    fmu.setup_and_enter();
    assert_eq!(fmu.set_ints(&["road_source", "mode"], &[3, 2]), OK);
    assert_eq!(set_bool(&fmu, "tire_liftoff", true), OK);
    assert_eq!(fmu.set_reals(&["gap_c_5", "F_fr_2"], &[0.04, 300.0]), OK);
    assert_eq!(fmu.exit_init(), ERROR);
    let e = fmu.log.last_error();
    for name in ["mode = 2", "tire_liftoff", "gap_c_5", "F_fr_2"] {
        assert!(e.contains(name), "{name} not in: {e}");
    }
    assert!(!e.contains("gap_c_1"), "{e}");
    // Off again (c_reb_i = c_i is not an option that is on): now it initializes.
    assert_eq!(set_bool(&fmu, "tire_liftoff", false), OK);
    assert_eq!(fmu.set_reals(&["gap_c_5", "F_fr_2"], &[f64::INFINITY, 0.0]), OK);
    let c1 = fmu.get_reals(&["c_1"]).unwrap()[0];
    assert_eq!(fmu.set_reals(&["c_reb_1"], &[c1]), OK);
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    // Mode 2 has the linear tire forces too, and no bump stop.
    for j in 0..200 {
        assert_eq!(fmu.do_step(j as f64 * H, H), OK);
    }
    let N = reals(&fmu, &names("N_"));
    assert!(N.iter().all(|n| n.is_finite() && *n > 0.0), "{N:?}");
    assert!(reals(&fmu, &names("B_")).iter().all(|&b| b == 0.0));
}

/// Never NaN: a diverging nonlinear case (stiff stops at zero gaps, k_bs = 1e300) ends in
/// fmi2Error with a message, and the outputs stay readable and finite.
#[test]
fn a_diverging_nonlinear_case_is_an_error_not_nan() {
    let fmu = Fmu2::new("diverge");
    fmu.setup_and_enter();
    for i in 1..=6 {
        let n = [format!("gap_c_{i}"), format!("gap_r_{i}"), format!("k_bs_{i}")];
        let n: Vec<&str> = n.iter().map(|s| s.as_str()).collect();
        assert_eq!(
            fmu.set_reals(&n, &[0.0, 0.0, 1e300]),
            OK,
            "{:?}",
            fmu.log.errors()
        );
    }
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    let zeta: Vec<u32> = (1..=6).map(|k| vr(&format!("zeta_{k}"))).collect();
    let orders = [1; NZETA];
    let mut failed = None;
    for j in 0..1000 {
        let t = j as f64 * H;
        let (z, dz) = ([0.05 * (30.0 * t).sin(); NZETA], [1.5 * (30.0 * t).cos(); NZETA]);
        unsafe {
            assert_eq!(fmi2SetReal(fmu.c, zeta.as_ptr(), NZETA, z.as_ptr()), OK);
            assert_eq!(
                fmi2SetRealInputDerivatives(fmu.c, zeta.as_ptr(), NZETA, orders.as_ptr(), dz.as_ptr()),
                OK
            );
        }
        match fmu.do_step(t, H) {
            OK => assert!(fmu.get_reals(&["F"]).unwrap()[0].is_finite()),
            s => {
                failed = Some((s, t));
                break;
            }
        }
    }
    let (s, t) = failed.expect("k_bs = 1e300 with zero gaps must fail");
    assert_eq!(s, ERROR);
    let e = fmu.log.last_error();
    println!("t = {t}: {e}");
    assert!(e.contains("fmi2DoStep") && e.contains("diverged"), "{e}");
}

/// Get/set and serialize/deserialize of the FMU state on the nonlinear path: the run continues
/// bit for bit, in the same instance and in a fresh one with the same parameters.
#[test]
fn fmu_state_round_trips_the_nonlinear_integrator() {
    let extra = [
        ("gap_c_1", 0.02),
        ("gap_r_3", 0.025),
        ("F_fr_4", 500.0),
        ("c_reb_2", 30000.0),
    ];
    let a = road_d(true, &extra);
    let outputs: Vec<String> = ["F".to_string()]
        .into_iter()
        .chain(names("N_"))
        .chain(names("B_"))
        .collect();
    for j in 0..2000 {
        assert_eq!(a.do_step(j as f64 * H, H), OK);
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(a.c, &mut state) }, OK);
    let mut size = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(a.c, state, &mut size) }, OK);
    let mut blob = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(a.c, state, blob.as_mut_ptr(), size) },
        OK
    );
    let run = |fmu: &Fmu2| -> Vec<u64> {
        let mut bits = Vec::new();
        for j in 2000..3000 {
            assert_eq!(fmu.do_step(j as f64 * H, H), OK, "{:?}", fmu.log.errors());
            bits.extend(reals(fmu, &outputs).iter().map(|x| x.to_bits()));
            bits.extend(get_bools(fmu, &names("contact_")).iter().map(|&c| c as u64));
        }
        bits
    };
    let first = run(&a);
    assert_eq!(unsafe { fmi2SetFMUstate(a.c, state) }, OK, "{:?}", a.log.errors());
    assert_eq!(run(&a), first, "set FMU state: not the same continuation");
    let b = road_d(false, &[]);
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(b.c, blob.as_ptr(), size, &mut restored) },
        OK,
        "{:?}",
        b.log.errors()
    );
    assert_eq!(
        unsafe { fmi2SetFMUstate(b.c, restored) },
        OK,
        "{:?}",
        b.log.errors()
    );
    assert_eq!(
        get_bools(&b, &["tire_liftoff".into()]),
        [true],
        "the options came with the state"
    );
    assert_eq!(b.get_reals(&["gap_c_1", "c_reb_2"]).unwrap(), [0.02, 30000.0]);
    assert_eq!(
        run(&b),
        first,
        "deserialized FMU state: not the same continuation"
    );
    unsafe {
        let mut s = state;
        assert_eq!(fmi2FreeFMUstate(a.c, &mut s), OK);
        let mut s = restored;
        assert_eq!(fmi2FreeFMUstate(b.c, &mut s), OK);
    }
}

/// FMI 3.0: fmi3SetBoolean/fmi3GetBoolean on the same variables, and the same nonlinear run
/// as FMI 2 bit for bit.
#[test]
fn fmi3_booleans_and_the_same_nonlinear_run() {
    use kingpin::fmi::fmi3::exports::*;
    let fmu2 = road_d(true, &[("gap_c_2", 0.03)]);
    let name = std::ffi::CString::new("nl3").unwrap();
    let token = std::ffi::CString::new(kingpin::fmi::model_description::guid()).unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        let ints = [vr("road_source"), vr("road_class")];
        assert_eq!(fmi3SetInt32(c, ints.as_ptr(), 2, [3, 4].as_ptr(), 2), fmi3OK);
        let r = [vr("v"), vr("gap_c_2")];
        assert_eq!(fmi3SetFloat64(c, r.as_ptr(), 2, [25.0, 0.03].as_ptr(), 2), fmi3OK);
        let b = vr("tire_liftoff");
        let mut got: fmi3Boolean = 7;
        assert_eq!(fmi3GetBoolean(c, &b, 1, &mut got, 1), fmi3OK);
        assert_eq!(got, 0);
        assert_eq!(fmi3SetBoolean(c, &b, 1, &1, 1), fmi3OK);
        assert_eq!(fmi3GetBoolean(c, &b, 1, &mut got, 1), fmi3OK);
        assert_eq!(got, 1);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        let contact: Vec<u32> = names("contact_").iter().map(|n| vr(n)).collect();
        let (f, lifted) = (vr("F"), vr("lifted_any"));
        let mut off = 0;
        for j in 0..3000 {
            let t = j as f64 * H;
            let (mut ev, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            assert_eq!(
                fmi3DoStep(c, t, H, 1, &mut ev, &mut term, &mut early, &mut last),
                fmi3OK
            );
            assert_eq!(fmu2.do_step(t, H), OK);
            let mut F3 = f64::NAN;
            assert_eq!(fmi3GetFloat64(c, &f, 1, &mut F3, 1), fmi3OK);
            assert_eq!(
                F3.to_bits(),
                fmu2.get_reals(&["F"]).unwrap()[0].to_bits(),
                "t = {t}"
            );
            let mut c3 = [7u8; NZETA];
            assert_eq!(
                fmi3GetBoolean(c, contact.as_ptr(), NZETA, c3.as_mut_ptr(), NZETA),
                fmi3OK
            );
            let c2 = get_bools(&fmu2, &names("contact_"));
            for i in 0..NZETA {
                assert_eq!(c3[i] == 1, c2[i]);
                assert!(c3[i] <= 1);
                off += (c3[i] == 0) as usize;
            }
            let mut lifted3 = 7u8;
            assert_eq!(fmi3GetBoolean(c, &lifted, 1, &mut lifted3, 1), fmi3OK);
            assert_eq!(
                lifted3 == 1,
                c3.contains(&0),
                "t = {t}: lifted_any {lifted3}, contact {c3:?}"
            );
        }
        assert!(off > 0, "some wheel lifts off");
        // FMI 3 FMU state on the nonlinear path: set back, the run continues bit for bit.
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut state), fmi3OK);
        let n_vrs: Vec<u32> = names("N_").iter().map(|n| vr(n)).collect();
        let run = || -> Vec<u64> {
            let mut bits = Vec::new();
            for j in 3000..3500 {
                let (mut ev, mut term, mut early, mut last) = (0, 0, 0, 0.0);
                let s = fmi3DoStep(c, j as f64 * H, H, 0, &mut ev, &mut term, &mut early, &mut last);
                assert_eq!(s, fmi3OK);
                let mut y = [f64::NAN; 7];
                assert_eq!(fmi3GetFloat64(c, &f, 1, &mut y[0], 1), fmi3OK);
                assert_eq!(
                    fmi3GetFloat64(c, n_vrs.as_ptr(), 6, y[1..].as_mut_ptr(), 6),
                    fmi3OK
                );
                bits.extend(y.iter().map(|x| x.to_bits()));
            }
            bits
        };
        let first = run();
        assert_eq!(fmi3SetFMUState(c, state), fmi3OK);
        assert_eq!(run(), first, "FMI 3 set FMU state: not the same continuation");
        assert_eq!(fmi3FreeFMUState(c, &mut state), fmi3OK);
        fmi3FreeInstance(c);
    }
}

/// nonlinear_step_budget in one edition: road D at 25 m/s (road_source 3) with lift-off and
/// bump stops 4 cm / 5 cm and a budget of 6 work units. The first step that the core, without
/// a budget, counts more than 6 units for (`Simulator::last_step_work`) is the one DoStep
/// refuses with an error naming the parameter and the time; every step before it is the
/// core's, and no output read after it is NaN.
fn budget_is_an_error<E: fmu_harness::Edition>() {
    let fmu = fmu_harness::Fmu::<E>::new("budget");
    fmu.setup_and_enter();
    assert_eq!(fmu.set_ints(&["road_source", "road_class"], &[3, 4]), OK);
    assert_eq!(fmu.set_reals(&["v"], &[25.0]), OK);
    assert_eq!(fmu.set_bool("tire_liftoff", true), OK);
    let mut nl = Nonlinear {
        tire_liftoff: true,
        ..Nonlinear::default()
    };
    for i in 0..NZETA {
        let (c, r) = (format!("gap_c_{}", i + 1), format!("gap_r_{}", i + 1));
        assert_eq!(fmu.set_reals(&[&c, &r], &[0.04, 0.05]), OK);
        (nl.gap_c[i], nl.gap_r[i]) = (0.04, 0.05);
    }
    // Out of range (an Integer: whole by its type): refused by name (in its own instance:
    // FMI 3 ends an instance at any error).
    for bad in [-1, i32::MIN] {
        let other = fmu_harness::Fmu::<E>::new("bad budget");
        other.setup_and_enter();
        assert_eq!(other.set_ints(&["nonlinear_step_budget"], &[bad]), ERROR, "{bad}");
        let e = other.log.last_error();
        assert!(
            e.contains(&format!(
                "nonlinear_step_budget = {bad} must be an integer in 0..=2147483647"
            )),
            "{e}"
        );
    }
    assert_eq!(fmu.set_ints(&["nonlinear_step_budget"], &[6]), OK);
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    let mut sim = core_road_d(&nl);
    for j in 0..20_000 {
        let t = fmu.time();
        let s = fmu.do_step(t, H);
        sim.do_step(H).unwrap();
        if sim.last_step_work() > 6 {
            assert_eq!(s, ERROR, "step {j}: {} work units", sim.last_step_work());
            let e = fmu.log.last_error();
            println!("{e}");
            assert!(
                e.contains("DoStep")
                    && e.contains("nonlinear_step_budget = 6")
                    && e.contains(&format!("t = {t} s")),
                "{e}"
            );
            if let Ok(f) = fmu.get_reals(&["F", "N_1"]) {
                assert!(f.iter().all(|v| v.is_finite()), "{f:?}");
            }
            return;
        }
        assert_eq!(s, OK, "step {j}: {:?}", fmu.log.errors());
        assert_eq!(fmu.get("F").to_bits(), sim.output(F_INDEX).to_bits(), "step {j}");
    }
    panic!("no step took more than 6 work units");
}

#[test]
fn fmi2_nonlinear_step_budget_is_an_error() {
    budget_is_an_error::<fmu_harness::Fmi2>();
}

#[test]
fn fmi3_nonlinear_step_budget_is_an_error() {
    budget_is_an_error::<fmu_harness::Fmi3>();
}
