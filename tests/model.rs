//! Facts about the NPS AUV II model (docs/model.md sections 2-10).

use invsim::error::{ModelError, ParamError};
use invsim::model::auv::{Input, State};
use invsim::model::mass::{mass_matrix, mss_inverse};
use invsim::model::{AuvConfig, Limit, Model, Propulsion};
use invsim::scalar::Scalar;
use nalgebra::SVector;
use num_dual::Dual64;
use std::f64::consts::PI;

const RPM: f64 = 2.0 * PI / 60.0;

fn state(u: f64) -> State<f64> {
    let mut x = State::zeros();
    x[0] = u;
    x
}

fn input(dr: f64, ds: f64, n_rpm: f64) -> Input<f64> {
    Input::from([dr, ds, 0.0, 0.0, n_rpm * RPM, 53400.0])
}

fn bilinear_trim(n: f64) -> f64 {
    let c = AuvConfig::default().coeffs;
    c.D * c.alpha1 * n / c.alpha2.abs()
}

#[test]
fn bilinear_straight_run_trim_has_only_dx_nonzero() {
    let model = AuvConfig::default().build().unwrap();
    for (rpm, expect) in [(1000.0, 3.7306), (1340.0, 4.9991), (1500.0, 5.5960)] {
        let u = bilinear_trim(rpm * RPM);
        assert!((u - expect).abs() < 5e-5, "trim at {rpm} rpm: {u}");
        let dx = model.derivative(&state(u), &input(0.0, 0.0, rpm)).unwrap();
        for i in 0..12 {
            if i == 6 {
                assert!((dx[i] - u).abs() < 1e-12);
            } else {
                assert!(dx[i].abs() < 1e-12, "d{}/dt = {} at trim", i, dx[i]);
            }
        }
    }
    // Off trim the surge acceleration has the right sign.
    let u = bilinear_trim(1340.0 * RPM);
    assert!(
        model
            .derivative(&state(u - 0.1), &input(0.0, 0.0, 1340.0))
            .unwrap()[0]
            > 0.0
    );
    assert!(
        model
            .derivative(&state(u + 0.1), &input(0.0, 0.0, 1340.0))
            .unwrap()[0]
            < 0.0
    );
}

#[test]
fn original_straight_run_trim_is_0_012_n() {
    let cfg = AuvConfig {
        propulsion: Propulsion::Original,
        ..Default::default()
    };
    let model = cfg.build().unwrap();
    let n = 1000.0 * RPM;
    let u = 0.012 * n;
    assert!((u - 1.256637).abs() < 1e-6);
    let dx = model
        .derivative(&state(u), &input(0.0, 0.0, 1000.0))
        .unwrap();
    for i in (0..12).filter(|&i| i != 6) {
        assert!(dx[i].abs() < 1e-12, "d{i}/dt = {}", dx[i]);
    }
}

#[test]
fn straight_run_is_coupled_while_u_changes() {
    // zG and the products of inertia couple a surge acceleration into w, q.
    let model = AuvConfig::default().build().unwrap();
    let dx = model
        .derivative(&state(3.0), &input(0.0, 0.0, 1340.0))
        .unwrap();
    assert!(dx[0] > 0.0);
    assert!(dx[2] != 0.0 && dx[2].abs() < 1e-3 * dx[0].abs());
    assert!(dx[4] != 0.0 && dx[4].abs() < 1e-2 * dx[0].abs());
}

