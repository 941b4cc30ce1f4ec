//! What the runtime knows of its `modelDescription.xml`: the model identifier, the GUID that
//! fmi2Instantiate accepts and the log categories fmi2SetDebugLogging understands.
//!
//! The document itself is written by `fmu-gen` (workspace member `tools/`, package
//! kingpin-tools) from the same data, so the XML writer and its dependencies (quick-xml) are no
//! part of the library or the FMU binary.

/// The modelIdentifier: the binary's name inside the FMU (`TractorSemitrailer.so/.dll`).
pub const MODEL_IDENTIFIER: &str = "TractorSemitrailer";

/// The FMU's version (the crate version), written into the model description.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The DefaultExperiment's stepSize [s]: the communication step size the FMU announces to
/// its importer. Mode 1 computes every step matrix of a step of this size at initialization
/// (`Simulator::prepare_step_size`), so that no DoStep of it computes an exponential.
pub const DEFAULT_STEP_SIZE: f64 = 1e-3;

/// The log categories the FMU declares and understands in fmi2SetDebugLogging.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusError",
        "Errors: bad arguments, bad parameter values, illegal call sequences",
    ),
    ("logStatusWarning", "Warnings"),
    ("logCalls", "Every FMI function call with its arguments (debug)"),
];

/// The GUID that fmi2Instantiate accepts: a hash of the model description, compiled in with
/// the table (`table_gen.rs`, written by `fmu-gen write`).
pub fn guid() -> &'static str {
    super::table_gen::GUID
}

/// FNV-1a, 64 bit, with a chosen offset basis (deterministic across platforms and runs).
pub fn fnv1a64(bytes: &[u8], basis: u64) -> u64 {
    let mut h = basis;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_has_the_registry_form() {
        let g = guid();
        assert_eq!(g.len(), 38, "{g}");
        assert!(g.starts_with('{') && g.ends_with('}'), "{g}");
        let parts: Vec<usize> = g[1..37].split('-').map(str::len).collect();
        assert_eq!(parts, [8, 4, 4, 4, 12], "{g}");
        assert!(g[1..37].chars().all(|c| c == '-' || c.is_ascii_hexdigit()), "{g}");
    }

    #[test]
    fn fnv1a64_matches_the_published_test_vectors() {
        // FNV-1a 64 test vectors (Fowler/Noll/Vo): "" and "a" with the standard offset basis.
        assert_eq!(fnv1a64(b"", 0xcbf2_9ce4_8422_2325), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a", 0xcbf2_9ce4_8422_2325), 0xaf63_dc4c_8601_ec8c);
    }
}
