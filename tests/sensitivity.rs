//! Sensitivity models against central finite differences of whole inverse runs.

use invsim::case::Case;
use invsim::case::sensitivity::sensitivity;

fn run_inputs(case: &Case) -> Vec<Vec<f64>> {
    let r = case.inverter().unwrap().run().unwrap();
    r.samples
        .iter()
        .map(|s| s.u.iter().chain(s.x.iter()).copied().collect())
        .collect()
}

#[test]
fn sensitivities_equal_central_differences_of_whole_runs() {
    for (name, param) in [
        ("paper-5.1a", "Mds"),
        ("paper-5.1a", "alpha1"),
        ("paper-5.2a", "Ndr"),
    ] {
        let case = Case::load(name).unwrap();
        let sens = sensitivity(&case, param).unwrap();
        let base = run_inputs(&case);
        // The real parts are the plain inverse solution, up to round-off (the f64 run uses the
        // folded kernel, the dual run the term-by-term model; inputs near 0 are compared on a
        // floor of 1e-6 of their unit).
        for (a, b) in sens.inputs.iter().zip(&base) {
            for i in 0..6 {
                assert!(
                    (a[i] - b[i]).abs() <= 1e-9 * b[i].abs().max(1e-6),
                    "{name} {param} input {i}: dual {} against f64 {}",
                    a[i],
                    b[i]
                );
            }
        }
        let p = case.config.coeffs.get(param).unwrap();
        // Central differences with a relative step of 1e-5: their own truncation error is then
        // well below 1e-5 (at 1e-4 it reaches 1e-5 on the weakly coupled rudder).
        let d = 1e-5 * p.abs();
        let at = |v: f64| {
            let mut c = case.clone();
            c.set(param, &v.to_string()).unwrap();
            run_inputs(&c)
        };
        let (plus, minus) = (at(p + d), at(p - d));
        // Columns: delta_r delta_s delta_bp delta_bs n B, then the 12 states.
        // delta_r, delta_s, n; then u, y, z, theta, psi (6 + state index).
        for col in [0usize, 1, 4, 6, 13, 14, 16, 17] {
            let fd: Vec<f64> = plus
                .iter()
                .zip(&minus)
                .map(|(a, b)| (a[col] - b[col]) / (2.0 * d))
                .collect();
            let dual: Vec<f64> = (0..fd.len())
                .map(|k| {
                    if col < 6 {
                        sens.d_inputs[k][col]
                    } else {
                        sens.d_states[k][col - 6]
                    }
                })
                .collect();
            let scale = fd.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let err = fd
                .iter()
                .zip(&dual)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if scale < 1e-12 {
                assert!(err < 1e-9, "{name} d(col {col})/d{param}: {err}");
                continue;
            }
            assert!(
                err <= 1e-5 * scale,
                "{name} d(col {col})/d{param}: max error {err:.3e}, scale {scale:.3e}"
            );
        }
    }
}

#[test]
fn unknown_sensitivity_parameter_is_refused() {
    let case = Case::load("paper-5.1a").unwrap();
    let e = sensitivity(&case, "Mdx").unwrap_err().to_string();
    assert!(e.contains("'Mdx'") && e.contains("Mds"), "{e}");
}

