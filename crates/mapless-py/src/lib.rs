//! `mapless._core`: the thin PyO3 binding over `mapless-core`.
//!
//! Everything crosses as JSON text in and Python dicts out (the core's own `to_value`), so the
//! binding holds no logic of its own: it parses arguments, releases the GIL while the core
//! works, maps errors once ([`errors`]) and converts values ([`convert`]). The friendly API is
//! the Python package `mapless` (`python/mapless/`).

mod convert;
mod errors;
mod adversary;
mod gen;
mod index;
mod kserver;
mod movingai;
mod robot;
mod testscenes;

use mapless_core::run::{default_budget_for, RunConfig};
use mapless_core::{Error, Scene, SensorKind};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde_json::Value;
use std::collections::BTreeMap;
use std::sync::Arc;

pub(crate) fn parse_scene(py: Python<'_>, text: &str) -> PyResult<Scene> {
    py.allow_threads(|| Scene::from_json(text)).map_err(errors::err(py))
}

/// A parsed, validated scene held on the Rust side (`mapless.Scene` keeps one), so that a run,
/// an optimum or a check on it does not serialise and parse the scene again.
#[pyclass(frozen, name = "SceneHandle", module = "mapless._core")]
pub(crate) struct SceneHandle(pub(crate) Arc<Scene>);

/// A scene argument: a [`SceneHandle`] (no parse) or `mapless/scene@1` JSON text (parsed and
/// validated here).
pub(crate) fn scene_arg(py: Python<'_>, scene: &Bound<'_, PyAny>) -> PyResult<Arc<Scene>> {
    if let Ok(h) = scene.downcast::<SceneHandle>() {
        return Ok(h.get().0.clone());
    }
    match scene.downcast::<pyo3::types::PyString>() {
        Ok(text) => parse_scene(py, &text.to_cow()?).map(Arc::new),
        Err(_) => Err(errors::to_py(
            py,
            Error::Config(format!("expected a scene as JSON text or a SceneHandle, got {}", scene.get_type().name()?)),
        )),
    }
}

/// A `params_json` argument: empty, or a JSON object. `owner` ("strategy bug2", "family
/// bricks") names whose parameters they are in the error. One parser for every binding
/// function; the values are checked by the core's `params::resolve_params`.
pub(crate) fn parse_params(owner: &str, text: &str) -> Result<serde_json::Map<String, Value>, Error> {
    if text.trim().is_empty() {
        return Ok(serde_json::Map::new());
    }
    let v: Value = serde_json::from_str(text)
        .map_err(|e| Error::Config(format!("{owner}: parameters are not valid JSON ({e})")))?;
    match v {
        Value::Object(o) => Ok(o),
        other => Err(Error::Config(format!("{owner}: parameters must be a JSON object, got {other}"))),
    }
}

/// Parse and validate a `mapless/scene@1` text; return the normalised scene as a dict.
#[pyfunction]
fn load_scene(py: Python<'_>, text: &str) -> PyResult<PyObject> {
    errors::entry(py, || {
    let scene = parse_scene(py, text)?;
    convert::to_py(py, &scene.to_value())
    })
}

/// Parse and validate a `mapless/scene@1` text once: the normalised scene as a dict and a
/// [`SceneHandle`] on the same parsed scene.
#[pyfunction]
fn load_scene_handle(py: Python<'_>, text: &str) -> PyResult<(PyObject, SceneHandle)> {
    errors::entry(py, || {
    let scene = parse_scene(py, text)?;
    let dict = convert::to_py(py, &scene.to_value())?;
    Ok((dict, SceneHandle(Arc::new(scene))))
    })
}

/// Parse and validate a `mapless/scene@1` text; raise `SceneError` naming the place if it is bad.
#[pyfunction]
fn validate(py: Python<'_>, text: &str) -> PyResult<()> {
    errors::entry(py, || {
    parse_scene(py, text).map(|_| ())
    })
}

/// The declared preconditions of a strategy on a scene: a list of {name, severity, holds,
/// detail} (`refuse`: a run raises UnsupportedError; `assume`: it runs with assumptions_met false).
#[pyfunction]
fn check(py: Python<'_>, scene: &Bound<'_, PyAny>, strategy: &str) -> PyResult<PyObject> {
    errors::entry(py, || {
        let scene = scene_arg(py, scene)?;
        let info = mapless_core::strategies::find(strategy).map_err(errors::err(py))?;
        let checked = mapless_core::precondition::check(&scene, info.preconditions);
        convert::to_py(py, &Value::Array(checked.iter().map(|c| c.to_value()).collect()))
    })
}

