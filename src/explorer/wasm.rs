//! The explorer's WebAssembly interface, for the page's small glue (web/explorer.js): the page
//! writes a request (UTF-8 JSON) into memory it asked for, calls `invsim_call`, and reads the
//! response from `invsim_response_ptr` and `invsim_response_len`. Single-threaded, as the page.

use std::cell::RefCell;

thread_local! {
    static RESPONSE: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
}

/// `len` bytes for the request; the page gives them back through [`invsim_free`].
#[unsafe(no_mangle)]
pub extern "C" fn invsim_alloc(len: usize) -> *mut u8 {
    let mut v = std::mem::ManuallyDrop::new(Vec::<u8>::with_capacity(len.max(1)));
    v.as_mut_ptr()
}

/// Give back memory from [`invsim_alloc`].
///
/// # Safety
/// `ptr` and `len` as one [`invsim_alloc`] call gave and took them, freed once.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn invsim_free(ptr: *mut u8, len: usize) {
    // SAFETY: the allocation invsim_alloc made with this capacity.
    drop(unsafe { Vec::from_raw_parts(ptr, 0, len.max(1)) });
}

/// Answer the request of `len` bytes at `ptr` (see [`super::handle`]); returns the response's
/// length.
///
/// # Safety
/// `ptr..ptr + len` is memory from [`invsim_alloc`] the page wrote.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn invsim_call(ptr: *const u8, len: usize) -> usize {
    // SAFETY: as the caller promises.
    let bytes = unsafe { std::slice::from_raw_parts(ptr, len) };
    let answer = match std::str::from_utf8(bytes) {
        Ok(text) => super::handle(text),
        Err(e) => format!(r#"{{"ok":false,"error":"error: the request is not UTF-8: {e}"}}"#),
    };
    RESPONSE.with(|r| {
        let mut r = r.borrow_mut();
        *r = answer.into_bytes();
        r.len()
    })
}

/// Where the last response starts.
#[unsafe(no_mangle)]
pub extern "C" fn invsim_response_ptr() -> *const u8 {
    RESPONSE.with(|r| r.borrow().as_ptr())
}
