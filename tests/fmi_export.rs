//! The FMI export from Rust: the committed model descriptions are current, the GUID follows the
//! content, and the C functions refuse NULL pointers and illegal call sequences without crashing.

use invsim::fmi2::abi::*;
use invsim::fmi2::description::guid_of;
use invsim::fmi2::{Component, ForwardFmu, InverseFmu};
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
    }
}

#[test]
fn guid_follows_the_content() {
    let a = ForwardFmu::described();
    let b = InverseFmu::described();
    assert_ne!(a.guid, b.guid);
    assert!(a.xml.contains(&format!("guid=\"{}\"", a.guid)));
    assert_ne!(guid_of("x"), guid_of("y"));
    assert_eq!(guid_of("x"), guid_of("x"));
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
}
