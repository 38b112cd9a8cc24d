//! Causality, variability and initial of a model variable (FMI 2.0 and 3.0 spell them alike),
//! each with its word in a model description, xs:boolean and the dependencies lists.

/// What a variable is to the outside (FMI 3 adds `structuralParameter`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    StructuralParameter,
    Input,
    Output,
    /// Not an interface variable (a state derivative `der(x)` of a Model Exchange FMU).
    Local,
    /// The independent variable (time).
    Independent,
}

/// When a variable's value may change.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// How a variable's start value is meant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

macro_rules! words {
    ($ty:ident, $what:literal, $($v:ident = $w:literal),+ $(,)?) => {
        impl $ty {
            /// Every value, in the standard's order.
            pub const ALL: &'static [$ty] = &[$($ty::$v),+];
            /// Its word in a model description.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$v => $w),+
                }
            }
            /// The value a model description's word names, or an error listing the words.
            pub fn parse(word: &str) -> Result<Self, String> {
                match word {
                    $($w => Ok($ty::$v),)+
                    other => Err(format!(
                        "unknown {} '{other}': expected {}",
                        $what,
                        [$($w),+].join(", ")
                    )),
                }
            }
        }
        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

words!(
    Causality,
    "causality",
    Parameter = "parameter",
    CalculatedParameter = "calculatedParameter",
    StructuralParameter = "structuralParameter",
    Input = "input",
    Output = "output",
    Local = "local",
    Independent = "independent",
);
words!(
    Variability,
    "variability",
    Constant = "constant",
    Fixed = "fixed",
    Tunable = "tunable",
    Discrete = "discrete",
    Continuous = "continuous",
);
words!(
    Initial,
    "initial",
    Exact = "exact",
    Approx = "approx",
    Calculated = "calculated"
);

/// An xs:boolean attribute: `true`/`1` or `false`/`0` (surrounding blanks allowed); anything
/// else is `None`.
pub fn xs_boolean(text: &str) -> Option<bool> {
    match text.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

/// A bool as an xs:boolean attribute writes it.
pub fn xs_text(b: bool) -> &'static str {
    if b { "true" } else { "false" }
}

/// An optional xs:boolean attribute that defaults to false: true only where it says so.
pub fn xs_flag(attribute: Option<&str>) -> bool {
    attribute.and_then(xs_boolean) == Some(true)
}

/// A `dependencies` attribute: unsigned integers apart by white space (FMI 2.0: 1-based
/// variable indices; FMI 3.0: value references); the error is the first word that is none.
pub fn dependencies(text: &str) -> Result<Vec<u64>, String> {
    text.split_whitespace()
        .map(|d| d.parse::<u64>().map_err(|_| d.to_string()))
        .collect()
}

/// A `dependencies` attribute from its numbers (the inverse of [`dependencies`]).
pub fn dependencies_text<T: std::fmt::Display>(list: &[T]) -> String {
    list.iter().map(T::to_string).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_word_reads_back_as_its_value() {
        for c in Causality::ALL {
            assert_eq!(Causality::parse(c.as_str()), Ok(*c));
        }
        for v in Variability::ALL {
            assert_eq!(Variability::parse(v.as_str()), Ok(*v));
        }
        for i in Initial::ALL {
            assert_eq!(Initial::parse(i.as_str()), Ok(*i));
        }
        let e = Causality::parse("inptu").unwrap_err();
        assert!(e.contains("'inptu'") && e.contains("input, output"), "{e}");
        assert_eq!(xs_boolean(" 1 "), Some(true));
        assert_eq!(xs_boolean("yes"), None);
        assert_eq!(dependencies(" 3 1\t7 "), Ok(vec![3, 1, 7]));
        assert_eq!(dependencies("2 x 3"), Err("x".to_string()));
        assert_eq!(dependencies_text(&[3, 1, 7]), "3 1 7");
    }
}
