//! The FMI export from Rust: the committed model descriptions are current, the GUID follows the
//! content, and the C functions refuse NULL pointers and illegal call sequences without crashing.

use invsim::export::{ForwardFmu, InverseFmu};
use invsim::fmi::Component;
use invsim::fmi::description2::guid_of;
use invsim::fmi2::abi::*;
use std::ffi::{CString, c_void};
use std::ptr;

#[test]
fn committed_model_descriptions_are_current() {
    for d in invsim::package::all() {
        let path = format!(
            "{}/modelDescription/{}.xml",
            env!("CARGO_MANIFEST_DIR"),
            d.info.model_name
        );
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == d.xml,
            "{path} is stale: run `cargo run -- export --descriptions modelDescription` and commit it"
        );
        let path3 = format!(
            "{}/modelDescription/fmi3/{}.xml",
            env!("CARGO_MANIFEST_DIR"),
            d.info.model_name
        );
        let committed = std::fs::read_to_string(&path3).unwrap_or_default();
        let xml3 = invsim::fmi::description3::model_description(d);
        assert!(
            committed == xml3,
            "{path3} is stale: run `cargo run -- export --descriptions modelDescription` and commit it"
        );
        // The same content hash: the FMI 3 instantiation token is the FMI 2 GUID.
        assert!(xml3.contains(&format!("instantiationToken=\"{}\"", d.guid)));
    }
}

#[test]
fn the_generated_variable_reference_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/fmus.md");
    let page = invsim::package::reference_page().unwrap();
    if std::env::var_os("INVSIM_BLESS").is_some() {
        std::fs::create_dir_all(concat!(env!("CARGO_MANIFEST_DIR"), "/docs")).unwrap();
        std::fs::write(path, &page).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == page,
        "{path} is stale: run INVSIM_BLESS=1 cargo test --test fmi_export and commit it"
    );
}

#[test]
fn per_case_exports_declare_their_case() {
    use invsim::case::Case;
    use invsim::export::inverse_table::described_for_case;
    // 4.2 holds u at 3.88 m/s: its initial_u starts there; its surge loop's quantities are m/s.
    let d = described_for_case(&Case::load("paper-4.2").unwrap()).unwrap();
    let v = |n: &str| {
        d.info
            .variables
            .iter()
            .find(|v| v.name == n)
            .unwrap_or_else(|| panic!("{n}"))
    };
    assert_eq!(v("initial_u").start.real(), 3.88);
    assert_eq!(v("loop1_reference").unit.as_deref(), Some("m/s"));
    assert_eq!(v("loop1_gain").unit.as_deref(), Some("rad/m"));
    assert_eq!(d.info.default_stop_time, 100.0);
    // No external loop: no inputs, and nothing depends on one.
    assert!(
        d.info
            .variables
            .iter()
            .all(|v| v.causality != invsim::fmi::variables::Causality::Input)
    );
    // The guided side-step: one input; the rudder, its flag and the heading loop's reference
    // and error depend on it, the states on nothing.
    let g = described_for_case(&Case::load("paper-5.2a-guided").unwrap()).unwrap();
    let i = g
        .info
        .index("loop2_reference_input")
        .expect("an input for the external loop");
    let dep = |n: &str| g.info.variables[g.info.index(n).unwrap()].depends.clone();
    assert_eq!(dep("delta_r"), vec![i]);
    assert_eq!(dep("delta_r_at_limit"), vec![i]);
    assert_eq!(dep("loop2_reference"), vec![i]);
    assert_eq!(dep("loop2_error"), vec![i]);
    assert!(dep("psi").is_empty() && dep("n").is_empty() && dep("delta_s").is_empty());
    assert!(g.xml.contains("BaseUnit"));
    assert_ne!(g.guid, d.guid);
}

#[test]
fn guid_follows_the_content() {
    let a = ForwardFmu::described();
    let b = InverseFmu::described();
    assert_ne!(a.guid, b.guid);
    assert!(a.xml.contains(&format!("guid=\"{}\"", a.guid)));
    assert_ne!(guid_of("x"), guid_of("y"));
    // The GUID is the FNV-1a 128-bit hash of the description: the empty text gives the hash's
    // offset basis, and "a" its published test vector (both from the FNV specification).
    assert_eq!(guid_of(""), "{6c62272e-07bb-0142-62b8-21756295c58d}");
    assert_eq!(guid_of("a"), "{d228cb69-6f1a-8caf-7891-2b704e4a8964}");
    assert_eq!(a.guid.len(), 38);
}

