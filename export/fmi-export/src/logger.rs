//! Messages to the importer's logger callback: FMI 2.0's with its componentEnvironment, the
//! instance name, a declared non-null category and the text as the argument of a "%s" format;
//! FMI 3.0's logMessage with its instanceEnvironment, the status, the category and the text.

use std::ffi::{c_int, c_void, CString};

use crate::abi::{fmi2CallbackLogger, fmi2Status};
use crate::abi3::fmi3LogMessageCallback;

/// The importer's callback, of either version.
#[derive(Clone, Copy)]
pub(crate) enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

impl Callback {
    fn is_some(self) -> bool {
        match self {
            Callback::Fmi2(f) => f.is_some(),
            Callback::Fmi3(f) => f.is_some(),
        }
    }
}

/// The declared log categories (see [`crate::LOG_CATEGORIES`], same order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Error,
    Discard,
    Events,
    Calls,
}

impl Category {
    pub const ALL: [Category; 4] = [Self::Error, Self::Discard, Self::Events, Self::Calls];

    pub fn name(self) -> &'static str {
        crate::LOG_CATEGORIES[self as usize].0
    }

    fn status(self) -> fmi2Status {
        match self {
            Self::Error => fmi2Status::fmi2Error,
            Self::Discard => fmi2Status::fmi2Discard,
            Self::Events | Self::Calls => fmi2Status::fmi2OK,
        }
    }

    /// Errors and discards reach the importer whatever fmi2SetDebugLogging said.
    fn always(self) -> bool {
        matches!(self, Self::Error | Self::Discard)
    }
}

pub struct Logger {
    callback: Callback,
    environment: *mut c_void,
    instance_name: CString,
    enabled: [bool; 4],
}

impl Logger {
    pub(crate) fn new(
        callback: Callback,
        environment: *mut c_void,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut logger = Self {
            callback,
            environment,
            instance_name: c_string(instance_name),
            enabled: [false; 4],
        };
        logger.set_defaults(logging_on);
        logger
    }

    /// A logger that drops every message (for running models outside an importer).
    pub fn silent() -> Self {
        Self::new(Callback::Fmi2(None), std::ptr::null_mut(), "", false)
    }

    /// loggingOn at instantiation enables everything but the per-call trace, which would drown
    /// the messages that matter (OMSimulator always instantiates with loggingOn = true).
    fn set_defaults(&mut self, on: bool) {
        for c in Category::ALL {
            self.enabled[c as usize] = on && c != Category::Calls;
        }
    }

    pub fn enabled(&self, category: Category) -> bool {
        self.callback.is_some() && (category.always() || self.enabled[category as usize])
    }

    pub fn log(&self, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let cat = c_string(category.name());
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                // FMIL expands "#r<vr>#" in messages: a literal '#' must be written "##".
                let text = c_string(&message.replace('#', "##"));
                // SAFETY: the importer gave this callback for this purpose; every pointer
                // passed is a valid NUL-terminated string that outlives the call, and "%s"
                // consumes exactly one.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        category.status() as c_int,
                        cat.as_ptr(),
                        c"%s".as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(callback)) => {
                let text = c_string(message);
                // SAFETY: as above; FMI 3.0's logMessage takes the text as it is.
                unsafe {
                    callback(
                        self.environment,
                        category.status() as c_int,
                        cat.as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
            _ => {}
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Category::Error, message);
    }

    pub fn discard(&self, message: &str) {
        self.log(Category::Discard, message);
    }

    pub fn event(&self, message: &str) {
        self.log(Category::Events, message);
    }

    /// fmi2SetDebugLogging: with no categories `on` applies to all of them.
    pub(crate) fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[String],
    ) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; 4];
            return Ok(());
        }
        let mut chosen = Vec::with_capacity(categories.len());
        for name in categories {
            match Category::ALL.iter().find(|c| c.name() == name) {
                Some(&c) => chosen.push(c),
                None => {
                    let known: Vec<_> = Category::ALL.iter().map(|c| c.name()).collect();
                    return Err(format!(
                        "unknown log category \"{name}\" (known: {})",
                        known.join(", ")
                    ));
                }
            }
        }
        for c in chosen {
            self.enabled[c as usize] = on;
        }
        Ok(())
    }
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}
