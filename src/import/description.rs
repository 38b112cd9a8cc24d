//! modelDescription.xml of any FMI 2.0 FMU (Co-Simulation, Model Exchange or both), parsed
//! (quick-xml + serde) into the raw form of raw_description.rs, then into typed structures and
//! validated; errors name the offending element. FMI 3.0: description3.rs reads the XML into the
//! same raw form, so both versions pass one set of checks.

use super::raw_description::*;
use crate::error::ImportError;
pub use crate::fmi_schema::{Causality, Initial, Variability};
use serde::Deserialize;
use std::collections::{BTreeMap, BTreeSet};

/// A variable's type.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
    /// FMI 3's Binary: bytes (written as hexadecimal, as a description's start value is).
    Binary,
    /// Enumeration of the named type.
    Enumeration(String),
}

/// One model variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    /// Declared bounds (Real, Integer, Enumeration), in the variable's unit.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    /// For a state derivative (Model Exchange): the index of its state in `variables`.
    pub derivative: Option<usize>,
}

/// A unit, its SI base (when declared) and its display units (name, factor, offset).
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub name: String,
    pub base: Option<BaseUnit>,
    pub display: Vec<(String, f64, f64)>,
}

/// A unit's BaseUnit: exponents of kg, m, s, A, K, mol, cd, rad, and value_SI = factor v + offset.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseUnit {
    pub exponents: [i32; 8],
    pub factor: f64,
    pub offset: f64,
}

/// One output of ModelStructure/Outputs and the inputs it depends on directly (indices into
/// `variables`); `None` when the FMU did not say, which FMI 2.0 reads as "depends on every input".
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub index: usize,
    pub dependencies: Option<Vec<usize>>,
}

/// An Enumeration type.
#[derive(Clone, Debug, PartialEq)]
pub struct Enumeration {
    pub name: String,
    pub items: Vec<(String, i32)>,
}

/// The Co-Simulation capabilities.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Capabilities {
    pub model_identifier: String,
    pub variable_step: bool,
    pub interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub get_set_state: bool,
    pub serialize_state: bool,
    pub directional_derivative: bool,
    /// FMI 3: hasEventMode (the FMU can leave its events to the master's event mode).
    pub event_mode: bool,
    /// FMI 3: mightReturnEarlyFromDoStep.
    pub early_return: bool,
}

/// The Model Exchange capabilities.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct MeCapabilities {
    pub model_identifier: String,
    pub get_set_state: bool,
    pub directional_derivative: bool,
}

/// The default experiment.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
}

/// A validated model description.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: String,
    /// The Co-Simulation interface, where the FMU offers it.
    pub cs: Option<Capabilities>,
    /// The Model Exchange interface, where the FMU offers it.
    pub me: Option<MeCapabilities>,
    /// numberOfEventIndicators.
    pub event_indicators: usize,
    pub units: Vec<Unit>,
    pub enums: Vec<Enumeration>,
    pub default: DefaultExperiment,
    pub variables: Vec<Variable>,
    /// The outputs (0-based indices) with their direct dependencies, and the initial unknowns.
    pub outputs: Vec<Output>,
    pub initial_unknowns: Vec<usize>,
    /// FMI 3.0: each variable's type element by value reference (Float64, Int32, ...; empty
    /// for FMI 2.0), for the typed fmi3Get/Set functions.
    pub fmi3_types: std::collections::BTreeMap<u32, String>,
    /// FMI 3.0: the value references a master may read (outputs) or set (inputs) in an
    /// intermediate update (empty when the FMU provides none).
    pub fmi3_intermediate: BTreeSet<u32>,
    /// FMI 3 array elements imported as scalars: their own value reference -> (the array's,
    /// the element's index, the array's length).
    pub fmi3_elements: std::collections::BTreeMap<u32, (u32, usize, usize)>,
    /// FMI 3 arrays imported, by name: set whole with `--set NAME="v1 v2 ..."`.
    pub fmi3_arrays: std::collections::BTreeMap<String, Array3>,
    /// FMI 3 structural parameters (read as parameters) by value reference, with the arrays
    /// whose sizes they give: this importer keeps the sizes the description starts with.
    pub fmi3_structural: std::collections::BTreeMap<u32, Vec<String>>,
}

pub use super::raw_description::Array3;

