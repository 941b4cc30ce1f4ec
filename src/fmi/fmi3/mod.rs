//! The FMI 3.0 Co-Simulation adapter (no event mode): the C ABI ([`exports`]), the state
//! machine of FMI 3.0 §2.3/§4.2 ([`state_machine`]) and its rules and names in messages
//! ([`instance::Fmi3`], [`instance::FMI3`]). The instance, guard and FMU-state handling are
//! shared with `fmi2/` (`crate::fmi::adapter`); everything else is the version-neutral slave
//! (`crate::fmi::slave`).

#[allow(unsafe_code)]
pub mod exports;
pub mod instance;
pub mod state_machine;

use crate::fmi::variables::VarType;

/// Value reference of the independent variable `time` (FMI 3.0 requires one; no other
/// variable uses 0). The model description (tools/src/fmi3_xml.rs) declares it.
pub const TIME_VR: u32 = 0;

/// The FMI 3 type name of a table type.
pub fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}
