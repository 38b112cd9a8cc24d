//! A plant case's inverse problem, picked by the interface the plant runs through: the
//! inverter around a Model Exchange plant's derivatives (plant.rs), or the sampled loop law
//! around a plant's steps (cs_plant.rs: Co-Simulation plants, and Model Exchange plants with
//! events or loops on outputs that are not states).

use super::cs_plant::CsProblem;
use super::model::{MAX_INPUTS, MAX_STATES, Plant, PlantInfo, Setup, me_inverter};
use crate::case::Case;
use crate::error::ImportError;
use crate::fmi_schema::Causality;
use crate::import::description::Kind;
use crate::import::instance::Interface;
use crate::inverse::Inverter;

/// A plant case's inverse problem, by the interface it runs through.
pub enum PlantProblem {
    ModelExchange(Box<Inverter<Plant, MAX_STATES, MAX_INPUTS>>, PlantInfo),
    CoSimulation(Box<CsProblem>),
}

/// Open the plant a case names and build its inverse problem (Model Exchange: the inverter
/// around its derivatives; Co-Simulation: the sampled loop law around its steps).
pub fn plant_problem(case: &Case) -> Result<PlantProblem, ImportError> {
    let setup = Setup::open(case)?;
    // A Model Exchange plant with events, or whose loops follow outputs that are not states,
    // is stepped across its events (me_run's integrator) under the sampled loop law.
    let states = setup.state_names();
    let output_not_state = |name: &str| {
        !states.iter().any(|s| s == name)
            && setup
                .md
                .variable(name)
                .is_some_and(|v| v.causality == Causality::Output && v.kind == Kind::Real)
    };
    let stepped = setup.interface == Interface::ModelExchange
        && (setup.md.event_indicators > 0
            || case.file.loops.iter().any(|l| output_not_state(&l.output)));
    Ok(match setup.interface {
        Interface::ModelExchange if stepped => {
            PlantProblem::CoSimulation(Box::new(CsProblem::new(case, setup)?))
        }
        Interface::ModelExchange => {
            let (inv, info) = me_inverter(case, setup)?;
            PlantProblem::ModelExchange(Box::new(inv), info)
        }
        Interface::CoSimulation => {
            PlantProblem::CoSimulation(Box::new(CsProblem::new(case, setup)?))
        }
    })
}
