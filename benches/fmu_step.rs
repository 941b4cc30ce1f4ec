//! ns per fmi2DoStep at h = 1 ms, through the C ABI (the exported `extern "C"` functions called
//! through function pointers, as an importer does), road_source 1, six inputs with first-order
//! hold. `benches/fmu_step.sh` runs scipy.signal.lsim on the same system and input beside it.
//!
//! usage: fmu_step REPEATS OUT_DIR   (writes system.json, u.bin, F.bin there; prints JSON)
#![allow(non_snake_case)]
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::{variables, vr};
use kingpin::model::F_INDEX;
#[path = "../tests/fmu_harness/mod.rs"]
mod fmu_harness;
use fmu_harness::{initialized_handle, Fmi2};
use std::hint::black_box;
use std::time::Instant;
#[path = "bench_support/mod.rs"]
mod bench_support;
use bench_support::median;

const H: f64 = 1e-3;
const N: usize = 100_000;

fn input(k: usize, t: f64) -> f64 {
    use std::f64::consts::PI;
    0.01 * (1.0 + 0.1 * k as f64) * (2.0 * PI * 1.3 * t).sin() + 0.003 * (2.0 * PI * 9.7 * t).sin()
}

type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
type SetDer = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32, *const f64) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;

fn main() {
    let mut args = std::env::args().skip(1);
    let repeats: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(7);
    let out_dir = std::path::PathBuf::from(args.next().unwrap_or_else(|| "target/bench".into()));
    std::fs::create_dir_all(&out_dir).expect("output directory");
    // Through pointers the compiler cannot see into: a real C-ABI call per function.
    let do_step: DoStep = black_box(fmi2DoStep);
    let set_real: SetReal = black_box(fmi2SetReal);
    let set_der: SetDer = black_box(fmi2SetRealInputDerivatives);
    let get_real: GetReal = black_box(fmi2GetReal);

    let u: Vec<[f64; 6]> = (0..=N)
        .map(|n| std::array::from_fn(|k| input(k, n as f64 * H)))
        .collect();
    let slopes: Vec<[f64; 6]> = (0..N)
        .map(|n| std::array::from_fn(|k| (u[n + 1][k] - u[n][k]) / H))
        .collect();
    let inputs = [vr::KINGPIN_VR_zeta_1, 2, 3, 4, 5, 6];
    let order = [1i32; 6];
    let f_vr = [vr::KINGPIN_VR_F];
    let mut F = vec![0.0; N];

    let (mut full, mut step_only) = (Vec::new(), Vec::new());
    for rep in 0..repeats {
        let c = new_instance();
        let t0 = Instant::now();
        unsafe {
            for n in 0..N {
                set_real(c, inputs.as_ptr(), 6, u[n].as_ptr());
                set_der(c, inputs.as_ptr(), 6, order.as_ptr(), slopes[n].as_ptr());
                if do_step(c, n as f64 * H, H, 1) != fmi2OK {
                    panic!("fmi2DoStep failed at step {n}");
                }
                get_real(c, f_vr.as_ptr(), 1, F.as_mut_ptr().add(n));
            }
        }
        full.push(t0.elapsed().as_secs_f64() / N as f64);
        unsafe { fmi2FreeInstance(c) };
        if rep == 0 {
            write_f64(&out_dir.join("F.bin"), &F);
        }
        let c = new_instance();
        let t0 = Instant::now();
        unsafe {
            for n in 0..N {
                if do_step(c, n as f64 * H, H, 1) != fmi2OK {
                    panic!("fmi2DoStep failed at step {n}");
                }
            }
        }
        step_only.push(t0.elapsed().as_secs_f64() / N as f64);
        unsafe { fmi2FreeInstance(c) };
    }
    // The FMI 3 rig step (no input derivatives in FMI 3: SetFloat64(6) + DoStep + GetFloat64(F))
    // and fmi3DoStep alone, same inputs.
    let (mut full3, mut step3) = (Vec::new(), Vec::new());
    {
        use kingpin::fmi::fmi3::exports::*;
        type DoStep3 = unsafe extern "C" fn(
            fmi3Instance,
            f64,
            f64,
            fmi3Boolean,
            *mut fmi3Boolean,
            *mut fmi3Boolean,
            *mut fmi3Boolean,
            *mut f64,
        ) -> fmi3Status;
        type SetF64 = unsafe extern "C" fn(fmi3Instance, *const u32, usize, *const f64, usize) -> fmi3Status;
        type GetF64 = unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut f64, usize) -> fmi3Status;
        let do_step3: DoStep3 = black_box(fmi3DoStep);
        let set3: SetF64 = black_box(fmi3SetFloat64);
        let get3: GetF64 = black_box(fmi3GetFloat64);
        let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        let mut y = 0.0;
        for _ in 0..repeats {
            for rig in [true, false] {
                let c = initialized_handle::<fmu_harness::Fmi3>("bench3", None, &[], &[], &[]);
                let t0 = Instant::now();
                unsafe {
                    for (n, un) in u.iter().take(N).enumerate() {
                        if rig {
                            set3(c, inputs.as_ptr(), 6, un.as_ptr(), 6);
                        }
                        if do_step3(c, n as f64 * H, H, 1, &mut ev, &mut term, &mut early, &mut last)
                            != fmi3OK
                        {
                            panic!("fmi3DoStep failed at step {n}");
                        }
                        if rig {
                            get3(c, f_vr.as_ptr(), 1, &mut y, 1);
                        }
                    }
                }
                let dt = t0.elapsed().as_secs_f64() / N as f64;
                if rig {
                    full3.push(dt)
                } else {
                    step3.push(dt)
                }
                black_box(y);
                unsafe { fmi3FreeInstance(c) };
            }
        }
    }
    // Each call of the rig step on its own (diagnostics), on an instance past its first step.
    let c = new_instance();
    unsafe { assert_eq!(do_step(c, 0.0, H, 1), fmi2OK) };
    let time_call = |f: &dyn Fn(usize)| {
        let t0 = Instant::now();
        for n in 0..N {
            f(n);
        }
        t0.elapsed().as_secs_f64() / N as f64 * 1e9
    };
    let mut y = [0.0];
    let yp = y.as_mut_ptr() as usize;
    let set_ns = time_call(&|n| unsafe {
        set_real(c, inputs.as_ptr(), 6, u[n].as_ptr());
    });
    let der_ns = time_call(&|n| unsafe {
        set_der(c, inputs.as_ptr(), 6, order.as_ptr(), slopes[n].as_ptr());
    });
    let get_ns = time_call(&|_| unsafe {
        get_real(c, f_vr.as_ptr(), 1, yp as *mut f64);
    });
    black_box(&mut y);
    unsafe { fmi2FreeInstance(c) };
    eprintln!(
        "SetReal(6) {set_ns:.1} ns, SetRealInputDerivatives(6) {der_ns:.1} ns, GetReal(F) {get_ns:.1} ns"
    );
    write_f64(
        &out_dir.join("u.bin"),
        &u.iter().flatten().copied().collect::<Vec<_>>(),
    );
    write_system(&out_dir.join("system.json"));
    println!(
        "{{\"do_step_ns\": {:.1}, \"rig_step_ns\": {:.1}, \"fmi3_do_step_ns\": {:.1}, \"fmi3_rig_step_ns\": {:.1}, \"repeats\": {repeats}, \"steps\": {N}, \"h\": {H}}}",
        median(step_only) * 1e9,
        median(full) * 1e9,
        median(step3) * 1e9,
        median(full3) * 1e9
    );
}

