//! Linearised analysis: RK4's stability region, the predicted largest stable gains and step
//! checked against the outcome of the nonlinear runs on both sides of the boundary, and the
//! pairing by RGA.

use invsim::analysis::linear::stepper_at;
use invsim::analysis::pairing::pairing;
use invsim::analysis::stability::{analyse, max_step_for, rk4_amplification};
use invsim::case::Case;
use invsim::error::InverseError;
use invsim::model::AuvConfig;
use nalgebra::Complex;

fn case(name: &str, sets: &[(&str, String)]) -> Case {
    let mut c = Case::load(name).unwrap();
    for (k, v) in sets {
        c.set(k, v).unwrap();
    }
    c
}

fn predicted(c: &Case) -> invsim::analysis::stability::Analysis {
    let inv = c.inverter().unwrap();
    let s = stepper_at(&inv, 0.0).unwrap();
    analyse(&inv, &s, 0.0, c.file.step).unwrap()
}

fn outcome(c: &Case) -> Result<(), InverseError> {
    c.inverter().unwrap().run().map(|_| ())
}

#[test]
fn rk4_stability_region_on_the_axes() {
    assert!((rk4_amplification(Complex::new(-2.785293563, 0.0)) - 1.0).abs() < 1e-6);
    let real = max_step_for(Complex::new(-1.0, 0.0)).unwrap();
    assert!((real - 2.785293563).abs() < 1e-6, "{real}");
    // Near the imaginary axis the region reaches 2 sqrt(2).
    let imag = max_step_for(Complex::new(-1e-4, 1.0)).unwrap();
    assert!((imag - 2.0 * 2f64.sqrt()).abs() < 1e-2, "{imag}");
    assert!(
        max_step_for(Complex::new(0.5, 1.0)).is_none(),
        "physically unstable: no step helps"
    );
}

#[test]
fn surge_gain_prediction_matches_the_nonlinear_runs() {
    let base = case("paper-4.1", &[]);
    let an = predicted(&base);
    let g = an.max_stable_gain[0].unwrap();
    // docs/method.md: the surge loop's fast pole is K M^-1_11 eta_p |Tnu| u at the trim, and RK4
    // at h is stable to |lambda h| = 2.7853. With M^-1_11 = 1.662e-4 (MSS classic's 4-digit
    // inverse, docs/model.md section 6: within 3.5e-4 of the exact one), eta_p = 0.7,
    // Tnu = rho D^3 alpha2 and the trim u0 = 4.998597 m/s:
    let pole_per_gain = 1.662e-4 * 0.7 * (1000.0 * 0.3_f64.powi(3) * 0.16) * 4.998597;
    let g_expected = 2.785293563 / (0.01 * pole_per_gain);
    assert!(
        (g - g_expected).abs() < 1e-3 * g_expected,
        "largest stable surge gain {g}, expected {g_expected}"
    );
    assert!(g > 1e5 && g < 1.2e5, "1e5 is stable but close to the limit");
    outcome(&case(
        "paper-4.1",
        &[("loop1_gain", format!("{}", 0.95 * g))],
    ))
    .unwrap();
    let e = outcome(&case(
        "paper-4.1",
        &[("loop1_gain", format!("{}", 1.25 * g))],
    ))
    .unwrap_err();
    assert!(matches!(e, InverseError::Diverged { .. }), "{e}");
    assert!(e.to_string().contains("loop 1 (u -> n)"), "{e}");
}

#[test]
fn rate_loop_gains_of_1000_are_predicted_and_found_unstable() {
    let an = predicted(&case("paper-4.1", &[]));
    for k in [1, 2] {
        let g = an.max_stable_gain[k].unwrap();
        assert!(
            g > 100.0 && g < 1000.0,
            "loop {} largest stable gain {g}",
            k + 1
        );
        let name = format!("loop{}_gain", k + 1);
        outcome(&case(
            "paper-4.1",
            &[(name.as_str(), format!("{}", 0.8 * g))],
        ))
        .unwrap();
        let e = outcome(&case(
            "paper-4.1",
            &[(name.as_str(), format!("{}", 1.3 * g))],
        ))
        .unwrap_err();
        assert!(matches!(e, InverseError::Diverged { .. }), "{e}");
        let e = outcome(&case("paper-4.1", &[(name.as_str(), "1000".into())])).unwrap_err();
        assert!(e.to_string().contains(&format!("loop {}", k + 1)), "{e}");
    }
}

