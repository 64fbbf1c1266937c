//! The core's property-test scenes, for the cross-language tests: `property_scene(seed)` is
//! `random_scene(seed)` of `crates/mapless-core/tests/common/scenes.rs`, the very code
//! `world_property.rs` runs (compiled in from there, so the two cannot drift apart). The Python
//! tests run Bug2 written in Python against the Rust bug2 on them.

#[allow(dead_code, unused_imports)]
#[path = "../../mapless-core/tests/common/mod.rs"]
mod common;

use pyo3::prelude::*;

/// The property tests' seeded random scene `seed` (rects, some on a grid and touching, convex and
/// non-convex polygons, segments, some with bounds) as a mapless/scene@1 dict: `random_scene(seed)`,
/// or `random_scene_with(seed, grid)` when `grid` is given (the sealed-grid test's generator).
#[pyfunction]
#[pyo3(signature = (seed, grid=None))]
pub fn property_scene(py: Python<'_>, seed: u64, grid: Option<bool>) -> PyResult<PyObject> {
    let s = match grid {
        None => common::scenes::random_scene(seed),
        Some(g) => common::scenes::random_scene_with(seed, g),
    };
    crate::convert::to_py(py, &s.to_value())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(property_scene, m)?)
}
