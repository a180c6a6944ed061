//! The recording logger: every message an FMU sends, per [`LogSink`], with the calls that broke
//! the logging rules (NULL category, instance name or message, a format other than "%s").

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock, Weak};

use fmi_export::abi::fmi2CallbackLogger;

/// One call of the logger callback.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogRecord {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

/// Collects the messages of the instances created with it. Its componentEnvironment is a token
/// (not a pointer): the callback looks it up in a registry, so a wrong environment pointer passed
/// back by an FMU is detected (and recorded in [`stray_log_messages`]) instead of dereferenced.
pub struct LogSink {
    token: usize,
    records: Mutex<Vec<LogRecord>>,
    violations: Mutex<Vec<String>>,
}

fn registry() -> &'static Mutex<HashMap<usize, Weak<LogSink>>> {
    static SINKS: OnceLock<Mutex<HashMap<usize, Weak<LogSink>>>> = OnceLock::new();
    SINKS.get_or_init(|| Mutex::new(HashMap::new()))
}

fn strays() -> &'static Mutex<Vec<String>> {
    static STRAYS: Mutex<Vec<String>> = Mutex::new(Vec::new());
    &STRAYS
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Messages that reached the logger callback with a componentEnvironment that belongs to no live
/// [`LogSink`] (a NULL or foreign environment pointer), in the whole process so far.
pub fn stray_log_messages() -> Vec<String> {
    lock(strays()).clone()
}

impl LogSink {
    pub fn new() -> Arc<Self> {
        static NEXT: AtomicUsize = AtomicUsize::new(0x5100);
        let token = NEXT.fetch_add(0x10, Ordering::Relaxed);
        let sink = Arc::new(Self {
            token,
            records: Mutex::new(Vec::new()),
            violations: Mutex::new(Vec::new()),
        });
        lock(registry()).insert(token, Arc::downgrade(&sink));
        sink
    }

    /// The componentEnvironment value given to the FMU.
    pub fn environment(&self) -> usize {
        self.token
    }

    /// Every message received so far.
    pub fn records(&self) -> Vec<LogRecord> {
        lock(&self.records).clone()
    }

    /// Removes and returns the messages received so far.
    pub fn take(&self) -> Vec<LogRecord> {
        std::mem::take(&mut *lock(&self.records))
    }

    pub fn clear(&self) {
        lock(&self.records).clear();
    }

    /// Calls that broke the logging rules: NULL category, instance name or message, a format
    /// other than "%s".
    pub fn violations(&self) -> Vec<String> {
        lock(&self.violations).clone()
    }

    /// The callback to put into fmi2CallbackFunctions: the C function of csrc/logger.c.
    pub fn callback() -> fmi2CallbackLogger {
        Some(fmu_host_logger)
    }
}

impl Drop for LogSink {
    fn drop(&mut self) {
        lock(registry()).remove(&self.token);
    }
}

extern "C" {
    /// csrc/logger.c: reads the variadic arguments and calls [`fmu_host_log_sink`].
    fn fmu_host_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// Called by csrc/logger.c with the raw format and the expanded text (for "%s": its argument);
/// every pointer is NULL or a NUL-terminated string valid for the call. Never unwinds.
#[no_mangle]
extern "C" fn fmu_host_log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        let text = |p: *const c_char| {
            // SAFETY: the C shim passes NULL (checked) or a NUL-terminated string.
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        };
        let (instance, category, format) = (text(instance), text(category), text(format));
        let mut problems = Vec::new();
        if category.is_none() {
            problems.push("category is NULL");
        }
        if instance.is_none() {
            problems.push("instanceName is NULL");
        }
        let message = match format.as_deref() {
            Some("%s") => match text(arg) {
                Some(m) => m,
                None => {
                    problems.push("the %s argument is NULL");
                    String::new()
                }
            },
            Some(_) => {
                problems.push("the format is not \"%s\"");
                text(arg).unwrap_or_default()
            }
            None => {
                problems.push("message (format) is NULL");
                String::new()
            }
        };
        let record = LogRecord {
            instance: instance.unwrap_or_default(),
            status,
            category: category.unwrap_or_default(),
            message,
        };
        let sink = lock(registry())
            .get(&(env as usize))
            .and_then(Weak::upgrade);
        match sink {
            Some(sink) => {
                for p in problems {
                    lock(&sink.violations).push(format!("{p}: {record:?}"));
                }
                lock(&sink.records).push(record);
            }
            None => lock(strays()).push(format!(
                "componentEnvironment {env:p} is not ours: {record:?}"
            )),
        }
    });
}
