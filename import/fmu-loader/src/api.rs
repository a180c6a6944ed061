//! A loaded FMU library ([`Fmi2Api`]) and the arguments of fmi2Instantiate.

use std::ffi::{c_char, CStr};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use crate::functions::{Fns, FMI2_FUNCTIONS};
use crate::library::Library;

/// A loaded FMU library with every fmi2 function resolved.
pub struct Fmi2Api {
    lib: Library,
    pub(crate) f: Fns,
    pub(crate) id: usize,
    xml: String,
}

impl Fmi2Api {
    /// Opens the library at `path` and resolves every function of [`FMI2_FUNCTIONS`]. Refuses
    /// a library that is not built with this project's runtime (see the module documentation).
    pub fn load(path: &Path) -> Result<Arc<Self>, String> {
        let lib = Library::open(path)?;
        let xml = lib
            .call_text_function("unicycle_fmu_model_description")
            .map_err(|e| format!("{}: not an FMU of this project ({e})", path.display()))?;
        let missing: Vec<&str> = FMI2_FUNCTIONS
            .iter()
            .copied()
            .filter(|n| !lib.has_symbol(n))
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "{} does not export {}",
                path.display(),
                missing.join(", ")
            ));
        }
        let f = Fns::resolve(&lib)?;
        static NEXT_ID: AtomicUsize = AtomicUsize::new(1);
        Ok(Arc::new(Self {
            lib,
            f,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            xml,
        }))
    }

    pub fn library(&self) -> &Library {
        &self.lib
    }

    /// The modelDescription.xml the library itself reports.
    pub fn model_description(&self) -> &str {
        &self.xml
    }

    /// The guid attribute of [`Self::model_description`].
    pub fn guid(&self) -> String {
        let key = "guid=\"";
        let start = self.xml.find(key).map(|i| i + key.len()).unwrap_or(0);
        let end = self.xml[start..].find('"').map_or(start, |i| start + i);
        self.xml[start..end].to_string()
    }

    /// The modelIdentifier attribute of [`Self::model_description`].
    pub fn model_identifier(&self) -> String {
        let key = "modelIdentifier=\"";
        let start = self.xml.find(key).map(|i| i + key.len()).unwrap_or(0);
        let end = self.xml[start..].find('"').map_or(start, |i| start + i);
        self.xml[start..end].to_string()
    }

    pub(crate) fn text(p: *const c_char) -> Option<String> {
        // SAFETY: the FMU returns NULL or a NUL-terminated string that stays valid while loaded.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }

    pub fn get_types_platform(&self) -> Option<String> {
        // SAFETY: no arguments; see the module documentation.
        Self::text(unsafe { (self.f.get_types_platform)() })
    }

    pub fn get_version(&self) -> Option<String> {
        // SAFETY: no arguments.
        Self::text(unsafe { (self.f.get_version)() })
    }

    /// fmi2FreeInstance(NULL).
    pub fn free_instance_null(&self) {
        // SAFETY: NULL is an allowed argument the runtime ignores.
        unsafe { (self.f.free_instance)(std::ptr::null_mut()) }
    }
}
