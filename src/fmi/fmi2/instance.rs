//! FMI 2.0's own part of an instance: the [`Standard`] rules and names (§4.2.4: a failed
//! integration or restore enters Error; a refused call changes nothing), fmi2SetupExperiment,
//! the input derivatives and the status of the last step. Everything else is the shared
//! [`adapter::instance::Instance`]. Safe code; the C ABI in `exports.rs` only converts
//! pointers and calls these methods.
#![allow(non_snake_case)]

use super::state_machine::State;
use crate::fmi::adapter::{self, Standard};
use crate::fmi::slave::{Edition, Log, LogSink, Status};
use crate::fmi::variables::VarType;

pub use crate::fmi::slave::Result;

/// FMI 2's names for what the slave's messages mention.
pub const FMI2: Edition = Edition {
    exit_initialization_mode: "fmi2ExitInitializationMode",
    type_name: |t| match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    },
    input_derivatives: true,
};

/// FMI 2.0 Co-Simulation.
pub struct Fmi2;

impl Standard for Fmi2 {
    type State = State;
    const NAMES: &'static Edition = &FMI2;
    const NEW_LOG: fn(Box<dyn LogSink>, bool) -> Log = Log::new;
    const INSTANTIATED: State = State::Instantiated;
    const INITIALIZATION_MODE: State = State::InitializationMode;
    const AFTER_INITIALIZATION: State = State::StepComplete;
    const TERMINATED: State = State::Terminated;
    const AFTER_ERROR: Option<State> = None;
    const AFTER_FAILURE: Option<State> = Some(State::Error);
    const AFTER_PANIC: State = State::Error;
    const AFTER_PANIC_TEXT: &'static str = "the instance is unusable";
    const FMU_STATE: &'static str = "FMUstate";
    const SERIALIZED_SIZE_FUNCTION: &'static str = "fmi2SerializedFMUstateSize";
}

pub type Instance = adapter::instance::Instance<Fmi2>;

