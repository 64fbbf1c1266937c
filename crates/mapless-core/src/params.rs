//! Declared parameters, one type for strategies, families and adversaries (OMPL's
//! `declareParam`): each declares a list of [`ParamSpec`], and [`resolve_params`] checks what a
//! user gave against it (unknown name, wrong type, out of range: an error naming the owner and
//! the parameter) and fills the defaults.

use crate::error::{Error, Result};
use serde_json::{json, Map, Value};
use std::collections::BTreeMap;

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
    pub fn check(&self, owner: &str, v: &Value) -> Result<Value> {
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

/// The declarations as a JSON list (`[{name, type, default, min, max, choices, help}, ...]`),
/// the shape every registry's `to_value` uses.
pub fn specs_value(specs: &[ParamSpec]) -> Value {
    Value::Array(specs.iter().map(|p| p.to_value()).collect())
}
