//! One prepared model per parameter set: the model's matrices, one real Schur decomposition of
//! A (its eigenvalues) and the modal form built from it, shared by the spectral analysis
//! (`Spectral::from_prepared`), the realizations of the generated road
//! (`Realization::from_prepared`) and the integrator (`Simulator::new_prepared`, whose modal
//! basis starts from the same eigenvalues). Building each from the parameters instead runs
//! `Model::new` and the Schur decomposition once per consumer; the results are the same bit for
//! bit (the same deterministic computation on the same matrix), only computed once.

use crate::model::modal::{schur_poles, Modal};
use crate::model::{Model, ModelError, Params};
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
