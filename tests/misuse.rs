//! The misuse matrix: every FMI 2.0 function of both FMUs in every state of the standard's state
//! machine, and every kind of bad argument, through the exported C functions. Legal calls must
//! succeed; illegal ones must return fmi2Error, log why and change nothing (the serialized FMU
//! state before and after is compared byte for byte). The expectations are the standard's table
//! (docs/fmi2.md), written out here independently of the FMU's own masks. The outcomes are
//! written to tests/misuse-matrix.md; the test fails if that committed table is out of date
//! (regenerate with INVSIM_BLESS=1 cargo test --test misuse).

use invsim::fmi::variables::{Causality, Initial, VarDef, VarType, Variability};
use invsim::fmi2::abi::*;

use std::ffi::{CString, c_char, c_int, c_void};
use std::fmt::Write as _;
use std::ptr;
use std::sync::Mutex;

mod common;
use common::*;

#[derive(Clone, Copy, PartialEq, Debug)]
enum St {
    Instantiated,
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

const STATES: [St; 6] = [
    St::Instantiated,
    St::Initialization,
    St::StepComplete,
    St::StepFailed,
    St::Terminated,
    St::Error,
];

/// An instance brought into state `s` by legal calls.
fn reach(kind: Kind, s: St) -> Fmu {
    let f = Fmu::new(kind);
    match s {
        St::Instantiated => {}
        St::Initialization => f.init(),
        St::StepComplete | St::Terminated => {
            f.init();
            assert_eq!(f.exit(), OK);
            if s == St::Terminated {
                assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
            }
        }
        St::StepFailed => {
            // A numerical fault: an unstable loop (inverse), a pitch past 90 deg (forward).
            // (REMUS 100's commands are bounded and its pitch is restored: an internal step too
            // long for its speed loop makes the fault.)
            match kind {
                Kind::Forward | Kind::Remus => {
                    assert_eq!(f.set_real("theta", 88.5f64.to_radians()), OK);
                    assert_eq!(f.set_real("q", 0.2), OK);
                }
                Kind::RemusInverse => assert_eq!(f.set_real("step", 0.05), OK),
                Kind::Inverse | Kind::Popup => assert_eq!(f.set_real("loop3_gain", 1e6), OK),
            }
            f.init();
            assert_eq!(f.exit(), OK);
            assert_eq!(f.step(0.0, 5.0), DISCARD, "{:?}", f.messages());
        }
        St::Error => {
            // Set-up fails on an impossible parameter: the instance is in the error state.
            match kind {
                Kind::Remus | Kind::RemusInverse => assert_eq!(f.set_real("diam", 0.0), OK),
                _ => assert_eq!(f.set_real("m", 0.0), OK),
            }
            f.init();
            assert_eq!(f.exit(), ERROR);
        }
    }
    f.clear();
    f
}

/// Whether the standard allows `function` in state `s` (docs/fmi2.md, FMI 2.0 section 4.2.4).
fn legal(function: &str, s: St) -> bool {
    use St::*;
    if ME_FUNCTIONS.contains(&function) {
        return false;
    }
    match function {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => true,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => s == Instantiated,
        "fmi2ExitInitializationMode" => s == Initialization,
        "fmi2Terminate" => matches!(s, StepComplete | StepFailed),
        "fmi2GetDirectionalDerivative" => s != Instantiated,
        "fmi2SetRealInputDerivatives" => matches!(s, Instantiated | Initialization | StepComplete),
        "fmi2GetRealOutputDerivatives" => {
            matches!(s, StepComplete | StepFailed | Terminated | Error)
        }
        "fmi2DoStep" => s == StepComplete,
        "fmi2CancelStep" => false, // stepInProgress only, never entered (synchronous DoStep)
        f if f.ends_with("Status") => matches!(s, StepComplete | StepFailed | Terminated),
        f if f.starts_with("fmi2Get") => s != Instantiated,
        f if f.starts_with("fmi2Set") => matches!(s, Instantiated | Initialization | StepComplete),
        f => panic!("no rule for {f}"),
    }
}

/// Whether variable `v` may be set in state `s` (the Set* row of the table).
fn settable(v: &VarDef, s: St) -> bool {
    let input = v.causality == Causality::Input;
    match s {
        St::Instantiated => input || v.initial == Some(Initial::Exact),
        St::Initialization => input || v.initial == Some(Initial::Exact),
        St::StepComplete => {
            input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        }
        _ => false,
    }
}

/// The Model Exchange functions: an instance made for Co-Simulation refuses every one, in every
/// state, with a message saying so.
const ME_FUNCTIONS: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// The 30 other functions that take an instance, each called with valid arguments.
const FUNCTIONS: [&str; 30] = [
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Call `function` on `f` with valid arguments; `state` is a state made by the same instance.
unsafe fn call(f: &Fmu, function: &str, state: *mut c_void, bytes: &[u8]) -> i32 {
    let k = f.kind;
    let c = f.c;
    let vars = k.vars();
    let one = |ty: &str, set: bool| -> (Vec<u32>, usize) {
        match k.probe(ty, set) {
            Some(vr) => (vec![vr], 1),
            None => (vec![], 0),
        }
    };
    unsafe {
        match function {
            "fmi2SetDebugLogging" => {
                let cat = CString::new("logStatusError").unwrap();
                fmi2SetDebugLogging(c, 1, 1, [cat.as_ptr()].as_ptr())
            }
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 100.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => {
                let (vr, n) = one("Real", false);
                let mut v = [0.0];
                fmi2GetReal(c, vr.as_ptr(), n, v.as_mut_ptr())
            }
            "fmi2GetInteger" => {
                let (vr, n) = one("Integer", false);
                let mut v = [0];
                fmi2GetInteger(c, vr.as_ptr(), n, v.as_mut_ptr())
            }
            "fmi2GetBoolean" => {
                let (vr, n) = one("Boolean", false);
                let mut v = [0];
                fmi2GetBoolean(c, vr.as_ptr(), n, v.as_mut_ptr())
            }
            "fmi2GetString" => {
                let (vr, n) = one("String", false);
                let mut v = [ptr::null()];
                fmi2GetString(c, vr.as_ptr(), n, v.as_mut_ptr())
            }
            "fmi2SetReal" => {
                // An input (settable in the most states), else a parameter; its start value.
                let (vr, n) = one("Real", true);
                let v = vr.first().map_or(0.0, |&i| vars[i as usize].start.real());
                fmi2SetReal(c, vr.as_ptr(), n, [v].as_ptr())
            }
            "fmi2SetInteger" => {
                let (vr, n) = one("Integer", true);
                let v = vr.first().map_or(0, |&i| vars[i as usize].start.integer());
                fmi2SetInteger(c, vr.as_ptr(), n, [v].as_ptr())
            }
            "fmi2SetBoolean" => {
                let (vr, n) = one("Boolean", true);
                let v = vr
                    .first()
                    .map_or(0, |&i| i32::from(vars[i as usize].start.boolean()));
                fmi2SetBoolean(c, vr.as_ptr(), n, [v].as_ptr())
            }
            "fmi2SetString" => {
                let (vr, n) = one("String", true);
                let v = vr.first().map_or(String::new(), |&i| {
                    vars[i as usize].start.text().to_string()
                });
                let s = CString::new(v).unwrap();
                fmi2SetString(c, vr.as_ptr(), n, [s.as_ptr()].as_ptr())
            }
            "fmi2GetFMUstate" => {
                let mut st: *mut c_void = ptr::null_mut();
                let r = fmi2GetFMUstate(c, &mut st);
                fmi2FreeFMUstate(c, &mut st);
                r
            }
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, state),
            "fmi2FreeFMUstate" => {
                let mut st: *mut c_void = ptr::null_mut();
                fmi2GetFMUstate(c, &mut st);
                fmi2FreeFMUstate(c, &mut st)
            }
            "fmi2SerializedFMUstateSize" => {
                let mut n = 0;
                fmi2SerializedFMUstateSize(c, state, &mut n)
            }
            "fmi2SerializeFMUstate" => {
                let mut b = vec![0u8; bytes.len()];
                fmi2SerializeFMUstate(c, state, b.as_mut_ptr(), b.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let mut st: *mut c_void = ptr::null_mut();
                let r = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), bytes.len(), &mut st);
                fmi2FreeFMUstate(c, &mut st);
                r
            }
            "fmi2GetDirectionalDerivative" => {
                let out = vars
                    .iter()
                    .position(|v| v.causality == Causality::Output)
                    .unwrap();
                let inp = vars
                    .iter()
                    .position(|v| v.causality == Causality::Input)
                    .unwrap();
                let mut d = [0.0];
                fmi2GetDirectionalDerivative(
                    c,
                    [out as u32].as_ptr(),
                    1,
                    [inp as u32].as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    d.as_mut_ptr(),
                )
            }
            "fmi2SetRealInputDerivatives" => {
                let inp = vars
                    .iter()
                    .position(|v| v.causality == Causality::Input)
                    .unwrap();
                fmi2SetRealInputDerivatives(
                    c,
                    [inp as u32].as_ptr(),
                    1,
                    [1].as_ptr(),
                    [0.0].as_ptr(),
                )
            }
            "fmi2GetRealOutputDerivatives" => {
                let out = if k.forward() { k.vr("u") } else { k.vr("n") };
                let mut d = [0.0];
                fmi2GetRealOutputDerivatives(c, [out].as_ptr(), 1, [1].as_ptr(), d.as_mut_ptr())
            }
            "fmi2DoStep" => {
                let mut t = 0.0;
                // The instance's own time: fmi2LastSuccessfulTime where it is legal, else 0.
                fmi2GetRealStatus(c, 2, &mut t);
                fmi2DoStep(c, t, 0.1, 1)
            }
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => {
                let mut v = 0;
                fmi2GetStatus(c, 0, &mut v)
            }
            "fmi2GetRealStatus" => {
                let mut v = 0.0;
                fmi2GetRealStatus(c, 2, &mut v)
            }
            "fmi2GetIntegerStatus" => {
                let mut v = 0;
                fmi2GetIntegerStatus(c, 1, &mut v)
            }
            "fmi2GetBooleanStatus" => {
                let mut v = 0;
                fmi2GetBooleanStatus(c, 3, &mut v)
            }
            "fmi2GetStringStatus" => {
                let mut v = ptr::null();
                fmi2GetStringStatus(c, 1, &mut v)
            }
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => {
                let mut e = EventInfoC {
                    new_discrete_states_needed: 0,
                    terminate_simulation: 0,
                    nominals_of_continuous_states_changed: 0,
                    values_of_continuous_states_changed: 0,
                    next_event_time_defined: 0,
                    next_event_time: 0.0,
                };
                fmi2NewDiscreteStates(c, &mut e)
            }
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                let (mut e, mut t) = (0, 0);
                fmi2CompletedIntegratorStep(c, 1, &mut e, &mut t)
            }
            "fmi2SetTime" => fmi2SetTime(c, 0.0),
            "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, [0.0; 12].as_ptr(), 12),
            "fmi2GetDerivatives" => {
                let mut d = [0.0; 12];
                fmi2GetDerivatives(c, d.as_mut_ptr(), 12)
            }
            "fmi2GetEventIndicators" => fmi2GetEventIndicators(c, ptr::null_mut(), 0),
            "fmi2GetContinuousStates" => {
                let mut x = [0.0; 12];
                fmi2GetContinuousStates(c, x.as_mut_ptr(), 12)
            }
            "fmi2GetNominalsOfContinuousStates" => {
                let mut x = [0.0; 12];
                fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), 12)
            }
            f => panic!("unknown function {f}"),
        }
    }
}