fn new_instance() -> fmi2Component {
    initialized_handle::<Fmi2>("bench", None, &[], &[], &[])
}

fn write_f64(path: &std::path::Path, x: &[f64]) {
    let bytes: Vec<u8> = x.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(path, bytes).expect("write");
}

/// A, B and the F row (c, d) of the state-space model the FMU integrates, for the baseline.
fn write_system(path: &std::path::Path) {
    let m = variables::default_model();
    let so = m.ss.output(&m.outputs[F_INDEX].row);
    let mat = |rows: usize, cols: usize, f: &dyn Fn(usize, usize) -> f64| -> String {
        let r: Vec<String> = (0..rows)
            .map(|i| {
                format!(
                    "[{}]",
                    (0..cols)
                        .map(|j| format!("{:e}", f(i, j)))
                        .collect::<Vec<_>>()
                        .join(",")
                )
            })
            .collect();
        format!("[{}]", r.join(","))
    };
    let nx = m.ss.A.nrows();
    let json = format!(
        "{{\"A\": {}, \"B\": {}, \"C\": {}, \"D\": {}, \"D_v\": {}, \"h\": {H}, \"n\": {N}}}",
        mat(nx, nx, &|i, j| m.ss.A[(i, j)]),
        mat(nx, 6, &|i, j| m.ss.B[(i, j)]),
        mat(1, nx, &|_, j| so.c[j]),
        mat(1, 6, &|_, j| so.d[j]),
        mat(1, 6, &|_, j| so.d_v[j]),
    );
    std::fs::write(path, json).expect("write");
}
