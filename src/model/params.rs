//! Every physical constant and hydrodynamic coefficient of the NPS AUV II, with its default value,
//! unit and source (docs/model.md sections 2-4). One table, one source of truth: the struct, the
//! defaults, lookup by name and the validation rules are all generated from it.
//!
//! Knows nothing of simulation, loops or FMI.

use crate::error::ParamError;

/// What values a parameter accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Check {
    /// Any finite value.
    Finite,
    /// Finite and > 0.
    Positive,
    /// Finite and >= 0.
    NonNegative,
    /// A current speed: finite, 0 to [`MAX_CURRENT`] m/s.
    Current,
}

/// The fastest ocean current the models take \[m/s\]: beyond it a small AUV cannot make way.
pub const MAX_CURRENT: f64 = 3.0;

impl Check {
    /// Whether `v` passes.
    pub fn accepts(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Check::Finite => true,
                Check::Positive => v > 0.0,
                Check::NonNegative => v >= 0.0,
                Check::Current => (0.0..=MAX_CURRENT).contains(&v),
            }
    }
    /// What the rule expects, for error messages.
    pub fn expected(self) -> &'static str {
        match self {
            Check::Finite => "a finite number",
            Check::Positive => "a finite number > 0",
            Check::NonNegative => "a finite number >= 0",
            Check::Current => "a current speed from 0 to 3 m/s",
        }
    }
}

/// Static description of one parameter.
#[derive(Clone, Copy, Debug)]
pub struct ParamInfo {
    pub name: &'static str,
    pub default: f64,
    /// SI unit ("1" for non-dimensional).
    pub unit: &'static str,
    pub check: Check,
    pub description: &'static str,
}

