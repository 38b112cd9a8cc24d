//! The NpsAuvInverse FMU: the feedback inverter around the NPS AUV II. Up to six loops, each
//! with its reference profile (or an external reference input, so a guidance FMU can drive the
//! manoeuvre). Outputs: the actuator histories (the inverse solution) with their first
//! derivatives from the loop law, the states, each loop's reference and error, at-limit flags,
//! the shaft load and energy. The parameter `case` loads a built-in paper case; explicit start
//! values override it.

use super::component::{Component, Described, DescribedCell, Log};
use super::state_bytes::{Reader, Writer};
use super::tables::{self, int_param, real_input, real_output, real_param};
use super::variables::{
    Causality, EnumType, Initial, ModelInfo, Store, Value, VarDef, VarType, Variability,
};
use crate::analysis::sensitivity::DualRun;
use crate::case::{Case, builtin};
use crate::inverse::inverter::Stepper;
use crate::inverse::{Inverter, Loop};
use crate::model::auv::{INPUT_NAMES, INPUT_UNITS, N_INPUTS, STATE_NAMES, STATE_UNITS};
use crate::model::{AuvConfig, AuvModel, Limit, Model};
use crate::simulation::Grid;
use crate::simulation::RunSettings;
use crate::simulation::profile::{Reference, Term};
use nalgebra::SVector;

/// Most loops an instance can run.
pub const MAX_LOOPS: usize = 6;
const KINDS: [&str; 6] = [
    "constant",
    "ramp",
    "step",
    "bell",
    "smooth_step",
    "external",
];
const FIELDS: [(&str, &str, &str); 6] = [
    ("value", "", "Constant part of the reference (output unit)"),
    ("start", "s", "Start time of the profile term"),
    ("rate", "", "Ramp rate (output unit per second)"),
    ("size", "", "Step or smooth-step size (output unit)"),
    ("peak", "", "Bell peak (output unit)"),
    ("duration", "s", "Bell or smooth-step duration Tm"),
];

/// Variable indices of the table's fixed part.
const ACT0: usize = 0; // 6 actuator outputs
const STATE0: usize = 6; // 12 states
const TARGET0: usize = 18; // 6 loop references
const ERROR0: usize = 24; // 6 loop errors
const LIMIT0: usize = 30; // 6 at-limit flags
const SHAFT0: usize = 36; // torque, power, energy
const REFIN0: usize = 39; // 6 external reference inputs
const CASE: usize = 45;
const LOOP_COUNT: usize = 46;
const LOOP0: usize = 47; // per loop: output, actuator, gain, sign, integral_gain, kind, 6 fields
const PER_LOOP: usize = 12;
const INITIAL0: usize = LOOP0 + PER_LOOP * MAX_LOOPS; // 12 initial states
const MODEL0: usize = INITIAL0 + 12;

