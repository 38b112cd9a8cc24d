//! The inverse FMU of a plant FMU (plant_table.rs): the feedback inverter around the Model
//! Exchange plant packed in its resources, for the case it was exported for. Set-up builds the
//! run as `invsim inverse CASE.json` does (the case with the parameters applied by name, then
//! the plant opened and trimmed); each communication step runs the same RK4 internal steps.

use super::inverse_state::write_stepper;
use super::plant_table::{PlantCaseSpec, PlantLayout};
use super::tables;
use crate::case::Case;
use crate::error::InverseError;
use crate::fmi::component::{Component, ComponentError, Described, Log};
use crate::fmi::state_bytes::{Reader, Writer};
use crate::fmi::variables::{Store, Value};
use crate::inverse::Inverter;
use crate::inverse::drive::{Point, StepObserver};
use crate::inverse::inverter::Stepper;
use crate::inverse::loops::Refs;
use crate::plant::model::{MAX_INPUTS, MAX_STATES, Plant, plant_inverter};
use crate::simulation::{Grid, Substep};
use nalgebra::SVector;

type Inv = Inverter<Plant, MAX_STATES, MAX_INPUTS>;

/// The inverter's dynamic state in the FMU.
#[derive(Clone)]
pub struct PlantInverseFmu {
    desc: &'static Described,
    spec: &'static PlantCaseSpec,
    inv: Option<Inv>,
    stepper: Option<Stepper<MAX_STATES, MAX_INPUTS>>,
    h_int: f64,
    t0: f64,
    per: u64,
    max_error: Vec<f64>,
    limits: [bool; MAX_INPUTS],
    time: f64,
}

const NOT_SET_UP: &str = "the model is not set up (set-up failed or has not run)";

fn spec_of(desc: &'static Described) -> Option<&'static PlantCaseSpec> {
    desc.spec
        .as_ref()
        .and_then(|s| s.downcast_ref::<PlantCaseSpec>())
}

impl PlantInverseFmu {
    fn layout(&self) -> &'static PlantLayout {
        &self.spec.layout
    }

    /// The case the parameters describe: the exported one, each setting applied by name, the
    /// initial states, the master's start time.
    fn case_from(&self, store: &Store, t0: f64) -> Result<Case, ComponentError> {
        let lay = self.layout();
        let states: Vec<&str> = self
            .spec
            .info
            .state_names
            .iter()
            .map(String::as_str)
            .collect();
        tables::case_at_start(
            &self.spec.case,
            &self.desc.info,
            store,
            &lay.settings,
            lay.start_at_trim,
            lay.initial0,
            &states,
            t0,
        )
    }

    /// Write every output at time `t` (`refs`: the loops' references there, when known).
    fn write_outputs(
        &mut self,
        store: &mut Store,
        t: f64,
        refs: Option<Refs<MAX_INPUTS>>,
        log: Log,
    ) {
        let lay = self.layout();
        let (Some(inv), Some(s)) = (&self.inv, &self.stepper) else {
            return;
        };
        let (u, limits, err) = match refs {
            Some(r) => inv.applied_for(s, &r, self.h_int),
            None => inv.applied(s, t, self.h_int),
        };
        let names = &self.spec.info;
        for i in 0..names.nu {
            store.set_real(lay.act0 + i, u[i]);
            let at = limits[i].at_limit();
            if at != self.limits[i] {
                log(
                    "logSaturation",
                    format!(
                        "{} {} its limit at t = {} s",
                        names.input_names[i],
                        if at { "reached" } else { "left" },
                        crate::units::time_text(&t)
                    ),
                );
            }
            self.limits[i] = at;
            store.set(lay.limit0 + i, Value::Boolean(at));
        }
        for i in 0..names.nx {
            store.set_real(lay.state0 + i, s.z.x[i]);
        }
        for (k, l) in inv.loops.iter().enumerate() {
            let [r, e, m] = lay.loops[k];
            store.set_real(r, l.reference.value(t));
            store.set_real(e, err[k]);
            store.set_real(m, self.max_error[k]);
        }
        self.time = t;
    }

    fn sample(&mut self, refs: Option<Refs<MAX_INPUTS>>, t: f64) {
        if let (Some(inv), Some(s)) = (&self.inv, &self.stepper) {
            let (_, _, err) = match refs {
                Some(r) => inv.applied_for(s, &r, self.h_int),
                None => inv.applied(s, t, self.h_int),
            };
            for (m, e) in self.max_error.iter_mut().zip(err.iter()) {
                *m = m.max(e.abs());
            }
        }
    }
}

/// The loops' errors at the sample points inside a communication step (kept until the step
/// has succeeded, then folded into the running maxima).
struct ErrorSamples<'a> {
    inv: &'a Inv,
    per: u64,
    h_int: f64,
    samples: Vec<SVector<f64, MAX_INPUTS>>,
}

