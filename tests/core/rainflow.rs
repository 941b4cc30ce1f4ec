//! Rainflow counting (`fatigue::rainflow`): the ASTM E1049-85 worked example exactly,
//! invariances, plateaus, streaming, bounded memory, binning and bad input. The comparison
//! with independent implementations (PyPI `rainflow`, `fatpack`) on 10⁶ random samples is
//! tests/python/test_fatigue.py.

use crate::close_support::assert_close_abs;
use kingpin::fatigue::rainflow::{count, Cycle, Rainflow, RainflowCounter, RangeMeanMatrix};
use kingpin::fatigue::{FatigueError, RainflowOptions, SnOptions};
use kingpin::io::column::{rainflow_file, rainflow_reader, ColumnReader};
use rand_xoshiro::rand_core::{RngCore, SeedableRng};
use rand_xoshiro::Xoshiro256StarStar;

fn sn(k: f64) -> SnOptions {
    SnOptions { k, n_ref: 1e6 }
}

fn cycles(xs: &[f64]) -> Vec<Cycle> {
    count(xs, SnOptions::default()).unwrap().0
}

fn c(range: f64, mean: f64, count: f64) -> Cycle {
    Cycle { range, mean, count }
}

fn random(n: usize, seed: u64) -> Vec<f64> {
    let mut r = Xoshiro256StarStar::seed_from_u64(seed);
    (0..n)
        .map(|_| (r.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        .collect()
}

/// ASTM E1049-85 (2017), 5.4.4 and its Fig. 6 / Table of rainflow counting: the load history
/// −2, 1, −3, 5, −1, 3, −4, 4, −2 gives range 3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5 cycles.
/// The order and the means follow the standard's step-by-step description (Fig. 6 a–f).
#[test]
fn astm_e1049_worked_example_exactly() {
    let got = cycles(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]);
    let want = vec![
        c(3.0, -0.5, 0.5), // A-B: −2..1, contains the start
        c(4.0, -1.0, 0.5), // B-C: 1..−3, contains the start
        c(4.0, 1.0, 1.0),  // E-F: −1..3, full cycle
        c(8.0, 1.0, 0.5),  // C-D: −3..5, contains the start
        c(9.0, 0.5, 0.5),  // residue D-G: 5..−4
        c(8.0, 0.0, 0.5),  // residue G-H: −4..4
        c(6.0, 1.0, 0.5),  // residue H-I: 4..−2
    ];
    assert_eq!(got, want);
    // The standard's table: counts per range.
    let mut table = std::collections::BTreeMap::new();
    for c in &got {
        *table.entry(c.range as i64).or_insert(0.0) += c.count;
    }
    let want_table: Vec<(i64, f64)> = vec![(3, 0.5), (4, 1.5), (6, 0.5), (8, 1.0), (9, 0.5)];
    assert_eq!(table.into_iter().collect::<Vec<_>>(), want_table);
    // Σ n·ΔF^k by hand for k = 3.
    let (_, s) = count(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0], sn(3.0)).unwrap();
    let by_hand = 0.5 * 27.0 + 1.5 * 64.0 + 0.5 * 216.0 + 1.0 * 512.0 + 0.5 * 729.0;
    assert_eq!(s.sum_n_sk, by_hand);
    assert_eq!((s.full_cycles, s.half_cycles), (1, 6));
    assert_eq!(s.cycles(), 4.0);
    assert_eq!(s.max_range, 9.0);
    assert_eq!(s.turning_points, 9);
    assert_eq!(s.del(), (by_hand / 1e6).powf(1.0 / 3.0));
}

#[test]
fn samples_between_turning_points_and_plateaus_change_nothing() {
    let tp = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
    // Linear ramps between the turning points, plateaus at some of them and on a ramp.
    let mut dense = Vec::new();
    for w in tp.windows(2) {
        if w[0] > 0.0 {
            dense.extend([w[0]; 5]);
        }
        for i in 0..10 {
            dense.push(w[0] + (w[1] - w[0]) * i as f64 / 10.0);
        }
    }
    dense.push(-2.0);
    dense.extend([-2.0; 3]);
    dense.insert(3, dense[3]);
    assert_eq!(cycles(&dense), cycles(&tp));
}

