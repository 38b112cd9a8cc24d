//! One connection of a co-simulation system, checked before the run and applied during it:
//! both ends of one FMI type (Real, Integer, Boolean, String, or Enumerations matched by item
//! name), Reals converted between the two variables' units through their BaseUnits (SSP allows
//! `deg` into `rad`), and the bounds a passed-on output derivative must not extrapolate past.

use crate::error::ImportError;
use crate::fmi_schema::Causality;
use crate::import::description::{Kind, ModelDescription, Variable};
use crate::import::instance::Instance;

/// A value of any FMI type this importer reads (Enumerations travel as their Integer value).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
    /// FMI 3's Binary.
    Binary(Vec<u8>),
}

/// Read variable `v` of an instance.
pub fn get(inst: &mut Instance, v: &Variable) -> Result<Value, ImportError> {
    let vr = [v.vr];
    Ok(match v.kind {
        Kind::Real => Value::Real(inst.get_real(&vr)?[0]),
        Kind::Integer | Kind::Enumeration(_) => Value::Integer(inst.get_integer(&vr)?[0]),
        Kind::Boolean => Value::Boolean(inst.get_boolean(&vr)?[0]),
        Kind::String => Value::String(inst.get_string(&vr)?.remove(0)),
        Kind::Binary => Value::Binary(inst.get_binary(&vr)?.remove(0)),
    })
}

/// Write `value` to variable `v` of an instance.
pub fn set(inst: &mut Instance, v: &Variable, value: &Value) -> Result<(), ImportError> {
    let vr = [v.vr];
    match value {
        Value::Real(x) => inst.set_real(&vr, &[*x]),
        Value::Integer(k) => inst.set_integer(&vr, &[*k]),
        Value::Boolean(b) => inst.set_boolean(&vr, &[*b]),
        Value::String(s) => inst.set_string(&vr, std::slice::from_ref(s)),
        Value::Binary(b) => inst.set_binary(&vr, std::slice::from_ref(b)),
    }
}

/// How a value changes on its way.
#[derive(Clone, Debug, PartialEq)]
pub enum Convert {
    None,
    /// target = factor source + offset (Reals in different units).
    Linear {
        factor: f64,
        offset: f64,
    },
    /// Enumerations: (source value, item name, target value or None when the target's type has
    /// no item of that name).
    Items(Vec<(i32, String, Option<i32>)>),
}

/// A checked connection between an output and an input.
#[derive(Clone, Debug)]
pub struct Link {
    /// (component, variable index) of the output and of the input.
    pub from: (usize, usize),
    pub to: (usize, usize),
    /// `a.x -> b.y`, for messages.
    pub name: String,
    pub convert: Convert,
    /// Pass the output's first derivative on (Reals whose source provides it and whose target
    /// interpolates inputs, unless the run holds inputs).
    pub derivative: bool,
    /// Pass on a derivative estimated from the last two communication points instead (Reals
    /// whose source provides no derivatives and whose target interpolates inputs, when the run
    /// asks for it).
    pub estimate: bool,
    /// The range the target input may take, in its unit, from the declared min/max of both ends.
    pub lower: Option<f64>,
    pub upper: Option<f64>,
}

/// One end of a connection: component name, its model description, the variable.
pub struct End<'a> {
    pub component: &'a str,
    pub md: &'a ModelDescription,
    pub var: &'a Variable,
}

impl End<'_> {
    fn name(&self) -> String {
        format!("{}.{}", self.component, self.var.name)
    }
}

fn kind_name(k: &Kind) -> String {
    match k {
        Kind::Real => "Real".into(),
        Kind::Integer => "Integer".into(),
        Kind::Boolean => "Boolean".into(),
        Kind::String => "String".into(),
        Kind::Binary => "Binary".into(),
        Kind::Enumeration(t) => format!("Enumeration '{t}'"),
    }
}

/// SI = factor v + offset for a Real of `v`'s unit, if its unit declares a BaseUnit.
fn to_si(md: &ModelDescription, v: &Variable) -> Option<([i32; 8], f64, f64)> {
    md.unit_of(v)
        .and_then(|u| u.base.as_ref())
        .map(|b| (b.exponents, b.factor, b.offset))
}

/// The unit conversion from `a` to `b` (Reals).
fn unit_conversion(a: &End, b: &End, name: &str) -> Result<Convert, ImportError> {
    let (Some(ua), Some(ub)) = (&a.var.unit, &b.var.unit) else {
        // One end declares no unit: nothing to convert by.
        return Ok(Convert::None);
    };
    match (to_si(a.md, a.var), to_si(b.md, b.var)) {
        (Some((ea, fa, oa)), Some((eb, fb, ob))) => {
            if ea != eb {
                return Err(ImportError::Usage(format!(
                    "{name}: unit '{ua}' cannot be converted to '{ub}' (different dimensions in \
                     their BaseUnits)"
                )));
            }
            let factor = fa / fb;
            let offset = (oa - ob) / fb;
            if factor == 1.0 && offset == 0.0 {
                Ok(Convert::None)
            } else {
                Ok(Convert::Linear { factor, offset })
            }
        }
        _ if ua == ub => Ok(Convert::None),
        (sa, _) => {
            let (which, unit) = if sa.is_none() {
                (a.component, ua)
            } else {
                (b.component, ub)
            };
            Err(ImportError::Usage(format!(
                "{name}: units '{ua}' and '{ub}' differ and {which}'s model description gives \
                 '{unit}' no BaseUnit to convert by"
            )))
        }
    }
}