fn instantiate(guid: &str) -> *mut c_void {
    let name = CString::new("t").unwrap();
    let g = CString::new(guid).unwrap();
    unsafe { fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), ptr::null(), ptr::null(), 0, 0) }
}

#[test]
fn null_pointers_and_illegal_sequences_are_errors() {
    unsafe {
        assert_eq!(fmi2DoStep(ptr::null_mut(), 0.0, 0.1, 1), 3);
        fmi2FreeInstance(ptr::null_mut());
        assert!(instantiate("{wrong}").is_null());
        let c = instantiate(&ForwardFmu::described().guid);
        assert!(!c.is_null());
        // Before initialisation: DoStep and Get are illegal.
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), 3);
        let vr = [0u32];
        let mut v = [0.0];
        assert_eq!(fmi2GetReal(c, vr.as_ptr(), 1, v.as_mut_ptr()), 3);
        // nvr = 0 with NULL arrays is fine; nvr > 0 with NULL is an error.
        assert_eq!(fmi2SetReal(c, ptr::null(), 0, ptr::null()), 0);
        assert_eq!(fmi2SetReal(c, ptr::null(), 1, ptr::null()), 3);
        // An unknown value reference.
        let bad = [999_999u32];
        assert_eq!(fmi2SetReal(c, bad.as_ptr(), 1, [1.0].as_ptr()), 3);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 10.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 3, "not twice");
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), 0);
        assert_eq!(fmi2DoStep(c, 0.5, 0.1, 1), 3, "wrong communication point");
        assert_eq!(fmi2DoStep(c, 0.1, 0.0, 1), 3, "zero step");
        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut t), 0);
        assert!((t - 0.1).abs() < 1e-15);
        assert_eq!(fmi2CancelStep(c), 3);
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            3
        );
        // FMU state round trip through bytes.
        let mut s: *mut c_void = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), 0);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), 0);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size), 0);
        assert_eq!(fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size - 1), 3);
        let mut s2: *mut c_void = ptr::null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut s2), 0);
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size / 2, &mut s2),
            3
        );
        bytes[0] ^= 0xff;
        assert_eq!(fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut s2), 3);
        assert_eq!(fmi2SetFMUstate(c, s2), 0);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), 0);
        assert_eq!(fmi2FreeFMUstate(c, &mut s2), 0);
        assert!(s.is_null() && s2.is_null());
        assert_eq!(fmi2Terminate(c), 0);
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, 1), 3, "after terminate");
        assert_eq!(fmi2Reset(c), 0);
        fmi2FreeInstance(c);
    }
}

#[test]
fn file_uris_are_decoded() {
    assert_eq!(
        uri_to_path("file:///tmp/a%20b").as_deref(),
        Some("/tmp/a b")
    );
    assert_eq!(uri_to_path("file:/tmp/x").as_deref(), Some("/tmp/x"));
    assert_eq!(
        uri_to_path("file://localhost/tmp/x").as_deref(),
        Some("/tmp/x")
    );
    assert_eq!(uri_to_path("http://example.com/x"), None);
    assert_eq!(uri_to_path("file:///tmp/%zz"), None);
    // A Windows host: the drive letter after file:/// starts the path (as Wine and Windows
    // masters pass it), also with localhost and escapes; a POSIX host keeps the slash.
    assert_eq!(
        uri_to_path_on("file:///C:/Users/a%20b/res", true).as_deref(),
        Some("C:/Users/a b/res")
    );
    assert_eq!(
        uri_to_path_on("file://localhost/Z:/tmp/x", true).as_deref(),
        Some("Z:/tmp/x")
    );
    assert_eq!(
        uri_to_path_on("file:///tmp/x", true).as_deref(),
        Some("/tmp/x")
    );
    assert_eq!(
        uri_to_path_on("file:///C:/x", false).as_deref(),
        Some("/C:/x")
    );
}

