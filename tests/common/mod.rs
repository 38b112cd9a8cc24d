//! Shared by the tests that drive the exported FMI functions directly: an instance with a
//! logger that records every message, created and freed through the C ABI.
#![allow(dead_code)]

use invsim::case::Case;
use invsim::export::inverse_table::{case_text, described_for_case};
use invsim::export::{ForwardFmu, InverseFmu, Remus100Fmu};
use invsim::fmi::variables::{Causality, VarDef, VarType};
use invsim::fmi::{Component, Described};
use invsim::fmi2::abi::*;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr;
use std::sync::Mutex;

/// Tests that count live instances run one at a time.
pub static SERIAL: Mutex<()> = Mutex::new(());

#[allow(unused_imports)]
pub use invsim::fmi_schema::fmi2_types::status::{DISCARD, ERROR, OK};

/// A status as the matrix shows it ("OK", "Discard", ...).
pub fn status_name(s: i32) -> &'static str {
    invsim::fmi_schema::api::Api::Fmi2
        .status(s)
        .strip_prefix("fmi2")
        .unwrap_or("?")
}

pub type Messages = Mutex<Vec<(i32, String)>>;

unsafe extern "C" fn logger(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Messages box of the test's Fmu, alive as long as the instance.
    let log = unsafe { &*(env as *const Messages) };
    let m = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .replace("%%", "%");
    log.lock().unwrap().push((status, m));
}

pub fn callbacks(env: *const Messages) -> CallbackFunctions {
    CallbackFunctions {
        // SAFETY: the logger reads only the fixed arguments; the FMU passes no varargs.
        logger: Some(unsafe { std::mem::transmute::<*const (), Logger>(logger as *const ()) }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: env as *mut c_void,
    }
}

#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Kind {
    /// NpsAuvInverse exported for [`INVERSE_CASE`] (it has a reference input).
    Inverse,
    Forward,
    /// The default NpsAuvInverse (case 5.1a, the pop-up: no inputs, needs no resources).
    Popup,
    /// REMUS 100's forward FMU.
    Remus,
    /// Remus100Inverse exported for [`remus_inverse_case`] (it has a reference input).
    RemusInverse,
}

/// The case of the inverse FMU these tests drive: one with an external reference, so that it
/// has an input.
pub const INVERSE_CASE: &str = "paper-5.2a-guided";

/// The inverse FMU's description for [`INVERSE_CASE`].
pub fn inverse_described() -> &'static Described {
    described_for_case(&Case::load(INVERSE_CASE).unwrap()).unwrap()
}

/// REMUS 100's inverse FMU these tests drive: remus100-turn with its heading reference from
/// outside (an input, as [`INVERSE_CASE`] has).
pub fn remus_inverse_case() -> Case {
    let mut case = Case::load("remus100-turn").unwrap();
    case.file.name = "remus100-turn-guided".into();
    case.file.loops[1].external = true;
    case
}

/// A resources folder holding the case (as an exported FMU's), as a file URI.
pub fn inverse_resources() -> CString {
    static URI: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
    URI.get_or_init(|| write_resources(&Case::load(INVERSE_CASE).unwrap(), "inverse-resources"))
        .clone()
}

/// The resources of [`remus_inverse_case`]'s FMU, as a file URI.
pub fn remus_inverse_resources() -> CString {
    static URI: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
    URI.get_or_init(|| write_resources(&remus_inverse_case(), "remus-inverse-resources"))
        .clone()
}

fn write_resources(case: &Case, folder: &str) -> CString {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(folder);
    std::fs::create_dir_all(&dir).unwrap();
    let text = case_text(case);
    let file = dir.join("case.json");
    if std::fs::read_to_string(&file).ok().as_deref() != Some(text.as_str()) {
        let tmp = dir.join(format!("case.json.{}", std::process::id()));
        std::fs::write(&tmp, text).unwrap();
        std::fs::rename(&tmp, &file).unwrap();
    }
    CString::new(format!("file://{}", dir.display())).unwrap()
}