fn flag(v: &Option<String>) -> bool {
    crate::fmi_schema::xs_flag(v.as_deref())
}

fn bad(m: String) -> ImportError {
    ImportError::Description(m)
}

impl ModelDescription {
    /// Parse and validate an FMI 2.0 or FMI 3.0 model description.
    pub fn parse(xml: &str) -> Result<Self, ImportError> {
        #[derive(Deserialize)]
        struct Version {
            #[serde(rename = "@fmiVersion")]
            fmi_version: String,
        }
        let version = quick_xml::de::from_str::<Version>(xml)
            .map(|v| v.fmi_version)
            .unwrap_or_default();
        if version.starts_with("3.") {
            let (raw, extra) = super::description3::read(xml)?;
            let mut md = Self::from_raw(raw, Some(&extra.types))?;
            md.fmi_version = version;
            md.fmi3_types = extra.types;
            md.fmi3_intermediate = extra.intermediate;
            md.fmi3_elements = extra.elements;
            md.fmi3_arrays = extra.arrays;
            md.fmi3_structural = extra.structural;
            return Ok(md);
        }
        let raw: RawMd = quick_xml::de::from_str(xml)
            .map_err(|e| bad(format!("not a valid FMI 2.0 model description: {e}")))?;
        Self::from_raw(raw, None)
    }