/// A vehicle's parameter table: the struct `$coeffs<T>` (one field per parameter, generic over
/// the scalar so that a dual number can carry the derivative with respect to one of them), the
/// table `$info` (name, default, unit, rule, description), defaults, lookup, setting and
/// validation by name, all from one list.
macro_rules! coefficients {
    ($(#[$sattr:meta])* struct $coeffs:ident; table $info:ident;
     $( $(#[$attr:meta])* $name:ident = $default:expr, $unit:literal, $check:ident, $doc:literal; )*) => {
        $(#[$sattr])*
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $coeffs<T> {
            $( $(#[$attr])* #[doc = $doc] pub $name: T, )*
        }

        /// Name, default, unit, rule and description of every parameter, in declaration order.
        pub const $info: &[$crate::model::params::ParamInfo] = &[
            $( $(#[$attr])* $crate::model::params::ParamInfo { name: stringify!($name),
                default: $default, unit: $unit,
                check: $crate::model::params::Check::$check, description: $doc }, )*
        ];

        impl Default for $coeffs<f64> {
            fn default() -> Self {
                $coeffs { $( $(#[$attr])* $name: $default, )* }
            }
        }

        impl $coeffs<f64> {
            /// Set one parameter by name, checking its rule.
            pub fn set(&mut self, name: &str, value: f64)
                -> Result<(), $crate::error::ParamError> {
                let info = $crate::model::params::info_in($info, name)?;
                $crate::model::params::check_value(info, value)?;
                // The slot exists: `info_in` found the name in the same generated table.
                if let Some(slot) = self.slot(name) {
                    *slot = value;
                }
                Ok(())
            }

            /// Check every parameter against its rule (for values written directly into the
            /// struct).
            pub fn validate(&self) -> Result<(), $crate::error::ParamError> {
                for info in $info {
                    $crate::model::params::check_value(info, self.get(info.name).unwrap_or(f64::NAN))?;
                }
                Ok(())
            }
        }

        impl<T: Copy> $coeffs<T> {
            /// The value of the parameter called `name`.
            pub fn get(&self, name: &str) -> Option<T> {
                match name {
                    $( $(#[$attr])* stringify!($name) => Some(self.$name), )*
                    _ => None,
                }
            }
            fn slot(&mut self, name: &str) -> Option<&mut T> {
                match name {
                    $( $(#[$attr])* stringify!($name) => Some(&mut self.$name), )*
                    _ => None,
                }
            }
            /// The same parameters in another scalar type; `f` gets each name and value.
            pub fn map<U>(&self, f: impl Fn(&'static str, T) -> U) -> $coeffs<U> {
                $coeffs { $( $(#[$attr])* $name: f(stringify!($name), self.$name), )* }
            }
        }
    };
}

pub(crate) use coefficients;

coefficients! {
    /// The NPS AUV II's parameters.
    struct Coeffs; table COEFF_INFO;
    // A parameter of the test build only (no equation reads it): the tests find it in the
    // settings `--set` takes and in both FMUs' descriptions, which shows that one line here is
    // all a new parameter needs (docs/architecture.md).
    #[cfg(test)]
    catalogue_probe = 1.5, "m", Positive, "A parameter that exists in the test build only";
    // Section 2: constants.
    L = 5.3, "m", Positive, "Vehicle length";
    rho = 1000.0, "kg/m3", Positive, "Water density (MSS classic; current MSS uses 1025)";
    m = 5454.54, "kg", Positive, "Vehicle mass";
    W = 53400.0, "N", Positive, "Vehicle weight (separate from m)";
    xG = 0.0, "m", Finite, "Centre of gravity, x";
    yG = 0.0, "m", Finite, "Centre of gravity, y";
    zG = 0.061, "m", Finite, "Centre of gravity, z (positive down)";
    xB = 0.0, "m", Finite, "Centre of buoyancy, x";
    yB = 0.0, "m", Finite, "Centre of buoyancy, y";
    zB = 0.0, "m", Finite, "Centre of buoyancy, z";
    Ix = 2038.0, "kg.m2", Positive, "Roll moment of inertia";
    Iy = 13587.0, "kg.m2", Positive, "Pitch moment of inertia";
    Iz = 13587.0, "kg.m2", Positive, "Yaw moment of inertia";
    Ixy = -13.58, "kg.m2", Finite, "Product of inertia xy";
    Iyz = -13.58, "kg.m2", Finite, "Product of inertia yz";
    Ixz = -13.58, "kg.m2", Finite, "Product of inertia xz";
    // Section 4: propulsion.
    Cd0 = 0.00385, "1", Finite, "Drag coefficient of the original propulsion model";
    k_eta = 0.012, "m/rad", Positive, "Propeller advance ratio constant: eta = k_eta n / u (original: u* = k_eta n)";
    k_ct = 0.008, "1", Finite, "Thrust loading constant: C_t = k_ct L^2 |eta| eta / 2";
    D = 0.30, "m", Positive, "Propeller diameter (bilinear model)";
    alpha1 = 0.019, "1", Finite, "Bilinear thrust coefficient of |n| n: Tm = rho D^4 alpha1";
    alpha2 = -0.16, "1", Finite, "Bilinear thrust coefficient of |n| u: Tnu = rho D^3 alpha2";
    eta_p = 0.7, "1", Positive, "Propeller efficiency: surge force = eta_p T (bilinear model)";
    C_D = 1.369e-3, "1", NonNegative, "Propeller shaft torque coefficient";
    R_disc = 0.15, "m", Positive, "Propeller disc radius for the shaft load (assumed D/2)";
    I_o = 0.05, "kg.m2", NonNegative, "Shaft and propeller rotational inertia (assumed)";
    // Section 3: surge (X).
    Xpp = 7.0e-3, "1", Finite, "Surge coefficient Xpp";
    Xqq = -1.5e-2, "1", Finite, "Surge coefficient Xqq";
    Xrr = 4.0e-3, "1", Finite, "Surge coefficient Xrr";
    Xpr = 7.5e-4, "1", Finite, "Surge coefficient Xpr";
    Xudot = -7.6e-3, "1", Finite, "Surge added mass Xudot";
    Xwq = -2.0e-1, "1", Finite, "Surge coefficient Xwq";
    Xvp = -3.0e-3, "1", Finite, "Surge coefficient Xvp";
    Xvr = 2.0e-2, "1", Finite, "Surge coefficient Xvr";
    Xqds = 2.5e-2, "1", Finite, "Surge coefficient Xqds";
    Xqdb2 = -1.3e-3, "1", Finite, "Surge coefficient Xqdb/2";
    Xrdr = -1.0e-3, "1", Finite, "Surge coefficient Xrdr";
    Xvv = 5.3e-2, "1", Finite, "Surge coefficient Xvv";
    Xww = 1.7e-1, "1", Finite, "Surge coefficient Xww";
    Xvdr = 1.7e-3, "1", Finite, "Surge coefficient Xvdr";
    Xwds = 4.6e-2, "1", Finite, "Surge coefficient Xwds";
    Xwdb2 = 0.5e-2, "1", Finite, "Surge coefficient Xwdb/2";
    Xdsds = -1.0e-2, "1", Finite, "Surge coefficient Xdsds";
    Xdrdr = -1.0e-2, "1", Finite, "Surge coefficient Xdrdr";
    Xqdsn = 2.0e-3, "1", Finite, "Surge coefficient Xqdsn";
    Xwdsn = 3.5e-3, "1", Finite, "Surge coefficient Xwdsn";
    Xdsdsn = -1.6e-3, "1", Finite, "Surge coefficient Xdsdsn";
    // Sway (Y).
    Ypdot = 1.2e-4, "1", Finite, "Sway added mass Ypdot";
    Yrdot = 1.2e-3, "1", Finite, "Sway added mass Yrdot";
    Ypq = 4.0e-3, "1", Finite, "Sway coefficient Ypq";
    Yqr = -6.5e-3, "1", Finite, "Sway coefficient Yqr";
    Yvdot = -5.5e-2, "1", Finite, "Sway added mass Yvdot";
    Yp = 3.0e-3, "1", Finite, "Sway coefficient Yp";
    Yr = 3.0e-2, "1", Finite, "Sway coefficient Yr";
    Yvq = 2.4e-2, "1", Finite, "Sway coefficient Yvq";
    Ywp = 2.3e-1, "1", Finite, "Sway coefficient Ywp";
    Ywr = -1.9e-2, "1", Finite, "Sway coefficient Ywr";
    Yv = -1.0e-1, "1", Finite, "Sway coefficient Yv";
    Yvw = 6.8e-2, "1", Finite, "Sway coefficient Yvw";
    Ydr = 2.7e-2, "1", Finite, "Sway coefficient Ydr";
    // Heave (Z).
    Zqdot = -6.8e-3, "1", Finite, "Heave added mass Zqdot";
    Zpp = 1.3e-4, "1", Finite, "Heave coefficient Zpp";
    Zpr = 6.7e-3, "1", Finite, "Heave coefficient Zpr";
    Zrr = -7.4e-3, "1", Finite, "Heave coefficient Zrr";
    Zwdot = -2.4e-1, "1", Finite, "Heave added mass Zwdot";
    Zq = -1.4e-1, "1", Finite, "Heave coefficient Zq";
    Zvp = -4.8e-2, "1", Finite, "Heave coefficient Zvp";
    Zvr = 4.5e-2, "1", Finite, "Heave coefficient Zvr";
    Zw = -3.0e-1, "1", Finite, "Heave coefficient Zw";
    Zvv = -6.8e-2, "1", Finite, "Heave coefficient Zvv";
    Zds = -7.3e-2, "1", Finite, "Heave coefficient Zds";
    Zdb2 = -1.3e-2, "1", Finite, "Heave coefficient Zdb/2";
    Zqn = -2.9e-3, "1", Finite, "Heave coefficient Zqn";
    Zwn = -5.1e-3, "1", Finite, "Heave coefficient Zwn";
    Zdsn = -1.0e-2, "1", Finite, "Heave coefficient Zdsn";
    // Roll (K).
    Kpdot = -1.0e-3, "1", Finite, "Roll added inertia Kpdot";
    Krdot = -3.4e-5, "1", Finite, "Roll added inertia Krdot";
    Kpq = -6.9e-5, "1", Finite, "Roll coefficient Kpq";
    Kqr = 1.7e-2, "1", Finite, "Roll coefficient Kqr";
    Kvdot = 1.2e-4, "1", Finite, "Roll added inertia Kvdot";
    Kp = -1.1e-2, "1", Finite, "Roll coefficient Kp";
    Kr = -8.4e-4, "1", Finite, "Roll coefficient Kr";
    Kvq = -5.1e-3, "1", Finite, "Roll coefficient Kvq";
    Kwp = -1.3e-4, "1", Finite, "Roll coefficient Kwp";
    Kwr = 1.4e-2, "1", Finite, "Roll coefficient Kwr";
    Kv = 3.1e-3, "1", Finite, "Roll coefficient Kv";
    Kvw = -1.9e-1, "1", Finite, "Roll coefficient Kvw";
    Kdb2 = 0.0, "1", Finite, "Roll coefficient Kdb/2";
    Kpn = -5.7e-4, "1", Finite, "Roll coefficient Kpn";
    Kprop = 0.0, "1", Finite, "Roll propeller torque coefficient Kprop (multiplies u^3, as MSS)";
    // Pitch (M).
    Mqdot = -1.7e-2, "1", Finite, "Pitch added inertia Mqdot";
    Mpp = 5.3e-5, "1", Finite, "Pitch coefficient Mpp";
    Mpr = 5.0e-3, "1", Finite, "Pitch coefficient Mpr";
    Mrr = 2.9e-3, "1", Finite, "Pitch coefficient Mrr";
    Mwdot = -6.8e-3, "1", Finite, "Pitch added inertia Mwdot";
    Muq = -6.8e-2, "1", Finite, "Pitch coefficient Muq";
    Mvp = 1.2e-3, "1", Finite, "Pitch coefficient Mvp";
    Mvr = 1.7e-2, "1", Finite, "Pitch coefficient Mvr";
    Muw = 1.0e-1, "1", Finite, "Pitch coefficient Muw";
    Mvv = -2.6e-2, "1", Finite, "Pitch coefficient Mvv";
    Mds = -4.1e-2, "1", Finite, "Pitch coefficient Mds";
    Mdb2 = 3.5e-3, "1", Finite, "Pitch coefficient Mdb/2";
    Mqn = -1.6e-3, "1", Finite, "Pitch coefficient Mqn";
    Mwn = -2.9e-3, "1", Finite, "Pitch coefficient Mwn";
    Mdsn = -5.2e-3, "1", Finite, "Pitch coefficient Mdsn";
    // Yaw (N).
    Npdot = -3.4e-5, "1", Finite, "Yaw added inertia Npdot";
    Nrdot = -3.4e-3, "1", Finite, "Yaw added inertia Nrdot";
    Npq = -2.1e-2, "1", Finite, "Yaw coefficient Npq";
    Nqr = 2.7e-3, "1", Finite, "Yaw coefficient Nqr";
    Nvdot = 1.2e-3, "1", Finite, "Yaw added inertia Nvdot";
    Np = -8.4e-4, "1", Finite, "Yaw coefficient Np";
    Nr = -1.6e-2, "1", Finite, "Yaw coefficient Nr";
    Nvq = -1.0e-2, "1", Finite, "Yaw coefficient Nvq";
    Nwp = -1.7e-2, "1", Finite, "Yaw coefficient Nwp";
    Nwr = 7.4e-3, "1", Finite, "Yaw coefficient Nwr";
    Nv = -7.4e-3, "1", Finite, "Yaw coefficient Nv";
    Nvw = -2.7e-2, "1", Finite, "Yaw coefficient Nvw";
    Ndr = -1.3e-2, "1", Finite, "Yaw coefficient Ndr";
    Nprop = 0.0, "1", Finite, "Yaw propeller torque coefficient Nprop";
    // The ocean current (docs/model.md, currents): constant, horizontal, irrotational.
    current_speed = 0.0, "m/s", Current, "Ocean current speed (0 to 3 m/s)";
    current_direction = 0.0, "rad", Finite, "Direction the current flows towards, from north, clockwise";
}

/// The static description of parameter `name`.
pub fn coeff_info(name: &str) -> Option<&'static ParamInfo> {
    COEFF_INFO.iter().find(|p| p.name == name)
}

/// The entry of parameter `name` in `table`, or the error listing the table's names.
pub fn info_in<'a>(table: &'a [ParamInfo], name: &str) -> Result<&'a ParamInfo, ParamError> {
    table
        .iter()
        .find(|p| p.name == name)
        .ok_or_else(|| ParamError::Unknown {
            name: name.to_string(),
            valid: table.iter().map(|p| p.name).collect::<Vec<_>>().join(", "),
        })
}

/// `value` for parameter `info`, checked against its rule.
pub fn check_value(info: &ParamInfo, value: f64) -> Result<(), ParamError> {
    if info.check.accepts(value) {
        Ok(())
    } else {
        Err(ParamError::BadValue {
            name: info.name.to_string(),
            value,
            expected: info.check.expected().to_string(),
        })
    }
}
