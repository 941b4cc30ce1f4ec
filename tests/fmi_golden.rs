//! FMI 2 outputs do not change across the slave-layer redesign: a recorded set of
//! scenarios, driven through the exported C functions, replayed and compared bit for bit.
//!
//! Every road source, both modes, both generated roads, a periodic road with stopTime (df
//! refined), FMU-state round trips (get/set, serialize/deserialize into a new instance) and the
//! calculated parameters. For each scenario `tests/data/fmi2_golden.txt` holds an FNV-1a hash
//! over the bits of every recorded value (F, F_total, z_T, der(z_T), road_1, road_6, u_11 and
//! the returned status, every step) and F of every 50th step as bits, so that a difference
//! can be located. The comparison is bit-exact: the redesign does not change the arithmetic.
//!
//! Re-record (only when a change of the numbers is intended and explained in the commit):
//! `KINGPIN_GOLDEN_WRITE=1 cargo test --profile ci-test --test fmi_golden`.
#[path = "fmu_harness/mod.rs"]
mod fmu_harness;

use fmu_harness::vr;
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::model_description;
use std::ffi::CString;
use std::fmt::Write as _;

const FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/fmi2_golden.txt");

const RECORDED: [&str; 7] = ["F", "F_total", "z_T", "der(z_T)", "road_1", "road_6", "u_11"];

/// FNV-1a over the bits of the recorded values, and a sample of F.
#[derive(Default)]
struct Record {
    hash: u64,
    count: usize,
    samples: Vec<u64>,
}

impl Record {
    fn new() -> Record {
        Record {
            hash: 0xcbf2_9ce4_8422_2325,
            ..Default::default()
        }
    }
    fn push(&mut self, x: u64) {
        for b in x.to_le_bytes() {
            self.hash ^= b as u64;
            self.hash = self.hash.wrapping_mul(0x100_0000_01b3);
        }
        self.count += 1;
    }
}

/// The instance and the callbacks it points to (kept alive as long as it).
struct Fmu(fmi2Component, #[allow(dead_code)] Box<fmi2CallbackFunctions>);

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) }
    }
}

fn instantiate() -> Fmu {
    let name = CString::new("golden").unwrap();
    let guid = CString::new(model_description::guid()).unwrap();
    let cb = Box::new(fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    });
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &*cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    Fmu(c, cb)
}

