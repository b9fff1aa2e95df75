//! Contact backends: what executes a guarded motion and reports what the sensor felt. A backend
//! sees trajectories and observations only, never the hierarchy.

#[cfg(all(feature = "process", unix))]
pub mod process;
pub mod protocol;
pub mod replay;
pub mod sim;

pub use crate::motion::{GoalReport, Motion, Observation, Outcome, Trajectory};
pub use sim::Simulator;

/// Why a backend could not execute a motion or report an observation. Each variant's
/// `Display` is the message `seqasub run` prints after `backend failed at step N: `.
#[derive(Debug)]
#[non_exhaustive]
pub enum BackendError {
    /// The bridge process could not be started.
    Start {
        /// The command line that was run.
        command: String,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The bridge exited, or closed its output, while seqasub still needed it.
    Exited {
        /// How it ended (`exit status 3`, `killed by a signal`).
        status: String,
        /// What seqasub was doing (`step 4 (request id 4)`).
        during: String,
        /// Whether it stopped reading requests (rather than stopped replying).
        stopped_reading: bool,
    },
    /// The bridge did not reply in time and was stopped.
    Timeout {
        /// The timeout (s).
        seconds: f64,
        /// What seqasub was waiting for.
        during: String,
    },
    /// The bridge said something that is not the protocol: not JSON, another message, another
    /// request id, another protocol version.
    Protocol(String),
    /// The bridge replied with an error message of its own.
    Reported {
        /// What seqasub was doing.
        during: String,
        /// The bridge's message.
        message: String,
    },
    /// The robot cannot do this motion (reach, IK, safety: protocol version 2's `infeasible`).
    /// For a candidate action the interpreter drops it and tries the next best; for the goal
    /// motion the run fails.
    Infeasible(String),
    /// An observation that cannot happen (a distance outside the motion, a fired guard without a
    /// distance, a position that is not finite).
    ImpossibleObservation(String),
    /// A replayed or resumed run asked for another motion than the log holds.
    Diverged(String),
    /// The contact force of an observation exceeded the limit the bridge stated at its handshake
    /// (`force_limit`): the robot's protective stop. The run ends as a fault.
    ProtectiveStop {
        /// The observation's force (N).
        force: f64,
        /// The bridge's limit (N).
        limit: f64,
    },
    /// Reading or writing failed.
    Io(std::io::Error),
    /// Anything else a backend has to say.
    Other(String),
}

/// Shown to a person, a backend error is one clean line: the bridge's own words in it (a reason,
/// an error message, an excerpt of what it printed) have their control characters, escape
/// sequences, bidirectional overrides and line breaks as `?` (`seqasub_lang::diagnostics::one_line`).
/// The log keeps the exact strings, as JSON.
impl std::fmt::Display for BackendError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let text = self.uncleaned();
        f.write_str(&seqasub_lang::diagnostics::one_line(&text))
    }
}

impl BackendError {
    /// The message with the bridge's words as they came.
    fn uncleaned(&self) -> String {
        use std::fmt::Write as _;
        let mut out = String::new();
        let f = &mut out;
        let _ = match self {
            BackendError::Start { command, source } => write!(f, "cannot start the bridge `{command}`: {source}"),
            BackendError::Exited {
                status,
                during,
                stopped_reading: true,
            } => write!(
                f,
                "the bridge exited ({status}) before {during}: it no longer reads its input"
            ),
            BackendError::Exited { status, during, .. } => {
                write!(f, "the bridge exited ({status}) during {during}, before replying")
            }
            BackendError::Timeout { seconds, during } => write!(
                f,
                "the bridge did not reply within {seconds:.1} s during {during} (see --timeout); it was stopped"
            ),
            BackendError::Reported { during, message } => {
                write!(f, "the bridge reported an error during {during}: {message}")
            }
            BackendError::Protocol(message)
            | BackendError::Infeasible(message)
            | BackendError::Diverged(message)
            | BackendError::Other(message) => f.write_str(message),
            BackendError::ImpossibleObservation(message) => write!(f, "impossible observation: {message}"),
            BackendError::ProtectiveStop { force, limit } => write!(
                f,
                "the contact force was {force:.1} N, above the bridge's force limit of {limit:.1} N: a protective stop"
            ),
            BackendError::Io(e) => write!(f, "{e}"),
        };
        out
    }
}

impl std::error::Error for BackendError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            BackendError::Start { source, .. } | BackendError::Io(source) => Some(source),
            _ => None,
        }
    }
}

/// What executes guarded motions: the simulator, a replayed log, a bridge process, or your own.
/// A backend sees trajectories and observations only, never the hierarchy.
pub trait Backend {
    /// A short name for logs (`sim`, `replay`, `process`).
    fn name(&self) -> &str;
    /// Get ready before the run's first request: a bridge's handshake, which the command line
    /// asks for before the narration begins, so that a bridge that cannot start or refuses the
    /// hierarchy is reported at once. The default: nothing to do.
    fn connect(&mut self) -> Result<(), BackendError> {
        Ok(())
    }
    /// Execute step `step` (counted from 1) and report what was felt.
    fn execute(&mut self, step: usize, trajectory: &Trajectory) -> Result<Observation, BackendError>;
    /// Move to the goal.
    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError>;
    /// Where the probe's centre is before step `step`, when the backend knows better than the
    /// last motion's end (a bridge's `at` at the start or after a resume); asked once per request.
    /// The default: it does not say.
    fn position(&mut self, _step: usize) -> Result<Option<[f64; 3]>, BackendError> {
        Ok(None)
    }
    /// What the backend let pass that the run's report should warn of (a bridge's probe that
    /// differs from the hierarchy's, under `--allow-probe-mismatch`). The default: nothing.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }
}
