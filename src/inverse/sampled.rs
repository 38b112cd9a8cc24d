//! The inverse run around a plant that integrates itself (a Co-Simulation FMU): the loop law
//! sampled at each communication step, the actuators held over the step (docs/method.md,
//! "Plants that integrate themselves").
//!
//! Without derivatives there is no trim to solve for, so the loop law carries each actuator's
//! start value as an offset, `u = u0 + sign (gain e)`: the plant's own initial state, steady at
//! `u0`, is then the closed-loop trim (e = 0). Two schemes:
//! - `Sampled`: `u_k` from the outputs at `t_k`, held over `[t_k, t_k + H)`. The hold makes
//!   `u_k` the step's average requirement, that of `t_k + H/2`: the history lags the continuous
//!   loop's by half a step (an O(H) error).
//! - `PredictorCorrector` (the plant must get and set its state): step with `u_k`, evaluate the
//!   loop law at the predicted end, go back and step again with the average of the two. The
//!   applied value is then centred on the step and the reported `u_k` (the law at `t_k`) carries
//!   no half-step lag (O(H^2)), at twice the plant steps.

use super::at_limit::AtLimitLog;
use super::divergence::runaway;
use super::loops::Loop;
use super::replay::{Replay, ReplayError};
use super::run::InverseRun;
use super::trim::Trim;
use crate::error::{ImportError, InverseError, ModelError, SimError};
use crate::model::{Actuators, Limit};
use crate::simulation::{RunSettings, Sample, Trajectory};
use nalgebra::SVector;

/// A plant that advances itself over a step with its inputs held: the outputs (in the order
/// the loops index them), set inputs, step, and (for the predictor-corrector) save and restore.
pub trait SteppedPlant<const NY: usize, const NU: usize> {
    fn outputs(&mut self) -> Result<SVector<f64, NY>, ImportError>;
    fn set_inputs(&mut self, u: &SVector<f64, NU>) -> Result<(), ImportError>;
    fn step(&mut self, t: f64, h: f64) -> Result<(), ImportError>;
    /// Keep the plant's whole state (one slot).
    fn save(&mut self) -> Result<(), ImportError>;
    /// Go back to the state kept by `save`.
    fn restore(&mut self) -> Result<(), ImportError>;
}

/// How the loop law meets a plant that integrates itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    Sampled,
    PredictorCorrector,
}

impl Scheme {
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "sampled" => Ok(Scheme::Sampled),
            "predictor-corrector" => Ok(Scheme::PredictorCorrector),
            _ => Err(format!(
                "scheme '{s}': expected sampled or predictor-corrector"
            )),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Scheme::Sampled => "sampled",
            Scheme::PredictorCorrector => "predictor-corrector",
        }
    }
}

/// An inverse problem on a stepped plant with `NY` outputs and `NU` inputs.
#[derive(Clone, Debug)]
pub struct SampledInverter<const NY: usize, const NU: usize> {
    pub loops: Vec<Loop>,
    pub actuators: Actuators<NU>,
    /// Every input's start value: the offset of a looped one, the value of the others.
    pub u0: SVector<f64, NU>,
    pub settings: RunSettings,
    pub scheme: Scheme,
}

/// A plant's failure at time `t`, as the inverse run reports it.
fn plant_err(t: f64, e: ImportError) -> InverseError {
    InverseError::Sim(SimError::Model {
        time: t,
        source: ModelError::Plant(e.to_string()),
    })
}

impl<const NY: usize, const NU: usize> SampledInverter<NY, NU> {
    /// The loop law at outputs `y` and time `t`: the shaped commands, their limits, the errors.
    fn law(
        &self,
        signs: &[f64],
        y: &SVector<f64, NY>,
        t: f64,
    ) -> (SVector<f64, NU>, [Limit; NU], Vec<f64>) {
        let mut cmd = self.u0;
        let mut err = Vec::with_capacity(self.loops.len());
        for (k, l) in self.loops.iter().enumerate() {
            let e = l.reference.value(t) - y[l.output];
            cmd[l.actuator] = self.u0[l.actuator] + signs[k] * l.gain * e;
            err.push(e);
        }
        let (u, lim) = self.actuators.shape(&cmd, None, 0.0);
        (u, lim, err)
    }

