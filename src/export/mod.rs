//! The FMUs invsim exports, as components of the FMI runtime (src/fmi) with their variable
//! tables: NpsAuv (forward_fmu.rs, the forward component of both vehicles), Remus100
//! (remus_fmu.rs), NpsAuvInverse of a case (inverse_fmu.rs, with its table in
//! inverse_table.rs and its state bytes in inverse_state.rs), the inverse FMU of a plant case
//! (plant_inverse_fmu.rs, plant_table.rs), a trivial benchmark reference (trivial_fmu.rs), and
//! the variable rows they share (tables.rs). Both C APIs serve every one of them.

pub mod catalogue;
pub mod forward_fmu;
pub mod inverse_fmu;
pub mod inverse_state;
pub mod inverse_table;
pub mod inverse_vehicle;
pub mod plant_inverse_fmu;
pub mod plant_table;
pub mod remus_fmu;
pub mod tables;
pub mod trivial_fmu;

pub use forward_fmu::ForwardFmu;
pub use inverse_fmu::{InverseFmu, Remus100InverseFmu};
pub use remus_fmu::Remus100Fmu;
pub use trivial_fmu::TrivialFmu;

/// The runtime's description of an exported model: its variable table with the FMI 2
/// modelDescription.xml and the content GUID rendered from it (the FMI 3 description is
/// rendered from the same table when an FMU is packed).
pub(crate) fn described(info: crate::fmi::variables::ModelInfo) -> crate::fmi::Described {
    let rendered = crate::fmi::description2::model_description(&info);
    crate::fmi::Described::new(info, rendered)
}
