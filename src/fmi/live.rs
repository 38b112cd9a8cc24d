//! An instance of any exported model behind one type: [`LiveInstance`], the object-safe face
//! of [`Instance`], is what a C handle holds, so the runtime serves every model without naming
//! one (the exported models are picked by the library's top, src/export/catalogue.rs).

use super::component::Intermediate;
use super::component::{Component, Described};
use super::instance::{EventInfo, Instance, Phase, Status, StepOutcome};
use super::variables::{Value, VarType};
use crate::fmi_schema::api::{Api, Func, Word};
use std::any::Any;

/// What the C APIs call on an instance, whatever its model (each method is [`Instance`]'s).
#[allow(missing_docs)]
pub trait LiveInstance: Send {
    fn phase(&self) -> Phase;
    fn set_phase(&mut self, p: Phase);
    fn set_api(&mut self, api: Api);
    fn model_exchange(&self) -> bool;
    fn name(&self, f: Func) -> &'static str;
    fn word(&self, w: Word) -> &'static str;
    fn log(&self, status: Status, category: &str, message: &str);
    fn described(&self) -> &'static Described;
    fn error(&self, message: &str) -> Status;
    fn check(&self, function: &str, mask: u16) -> Result<(), Status>;
    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status;
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status;
    fn enter_initialization(&mut self) -> Status;
    fn exit_initialization(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self) -> Status;
    fn get(&mut self, function: &str, ty: &[VarType], vrs: &[u32]) -> Result<Vec<Value>, Status>;
    fn set(
        &mut self,
        function: &str,
        ty: &[VarType],
        vrs: &[u32],
        value: &dyn Fn(usize) -> Value,
    ) -> Status;
    fn set_reals(&mut self, function: &str, vrs: &[u32], vals: &[f64]) -> Status;
    fn do_step(&mut self, t: f64, h: f64) -> Status;
    fn do_step_with(
        &mut self,
        t: f64,
        h: f64,
        intermediate: &mut dyn Intermediate,
        early_return: bool,
    ) -> StepOutcome;
    fn current_time(&self) -> f64;
    fn last_successful_time(&self) -> f64;
    fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32]) -> Result<Vec<f64>, Status>;
    fn directional(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, Status>;
    fn adjoint(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, Status>;
    fn input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status;
    fn check_me(&self, function: &str, mask: u16) -> Result<(), Status>;
    fn enter_event_mode(&mut self) -> Status;
    fn new_discrete_states(&mut self) -> Result<EventInfo, Status>;
    fn enter_continuous_time_mode(&mut self) -> Status;
    fn completed_integrator_step(&mut self) -> Result<(bool, bool), Status>;
    fn set_time(&mut self, t: f64) -> Status;
    fn state_count(&self) -> usize;
    fn set_continuous_states(&mut self, x: &[f64]) -> Status;
    fn continuous_states(&mut self, out: &mut [f64]) -> Status;
    fn derivatives(&mut self, out: &mut [f64]) -> Status;
    fn nominals(&mut self, out: &mut [f64]) -> Status;
    fn event_indicators(&mut self, n: usize) -> Status;
    fn snapshot(&self) -> Box<dyn Any + Send>;
    fn restore(&mut self, state: &(dyn Any + Send)) -> Status;
    fn serialize(&self, state: &(dyn Any + Send)) -> Result<Vec<u8>, Status>;
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Status>;
}

impl<C: Component> LiveInstance for Instance<C> {
    fn phase(&self) -> Phase {
        self.phase
    }
    fn set_phase(&mut self, p: Phase) {
        self.phase = p;
    }
    fn set_api(&mut self, api: Api) {
        self.api = api;
    }
    fn model_exchange(&self) -> bool {
        self.model_exchange
    }
    fn name(&self, f: Func) -> &'static str {
        Instance::name(self, f)
    }
    fn word(&self, w: Word) -> &'static str {
        Instance::word(self, w)
    }
    fn log(&self, status: Status, category: &str, message: &str) {
        Instance::log(self, status, category, message)
    }
    fn described(&self) -> &'static Described {
        Instance::described(self)
    }
    fn error(&self, message: &str) -> Status {
        Instance::error(self, message)
    }
    fn check(&self, function: &str, mask: u16) -> Result<(), Status> {
        Instance::check(self, function, mask)
    }
    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        Instance::set_debug_logging(self, on, categories)
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        Instance::setup_experiment(self, start, stop)
    }
    fn enter_initialization(&mut self) -> Status {
        Instance::enter_initialization(self)
    }
    fn exit_initialization(&mut self) -> Status {
        Instance::exit_initialization(self)
    }
    fn terminate(&mut self) -> Status {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> Status {
        Instance::reset(self)
    }
    fn get(&mut self, function: &str, ty: &[VarType], vrs: &[u32]) -> Result<Vec<Value>, Status> {
        Instance::get(self, function, ty, vrs)
    }
    fn set(
        &mut self,
        function: &str,
        ty: &[VarType],
        vrs: &[u32],
        value: &dyn Fn(usize) -> Value,
    ) -> Status {
        Instance::set(self, function, ty, vrs, value)
    }
    fn set_reals(&mut self, function: &str, vrs: &[u32], vals: &[f64]) -> Status {
        Instance::set_reals(self, function, vrs, vals)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        Instance::do_step(self, t, h)
    }
    fn do_step_with(
        &mut self,
        t: f64,
        h: f64,
        intermediate: &mut dyn Intermediate,
        early_return: bool,
    ) -> StepOutcome {
        Instance::do_step_with(self, t, h, intermediate, early_return)
    }
    fn current_time(&self) -> f64 {
        Instance::current_time(self)
    }
    fn last_successful_time(&self) -> f64 {
        Instance::last_successful_time(self)
    }
    fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32]) -> Result<Vec<f64>, Status> {
        Instance::output_derivatives(self, vrs, orders)
    }
    fn directional(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, Status> {
        Instance::directional(self, unknowns, knowns, seed)
    }
    fn adjoint(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, Status> {
        Instance::adjoint(self, unknowns, knowns, seed)
    }
    fn input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        Instance::input_derivatives(self, vrs, orders, values)
    }
    fn check_me(&self, function: &str, mask: u16) -> Result<(), Status> {
        Instance::check_me(self, function, mask)
    }
    fn enter_event_mode(&mut self) -> Status {
        Instance::enter_event_mode(self)
    }
    fn new_discrete_states(&mut self) -> Result<EventInfo, Status> {
        Instance::new_discrete_states(self)
    }
    fn enter_continuous_time_mode(&mut self) -> Status {
        Instance::enter_continuous_time_mode(self)
    }
    fn completed_integrator_step(&mut self) -> Result<(bool, bool), Status> {
        Instance::completed_integrator_step(self)
    }
    fn set_time(&mut self, t: f64) -> Status {
        Instance::set_time(self, t)
    }
    fn state_count(&self) -> usize {
        Instance::state_count(self)
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        Instance::set_continuous_states(self, x)
    }
    fn continuous_states(&mut self, out: &mut [f64]) -> Status {
        Instance::continuous_states(self, out)
    }
    fn derivatives(&mut self, out: &mut [f64]) -> Status {
        Instance::derivatives(self, out)
    }
    fn nominals(&mut self, out: &mut [f64]) -> Status {
        Instance::nominals(self, out)
    }
    fn event_indicators(&mut self, n: usize) -> Status {
        Instance::event_indicators(self, n)
    }
    fn snapshot(&self) -> Box<dyn Any + Send> {
        Instance::snapshot(self)
    }
    fn restore(&mut self, state: &(dyn Any + Send)) -> Status {
        Instance::restore(self, state)
    }
    fn serialize(&self, state: &(dyn Any + Send)) -> Result<Vec<u8>, Status> {
        Instance::serialize(self, state)
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Status> {
        Instance::deserialize(self, bytes)
    }
}