#[test]
fn actuators_clip_dead_zone_and_rate_limit() {
    let mut cfg = AuvConfig::default();
    let act = cfg.actuators;
    let cmd = Input::from([1.0, -1.0, 0.1, 0.0, 2000.0 * RPM, 1e6]);
    let (a, lim) = act.shape(&cmd, None, 0.01);
    assert_eq!(a[0], 20.0_f64.to_radians());
    assert_eq!(a[1], -20.0_f64.to_radians());
    assert_eq!(a[2], 0.1);
    assert_eq!(a[4], 1500.0 * RPM);
    assert_eq!(a[5], 1e6, "B is not clipped");
    assert_eq!(lim[0], Limit::Amplitude);
    assert_eq!(lim[2], Limit::Free);
    assert_eq!(lim[4], Limit::Amplitude);

    cfg.set("delta_s_dead_zone", "1deg").unwrap();
    cfg.set("delta_r_rate_max", "5deg").unwrap();
    let act = cfg.actuators;
    let start = Input::zeros();
    let cmd = Input::from([0.3, 0.5f64.to_radians(), 0.0, 0.0, 0.0, 0.0]);
    let (a, lim) = act.shape(&cmd, Some(&start), 0.1);
    assert!(
        (a[0] - 0.5f64.to_radians()).abs() < 1e-15,
        "rate limit 5 deg/s over 0.1 s"
    );
    assert_eq!(lim[0], Limit::Rate);
    assert_eq!(a[1], 0.0);
    assert_eq!(lim[1], Limit::DeadZone);
    let cmd = Input::from([0.0, 3f64.to_radians(), 0.0, 0.0, 0.0, 0.0]);
    let (a, _) = act.shape(&cmd, Some(&start), 0.1);
    assert!(
        (a[1] - 2f64.to_radians()).abs() < 1e-15,
        "dead zone subtracts its width"
    );
}

#[test]
fn model_clips_nothing_itself_but_the_forward_run_does() {
    // The derivative takes applied inputs; saturation happens in the actuators (tested above) and
    // a forward run applies it before the model sees the input (tests/forward.rs). Both rudder
    // angles lie beyond the 20 deg limit (0.35 rad): a model that clipped them would give the
    // same derivative twice.
    let model = AuvConfig::default().build().unwrap();
    let a = model
        .derivative(&state(2.0), &input(0.5, 0.0, 1000.0))
        .unwrap();
    let b = model
        .derivative(&state(2.0), &input(0.4, 0.0, 1000.0))
        .unwrap();
    assert!(a[5] != b[5], "the model clipped the rudder: {a} {b}");
    // And the forward run does clip them: the same trajectory from either.
    let (ra, rb) = (input(0.5, 0.0, 1000.0), input(0.4, 0.0, 1000.0));
    let act = AuvConfig::default().actuators;
    assert_eq!(act.shape(&ra, None, 0.01).0, act.shape(&rb, None, 0.01).0);
}

#[test]
fn no_nan_from_rest() {
    let model = AuvConfig::default().build().unwrap();
    for rpm in [0.0, 1000.0, -500.0] {
        let dx = model
            .derivative(&state(0.0), &input(0.1, -0.1, rpm))
            .unwrap();
        assert!(dx.iter().all(|v| v.is_finite()), "{rpm} rpm: {dx}");
    }
    let dx = model
        .derivative(&state(0.0), &input(0.0, 0.0, 1000.0))
        .unwrap();
    assert!(
        dx[0] > 0.0,
        "the propeller accelerates the vehicle from rest"
    );
    let cfg = AuvConfig {
        propulsion: Propulsion::Original,
        ..Default::default()
    };
    let model = cfg.build().unwrap();
    let dx = model
        .derivative(&state(0.0), &input(0.1, 0.0, 1000.0))
        .unwrap();
    assert!(dx.iter().all(|v| v.is_finite()));
}

