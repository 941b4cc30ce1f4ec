//! `do_step` and the other per-step calls never allocate: a counting global allocator,
//! armed only on this test's thread, sees zero allocations over thousands of steps in every
//! road source, including step-size changes that recompute the discretization (cache misses
//! and evictions), the delay line wrapping around and decimating, outputs and FMU-state
//! get/set into preallocated buffers.
use kingpin::model::{Model, Params, NZETA};
use kingpin::sim::{RoadSignal, RoadSource, Simulator, StepKernel};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ARMED: Cell<bool> = const { Cell::new(false) };
    /// Per thread: the two tests run in parallel, each counts its own thread's allocations.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    if ARMED.try_with(|a| a.get()).unwrap_or(false) {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread.
fn count(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(|n| n.get());
    ARMED.with(|a| a.set(true));
    f();
    ARMED.with(|a| a.set(false));
    ALLOCATIONS.with(|n| n.get()) - before
}

struct Sine;
impl RoadSignal for Sine {
    fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
        let a = 13.0 * t - axle as f64;
        (0.01 * a.sin(), 0.13 * a.cos())
    }
}

/// Inputs, slopes, a step, every output, the applied road: what an importer does per step.
fn importer_step(sim: &mut Simulator, h: f64, sink: &mut f64) {
    let t = sim.time();
    let z: [f64; NZETA] = std::array::from_fn(|k| 0.01 * (7.0 * t - k as f64).sin());
    let zd: [f64; NZETA] = std::array::from_fn(|k| 0.07 * (7.0 * t - k as f64).cos());
    sim.set_inputs(&z).unwrap();
    sim.set_input_derivatives(&zd).unwrap();
    sim.do_step(h).unwrap();
    for o in 0..sim.output_count() {
        *sink += sim.output(o) + sim.try_output(o).unwrap();
    }
    *sink += sim.applied_road()[2] + sim.state()[3];
}

#[test]
fn per_step_calls_never_allocate() {
    // The allocator must see this test's allocations at all.
    assert_eq!(count(|| drop(std::hint::black_box(vec![1u8; 16]))), 1);

    let model = Model::new(&Params {
        v: 25.0,
        ..Params::default()
    })
    .unwrap();
    let theta_max = model.params.delays().iter().fold(0.0_f64, |a, &b| a.max(b));
    let sources = [
        RoadSource::SixInputs,
        RoadSource::FrontAxleDelayed,
        RoadSource::Generated,
    ];
    let cases = sources
        .iter()
        .flat_map(|&s| [(s, StepKernel::Auto), (s, StepKernel::Dense)]);
    for (source, kernel) in cases {
        let mut sim = Simulator::builder(&model, source)
            .road_signal(Box::new(Sine))
            .kernel(kernel)
            .build()
            .unwrap();
        assert_eq!(sim.is_modal(), kernel == StepKernel::Auto);
        let mut state = vec![0.0; sim.state_len()];
        let mut sink = 0.0;
        let n = count(|| {
            for i in 0..3000 {
                importer_step(&mut sim, 1e-3, &mut sink);
                // Seven step sizes in turn: the 4-slot cache misses and evicts.
                importer_step(&mut sim, 1e-3 + (i % 7) as f64 * 1e-4, &mut sink);
            }
            // Steps finer than the delay line's resolution: decimation, and the ring wraps.
            for _ in 0..20000 {
                importer_step(&mut sim, theta_max / 8184.0 / 2.5, &mut sink);
            }
            sim.write_state(&mut state).unwrap();
            sim.write_state(&mut state).unwrap();
            importer_step(&mut sim, 2e-3, &mut sink);
            sim.read_state(&state).unwrap();
            importer_step(&mut sim, 2e-3, &mut sink);
        });
        assert!(
            sim.discretizations_computed() > 100,
            "{source:?}: the cache must have missed"
        );
        assert_eq!(n, 0, "{source:?}, {kernel:?}: {n} allocations in per-step calls");
        assert!(sink.is_finite());
    }
}

/// The nonlinear step: every option on, a road that hits the bump stops and lifts
/// the wheels (event substeps), step-size changes (misses in both step-matrix caches), the
/// outputs and contact forces, state get/set: still no allocation, in every source and kernel.
#[test]
fn nonlinear_per_step_calls_never_allocate() {
    use kingpin::model::nonlinear::Nonlinear;
    let model = Model::new(&Params {
        v: 25.0,
        ..Params::default()
    })
    .unwrap();
    let mut nl = Nonlinear {
        tire_liftoff: true,
        v_fr: 0.002,
        ..Nonlinear::default()
    };
    for i in 0..NZETA {
        nl.gap_c[i] = 0.002;
        nl.gap_r[i] = 0.003;
        nl.c_reb[i] = Some(2.0 * model.params.c_susp()[i]);
        nl.F_fr[i] = 800.0;
    }
    /// A rough road: 3 cm at 13 rad/s and 1 cm at 70 rad/s (lifts the wheels off).
    struct Rough;
    impl RoadSignal for Rough {
        fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
            let (a, b) = (13.0 * t - axle as f64, 70.0 * t - 2.0 * axle as f64);
            (0.03 * a.sin() + 0.01 * b.sin(), 0.39 * a.cos() + 0.7 * b.cos())
        }
        fn top_frequency(&self) -> Option<f64> {
            Some(20.0)
        }
    }
    let sources = [
        RoadSource::SixInputs,
        RoadSource::FrontAxleDelayed,
        RoadSource::Generated,
    ];
    for (source, kernel) in sources
        .iter()
        .flat_map(|&s| [(s, StepKernel::Auto), (s, StepKernel::Dense)])
    {
        let mut sim = Simulator::builder(&model, source)
            .road_signal(Box::new(Rough))
            .nonlinear(&nl)
            .kernel(kernel)
            .build()
            .unwrap();
        assert!(sim.is_nonlinear());
        let mut state = vec![0.0; sim.state_len()];
        let mut sink = 0.0;
        let rough_step = |sim: &mut Simulator, h: f64, sink: &mut f64| {
            let t = sim.time();
            let z: [f64; NZETA] = std::array::from_fn(|k| Rough.sample(k, t).0);
            let zd: [f64; NZETA] = std::array::from_fn(|k| Rough.sample(k, t).1);
            sim.set_inputs(&z).unwrap();
            sim.set_input_derivatives(&zd).unwrap();
            sim.do_step(h).unwrap();
            for o in 0..sim.output_count() {
                *sink += sim.output(o);
            }
            let c = sim.contact_forces();
            *sink += c.N[3] + c.B[0] + c.contact[4] as u8 as f64;
        };
        let n = count(|| {
            for i in 0..3000 {
                rough_step(&mut sim, 1e-3, &mut sink);
                rough_step(&mut sim, 1e-3 + (i % 7) as f64 * 1e-4, &mut sink);
            }
            sim.write_state(&mut state).unwrap();
            rough_step(&mut sim, 2e-3, &mut sink);
            sim.read_state(&state).unwrap();
            rough_step(&mut sim, 2e-3, &mut sink);
        });
        let stats = sim.nonlinear_stats();
        assert!(
            stats.event_steps > 100,
            "{source:?}: the road must switch contacts: {stats:?}"
        );
        assert_eq!(
            n, 0,
            "{source:?}, {kernel:?}: {n} allocations in nonlinear per-step calls"
        );
        assert!(sink.is_finite());
    }
}
