//! Spectral fatigue (`fatigue::spectral`): ln Γ against known values, the moments (with the new
//! m1) against a brute-force dense solve, each method's closed form against quadrature of its
//! density and its limiting cases, bad input, and the three methods against the rainflow DEL
//! of long realizations of F (`realize::Realization`, the drive-file machinery).
#![allow(non_snake_case)]
// The reference constants are quoted with all their published digits.
#![allow(clippy::excessive_precision)]

use crate::case_support::on_road;
use crate::close_support::{assert_close, assert_close_abs};
use crate::moments_reference::moments_slow;
use kingpin::fatigue::gamma::{gamma, ln_gamma};
use kingpin::fatigue::rainflow::count;
use kingpin::fatigue::spectral::{
    fatigue_table, tb_weight, Dirlik, FatigueMoments, FatigueOptions, SpectralDel,
};
use kingpin::fatigue::{FatigueError, SnOptions};
use kingpin::model::{Params, F_INDEX};
use kingpin::realize::{Realization, RealizeOptions};
use kingpin::road::IsoClass;
use kingpin::spectral::{Spectral, SpectralOptions};
use std::f64::consts::PI;

fn sn(k: f64) -> SnOptions {
    SnOptions { k, n_ref: 1e6 }
}

#[test]
fn ln_gamma_matches_known_values() {
    let sqrt_pi = PI.sqrt();
    // Exact values (factorials, half-integers) and published constants (DLMF 5.4, A&M Table 6.1).
    for (x, g) in [
        (1.0, 1.0),
        (2.0, 1.0),
        (5.0, 24.0),
        (11.0, 3_628_800.0),
        (21.0, 2_432_902_008_176_640_000.0),
        (0.5, sqrt_pi),
        (1.5, 0.5 * sqrt_pi),
        (2.5, 0.75 * sqrt_pi),
        (3.5, 15.0 / 8.0 * sqrt_pi),
        (5.0 + 0.5, 945.0 / 32.0 * sqrt_pi),
        (0.1, 9.513_507_698_668_731_836),
        (1.0 / 3.0, 2.678_938_534_707_747_633),
        (0.25, 3.625_609_908_221_908_311),
        (1.25, 0.906_402_477_055_477_077_8),
    ] {
        let rel = gamma(x) / g - 1.0;
        assert_close_abs(
            format_args!("Gamma({x}) = {} vs {g}: {rel:e}", gamma(x)),
            rel,
            0.0,
            2e-14,
        );
    }
    // ln Γ(100) = ln(99!), DLMF; ln Γ(1/2) = ln √π.
    assert_close_abs(
        "ln Gamma(100)",
        ln_gamma(100.0),
        359.134_205_369_575_398_776,
        1e-11,
    );
    assert_close_abs("ln Gamma(1/2)", ln_gamma(0.5), sqrt_pi.ln(), 1e-15);
    assert!(ln_gamma(0.0).is_nan() && ln_gamma(-1.0).is_nan());
}

#[test]
fn moments_equal_a_brute_force_reference_and_the_sigma_quadrature() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    for (road, v) in [("C", 5.0), ("C", 20.0), ("D", 25.0)] {
        let p = on_road(road, v);
        let fast = spectral.fatigue_moments(&p.road, v).unwrap();
        let slow = moments_slow(&p, 20.0, 40_000, &[0, 1, 2, 4]);
        for (name, a, b) in [
            ("m0", fast.m0, slow[0]),
            ("m1", fast.m1, slow[1]),
            ("m2", fast.m2, slow[2]),
            ("m4", fast.m4, slow[3]),
        ] {
            // As tests/core/extremes.rs: the two quadratures differ by < 5e-4.
            assert_close(format_args!("{road} {v}: {name}"), a, b, 5e-4, 0.0);
        }
        // The same band and quadrature as sigma_F and the crossing rates: bit for bit.
        let even = spectral.moments(&p.road, v).unwrap();
        assert_eq!((fast.m0, fast.m2, fast.m4), (even.m0, even.m2, even.m4));
        assert_eq!(fast.m0.sqrt(), spectral.sigma_F(&p.road, v).unwrap());
        assert_eq!(fast.nu_p(), even.nu_p());
        // Cauchy–Schwarz: 0 < α2 ≤ α1 ≤ 1.
        assert!(0.0 < fast.alpha_2() && fast.alpha_2() < fast.alpha_1() && fast.alpha_1() < 1.0);
    }
}

