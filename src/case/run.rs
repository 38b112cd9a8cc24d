//! Running a case of the built-in vehicle: the trim, the inverse run, its two replays, the
//! summary with the paper's figures, and the stability watch along the run. The command-line
//! tool, the sweeps and the browser explorer all run a case through here, so all three give
//! the same numbers.

use super::{Case, CaseVehicle, Vehicle};
use crate::analysis::linear::stepper_at;
use crate::analysis::stability::{Analysis, DEFAULT_DAMPING, analyse_for, unstable_step_at};
use crate::inverse::authority;
use crate::inverse::feed::Feed;
use crate::inverse::inverter::Stepper;
use crate::inverse::{InverseRun, Inverter, Replay, replay};
use crate::model::AuvModel;
use crate::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};
use crate::model::vectors::state;
use crate::report::summary::{Names, Summary, authority_warnings, summarize};
use crate::simulation::Sample;
use std::f64::consts::PI;

type BoxError = Box<dyn std::error::Error>;

/// The stability watch of a run: the `invsim analyse` command a warning suggests, and where
/// the warning goes.
pub type Watch<'a> = (&'a str, &'a mut Vec<String>);

const RPM: f64 = 60.0 / (2.0 * PI);

/// Run one NPS AUV II case: trim, inverse run, both replays, summary.
pub fn run_case(case: &Case) -> Result<(InverseRun<12, 6>, Summary), BoxError> {
    run_case_with(case, false, None)
}

/// The summary of a case of any built-in vehicle ([`run_vehicle_case`] on the case's vehicle):
/// what the sweeps collect.
pub fn case_summary(case: &Case) -> Result<Summary, BoxError> {
    Ok(match case.file.vehicle {
        Vehicle::NpsAuv2 => run_case(case)?.1,
        Vehicle::Remus100 => {
            run_vehicle_case::<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>(case, false, None)?.1
        }
    })
}

/// [`run_vehicle_case`] for an NPS AUV II case.
pub fn run_case_with(
    case: &Case,
    newton: bool,
    watch_stability: Option<Watch>,
) -> Result<(InverseRun<12, 6>, Summary), BoxError> {
    run_vehicle_case::<AuvModel<f64>, 12, 6>(case, newton, watch_stability)
}

/// Run a case of vehicle `V` with the feedback method or the Newton method.
/// With `watch_stability` (the `invsim analyse` command to suggest, and where warnings go), the
/// closed loop linearised along the run is checked against RK4's stability region, and a
/// warning given where it leaves it (also when the run then fails). The feedback method's two
/// replays run beside the inverse run, on inputs as it makes them, where the platform has
/// threads (the same numbers as after it: a test checks); Newton's after it, side by side.
pub fn run_vehicle_case<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
    newton: bool,
    mut watch_stability: Option<Watch>,
) -> Result<(InverseRun<NX, NU>, Summary), BoxError> {
    if newton && (0..NU).any(|i| case.actuator_lag(i).is_some()) {
        // Its per-interval Newton step matches each output at the interval's end: the exact
        // inverse of the sampled vehicle, unstable through a lag (a sampled relative degree of
        // three has a zero near -2.9 at 0.1 s; measured on remus100-popup: commands swinging
        // from limit to limit, heading off by 220 deg).
        return Err(format!(
            "--method newton: the Newton inverse does not take actuator lags, and {} has them \
             (held over each output interval, its commands reach the heading and pitch through \
             three integrations, and matching them exactly at each interval's end makes the \
             commands grow by about 2.9 times per interval with alternating sign); the feedback \
             method cancels the lags (docs/remus100.md, section 4)",
            case.file.vehicle.title()
        )
        .into());
    }
    #[cfg(not(target_arch = "wasm32"))]
    if !newton {
        return run_beside::<V, NX, NU>(case, watch_stability);
    }
    let solved = solve::<V, NX, NU>(case, newton, reborrow(&mut watch_stability), None)?;
    let summary = verify_case(case, &solved, watch_stability)?;
    Ok((solved.run, summary))
}

/// The same watch again, for a second use.
fn reborrow<'a>(w: &'a mut Option<Watch<'_>>) -> Option<Watch<'a>> {
    w.as_mut().map(|(analyse, out)| (*analyse, &mut **out))
}

