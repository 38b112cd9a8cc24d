//! The feedback inverter (docs/method.md): closed loops with high-gain feedback around any
//! [`Model`](crate::model::Model) turn required output histories into the actuator histories
//! that produce them. Knows nothing of the AUV, files or FMI.

pub mod at_limit;
pub mod authority;
pub mod divergence;
pub mod drive;
pub mod feed;
pub mod inverter;
pub mod loops;
pub mod lstsq;
pub mod newton;
pub mod replay;
pub mod run;
pub mod sampled;
pub mod swing;
pub mod trim;

pub use inverter::Inverter;
pub use loops::Loop;
pub use replay::{Replay, ReplayError, replay};
pub use run::InverseRun;
pub use trim::Trim;