fn info() -> ModelInfo {
    let default = Case::load("paper-5.1a").ok();
    let mut v: Vec<VarDef> = Vec::new();
    for (i, n) in INPUT_NAMES.iter().enumerate() {
        v.push(real_output(
            n,
            INPUT_UNITS[i],
            Initial::Calculated,
            0.0,
            &format!("Inverse solution: the {n} the manoeuvre needs (after the actuator limits)"),
        ));
    }
    for (i, n) in STATE_NAMES.iter().enumerate() {
        v.push(real_output(
            n,
            STATE_UNITS[i],
            Initial::Calculated,
            0.0,
            &format!("State {n} of the closed loops (starts at the closed-loop trim)"),
        ));
    }
    for k in 1..=MAX_LOOPS {
        v.push(real_output(
            &format!("loop{k}_target"),
            "1",
            Initial::Calculated,
            0.0,
            &format!("Loop {k}: the required output now (in its output's SI unit)"),
        ));
    }
    for k in 1..=MAX_LOOPS {
        v.push(real_output(
            &format!("loop{k}_error"),
            "1",
            Initial::Calculated,
            0.0,
            &format!("Loop {k}: reference minus output"),
        ));
    }
    for n in INPUT_NAMES {
        v.push(VarDef {
            name: format!("{n}_at_limit"),
            ty: VarType::Boolean,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            start: Value::Boolean(false),
            unit: None,
            display_unit: None,
            description: format!("True while {n} sits at its amplitude or rate limit"),
        });
    }
    v.push(real_output(
        "shaft_torque",
        "N.m",
        Initial::Calculated,
        0.0,
        "Shaft torque the motor must supply",
    ));
    v.push(real_output(
        "shaft_power",
        "W",
        Initial::Calculated,
        0.0,
        "Shaft power: torque times n",
    ));
    v.push(real_output(
        "shaft_energy",
        "J",
        Initial::Calculated,
        0.0,
        "Shaft energy since the start",
    ));
    for k in 1..=MAX_LOOPS {
        v.push(real_input(&format!("loop{k}_reference"), "1", 0.0, &format!("Loop {k}: external reference, used when loop{k}_kind = external (ramped within a step when its derivative is given)")));
    }
    v.push(VarDef {
        name: "case".into(),
        ty: VarType::String,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        start: Value::String("paper-5.1a".into()),
        unit: None,
        display_unit: None,
        description: format!(
            "Built-in case giving every default: {}; explicit start values override it",
            builtin::NAMES.join(", ")
        ),
    });
    let loops = default.as_ref().map_or(0, |c| c.file.loops.len());
    v.push(int_param(
        "loop_count",
        VarType::Integer,
        loops as i32,
        "Number of loops in use (1..6)",
    ));
    for k in 1..=MAX_LOOPS {
        let canon = default
            .as_ref()
            .and_then(|c| c.file.loops.get(k - 1))
            .and_then(|l| canonical(&l.reference).ok().map(|c| (l.clone(), c)));
        let out = canon.as_ref().map_or(1, |(l, _)| {
            1 + STATE_NAMES.iter().position(|s| *s == l.output).unwrap_or(0) as i32
        });
        let act = canon.as_ref().map_or(k as i32, |(l, _)| {
            1 + INPUT_NAMES
                .iter()
                .position(|s| *s == l.actuator)
                .unwrap_or(0) as i32
        });
        let gain = canon.as_ref().map_or(1.0, |(l, _)| l.gain);
        let (kind, fields) = canon
            .as_ref()
            .map_or((1, [0.0; 6]), |(_, c)| (c.0 as i32 + 1, c.1));
        v.push(int_param(
            &format!("loop{k}_output"),
            VarType::Enumeration("State"),
            out,
            &format!("Loop {k}: the output it controls"),
        ));
        v.push(int_param(
            &format!("loop{k}_actuator"),
            VarType::Enumeration("Actuator"),
            act,
            &format!("Loop {k}: the actuator it drives"),
        ));
        v.push(real_param(
            &format!("loop{k}_gain"),
            gain,
            "1",
            &format!("Loop {k}: gain magnitude, SI (actuator unit per output unit)"),
        ));
        v.push(int_param(
            &format!("loop{k}_sign"),
            VarType::Integer,
            0,
            &format!("Loop {k}: 0 = sign from the control effectiveness; +1 or -1 overrides it"),
        ));
        v.push(real_param(
            &format!("loop{k}_integral_gain"),
            0.0,
            "1",
            &format!("Loop {k}: integral gain (0 = proportional, the paper's method)"),
        ));
        v.push(int_param(
            &format!("loop{k}_kind"),
            VarType::Enumeration("ProfileKind"),
            kind,
            &format!("Loop {k}: reference profile kind (value plus one term)"),
        ));
        for (j, (f, unit, d)) in FIELDS.iter().enumerate() {
            v.push(real_param(
                &format!("loop{k}_{f}"),
                fields[j],
                if unit.is_empty() { "1" } else { unit },
                &format!("Loop {k}: {d}"),
            ));
        }
    }
    for (i, n) in STATE_NAMES.iter().enumerate() {
        v.push(real_param(&format!("initial_{n}"), 0.0, STATE_UNITS[i], &format!("Initial {n}, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides")));
    }
    debug_assert_eq!(v.len(), MODEL0);
    tables::model_parameters(&mut v);
    v.push(VarDef {
        name: "sensitivity_parameter".into(),
        ty: VarType::String,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        start: Value::String(String::new()),
        unit: None,
        display_unit: None,
        description: "A model parameter (e.g. Mds, alpha1): the outputs d_<variable>_d_parameter give the inverse solution's sensitivity to it (sensitivity models, dual numbers); empty = none".into(),
    });
    for (i, n) in INPUT_NAMES.iter().chain(STATE_NAMES.iter()).enumerate() {
        let unit = if i < 6 {
            INPUT_UNITS[i]
        } else {
            STATE_UNITS[i - 6]
        };
        let mut d = real_output(
            &format!("d_{n}_d_parameter"),
            "1",
            Initial::Calculated,
            0.0,
            &format!("Sensitivity of {n} [{unit}] to sensitivity_parameter (per its unit)"),
        );
        d.display_unit = None;
        v.push(d);
    }
    // Running figures of the manoeuvre, sampled like `invsim inverse` samples its output rows:
    // a master can run a whole manoeuvre in one fmi2DoStep and read them once (a sweep).
    v.push(real_param(
        "summary_interval",
        0.1,
        "s",
        "Sampling interval of the running figures (a multiple of integration_step; the CLI's output interval)",
    ));
    v.push(real_output(
        "rise",
        "m",
        Initial::Calculated,
        0.0,
        "Running figure: z(0) minus the least z sampled so far (how far the vehicle rose)",
    ));
    v.push(real_output(
        "max_abs_y",
        "m",
        Initial::Calculated,
        0.0,
        "Running figure: the largest |y| sampled so far (lateral displacement)",
    ));
    for k in 1..=MAX_LOOPS {
        let mut e = real_output(
            &format!("loop{k}_max_error"),
            "1",
            Initial::Calculated,
            0.0,
            &format!("Running figure: the largest |loop{k}_error| sampled so far"),
        );
        e.display_unit = None;
        v.push(e);
    }
    let mut enums = tables::enums();
    enums.push(EnumType {
        name: "ProfileKind",
        items: vec![
            ("constant".into(), "value".into()),
            ("ramp".into(), "value + rate (t - start) after start".into()),
            ("step".into(), "value + size after start".into()),
            (
                "bell".into(),
                "value + velocity-type bell (eq. 18): peak at start + duration/2".into(),
            ),
            (
                "smooth_step".into(),
                "value + position-type smooth step (eq. 17) of size over duration".into(),
            ),
            ("external".into(), "the input loopk_reference".into()),
        ],
    });
    ModelInfo {
        model_name: "NpsAuvInverse",
        model_identifier: "NpsAuvInverse",
        description: "Inverse simulation of the NPS AUV II by high-gain feedback (Murray-Smith): the actuator histories that fly a required manoeuvre, with actuator limits in the loop",
        variables: v,
        enums,
        units: tables::units(),
        log_categories: tables::log_categories(),
        default_stop_time: default.as_ref().map_or(60.0, |c| c.file.stop_time),
        default_step: 0.1,
        max_output_derivative_order: 1,
        can_interpolate_inputs: true,
        provides_directional_derivative: true,
    }
}