/// d(S): the length of a shortest obstacle-free path from the start to the target, with its
/// kind (`exact`, `bounds` with a certified bracket, or `unreachable`) and the path itself.
#[pyfunction]
fn optimum(py: Python<'_>, scene: &Bound<'_, PyAny>) -> PyResult<PyObject> {
    errors::entry(py, || {
    let scene = scene_arg(py, scene)?;
    let opt = py.allow_threads(|| mapless_core::optimum3::optimum_value(&scene)).map_err(errors::err(py))?;
    convert::to_py(py, &opt)
    })
}

/// G(S), §9's twelve-cone graph (Lemma 9.2), with s and t as nodes: `mapless/cone-graph@1`
/// (`nodes`, directed `edges` {from, to, cone, length}, `vertices` = |V|, `s`, `t`, `l_st`).
#[pyfunction]
fn cone_graph(py: Python<'_>, scene: &Bound<'_, PyAny>) -> PyResult<PyObject> {
    errors::entry(py, || {
        let scene = scene_arg(py, scene)?;
        let g = py.allow_threads(|| mapless_core::cone_graph::ConeGraph::build(&scene)).map_err(errors::err(py))?;
        convert::to_py(py, &g.to_value())
    })
}

/// Run one strategy on one scene; return the `mapless/run@1` result as a dict whose `trace`
/// is an (N, 2) float64 numpy array. With `optimum` (the default), d(S) is computed and
/// attached (`optimum`, `optimum_kind`, bounds, `ratio`, `spl`); on a scene whose optimum the
/// core does not support (3-D), those fields are left out rather than failing the run.
#[pyfunction]
#[pyo3(signature = (scene, strategy, sensor="tactile", params_json="{}", seed=0, max_distance=None, max_motions=None, optimum=true))]
#[allow(clippy::too_many_arguments)]
fn run(
    py: Python<'_>,
    scene: &Bound<'_, PyAny>,
    strategy: &str,
    sensor: &str,
    params_json: &str,
    seed: u64,
    max_distance: Option<f64>,
    max_motions: Option<u64>,
    optimum: bool,
) -> PyResult<PyObject> {
    errors::entry(py, || {
    let scene = scene_arg(py, scene)?;
    let (sensor, range) = SensorKind::parse_spec(sensor).map_err(errors::err(py))?;
    let params: BTreeMap<String, Value> =
        parse_params(&format!("strategy {strategy}"), params_json).map_err(errors::err(py))?.into_iter().collect();
    if let Some(d) = max_distance {
        if !(d.is_finite() && d > 0.0) {
            return Err(errors::to_py(py, Error::Config(format!("max_distance must be a positive number, got {d}"))));
        }
    }
    let budget = match (max_distance, max_motions) {
        (None, None) => None,
        (d, m) => {
            let mut b = default_budget_for(strategy, &scene);
            if let Some(d) = d {
                b.max_distance = d;
            }
            if let Some(m) = m {
                b.max_motions = m;
            }
            Some(b)
        }
    };
    if scene.dim == 3 {
        // §7: a 3-D scene runs a 3-D strategy (mapless_core::strategies3) in the 3-D world. The
        // optimum of a 3-D scene is a bracket (issue 12's optimum3), attached when asked for.
        let budget = match (max_distance, max_motions) {
            (None, None) => None,
            (d, m) => {
                let def = mapless_core::run3::default_budget3(&scene);
                Some(mapless_core::motion::Budget { max_distance: d.unwrap_or(def.max_distance), max_motions: m.unwrap_or(def.max_motions) })
            }
        };
        let cfg = RunConfig { strategy: strategy.to_string(), sensor, params, seed, budget, range };
        let mut result = py.allow_threads(|| mapless_core::run3::run3(&scene, &cfg)).map_err(errors::err(py))?;
        if optimum {
            // The bracket (optimum3); a scene it does not handle (sealed with prisms) stays "not computed".
            if let Ok(v) = py.allow_threads(|| mapless_core::optimum3::optimum_value(&scene)) {
                result.attach_optimum(v);
            }
        }
        return result3_to_py(py, &result);
    }
    let cfg = RunConfig { strategy: strategy.to_string(), sensor, params, seed, budget, range };
    let mut result = py.allow_threads(|| mapless_core::run(&scene, &cfg)).map_err(errors::err(py))?;
    if optimum {
        match py.allow_threads(|| mapless_core::optimum3::optimum_value(&scene)) {
            Ok(opt) => result.attach_optimum(opt),
            Err(Error::Unsupported(_)) => {}
            Err(e) => return Err(errors::to_py(py, e)),
        }
    }
    result_to_py(py, &result)
    })
}

