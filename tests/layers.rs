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

/// The longest a function of src/ may be, in lines from its `fn` to its closing brace: a
/// longer one does several jobs, and gets split into functions that each do one.
const MAX_FUNCTION_LINES: usize = 120;

/// `text` with comments, string literals and character literals blanked (newlines kept), so
/// that the braces left are the code's.
fn blank_literals(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let keep_lines = |s: &[char], out: &mut String| {
        out.extend(s.iter().map(|&ch| if ch == '\n' { '\n' } else { ' ' }));
    };
    while i < c.len() {
        let rest = &c[i..];
        let end = if rest.starts_with(&['/', '/']) {
            rest.iter().position(|&ch| ch == '\n').unwrap_or(rest.len())
        } else if rest.starts_with(&['/', '*']) {
            (2..rest.len())
                .find(|&k| rest[k - 1] == '*' && rest[k] == '/')
                .map_or(rest.len(), |k| k + 1)
        } else if rest[0] == 'r' && rest.get(1).is_some_and(|&ch| ch == '"' || ch == '#') {
            // A raw string: r"..." or r#"..."# (any number of #).
            let hashes = rest[1..].iter().take_while(|&&ch| ch == '#').count();
            if rest.get(1 + hashes) != Some(&'"') {
                1
            } else {
                let close: Vec<char> = std::iter::once('"')
                    .chain(std::iter::repeat_n('#', hashes))
                    .collect();
                (2 + hashes..rest.len())
                    .find(|&k| rest[k..].starts_with(&close))
                    .map_or(rest.len(), |k| k + close.len())
            }
        } else if rest[0] == '"' {
            let mut k = 1;
            while k < rest.len() && rest[k] != '"' {
                k += if rest[k] == '\\' { 2 } else { 1 };
            }
            (k + 1).min(rest.len())
        } else if rest[0] == '\'' && rest.get(1) == Some(&'\\') {
            (2..rest.len())
                .find(|&k| rest[k] == '\'')
                .map_or(rest.len(), |k| k + 1)
        } else if rest[0] == '\'' && rest.get(2) == Some(&'\'') {
            3
        } else {
            out.push(rest[0]);
            i += 1;
            continue;
        };
        keep_lines(&rest[..end], &mut out);
        i += end;
    }
    out
}

/// Every function of `text` with a body: (its name, the line it starts on, its length in
/// lines).
fn function_lengths(text: &str) -> Vec<(String, usize, usize)> {
    let code = blank_literals(text);
    let lines: Vec<&str> = code.lines().collect();
    let mut found = Vec::new();
    for (n, line) in lines.iter().enumerate() {
        let Some(at) = line.match_indices("fn ").map(|(k, _)| k).find(|&k| {
            k == 0
                || !line.as_bytes()[k - 1].is_ascii_alphanumeric() && line.as_bytes()[k - 1] != b'_'
        }) else {
            continue;
        };
        let name: String = line[at + 3..]
            .chars()
            .take_while(|ch| ch.is_alphanumeric() || *ch == '_')
            .collect();
        if name.is_empty() {
            continue; // `fn(` in a type
        }
        // The body opens at the first `{` before any `;` (a declaration has none).
        let mut depth = 0usize;
        let mut opened = false;
        'scan: for (m, l) in lines.iter().enumerate().skip(n) {
            let from = if m == n { at } else { 0 };
            for ch in l[from..].chars() {
                match ch {
                    ';' if !opened => break 'scan,
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' if opened => {
                        depth -= 1;
                        if depth == 0 {
                            found.push((name.clone(), n + 1, m - n + 1));
                            break 'scan;
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    found
}

#[test]
fn no_function_of_the_library_is_longer_than_the_limit() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut long = Vec::new();
    let mut functions = 0;
    for path in &all {
        let text = std::fs::read_to_string(path).unwrap();
        for (name, line, length) in function_lengths(&text) {
            functions += 1;
            if length > MAX_FUNCTION_LINES {
                let rel = path.strip_prefix(&src).unwrap();
                long.push(format!(
                    "src/{}:{line} {name}: {length} lines",
                    rel.display()
                ));
            }
        }
    }
    assert!(functions > 1000, "only {functions} functions read");
    assert!(
        long.is_empty(),
        "functions longer than {MAX_FUNCTION_LINES} lines (split them by job):\n{}",
        long.join("\n")
    );
}

#[test]
fn the_length_check_counts_code_braces_only() {
    let body: String = (0..130).map(|k| format!("    let x{k} = {k};\n")).collect();
    let text = format!(
        "fn long() {{\n{body}}}\nfn short(s: &str) -> char {{\n    let _ = \"}}}}\";\n    \
         let _ = r#\"{{\"#; // }} }}\n    '}}'\n}}\nfn decl();\nimpl A {{ fn f<'a>(x: &'a str) {{ }} }}\n"
    );
    let found = function_lengths(&text);
    let names: Vec<(&str, usize)> = found.iter().map(|(n, _, l)| (n.as_str(), *l)).collect();
    assert_eq!(names, [("long", 132), ("short", 5), ("f", 1)]);
}