impl Link {
    /// Check a connection from output `a` to input `b` and prepare its conversion.
    pub fn new(
        a: &End,
        b: &End,
        from: (usize, usize),
        to: (usize, usize),
        pass_derivatives: bool,
        estimate_derivatives: bool,
    ) -> Result<Link, ImportError> {
        let name = format!("{} -> {}", a.name(), b.name());
        if a.var.causality != Causality::Output {
            return Err(ImportError::Usage(format!(
                "{name}: {} is not an output (causality '{}')",
                a.name(),
                a.var.causality
            )));
        }
        if b.var.causality != Causality::Input {
            return Err(ImportError::Usage(format!(
                "{name}: {} is not an input (causality '{}')",
                b.name(),
                b.var.causality
            )));
        }
        let convert = match (&a.var.kind, &b.var.kind) {
            (Kind::Real, Kind::Real) => unit_conversion(a, b, &name)?,
            (Kind::Enumeration(ta), Kind::Enumeration(tb)) => {
                let items = |md: &ModelDescription, t: &str| {
                    md.enums
                        .iter()
                        .find(|e| e.name == t)
                        .map(|e| e.items.clone())
                        .unwrap_or_default()
                };
                let target = items(b.md, tb);
                Convert::Items(
                    items(a.md, ta)
                        .into_iter()
                        .map(|(n, v)| {
                            let t = target.iter().find(|(m, _)| *m == n).map(|x| x.1);
                            (v, n, t)
                        })
                        .collect(),
                )
            }
            (ka, kb) if ka == kb => Convert::None,
            (ka, kb) => {
                return Err(ImportError::Usage(format!(
                    "{name}: the output is {}, the input {} (connect variables of one type)",
                    kind_name(ka),
                    kind_name(kb)
                )));
            }
        };
        let order =
            a.md.cs
                .as_ref()
                .map_or(0, |c| c.max_output_derivative_order);
        let real =
            a.var.kind == Kind::Real && b.md.cs.as_ref().is_some_and(|c| c.interpolate_inputs);
        let derivative = pass_derivatives && real && order >= 1;
        let estimate = pass_derivatives && estimate_derivatives && real && order == 0;
        // The source's bounds in the target's unit, intersected with the target's own.
        let map = |x: f64| match convert {
            Convert::Linear { factor, offset } => factor * x + offset,
            _ => x,
        };
        let (mut lower, mut upper) = (a.var.min.map(map), a.var.max.map(map));
        if matches!(convert, Convert::Linear { factor, .. } if factor < 0.0) {
            std::mem::swap(&mut lower, &mut upper);
        }
        let pick = |x: Option<f64>, y: Option<f64>, f: fn(f64, f64) -> f64| match (x, y) {
            (Some(x), Some(y)) => Some(f(x, y)),
            (x, y) => x.or(y),
        };
        Ok(Link {
            from,
            to,
            name,
            convert,
            derivative,
            estimate,
            lower: pick(lower, b.var.min, f64::max),
            upper: pick(upper, b.var.max, f64::min),
        })
    }

    /// The value the input receives for the output's `value`.
    pub fn apply(&self, value: &Value) -> Result<Value, ImportError> {
        Ok(match (&self.convert, value) {
            (Convert::Linear { factor, offset }, Value::Real(x)) => {
                Value::Real(factor * x + offset)
            }
            (Convert::Items(items), Value::Integer(k)) => {
                match items.iter().find(|(v, _, _)| i64::from(*v) == *k) {
                    Some((_, _, Some(t))) => Value::Integer(i64::from(*t)),
                    Some((_, item, None)) => {
                        return Err(ImportError::Usage(format!(
                            "{}: item '{item}' ({k}) has no item of the same name in the input's \
                             type",
                            self.name
                        )));
                    }
                    None => {
                        return Err(ImportError::Usage(format!(
                            "{}: the output's value {k} is not an item of its Enumeration type",
                            self.name
                        )));
                    }
                }
            }
            (_, v) => v.clone(),
        })
    }