impl StepObserver<MAX_STATES, MAX_INPUTS> for ErrorSamples<'_> {
    fn after(
        &mut self,
        sub: &Substep,
        s: &Stepper<MAX_STATES, MAX_INPUTS>,
        end: &Point<MAX_INPUTS>,
    ) -> Result<(), InverseError> {
        if sub.end_index.is_some_and(|k| k % self.per == 0) {
            let (_, _, err) = self.inv.applied_for(s, &end.refs, self.h_int);
            self.samples.push(err);
        }
        Ok(())
    }
}

impl Component for PlantInverseFmu {
    fn described() -> &'static Described {
        // A plant inverse FMU is always made from its resources (see `described_for`); the
        // vehicle's inverse FMU stands in where none are given.
        super::inverse_table::default_described()
    }

    fn described_for(
        resources: Option<&std::path::Path>,
    ) -> Result<&'static Described, ComponentError> {
        let dir = resources.ok_or("an inverse FMU of a plant needs its resources folder")?;
        let file = dir.join("case.json");
        let text =
            std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        Ok(super::plant_table::described_for(&text, dir)
            .map_err(|e| format!("{}: {e}", file.display()))?)
    }

    fn new(desc: &'static Described) -> Self {
        let spec = spec_of(desc).expect("a plant inverse FMU is made from a plant description");
        PlantInverseFmu {
            desc,
            spec,
            inv: None,
            stepper: None,
            h_int: 0.01,
            t0: 0.0,
            per: 10,
            max_error: vec![0.0; spec.case.file.loops.len()],
            limits: [false; MAX_INPUTS],
            time: 0.0,
        }
    }

    fn setup(&mut self, store: &mut Store, t0: f64, log: Log) -> Result<(), ComponentError> {
        let mut case = self.case_from(store, t0)?;
        case.dir = self.spec.dir.clone();
        let (inv, _) = plant_inverter(&case)?;
        inv.validate()?;
        let trim = inv.trim()?;
        self.h_int = inv.settings.step;
        self.t0 = t0;
        self.per = (inv.settings.interval / self.h_int).round().max(1.0) as u64;
        self.stepper = Some(inv.start(&trim));
        self.inv = Some(inv);
        self.max_error.iter_mut().for_each(|m| *m = 0.0);
        self.limits = [false; MAX_INPUTS];
        self.sample(None, t0);
        self.write_outputs(store, t0, None, log);
        Ok(())
    }

    fn internal_step(&self) -> f64 {
        self.h_int
    }

    fn step(&mut self, store: &mut Store, t: f64, h: f64, log: Log) -> Result<(), ComponentError> {
        let (Some(inv), Some(s)) = (self.inv.as_ref(), self.stepper.as_mut()) else {
            return Err(NOT_SET_UP.into());
        };
        let start = *s;
        let grid = Grid::new(self.t0, self.h_int).substeps(t, t + h);
        let end = grid.end();
        let mut at = None;
        let mut errors = ErrorSamples {
            inv,
            per: self.per,
            h_int: self.h_int,
            samples: Vec::new(),
        };
        if let Err(e) = inv.drive(s, grid, &mut at, &mut errors) {
            *s = start;
            return Err(e.into());
        }
        for err in errors.samples {
            for (m, e) in self.max_error.iter_mut().zip(err.iter()) {
                *m = m.max(e.abs());
            }
        }
        let end_refs = at.filter(|p| p.t == end).map(|p| p.refs);
        self.write_outputs(store, end, end_refs, log);
        Ok(())
    }

    fn set_input_derivative(&mut self, _index: usize, _value: f64) -> Result<(), ComponentError> {
        Err("this FMU has no inputs".into())
    }

    fn input_set(&mut self, _index: usize) {}

    fn encode(&self, w: &mut Writer) {
        w.bool(self.stepper.is_some());
        if let Some(s) = &self.stepper {
            write_stepper(w, s);
        }
        w.f64s(&self.max_error);
        w.f64s(&self.limits.map(|b| f64::from(u8::from(b))));
        w.f64(self.time);
    }

    fn decode(&mut self, r: &mut Reader) -> Result<(), ComponentError> {
        use super::inverse_state::{all_finite, finite, read_set_up_stepper, sizes};
        read_set_up_stepper(r, &mut self.stepper)?;
        let m = r.f64s()?;
        sizes(&m, self.max_error.len())?;
        all_finite(&m)?;
        self.max_error = m;
        let lim = r.f64s()?;
        sizes(&lim, MAX_INPUTS)?;
        for (i, v) in lim.iter().enumerate() {
            self.limits[i] = *v != 0.0;
        }
        self.time = finite(r.f64()?)?;
        Ok(())
    }
}
