//! fmi2DeSerializeFMUstate of arbitrary bytes, through the C ABI, for both FMUs. Half the inputs
//! get a valid checksum appended so that the fuzzer reaches the decoder behind it; a state that
//! decodes is restored and stepped. Nothing may crash.
#![no_main]

use invsim::fmi2::abi::*;
use invsim::fmi::state_bytes::fnv1a;
use invsim::export::{ForwardFmu, InverseFmu};
use invsim::fmi::Component;
use libfuzzer_sys::fuzz_target;
use std::ffi::{CString, c_void};
use std::ptr;

fn instance(guid: &str) -> usize {
    let name = CString::new("fuzz").unwrap();
    let g = CString::new(guid).unwrap();
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), ptr::null(), ptr::null(), 0, 0) };
    unsafe {
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
    }
    c as usize
}

thread_local! {
    static INSTANCES: [usize; 2] = [
        instance(&InverseFmu::described().guid),
        instance(&ForwardFmu::described().guid),
    ];
}

fuzz_target!(|data: &[u8]| {
    let Some((&mode, body)) = data.split_first() else { return };
    let mut bytes = body.to_vec();
    if mode & 1 == 1 {
        let sum = fnv1a(&bytes);
        bytes.extend_from_slice(&sum.to_le_bytes());
    }
    INSTANCES.with(|inst| {
        let c = inst[usize::from(mode & 2 != 0)] as *mut c_void;
        unsafe {
            let mut st: *mut c_void = ptr::null_mut();
            if fmi2DeSerializeFMUstate(c, bytes.as_ptr(), bytes.len(), &mut st) == 0 {
                if fmi2SetFMUstate(c, st) == 0 {
                    let mut t = 0.0;
                    fmi2GetRealStatus(c, 2, &mut t);
                    fmi2DoStep(c, t, 0.05, 1);
                    let vr: Vec<u32> = (0..16).collect();
                    let mut v = [0.0; 16];
                    fmi2GetReal(c, vr.as_ptr(), vr.len(), v.as_mut_ptr());
                }
                fmi2FreeFMUstate(c, &mut st);
                fmi2Reset(c);
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                fmi2EnterInitializationMode(c);
                fmi2ExitInitializationMode(c);
            }
        }
    });
});
