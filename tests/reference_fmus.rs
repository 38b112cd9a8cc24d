//! The importer on FMUs it did not build: the FMI Reference FMUs 0.0.39 (tests/reference_fmus,
//! BSD licence), each interface each offers, run by `invsim simulate`'s code and compared with
//! fmusim 0.0.39, the Reference FMUs' own master (results committed in
//! tests/reference_fmus/fmusim by scripts/fmusim-references; CVODE for Model Exchange). The
//! rule: at every output time of fmusim's result (rows at events excepted), every numeric
//! output within 1 % of that output's range in fmusim's result (1e-4 under the default Model
//! Exchange solver). BouncingBall as Model Exchange is also checked against its analytic
//! solution.

use invsim::error::ImportError;
use invsim::import::Fmu;
use invsim::import::instance::Interface;
use invsim::master::simulate::{Options, Outcome, Results, SolverKind, simulate_run};
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference_fmus")
}

/// fmusim's CSV: names and rows; a column that is not numeric (a String output) is None. An
/// array column (its elements separated by spaces, as fmusim writes them) becomes one column
/// per element, `name[1]`, `name[2]`, ... (as invsim names them).
fn read_fmusim(path: &Path) -> (Vec<String>, Vec<Vec<Option<f64>>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|n| n.trim_matches('"').to_string())
        .collect();
    let cells: Vec<Vec<String>> = lines
        .filter(|l| !l.is_empty())
        .map(|l| l.split(',').map(|x| x.trim().to_string()).collect())
        .collect();
    // A column is an array where its first row's cell holds several numbers.
    let width: Vec<usize> = (0..header.len())
        .map(|j| {
            let parts: Vec<&str> = cells[0][j].split_whitespace().collect();
            if parts.len() > 1 && parts.iter().all(|p| p.parse::<f64>().is_ok()) {
                parts.len()
            } else {
                1
            }
        })
        .collect();
    let mut names = Vec::new();
    for (j, n) in header.iter().enumerate() {
        if width[j] == 1 {
            names.push(n.clone());
        } else {
            names.extend((1..=width[j]).map(|k| format!("{n}[{k}]")));
        }
    }
    let rows = cells
        .iter()
        .map(|r| {
            let mut row = Vec::new();
            for (j, c) in r.iter().enumerate() {
                if width[j] == 1 {
                    row.push(c.parse().ok());
                } else {
                    row.extend(c.split_whitespace().map(|x| x.parse().ok()));
                }
            }
            row
        })
        .collect();
    (names, rows)
}

/// The text of fmusim's column `name` (a String's or Binary's), one cell per row, unquoted.
fn fmusim_text(path: &Path, name: &str) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let j = lines
        .next()
        .unwrap()
        .split(',')
        .position(|n| n.trim_matches('"') == name)
        .unwrap();
    lines
        .filter(|l| !l.is_empty())
        .map(|l| {
            l.split(',')
                .nth(j)
                .unwrap()
                .trim()
                .trim_matches('"')
                .to_string()
        })
        .collect()
}

fn run(
    path: &Path,
    interface: Interface,
    solver: SolverKind,
) -> Result<(Results, Outcome), ImportError> {
    let fmu = Fmu::open(path)?;
    let o = Options {
        interface: Some(interface),
        solver,
        ..Options::default()
    };
    simulate_run(&fmu, &o)
}

/// Times that occur once (rows at an event come in pairs).
fn single(times: &[f64], t: f64) -> bool {
    times.iter().filter(|&&x| x == t).count() == 1
}

