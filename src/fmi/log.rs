//! Logging through the host's callback, filtered by category.
//!
//! | category | what | on |
//! |---|---|---|
//! | `logStatusError` | the reason of every call that returns fmi2Discard or fmi2Error | always, when the host gave a logger |
//! | `logStatusWarning` | the reason of every call that returns fmi2Warning | always, when the host gave a logger |
//! | `logEvents` | instantiation, initialisation, termination, resets, FMU-state restores | with `loggingOn = fmi2True` at instantiation |
//! | `logCalls` | every call with its main arguments (the call trace) | only when asked for: by name, with `logAll`, or by `fmi2SetDebugLogging(fmi2True)` with no categories |
//! | `logAll` | switches every category on or off at once | — |
//!
//! So `loggingOn = fmi2True` gives the errors, warnings and events of a run
//! and no line per call; a partner who wants the trace asks for `logCalls`.
//! As FMI 2.0 prescribes, `fmi2SetDebugLogging` with no categories switches
//! every category (the trace too).
//!
//! The logger is printf-style and variadic; it is always called with the
//! format `"%s"` and the message as the single argument, so a `%` in a
//! message (a variable name, a path) can never be read as a directive.

use super::types::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::ffi::{CStr, CString};

/// The log categories of this FMU, with a description each (the list that
/// modelDescription.xml's `LogCategories` must contain), in the order of
/// [`Category`].
pub const CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "the reason of every call that returns fmi2Discard or fmi2Error (always logged)"),
    ("logStatusWarning", "the reason of every call that returns fmi2Warning (always logged)"),
    ("logEvents", "instantiation, initialisation, termination, resets and FMU-state restores (on with loggingOn)"),
    ("logCalls", "every call with its main arguments: the call trace (only when asked for by name, by logAll, or with no categories)"),
    ("logAll", "every category at once"),
];

/// One log category.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// `logStatusError`.
    StatusError,
    /// `logStatusWarning`.
    StatusWarning,
    /// `logEvents`.
    Events,
    /// `logCalls`.
    Calls,
    /// `logAll`.
    All,
}

impl Category {
    const ALL: [Category; 5] = [Category::StatusError, Category::StatusWarning, Category::Events, Category::Calls, Category::All];

    /// The category's name as in modelDescription.xml.
    pub fn fmi_name(self) -> &'static str {
        CATEGORIES[self as usize].0
    }

    fn c_name(self) -> &'static CStr {
        match self {
            Category::StatusError => c"logStatusError",
            Category::StatusWarning => c"logStatusWarning",
            Category::Events => c"logEvents",
            Category::Calls => c"logCalls",
            Category::All => c"logAll",
        }
    }

    /// The category called `name`, if any.
    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.fmi_name() == name)
    }

    /// The category of the reason for a status other than fmi2OK.
    pub fn of_status(status: fmi2Status) -> Category {
        match status {
            fmi2Status::fmi2Warning => Category::StatusWarning,
            _ => Category::StatusError,
        }
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// Which categories are switched on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Categories(u8);

impl Categories {
    /// Every category on.
    pub fn all() -> Categories {
        Categories(Category::ALL.iter().fold(0, |acc, c| acc | c.bit()))
    }

    /// The categories of `loggingOn = fmi2True`: errors, warnings and
    /// events, not the call trace.
    pub fn default_on() -> Categories {
        Categories(Category::StatusError.bit() | Category::StatusWarning.bit() | Category::Events.bit())
    }

    /// Every category off (the reasons of non-OK statuses are still logged).
    pub fn none() -> Categories {
        Categories(0)
    }

    /// Switches `c` on or off.
    pub fn set(&mut self, c: Category, on: bool) {
        if on {
            self.0 |= c.bit();
        } else {
            self.0 &= !c.bit();
        }
    }

    /// Whether a message of category `c` with status `status` is sent.
    pub fn admits(self, c: Category, status: fmi2Status) -> bool {
        status >= fmi2Status::fmi2Warning || self.0 & (c.bit() | Category::All.bit()) != 0
    }
}

/// The host's logger, copied out of the callbacks struct (which is only
/// valid during `fmi2Instantiate`), with the instance name.
#[derive(Debug)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    /// Categories switched on.
    pub categories: Categories,
}

