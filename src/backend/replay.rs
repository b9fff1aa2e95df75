//! The replay backend: serves the observations of a recorded run log to the interpreter and checks,
//! step by step, that the interpreter asks for exactly the recorded trajectories. It never
//! re-simulates: a log recorded on a real robot replays with the robot's observations.

use super::{Backend, BackendError, GoalReport, Observation, Trajectory};
use crate::log::Recording;

/// The replay backend: the observations of a recorded log, served step by step after checking
/// that the interpreter asks for exactly the recorded trajectory.
pub struct Replay {
    steps: Vec<(Trajectory, Observation)>,
    goal: Option<([f64; 3], [f64; 3])>,
}

impl Replay {
    /// Serve this recording's actions and goal.
    pub fn new(recording: &Recording) -> Replay {
        let steps = recording.actions().map(|(_, t, o)| (*t, *o)).collect();
        Replay {
            steps,
            goal: recording.goal(),
        }
    }

    /// Steps recorded.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Whether no step was recorded.
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }
}

fn describe(t: &Trajectory) -> String {
    let p = |v: &[f64; 3]| format!("[{:.6}, {:.6}, {:.6}]", v[0], v[1], v[2]);
    format!(
        "from {} start {} direction {} within {:.6} m until {:?}",
        p(&t.from),
        p(&t.start),
        p(&t.direction),
        t.max_length,
        t.guard
    )
}

impl Backend for Replay {
    fn name(&self) -> &str {
        "replay"
    }

    fn execute(&mut self, step: usize, trajectory: &Trajectory) -> Result<Observation, BackendError> {
        let Some((recorded, observation)) = self.steps.get(step.wrapping_sub(1)) else {
            return Err(BackendError::Diverged(format!(
                "replay diverged at step {step}: the log ends after step {}, but the interpreter asked for {}",
                self.steps.len(),
                describe(trajectory)
            )));
        };
        if recorded != trajectory {
            return Err(BackendError::Diverged(format!(
                "replay diverged at step {step}: the log holds {}, the interpreter asked for {}",
                describe(recorded),
                describe(trajectory)
            )));
        }
        Ok(*observation)
    }

    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        match self.goal {
            Some((recorded, reached)) if recorded == target => Ok(GoalReport { reached }),
            Some((recorded, _)) => Err(BackendError::Diverged(format!(
                "replay diverged at the goal: the log holds the target {recorded:?}, the interpreter asked for {target:?}"
            ))),
            None => Err(BackendError::Diverged(format!(
                "replay diverged at the goal: the log ends before the goal motion (after {} steps)",
                self.steps.len()
            ))),
        }
    }
}

/// Resuming an interrupted run: the recorded steps are served (and verified) from the log, the
/// rest by the live backend.
pub struct Resume {
    replay: Replay,
    live: Box<dyn Backend>,
}

impl Resume {
    /// Replay `recording`'s steps, then go on with `live`.
    pub fn new(recording: &Recording, live: Box<dyn Backend>) -> Resume {
        Resume {
            replay: Replay::new(recording),
            live,
        }
    }
}

impl Backend for Resume {
    fn name(&self) -> &str {
        self.live.name()
    }

    fn execute(&mut self, step: usize, trajectory: &Trajectory) -> Result<Observation, BackendError> {
        if step <= self.replay.len() {
            self.replay.execute(step, trajectory)
        } else {
            self.live.execute(step, trajectory)
        }
    }

    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        if self.replay.goal.is_some() {
            self.replay.reach(target)
        } else {
            self.live.reach(target)
        }
    }
}