/// What a legal call returns when it is legal in the state: OK, except where the FMU lacks the
/// capability or the standard prescribes another status.
fn legal_outcome(kind: Kind, function: &str, s: St) -> (i32, &'static str) {
    let vars = kind.vars();
    let probe_settable = |ty: &str| {
        kind.probe(ty, true)
            .is_none_or(|vr| settable(&vars[vr as usize], s))
    };
    match function {
        "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => {
            (DISCARD, "is not available")
        }
        "fmi2GetDirectionalDerivative" if kind.forward() => (ERROR, "not provided"),
        "fmi2GetRealOutputDerivatives" if kind.forward() => (ERROR, "no output derivatives"),
        // In the error state set-up failed: there is no model to differentiate.
        "fmi2GetDirectionalDerivative" | "fmi2GetRealOutputDerivatives" if s == St::Error => {
            (ERROR, "not set up")
        }
        "fmi2SetReal" if !probe_settable("Real") => (ERROR, "cannot be set"),
        "fmi2SetInteger" if !probe_settable("Integer") => (ERROR, "cannot be set"),
        "fmi2SetString" if !probe_settable("String") => (ERROR, "cannot be set"),
        "fmi2SetBoolean" if !probe_settable("Boolean") => (ERROR, "cannot be set"),
        _ => (OK, ""),
    }
}