impl Instance {
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        self.slave.setup_experiment(start_time, stop_time)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        self.set_state(State::InitializationMode);
        Ok(())
    }

    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<()> {
        self.slave.set_real_input_derivatives(vrs, orders, values)
    }

    /// fmi2DoStep; a failed integration enters the Error state.
    pub fn do_step(&mut self, t_c: f64, h: f64) -> Result<Status> {
        let r = self.slave.do_step(t_c, h);
        if let Err(e) = &r {
            self.note_failure(e);
        }
        r
    }

    pub fn last_step_status(&self) -> Status {
        self.slave.last_step_status()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables;
    use std::cell::RefCell;
    use std::rc::Rc;

    #[derive(Clone, Default)]
    struct Rec(Rc<RefCell<Vec<(Status, String, String)>>>);
    impl LogSink for Rec {
        fn emit(&self, status: Status, category: &str, message: &str) {
            self.0
                .borrow_mut()
                .push((status, category.into(), message.into()));
        }
    }

    fn vr(name: &str) -> u32 {
        variables::table().iter().find(|v| v.name == name).unwrap().vr
    }

    fn initialized(source: i32) -> Instance {
        let mut i = Instance::new("t", Box::new(Rec::default()), false);
        i.set_integer(&[vr("road_source")], &[source]).unwrap();
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    #[test]
    fn table_is_sorted_by_value_reference() {
        let t = variables::table();
        assert!(t.windows(2).all(|w| w[0].vr < w[1].vr));
    }

    #[test]
    fn bad_parameter_values_are_rejected_with_their_name() {
        let mut i = Instance::new("t", Box::new(Rec::default()), false);
        let e = i.set_real(&[vr("m_S")], &[-1.0]).unwrap_err();
        assert!(
            e.message.contains("m_S") && e.message.contains("> 0"),
            "{}",
            e.message
        );
        let e = i.set_real(&[vr("c_1")], &[f64::NAN]).unwrap_err();
        assert!(e.message.contains("c_1"), "{}", e.message);
        let e = i.set_integer(&[vr("road_class")], &[9]).unwrap_err();
        assert!(e.message.contains("road_class"), "{}", e.message);
        let e = i.set_real(&[vr("F")], &[1.0]).unwrap_err();
        assert!(e.message.contains("causality output"), "{}", e.message);
        let e = i.set_real(&[vr("road_source")], &[1.0]).unwrap_err();
        assert!(e.message.contains("Integer"), "{}", e.message);
        // Cross-checks run at fmi2ExitInitializationMode, which stays in InitializationMode.
        i.set_real(&[vr("L_min"), vr("L_max")], &[5.0, 1.0]).unwrap();
        i.enter_initialization_mode().unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        assert!(e.message.contains("L_min"), "{}", e.message);
        assert_eq!(i.state(), State::InitializationMode);
    }

    #[test]
    fn generator_runs_in_both_modes_and_playback_needs_the_generator() {
        for mode in [1, 2] {
            let mut i = Instance::new("t", Box::new(Rec::default()), false);
            i.set_integer(&[vr("road_source"), vr("mode")], &[3, mode])
                .unwrap();
            i.enter_initialization_mode().unwrap();
            i.exit_initialization_mode().unwrap();
            i.do_step(0.0, 0.5).unwrap();
            let mut f = [0.0];
            i.get_real(&[vr("F")], &mut f).unwrap();
            assert!(f[0].is_finite() && f[0] != 0.0, "mode {mode}: F = {}", f[0]);
        }
        let mut i = Instance::new("t", Box::new(Rec::default()), false);
        i.set_integer(&[vr("mode")], &[2]).unwrap();
        i.enter_initialization_mode().unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        assert!(
            e.message.contains("mode = 2") && e.message.contains("road_source = 3"),
            "{}",
            e.message
        );
    }

    #[test]
    fn do_step_checks_time_and_step_size() {
        let mut i = initialized(1);
        assert!(i
            .do_step(0.0, 0.0)
            .unwrap_err()
            .message
            .contains("communicationStepSize"));
        assert!(i.do_step(0.0, -1e-3).is_err());
        assert!(i.do_step(0.0, f64::NAN).is_err());
        assert!(i
            .do_step(0.5, 1e-3)
            .unwrap_err()
            .message
            .contains("currentCommunicationPoint"));
        i.do_step(1e-12 * 0.5, 1e-3).unwrap(); // rounding noise is tolerated
        assert_eq!(i.time(), 1e-12 * 0.5 + 1e-3); // the master's clock is adopted
    }

    #[test]
    fn fixed_parameters_cannot_change_after_initialization() {
        let mut i = initialized(1);
        let e = i.set_real(&[vr("v")], &[10.0]).unwrap_err();
        assert!(e.message.contains("fixed"), "{}", e.message);
        i.set_real(&[vr("zeta_1")], &[0.01]).unwrap();
    }

    #[test]
    fn input_derivatives_only_for_inputs_and_order_1() {
        let mut i = initialized(1);
        assert!(i
            .set_real_input_derivatives(&[vr("zeta_2")], &[2], &[1.0])
            .unwrap_err()
            .message
            .contains("order 2"));
        assert!(i.set_real_input_derivatives(&[vr("F")], &[1], &[1.0]).is_err());
        i.set_real_input_derivatives(&[vr("zeta_2")], &[1], &[0.5])
            .unwrap();
        i.do_step(0.0, 0.1).unwrap();
        let mut z = [0.0];
        i.get_real(&[vr("zeta_2")], &mut z).unwrap();
        assert_eq!(z[0], 0.05); // the input at the end of the hold
    }

    #[test]
    fn debug_logging_categories() {
        let rec = Rec::default();
        let mut i = Instance::new("t", Box::new(rec.clone()), false);
        assert!(i
            .set_debug_logging(true, &[Some("logFoo")])
            .unwrap_err()
            .message
            .contains("logFoo"));
        assert!(i.set_debug_logging(true, &[None]).is_err());
        i.log(Status::Ok, "logCalls", "hidden");
        i.set_debug_logging(true, &[Some("logCalls")]).unwrap();
        i.log(Status::Ok, "logCalls", "shown");
        i.set_debug_logging(false, &[Some("logStatusError")]).unwrap();
        i.log_error("hidden error");
        let msgs: Vec<String> = rec.0.borrow().iter().map(|m| m.2.clone()).collect();
        assert_eq!(msgs, vec!["shown".to_string()]);
    }

    #[test]
    fn illegal_call_sequence_names_function_and_state() {
        let i = Instance::new("t", Box::new(Rec::default()), false);
        let e = i
            .check_state(crate::fmi::fmi2::state_machine::mask::DO_STEP)
            .unwrap_err()
            .render("fmi2DoStep");
        assert!(
            e.contains("fmi2DoStep") && e.contains("Illegal call sequence") && e.contains("Instantiated"),
            "{e}"
        );
    }
}
