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