/// The matrix for one FMU: asserts every cell and returns its table.
fn matrix(kind: Kind) -> String {
    let mut table = format!(
        "\n## {}: every function in every state\n\n| function | {} |\n|---|{}\n",
        kind.name(),
        STATES.map(|s| format!("{s:?}")).join(" | "),
        "---|".repeat(STATES.len())
    );
    let mut failures = Vec::new();
    for function in FUNCTIONS.into_iter().chain(ME_FUNCTIONS) {
        let mut row = format!("| {function} |");
        for s in STATES {
            let f = reach(kind, s);
            // A state and its bytes made by this instance in this state, for the state functions.
            let mut st: *mut c_void = ptr::null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut st) }, OK);
            let bytes = f.bytes();
            f.clear();
            let before = f.bytes();
            f.clear();
            let got = unsafe { call(&f, function, st, &bytes) };
            let msgs = f.messages();
            let after = f.bytes();
            unsafe { fmi2FreeFMUstate(f.c, &mut st) };
            let cell = if legal(function, s) {
                let (want, why) = legal_outcome(kind, function, s);
                if got != want {
                    failures.push(format!(
                        "{function} in {s:?}: legal, expected {} got {} ({msgs:?})",
                        status_name(want),
                        status_name(got)
                    ));
                }
                if want != OK && !msgs.iter().any(|(_, m)| m.contains(why)) {
                    failures.push(format!(
                        "{function} in {s:?}: no log with '{why}': {msgs:?}"
                    ));
                }
                if want == OK {
                    "OK".to_string()
                } else {
                    format!("{} ({why})", status_name(got))
                }
            } else {
                let wanted = if ME_FUNCTIONS.contains(&function) {
                    format!("{function}: this instance was instantiated for Co-Simulation")
                } else {
                    format!("illegal call sequence: {function} in state")
                };
                if got != ERROR {
                    failures.push(format!(
                        "{function} in {s:?}: illegal, returned {}",
                        status_name(got)
                    ));
                }
                if !msgs
                    .iter()
                    .any(|(st, m)| *st == ERROR && m.contains(&wanted))
                {
                    failures.push(format!("{function} in {s:?}: no '{wanted}' log: {msgs:?}"));
                }
                if before != after {
                    failures.push(format!(
                        "{function} in {s:?}: an illegal call changed the instance"
                    ));
                }
                "illegal: Error".to_string()
            };
            write!(row, " {cell} |").unwrap();
        }
        table.push_str(&row);
        table.push('\n');
    }
    // FreeInstance is legal in every state: each frees its instance.
    let mut row = "| fmi2FreeInstance |".to_string();
    for s in STATES {
        let f = reach(kind, s);
        let live = live_instances();
        unsafe { fmi2FreeInstance(f.c) };
        // Freed twice (when `f` drops): ignored, not a crash.
        assert!(live_instances() < live || live_instances() == 0);
        row.push_str(" OK |");
    }
    table.push_str(&row);
    table.push('\n');
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    table
}

/// A log line without what changes from run to run or build to build: addresses and GUIDs.
fn scrub(m: &str) -> String {
    let mut out = String::new();
    let mut rest = m;
    while let Some(i) = rest.find(['{', '0']) {
        out.push_str(&rest[..i]);
        let r = &rest[i..];
        if let Some(hex) = r.strip_prefix("0x") {
            let n = hex.chars().take_while(char::is_ascii_hexdigit).count();
            if n > 0 {
                out.push_str("0x...");
                rest = &hex[n..];
                continue;
            }
        }
        if r.starts_with('{') && r.len() >= 38 && r.as_bytes()[37] == b'}' {
            out.push_str("{GUID}");
            rest = &r[38..];
            continue;
        }
        out.push_str(&r[..1]);
        rest = &r[1..];
    }
    out.push_str(rest);
    out
}

/// One line of the argument-misuse table.
struct Case {
    what: String,
    want: i32,
    got: i32,
    log: String,
}

fn check_case(
    cases: &mut Vec<Case>,
    what: &str,
    want: i32,
    got: i32,
    f: Option<&Fmu>,
    needle: &str,
) {
    let msgs = f.map(|f| f.messages()).unwrap_or_default();
    let log = msgs.last().map(|(_, m)| m.clone()).unwrap_or_default();
    assert_eq!(got, want, "{what}: {msgs:?}");
    if !needle.is_empty() {
        assert!(
            msgs.iter().any(|(_, m)| m.contains(needle)),
            "{what}: no log containing '{needle}': {msgs:?}"
        );
    }
    if let Some(f) = f {
        f.clear();
    }
    cases.push(Case {
        what: what.to_string(),
        want,
        got,
        log: scrub(&log).chars().take(110).collect(),
    });
}

