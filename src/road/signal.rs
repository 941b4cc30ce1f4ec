//! A road as a function of time that the integrator samples itself (road_source 3): the road
//! under each axle, ζ_i(t). The generated roads of `realize/` (streaming, periodic) and a
//! measured profile driven at a speed (`drive`, a layer above) implement it.

/// The road under the six axles as signals of time, ζ_i(t), that the integrator samples itself
/// (road_source 3).
pub trait RoadSignal: Send {
    /// ζ_i(t) and dζ_i/dt(t) for axle i = 0..5. Must not allocate.
    fn sample(&self, axle: usize, t: f64) -> (f64, f64);

    /// Called before `sample` at times up to t, in increasing order: a streaming road
    /// synthesizes ahead here. Must not allocate.
    fn advance(&mut self, _t: f64) {}

    /// Repositions at t (start, FMU-state restore): `sample` must then give at t what a
    /// road that advanced there gives. Must not allocate.
    fn seek(&mut self, _t: f64) {}

    /// The highest frequency in the road [Hz]: it sets the integrator's substeps. None:
    /// no substeps (a communication step is one step).
    fn top_frequency(&self) -> Option<f64> {
        None
    }
}
