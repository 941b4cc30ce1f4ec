//! The 9-DOF pitch-plane model of the tractor-semitrailer (section 3.2, eqs. 3–37, 58–61, 71–73).
#![allow(non_snake_case)]

pub mod assembly;
pub mod kinematics;
pub mod modal;
pub mod modes;
pub mod nonlinear;
pub mod outputs;
pub mod params;
pub mod stability;
pub mod state_space;
pub mod statics;

pub use assembly::Matrices;
pub use kinematics::{Kinematics, NQ, NZETA};
pub use nonlinear::Nonlinear;
pub use outputs::{Output, OutputRow, F_INDEX};
pub use params::{ParamError, Params, Preset, Road};
pub use state_space::{StateOutput, StateSpace, NX};

/// Why a validated parameter set still gives no usable model.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    Param(ParamError),
    /// M or K is not positive definite (should not happen for validated parameters).
    NotPositiveDefinite(&'static str),
    /// An eigenvalue iteration did not converge within [`MAX_EIGEN_ITERATIONS`]: the
    /// parameters are valid one by one but numerically absurd together.
    NoConvergence(&'static str),
    /// A pole with Re >= 0: the stability rule of [`stability`].
    Unstable(stability::Unstable),
}

/// Iteration cap for nalgebra's eigenvalue solvers. Their default (0) iterates forever when the
/// QR iteration cannot converge, as for a 1e-137 kg axle mass (found by the FMI fuzzer); the
/// paper's parameter sets need well under 100 iterations.
pub const MAX_EIGEN_ITERATIONS: usize = 10_000;

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::Param(e) => e.fmt(f),
            ModelError::NoConvergence(what) => write!(
                f,
                "the eigenvalues of {what} do not converge: the parameters are numerically out of range (a mass, stiffness or length many orders of magnitude off?)"
            ),
            ModelError::NotPositiveDefinite(which) => {
                write!(f, "matrix {which} is not positive definite for these parameters")
            }
            ModelError::Unstable(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        ModelError::Param(e)
    }
}

/// A prepared model: everything that depends on the parameters only, computed once.
///
/// The default parameters (section 4.1, with the corrected trailer tire stiffness) give the
/// paper's natural frequencies, eq. (74):
///
/// ```
/// use kingpin::model::{Model, Params};
///
/// let model = Model::new(&Params::default())?;
/// let f = model.natural_frequencies(); // Hz, ascending
/// let eq_74 = [1.28, 1.62, 1.95, 11.01, 11.02, 11.04, 11.04, 11.05, 12.29];
/// for (fi, printed) in f.iter().zip(eq_74) {
///     assert_eq!((fi * 100.0).round() / 100.0, printed);
/// }
/// # Ok::<(), kingpin::model::ModelError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Model {
    pub params: Params,
    pub kin: Kinematics,
    pub mats: Matrices,
    pub ss: StateSpace,
    pub statics: statics::Statics,
    pub outputs: Vec<Output>,
}

impl Model {
    pub fn new(params: &Params) -> Result<Model, ModelError> {
        params.validate()?;
        let kin = Kinematics::new(params);
        let mats = Matrices::assemble(params, &kin);
        let ss = StateSpace::new(&mats).ok_or(ModelError::NotPositiveDefinite("M"))?;
        let statics = statics::solve(params, &kin, &mats).ok_or(ModelError::NotPositiveDefinite("K"))?;
        let outputs = outputs::output_table(params, &kin);
        // Checked once here so that `natural_frequencies` cannot fail later.
        modes::natural_frequencies(&mats).ok_or(ModelError::NoConvergence("K - w^2 M"))?;
        Ok(Model {
            params: *params,
            kin,
            mats,
            ss,
            statics,
            outputs,
        })
    }

    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|o| o.name == name)
    }

    /// Static tire loads N0_i = k_1i·(−z_1i,s) [N] from the statics (ζ = 0); their sum is the
    /// total weight.
    pub fn static_tire_loads(&self) -> [f64; NZETA] {
        let k = self.params.k_tire();
        std::array::from_fn(|i| -k[i] * self.statics.q_s[kinematics::q::AXLE + i])
    }

    /// Natural frequencies f_1..f_9 [Hz], eqs. (71)–(73), ascending.
    pub fn natural_frequencies(&self) -> [f64; NQ] {
        modes::natural_frequencies(&self.mats).expect("M is positive definite after Model::new")
    }
}
