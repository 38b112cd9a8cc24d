//! An imported FMU as a plant that integrates itself ([`SteppedPlant`]): the inverter sets its
//! inputs, steps it over the case's step and reads its Real outputs, which the loops follow by
//! name. A Co-Simulation FMU steps itself (fmi2DoStep); a Model Exchange FMU with events, or
//! whose loops follow outputs that are not states, is stepped by invsim's integrator across its
//! events (me_run.rs), its states then readable as outputs too. The sampled loop law and the
//! predictor-corrector are in [`crate::inverse::sampled`].

use super::model::{MAX_INPUTS, MAX_STATES, PlantInfo, Setup, plant_loops};
use crate::case::Case;
use crate::error::ImportError;
use crate::import::instance::{Instance, Interface};
use crate::inverse::sampled::{SampledInverter, Scheme, SteppedPlant};
use crate::master::me_run::{Integrator, Reached, Solver};
use nalgebra::SVector;

/// One initialised instance of the plant.
pub struct CsPlant {
    inst: Instance,
    input_vrs: Vec<u32>,
    output_vrs: Vec<u32>,
    /// Model Exchange: the integration across events, and its copy kept by `save`.
    me: Option<(Integrator, Option<Integrator>)>,
    /// Plant steps taken (fmi2DoStep calls, or integrations over a step).
    pub steps: u64,
}

impl SteppedPlant<MAX_STATES, MAX_INPUTS> for CsPlant {
    fn outputs(&mut self) -> Result<SVector<f64, MAX_STATES>, ImportError> {
        let v = self.inst.get_real(&self.output_vrs)?;
        let mut y = SVector::<f64, MAX_STATES>::zeros();
        y.as_mut_slice()[..v.len()].copy_from_slice(&v);
        Ok(y)
    }
    fn set_inputs(&mut self, u: &SVector<f64, MAX_INPUTS>) -> Result<(), ImportError> {
        if self.input_vrs.is_empty() {
            return Ok(());
        }
        self.inst
            .set_real(&self.input_vrs, &u.as_slice()[..self.input_vrs.len()])
    }
    fn step(&mut self, t: f64, h: f64) -> Result<(), ImportError> {
        self.steps += 1;
        if let Some((integ, _)) = self.me.as_mut() {
            return match integ.advance(&mut self.inst, t + h, &mut |_, _| Ok(())) {
                Ok(Reached::End { .. }) => Ok(()),
                Ok(Reached::Terminated(note)) => Err(ImportError::Ended(format!(
                    "{note}: the inverse simulation cannot go on past it"
                ))),
                Err(e) => Err(e),
            };
        }
        self.inst.do_step(t, h).map(|_| ())
    }
    fn save(&mut self) -> Result<(), ImportError> {
        self.inst.save_state()?;
        if let Some((integ, saved)) = self.me.as_mut() {
            *saved = Some(integ.clone());
        }
        Ok(())
    }
    fn restore(&mut self) -> Result<(), ImportError> {
        self.inst.restore_state()?;
        if let Some((integ, Some(saved))) = self.me.as_mut() {
            *integ = saved.clone();
        }
        Ok(())
    }
}

/// A Co-Simulation plant case: the inverse problem and the means to start fresh instances
/// (the run, and each replay, start from the plant's initial state).
pub struct CsProblem {
    pub inverter: SampledInverter<MAX_STATES, MAX_INPUTS>,
    pub info: PlantInfo,
    setup: Setup,
    output_vrs: Vec<u32>,
}

impl CsProblem {
    /// Build the problem of a case whose plant runs as Co-Simulation.
    pub fn new(case: &Case, setup: Setup) -> Result<CsProblem, ImportError> {
        let md = &setup.md;
        let outputs = setup.outputs();
        if outputs.is_empty() || outputs.len() > MAX_STATES {
            return Err(ImportError::Usage(format!(
                "plant {}: {} Real outputs; expected 1..{MAX_STATES}",
                md.model_name,
                outputs.len()
            )));
        }
        let output_names: Vec<String> = outputs
            .iter()
            .map(|&i| md.variables[i].name.clone())
            .collect();
        let loops = plant_loops(
            case,
            &md.model_name,
            &output_names,
            "output",
            &setup.input_names,
        )?;
        let name = case
            .file
            .plant
            .as_ref()
            .and_then(|p| p.scheme.as_deref())
            .unwrap_or("sampled");
        let scheme = Scheme::parse(name).map_err(ImportError::Usage)?;
        let can = match setup.interface {
            Interface::CoSimulation => md.co_simulation().map(|c| c.get_set_state).unwrap_or(false),
            Interface::ModelExchange => md.me.as_ref().is_some_and(|m| m.get_set_state),
        };
        if scheme == Scheme::PredictorCorrector && !can {
            return Err(ImportError::Usage(format!(
                "plant {}: the predictor-corrector steps each step twice from the same state, \
                 which needs canGetAndSetFMUstate; this FMU does not declare it: use \"scheme\": \
                 \"sampled\"",
                md.model_name
            )));
        }
        let info = PlantInfo {
            model_name: md.model_name.clone(),
            interface: match setup.interface {
                Interface::CoSimulation => "co-simulation",
                Interface::ModelExchange => "model-exchange, stepped across its events",
            },
            nx: outputs.len(),
            nu: setup.inputs.len(),
            state_units: outputs
                .iter()
                .map(|&i| md.variables[i].unit.clone().unwrap_or_default())
                .collect(),
            state_names: output_names,
            input_names: setup.input_names.clone(),
            input_units: setup.input_units.clone(),
        };
        Ok(CsProblem {
            inverter: SampledInverter {
                loops,
                actuators: setup.actuators,
                u0: setup.default_u,
                settings: case.settings(),
                scheme,
            },
            info,
            output_vrs: outputs.iter().map(|&i| md.variables[i].vr).collect(),
            setup,
        })
    }

    /// A fresh instance at the plant's initial state.
    pub fn instance(&self) -> Result<CsPlant, ImportError> {
        let (mut inst, info) = self.setup.instantiate_with_events("plant")?;
        let me = match self.setup.interface {
            Interface::CoSimulation => None,
            Interface::ModelExchange => {
                let md = &self.setup.md;
                let s = &self.inverter.settings;
                // RK4 at the largest step of at most 1 ms that divides the inverter's step.
                let step = s.step / (s.step / 1e-3).ceil().max(1.0);
                let integ = Integrator::new(
                    &mut inst,
                    &info,
                    s.start,
                    s.stop,
                    Solver::Rk4 { step },
                    1e-10,
                    (md.states().len(), md.event_indicators),
                    self.setup.state_names(),
                )?;
                Some((integ, None))
            }
        };
        Ok(CsPlant {
            me,
            inst,
            input_vrs: self
                .setup
                .inputs
                .iter()
                .map(|&i| self.setup.md.variables[i].vr)
                .collect(),
            output_vrs: self.output_vrs.clone(),
            steps: 0,
        })
    }
}
