//! Property test of the vehicle-file reader on mutated inputs: it never panics; an error has a
//! position inside the text and names the file; an accepted file is a valid parameter set whose
//! `params` output reads back to the same bits.
//!
//! 100 000 inputs by default (a few seconds); `KINGPIN_FUZZ_ITERS=1000000` for the long run
//! (docs/vehicle.md), `KINGPIN_FUZZ_SEED` to vary the stream.
#[path = "../../tests/fuzz_support/mod.rs"]
mod fuzz_support;
use fuzz_support::Rng;
use kingpin::model::{Params, Preset};
use kingpin_cli::vehicle::{line_col, Vehicle};

/// Fragments that reach the reader's branches: keys (known, near-miss, misplaced), values of
/// every TOML type and awkward numbers, table headers, and broken syntax.
const TOKENS: &[&str] = &[
    "m_S",
    "m_T",
    "k_14",
    "L_4T",
    "L_1S",
    "L_S2",
    "v",
    "g",
    "base",
    "road",
    "S_d0",
    "w",
    "L_min",
    "L_max",
    "l_op",
    "f_max",
    "Omega_0",
    "m_TT",
    "k14",
    "M_S",
    "road.S_d0",
    "road.f_max",
    "[road]",
    "[[road]]",
    "[vehicle]",
    "[road.sub]",
    " = ",
    "=",
    "\"corrected\"",
    "\"paper-as-printed\"",
    "\"truck\"",
    "'lit'",
    "\"\"\"multi\nline\"\"\"",
    "0",
    "-0.0",
    "1e400",
    "-1e400",
    "nan",
    "+inf",
    "-inf",
    "5e-324",
    "1.7976931348623157e308",
    "9007199254740993",
    "-9223372036854775808",
    "0x1F",
    "0o17",
    "0b101",
    "1_000.5",
    "1__0",
    "01",
    "1.",
    ".5",
    "1e",
    "true",
    "false",
    "1979-05-27",
    "07:32:00",
    "1979-05-27T07:32:00Z",
    "[1, 2]",
    "[]",
    "{ a = 1 }",
    "{}",
    "#",
    "\n",
    "\r\n",
    "\t",
    " ",
    "\"",
    "'",
    "[",
    "]",
    "{",
    "}",
    ",",
    ".",
    "\\",
    "\\u00e9",
    "é",
    "\u{0}",
    "\u{feff}",
    "ü = 1",
];

fn seeds() -> Vec<String> {
    let full = Vehicle::from_preset(Preset::Corrected).to_toml();
    let paper = Vehicle::from_preset(Preset::PaperAsPrinted).to_toml();
    vec![
        full,
        paper,
        "base = \"corrected\"\nm_T = 30000.0\n".into(),
        "base = \"paper-as-printed\"\nk_14 = 2.5e6\nk_15 = 2500000\n[road]\nf_max = 15.0\nL_min = 0.5\n"
            .into(),
        "road.S_d0 = 6.4e-5\nroad = { w = 2.5 }\n".into(),
        "[road]\nS_d0 = 1e-5\nw = 2.0\nL_min = 0.1\nL_max = 100.0\nl_op = 0.125\nf_max = 20.0\n".into(),
        String::new(),
    ]
}

