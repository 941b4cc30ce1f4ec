//! Progress of a long job on stderr, the same for every command (docs/cli.md, "Conventions"):
//! on a terminal a live bar (indicatif); otherwise, e.g. in a log file, one line per 10 % of
//! the work and no carriage return. Counts are in the job's own unit (rows of a CSV file,
//! points of an RPC III file), per pass where the job makes two (RPC III finds each channel's
//! peak before it writes). Jobs of fewer than [`MIN_UNITS`] units show nothing.
use crate::numbers::count_text;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::{IsTerminal, Write};

/// The smallest job that reports progress (about a second of work at the fastest).
pub const MIN_UNITS: u64 = 1 << 20;

enum Sink {
    Off,
    Bar(ProgressBar),
    Lines(Box<dyn Write>),
}

/// The progress of `passes` passes over `units` units each.
pub struct Progress {
    sink: Sink,
    command: String,
    unit: String,
    units: u64,
    passes: u64,
    /// The next tenth of the whole work to report (line mode).
    next_tenth: u64,
}

impl Progress {
    /// Progress on stderr: a bar on a terminal, else lines; off for a job under [`MIN_UNITS`].
    pub fn new(command: &str, unit: &str, units: u64, passes: u64) -> Progress {
        let sink = if units < MIN_UNITS {
            Sink::Off
        } else if std::io::stderr().is_terminal() {
            Sink::Bar(bar(command, units * passes))
        } else {
            Sink::Lines(Box::new(std::io::stderr()))
        };
        Progress::with_sink(sink, command, unit, units, passes)
    }

    /// Line mode into `w`, whatever the size of the job (for tests).
    pub fn lines_into(w: Box<dyn Write>, command: &str, unit: &str, units: u64, passes: u64) -> Progress {
        Progress::with_sink(Sink::Lines(w), command, unit, units, passes)
    }

    fn with_sink(sink: Sink, command: &str, unit: &str, units: u64, passes: u64) -> Progress {
        Progress {
            sink,
            command: command.to_string(),
            unit: unit.to_string(),
            units,
            passes: passes.max(1),
            next_tenth: 1,
        }
    }

    /// `done` units of the whole work (0 ..= passes × units) are done.
    pub fn update(&mut self, done: u64) {
        let total = self.units * self.passes;
        let done = done.min(total);
        let text = self.count(done);
        match &mut self.sink {
            Sink::Off => {}
            Sink::Bar(b) => {
                b.set_position(done);
                b.set_message(text);
            }
            Sink::Lines(w) => {
                let tenth = (10 * done).checked_div(total).unwrap_or(10);
                if tenth >= self.next_tenth {
                    let _ = writeln!(w, "kingpin {}: {:3} % ({text})", self.command, 10 * tenth);
                    self.next_tenth = tenth + 1;
                }
            }
        }
    }

    /// The count of the pass that `done` is in: "pass 1 of 2: 524 288 of 3 600 000 points".
    fn count(&self, done: u64) -> String {
        let units = self.units.max(1);
        let pass = (done / units + 1).min(self.passes);
        let in_pass = done - (pass - 1) * units;
        let count = format!(
            "{} of {} {}",
            count_text(in_pass),
            count_text(self.units),
            self.unit
        );
        if self.passes > 1 {
            format!("pass {pass} of {}: {count}", self.passes)
        } else {
            count
        }
    }

    /// The job is complete: the bar stays at 100 %, the lines end at 100 %.
    pub fn finish(mut self) {
        self.update(self.units * self.passes);
        if let Sink::Bar(b) = &self.sink {
            b.finish();
        }
    }
}

fn bar(command: &str, total: u64) -> ProgressBar {
    let b = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template(&format!(
        "kingpin {command}: [{{bar:30}}] {{percent:>3}} % ({{msg}}), {{eta}} left"
    ))
    .expect("the template is valid")
    .progress_chars("=> ");
    b.set_style(style);
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    #[derive(Clone, Default)]
    struct Shared(Arc<Mutex<Vec<u8>>>);
    impl Write for Shared {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    fn run(units: u64, passes: u64, step: u64) -> String {
        let out = Shared::default();
        let mut p = Progress::lines_into(Box::new(out.clone()), "realize", "points", units, passes);
        let mut done = 0;
        while done < units * passes {
            done = (done + step).min(units * passes);
            p.update(done);
        }
        p.finish();
        let text = String::from_utf8(out.0.lock().unwrap().clone()).unwrap();
        text
    }

    #[test]
    fn a_log_gets_one_line_per_ten_percent_and_no_carriage_return() {
        let text = run(3_600_000, 1, 1 << 16);
        assert!(!text.contains('\r'), "{text:?}");
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 10, "{text}");
        assert_eq!(lines[0], "kingpin realize:  10 % (393 216 of 3 600 000 points)");
        assert_eq!(lines[9], "kingpin realize: 100 % (3 600 000 of 3 600 000 points)");
    }

    #[test]
    fn two_passes_count_the_points_of_each_pass_not_twice_the_file() {
        let text = run(3_600_000, 2, 1 << 16);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 10, "{text}");
        assert!(
            lines[3].starts_with("kingpin realize:  40 % (pass 1 of 2: "),
            "{}",
            lines[3]
        );
        assert!(
            lines[5].starts_with("kingpin realize:  60 % (pass 2 of 2: "),
            "{}",
            lines[5]
        );
        assert_eq!(
            lines[9],
            "kingpin realize: 100 % (pass 2 of 2: 3 600 000 of 3 600 000 points)"
        );
        assert!(!text.contains("7 200 000"), "{text}");
    }

    #[test]
    fn a_coarse_update_reports_each_tenth_once() {
        let text = run(2_000_000, 1, 700_000);
        let pcts: Vec<&str> = text.lines().map(|l| &l[17..21]).collect();
        assert_eq!(pcts, [" 30 ", " 70 ", "100 "], "{text}");
    }

    #[test]
    fn a_short_job_is_silent() {
        let p = Progress::new("simulate", "rows", MIN_UNITS - 1, 1);
        assert!(matches!(p.sink, Sink::Off));
    }
}
