//! One prepared model per parameter set: the model's matrices, one real Schur decomposition of
//! A (its eigenvalues) and the modal form built from it, shared by the spectral analysis
//! (`Spectral::from_prepared`), the realizations of the generated road
//! (`Realization::from_prepared`) and the integrator (`Simulator::builder_prepared`, whose
//! modal basis starts from the same eigenvalues). Building each from the parameters instead runs
//! `Model::new` and the Schur decomposition once per consumer; the results are the same bit for
//! bit (the same deterministic computation on the same matrix), only computed once.

use crate::model::modal::{schur_poles, Modal};
use crate::model::{stability, Model, ModelError, Params};
use crate::C64;

#[derive(Debug, Clone)]
pub struct PreparedModel {
    pub model: Model,
    /// The eigenvalues of A from one bounded real Schur decomposition; None when it did not
    /// converge (the consumers then take their dense paths or refuse, as without it).
    pub poles: Option<Vec<C64>>,
    /// The pole–residue form of (A, B) from those eigenvalues (None: defective A, dense path).
    pub modal: Option<Modal>,
}

impl PreparedModel {
    pub fn new(params: &Params) -> Result<PreparedModel, ModelError> {
        Ok(PreparedModel::from_model(Model::new(params)?))
    }

    pub fn from_model(model: Model) -> PreparedModel {
        let poles = schur_poles(&model.ss.A);
        let modal = poles
            .as_deref()
            .and_then(|p| Modal::from_poles(&model.ss.A, &model.ss.B, p));
        PreparedModel { model, poles, modal }
    }
}

impl PreparedModel {
    /// The stability rule on this model's poles. `base` (a parameter set and its name, e.g.
    /// the preset a vehicle file is based on, or the FMU's default start values) makes the
    /// message name the parameters that changed from it. Poles that did not converge are an
    /// error too: stability cannot be shown.
    pub fn check_stable(&self, base: Option<(&Params, &str)>) -> Result<(), ModelError> {
        let poles = self
            .poles
            .as_deref()
            .ok_or(ModelError::NoConvergence("the state matrix A"))?;
        stability::check(poles, self.model.ss.A.norm()).map_err(|mut e| {
            if let Some((base, name)) = base {
                e.changed = stability::changed_model_parameters(&self.model.params, base);
                e.base = Some(name.to_string());
            }
            ModelError::Unstable(e)
        })
    }
}