    /// The checked description from the raw form; `fmi3_types` (an FMI 3 description's types
    /// by value reference) words the messages as FMI 3 does (`Float64 'x'`, not
    /// `ScalarVariable 'x'`).
    fn from_raw(
        raw: RawMd,
        fmi3_types: Option<&std::collections::BTreeMap<u32, String>>,
    ) -> Result<Self, ImportError> {
        let element = |vr: u32| match fmi3_types {
            Some(t) => t.get(&vr).cloned().unwrap_or_else(|| "variable".into()),
            None => "ScalarVariable".to_string(),
        };
        if raw.fmi_version != "2.0" {
            return Err(bad(format!(
                "fmiModelDescription fmiVersion=\"{}\": this importer reads FMI 2.0 and 3.0",
                raw.fmi_version
            )));
        }
        if raw.co_simulation.is_none() && raw.model_exchange.is_none() {
            return Err(bad(
                "neither a CoSimulation nor a ModelExchange element: the FMU offers no interface"
                    .into(),
            ));
        }
        let plain = |element: &str, id: &str| {
            if id.is_empty() || id.contains('/') || id.contains('\\') || id.contains("..") {
                Err(bad(format!(
                    "{element} modelIdentifier=\"{id}\" is not a plain file name"
                )))
            } else {
                Ok(())
            }
        };
        if let Some(cs) = &raw.co_simulation {
            plain("CoSimulation", &cs.model_identifier)?;
        }
        if let Some(me) = &raw.model_exchange {
            plain("ModelExchange", &me.model_identifier)?;
        }
        let units: Vec<Unit> = raw
            .units
            .map(|u| u.units)
            .unwrap_or_default()
            .into_iter()
            .map(|u| Unit {
                name: u.name,
                base: u.base.map(|b| BaseUnit {
                    exponents: [b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad],
                    factor: b.factor.unwrap_or(1.0),
                    offset: b.offset.unwrap_or(0.0),
                }),
                display: u
                    .display
                    .into_iter()
                    .map(|d| (d.name, d.factor.unwrap_or(1.0), d.offset.unwrap_or(0.0)))
                    .collect(),
            })
            .collect();
        let types = raw.types.map(|t| t.types).unwrap_or_default();
        // Real types' (unit, display unit) by name: a variable naming one as its declaredType
        // takes them where it declares none itself.
        let real_types: BTreeMap<String, (Option<String>, Option<String>)> = types
            .iter()
            .filter_map(|t| {
                t.real
                    .as_ref()
                    .map(|r| (t.name.clone(), (r.unit.clone(), r.display_unit.clone())))
            })
            .collect();
        let enums: Vec<Enumeration> = types
            .into_iter()
            .filter_map(|t| {
                t.enumeration.map(|e| Enumeration {
                    name: t.name,
                    items: e.items.into_iter().map(|i| (i.name, i.value)).collect(),
                })
            })
            .collect();
        let mut variables = Vec::new();
        let mut names = BTreeSet::new();
        for v in raw.variables.map(|v| v.vars).unwrap_or_default() {
            let where_ = format!("{} '{}'", element(v.vr), v.name);
            let slots = (
                v.real,
                v.integer,
                v.boolean,
                v.string,
                v.enumeration,
                v.binary,
            );
            let (kind, t) = match slots {
                (Some(t), None, None, None, None, None) => (Kind::Real, t),
                (None, Some(t), None, None, None, None) => (Kind::Integer, t),
                (None, None, Some(t), None, None, None) => (Kind::Boolean, t),
                (None, None, None, Some(t), None, None) => (Kind::String, t),
                (None, None, None, None, None, Some(t)) => (Kind::Binary, t),
                (None, None, None, None, Some(t), None) => {
                    let dt = t.declared_type.clone().ok_or_else(|| {
                        bad(format!("{where_}: Enumeration without declaredType"))
                    })?;
                    if !enums.iter().any(|e| e.name == dt) {
                        return Err(bad(format!("{where_}: declaredType '{dt}' is not defined")));
                    }
                    (Kind::Enumeration(dt), t)
                }
                _ => {
                    return Err(bad(format!(
                        "{where_}: needs exactly one of Real, Integer, Boolean, String, Enumeration"
                    )));
                }
            };
            if !names.insert(v.name.clone()) {
                return Err(bad(format!("{where_}: the name is used twice")));
            }
            let causality = match v.causality.as_deref().map(Causality::parse) {
                None => Causality::Local,
                // (FMI 3's structural parameters arrive here as parameters.)
                Some(Ok(Causality::StructuralParameter)) | Some(Err(_)) => {
                    return Err(bad(format!(
                        "{where_}: unknown causality '{}'",
                        v.causality.unwrap_or_default()
                    )));
                }
                Some(Ok(c)) => c,
            };
            let variability = match v.variability.as_deref() {
                None => Variability::Continuous,
                Some(w) => Variability::parse(w).map_err(|e| bad(format!("{where_}: {e}")))?,
            };
            let initial = match v.initial.as_deref() {
                None => None,
                Some(w) => Some(Initial::parse(w).map_err(|e| bad(format!("{where_}: {e}")))?),
            };
            if causality == Causality::Input && t.start.is_none() {
                return Err(bad(format!("{where_}: an input needs a start value")));
            }
            let mut t = t;
            if kind == Kind::Real
                && let Some((unit, display)) =
                    t.declared_type.as_ref().and_then(|d| real_types.get(d))
            {
                if t.unit.is_none() {
                    t.unit = unit.clone();
                }
                if t.display_unit.is_none() {
                    t.display_unit = display.clone();
                }
            }
            if let Some(u) = &t.unit
                && !units.is_empty()
                && !units.iter().any(|x| &x.name == u)
            {
                return Err(bad(format!(
                    "{where_}: unit '{u}' is not in UnitDefinitions"
                )));
            }
            let bound =
                |b: &Option<String>, which: &str| -> Result<Option<f64>, ImportError> {
                    match b {
                        None => Ok(None),
                        Some(text) => text.trim().parse::<f64>().map(Some).map_err(|_| {
                            bad(format!("{where_}: {which}=\"{text}\" is not a number"))
                        }),
                    }
                };
            let (min, max) = (bound(&t.min, "min")?, bound(&t.max, "max")?);
            let derivative = t.derivative.map(|k| k.wrapping_sub(1));
            variables.push(Variable {
                name: v.name,
                vr: v.vr,
                kind,
                causality,
                variability,
                initial,
                start: t.start,
                unit: t.unit,
                display_unit: t.display_unit,
                min,
                max,
                description: v.description,
                derivative,
            });
        }
        for (i, v) in variables.iter().enumerate() {
            if let Some(k) = v.derivative
                && (k >= variables.len() || k == i || variables[k].kind != Kind::Real)
            {
                return Err(bad(format!(
                    "{} '{}': derivative=\"{}\" is not the index of another Real variable 1..{}",
                    element(v.vr),
                    v.name,
                    k.wrapping_add(1),
                    variables.len()
                )));
            }
        }
        let index = |u: &RawUnknown, list: &str| {
            if u.index == 0 || u.index > variables.len() {
                Err(bad(format!(
                    "ModelStructure/{list}: Unknown index {} out of range 1..{}",
                    u.index,
                    variables.len()
                )))
            } else {
                Ok(u.index - 1)
            }
        };
        let (outputs, initial_unknowns) = match raw.structure {
            Some(s) => (
                s.outputs
                    .map(|o| o.unknowns)
                    .unwrap_or_default()
                    .iter()
                    .map(|u| {
                        let i = index(u, "Outputs")?;
                        let dependencies = match &u.dependencies {
                            None => None,
                            Some(text) => Some(
                                text.split_whitespace()
                                    .map(|d| {
                                        d.parse::<usize>()
                                            .ok()
                                            .filter(|&k| k >= 1 && k <= variables.len())
                                            .map(|k| k - 1)
                                            .ok_or_else(|| {
                                                bad(format!(
                                                    "ModelStructure/Outputs: Unknown index {}: dependency '{d}' is not an index 1..{}",
                                                    u.index,
                                                    variables.len()
                                                ))
                                            })
                                    })
                                    .collect::<Result<Vec<_>, _>>()?,
                            ),
                        };
                        Ok(Output { index: i, dependencies })
                    })
                    .collect::<Result<Vec<_>, ImportError>>()?,
                s.initial_unknowns
                    .map(|o| o.unknowns)
                    .unwrap_or_default()
                    .iter()
                    .map(|u| index(u, "InitialUnknowns"))
                    .collect::<Result<Vec<_>, _>>()?,
            ),
            None => (Vec::new(), Vec::new()),
        };
        let d = raw.default_experiment;
        Ok(ModelDescription {
            fmi_version: raw.fmi_version,
            model_name: raw.model_name,
            guid: raw.guid,
            description: raw.description,
            cs: raw.co_simulation.map(|cs| Capabilities {
                model_identifier: cs.model_identifier,
                variable_step: flag(&cs.variable_step),
                interpolate_inputs: flag(&cs.interpolate_inputs),
                max_output_derivative_order: cs.max_output_derivative_order.unwrap_or(0),
                get_set_state: flag(&cs.get_set_state),
                serialize_state: flag(&cs.serialize_state),
                directional_derivative: flag(&cs.directional),
                event_mode: flag(&cs.event_mode),
                early_return: flag(&cs.early_return),
            }),
            me: raw.model_exchange.map(|me| MeCapabilities {
                model_identifier: me.model_identifier,
                get_set_state: flag(&me.get_set_state),
                directional_derivative: flag(&me.directional),
            }),
            event_indicators: raw.event_indicators.unwrap_or(0),
            units,
            enums,
            default: DefaultExperiment {
                start: d.as_ref().and_then(|d| d.start),
                stop: d.as_ref().and_then(|d| d.stop),
                step: d.as_ref().and_then(|d| d.step),
            },
            variables,
            outputs,
            initial_unknowns,
            fmi3_types: std::collections::BTreeMap::new(),
            fmi3_intermediate: BTreeSet::new(),
            fmi3_elements: std::collections::BTreeMap::new(),
            fmi3_arrays: std::collections::BTreeMap::new(),
            fmi3_structural: std::collections::BTreeMap::new(),
        })
    }