/// A reference as kind index plus the six fields (value, start, rate, size, peak, duration).
fn canonical(r: &Reference) -> Result<(usize, [f64; 6]), String> {
    let mut f = [0.0; 6];
    let mut kind = 0;
    for t in &r.terms {
        match *t {
            Term::Constant { value } => f[0] += value,
            _ if kind != 0 => return Err("a reference with more than one non-constant term".into()),
            Term::Ramp { start, rate } => (kind, f[1], f[2]) = (1, start, rate),
            Term::Step { start, size } => (kind, f[1], f[3]) = (2, start, size),
            Term::Bell {
                start,
                peak,
                duration,
            } => (kind, f[1], f[4], f[5]) = (3, start, peak, duration),
            Term::SmoothStep {
                start,
                size,
                duration,
            } => (kind, f[1], f[3], f[5]) = (4, start, size, duration),
            Term::Table { .. } => return Err("a tabulated reference".into()),
        }
    }
    Ok((kind, f))
}

fn reference_of(kind: usize, f: &[f64; 6]) -> Reference {
    let mut terms = vec![Term::Constant { value: f[0] }];
    match kind {
        1 => terms.push(Term::Ramp {
            start: f[1],
            rate: f[2],
        }),
        2 => terms.push(Term::Step {
            start: f[1],
            size: f[3],
        }),
        3 => terms.push(Term::Bell {
            start: f[1],
            peak: f[4],
            duration: f[5],
        }),
        4 => terms.push(Term::SmoothStep {
            start: f[1],
            size: f[3],
            duration: f[5],
        }),
        _ => {}
    }
    Reference { terms }
}

/// Running figures over the samples t0 + k summary_interval (as the CLI's summary computes them
/// from its output rows).
#[derive(Clone, Copy, Debug, Default)]
struct Figures {
    z0: f64,
    min_z: f64,
    max_abs_y: f64,
    max_error: [f64; MAX_LOOPS],
}

impl Figures {
    fn sample(&mut self, x: &SVector<f64, 12>, errors: impl Iterator<Item = f64>) {
        self.min_z = self.min_z.min(x[8]);
        self.max_abs_y = self.max_abs_y.max(x[7].abs());
        for (m, e) in self.max_error.iter_mut().zip(errors) {
            *m = m.max(e.abs());
        }
    }
}

/// Index of `summary_interval`; the figure outputs follow it.
fn figure_index() -> usize {
    static I: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *I.get_or_init(|| {
        InverseFmu::described()
            .info
            .index("summary_interval")
            .unwrap_or(0)
    })
}

pub(crate) static DESCRIBED: DescribedCell = DescribedCell::new();

type Inv = Inverter<AuvModel<f64>, 12, 6>;

/// The inverter's dynamic state in the FMU.
#[derive(Clone, Debug)]
pub struct InverseFmu {
    inv: Option<Inv>,
    stepper: Option<Stepper<12, 6>>,
    external: Vec<bool>,
    ref_derivative: [f64; MAX_LOOPS],
    h_int: f64,
    /// Start time: the internal grid is t0 + k h_int.
    t0: f64,
    /// The running figures sample every `per` internal steps.
    per: u64,
    figures: Figures,
    energy: f64,
    limits: [bool; N_INPUTS],
    u: SVector<f64, 6>,
    time: f64,
    /// The sensitivity run, when a parameter is chosen.
    dual: Option<DualRun>,
    /// An external reference input was set since the outputs were computed.
    inputs_changed: bool,
}

