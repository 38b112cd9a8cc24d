//! An inverse FMU's dynamic state as bytes (fmi2SerializeFMUstate): the stepper, the
//! divergence watch, the running figures and the sensitivity run. Decoding validates every
//! number: a corrupt state is an error, never a crash or a NaN.

use super::inverse_fmu::{Figures, VehicleInverseFmu};
use super::inverse_table::MAX_LOOPS;
use super::inverse_vehicle::InverseVehicle;
use crate::error::StateError;
use crate::fmi::state_bytes::{Reader, Writer};
use crate::inverse::inverter::Stepper;
use nalgebra::SVector;

impl<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize> VehicleInverseFmu<V, NX, NU> {
    pub(super) fn encode_state(&self, w: &mut Writer) {
        w.bool(self.stepper.is_some());
        if let Some(s) = &self.stepper {
            write_stepper(w, s);
        }
        w.f64s(&self.ref_derivative);
        w.f64s(&self.ref_given.map(|b| f64::from(u8::from(b))));
        w.f64s(&self.ref_sample.map(|p| f64::from(u8::from(p.is_some()))));
        let samples: Vec<f64> = self
            .ref_sample
            .iter()
            .flat_map(|p| {
                let (t, v) = p.unwrap_or((0.0, 0.0));
                [t, v]
            })
            .collect();
        w.f64s(&samples);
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

    pub(super) fn decode_state(&mut self, r: &mut Reader) -> Result<(), StateError> {
        // What set-up computed at its start time is not this state's.
        self.at_point = None;
        read_set_up_stepper(r, &mut self.stepper)?;
        let rd = r.f64s()?;
        sizes(&rd, MAX_LOOPS)?;
        all_finite(&rd)?;
        self.ref_derivative.copy_from_slice(&rd);
        let given = r.f64s()?;
        sizes(&given, MAX_LOOPS)?;
        let has = r.f64s()?;
        sizes(&has, MAX_LOOPS)?;
        let samples = r.f64s()?;
        sizes(&samples, 2 * MAX_LOOPS)?;
        all_finite(&samples)?;
        for k in 0..MAX_LOOPS {
            self.ref_given[k] = given[k] != 0.0;
            self.ref_sample[k] = (has[k] != 0.0).then(|| (samples[2 * k], samples[2 * k + 1]));
        }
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
        sizes(&lim, NU)?;
        for (i, v) in lim.iter().enumerate() {
            self.limits[i] = *v != 0.0;
        }
        let u = r.f64s()?;
        sizes(&u, NU)?;
        all_finite(&u)?;
        self.u = SVector::from_column_slice(&u);
        self.time = finite(r.f64()?)?;
        if r.bool()? {
            let d = self.dual.as_mut().ok_or_else(|| {
                StateError::Content(
                    "FMU state with a sensitivity run for an instance without one".into(),
                )
            })?;
            let zs = r.f64s()?;
            sizes(&zs, 2 * (NX + NU))?;
            let has = r.bool()?;
            let p = r.f64s()?;
            sizes(&p, 2 * NU)?;
            all_finite(&zs)?;
            all_finite(&p)?;
            d.restore(&zs, has.then_some(p.as_slice()));
        }
        Ok(())
    }
}

/// A stepper's numbers (the closed loops' state and the divergence watch), for both inverse
/// FMUs.
pub(super) fn write_stepper<const NX: usize, const NU: usize>(w: &mut Writer, s: &Stepper<NX, NU>) {
    w.f64s(s.z.x.as_slice());
    w.f64s(s.z.xi.as_slice());
    w.bool(s.prev_u.is_some());
    w.f64s(s.prev_u.unwrap_or_else(SVector::zeros).as_slice());
    w.f64(s.prev_h);
    w.u64(s.steps);
    let nl = s.n_loops;
    let d = &s.watch;
    w.f64s(s.signs());
    w.f64s(s.stiffness());
    w.f64s(&s.time_at_limit);
    let flat: Vec<f64> = d.chatter[..nl]
        .iter()
        .flat_map(|c| [c.0, c.1 as f64, c.2 as f64])
        .collect();
    w.f64s(&flat);
    w.f64s(
        &d.spread_run[..nl]
            .iter()
            .map(|v| *v as f64)
            .collect::<Vec<_>>(),
    );
    w.f64s(
        &d.stuck_run[..nl]
            .iter()
            .map(|v| *v as f64)
            .collect::<Vec<_>>(),
    );
    let alt: Vec<f64> = d.alternation[..nl]
        .iter()
        .flat_map(|a| [a.0, a.1 as f64])
        .collect();
    w.f64s(&alt);
}

/// Read a set-up instance's stepper (a flag, then what [`write_stepper`] wrote) into `stepper`:
/// a state of a set-up instance restores only into one that is set up too.
pub(super) fn read_set_up_stepper<const NX: usize, const NU: usize>(
    r: &mut Reader,
    stepper: &mut Option<Stepper<NX, NU>>,
) -> Result<(), StateError> {
    if r.bool()? {
        let mut s = stepper.ok_or_else(|| {
            StateError::Content("FMU state of a set-up instance for one that is not".into())
        })?;
        read_stepper(r, &mut s)?;
        *stepper = Some(s);
    }
    Ok(())
}

/// Read back what [`write_stepper`] wrote into `s` (a stepper of the same loops), checking every
/// number.
pub(super) fn read_stepper<const NX: usize, const NU: usize>(
    r: &mut Reader,
    s: &mut Stepper<NX, NU>,
) -> Result<(), StateError> {
    let nl = s.n_loops;
    let x = r.f64s()?;
    sizes(&x, NX)?;
    let xi = r.f64s()?;
    sizes(&xi, NU)?;
    let has_prev = r.bool()?;
    let p = r.f64s()?;
    sizes(&p, NU)?;
    all_finite(&x)?;
    all_finite(&xi)?;
    all_finite(&p)?;
    s.z.x = SVector::from_column_slice(&x);
    s.z.xi = SVector::from_column_slice(&xi);
    s.prev_u = has_prev.then(|| SVector::from_column_slice(&p));
    s.prev_h = r.f64()?;
    if !(s.prev_h.is_finite() && s.prev_h > 0.0) {
        return Err(StateError::Corrupt(format!("step {}", s.prev_h)));
    }
    s.steps = r.u64()?;
    let signs = r.f64s()?;
    sizes(&signs, nl)?;
    if signs.iter().any(|v| v.abs() != 1.0) {
        return Err(StateError::Corrupt("a loop sign other than +-1".into()));
    }
    s.signs[..nl].copy_from_slice(&signs);
    let st = r.f64s()?;
    sizes(&st, nl)?;
    all_finite(&st)?;
    s.stiffness[..nl].copy_from_slice(&st);
    let tl = r.f64s()?;
    sizes(&tl, NU)?;
    all_finite(&tl)?;
    s.time_at_limit.copy_from_slice(&tl);
    let d = &mut s.watch;
    let ch = r.f64s()?;
    sizes(&ch, 3 * nl)?;
    for (k, c) in ch.chunks(3).enumerate() {
        if !(c[0] == 0.0 || c[0].abs() == 1.0) {
            return Err(StateError::Corrupt(format!("limit side {}", c[0])));
        }
        d.chatter[k] = (c[0], count(c[1])?, count(c[2])?);
    }
    let sp = r.f64s()?;
    sizes(&sp, nl)?;
    for (k, v) in sp.iter().enumerate() {
        d.spread_run[k] = count(*v)?;
    }
    let su = r.f64s()?;
    sizes(&su, nl)?;
    for (k, v) in su.iter().enumerate() {
        d.stuck_run[k] = count(*v)?;
    }
    let al = r.f64s()?;
    sizes(&al, 2 * nl)?;
    for (k, c) in al.chunks(2).enumerate() {
        d.alternation[k] = (finite(c[0])?, count(c[1])?);
    }
    Ok(())
}

/// A counter is a whole number of steps; anything else is a corrupt state.
pub(super) fn count(v: f64) -> Result<u64, StateError> {
    if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v < 9.0e15 {
        Ok(v as u64)
    } else {
        Err(StateError::Corrupt(format!("step count {v}")))
    }
}

pub(super) fn finite(v: f64) -> Result<f64, StateError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(StateError::Corrupt(format!("non-finite value {v}")))
    }
}

pub(super) fn all_finite(v: &[f64]) -> Result<(), StateError> {
    v.iter().try_for_each(|x| finite(*x).map(|_| ()))
}

pub(super) fn sizes(v: &[f64], n: usize) -> Result<(), StateError> {
    if v.len() == n {
        Ok(())
    } else {
        Err(StateError::Corrupt(format!(
            "{} numbers where {n} belong",
            v.len()
        )))
    }
}