    /// The Co-Simulation capabilities, or an error for an FMU that offers Model Exchange only.
    pub fn co_simulation(&self) -> Result<&Capabilities, ImportError> {
        self.cs.as_ref().ok_or_else(|| {
            bad(format!(
                "{} offers Model Exchange only (no CoSimulation element): run it with \
                 --interface model-exchange",
                self.model_name
            ))
        })
    }

    /// The continuous states (Model Exchange): (state index, its derivative's index), in the
    /// order of the derivatives in the variable list, which is the order of the state vector.
    pub fn states(&self) -> Vec<(usize, usize)> {
        self.variables
            .iter()
            .enumerate()
            .filter_map(|(i, v)| v.derivative.map(|s| (s, i)))
            .collect()
    }

    /// A variable by name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The index of a variable by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// The inputs (indices) output `index` depends on directly: its declared dependencies that
    /// are inputs, or every input when it declares none (FMI 2.0's reading of a missing
    /// attribute). Not an output of ModelStructure: every input too (the safe assumption).
    pub fn feedthrough(&self, index: usize) -> Vec<usize> {
        let declared = self
            .outputs
            .iter()
            .find(|o| o.index == index)
            .and_then(|o| o.dependencies.as_ref());
        let is_input = |k: &usize| self.variables[*k].causality == Causality::Input;
        match declared {
            Some(d) => d.iter().copied().filter(is_input).collect(),
            None => (0..self.variables.len()).filter(is_input).collect(),
        }
    }

