//! The FMI 3.0 C API from Rust: instantiation refuses what it cannot serve with a message, the
//! arrays are their scalars, nValues is checked, types it has no variables of are errors, and in
//! intermediate update mode only the intermediate variables are reachable (no other call reaches
//! the instance its step holds).

use invsim::export::{ForwardFmu, InverseFmu};
use invsim::fmi::Component;
use invsim::fmi3::abi::*;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr;
use std::sync::Mutex;

static MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn log(_env: *mut c_void, _s: c_int, _c: *const c_char, m: *const c_char) {
    let m = unsafe { CStr::from_ptr(m) }.to_string_lossy().into_owned();
    MESSAGES.lock().unwrap().push(m);
}

fn last_message() -> String {
    MESSAGES.lock().unwrap().last().cloned().unwrap_or_default()
}

fn cs(token: &str, early: bool, cb: Option<IntermediateUpdate>, env: *mut c_void) -> *mut c_void {
    let (name, token) = (CString::new("i").unwrap(), CString::new(token).unwrap());
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            false,
            early,
            ptr::null(),
            0,
            env,
            Some(log),
            cb,
        )
    }
}

const OK: c_int = 0;
const ERROR: c_int = 3;

#[test]
fn instantiation_refuses_what_it_cannot_serve() {
    let name = CString::new("i").unwrap();
    let token = CString::new(ForwardFmu::described().guid.as_str()).unwrap();
    unsafe {
        // A token of no FMU this library makes.
        assert!(cs("{not-a-token}", false, None, ptr::null_mut()).is_null());
        assert!(last_message().contains("instantiationToken {not-a-token} matches neither"));
        // Event mode: the FMU has none.
        let i = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            true,
            false,
            ptr::null(),
            0,
            ptr::null_mut(),
            Some(log),
            None,
        );
        assert!(i.is_null());
        assert!(last_message().contains("eventModeUsed"));
        // Model Exchange: NpsAuv only.
        let inv = CString::new(InverseFmu::described().guid.as_str()).unwrap();
        let me = fmi3InstantiateModelExchange(
            name.as_ptr(),
            inv.as_ptr(),
            ptr::null(),
            false,
            false,
            ptr::null_mut(),
            Some(log),
        );
        assert!(me.is_null());
        assert!(last_message().contains("Co-Simulation only"));
        let se = fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            ptr::null_mut(),
            Some(log),
            ptr::null(),
            ptr::null(),
            ptr::null(),
        );
        assert!(se.is_null());
        assert!(last_message().contains("Scheduled Execution"));
    }
}

#[test]
fn arrays_types_and_counts_are_checked() {
    let d = ForwardFmu::described();
    let info = &d.info;
    let i = cs(&d.guid, false, None, ptr::null_mut());
    assert!(!i.is_null());
    let vr = |n: &str| info.index(n).unwrap() as u32;
    let states = invsim::fmi::description3::array_vr(info, 0);
    let actuators = invsim::fmi::description3::array_vr(info, 1);
    unsafe {
        // Before initialisation: no Get.
        let mut x = [0.0; 12];
        assert_eq!(fmi3GetFloat64(i, &states, 1, x.as_mut_ptr(), 12), ERROR);
        assert!(last_message().contains("illegal call sequence"));
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, true, 10.0),
            OK
        );
        // The actuator array sets the six scalar inputs.
        let u = [0.01, -0.02, 0.0, 0.0, 140.0, 53400.0];
        assert_eq!(fmi3SetFloat64(i, &actuators, 1, u.as_ptr(), 6), OK);
        let mut n = [0.0];
        assert_eq!(fmi3GetFloat64(i, &vr("n"), 1, n.as_mut_ptr(), 1), OK);
        assert_eq!(n[0], 140.0);
        // nValues must count the array's elements.
        assert_eq!(fmi3SetFloat64(i, &actuators, 1, u.as_ptr(), 5), ERROR);
        assert!(
            last_message().contains("stand for 6 values"),
            "{}",
            last_message()
        );
        assert_eq!(fmi3ExitInitializationMode(i), OK);
        assert_eq!(fmi3GetFloat64(i, &states, 1, x.as_mut_ptr(), 12), OK);
        let mut u_scalar = [0.0];
        assert_eq!(fmi3GetFloat64(i, &vr("u"), 1, u_scalar.as_mut_ptr(), 1), OK);
        assert_eq!(x[0], u_scalar[0]);
        // The enumeration through Int64, not Int32; a type the FMU has no variables of.
        let mut e = [0i64];
        assert_eq!(fmi3GetInt64(i, &vr("propulsion"), 1, e.as_mut_ptr(), 1), OK);
        assert_eq!(e[0], 1);
        let mut k = [0i32];
        assert_eq!(
            fmi3GetInt32(i, &vr("propulsion"), 1, k.as_mut_ptr(), 1),
            ERROR
        );
        let mut f = [0f32];
        assert_eq!(fmi3GetFloat32(i, &vr("u"), 1, f.as_mut_ptr(), 1), ERROR);
        assert!(last_message().contains("not a variable of this type"));
        // A step and the time.
        let (mut ev, mut term, mut early, mut last) = (true, true, true, 0.0);
        assert_eq!(
            fmi3DoStep(i, 0.0, 0.5, true, &mut ev, &mut term, &mut early, &mut last),
            OK
        );
        assert!(!ev && !term && !early && last == 0.5);
        let t = invsim::fmi::description3::time_vr(info);
        let mut tv = [0.0];
        assert_eq!(fmi3GetFloat64(i, &t, 1, tv.as_mut_ptr(), 1), OK);
        assert_eq!(tv[0], 0.5);
        // Messages name the FMI 3 functions.
        assert_eq!(
            fmi3DoStep(i, 0.0, 0.5, true, &mut ev, &mut term, &mut early, &mut last),
            ERROR
        );
        assert!(last_message().starts_with("fmi3DoStep: currentCommunicationPoint"));
        assert_eq!(fmi3EnterStepMode(i), ERROR);
        assert_eq!(fmi3Terminate(i), OK);
        fmi3FreeInstance(i);
    }
}

