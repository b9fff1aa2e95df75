//! Contact backends: what executes a guarded motion and reports what the sensor felt. A backend
//! sees trajectories and observations only, never the hierarchy.

pub mod process;
pub mod protocol;
pub mod replay;
pub mod sim;

use crate::tree::Guard;
use serde::{Deserialize, Serialize};

/// One primitive action as explicit geometry: a transfer from `from` to `start`, then a straight
/// guarded motion along `direction` of at most `max_length`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    pub from: [f64; 3],
    pub start: [f64; 3],
    pub direction: [f64; 3],
    pub max_length: f64,
    pub guard: Guard,
    pub speed: f64,
}

/// What the sensor reported for one guarded motion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Whether the guard fired before the motion's end.
    pub fired: bool,
    /// Distance along the motion at which it fired (m).
    pub distance: Option<f64>,
    /// Where the probe (its centre) stopped.
    pub end: [f64; 3],
    /// Contact force, if the backend measures one (N).
    pub force: Option<f64>,
}

impl Observation {
    /// The distance as the likelihood uses it: `INFINITY` when the guard did not fire.
    pub fn value(&self) -> f64 {
        match (self.fired, self.distance) {
            (true, Some(d)) => d,
            _ => f64::INFINITY,
        }
    }
}

/// What a backend reports after the goal motion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GoalReport {
    pub reached: [f64; 3],
}

/// A backend failure, with a message for the user.
#[derive(Clone, Debug, PartialEq)]
pub struct BackendError(pub String);

impl std::fmt::Display for BackendError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

pub trait Backend {
    /// A short name for logs (`sim`, `replay`, `process`).
    fn name(&self) -> &str;
    /// Execute step `step` (counted from 1) and report what was felt.
    fn execute(&mut self, step: usize, trajectory: &Trajectory) -> Result<Observation, BackendError>;
    /// Move to the goal.
    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError>;
}
