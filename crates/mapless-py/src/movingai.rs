//! MovingAI grid maps (`.map` + `.scen`) as mapless scenes: `movingai_scenes`.

use crate::{convert, errors};
use pyo3::prelude::*;

/// Scenes for the queries of a MovingAI scenario file on its map: blocked cells merged into
/// rectangles, `bounds` the map, `touching: "sealed"`, start and goal the query's lattice
/// points. `query`: one query by its 0-based index in the scenario file; `None`: all of them.
#[pyfunction]
#[pyo3(signature = (map_text, scen_text, query=None))]
pub fn movingai_scenes(py: Python<'_>, map_text: &str, scen_text: &str, query: Option<usize>) -> PyResult<Vec<PyObject>> {
    errors::entry(py, || {
    use mapless_core::movingai::{grid_to_scene, load_map, load_scen};
    let grid = load_map(map_text).map_err(errors::err(py))?;
    let queries = load_scen(scen_text).map_err(errors::err(py))?;
    let chosen: Vec<_> = match query {
        Some(k) => match queries.get(k) {
            Some(q) => vec![q.clone()],
            None => {
                return Err(errors::to_py(
                    py,
                    mapless_core::Error::Config(format!(
                        "query {k} does not exist: the scenario file has {} (0 to {})",
                        queries.len(),
                        queries.len().saturating_sub(1)
                    )),
                ))
            }
        },
        None => queries,
    };
    for q in &chosen {
        if q.width != grid.width || q.height != grid.height {
            return Err(errors::to_py(
                py,
                mapless_core::Error::Config(format!(
                    "the scenario is for a {}x{} map but the map is {}x{}",
                    q.width, q.height, grid.width, grid.height
                )),
            ));
        }
    }
    chosen.iter().map(|q| convert::to_py(py, &grid_to_scene(&grid, q).to_value())).collect()
    })
}

/// One scene for the map (its start and target those of the first query) and every query as
/// `(sx, sy, gx, gy, scen_optimal)` in the scene's coordinates: the obstacles are merged and
/// written once, not once per query.
#[pyfunction]
pub fn movingai_map(py: Python<'_>, map_text: &str, scen_text: &str) -> PyResult<(PyObject, Vec<(f64, f64, f64, f64, f64)>)> {
    errors::entry(py, || {
    use mapless_core::movingai::{grid_point, grid_to_scene, load_map, load_scen};
    let grid = load_map(map_text).map_err(errors::err(py))?;
    let queries = load_scen(scen_text).map_err(errors::err(py))?;
    let Some(first) = queries.first() else {
        return Err(errors::to_py(py, mapless_core::Error::Config("the scenario file has no queries".into())));
    };
    let mut out = Vec::with_capacity(queries.len());
    for (k, q) in queries.iter().enumerate() {
        if q.width != grid.width || q.height != grid.height {
            return Err(errors::to_py(
                py,
                mapless_core::Error::Config(format!(
                    "query {k}: the scenario is for a {}x{} map but the map is {}x{}",
                    q.width, q.height, grid.width, grid.height
                )),
            ));
        }
        let (sx, sy) = grid_point(&grid, q.sx, q.sy);
        let (gx, gy) = grid_point(&grid, q.gx, q.gy);
        out.push((sx, sy, gx, gy, q.optimal));
    }
    let mut scene = grid_to_scene(&grid, first);
    scene.name = first.map.rsplit('/').next().unwrap_or(&first.map).trim_end_matches(".map").to_string();
    Ok((convert::to_py(py, &scene.to_value())?, out))
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(movingai_map, m)?)?;
    m.add_function(wrap_pyfunction!(movingai_scenes, m)?)?;
    Ok(())
}
