//! Property test of the OpenCRG reader: mutated files in the four data forms (bytes flipped,
//! deleted, inserted, header keywords and numbers replaced, the data truncated) never panic;
//! what the reader accepts is a consistent profile (≥ 8 finite samples, finite dx > 0) and
//! what it refuses names the file.
//!
//! 1e5 cases in the normal run; the long run of 1e6:
//! `KINGPIN_CRG_FUZZ_CASES=1000000 cargo test --profile ci-test --test core crg_fuzz`
//! (`KINGPIN_CRG_FUZZ_SEED` picks another sequence).
use crate::fuzz_support;
use fuzz_support::Rng;
use kingpin::io::crg::{from_crg_bytes, Track};

/// A small valid file (written here from the format: header, KD definition, data).
fn base(rng: &mut Rng) -> Vec<u8> {
    let nu = 8 + rng.below(12);
    let nv = 1 + rng.below(4);
    let form = ["LRFI", "LDFI", "KRBI", "KDBI"][rng.below(4)];
    let slope = rng.below(3) == 0;
    let mut s = String::from("$CT\nfuzz\n$\n$ROAD_CRG\n");
    s.push_str("reference_line_start_u = 0.0\n");
    s.push_str(&format!("reference_line_end_u = {}\n", (nu - 1) as f64 * 0.5));
    s.push_str("reference_line_increment = 0.5\n");
    s.push_str("long_section_v_right = -1.0\n");
    s.push_str(&format!(
        "long_section_v_left = {}\n",
        if nv == 1 { -1.0 } else { 1.0 }
    ));
    if nv > 1 {
        s.push_str(&format!("long_section_v_increment = {}\n", 2.0 / (nv - 1) as f64));
    }
    s.push_str("$\n$KD_DEFINITION\n");
    s.push_str(&format!("#:{form}\nU:reference line u,m,0.0,0.5\n"));
    if slope {
        s.push_str("D:reference line slope,m/m\n");
    }
    for j in 0..nv {
        s.push_str(&format!("D:long section {},m\n", j + 1));
    }
    s.push_str("$\n");
    s.push_str(&"$".repeat(72));
    s.push('\n');
    let nch = nv + slope as usize;
    let mut b = s.into_bytes();
    let vals: Vec<f64> = (0..nu * nch)
        .map(|k| ((k * 7919) % 101) as f64 * 1e-3 - 0.05)
        .collect();
    match form {
        "KRBI" => vals.iter().for_each(|v| b.extend((*v as f32).to_be_bytes())),
        "KDBI" => vals.iter().for_each(|v| b.extend(v.to_be_bytes())),
        _ => {
            let (w, per) = if form == "LRFI" { (10, 8) } else { (20, 4) };
            for rec in vals.chunks(nch) {
                for line in rec.chunks(per) {
                    for v in line {
                        b.extend(format!("{:>w$.6}", v, w = w).bytes());
                    }
                    b.push(b'\n');
                }
            }
        }
    }
    b
}

const TOKENS: [&str; 16] = [
    "$",
    "$$$$",
    "\n",
    "=",
    "nan",
    "inf",
    "-1e308",
    "1e308",
    "0",
    "*****",
    "#:KRBI",
    "#:LDFI",
    "D:long section at v = 0.5,m",
    "U:reference line u,m",
    "reference_line_increment = 0",
    "reference_line_end_u = 1e12",
];

#[test]
fn fuzz_the_crg_reader_never_panics_and_what_it_accepts_is_consistent() {
    let cases: u64 = fuzz_support::env_u64("KINGPIN_CRG_FUZZ_CASES", 100_000);
    let seed: u64 = fuzz_support::env_u64("KINGPIN_CRG_FUZZ_SEED", 5);
    let mut rng = Rng::new(seed);
    let (mut accepted, mut rejected) = (0u64, 0u64);
    for case in 0..cases {
        let mut b = base(&mut rng);
        if rng.below(10) != 0 {
            for _ in 0..1 + rng.below(4) {
                let at = rng.below(b.len() + 1);
                match rng.below(5) {
                    0 => b.truncate(at),
                    1 if at < b.len() => b[at] = rng.next() as u8,
                    2 if at < b.len() => {
                        let end = (at + 1 + rng.below(16)).min(b.len());
                        b.drain(at..end);
                    }
                    _ => {
                        let t = TOKENS[rng.below(TOKENS.len())];
                        b.splice(at..at, t.bytes());
                    }
                }
            }
        }
        let track = match rng.below(4) {
            0 => Track::Width([1.6, 0.0, -1.0, f64::NAN, 10.0][rng.below(5)]),
            _ => Track::Offset([0.0, 0.3, -0.99, 1.0, 5.0, f64::NAN][rng.below(6)]),
        };
        let r = std::panic::catch_unwind(|| from_crg_bytes(&b, "fuzz.crg", track)).unwrap_or_else(|_| {
            panic!(
                "case {case} (seed {seed}) panicked on {:?}",
                String::from_utf8_lossy(&b)
            )
        });
        match r {
            Err(e) => {
                rejected += 1;
                assert!(e.to_string().starts_with("fuzz.crg"), "case {case}: {e}");
            }
            Ok(p) => {
                accepted += 1;
                assert!(p.z.len() >= 8 && p.z.iter().all(|z| z.is_finite()), "case {case}");
                assert!(p.dx.is_finite() && p.dx > 0.0, "case {case}: dx {}", p.dx);
            }
        }
    }
    assert!(
        accepted > cases / 20 && rejected > cases / 20,
        "accepted {accepted}, rejected {rejected}"
    );
}
