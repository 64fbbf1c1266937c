//! The one place where `mapless_core::Error` becomes a Python exception.
//!
//! The classes live in Python (`mapless/errors.py`) so that they pickle, document and subclass
//! like any Python exception; this module only looks them up and raises them:
//!
//! | core `Error::kind()`   | Python class                                   |
//! |------------------------|------------------------------------------------|
//! | `parse`, `invalid`     | `mapless.SceneError(MaplessError, ValueError)` |
//! | `config`               | `mapless.ConfigError(MaplessError, ValueError)`|
//! | `unsupported`          | `mapless.UnsupportedError(MaplessError)`       |
//!
//! Each raised exception carries `.kind` (the core's kind), `.at` (the JSON path, or `None`) and,
//! for an overlap, `.obstacles` (the two indices).

use mapless_core::Error;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

fn class_name(e: &Error) -> &'static str {
    match e.kind() {
        "parse" | "invalid" => "SceneError",
        "config" => "ConfigError",
        "unsupported" => "UnsupportedError",
        _ => "MaplessError",
    }
}

/// Build the Python exception for a core error.
pub fn to_py(py: Python<'_>, e: Error) -> PyErr {
    let msg = e.to_string();
    let build = || -> PyResult<PyErr> {
        let module = py.import_bound("mapless.errors")?;
        let cls = module.getattr(class_name(&e))?;
        let exc = cls.call1((msg.clone(),))?;
        exc.setattr("kind", e.kind())?;
        match &e {
            Error::Invalid { at, .. } => exc.setattr("at", at.as_str())?,
            Error::Overlap { i, j, .. } => {
                exc.setattr("at", format!("obstacles[{i}]"))?;
                exc.setattr("obstacles", PyTuple::new_bound(py, [*i, *j]))?;
            }
            _ => exc.setattr("at", py.None())?,
        }
        Ok(PyErr::from_value_bound(exc))
    };
    // If the Python package is not importable (the extension loaded on its own), still raise
    // something that carries the message.
    build().unwrap_or_else(|_| PyRuntimeError::new_err(format!("{} error: {msg}", e.kind())))
}

/// `?`-friendly conversion: `core_call().map_err(err(py))?`.
pub fn err(py: Python<'_>) -> impl Fn(Error) -> PyErr + '_ {
    move |e| to_py(py, e)
}

thread_local! {
    /// The message and place of the last panic on this thread, recorded by [`quiet_panic_hook`].
    static LAST_PANIC: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// Installed once at import: a panic records its message here instead of printing a report on
/// stderr, so that the one-line error contract holds; [`entry`] turns it into `MaplessError`.
pub fn install_quiet_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = if let Some(s) = info.payload().downcast_ref::<&str>() {
            s.to_string()
        } else if let Some(s) = info.payload().downcast_ref::<String>() {
            s.clone()
        } else {
            "panic".to_string()
        };
        let place = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("{msg}{place}")));
    }));
}

/// Every binding entry point runs its body through this, once: a Rust panic that still happens
/// (a bug: the core returns errors for every input it can receive) becomes
/// `mapless.MaplessError("internal error: ...")` with kind "internal", never a
/// `PanicException` or an abort across the binding.
pub fn entry<T>(py: Python<'_>, f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(_) => {
            let what = LAST_PANIC.with(|p| p.borrow_mut().take()).unwrap_or_else(|| "panic".into());
            let msg = format!("internal error (a bug in mapless, please report it): {what}");
            let build = || -> PyResult<PyErr> {
                let cls = py.import_bound("mapless.errors")?.getattr("MaplessError")?;
                let exc = cls.call1((msg.clone(),))?;
                exc.setattr("kind", "internal")?;
                Ok(PyErr::from_value_bound(exc))
            };
            Err(build().unwrap_or_else(|_| PyRuntimeError::new_err(msg.clone())))
        }
    }
}
