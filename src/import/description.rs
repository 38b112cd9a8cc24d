//! A model description as the importer uses it, whichever FMI version wrote it: typed variables
//! (the causality, variability and initial of fmi_schema), units, capabilities, the outputs'
//! dependencies as indices, and the checks both versions share. The readers build it:
//! description2.rs from FMI 2.0 XML, description3.rs from FMI 3.0 XML (parse.rs picks one).

use crate::error::ImportError;
pub use crate::fmi_schema::{Causality, Initial, Variability};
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
    /// The type definition it names (declaredType), if any.
    pub declared_type: Option<String>,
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
    /// The relative tolerance the FMU's authors suggest for an error-controlled solver.
    pub tolerance: Option<f64>,
}

/// A validated model description.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: String,
    /// The tool that wrote the FMU (generationTool; empty when not given).
    pub generation_tool: String,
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
    pub fmi3_types: BTreeMap<u32, String>,
    /// FMI 3.0: the value references a master may read (outputs) or set (inputs) in an
    /// intermediate update (empty when the FMU provides none).
    pub fmi3_intermediate: BTreeSet<u32>,
    /// FMI 3 array elements imported as scalars: their own value reference -> (the array's,
    /// the element's index, the array's length).
    pub fmi3_elements: BTreeMap<u32, (u32, usize, usize)>,
    /// FMI 3 arrays imported, by name: set whole with `--set NAME="v1 v2 ..."`.
    pub fmi3_arrays: BTreeMap<String, Array3>,
    /// FMI 3 structural parameters (read as parameters) by value reference, with the arrays
    /// whose sizes they give: this importer keeps the sizes the description starts with.
    pub fmi3_structural: BTreeMap<u32, Vec<String>>,
}

/// An FMI 3 array imported as its elements.
#[derive(Clone, Debug, PartialEq)]
pub struct Array3 {
    /// Its FMI 3 type (Float64, Float32).
    pub ty: String,
    pub shape: Vec<usize>,
    /// Its elements' names in row-major order (`A[1,1]`, `A[1,2]`, ...).
    pub elements: Vec<String>,
}

/// The unit and display unit of each Real (FMI 3: Float32, Float64) type definition, by name.
pub(super) type RealTypes = BTreeMap<String, (Option<String>, Option<String>)>;

pub(super) fn bad(m: String) -> ImportError {
    ImportError::Description(m)
}

/// The causality, variability and initial of the variable `where_` names, from the words its
/// element gives (absent: local, continuous, none).
pub(super) fn words(
    where_: &str,
    causality: Option<&str>,
    variability: Option<&str>,
    initial: Option<&str>,
) -> Result<(Causality, Variability, Option<Initial>), ImportError> {
    let causality = match causality {
        None => Causality::Local,
        Some(w) => {
            Causality::parse(w).map_err(|_| bad(format!("{where_}: unknown causality '{w}'")))?
        }
    };
    let variability = match variability {
        None => Variability::Continuous,
        Some(w) => Variability::parse(w).map_err(|e| bad(format!("{where_}: {e}")))?,
    };
    let initial = match initial {
        None => None,
        Some(w) => Some(Initial::parse(w).map_err(|e| bad(format!("{where_}: {e}")))?),
    };
    Ok((causality, variability, initial))
}

/// A declared bound (`which` is min or max) of the variable `where_` names.
pub(super) fn bound(
    where_: &str,
    text: Option<&str>,
    which: &str,
) -> Result<Option<f64>, ImportError> {
    match text {
        None => Ok(None),
        Some(text) => text
            .trim()
            .parse::<f64>()
            .map(Some)
            .map_err(|_| bad(format!("{where_}: {which}=\"{text}\" is not a number"))),
    }
}

/// An Enumeration variable's kind: the type it declares, which it must.
pub(super) fn enumeration(where_: &str, declared: Option<&String>) -> Result<Kind, ImportError> {
    declared
        .cloned()
        .map(Kind::Enumeration)
        .ok_or_else(|| bad(format!("{where_}: Enumeration without declaredType")))
}

impl ModelDescription {
    /// The checks both versions share, on the description a reader built; `element` words a
    /// variable as its version does (`ScalarVariable 'x'`, `Float64 'x'`). A Real variable
    /// without a unit takes its declared type's (`real_types`).
    pub(super) fn checked(
        mut self,
        real_types: &RealTypes,
        element: impl Fn(&Variable) -> String,
    ) -> Result<Self, ImportError> {
        let plain = |element: &str, id: &str| {
            if id.is_empty() || id.contains('/') || id.contains('\\') || id.contains("..") {
                Err(bad(format!(
                    "{element} modelIdentifier=\"{id}\" is not a plain file name"
                )))
            } else {
                Ok(())
            }
        };
        if self.cs.is_none() && self.me.is_none() {
            return Err(bad(
                "neither a CoSimulation nor a ModelExchange element: the FMU offers no interface"
                    .into(),
            ));
        }
        if let Some(cs) = &self.cs {
            plain("CoSimulation", &cs.model_identifier)?;
        }
        if let Some(me) = &self.me {
            plain("ModelExchange", &me.model_identifier)?;
        }
        let mut names = BTreeSet::new();
        for v in &mut self.variables {
            let where_ = element(v);
            if let Kind::Enumeration(dt) = &v.kind
                && !self.enums.iter().any(|e| &e.name == dt)
            {
                return Err(bad(format!("{where_}: declaredType '{dt}' is not defined")));
            }
            if !names.insert(v.name.clone()) {
                return Err(bad(format!("{where_}: the name is used twice")));
            }
            if v.causality == Causality::Input && v.start.is_none() {
                return Err(bad(format!("{where_}: an input needs a start value")));
            }
            if v.kind == Kind::Real
                && let Some((unit, display)) =
                    v.declared_type.as_ref().and_then(|d| real_types.get(d))
            {
                if v.unit.is_none() {
                    v.unit.clone_from(unit);
                }
                if v.display_unit.is_none() {
                    v.display_unit.clone_from(display);
                }
            }
            if let Some(u) = &v.unit
                && !self.units.is_empty()
                && !self.units.iter().any(|x| &x.name == u)
            {
                return Err(bad(format!(
                    "{where_}: unit '{u}' is not in UnitDefinitions"
                )));
            }
        }
        let n = self.variables.len();
        for (i, v) in self.variables.iter().enumerate() {
            if let Some(k) = v.derivative
                && (k >= n || k == i || self.variables[k].kind != Kind::Real)
            {
                return Err(bad(format!(
                    "{}: derivative=\"{}\" is not the index of another Real variable 1..{n}",
                    element(v),
                    k.wrapping_add(1),
                )));
            }
        }
        Ok(self)
    }

    /// Whether invsim exported this FMU (its own, whose Model Exchange runs are RK4 on the grid
    /// its Co-Simulation steps on).
    pub fn is_invsim(&self) -> bool {
        self.generation_tool.starts_with("invsim")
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
