//! What the FMI 2.0 and FMI 3.0 export layers share and neither owns: for now the words of each
//! API, so that the one instance state machine (fmi2/instance.rs) speaks the language of the API
//! that called it.

pub mod api;