/// ∫_0^∞ f(z) dz by the composite Simpson rule on [0, z_max].
fn simpson(f: impl Fn(f64) -> f64, z_max: f64, n: usize) -> f64 {
    let h = z_max / n as f64;
    let mut s = f(0.0) + f(z_max);
    for i in 1..n {
        s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn closed_forms_equal_quadrature_of_their_densities() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    let m = spectral.fatigue_moments(&on_road("C", 20.0).road, 20.0).unwrap();
    let d = Dirlik::new(&m);
    assert_close_abs("Dirlik weights D1 + D2 + D3", d.d1 + d.d2 + d.d3, 1.0, 1e-15);
    // The Dirlik density is a density, with its closed-form moments.
    assert_close_abs(
        "integral of the Dirlik density",
        simpson(|z| d.pdf_z(z), 60.0, 200_000),
        1.0,
        1e-9,
    );
    for k in [3.0, 5.0, 8.0] {
        let q = simpson(|z| z.powf(k) * d.pdf_z(z), 200.0, 400_000);
        assert_close_abs(
            format_args!("k {k}: {} vs {q}", d.moment_z(k)),
            d.moment_z(k) / q,
            1.0,
            1e-8,
        );
        // Narrow band: ranges 2A with A Rayleigh(σ): E[ΔF^k] from quadrature of the Rayleigh
        // density, times ν_0·T.
        let sigma = m.m0.sqrt();
        let rayleigh = |s: f64| {
            let a = 0.5 * s;
            s.powf(k) * a / (sigma * sigma) * (-a * a / (2.0 * sigma * sigma)).exp() * 0.5
        };
        let e_nb = simpson(rayleigh, 40.0 * sigma, 400_000);
        let del = SpectralDel::new(&m, sn(k), 3600.0).unwrap();
        assert_close_abs(
            format_args!("k {k}"),
            del.sum_nb / (m.nu_0() * 3600.0 * e_nb),
            1.0,
            1e-9,
        );
        // Dirlik: one cycle per peak.
        let e_d = (2.0 * sigma).powf(k) * q;
        assert_close_abs(
            "Dirlik damage sum / nu_p T E[ΔF^k]",
            del.sum_dirlik / (m.nu_p() * 3600.0 * e_d),
            1.0,
            1e-8,
        );
        // DEL and damage follow their definitions.
        assert_close_abs(
            "DEL Dirlik",
            del.del_dirlik(),
            (del.sum_dirlik / 1e6).powf(1.0 / k),
            1e-12 * del.del_dirlik(),
        );
        let [_, dd, _] = del.damage(1e30).unwrap();
        assert_eq!(dd, del.sum_dirlik / 1e30);
    }
    // k = 2 in the narrow band: E[ΔF²] = E[(2A)²] = 8σ², exactly the variance identity.
    let del2 = SpectralDel::new(&m, sn(2.0), 1.0).unwrap();
    assert_close_abs(
        "narrow-band k = 2 sum / 8 nu_0 m0",
        del2.sum_nb / (m.nu_0() * 8.0 * m.m0),
        1.0,
        1e-14,
    );
}

#[test]
fn narrow_spectrum_dirlik_and_tb_tend_to_narrow_band() {
    // A band-limited white spectrum around 2 Hz of half-width ε: α2 → 1 as ε → 0.
    let wc = 2.0 * PI * 2.0;
    let mut last = f64::INFINITY;
    for eps in [0.3, 0.1, 0.03, 0.01] {
        let m = FatigueMoments::band(1.0, wc * (1.0 - eps), wc * (1.0 + eps));
        let a2 = m.alpha_2();
        assert!(a2 > 0.9 && a2 < 1.0, "{a2}");
        for k in [3.0, 5.0, 8.0] {
            let d = SpectralDel::new(&m, sn(k), 3600.0).unwrap();
            let r_d = d.del_dirlik() / d.del_nb() - 1.0;
            let r_tb = d.del_tb() / d.del_nb() - 1.0;
            println!("eps {eps}: alpha2 {a2:.6}, k {k}: Dirlik/NB - 1 = {r_d:+.2e}, TB/NB - 1 = {r_tb:+.2e}");
            // Both below the conservative narrow band, and closer as the band narrows.
            assert!(r_d <= 1e-12 && r_tb <= 1e-12);
            // The deviation vanishes with the bandwidth 1 − α2 (∝ ε²).
            assert_close_abs(
                format_args!("eps {eps} k {k}: Dirlik"),
                r_d,
                0.0,
                2.0 * (1.0 - a2),
            );
            assert_close_abs(format_args!("eps {eps} k {k}: TB"), r_tb, 0.0, 2.0 * (1.0 - a2));
        }
        let d = SpectralDel::new(&m, sn(5.0), 3600.0).unwrap();
        let gap = 1.0 - d.del_dirlik() / d.del_nb();
        assert!(gap < last);
        last = gap;
    }
    // A pure sinusoid's narrow band: ν_0 = ν_p = 2 Hz.
    let m = FatigueMoments::band(1.0, wc * 0.999, wc * 1.001);
    assert_close_abs("nu_0 / 2 Hz", m.nu_0() / 2.0, 1.0, 1e-6);
    assert_close_abs("nu_p / 2 Hz", m.nu_p() / 2.0, 1.0, 1e-6);
}

#[test]
fn tb_lies_between_range_counting_and_narrow_band_for_the_paper_spectra() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    for v in [5.0, 10.0, 15.0, 20.0, 25.0] {
        let m = spectral.fatigue_moments(&on_road("C", v).road, v).unwrap();
        let b = tb_weight(&m);
        assert!((0.0..=1.0).contains(&b), "b {b}");
        for k in [3.0, 5.0, 8.0] {
            let d = SpectralDel::new(&m, sn(k), 3600.0).unwrap();
            // D_RC = α2^{k−1}·D_NB (Rayleigh ranges at the peak rate) ≤ D_TB ≤ D_NB.
            let d_rc = m.alpha_2().powf(k - 1.0) * d.sum_nb;
            assert!(d_rc <= d.sum_tb * (1.0 + 1e-12) && d.sum_tb <= d.sum_nb * (1.0 + 1e-12));
            assert!(d.sum_dirlik <= d.sum_nb, "v {v} k {k}");
        }
    }
}