/// What the callback below did, by instance environment.
struct Probe {
    instance: *mut c_void,
    calls: usize,
    statuses: Vec<c_int>,
}

unsafe extern "C" fn probe(
    env: *mut c_void,
    _t: f64,
    set_requested: bool,
    _get: bool,
    _finished: bool,
    _can_return: bool,
    _early: *mut bool,
    _early_t: *mut f64,
) {
    let p = unsafe { &mut *(env as *mut Probe) };
    p.calls += 1;
    if p.calls > 1 {
        return;
    }
    let info = &ForwardFmu::described().info;
    let vr = |n: &str| info.index(n).unwrap() as u32;
    let i = p.instance;
    let mut v = [0.0];
    unsafe {
        // An intermediate output and input: yes.
        p.statuses
            .push(fmi3GetFloat64(i, &vr("psi"), 1, v.as_mut_ptr(), 1));
        p.statuses
            .push(fmi3SetFloat64(i, &vr("delta_r"), 1, [0.1].as_ptr(), 1));
        // Not intermediate, a non-finite input, a second step, a free: refused, nothing
        // reaches the busy instance.
        p.statuses
            .push(fmi3GetFloat64(i, &vr("thrust"), 1, v.as_mut_ptr(), 1));
        p.statuses
            .push(fmi3SetFloat64(i, &vr("n"), 1, [f64::NAN].as_ptr(), 1));
        let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
        p.statuses.push(fmi3DoStep(
            i, 0.0, 0.1, true, &mut a, &mut b, &mut c, &mut d,
        ));
        fmi3FreeInstance(i);
        p.statuses.push(fmi3Reset(i));
        assert!(set_requested);
    }
}

#[test]
fn intermediate_update_reaches_only_the_intermediate_variables() {
    let d = ForwardFmu::described();
    let mut p = Probe {
        instance: ptr::null_mut(),
        calls: 0,
        statuses: Vec::new(),
    };
    let i = cs(
        &d.guid,
        false,
        Some(probe),
        &mut p as *mut Probe as *mut c_void,
    );
    p.instance = i;
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(i), OK);
        let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
        assert_eq!(
            fmi3DoStep(i, 0.0, 0.1, true, &mut a, &mut b, &mut c, &mut t),
            OK
        );
        // 10 internal steps of 0.01 s, 4 RK4 stages each.
        assert_eq!(p.calls, 40);
        assert_eq!(p.statuses, vec![OK, OK, ERROR, ERROR, ERROR, ERROR]);
        // The rudder set inside the step stays set, and the instance survived the free.
        let vr = d.info.index("delta_r").unwrap() as u32;
        let mut v = [0.0];
        assert_eq!(fmi3GetFloat64(i, &vr, 1, v.as_mut_ptr(), 1), OK);
        assert_eq!(v[0], 0.1);
        fmi3FreeInstance(i);
    }
}

