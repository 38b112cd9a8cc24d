//! The FMI vocabulary both sides use, the exporter and the importer: causality, variability and
//! initial as types with the XML Schema values (xs:boolean) a model description spells them in
//! (vocabulary.rs), the C types of FMI 2.0 (fmi2_types.rs) and FMI 3.0's callbacks
//! (fmi3_types.rs), and each API's words for messages (api.rs). Knows nothing of invsim's
//! models.

pub mod api;
pub mod fmi2_types;
pub mod fmi3_types;
pub mod vocabulary;

pub use vocabulary::{
    Causality, Initial, Variability, dependencies, dependencies_text, xs_boolean, xs_flag, xs_text,
};
