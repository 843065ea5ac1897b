//! The host side of FMI logging: a C-variadic `fmi2CallbackLogger` (a few lines of C, see
//! `logger.c`) that formats each message and passes the text to a Rust [`LogSink`].

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

use crate::fmi2::abi::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Status};

/// One message an FMU logged.
#[derive(Clone, Debug, PartialEq)]
pub struct LogRecord {
    /// Instance name the FMU gave.
    pub instance: String,
    /// Status of the message (0 = OK ... 4 = Fatal).
    pub status: i32,
    /// Log category.
    pub category: String,
    /// The formatted text.
    pub message: String,
}

#[repr(C)]
struct Environment {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    context: *mut c_void,
}

extern "C" {
    fn exosim_fmi2_logger(
        environment: *mut c_void,
        instance: *const c_char,
        status: fmi2Status,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// Collects the messages of the FMU instances it is handed to. Keep it alive (and at the same
/// address: it is boxed) as long as those instances live.
pub struct LogSink {
    records: Mutex<Vec<LogRecord>>,
    echo: bool,
    env: Environment,
}

unsafe extern "C" fn receive(
    context: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: context is the LogSink this environment belongs to; strings come from logger.c.
    let sink = unsafe { &*(context as *const LogSink) };
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    let record = LogRecord {
        instance: text(instance),
        status,
        category: text(category),
        message: text(message),
    };
    if sink.echo {
        eprintln!(
            "[{}] {} {}: {}",
            record.instance, record.status, record.category, record.message
        );
    }
    if let Ok(mut r) = sink.records.lock() {
        r.push(record);
    }
}

impl LogSink {
    /// A new sink; `echo` also prints every message to standard error.
    pub fn new(echo: bool) -> Box<Self> {
        let mut sink = Box::new(Self {
            records: Mutex::new(Vec::new()),
            echo,
            env: Environment {
                sink: receive,
                context: std::ptr::null_mut(),
            },
        });
        sink.env.context = &*sink as *const LogSink as *mut c_void;
        sink
    }

    /// The logger callback to pass in `fmi2CallbackFunctions`.
    pub fn logger(&self) -> fmi2CallbackLogger {
        Some(exosim_fmi2_logger)
    }

    /// The component environment to pass with [`Self::logger`].
    pub fn environment(&self) -> *mut c_void {
        &self.env as *const Environment as *mut c_void
    }

    /// Callback functions for `fmi2Instantiate` that log into this sink.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: self.logger(),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: self.environment(),
        }
    }

    /// Takes the messages collected so far.
    pub fn take(&self) -> Vec<LogRecord> {
        self.records
            .lock()
            .map(|mut r| std::mem::take(&mut *r))
            .unwrap_or_default()
    }
}
