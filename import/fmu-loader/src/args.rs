//! Rust arguments to the C ones of the fmi2 calls.

use std::ffi::CString;

pub(crate) fn c_str(s: &str) -> CString {
    CString::new(s).expect("no NUL inside strings passed to the FMU")
}

pub(crate) fn opt_ptr<T>(s: Option<&[T]>) -> *const T {
    s.map_or(std::ptr::null(), <[T]>::as_ptr)
}

pub(crate) fn opt_mut_ptr<T>(s: Option<&mut [T]>) -> *mut T {
    s.map_or(std::ptr::null_mut(), <[T]>::as_mut_ptr)
}

pub(crate) fn check_len<T>(s: &Option<&[T]>, n: usize, what: &str) {
    if let Some(s) = s {
        assert!(s.len() >= n, "{what}: {} elements for nvr = {n}", s.len());
    }
}

pub(crate) fn check_len_mut<T>(s: &Option<&mut [T]>, n: usize, what: &str) {
    if let Some(s) = s {
        assert!(s.len() >= n, "{what}: {} elements for nvr = {n}", s.len());
    }
}
