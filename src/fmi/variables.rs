//! The variable table of an FMU (one source of truth: it generates modelDescription.xml, drives
//! fmi2Get/fmi2Set and feeds the documentation) and the value store it indexes.

/// The type of a variable.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    /// An Enumeration of the named TypeDefinition (values are fmi2Integer).
    Enumeration(&'static str),
}

impl VarType {
    /// The type's name in an API: its FMI 2 element (Real, Integer, ...) or FMI 3 element
    /// (Float64, Int32, ...), as messages and descriptions write it.
    pub fn name(&self, api: crate::fmi_schema::api::Api) -> &'static str {
        use crate::fmi_schema::api::Api;
        match (self, api) {
            (VarType::Real, Api::Fmi2) => "Real",
            (VarType::Real, Api::Fmi3) => "Float64",
            (VarType::Integer, Api::Fmi2) => "Integer",
            (VarType::Integer, Api::Fmi3) => "Int32",
            (VarType::Boolean, _) => "Boolean",
            (VarType::String, _) => "String",
            (VarType::Enumeration(_), _) => "Enumeration",
        }
    }
}

pub use crate::fmi_schema::{Causality, Initial, Variability};

/// A value of any variable type.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn real(&self) -> f64 {
        match self {
            Value::Real(v) => *v,
            Value::Integer(v) => *v as f64,
            Value::Boolean(b) => f64::from(u8::from(*b)),
            Value::String(_) => f64::NAN,
        }
    }
    pub fn integer(&self) -> i32 {
        match self {
            Value::Integer(v) => *v,
            Value::Boolean(b) => i32::from(*b),
            Value::Real(v) => *v as i32,
            Value::String(_) => 0,
        }
    }
    pub fn boolean(&self) -> bool {
        matches!(self, Value::Boolean(true))
    }
    pub fn text(&self) -> &str {
        match self {
            Value::String(s) => s,
            _ => "",
        }
    }
}

/// One variable of the table. Its value reference is its index in the table.
#[derive(Clone, Debug, PartialEq)]
pub struct VarDef {
    pub name: String,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Value,
    /// SI unit (declared in UnitDefinitions with its BaseUnit).
    pub unit: Option<String>,
    pub display_unit: Option<&'static str>,
    pub description: String,
    /// Bounds of a Real or Integer value (min/max in the model description; a value outside
    /// them is refused).
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For an output: the indices of the inputs it depends on directly (ModelStructure
    /// dependencies). Every output declares them.
    pub depends: Vec<usize>,
    /// For a state derivative (Model Exchange): the index of its state.
    pub derivative_of: Option<usize>,
}

impl VarDef {
    /// With bounds.
    pub fn range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }
    /// Bounded below by 0.
    pub fn non_negative(self) -> Self {
        let max = self.max;
        self.range(Some(0.0), max)
    }
    /// The time derivative of state `state` (a variable index), for Model Exchange.
    pub fn derivative_of(mut self, state: usize) -> Self {
        self.derivative_of = Some(state);
        self
    }
    /// Depending directly on these inputs (variable indices).
    pub fn depends_on(mut self, inputs: Vec<usize>) -> Self {
        self.depends = inputs;
        self
    }

    /// Whether the start value is written to the model description.
    pub fn has_start(&self) -> bool {
        self.causality != Causality::Independent && self.initial != Some(Initial::Calculated)
    }
}

/// An FMI 3 array of scalar variables of one causality (its value reference follows the
/// scalars').
#[derive(Clone, Debug, PartialEq)]
pub struct ArrayDef {
    pub name: &'static str,
    pub description: &'static str,
    pub elements: Vec<usize>,
}

/// An Enumeration type: its name and its items (name, description), valued 1, 2, ...
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    pub name: &'static str,
    pub items: Vec<(String, String)>,
}

/// A unit, its dimensions in SI base units (kg, m, s, rad) and its display units (name,
/// factor): value_display = factor * value.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDef {
    pub name: String,
    pub dims: crate::units::Dims,
    pub display: Vec<(&'static str, f64)>,
}