/// REMUS 100's sensitivity models: the same dual-number run through its actuator lags, against
/// central differences, for a dimension, a lag and the current (the turn in a cross current).
#[test]
fn remus100_sensitivities_equal_central_differences() {
    use invsim::case::sensitivity::sensitivity_of;
    use invsim::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};
    type R = Remus100<f64>;
    let mut case = Case::load("remus100-turn-current").unwrap();
    case.set("stop_time", "30").unwrap();
    let run = |c: &Case| -> Vec<Vec<f64>> {
        let r = c
            .inverter_for::<R, REMUS_STATES, REMUS_INPUTS>()
            .unwrap()
            .run()
            .unwrap();
        r.samples
            .iter()
            .map(|s| s.u.iter().chain(s.x.iter()).copied().collect())
            .collect()
    };
    let base = run(&case);
    for param in ["L", "T_delta", "current_speed"] {
        let sens = sensitivity_of::<R, REMUS_STATES, REMUS_INPUTS>(&case, param).unwrap();
        for (a, b) in sens.inputs.iter().zip(&base) {
            for i in 0..REMUS_INPUTS {
                assert!(
                    (a[i] - b[i]).abs() <= 1e-9 * b[i].abs().max(1e-6),
                    "{param} input {i}: dual {} against f64 {}",
                    a[i],
                    b[i]
                );
            }
        }
        let p = case.remus.coeffs.get(param).unwrap();
        // A relative step of 1e-4: the smallest differences are then above the round-off the
        // 8000 gain of the speed loop amplifies (at 1e-5, d u/d T_delta, a tiny coupling, is
        // 2e-4 off; at 1e-4 the worst of all columns is 1.6e-5).
        let d = 1e-4 * p.abs();
        let at = |v: f64| {
            let mut c = case.clone();
            c.set(param, &v.to_string()).unwrap();
            run(&c)
        };
        let (plus, minus) = (at(p + d), at(p - d));
        // Columns: delta_r delta_s n (commands), then the 15 states: u (3), y (10), psi (14),
        // delta_r_actual (15), n_actual (17).
        let mut checked = 0;
        for col in [0usize, 2, 3, 10, 14, 15, 17] {
            let fd: Vec<f64> = plus
                .iter()
                .zip(&minus)
                .map(|(a, b)| (a[col] - b[col]) / (2.0 * d))
                .collect();
            let dual: Vec<f64> = (0..fd.len())
                .map(|k| {
                    if col < REMUS_INPUTS {
                        sens.d_inputs[k][col]
                    } else {
                        sens.d_states[k][col - REMUS_INPUTS]
                    }
                })
                .collect();
            let scale = fd.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let err = fd
                .iter()
                .zip(&dual)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if scale < 1e-12 {
                assert!(err < 1e-9, "d(col {col})/d{param}: {err}");
                continue;
            }
            checked += 1;
            assert!(
                err <= 5e-5 * scale,
                "d(col {col})/d{param}: max error {err:.3e}, scale {scale:.3e}"
            );
        }
        assert!(checked >= 5, "{param}: only {checked} columns move");
    }
    // In still water too: the sensitivity to a current that is not there yet (a one-sided
    // difference, since a current's speed cannot be negative: its truncation error is O(d)).
    let mut still = Case::load("remus100-turn").unwrap();
    still.set("stop_time", "30").unwrap();
    still.set("current_direction", "90deg").unwrap();
    let sens = sensitivity_of::<R, REMUS_STATES, REMUS_INPUTS>(&still, "current_speed").unwrap();
    let d = 1e-6;
    let (base, pushed) = (run(&still), {
        let mut c = still.clone();
        c.set("current_speed", &d.to_string()).unwrap();
        run(&c)
    });
    let fd: Vec<f64> = pushed
        .iter()
        .zip(&base)
        .map(|(a, b)| (a[0] - b[0]) / d)
        .collect();
    let scale = fd.iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!(
        scale > 1e-3,
        "the rudder does not feel the current: {scale}"
    );
    let err = fd
        .iter()
        .zip(&sens.d_inputs)
        .map(|(a, b)| (a - b[0]).abs())
        .fold(0.0, f64::max);
    assert!(
        err <= 1e-4 * scale,
        "d delta_r/d current_speed at 0: {err:.3e} of {scale:.3e}"
    );
    let e = sensitivity_of::<R, REMUS_STATES, REMUS_INPUTS>(&case, "Mds")
        .unwrap_err()
        .to_string();
    assert!(e.contains("'Mds'") && e.contains("T_delta"), "{e}");
}
