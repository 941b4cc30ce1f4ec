//! fmi2DoStep (and the rest of a rig's per-step calls) never allocate: a counting global
//! allocator, in this test binary only, counts every allocation made on this thread.
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::vr;
#[path = "fmu_harness/mod.rs"]
mod fmu_harness;
use fmu_harness::{initialized_handle, Fmi2, Fmi3};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(|c| c.get())
}

/// Warnings seen by `count_warnings` (it allocates nothing itself).
static WARNINGS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// A logger that only counts warnings. Declared without the trailing `...` (see
/// tests/fmu_harness/fmi2.rs): the FMU passes pre-formatted text.
unsafe extern "C" fn count_warnings(
    _env: *mut std::ffi::c_void,
    _name: *const std::ffi::c_char,
    status: std::ffi::c_int,
    _category: *const std::ffi::c_char,
    _message: *const std::ffi::c_char,
) {
    if status == fmi2Warning {
        WARNINGS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }
}

fn counting_logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        *mut std::ffi::c_void,
        *const std::ffi::c_char,
        std::ffi::c_int,
        *const std::ffi::c_char,
        *const std::ffi::c_char,
    );
    // SAFETY: see `count_warnings`.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(count_warnings as Fixed) }
}

/// An initialized instance with the internal road (road_source 3), no stopTime.
fn generated(mode: i32, road_generator: i32) -> fmi2Component {
    initialized_handle::<Fmi2>(
        "noalloc-generated",
        Some(counting_logger()),
        &[
            (vr::KINGPIN_VR_road_source, 3),
            (vr::KINGPIN_VR_mode, mode),
            (vr::KINGPIN_VR_road_generator, road_generator),
        ],
        &[],
        &[],
    )
}

/// Steps of h = 10 ms (ten internal road substeps each) through several block refills of the
/// streaming road, and past the period of the periodic road and of the playback, where the
/// wrap warning is logged: no allocation anywhere.
#[test]
fn block_refills_substeps_and_the_wrap_warning_do_not_allocate() {
    for (mode, generator, seconds) in [(1, 1, 700.0), (1, 2, 60.0), (2, 1, 60.0)] {
        let c = generated(mode, generator);
        let outputs = [vr::KINGPIN_VR_F, vr::KINGPIN_VR_road_1, vr::KINGPIN_VR_road_6];
        let mut y = [0.0; 3];
        let h = 1e-2;
        let steps = (seconds / h) as usize;
        let warnings_before = WARNINGS.load(std::sync::atomic::Ordering::Relaxed);
        let mut warned_steps = 0;
        let before = allocations();
        for n in 0..steps {
            unsafe {
                let status = fmi2DoStep(c, n as f64 * h, h, 1);
                if status == fmi2Warning {
                    warned_steps += 1;
                } else {
                    assert_eq!(status, fmi2OK);
                }
                assert_eq!(fmi2GetReal(c, outputs.as_ptr(), 3, y.as_mut_ptr()), fmi2OK);
            }
        }
        let counted = allocations() - before;
        let warnings = WARNINGS.load(std::sync::atomic::Ordering::Relaxed) - warnings_before;
        assert!(y.iter().all(|v| v.is_finite() && *v != 0.0), "{y:?}");
        assert_eq!(
            counted, 0,
            "mode {mode}, road_generator {generator}: {counted} allocations in {steps} steps"
        );
        // The periodic ones (51.25 s) wrapped once and said so once; the streaming one never.
        let want = if (mode, generator) == (1, 1) { 0 } else { 1 };
        assert_eq!(
            warnings, want,
            "mode {mode}, road_generator {generator}: wrap warnings"
        );
        assert_eq!(
            warned_steps, want,
            "mode {mode}, road_generator {generator}: fmi2Warning returns"
        );
        unsafe { fmi2FreeInstance(c) };
    }
}

fn instance(road_source: i32) -> fmi2Component {
    initialized_handle::<Fmi2>(
        "noalloc",
        None,
        &[(vr::KINGPIN_VR_road_source, road_source)],
        &[],
        &[],
    )
}

#[test]
fn do_step_and_the_rig_loop_do_not_allocate() {
    for road_source in [1, 2] {
        let c = instance(road_source);
        let inputs = [1u32, 2, 3, 4, 5, 6];
        let order = [1i32; 6];
        let outputs = [
            vr::KINGPIN_VR_F,
            vr::KINGPIN_VR_F_total,
            vr::KINGPIN_VR_z_T,
            vr::KINGPIN_VR_road_6,
        ];
        let mut y = [0.0; 4];
        let h = 1e-3;
        let mut t = 0.0;
        let before = allocations();
        for n in 0..2000 {
            let z: [f64; 6] = std::array::from_fn(|k| 0.01 * (7.0 * t + k as f64).sin());
            let dz: [f64; 6] = std::array::from_fn(|k| 0.07 * (7.0 * t + k as f64).cos());
            // The step size varies: a new h must not allocate either.
            let hn = if n % 3 == 0 { h } else { 0.5 * h };
            unsafe {
                assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 6, z.as_ptr()), fmi2OK);
                assert_eq!(
                    fmi2SetRealInputDerivatives(c, inputs.as_ptr(), 6, order.as_ptr(), dz.as_ptr()),
                    fmi2OK
                );
                assert_eq!(fmi2DoStep(c, t, hn, 1), fmi2OK);
                assert_eq!(fmi2GetReal(c, outputs.as_ptr(), 4, y.as_mut_ptr()), fmi2OK);
            }
            t += hn;
        }
        let counted = allocations() - before;
        assert!(y.iter().all(|v| v.is_finite()));
        assert_eq!(
            counted, 0,
            "road_source {road_source}: {counted} allocations in 2000 rig steps"
        );
        unsafe { fmi2FreeInstance(c) };
    }
}

