//! Shared by the tests that drive the exported FMI functions directly: an instance with a
//! logger that records every message, created and freed through the C ABI.
#![allow(dead_code)]

use invsim::fmi2::abi::*;
use invsim::fmi2::variables::{Causality, VarDef, VarType};
use invsim::fmi2::{Component, ForwardFmu, InverseFmu};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr;
use std::sync::Mutex;

/// Tests that count live instances run one at a time.
pub static SERIAL: Mutex<()> = Mutex::new(());

pub const OK: i32 = 0;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;

pub fn status_name(s: i32) -> &'static str {
    match s {
        0 => "OK",
        1 => "Warning",
        2 => "Discard",
        3 => "Error",
        4 => "Fatal",
        _ => "?",
    }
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
    Inverse,
    Forward,
}

impl Kind {
    pub fn guid(self) -> &'static str {
        match self {
            Kind::Inverse => &InverseFmu::described().guid,
            Kind::Forward => &ForwardFmu::described().guid,
        }
    }
    pub fn vars(self) -> &'static [VarDef] {
        match self {
            Kind::Inverse => &InverseFmu::described().info.variables,
            Kind::Forward => &ForwardFmu::described().info.variables,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Kind::Inverse => "NpsAuvInverse",
            Kind::Forward => "NpsAuv",
        }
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
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), ptr::null(), &cb, 0, 0) };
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
