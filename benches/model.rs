//! Benchmarks: one derivative evaluation (f64 and dual) of each vehicle, a 100 s forward run at
//! h = 0.01 s, the paper-4.1 inverse simulation end to end, and REMUS 100's turn (its trim and
//! its run from the trim).
//! Run with `cargo bench --bench model`.

use criterion::{Criterion, criterion_group, criterion_main};
use invsim::model::auv::{Input, State};
use invsim::model::{AuvConfig, Model};
use invsim::simulation::{Forward, RunSettings, ZohTable};
use num_dual::Dual64;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let cfg = AuvConfig::default();
    let model = cfg.build().unwrap();
    let x = State::from([
        2.5, 0.12, -0.07, 0.03, -0.02, 0.04, 1.0, 2.0, 3.0, 0.05, -0.1, 0.3,
    ]);
    let u = Input::from([0.1, -0.08, 0.0, 0.0, 120.0, 53400.0]);
    c.bench_function("derivative f64", |b| {
        b.iter(|| model.derivative(black_box(&x), black_box(&u)).unwrap())
    });
    let dm = cfg.build_with(|_, v| Dual64::from(v)).unwrap();
    let xd = State::from_fn(|i, _| Dual64::new(x[i], if i == 0 { 1.0 } else { 0.0 }));
    let ud = u.map(Dual64::from);
    c.bench_function("derivative dual", |b| {
        b.iter(|| dm.derivative(black_box(&xd), black_box(&ud)).unwrap())
    });
    let signal = ZohTable::constant(u);
    let mut x0 = State::zeros();
    x0[0] = 3.0;
    let run = Forward {
        model: &model,
        signal: &signal,
        settings: RunSettings {
            start: 0.0,
            stop: 100.0,
            step: 0.01,
            interval: 0.1,
        },
    };
    c.bench_function("one RK4 step", |b| {
        b.iter(|| {
            invsim::simulation::rk4_step(|_, xs| model.derivative(xs, &u), 0.0, black_box(&x), 0.01)
                .unwrap()
        })
    });
    c.bench_function("forward 100 s at h = 0.01 s", |b| {
        b.iter(|| run.run(black_box(x0)).unwrap())
    });
}

fn bench_inverse(c: &mut Criterion) {
    let case = invsim::case::Case::load("paper-4.1").unwrap();
    let inv = case.inverter().unwrap();
    c.bench_function(
        "inverse paper-4.1 end to end (trim + 100 s, 3 loops)",
        |b| b.iter(|| inv.run().unwrap()),
    );
    let trim = inv.trim().unwrap();
    c.bench_function("inverse paper-4.1 run from trim", |b| {
        b.iter(|| inv.run_from(trim.clone()).unwrap())
    });
    c.bench_function("closed-loop trim paper-4.1", |b| {
        b.iter(|| inv.trim().unwrap())
    });
    c.bench_function("Newton inverse paper-4.1 run from trim", |b| {
        b.iter(|| invsim::inverse::newton::newton_inverse(&inv, trim.clone()).unwrap())
    });
}

fn bench_remus(c: &mut Criterion) {
    use invsim::model::remus100::config::RemusConfig;
    use invsim::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};
    use nalgebra::SVector;
    let cfg = RemusConfig::default();
    let model = cfg.build().unwrap();
    let x = SVector::<f64, REMUS_STATES>::from([
        1.8, 0.05, -0.02, 0.03, -0.02, 0.04, 1.0, 2.0, 3.0, 0.05, -0.1, 0.3, 0.1, -0.05, 110.0,
    ]);
    let u = SVector::<f64, REMUS_INPUTS>::from([0.12, -0.06, 115.0]);
    c.bench_function("remus100 derivative f64", |b| {
        b.iter(|| model.derivative(black_box(&x), black_box(&u)).unwrap())
    });
    let dm = cfg.build_with(|_, v| Dual64::from(v)).unwrap();
    let xd = SVector::<Dual64, REMUS_STATES>::from_fn(|i, _| {
        Dual64::new(x[i], if i == 0 { 1.0 } else { 0.0 })
    });
    let ud = u.map(Dual64::from);
    c.bench_function("remus100 derivative dual", |b| {
        b.iter(|| dm.derivative(black_box(&xd), black_box(&ud)).unwrap())
    });
    let case = invsim::case::Case::load("remus100-turn").unwrap();
    let inv = case
        .inverter_for::<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>()
        .unwrap();
    let trim = inv.trim().unwrap();
    c.bench_function("inverse remus100-turn run from trim (50 s, 3 loops)", |b| {
        b.iter(|| inv.run_from(trim.clone()).unwrap())
    });
    c.bench_function("closed-loop trim remus100-turn", |b| {
        b.iter(|| inv.trim().unwrap())
    });
}

criterion_group!(benches, bench, bench_inverse, bench_remus);
criterion_main!(benches);