/// The FMI 3 Co-Simulation calling sequence: each function in each state it can be called in
/// (legal: OK) and in the others (fmi3Error, with nothing changed: the serialized FMU state
/// before and after is the same), for both FMUs.
#[test]
fn the_calling_sequence_matrix() {
    #[derive(Clone, Copy, Debug, PartialEq)]
    enum St {
        Instantiated,
        Initialization,
        Step,
        Terminated,
    }
    use St::*;
    let states = [Instantiated, Initialization, Step, Terminated];
    let reach = |token: &str, s: St| {
        let i = cs(token, false, None, ptr::null_mut());
        assert!(!i.is_null());
        unsafe {
            if s != Instantiated {
                assert_eq!(
                    fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
                    OK
                );
            }
            if matches!(s, Step | Terminated) {
                assert_eq!(fmi3ExitInitializationMode(i), OK);
            }
            if s == Terminated {
                assert_eq!(fmi3Terminate(i), OK);
            }
        }
        i
    };
    let serialized = |i: *mut c_void| unsafe {
        let mut st = ptr::null_mut();
        assert_eq!(fmi3GetFMUState(i, &mut st), OK);
        let mut n = 0;
        assert_eq!(fmi3SerializedFMUStateSize(i, st, &mut n), OK);
        let mut b = vec![0u8; n];
        assert_eq!(fmi3SerializeFMUState(i, st, b.as_mut_ptr(), n), OK);
        assert_eq!(fmi3FreeFMUState(i, &mut st), OK);
        b
    };
    type Call = fn(*mut c_void, u32) -> c_int;
    let calls: [(&str, &[St], Call); 9] = [
        (
            "fmi3EnterInitializationMode",
            &[Instantiated],
            |i, _| unsafe { fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0) },
        ),
        (
            "fmi3ExitInitializationMode",
            &[Initialization],
            |i, _| unsafe { fmi3ExitInitializationMode(i) },
        ),
        ("fmi3DoStep", &[Step], |i, _| unsafe {
            let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
            fmi3DoStep(i, 0.0, 0.1, true, &mut a, &mut b, &mut c, &mut d)
        }),
        ("fmi3Terminate", &[Step], |i, _| unsafe { fmi3Terminate(i) }),
        (
            "fmi3GetFloat64",
            &[Initialization, Step, Terminated],
            |i, vr| unsafe {
                let mut v = [0.0];
                fmi3GetFloat64(i, &vr, 1, v.as_mut_ptr(), 1)
            },
        ),
        ("fmi3EnterStepMode", &[], |i, _| unsafe {
            fmi3EnterStepMode(i)
        }),
        ("fmi3EnterEventMode", &[], |i, _| unsafe {
            fmi3EnterEventMode(i)
        }),
        ("fmi3EnterContinuousTimeMode", &[], |i, _| unsafe {
            fmi3EnterContinuousTimeMode(i)
        }),
        ("fmi3UpdateDiscreteStates", &[], |i, _| unsafe {
            let (mut a, mut b, mut c, mut d, mut e, mut t) =
                (false, false, false, false, false, 0.0);
            fmi3UpdateDiscreteStates(i, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
        }),
    ];
    let mut checked = 0;
    for d in [ForwardFmu::described(), InverseFmu::described()] {
        let psi = d.info.index("psi").unwrap() as u32;
        for (name, legal, call) in calls {
            for s in states {
                let i = reach(&d.guid, s);
                let before = serialized(i);
                let status = call(i, psi);
                if legal.contains(&s) {
                    assert_eq!(
                        status,
                        OK,
                        "{} {name} in {s:?}: {}",
                        d.info.model_name,
                        last_message()
                    );
                } else {
                    assert_eq!(
                        status, ERROR,
                        "{} {name} in {s:?} must be refused",
                        d.info.model_name
                    );
                    assert!(!last_message().is_empty());
                    assert_eq!(
                        serialized(i),
                        before,
                        "{} {name} in {s:?} changed the state",
                        d.info.model_name
                    );
                }
                checked += 1;
                unsafe { fmi3FreeInstance(i) };
            }
        }
    }
    assert_eq!(checked, 2 * 9 * 4);
}

/// Messages are written in FMI 3's words by the instance itself (no FMI 2 text rewritten): the
/// function names, the types and the fields are FMI 3's.
#[test]
fn messages_name_fmi3_functions_types_and_fields() {
    let d = ForwardFmu::described();
    let info = &d.info;
    let i = cs(&d.guid, false, None, ptr::null_mut());
    assert!(!i.is_null());
    let messages = |f: &dyn Fn()| {
        let before = MESSAGES.lock().unwrap().len();
        f();
        MESSAGES.lock().unwrap()[before..].to_vec()
    };
    unsafe {
        let nosuch = CString::new("logNoSuchCategory").unwrap();
        let got = messages(&|| {
            assert_eq!(
                fmi3SetDebugLogging(i, true, 1, [nosuch.as_ptr()].as_ptr()),
                ERROR
            );
        });
        assert!(
            got.iter()
                .any(|m| m.starts_with("fmi3SetDebugLogging: unknown log category")),
            "{got:?}"
        );
        fmi3Reset(i);
        let got = messages(&|| {
            assert_eq!(
                fmi3EnterInitializationMode(i, false, 0.0, f64::NAN, false, 0.0),
                ERROR
            );
        });
        assert!(
            got.iter()
                .any(|m| m.starts_with("fmi3EnterInitializationMode: startTime NaN")),
            "{got:?}"
        );
        fmi3Reset(i);
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            OK
        );
        let vr = [info.index("u").unwrap() as u32];
        let got = messages(&|| {
            let mut b = [false];
            assert_eq!(fmi3GetBoolean(i, vr.as_ptr(), 1, b.as_mut_ptr(), 1), ERROR);
        });
        assert!(got.iter().any(|m| m.contains("of type Float64")), "{got:?}");
        fmi3FreeInstance(i);
    }
    let all = MESSAGES.lock().unwrap();
    let fmi2: Vec<&String> = all.iter().filter(|m| m.contains("fmi2")).collect();
    assert!(fmi2.is_empty(), "FMI 2 words in FMI 3 messages: {fmi2:?}");
}
