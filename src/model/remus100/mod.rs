//! The second built-in vehicle: the REMUS 100 in Fossen's model (docs/remus100.md), built from
//! its dimensions, so that any torpedo-shaped AUV is one set of its parameters. 15 states: the
//! 12 of the vehicle (u v w p q r x y z phi theta psi, as NPS AUV II) and its actuators' own
//! positions (delta_r_actual, delta_s_actual, n_actual), which follow the commanded inputs
//! (delta_r, delta_s, n) through first-order lags and sit at their limits.

pub mod config;
pub mod forces;
pub mod hull;
pub mod params;

use super::Model;
use super::actuators::Actuators;
use super::current::{body_current, still};
use super::kinematics::{Trig, euler_rates};
use super::vectors::check_finite;
use crate::error::{ModelError, ParamError};
use crate::scalar::{Scalar, sin_cos};
use forces::{Inputs, generalized_force};
use hull::Hull;
use nalgebra::SVector;
pub use params::{REMUS_INFO, RemusCoeffs};

pub const REMUS_STATES: usize = 15;
pub const REMUS_INPUTS: usize = 3;
/// State names, in state-vector order.
pub const REMUS_STATE_NAMES: [&str; REMUS_STATES] = [
    "u",
    "v",
    "w",
    "p",
    "q",
    "r",
    "x",
    "y",
    "z",
    "phi",
    "theta",
    "psi",
    "delta_r_actual",
    "delta_s_actual",
    "n_actual",
];
/// SI units of the states.
pub const REMUS_STATE_UNITS: [&str; REMUS_STATES] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "m", "m", "m", "rad", "rad", "rad", "rad",
    "rad", "rad/s",
];
/// The commanded inputs, in input-vector order.
pub const REMUS_INPUT_NAMES: [&str; REMUS_INPUTS] = ["delta_r", "delta_s", "n"];
/// SI units of the inputs.
pub const REMUS_INPUT_UNITS: [&str; REMUS_INPUTS] = ["rad", "rad", "rad/s"];
/// Further outputs: the propeller's torque \[N.m\], shaft power \[W\] and thrust \[N\].
pub const REMUS_OUTPUT_NAMES: [&str; 3] = ["shaft_torque", "shaft_power", "thrust"];
/// The first actuator state: input j's applied position is state `ACTUATOR_STATE + j`.
pub const ACTUATOR_STATE: usize = 12;

/// The REMUS 100 with its parameters in scalar type `T` and what its dimensions imply.
#[derive(Clone, Debug)]
pub struct Remus100<T: Scalar> {
    pub coeffs: RemusCoeffs<T>,
    pub hull: Hull<T>,
    /// Limits of the commands: twice the actuators' (the states carry the limits; a command at
    /// twice the limit drives its actuator from rest to the stop within T ln 2).
    commands: Actuators<REMUS_INPUTS>,
}

/// How far beyond its actuator's limit a command may go (a multiple of the limit).
pub const COMMAND_RANGE: f64 = 2.0;

impl<T: Scalar> Remus100<T> {
    /// From validated parameters.
    pub fn new(coeffs: RemusCoeffs<T>) -> Result<Self, ParamError> {
        let mut commands = Actuators::unlimited();
        commands.max = [
            coeffs.delta_r_max.val() * COMMAND_RANGE,
            coeffs.delta_s_max.val() * COMMAND_RANGE,
            coeffs.n_max.val() * COMMAND_RANGE,
        ];
        Ok(Remus100 {
            hull: Hull::new(&coeffs)?,
            coeffs,
            commands,
        })
    }

    /// The amplitude limits of the actuator states: rudder, stern plane \[rad\], propeller
    /// \[rad/s\].
    pub fn limits(&self) -> [f64; REMUS_INPUTS] {
        let c = &self.coeffs;
        [c.delta_r_max.val(), c.delta_s_max.val(), c.n_max.val()]
    }

    /// The actuator states clipped to their limits: the applied rudder, stern plane, propeller.
    pub fn applied(&self, x: &SVector<T, REMUS_STATES>) -> [T; REMUS_INPUTS] {
        let lim = self.limits();
        std::array::from_fn(|j| crate::scalar::clamp(x[ACTUATOR_STATE + j], -lim[j], lim[j]))
    }