    /// The derivative the input receives for the output's derivative `d` when the input takes
    /// `value` now: in the input's unit, and cut so that holding it over the step `h` does not
    /// carry the input past its bounds (an actuator arriving at its limit within the step
    /// stops there instead of overshooting it).
    pub fn derivative_for(&self, value: f64, d: f64, h: f64) -> f64 {
        let mut d = match self.convert {
            Convert::Linear { factor, .. } => factor * d,
            _ => d,
        };
        if let Some(hi) = self.upper
            && d > 0.0
        {
            d = d.min(((hi - value) / h).max(0.0));
        }
        if let Some(lo) = self.lower
            && d < 0.0
        {
            d = d.max(((lo - value) / h).min(0.0));
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m" canInterpolateInputs="true" maxOutputDerivativeOrder="1"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="degC"><BaseUnit K="1" offset="273.15"/></Unit>
    <Unit name="degF"><BaseUnit K="1" factor="0.5555555555555556" offset="255.3722222222222"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="bare"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="A"><Enumeration><Item name="off" value="1"/><Item name="on" value="2"/><Item name="boost" value="3"/></Enumeration></SimpleType>
    <SimpleType name="B"><Enumeration><Item name="on" value="10"/><Item name="off" value="20"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="y_deg" valueReference="0" causality="output"><Real unit="deg" max="20"/></ScalarVariable>
    <ScalarVariable name="u_rad" valueReference="1" causality="input"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="y_c" valueReference="2" causality="output"><Real unit="degC"/></ScalarVariable>
    <ScalarVariable name="u_f" valueReference="3" causality="input"><Real unit="degF" start="0"/></ScalarVariable>
    <ScalarVariable name="u_m" valueReference="4" causality="input"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="u_bare" valueReference="5" causality="input"><Real unit="bare" start="0"/></ScalarVariable>
    <ScalarVariable name="y_a" valueReference="6" causality="output"><Enumeration declaredType="A"/></ScalarVariable>
    <ScalarVariable name="u_b" valueReference="7" causality="input"><Enumeration declaredType="B" start="10"/></ScalarVariable>
    <ScalarVariable name="u_int" valueReference="8" causality="input"><Integer start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/><Unknown index="3"/><Unknown index="7"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    fn link(md: &ModelDescription, a: &str, b: &str) -> Result<Link, ImportError> {
        let end = |n: &str| End {
            component: "c",
            md,
            var: md.variable(n).unwrap(),
        };
        Link::new(&end(a), &end(b), (0, 0), (0, 1), true, false)
    }

    #[test]
    fn converts_units_through_their_base_units() {
        let md = ModelDescription::parse(MD).unwrap();
        let l = link(&md, "y_deg", "u_rad").unwrap();
        let Value::Real(x) = l.apply(&Value::Real(90.0)).unwrap() else {
            panic!()
        };
        assert!((x - std::f64::consts::FRAC_PI_2).abs() < 1e-15, "{x}");
        // The bound (20 deg) travels in the input's unit; a derivative is cut at it.
        let hi = 20f64.to_radians();
        assert!((l.upper.unwrap() - hi).abs() < 1e-15);
        // 1 deg/s is 0.01745 rad/s; 0.001 rad below the bound, a 0.1 s step allows 0.01 rad/s.
        let d = l.derivative_for(hi - 0.001, 1.0, 0.1);
        assert!((d - 0.01).abs() < 1e-12, "{d}");
        assert_eq!(l.derivative_for(hi, 1.0, 0.1), 0.0);
        // Below the bound the derivative is converted only.
        let d = l.derivative_for(0.0, 1.0, 0.1);
        assert!((d - 1f64.to_radians()).abs() < 1e-15);
        // With an offset: 100 degC is 212 degF.
        let l = link(&md, "y_c", "u_f").unwrap();
        let Value::Real(f) = l.apply(&Value::Real(100.0)).unwrap() else {
            panic!()
        };
        assert!((f - 212.0).abs() < 1e-9, "{f}");
    }

    #[test]
    fn refuses_what_cannot_be_converted() {
        let md = ModelDescription::parse(MD).unwrap();
        let e = link(&md, "y_deg", "u_m").unwrap_err().to_string();
        assert!(e.contains("'deg' cannot be converted to 'm'"), "{e}");
        let e = link(&md, "y_deg", "u_bare").unwrap_err().to_string();
        assert!(e.contains("no BaseUnit"), "{e}");
        let e = link(&md, "y_deg", "u_int").unwrap_err().to_string();
        assert!(e.contains("the output is Real, the input Integer"), "{e}");
        let e = link(&md, "u_rad", "u_m").unwrap_err().to_string();
        assert!(e.contains("c.u_rad is not an output"), "{e}");
    }

    #[test]
    fn maps_enumerations_by_item_name() {
        let md = ModelDescription::parse(MD).unwrap();
        let l = link(&md, "y_a", "u_b").unwrap();
        assert_eq!(l.apply(&Value::Integer(1)).unwrap(), Value::Integer(20));
        assert_eq!(l.apply(&Value::Integer(2)).unwrap(), Value::Integer(10));
        let e = l.apply(&Value::Integer(3)).unwrap_err().to_string();
        assert!(e.contains("item 'boost' (3)"), "{e}");
        let e = l.apply(&Value::Integer(7)).unwrap_err().to_string();
        assert!(e.contains("7 is not an item"), "{e}");
    }
}
