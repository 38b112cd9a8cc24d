//! The FMI vocabulary both sides use, the exporter's descriptions and the importer's reading of
//! them: causality, variability and initial as types, and the XML Schema values (xs:boolean) a
//! model description spells them in. Knows nothing of invsim's models or of the C APIs.

pub mod vocabulary;

pub use vocabulary::{Causality, Initial, Variability, xs_boolean, xs_flag};