    /// The unit definition of `v`, if it names one.
    pub fn unit_of(&self, v: &Variable) -> Option<&Unit> {
        v.unit
            .as_ref()
            .and_then(|u| self.units.iter().find(|x| &x.name == u))
    }

    /// A value as text for `v` in SI, accepting a display unit suffix of its unit
    /// (`1340rpm` for a rad/s variable with DisplayUnit rpm).
    pub fn parse_real(&self, v: &Variable, text: &str) -> Result<f64, String> {
        let t = text.trim();
        if let Ok(x) = t.parse::<f64>() {
            return if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("{} = {t}: not finite", v.name))
            };
        }
        let unit = v
            .unit
            .as_ref()
            .and_then(|u| self.units.iter().find(|x| &x.name == u));
        if let Some(u) = unit {
            for (d, factor, offset) in &u.display {
                if let Some(num) = t.strip_suffix(d.as_str())
                    && let Ok(x) = num.trim().parse::<f64>()
                    && x.is_finite()
                {
                    return Ok((x - offset) / factor);
                }
            }
        }
        let units: Vec<String> = unit
            .map(|u| u.display.iter().map(|d| d.0.clone()).collect())
            .unwrap_or_default();
        Err(format!(
            "{} = '{t}': expected a number in {}{}",
            v.name,
            v.unit.as_deref().unwrap_or("its unit"),
            if units.is_empty() {
                String::new()
            } else {
                format!(" or with a display unit {}", units.join(", "))
            }
        ))
    }
}

/// FMI 3 descriptions through [`ModelDescription::parse`] (read by description3.rs).
#[cfg(test)]
mod fmi3_tests {
    use super::ModelDescription;

    /// A Co-Simulation FMI 3 description whose variables are `vars`.
    fn md(vars: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="T" instantiationToken="{{1}}">
  <CoSimulation modelIdentifier="T"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    {vars}
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#
        )
    }

    #[test]
    fn arrays_become_one_scalar_per_element_sized_by_their_structural_parameters() {
        let d = ModelDescription::parse(&md(
            r#"<UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="2"/>
               <Float64 name="A" valueReference="2" causality="parameter" variability="fixed" start="1 2 3 4 5 6">
                 <Dimension valueReference="1"/><Dimension start="3"/>
               </Float64>"#,
        ))
        .unwrap();
        let names: Vec<&str> = d.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "time", "n", "A[1,1]", "A[1,2]", "A[1,3]", "A[2,1]", "A[2,2]", "A[2,3]"
            ]
        );
        let a23 = &d.variables[7];
        assert_eq!(d.fmi3_elements[&a23.vr], (2, 5, 6));
        assert_eq!(
            a23.start.as_ref().map(|s| s.to_string()).as_deref(),
            Some("6")
        );
    }

    #[test]
    fn messages_name_a_variable_in_fmi3_words() {
        let e = ModelDescription::parse(&md(
            r#"<Float32 name="x" valueReference="3" causality="sideways"/>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("Float32 'x': unknown causality 'sideways'"),
            "{e}"
        );
        assert!(!e.contains("ScalarVariable"), "{e}");
    }

    #[test]
    fn a_variable_of_an_unknown_type_is_refused_by_its_name() {
        let e = ModelDescription::parse(&md(
            r#"<Float16 name="half" valueReference="3" causality="output"/>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("variable 'half' is a <Float16>") && e.contains("Float64"),
            "{e}"
        );
    }

    #[test]
    fn a_dimension_that_names_nothing_or_the_wrong_count_of_starts_is_refused_by_name() {
        let e = ModelDescription::parse(&md(
            r#"<Float64 name="y" valueReference="5" causality="output"><Dimension valueReference="99"/></Float64>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("Float64 'y'") && e.contains("valueReference 99"),
            "{e}"
        );
        let e = ModelDescription::parse(&md(
            r#"<Float64 name="u" valueReference="5" causality="input" start="1 2"><Dimension start="3"/></Float64>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("Float64 'u'") && e.contains("2 start values") && e.contains("3 elements"),
            "{e}"
        );
    }
}