/// The worst deviation, as a fraction of the output's range, over fmusim's output times; panics
/// on a missing output or too few common times.
fn worst_deviation(label: &str, ours: &Results, reference: &Path) -> f64 {
    let (names, rows) = read_fmusim(reference);
    let ref_t: Vec<f64> = rows.iter().map(|r| r[0].unwrap()).collect();
    let our_t: Vec<f64> = ours.rows.iter().map(|r| r[0]).collect();
    let mut worst: f64 = 0.0;
    for (j, name) in names.iter().enumerate().skip(1) {
        let k = ours
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("{label}: invsim recorded no '{name}' ({:?})", ours.names));
        if let Some(texts) = ours.texts.get(&k) {
            // A String output (fmusim writes its text) or a Binary one (in hexadecimal): the
            // same text at every output time of fmusim's.
            assert!(
                name == "String_output" || name == "Binary_output",
                "{label}: non-numeric column {name}"
            );
            let theirs = fmusim_text(reference, name);
            let mut matched = 0;
            for (i, &t) in ref_t.iter().enumerate() {
                if let Some(r) = ours
                    .rows
                    .iter()
                    .position(|r| (r[0] - t).abs() <= 1e-9 * t.abs().max(1.0))
                {
                    assert_eq!(texts[r], theirs[i], "{label}: {name} at t = {t} s");
                    matched += 1;
                }
            }
            assert!(matched > 0, "{label}: no output time of {name} in common");
            continue;
        }
        let col: Vec<f64> = rows.iter().map(|r| r[j].unwrap()).collect();
        let (lo, hi) = col
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let range = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
        let mut matched = 0;
        let mut candidates = 0;
        for (i, &t) in ref_t.iter().enumerate() {
            if !single(&ref_t, t) {
                continue;
            }
            candidates += 1;
            let Some(r) = ours
                .rows
                .iter()
                .find(|r| (r[0] - t).abs() <= 1e-9 * t.abs().max(1.0))
            else {
                continue;
            };
            if !single(&our_t, r[0]) {
                continue;
            }
            matched += 1;
            assert!(r[k].is_finite(), "{label}: {name} = {} at t = {t} s", r[k]);
            worst = worst.max((r[k] - col[i]).abs() / range);
        }
        assert!(
            matched * 10 >= candidates * 9 && matched > 0,
            "{label}: only {matched} of fmusim's {candidates} output times of {name} are in invsim's result"
        );
    }
    worst
}

/// Every combination that runs, with how it must end.
const RUNS: &[(&str, &str, Interface)] = &[
    ("fmi2", "BouncingBall", Interface::CoSimulation),
    ("fmi2", "Dahlquist", Interface::CoSimulation),
    ("fmi2", "Feedthrough", Interface::CoSimulation),
    ("fmi2", "Resource", Interface::CoSimulation),
    ("fmi2", "Stair", Interface::CoSimulation),
    ("fmi2", "VanDerPol", Interface::CoSimulation),
    ("fmi2", "BouncingBall", Interface::ModelExchange),
    ("fmi2", "Dahlquist", Interface::ModelExchange),
    ("fmi2", "Feedthrough", Interface::ModelExchange),
    ("fmi2", "Resource", Interface::ModelExchange),
    ("fmi2", "Stair", Interface::ModelExchange),
    ("fmi2", "VanDerPol", Interface::ModelExchange),
    ("fmi3", "BouncingBall", Interface::CoSimulation),
    ("fmi3", "Dahlquist", Interface::CoSimulation),
    ("fmi3", "Feedthrough", Interface::CoSimulation),
    ("fmi3", "Resource", Interface::CoSimulation),
    ("fmi3", "Stair", Interface::CoSimulation),
    ("fmi3", "StateSpace", Interface::CoSimulation),
    ("fmi3", "VanDerPol", Interface::CoSimulation),
    ("fmi3", "BouncingBall", Interface::ModelExchange),
    ("fmi3", "Dahlquist", Interface::ModelExchange),
    ("fmi3", "Feedthrough", Interface::ModelExchange),
    ("fmi3", "Resource", Interface::ModelExchange),
    ("fmi3", "Stair", Interface::ModelExchange),
    ("fmi3", "StateSpace", Interface::ModelExchange),
    ("fmi3", "VanDerPol", Interface::ModelExchange),
];

#[test]
fn reference_fmus_equal_fmusim_within_one_percent_of_range() {
    let mut report = Vec::new();
    for &(v, model, interface) in RUNS {
        let kind = match interface {
            Interface::CoSimulation => "cs",
            Interface::ModelExchange => "me",
        };
        let label = format!("{v} {model} {kind}");
        let fmu = dir().join(v).join(format!("{model}.fmu"));
        let (r, outcome) =
            run(&fmu, interface, SolverKind::Rk4).unwrap_or_else(|e| panic!("{label}: {e}"));
        match (&outcome, model) {
            (Outcome::Completed, m) if m != "Stair" => {}
            // Stair ends the simulation itself at 9 s, in both interfaces.
            (Outcome::Ended(note), "Stair") => assert!(note.contains("t = 9 s"), "{label}: {note}"),
            (o, _) => panic!("{label}: ended {o:?}"),
        }
        let reference = dir().join("fmusim").join(format!("{v}-{model}-{kind}.csv"));
        // fmusim's CVODE run (at tolerance 1e-8) keeps every bounce within 1e-6 s of the
        // analytic ones (invsim's: within 1e-8 s, checked below): the whole run is compared.
        let worst = worst_deviation(&label, &r, &reference);
        report.push(format!("{label}: {:.2e} of range", worst));
        assert!(
            worst <= 0.01,
            "{label}: {worst:.3e} of an output's range off fmusim's result"
        );
        // The same end time as fmusim.
        let (_, rows) = read_fmusim(&reference);
        let last = rows.last().unwrap()[0].unwrap();
        let ours = r.rows.last().unwrap()[0];
        assert!(
            (ours - last).abs() < 1e-9,
            "{label}: ends at {ours} s, fmusim at {last} s"
        );
    }
    println!("{}", report.join("\n"));
}

