//! The one stepping driver of the inverter: internal steps taken one after another from a
//! [`Stepper`], the loops' references carried from one step's end to the next step's start,
//! and an observer shown each step before and after it. The CLI's run, the vehicle's inverse
//! FMU and a plant's inverse FMU all step through [`Inverter::drive`]; what they record around
//! the steps (rows, running figures, an FMU's outputs) is their observer's business.

pub use super::inverter::Applied;
use super::inverter::{Inverter, Stepper};
use super::loops::{Refs, reference_values};
use crate::error::InverseError;
use crate::model::GenericModel;
use crate::simulation::grid::Substep;

/// Where the loops stand after an internal step: the time its references were evaluated at
/// (its start plus its length), those references and, when known, the input the next step
/// applies for a given length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point<const NU: usize> {
    pub t: f64,
    pub refs: Refs<NU>,
    pub next: Option<(f64, Applied<NU>)>,
}

/// What a driver of the inverter does around each internal step. An error stops the steps.
pub trait StepObserver<const NX: usize, const NU: usize> {
    /// Before the step `sub` from `s`, at the loops' references `refs`, which applies `applied`.
    fn before(
        &mut self,
        _sub: &Substep,
        _s: &Stepper<NX, NU>,
        _refs: &Refs<NU>,
        _applied: &Applied<NU>,
    ) -> Result<(), InverseError> {
        Ok(())
    }
    /// After it: the stepper at its end, and the loops' references there.
    fn after(
        &mut self,
        _sub: &Substep,
        _s: &Stepper<NX, NU>,
        _end: &Point<NU>,
    ) -> Result<(), InverseError> {
        Ok(())
    }
}

/// Steps with nothing around them.
impl<const NX: usize, const NU: usize> StepObserver<NX, NU> for () {}

impl<M, const NX: usize, const NU: usize> Inverter<M, NX, NU>
where
    M: GenericModel<NX, NU>,
{
    /// The loops' references at `t` (those `at` carries when they are `t`'s) and the input a
    /// step of length `h` from there applies (the one `at` holds for it, if any).
    pub fn applied_at(
        &self,
        s: &Stepper<NX, NU>,
        at: Option<&Point<NU>>,
        t: f64,
        h: f64,
    ) -> (Refs<NU>, Applied<NU>) {
        match at {
            Some(p) if p.t == t => match p.next {
                Some((hn, a)) if hn == h => (p.refs, a),
                _ => (p.refs, self.applied_for(s, &p.refs, h)),
            },
            _ => {
                let refs = reference_values(&self.loops, t);
                (refs, self.applied_for(s, &refs, h))
            }
        }
    }

    /// Take the internal steps `steps` from `s`, showing `obs` each; `at` is where the last
    /// step ended (None at a start or after the references changed) and is kept up to date.
    pub fn drive(
        &self,
        s: &mut Stepper<NX, NU>,
        steps: impl IntoIterator<Item = Substep>,
        at: &mut Option<Point<NU>>,
        obs: &mut impl StepObserver<NX, NU>,
    ) -> Result<(), InverseError> {
        for sub in steps {
            let (refs, applied) = self.applied_at(s, at.as_ref(), sub.start, sub.len);
            obs.before(&sub, s, &refs, &applied)?;
            let refs = self.step(s, sub.start, sub.len, applied)?;
            let end = Point {
                t: sub.start + sub.len,
                refs,
                next: None,
            };
            *at = Some(end);
            obs.after(&sub, s, &end)?;
        }
        Ok(())
    }
}
