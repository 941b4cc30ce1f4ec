//! The generated road under each axle, for the time-domain integrator (`road_source` 3).

use super::lines::RealizeOptions;
use super::periodic::PeriodicSignal;
use super::realization::Realization;
use super::RealizeError;
use crate::model::Params;
use crate::road::RoadSignal;

/// ζ_i(t) = ζ_1(t − θ_i) and dζ_i/dt for the six axles, each on its own grid generated with the
/// exact phase delay e^{−iω_kθ_i}. Built once; `sample` never allocates.
#[derive(Debug, Clone)]
pub struct GeneratedRoad {
    axles: Vec<PeriodicSignal>,
    /// The highest line K·df [Hz].
    f_top: f64,
}

impl GeneratedRoad {
    /// From the parameters (road, l_op, v, geometry) and the options (f_max, df, seed).
    pub fn new(params: &Params, opts: &RealizeOptions) -> Result<GeneratedRoad, RealizeError> {
        Self::from_realization(&Realization::new(params, opts)?)
    }

    /// Shares the realization with a [`super::Playback`] of the same road.
    pub fn from_realization(r: &Realization) -> Result<GeneratedRoad, RealizeError> {
        let n = r.grid_size();
        let axles = r.road_signals(n)?;
        let f_top = r.lines().k_max() as f64 * r.lines().opts.df;
        Ok(GeneratedRoad { axles, f_top })
    }

    /// The realization's period 1/df [s].
    pub fn period(&self) -> f64 {
        self.axles[0].period()
    }

    pub fn axle(&self, axle: usize) -> Option<&PeriodicSignal> {
        self.axles.get(axle)
    }
}

impl RoadSignal for GeneratedRoad {
    /// (ζ_axle(t) [m], dζ_axle/dt [m/s]); NaN for an axle index outside 0..6.
    fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
        match self.axles.get(axle) {
            Some(s) => s.eval(t),
            None => (f64::NAN, f64::NAN),
        }
    }

    fn top_frequency(&self) -> Option<f64> {
        Some(self.f_top)
    }
}
