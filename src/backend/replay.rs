//! The replay backend: serves the observations of a recorded run log to the interpreter and checks,
//! step by step, that the interpreter asks for exactly the recorded trajectories. It never
//! re-simulates: a log recorded on a real robot replays with the robot's observations.

use super::{Backend, BackendError, GoalReport, Observation, Trajectory};
use crate::log::Recording;

/// The replay backend: the observations of a recorded log, served step by step after checking
/// that the interpreter asks for exactly the recorded trajectory.
pub struct Replay {
    /// Every recorded request of an `execute`, in order: its step, its trajectory, and the
    /// observation or the backend's reason it was infeasible.
    attempts: Vec<(usize, Trajectory, Result<Observation, String>)>,
    next: usize,
    /// Where the probe was relocated: the step, the attempts before it, and where.
    relocations: Vec<(usize, usize, [f64; 3])>,
    next_relocation: usize,
    goal: Option<([f64; 3], [f64; 3])>,
}

impl Replay {
    /// Serve this recording's actions and goal.
    pub fn new(recording: &Recording) -> Replay {
        let attempts = recording
            .attempts()
            .map(|(step, t, o)| (step, *t, o.copied().map_err(str::to_string)))
            .collect();
        Replay {
            attempts,
            next: 0,
            relocations: recording.relocations().collect(),
            next_relocation: 0,
            goal: recording.goal(),
        }
    }

    /// Steps recorded (actions executed).
    pub fn len(&self) -> usize {
        self.attempts.iter().filter(|(_, _, o)| o.is_ok()).count()
    }

    /// Whether no step was recorded.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether a recorded request is still to be served.
    pub fn has_next(&self) -> bool {
        self.next < self.attempts.len()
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
        let Some((recorded_step, recorded, outcome)) = self.attempts.get(self.next) else {
            return Err(BackendError::Diverged(format!(
                "replay diverged at step {step}: the log ends after step {}, but the interpreter asked for {}",
                self.len(),
                describe(trajectory)
            )));
        };
        if *recorded_step != step || recorded != trajectory {
            return Err(BackendError::Diverged(format!(
                "replay diverged at step {step}: the log holds {} at step {recorded_step}, the interpreter asked for {}",
                describe(recorded),
                describe(trajectory)
            )));
        }
        self.next += 1;
        match outcome {
            Ok(observation) => Ok(*observation),
            Err(reason) => Err(BackendError::Infeasible(reason.clone())),
        }
    }

    fn position(&mut self, step: usize) -> Result<Option<[f64; 3]>, BackendError> {
        match self.relocations.get(self.next_relocation) {
            Some((at_step, before, at)) if *at_step == step && *before == self.next => {
                self.next_relocation += 1;
                Ok(Some(*at))
            }
            _ => Ok(None),
        }
    }

    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        match self.goal {
            Some((recorded, reached)) if recorded == target => Ok(GoalReport { reached }),
            Some((recorded, _)) => Err(BackendError::Diverged(format!(
                "replay diverged at the goal: the log holds the target {recorded:?}, the interpreter asked for {target:?}"
            ))),
            None => Err(BackendError::Diverged(format!(
                "replay diverged at the goal: the log ends before the goal motion (after {} steps)",
                self.len()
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

    fn connect(&mut self) -> Result<(), BackendError> {
        self.live.connect()
    }

    fn warnings(&self) -> Vec<String> {
        self.live.warnings()
    }

    fn execute(&mut self, step: usize, trajectory: &Trajectory) -> Result<Observation, BackendError> {
        if self.replay.has_next() {
            self.replay.execute(step, trajectory)
        } else {
            self.live.execute(step, trajectory)
        }
    }

    fn position(&mut self, step: usize) -> Result<Option<[f64; 3]>, BackendError> {
        if self.replay.has_next() {
            self.replay.position(step)
        } else {
            // A relocation the log recorded for this step, else where the live robot says it is.
            match self.replay.position(step)? {
                Some(at) => Ok(Some(at)),
                None => self.live.position(step),
            }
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