#[test]
fn bad_input_is_refused_naming_the_parameter_and_no_excitation_gives_zero() {
    let m = FatigueMoments::band(1.0, 1.0, 2.0);
    for (sn, d, name) in [
        (SnOptions { k: 0.0, n_ref: 1e6 }, 1.0, "k = 0"),
        (SnOptions { k: -2.0, n_ref: 1e6 }, 1.0, "k = -2"),
        (SnOptions { k: 5.0, n_ref: 0.0 }, 1.0, "N_ref = 0"),
        (SnOptions { k: 5.0, n_ref: -5.0 }, 1.0, "N_ref = -5"),
        (SnOptions::default(), 0.0, "duration = 0"),
        (SnOptions::default(), f64::NAN, "duration = NaN"),
    ] {
        let e = SpectralDel::new(&m, sn, d).unwrap_err();
        assert!(matches!(e, FatigueError::NotPositive { .. }));
        assert!(e.to_string().starts_with(name), "{e}");
    }
    let e = SpectralDel::new(&m, SnOptions::default(), 1.0)
        .unwrap()
        .damage(0.0)
        .unwrap_err();
    assert!(e.to_string().starts_with("C = 0"), "{e}");
    let e = SpectralDel::new(&FatigueMoments::band(1e30, 1.0, 2.0), sn(60.0), 1e9).unwrap_err();
    assert!(e.to_string().contains("use a smaller k"), "{e}");
    let zero = SpectralDel::new(
        &FatigueMoments {
            m0: 0.0,
            m1: 0.0,
            m2: 0.0,
            m4: 0.0,
        },
        SnOptions::default(),
        3600.0,
    )
    .unwrap();
    assert_eq!((zero.del_nb(), zero.del_dirlik(), zero.del_tb()), (0.0, 0.0, 0.0));
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    let road = IsoClass::from_letter("C").unwrap().road();
    let opts = FatigueOptions::default();
    let e = fatigue_table(&spectral, &[("C".into(), road)], &[0.0], &opts).unwrap_err();
    assert!(e.to_string().starts_with("v = 0"), "{e}");
}