/// The first half of [`run_case_with`]: the inverse run of a case, with what its verification
/// ([`verify_case`]) needs. The browser explorer draws the run before it verifies it.
pub struct Solved<V = AuvModel<f64>, const NX: usize = 12, const NU: usize = 6> {
    pub run: InverseRun<NX, NU>,
    inv: Inverter<V, NX, NU>,
    model: V,
    /// The states along the run where the stability watch looks.
    samples: Vec<(f64, Stepper<NX, NU>)>,
    /// The run's wall time [s].
    wall: f64,
    /// Newton's method: the output intervals that missed their requirement.
    failures: Option<usize>,
}

/// Trim and inverse run of a case of vehicle `V` (see [`run_vehicle_case`]): the case's
/// vehicle must be `V` (the explorer picks `V` by [`Case::file`]'s `vehicle`).
pub fn solve_case<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
    newton: bool,
    watch_stability: Option<Watch>,
) -> Result<Solved<V, NX, NU>, BoxError> {
    solve(case, newton, watch_stability, None)
}

/// [`solve_case`] for vehicle `V`, the feedback method's inputs published to `feed` as they
/// are made.
fn solve<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
    newton: bool,
    watch_stability: Option<Watch>,
    feed: Option<&Feed<NX, NU>>,
) -> Result<Solved<V, NX, NU>, BoxError> {
    let model = V::from_case(case)?;
    let inv = case.inverter_for::<V, NX, NU>()?;
    let clock = now_s();
    let mut failures = None;
    // The states along the run where the stability watch looks (every second, or every
    // fiftieth of the run if longer), checked after the run: off its critical path, beside a
    // replay on the second core.
    let mut samples = Vec::new();
    let run = if newton {
        let trim = inv.trim()?;
        let nt = crate::inverse::newton::newton_inverse(&inv, trim)?;
        failures = Some(nt.failures.len());
        nt.run
    } else if watch_stability.is_some() {
        let trim = inv.trim()?;
        let (_, n_steps) = inv.settings.grid()?;
        let every = ((1.0 / inv.settings.step).round() as usize)
            .max(n_steps / 50)
            .max(1);
        let mut k = 0usize;
        let run = inv.run_fed(
            trim,
            &mut |t, s| {
                if k > 0 && k.is_multiple_of(every) {
                    samples.push((t, *s));
                }
                k += 1;
            },
            feed,
        );
        match run {
            Ok(run) => run,
            Err(e) => {
                // The warning is the hint to the divergence: given before the error.
                if let (Some((analyse, out)), Some((t, h))) =
                    (watch_stability, first_unstable(&inv, &samples))
                {
                    out.push(step_warning(case, analyse, t, h));
                }
                return Err(e.into());
            }
        }
    } else {
        let trim = inv.trim()?;
        inv.run_fed(trim, &mut |_, _| {}, feed)?
    };
    let wall = now_s() - clock;
    Ok(Solved {
        run,
        inv,
        model,
        samples,
        wall,
        failures,
    })
}

/// The second half of [`run_case_with`]: both replays of a solved run, the stability checks
/// along it, and the summary.
pub fn verify_case<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
    solved: &Solved<V, NX, NU>,
    mut watch_stability: Option<Watch>,
) -> Result<Summary, BoxError> {
    let Solved {
        run,
        inv,
        model,
        samples,
        ..
    } = solved;
    let settings = case.settings();
    // The two replays side by side, each with half the watch's checks.
    let (first, second) = samples.split_at(samples.len() / 2);
    let ((rs, earlier), (ri, later)) = beside(
        || {
            let rs = replay(model, &inv.loops, run, settings, false);
            (rs, first_unstable(inv, first))
        },
        || {
            let ri = replay(model, &inv.loops, run, settings, true);
            (ri, first_unstable(inv, second))
        },
    );
    if let (Some((analyse, out)), Some((t, h))) = (watch_stability.as_mut(), earlier.or(later)) {
        out.push(step_warning(case, analyse, t, h));
    }
    Ok(summary_of(case, solved, &rs?, &ri?))
}

/// The summary of a solved case and its two replays (held over each internal step, and over
/// each output interval).
fn summary_of<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
    solved: &Solved<V, NX, NU>,
    rs: &Replay<NX, NU>,
    ri: &Replay<NX, NU>,
) -> Summary {
    let Solved {
        run,
        inv,
        model,
        wall,
        failures,
        ..
    } = solved;
    let limits = model.applied_limits();
    let names = Names {
        states: model.state_names(),
        state_units: model.state_units(),
        inputs: model.input_names(),
        input_units: model.input_units(),
        limits: &limits,
    };
    let mut summary = summarize(
        &case.file.name,
        &names,
        &inv.loops,
        run,
        rs,
        ri,
        case.settings(),
        *wall,
    );
    add_figures::<V, NX, NU>(&mut summary, run);
    add_actuator_states(&mut summary, model, &inv.loops, run);
    let duration = case.file.stop_time - case.file.start_time;
    let mut lacking = authority::at_start(&run.trim, &inv.loops, duration);
    lacking.extend(authority::along_run(model, &inv.loops, run));
    summary
        .warnings
        .extend(authority_warnings(&lacking, &names, &inv.loops));
    if let Some(f) = failures {
        summary
            .figures
            .insert("newton_failed_intervals".into(), *f as f64);
    }
    summary
}