impl UnitDef {
    /// Every unit the variables use, each once, in order of first use.
    pub fn used_by(vars: &[VarDef]) -> Vec<UnitDef> {
        let mut out: Vec<UnitDef> = Vec::new();
        for u in vars.iter().filter_map(|v| v.unit.as_deref()) {
            if !out.iter().any(|d| d.name == u) {
                out.push(UnitDef {
                    name: u.to_string(),
                    dims: crate::units::dims(u).unwrap_or_default(),
                    display: crate::units::display_units(u).to_vec(),
                });
            }
        }
        out
    }
}

/// Everything the model description of an FMU says.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: String,
    pub variables: Vec<VarDef>,
    pub enums: Vec<EnumType>,
    pub units: Vec<UnitDef>,
    pub log_categories: Vec<(&'static str, &'static str)>,
    pub default_start_time: f64,
    pub default_stop_time: f64,
    pub default_step: f64,
    /// DefaultExperiment tolerance (the fixed-step RK4's local error is far below it; masters
    /// that integrate read it).
    pub default_tolerance: f64,
    /// Highest order of output derivatives the FMU provides (0: none).
    pub max_output_derivative_order: u32,
    pub can_interpolate_inputs: bool,
    pub provides_directional_derivative: bool,
    /// The variables a master may read (outputs) or set (inputs) in an FMI 3 intermediate update,
    /// at the start of each internal step (empty: the FMU provides no intermediate update).
    pub intermediate: Vec<usize>,
    /// Float64 arrays of the FMI 3 description beside the scalars (FMI 2 has none): name,
    /// description and the scalar variables that are its elements.
    pub arrays: Vec<ArrayDef>,
    /// A failed step can stop where it failed (FMI 3 early return, when the master allows it).
    pub returns_early: bool,
    /// The FMU offers Model Exchange besides Co-Simulation (its continuous states are the
    /// variables the `derivative_of` variables point to, in that order).
    pub model_exchange: bool,
}

impl ModelInfo {
    /// The continuous states (Model Exchange): (state index, its derivative's index), in the
    /// order of the derivative variables.
    pub fn states(&self) -> Vec<(usize, usize)> {
        self.variables
            .iter()
            .enumerate()
            .filter_map(|(i, v)| v.derivative_of.map(|s| (s, i)))
            .collect()
    }
    /// Index of a variable by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }
}

/// The current value of every variable. A start value is a value: nothing records whether the
/// master wrote it. Real values are kept in one contiguous array (a step's rollback copies it
/// whole); the others as [`Value`]s.
#[derive(Clone, Debug, PartialEq)]
pub struct Store {
    reals: Vec<f64>,
    values: Vec<Value>,
}

impl Store {
    /// Every variable at its start value.
    pub fn new(info: &ModelInfo) -> Self {
        let mut s = Store {
            reals: vec![0.0; info.variables.len()],
            values: Vec::with_capacity(info.variables.len()),
        };
        for (i, v) in info.variables.iter().enumerate() {
            s.set(i, v.start.clone());
        }
        s
    }
    /// Number of variables.
    pub fn len(&self) -> usize {
        self.values.len()
    }
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
    /// The value of variable `i`.
    pub fn value(&self, i: usize) -> Value {
        match self.values[i] {
            Value::Real(_) => Value::Real(self.reals[i]),
            ref v => v.clone(),
        }
    }
    /// Set variable `i` (of the value's type).
    pub fn set(&mut self, i: usize, v: Value) {
        let v = match v {
            // The value lives in `reals`; the slot only says the variable is Real.
            Value::Real(x) => {
                self.reals[i] = x;
                Value::Real(0.0)
            }
            v => v,
        };
        if i < self.values.len() {
            self.values[i] = v;
        } else {
            self.values.push(v);
        }
    }
    #[inline]
    pub fn real(&self, i: usize) -> f64 {
        match self.values[i] {
            Value::Real(_) => self.reals[i],
            ref v => v.real(),
        }
    }
    #[inline]
    pub fn set_real(&mut self, i: usize, v: f64) {
        self.reals[i] = v;
    }
    pub fn integer(&self, i: usize) -> i32 {
        self.values[i].integer()
    }
    pub fn boolean(&self, i: usize) -> bool {
        self.values[i].boolean()
    }
    /// Every Real value, by index (other variables' slots hold 0).
    pub fn reals(&self) -> &[f64] {
        &self.reals
    }
    pub fn reals_mut(&mut self) -> &mut [f64] {
        &mut self.reals
    }
}
