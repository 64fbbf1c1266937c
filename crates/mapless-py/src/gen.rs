//! Scene generators for the benchmark runner (`mapless.bench`).
//!
//! `random_rects(n, coverage, seed)`: the core's seeded scene of `n` random axis-parallel
//! rectangles (`mapless_core::gen::random_rects`), as a normalised `mapless/scene@1` dict.
//! `families()` and `generate(family, n, seed, params_json)`: the core's seeded scene families
//! (`mapless_core::gen`), which the benchmark runner and `mapless gen` use.

use crate::{convert, errors};
use pyo3::prelude::*;

/// A seeded scene of `n` random axis-parallel rectangles covering about `coverage` of a square.
#[pyfunction]
#[pyo3(signature = (n, coverage=0.25, seed=0))]
pub fn random_rects(py: Python<'_>, n: usize, coverage: f64, seed: u64) -> PyResult<PyObject> {
    errors::entry(py, || {
    if n > mapless_core::limits::MAX_GENERATED_OBSTACLES {
        return Err(errors::to_py(py, mapless_core::Error::Config(format!(
            "random_rects: n = {n} is more than {} obstacles (MAX_GENERATED_OBSTACLES)",
            mapless_core::limits::MAX_GENERATED_OBSTACLES
        ))));
    }
    let scene = py.allow_threads(|| mapless_core::gen::random_rects(n, coverage, seed));
    convert::to_py(py, &scene.to_value())
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(random_rects, m)?)?;
    m.add_function(wrap_pyfunction!(families, m)?)?;
    m.add_function(wrap_pyfunction!(generate, m)?)?;
    Ok(())
}

/// The core's scene families: name, summary and declared parameters of each (the same
/// parameter dicts as `strategies()`).
#[pyfunction]
pub fn families(py: Python<'_>) -> PyResult<Vec<PyObject>> {
    errors::entry(py, || {
    mapless_core::gen::families().iter().map(|f| convert::to_py(py, &f.to_value())).collect()
    })
}

/// A seeded scene of a core family at size n (the paper's n: the distance from s to t).
#[pyfunction]
#[pyo3(signature = (family, n, seed=0, params_json="{}"))]
pub fn generate(py: Python<'_>, family: &str, n: f64, seed: u64, params_json: &str) -> PyResult<PyObject> {
    errors::entry(py, || {
    let params = crate::parse_params(&format!("family {family}"), params_json).map_err(crate::errors::err(py))?;
    let scene = py
        .allow_threads(|| mapless_core::gen::generate(family, n, seed, &params))
        .map_err(crate::errors::err(py))?;
    convert::to_py(py, &scene.to_value())
    })
}
