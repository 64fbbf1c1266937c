//! The 3-D strategies (§7) and their registry, mirroring [`crate::strategies`]: each is one
//! file, cites its section and theorem, and gets a [`Robot3`] and an rng, nothing else.
//!
//! To add one: write `strategies3/NAME.rs` with a type implementing [`Strategy3`] and a
//! `pub fn info() -> StrategyInfo3`, then add one line to [`registry`].



pub mod greedy;
pub mod spiral;
pub mod point_to_point;
pub mod bug2;

use crate::error::{Error, Result};
use crate::params::{resolve_params, specs_value, ParamSpec, Params};
use crate::robot3::Robot3;
use crate::sensor::SensorKind;
use crate::strategy::Outcome;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};
use std::collections::BTreeMap;

/// The 3-D contract: drive the robot, say why you stopped (the same [`Outcome`] as 2-D).
pub trait Strategy3 {
    fn navigate(&mut self, robot: &mut Robot3, rng: &mut ChaCha8Rng) -> Outcome;
}

/// Every 3-D strategy, in a stable order.
pub fn registry() -> Vec<StrategyInfo3> {
    vec![
        spiral::info(),
        greedy::info(),
        point_to_point::info(),
        bug2::info(),
    ]
}

pub struct StrategyInfo3 {
    pub name: &'static str,
    pub summary: &'static str,
    pub citation: &'static str,
    pub sensors: &'static [SensorKind],
    pub params: Vec<ParamSpec>,
    pub build: fn(&Params) -> Box<dyn Strategy3>,
}

impl StrategyInfo3 {
    pub fn resolve(&self, given: &BTreeMap<String, Value>) -> Result<Params> {
        resolve_params(&format!("strategy {}", self.name), &self.params, given)
    }
    pub fn to_value(&self) -> Value {
        json!({
            "name": self.name,
            "summary": self.summary,
            "citation": self.citation,
            "sensors": self.sensors.iter().map(|s| s.name()).collect::<Vec<_>>(),
            "params": specs_value(&self.params),
            "dim": 3,
        })
    }
}

pub fn find(name: &str) -> Result<StrategyInfo3> {
    let all = registry();
    let joined = all.iter().map(|s| s.name).collect::<Vec<_>>().join(", ");
    all.into_iter()
        .find(|s| s.name == name)
        .ok_or_else(|| Error::Config(format!("unknown 3-D strategy {name:?} (known 3-D strategies: {joined})")))
}
