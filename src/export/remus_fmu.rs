//! The Remus100 FMU: REMUS 100's forward model (docs/remus100.md) as the forward component of
//! forward_fmu.rs. Inputs are the commands (delta_r, delta_s \[rad\], n \[rad/s\]); outputs the 15
//! states, the actuators' own positions last, whose start values are the initial state, and the
//! propeller's torque, power and thrust; parameters every setting of the model and the step.
//! Co-Simulation and Model Exchange.

use super::forward_fmu::{FmuVehicle, VehicleFmu};
use super::tables::{self, real_input, real_output};
use crate::fmi::component::DescribedCell;
use crate::fmi::variables::{Initial, ModelInfo, Store};
use crate::model::remus100::config::RemusConfig;
use crate::model::remus100::{
    REMUS_INFO, REMUS_INPUT_NAMES, REMUS_INPUT_UNITS, REMUS_INPUTS, REMUS_OUTPUT_NAMES,
    REMUS_STATE_NAMES, REMUS_STATE_UNITS, REMUS_STATES, Remus100,
};

/// The Remus100 FMU.
pub type Remus100Fmu = VehicleFmu<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>;

static DESCRIBED: DescribedCell = DescribedCell::new();

/// Free the description (at unload, when no instance is alive).
///
/// # Safety
/// No reference into the description may be alive.
pub(crate) unsafe fn release() {
    // SAFETY: the caller's promise.
    unsafe { DESCRIBED.release() }
}

/// What each state is: the 12 rigid-body states, then the actuators' own.
const STATE_DESCRIPTIONS: [&str; REMUS_STATES] = {
    let rigid = crate::model::vectors::STATE_DESCRIPTIONS;
    let own = [
        "rudder angle, the servo's own (follows delta_r with lag T_delta)",
        "stern-plane angle, the servo's own (follows delta_s with lag T_delta)",
        "propeller speed, the motor's own (follows n with lag T_n)",
    ];
    let mut all = [""; REMUS_STATES];
    let mut i = 0;
    while i < REMUS_STATES {
        all[i] = if i < rigid.len() {
            rigid[i]
        } else {
            own[i - rigid.len()]
        };
        i += 1;
    }
    all
};

fn info() -> ModelInfo {
    let mut v = Vec::new();
    for (i, n) in REMUS_STATE_NAMES.iter().enumerate() {
        v.push(real_output(
            n,
            REMUS_STATE_UNITS[i],
            Initial::Exact,
            0.0,
            &format!(
                "State: {}; its start value is the initial state",
                STATE_DESCRIPTIONS[i]
            ),
        ));
    }
    // The propeller's loads follow its own speed and the vehicle's motion: states, no input.
    let odesc = [
        ("N.m", "Propeller torque"),
        ("W", "Shaft power: torque times n_actual"),
        ("N", "Propeller thrust"),
    ];
    for (i, n) in REMUS_OUTPUT_NAMES.iter().enumerate() {
        v.push(real_output(
            n,
            odesc[i].0,
            Initial::Calculated,
            0.0,
            odesc[i].1,
        ));
    }
    let idesc = [
        "Rudder command (positive: turn to starboard)",
        "Stern-plane command (positive: nose down)",
        "Propeller speed command",
    ];
    for (i, n) in REMUS_INPUT_NAMES.iter().enumerate() {
        v.push(real_input(n, REMUS_INPUT_UNITS[i], 0.0, idesc[i]));
    }
    super::inverse_vehicle::remus_parameters(
        &mut v,
        &RemusConfig::default(),
        crate::simulation::forward::DEFAULT_STEP,
    );
    for (i, n) in REMUS_STATE_NAMES.iter().enumerate() {
        let unit = format!("{}/s", REMUS_STATE_UNITS[i])
            .replace("m/s/s", "m/s2")
            .replace("rad/s/s", "rad/s2");
        v.push(tables::state_derivative(
            i,
            n,
            &unit,
            &format!("Time derivative of {} ({n})", STATE_DESCRIPTIONS[i]),
        ));
    }
    let inputs = REMUS_STATES + REMUS_OUTPUT_NAMES.len();
    tables::model_info(
        "Remus100",
        "Remus100",
        "REMUS 100 AUV: nonlinear 6-DOF forward model built from its dimensions (Fossen 2021, \
         propeller of Allen, Vorus and Prestero 2000), fin and propeller lags, ocean current, \
         fixed-step RK4"
            .into(),
        v,
        |i| {
            i.can_interpolate_inputs = true;
            // The states to read and the commands to set at each internal step.
            i.intermediate = (0..REMUS_STATES)
                .chain(inputs..inputs + REMUS_INPUTS)
                .collect();
            i.model_exchange = true;
        },
    )
}

impl FmuVehicle<REMUS_STATES, REMUS_INPUTS> for Remus100<f64> {
    const NAME: &'static str = "Remus100";
    fn info() -> ModelInfo {
        info()
    }
    fn cell() -> &'static DescribedCell {
        &DESCRIBED
    }
    fn from_store(store: &Store) -> Result<Self, String> {
        let info = &DESCRIBED.get(|| super::described(info())).info;
        let mut cfg = RemusConfig::default();
        for p in REMUS_INFO {
            let i = info
                .index(p.name)
                .ok_or_else(|| format!("the FMU has no parameter {}", p.name))?;
            cfg.set_number(p.name, store.real(i))
                .map_err(|e| e.to_string())?;
        }
        cfg.build().map_err(|e| e.to_string())
    }
}