    /// The body accelerations and the propeller (thrust, torque) at state `x`: they depend on
    /// the actuator states, not on the commands.
    fn accelerations(&self, x: &SVector<T, REMUS_STATES>) -> Result<([T; 6], (T, T)), ModelError> {
        let c = &self.coeffs;
        let mut nu_r = [x[0], x[1], x[2], x[3], x[4], x[5]];
        let mut dnu_c = [T::cst(0.0); 2];
        if !still(c.current_speed) {
            let cur = body_current(c.current_speed, c.current_direction, x[11], x[5]);
            nu_r[0] -= cur.u;
            nu_r[1] -= cur.v;
            dnu_c = [cur.du, cur.dv];
        }
        let [delta_r, delta_s, n] = self.applied(x);
        let inputs = Inputs {
            nu_r,
            speed: (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt(),
            delta_r,
            delta_s,
            n,
            phi: sin_cos(x[9]),
            theta: sin_cos(x[10]),
        };
        let (f, prop) = generalized_force(c, &self.hull, &inputs);
        let mut acc = [T::cst(0.0); 6];
        for (i, a) in acc.iter_mut().enumerate() {
            for (j, fj) in f.iter().enumerate() {
                *a += self.hull.minv[(i, j)] * *fj;
            }
        }
        acc[0] += dnu_c[0];
        acc[1] += dnu_c[1];
        Ok((acc, prop))
    }
}

impl<T: Scalar> Remus100<T> {
    /// The rates of the vehicle's 12 states (accelerations and kinematics), which depend on the
    /// state alone; the actuator states' slots 0.
    fn body_rates(
        &self,
        x: &SVector<T, REMUS_STATES>,
    ) -> Result<SVector<T, REMUS_STATES>, ModelError> {
        let (acc, _) = self.accelerations(x)?;
        let tr = Trig::of(x[9], x[10], x[11]);
        let kin = euler_rates([x[0], x[1], x[2], x[3], x[4], x[5]], &tr, x[10].val())?;
        let mut dx = SVector::<T, REMUS_STATES>::zeros();
        for i in 0..6 {
            dx[i] = acc[i];
            dx[i + 6] = kin[i];
        }
        Ok(dx)
    }