#[test]
fn fmi3_co_simulation_in_event_mode_equals_fmusim_in_event_mode() {
    // fmusim --event-mode-used --early-return-allowed against `invsim simulate --event-mode`:
    // the same rows (one where the FMU returned early at an event, one after the event mode),
    // the same event times, the same values.
    let mut report = Vec::new();
    for model in ["BouncingBall", "Feedthrough", "Stair", "StateSpace"] {
        let label = format!("fmi3 {model} cs with event mode");
        let fmu = Fmu::open(&dir().join("fmi3").join(format!("{model}.fmu"))).unwrap();
        let o = Options {
            interface: Some(Interface::CoSimulation),
            event_mode: true,
            ..Options::default()
        };
        let (r, outcome) = simulate_run(&fmu, &o).unwrap_or_else(|e| panic!("{label}: {e}"));
        match (&outcome, model) {
            (Outcome::Completed, m) if m != "Stair" => {}
            (Outcome::Ended(note), "Stair") => assert!(note.contains("t = 9 s"), "{label}: {note}"),
            (o, _) => panic!("{label}: ended {o:?}"),
        }
        let reference = dir()
            .join("fmusim")
            .join(format!("fmi3-{model}-cs-events.csv"));
        let worst = worst_deviation(&label, &r, &reference);
        report.push(format!(
            "{label}: {worst:.2e} of range, {} rows",
            r.rows.len()
        ));
        assert!(
            worst <= 0.01,
            "{label}: {worst:.3e} of an output's range off fmusim's"
        );
        let (_, rows) = read_fmusim(&reference);
        let theirs: Vec<f64> = rows.iter().map(|row| row[0].unwrap()).collect();
        let ours: Vec<f64> = r.rows.iter().map(|row| row[0]).collect();
        assert_eq!(ours.len(), theirs.len(), "{label}: rows");
        for (a, b) in ours.iter().zip(&theirs) {
            assert!(
                (a - b).abs() <= 1e-9,
                "{label}: a row at {a} s, fmusim's at {b} s"
            );
        }
    }
    // BouncingBall returns early at each bounce: rows before and after it at the same time.
    assert!(report[0].contains("348 rows"), "{report:?}");
    println!("{}", report.join("\n"));
    // Event mode needs the FMU's hasEventMode: Dahlquist has none.
    let fmu = Fmu::open(&dir().join("fmi3").join("Dahlquist.fmu")).unwrap();
    let e = simulate_run(
        &fmu,
        &Options {
            event_mode: true,
            ..Options::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("Dahlquist has no event mode in Co-Simulation"),
        "{e}"
    );
}

/// The analytic bouncing ball: h0 = 1 m, g = 9.81 m/s2, e = 0.7, stopping once the rebound speed
/// is under v_min = 0.1 m/s: the bounce times.
fn analytic_bounces() -> Vec<f64> {
    let g: f64 = 9.81;
    let mut t = (2.0 / g).sqrt();
    let mut v = (2.0 * g).sqrt();
    let mut out = Vec::new();
    loop {
        out.push(t);
        v *= 0.7;
        if v < 0.1 {
            return out;
        }
        t += 2.0 * v / g;
    }
}

#[test]
fn bouncing_ball_bounces_at_the_analytic_times_with_every_solver() {
    let exact = analytic_bounces();
    assert_eq!(exact.len(), 11);
    // The default (Rosenbrock, for an FMU invsim did not build), RK4 and Dormand-Prince: each
    // bounce within 1e-8 s (measured: 3.2e-9 s at worst).
    for (solver, within) in [
        (SolverKind::default(), 1e-8),
        (SolverKind::Rk4, 1e-8),
        (SolverKind::Dopri45, 1e-8),
    ] {
        let (r, outcome) = run(
            &dir().join("fmi2/BouncingBall.fmu"),
            Interface::ModelExchange,
            solver,
        )
        .unwrap();
        assert!(matches!(outcome, Outcome::Completed), "{outcome:?}");
        // An event gives a row before and a row after it, at the same time.
        let bounces: Vec<f64> = r
            .rows
            .windows(2)
            .filter(|w| w[0][0] == w[1][0])
            .map(|w| w[0][0])
            .collect();
        assert_eq!(bounces.len(), exact.len(), "{solver:?}: {bounces:?}");
        let worst = bounces
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!("{solver:?}: bounce times within {worst:.2e} s of the analytic ones");
        for (k, (a, b)) in bounces.iter().zip(&exact).enumerate() {
            assert!(
                (a - b).abs() < within,
                "{solver:?}: bounce {k} at {a} s, analytic {b} s"
            );
        }
        // Between bounces, the height of free fall (h exact for RK4, a quadratic).
        let (hk, vk) = (
            r.names.iter().position(|n| n == "h").unwrap(),
            r.names.iter().position(|n| n == "v").unwrap(),
        );
        for row in r.rows.iter().filter(|row| row[0] < exact[0]) {
            let t = row[0];
            assert!(
                (row[hk] - (1.0 - 0.5 * 9.81 * t * t)).abs() < 1e-9,
                "{solver:?}: h({t})"
            );
            assert!((row[vk] + 9.81 * t).abs() < 1e-9, "{solver:?}: v({t})");
        }
        // At rest after the last bounce.
        let last = r.rows.last().unwrap();
        assert!(
            last[hk].abs() < 1e-9 && last[vk] == 0.0,
            "{solver:?}: {last:?}"
        );
    }
}

/// FMI 3 Feedthrough copies each input to the output of its type: every numeric FMI 3 type set
/// through `--set` (Float32, Float64, Int8 to UInt64, Boolean, Enumeration) must come back.
#[test]
fn every_fmi3_numeric_type_is_set_and_read_back_through_feedthrough() {
    let fmu = Fmu::open(&dir().join("fmi3/Feedthrough.fmu")).unwrap();
    let values = [
        ("Float32_continuous", "1.5", 1.5),
        ("Float64_continuous", "-2.25", -2.25),
        ("Int8", "-128", -128.0),
        ("UInt8", "255", 255.0),
        ("Int16", "-32768", -32768.0),
        ("UInt16", "65535", 65535.0),
        ("Int32", "-2147483648", -2147483648.0),
        ("UInt32", "2147483647", 2147483647.0),
        ("Int64", "-9", -9.0),
        ("UInt64", "7", 7.0),
        ("Boolean", "1", 1.0),
        ("Enumeration", "2", 2.0),
    ];
    let o = Options {
        stop: Some(0.01),
        start_values: values
            .iter()
            .map(|(n, v, _)| (format!("{n}_input"), v.to_string()))
            .collect(),
        ..Options::default()
    };
    let (r, outcome) = simulate_run(&fmu, &o).unwrap();
    assert!(matches!(outcome, Outcome::Completed), "{outcome:?}");
    let last = r.rows.last().unwrap();
    for (n, _, want) in values {
        let name = format!("{n}_output");
        let k = r
            .names
            .iter()
            .position(|x| *x == name)
            .unwrap_or_else(|| panic!("{name}"));
        assert_eq!(last[k], want, "{name}");
    }
    // A value outside its type's range is refused with the type and its range.
    let o = Options {
        stop: Some(0.01),
        start_values: vec![("Int8_input".into(), "300".into())],
        ..Options::default()
    };
    let e = match simulate_run(&fmu, &o) {
        Err(e) => e.to_string(),
        Ok((_, Outcome::Failed(e))) => e.to_string(),
        Ok((_, o)) => panic!("300 for an Int8 ran: {o:?}"),
    };
    assert!(e.contains("300") && e.contains("Int8 (-128 to 127)"), "{e}");
}

#[test]
fn interfaces_not_yet_imported_are_refused_with_a_clear_message() {
    // Clocks are not activated (and Scheduled Execution, the only interface of the Clocks
    // FMU, not run): the refusal names the clock, its kind and the interface.
    let fmu = dir().join("fmi3/Clocks.fmu");
    let e = match run(&fmu, Interface::CoSimulation, SolverKind::Rk4) {
        Err(e) => e.to_string(),
        Ok((_, Outcome::Failed(e))) => e.to_string(),
        Ok((_, o)) => panic!("Clocks: ran ({o:?}); move it to RUNS"),
    };
    for part in [
        "Clock 'inClock1'",
        "intervalVariability=\"constant\"",
        "time-based",
        "Scheduled Execution",
    ] {
        assert!(e.contains(part), "Clocks: {e}");
    }
}

#[test]
fn a_system_ends_where_a_component_ends_the_simulation() {
    use invsim::master::cosim::{CosimOptions, cosim};
    use invsim::master::system::System;
    let dir = std::env::temp_dir().join(format!("invsim-reference-{}-system", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("stair.json");
    let fmu = |m: &str| dir_of(m).display().to_string().replace('\\', "/");
    std::fs::write(
        &path,
        format!(
            r#"{{"components": [{{"name": "stair", "fmu": "{}"}}, {{"name": "ode", "fmu": "{}"}}],
               "connections": [], "stop": 12, "step": 0.2}}"#,
            fmu("Stair"),
            fmu("Dahlquist")
        ),
    )
    .unwrap();
    let sys = System::load(&path).unwrap();
    let o = CosimOptions {
        outputs: Some(vec!["stair.counter".into(), "ode.x".into()]),
        ..CosimOptions::default()
    };
    let (r, log) = cosim(&sys, &o).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let last = r.rows.last().unwrap();
    // Stair completes the step to 9 s and ends there (counter 10); so does the system.
    assert_eq!((last[0], last[1]), (9.0, 10.0), "{last:?}");
    assert!(
        (last[2] - (-9.0f64).exp()).abs() < 1e-3,
        "Dahlquist x(9) = {}",
        last[2]
    );
    assert!(
        log.iter()
            .any(|l| l.contains("stair ended the simulation at t = 9 s")),
        "{log:?}"
    );
}

fn dir_of(model: &str) -> PathBuf {
    dir().join("fmi2").join(format!("{model}.fmu"))
}

#[test]
fn fmi3_model_exchange_components_in_a_system_equal_their_own_runs() {
    use invsim::master::cosim::{CosimOptions, cosim};
    use invsim::master::system::System;
    let dir =
        std::env::temp_dir().join(format!("invsim-reference-{}-me-system", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("me.json");
    let fmu = |m: &str| {
        self::dir()
            .join("fmi3")
            .join(format!("{m}.fmu"))
            .display()
            .to_string()
            .replace('\\', "/")
    };
    // Two FMI 3 FMUs run as Model Exchange (they offer both interfaces), one as Co-Simulation,
    // the bouncing ball's height passed on to the Feedthrough.
    std::fs::write(
        &path,
        format!(
            r#"{{"components": [
                 {{"name": "ball", "fmu": "{}", "interface": "model-exchange"}},
                 {{"name": "ode", "fmu": "{}", "interface": "model-exchange"}},
                 {{"name": "ft", "fmu": "{}"}}],
               "connections": ["ball.h -> ft.Float64_continuous_input"],
               "stop": 3, "step": 0.01}}"#,
            fmu("BouncingBall"),
            fmu("Dahlquist"),
            fmu("Feedthrough")
        ),
    )
    .unwrap();
    let sys = System::load(&path).unwrap();
    let o = CosimOptions {
        outputs: Some(vec![
            "ball.h".into(),
            "ode.x".into(),
            "ft.Float64_continuous_output".into(),
        ]),
        ..CosimOptions::default()
    };
    let (r, _) = cosim(&sys, &o).unwrap();
    assert_eq!(r.rows.len(), 301);
    // Each Model Exchange component as `invsim simulate --interface model-exchange` runs it:
    // the same states at every communication point (the system records no event rows).
    for (model, col, name) in [("BouncingBall", 1, "h"), ("Dahlquist", 2, "x")] {
        let (alone, outcome) = simulate_run(
            &Fmu::open(Path::new(&fmu(model))).unwrap(),
            &Options {
                interface: Some(Interface::ModelExchange),
                stop: Some(3.0),
                step: Some(0.01),
                outputs: Some(vec![name.into()]),
                ..Options::default()
            },
        )
        .unwrap();
        assert!(
            matches!(outcome, Outcome::Completed),
            "{model}: {outcome:?}"
        );
        let times: Vec<f64> = alone.rows.iter().map(|row| row[0]).collect();
        for row in &r.rows {
            let t = row[0];
            let i = alone
                .rows
                .iter()
                .rposition(|a| (a[0] - t).abs() <= 1e-9)
                .unwrap_or_else(|| panic!("{model}: no row at t = {t} s"));
            if single(&times, t) {
                assert_eq!(row[col], alone.rows[i][1], "{model}.{name} at t = {t} s");
            }
        }
    }
    // The ball bounced (its events were handled inside the system's steps) and the
    // Co-Simulation component received its height at every point.
    assert!(r.rows.iter().filter(|row| row[1] < 0.1).count() > 3);
    for row in &r.rows {
        assert_eq!(row[3], row[1], "ft output at t = {} s", row[0]);
    }
    // An interface of another name is refused, naming the component and the choices.
    std::fs::write(
        &path,
        format!(
            r#"{{"components": [{{"name": "ft", "fmu": "{}", "interface": "me"}}]}}"#,
            fmu("Feedthrough")
        ),
    )
    .unwrap();
    let e = System::load(&path).unwrap_err().to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        e.contains("component 'ft', interface 'me': expected co-simulation or model-exchange"),
        "{e}"
    );
}

