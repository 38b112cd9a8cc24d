//! The REMUS 100's configuration, settable by name (the CLI's `--set`, case files): its
//! parameter table, checked by rule when set and as a whole hull when built.

use super::Remus100;
use super::params::{REMUS_INFO, RemusCoeffs};
use crate::error::ParamError;

/// Every setting of the REMUS 100 model.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RemusConfig {
    pub coeffs: RemusCoeffs<f64>,
}

impl RemusConfig {
    /// Every name [`RemusConfig::set`] accepts.
    pub fn setting_names() -> Vec<String> {
        REMUS_INFO.iter().map(|p| p.name.to_string()).collect()
    }

    /// Whether `name` is a setting of this model.
    pub fn has_setting(name: &str) -> bool {
        REMUS_INFO.iter().any(|p| p.name == name)
    }

    /// Set a parameter by name (SI value).
    pub fn set_number(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.coeffs.set(name, value)
    }

    /// Set a parameter from text: a number with an optional display unit (`15deg`, `1200rpm`)
    /// converted to SI.
    pub fn set(&mut self, name: &str, text: &str) -> Result<(), ParamError> {
        if !Self::has_setting(name) {
            return Err(ParamError::Unknown {
                name: name.to_string(),
                valid: Self::setting_names().join(", "),
            });
        }
        let v = crate::units::parse_value(name, text)?;
        self.set_number(name, v)
    }

    /// The model in `f64` (refuses a non-physical hull: see [`super::hull::Hull::new`]).
    pub fn build(&self) -> Result<Remus100<f64>, ParamError> {
        self.build_with(|_, v| v)
    }

    /// The model in another scalar type: `lift` turns each named parameter into a `T` (seed one
    /// parameter's derivative part for a sensitivity model).
    pub fn build_with<T: crate::scalar::Scalar>(
        &self,
        lift: impl Fn(&'static str, f64) -> T,
    ) -> Result<Remus100<T>, ParamError> {
        self.coeffs.validate()?;
        Remus100::new(self.coeffs.map(lift))
    }
}
