//! The model's discrete options, each settable by its spelling (`propulsion=original`,
//! `mass_matrix=mss`).

use crate::error::ParamError;
use std::fmt;
use std::str::FromStr;

/// The settings that name a discrete option rather than a number.
pub const OPTION_SETTINGS: [&str; 2] = ["propulsion", "mass_matrix"];

/// Whether setting `name` is one of the discrete options ([`OPTION_SETTINGS`]).
pub fn is_option(name: &str) -> bool {
    OPTION_SETTINGS.contains(&name)
}

/// The propulsion model (docs/model.md section 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Propulsion {
    /// Murray-Smith's bilinear thrust T = Tm |n| n + Tnu |n| u (the mission's model).
    #[default]
    Bilinear,
    /// Healey & Lienard / MSS: X_prop' = Cd0 (|eta| eta - 1), eta = 0.012 n / u.
    Original,
}

/// Which inverse of the mass matrix the accelerations use (docs/model.md section 6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MassMatrixKind {
    /// The exact inverse of M_RB + M_A from the parameters.
    #[default]
    Exact,
    /// MSS classic's hard-coded 4-digit inverse (cross-checks against MSS to round-off).
    Mss,
}

macro_rules! text_enum {
    ($ty:ident, $setting:literal, $($variant:ident = $text:literal),*) => {
        impl $ty {
            /// Every accepted spelling, in declaration order.
            pub const NAMES: &'static [&'static str] = &[$($text),*];
            /// This option's spelling.
            pub fn name(self) -> &'static str {
                match self { $($ty::$variant => $text),* }
            }
        }
        impl FromStr for $ty {
            type Err = ParamError;
            fn from_str(s: &str) -> Result<Self, ParamError> {
                match s.trim() {
                    $($text => Ok($ty::$variant),)*
                    other => Err(ParamError::BadText {
                        name: $setting.to_string(),
                        text: other.to_string(),
                        expected: format!("one of {}", Self::NAMES.join(", ")),
                    }),
                }
            }
        }
        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}
text_enum!(
    Propulsion,
    "propulsion",
    Bilinear = "bilinear",
    Original = "original"
);
text_enum!(MassMatrixKind, "mass_matrix", Exact = "exact", Mss = "mss");
