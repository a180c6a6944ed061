//! The dlopen handle of one shared library.

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};

pub struct Library {
    handle: *mut c_void,
    path: PathBuf,
}

// SAFETY: a dlopen handle is a process-wide token; dlsym and dlclose are thread-safe.
unsafe impl Send for Library {}
// SAFETY: as above: every method only reads the handle.
unsafe impl Sync for Library {}

impl Library {
    /// Opens a shared library with its own symbol namespace (RTLD_LOCAL).
    pub fn open(path: &Path) -> Result<Self, String> {
        let c = CString::new(path.as_os_str().as_encoded_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: `c` is a valid path string; dlopen has no other preconditions.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(format!("cannot load {}: {}", path.display(), last_error()));
        }
        Ok(Self {
            handle,
            path: path.to_path_buf(),
        })
    }

    /// The path the library was opened from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Whether the library exports `name`.
    pub fn has_symbol(&self, name: &str) -> bool {
        self.symbol(name).is_some()
    }

    pub(crate) fn symbol(&self, name: &str) -> Option<*mut c_void> {
        let c = CString::new(name).ok()?;
        // SAFETY: the handle is open and `c` is a valid string.
        let p = unsafe { libc::dlsym(self.handle, c.as_ptr()) };
        (!p.is_null()).then_some(p)
    }

    /// Calls an exported `extern "C" fn() -> *const c_char` of this project's FMUs
    /// (`unicycle_fmu_model_description`, `unicycle_fmu_documentation`) and copies the text.
    pub fn call_text_function(&self, name: &str) -> Result<String, String> {
        let p = self
            .symbol(name)
            .ok_or_else(|| format!("the library exports no {name}"))?;
        // SAFETY: the project's FMUs export these symbols with exactly this signature; the
        // returned string lives as long as the library stays loaded, and we copy it at once.
        let text = unsafe {
            let f: extern "C" fn() -> *const c_char = std::mem::transmute(p);
            let s = f();
            if s.is_null() {
                return Err(format!("{name} returned NULL"));
            }
            CStr::from_ptr(s).to_string_lossy().into_owned()
        };
        Ok(text)
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen and is closed once.
        unsafe {
            libc::dlclose(self.handle);
        }
    }
}

fn last_error() -> String {
    // SAFETY: dlerror returns NULL or a valid C string.
    unsafe {
        let e = libc::dlerror();
        if e.is_null() {
            "unknown error".into()
        } else {
            CStr::from_ptr(e).to_string_lossy().into_owned()
        }
    }
}
