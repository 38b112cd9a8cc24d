//! Reading what a master passes through the C API: arrays, strings and file URIs, each checked
//! for NULL before use, and C strings for the messages going back.

use std::ffi::{CStr, CString, c_char, c_int};

pub(crate) fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the master passes an array of n elements (FMI 2.0 calling convention).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`, and the array is the master's output buffer.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub(crate) unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a non-NULL fmi2String is a NUL-terminated C string.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

pub(crate) fn null_error(
    i: &dyn crate::fmi::live::LiveInstance,
    function: &str,
    what: &str,
) -> c_int {
    i.error(&format!("{function}: {what} is NULL")) as c_int
}

/// Percent-decode a file URI to a path: file:///abs/path or file:/abs/path.
pub fn uri_to_path(uri: &str) -> Option<String> {
    uri_to_path_on(uri, cfg!(windows))
}

/// [`uri_to_path`] as a Windows host reads it (`windows`: `file:///C:/x` is `C:/x`) or a POSIX
/// one.
pub fn uri_to_path_on(uri: &str, windows: bool) -> Option<String> {
    let path = decode_file_uri(uri)?;
    let b = path.as_bytes();
    if windows && b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' {
        return Some(path[1..].to_string());
    }
    Some(path)
}

fn decode_file_uri(uri: &str) -> Option<String> {
    let rest = uri
        .strip_prefix("file://")
        .map(|r| r.strip_prefix("localhost").unwrap_or(r))
        .or_else(|| uri.strip_prefix("file:"))?;
    if !rest.starts_with('/') {
        return None;
    }
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}
