//! The model and the seeded road lines together: the line coefficients of the road under each
//! axle and of every output, and their grids. All generation work of the other types is here.

use super::irfft::Synthesizer;
use super::lines::{RealizeOptions, RoadLines};
use super::periodic::PeriodicSignal;
use super::{RealizeError, SAMPLES_PER_CYCLE};
use crate::model::modal::{Modal, Transfer};
use crate::model::{Model, Params, NZETA};
use crate::C64;

/// Phasors e^{−iω_kθ} are advanced by recurrence and re-anchored exactly this often, so their
/// rounding never accumulates beyond ~1e-14.
const REANCHOR: usize = 256;

#[derive(Debug, Clone)]
pub struct Realization {
    model: Model,
    modal: Option<Modal>,
    lines: RoadLines,
    theta: [f64; NZETA],
}

impl Realization {
    /// Validates the parameters and options, draws the road lines, prepares the transfer.
    pub fn new(params: &Params, opts: &RealizeOptions) -> Result<Realization, RealizeError> {
        let lines = RoadLines::new(params, opts)?;
        let model = Model::new(params)?;
        let modal = Modal::new(&model.ss.A, &model.ss.B);
        Ok(Realization {
            model,
            modal,
            lines,
            theta: params.delays(),
        })
    }

    /// As [`Realization::new`], on a prepared model (its modal form is reused).
    pub fn from_prepared(
        prepared: &crate::prepared::PreparedModel,
        opts: &RealizeOptions,
    ) -> Result<Realization, RealizeError> {
        let params = &prepared.model.params;
        Ok(Realization {
            lines: RoadLines::new(params, opts)?,
            model: prepared.model.clone(),
            modal: prepared.modal.clone(),
            theta: params.delays(),
        })
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    pub fn lines(&self) -> &RoadLines {
        &self.lines
    }

    /// T = 1/df [s].
    pub fn period(&self) -> f64 {
        self.lines.period()
    }

    /// θ_1..θ_6 [s].
    pub fn delays(&self) -> [f64; NZETA] {
        self.theta
    }

    /// The default grid: the smallest power of two with ≥ SAMPLES_PER_CYCLE samples per
    /// period of the highest line (and ≥ 64).
    pub fn grid_size(&self) -> usize {
        (SAMPLES_PER_CYCLE * self.lines.k_max())
            .max(64)
            .next_power_of_two()
    }

    /// Checks a caller's grid size: even and above the Nyquist limit 2·K.
    pub fn check_grid(&self, n: usize) -> Result<(), RealizeError> {
        if n % 2 != 0 || n <= 2 * self.lines.k_max() {
            return Err(RealizeError::Option {
                name: "n",
                message: format!(
                    "grid of {n} samples must be even and > 2·K = {}",
                    2 * self.lines.k_max()
                ),
            });
        }
        Ok(())
    }

    fn check_output(&self, output: usize) -> Result<(), RealizeError> {
        if output >= self.model.outputs.len() {
            return Err(RealizeError::Option {
                name: "output",
                message: format!(
                    "index {output} is out of range (the model has {} outputs)",
                    self.model.outputs.len()
                ),
            });
        }
        Ok(())
    }

    /// Z_k·e^{−iω_kθ_axle}: the lines of ζ_axle(t) = ζ_1(t − θ_axle), axle = 0..5.
    pub fn road_coefficients(&self, axle: usize) -> Result<Vec<C64>, RealizeError> {
        let Some(&theta) = self.theta.get(axle) else {
            return Err(RealizeError::Option {
                name: "axle",
                message: format!("index {axle} is out of range 0..{NZETA}"),
            });
        };
        let d_omega = self.lines.d_omega();
        Ok(self
            .lines
            .coeffs()
            .iter()
            .enumerate()
            .map(|(k, z)| z * C64::from_polar(1.0, -(k as f64 * d_omega) * theta))
            .collect())
    }

    /// H_y(iω_k) = Σ_i G_i(iω_k)·e^{−iω_kθ_i}, eq. (57), on the lines k = 0..=K of output y.
    /// Lines without road amplitude are left 0 (they carry nothing).
    pub fn transmittance(&self, output: usize) -> Result<Vec<C64>, RealizeError> {
        self.check_output(output)?;
        let ss = &self.model.ss;
        let transfer = Transfer::new(
            self.modal.as_ref(),
            &ss.A,
            &ss.B,
            &ss.output(&self.model.outputs[output].row),
        );
        let d_omega = self.lines.d_omega();
        let step: [C64; NZETA] = self.theta.map(|t| C64::from_polar(1.0, -d_omega * t));
        let mut phasor = [C64::new(1.0, 0.0); NZETA];
        let mut h = Vec::with_capacity(self.lines.coeffs().len());
        for (k, z) in self.lines.coeffs().iter().enumerate() {
            let omega = k as f64 * d_omega;
            if k % REANCHOR == 0 {
                phasor = self.theta.map(|t| C64::from_polar(1.0, -omega * t));
            }
            let mut hk = C64::new(0.0, 0.0);
            if z.norm_sqr() > 0.0 {
                let g = transfer.eval(omega);
                for i in 0..NZETA {
                    hk += g[i] * phasor[i];
                }
                if !(hk.re.is_finite() && hk.im.is_finite()) {
                    return Err(RealizeError::Transmittance {
                        output: self.model.outputs[output].name.clone(),
                        omega,
                    });
                }
            }
            h.push(hk);
            for i in 0..NZETA {
                phasor[i] *= step[i];
            }
        }
        Ok(h)
    }

    /// H_y(iω_k)·Z_k: the lines of output y(t) = Re Σ_k H_y(iω_k)·Z_k·e^{iω_k t}.
    pub fn output_coefficients(&self, output: usize) -> Result<Vec<C64>, RealizeError> {
        let mut h = self.transmittance(output)?;
        for (hk, z) in h.iter_mut().zip(self.lines.coeffs()) {
            *hk *= z;
        }
        Ok(h)
    }

    /// FFT plans for an n-point grid (checked), to share between signals.
    pub fn synthesizer(&self, n: usize) -> Result<Synthesizer, RealizeError> {
        self.check_grid(n)?;
        Ok(Synthesizer::new(n))
    }

    /// ζ_axle with value and slope on an n-point grid.
    pub fn road_signal(&self, axle: usize, n: usize) -> Result<PeriodicSignal, RealizeError> {
        let mut synth = self.synthesizer(n)?;
        Ok(PeriodicSignal::from_lines(
            &self.road_coefficients(axle)?,
            self.period(),
            &mut synth,
        ))
    }

    /// Output y with value and slope on an n-point grid.
    pub fn output_signal(&self, output: usize, n: usize) -> Result<PeriodicSignal, RealizeError> {
        self.output_signals(&[output], n).map(|mut v| v.remove(0))
    }

    /// ζ_1..ζ_6 on an n-point grid, sharing one FFT plan.
    pub fn road_signals(&self, n: usize) -> Result<Vec<PeriodicSignal>, RealizeError> {
        let mut synth = self.synthesizer(n)?;
        (0..NZETA)
            .map(|i| {
                Ok(PeriodicSignal::from_lines(
                    &self.road_coefficients(i)?,
                    self.period(),
                    &mut synth,
                ))
            })
            .collect()
    }

    /// The given outputs on an n-point grid, sharing one FFT plan.
    pub fn output_signals(&self, outputs: &[usize], n: usize) -> Result<Vec<PeriodicSignal>, RealizeError> {
        let mut synth = self.synthesizer(n)?;
        outputs
            .iter()
            .map(|&i| {
                Ok(PeriodicSignal::from_lines(
                    &self.output_coefficients(i)?,
                    self.period(),
                    &mut synth,
                ))
            })
            .collect()
    }

    /// Output y on the grid t_j = j·T/n only (one real inverse FFT, [`Synthesizer::values`]).
    pub fn output_values(&self, output: usize, n: usize) -> Result<Vec<f64>, RealizeError> {
        let mut synth = self.synthesizer(n)?;
        Ok(synth.values(&self.output_coefficients(output)?))
    }
}