/// [`run_case_with`] for the feedback method: the replays on two threads of their own, each
/// taking the run's inputs as the run publishes them, the stability checks after the run
/// while the replays finish.
#[cfg(not(target_arch = "wasm32"))]
fn run_beside<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
    mut watch_stability: Option<Watch>,
) -> Result<(InverseRun<NX, NU>, Summary), BoxError> {
    use crate::inverse::feed::Hold;
    use crate::inverse::replay::{check_fed, compare, replay_fed};
    /// Ends the feed however the scope is left (a trim that fails, a panic): no replay waits
    /// for a run that will not come.
    struct EndOnDrop<'a, const NX: usize, const NU: usize>(&'a Feed<NX, NU>);
    impl<const NX: usize, const NU: usize> Drop for EndOnDrop<'_, NX, NU> {
        fn drop(&mut self) {
            self.0.end(false);
        }
    }
    let model = V::from_case(case)?;
    let settings = case.settings();
    let feed = Feed::<NX, NU>::default();
    std::thread::scope(|sc| {
        let (m, f) = (&model, &feed);
        let steps = sc.spawn(move || replay_fed(m, f, settings, Hold::Step));
        let intervals = sc.spawn(move || replay_fed(m, f, settings, Hold::Interval));
        let end = EndOnDrop(&feed);
        let solved = solve::<V, NX, NU>(case, false, reborrow(&mut watch_stability), Some(&feed));
        drop(end);
        let unstable = solved
            .as_ref()
            .ok()
            .and_then(|s| first_unstable(&s.inv, &s.samples));
        let join = |h: std::thread::ScopedJoinHandle<'_, _>| {
            h.join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
        };
        let (rs, ri) = (join(steps), join(intervals));
        let solved = solved?;
        if let (Some((analyse, out)), Some((t, h))) = (watch_stability.as_mut(), unstable) {
            out.push(step_warning(case, analyse, t, h));
        }
        let checked = |hold, r: Result<_, crate::error::SimError>| {
            check_fed(&solved.run, hold)
                .and(r)
                .map(|tr| compare(&solved.inv.loops, &solved.run, tr))
        };
        let rs = checked(Hold::Step, rs)?;
        let ri = checked(Hold::Interval, ri)?;
        let summary = summary_of(case, &solved, &rs, &ri);
        Ok((solved.run, summary))
    })
}

/// `a` and `b` at once, `a` on a second thread (a panic in it is raised again here).
#[cfg(not(target_arch = "wasm32"))]
fn beside<A: Send, B>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B) -> (A, B) {
    std::thread::scope(|sc| {
        let handle = sc.spawn(a);
        let second = b();
        match handle.join() {
            Ok(first) => (first, second),
            Err(panic) => std::panic::resume_unwind(panic),
        }
    })
}

/// WebAssembly in a browser has no threads: `a`, then `b`.
#[cfg(target_arch = "wasm32")]
fn beside<A: Send, B>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B) -> (A, B) {
    (a(), b())
}

/// Seconds on a monotonic clock (the wall time of a run).
#[cfg(not(target_arch = "wasm32"))]
fn now_s() -> f64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static ORIGIN: OnceLock<Instant> = OnceLock::new();
    ORIGIN.get_or_init(Instant::now).elapsed().as_secs_f64()
}

/// In a browser, the page's `performance.now()` (wasm32 has no clock of its own): the glue
/// passes it in as `env.invsim_now_ms`.
#[cfg(target_arch = "wasm32")]
fn now_s() -> f64 {
    #[link(wasm_import_module = "env")]
    unsafe extern "C" {
        fn invsim_now_ms() -> f64;
    }
    // SAFETY: an imported function of no arguments returning a number.
    unsafe { invsim_now_ms() * 1e-3 }
}

