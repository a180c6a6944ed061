//! The loggers the master passes to every FMU (fmi2CallbackLogger, fmi3LogMessageCallback),
//! and the componentEnvironment (instanceEnvironment) that lets them name the instance and
//! detect an FMU that passes back a foreign pointer.

use std::collections::HashSet;
use std::ffi::{c_char, c_void, CStr};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use fmi::fmi2::binding;

use crate::status::{Spelled, Status};

unsafe extern "C" {
    /// Defined in csrc/logger.c: expands the printf-style message and calls
    /// `cosim_master_log_sink`.
    fn cosim_master_logger(
        component_environment: *mut c_void,
        instance_name: *const c_char,
        status: binding::fmi2Status,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// The logger callback to put into fmi2CallbackFunctions.
pub fn callback() -> binding::fmi2CallbackLogger {
    Some(cosim_master_logger)
}

/// componentEnvironment pointers handed out by this process (addresses of `LogEnv`s).
static ENVIRONMENTS: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

/// The componentEnvironment of one instance; registered while it lives at a fixed address
/// (boxed by the owner), so the logger can tell our pointers from foreign ones.
pub struct LogEnv {
    instance: String,
}

impl LogEnv {
    pub fn register(instance: &str) -> Box<LogEnv> {
        let env = Box::new(LogEnv {
            instance: instance.to_owned(),
        });
        if let Ok(mut g) = ENVIRONMENTS.lock() {
            g.get_or_insert_with(HashSet::new).insert(env.address());
        }
        env
    }

    pub fn instance(&self) -> &str {
        &self.instance
    }

    pub fn as_ptr(&self) -> *mut c_void {
        self as *const LogEnv as *mut c_void
    }

    fn address(&self) -> usize {
        self.as_ptr() as usize
    }
}

impl Drop for LogEnv {
    fn drop(&mut self) {
        if let Ok(mut g) = ENVIRONMENTS.lock() {
            if let Some(s) = g.as_mut() {
                s.remove(&self.address());
            }
        }
    }
}

/// The instance name registered for `env`, if `env` is one of our live `LogEnv`s.
fn registered_instance(env: *mut c_void) -> Option<String> {
    let g = ENVIRONMENTS.lock().ok()?;
    if !g.as_ref()?.contains(&(env as usize)) {
        return None;
    }
    // SAFETY: the address is in the registry, so it is a live boxed LogEnv (entries are removed
    // in LogEnv::drop, under the same lock that is held here).
    Some(unsafe { &*(env as *const LogEnv) }.instance.clone())
}

/// One message an FMU logged, as [`take_messages`] returns it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogMessage {
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub message: String,
}

/// Whether messages are kept for [`take_messages`] instead of printed (an in-process caller that
/// reads them itself, e.g. the Python module, which decides a fall by the plant's message).
static CAPTURE: AtomicBool = AtomicBool::new(false);
static CAPTURED: Mutex<Vec<LogMessage>> = Mutex::new(Vec::new());

/// Keep every FMU message of this process for [`take_messages`] (`true`) or print them to stderr
/// (`false`, the default and what the command line does).
pub fn capture_messages(on: bool) {
    CAPTURE.store(on, Ordering::Relaxed);
}

/// The messages kept since the last call, oldest first.
pub fn take_messages() -> Vec<LogMessage> {
    CAPTURED
        .lock()
        .map(|mut g| std::mem::take(&mut *g))
        .unwrap_or_default()
}

/// # Safety
/// `p` is NULL or a NUL-terminated string valid for the duration of the call.
unsafe fn opt_str<'a>(p: *const c_char) -> Option<std::borrow::Cow<'a, str>> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated by the caller's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy())
    }
}

/// Called by csrc/logger.c for every message of every FMI 2.0 FMU.
#[unsafe(no_mangle)]
extern "C" fn cosim_master_log_sink(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: u32,
    category: *const c_char,
    message: *const c_char,
) {
    // Never unwind into the FMU.
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: the FMI logger contract: each string argument is NULL or NUL-terminated and
        // valid during the call (logger.c passes its own buffer for the message).
        let (instance, category, message) =
            unsafe { (opt_str(instance_name), opt_str(category), opt_str(message)) };
        let mut notes = Vec::new();
        if instance.is_none() {
            notes.push("instanceName is NULL".to_owned());
        }
        let status = Status::from_raw(status);
        let instance = instance.map(|s| s.into_owned());
        deliver(
            component_environment,
            instance,
            (status, 2),
            category,
            message,
            notes,
        );
    });
}

/// The fmi3LogMessageCallback the master passes to every FMI 3.0 FMU (not variadic: the
/// message is already formatted; the instance is named by the instanceEnvironment).
pub fn callback3() -> fmi::fmi3::binding::fmi3LogMessageCallback {
    Some(log_message3)
}

unsafe extern "C" fn log_message3(
    instance_environment: *mut c_void,
    status: u32,
    category: *const c_char,
    message: *const c_char,
) {
    // Never unwind into the FMU.
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: the FMI logger contract: each string argument is NULL or NUL-terminated and
        // valid during the call.
        let (category, message) = unsafe { (opt_str(category), opt_str(message)) };
        let status = Status::from_raw3(status);
        deliver(
            instance_environment,
            None,
            (status, 3),
            category,
            message,
            Vec::new(),
        );
    });
}

/// Print (or keep, see [`capture_messages`]) one message; `instance` is the name the FMU gave,
/// if any, else the one registered for `env`; the status is spelled as FMI `version` does.
fn deliver(
    env: *mut c_void,
    instance: Option<String>,
    (status, version): (Status, u8),
    category: Option<std::borrow::Cow<'_, str>>,
    message: Option<std::borrow::Cow<'_, str>>,
    mut notes: Vec<String>,
) {
    let env_instance = registered_instance(env);
    if env_instance.is_none() {
        notes.insert(
            0,
            format!("componentEnvironment {env:p} is not the one passed at instantiation"),
        );
    }
    if category.is_none() {
        notes.push("category is NULL".to_owned());
    }
    let who = instance.or(env_instance).unwrap_or_else(|| "?".to_owned());
    if CAPTURE.load(Ordering::Relaxed) {
        if let Ok(mut g) = CAPTURED.lock() {
            g.push(LogMessage {
                instance: who,
                status,
                category: category.as_deref().unwrap_or("<NULL>").to_owned(),
                message: message.as_deref().unwrap_or("<NULL message>").to_owned(),
            });
        }
        return;
    }
    let mut line = format!(
        "[{who}] {} [{}]: {}",
        Spelled(status, version),
        category.as_deref().unwrap_or("<NULL>"),
        message.as_deref().unwrap_or("<NULL message>")
    );
    if !notes.is_empty() {
        line.push_str(&format!("  (master: {})", notes.join("; ")));
    }
    eprintln!("{line}");
}
