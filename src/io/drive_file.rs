//! The rig drive file of `kingpin realize`: t, ζ_1, F and F_total = F_stat + F as CSV (SI).
#![allow(non_snake_case)]

use crate::model::{Params, F_INDEX};
use crate::realize::lines::RealizeOptions;
use crate::realize::periodic::PeriodicSignal;
use crate::realize::realization::Realization;
use crate::realize::RealizeError;
use std::io::Write;

/// The CSV header, exactly.
pub const HEADER: &str = "t,zeta_1,F,F_total";

/// Most rows a drive file may have (≈ 50 GB of CSV).
pub const MAX_ROWS: u64 = 1_000_000_000;

/// A realization of ζ_1 and F sampled every dt over [0, duration).
#[derive(Debug, Clone)]
pub struct DriveFile {
    pub opts: RealizeOptions,
    pub duration: f64,
    pub dt: f64,
    pub F_stat: f64,
    road: PeriodicSignal,
    force: PeriodicSignal,
}

impl DriveFile {
    /// The line spacing for a file of `duration`: a duration longer than 1/df refines df to
    /// 1/duration so that the load does not repeat within the file.
    pub fn refined_df(df: f64, duration: f64) -> f64 {
        if duration * df > 1.0 {
            1.0 / duration
        } else {
            df
        }
    }

    /// `duration` None: one period 1/df. `opts.df` is refined by [`Self::refined_df`].
    pub fn new(
        params: &Params,
        opts: &RealizeOptions,
        duration: Option<f64>,
        dt: f64,
    ) -> Result<DriveFile, RealizeError> {
        let (opts, duration) = Self::checked(opts, duration, dt)?;
        let r = Realization::new(params, &opts)?;
        let n = r.grid_size();
        let road = r.road_signal(0, n)?;
        let force = r.output_signal(F_INDEX, n)?;
        Ok(DriveFile {
            opts,
            duration,
            dt,
            F_stat: r.model().statics.F_stat,
            road,
            force,
        })
    }

    /// The checks of a drive file's options, duration and step (shared by every drive-file
    /// format): the options with df refined for the duration, and the duration.
    pub fn checked(
        opts: &RealizeOptions,
        duration: Option<f64>,
        dt: f64,
    ) -> Result<(RealizeOptions, f64), RealizeError> {
        let bad = |name, message: String| Err(RealizeError::Option { name, message });
        // The line count check of opts validates f_max and df before they are used here.
        opts.line_count()?;
        let duration = duration.unwrap_or(1.0 / opts.df);
        if !(duration.is_finite() && duration > 0.0) {
            return bad("duration", format!("{duration} s must be a finite number > 0"));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return bad("dt", format!("{dt} s must be a finite number > 0"));
        }
        let nyquist_dt = 0.5 / opts.f_max;
        if dt > nyquist_dt {
            return bad(
                "dt",
                format!("{dt} s is coarser than 1/(2·f_max) = {nyquist_dt} s: the file would alias the band up to f_max = {} Hz", opts.f_max),
            );
        }
        if dt > duration {
            return bad("dt", format!("{dt} s is longer than the duration {duration} s"));
        }
        let rows = Self::row_count(duration, dt) as f64;
        if rows > MAX_ROWS as f64 {
            return bad(
                "dt",
                format!("{dt} s over {duration} s gives {rows} rows, more than {MAX_ROWS}"),
            );
        }
        let opts = RealizeOptions {
            df: Self::refined_df(opts.df, duration),
            ..*opts
        };
        Ok((opts, duration))
    }

    /// Rows t_j = j·dt < duration.
    pub fn rows(&self) -> u64 {
        Self::row_count(self.duration, self.dt)
    }

    /// The rows t_j = j·dt < duration of a file of `duration` and `dt` (checked ones).
    pub fn row_count(duration: f64, dt: f64) -> u64 {
        (duration / dt - 1e-9).ceil() as u64
    }

    /// The most bytes of a CSV row of a file of `duration` ([`Self::write_csv_row`]): t with
    /// its integer digits and 9 decimals, three numbers of 10 significant digits in scientific
    /// notation (at most `-1.234567890e-308`), the commas and the line end.
    pub fn csv_row_bytes(duration: f64) -> u64 {
        let int_digits = format!("{:.0}", duration.abs().ceil()).len() as u64;
        int_digits + 10 + 3 * (1 + 17) + 1
    }

    /// Writes CSV row j: `t,zeta_1,F,F_total` (t to 9 decimals, the others to 10 significant
    /// digits).
    pub fn write_csv_row<W: Write + ?Sized>(&self, w: &mut W, j: u64) -> std::io::Result<()> {
        let [t, zeta, F, F_total] = self.row(j);
        writeln!(w, "{t:.9},{zeta:.9e},{F:.9e},{F_total:.9e}")
    }

    /// (t, ζ_1, F, F_total) of row j.
    pub fn row(&self, j: u64) -> [f64; 4] {
        let t = j as f64 * self.dt;
        let F = self.force.eval(t).0;
        [t, self.road.eval(t).0, F, self.F_stat + F]
    }

    /// Writes header and rows; `progress(rows_done, rows_total)` is called every 2^16 rows and
    /// at the end. Every write error is returned (the caller must not keep a partial file).
    pub fn write_csv<W: Write>(&self, mut w: W, mut progress: impl FnMut(u64, u64)) -> std::io::Result<()> {
        let total = self.rows();
        writeln!(w, "{HEADER}")?;
        for j in 0..total {
            self.write_csv_row(&mut w, j)?;
            if (j + 1) % (1 << 16) == 0 {
                progress(j + 1, total);
            }
        }
        w.flush()?;
        progress(total, total);
        Ok(())
    }
}