/// The figures the paper quotes: rise, lateral displacement, propeller change, surface maxima.
fn add_figures<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    s: &mut Summary,
    run: &InverseRun<NX, NU>,
) {
    let f = &mut s.figures;
    let z0 = run.samples[0].x[state::Z];
    let prop = V::PROPELLER;
    let power = V::SHAFT_POWER;
    let fold = |g: &dyn Fn(&Sample<NX, NU>) -> f64| {
        run.samples.iter().map(g).fold(f64::NEG_INFINITY, f64::max)
    };
    f.insert(
        "rise_m".into(),
        z0 - run
            .samples
            .iter()
            .map(|p| p.x[state::Z])
            .fold(f64::INFINITY, f64::min),
    );
    f.insert("max_abs_y_m".into(), fold(&|p| p.x[state::Y].abs()));
    f.insert("max_abs_z_m".into(), fold(&|p| (p.x[state::Z] - z0).abs()));
    f.insert("n0_rpm".into(), run.samples[0].u[prop] * RPM);
    f.insert("max_n_rpm".into(), fold(&|p| p.u[prop]) * RPM);
    f.insert("min_n_rpm".into(), -fold(&|p| -p.u[prop]) * RPM);
    f.insert(
        "max_abs_delta_s_deg".into(),
        fold(&|p| p.u[1].abs()).to_degrees(),
    );
    f.insert(
        "max_abs_delta_r_deg".into(),
        fold(&|p| p.u[0].abs()).to_degrees(),
    );
    f.insert(
        "max_abs_phi_deg".into(),
        fold(&|p| p.x[9].abs()).to_degrees(),
    );
    f.insert(
        "max_abs_psi_deg".into(),
        fold(&|p| p.x[11].abs()).to_degrees(),
    );
    f.insert("max_abs_v_m_s".into(), fold(&|p| p.x[1].abs()));
    let energy: f64 = run
        .samples
        .windows(2)
        .map(|w| 0.5 * (w[0].y[power] + w[1].y[power]) * (w[1].t - w[0].t))
        .sum();
    f.insert("shaft_energy_J".into(), energy);
}

/// For a vehicle whose actuators have states of their own (REMUS 100's lags), the applied
/// positions of the loops' actuators as `<input>_actual` entries beside the commands': their
/// range over the output rows, the limit and the intervals at it (those of the command's
/// entry, which the state at its limit sets).
fn add_actuator_states<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    s: &mut Summary,
    model: &V,
    loops: &[crate::inverse::Loop],
    run: &InverseRun<NX, NU>,
) {
    for l in loops {
        let Some((i, _)) = model.actuator_state(l.actuator) else {
            continue;
        };
        let name = model.state_names()[i];
        let Some(cmd) = s.actuators.get(model.input_names()[l.actuator]) else {
            continue;
        };
        let mut entry = cmd.clone();
        entry.min = run
            .samples
            .iter()
            .map(|p| p.x[i])
            .fold(f64::INFINITY, f64::min);
        entry.max = run
            .samples
            .iter()
            .map(|p| p.x[i])
            .fold(f64::NEG_INFINITY, f64::max);
        entry.min = entry.min.max(-entry.limit);
        entry.max = entry.max.min(entry.limit);
        entry.max_rate = run
            .samples
            .windows(2)
            .filter(|w| w[1].t > w[0].t)
            .map(|w| (w[1].x[i] - w[0].x[i]).abs() / (w[1].t - w[0].t))
            .fold(0.0, f64::max);
        s.actuators.insert(name, entry);
    }
}

/// The linearised closed loop of a case of a built-in vehicle at time `at`: its modes, the
/// largest stable step and gains, and rate gains suggested for `damping`.
pub fn analyse_vehicle_case(case: &Case, at: f64, damping: f64) -> Result<Analysis, BoxError> {
    fn go<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
        case: &Case,
        at: f64,
        damping: f64,
    ) -> Result<Analysis, BoxError> {
        let inv = case.inverter_for::<V, NX, NU>()?;
        let s = stepper_at(&inv, at)?;
        Ok(analyse_for(&inv, &s, at, case.file.step, damping)?)
    }
    match case.file.vehicle {
        Vehicle::NpsAuv2 => go::<AuvModel<f64>, 12, 6>(case, at, damping),
        Vehicle::Remus100 => go::<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>(case, at, damping),
    }
}

/// The warnings to give before running when the linearised closed loop at the start predicts a
/// numerical instability (gains and step; [`run_case_with`] checks the step along the run too:
/// a manoeuvre can leave the stable region later, as paper-5.1a at a 0.02 s step does after
/// 8 s). `analyse`: the `invsim analyse` command for this case and its settings.
pub fn unstable_warnings(case: &Case, analyse: &str) -> Vec<String> {
    match analyse_vehicle_case(case, case.file.start_time, DEFAULT_DAMPING) {
        Ok(an) => unstable_warnings_from(case, analyse, &an),
        Err(_) => Vec::new(),
    }
}

