//! Statuses, errors and logging of the slave layer: the same for every FMI edition (the
//! status codes 0..4 and the log categories are shared by FMI 2.0 and 3.0).

use crate::fmi::model_description::LOG_CATEGORIES;

/// fmi2Status / fmi3Status (the same numbers; `Pending` exists in FMI 2 only).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    pub fn from_i32(x: i32) -> Option<Status> {
        [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ]
        .get(x as usize)
        .copied()
        .filter(|_| x >= 0)
    }
}

/// An error of the slave layer. The adapter that called it knows the function and writes
/// `function(variable): message` (or `function: message`) to the importer's logger.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// The variable the error is about, when the message alone does not name it.
    pub variable: Option<&'static str>,
    pub message: String,
    /// The instance cannot go on (the integration failed or a restore was cut short): the
    /// adapter enters its Error state. Otherwise the call was refused and changed nothing.
    pub failed: bool,
}

impl Error {
    pub fn new(message: impl Into<String>) -> Error {
        Error {
            variable: None,
            message: message.into(),
            failed: false,
        }
    }

    /// An error after which the instance must not continue.
    pub fn failed(message: impl Into<String>) -> Error {
        Error {
            failed: true,
            ..Error::new(message)
        }
    }

    /// The text with the function name in front, as the importer sees it.
    pub fn render(&self, function: &str) -> String {
        match self.variable {
            Some(v) => format!("{function}({v}): {}", self.message),
            None => format!("{function}: {}", self.message),
        }
    }
}

impl From<String> for Error {
    fn from(s: String) -> Self {
        Error::new(s)
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.variable {
            Some(v) => write!(f, "({v}): {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;

pub(crate) fn err<T>(msg: String) -> Result<T> {
    Err(Error::new(msg))
}

/// Where log messages go (the importer's callback, or a recorder in tests).
pub trait LogSink {
    fn emit(&self, status: Status, category: &str, message: &str);

    /// A message made ahead, for calls that must not allocate (the step).
    fn emit_prepared(&self, status: Status, message: &PreparedMessage) {
        self.emit(status, &message.category, &message.text);
    }
}

/// A log message with its C strings made ahead ('%' escaped for the importer's printf), so that
/// emitting it allocates nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedMessage {
    pub category: String,
    pub text: String,
    pub c_category: std::ffi::CString,
    /// '%' escaped, for FMI 2's printf-style logger.
    pub c_text: std::ffi::CString,
    /// As is, for FMI 3's logger (which takes the message verbatim).
    pub c_plain: std::ffi::CString,
}

impl PreparedMessage {
    pub fn new(category: &str, text: String) -> PreparedMessage {
        let c = |s: &str| std::ffi::CString::new(s.replace('\0', "\\0")).expect("NULs removed");
        PreparedMessage {
            category: category.to_string(),
            c_category: c(category),
            c_text: c(&text.replace('%', "%%")),
            c_plain: c(&text),
            text,
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct Flags {
    errors: bool,
    warnings: bool,
    calls: bool,
}

/// The sink and which categories are on (fmi2SetDebugLogging / fmi3SetDebugLogging).
pub struct Log {
    sink: Box<dyn LogSink>,
    flags: Flags,
    /// FMI 3's rule for warnings (see [`Log::strict`]).
    strict: bool,
}

impl Log {
    /// Errors and warnings are on; the debug category `logCalls` follows `logging_on` (FMI 2).
    pub fn new(sink: Box<dyn LogSink>, logging_on: bool) -> Log {
        Log {
            sink,
            flags: Flags {
                errors: true,
                warnings: true,
                calls: logging_on,
            },
            strict: false,
        }
    }

    /// FMI 3.0 (§2.3.1, loggingOn): with logging off, the logger is called for errors only, so
    /// warnings follow `logging_on` like the debug category, and switching all categories off
    /// switches warnings off too.
    pub fn strict(sink: Box<dyn LogSink>, logging_on: bool) -> Log {
        Log {
            flags: Flags {
                errors: true,
                warnings: logging_on,
                calls: logging_on,
            },
            strict: true,
            ..Log::new(sink, logging_on)
        }
    }

    pub fn calls(&self) -> bool {
        self.flags.calls
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        let on = match category {
            "logStatusError" => self.flags.errors,
            "logStatusWarning" => self.flags.warnings,
            _ => self.flags.calls,
        };
        if on {
            self.sink.emit(status, category, message);
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, "logStatusError", message);
    }

    /// A prepared warning (allocation-free).
    pub fn warning_prepared(&self, message: &PreparedMessage) {
        if self.flags.warnings {
            self.sink.emit_prepared(Status::Warning, message);
        }
    }

    /// SetDebugLogging. `categories` holds None for a NULL entry.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<()> {
        if categories.is_empty() {
            // All categories (on) or all debug categories (off); errors and warnings are not
            // debug output and stay on.
            self.flags.calls = on;
            if on {
                self.flags.errors = true;
                self.flags.warnings = true;
            } else if self.strict {
                self.flags.warnings = false;
            }
            return Ok(());
        }
        // All names are checked before any is applied: a refused call changes nothing.
        let mut flags = self.flags;
        for (i, c) in categories.iter().enumerate() {
            let Some(c) = c else {
                return err(format!("categories[{i}] is NULL (or not UTF-8)"));
            };
            match *c {
                "logStatusError" => flags.errors = on,
                "logStatusWarning" => flags.warnings = on,
                "logCalls" => flags.calls = on,
                other => {
                    let known: Vec<_> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return err(format!(
                        "categories[{i}] = {other:?} is not one of {}",
                        known.join(", ")
                    ));
                }
            }
        }
        self.flags = flags;
        Ok(())
    }
}
