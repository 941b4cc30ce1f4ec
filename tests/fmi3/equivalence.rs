//! The same scenario through FMI 2 (inputs without derivatives, i.e. held like FMI 3's) and
//! FMI 3 gives the same outputs, in every road source and mode (to 1e-12 relative);
//! and the error of FMI 3's hold against FMI 2's first-order hold at h = 1 ms, measured.
use crate::close_support::assert_close_abs;
use crate::fmu_harness::{Fmu2, Fmu3, OK, WARNING};

const OUTPUTS: [&str; 6] = ["F", "F_total", "z_T", "der(z_T)", "road_1", "road_6"];

fn road(k: usize, t: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * (0.7 + 1.3 * k as f64);
    0.01 / (1.0 + k as f64) * (w * t + k as f64).sin()
}

/// Max over steps and outputs of |y3 − y2| / max|y2| (per output).
fn compare(
    integers: &[(&str, i32)],
    reals: &[(&str, f64)],
    stop: Option<f64>,
    axles: usize,
    steps: usize,
) -> f64 {
    let a = Fmu2::initialized("fmi2", integers, reals, stop);
    let b = Fmu3::initialized("fmi3", integers, reals, stop);
    let mut t = 0.0;
    let mut worst = 0.0f64;
    let mut diff = [0.0f64; OUTPUTS.len()];
    let mut scale = [0.0f64; OUTPUTS.len()];
    for n in 0..steps {
        let h = [1e-3, 2.5e-3, 0.7e-3, 1e-2][n % 4];
        for k in 0..axles {
            let name = format!("zeta_{}", k + 1);
            assert_eq!(a.set(&name, road(k, t)), OK);
            assert_eq!(b.set(&name, road(k, t)), OK);
        }
        let (sa, sb) = (a.do_step(t, h), b.do_step(t, h));
        assert_eq!(sa, sb, "step {n}: status FMI 2 {sa}, FMI 3 {sb}");
        assert!(sb == OK || sb == WARNING);
        t += h;
        for (j, o) in OUTPUTS.iter().enumerate() {
            let (y2, y3) = (a.get(o), b.get(o));
            diff[j] = diff[j].max((y3 - y2).abs());
            scale[j] = scale[j].max(y2.abs());
        }
    }
    for j in 0..OUTPUTS.len() {
        if scale[j] > 0.0 {
            worst = worst.max(diff[j] / scale[j]);
        }
    }
    worst
}

#[test]
fn fmi2_without_derivatives_and_fmi3_give_the_same_outputs_in_every_road_source_and_mode() {
    type Case<'a> = (
        &'a str,
        Vec<(&'a str, i32)>,
        Vec<(&'a str, f64)>,
        Option<f64>,
        usize,
    );
    let cases: Vec<Case> = vec![
        ("road_source 1", vec![("road_source", 1)], vec![], None, 6),
        (
            "road_source 2",
            vec![("road_source", 2)],
            vec![("v", 20.0)],
            None,
            1,
        ),
        (
            "road_source 3, streaming road",
            vec![("road_source", 3), ("seed", 7)],
            vec![],
            None,
            0,
        ),
        (
            "road_source 3, periodic road",
            vec![("road_source", 3), ("road_generator", 2)],
            vec![],
            Some(100.0),
            0,
        ),
        ("mode 2", vec![("road_source", 3), ("mode", 2)], vec![], None, 0),
    ];
    for (what, ints, reals, stop, axles) in cases {
        let rel = compare(&ints, &reals, stop, axles, 600);
        println!("{what}: max |FMI 3 - FMI 2| / max |FMI 2| over the outputs = {rel:e}");
        assert!(rel <= 1e-12, "{what}: {rel:e}");
    }
}

/// F over 10 s of a road under the front axle (road_source 2) at 20 m/s, h = 1 ms; `foh`:
/// FMI 2 with the exact slopes (first-order hold), else FMI 3 (held inputs).
fn run_front_axle(zeta: &dyn Fn(f64) -> (f64, f64), h: f64, t_end: f64, fmi3: bool) -> Vec<(f64, f64)> {
    let ints = [("road_source", 2)];
    let reals = [("v", 20.0)];
    let steps = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(steps);
    if fmi3 {
        let b = Fmu3::initialized("hold", &ints, &reals, None);
        for n in 0..steps {
            let t = n as f64 * h;
            assert_eq!(b.set("zeta_1", zeta(t).0), OK);
            assert_eq!(b.do_step(t, h), OK);
            out.push((t + h, b.get("F")));
        }
    } else {
        let a = Fmu2::initialized("fmi2", &ints, &reals, None);
        for n in 0..steps {
            let t = n as f64 * h;
            let (z, zd) = zeta(t);
            assert_eq!(a.set("zeta_1", z), OK);
            a.set_der("zeta_1", zd);
            assert_eq!(a.do_step(t, h), 0);
            out.push((t + h, a.get("F")));
        }
    }
    out
}

/// RMS over the second half of |y − reference| / RMS(reference), the reference sampled at
/// the same times (it runs `ratio` times finer).
fn rel_rms(y: &[(f64, f64)], reference: &[(f64, f64)], ratio: usize) -> f64 {
    let (mut e, mut r) = (0.0, 0.0);
    for (n, (t, v)) in y.iter().enumerate().skip(y.len() / 2) {
        let (tr, vr) = reference[(n + 1) * ratio - 1];
        assert_close_abs("reference time", tr, *t, 1e-9);
        e += (v - vr) * (v - vr);
        r += vr * vr;
    }
    (e / r).sqrt()
}

/// FMI 3.0 has no input derivatives: the inputs are held over the step (zero-order hold),
/// where FMI 2's fmi2SetRealInputDerivatives gives a first-order hold. The error of each
/// against the exact response (FOH with exact slopes at h/10, whose chord error is 100 times
/// smaller) for sines under the front axle at h = 1 ms.
#[test]
fn hold_error_of_fmi3_against_the_first_order_hold_at_1_ms() {
    let h = 1e-3;
    let t_end = 10.0;
    println!("f [Hz]  FMI 2 FOH rel. RMS error  FMI 3 held rel. RMS error  (pi f h = half-step delay)");
    for f in [1.0, 3.0, 10.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        let zeta = move |t: f64| (0.01 * (w * t).sin(), 0.01 * w * (w * t).cos());
        let reference = run_front_axle(&zeta, h / 10.0, t_end, false);
        let foh = rel_rms(&run_front_axle(&zeta, h, t_end, false), &reference, 10);
        let zoh = rel_rms(&run_front_axle(&zeta, h, t_end, true), &reference, 10);
        println!(
            "{f:6.1}  {foh:24.3e}  {zoh:25.3e}  ({:.3e})",
            std::f64::consts::PI * f * h
        );
        // The FOH chord of a sine deviates by (w h)^2 / 8 of its amplitude.
        assert!(foh < (w * h).powi(2), "FOH error {foh:e} at {f} Hz");
        // A held input lags the ramp by h/2 on average: for a sine, a phase lag of w h / 2,
        // an error of |exp(-i w h / 2) - 1| = 2 sin(w h / 4) of the amplitude (~ pi f h).
        let delay = 2.0 * (w * h / 4.0).sin();
        assert!(zoh > foh, "the held input is the coarser one");
        assert_close_abs(
            format_args!("held-input error {zoh:e} vs half-step delay {delay:e}"),
            zoh / delay,
            1.0,
            0.2,
        );
    }
}