#[test]
fn step_prediction_matches_the_nonlinear_runs() {
    let an = predicted(&case("paper-4.1", &[]));
    let h = an.max_stable_step.unwrap();
    assert!(h > 0.01 && h < 0.012, "largest stable step {h}");
    // Beyond the largest stable step (0.1 s stays a whole multiple) the run diverges.
    let e = outcome(&case("paper-4.1", &[("step", "0.0125".into())])).unwrap_err();
    assert!(matches!(e, InverseError::Diverged { .. }), "{e}");
    outcome(&case("paper-4.1", &[("step", "0.005".into())])).unwrap();
    // The eigenvalue behind the limit is the surge loop's.
    assert_eq!(an.fastest[0].1, Some(0));
    // ... and is the fast pole above at the paper's gain, K = 1e5.
    let pole = -1e5 * 1.662e-4 * 0.7 * (1000.0 * 0.3_f64.powi(3) * 0.16) * 4.998597;
    assert!(
        (an.fastest[0].0.re - pole).abs() < 1e-3 * pole.abs(),
        "{:?} vs {pole}",
        an.fastest[0]
    );
}

#[test]
fn pairing_recommends_the_papers_loops() {
    let model = AuvConfig::default().build().unwrap();
    let (u, q, r, theta, psi) = (0, 4, 5, 10, 11);
    let (dr, ds, n) = (0, 1, 4);
    let inputs = [n, ds, dr];
    for (outs, w) in [
        ([u, theta, r], 0.0),
        ([u, theta, psi], 0.5),
        ([u, q, r], 0.5),
        ([u, q, r], 2.0),
    ] {
        let p = pairing(&model, 3.0, w, &outs, &inputs).unwrap();
        assert_eq!(
            p.pairs,
            vec![(0, 0), (1, 1), (2, 2)],
            "outputs {outs:?} at {w} rad/s: {:?}",
            p.explanation
        );
        for (i, j) in p.pairs {
            assert!((p.rga[(i, j)].re - 1.0).abs() < 0.05, "{}", p.rga);
        }
    }
    // Rates have no steady-state gain in pitch: q at steady state is refused with a reason.
    let e = pairing(&model, 3.0, 0.0, &[u, q, r], &inputs).unwrap_err();
    assert!(
        e.contains("q has no useful gain") && e.contains("steady state"),
        "{e}"
    );
    let e = pairing(&model, 3.0, 0.0, &[u, theta, psi], &inputs).unwrap_err();
    assert!(e.contains("psi"), "{e}");
}

/// A loop whose gain leaves it slower than the run gets a warning in the summary (printed by the
/// CLI): the heading loop of 5.2a at a gain of 1e-5 answers in about 490 s, so the 60 s
/// side-step never happens. At the paper's gain nothing is said. (A loop that loses its authority
/// along the run, a plant that saturates its input inside, is tests/python/test_plant.py's.)
#[test]
fn a_loop_without_authority_is_named_in_the_summary() {
    use invsim::case::run::run_case_with;
    let quiet = case("paper-5.2a", &[]);
    let (_, s) = run_case_with(&quiet, false, None).unwrap();
    assert!(
        !s.warnings.iter().any(|w| w.contains("authority")),
        "{:?}",
        s.warnings
    );
    let slow = case("paper-5.2a", &[("loop2_gain", "1e-5".into())]);
    let (_, s) = run_case_with(&slow, false, None).unwrap();
    let w: Vec<&String> = s
        .warnings
        .iter()
        .filter(|w| w.contains("authority"))
        .collect();
    assert_eq!(w.len(), 1, "{:?}", s.warnings);
    assert!(
        w[0].contains("loop 2 (psi -> delta_r)") && w[0].contains("at the start"),
        "{}",
        w[0]
    );
    // The time constant 1 / sqrt(|c| K): about 490 s against the 60 s run.
    assert!(w[0].contains("4.9"), "{}", w[0]);
}

/// The figure of 5.2b as `--plot` and the explorer draw it: the speed panel spans at least
/// 0.1 m/s (the loop's 1e-4 m/s error reads as the flat line it is), and the propeller's
/// +-1500 rpm limits, far from its 260-360 rpm, are marked at the edge instead of flattening
/// the curve; the rudder, at its limit, has its limits drawn.
#[test]
fn the_figure_s_axes_keep_loop_noise_small_and_curves_readable() {
    use invsim::case::panels::run_panels;
    let c = case("paper-5.2b", &[]);
    let run = c.inverter().unwrap().run().unwrap();
    let (_, panels) = run_panels(&c, &run).unwrap();
    let by = |title: &str| panels.iter().find(|p| p.title == title).unwrap().layout();
    let u = by("loop 1: u required and achieved");
    assert!(u.hi - u.lo >= 0.1, "{u:?}");
    let n = by("loop 1: actuator n");
    assert_eq!(n.off_scale.len(), 2, "{n:?}");
    assert!(n.hi - n.lo < 150.0, "{n:?}");
    let rudder = by("loop 2: actuator delta_r");
    assert!(
        rudder.off_scale.is_empty() && rudder.hi > 20.0,
        "{rudder:?}"
    );
}
