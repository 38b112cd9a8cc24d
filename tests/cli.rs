//! The `invsim` command line, run as a user runs it.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("invsim-cli-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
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