fn mutate(rng: &mut Rng, corpus: &[String]) -> String {
    let mut s: Vec<u8> = corpus[rng.below(corpus.len())].clone().into_bytes();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(s.len() + 1);
        match rng.below(9) {
            0 if !s.is_empty() => {
                let i = rng.below(s.len());
                s[i] ^= 1 << rng.below(8);
            }
            1 => {
                let t = rng.pick(TOKENS).as_bytes().to_vec();
                s.splice(at..at, t);
            }
            2 if !s.is_empty() => {
                let end = (at + 1 + rng.below(40)).min(s.len());
                let at = at.min(end);
                s.drain(at..end);
            }
            3 if !s.is_empty() => {
                let a = rng.below(s.len());
                let b = (a + 1 + rng.below(80)).min(s.len());
                let chunk = s[a..b].to_vec();
                s.splice(at..at, chunk);
            }
            4 => {
                // A whole new line: key = value.
                let line = format!("\n{} = {}\n", rng.pick(TOKENS), rng.pick(TOKENS));
                s.splice(at..at, line.into_bytes());
            }
            5 => s.truncate(at),
            6 if !s.is_empty() => {
                // Replace a number-looking run with an awkward number.
                let i = rng.below(s.len());
                if s[i].is_ascii_digit() {
                    let mut j = i;
                    while j < s.len() && (s[j].is_ascii_alphanumeric() || b"._-+".contains(&s[j])) {
                        j += 1;
                    }
                    let t = rng.pick(TOKENS).as_bytes().to_vec();
                    s.splice(i..j, t);
                }
            }
            7 => {
                let other = &corpus[rng.below(corpus.len())];
                let b = rng.below(other.len() + 1);
                let mut b = b;
                while !other.is_char_boundary(b) {
                    b -= 1;
                }
                s.splice(at..at, other[b..].bytes());
            }
            _ => s.insert(at.min(s.len()), (rng.next() & 0x7F) as u8),
        }
    }
    // The reader takes text; invalid UTF-8 is the loader's error, tested elsewhere.
    String::from_utf8_lossy(&s).into_owned()
}

fn check(text: &str) {
    match Vehicle::parse(text, "fuzz.toml") {
        Err(e) => {
            assert_eq!(e.file, "fuzz.toml");
            assert!(!e.message.is_empty());
            if let Some((line, col)) = e.position {
                let (last_line, _) = line_col(text, text.len());
                assert!(line >= 1 && line <= last_line && col >= 1, "{e} in {text:?}");
            }
            let shown = e.to_string();
            assert!(shown.starts_with("fuzz.toml:"), "{shown}");
        }
        Ok(v) => {
            v.params
                .validate()
                .expect("an accepted file is a valid parameter set");
            assert!(v.f_max.is_finite() && v.f_max > 0.0);
            let again = Vehicle::parse(&v.to_toml(), "again.toml").expect("params output reads back");
            for f in Params::FIELDS {
                assert_eq!(
                    (f.get)(&again.params).to_bits(),
                    (f.get)(&v.params).to_bits(),
                    "{}",
                    f.name
                );
            }
            assert_eq!(again.f_max.to_bits(), v.f_max.to_bits());
            assert_eq!(again.base, v.base);
        }
    }
}

#[test]
fn the_reader_survives_mutated_files() {
    let iters: usize = fuzz_support::env_u64("KINGPIN_FUZZ_ITERS", 100_000) as usize;
    let seed: u64 = fuzz_support::env_u64("KINGPIN_FUZZ_SEED", 1);
    let mut rng = Rng::new(seed);
    let mut corpus = seeds();
    let (mut accepted, mut rejected) = (0usize, 0usize);
    let started = std::time::Instant::now();
    for i in 0..iters {
        let text = mutate(&mut rng, &corpus);
        let outcome = std::panic::catch_unwind(|| check(&text));
        if outcome.is_err() {
            panic!("input {i} (seed {seed}) panicked: {text:?}");
        }
        if Vehicle::parse(&text, "x").is_ok() {
            accepted += 1;
            // Accepted mutants join the corpus (bounded), so mutations compound.
            if corpus.len() < 64 {
                corpus.push(text);
            }
        } else {
            rejected += 1;
        }
    }
    eprintln!(
        "{iters} inputs in {:.1} s: {accepted} accepted, {rejected} rejected, no panic",
        started.elapsed().as_secs_f64()
    );
    // The stream must reach both outcomes, or it tests nothing.
    assert!(
        accepted > iters / 100 && rejected > iters / 10,
        "{accepted} / {rejected}"
    );
}
