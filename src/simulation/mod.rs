//! The simulation layer: fixed-step RK4, input signals and forward runs, generic over any
//! [`Model`](crate::model::Model). Knows nothing of files, FMI or loops.

pub mod forward;
pub mod grid;
pub mod profile;
pub mod rk4;
pub mod signal;

pub use forward::{Forward, RunSettings, Sample, Trajectory};
pub use grid::{Grid, Substep};
pub use rk4::{Augmented, rk4, rk4_step};
pub use signal::{InputSignal, ZohTable};
