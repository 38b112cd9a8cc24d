//! The layers of docs/architecture.md, kept true: every module of the library uses only modules
//! of its own layer's room or of lower layers (read from the `crate::` paths in its code, test
//! modules and comments left out). A new arrow that runs up, or a circle between rooms, fails
//! here with the file and the path.

use std::collections::BTreeMap;
use std::path::Path;

/// Each room of src/ and its layer, from the ground up (docs/architecture.md). A room may use
/// rooms of lower layers only; rooms of one layer do not use each other.
const LAYERS: &[(&str, u32)] = &[
    ("error", 1),
    ("trig", 1),
    ("fmi_schema", 1),
    ("scalar", 2),
    ("units", 2),
    ("model", 3),
    ("simulation", 4),
    ("inverse", 5),
    ("io", 5),
    ("analysis", 6),
    ("report", 6),
    ("case", 7),
    ("fmi", 8),
    ("explorer", 8),
    ("import", 9),
    ("master", 10),
    ("plant", 11),
    ("export", 12),
    ("package", 13),
    ("fmi2", 13),
    ("fmi3", 13),
];

/// The code of a file without comments, string contents and its `#[cfg(test)]` module (which
/// may use anything).
fn code(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod ") {
        Some(i) => &text[..i],
        None => text,
    };
    let mut out = String::new();
    for line in text.lines() {
        let line = line.trim_start();
        if line.starts_with("//") {
            continue;
        }
        let line = line.split(" //").next().unwrap_or("");
        // String literals: their contents are not paths.
        let mut in_str = false;
        for c in line.chars() {
            if c == '"' {
                in_str = !in_str;
            } else if !in_str {
                out.push(c);
            }
        }
        out.push('\n');
    }
    out
}

/// The rooms `text` names as `crate::ROOM` (or `super::super::ROOM` from a room's subfolder is
/// not used in this code base).
fn used_rooms(text: &str) -> Vec<String> {
    let code = code(text);
    let mut out = Vec::new();
    let mut rest = code.as_str();
    while let Some(i) = rest.find("crate::") {
        let after = &rest[i + "crate::".len()..];
        let name: String = after
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() && !out.contains(&name) {
            out.push(name);
        }
        rest = after;
    }
    out
}

fn files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn no_room_uses_a_room_of_its_own_layer_or_above() {
    let layer: BTreeMap<&str, u32> = LAYERS.iter().copied().collect();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut wrong = Vec::new();
    let mut checked = 0;
    for path in &all {
        let rel = path.strip_prefix(&src).unwrap();
        let room = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        let Some(&mine) = layer.get(room.as_str()) else {
            continue; // lib.rs, main.rs and the CLI stand on top of everything
        };
        checked += 1;
        let text = std::fs::read_to_string(path).unwrap();
        for used in used_rooms(&text) {
            if used == room {
                continue;
            }
            match layer.get(used.as_str()) {
                Some(&theirs) if theirs < mine => {}
                Some(&theirs) => wrong.push(format!(
                    "src/{} (layer {mine}) uses crate::{used} (layer {theirs})",
                    rel.display()
                )),
                None => wrong.push(format!(
                    "src/{} uses crate::{used}, a room LAYERS does not place",
                    rel.display()
                )),
            }
        }
    }
    assert!(checked > 100, "only {checked} files read");
    assert!(
        wrong.is_empty(),
        "arrows that run up:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_check_sees_an_arrow_that_runs_up() {
    // The reader itself: a path in code counts, one in a comment, a string or a test does not.
    let text = "use crate::case::Case;\n// crate::cli\nlet s = \"crate::export\";\n\
                #[cfg(test)]\nmod tests { use crate::package; }\n";
    assert_eq!(used_rooms(text), vec!["case".to_string()]);
}