impl Logger {
    /// Copies the logger of `functions` (NULL: no logging).
    ///
    /// # Safety
    /// `functions` is NULL or points to a valid `fmi2CallbackFunctions`.
    pub unsafe fn from_callbacks(functions: *const fmi2CallbackFunctions, instance_name: &str) -> Logger {
        // SAFETY: the caller guarantees the pointer is NULL or valid; the
        // struct is plain data, copied here.
        let (callback, env) = match unsafe { functions.as_ref() } {
            Some(f) => (f.logger, f.componentEnvironment),
            None => (None, std::ptr::null_mut()),
        };
        Logger { callback, env, instance_name: c_string(instance_name), categories: Categories::none() }
    }

    /// Whether a message of this category and status would be sent (to
    /// avoid formatting messages nobody reads).
    pub fn enabled(&self, category: Category, status: fmi2Status) -> bool {
        self.callback.is_some() && self.categories.admits(category, status)
    }

    /// Sends `message` if its category is on (or its status is not fmi2OK).
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.enabled(category, status) {
            return;
        }
        let Some(callback) = self.callback else { return };
        let text = c_string(message);
        // SAFETY: the host promised a valid logger in the callbacks struct;
        // every pointer passed lives until the call returns, and the format
        // "%s" consumes exactly the one string argument given.
        unsafe {
            callback(self.env, self.instance_name.as_ptr(), status, category.c_name().as_ptr(), c"%s".as_ptr(), text.as_ptr());
        }
    }
}

/// `s` as a C string; an interior NUL (which C cannot carry) is shown as `\0`.
fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs were replaced")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_match_the_table() {
        assert_eq!(Category::ALL.len(), CATEGORIES.len());
        for c in Category::ALL {
            assert_eq!(Category::from_name(c.fmi_name()), Some(c));
            assert_eq!(c.c_name().to_str().unwrap(), c.fmi_name());
        }
        assert_eq!(Category::from_name("logFoo"), None);
    }

    #[test]
    fn non_ok_statuses_are_always_admitted() {
        let none = Categories::none();
        assert!(none.admits(Category::Events, fmi2Status::fmi2Error));
        assert!(none.admits(Category::StatusError, fmi2Status::fmi2Discard));
        assert!(!none.admits(Category::Events, fmi2Status::fmi2OK));
        let mut c = Categories::none();
        c.set(Category::All, true);
        assert!(c.admits(Category::Events, fmi2Status::fmi2OK));
        c.set(Category::All, false);
        c.set(Category::Events, true);
        assert!(c.admits(Category::Events, fmi2Status::fmi2OK));
        assert!(!c.admits(Category::All, fmi2Status::fmi2OK));
    }

    #[test]
    fn logging_on_leaves_the_call_trace_off() {
        let d = Categories::default_on();
        for c in [Category::StatusError, Category::StatusWarning, Category::Events] {
            assert!(d.admits(c, fmi2Status::fmi2OK), "{c:?}");
        }
        assert!(!d.admits(Category::Calls, fmi2Status::fmi2OK));
        assert!(Categories::all().admits(Category::Calls, fmi2Status::fmi2OK));
        let mut c = Categories::none();
        c.set(Category::Calls, true);
        assert!(c.admits(Category::Calls, fmi2Status::fmi2OK));
        assert!(!c.admits(Category::Events, fmi2Status::fmi2OK));
    }

    #[test]
    fn a_missing_logger_is_quiet() {
        // SAFETY: NULL is allowed.
        let l = unsafe { Logger::from_callbacks(std::ptr::null(), "x") };
        assert!(!l.enabled(Category::StatusError, fmi2Status::fmi2Error));
        l.log(fmi2Status::fmi2Error, Category::StatusError, "nobody hears this");
    }
}