    /// Each loop's sign: the explicit one, else the sign of the output's response over one step
    /// to a small move of its actuator either way from `u0` (needs save and restore).
    pub fn signs<P: SteppedPlant<NY, NU>>(&self, plant: &mut P) -> Result<Vec<f64>, InverseError> {
        let st = self.settings;
        let mut signs = Vec::new();
        for (k, l) in self.loops.iter().enumerate() {
            if let Some(s) = l.sign {
                signs.push(s);
                continue;
            }
            let probe = |plant: &mut P, du: f64| -> Result<f64, ImportError> {
                let mut u = self.u0;
                u[l.actuator] += du;
                plant.save()?;
                plant.set_inputs(&u)?;
                plant.step(st.start, st.step)?;
                let y = plant.outputs()?[l.output];
                plant.restore()?;
                Ok(y)
            };
            let m = self.actuators.max[l.actuator];
            let du = 1e-3
                * if m.is_finite() {
                    m
                } else {
                    self.u0[l.actuator].abs().max(1.0)
                };
            let r = probe(plant, du).and_then(|p| Ok((p, probe(plant, -du)?)));
            let (p, n) = r.map_err(|e| {
                InverseError::Setup(format!(
                    "loop {}: the loop sign is found by stepping the plant with its actuator moved \
                     either way, which needs fmi2GetFMUstate/fmi2SetFMUstate ({e}); give the \
                     loop's \"sign\" (+1 or -1) in the case",
                    k + 1
                ))
            })?;
            if !(p - n).is_finite() || p == n {
                return Err(InverseError::Setup(format!(
                    "loop {}: its output does not move within one step ({}) when its actuator \
                     does; give the loop's \"sign\" (+1 or -1) in the case",
                    k + 1,
                    st.step
                )));
            }
            signs.push((p - n).signum());
        }
        Ok(signs)
    }

    /// The inverse run on `plant` (freshly initialised, at the start time).
    pub fn run<P: SteppedPlant<NY, NU>>(
        &self,
        plant: &mut P,
    ) -> Result<InverseRun<NY, NU>, InverseError> {
        let st = self.settings;
        let (per, nsteps) = st.grid()?;
        if let Some((k, _)) = self
            .loops
            .iter()
            .enumerate()
            .find(|(_, l)| l.integral_gain != 0.0 || l.rate_gain != 0.0)
        {
            return Err(InverseError::Setup(format!(
                "loop {}: integral and rate terms are not available on a co-simulation plant \
                 (its law is sampled, u = u0 + sign gain e); use integral_gain 0 and rate_gain 0",
                k + 1
            )));
        }
        let signs = self.signs(plant)?;
        let mut y = plant.outputs().map_err(|e| plant_err(st.start, e))?;
        let x0 = y;
        let mut samples = Vec::new();
        let (mut references, mut errors) = (Vec::new(), Vec::new());
        let (mut step_times, mut step_inputs) = (Vec::new(), Vec::new());
        let mut at_limit = AtLimitLog::<NU>::default();
        let mut time_at_limit = [0.0; NU];
        for k in 0..=nsteps {
            let t = st.time(k);
            let h = st.time(k + 1) - t;
            let (u, limits, err) = self.law(&signs, &y, t);
            if k % per == 0 || k == nsteps {
                references.push(self.loops.iter().map(|l| l.reference.value(t)).collect());
                errors.push(err.clone());
                samples.push(Sample {
                    t,
                    x: y,
                    u,
                    limits,
                    y: Vec::new(),
                });
            }
            at_limit.observe(t, limits.map(|l| l != Limit::Free));
            if k == nsteps {
                step_times.push(t);
                step_inputs.push(u);
                break;
            }
            let fail = |e: ImportError| plant_err(t, e);
            let applied = match self.scheme {
                Scheme::Sampled => u,
                Scheme::PredictorCorrector => {
                    plant.save().map_err(fail)?;
                    plant.set_inputs(&u).map_err(fail)?;
                    plant.step(t, h).map_err(fail)?;
                    let yp = plant.outputs().map_err(fail)?;
                    let (up, _, _) = self.law(&signs, &yp, t + h);
                    plant.restore().map_err(fail)?;
                    self.actuators.shape(&((u + up) * 0.5), None, 0.0).0
                }
            };
            let (_, lim_applied) = self.actuators.shape(&applied, None, 0.0);
            for i in 0..NU {
                if lim_applied[i] != Limit::Free || limits[i] != Limit::Free {
                    time_at_limit[i] += h;
                }
            }
            step_times.push(t);
            step_inputs.push(applied);
            plant.set_inputs(&applied).map_err(fail)?;
            plant.step(t, h).map_err(fail)?;
            y = plant.outputs().map_err(fail)?;
            if let Some(i) = runaway(y.as_slice()) {
                // The likely cause: the loop around that output, else the first loop.
                let k = self.loops.iter().position(|l| l.output == i).unwrap_or(0);
                let l = &self.loops[k];
                return Err(InverseError::Diverged {
                    time: t + h,
                    symptom: crate::error::Symptom::PlantOutput {
                        output: i + 1,
                        value: y[i],
                    },
                    loop_index: Some(k),
                    loop_name: format!("loop {}", k + 1),
                    gain: l.gain,
                    step: h,
                });
            }
        }
        let trim = Trim {
            open_x: x0,
            open_u: self.u0,
            x: x0,
            u: self.u0,
            effectiveness: signs.iter().map(|&s| (s, 1)).collect(),
            signs,
            xi: SVector::zeros(),
        };
        Ok(InverseRun {
            trim,
            x0,
            samples,
            references,
            errors,
            step_times,
            step_inputs,
            at_limit: at_limit.finish(st.stop),
            time_at_limit,
            swings: Vec::new(),
        })
    }
}

