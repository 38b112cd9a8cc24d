//! Trivial: the smallest FMU the generic instance can make (one input, one output, y = integral
//! of the input). It exists to measure a master's own cost per communication step, against which
//! the cost of NpsAuvInverse is quoted (tests/python/bench_fmpy.py).

use super::tables::{real_input, real_output};
use crate::fmi::component::{Component, ComponentError, Described, DescribedCell, Log};
use crate::fmi::state_bytes::{Reader, Writer};
use crate::fmi::variables::{Initial, ModelInfo, Store};

fn info() -> ModelInfo {
    super::tables::finish(ModelInfo {
        model_name: "Trivial",
        model_identifier: "Trivial",
        description: "Benchmark reference: y integrates u (a master's own cost per step)".into(),
        variables: vec![
            real_output("y", "1", Initial::Exact, 0.0, "Integral of u"),
            real_input("u", "1", 1.0, "Rate of y"),
        ],
        enums: vec![],
        units: Vec::new(),
        log_categories: super::tables::log_categories(),
        default_start_time: 0.0,
        default_stop_time: 60.0,
        default_step: 0.1,
        default_tolerance: 1e-6,
        max_output_derivative_order: 0,
        can_interpolate_inputs: false,
        provides_directional_derivative: false,
        intermediate: Vec::new(),
        arrays: Vec::new(),
        returns_early: false,
        model_exchange: false,
    })
}

pub(crate) static DESCRIBED: DescribedCell = DescribedCell::new();

#[derive(Clone, Debug)]
pub struct TrivialFmu;

impl Component for TrivialFmu {
    fn described() -> &'static Described {
        DESCRIBED.get(info)
    }
    fn new(_desc: &'static Described) -> Self {
        TrivialFmu
    }
    fn setup(&mut self, _store: &mut Store, _t0: f64, _log: Log) -> Result<(), ComponentError> {
        Ok(())
    }
    fn internal_step(&self) -> f64 {
        f64::INFINITY
    }
    fn step(
        &mut self,
        store: &mut Store,
        _t: f64,
        h: f64,
        _log: Log,
    ) -> Result<(), ComponentError> {
        let y = store.real(0) + store.real(1) * h;
        store.set_real(0, y);
        Ok(())
    }
    fn output_derivative(&self, _s: &Store, _i: usize, _o: i32) -> Result<f64, ComponentError> {
        Err("no output derivatives".into())
    }
    fn set_input_derivative(&mut self, _i: usize, _v: f64) -> Result<(), ComponentError> {
        Err("no input derivatives".into())
    }
    fn input_set(&mut self, _i: usize) {}
    fn encode(&self, _w: &mut Writer) {}
    fn decode(&mut self, _r: &mut Reader) -> Result<(), ComponentError> {
        Ok(())
    }
}