#[derive(Clone)]
struct Setup {
    integers: Vec<(&'static str, i32)>,
    reals: Vec<(&'static str, f64)>,
    stop: Option<f64>,
}

fn initialized(s: &Setup) -> Fmu {
    let f = instantiate();
    unsafe {
        let (def, stop) = match s.stop {
            Some(t) => (1, t),
            None => (0, 0.0),
        };
        assert_eq!(fmi2SetupExperiment(f.0, 0, 0.0, 0.0, def, stop), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(f.0), fmi2OK);
        for (n, x) in &s.integers {
            assert_eq!(fmi2SetInteger(f.0, &vr(n), 1, x), fmi2OK, "{n}");
        }
        for (n, x) in &s.reals {
            assert_eq!(fmi2SetReal(f.0, &vr(n), 1, x), fmi2OK, "{n}");
        }
        assert_eq!(fmi2ExitInitializationMode(f.0), fmi2OK);
    }
    f
}

/// How the inputs are driven.
#[derive(Clone, Copy, PartialEq)]
enum Drive {
    /// No inputs (road_source 3).
    None,
    /// Six sines with first-order-hold slopes.
    SixFoh,
    /// Six sines held constant.
    SixZoh,
    /// zeta_1 only, with slopes (road_source 2).
    FrontFoh,
}

/// The step size of step n: varying, so that the step-matrix cache is exercised.
fn h_of(n: usize) -> f64 {
    [1e-3, 2.5e-3, 0.7e-3, 1e-3, 1e-2][n % 5]
}

fn road(k: usize, t: f64) -> (f64, f64) {
    let f = 0.7 + 1.3 * k as f64;
    let w = 2.0 * std::f64::consts::PI * f;
    let a = 0.01 / (1.0 + k as f64);
    (a * (w * t + k as f64).sin(), a * w * (w * t + k as f64).cos())
}

/// Runs `steps` steps from the instance's current time `t`, recording each one.
fn run(f: &Fmu, drive: Drive, t: &mut f64, n0: usize, steps: usize, rec: &mut Record) {
    let vrs: Vec<u32> = RECORDED.iter().map(|n| vr(n)).collect();
    let mut out = vec![0.0; vrs.len()];
    for n in n0..n0 + steps {
        let h = h_of(n);
        unsafe {
            let axles = match drive {
                Drive::None => 0,
                Drive::FrontFoh => 1,
                _ => 6,
            };
            for k in 0..axles {
                let (z, zd) = road(k, *t);
                let v = vr(&format!("zeta_{}", k + 1));
                assert_eq!(fmi2SetReal(f.0, &v, 1, &z), fmi2OK);
                if drive != Drive::SixZoh {
                    assert_eq!(fmi2SetRealInputDerivatives(f.0, &v, 1, &1, &zd), fmi2OK);
                }
            }
            let status = fmi2DoStep(f.0, *t, h, 1);
            assert!(status == fmi2OK || status == fmi2Warning, "step {n}: {status}");
            rec.push(status as u64);
            *t += h;
            assert_eq!(
                fmi2GetReal(f.0, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                fmi2OK
            );
        }
        for x in &out {
            rec.push(x.to_bits());
        }
        if n % 50 == 0 {
            rec.samples.push(out[0].to_bits());
        }
    }
}

fn scenario(s: &Setup, drive: Drive, steps: usize) -> Record {
    let f = initialized(s);
    let mut rec = Record::new();
    let mut t = 0.0;
    run(&f, drive, &mut t, 0, steps, &mut rec);
    rec
}

/// Run, take the state (get and serialized), run on, go back, run the same again, and run the
/// same in a new instance from the deserialized state: all three records are in the hash.
fn round_trip(s: &Setup, drive: Drive) -> Record {
    let f = initialized(s);
    let mut rec = Record::new();
    let mut t = 0.0;
    run(&f, drive, &mut t, 0, 120, &mut rec);
    let t_saved = t;
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut bytes;
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.0, &mut state), fmi2OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(f.0, state, &mut size), fmi2OK);
        bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2SerializeFMUstate(f.0, state, bytes.as_mut_ptr(), size),
            fmi2OK
        );
    }
    run(&f, drive, &mut t, 120, 80, &mut rec);
    let first = rec.hash;
    t = t_saved;
    unsafe { assert_eq!(fmi2SetFMUstate(f.0, state), fmi2OK) };
    let mut again = Record::new();
    run(&f, drive, &mut t, 120, 80, &mut again);
    rec.push(again.hash);
    let g = instantiate();
    unsafe {
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(g.0, bytes.as_mut_ptr(), bytes.len(), &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(g.0, s2), fmi2OK);
    }
    t = t_saved;
    let mut other = Record::new();
    run(&g, drive, &mut t, 120, 80, &mut other);
    rec.push(other.hash);
    // Sanity (not only recorded): a restored run repeats the original one.
    let mut check = Record::new();
    t = t_saved;
    unsafe { assert_eq!(fmi2SetFMUstate(f.0, state), fmi2OK) };
    run(&f, drive, &mut t, 120, 80, &mut check);
    assert_eq!(check.hash, again.hash);
    assert_eq!(other.hash, again.hash);
    let _ = first;
    rec
}

fn calculated(s: &Setup) -> Record {
    let f = initialized(s);
    let mut rec = Record::new();
    let mut names: Vec<String> = (1..=9).map(|i| format!("f_{i}")).collect();
    names.extend(["F_stat", "sigma_F", "F_max", "F_min", "DEL_dirlik"].map(String::from));
    for n in &names {
        let mut x = 0.0;
        unsafe { assert_eq!(fmi2GetReal(f.0, &vr(n), 1, &mut x), fmi2OK) };
        rec.push(x.to_bits());
        rec.samples.push(x.to_bits());
    }
    rec
}

