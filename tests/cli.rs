//! The `invsim` command line, run as a user runs it.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "common/scratch.rs"]
mod scratch;

fn tmpdir(name: &str) -> scratch::Scratch {
    scratch::Scratch::new("cli", name)
}

fn invsim(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_invsim"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn forward(dir: &Path, csv: &str, extra: &[&str]) -> (i32, String, String, PathBuf) {
    let inp = dir.join("in.csv");
    let out = dir.join("out.csv");
    fs::write(&inp, csv).unwrap();
    let mut args = vec![
        "forward",
        "--input",
        inp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let (c, o, e) = invsim(&args);
    (c, o, e, out)
}

#[test]
fn forward_writes_the_documented_columns_and_a_summary() {
    let d = tmpdir("ok");
    let (code, stdout, stderr, out) = forward(
        &d,
        "time,n,delta_r\n0,140.3,0\n5,140.3,0.1\n10,140.3,0.1\n",
        &["--set", "u=4.99"],
    );
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("forward run"), "{stdout}");
    let text = fs::read_to_string(out).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time,u,v,w,p,q,r,x,y,z,phi,theta,psi,delta_r,delta_s,delta_bp,delta_bs,n,B,shaft_torque,shaft_power,thrust"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 101, "0..10 s every 0.1 s");
    assert_eq!(rows[0][1], 4.99, "initial u from --set");
    assert_eq!(rows[0][18], 53400.0, "B defaults to W");
    assert_eq!(rows[50][13], 0.1, "rudder from t = 5");
    assert_eq!(rows[49][13], 0.0);
    assert!(rows[100][6] < 0.0, "turning to port");
}

