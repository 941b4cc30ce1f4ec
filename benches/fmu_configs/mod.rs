//! The FMU configurations of the per-step benches (benches/step_latency.rs and
//! benches/fmu_step_replay.rs): road C at 20 m/s, seed 7, h = 1 ms, every road source, mode,
//! road generator and linear/nonlinear; road sources 1 and 2 get a two-tone road, a function of
//! t, by fmi2SetReal before each step; and the thread CPU clock they time with. Included with
//! `#[path]` beside tests/fmu_harness.
use crate::fmu_harness::{initialized_handle, Fmi2};
use kingpin::fmi::fmi2::exports::fmi2Component;
use kingpin::fmi::vr;

pub const H: f64 = 1e-3;
pub const V: f64 = 20.0;

/// (name, road_source, mode, road_generator, tire_liftoff)
pub const CONFIGS: [(&str, i32, i32, i32, bool); 9] = [
    ("rs1_linear", 1, 1, 1, false),
    ("rs1_nonlinear", 1, 1, 1, true),
    ("rs2_linear", 2, 1, 1, false),
    ("rs2_nonlinear", 2, 1, 1, true),
    ("rs3_mode1_streaming_linear", 3, 1, 1, false),
    ("rs3_mode1_streaming_nonlinear", 3, 1, 1, true),
    ("rs3_mode1_periodic_linear", 3, 1, 2, false),
    ("rs3_mode1_periodic_nonlinear", 3, 1, 2, true),
    ("rs3_mode2_playback", 3, 2, 1, false),
];

/// An initialized instance of a configuration (the fields of a [`CONFIGS`] row).
pub fn instance(name: &str, source: i32, mode: i32, generator: i32, liftoff: bool) -> fmi2Component {
    initialized_handle::<Fmi2>(
        name,
        None,
        &[
            (vr::KINGPIN_VR_road_source, source),
            (vr::KINGPIN_VR_mode, mode),
            (vr::KINGPIN_VR_road_generator, generator),
            (vr::KINGPIN_VR_seed, 7),
        ],
        &[(vr::KINGPIN_VR_v, V)],
        &[(vr::KINGPIN_VR_tire_liftoff, liftoff)],
    )
}

/// The road inputs zeta_1.. that road source `source` reads (6, 1 or none).
pub fn road_inputs(source: i32) -> usize {
    match source {
        1 => 6,
        2 => 1,
        _ => 0,
    }
}

/// The two-tone road at t into `z` (input k of z.len()).
pub fn two_tone(t: f64, z: &mut [f64]) {
    for (k, zk) in z.iter_mut().enumerate() {
        *zk = 0.01 * (7.0 * t + k as f64).sin() + 0.004 * (61.0 * t).sin();
    }
}

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}

/// Linux's CLOCK_THREAD_CPUTIME_ID.
const THREAD_CPUTIME: i32 = 3;

/// The thread's CPU time [ns].
pub fn thread_cpu_ns() -> u64 {
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid pointer to a timespec of the platform's layout (x86-64/aarch64 Linux).
    let r = unsafe { clock_gettime(THREAD_CPUTIME, &mut ts) };
    assert_eq!(r, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID)");
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}