/// [`unstable_warnings`] from the analysis at the start time, made already.
pub fn unstable_warnings_from(case: &Case, analyse: &str, an: &Analysis) -> Vec<String> {
    let step = case.file.step;
    let mut out = Vec::new();
    for (k, g) in an.max_stable_gain.iter().enumerate() {
        let l = &case.file.loops[k];
        if let Some(g) = g
            && *g > 0.0
            && l.gain > *g
        {
            out.push(format!(
                "warning: loop {} ({} -> {}) gain {} is above the largest stable {g:.4e} at step {step} s: expect divergence",
                k + 1,
                l.output,
                l.actuator,
                l.gain,
            ));
        }
    }
    if let Some(h) = an.max_stable_step
        && h < step
    {
        out.push(step_warning(case, analyse, case.file.start_time, h));
    }
    out
}

/// The first sample of the run where the linearised closed loop is unstable for RK4 at the
/// run's step: its time and the largest stable step there.
fn first_unstable<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    inv: &Inverter<V, NX, NU>,
    samples: &[(f64, Stepper<NX, NU>)],
) -> Option<(f64, f64)> {
    let step = inv.settings.step;
    samples
        .iter()
        .find_map(|(t, s)| match unstable_step_at(inv, s, *t, step) {
            Ok(Some(h)) => Some((*t, h)),
            _ => None,
        })
}

/// The closed loop linearised at `t` is unstable for RK4 at the case's step: say when, and how
/// to see why (`analyse`: the command for this case and its settings).
fn step_warning(case: &Case, analyse: &str, t: f64, h: f64) -> String {
    let tt = crate::units::time_text(&t);
    format!(
        "warning: at t = {tt} s the linearised closed loop is unstable for RK4 at step {} s \
         (largest stable step {h:.5} s): expect divergence from about then \
         (`{analyse} --at {tt}` shows the modes; a smaller --step or gain avoids it)",
        case.file.step,
    )
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    /// The CLI's path (replays beside the run, on its inputs as it makes them) and the
    /// explorer's (the run, then both replays): `Err` as its message, the summary without the
    /// wall time, and the warnings.
    fn both_ways(case: &Case) -> [Result<(Summary, Vec<String>), String>; 2] {
        let mut fed_warnings = Vec::new();
        let fed = run_case_with(case, false, Some(("analyse", &mut fed_warnings)))
            .map(|(_, s)| s)
            .map_err(|e| e.to_string());
        let mut warnings = Vec::new();
        let after =
            solve_case::<AuvModel<f64>, 12, 6>(case, false, Some(("analyse", &mut warnings)))
                .and_then(|solved| verify_case(case, &solved, Some(("analyse", &mut warnings))))
                .map_err(|e| e.to_string());
        let strip = |r: Result<Summary, String>, w: Vec<String>| {
            r.map(|mut s| {
                s.wall_time_s = 0.0;
                (s, w)
            })
        };
        [strip(fed, fed_warnings), strip(after, warnings)]
    }

    #[test]
    fn replays_beside_the_run_give_the_numbers_of_replays_after_it() {
        // A run with an actuator at its limit (5.1b's stern plane from 4.6 s), and one whose
        // references step (4.1's pitch-rate step at 50 s).
        for (name, stop) in [("paper-5.1b", 20.0), ("paper-4.1", 55.0)] {
            let mut case = Case::load(name).unwrap();
            case.file.stop_time = stop;
            let [fed, after] = both_ways(&case);
            let (summary, _) = fed.as_ref().unwrap();
            assert!(summary.replay_step.values().all(|r| r.max_vs_inverse > 0.0));
            assert_eq!(fed, after, "{name}");
        }
    }

    #[test]
    fn a_run_that_fails_ends_its_replays_and_gives_the_same_error() {
        // Divergence at 0.19 s (the replays have started on its first rows), and a setting
        // refused before the first step (they never start).
        let mut diverges = Case::load("paper-4.1").unwrap();
        diverges.file.initial.insert("u".into(), 50.0);
        let mut refused = Case::load("paper-4.1").unwrap();
        refused.file.step = 0.3;
        for (case, says) in [
            (diverges, "became unstable at t = 0.19 s"),
            (refused, "step 0.3"),
        ] {
            let [fed, after] = both_ways(&case);
            let e = fed.as_ref().unwrap_err();
            assert!(e.contains(says), "{e}");
            assert_eq!(fed, after);
        }
    }
}