#[test]
fn stop_time_step_and_interval_options() {
    let d = tmpdir("opts");
    let (code, _, stderr, out) = forward(
        &d,
        "time,n\n0,100\n10,100\n",
        &[
            "--stop-time",
            "2",
            "--step",
            "0.005",
            "--interval",
            "0.5",
            "--quiet",
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    let text = fs::read_to_string(out).unwrap();
    let times: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(times, ["0.0", "0.5", "1.0", "1.5", "2.0"]);
}

#[test]
fn malformed_csv_errors_name_file_line_and_column_and_leave_nothing() {
    let d = tmpdir("bad");
    for (csv, line, col, what) in [
        ("t,n\n0,1\n", 1, 1, "no 'time' column"),
        ("time,n\n0,1\n2,1\n1,1\n", 4, 1, "does not increase"),
        ("time,n\n0,1\n1,abc\n", 3, 2, "'abc' is not a number"),
        ("time,n,rudder\n0,1,0\n", 1, 3, "unknown column 'rudder'"),
        ("time,n\n0,1\n1\n", 3, 2, "expected 2 cells"),
        ("time,n\n0,nan\n", 2, 2, "not finite"),
    ] {
        let (code, _, stderr, out) = forward(&d, csv, &[]);
        assert_eq!(code, 2, "{csv}");
        let loc = format!("in.csv:{line}:{col}:");
        assert!(
            stderr.contains(&loc) && stderr.contains(what),
            "{csv:?}: {stderr}"
        );
        assert!(!out.exists(), "no output written for {csv:?}");
    }
    // An existing result is not clobbered by a failed run, and no temporary file is left.
    fs::write(d.join("out.csv"), "old").unwrap();
    let (code, _, _, out) = forward(&d, "time,n\n0,1\n1,x\n", &[]);
    assert_eq!(code, 2);
    assert_eq!(fs::read_to_string(out).unwrap(), "old");
    let leftovers: Vec<_> = fs::read_dir(&d)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .contains(".tmp")
        })
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn set_errors_list_what_is_valid() {
    let d = tmpdir("set");
    let csv = "time,n\n0,100\n1,100\n";
    let (code, _, stderr, _) = forward(&d, csv, &["--set", "speed=3"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("'speed'") && stderr.contains("theta") && stderr.contains("Mds"),
        "{stderr}"
    );
    let (code, _, stderr, _) = forward(&d, csv, &["--set", "mass_matrix=approx"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("exact") && stderr.contains("mss"),
        "{stderr}"
    );
    let (code, _, stderr, _) = forward(&d, csv, &["--set", "m=-1"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("'m'") && stderr.contains("> 0"), "{stderr}");
    let (code, _, stderr, _) = forward(&d, csv, &["--set", "u"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("NAME=VALUE"), "{stderr}");
}

#[test]
fn classic_mss_configuration_runs_and_differs_from_the_default() {
    let d = tmpdir("mss");
    let csv = "time,n,delta_s\n0,104.72,0\n2,104.72,-0.1\n10,104.72,-0.1\n";
    let (c1, _, e1, out) = forward(
        &d,
        csv,
        &[
            "--set",
            "propulsion=original",
            "--set",
            "mass_matrix=mss",
            "--set",
            "u=1.2566",
        ],
    );
    assert_eq!(c1, 0, "{e1}");
    let mss = fs::read_to_string(&out).unwrap();
    let (c2, _, e2, out) = forward(&d, csv, &["--set", "u=1.2566"]);
    assert_eq!(c2, 0, "{e2}");
    let default = fs::read_to_string(&out).unwrap();
    assert_ne!(mss, default);
    // Stern plane down-negative: nose up, the vehicle rises (z decreases).
    let last: Vec<f64> = mss
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    assert!(
        last[11] > 0.0 && last[9] < 0.0,
        "theta {} z {}",
        last[11],
        last[9]
    );
}

#[test]
fn help_and_params_listing() {
    let (code, stdout, _) = invsim(&["forward", "--help"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("--stop-time") && stdout.contains("--set"));
    let (code, stdout, _) = invsim(&["params"]);
    assert_eq!(code, 0);
    assert!(
        stdout.contains("alpha1")
            && stdout.contains("0.019")
            && stdout.contains("delta_s_rate_max")
    );
}

#[test]
fn inverse_writes_histories_summary_and_plot() {
    let d = tmpdir("inverse");
    let (csv, json, png) = (d.join("o.csv"), d.join("s.json"), d.join("p.png"));
    let started = std::time::Instant::now();
    let (code, stdout, stderr) = invsim(&[
        "inverse",
        "paper-5.2a",
        "--out",
        csv.to_str().unwrap(),
        "--summary",
        json.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    let process_s = started.elapsed().as_secs_f64();
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("paper-5.2a") && stdout.contains("replay"),
        "{stdout}"
    );
    let text = fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("time,u,v,w,p,q,r,x,y,z,phi,theta,psi,delta_r,delta_s,delta_bp,delta_bs,n,B,shaft_torque,shaft_power,thrust,"));
    assert!(header.ends_with(
        "loop1_reference,loop1_error,loop2_reference,loop2_error,loop3_reference,loop3_error"
    ));
    assert_eq!(text.lines().count(), 602, "header + 0..60 s every 0.1 s");
    let s: serde_json::Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    let dr = &s["actuators"]["delta_r"];
    assert!(dr["max"].as_f64().unwrap() > 0.0 && dr["seconds_at_limit"].as_f64().unwrap() == 0.0);
    assert!(s["loops"]["loop2"]["max_error"].as_f64().unwrap() > 0.0);
    assert!(s["replay_step"]["loop2"]["max_vs_reference"].is_number());
    assert!(s["replay_interval"]["loop2"]["max_vs_inverse"].is_number());
    // The run's own wall time: positive, and within the whole process's.
    let wall = s["wall_time_s"].as_f64().unwrap();
    assert!(wall > 0.0 && wall < process_s, "{wall} s of {process_s} s");
    let y = s["figures"]["max_abs_y_m"].as_f64().unwrap();
    assert!((28.0..36.0).contains(&y));
    let png_bytes = fs::read(&png).unwrap();
    assert_eq!(&png_bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(
        png_bytes.len() > 20_000,
        "a real picture, not an empty canvas"
    );
}

#[test]
fn inverse_set_overrides_and_errors() {
    let d = tmpdir("inverse-set");
    let json = d.join("s.json");
    let (code, _, stderr) = invsim(&[
        "inverse",
        "paper-5.1a",
        "--set",
        "loop3_peak=20deg",
        "--set",
        "u=2.0",
        "--stop-time",
        "30",
        "--summary",
        json.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let s: serde_json::Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(s["stop_time"].as_f64().unwrap(), 30.0);
    assert_eq!(s["initial_state"]["u"].as_f64().unwrap(), 2.0);
    let max_ds = s["figures"]["max_abs_delta_s_deg"].as_f64().unwrap();
    assert!(
        max_ds < 10.0,
        "smaller pitch needs less stern plane: {max_ds}"
    );
    let (code, _, stderr) = invsim(&["inverse", "paper-9.9"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("paper-5.1a"),
        "lists the built-in cases: {stderr}"
    );
    let (code, _, stderr) = invsim(&["inverse", "paper-4.1", "--set", "loop1_gain=3e5"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("unstable") && stderr.contains("reduce"),
        "{stderr}"
    );
    let (code, _, stderr) = invsim(&["inverse", "paper-4.1", "--set", "loop1_wobble=1"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("wobble") && stderr.contains("peak"),
        "{stderr}"
    );
    // A step that does not divide the interval: the message offers the intervals that fit.
    let (code, _, stderr) = invsim(&["inverse", "paper-5.1a", "--step", "0.03"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("set interval=0.09 or interval=0.12"),
        "{stderr}"
    );
    // Analysed where an actuator is saturated, its loop is said to be open, not silently dropped.
    let (code, stdout, _) = invsim(&["analyse", "paper-5.1b", "--at", "10"]);
    assert_eq!(code, 0);
    assert!(
        stdout.contains("loop 3 (theta -> delta_s): delta_s sits at a limit at t = 10 s"),
        "{stdout}"
    );
    assert!(
        !stdout.contains("loop 3 (theta -> delta_s): gain"),
        "{stdout}"
    );
    let (code, stdout, _) = invsim(&["inverse", "--list"]);
    assert_eq!(code, 0);
    assert_eq!(stdout.lines().count(), invsim::case::builtin::NAMES.len());
    // The descriptions in one column (after the longest name, remus100-turn-current).
    let columns: Vec<usize> = stdout
        .lines()
        .map(|l| {
            let gap = l
                .find("  ")
                .unwrap_or_else(|| panic!("no description in {l}"));
            gap + l[gap..].len() - l[gap..].trim_start().len()
        })
        .collect();
    assert!(stdout.contains("REMUS 100: 45 deg turn"), "{stdout}");
    assert!(columns.iter().all(|&c| c == columns[0]), "{stdout}");
}

#[test]
fn time_settings_are_checked_where_the_user_gave_them() {
    let d = tmpdir("times");
    // In a case file: the file, the line and the field.
    let case = d.join("neg.json");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/cases/paper-5.1a.json"
    ))
    .unwrap()
    .replacen('{', "{\n  \"step\": -0.01,", 1);
    fs::write(&case, &text).unwrap();
    let (code, _, stderr) = invsim(&["inverse", case.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains(&format!(
            "{}:2: step: step = -0.01: expected a finite number of seconds > 0",
            case.display()
        )),
        "{stderr}"
    );
    let text = text.replacen("\"step\": -0.01", "\"stop_time\": -5, \"step\": 0.01", 1);
    fs::write(
        &case,
        text.replace("\"stop_time\": 60", "\"interval\": 0.1"),
    )
    .unwrap();
    let (code, _, stderr) = invsim(&["inverse", case.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains(":2: stop_time: stop_time = -5: expected a time after start_time = 0 s"),
        "{stderr}"
    );
    // On the command line a negative number is a value, not an option: the same check, not
    // clap's tip to write `-- -1`.
    for args in [
        &["inverse", "paper-5.1a", "--step", "-1"][..],
        &["analyse", "paper-5.1a", "--step", "-1"][..],
    ] {
        let (code, _, stderr) = invsim(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(!stderr.contains("tip:"), "{args:?}: {stderr}");
        assert!(stderr.contains("-1"), "{args:?}: {stderr}");
    }
    let (code, _, stderr) = invsim(&["inverse", "paper-5.1a", "--step", "-1"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("step = -1: expected a finite number of seconds > 0"),
        "{stderr}"
    );
}

#[test]
fn help_says_what_the_commands_take_and_make() {
    let (code, cosim, _) = invsim(&["cosim", "--help"]);
    assert_eq!(code, 0);
    assert!(cosim.contains("JSON system file"), "{cosim}");
    let (code, top, _) = invsim(&["--help"]);
    assert_eq!(code, 0);
    assert!(!top.contains("every platform's binary"), "{top}");
    assert!(top.contains("scripts/cross-build"), "{top}");
}

#[test]
fn inverse_runs_a_case_file_and_a_sweep() {
    let d = tmpdir("inverse-file");
    let case = d.join("mine.json");
    fs::write(
        &case,
        r#"{"name": "mine", "stop_time": 20,
            "parameters": {"propulsion": "bilinear", "delta_s_max": "15deg"},
            "loops": [
              {"output": "u", "actuator": "n", "gain": 1e5, "reference": [{"kind": "constant", "value": 3}]},
              {"output": "theta", "actuator": "delta_s", "gain": 100, "integral_gain": 0,
               "reference": [{"kind": "smooth_step", "start": 2, "size": "10deg", "duration": 10}]}
            ]}"#,
    )
    .unwrap();
    let json = d.join("s.json");
    let (code, _, stderr) = invsim(&[
        "inverse",
        case.to_str().unwrap(),
        "--summary",
        json.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let s: serde_json::Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    assert!(
        (s["actuators"]["delta_s"]["limit"].as_f64().unwrap() - 15f64.to_radians()).abs() < 1e-12
    );
    fs::write(&case, r#"{"name": "bad", "stop_time": 20, "loops": [{"output": "speed", "actuator": "n", "gain": 1, "reference": []}]}"#).unwrap();
    let (code, _, stderr) = invsim(&["inverse", case.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(stderr.contains("'speed'"), "{stderr}");
    // A tabulated reference from a CSV file beside the case.
    fs::write(d.join("theta.csv"), "time,theta\n0,0\n5,0.05\n20,0.05\n").unwrap();
    fs::write(
        &case,
        r#"{"name": "tab", "stop_time": 20,
            "loops": [
              {"output": "u", "actuator": "n", "gain": 1e5, "reference": [{"kind": "constant", "value": 3}]},
              {"output": "theta", "actuator": "delta_s", "gain": 100,
               "reference": [{"kind": "table", "file": "theta.csv", "column": "theta"}]}
            ]}"#,
    )
    .unwrap();
    let out = d.join("tab.csv");
    let (code, _, stderr) = invsim(&[
        "inverse",
        case.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let text = fs::read_to_string(&out).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "loop2_reference").unwrap();
    let row25: Vec<f64> = text
        .lines()
        .nth(26)
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    assert!(
        (row25[0] - 2.5).abs() < 1e-9 && (row25[col] - 0.025).abs() < 1e-12,
        "{row25:?}"
    );
    // The sweep case: one row per peak pitch, the same table and CSV as `invsim sweep` of
    // the same values.
    let out = d.join("sweep.csv");
    let (code, stdout, stderr) =
        invsim(&["inverse", "paper-5.1-sweep", "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    let text = fs::read_to_string(&out).unwrap();
    assert_eq!(text.lines().count(), 7);
    assert!(
        text.lines()
            .next()
            .unwrap()
            .starts_with("loop3_peak_deg,diverged,diverged_at_s,diverged_loop,"),
        "{text}"
    );
    let out2 = d.join("sweep2.csv");
    let (code, stdout2, stderr) = invsim(&[
        "sweep",
        "paper-5.1-sweep",
        "--vary",
        "loop3_peak=10deg:60deg:6",
        "--out",
        out2.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    // The same columns (the values agree to round-off: the grid's 20 deg is 10 + 10 deg).
    let other = fs::read_to_string(&out2).unwrap();
    assert_eq!(text.lines().next(), other.lines().next());
    assert_eq!(text.lines().count(), other.lines().count());
    // The table, after the line that times the sweep.
    let table = |s: &str| -> Vec<String> {
        s.lines()
            .skip_while(|l| !l.contains("manoeuvres in"))
            .skip(1)
            .filter(|l| !l.starts_with("wrote "))
            .map(str::to_string)
            .collect()
    };
    assert_eq!(table(&stdout), table(&stdout2), "{stdout}\n{stdout2}");
    assert!(stdout.contains("rise [m]"), "{stdout}");
}

#[test]
fn a_sweep_says_why_a_point_diverged_and_marks_it_on_the_plot() {
    let d = tmpdir("sweep-diverged");
    let (out, plot) = (d.join("env.csv"), d.join("env.png"));
    // At 5 m/s the surge loop's gain of 1e5 is unstable at the 0.01 s step (invsim analyse).
    let (code, stdout, stderr) = invsim(&[
        "sweep",
        "paper-5.1a",
        "--vary",
        "loop3_peak=40deg:60deg:2",
        "--vary",
        "loop1_value=4:5:2",
        "--out",
        out.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let why: Vec<&str> = stdout
        .lines()
        .filter(|l| l.starts_with("diverged at "))
        .collect();
    assert!(!why.is_empty(), "{stdout}");
    for l in &why {
        assert!(
            l.contains(": unstable at t = ") && l.contains("loop 1 (u -> n) with gain 100000: "),
            "{l}"
        );
    }
    // Every 5 m/s point diverges (the surge loop is unstable there).
    for peak in ["40", "60"] {
        assert!(
            why.iter()
                .any(|l| l.starts_with(&format!("diverged at theta peak = {peak} deg, u = 5 m/s:"))),
            "{stdout}"
        );
    }
    let csv = fs::read_to_string(&out).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let (dv, at, lp) = (
        header.iter().position(|h| *h == "diverged").unwrap(),
        header.iter().position(|h| *h == "diverged_at_s").unwrap(),
        header.iter().position(|h| *h == "diverged_loop").unwrap(),
    );
    let mut diverged = 0;
    for line in csv.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        if c[dv] == "1.0" {
            diverged += 1;
            let t: f64 = c[at].parse().unwrap();
            assert!(t > 0.0 && t < 60.0, "{line}");
            assert_eq!(c[lp], "1.0", "{line}");
        } else {
            assert!(c[at].is_empty() && c[lp].is_empty(), "{line}");
        }
    }
    assert_eq!(diverged, why.len());
    assert!(fs::read(&plot).unwrap().starts_with(b"\x89PNG"));
}

#[test]
fn sweep_is_full_factorial_deterministic_and_matches_single_runs() {
    let d = tmpdir("sweep");
    let (a, b) = (d.join("one.csv"), d.join("two.csv"));
    for (out, threads) in [(&a, "1"), (&b, "2")] {
        let (code, stdout, stderr) = invsim(&[
            "sweep",
            "paper-5.1a",
            "--vary",
            "loop3_peak=20deg:60deg:3",
            "--vary",
            "loop1_value=2:3:2",
            "--threads",
            threads,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{stderr}");
        assert!(stdout.contains("6 manoeuvres"), "{stdout}");
    }
    let one = fs::read_to_string(&a).unwrap();
    assert_eq!(
        one,
        fs::read_to_string(&b).unwrap(),
        "threads do not change results"
    );
    let lines: Vec<&str> = one.lines().collect();
    assert_eq!(lines.len(), 7);
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(&header[..2], ["loop3_peak_deg", "loop1_value_m_per_s"]);
    let rise = header.iter().position(|h| *h == "rise_m").unwrap();
    let lim = header
        .iter()
        .position(|h| *h == "delta_s_at_limit_s")
        .unwrap();
    // Row order: the first axis outermost. 40 deg at 2 m/s is the paper-5.1a family.
    let cells = |line: &str| -> Vec<f64> {
        line.split(',')
            .map(|c| {
                if c.is_empty() {
                    f64::NAN
                } else {
                    c.parse().unwrap()
                }
            })
            .collect()
    };
    let row = cells(lines[3]);
    assert!(row[0] == 40.0 && row[1] == 2.0, "{row:?}");
    let single = d.join("single.json");
    let (code, _, stderr) = invsim(&[
        "inverse",
        "paper-5.1a",
        "--set",
        "loop3_peak=40deg",
        "-q",
        "--summary",
        single.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let s: serde_json::Value = serde_json::from_str(&fs::read_to_string(&single).unwrap()).unwrap();
    // The grid value 20 + 40/2 deg differs from 40 deg in the last bit: round-off only.
    let want = s["figures"]["rise_m"].as_f64().unwrap();
    assert!(
        (row[rise] - want).abs() < 1e-9 * want,
        "{} vs {want}",
        row[rise]
    );
    // Each manoeuvre's replay (inputs held over each output interval): the single run's figure.
    let replayed = header
        .iter()
        .position(|h| *h == "loop1_replay_max_error_m_per_s")
        .unwrap();
    let want = s["replay_interval"]["loop1"]["max_vs_reference"]
        .as_f64()
        .unwrap();
    assert!(
        want > 0.0 && (row[replayed] - want).abs() < 1e-6 * want,
        "{} vs {want}",
        row[replayed]
    );
    // 60 deg at 2 m/s saturates the stern plane; 20 deg does not.
    let (r60, r20) = (cells(lines[5]), cells(lines[1]));
    assert!(r60[lim] > 0.0 && r20[lim] == 0.0);
    // First time at the limit: 4.63 s at 60 deg; never at 20 deg: an empty cell (null in JSON).
    let first = header
        .iter()
        .position(|h| *h == "delta_s_first_at_limit_s")
        .unwrap();
    assert!(r60[first] > 4.0 && r60[first] < 5.0, "{r60:?}");
    assert!(lines[1].split(',').nth(first) == Some(""), "{}", lines[1]);
    // The terminal shows the results as a table in display units.
    let (code, stdout, stderr) = invsim(&[
        "sweep",
        "paper-5.1a",
        "--vary",
        "loop3_peak=20deg:60deg:3",
        "--threads",
        "1",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let table: Vec<&str> = stdout.lines().collect();
    assert!(
        table[1].contains("loop3_peak [deg]") && table[1].contains("max |delta_s| [deg]"),
        "{stdout}"
    );
    assert!(
        table[2].trim_start().starts_with("20 ") && table[4].contains("20  "),
        "{stdout}"
    );
    let (code, _, stderr) = invsim(&["sweep", "paper-5.1a", "--vary", "loop3_peek=1:2:2"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("peek"), "{stderr}");
    // A wrong figure is refused before any run, with the figures there are.
    let (code, stdout, stderr) = invsim(&[
        "sweep",
        "paper-5.1a",
        "--vary",
        "loop3_peak=20deg:60deg:300",
        "--plot",
        "x.png",
        "--figure",
        "rice",
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stdout.is_empty(), "{stdout}");
    assert!(
        stderr.contains("--figure rice: not a column of this sweep; expected one of loop3_peak_deg, diverged, diverged_at_s, diverged_loop, n_max_abs_rpm"),
        "{stderr}"
    );
}

#[test]
fn case_file_errors_give_the_line_the_path_and_the_fix() {
    let d = tmpdir("case-errors");
    let write = |name: &str, text: &str| {
        let p = d.join(name);
        fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let body = |loop2: &str, tail: &str| {
        format!(
            "{{\n  \"name\": \"typo\",\n  \"stop_time\": 10,\n  \"loops\": [\n    \
             {{\"output\": \"u\", \"actuator\": \"n\", \"gain\": 100, \"reference\": [{{\"kind\": \"constant\", \"value\": 1.5}}]}},\n    \
             {loop2}\n  ]{tail}\n}}\n"
        )
    };
    let good2 = r#"{"output": "theta", "actuator": "delta_s", "gain": 2, "reference": [{"kind": "bell", "start": 1, "peak": "30deg", "duration": 3}]}"#;
    let cases = [
        (
            body(good2, ",\n  \"duraton\": 3"),
            ":8: duraton: unknown field `duraton`, expected one of",
        ),
        (
            body(
                &good2.replace("\"gain\": 2", "\"gain\": \"30 degrees\""),
                "",
            ),
            ":6: loops[1].gain (loop 2): \"30 degrees\": unknown unit 'degrees' (the display units are deg, rpm, deg/s, rpm/s): write a number in SI units, or a number and one of those",
        ),
        (
            body(&good2.replace("\"gain\": 2", "\"gain\": \"100\""), ""),
            ":6: loops[1].gain (loop 2): \"100\" is a number in quotes: write 100 without them",
        ),
        (
            body(&good2.replace("\"30deg\"", "\"30degs\""), ""),
            ":6: loops[1].reference[0] (loop 2): \"30degs\": unknown unit 'degs'",
        ),
        (
            body(&good2.replace("duration", "sise"), ""),
            ":6: loops[1].reference[0] (loop 2): unknown field `sise`, expected one of `start`, `peak`, `duration`",
        ),
        (
            body(&good2.replace("\"theta\"", "\"tehta\""), ""),
            ":6: loops[1].output (loop 2): bad value 'tehta' for 'output': expected a state: u, v, w",
        ),
        (
            "{\"name\": \"x\",\n \"loops\": [}\n".to_string(),
            ":2: not valid JSON: expected value at line 2 column 12",
        ),
    ];
    for (i, (text, want)) in cases.iter().enumerate() {
        let path = write(&format!("case{i}.json"), text);
        let (code, _, err) = invsim(&["inverse", &path]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains(&format!("error: {path}{want}")),
            "case {i}: {err}"
        );
    }
    let (code, _, err) = invsim(&["inverse", "paper-5.1a", "--set", "loop1_sise=3"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("unknown name 'loop1_sise' (did you mean 'loop1_size'?)"),
        "{err}"
    );
}

#[test]
fn the_original_propulsion_trims_from_its_flat_start() {
    // Its force goes with |eta| eta, flat at n = 0: the trim once sat there and failed for
    // every case. Its straight-run trim is u = 0.012 n; the surge loop's error is K-small.
    let d = tmpdir("original");
    let out = d.join("s.json");
    let (code, _, err) = invsim(&[
        "inverse",
        "paper-5.3",
        "--set",
        "propulsion=original",
        "-q",
        "--summary",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let s: serde_json::Value = serde_json::from_str(&fs::read_to_string(out).unwrap()).unwrap();
    let n0 = s["trim_inputs"]["n"].as_f64().unwrap();
    let u0 = s["initial_state"]["u"].as_f64().unwrap();
    assert!((u0 - 1.0).abs() < 1e-3, "{u0}");
    assert!((n0 - u0 / 0.012).abs() < 1e-9 * n0, "{n0} {u0}");
    // At 2 m/s it needs 1590 rpm, above the 1500 rpm limit: an error that says so. The value is
    // the closed-loop trim with u* = 0.012 n: u0 = K 2 / (K + 1 / 0.012) at K = 1e5, and
    // n = K (2 - u0) = 166.5 rad/s.
    let (code, _, err) = invsim(&["inverse", "paper-5.1a", "--set", "propulsion=original"]);
    assert_eq!(code, 2, "{err}");
    let k = 1e5;
    let n_trim = k * (2.0 - k * 2.0 / (k + 1.0 / 0.012));
    let expected = format!("loop 1 needs actuator value {n_trim:.1}");
    assert!(err.contains(&expected), "{expected} in {err}");
}

#[test]
fn the_stability_warning_looks_along_the_run_not_only_at_the_start() {
    // At a 0.02 s step paper-5.1a is stable at t = 0 and diverges at 8.32 s: the warning comes
    // from the closed loop linearised along the run, before the divergence. (Regression pins:
    // the times are this model's, the first 1 s check point and the step the run stops at.)
    let (code, _, err) = invsim(&["inverse", "paper-5.1a", "--step", "0.02", "-q"]);
    assert_eq!(code, 2, "{err}");
    let warn = err
        .find("warning: at t = 6 s the linearised closed loop is unstable for RK4 at step 0.02 s")
        .unwrap_or_else(|| panic!("{err}"));
    let fail = err
        .find("error: the closed loop became unstable at t = 8.32 s")
        .unwrap();
    assert!(warn < fail, "{err}");
    // The command it suggests runs as printed: the run's step goes with it (at the case's own
    // step the analysis would say "stable").
    assert!(
        err.contains("`invsim analyse paper-5.1a --step 0.02 --at 6`"),
        "{err}"
    );
    // So do the run's settings.
    let (code, _, err) = invsim(&[
        "inverse",
        "paper-5.1a",
        "--set",
        "loop3_peak=70deg",
        "--set",
        "loop1_value=3",
        "-q",
    ]);
    // (The warning comes before the run's own error: it diverges a second later.)
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("the closed loop became unstable"), "{err}");
    let cmd = "invsim analyse paper-5.1a --set loop3_peak=70deg --set loop1_value=3 --at ";
    let at = err.find(cmd).unwrap_or_else(|| panic!("{err}")) + cmd.len();
    let t: String = err[at..].chars().take_while(|c| *c != '`').collect();
    let (code, out, _) = invsim(&[
        "analyse",
        "paper-5.1a",
        "--set",
        "loop3_peak=70deg",
        "--set",
        "loop1_value=3",
        "--at",
        &t,
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("UNSTABLE"), "{out}");
    // At the paper's step: no warning.
    let (code, _, err) = invsim(&["inverse", "paper-5.1a", "-q"]);
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn a_missing_case_file_is_named_as_missing_with_the_working_directory() {
    let (code, _, err) = invsim(&["inverse", "nosuch-case.json"]);
    assert_ne!(code, 0);
    let cwd = std::env::current_dir().unwrap().display().to_string();
    assert!(err.contains("'nosuch-case.json'"), "{err}");
    assert!(err.contains("no such file") && err.contains(&cwd), "{err}");
    // A bare word is taken for a mistyped built-in case: the built-ins come first.
    let (code, _, err) = invsim(&["inverse", "paper-9"]);
    assert_ne!(code, 0);
    assert!(err.contains("expected a built-in case (paper-4.1"), "{err}");
}

#[test]
fn an_edited_copy_of_a_built_in_case_is_the_users_own_an_unedited_one_the_built_in() {
    let dir = tmpdir("own-case");
    let original = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/cases/paper-5.1a.json"),
    )
    .unwrap();
    let mut edited: serde_json::Value = serde_json::from_str(&original).unwrap();
    edited["stop_time"] = serde_json::json!(20);
    let (mine, copy) = (dir.join("my-popup.json"), dir.join("copy.json"));
    std::fs::write(&mine, serde_json::to_string_pretty(&edited).unwrap()).unwrap();
    std::fs::write(&copy, &original).unwrap();
    let run = |case: &Path, tag: &str| {
        let (csv, summary) = (
            dir.join(format!("{tag}.csv")),
            dir.join(format!("{tag}.json")),
        );
        let (code, out, err) = invsim(&[
            "inverse",
            case.to_str().unwrap(),
            "--out",
            csv.to_str().unwrap(),
            "--summary",
            summary.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
        (out, s["case"].as_str().unwrap().to_string())
    };
    let (out, name) = run(&mine, "mine");
    assert_eq!(name, "my-popup");
    assert!(
        out.contains("edited copy of built-in case paper-5.1a"),
        "{out}"
    );
    assert!(!out.contains("the paper reports"), "{out}");
    let (out, name) = run(&copy, "copy");
    assert_eq!(name, "paper-5.1a");
    assert!(out.contains("the paper reports"), "{out}");
}

#[test]
fn the_summary_gives_units_and_times_as_people_write_them() {
    let d = tmpdir("summary-units");
    let path = d.join("s.json");
    let (code, _, stderr) = invsim(&[
        "inverse",
        "paper-5.1b",
        "-q",
        "--summary",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let text = fs::read_to_string(&path).unwrap();
    let s: serde_json::Value = serde_json::from_str(&text).unwrap();
    // Each loop's error and each replay's deviation carry their unit (SI, as the values are).
    for (k, unit) in [("loop1", "m/s"), ("loop2", "rad"), ("loop3", "rad")] {
        assert_eq!(s["loops"][k]["unit"], unit, "{k}");
        assert_eq!(s["replay_step"][k]["unit"], unit, "{k}");
        assert_eq!(s["replay_interval"][k]["unit"], unit, "{k}");
    }
    // Times summed from steps as they are written: 15.43 s at the limit, not 15.429999999999994.
    let ds = &s["actuators"]["delta_s"];
    assert_eq!(ds["seconds_at_limit"].as_f64(), Some(15.43), "{ds}");
    // (The wall time is a measurement, not a sum: it may show any digits.)
    let figures: String = text
        .lines()
        .filter(|l| !l.contains("\"wall_time_s\""))
        .collect();
    assert!(!figures.contains("99999999"), "{text}");
    assert!(!figures.contains("00000000"), "{text}");
}

#[test]
fn the_vehicle_is_a_choice_of_forward_params_and_inverse() {
    let d = tmpdir("vehicle");
    let input = d.join("in.csv");
    std::fs::write(
        &input,
        "time,delta_r,delta_s,n\n0,0,0,125.66\n2,0.1,0,125.66\n5,0.1,0,125.66\n",
    )
    .unwrap();
    let out = d.join("out.csv");
    let (i, o) = (input.to_str().unwrap(), out.to_str().unwrap());
    let (code, _, err) = invsim(&[
        "forward",
        "--vehicle",
        "remus100",
        "--input",
        i,
        "--out",
        o,
        "--set",
        "u=2",
        "--set",
        "n_actual=1200rpm",
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.starts_with(
            "time,u,v,w,p,q,r,x,y,z,phi,theta,psi,delta_r_actual,delta_s_actual,n_actual,\
             delta_r,delta_s,n,shaft_torque,shaft_power,thrust\n"
        ),
        "{}",
        &text[..200]
    );
    // The rudder follows its 0.1 rad command through its lag: nearly there 3 s later.
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!((last[13] - 0.1).abs() < 1e-6 && last[12] > 0.1, "{last:?}");
    // Refused, with exit code 2 and nothing written: an unknown vehicle (the valid ones
    // listed), the other vehicle's setting (named as such), a hull no longer than it is wide, a
    // current beyond 3 m/s.
    for (args, says) in [
        (vec!["--vehicle", "remus"], "nps-auv-ii, remus100"),
        (
            vec!["--vehicle", "remus100", "--set", "Zw=-0.3"],
            "setting of NPS AUV II",
        ),
        (vec!["--set", "diam=0.3"], "setting of REMUS 100"),
        (
            vec!["--vehicle", "remus100", "--set", "L=0.15"],
            "greater than the diameter",
        ),
        (
            vec!["--vehicle", "remus100", "--set", "current_speed=3.5"],
            "0 to 3 m/s",
        ),
        (vec!["--vehicle", "remus100", "--set", "diam=-1"], "diam"),
    ] {
        let missing = d.join("never.csv");
        let mut a = vec!["forward", "--input", i, "--out", missing.to_str().unwrap()];
        a.extend(args.iter());
        let (code, _, err) = invsim(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!missing.exists(), "{args:?} wrote its output");
    }
    let (code, stdout, _) = invsim(&["params", "--vehicle", "remus100"]);
    assert_eq!(code, 0);
    for name in [
        "diam",
        "S_fin",
        "T_delta",
        "KT_0",
        "current_direction",
        "n_actual",
    ] {
        assert!(stdout.contains(name), "{name} missing from params");
    }
    // The inverse of a REMUS case writes the commands and the actuators' own positions.
    let csv = d.join("turn.csv");
    let (code, stdout, err) = invsim(&[
        "inverse",
        "remus100-turn",
        "--out",
        csv.to_str().unwrap(),
        "--stop-time",
        "10",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("delta_r_actual:"), "{stdout}");
    let header = std::fs::read_to_string(&csv).unwrap();
    let header = header.lines().next().unwrap();
    assert!(header.contains("n_actual,delta_r,delta_s,n,"), "{header}");
    // Its sensitivity models: a column per command and state, and their plot.
    let (sens_csv, sens_png) = (d.join("sens.csv"), d.join("sens.png"));
    let (code, _, err) = invsim(&[
        "inverse",
        "remus100-turn-current",
        "--stop-time",
        "10",
        "--sensitivity",
        "current_speed",
        "--out",
        sens_csv.to_str().unwrap(),
        "--sensitivity-plot",
        sens_png.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&sens_csv).unwrap();
    let header = text.lines().next().unwrap();
    for col in ["d_delta_r_d_current_speed", "d_n_actual_d_current_speed"] {
        assert!(header.contains(col), "{col} missing: {header}");
    }
    assert!(std::fs::metadata(&sens_png).unwrap().len() > 1000);
    let (code, _, err) = invsim(&["inverse", "remus100-turn", "--sensitivity", "Zw"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("'Zw'") && err.contains("current_speed"),
        "{err}"
    );
    let (code, _, err) = invsim(&["inverse", "remus100-turn", "--method", "newton"]);
    assert_eq!(code, 2);
    assert!(err.contains("actuator lags"), "{err}");
}

/// `invsim analyse` says which damping it reports: the loop law's (0 without a rate term), and
/// the loop's own mode, with the vehicle's damping, beside it; the two no longer read as a
/// contradiction.
#[test]
fn analyse_says_which_damping_it_reports() {
    let (code, out, err) = invsim(&["analyse", "paper-5.2a", "--at", "10"]);
    assert_eq!(code, 0, "{err}");
    let line = out
        .lines()
        .find(|l| l.contains("loop 2 (psi -> delta_r): natural frequency"))
        .unwrap_or_else(|| panic!("{out}"));
    assert!(line.contains("damping 0.00 from the loop law"), "{line}");
    assert!(
        line.contains("the vehicle's own damping comes on top"),
        "{line}"
    );
    assert!(
        line.contains("its mode -0.4432 +1.9532i above has 0.22"),
        "{line}"
    );
    assert!(
        out.contains("-0.4432 +1.9532i"),
        "the mode is among the eigenvalues: {out}"
    );
}

/// An edited copy is known by its content, whatever its name, and a `--set` of a shaping value
/// says so in the title: neither prints the paper's figures, which describe the original.
#[test]
fn edited_copies_and_shaping_sets_say_what_they_are() {
    let d = tmpdir("edited-copy");
    let original: serde_json::Value =
        serde_json::from_str(invsim::case::builtin::text("paper-5.2a").unwrap()).unwrap();
    let mut turn = original.clone();
    turn["name"] = "turn45".into();
    turn["loops"][1]["reference"][0]["peak"] = "-45deg".into();
    let (edited, renamed) = (d.join("turn45.json"), d.join("same.json"));
    fs::write(&edited, turn.to_string()).unwrap();
    let mut same = original.clone();
    same["name"] = "same".into();
    fs::write(&renamed, same.to_string()).unwrap();
    let first = |args: &[&str]| {
        let (code, out, err) = invsim(args);
        assert_eq!(code, 0, "{err}");
        out
    };
    let out = first(&["inverse", edited.to_str().unwrap(), "--stop-time", "2"]);
    assert!(
        out.starts_with(
            "turn45: edited copy of built-in case paper-5.2a (whose description was: Section 5.2"
        ),
        "{out}"
    );
    assert!(!out.contains("the paper reports"), "{out}");
    // Renamed only: the same manoeuvre, its description and the paper's figures stand.
    let out = first(&["inverse", renamed.to_str().unwrap(), "--stop-time", "2"]);
    assert!(out.starts_with("same: Section 5.2: side-step"), "{out}");
    assert!(out.contains("the paper reports"), "{out}");
    let out = first(&[
        "inverse",
        "paper-5.1a",
        "--set",
        "loop3_peak=45deg",
        "--set",
        "loop3_duration=30",
        "--stop-time",
        "2",
    ]);
    assert!(
        out.lines().next().unwrap().contains(
            "peaking at 30 deg, Tm = 40 s, at 2 m/s [as set: loop3_peak=45deg, loop3_duration=30]"
        ),
        "{out}"
    );
    assert!(!out.contains("the paper reports"), "{out}");
    // A --set that changes nothing shaping (a gain) keeps the title and the paper's figures.
    let out = first(&[
        "inverse",
        "paper-5.1a",
        "--set",
        "loop3_gain=90",
        "--stop-time",
        "2",
    ]);
    assert!(!out.contains("[as set"), "{out}");
    assert!(out.contains("the paper reports"), "{out}");
}

/// `--units display` writes the console's units into the CSV (deg, deg/s, rpm, each such column
/// named with its unit); the default stays SI, as `--help` says.
#[test]
fn the_csv_is_si_unless_display_units_are_asked_for() {
    let d = tmpdir("csv-units");
    let (si, shown) = (d.join("si.csv"), d.join("display.csv"));
    for (p, units) in [(&si, "si"), (&shown, "display")] {
        let (code, _, err) = invsim(&[
            "inverse",
            "paper-5.1a",
            "--stop-time",
            "3",
            "--units",
            units,
            "--out",
            p.to_str().unwrap(),
            "-q",
        ]);
        assert_eq!(code, 0, "{err}");
    }
    let read = |p: &std::path::Path| -> (Vec<String>, Vec<Vec<f64>>) {
        let text = fs::read_to_string(p).unwrap();
        let mut lines = text.lines();
        let names = lines.next().unwrap().split(',').map(String::from).collect();
        let rows = lines
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect();
        (names, rows)
    };
    let ((n1, r1), (n2, r2)) = (read(&si), read(&shown));
    assert_eq!(n1.len(), n2.len());
    let deg = 180.0 / std::f64::consts::PI;
    for (j, (a, b)) in n1.iter().zip(&n2).enumerate() {
        let factor = match (a.as_str(), b.as_str()) {
            ("theta", "theta [deg]") | ("delta_s", "delta_s [deg]") => deg,
            ("loop3_reference", "loop3_reference [deg]") => deg,
            ("q", "q [deg/s]") => deg,
            ("n", "n [rpm]") => 30.0 / std::f64::consts::PI,
            (x, y) if x == y => 1.0,
            (x, y) if y.starts_with(&format!("{x} [")) => continue,
            (x, y) => panic!("column {x} became {y}"),
        };
        for (p, q) in r1.iter().zip(&r2) {
            assert!(
                (p[j] * factor - q[j]).abs() <= 1e-12 * q[j].abs().max(1.0),
                "{a}"
            );
        }
    }
    assert!(n2.contains(&"psi [deg]".to_string()) && n2.contains(&"u".to_string()));
    let (code, _, err) = invsim(&["inverse", "paper-5.1a", "--units", "imperial"]);
    assert_eq!(code, 2);
    assert!(err.contains("imperial") && err.contains("display"), "{err}");
}
