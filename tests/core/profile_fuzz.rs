//! Property test of the CSV profile reader and of what follows it (Welch, fit, the drive's
//! filtered profile): mutated and random inputs never panic, and what the reader accepts is a
//! consistent profile (≥ 8 finite samples, finite dx > 0); the estimate of an accepted profile
//! is finite and ≥ 0, and a fit is finite or an error.
//!
//! 1e5 cases in the normal run (a few seconds); the long run of 1e6:
//! `KINGPIN_PROFILE_FUZZ_CASES=1000000 cargo test --profile ci-test --test core profile_fuzz`
//! (`KINGPIN_PROFILE_FUZZ_SEED` picks another sequence).
use crate::fuzz_support;
use fuzz_support::Rng;
use kingpin::drive::FilteredProfile;
use kingpin::road::profile;

const TOKENS: [&str; 24] = [
    ",", "\n", "\r\n", "x,z\n", "nan", "NaN", "inf", "-inf", "1e308", "-1e308", "5e-324", "0", "-0", "1e-7",
    "0.05", "#", " ", "", "e", "+", "-", ".", "1,2,3", "\u{feff}",
];

fn seed_text(rng: &mut Rng) -> String {
    let n = 1 + rng.below(40);
    let dx = [0.05, 0.1, 1.0, 1e-9, 1e9][rng.below(5)];
    let mut s = String::from(if rng.below(10) == 0 { "z,x\n" } else { "x,z\n" });
    for i in 0..n {
        s.push_str(&format!(
            "{},{}\n",
            i as f64 * dx,
            ((i * 37) % 11) as f64 * 1e-3 - 5e-3
        ));
    }
    s
}

fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut b = text.as_bytes().to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(b.len() + 1);
        match rng.below(4) {
            0 if !b.is_empty() => {
                let end = (at + 1 + rng.below(8)).min(b.len());
                b.drain(at.min(end)..end);
            }
            1 if at < b.len() => b[at] = rng.next() as u8,
            _ => {
                let t = TOKENS[rng.below(TOKENS.len())];
                b.splice(at..at, t.bytes());
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

#[test]
fn fuzz_the_profile_reader_never_panics_and_what_it_accepts_is_consistent() {
    let cases: u64 = fuzz_support::env_u64("KINGPIN_PROFILE_FUZZ_CASES", 100_000);
    let seed: u64 = fuzz_support::env_u64("KINGPIN_PROFILE_FUZZ_SEED", 9);
    let mut rng = Rng::new(seed);
    let (mut accepted, mut rejected) = (0u64, 0u64);
    for case in 0..cases {
        let base = seed_text(&mut rng);
        let text = if rng.below(8) == 0 {
            base
        } else {
            mutate(&mut rng, &base)
        };
        let resample = match rng.below(4) {
            0 => Some([0.05, 0.3, 0.0, -1.0, f64::NAN, 1e-12][rng.below(6)]),
            _ => None,
        };
        let r = std::panic::catch_unwind(|| kingpin::io::profile_csv::from_csv(&text, "fuzz.csv", resample));
        let r = r.unwrap_or_else(|_| {
            panic!("case {case} (seed {seed}) panicked on {text:?} resample {resample:?}")
        });
        match r {
            Err(e) => {
                rejected += 1;
                assert!(e.to_string().starts_with("fuzz.csv"), "case {case}: {e}");
                assert!(!e.message.is_empty());
            }
            Ok(p) => {
                accepted += 1;
                assert!(p.z.len() >= profile::MIN_SAMPLES, "case {case}: {text:?}");
                assert!(p.z.iter().all(|z| z.is_finite()), "case {case}: {text:?}");
                assert!(
                    p.dx.is_finite() && p.dx > 0.0,
                    "case {case}: dx {} {text:?}",
                    p.dx
                );
                let n = p.z.len() / 2 * 2;
                if let Some(est) = profile::welch(&p.z, p.dx, n) {
                    assert!(
                        est.s.iter().all(|s| s.is_finite() && *s >= 0.0),
                        "case {case}: {text:?}"
                    );
                    if let Ok(f) = profile::fit(&est, (0.0, f64::INFINITY)) {
                        assert!(
                            f.S_d0.is_finite() && f.S_d0 > 0.0 && f.w.is_finite(),
                            "case {case}: {f:?}"
                        );
                    }
                }
                for fp in [
                    FilteredProfile::new(p.clone(), 0.1),
                    FilteredProfile::new(p.without_trend(), 0.1),
                ] {
                    for x in [p.x0 - 1.0, p.x0, p.x0 + p.length() * 0.5, p.x0 + p.length() + 1.0] {
                        assert!(fp.zeta(x).is_finite(), "case {case}: zeta({x}) {text:?}");
                        assert!(fp.zeta_slope(x).is_finite(), "case {case}: zeta'({x}) {text:?}");
                    }
                }
            }
        }
    }
    // Both branches were exercised.
    assert!(
        accepted > cases / 20 && rejected > cases / 20,
        "accepted {accepted}, rejected {rejected}"
    );
}