#[test]
fn shifted_signal_same_ranges_means_shifted_and_scaled_signal_scaled_ranges() {
    let x = random(20_000, 1);
    let base = cycles(&x);
    assert!(base.len() > 5000);
    // Shifts and scales by powers of two are exact in floating point: every cycle maps exactly.
    let shifted: Vec<f64> = x.iter().map(|v| v + 1024.0).collect();
    for (a, b) in base.iter().zip(cycles(&shifted)) {
        assert_close_abs(format_args!("{a:?} {b:?}"), a.range, b.range, 1e-12);
        assert_close_abs("shifted cycle mean", a.mean + 1024.0, b.mean, 1e-12);
        assert_eq!(a.count, b.count);
    }
    assert_eq!(base.len(), cycles(&shifted).len());
    let scaled: Vec<f64> = x.iter().map(|v| v * 8.0).collect();
    assert_eq!(
        cycles(&scaled),
        base.iter()
            .map(|c| Cycle {
                range: 8.0 * c.range,
                mean: 8.0 * c.mean,
                count: c.count
            })
            .collect::<Vec<_>>()
    );
    // A negative scale mirrors peaks and valleys: the same ranges, means negated.
    let mirrored: Vec<f64> = x.iter().map(|v| -v).collect();
    assert_eq!(
        cycles(&mirrored),
        base.iter()
            .map(|c| Cycle {
                range: c.range,
                mean: -c.mean,
                count: c.count
            })
            .collect::<Vec<_>>()
    );
    // Σ n·ΔF^k scales with s^k.
    let (_, s1) = count(&x, sn(5.0)).unwrap();
    let (_, s8) = count(&scaled, sn(5.0)).unwrap();
    assert_close_abs(
        "damage sum scaled by 8^5",
        s8.sum_n_sk / s1.sum_n_sk / 8f64.powi(5),
        1.0,
        1e-13,
    );
    assert_close_abs("DEL scaled by 8", s8.del() / s1.del(), 8.0, 1e-13);
}

#[test]
fn order_of_peaks_is_respected() {
    // The same peaks and valleys in another order give other cycles: a small cycle inside a
    // large one is a full cycle; after the large one it is the residue.
    let inside = cycles(&[0.0, 10.0, 4.0, 6.0, -10.0, 0.0]);
    assert!(inside.contains(&c(2.0, 5.0, 1.0)), "{inside:?}");
    let after = cycles(&[0.0, 10.0, -10.0, 6.0, 4.0, 0.0]);
    assert!(
        !after.iter().any(|c| c.count == 1.0 && c.range == 2.0),
        "{after:?}"
    );
    assert_ne!(inside, after);
    // Reversing time keeps the full cycles of a history that starts and ends at its extremes.
    let x = [10.0, -3.0, 2.0, -1.0, 5.0, -10.0, 4.0, 1.0, 3.0, 10.0];
    let fwd: Vec<_> = cycles(&x)
        .into_iter()
        .filter(|c| c.count == 1.0)
        .map(|c| c.range)
        .collect();
    let mut rev_x = x;
    rev_x.reverse();
    let mut rev: Vec<_> = cycles(&rev_x)
        .into_iter()
        .filter(|c| c.count == 1.0)
        .map(|c| c.range)
        .collect();
    let mut fwd_sorted = fwd.clone();
    fwd_sorted.sort_by(f64::total_cmp);
    rev.sort_by(f64::total_cmp);
    assert_eq!(fwd_sorted, rev);
}

