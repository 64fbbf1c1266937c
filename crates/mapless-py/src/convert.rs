//! `serde_json::Value` ↔ Python objects (dict keeps the core's key order).

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::Value;

pub fn to_py(py: Python<'_>, v: &Value) -> PyResult<PyObject> {
    Ok(match v {
        Value::Null => py.None(),
        Value::Bool(b) => b.into_py(py),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_py(py)
            } else if let Some(u) = n.as_u64() {
                u.into_py(py)
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_py(py)
            }
        }
        Value::String(s) => s.into_py(py),
        Value::Array(a) => {
            let items = a.iter().map(|x| to_py(py, x)).collect::<PyResult<Vec<_>>>()?;
            PyList::new_bound(py, items).into_py(py)
        }
        Value::Object(o) => {
            let d = PyDict::new_bound(py);
            for (k, x) in o {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_py(py)
        }
    })
}

/// A Python value made of None, bool, int, float, str, list/tuple and str-keyed dicts →
/// `serde_json::Value`; anything else is `None` (the caller names the place in its error).
pub fn from_py(v: &Bound<'_, PyAny>) -> Option<Value> {
    if v.is_none() {
        Some(Value::Null)
    } else if let Ok(b) = v.downcast::<PyBool>() {
        Some(Value::Bool(b.is_true()))
    } else if v.is_instance_of::<PyInt>() {
        v.extract::<i64>().ok().map(Value::from)
    } else if let Ok(x) = v.downcast::<PyFloat>() {
        serde_json::Number::from_f64(x.value()).map(Value::Number)
    } else if v.is_instance_of::<PyString>() {
        v.extract::<String>().ok().map(Value::String)
    } else if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        v.iter().ok()?.map(|x| x.ok().and_then(|x| from_py(&x))).collect::<Option<Vec<_>>>().map(Value::Array)
    } else if let Ok(d) = v.downcast::<PyDict>() {
        let mut m = serde_json::Map::new();
        for (k, x) in d.iter() {
            m.insert(k.extract::<String>().ok()?, from_py(&x)?);
        }
        Some(Value::Object(m))
    } else {
        None
    }
}
