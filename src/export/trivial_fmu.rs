//! Trivial: the smallest FMU the generic instance can make (one input, one output, y = integral
//! of the input). It exists to measure a master's own cost per communication step, against which
//! the cost of NpsAuvInverse is quoted (tests/python/bench_fmpy.py).

use super::tables::{real_input, real_output};
use crate::fmi::component::{Component, ComponentError, Described, DescribedCell, Log};
use crate::fmi::state_bytes::{Reader, Writer};
use crate::fmi::variables::{Initial, ModelInfo, Store};

fn info() -> ModelInfo {
    super::tables::model_info(
        "Trivial",
        "Trivial",
        "Benchmark reference: y integrates u (a master's own cost per step)".into(),
        vec![
            real_output("y", "1", Initial::Exact, 0.0, "Integral of u"),
            real_input("u", "1", 1.0, "Rate of y"),
        ],
        |_| {},
    )
}

pub(crate) static DESCRIBED: DescribedCell = DescribedCell::new();

#[derive(Clone, Debug)]
pub struct TrivialFmu;

impl Component for TrivialFmu {
    fn described() -> &'static Described {
        DESCRIBED.get(|| super::described(info()))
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
    fn set_input_derivative(&mut self, _i: usize, _v: f64) -> Result<(), ComponentError> {
        Err("no input derivatives".into())
    }
    fn input_set(&mut self, _i: usize) {}
    fn encode(&self, _w: &mut Writer) {}
    fn decode(&mut self, _r: &mut Reader) -> Result<(), ComponentError> {
        Ok(())
    }
}
