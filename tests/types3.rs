//! Every FMI 3 variable type and array shape through the importer, on a C test FMU built here
//! with gcc (tests/c_fmu/types3.c against the FMI 3 headers in tests/c_fmu/fmi3): each input set
//! (by `--set`, as a user gives it), the FMU stepped, and each output read back and checked
//! against what the FMU computes from its input and the number of steps. Also what a user can
//! get wrong: an array given the wrong number of values, a structural parameter changed, bytes
//! that are not hexadecimal, a value out of its type's range, an output set.

use invsim::import::Fmu;
use invsim::master::record::Results;
use invsim::master::simulate::{Options, Outcome, simulate_run, write_results};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "common/scratch.rs"]
mod scratch_dir;

const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/c_fmu");

/// Types3.fmu built in `dir`.
fn build(dir: &Path) -> PathBuf {
    let so = dir.join("Types3.so");
    let out = Command::new("gcc")
        .args(["-shared", "-fPIC", "-O2", "-Wall", "-Wextra", "-Werror"])
        .args(["-fvisibility=hidden", "-I", &format!("{SRC}/fmi3"), "-o"])
        .arg(&so)
        .arg(format!("{SRC}/types3.c"))
        .output()
        .expect("gcc runs (it is on every machine this project builds on)");
    assert!(
        out.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let fmu = dir.join("Types3.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).unwrap();
    z.write_all(&std::fs::read(format!("{SRC}/types3.xml")).unwrap())
        .unwrap();
    // FMI 3's platform name for this host.
    let platform = format!("{}-{}", std::env::consts::ARCH, std::env::consts::OS);
    z.start_file(format!("binaries/{platform}/Types3.so"), o)
        .unwrap();
    z.write_all(&std::fs::read(&so).unwrap()).unwrap();
    z.finish().unwrap();
    fmu
}

/// Four steps of 0.25 s with the given start values.
fn run(fmu: &Path, set: &[(&str, &str)]) -> Result<Results, String> {
    let fmu = Fmu::open(fmu).map_err(|e| e.to_string())?;
    let o = Options {
        stop: Some(1.0),
        step: Some(0.25),
        start_values: set
            .iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect(),
        ..Options::default()
    };
    let (r, outcome) = simulate_run(&fmu, &o).map_err(|e| e.to_string())?;
    match outcome {
        Outcome::Completed => Ok(r),
        Outcome::Ended(n) => Err(n),
        Outcome::Failed(e) => Err(e.to_string()),
    }
}

fn column(r: &Results, name: &str) -> Vec<f64> {
    let j = r
        .names
        .iter()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no column '{name}' in {:?}", r.names));
    r.rows.iter().map(|row| row[j]).collect()
}

fn text(r: &Results, name: &str) -> Vec<String> {
    let j = r.names.iter().position(|n| n == name).unwrap();
    r.texts
        .get(&j)
        .unwrap_or_else(|| panic!("no text recorded for '{name}'"))
        .clone()
}

#[test]
fn every_fmi3_type_is_set_stepped_and_read_back() {
    let dir = scratch_dir::Scratch::new("types3", "every-type");
    let fmu = build(&dir);
    // Values other than the start values, several beyond 32 bits.
    let set = [
        ("f64_in", "-1.5"),
        ("f32_in", "0.125"),
        ("i8_in", "-100"),
        ("u8_in", "250"),
        ("i16_in", "-32000"),
        ("u16_in", "65000"),
        ("i32_in", "-2000000000"),
        ("u32_in", "4294967000"),
        ("i64_in", "-9000000000000"),
        ("u64_in", "9000000000000"),
        ("b_in", "true"),
        ("s_in", "a \"quoted\", text"),
        ("bin_in", "00ff7f"),
        ("e_in", "high"),
    ];
    let r = run(&fmu, &set).unwrap();
    let steps: Vec<f64> = (0..=4).map(f64::from).collect();
    assert_eq!(column(&r, "time"), [0.0, 0.25, 0.5, 0.75, 1.0]);
    assert_eq!(column(&r, "steps"), steps);
    for (name, base) in [
        ("f64_out", -1.5),
        ("f32_out", 0.125),
        ("i8_out", -100.0),
        ("u8_out", 250.0),
        ("i16_out", -32000.0),
        ("u16_out", 65000.0),
        ("i32_out", -2e9),
        ("u32_out", 4294967000.0),
        ("i64_out", -9e12),
        ("u64_out", 9e12),
    ] {
        let want: Vec<f64> = steps.iter().map(|k| base + k).collect();
        assert_eq!(column(&r, name), want, "{name}");
    }
    assert_eq!(column(&r, "b_out"), [1.0, 0.0, 1.0, 0.0, 1.0]);
    assert_eq!(column(&r, "e_out"), [3.0; 5]);
    let s: Vec<String> = (0..=4).map(|k| format!("a \"quoted\", text#{k}")).collect();
    assert_eq!(text(&r, "s_out"), s);
    assert_eq!(
        text(&r, "bin_out"),
        ["00ff7f", "010080", "020181", "030282", "040383"]
    );

    // The CSV holds the texts, quoted, under the names fmusim gives them.
    let csv = dir.join("types3.csv");
    write_results(&csv, &r).unwrap();
    let written = std::fs::read_to_string(&csv).unwrap();
    let header = written.lines().next().unwrap();
    assert!(header.contains("\"s_out\",\"bin_out\""), "{header}");
    let row2 = written.lines().nth(3).unwrap();
    assert!(
        row2.contains(r#""a ""quoted"", text#2","020181""#),
        "{row2}"
    );
}

#[test]
fn setting_every_start_value_to_its_default_changes_nothing() {
    let dir = scratch_dir::Scratch::new("types3", "defaults");
    let fmu = build(&dir);
    let defaults = [
        ("f64_in", "0.5"),
        ("f32_in", "0.25"),
        ("i8_in", "-3"),
        ("u8_in", "200"),
        ("i16_in", "-300"),
        ("u16_in", "60000"),
        ("i32_in", "-70000"),
        ("u32_in", "4000000000"),
        ("i64_in", "-5000000000"),
        ("u64_in", "9000000000"),
        ("b_in", "false"),
        ("s_in", "abc"),
        ("bin_in", "0aff"),
        ("e_in", "mid"),
        ("n", "3"),
        ("u", "1 2 3"),
        ("A", "1 2 3 4 5 6"),
        ("v", "0.5 0.25"),
    ];
    let set = run(&fmu, &defaults).unwrap();
    let unset = run(&fmu, &[]).unwrap();
    assert_eq!(set.names, unset.names);
    assert_eq!(set.texts, unset.texts);
    // Bit for bit (the String and Binary cells are NaN in both).
    let bits = |r: &Results| -> Vec<Vec<u64>> {
        r.rows
            .iter()
            .map(|row| row.iter().map(|x| x.to_bits()).collect())
            .collect()
    };
    assert_eq!(bits(&set), bits(&unset));
    assert_eq!(text(&unset, "s_out")[1], "abc#1");
    assert_eq!(column(&unset, "u64_out")[4], 9000000004.0);
}

#[test]
fn arrays_of_fixed_and_structural_size_are_set_whole_or_by_element() {
    let dir = scratch_dir::Scratch::new("types3", "arrays");
    let fmu = build(&dir);
    // u [n], n a structural parameter (3); A [2,3] a parameter; v [2] Float32.
    let r = run(
        &fmu,
        &[
            ("u", "10, 20, 30"),
            ("A", "1 2 3 4 5 6"),
            ("A[2,3]", "-6"),
            ("v", "1.5 -2.5"),
        ],
    )
    .unwrap();
    for (k, base) in [10.0, 20.0, 30.0].iter().enumerate() {
        let want: Vec<f64> = (0..=4)
            .map(|s| base + f64::from(s) * (k as f64 + 1.0))
            .collect();
        assert_eq!(column(&r, &format!("y[{}]", k + 1)), want, "y[{}]", k + 1);
    }
    let a = [1.0, 2.0, 3.0, 4.0, 5.0, -6.0];
    for (k, x) in a.iter().enumerate() {
        let name = format!("B[{},{}]", k / 3 + 1, k % 3 + 1);
        let want: Vec<f64> = (0..=4).map(|s| x * (f64::from(s) + 1.0)).collect();
        assert_eq!(column(&r, &name), want, "{name}");
    }
    assert_eq!(column(&r, "w[1]"), [1.5, 2.5, 3.5, 4.5, 5.5]);
    assert_eq!(column(&r, "w[2]"), [-2.5, -1.5, -0.5, 0.5, 1.5]);
}

#[test]
fn bad_values_are_refused_naming_the_variable() {
    let dir = scratch_dir::Scratch::new("types3", "bad");
    let fmu = build(&dir);
    for (set, expected) in [
        (
            ("u", "1 2"),
            vec!["Float64 'u' [3]", "2 values, expected 3"],
        ),
        (
            ("A", "1 2 3 4 5 6 7"),
            vec!["Float64 'A' [2, 3]", "7 values, expected 6"],
        ),
        (
            ("n", "4"),
            vec![
                "n = '4'",
                "structural parameter",
                "the size of u, y",
                "n = 3",
            ],
        ),
        (("bin_in", "0g"), vec!["bin_in = '0g'", "hexadecimal"]),
        (("bin_in", "abc"), vec!["bin_in = 'abc'", "two digits each"]),
        (("u8_in", "300"), vec!["u8_in = '300'", "UInt8 (0 to 255)"]),
        (
            ("i8_in", "-129"),
            vec!["i8_in = '-129'", "Int8 (-128 to 127)"],
        ),
        (
            ("i32_in", "2147483648"),
            vec!["i32_in = '2147483648'", "Int32"],
        ),
        (
            ("steps", "1"),
            vec!["steps = '1'", "an output with no start value"],
        ),
        (
            ("u64_in", "-1"),
            vec!["u64_in = '-1'", "UInt64 (0 to 18446744073709551615)"],
        ),
        (
            ("u64_in", "18446744073709551615"),
            vec![
                "u64_in = '18446744073709551615'",
                "beyond the range this importer sets",
            ],
        ),
        (
            ("e_in", "highest"),
            vec!["e_in = 'highest'", "low (1), mid (2), high (3)"],
        ),
        (
            ("e_in", "4"),
            vec!["e_in = '4'", "no item of Mode has the value 4", "high (3)"],
        ),
        (("b_in", "yes"), vec!["b_in = 'yes'", "true or false"]),
        (("f32_in", "fast"), vec!["f32_in", "fast"]),
        (
            ("y", "1 2 3"),
            vec!["y[1] = '1'", "an output with no start value"],
        ),
        (
            ("time", "1"),
            vec!["time = '1'", "the independent variable"],
        ),
        (("nosuch", "1"), vec!["no variable 'nosuch'"]),
    ] {
        let e = run(&fmu, &[set]).expect_err(&format!("{set:?} is refused"));
        for x in expected {
            assert!(e.contains(x), "{set:?}: '{x}' not in: {e}");
        }
    }
}

#[test]
fn a_system_refuses_an_interface_the_fmu_does_not_offer() {
    use invsim::master::cosim::{CosimOptions, cosim};
    use invsim::master::system::System;
    let dir = scratch_dir::Scratch::new("types3", "interface");
    let fmu = build(&dir);
    let path = dir.join("system.json");
    std::fs::write(
        &path,
        format!(
            r#"{{"components": [{{"name": "t", "fmu": "{}", "interface": "model-exchange"}}]}}"#,
            fmu.display().to_string().replace('\\', "/")
        ),
    )
    .unwrap();
    let e = cosim(&System::load(&path).unwrap(), &CosimOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("component 't': its FMU Types3 does not offer Model Exchange"),
        "{e}"
    );
    // As Co-Simulation (its only interface, the default) the system runs it.
    std::fs::write(
        &path,
        format!(
            r#"{{"components": [{{"name": "t", "fmu": "{}", "parameters": {{"u": "1 2 4"}}}}], "stop": 1, "step": 0.5}}"#,
            fmu.display().to_string().replace('\\', "/")
        ),
    )
    .unwrap();
    let o = CosimOptions {
        outputs: Some(vec!["t.y[3]".into(), "t.steps".into()]),
        ..CosimOptions::default()
    };
    let (r, _) = cosim(&System::load(&path).unwrap(), &o).unwrap();
    assert_eq!(r.rows, [[0.0, 4.0, 0.0], [0.5, 7.0, 1.0], [1.0, 10.0, 2.0]]);
}

#[test]
fn event_mode_is_used_where_it_is_asked_for() {
    // With eventModeUsed, Types3 asks for event mode at the end of every step and counts the
    // fmi3UpdateDiscreteStates calls (`updates`): the master's event handling made visible.
    use invsim::master::cosim::{CosimOptions, cosim};
    use invsim::master::system::System;
    let dir = scratch_dir::Scratch::new("types3", "event-mode");
    let fmu = build(&dir);
    // invsim simulate --event-mode: one settlement after initialisation, one per step, each
    // event with a row before and after it.
    let f = Fmu::open(&fmu).unwrap();
    let o = Options {
        stop: Some(1.0),
        step: Some(0.25),
        event_mode: true,
        ..Options::default()
    };
    let (r, outcome) = simulate_run(&f, &o).unwrap();
    assert!(matches!(outcome, Outcome::Completed), "{outcome:?}");
    assert_eq!(
        column(&r, "updates"),
        [1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 5.0]
    );
    assert_eq!(
        column(&r, "time"),
        [0.0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1.0, 1.0]
    );
    // Without event mode the FMU handles its events itself: no update is asked of the master.
    let plain = run(&fmu, &[]).unwrap();
    assert_eq!(column(&plain, "updates"), [0.0; 5]);
    // invsim cosim --event-mode: the events at each communication point, one row per point.
    let path = dir.join("system.json");
    std::fs::write(
        &path,
        format!(
            r#"{{"components": [{{"name": "t", "fmu": "{}"}}], "stop": 1, "step": 0.25}}"#,
            fmu.display().to_string().replace('\\', "/")
        ),
    )
    .unwrap();
    for (event_mode, want) in [(true, [1.0, 2.0, 3.0, 4.0, 5.0]), (false, [0.0; 5])] {
        let o = CosimOptions {
            event_mode,
            outputs: Some(vec!["t.updates".into()]),
            ..CosimOptions::default()
        };
        let (r, _) = cosim(&System::load(&path).unwrap(), &o).unwrap();
        let got: Vec<f64> = r.rows.iter().map(|row| row[1]).collect();
        assert_eq!(got, want, "cosim, event mode {event_mode}");
    }
}
