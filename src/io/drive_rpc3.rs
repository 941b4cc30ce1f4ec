//! The rig drive file as RPC III ([`super::rpc3`]): the road under each axle ζ_1..ζ_6 and the
//! kingpin force F, F_total = F_stat + F, on the same rows t_j = j·dt as the CSV drive file
//! ([`super::drive_file::DriveFile`], same checks, same realization: ζ_1, F and F_total are the
//! CSV's columns). ζ_2..ζ_6 are ζ_1 delayed by θ_k, applied exactly as phase factors on the
//! lines ([`Realization::road_coefficients`]).
#![allow(non_snake_case)]

use super::drive_file::DriveFile;
use super::rpc3::{self, ChannelInfo, Rpc3Error, WriteOptions};
use crate::model::{Params, F_INDEX, NZETA};
use crate::realize::lines::RealizeOptions;
use crate::realize::periodic::PeriodicSignal;
use crate::realize::realization::Realization;
use crate::realize::RealizeError;
use std::path::Path;

/// The channels, in file order: `DESC.CHAN_n` and `UNITS.CHAN_n`.
pub const CHANNELS: [(&str, &str); NZETA + 2] = [
    ("zeta_1", "m"),
    ("zeta_2", "m"),
    ("zeta_3", "m"),
    ("zeta_4", "m"),
    ("zeta_5", "m"),
    ("zeta_6", "m"),
    ("F", "N"),
    ("F_total", "N"),
];

/// A realization of ζ_1..ζ_6, F and F_total sampled every dt over [0, duration).
#[derive(Debug, Clone)]
pub struct DriveRpc3 {
    pub opts: RealizeOptions,
    pub duration: f64,
    pub dt: f64,
    pub F_stat: f64,
    roads: Vec<PeriodicSignal>,
    force: PeriodicSignal,
}

impl DriveRpc3 {
    /// The arguments and their checks are those of [`DriveFile::new`].
    pub fn new(
        params: &Params,
        opts: &RealizeOptions,
        duration: Option<f64>,
        dt: f64,
    ) -> Result<DriveRpc3, RealizeError> {
        let (opts, duration) = DriveFile::checked(opts, duration, dt)?;
        let r = Realization::new(params, &opts)?;
        let n = r.grid_size();
        let roads = r.road_signals(n)?;
        let force = r.output_signal(F_INDEX, n)?;
        Ok(DriveRpc3 {
            opts,
            duration,
            dt,
            F_stat: r.model().statics.F_stat,
            roads,
            force,
        })
    }

    /// Rows t_j = j·dt < duration (as the CSV).
    pub fn rows(&self) -> u64 {
        DriveFile::row_count(self.duration, self.dt)
    }

    /// ζ_1..ζ_6, F, F_total of row j (the order of [`CHANNELS`]).
    pub fn row(&self, j: u64) -> [f64; NZETA + 2] {
        let t = j as f64 * self.dt;
        let mut out = [0.0; NZETA + 2];
        for (o, road) in out.iter_mut().zip(&self.roads) {
            *o = road.eval(t).0;
        }
        let F = self.force.eval(t).0;
        out[NZETA] = F;
        out[NZETA + 1] = self.F_stat + F;
        out
    }

    /// The channel list of [`CHANNELS`].
    pub fn channel_info() -> Vec<ChannelInfo> {
        CHANNELS.iter().map(|(n, u)| ChannelInfo::new(n, u)).collect()
    }

    /// Writes the RPC III file atomically (`path.partial`, then rename; nothing is left on an
    /// error). `progress(done, total)` as in [`rpc3::write`] (total = 2 × rows: the peak pass
    /// and the writing pass).
    pub fn write_file(
        &self,
        path: &Path,
        opts: &WriteOptions,
        progress: impl FnMut(u64, u64),
    ) -> Result<(), Rpc3Error> {
        rpc3::write_file(
            path,
            self.dt,
            &Self::channel_info(),
            self.rows(),
            opts,
            |j, row| row.copy_from_slice(&self.row(j)),
            progress,
        )
    }
}
