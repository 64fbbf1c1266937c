//! The strategy contract (one method, a typed outcome) and declared parameters.
//!
//! A strategy gets a [`Robot`] and an rng, and nothing else: the hidden scene lives inside the
//! world, behind the robot, and no strategy is ever handed a reference to it.

use crate::error::{Error, Result};
use crate::robot::Robot;
use crate::sensor::SensorKind;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Map, Value};
use std::collections::BTreeMap;

/// Why a strategy stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// The robot is at the target (or on the target wall).
    Reached,
    /// The strategy proved that the target cannot be reached (e.g. Bug2 went round an
    /// obstacle completely without finding a leave point).
    Unreachable(String),
    /// The strategy gave up (greedy caught in a loop, a precondition of the paper not met, ...).
    Failed(String),
    /// The world's budget ran out.
    Budget(String),
}

impl Outcome {
    pub fn reached(&self) -> bool {
        matches!(self, Outcome::Reached)
    }
    /// Machine-readable reason, as written to `reason` in mapless/run@1.
    pub fn reason(&self) -> String {
        match self {
            Outcome::Reached => "reached".into(),
            Outcome::Unreachable(s) => format!("unreachable: {s}"),
            Outcome::Failed(s) => format!("failed: {s}"),
            Outcome::Budget(s) => format!("budget: {s}"),
        }
    }
}

/// The contract: drive the robot, say why you stopped.
pub trait Strategy {
    fn navigate(&mut self, robot: &mut Robot, rng: &mut ChaCha8Rng) -> Outcome;
}

#[derive(Clone, Debug, PartialEq)]
pub enum ParamKind {
    Float,
    Int,
    Bool,
    Choice(&'static [&'static str]),
}

/// A declared parameter (OMPL's `declareParam`): name, type, default, range, help.
#[derive(Clone, Debug)]
pub struct ParamSpec {
    pub name: &'static str,
    pub kind: ParamKind,
    pub default: Value,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub help: &'static str,
}

