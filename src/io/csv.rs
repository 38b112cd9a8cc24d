//! Numeric CSV tables: a header row of names (optionally double-quoted), then rows of numbers.
//! Blank lines and lines starting with '#' are skipped. Writes go to a temporary file that is
//! renamed into place, so a failed run leaves nothing half-written.

use crate::error::CsvError;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A numeric table with its source, for error messages.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub path: PathBuf,
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    /// 1-based line number of each row in the file.
    pub lines: Vec<usize>,
    /// 1-based line number of the header.
    pub header_line: usize,
}

impl Table {
    /// A parse error at (line, column) of this table's file.
    pub fn error(&self, line: usize, column: usize, message: impl Into<String>) -> CsvError {
        CsvError::Parse {
            path: self.path.clone(),
            line,
            column,
            message: message.into(),
        }
    }
}

fn unquote(s: &str) -> &str {
    let t = s.trim();
    t.strip_prefix('"')
        .and_then(|x| x.strip_suffix('"'))
        .unwrap_or(t)
}

/// Read a numeric table.
pub fn read_table(path: &Path) -> Result<Table, CsvError> {
    let text = fs::read_to_string(path).map_err(|source| CsvError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_table(path, &text)
}

/// Parse a numeric table from text (`path` is only used in messages).
pub fn parse_table(path: &Path, text: &str) -> Result<Table, CsvError> {
    let perr = |line, column, message: String| CsvError::Parse {
        path: path.to_path_buf(),
        line,
        column,
        message,
    };
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (header_line, header) = lines.next().ok_or_else(|| {
        perr(
            1,
            1,
            "empty file: expected a header row of column names".into(),
        )
    })?;
    let names: Vec<String> = header.split(',').map(|s| unquote(s).to_string()).collect();
    for (j, n) in names.iter().enumerate() {
        if n.is_empty() {
            return Err(perr(
                header_line,
                j + 1,
                "empty column name in the header".into(),
            ));
        }
        if names[..j].contains(n) {
            return Err(perr(header_line, j + 1, format!("duplicate column '{n}'")));
        }
    }
    let mut rows = Vec::new();
    let mut line_nos = Vec::new();
    for (ln, line) in lines {
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != names.len() {
            return Err(perr(
                ln,
                cells.len().min(names.len()) + 1,
                format!(
                    "expected {} cells as in the header, found {}",
                    names.len(),
                    cells.len()
                ),
            ));
        }
        let mut row = Vec::with_capacity(cells.len());
        for (j, c) in cells.iter().enumerate() {
            let c = unquote(c);
            let v: f64 = c.parse().map_err(|_| {
                perr(
                    ln,
                    j + 1,
                    format!("column '{}': '{}' is not a number", names[j], c),
                )
            })?;
            if !v.is_finite() {
                return Err(perr(
                    ln,
                    j + 1,
                    format!("column '{}': {} is not finite", names[j], c),
                ));
            }
            row.push(v);
        }
        rows.push(row);
        line_nos.push(ln);
    }
    Ok(Table {
        path: path.to_path_buf(),
        names,
        rows,
        lines: line_nos,
        header_line,
    })
}

/// A table as the text [`write_table`] writes to its file.
pub fn table_text<'a>(names: &[&str], rows: impl IntoIterator<Item = &'a [f64]>) -> String {
    let mut out = Vec::new();
    let none = std::collections::BTreeMap::new();
    // Writing to memory cannot fail, and the text is ASCII.
    let _ = format_table(&mut out, names, rows, &none);
    String::from_utf8_lossy(&out).into_owned()
}

/// The header, then one line per row: shortest round-trip numbers, an empty cell for NaN,
/// `texts[j][i]` as it is in place of row `i`'s number in column `j`.
fn format_table<'a>(
    w: &mut impl Write,
    names: &[&str],
    rows: impl IntoIterator<Item = &'a [f64]>,
    texts: &std::collections::BTreeMap<usize, Vec<String>>,
) -> std::io::Result<()> {
    writeln!(w, "{}", names.join(","))?;
    let mut digits = zmij::Buffer::new();
    for (i, row) in rows.into_iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            if j > 0 {
                w.write_all(b",")?;
            }
            if let Some(text) = texts.get(&j).and_then(|c| c.get(i)) {
                w.write_all(text.as_bytes())?;
            } else if !v.is_nan() {
                w.write_all(digits.format(*v).as_bytes())?;
            }
        }
        w.write_all(b"\n")?;
    }
    Ok(())
}

/// Write a table atomically: to `<path>.tmp<pid>` first, renamed to `path` when complete. A NaN
/// is written as an empty cell: no value (an actuator never at its limit, a diverged run).
pub fn write_table<'a>(
    path: &Path,
    names: &[&str],
    rows: impl IntoIterator<Item = &'a [f64]>,
) -> Result<(), CsvError> {
    write_table_text(path, names, rows, &std::collections::BTreeMap::new())
}

/// [`write_table`] with some columns text: `texts[j][i]` is written as it is in column `j` of
/// row `i` (in place of that row's number).
pub fn write_table_text<'a>(
    path: &Path,
    names: &[&str],
    rows: impl IntoIterator<Item = &'a [f64]>,
    texts: &std::collections::BTreeMap<usize, Vec<String>>,
) -> Result<(), CsvError> {
    let io = |source| CsvError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut tmp_name = path.as_os_str().to_owned();
    tmp_name.push(format!(".tmp{}", std::process::id()));
    let tmp = PathBuf::from(tmp_name);
    let result = (|| {
        let f = fs::File::create(&tmp)?;
        let mut w = std::io::BufWriter::new(f);
        format_table(&mut w, names, rows, texts)?;
        // Written in full, then renamed over the target: a failed run never leaves a
        // half-written or clobbered file. (No fsync: it cost 2 ms of a 20 ms run, and the
        // rename already keeps a crash from mixing old and new.)
        w.into_inner().map_err(|e| e.into_error())?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map_err(io)
}
