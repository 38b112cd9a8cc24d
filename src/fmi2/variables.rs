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

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Independent,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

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
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: String,
}

impl VarDef {
    /// Whether the start value is written to the model description.
    pub fn has_start(&self) -> bool {
        self.causality != Causality::Independent && self.initial != Some(Initial::Calculated)
    }
}

/// An Enumeration type: its name and its items (name, description), valued 1, 2, ...
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    pub name: &'static str,
    pub items: Vec<(String, String)>,
}

/// A unit and its display units (name, factor, offset): value_display = factor * value + offset.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    pub display: Vec<(&'static str, f64)>,
}

/// Everything the model description of an FMU says.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub variables: Vec<VarDef>,
    pub enums: Vec<EnumType>,
    pub units: Vec<UnitDef>,
    pub log_categories: Vec<(&'static str, &'static str)>,
    pub default_stop_time: f64,
    pub default_step: f64,
    /// Highest order of output derivatives the FMU provides (0: none).
    pub max_output_derivative_order: u32,
    pub can_interpolate_inputs: bool,
    pub provides_directional_derivative: bool,
}

impl ModelInfo {
    /// Index of a variable by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }
}

/// The current value of every variable, and which ones the master set explicitly.
#[derive(Clone, Debug, PartialEq)]
pub struct Store {
    pub values: Vec<Value>,
    pub explicit: Vec<bool>,
}

impl Store {
    /// Every variable at its start value.
    pub fn new(info: &ModelInfo) -> Self {
        Store {
            values: info.variables.iter().map(|v| v.start.clone()).collect(),
            explicit: vec![false; info.variables.len()],
        }
    }
    pub fn real(&self, i: usize) -> f64 {
        self.values[i].real()
    }
    pub fn set_real(&mut self, i: usize, v: f64) {
        self.values[i] = Value::Real(v);
    }
}
