//! Inverse simulation of a plant FMU that invsim did not build: a case's plant opened and bound
//! as a Model Exchange model for the inverter (model.rs), a Co-Simulation plant sampled at each
//! communication step (cs_plant.rs), and the choice between them (plant_problem.rs).

pub mod cs_plant;
pub mod model;
pub mod plant_problem;