/// Replay `run` on a fresh `plant`: the inputs it applied, held over each step (the plant must
/// then give the run's outputs again), or its reported inputs held over each output interval.
pub fn replay_stepped<P: SteppedPlant<NY, NU>, const NY: usize, const NU: usize>(
    plant: &mut P,
    loops: &[Loop],
    run: &InverseRun<NY, NU>,
    settings: RunSettings,
    hold_interval: bool,
) -> Result<Replay<NY, NU>, SimError> {
    let (per, nsteps) = settings.grid()?;
    let mut samples = Vec::with_capacity(run.samples.len());
    let fail = |t: f64, e: ImportError| SimError::Model {
        time: t,
        source: ModelError::Plant(e.to_string()),
    };
    let mut y = plant.outputs().map_err(|e| fail(settings.start, e))?;
    for k in 0..=nsteps {
        let t = settings.time(k);
        if k % per == 0 || k == nsteps {
            let u = run
                .samples
                .get(samples.len())
                .map_or(SVector::zeros(), |s| s.u);
            samples.push(Sample {
                t,
                x: y,
                u,
                limits: [Limit::Free; NU],
                y: Vec::new(),
            });
        }
        if k == nsteps {
            break;
        }
        let u = if hold_interval {
            run.samples[k / per].u
        } else {
            run.step_inputs[k]
        };
        let h = settings.time(k + 1) - t;
        plant.set_inputs(&u).map_err(|e| fail(t, e))?;
        plant.step(t, h).map_err(|e| fail(t, e))?;
        y = plant.outputs().map_err(|e| fail(t + h, e))?;
    }
    let errors = loops
        .iter()
        .map(|l| {
            let (mut max_r, mut sum2, mut max_i) = (0.0f64, 0.0, 0.0f64);
            for (s, inv) in samples.iter().zip(&run.samples) {
                let d = s.x[l.output] - l.reference.value(s.t);
                max_r = max_r.max(d.abs());
                sum2 += d * d;
                max_i = max_i.max((s.x[l.output] - inv.x[l.output]).abs());
            }
            ReplayError {
                max_vs_reference: max_r,
                rms_vs_reference: (sum2 / samples.len().max(1) as f64).sqrt(),
                max_vs_inverse: max_i,
            }
        })
        .collect();
    Ok(Replay {
        trajectory: Trajectory {
            samples,
            time_at_limit: [0.0; NU],
        },
        errors,
    })
}