/// Index of the first sensitivity output and of the parameter naming it.
fn sens_indices() -> (usize, usize) {
    let info = &InverseFmu::described().info;
    let p = info.index("sensitivity_parameter").unwrap_or(0);
    (p + 1, p)
}

const NOT_SET_UP: &str = "the model is not set up (set-up failed or has not run)";

impl InverseFmu {
    /// The inverter and its stepper, once set up.
    fn parts(&self) -> Result<(&Inv, &Stepper<12, 6>), String> {
        match (&self.inv, &self.stepper) {
            (Some(inv), Some(s)) => Ok((inv, s)),
            _ => Err(NOT_SET_UP.into()),
        }
    }

    fn read(&self, store: &mut Store, t0: f64) -> Result<(Inv, AuvConfig), String> {
        let info = &Self::described().info;
        let name = store.values[CASE].text().to_string();
        let case = Case::load(&name).map_err(|e| format!("case: {e}"))?;
        let explicit = store.explicit.clone();
        let idx = |n: &str| info.index(n);
        let cfg = tables::config_from(
            info,
            &|n| idx(n).map(|i| store.values[i].clone()),
            case.config.clone(),
            &|n| idx(n).is_some_and(|i| explicit[i]),
        )?;
        let nl = if explicit[LOOP_COUNT] {
            store.values[LOOP_COUNT].integer() as usize
        } else {
            case.file.loops.len()
        };
        if !(1..=MAX_LOOPS).contains(&nl) {
            return Err(format!("loop_count = {nl}: expected 1..{MAX_LOOPS}"));
        }
        let mut loops = Vec::new();
        let mut external = Vec::new();
        for k in 0..nl {
            let b = LOOP0 + k * PER_LOOP;
            if let Some(spec) = case.file.loops.get(k) {
                let (kind, f) = canonical(&spec.reference).map_err(|e| {
                    format!(
                        "case {name} loop {}: {e} cannot be expressed by the FMU's parameters",
                        k + 1
                    )
                })?;
                let defaults = [
                    Value::Integer(
                        1 + STATE_NAMES
                            .iter()
                            .position(|s| *s == spec.output)
                            .unwrap_or(0) as i32,
                    ),
                    Value::Integer(
                        1 + INPUT_NAMES
                            .iter()
                            .position(|s| *s == spec.actuator)
                            .unwrap_or(0) as i32,
                    ),
                    Value::Real(spec.gain),
                    Value::Integer(spec.sign.map_or(0, |s| s as i32)),
                    Value::Real(spec.integral_gain),
                    Value::Integer(kind as i32 + 1),
                ];
                for (j, d) in defaults.into_iter().enumerate() {
                    if !explicit[b + j] {
                        store.values[b + j] = d;
                    }
                }
                for (j, x) in f.iter().enumerate() {
                    if !explicit[b + 6 + j] {
                        store.values[b + 6 + j] = Value::Real(*x);
                    }
                }
            }
            let g = |j: usize| store.values[b + j].clone();
            let sign = match g(3).integer() {
                0 => None,
                1 => Some(1.0),
                -1 => Some(-1.0),
                s => return Err(format!("loop{}_sign = {s}: expected 0, 1 or -1", k + 1)),
            };
            let kind = (g(5).integer() - 1) as usize;
            let fields: [f64; 6] = std::array::from_fn(|j| g(6 + j).real());
            let ext = KINDS.get(kind) == Some(&"external");
            let reference = if ext {
                Reference::constant(store.real(REFIN0 + k))
            } else {
                reference_of(kind, &fields)
            };
            loops.push(Loop {
                output: (g(0).integer() - 1) as usize,
                actuator: (g(1).integer() - 1) as usize,
                gain: g(2).real(),
                sign,
                integral_gain: g(4).real(),
                reference,
            });
            external.push(ext);
        }
        tables::config_into(&cfg, &mut |n, v| {
            if let Some(i) = idx(n) {
                store.values[i] = v;
            }
        });
        store.values[LOOP_COUNT] = Value::Integer(nl as i32);
        let model = cfg.build().map_err(|e| e.to_string())?;
        let h = store.real(idx("integration_step").unwrap_or(MODEL0));
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "integration_step = {h}: expected a finite step > 0"
            ));
        }
        let mut initial = Vec::new();
        for (i, n) in STATE_NAMES.iter().enumerate() {
            if explicit[INITIAL0 + i] {
                initial.push((i, store.real(INITIAL0 + i)));
            } else if let Some(v) = case.file.initial.get(*n) {
                initial.push((i, *v));
                store.values[INITIAL0 + i] = Value::Real(*v);
            }
        }
        let mut base = SVector::<f64, 12>::zeros();
        for &(i, v) in &initial {
            base[i] = v;
        }
        let mut fixed = model.default_input();
        for (n, v) in &case.file.inputs {
            if let Some(i) = INPUT_NAMES.iter().position(|s| s == n) {
                fixed[i] = *v;
            }
        }
        let mut inv = Inverter {
            model,
            loops,
            fixed,
            base,
            initial,
            settings: RunSettings {
                start: t0,
                stop: t0,
                step: h,
                interval: h,
            },
        };
        // The settings only name the step in messages here; the FMU steps itself.
        inv.settings.stop = t0;
        let _ = external;
        Ok((inv, cfg))
    }

    fn write_outputs(&mut self, store: &mut Store, t: f64, log: Log) -> Result<(), String> {
        // Field borrows (not `parts`): the limits are updated below.
        let (Some(inv), Some(s)) = (&self.inv, &self.stepper) else {
            return Err(NOT_SET_UP.into());
        };
        let (u, limits, err) = inv.applied(s, t, self.h_int);
        for i in 0..6 {
            store.set_real(ACT0 + i, u[i]);
        }
        for i in 0..12 {
            store.set_real(STATE0 + i, s.z.x[i]);
        }
        for k in 0..MAX_LOOPS {
            let (r, e) = inv
                .loops
                .get(k)
                .map_or((0.0, 0.0), |l| (l.reference.value(t), err[k]));
            store.set_real(TARGET0 + k, r);
            store.set_real(ERROR0 + k, e);
        }
        for i in 0..N_INPUTS {
            let at = matches!(limits[i], Limit::Amplitude | Limit::Rate);
            if at != self.limits[i] {
                log(
                    "logSaturation",
                    format!(
                        "{} {} its limit at t = {t}",
                        INPUT_NAMES[i],
                        if at { "reached" } else { "left" }
                    ),
                );
            }
            self.limits[i] = at;
            store.values[LIMIT0 + i] = Value::Boolean(at);
        }
        let dudt = match s.prev_u {
            Some(p) => (u - p) / s.prev_h,
            None => SVector::zeros(),
        };
        let mut y = [0.0; 3];
        inv.model
            .outputs(&s.z.x, &u, &dudt, &mut y)
            .map_err(|e| e.to_string())?;
        store.set_real(SHAFT0, y[0]);
        store.set_real(SHAFT0 + 1, y[1]);
        store.set_real(SHAFT0 + 2, self.energy);
        let f = &self.figures;
        let fi = figure_index();
        store.set_real(fi + 1, f.z0 - f.min_z);
        store.set_real(fi + 2, f.max_abs_y);
        for (k, e) in f.max_error.iter().enumerate() {
            store.set_real(fi + 3 + k, *e);
        }
        let (s0, _) = sens_indices();
        if let Some(d) = &self.dual {
            let du = d.applied(inv, &s.signs, t, self.h_int);
            for i in 0..6 {
                store.set_real(s0 + i, du[i].eps);
            }
            for i in 0..12 {
                store.set_real(s0 + 6 + i, d.z.x[i].eps);
            }
        }
        self.u = u;
        self.time = t;
        Ok(())
    }
}

