//! The built-in cases (the paper's, of NPS AUV II, and REMUS 100's): the case files under
//! examples/cases, compiled in.

/// Built-in case names.
pub const NAMES: [&str; 15] = [
    "paper-4.1",
    "paper-4.2",
    "paper-4.3",
    "paper-5.1a",
    "paper-5.1b",
    "paper-5.1b-rate",
    "paper-5.1-sweep",
    "paper-5.2a",
    "paper-5.2a-guided",
    "paper-5.2b",
    "paper-5.2b-rate",
    "paper-5.3",
    "remus100-turn",
    "remus100-turn-current",
    "remus100-popup",
];

const TEXTS: [&str; 15] = [
    include_str!("../../examples/cases/paper-4.1.json"),
    include_str!("../../examples/cases/paper-4.2.json"),
    include_str!("../../examples/cases/paper-4.3.json"),
    include_str!("../../examples/cases/paper-5.1a.json"),
    include_str!("../../examples/cases/paper-5.1b.json"),
    include_str!("../../examples/cases/paper-5.1b-rate.json"),
    include_str!("../../examples/cases/paper-5.1-sweep.json"),
    include_str!("../../examples/cases/paper-5.2a.json"),
    include_str!("../../examples/cases/paper-5.2a-guided.json"),
    include_str!("../../examples/cases/paper-5.2b.json"),
    include_str!("../../examples/cases/paper-5.2b-rate.json"),
    include_str!("../../examples/cases/paper-5.3.json"),
    include_str!("../../examples/cases/remus100-turn.json"),
    include_str!("../../examples/cases/remus100-turn-current.json"),
    include_str!("../../examples/cases/remus100-popup.json"),
];

/// The case-file text of a built-in case.
pub fn text(name: &str) -> Option<&'static str> {
    NAMES.iter().position(|n| *n == name).map(|i| TEXTS[i])
}