fn setup(integers: &[(&'static str, i32)]) -> Setup {
    Setup {
        integers: integers.to_vec(),
        reals: vec![],
        stop: None,
    }
}

fn scenarios() -> Vec<(&'static str, Record)> {
    let rs1 = setup(&[("road_source", 1)]);
    let rs2 = Setup {
        reals: vec![("v", 20.0)],
        ..setup(&[("road_source", 2)])
    };
    let g1 = setup(&[
        ("road_source", 3),
        ("mode", 1),
        ("road_generator", 1),
        ("seed", 7),
    ]);
    let g2 = setup(&[("road_source", 3), ("mode", 1), ("road_generator", 2)]);
    let m2 = setup(&[("road_source", 3), ("mode", 2), ("road_class", 4)]);
    let m2_stop = Setup {
        stop: Some(80.0),
        ..m2.clone()
    };
    let g2_stop = Setup {
        stop: Some(60.0),
        ..g2.clone()
    };
    let class_b = Setup {
        reals: vec![("v", 15.0), ("k_SN", 3.0)],
        ..setup(&[("road_class", 2)])
    };
    vec![
        ("rs1_foh", scenario(&rs1, Drive::SixFoh, 400)),
        ("rs1_zoh", scenario(&rs1, Drive::SixZoh, 400)),
        ("rs2_foh", scenario(&rs2, Drive::FrontFoh, 400)),
        ("rs3_mode1_gen1", scenario(&g1, Drive::None, 400)),
        ("rs3_mode1_gen2", scenario(&g2, Drive::None, 400)),
        ("rs3_mode1_gen2_stop", scenario(&g2_stop, Drive::None, 200)),
        ("rs3_mode2", scenario(&m2, Drive::None, 400)),
        ("rs3_mode2_stop", scenario(&m2_stop, Drive::None, 200)),
        ("state_rs1", round_trip(&rs1, Drive::SixFoh)),
        ("state_rs2", round_trip(&rs2, Drive::FrontFoh)),
        ("state_rs3_gen1", round_trip(&g1, Drive::None)),
        ("state_rs3_gen2", round_trip(&g2, Drive::None)),
        ("state_rs3_mode2", round_trip(&m2, Drive::None)),
        ("calculated_default", calculated(&rs1)),
        ("calculated_class_b", calculated(&class_b)),
    ]
}

fn render(all: &[(&str, Record)]) -> String {
    let mut s = String::from(
        "# tests/fmi_golden.rs: scenario values hash F-samples(bits, hex)... ; written by KINGPIN_GOLDEN_WRITE=1\n",
    );
    for (name, r) in all {
        write!(s, "{name} {} {:016x}", r.count, r.hash).unwrap();
        for x in &r.samples {
            write!(s, " {x:016x}").unwrap();
        }
        s.push('\n');
    }
    s
}

#[test]
fn fmi2_outputs_equal_the_recording_bit_for_bit() {
    let all = scenarios();
    let now = render(&all);
    if std::env::var_os("KINGPIN_GOLDEN_WRITE").is_some() {
        std::fs::write(FILE, &now).unwrap();
        return;
    }
    let want = std::fs::read_to_string(FILE).expect("tests/data/fmi2_golden.txt (record it first)");
    let mut bad = Vec::new();
    for (line_now, line_want) in now.lines().zip(want.lines()).skip(1) {
        if line_now != line_want {
            let a: Vec<&str> = line_now.split(' ').collect();
            let b: Vec<&str> = line_want.split(' ').collect();
            let mut first = String::new();
            for (i, (x, y)) in a.iter().zip(&b).enumerate().skip(3) {
                if x != y {
                    let fx = f64::from_bits(u64::from_str_radix(x, 16).unwrap());
                    let fy = f64::from_bits(u64::from_str_radix(y, 16).unwrap());
                    first = format!("sample {}: {fx:e} vs recorded {fy:e}", i - 3);
                    break;
                }
            }
            bad.push(format!("{}: hash {} vs recorded {}; {first}", a[0], a[2], b[2]));
        }
    }
    assert_eq!(now.lines().count(), want.lines().count(), "scenario count");
    assert!(bad.is_empty(), "outputs changed:\n{}", bad.join("\n"));
}
