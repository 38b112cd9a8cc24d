//! invsim: inverse simulation of underwater vehicles (NPS AUV II, REMUS 100 and any torpedo AUV
//! from its dimensions) by high-gain feedback, shipped as FMI 2.0 and FMI 3.0 components.
//!
//! An inverse simulation finds the actuator histories (propeller speed, stern plane, rudder)
//! that make a model follow required output histories (speed, pitch, heading), by closing one
//! high-gain proportional loop per output around the model and integrating (docs/method.md in
//! the repository explains the method, docs/model.md the vehicle).
//!
//! Layers, data flowing down: [`model`] (the physics, and the [`model::Model`] trait any model
//! implements) -> [`simulation`] (RK4, reference profiles, input signals, forward runs) ->
//! [`inverse`] (loops, closed-loop trim, the feedback inverter, replay) -> [`analysis`]
//! (linearisation, stability, sensitivity models, pairing) -> [`report`] (summaries, plots).
//! At the edges: [`case`] (case files and the built-in paper cases), [`io`] (CSV), [`export`]
//! (the exported FMUs' models and variable tables) over [`fmi`] (the runtime both C APIs
//! share), [`fmi2`] and [`fmi3`] (each API's C symbols and description), [`package`] (the .fmu
//! archives) and
//! [`import`] (an FMI importer and co-simulation master), and [`explorer`] (the browser
//! explorer's engine: JSON in, JSON out).
//!
//! The feature `native` (default) holds the FMI edges, PNG plots, threads and the command line;
//! without it the library builds for `wasm32-unknown-unknown` (the explorer, `scripts/web`).
//!
//! # A forward run
//!
//! The vehicle at 1340 rpm from 4.99 m/s, rudder and planes at 0: it holds about 5 m/s.
//!
//! ```
//! use invsim::model::{AuvConfig, Model};
//! use invsim::simulation::RunSettings;
//! use invsim::simulation::forward::Forward;
//! use invsim::simulation::signal::ZohTable;
//! use nalgebra::SVector;
//!
//! let model = AuvConfig::default().build()?;
//! let mut command = model.default_input(); // B = W, everything else 0
//! command[4] = 1340.0 * 2.0 * std::f64::consts::PI / 60.0; // n [rad/s]
//! let signal = ZohTable::constant(command);
//! let settings = RunSettings { start: 0.0, stop: 20.0, step: 0.01, interval: 0.1 };
//! let mut x0 = SVector::<f64, 12>::zeros();
//! x0[0] = 4.99; // u [m/s]
//! let run = Forward { model: &model, signal: &signal, settings }.run(x0)?;
//! let last = run.samples.last().unwrap();
//! assert_eq!(last.t, 20.0);
//! assert!((last.x[0] - 4.999).abs() < 0.01, "u = {}", last.x[0]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # An inverse run of a built-in case
//!
//! The paper's pop-up (case 5.1a): pitch up to 30 deg and back over 40 s at 2 m/s. The stern
//! plane the manoeuvre needs peaks at about 12 deg, short of its 20 deg limit.
//!
//! ```
//! use invsim::case::Case;
//!
//! let case = Case::load("paper-5.1a")?; // or a case file's path
//! let run = case.inverter()?.run()?;
//! let max_stern_plane = run
//!     .samples
//!     .iter()
//!     .map(|s| s.u[1].abs().to_degrees())
//!     .fold(0.0, f64::max);
//! assert!((11.0..13.0).contains(&max_stern_plane), "{max_stern_plane}");
//! assert!(run.at_limit[1].is_empty()); // never at its limit
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Your own model
//!
//! The inverter works on any [`model::GenericModel`]: a [`model::Model`] written once for any
//! scalar (f64, or dual numbers for the exact Jacobians the trim and the loop signs use). Here a
//! tank, A h' = q - c sqrt(h), whose exact inverse is q = A h_ref' + c sqrt(h_ref): the feedback
//! inverse of a level ramp from 1 m gives that inflow to within the loop's 1/K error (a gain of
//! 200 puts the loop pole at -K/A = -100 1/s: lambda h = 1, inside RK4's region at h = 0.01 s).
//!
//! ```
//! use invsim::error::ModelError;
//! use invsim::inverse::{Inverter, Loop};
//! use invsim::model::{Actuators, GenericModel, Model};
//! use invsim::scalar::Scalar;
//! use invsim::simulation::RunSettings;
//! use invsim::simulation::profile::{Reference, Term};
//! use nalgebra::SVector;
//!
//! struct Tank<T> { area: T, c: T, limits: Actuators<1> }
//!
//! impl<T: Scalar> Model<T, 1, 1> for Tank<T> {
//!     fn state_names(&self) -> &'static [&'static str; 1] { &["h"] }
//!     fn input_names(&self) -> &'static [&'static str; 1] { &["q_in"] }
//!     fn actuators(&self) -> &Actuators<1> { &self.limits }
//!     fn derivative(&self, x: &SVector<T, 1>, u: &SVector<T, 1>)
//!         -> Result<SVector<T, 1>, ModelError> {
//!         Ok(SVector::from([(u[0] - self.c * x[0].sqrt()) / self.area]))
//!     }
//! }
//!
//! impl GenericModel<1, 1> for Tank<f64> {
//!     type In<T: Scalar> = Tank<T>;
//!     fn lift<T: Scalar>(&self) -> Tank<T> {
//!         Tank { area: T::cst(self.area), c: T::cst(self.c), limits: self.limits }
//!     }
//! }
//!
//! let (area, c) = (2.0, 0.5);
//! let reference = Reference {
//!     terms: vec![Term::Constant { value: 1.0 }, Term::Ramp { start: 5.0, rate: 0.02 }],
//! };
//! let tank_loop = Loop {
//!     output: 0, actuator: 0, gain: 200.0, sign: None,
//!     integral_gain: 0.0, rate_gain: 0.0, reference: reference.clone(),
//! };
//! let inverter = Inverter {
//!     model: Tank { area, c, limits: Actuators::unlimited() },
//!     loops: vec![tank_loop],
//!     fixed: SVector::zeros(),
//!     base: SVector::from([1.0]),
//!     initial: vec![],
//!     settings: RunSettings { start: 0.0, stop: 30.0, step: 0.01, interval: 0.1 },
//! };
//! let run = inverter.run()?;
//! for s in &run.samples {
//!     let exact = area * reference.derivative(s.t) + c * reference.value(s.t).sqrt();
//!     // Within a step of the ramp's start the loop is still catching up.
//!     if (s.t - 5.0).abs() > 0.5 {
//!         assert!((s.u[0] - exact).abs() < 2e-3, "t = {}: {} vs {exact}", s.t, s.u[0]);
//!     }
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod analysis;
pub mod case;
pub mod error;
pub mod explorer;
#[cfg(feature = "fmi")]
pub mod export;
#[cfg(feature = "fmi")]
pub mod fmi;
#[cfg(feature = "fmi")]
pub mod fmi2;
#[cfg(feature = "fmi")]
pub mod fmi3;
#[cfg(feature = "fmi")]
pub mod fmi_schema;
#[cfg(feature = "fmi")]
pub mod import;
pub mod inverse;
pub mod io;
#[cfg(feature = "fmi")]
pub mod master;
pub mod model;
#[cfg(feature = "fmi")]
pub mod package;
#[cfg(feature = "fmi")]
pub mod plant;
pub mod report;
pub mod scalar;
pub mod simulation;
pub mod trig;
pub mod units;

pub use error::Error;
