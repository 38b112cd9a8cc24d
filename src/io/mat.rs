//! Results as a MATLAB MAT file, version 4, in the layout Modelica tools write and DyMat,
//! Dymola, OpenModelica and scipy.io.loadmat read ("Atrajectory 1.1 binTrans"): the matrices
//! `Aclass`, `name`, `description`, `dataInfo`, `data_1` (values held over the run: the first
//! and the last row of each constant column) and `data_2` (the trajectories, time first).
//! Written in full beside the target and renamed over it, like the CSV.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// One result column: its name, description, unit and values (one per row, time first).
pub struct Column<'a> {
    pub name: &'a str,
    pub description: &'a str,
    pub unit: &'a str,
    pub values: Vec<f64>,
}

/// MAT v4 type codes: little-endian (M = 0), double (P = 0) or int32 (P = 2), numeric (T = 0)
/// or text (T = 1).
const DOUBLE: i32 = 0;
const INT32: i32 = 20;
const TEXT: i32 = 51;

/// One MAT v4 matrix of `rows` x `cols`, its `data` column-major: 8 bytes an element (double),
/// 4 (int32) or 1 (text, stored as unsigned bytes).
fn matrix(out: &mut Vec<u8>, name: &str, ty: i32, rows: usize, cols: usize, data: &[f64]) {
    debug_assert_eq!(data.len(), rows * cols);
    for v in [ty, rows as i32, cols as i32, 0, name.len() as i32 + 1] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(name.as_bytes());
    out.push(0);
    for &v in data {
        if ty == INT32 {
            out.extend_from_slice(&(v as i32).to_le_bytes());
        } else if ty == TEXT {
            // Text is stored as one byte per character (P = 5, unsigned 8-bit) in type 51.
            out.push(v as u8);
        } else {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
}

/// Strings as a text matrix, one string per column (binTrans), padded with blanks to the
/// longest.
fn text_matrix(out: &mut Vec<u8>, name: &str, strings: &[&str]) {
    let width = strings.iter().map(|s| s.len()).max().unwrap_or(0).max(1);
    let mut data = Vec::with_capacity(width * strings.len());
    for s in strings {
        let bytes = s.as_bytes();
        for i in 0..width {
            data.push(f64::from(*bytes.get(i).unwrap_or(&b' ')));
        }
    }
    matrix(out, name, TEXT, width, strings.len(), &data);
}

/// The MAT file's bytes for `columns` (the first is time). A column whose values never change
/// goes to `data_1` (its first and last value), the others to `data_2`, as Modelica tools
/// store parameters and trajectories.
pub fn mat_bytes(columns: &[Column]) -> Vec<u8> {
    let mut out = Vec::new();
    // Aclass: four strings, stored one per row (it is the one matrix not transposed).
    let aclass = ["Atrajectory", "1.1", "", "binTrans"];
    let width = aclass.iter().map(|s| s.len()).max().unwrap_or(1);
    let mut data = vec![f64::from(b' '); width * aclass.len()];
    for (r, s) in aclass.iter().enumerate() {
        for (c, b) in s.bytes().enumerate() {
            data[c * aclass.len() + r] = f64::from(b);
        }
    }
    matrix(&mut out, "Aclass", TEXT, aclass.len(), width, &data);
    // Descriptions with their units, as Modelica tools write them ("Level [m]").
    let described: Vec<String> = columns
        .iter()
        .map(|c| match (c.description.is_empty(), c.unit.is_empty()) {
            (_, true) => c.description.to_string(),
            (true, false) => format!("[{}]", c.unit),
            (false, false) => format!("{} [{}]", c.description, c.unit),
        })
        .collect();
    let names: Vec<&str> = columns.iter().map(|c| c.name).collect();
    text_matrix(&mut out, "name", &names);
    let descs: Vec<&str> = described.iter().map(|s| s.as_str()).collect();
    text_matrix(&mut out, "description", &descs);
    let rows = columns.first().map_or(0, |c| c.values.len());
    let constant = |c: &Column| {
        c.values
            .iter()
            .all(|v| v.to_bits() == c.values[0].to_bits())
    };
    // dataInfo (4 x n, stored transposed: one column per variable): which matrix (0: the
    // abscissa, time, which is also row 1 of data_1 and data_2), which row of it (1-based),
    // 0 (linear interpolation), -1 (undefined outside the time range).
    let mut info = Vec::with_capacity(4 * columns.len());
    let (mut n1, mut n2) = (1usize, 1usize);
    let mut data1: Vec<&Column> = Vec::new();
    let mut data2: Vec<&Column> = vec![&columns[0]];
    for (i, c) in columns.iter().enumerate() {
        let (m, k) = if i == 0 {
            (0, 1)
        } else if rows > 0 && constant(c) {
            n1 += 1;
            data1.push(c);
            (1, n1)
        } else {
            n2 += 1;
            data2.push(c);
            (2, n2)
        };
        info.extend([m as f64, k as f64, 0.0, -1.0]);
    }
    matrix(&mut out, "dataInfo", INT32, 4, columns.len(), &info);
    // data_1 (stored transposed: one row per variable, one column per time): time and each
    // constant column at the first and the last time.
    let (t0, t1) = match columns[0].values.as_slice() {
        [] => (0.0, 0.0),
        v => (v[0], v[v.len() - 1]),
    };
    let mut d1 = vec![t0];
    d1.extend(data1.iter().map(|c| c.values[0]));
    d1.push(t1);
    d1.extend(data1.iter().map(|c| c.values[0]));
    matrix(&mut out, "data_1", DOUBLE, 1 + data1.len(), 2, &d1);
    let mut d2 = Vec::with_capacity(rows * data2.len());
    for r in 0..rows {
        for c in &data2 {
            d2.push(c.values[r]);
        }
    }
    matrix(&mut out, "data_2", DOUBLE, data2.len(), rows, &d2);
    out
}

/// Write `columns` (time first) to `path` as a MAT v4 file.
pub fn write_mat(path: &Path, columns: &[Column]) -> std::io::Result<()> {
    let bytes = mat_bytes(columns);
    let mut tmp_name = path.as_os_str().to_owned();
    tmp_name.push(format!(".tmp{}", std::process::id()));
    let tmp = PathBuf::from(tmp_name);
    let r = (|| {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(&bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if r.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    r
}