#[test]
fn model_exchange_follows_its_state_machine_and_refuses_bad_arguments() {
    let name = CString::new("me").unwrap();
    let g = CString::new(ForwardFmu::described().guid.clone()).unwrap();
    let inv = CString::new(InverseFmu::described().guid.clone()).unwrap();
    unsafe {
        // The inverse FMU has no Model Exchange.
        assert!(
            fmi2Instantiate(
                name.as_ptr(),
                0,
                inv.as_ptr(),
                ptr::null(),
                ptr::null(),
                0,
                0
            )
            .is_null()
        );
        let c = fmi2Instantiate(name.as_ptr(), 0, g.as_ptr(), ptr::null(), ptr::null(), 0, 0);
        assert!(!c.is_null());
        let mut x = [0.0; 12];
        let mut dx = [0.0; 12];
        // Before initialisation: no states, derivatives or time yet.
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), 12), 3);
        assert_eq!(fmi2SetTime(c, 0.0), 3);
        let u = ForwardFmu::described().info.index("u").unwrap() as u32;
        assert_eq!(fmi2SetReal(c, [u].as_ptr(), 1, [3.0].as_ptr()), 0);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        // Event mode: no DoStep (Co-Simulation only), no states set, then continuous time.
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), 3);
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), 12), 3);
        let mut e = EventInfoC {
            new_discrete_states_needed: 1,
            terminate_simulation: 1,
            nominals_of_continuous_states_changed: 1,
            values_of_continuous_states_changed: 1,
            next_event_time_defined: 1,
            next_event_time: 1.0,
        };
        assert_eq!(fmi2NewDiscreteStates(c, &mut e), 0);
        assert_eq!(
            (
                e.new_discrete_states_needed,
                e.terminate_simulation,
                e.next_event_time_defined
            ),
            (0, 0, 0)
        );
        assert_eq!(fmi2NewDiscreteStates(c, ptr::null_mut()), 3);
        assert_eq!(fmi2EnterContinuousTimeMode(c), 0);
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 12), 0);
        assert_eq!(x[0], 3.0);
        // Wrong sizes, NULL arrays and non-finite states are errors; nothing crashes.
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), 11), 3);
        assert_eq!(fmi2GetDerivatives(c, ptr::null_mut(), 12), 3);
        assert_eq!(fmi2SetContinuousStates(c, ptr::null(), 12), 3);
        let mut bad = x;
        bad[10] = f64::NAN;
        assert_eq!(fmi2SetContinuousStates(c, bad.as_ptr(), 12), 3);
        assert_eq!(fmi2GetEventIndicators(c, ptr::null_mut(), 1), 3);
        assert_eq!(fmi2GetEventIndicators(c, ptr::null_mut(), 0), 0);
        assert_eq!(fmi2SetTime(c, f64::INFINITY), 3);
        // The derivatives are the model's at the state set.
        assert_eq!(fmi2SetTime(c, 1.0), 0);
        x[10] = 0.1; // theta
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), 12), 0);
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), 12), 0);
        let model = invsim::model::AuvConfig::default().build().unwrap();
        use invsim::model::Model;
        let want = model
            .derivative(
                &nalgebra::SVector::from_column_slice(&x),
                &model.default_input(),
            )
            .unwrap();
        assert_eq!(dx.as_slice(), want.as_slice());
        // At pitch 90 deg the kinematics are undefined: an error, not a NaN.
        x[10] = std::f64::consts::FRAC_PI_2;
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), 12), 0);
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), 12), 3);
        let (mut ev, mut term) = (1, 1);
        assert_eq!(fmi2CompletedIntegratorStep(c, 1, &mut ev, &mut term), 0);
        assert_eq!((ev, term), (0, 0));
        let mut nom = [0.0; 12];
        assert_eq!(
            fmi2GetNominalsOfContinuousStates(c, nom.as_mut_ptr(), 12),
            0
        );
        assert!(nom.iter().all(|&v| v == 1.0));
        assert_eq!(fmi2EnterEventMode(c), 0);
        assert_eq!(fmi2Terminate(c), 0);
        fmi2FreeInstance(c);
    }
}