#[test]
fn undefined_physics_is_an_error_not_a_nan() {
    let model = AuvConfig::default().build().unwrap();
    // Reversed propeller at low speed: sqrt(C_t + 1) of a negative number.
    let e = model
        .derivative(&state(0.1), &input(0.0, 0.0, -1000.0))
        .unwrap_err();
    assert!(
        matches!(e, ModelError::Undefined { variable: "n", .. }),
        "{e}"
    );
    // Pitch at 90 deg.
    let mut x = state(2.0);
    x[10] = PI / 2.0;
    let e = model.derivative(&x, &input(0.0, 0.0, 1000.0)).unwrap_err();
    assert!(
        matches!(
            e,
            ModelError::Undefined {
                variable: "theta",
                ..
            }
        ),
        "{e}"
    );
    // Non-finite input.
    let mut u = input(0.0, 0.0, 1000.0);
    u[1] = f64::NAN;
    let e = model.derivative(&state(2.0), &u).unwrap_err();
    assert!(
        matches!(
            e,
            ModelError::NonFiniteInput {
                variable: "delta_s",
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn parameters_are_validated_by_name() {
    let mut cfg = AuvConfig::default();
    for (name, text) in [
        ("m", "0"),
        ("L", "-1"),
        ("rho", "nan"),
        ("delta_s_max", "-0.1"),
        ("Ix", "inf"),
    ] {
        let e = cfg.set(name, text).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains(name), "{msg}");
    }
    let e = cfg.set("mass", "1").unwrap_err();
    assert!(matches!(e, ParamError::Unknown { .. }));
    assert!(e.to_string().contains("alpha1"), "lists valid names: {e}");
    let e = cfg.set("propulsion", "fast").unwrap_err();
    assert!(e.to_string().contains("bilinear") && e.to_string().contains("original"));
    // Directly written bad values are caught when the model is built.
    cfg.coeffs.m = -3.0;
    let e = cfg.build().unwrap_err();
    assert!(
        e.to_string().contains("'m'") && e.to_string().contains("-3"),
        "{e}"
    );
    // Display units.
    let mut cfg = AuvConfig::default();
    cfg.set("n_max", "1000rpm").unwrap();
    assert!((cfg.actuators.max[4] - 1000.0 * RPM).abs() < 1e-12);
    // m and W are separate.
    cfg.set("m", "6000").unwrap();
    assert_eq!(cfg.coeffs.W, 53400.0);
}

#[test]
fn mass_matrix_diagonal_and_mss_inverse() {
    let c = AuvConfig::default().coeffs;
    let m = mass_matrix(&c);
    let diag = [6020.27, 9548.66, 23319.78, 4128.98, 49133.62, 20696.32];
    for i in 0..6 {
        assert!(
            (m[(i, i)] - diag[i]).abs() < 0.01,
            "M[{i},{i}] = {}",
            m[(i, i)]
        );
    }
    let exact = AuvConfig::default().build().unwrap();
    let minv = exact.mass_inverse();
    let mss = mss_inverse();
    let mut worst: f64 = 0.0;
    for i in 0..6 {
        for j in 0..6 {
            worst = worst.max((minv[(i, j)] - mss[(i, j)]).abs() / mss[(i, j)].abs());
        }
    }
    assert!(
        worst < 3.6e-4 && worst > 1e-6,
        "worst relative difference {worst}"
    );
    assert!((minv * m - nalgebra::Matrix6::identity()).abs().max() < 1e-12);
}

#[test]
fn added_mass_enters_only_through_the_mass_matrix() {
    let x = {
        let mut x = state(2.0);
        x[1] = 0.1;
        x[2] = -0.05;
        x[4] = 0.02;
        x[5] = -0.03;
        x
    };
    let u = input(0.1, -0.05, 1000.0);
    let mut cfg = AuvConfig::default();
    cfg.set("mass_matrix", "mss").unwrap();
    let base = cfg.build().unwrap().derivative(&x, &u).unwrap();
    for name in ["Xudot", "Yvdot", "Mqdot", "Nrdot", "Kpdot"] {
        let mut c2 = cfg.clone();
        let v = c2.coeffs.get(name).unwrap();
        c2.set(name, &(v * 2.0).to_string()).unwrap();
        assert_eq!(
            c2.build().unwrap().derivative(&x, &u).unwrap(),
            base,
            "{name}"
        );
        // With the exact inverse they do matter.
        c2.set("mass_matrix", "exact").unwrap();
        assert_ne!(
            c2.build().unwrap().derivative(&x, &u).unwrap(),
            base,
            "{name}"
        );
    }
}

fn busy_state() -> State<f64> {
    State::from([
        2.5, 0.12, -0.07, 0.03, -0.02, 0.04, 1.0, 2.0, 3.0, 0.05, -0.1, 0.3,
    ])
}

#[test]
fn dual_numbers_give_the_same_value_and_the_finite_difference() {
    let cfg = AuvConfig::default();
    let model = cfg.build().unwrap();
    let x = busy_state();
    let u = input(0.1, -0.08, 1200.0);
    let f = model.derivative(&x, &u).unwrap();
    let dual_model = cfg.build_with(|_, v| Dual64::from(v)).unwrap();
    for k in 0..12 {
        // Seed state k.
        let xd: State<Dual64> =
            State::from_fn(|i, _| Dual64::new(x[i], if i == k { 1.0 } else { 0.0 }));
        let ud: Input<Dual64> = u.map(Dual64::from);
        let fd = dual_model.derivative(&xd, &ud).unwrap();
        let h = 1e-5 * x[k].abs().max(1.0);
        let (mut xp, mut xm) = (x, x);
        xp[k] += h;
        xm[k] -= h;
        let fp = model.derivative(&xp, &u).unwrap();
        let fm = model.derivative(&xm, &u).unwrap();
        for i in 0..12 {
            // Same value up to round-off: the f64 path is the folded kernel (kernel.rs), which
            // sums the same terms in another order (kernel.rs checks the bound on 4000 states).
            assert!(
                (fd[i].re - f[i]).abs() <= 1e-12 * f[i].abs().max(1.0),
                "real part of d{i}/dt: dual {} against f64 {}",
                fd[i].re,
                f[i]
            );
            let fdiff = (fp[i] - fm[i]) / (2.0 * h);
            let scale = fdiff.abs().max(fd[i].eps.abs()).max(1e-8);
            assert!(
                (fd[i].eps - fdiff).abs() / scale < 1e-5 || (fd[i].eps - fdiff).abs() < 1e-10,
                "d f{i} / d x{k}: dual {} vs fd {}",
                fd[i].eps,
                fdiff
            );
        }
    }
    // And with respect to parameters (sensitivity models), including one inside the mass matrix.
    for pname in ["Mds", "alpha1", "m", "Zwdot"] {
        let dm = cfg
            .build_with(|n, v| Dual64::new(v, if n == pname { 1.0 } else { 0.0 }))
            .unwrap();
        let fd = dm
            .derivative(&x.map(Dual64::from), &u.map(Dual64::from))
            .unwrap();
        let p0 = cfg.coeffs.get(pname).unwrap();
        // A central difference: truncation error ~ h^2, round-off ~ eps |f| / h (the f64 kernel
        // cancels large terms, so h must not be too small).
        let h = 1e-4 * p0.abs();
        let eval = |p: f64| {
            let mut c = cfg.clone();
            c.coeffs.set(pname, p).unwrap();
            c.build().unwrap().derivative(&x, &u).unwrap()
        };
        let (fp, fm) = (eval(p0 + h), eval(p0 - h));
        for i in 0..6 {
            let fdiff = (fp[i] - fm[i]) / (2.0 * h);
            let scale = fdiff.abs().max(fd[i].eps.abs()).max(1e-12);
            assert!(
                (fd[i].eps - fdiff).abs() / scale < 1e-5,
                "{pname}: {} vs {}",
                fd[i].eps,
                fdiff
            );
        }
    }
}

#[test]
fn surge_time_constant_at_1000_rpm_is_about_44_s() {
    let cfg = AuvConfig {
        propulsion: Propulsion::Original,
        ..Default::default()
    };
    let dm = cfg.build_with(Dual64::from_name).unwrap();
    let n = 1000.0 * RPM;
    let x: State<Dual64> = State::from_fn(|i, _| {
        if i == 0 {
            Dual64::new(0.012 * n, 1.0)
        } else {
            Dual64::from(0.0)
        }
    });
    let u: Input<Dual64> = input(0.0, 0.0, 1000.0).map(Dual64::from);
    let a = dm.derivative(&x, &u).unwrap()[0].eps;
    let tau = -1.0 / a;
    assert!((tau - 44.0).abs() < 1.0, "time constant {tau} s");
}

trait FromName {
    fn from_name(name: &'static str, v: f64) -> Self;
}
impl FromName for Dual64 {
    fn from_name(_: &'static str, v: f64) -> Self {
        Dual64::from(v)
    }
}

/// Single terms of the force equations, each isolated by a state where the others vanish.
#[test]
fn single_force_terms_match_model_md() {
    let cfg = AuvConfig::default();
    let c = cfg.coeffs;
    let model = cfg.build().unwrap();
    let r2 = 0.5 * c.rho * c.L.powi(2);
    let r3 = 0.5 * c.rho * c.L.powi(3);
    let r4 = 0.5 * c.rho * c.L.powi(4);
    let u0 = 2.0;
    let n0 = u0 / 0.012; // eta = 1 exactly: eps = 0
    let uin = |dr: f64, ds: f64| Input::from([dr, ds, 0.0, 0.0, n0, c.W]);
    let f = |x: &State<f64>, i: &Input<f64>| model.forces(x, i).unwrap();
    let base = f(&state(u0), &uin(0.0, 0.0));
    let ds = 0.1;
    let d = f(&state(u0), &uin(0.0, ds)) - base;
    let eps = model.propeller(u0, n0).unwrap().eps;
    assert!(eps.abs() < 1e-12, "eps = {eps} at eta = 1");
    // Stern plane: Z = r2 u^2 Zds ds; M = r3 u^2 Mds ds; X = r2 Xdsds ds^2 u^2.
    assert!((d[2] - r2 * u0 * u0 * c.Zds * ds).abs() < 1e-9);
    assert!((d[4] - r3 * u0 * u0 * c.Mds * ds).abs() < 1e-9);
    assert!((d[0] - r2 * c.Xdsds * ds * ds * u0 * u0).abs() < 1e-9);
    // Rudder: Y = r2 Ydr u^2 dr; N = r3 Ndr u^2 dr.
    let dr = 0.1;
    let d = f(&state(u0), &uin(dr, 0.0)) - base;
    assert!((d[1] - r2 * c.Ydr * u0 * u0 * dr).abs() < 1e-9);
    assert!((d[5] - r3 * c.Ndr * u0 * u0 * dr).abs() < 1e-9);
    assert!(d[2].abs() < 1e-12 && d[4].abs() < 1e-12);
    // Pitch rate q alone (v = w = 0 so no cross-flow at straight run... q alone gives cross-flow
    // only when v or w is nonzero): Z = r3 Zq u q + m u q + m zG q^2; M = r4 Muq u q + r5 Mqq..
    let q = 0.01;
    let mut x = state(u0);
    x[4] = q;
    let d = f(&x, &uin(0.0, 0.0)) - base;
    let z_expect = r3 * c.Zq * u0 * q + c.m * (u0 * q + c.zG * q * q);
    assert!((d[2] - z_expect).abs() < 1e-9, "{} vs {}", d[2], z_expect);
    let x_expect = r4 * c.Xqq * q * q;
    assert!((d[0] - x_expect).abs() < 1e-9, "{} vs {}", d[0], x_expect);
    let m_expect = r4 * c.Muq * u0 * q;
    assert!((d[4] - m_expect).abs() < 1e-9, "{} vs {}", d[4], m_expect);
    // Buoyancy excess at a pitch: X = -(W - B) sin(theta), M = -zG W sin(theta).
    let mut x = state(u0);
    x[10] = 0.2;
    let b = c.W - 1000.0;
    let d = f(&x, &Input::from([0.0, 0.0, 0.0, 0.0, n0, b])) - base;
    assert!((d[0] + 1000.0 * 0.2f64.sin()).abs() < 1e-9);
    assert!((d[4] + c.zG * c.W * 0.2f64.sin()).abs() < 1e-9);
    assert!((d[2] - 1000.0 * 0.2f64.cos()).abs() < 1e-9);
    // Heave velocity: Z = r2 Zw w u + cross-flow (rho/2) C_z with C_z = sum dx 0.6 w^2 sign(w)
    // (all 11 stations, b_i = w, a_i = 0); M gets r3 Muw u w - (rho/2) C_m, C_m = sum dx 0.6 w^2 x_i
    // which vanishes by symmetry.
    let w = 0.1;
    let mut x = state(u0);
    x[2] = w;
    let d = f(&x, &uin(0.0, 0.0)) - base;
    let cz = 11.0 * (c.L / 10.0) * 0.6 * w * w;
    let z_expect = r2 * c.Zw * w * u0 + 0.5 * c.rho * cz;
    assert!((d[2] - z_expect).abs() < 1e-9, "{} vs {}", d[2], z_expect);
    assert!((d[4] - r3 * c.Muw * u0 * w).abs() < 1e-9);
}

#[test]
fn generic_model_trait_is_usable_with_any_scalar() {
    fn rate<T: Scalar, M: Model<T, 12, 6>>(m: &M, x: &SVector<T, 12>, u: &SVector<T, 6>) -> T {
        m.derivative(x, u).unwrap()[5]
    }
    let cfg = AuvConfig::default();
    let a = rate(
        &cfg.build().unwrap(),
        &busy_state(),
        &input(0.1, 0.0, 1000.0),
    );
    let b = rate(
        &cfg.build_with(|_, v| Dual64::from(v)).unwrap(),
        &busy_state().map(Dual64::from),
        &input(0.1, 0.0, 1000.0).map(Dual64::from),
    );
    assert!((a - b.re).abs() < 1e-15);
}