#[test]
fn streaming_in_chunks_equals_one_call_and_memory_is_the_residue() {
    let x = random(1_000_000, 2);
    let (all, s_all) = count(&x, sn(5.0)).unwrap();
    let mut rf = Rainflow::new(sn(5.0), None).unwrap();
    let mut got = Vec::new();
    let mut i = 0;
    let mut len = 1;
    while i < x.len() {
        let end = (i + len).min(x.len());
        rf.push_slice(&x[i..end], &mut |c| got.push(*c)).unwrap();
        i = end;
        len = len * 3 % 1001 + 1;
    }
    let (s, _) = rf.finish(&mut |c| got.push(*c));
    assert_eq!(got, all);
    assert_eq!(s, s_all);
    // 10⁶ samples, ~6.7·10⁵ turning points, and the counter never held more than a few dozen.
    assert!(s.turning_points > 600_000, "{}", s.turning_points);
    assert!(s.max_residue < 64, "residue {}", s.max_residue);
    // Every turning point but the residue's ends in exactly one range: 2 per full cycle, and
    // the residue of r points gives r − 1 half cycles.
    let residue_points = s.half_cycles + 1;
    assert_eq!(2 * s.full_cycles + residue_points, s.turning_points);
}

#[test]
fn counter_holds_only_the_residue() {
    let mut rc = RainflowCounter::new();
    let mut n = 0;
    for x in [0.0, 5.0, 1.0, 4.0, 2.0, 3.0] {
        rc.push(x, &mut |_| n += 1).unwrap();
    }
    // A converging spiral: nothing closes; 5 turning points wait (3.0 is still a candidate).
    assert_eq!(n, 0);
    assert_eq!(rc.residue(), &[0.0, 5.0, 1.0, 4.0, 2.0]);
    // 6 continues the rise from 2 (3 was no turning point); the fall to 5.5 makes 6 one, and
    // the range 2..6 closes 4..2, then 1..6 closes 5..1: the residue is 0, 6.
    let mut closed = Vec::new();
    rc.push(6.0, &mut |c| closed.push(c)).unwrap();
    assert!(closed.is_empty());
    rc.push(5.5, &mut |c| closed.push(c)).unwrap();
    assert_eq!(closed, vec![c(2.0, 3.0, 1.0), c(4.0, 3.0, 1.0)]);
    assert_eq!(rc.residue(), &[0.0, 6.0]);
}

#[test]
fn constant_and_monotonic_signals_count_nothing_with_a_message() {
    for x in [vec![3.0; 1000], vec![], vec![7.0]] {
        let (cy, s) = count(&x, SnOptions::default()).unwrap();
        assert!(cy.is_empty());
        assert_eq!(s.del(), 0.0);
        assert!(!s.del().is_nan());
        let note = s.note().expect("a message");
        assert!(note.contains("no cycles"), "{note}");
        assert!(s.to_string().contains("DEL = 0"), "{s}");
    }
    // A ramp is one half cycle.
    let (cy, s) = count(&[0.0, 1.0, 2.0, 3.0], SnOptions::default()).unwrap();
    assert_eq!(cy, vec![c(3.0, 1.5, 0.5)]);
    assert_eq!(s.note(), None);
}

#[test]
fn nan_and_infinite_samples_are_errors_naming_the_sample() {
    let mut rf = Rainflow::new(SnOptions::default(), None).unwrap();
    let e = rf
        .push_slice(&[0.0, 1.0, 0.5, f64::NAN, 2.0], &mut |_| {})
        .unwrap_err();
    assert!(
        matches!(e, FatigueError::BadSample { index: 3, value } if value.is_nan()),
        "{e:?}"
    );
    assert!(e.to_string().contains("sample 3"), "{e}");
    let e = count(&[0.0, f64::INFINITY], SnOptions::default()).unwrap_err();
    assert!(
        e.to_string().contains("sample 1") && e.to_string().contains("inf"),
        "{e}"
    );
}

#[test]
fn bad_k_and_n_ref_are_refused_naming_the_parameter() {
    for (k, n_ref, name) in [
        (0.0, 1e6, "k"),
        (-3.0, 1e6, "k"),
        (f64::NAN, 1e6, "k"),
        (5.0, 0.0, "N_ref"),
        (5.0, -1.0, "N_ref"),
    ] {
        let e = Rainflow::new(SnOptions { k, n_ref }, None).unwrap_err();
        assert!(e.to_string().starts_with(&format!("{name} = ")), "{e}");
        assert!(e.to_string().contains("> 0"), "{e}");
    }
    let e = RangeMeanMatrix::for_signal(0, 0.0, 1.0).unwrap_err();
    assert!(e.to_string().starts_with("bins = 0"), "{e}");
}