/// A run result as a dict whose `trace` is an (N, 2) float64 numpy array.
pub(crate) fn result_to_py(py: Python<'_>, result: &mapless_core::RunResult) -> PyResult<PyObject> {
    let mut value = result.to_value();
    if let Some(o) = value.as_object_mut() {
        o.remove("trace");
    }
    let dict = convert::to_py(py, &value)?;
    let flat: Vec<f64> = result.trace.iter().flat_map(|p| [p.x, p.y]).collect();
    let trace = PyArray1::from_vec_bound(py, flat).reshape([result.trace.len(), 2])?;
    dict.downcast_bound::<PyDict>(py)?.set_item("trace", trace)?;
    Ok(dict)
}

/// A 3-D run result as a dict whose `trace` is an (N, 3) float64 numpy array.
pub(crate) fn result3_to_py(py: Python<'_>, result: &mapless_core::run3::RunResult3) -> PyResult<PyObject> {
    let mut value = result.to_value();
    if let Some(o) = value.as_object_mut() {
        o.remove("trace");
    }
    let dict = convert::to_py(py, &value)?;
    let flat: Vec<f64> = result.trace.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
    let trace = PyArray1::from_vec_bound(py, flat).reshape([result.trace.len(), 3])?;
    dict.downcast_bound::<PyDict>(py)?.set_item("trace", trace)?;
    Ok(dict)
}

/// Every registered strategy: name, summary, citation, sensors and declared parameters.
#[pyfunction]
fn strategies(py: Python<'_>) -> PyResult<Vec<PyObject>> {
    errors::entry(py, || {
    mapless_core::strategies::registry().iter().map(|s| convert::to_py(py, &s.to_value())).collect()
    })
}

/// Every registered 3-D strategy (§7): name, summary, citation, sensors, parameters, dim 3.
#[pyfunction]
fn strategies3(py: Python<'_>) -> PyResult<Vec<PyObject>> {
    errors::entry(py, || {
    mapless_core::strategies3::registry().iter().map(|s| convert::to_py(py, &s.to_value())).collect()
    })
}

/// The theorem's bound on the ratio of `strategy` with `params` at each n in `ns`:
/// `(label, values)`, e.g. `("sqrt(n)", [...])`, or None for a strategy with no theorem
/// (the baselines). `ConfigError` for an unknown strategy or a bad parameter.
#[pyfunction]
#[pyo3(signature = (strategy, params, ns))]
fn theorem_curve(
    py: Python<'_>,
    strategy: &str,
    params: Option<&Bound<'_, PyDict>>,
    ns: Vec<f64>,
) -> PyResult<Option<(&'static str, Vec<f64>)>> {
    errors::entry(py, || {
    let mut given = BTreeMap::new();
    for (k, v) in params.into_iter().flat_map(|d| d.iter()) {
        let key: String = k.extract().map_err(|_| {
            errors::to_py(py, Error::Config(format!("strategy {strategy}: parameter names must be strings, got {k}")))
        })?;
        let val = convert::from_py(&v).ok_or_else(|| {
            errors::to_py(py, Error::Config(format!("strategy {strategy}: parameter {key}: unsupported value {v}")))
        })?;
        given.insert(key, val);
    }
    mapless_core::strategies::theorem_curve(strategy, &given, &ns).map_err(errors::err(py))
    })
}

/// The core library's version.
#[pyfunction]
fn version() -> &'static str {
    mapless_core::VERSION
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::install_quiet_panic_hook();
    m.add("__version__", mapless_core::VERSION)?;
    m.add_function(wrap_pyfunction!(load_scene, m)?)?;
    m.add_function(wrap_pyfunction!(load_scene_handle, m)?)?;
    m.add_class::<SceneHandle>()?;
    m.add_function(wrap_pyfunction!(validate, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(optimum, m)?)?;
    m.add_function(wrap_pyfunction!(cone_graph, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(strategies, m)?)?;
    m.add_function(wrap_pyfunction!(strategies3, m)?)?;
    m.add_function(wrap_pyfunction!(theorem_curve, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    gen::register(m)?;
    index::register(m)?;
    kserver::register(m)?;
    adversary::register(m)?;
    movingai::register(m)?;
    robot::register(m)?;
    testscenes::register(m)?;
    Ok(())
}