fn misuse_cases(kind: Kind) -> String {
    let mut cases = Vec::new();
    let vars = kind.vars();
    unsafe {
        // NULL, freed and foreign instance pointers.
        check_case(
            &mut cases,
            "NULL component to fmi2DoStep",
            ERROR,
            fmi2DoStep(ptr::null_mut(), 0.0, 0.1, 1),
            None,
            "",
        );
        let mut v = [0.0];
        check_case(
            &mut cases,
            "NULL component to fmi2GetReal",
            ERROR,
            fmi2GetReal(ptr::null_mut(), [0].as_ptr(), 1, v.as_mut_ptr()),
            None,
            "",
        );
        let freed = Fmu::new(kind);
        let c = freed.c;
        fmi2FreeInstance(c);
        check_case(
            &mut cases,
            "freed component to fmi2DoStep",
            ERROR,
            fmi2DoStep(c, 0.0, 0.1, 1),
            None,
            "",
        );
        check_case(
            &mut cases,
            "freed component to fmi2Terminate",
            ERROR,
            fmi2Terminate(c),
            None,
            "",
        );
        fmi2FreeInstance(c); // twice: ignored
        let mut junk = [7u64; 64];
        let foreign = junk.as_mut_ptr() as *mut c_void;
        check_case(
            &mut cases,
            "foreign pointer as component to fmi2Reset",
            ERROR,
            fmi2Reset(foreign),
            None,
            "",
        );
        std::mem::forget(freed); // already freed above

        // Instantiation arguments.
        let log = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&*log);
        let guid = CString::new(kind.guid()).unwrap();
        let name = CString::new("x").unwrap();
        let empty = CString::new("").unwrap();
        let inst = |n: *const c_char, ty: c_int, g: *const c_char, res: *const c_char| {
            let c = fmi2Instantiate(n, ty, g, res, &cb, 0, 0);
            let ok = !c.is_null();
            fmi2FreeInstance(c);
            let m = log
                .lock()
                .unwrap()
                .last()
                .map(|x: &(i32, String)| x.1.clone())
                .unwrap_or_default();
            log.lock().unwrap().clear();
            (if ok { OK } else { ERROR }, m)
        };
        let bad_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let http = CString::new("http://example.com/resources").unwrap();
        let badpct = CString::new("file:///tmp/%zz").unwrap();
        let good = kind
            .resources()
            .unwrap_or_else(|| CString::new("file:///tmp").unwrap());
        // An inverse FMU exported for a case needs its resources (resources/case.json).
        let (null_res, null_needle) = match kind {
            Kind::Inverse | Kind::RemusInverse => (ERROR, "do not belong together"),
            _ => (OK, ""),
        };
        // NpsAuv offers Model Exchange; an inverse FMU does not.
        let (me_what, me_res, me_needle) = match kind {
            Kind::Forward | Kind::Remus => {
                ("fmi2Instantiate as Model Exchange: an instance", OK, "")
            }
            _ => (
                "fmi2Instantiate as Model Exchange: NULL",
                ERROR,
                "Co-Simulation only",
            ),
        };
        for (what, n, ty, g, r, want, needle) in [
            (
                "fmi2Instantiate with a wrong GUID: NULL",
                name.as_ptr(),
                1,
                bad_guid.as_ptr(),
                ptr::null(),
                ERROR,
                "matches neither",
            ),
            (
                "fmi2Instantiate with a NULL GUID: NULL",
                name.as_ptr(),
                1,
                ptr::null(),
                ptr::null(),
                ERROR,
                "fmuGUID is NULL",
            ),
            (
                "fmi2Instantiate with a NULL instance name: NULL",
                ptr::null(),
                1,
                guid.as_ptr(),
                ptr::null(),
                ERROR,
                "instanceName is empty or NULL",
            ),
            (
                "fmi2Instantiate with an empty instance name: NULL",
                empty.as_ptr(),
                1,
                guid.as_ptr(),
                ptr::null(),
                ERROR,
                "instanceName is empty or NULL",
            ),
            (
                me_what,
                name.as_ptr(),
                0,
                guid.as_ptr(),
                ptr::null(),
                me_res,
                me_needle,
            ),
            (
                "fmi2Instantiate with a non-file resource URI: NULL",
                name.as_ptr(),
                1,
                guid.as_ptr(),
                http.as_ptr(),
                ERROR,
                "is not a file URI",
            ),
            (
                "fmi2Instantiate with an unparseable resource URI: NULL",
                name.as_ptr(),
                1,
                guid.as_ptr(),
                badpct.as_ptr(),
                ERROR,
                "is not a file URI",
            ),
            (
                "fmi2Instantiate with its resources folder: an instance",
                name.as_ptr(),
                1,
                guid.as_ptr(),
                good.as_ptr(),
                OK,
                "",
            ),
            (
                "fmi2Instantiate with a NULL resource URI: the forward FMU runs, the inverse FMU refuses (its case is in its resources)",
                name.as_ptr(),
                1,
                guid.as_ptr(),
                ptr::null(),
                null_res,
                null_needle,
            ),
        ] {
            let (got, m) = inst(n, ty, g, r);
            assert_eq!(got, want, "{what}: {m}");
            assert!(m.contains(needle), "{what}: log '{m}' lacks '{needle}'");
            cases.push(Case {
                what: what.into(),
                want,
                got,
                log: scrub(&m).chars().take(110).collect(),
            });
        }

        // Arrays and value references.
        let f = reach(kind, St::StepComplete);
        let c = f.c;
        let mut out = [0.0];
        let mut iout = [0];
        check_case(
            &mut cases,
            "fmi2GetReal with NULL arrays and nvr = 1",
            ERROR,
            fmi2GetReal(c, ptr::null(), 1, ptr::null_mut()),
            Some(&f),
            "is NULL",
        );
        check_case(
            &mut cases,
            "fmi2SetReal with NULL arrays and nvr = 1",
            ERROR,
            fmi2SetReal(c, ptr::null(), 1, ptr::null()),
            Some(&f),
            "is NULL",
        );
        check_case(
            &mut cases,
            "fmi2GetString with NULL arrays and nvr = 1",
            ERROR,
            fmi2GetString(c, ptr::null(), 1, ptr::null_mut()),
            Some(&f),
            "is NULL",
        );
        check_case(
            &mut cases,
            "fmi2SetString with a NULL string",
            ERROR,
            fmi2SetString(c, [0].as_ptr(), 1, [ptr::null()].as_ptr()),
            Some(&f),
            "is NULL",
        );
        check_case(
            &mut cases,
            "fmi2GetDirectionalDerivative with NULL arrays",
            ERROR,
            fmi2GetDirectionalDerivative(
                c,
                ptr::null(),
                1,
                ptr::null(),
                1,
                ptr::null(),
                ptr::null_mut(),
            ),
            Some(&f),
            "",
        );
        check_case(
            &mut cases,
            "fmi2GetRealOutputDerivatives with NULL arrays",
            ERROR,
            fmi2GetRealOutputDerivatives(c, ptr::null(), 1, ptr::null(), ptr::null_mut()),
            Some(&f),
            "is NULL",
        );
        check_case(
            &mut cases,
            "fmi2SetRealInputDerivatives with NULL arrays",
            ERROR,
            fmi2SetRealInputDerivatives(c, ptr::null(), 1, ptr::null(), ptr::null()),
            Some(&f),
            "is NULL",
        );
        check_case(
            &mut cases,
            "fmi2GetRealStatus with a NULL value",
            ERROR,
            fmi2GetRealStatus(c, 2, ptr::null_mut()),
            Some(&f),
            "is NULL",
        );
        check_case(
            &mut cases,
            "fmi2SetDebugLogging with NULL categories and n = 1",
            ERROR,
            fmi2SetDebugLogging(c, 1, 1, ptr::null()),
            Some(&f),
            "is NULL",
        );
        let unknown = CString::new("logNothing").unwrap();
        check_case(
            &mut cases,
            "fmi2SetDebugLogging with an unknown category",
            ERROR,
            fmi2SetDebugLogging(c, 1, 1, [unknown.as_ptr()].as_ptr()),
            Some(&f),
            "unknown log category",
        );
        for (what, r) in [
            (
                "fmi2GetReal with nvr = 0 and NULL arrays",
                fmi2GetReal(c, ptr::null(), 0, ptr::null_mut()),
            ),
            (
                "fmi2SetReal with nvr = 0 and NULL arrays",
                fmi2SetReal(c, ptr::null(), 0, ptr::null()),
            ),
            (
                "fmi2GetInteger with nvr = 0 and NULL arrays",
                fmi2GetInteger(c, ptr::null(), 0, ptr::null_mut()),
            ),
            (
                "fmi2SetBoolean with nvr = 0 and NULL arrays",
                fmi2SetBoolean(c, ptr::null(), 0, ptr::null()),
            ),
            (
                "fmi2GetString with nvr = 0 and NULL arrays",
                fmi2GetString(c, ptr::null(), 0, ptr::null_mut()),
            ),
        ] {
            check_case(&mut cases, what, OK, r, Some(&f), "");
        }
        let n_vars = vars.len() as u32;
        check_case(
            &mut cases,
            "fmi2GetReal of an unknown value reference",
            ERROR,
            fmi2GetReal(c, [n_vars].as_ptr(), 1, out.as_mut_ptr()),
            Some(&f),
            "unknown value reference",
        );
        check_case(
            &mut cases,
            "fmi2SetReal of value reference 4294967295",
            ERROR,
            fmi2SetReal(c, [u32::MAX].as_ptr(), 1, [1.0].as_ptr()),
            Some(&f),
            "unknown value reference",
        );
        let real_vr = kind.probe("Real", false).unwrap();
        check_case(
            &mut cases,
            "fmi2GetInteger of a Real variable (wrong type)",
            ERROR,
            fmi2GetInteger(c, [real_vr].as_ptr(), 1, iout.as_mut_ptr()),
            Some(&f),
            "of type",
        );
        check_case(
            &mut cases,
            "fmi2GetBoolean of a Real variable (wrong type)",
            ERROR,
            fmi2GetBoolean(c, [real_vr].as_ptr(), 1, iout.as_mut_ptr()),
            Some(&f),
            "of type",
        );
        let fixed = vars
            .iter()
            .position(|v| {
                v.causality == Causality::Parameter
                    && v.variability == Variability::Fixed
                    && v.ty == VarType::Real
            })
            .unwrap() as u32;
        let before = f.bytes();
        check_case(
            &mut cases,
            "fmi2SetReal of a fixed parameter after initialisation",
            ERROR,
            fmi2SetReal(c, [fixed].as_ptr(), 1, [1.0].as_ptr()),
            Some(&f),
            "cannot be set in state",
        );
        let output = vars
            .iter()
            .position(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .unwrap() as u32;
        check_case(
            &mut cases,
            "fmi2SetReal of an output after initialisation",
            ERROR,
            fmi2SetReal(c, [output].as_ptr(), 1, [1.0].as_ptr()),
            Some(&f),
            "cannot be set in state",
        );
        // (REMUS 100's FMUs have no enumeration.)
        let fresh = Fmu::new(kind);
        if let Some(enum_vr) = vars
            .iter()
            .position(|v| matches!(v.ty, VarType::Enumeration(_)))
        {
            check_case(
                &mut cases,
                "fmi2SetInteger of an enumeration to an item it lacks (0)",
                ERROR,
                fmi2SetInteger(fresh.c, [enum_vr as u32].as_ptr(), 1, [0].as_ptr()),
                Some(&fresh),
                "expected an item",
            );
        }
        assert_eq!(before, f.bytes(), "refused Set calls changed the instance");

        // Non-finite values to every Real input and parameter: refused, value unchanged.
        let mut refused = 0;
        for (i, v) in vars.iter().enumerate() {
            if v.ty != VarType::Real
                || !matches!(v.causality, Causality::Input | Causality::Parameter)
            {
                continue;
            }
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                assert_eq!(
                    fmi2SetReal(fresh.c, [i as u32].as_ptr(), 1, [x].as_ptr()),
                    ERROR,
                    "{} = {x}",
                    v.name
                );
                assert!(
                    fresh
                        .messages()
                        .iter()
                        .any(|(_, m)| m.contains("expected a finite number"))
                );
                fresh.clear();
                refused += 1;
            }
        }
        fresh.init();
        assert_eq!(
            fresh.exit(),
            OK,
            "after the refused values the start values still hold"
        );
        cases.push(Case {
            what: format!(
                "NaN, +Inf and -Inf to each of the {} Real inputs and parameters",
                refused / 3
            ),
            want: ERROR,
            got: ERROR,
            log: "NAME = NaN refused: expected a finite number (each one)".into(),
        });

        // Communication steps.
        let before = f.bytes();
        check_case(
            &mut cases,
            "fmi2DoStep with h = 0",
            ERROR,
            f.step(0.0, 0.0),
            Some(&f),
            "must be finite and > 0",
        );
        check_case(
            &mut cases,
            "fmi2DoStep with h = -0.1",
            ERROR,
            f.step(0.0, -0.1),
            Some(&f),
            "must be finite and > 0",
        );
        check_case(
            &mut cases,
            "fmi2DoStep with h = NaN",
            ERROR,
            f.step(0.0, f64::NAN),
            Some(&f),
            "must be finite and > 0",
        );
        check_case(
            &mut cases,
            "fmi2DoStep at the wrong time (t = 5 at 0)",
            ERROR,
            f.step(5.0, 0.1),
            Some(&f),
            "is not the FMU's time",
        );
        check_case(
            &mut cases,
            "fmi2DoStep past stopTime (100 s)",
            ERROR,
            f.step(0.0, 100.5),
            Some(&f),
            "past the stop time",
        );
        assert_eq!(before, f.bytes(), "refused steps changed the instance");
        let long = reach(kind, St::Instantiated);
        assert_eq!(fmi2SetupExperiment(long.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(long.c), OK);
        assert_eq!(long.exit(), OK);
        long.clear();
        let before = long.bytes();
        check_case(
            &mut cases,
            "fmi2DoStep of 1e6 s (no stop time)",
            ERROR,
            long.step(0.0, 1e6),
            Some(&long),
            "internal steps",
        );
        assert_eq!(before, long.bytes());
        check_case(
            &mut cases,
            "fmi2DoStep of 0.1 s after the refused 1e6 s step",
            OK,
            long.step(0.0, 0.1),
            Some(&long),
            "",
        );

        // FMU states: foreign, freed, unknown, truncated and corrupted.
        let other = reach(
            if kind == Kind::Inverse {
                Kind::Forward
            } else {
                Kind::Inverse
            },
            St::StepComplete,
        );
        let mut foreign_state: *mut c_void = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(other.c, &mut foreign_state), OK);
        let foreign_bytes = other.bytes();
        check_case(
            &mut cases,
            "fmi2SetFMUstate with a state of the other FMU",
            ERROR,
            fmi2SetFMUstate(c, foreign_state),
            Some(&f),
            "belongs to another FMU",
        );
        let mut n = 0;
        check_case(
            &mut cases,
            "fmi2SerializedFMUstateSize of the other FMU's state",
            ERROR,
            fmi2SerializedFMUstateSize(c, foreign_state, &mut n),
            Some(&f),
            "belongs to another FMU",
        );
        fmi2FreeFMUstate(other.c, &mut foreign_state);
        let mut st: *mut c_void = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut st), OK);
        let dangling = st;
        assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
        assert!(st.is_null(), "fmi2FreeFMUstate sets the state to NULL");
        check_case(
            &mut cases,
            "fmi2SetFMUstate with a freed state",
            ERROR,
            fmi2SetFMUstate(c, dangling),
            Some(&f),
            "has been freed",
        );
        let mut again = dangling;
        check_case(
            &mut cases,
            "fmi2FreeFMUstate of a freed state",
            ERROR,
            fmi2FreeFMUstate(c, &mut again),
            Some(&f),
            "has been freed",
        );
        let mut over = dangling;
        check_case(
            &mut cases,
            "fmi2GetFMUstate into a freed state",
            ERROR,
            fmi2GetFMUstate(c, &mut over),
            Some(&f),
            "has been freed",
        );
        check_case(
            &mut cases,
            "fmi2SetFMUstate with a pointer not made by the FMU",
            ERROR,
            fmi2SetFMUstate(c, foreign),
            Some(&f),
            "not made by this FMU",
        );
        check_case(
            &mut cases,
            "fmi2SetFMUstate with NULL",
            ERROR,
            fmi2SetFMUstate(c, ptr::null_mut()),
            Some(&f),
            "NULL",
        );
        let mut n = 0;
        check_case(
            &mut cases,
            "fmi2SerializedFMUstateSize of a freed state",
            ERROR,
            fmi2SerializedFMUstateSize(c, dangling, &mut n),
            Some(&f),
            "has been freed",
        );
        let mut buf = vec![0u8; 64];
        check_case(
            &mut cases,
            "fmi2SerializeFMUstate of a freed state",
            ERROR,
            fmi2SerializeFMUstate(c, dangling, buf.as_mut_ptr(), buf.len()),
            Some(&f),
            "has been freed",
        );
        let mut nul = st;
        check_case(
            &mut cases,
            "fmi2FreeFMUstate of NULL: nothing to do",
            OK,
            fmi2FreeFMUstate(c, &mut nul),
            Some(&f),
            "",
        );
        let good = f.bytes();
        let mut out_state: *mut c_void = ptr::null_mut();
        check_case(
            &mut cases,
            "fmi2DeSerializeFMUstate of the other FMU's bytes",
            ERROR,
            fmi2DeSerializeFMUstate(
                c,
                foreign_bytes.as_ptr(),
                foreign_bytes.len(),
                &mut out_state,
            ),
            Some(&f),
            "",
        );
        for len in 0..good.len() {
            assert_eq!(
                fmi2DeSerializeFMUstate(c, good.as_ptr(), len, &mut out_state),
                ERROR,
                "truncated to {len}"
            );
            assert!(out_state.is_null());
        }
        cases.push(Case {
            what: format!(
                "fmi2DeSerializeFMUstate of the state truncated to each of 0..{} bytes",
                good.len()
            ),
            want: ERROR,
            got: ERROR,
            log: f
                .messages()
                .last()
                .map(|m| scrub(&m.1).chars().take(110).collect())
                .unwrap_or_default(),
        });
        f.clear();
        let mut flipped = 0;
        for i in 0..good.len() {
            for bit in [0x01u8, 0x80] {
                let mut b = good.clone();
                b[i] ^= bit;
                assert_eq!(
                    fmi2DeSerializeFMUstate(c, b.as_ptr(), b.len(), &mut out_state),
                    ERROR,
                    "byte {i} ^ {bit:#x}"
                );
                flipped += 1;
            }
        }
        cases.push(Case {
            what: format!("fmi2DeSerializeFMUstate with one bit flipped ({flipped} corruptions: bits 0 and 7 of each byte)"),
            want: ERROR,
            got: ERROR,
            log: f.messages().last().map(|m| scrub(&m.1).chars().take(110).collect()).unwrap_or_default(),
        });
        f.clear();
        let mut longer = good.clone();
        longer.push(0);
        check_case(
            &mut cases,
            "fmi2DeSerializeFMUstate with a byte appended",
            ERROR,
            fmi2DeSerializeFMUstate(c, longer.as_ptr(), longer.len(), &mut out_state),
            Some(&f),
            "",
        );
        check_case(
            &mut cases,
            "fmi2DeSerializeFMUstate with NULL bytes and size > 0",
            ERROR,
            fmi2DeSerializeFMUstate(c, ptr::null(), 100, &mut out_state),
            Some(&f),
            "is NULL",
        );
        let mut st: *mut c_void = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut st), OK);
        let mut small = vec![0u8; 10];
        check_case(
            &mut cases,
            "fmi2SerializeFMUstate into a buffer of the wrong size",
            ERROR,
            fmi2SerializeFMUstate(c, st, small.as_mut_ptr(), small.len()),
            Some(&f),
            "the state needs",
        );
        check_case(
            &mut cases,
            "fmi2DeSerializeFMUstate of good bytes into a new state",
            OK,
            fmi2DeSerializeFMUstate(c, good.as_ptr(), good.len(), &mut out_state),
            Some(&f),
            "",
        );
        check_case(
            &mut cases,
            "fmi2SetFMUstate with the deserialized state",
            OK,
            fmi2SetFMUstate(c, out_state),
            Some(&f),
            "",
        );
        assert_eq!(f.bytes(), good, "a state round trip is exact");
        fmi2FreeFMUstate(c, &mut out_state);
        fmi2FreeFMUstate(c, &mut st);
    }
    let mut t = format!(
        "\n## {}: bad arguments\n\n| case | expected | got | log (start) |\n|---|---|---|---|\n",
        kind.name()
    );
    for c in cases {
        writeln!(
            t,
            "| {} | {} | {} | {} |",
            c.what,
            status_name(c.want),
            status_name(c.got),
            scrub(&c.log).replace('|', "\\|")
        )
        .unwrap();
    }
    t
}