#[test]
fn table_rows_and_header() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    let roads: Vec<(String, _)> = ["B", "C", "D"]
        .iter()
        .map(|l| (l.to_string(), IsoClass::from_letter(l).unwrap().road()))
        .collect();
    let speeds = [5.0, 10.0, 15.0, 20.0, 25.0];
    let opts = FatigueOptions {
        c: Some(1e25),
        ..Default::default()
    };
    let rows = fatigue_table(&spectral, &roads, &speeds, &opts).unwrap();
    assert_eq!(rows.len(), 15);
    assert_eq!(
        kingpin::fatigue::spectral::FatigueRow::header(&opts),
        "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb,D_nb,D_dirlik,D_tb"
    );
    assert_eq!(
        kingpin::fatigue::spectral::FatigueRow::header(&FatigueOptions::default()),
        "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb"
    );
    for r in &rows {
        let direct = spectral
            .fatigue_moments(&IsoClass::from_letter(&r.road).unwrap().road(), r.v)
            .unwrap();
        let d = SpectralDel::new(&direct, opts.sn, opts.duration).unwrap();
        assert_close(
            "DEL_dirlik of the table",
            r.del.del_dirlik(),
            d.del_dirlik(),
            1e-13,
            0.0,
        );
        assert_eq!(r.csv_row().split(',').count(), 12);
        assert!(r
            .csv_row()
            .starts_with(&format!("{},{},5,1000000,3600,", r.road, r.v)));
    }
    // Road D has 4× the PSD of C: every DEL doubles (ranges ∝ √S_d0).
    let (c20, d20) = (&rows[5 + 3], &rows[10 + 3]);
    assert_close_abs(
        "DEL road D / road C",
        d20.del.del_dirlik() / c20.del.del_dirlik(),
        2.0,
        1e-12,
    );
}

/// Rainflow Σ n·ΔF^k of F over `seeds` periods of a realization (df = 20/65 536 Hz: one period
/// is 3276.8 s; 2^22 samples per period, 1280 Hz, so the peaks of the 20 Hz band are sampled
/// to < 0.2 %), per seed, for each k.
fn rainflow_sums(p: &Params, seeds: &[u64], ks: &[f64]) -> (Vec<Vec<f64>>, f64) {
    let mut per_seed = Vec::new();
    let mut time = 0.0;
    for &seed in seeds {
        let r = Realization::new(
            p,
            &RealizeOptions {
                df: 20.0 / 65_536.0,
                seed,
                ..Default::default()
            },
        )
        .unwrap();
        let f = r.output_values(F_INDEX, 1 << 22).unwrap();
        let (cycles, _) = count(&f, SnOptions::default()).unwrap();
        per_seed.push(
            ks.iter()
                .map(|&k| cycles.iter().map(|c| c.count * c.range.powf(k)).sum::<f64>())
                .collect(),
        );
        time += r.period();
    }
    (per_seed, time)
}