impl ParamSpec {
    pub fn float(name: &'static str, default: f64, min: Option<f64>, max: Option<f64>, help: &'static str) -> Self {
        ParamSpec { name, kind: ParamKind::Float, default: json!(default), min, max, help }
    }
    pub fn int(name: &'static str, default: i64, min: Option<f64>, max: Option<f64>, help: &'static str) -> Self {
        ParamSpec { name, kind: ParamKind::Int, default: json!(default), min, max, help }
    }
    pub fn boolean(name: &'static str, default: bool, help: &'static str) -> Self {
        ParamSpec { name, kind: ParamKind::Bool, default: json!(default), min: None, max: None, help }
    }
    pub fn choice(name: &'static str, options: &'static [&'static str], default: &'static str, help: &'static str) -> Self {
        ParamSpec { name, kind: ParamKind::Choice(options), default: json!(default), min: None, max: None, help }
    }
    pub fn to_value(&self) -> Value {
        let (ty, choices) = match &self.kind {
            ParamKind::Float => ("float", None),
            ParamKind::Int => ("int", None),
            ParamKind::Bool => ("bool", None),
            ParamKind::Choice(c) => ("choice", Some(c.to_vec())),
        };
        json!({"name": self.name, "type": ty, "default": self.default, "min": self.min, "max": self.max,
               "choices": choices, "help": self.help})
    }

    /// Check and normalise a user-supplied value (numbers may come as strings from the CLI).
    /// `owner` names who declares it in errors ("strategy bug2", "family bricks").
    fn check(&self, owner: &str, v: &Value) -> Result<Value> {
        let bad = |why: String| Error::Config(format!("{owner}: parameter {}: {why}", self.name));
        let as_num = |v: &Value| -> Option<f64> {
            match v {
                Value::Number(n) => n.as_f64(),
                Value::String(s) => s.trim().parse::<f64>().ok(),
                _ => None,
            }
        };
        let out = match &self.kind {
            ParamKind::Float => {
                let x = as_num(v).filter(|x| x.is_finite()).ok_or_else(|| bad(format!("expected a number, got {v}")))?;
                json!(x)
            }
            ParamKind::Int => {
                let x = as_num(v).ok_or_else(|| bad(format!("expected an integer, got {v}")))?;
                if x.fract() != 0.0 {
                    return Err(bad(format!("expected an integer, got {x}")));
                }
                json!(x as i64)
            }
            ParamKind::Bool => match v {
                Value::Bool(b) => json!(b),
                Value::String(s) if ["true", "1", "yes"].contains(&s.as_str()) => json!(true),
                Value::String(s) if ["false", "0", "no"].contains(&s.as_str()) => json!(false),
                _ => return Err(bad(format!("expected true or false, got {v}"))),
            },
            ParamKind::Choice(opts) => {
                let s = v.as_str().ok_or_else(|| bad(format!("expected one of {opts:?}, got {v}")))?;
                if !opts.contains(&s) {
                    return Err(bad(format!("expected one of {opts:?}, got {s:?}")));
                }
                json!(s)
            }
        };
        if let Some(x) = out.as_f64() {
            if let Some(lo) = self.min {
                if x < lo {
                    return Err(bad(format!("{x} is below the minimum {lo}")));
                }
            }
            if let Some(hi) = self.max {
                if x > hi {
                    return Err(bad(format!("{x} is above the maximum {hi}")));
                }
            }
        }
        Ok(out)
    }
}

/// Resolved parameters: every declared name has a checked value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Params(pub BTreeMap<String, Value>);

impl Params {
    pub fn f64(&self, k: &str) -> f64 {
        self.0.get(k).and_then(|v| v.as_f64()).unwrap_or_else(|| panic!("undeclared float parameter {k}"))
    }
    pub fn i64(&self, k: &str) -> i64 {
        self.0.get(k).and_then(|v| v.as_i64()).unwrap_or_else(|| panic!("undeclared int parameter {k}"))
    }
    pub fn bool(&self, k: &str) -> bool {
        self.0.get(k).and_then(|v| v.as_bool()).unwrap_or_else(|| panic!("undeclared bool parameter {k}"))
    }
    pub fn str(&self, k: &str) -> &str {
        self.0.get(k).and_then(|v| v.as_str()).unwrap_or_else(|| panic!("undeclared choice parameter {k}"))
    }
    pub fn to_value(&self) -> Value {
        Value::Object(self.0.iter().map(|(k, v)| (k.clone(), v.clone())).collect::<Map<_, _>>())
    }
}

/// Check given parameters against declarations (names, types, ranges) and fill defaults.
/// `owner` names the declarer in errors: "strategy bug2", "family bricks".
pub fn resolve_params(owner: &str, specs: &[ParamSpec], given: &BTreeMap<String, Value>) -> Result<Params> {
    for k in given.keys() {
        if !specs.iter().any(|p| p.name == k) {
            let known: Vec<&str> = specs.iter().map(|p| p.name).collect();
            return Err(Error::Config(format!(
                "{owner}: unknown parameter {k:?} (known: {})",
                if known.is_empty() { "none".to_string() } else { known.join(", ") }
            )));
        }
    }
    let mut out = BTreeMap::new();
    for p in specs {
        let v = match given.get(p.name) {
            Some(v) => p.check(owner, v)?,
            None => p.default.clone(),
        };
        out.insert(p.name.to_string(), v);
    }
    Ok(Params(out))
}

/// A registered strategy: what it is, where the paper defines it, what it needs.
pub struct StrategyInfo {
    pub name: &'static str,
    pub summary: &'static str,
    /// Section and theorem of the paper, or the reference for a baseline.
    pub citation: &'static str,
    pub sensors: &'static [SensorKind],
    pub params: Vec<ParamSpec>,
    pub build: fn(&Params) -> Box<dyn Strategy>,
    /// What the guarantee needs from the scene (checked by the runner before any motion).
    pub preconditions: &'static [crate::precondition::Precondition],
}

impl StrategyInfo {
    /// Check user parameters against the declarations; fill defaults.
    pub fn resolve(&self, given: &BTreeMap<String, Value>) -> Result<Params> {
        resolve_params(&format!("strategy {}", self.name), &self.params, given)
    }

    pub fn to_value(&self) -> Value {
        json!({
            "name": self.name,
            "summary": self.summary,
            "citation": self.citation,
            "sensors": self.sensors.iter().map(|s| s.name()).collect::<Vec<_>>(),
            "params": self.params.iter().map(|p| p.to_value()).collect::<Vec<_>>(),
            "preconditions": self.preconditions.iter().map(|p| p.name()).collect::<Vec<_>>(),
        })
    }
}

/// Every strategy mapless knows, in a stable order.
pub fn registry() -> Vec<StrategyInfo> {
    crate::strategies::all()
}

pub fn find(name: &str) -> Result<StrategyInfo> {
    let all = registry();
    let names: Vec<&str> = all.iter().map(|s| s.name).collect();
    let joined = names.join(", ");
    all.into_iter()
        .find(|s| s.name == name)
        .ok_or_else(|| Error::Config(format!("unknown strategy {name:?} (known: {joined})")))
}