/// The nonlinear path: lift-off and bump stops that are hit, road D at 25 m/s on
/// the internal road and a rig loop with six inputs, h varying, reading F, N_1..N_6, B_1..B_6
/// and contact_1..contact_6 every step: no allocation (contact switches and event substeps
/// included).
#[test]
fn the_nonlinear_do_step_loop_does_not_allocate() {
    let gaps: Vec<(u32, f64)> = (0..6)
        .flat_map(|k| {
            [
                (vr::KINGPIN_VR_gap_c_1 + k, 0.02),
                (vr::KINGPIN_VR_gap_r_1 + k, 0.02),
            ]
        })
        .chain([(vr::KINGPIN_VR_v, 25.0), (vr::KINGPIN_VR_F_fr_1, 400.0)])
        .collect();
    for road_source in [3, 1] {
        let c = initialized_handle::<Fmi2>(
            "noalloc-nonlinear",
            None,
            &[
                (vr::KINGPIN_VR_road_source, road_source),
                (vr::KINGPIN_VR_road_class, 4),
            ],
            &gaps,
            &[(vr::KINGPIN_VR_tire_liftoff, true)],
        );
        let inputs = [1u32, 2, 3, 4, 5, 6];
        let reals: [u32; 13] = std::array::from_fn(|i| match i {
            0 => vr::KINGPIN_VR_F,
            1..=6 => vr::KINGPIN_VR_N_1 + i as u32 - 1,
            _ => vr::KINGPIN_VR_B_1 + i as u32 - 7,
        });
        let contact: [u32; 6] = std::array::from_fn(|i| vr::KINGPIN_VR_contact_1 + i as u32);
        let mut y = [0.0; 13];
        let mut flags = [0 as fmi2Boolean; 6];
        let (mut off, mut bump) = (0usize, 0usize);
        let mut t = 0.0;
        let before = allocations();
        for n in 0..4000 {
            let hn = if n % 3 == 0 { 1e-3 } else { 0.5e-3 };
            unsafe {
                if road_source == 1 {
                    // A 5 cm, 11 Hz road: wheel hop, lift-off and the stops.
                    let z: [f64; 6] = std::array::from_fn(|k| 0.05 * (69.0 * t + k as f64).sin());
                    assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 6, z.as_ptr()), fmi2OK);
                }
                assert_eq!(fmi2DoStep(c, t, hn, 1), fmi2OK);
                assert_eq!(fmi2GetReal(c, reals.as_ptr(), 13, y.as_mut_ptr()), fmi2OK);
                assert_eq!(fmi2GetBoolean(c, contact.as_ptr(), 6, flags.as_mut_ptr()), fmi2OK);
            }
            off += flags.iter().filter(|&&f| f == 0).count();
            bump += y[7..].iter().filter(|&&b| b != 0.0).count();
            t += hn;
        }
        let counted = allocations() - before;
        assert!(y.iter().all(|v| v.is_finite()));
        assert!(
            off > 0 && bump > 0,
            "road_source {road_source}: lift-off {off}, bump-stop {bump} samples"
        );
        assert_eq!(
            counted, 0,
            "road_source {road_source}: {counted} allocations in 4000 nonlinear steps"
        );
        unsafe { fmi2FreeInstance(c) };
    }
}

/// The FMI 3 rig step (fmi3SetFloat64(6) + fmi3DoStep + fmi3GetFloat64(4)), every road source
/// and mode, varying h: no allocation either.
#[test]
fn the_fmi3_rig_loop_does_not_allocate() {
    use kingpin::fmi::fmi3::exports::*;
    for (road_source, mode) in [(1, 1), (2, 1), (3, 1), (3, 2)] {
        let c = initialized_handle::<Fmi3>(
            "noalloc3",
            None,
            &[
                (vr::KINGPIN_VR_road_source, road_source),
                (vr::KINGPIN_VR_mode, mode),
            ],
            &[],
            &[],
        );
        let inputs = [1u32, 2, 3, 4, 5, 6];
        let outputs = [vr::KINGPIN_VR_F, vr::KINGPIN_VR_F_total, vr::KINGPIN_VR_z_T, 0];
        let mut y = [0.0; 4];
        let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        let mut t = 0.0;
        let before = allocations();
        for n in 0..2000 {
            let z: [f64; 6] = std::array::from_fn(|k| 0.01 * (7.0 * t + k as f64).sin());
            let hn = if n % 3 == 0 { 1e-3 } else { 0.5e-3 };
            unsafe {
                assert_eq!(fmi3SetFloat64(c, inputs.as_ptr(), 6, z.as_ptr(), 6), fmi3OK);
                assert_eq!(
                    fmi3DoStep(c, t, hn, 1, &mut ev, &mut term, &mut early, &mut last),
                    fmi3OK
                );
                assert_eq!(fmi3GetFloat64(c, outputs.as_ptr(), 4, y.as_mut_ptr(), 4), fmi3OK);
            }
            t += hn;
        }
        let counted = allocations() - before;
        assert!(y.iter().all(|v| v.is_finite()));
        assert_eq!(y[3], t, "time (value reference 0)");
        assert_eq!(
            counted, 0,
            "road_source {road_source}, mode {mode}: {counted} allocations in 2000 FMI 3 rig steps"
        );
        unsafe { fmi3FreeInstance(c) };
    }
}

#[test]
fn the_counter_sees_allocations() {
    // Guards against a counter that cannot fail.
    let before = allocations();
    let v: Vec<u8> = Vec::with_capacity(std::hint::black_box(64));
    drop(std::hint::black_box(v));
    assert!(allocations() > before);
}