impl Kind {
    pub fn described(self) -> &'static Described {
        match self {
            Kind::Inverse => inverse_described(),
            Kind::Forward => ForwardFmu::described(),
            Kind::Popup => InverseFmu::described(),
            Kind::Remus => Remus100Fmu::described(),
            Kind::RemusInverse => described_for_case(&remus_inverse_case()).unwrap(),
        }
    }
    pub fn guid(self) -> &'static str {
        &self.described().guid
    }
    pub fn vars(self) -> &'static [VarDef] {
        &self.described().info.variables
    }
    /// The resource location to instantiate with (NULL for the forward FMU).
    pub fn resources(self) -> Option<CString> {
        match self {
            Kind::Inverse => Some(inverse_resources()),
            Kind::RemusInverse => Some(remus_inverse_resources()),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Kind::Inverse | Kind::Popup => "NpsAuvInverse",
            Kind::Forward => "NpsAuv",
            Kind::Remus => "Remus100",
            Kind::RemusInverse => "Remus100Inverse",
        }
    }
    /// A forward FMU (no loops: no output derivatives or directional derivatives).
    pub fn forward(self) -> bool {
        matches!(self, Kind::Forward | Kind::Remus)
    }
    /// Value references of every Real output.
    pub fn outputs(self) -> Vec<u32> {
        (0..self.vars().len() as u32)
            .filter(|&i| {
                let v = &self.vars()[i as usize];
                v.causality == Causality::Output && v.ty == VarType::Real
            })
            .collect()
    }
    pub fn vr(self, name: &str) -> u32 {
        self.vars().iter().position(|v| v.name == name).unwrap() as u32
    }
    /// The variable used for Get/Set of each type: an output to read, and the first settable one.
    pub fn probe(self, ty: &str, settable: bool) -> Option<u32> {
        self.vars()
            .iter()
            .position(|v| {
                let t = match v.ty {
                    VarType::Real => "Real",
                    VarType::Integer | VarType::Enumeration(_) => "Integer",
                    VarType::Boolean => "Boolean",
                    VarType::String => "String",
                };
                t == ty
                    && if settable {
                        matches!(v.causality, Causality::Input | Causality::Parameter)
                    } else {
                        true
                    }
            })
            .map(|i| i as u32)
    }
}

/// One instance, its log, and helpers.
pub struct Fmu {
    pub c: *mut c_void,
    pub log: Box<Messages>,
    pub kind: Kind,
}

impl Fmu {
    pub fn new(kind: Kind) -> Fmu {
        let log = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&*log);
        let name = CString::new("misuse").unwrap();
        let guid = CString::new(kind.guid()).unwrap();
        let res = kind.resources();
        let rp = res.as_ref().map_or(ptr::null(), |r| r.as_ptr());
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), rp, &cb, 0, 0) };
        assert!(!c.is_null());
        Fmu { c, log, kind }
    }
    pub fn messages(&self) -> Vec<(i32, String)> {
        self.log.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.log.lock().unwrap().clear();
    }
    pub fn set_real(&self, name: &str, v: f64) -> i32 {
        let vr = [self.kind.vr(name)];
        unsafe { fmi2SetReal(self.c, vr.as_ptr(), 1, [v].as_ptr()) }
    }
    /// The whole instance as bytes (fmi2GetFMUstate + fmi2SerializeFMUstate), legal in every state.
    pub fn bytes(&self) -> Vec<u8> {
        unsafe {
            let mut st: *mut c_void = ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(self.c, &mut st), OK);
            let mut n = 0usize;
            assert_eq!(fmi2SerializedFMUstateSize(self.c, st, &mut n), OK);
            let mut b = vec![0u8; n];
            assert_eq!(fmi2SerializeFMUstate(self.c, st, b.as_mut_ptr(), n), OK);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut st), OK);
            b
        }
    }
    pub fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 1, 100.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
        }
    }
    pub fn exit(&self) -> i32 {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}