/// Numerical faults: the step is discarded with a message naming the cause, the outputs keep
/// their last good (finite) values, and the status functions tell the master where it stands.
fn faults() -> String {
    let mut t = "\n## Numerical faults\n\n| fault | status | fmi2LastSuccessfulTime | outputs | log (start) |\n|---|---|---|---|---|\n".to_string();
    let mut row = |what: &str, f: &Fmu, t0: f64, h: f64, needle: &str| {
        let vars = f.kind.vars();
        let outs: Vec<u32> = (0..vars.len() as u32)
            .filter(|&i| {
                vars[i as usize].causality == Causality::Output
                    && vars[i as usize].ty == VarType::Real
            })
            .collect();
        let mut good = vec![0.0; outs.len()];
        unsafe { fmi2GetReal(f.c, outs.as_ptr(), outs.len(), good.as_mut_ptr()) };
        f.clear();
        let s = f.step(t0, h);
        let msgs = f.messages();
        assert_eq!(s, DISCARD, "{what}: {msgs:?}");
        let m = msgs
            .iter()
            .find(|(st, _)| *st == DISCARD)
            .map(|x| x.1.clone())
            .unwrap_or_default();
        assert!(m.contains(needle), "{what}: '{m}' lacks '{needle}'");
        let mut last = f64::NAN;
        let mut term = 0;
        unsafe {
            assert_eq!(fmi2GetRealStatus(f.c, 2, &mut last), OK);
            assert_eq!(fmi2GetBooleanStatus(f.c, 3, &mut term), OK);
        }
        assert_eq!(last, t0, "{what}: last successful time");
        assert_eq!(term, 1, "{what}: the instance asks to terminate");
        let mut now = vec![0.0; outs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(f.c, outs.as_ptr(), outs.len(), now.as_mut_ptr()) },
            OK
        );
        assert!(
            now.iter().all(|x| x.is_finite()),
            "{what}: non-finite output"
        );
        assert_eq!(now, good, "{what}: outputs changed by a discarded step");
        assert_eq!(f.step(t0, h), ERROR, "{what}: no step after a discard");
        assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
        let cause = m.split(" discarded: ").nth(1).unwrap_or(&m);
        writeln!(
            t,
            "| {what} | Discard | {last} | finite, unchanged | {} |",
            cause.chars().take(120).collect::<String>()
        )
        .unwrap();
    };
    // An unstable surge loop.
    let f = Fmu::new(Kind::Popup);
    assert_eq!(f.set_real("loop1_gain", 1e9), OK);
    f.init();
    assert_eq!(f.exit(), OK);
    row(
        "NpsAuvInverse, loop1_gain = 1e9 (unstable)",
        &f,
        0.0,
        5.0,
        "loop 1 (u -> n)",
    );
    // A pitch manoeuvre past 90 deg (5.1a at 5 m/s, bell peak 120 deg, stern plane to 80 deg).
    let f = Fmu::new(Kind::Popup);
    assert_eq!(f.set_real("loop1_value", 5.0), OK);
    assert_eq!(f.set_real("loop3_peak", 120f64.to_radians()), OK);
    assert_eq!(f.set_real("delta_s_max", 80f64.to_radians()), OK);
    f.init();
    assert_eq!(f.exit(), OK);
    let mut t0 = 0.0;
    while f.step(t0, 1.0) == OK {
        t0 += 1.0;
        assert!(t0 < 60.0, "the pitch manoeuvre never failed");
    }
    // Go back to the last good point and fail again through `row`.
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(f.set_real("loop1_value", 5.0), OK);
    assert_eq!(f.set_real("loop3_peak", 120f64.to_radians()), OK);
    assert_eq!(f.set_real("delta_s_max", 80f64.to_radians()), OK);
    f.init();
    assert_eq!(f.exit(), OK);
    for k in 0..t0 as usize {
        assert_eq!(f.step(k as f64, 1.0), OK);
    }
    row(
        &format!("NpsAuvInverse, pitch bell to 120 deg at 5 m/s (fails in the step from {t0} s)"),
        &f,
        t0,
        1.0,
        "Euler-angle kinematics are singular",
    );
    // The forward model pitched up through 90 deg.
    let f = Fmu::new(Kind::Forward);
    assert_eq!(f.set_real("theta", 88.5f64.to_radians()), OK);
    assert_eq!(f.set_real("q", 0.2), OK);
    f.init();
    assert_eq!(f.exit(), OK);
    row(
        "NpsAuv, theta(0) = 88.5 deg, q(0) = 0.2 rad/s",
        &f,
        0.0,
        1.0,
        "Euler-angle kinematics are singular",
    );
    // A finite but absurd ballast force: the states overflow.
    let f = Fmu::new(Kind::Forward);
    f.init();
    assert_eq!(f.exit(), OK);
    assert_eq!(f.set_real("B", 1e305), OK);
    row(
        "NpsAuv, B = 1e305 N (states overflow)",
        &f,
        0.0,
        1.0,
        "non-finite",
    );
    t
}

