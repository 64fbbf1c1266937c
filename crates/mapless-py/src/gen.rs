//! Scene generators for the benchmark runner (`mapless.bench`).
//!
//! `random_rects(n, coverage, seed)`: the core's seeded scene of `n` random axis-parallel
//! rectangles (`mapless_core::optimum::random_rects`), as a normalised `mapless/scene@1` dict.
//! The scene families of `mapless_core::gen` are bound here too once they land
//! (`generate(family, n, seed, params_json)`, `families()`); the runner looks for them with
//! `hasattr(_core, "generate")` and falls back to its own built-in families until then.

use crate::convert;
use pyo3::prelude::*;

/// A seeded scene of `n` random axis-parallel rectangles covering about `coverage` of a square.
#[pyfunction]
#[pyo3(signature = (n, coverage=0.25, seed=0))]
pub fn random_rects(py: Python<'_>, n: usize, coverage: f64, seed: u64) -> PyResult<PyObject> {
    let scene = py.allow_threads(|| mapless_core::optimum::random_rects(n, coverage, seed));
    convert::to_py(py, &scene.to_value())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(random_rects, m)?)?;
    Ok(())
}
