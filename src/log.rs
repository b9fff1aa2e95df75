//! Run events and the run log: JSON Lines, one event per line, flushed after each event, so that a
//! crash leaves a valid prefix. The log is complete enough to replay a run: the header holds the
//! compiled tree, the seed and the truth; every action holds its trajectory and observation.

use crate::backend::{Observation, Trajectory};
use crate::tree::TaskTree;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;

/// Version of the log format; bumped on incompatible changes.
pub const LOG_VERSION: u32 = 1;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BeliefSummary {
    pub mean: Vec<f64>,
    pub std: Vec<f64>,
    /// Entropy over all parameters (nats).
    pub entropy: f64,
    pub ess: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CandidateScore {
    pub index: usize,
    pub gain: f64,
    pub cost: f64,
    pub score: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChildScore {
    pub child: String,
    pub eligible: bool,
    pub gain: f64,
    pub expected_cost: f64,
    /// Gain over cost (greedy) or the negated expected cost-to-go (pomdp); larger is better.
    pub score: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum Event {
    Header {
        version: u32,
        /// FNV-1a 64 of the hierarchy file's text.
        file_hash: String,
        file: String,
        /// The hierarchy file's text.
        #[serde(default)]
        source: String,
        seed: u64,
        particles: usize,
        backend: String,
        param_names: Vec<String>,
        truth: Option<BTreeMap<String, f64>>,
        prior: BeliefSummary,
        tree: Box<TaskTree>,
        /// The policy that chose the actions (`seqasub run --policy`); older logs are hierarchical.
        #[serde(default = "hierarchical")]
        policy: String,
    },
    TaskEntered {
        task: String,
        depth: usize,
        candidates: Option<usize>,
    },
    Choice {
        task: String,
        strategy: String,
        scores: Vec<ChildScore>,
        chosen: String,
    },
    Action {
        step: usize,
        task: String,
        index: usize,
        trajectory: Trajectory,
        observation: Observation,
        cost: f64,
        top: Vec<CandidateScore>,
        belief: BeliefSummary,
    },
    Resampled {
        step: usize,
        ess_before: f64,
        /// Fraction of Metropolis moves accepted.
        acceptance: f64,
    },
    Recovery {
        step: usize,
        reason: String,
        explained_after: bool,
    },
    TaskLeft {
        task: String,
        succeeded: bool,
        reason: String,
        actions: usize,
    },
    Goal {
        target: [f64; 3],
        reached: [f64; 3],
        error_m: Option<f64>,
    },
}

fn hierarchical() -> String {
    "hierarchical".to_string()
}

/// Something that watches a run: the log file, the text narrator, a test.
pub trait Observer {
    fn event(&mut self, event: &Event) -> std::io::Result<()>;
}

/// Collects events in memory.
#[derive(Default)]
pub struct Recorder(pub Vec<Event>);

impl Observer for Recorder {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        self.0.push(event.clone());
        Ok(())
    }
}

/// The JSON Lines run log.
pub struct JsonLines<W: Write> {
    out: W,
}

impl<W: Write> JsonLines<W> {
    pub fn new(out: W) -> JsonLines<W> {
        JsonLines { out }
    }
}

impl<W: Write> Observer for JsonLines<W> {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        serde_json::to_writer(&mut self.out, event)?;
        self.out.write_all(b"\n")?;
        self.out.flush()
    }
}

/// FNV-1a, 64 bits, as 16 hex digits: a stable fingerprint of a file's text.
pub fn fingerprint(text: &str) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in text.bytes() {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{hash:016x}")
}