#[test]
fn misuse_matrix() {
    let mut doc = "# Misuse matrix (generated by tests/misuse.rs; do not edit)\n\n\
         Every FMI 2.0 function of the four FMUs (both vehicles' inverse and forward FMUs) in every state, with valid arguments: legal calls \
         succeed, illegal ones return fmi2Error, log `illegal call sequence: ...` and leave the \
         serialized instance byte for byte unchanged. Then bad arguments, FMU states and numerical \
         faults. fmi2GetTypesPlatform and fmi2GetVersion take no instance and always succeed. Neither FMU \
         has a constant variable (the variable table cannot declare one), so Set of a constant \
         cannot arise; Set of fixed parameters and of outputs after initialisation is below.\n"
        .to_string();
    const KINDS: [Kind; 4] = [
        Kind::Inverse,
        Kind::Forward,
        Kind::RemusInverse,
        Kind::Remus,
    ];
    for kind in KINDS {
        doc.push_str(&matrix(kind));
    }
    for kind in KINDS {
        doc.push_str(&misuse_cases(kind));
    }
    doc.push_str(&faults());
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/misuse-matrix.md");
    if std::env::var_os("INVSIM_BLESS").is_some() {
        std::fs::write(path, &doc).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == doc,
        "{path} is out of date: run INVSIM_BLESS=1 cargo test --test misuse and commit it"
    );
    assert_eq!(live_states(), 0, "every FMU state was freed");
}

