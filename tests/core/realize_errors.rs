//! Bad parameters and options are refused with the offending name, before anything is built.

use kingpin::model::Params;
use kingpin::realize::{GeneratedRoad, Playback, Realization, RealizeError, RealizeOptions};

fn name_of(e: RealizeError) -> String {
    match e {
        RealizeError::Option { name, .. } => name.to_string(),
        other => other.to_string(),
    }
}

#[test]
fn bad_options_and_parameters_are_named() {
    let p = Params::default();
    let d = RealizeOptions::default();
    let cases = [
        (RealizeOptions { df: 0.0, ..d }, "df"),
        (RealizeOptions { df: f64::NAN, ..d }, "df"),
        (RealizeOptions { df: -1.0, ..d }, "df"),
        (RealizeOptions { df: 30.0, ..d }, "df"),
        (RealizeOptions { df: 1e-7, ..d }, "df"),
        (RealizeOptions { f_max: 0.0, ..d }, "f_max"),
        (
            RealizeOptions {
                f_max: f64::INFINITY,
                ..d
            },
            "f_max",
        ),
    ];
    for (opts, name) in cases {
        let e = Realization::new(&p, &opts).unwrap_err();
        assert_eq!(name_of(e.clone()), name, "{opts:?}: {e}");
        assert!(GeneratedRoad::new(&p, &opts).is_err() && Playback::new(&p, &opts).is_err());
    }
    // The speed moves the band above f_max.
    let fast = Params { v: 1e6, ..p };
    let e = Realization::new(&fast, &d).unwrap_err();
    assert_eq!(name_of(e.clone()), "v", "{e}");
    // Model parameters are validated by the core, which names them.
    for (field, value) in [("v", -1.0), ("l_op", 0.0), ("m_T", f64::NAN), ("L_min", -0.1)] {
        let mut q = p;
        q.set(field, value).unwrap();
        let e = Realization::new(&q, &d).unwrap_err();
        assert!(e.to_string().contains(field), "{field}: {e}");
    }
    // A grid that cannot hold the lines.
    let r = Realization::new(&p, &d).unwrap();
    assert_eq!(name_of(r.road_signal(0, 2048).unwrap_err()), "n");
    assert_eq!(name_of(r.road_signal(0, 16385).unwrap_err()), "n");
    assert_eq!(name_of(r.road_signal(6, 16384).unwrap_err()), "axle");
    assert_eq!(name_of(r.output_values(999, 16384).unwrap_err()), "output");
}