#[test]
fn a_system_in_event_mode_equals_fmusim_in_event_mode() {
    // `invsim cosim --event-mode`: each FMI 3 component with hasEventMode runs with
    // eventModeUsed and no early return, its events handled in event mode at the end of the
    // step; fmusim --event-mode-used (without early return) does the same. The system records
    // one row per communication point, the values after the event: fmusim's last row there.
    use invsim::master::cosim::{CosimOptions, cosim};
    use invsim::master::system::System;
    let dir =
        std::env::temp_dir().join(format!("invsim-reference-{}-eventmode", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (model, step, outputs) in [
        ("BouncingBall", 0.01, vec!["h", "v"]),
        ("Stair", 0.2, vec!["counter"]),
    ] {
        let fmu = self::dir().join("fmi3").join(format!("{model}.fmu"));
        let path = dir.join(format!("{model}.json"));
        std::fs::write(
            &path,
            format!(
                r#"{{"components": [{{"name": "m", "fmu": "{}"}}], "step": {step}}}"#,
                fmu.display().to_string().replace('\\', "/")
            ),
        )
        .unwrap();
        let o = CosimOptions {
            event_mode: true,
            outputs: Some(outputs.iter().map(|n| format!("m.{n}")).collect()),
            ..CosimOptions::default()
        };
        let (r, _) = cosim(&System::load(&path).unwrap(), &o).unwrap();
        let reference = self::dir()
            .join("fmusim")
            .join(format!("fmi3-{model}-cs-eventmode.csv"));
        let (names, rows) = read_fmusim(&reference);
        let mut compared = 0;
        for row in &r.rows {
            let t = row[0];
            let Some(theirs) = rows
                .iter()
                .rev()
                .find(|f| (f[0].unwrap() - t).abs() <= 1e-9)
            else {
                continue;
            };
            for (k, n) in outputs.iter().enumerate() {
                let j = names.iter().position(|x| x == n).unwrap();
                let want = theirs[j].unwrap();
                assert!(
                    (row[k + 1] - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "{model}.{n} at t = {t} s: {} against fmusim's {want}",
                    row[k + 1]
                );
            }
            compared += 1;
        }
        assert!(
            compared * 10 >= r.rows.len() * 9,
            "{model}: {compared} of {} rows compared",
            r.rows.len()
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Model Exchange under the default solver (Rosenbrock, error-controlled, for FMUs invsim did
/// not build) against fmusim's CVODE runs: every numeric output within 1e-4 of its range at
/// every output time (rows at events excepted).
#[test]
fn model_exchange_under_the_default_solver_equals_fmusim_cvode_within_1e_4_of_range() {
    let (mut report, mut failed) = (Vec::new(), Vec::new());
    for &(v, model, interface) in RUNS {
        if interface != Interface::ModelExchange {
            continue;
        }
        let label = format!("{v} {model} me (default solver)");
        let fmu = dir().join(v).join(format!("{model}.fmu"));
        let (r, outcome) =
            run(&fmu, interface, SolverKind::default()).unwrap_or_else(|e| panic!("{label}: {e}"));
        assert!(
            matches!(outcome, Outcome::Completed | Outcome::Ended(_)),
            "{label}: {outcome:?}"
        );
        let reference = dir().join("fmusim").join(format!("{v}-{model}-me.csv"));
        let worst = worst_deviation(&label, &r, &reference);
        report.push(format!("{label}: {worst:.2e} of range"));
        if worst > 1e-4 {
            failed.push(format!(
                "{label}: {worst:.3e} of an output's range off fmusim's CVODE result"
            ));
        }
    }
    println!("{}", report.join("\n"));
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}