#[test]
fn range_mean_matrix_holds_every_cycle_once() {
    let x = random(50_000, 3);
    let (lo, hi) = x
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    let m = RangeMeanMatrix::for_signal(16, lo, hi).unwrap();
    let mut rf = Rainflow::new(SnOptions::default(), Some(m)).unwrap();
    let mut all = Vec::new();
    rf.push_slice(&x, &mut |c| all.push(*c)).unwrap();
    let (s, m) = rf.finish(&mut |c| all.push(*c));
    let m = m.unwrap();
    let rows = m.rows();
    assert_eq!(rows.len(), 256);
    assert_close_abs(
        "matrix total against the cycle count",
        m.total(),
        s.cycles(),
        1e-9,
    );
    // Recount one bin by hand.
    let w_r = (hi - lo) / 16.0;
    let w_m = (hi - lo) / 16.0;
    let by_hand: f64 = all
        .iter()
        .filter(|c| (c.range / w_r) as usize == 2 && (((c.mean - lo) / w_m) as usize).min(15) == 7)
        .map(|c| c.count)
        .sum();
    let row = rows[2 * 16 + 7];
    assert_close_abs("bin range", row.range, 2.5 * w_r, 1e-12);
    assert_close_abs("bin mean", row.mean, lo + 7.5 * w_m, 1e-12);
    assert_eq!(row.count, by_hand);
    assert!(by_hand > 0.0);
}

fn write(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-rainflow-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn csv_column_streaming_with_errors_naming_the_line() {
    let text = "t,zeta_1,F\n0,0,-2\n1,0,1\n2,0,-3\n3,0,5\n\n4,0,-1\n5,0,3\n6,0,-4\n7,0,4\n8,0,-2\n";
    let p = write("astm.csv", text);
    let mut out = Vec::new();
    let s = rainflow_file(&p, "F", &RainflowOptions::default(), Some(&mut out)).unwrap();
    let out = String::from_utf8(out).unwrap();
    assert_eq!(
        out,
        "range,mean,count\n3,-0.5,0.5\n4,-1,0.5\n4,1,1\n8,1,0.5\n9,0.5,0.5\n8,0,0.5\n6,1,0.5\n"
    );
    assert_eq!(s.cycles(), 4.0);
    // With bins: B² rows of the same three columns, the same total.
    let mut out = Vec::new();
    let opts = RainflowOptions {
        bins: Some(3),
        ..Default::default()
    };
    rainflow_file(&p, "F", &opts, Some(&mut out)).unwrap();
    let out = String::from_utf8(out).unwrap();
    let lines: Vec<_> = out.lines().collect();
    assert_eq!(lines[0], "range,mean,count");
    assert_eq!(lines.len(), 10);
    let total: f64 = lines[1..]
        .iter()
        .map(|l| l.rsplit(',').next().unwrap().parse::<f64>().unwrap())
        .sum();
    assert_eq!(total, 4.0);

    let e = rainflow_file(&p, "G", &RainflowOptions::default(), None).unwrap_err();
    assert!(
        e.to_string().contains("\"G\"") && e.to_string().contains("t,zeta_1,F"),
        "{e}"
    );
    for (bad, line, what) in [
        ("F\n1\n2\nNaN\n3\n", 4, "NaN"),
        ("F\n1\n2\n3\nabc\n", 5, "abc"),
        ("a,F\n1,2\n3\n", 3, "missing"),
        ("F\n1\ninf\n", 3, "inf"),
    ] {
        let e = rainflow_reader(bad.as_bytes(), "F", &RainflowOptions::default(), None, None).unwrap_err();
        assert!(
            matches!(e, FatigueError::Csv { line: l, .. } if l == line),
            "{e:?}"
        );
        assert!(
            e.to_string().starts_with(&format!("line {line}: ")) && e.to_string().contains(what),
            "{e}"
        );
    }
    let e = ColumnReader::new("".as_bytes(), "F").err().unwrap();
    assert!(e.to_string().contains("empty"), "{e}");
}
