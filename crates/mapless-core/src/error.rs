//! Typed errors. Each names the place (a JSON path such as `obstacles[3].vertices[1]`) and why.
//! The Python binding maps each variant once onto the `mapless.MaplessError` hierarchy.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// Not JSON, truncated JSON, or JSON of the wrong shape.
    #[error("{0}")]
    Parse(String),
    /// Valid JSON whose content breaks the scene format: `at` is the JSON path.
    #[error("{at}: {msg}")]
    Invalid { at: String, msg: String },
    /// Two obstacles whose interiors overlap.
    #[error("obstacles[{i}] and obstacles[{j}] overlap: {msg}")]
    Overlap { i: usize, j: usize, msg: String },
    /// An unknown strategy, parameter, sensor or family, or a bad parameter value.
    #[error("{0}")]
    Config(String),
    /// A strategy or sensor that cannot run on this scene (e.g. a 3-D scene with a 2-D strategy).
    #[error("{0}")]
    Unsupported(String),
}

impl Error {
    pub fn invalid(at: impl Into<String>, msg: impl Into<String>) -> Error {
        Error::Invalid { at: at.into(), msg: msg.into() }
    }
    /// Short machine-readable kind, used by the binding to pick the Python exception class.
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Parse(_) => "parse",
            Error::Invalid { .. } | Error::Overlap { .. } => "invalid",
            Error::Config(_) => "config",
            Error::Unsupported(_) => "unsupported",
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
