//! Where a case-file error is: the line of a JSON path (`loops[1].reference[0].sise`) in the
//! file's text, found by walking the JSON text itself (serde_json's Value keeps no positions).

/// One step of a path into a JSON document.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    Key(String),
    Index(usize),
}

/// The path as a reader writes it: `loops[1].reference[0].sise`.
pub fn path_text(path: &[Step]) -> String {
    let mut s = String::new();
    for step in path {
        match step {
            Step::Key(k) if s.is_empty() => s.push_str(k),
            Step::Key(k) => {
                s.push('.');
                s.push_str(k);
            }
            Step::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// The 1-based line where `path` starts in `text` (the key of the last step that is a key, or
/// the array element), or the line of the deepest step found if the path goes further than the
/// text does (an unknown field's key is found; a missing one gives its object's line).
pub fn line_of(text: &str, path: &[Step]) -> Option<usize> {
    let b = text.as_bytes();
    let mut pos = skip_ws(b, 0);
    let mut found = pos;
    for step in path {
        match step {
            Step::Key(k) => match find_key(b, pos, k) {
                Some((key_at, value_at)) => {
                    found = key_at;
                    pos = value_at;
                }
                None => break,
            },
            Step::Index(i) => match find_index(b, pos, *i) {
                Some(at) => {
                    found = at;
                    pos = at;
                }
                None => break,
            },
        }
    }
    (found < b.len()).then(|| 1 + b[..found].iter().filter(|&&c| c == b'\n').count())
}

fn skip_ws(b: &[u8], mut i: usize) -> usize {
    while i < b.len() && b[i].is_ascii_whitespace() {
        i += 1;
    }
    i
}

/// The end of the string starting at `i` (a quote): the index after its closing quote.
fn skip_string(b: &[u8], mut i: usize) -> usize {
    i += 1;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return i + 1,
            _ => i += 1,
        }
    }
    b.len()
}

/// The end of the value starting at `i`.
fn skip_value(b: &[u8], i: usize) -> usize {
    let i = skip_ws(b, i);
    match b.get(i) {
        Some(b'"') => skip_string(b, i),
        Some(b'{') | Some(b'[') => {
            let mut depth = 0usize;
            let mut j = i;
            while j < b.len() {
                match b[j] {
                    b'"' => {
                        j = skip_string(b, j);
                        continue;
                    }
                    b'{' | b'[' => depth += 1,
                    b'}' | b']' => {
                        depth -= 1;
                        if depth == 0 {
                            return j + 1;
                        }
                    }
                    _ => {}
                }
                j += 1;
            }
            b.len()
        }
        _ => {
            let mut j = i;
            while j < b.len() && !matches!(b[j], b',' | b'}' | b']') && !b[j].is_ascii_whitespace()
            {
                j += 1;
            }
            j
        }
    }
}

/// In the object at `i`: where `key` starts and where its value starts.
fn find_key(b: &[u8], i: usize, key: &str) -> Option<(usize, usize)> {
    let mut j = skip_ws(b, i);
    if b.get(j) != Some(&b'{') {
        return None;
    }
    j += 1;
    loop {
        j = skip_ws(b, j);
        if b.get(j) != Some(&b'"') {
            return None;
        }
        let key_at = j;
        let end = skip_string(b, j);
        let name = std::str::from_utf8(&b[j + 1..end.saturating_sub(1)]).ok()?;
        j = skip_ws(b, end);
        if b.get(j) != Some(&b':') {
            return None;
        }
        let value_at = skip_ws(b, j + 1);
        if name == key {
            return Some((key_at, value_at));
        }
        j = skip_ws(b, skip_value(b, value_at));
        match b.get(j) {
            Some(b',') => j += 1,
            _ => return None,
        }
    }
}

/// In the array at `i`: where element `index` starts.
fn find_index(b: &[u8], i: usize, index: usize) -> Option<usize> {
    let mut j = skip_ws(b, i);
    if b.get(j) != Some(&b'[') {
        return None;
    }
    j += 1;
    for k in 0.. {
        j = skip_ws(b, j);
        if matches!(b.get(j), None | Some(b']')) {
            return None;
        }
        if k == index {
            return Some(j);
        }
        j = skip_ws(b, skip_value(b, j));
        match b.get(j) {
            Some(b',') => j += 1,
            _ => return None,
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = r#"{
  "name": "x",
  "loops": [
    {"output": "u", "reference": [{"kind": "constant", "value": "1,]{"}]},
    {
      "output": "theta",
      "reference": [
        {"kind": "bell", "sise": 3}
      ]
    }
  ]
}"#;

    fn p(steps: &[&str]) -> Vec<Step> {
        steps
            .iter()
            .map(|s| match s.parse() {
                Ok(i) => Step::Index(i),
                Err(_) => Step::Key(s.to_string()),
            })
            .collect()
    }

    #[test]
    fn finds_nested_keys_past_strings_with_brackets() {
        assert_eq!(line_of(TEXT, &p(&["name"])), Some(2));
        assert_eq!(line_of(TEXT, &p(&["loops", "1"])), Some(5));
        assert_eq!(line_of(TEXT, &p(&["loops", "1", "output"])), Some(6));
        assert_eq!(
            line_of(TEXT, &p(&["loops", "1", "reference", "0", "sise"])),
            Some(8)
        );
        assert_eq!(
            line_of(TEXT, &p(&["loops", "0", "reference", "0", "value"])),
            Some(4)
        );
    }

    #[test]
    fn a_missing_step_gives_the_deepest_line_found() {
        assert_eq!(line_of(TEXT, &p(&["loops", "1", "gain"])), Some(5));
        assert_eq!(line_of(TEXT, &p(&["loops", "7"])), Some(3));
        assert_eq!(path_text(&p(&["loops", "1", "gain"])), "loops[1].gain");
    }
}