/// The three spectral DELs against the rainflow DEL of realizations of F.
///
/// Tolerances, from the literature as the issue states it, not from this output: for Gaussian
/// loads Dirlik (1985) and Tovo–Benasciutti (2005) give the DEL within a few percent of
/// rainflow counting, taken as ±5 % of the DEL; the narrow band (Rayleigh) is an upper bound
/// (Benasciutti & Tovo 2005; Rychlik 1993: D_RFC ≤ D_NB for Gaussian loads). In damage, ±5 %
/// of the DEL is a factor 0.95^k … 1.05^k (−14 … +16 % at k = 3, −34 … +48 % at k = 8): the
/// damage is that sensitive to k, not the methods that inaccurate. On top comes the sampling
/// scatter of the rainflow damage of a few hours: three standard errors of its mean over the
/// seeds (measured here, a statistic, not a fit), as a factor (1 ± 3 s.e.)^(1/k) on the DEL.
fn spectral_against_rainflow(cases: &[(&str, f64)], seeds: &[u64]) {
    // Roads B, C, D scale S_F by 1, 4, 16: with the same seeds their ratios would be identical,
    // so each road gets its own seeds.
    let ks = [3.0, 5.0, 8.0];
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    println!(
        "road   v  alpha1  alpha2  k  hours  DEL_rf     NB/rf   Dirlik/rf  TB/rf   (3 s.e. of rf damage)"
    );
    let mut failures = Vec::new();
    for &(road, v) in cases {
        let p = on_road(road, v);
        let m = spectral.fatigue_moments(&p.road, v).unwrap();
        let offset = 100 * road.as_bytes()[0] as u64;
        let road_seeds: Vec<u64> = seeds.iter().map(|s| s + offset).collect();
        let (per_seed, time) = rainflow_sums(&p, &road_seeds, &ks);
        for (j, &k) in ks.iter().enumerate() {
            let d: Vec<f64> = per_seed.iter().map(|s| s[j]).collect();
            let n = d.len() as f64;
            let mean = d.iter().sum::<f64>() / n;
            let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
            let se_rel = (var / n).sqrt() / mean;
            let sum_rf = mean * n;
            let sn = sn(k);
            let del_rf = sn.del(sum_rf);
            let s = SpectralDel::new(&m, sn, time).unwrap();
            let (nb, dk, tb) = (s.del_nb() / del_rf, s.del_dirlik() / del_rf, s.del_tb() / del_rf);
            println!(
                "{road} {v:>5}  {:.4}  {:.4}  {k} {:>5.2}  {del_rf:>9.1}  {nb:.4}  {dk:.4}     {tb:.4}  ({:.1} %)",
                m.alpha_1(),
                m.alpha_2(),
                time / 3600.0,
                300.0 * se_rel
            );
            let stat = 3.0 * se_rel;
            let hi = 1.05 * (1.0 + stat).powf(1.0 / k);
            let lo = 0.95 * (1.0 - stat).powf(1.0 / k);
            for (name, r) in [("Dirlik", dk), ("Tovo-Benasciutti", tb)] {
                if r.is_nan() || r <= lo || r >= hi {
                    failures.push(format!(
                        "{road} {v} k {k}: {name}/rainflow = {r}, outside [{lo}, {hi}]"
                    ));
                }
            }
            if nb.is_nan() || nb <= (1.0 - stat).powf(1.0 / k) {
                failures.push(format!("{road} {v} k {k}: narrow band {nb} not conservative"));
            }
            assert!(nb >= dk && nb >= tb);
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn spectral_methods_against_rainflow_of_realizations() {
    // Road C at the paper's five speeds, 2.7 h each (3 seeds × 3276.8 s), k = 3, 5, 8;
    // KINGPIN_FATIGUE_FULL=1: the 15 paper cases, 3.6 h each (4 seeds).
    if std::env::var_os("KINGPIN_FATIGUE_FULL").is_some() {
        let cases: Vec<(&str, f64)> = ["B", "C", "D"]
            .iter()
            .flat_map(|r| [5.0, 10.0, 15.0, 20.0, 25.0].map(|v| (*r, v)))
            .collect();
        spectral_against_rainflow(&cases, &[11, 12, 13, 14]);
    } else {
        spectral_against_rainflow(
            &[("C", 5.0), ("C", 10.0), ("C", 15.0), ("C", 20.0), ("C", 25.0)],
            &[1, 2, 3],
        );
    }
}
