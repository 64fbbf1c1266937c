//! The k-server module of §8 and the appendix (`mapless_core::kserver`): the offline optimum
//! (the C(i) recurrence), double coverage and Randomized-Line, and the request generators. The
//! friendly API is `mapless.kserver`.

use crate::{convert, errors};
use mapless_core::kserver::{self, requests, Algorithm, WorkFunction};
use mapless_core::Error;
use pyo3::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::json;

fn core<T>(py: Python<'_>, r: mapless_core::Result<T>) -> PyResult<T> {
    r.map_err(errors::err(py))
}

/// The exact offline optimum of `requests` on n points with the hole starting at `start`.
#[pyfunction]
pub fn kserver_offline(py: Python<'_>, n: usize, start: usize, requests: Vec<usize>) -> PyResult<u64> {
    errors::entry(py, || {
        core(py, kserver::check(n, start, &requests))?;
        Ok(py.allow_threads(|| kserver::offline_cost(n, start, &requests)))
    })
}

/// The appendix's C(i) after `requests` (free start when `start` is None).
#[pyfunction]
#[pyo3(signature = (n, requests, start=None))]
pub fn kserver_work_function(py: Python<'_>, n: usize, requests: Vec<usize>, start: Option<usize>) -> PyResult<Vec<u64>> {
    errors::entry(py, || {
        core(py, kserver::check(n, start.unwrap_or(0), &requests))?;
        let mut w = start.map_or_else(|| WorkFunction::free_start(n), |s| WorkFunction::fixed_start(n, s));
        requests.iter().for_each(|&r| {
            w.request(r);
        });
        Ok(w.values().to_vec())
    })
}

/// A request sequence: `uniform` (length requests), `against-dc` (each on the hole of double
/// coverage started at `start`), `corridor` (length columns of the drifting corridor of `width`
/// points starting at `start`).
#[pyfunction]
#[pyo3(signature = (kind, n, length, seed=0, start=None, width=None))]
pub fn kserver_requests(
    py: Python<'_>,
    kind: &str,
    n: usize,
    length: usize,
    seed: u64,
    start: Option<usize>,
    width: Option<usize>,
) -> PyResult<Vec<usize>> {
    errors::entry(py, || {
        let s = start.unwrap_or(n / 2);
        core(py, kserver::check(n, s, &[]))?;
        if length > 100_000_000 {
            return core(py, Err(Error::Config(format!("kserver: length {length} > 10^8"))));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        match kind {
            "uniform" => Ok(py.allow_threads(|| requests::uniform(n, length, &mut rng))),
            "against-dc" => Ok(py.allow_threads(|| requests::against_double_coverage(n, s, length))),
            "corridor" => {
                let w = width.unwrap_or_else(|| kserver::interval_size(n).max(1));
                if w == 0 || w >= n || s + w > n {
                    return core(py, Err(Error::Config(format!("kserver: corridor width {w} from {s} does not fit in {n} points"))));
                }
                Ok(py.allow_threads(|| requests::corridor(n, length, w, s)))
            }
            other => core(py, Err(Error::Config(format!("kserver: unknown request kind {other:?} (known: uniform, against-dc, corridor)")))),
        }
    })
}

/// Run `algorithm` (`randomized` or `deterministic`) from `start` on `requests` with the rng
/// seeded by `seed`: {algorithm, online, offline, ratio}.
#[pyfunction]
#[pyo3(signature = (algorithm, n, start, requests, seed=0))]
pub fn kserver_run(py: Python<'_>, algorithm: &str, n: usize, start: usize, requests: Vec<usize>, seed: u64) -> PyResult<PyObject> {
    errors::entry(py, || {
        let alg = core(
            py,
            Algorithm::parse(algorithm)
                .ok_or_else(|| Error::Config(format!("kserver: unknown algorithm {algorithm:?} (known: randomized, deterministic)"))),
        )?;
        core(py, kserver::check(n, start, &requests))?;
        let m = py.allow_threads(|| kserver::measure(alg, n, start, &requests, &mut ChaCha8Rng::seed_from_u64(seed)));
        convert::to_py(py, &json!({"algorithm": alg.name(), "online": m.online, "offline": m.offline, "ratio": m.ratio}))
    })
}

/// Step 1's interval size m = ⌈n / 2^√(log n log log n)⌉.
#[pyfunction]
pub fn kserver_interval_size(n: usize) -> usize {
    kserver::interval_size(n)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(kserver_offline, m)?)?;
    m.add_function(wrap_pyfunction!(kserver_work_function, m)?)?;
    m.add_function(wrap_pyfunction!(kserver_requests, m)?)?;
    m.add_function(wrap_pyfunction!(kserver_run, m)?)?;
    m.add_function(wrap_pyfunction!(kserver_interval_size, m)?)?;
    m.add_function(wrap_pyfunction!(randomized_wall_fast, m)?)?;
    Ok(())
}

/// `randomized-wall` on the column-scene fast path (`world::columns`, the same strategy and
/// rng seeding as `run`; the differential test holds its trace equal to the world's), once per
/// seed: [{seed, reached, reason, walked, columns, requests, online, offline, doublings,
/// w_final, vertical}].
#[pyfunction]
#[pyo3(signature = (scene_json, seeds, server="randomized"))]
pub fn randomized_wall_fast(py: Python<'_>, scene_json: &str, seeds: Vec<u64>, server: &str) -> PyResult<PyObject> {
    errors::entry(py, || {
        let scene = crate::parse_scene(py, scene_json)?;
        let kind = core(
            py,
            Algorithm::parse(server).ok_or_else(|| Error::Config(format!("randomized-wall: unknown server {server:?} (known: randomized, deterministic)"))),
        )?;
        let out: Vec<serde_json::Value> = py
            .allow_threads(|| {
                seeds
                    .iter()
                    .map(|&seed| {
                        let f = mapless_core::strategies::randomized_wall::fast_run(&scene, kind, seed, None)?;
                        let s = &f.stats;
                        Ok(json!({"seed": seed, "reached": f.outcome.reached(), "reason": f.outcome.reason(), "walked": f.walked,
                            "columns": s.columns, "requests": s.requests, "online": s.online, "offline": s.offline,
                            "doublings": s.doublings, "w_final": s.w_final, "vertical": s.vertical}))
                    })
                    .collect::<mapless_core::Result<Vec<_>>>()
            })
            .map_err(errors::err(py))?;
        convert::to_py(py, &serde_json::Value::Array(out))
    })
}
