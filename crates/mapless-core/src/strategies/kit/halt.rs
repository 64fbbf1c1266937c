//! Why a building block (or a whole strategy) stopped early, and the run's outcome from it.

use crate::robot::Robot;

/// Why a building block (or a whole strategy) stopped early. `?` carries these up: the world
/// saying "target" ends every loop at once.
#[derive(Clone, Debug, PartialEq)]
pub enum Halt {
    /// The world reports the robot on the target.
    Reached,
    /// The distance or motion budget ran out.
    Budget,
    /// A precondition of the paper failed, or an invariant broke; the reason says which.
    Failed(String),
}

pub type HaltOr<T> = std::result::Result<T, Halt>;

impl Halt {
    pub fn outcome(self) -> crate::strategy::Outcome {
        use crate::strategy::Outcome;
        match self {
            Halt::Reached => Outcome::Reached,
            Halt::Budget => Outcome::Budget("distance or motion budget exhausted".into()),
            Halt::Failed(s) => Outcome::Failed(s),
        }
    }
}

pub fn fail<T>(s: impl Into<String>) -> HaltOr<T> {
    Err(Halt::Failed(s.into()))
}

/// The outcome of a whole strategy run: the world decides arrival; a run that returned without
/// reaching the target failed with `unfinished` as the reason.
pub fn outcome_of<T>(robot: &Robot, r: HaltOr<T>, unfinished: &str) -> crate::strategy::Outcome {
    match r {
        Ok(_) if robot.reached() => crate::strategy::Outcome::Reached,
        Ok(_) => crate::strategy::Outcome::Failed(unfinished.into()),
        Err(e) => e.outcome(),
    }
}