impl Component for InverseFmu {
    fn described() -> &'static Described {
        DESCRIBED.get(info)
    }

    fn new() -> Self {
        InverseFmu {
            inv: None,
            stepper: None,
            external: Vec::new(),
            ref_derivative: [0.0; MAX_LOOPS],
            h_int: 0.01,
            t0: 0.0,
            per: 10,
            figures: Figures::default(),
            energy: 0.0,
            limits: [false; N_INPUTS],
            u: SVector::zeros(),
            time: 0.0,
            dual: None,
            inputs_changed: false,
        }
    }

    fn setup(&mut self, store: &mut Store, t0: f64, log: Log) -> Result<(), String> {
        let (inv, cfg) = self.read(store, t0)?;
        self.t0 = t0;
        self.external = inv
            .loops
            .iter()
            .enumerate()
            .map(|(k, _)| {
                KINDS.get((store.values[LOOP0 + k * PER_LOOP + 5].integer() - 1) as usize)
                    == Some(&"external")
            })
            .collect();
        let trim = inv.trim().map_err(|e| e.to_string())?;
        self.h_int = inv.settings.step;
        let (_, pi) = sens_indices();
        let param = store.values[pi].text().trim().to_string();
        self.dual = if param.is_empty() {
            None
        } else {
            Some(
                DualRun::new(&cfg, &inv, &trim, &param)
                    .map_err(|e| format!("sensitivity_parameter: {e}"))?,
            )
        };
        let si = store.real(figure_index());
        let per = (si / self.h_int).round();
        if !(per >= 1.0 && (si / self.h_int - per).abs() <= 1e-9 * per) {
            return Err(format!(
                "summary_interval = {si} s: expected a positive multiple of integration_step = {} s",
                self.h_int
            ));
        }
        self.per = per as u64;
        let stepper = inv.start(&trim);
        let (_, _, err) = inv.applied(&stepper, t0, self.h_int);
        let x = stepper.z.x;
        self.figures = Figures {
            z0: x[8],
            min_z: x[8],
            ..Figures::default()
        };
        self.figures
            .sample(&x, (0..inv.loops.len()).map(|k| err[k]));
        self.stepper = Some(stepper);
        self.inputs_changed = false;
        self.inv = Some(inv);
        self.energy = 0.0;
        self.limits = [false; N_INPUTS];
        self.write_outputs(store, t0, log)
    }

    fn internal_step(&self) -> f64 {
        self.h_int
    }

    fn step(&mut self, store: &mut Store, t: f64, h: f64, log: Log) -> Result<(), String> {
        let mut inv = self.inv.take().ok_or(NOT_SET_UP)?;
        for (k, ext) in self.external.iter().enumerate() {
            if *ext {
                let v = store.real(REFIN0 + k);
                let d = self.ref_derivative[k];
                inv.loops[k].reference = Reference {
                    terms: vec![
                        Term::Constant { value: v },
                        Term::Ramp { start: t, rate: d },
                    ],
                };
            }
        }
        let saved = (
            self.stepper.clone(),
            self.energy,
            self.dual.clone(),
            self.figures,
        );
        let mut s = self.stepper.take().ok_or(NOT_SET_UP)?;
        let grid = Grid::new(self.t0, self.h_int).substeps(t, t + h);
        let end = grid.end();
        let mut result = Ok(());
        for sub in grid {
            let (ts, hs) = (sub.start, sub.len);
            let applied = inv.applied(&s, ts, hs);
            let u = applied.0;
            let dudt = s.prev_u.map_or(SVector::zeros(), |p| (u - p) / s.prev_h);
            let mut y = [0.0; 3];
            if inv.model.outputs(&s.z.x, &u, &dudt, &mut y).is_ok() {
                self.energy += y[1] * hs;
            }
            if let Some(d) = self.dual.as_mut()
                && let Err(e) = d.advance(&inv, &s.signs, ts, hs)
            {
                result = Err(e.to_string());
                break;
            }
            if let Err(e) = inv.advance_from(&mut s, ts, hs, applied) {
                result = Err(e.to_string());
                break;
            }
            if sub.end_index.is_some_and(|k| k % self.per == 0) {
                let (_, _, err) = inv.applied(&s, sub.end, self.h_int);
                self.figures
                    .sample(&s.z.x, (0..inv.loops.len()).map(|k| err[k]));
            }
        }
        self.stepper = Some(s);
        self.inv = Some(inv);
        let limits = self.limits;
        let result = result.and_then(|()| self.write_outputs(store, end, log));
        if result.is_err() {
            // A failed step leaves the instance where it was (the store's Real values are put
            // back by the instance).
            (self.stepper, self.energy, self.dual, self.figures) = saved;
            self.limits = limits;
        } else {
            self.inputs_changed = false;
        }
        result
    }

    fn output_derivative(&self, store: &Store, index: usize, order: i32) -> Result<f64, String> {
        let name = &Self::described().info.variables[index].name;
        if order != 1 {
            return Err(format!(
                "{name}: only first derivatives are provided (order {order})"
            ));
        }
        let (inv, s) = self.parts()?;
        let t = self.time;
        let f = inv
            .model
            .derivative(&s.z.x, &self.u)
            .map_err(|e| e.to_string())?;
        let ref_rate = |k: usize| {
            if self.external.get(k) == Some(&true) {
                self.ref_derivative[k]
            } else {
                inv.loops[k].reference.derivative(t)
            }
        };
        match index {
            i if (ACT0..ACT0 + 6).contains(&i) => {
                let a = i - ACT0;
                let Some(k) = inv.loops.iter().position(|l| l.actuator == a) else {
                    return Ok(0.0);
                };
                if self.limits[a] || store.values[LIMIT0 + a].boolean() {
                    return Ok(0.0);
                }
                let l = &inv.loops[k];
                let e = l.reference.value(t) - s.z.x[l.output];
                let edot = ref_rate(k) - f[l.output];
                Ok(s.signs[k] * (l.gain * edot + l.integral_gain * e))
            }
            i if (STATE0..STATE0 + 12).contains(&i) => Ok(f[i - STATE0]),
            i if (TARGET0..TARGET0 + MAX_LOOPS).contains(&i) => {
                let k = i - TARGET0;
                Ok(if k < inv.loops.len() {
                    ref_rate(k)
                } else {
                    0.0
                })
            }
            i if (ERROR0..ERROR0 + MAX_LOOPS).contains(&i) => {
                let k = i - ERROR0;
                Ok(if k < inv.loops.len() {
                    ref_rate(k) - f[inv.loops[k].output]
                } else {
                    0.0
                })
            }
            _ => Err(format!("{name}: no derivative is provided for this output")),
        }
    }

    fn set_input_derivative(&mut self, index: usize, order: i32, value: f64) -> Result<(), String> {
        if order != 1 {
            return Err(format!(
                "derivative order {order}: only first-order input derivatives are used"
            ));
        }
        let k = index
            .checked_sub(REFIN0)
            .filter(|&k| k < MAX_LOOPS)
            .ok_or("not an input")?;
        self.ref_derivative[k] = value;
        Ok(())
    }

    fn input_set(&mut self, index: usize) {
        if let Some(k) = index.checked_sub(REFIN0).filter(|&k| k < MAX_LOOPS) {
            self.ref_derivative[k] = 0.0;
            self.inputs_changed = true;
        }
    }

    fn refresh(&mut self, store: &mut Store) -> Result<(), String> {
        if !self.inputs_changed || self.inv.is_none() {
            return Ok(());
        }
        self.inputs_changed = false;
        let t = self.time;
        if let Some(inv) = self.inv.as_mut() {
            for (k, ext) in self.external.iter().enumerate() {
                if *ext {
                    inv.loops[k].reference = Reference {
                        terms: vec![
                            Term::Constant {
                                value: store.real(REFIN0 + k),
                            },
                            Term::Ramp {
                                start: t,
                                rate: self.ref_derivative[k],
                            },
                        ],
                    };
                }
            }
        }
        self.write_outputs(store, t, &mut |_, _| {})
    }

    fn directional_derivative(
        &self,
        _store: &Store,
        unknown: usize,
        known: usize,
    ) -> Result<f64, String> {
        let (inv, s) = self.parts()?;
        // The only inputs are the external references; each feeds its loop's target, error and
        // actuator (through the loop law, unless the actuator sits at a limit) directly.
        let Some(k) = known
            .checked_sub(REFIN0)
            .filter(|&k| k < inv.loops.len() && self.external[k])
        else {
            return Ok(0.0);
        };
        let l = &inv.loops[k];
        let (_, limits, _) = inv.applied(s, self.time, self.h_int);
        let dw = if limits[l.actuator] == Limit::Free {
            s.signs[k] * l.gain
        } else {
            0.0
        };
        let c = &inv.model.coeffs;
        let n = self.u[4];
        let dtorque_dn = c.I_o / s.prev_h + c.rho * c.C_D * n * c.R_disc.powi(3);
        Ok(match unknown {
            i if i == ACT0 + l.actuator => dw,
            i if i == TARGET0 + k || i == ERROR0 + k => 1.0,
            i if i == SHAFT0 && l.actuator == 4 => dtorque_dn * dw,
            i if i == SHAFT0 + 1 && l.actuator == 4 => {
                let torque = 0.5 * c.rho * c.C_D * n * n * c.R_disc.powi(3)
                    + c.I_o * s.prev_u.map_or(0.0, |p| (n - p[4]) / s.prev_h);
                (dtorque_dn * n + torque) * dw
            }
            _ => 0.0,
        })
    }

    fn encode(&self, w: &mut Writer) {
        w.bool(self.stepper.is_some());
        if let Some(s) = &self.stepper {
            w.f64s(s.z.x.as_slice());
            w.f64s(s.z.xi.as_slice());
            w.bool(s.prev_u.is_some());
            w.f64s(s.prev_u.unwrap_or_else(SVector::zeros).as_slice());
            w.f64(s.prev_h);
            w.u64(s.steps);
            w.f64s(&s.signs);
            w.f64s(&s.stiffness);
            w.f64s(&s.time_at_limit);
            let flat: Vec<f64> = s
                .chatter
                .iter()
                .flat_map(|c| [c.0, c.1 as f64, c.2 as f64])
                .collect();
            w.f64s(&flat);
            w.f64s(&s.spread_run.iter().map(|v| *v as f64).collect::<Vec<_>>());
            w.f64s(&s.stuck_run.iter().map(|v| *v as f64).collect::<Vec<_>>());
            let alt: Vec<f64> = s
                .alternation
                .iter()
                .flat_map(|a| [a.0, a.1 as f64])
                .collect();
            w.f64s(&alt);
        }
        w.f64s(&self.ref_derivative);
        w.f64(self.energy);
        let f = &self.figures;
        w.f64s(&[f.z0, f.min_z, f.max_abs_y]);
        w.f64s(&f.max_error);
        w.f64s(&self.limits.map(|b| f64::from(u8::from(b))));
        w.f64s(self.u.as_slice());
        w.f64(self.time);
        w.bool(self.dual.is_some());
        if let Some(d) = &self.dual {
            let zs: Vec<f64> =
                d.z.x
                    .iter()
                    .chain(d.z.xi.iter())
                    .flat_map(|v| [v.re, v.eps])
                    .collect();
            w.f64s(&zs);
            let (p, has) = d.prev_parts();
            w.bool(has);
            w.f64s(&p);
        }
    }

    fn decode(&mut self, r: &mut Reader) -> Result<(), String> {
        // A counter is a whole number of steps; anything else is a corrupt state.
        let count = |v: f64| {
            if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v < 9.0e15 {
                Ok(v as u64)
            } else {
                Err(format!("FMU state corrupt: step count {v}"))
            }
        };
        let finite = |v: f64| {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(format!("FMU state corrupt: non-finite value {v}"))
            }
        };
        let all_finite = |v: &[f64]| v.iter().try_for_each(|x| finite(*x).map(|_| ()));
        let sizes = |v: &Vec<f64>, n: usize| {
            if v.len() == n {
                Ok(())
            } else {
                Err(format!(
                    "FMU state corrupt: {} numbers where {n} belong",
                    v.len()
                ))
            }
        };
        if r.bool()? {
            let mut s = self
                .stepper
                .clone()
                .ok_or("FMU state of a set-up instance for one that is not")?;
            let nl = s.signs.len();
            let x = r.f64s()?;
            sizes(&x, 12)?;
            let xi = r.f64s()?;
            sizes(&xi, 6)?;
            let has_prev = r.bool()?;
            let p = r.f64s()?;
            sizes(&p, 6)?;
            all_finite(&x)?;
            all_finite(&xi)?;
            all_finite(&p)?;
            s.z.x = SVector::from_column_slice(&x);
            s.z.xi = SVector::from_column_slice(&xi);
            s.prev_u = has_prev.then(|| SVector::from_column_slice(&p));
            s.prev_h = r.f64()?;
            if !(s.prev_h.is_finite() && s.prev_h > 0.0) {
                return Err(format!("FMU state corrupt: step {}", s.prev_h));
            }
            s.steps = r.u64()?;
            let signs = r.f64s()?;
            sizes(&signs, nl)?;
            if signs.iter().any(|v| v.abs() != 1.0) {
                return Err("FMU state corrupt: a loop sign other than +-1".into());
            }
            s.signs = signs;
            let st = r.f64s()?;
            sizes(&st, nl)?;
            all_finite(&st)?;
            s.stiffness = st;
            let tl = r.f64s()?;
            sizes(&tl, 6)?;
            all_finite(&tl)?;
            s.time_at_limit.copy_from_slice(&tl);
            let ch = r.f64s()?;
            sizes(&ch, 3 * nl)?;
            let mut chatter = Vec::with_capacity(nl);
            for c in ch.chunks(3) {
                if !(c[0] == 0.0 || c[0].abs() == 1.0) {
                    return Err(format!("FMU state corrupt: limit side {}", c[0]));
                }
                chatter.push((c[0], count(c[1])?, count(c[2])?));
            }
            s.chatter = chatter;
            let sp = r.f64s()?;
            sizes(&sp, nl)?;
            s.spread_run = sp.iter().map(|v| count(*v)).collect::<Result<_, _>>()?;
            let su = r.f64s()?;
            sizes(&su, nl)?;
            s.stuck_run = su.iter().map(|v| count(*v)).collect::<Result<_, _>>()?;
            let al = r.f64s()?;
            sizes(&al, 2 * nl)?;
            s.alternation = al
                .chunks(2)
                .map(|c| Ok((finite(c[0])?, count(c[1])?)))
                .collect::<Result<_, String>>()?;
            self.stepper = Some(s);
        }
        let rd = r.f64s()?;
        sizes(&rd, MAX_LOOPS)?;
        all_finite(&rd)?;
        self.ref_derivative.copy_from_slice(&rd);
        self.energy = finite(r.f64()?)?;
        let f = r.f64s()?;
        sizes(&f, 3)?;
        let e = r.f64s()?;
        sizes(&e, MAX_LOOPS)?;
        all_finite(&f)?;
        all_finite(&e)?;
        self.figures = Figures {
            z0: f[0],
            min_z: f[1],
            max_abs_y: f[2],
            max_error: std::array::from_fn(|k| e[k]),
        };
        let lim = r.f64s()?;
        sizes(&lim, N_INPUTS)?;
        for (i, v) in lim.iter().enumerate() {
            self.limits[i] = *v != 0.0;
        }
        let u = r.f64s()?;
        sizes(&u, 6)?;
        all_finite(&u)?;
        self.u = SVector::from_column_slice(&u);
        self.time = finite(r.f64()?)?;
        if r.bool()? {
            let d = self
                .dual
                .as_mut()
                .ok_or("FMU state with a sensitivity run for an instance without one")?;
            let zs = r.f64s()?;
            sizes(&zs, 36)?;
            let has = r.bool()?;
            let p = r.f64s()?;
            sizes(&p, 12)?;
            all_finite(&zs)?;
            all_finite(&p)?;
            d.restore(&zs, has.then_some(p.as_slice()));
        }
        Ok(())
    }
}