/// The fuzz seeds of the FMU-state target (among them inputs that once crashed it) replay through
/// the C ABI as the fuzz target runs them, without a panic caught at the ABI.
#[test]
fn fuzz_seeds_of_fmu_states_replay_without_a_panic() {
    use invsim::fmi::state_bytes::fnv1a;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/corpus/fmu_state");
    // The fuzz target's instances: the default inverse FMU (case 5.1a) and the forward one.
    let fmus = [
        reach(Kind::Popup, St::StepComplete),
        reach(Kind::Forward, St::StepComplete),
    ];
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let data = std::fs::read(e.unwrap().path()).unwrap();
        let Some((&mode, body)) = data.split_first() else {
            continue;
        };
        let mut bytes = body.to_vec();
        if mode & 1 == 1 {
            bytes.extend_from_slice(&fnv1a(body).to_le_bytes());
        }
        let f = &fmus[usize::from(mode & 2 != 0)];
        unsafe {
            let mut st: *mut c_void = ptr::null_mut();
            if fmi2DeSerializeFMUstate(f.c, bytes.as_ptr(), bytes.len(), &mut st) == OK {
                if fmi2SetFMUstate(f.c, st) == OK {
                    let mut t = 0.0;
                    fmi2GetRealStatus(f.c, 2, &mut t);
                    fmi2DoStep(f.c, t, 0.05, 1);
                }
                fmi2FreeFMUstate(f.c, &mut st);
            }
        }
        n += 1;
        let msgs = f.messages();
        assert!(
            !msgs.iter().any(|(_, m)| m.contains("panic")),
            "a seed made the FMU panic: {msgs:?}"
        );
    }
    assert!(n >= 9, "{n} seeds");
}