    /// `part` (from [`Remus100::body_rates`]) with the actuator states' rates: the lags, from
    /// the applied (clipped) positions; a position at its limit stays there while its command
    /// pushes outwards.
    fn with_lags(
        &self,
        x: &SVector<T, REMUS_STATES>,
        cmd: &SVector<T, REMUS_INPUTS>,
        mut part: SVector<T, REMUS_STATES>,
    ) -> SVector<T, REMUS_STATES> {
        let c = &self.coeffs;
        let applied = self.applied(x);
        let lim = self.limits();
        for j in 0..REMUS_INPUTS {
            let tc = if j == 2 { c.T_n } else { c.T_delta };
            let rate = (cmd[j] - applied[j]) / tc;
            let s = x[ACTUATOR_STATE + j].val();
            let outwards = (s >= lim[j] && rate.val() > 0.0) || (s <= -lim[j] && rate.val() < 0.0);
            part[ACTUATOR_STATE + j] = if outwards { T::cst(0.0) } else { rate };
        }
        part
    }
}

impl<T: Scalar> Model<T, REMUS_STATES, REMUS_INPUTS> for Remus100<T> {
    fn state_names(&self) -> &'static [&'static str; REMUS_STATES] {
        &REMUS_STATE_NAMES
    }
    fn input_names(&self) -> &'static [&'static str; REMUS_INPUTS] {
        &REMUS_INPUT_NAMES
    }
    fn actuators(&self) -> &Actuators<REMUS_INPUTS> {
        &self.commands
    }

    fn derivative(
        &self,
        x: &SVector<T, REMUS_STATES>,
        cmd: &SVector<T, REMUS_INPUTS>,
    ) -> Result<SVector<T, REMUS_STATES>, ModelError> {
        check_finite(x, &REMUS_STATE_NAMES)?;
        check_finite(cmd, &REMUS_INPUT_NAMES)?;
        let part = self.body_rates(x)?;
        Ok(self.with_lags(x, cmd, part))
    }

    fn state_part(
        &self,
        x: &SVector<T, REMUS_STATES>,
    ) -> Option<Result<SVector<T, REMUS_STATES>, ModelError>> {
        Some(check_finite(x, &REMUS_STATE_NAMES).and_then(|_| self.body_rates(x)))
    }

    fn complete_derivative(
        &self,
        x: &SVector<T, REMUS_STATES>,
        cmd: &SVector<T, REMUS_INPUTS>,
        part: SVector<T, REMUS_STATES>,
    ) -> Result<SVector<T, REMUS_STATES>, ModelError> {
        check_finite(cmd, &REMUS_INPUT_NAMES)?;
        Ok(self.with_lags(x, cmd, part))
    }

    fn drifts(&self, i: usize) -> bool {
        (6..9).contains(&i) // x, y, z
    }

    fn state_rate(&self, x: &SVector<T, REMUS_STATES>, i: usize) -> Option<Result<T, ModelError>> {
        // The vehicle's 12 states move with the actuator states, not with the commands: their
        // rates follow from the state alone.
        match i {
            0..6 => Some(
                check_finite(x, &REMUS_STATE_NAMES)
                    .and_then(|_| self.accelerations(x).map(|(a, _)| a[i])),
            ),
            6..12 => {
                let tr = Trig::of(x[9], x[10], x[11]);
                let nu = [x[0], x[1], x[2], x[3], x[4], x[5]];
                Some(euler_rates(nu, &tr, x[10].val()).map(|k| k[i - 6]))
            }
            _ => None,
        }
    }

    fn check_state(&self, x: &SVector<f64, REMUS_STATES>) -> Result<(), String> {
        super::auv::check_pitch(x[10])
    }

    fn output_names(&self) -> &'static [&'static str] {
        &REMUS_OUTPUT_NAMES
    }

    fn outputs(
        &self,
        x: &SVector<f64, REMUS_STATES>,
        _u: &SVector<f64, REMUS_INPUTS>,
        _dudt: &SVector<f64, REMUS_INPUTS>,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let xt = x.map(T::cst);
        let (_, (thrust, torque)) = self.accelerations(&xt)?;
        let n = self.applied(&xt)[2].val();
        out[0] = torque.val();
        out[1] = torque.val() * n;
        out[2] = thrust.val();
        Ok(())
    }

    fn actuator_state(&self, input: usize) -> Option<(usize, f64)> {
        (input < REMUS_INPUTS).then(|| (ACTUATOR_STATE + input, self.limits()[input]))
    }
}

impl super::GenericModel<REMUS_STATES, REMUS_INPUTS> for Remus100<f64> {
    type In<T: Scalar> = Remus100<T>;
    fn lift<T: Scalar>(&self) -> Remus100<T> {
        let coeffs = self.coeffs.map(|_, v| T::cst(v));
        Remus100 {
            hull: self.hull.constants(),
            coeffs,
            commands: self.commands,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::RunSettings;
    use crate::simulation::forward::Forward;
    use crate::simulation::signal::ZohTable;

    fn settle(rpm: f64) -> f64 {
        let model = config::RemusConfig::default().build().unwrap();
        let cmd = SVector::from([0.0, 0.0, rpm * std::f64::consts::PI / 30.0]);
        let signal = ZohTable::constant(cmd);
        let settings = RunSettings {
            start: 0.0,
            stop: 120.0,
            step: 0.02,
            interval: 1.0,
        };
        let run = Forward {
            model: &model,
            signal: &signal,
            settings,
        }
        .run(SVector::zeros())
        .unwrap();
        run.samples.last().unwrap().x[0]
    }

    #[test]
    fn from_rest_the_propeller_drives_it_to_its_published_speeds() {
        // docs/remus100.md: near 2.0 m/s at 1200 rpm, near 2.5 m/s at 1525 rpm.
        let (u1200, u1525) = (settle(1200.0), settle(1525.0));
        assert!((u1200 - 2.0).abs() < 0.15, "1200 rpm: {u1200} m/s");
        assert!((u1525 - 2.5).abs() < 0.15, "1525 rpm: {u1525} m/s");
    }
}
