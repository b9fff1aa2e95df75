//! The replay backend: serves the observations of a recorded run log to the interpreter and checks,
//! step by step, that the interpreter asks for exactly the recorded trajectories. It never
//! re-simulates: a log recorded on a real robot replays with the robot's observations.

use super::{Backend, BackendError, GoalReport, Observation, Trajectory};
use crate::log::Event;

/// A recorded run, read from a JSON Lines log.
#[derive(Clone, Debug)]
pub struct Recording {
    pub events: Vec<Event>,
}

impl Recording {
    /// Parse a log; a line that is not an event is an error naming the line, except an unfinished
    /// last line (no line break after it: the writer was killed mid-line), which is left out.
    pub fn parse(text: &str) -> Result<Recording, String> {
        let complete = match text.rfind('\n') {
            Some(i) if i + 1 < text.len() && serde_json::from_str::<Event>(&text[i + 1..]).is_err() => &text[..i + 1],
            None if !text.is_empty() && serde_json::from_str::<Event>(text).is_err() && !text.ends_with('\n') => "",
            _ => text,
        };
        let mut events = Vec::new();
        for (i, line) in complete.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let event: Event =
                serde_json::from_str(line).map_err(|e| format!("line {} of the log is not a run event: {e}", i + 1))?;
            events.push(event);
        }
        match events.first() {
            Some(Event::Header { .. }) => Ok(Recording { events }),
            Some(_) => Err("the log does not start with a header event".into()),
            None => Err("the log is empty".into()),
        }
    }

    pub fn header(&self) -> &Event {
        &self.events[0]
    }

    fn actions(&self) -> impl Iterator<Item = (usize, &Trajectory, &Observation)> {
        self.events.iter().filter_map(|e| match e {
            Event::Action {
                step,
                trajectory,
                observation,
                ..
            } => Some((*step, trajectory, observation)),
            _ => None,
        })
    }

    fn goal(&self) -> Option<([f64; 3], [f64; 3])> {
        self.events.iter().find_map(|e| match e {
            Event::Goal { target, reached, .. } => Some((*target, *reached)),
            _ => None,
        })
    }
}

pub struct Replay {
    steps: Vec<(Trajectory, Observation)>,
    goal: Option<([f64; 3], [f64; 3])>,
}

impl Replay {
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
            return Err(BackendError(format!(
                "replay diverged at step {step}: the log ends after step {}, but the interpreter asked for {}",
                self.steps.len(),
                describe(trajectory)
            )));
        };
        if recorded != trajectory {
            return Err(BackendError(format!(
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
            Some((recorded, _)) => Err(BackendError(format!(
                "replay diverged at the goal: the log holds the target {recorded:?}, the interpreter asked for {target:?}"
            ))),
            None => Err(BackendError(format!(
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
