//! Run events and the run log: JSON Lines, one event per line, flushed after each event, so that a
//! crash leaves a valid prefix. The log is complete enough to replay a run: the header holds the
//! compiled tree, the seed and the truth; every action holds its trajectory and observation.
//! The writer (`JsonLines`) and the reader (`Recording`) live here together, so that the format
//! has one owner.

use crate::motion::{Observation, Trajectory};
use seqasub_lang::tree::TaskTree;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;

/// Version of the log format; bumped on incompatible changes. Version 7 says why a second
/// opinion was taken (`second_opinion`'s `reason`). Version 6 logs one `assimilated`
/// event per observation (instead of one `resampled` per tempering stage) and says what a
/// `recovery` kept; version 5 logs what samplers read (`drawn`); version 4 gives each action the
/// tail probability of its observation and may record a header's `overrides`; version 3 poses solids with a
/// rotation (roll, pitch, yaw), may record mesh files' hashes, blocked slides and lifted
/// transfers; version 2 gave boxes a yaw alone; version 1 nested expressions (2 writes them flat).
pub const LOG_VERSION: u32 = 8;

/// The belief at one moment, as the log records it.
#[derive(Clone, Default, Debug, PartialEq, Serialize, Deserialize)]
pub struct BeliefSummary {
    /// Each parameter's weighted mean (SI units, in the tree's order).
    pub mean: Vec<f64>,
    /// Each parameter's weighted standard deviation.
    pub std: Vec<f64>,
    /// Entropy over all parameters (nats).
    pub entropy: f64,
    /// The effective sample size of the weights.
    pub ess: f64,
    /// With discrete parameters, each parameter's values' probabilities in the file's order
    /// (empty for a continuous one); empty without discrete parameters. A discrete parameter's
    /// `mean` and `std` are its index's.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub probabilities: Vec<Vec<f64>>,
}

/// One candidate action's score at a lower-level choice.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CandidateScore {
    /// The candidate's index in its task's action set.
    pub index: usize,
    /// Its expected information gain over the task's parameters (nats).
    pub gain: f64,
    /// Its expected cost under the task's cost model.
    pub cost: f64,
    /// Gain over cost (eq. 13).
    pub score: f64,
}

/// One child's score at a higher-level choice.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChildScore {
    /// The child task.
    pub child: String,
    /// Whether it could be chosen (it has not run, and its anchors have succeeded).
    pub eligible: bool,
    /// Its expected gain (nats).
    pub gain: f64,
    /// Its expected cost.
    pub expected_cost: f64,
    /// Gain over cost (greedy) or the negated expected cost-to-go (pomdp); larger is better. Absent
    /// (`null`) when the child cannot be chosen now (a POMDP child whose preconditions have not
    /// succeeded).
    pub score: Option<f64>,
}

/// A mesh file a run used: its path as the hierarchy writes it, and the hash of its bytes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct AssetRecord {
    /// The path, relative to the hierarchy file's directory.
    pub path: String,
    /// `fingerprint_bytes` of the file.
    pub hash: String,
}

impl AssetRecord {
    /// The records of a tree's loaded assets, in the order of its shapes.
    pub fn of(tree: &TaskTree) -> Vec<AssetRecord> {
        tree.assets()
            .map(|a| AssetRecord {
                path: a.path.clone(),
                hash: a.mesh.as_ref().map_or_else(String::new, |m| m.hash.clone()),
            })
            .collect()
    }
}

/// One event of a run, as the log writes it: a JSON object tagged by `"event"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "event", rename_all = "snake_case")]
#[non_exhaustive]
pub enum Event {
    /// The first event: everything needed to replay the run.
    Header {
        /// `LOG_VERSION`.
        version: u32,
        /// FNV-1a 64 of the hierarchy file's text.
        file_hash: String,
        /// The file's name as given.
        file: String,
        /// The hierarchy file's text.
        #[serde(default)]
        source: String,
        /// The run's seed.
        seed: u64,
        /// The particle count.
        particles: usize,
        /// The backend's name (`sim`, `replay`, `process`).
        backend: String,
        /// The parameters' names, in the tree's order.
        param_names: Vec<String>,
        /// The true parameters, when known.
        truth: Option<BTreeMap<String, f64>>,
        /// The belief before any action.
        prior: BeliefSummary,
        /// The compiled tree.
        tree: Box<TaskTree>,
        /// The policy that chose the actions (`seqasub run --policy`); older logs are hierarchical.
        #[serde(default = "hierarchical")]
        policy: String,
        /// The mesh files the tree refers to, with their hashes (absent when there are none).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        assets: Vec<AssetRecord>,
        /// The priors replaced (`--priors-from`) and parameters fixed (`--set`) on the command
        /// line, already applied to `tree` (absent when there are none).
        #[serde(default, skip_serializing_if = "seqasub_lang::Overrides::is_empty")]
        overrides: seqasub_lang::Overrides,
    },
    /// A task started.
    TaskEntered {
        /// Its name.
        task: String,
        /// Its depth below the root (0).
        depth: usize,
        /// Its candidate actions, for a lower-level task.
        candidates: Option<usize>,
    },
    /// A lower-level task whose samplers read what is known when it starts (`estimate(..)`,
    /// `T.contact`) drew its candidates: the values read and the motions they gave.
    Drawn {
        /// The task.
        task: String,
        /// Per sampler, the values of its known quantities (SI units), in the tree's order.
        known: Vec<Vec<f64>>,
        /// Each candidate's start (m), in the order of the candidates.
        starts: Vec<[f64; 3]>,
        /// Each candidate's unit direction.
        directions: Vec<[f64; 3]>,
    },
    /// A higher-level task chose a child.
    Choice {
        /// The choosing task.
        task: String,
        /// `greedy` or `pomdp` (or a baseline's name).
        strategy: String,
        /// Every child's score.
        scores: Vec<ChildScore>,
        /// The child chosen.
        chosen: String,
    },
    /// A primitive action was executed and assimilated.
    Action {
        /// The step, counted from 1.
        step: usize,
        /// The task it belongs to.
        task: String,
        /// Its index in the task's action set.
        index: usize,
        /// What the backend executed.
        trajectory: Trajectory,
        /// What the backend reported.
        observation: Observation,
        /// Its cost under the task's model.
        cost: f64,
        /// The observation's posterior-predictive tail probability under the belief before it
        /// (how surprising it was: small is surprising; `Sensor::tail_probability`).
        tail: f64,
        /// The best candidates' scores at the choice.
        top: Vec<CandidateScore>,
        /// How safe the motion was planned to be: the shares of the belief's weight in which its
        /// start, and its transfer, came within the probe's clearance of a solid.
        #[serde(default)]
        risk: crate::world::Risk,
        /// How many candidates were withheld at the choice as unsafe.
        #[serde(default)]
        withheld: usize,
        /// The belief after the update.
        belief: BeliefSummary,
    },
    /// An observation was assimilated with at least one resampling (adaptive tempering with
    /// resample-move, `interp::rejuvenate`).
    Assimilated {
        /// The step whose observation it was.
        step: usize,
        /// Tempering stages.
        stages: usize,
        /// The lowest effective sample size after a stage's reweighting.
        lowest_ess: f64,
        /// Metropolis sweeps in all.
        sweeps: usize,
        /// Fraction of Metropolis moves accepted.
        acceptance: f64,
        /// Distinct particles at the end.
        distinct: usize,
        /// The stage cap or the work budget forced the last stage.
        truncated: bool,
    },
    /// The set was re-filtered from the prior: it was surprised by an observation, degenerate, or
    /// no longer explained the history.
    Recovery {
        /// The step.
        step: usize,
        /// Why, in words.
        reason: String,
        /// Whether the set kept explains every observation.
        explained_after: bool,
        /// Whether the re-filtered set was kept (its evidence was larger).
        kept: bool,
        /// The log evidence of the history under the old set (nats; `null` for none).
        evidence_before: Option<f64>,
        /// The log evidence under the re-filtered set.
        evidence_after: Option<f64>,
        /// The observation's tail probability under the re-filtered set before it.
        tail_after: f64,
        /// Tempering stages of the re-filtering.
        stages: usize,
        /// Metropolis sweeps of the re-filtering.
        sweeps: usize,
    },
    /// Before a task stopped on its thresholds, a set re-filtered from the prior into the whole
    /// history was merged with the belief (`interp::rejuvenate`).
    SecondOpinion {
        /// The last step executed.
        step: usize,
        /// The task about to stop.
        task: String,
        /// Why the sequential filter was doubted (a surprising observation, a truncated or
        /// degenerate assimilation, a re-filtering since the last second opinion).
        #[serde(default)]
        reason: String,
        /// The re-filtered set's share of the merge (its evidence against the belief's).
        share: f64,
        /// The largest difference of the two sets' means, in their combined standard deviations.
        mean_gap: f64,
        /// The log evidence of the history under the belief (nats; `null` for none).
        evidence_before: Option<f64>,
        /// The log evidence under the re-filtered set.
        evidence_after: Option<f64>,
        /// Every parameter's standard deviation before the merge.
        std_before: Vec<f64>,
        /// Every parameter's mean after the merge (the belief the task's end and the next task's
        /// samplers read).
        mean: Vec<f64>,
        /// Every parameter's standard deviation after the merge.
        std_after: Vec<f64>,
        /// Tempering stages of the re-filtering.
        stages: usize,
        /// Metropolis sweeps of the re-filtering and the merge.
        sweeps: usize,
    },
    /// A task ended.
    TaskLeft {
        /// Its name.
        task: String,
        /// Whether it reached its threshold.
        succeeded: bool,
        /// Why it ended, in words.
        reason: String,
        /// Primitive actions it executed.
        actions: usize,
    },
    /// The goal motion.
    Goal {
        /// The goal in the estimated world.
        target: [f64; 3],
        /// Where the backend reports the probe ended.
        reached: [f64; 3],
        /// The distance from `target` to the goal in the true world, when known.
        error_m: Option<f64>,
    },
    /// The backend could not execute a candidate (protocol version 2's `infeasible`): it is
    /// dropped and the next best is tried. No step is spent.
    Infeasible {
        /// The step the candidate would have been.
        step: usize,
        /// The task it belongs to.
        task: String,
        /// Its index in the task's action set.
        index: usize,
        /// What was asked.
        trajectory: Trajectory,
        /// The robot's reason.
        reason: String,
    },
    /// The backend says the probe is elsewhere than the last motion left it (a bridge's `at`
    /// after a resume, or at the start): the next transfer starts there.
    Relocated {
        /// The step about to be executed.
        step: usize,
        /// Where the interpreter thought the probe was.
        from: [f64; 3],
        /// Where the backend says it is.
        at: [f64; 3],
    },
}

fn hierarchical() -> String {
    "hierarchical".to_string()
}

/// Something that watches a run: the log file, the text narrator, a test.
pub trait Observer {
    /// Take one event; an error stops the run (`RunError::Log`).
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
    /// A log written to `out`, one flushed line per event.
    pub fn new(out: W) -> JsonLines<W> {
        JsonLines { out }
    }

    /// The writer, with everything written so far.
    pub fn into_inner(self) -> W {
        self.out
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
    fingerprint_bytes(text.as_bytes())
}

/// The FNV-1a hash of bytes, as 16 hex digits (a mesh file's hash in a log header).
pub fn fingerprint_bytes(bytes: &[u8]) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &byte in bytes {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{hash:016x}")
}

/// A recorded run, read from a JSON Lines log.
#[derive(Clone, Debug)]
pub struct Recording {
    /// Every event of the log, the header first.
    pub events: Vec<Event>,
}

/// Whether a line holds exactly what the log writer makes of its event: the same fields with the
/// same values, an extra field or a number written another way (`1` for `1.0`, `0.50` read
/// back as `0.5` is the same) refused; key order and spaces inside the line aside. serde_json
/// writes the shortest text that reads back to each number and reads numbers exactly
/// (`float_roundtrip`), so a line seqasub wrote always is.
fn canonical(line: &str, event: &Event) -> Result<(), String> {
    let written = serde_json::to_value(event).map_err(|e| e.to_string())?;
    let read: serde_json::Value = serde_json::from_str(line).map_err(|e| e.to_string())?;
    if written == read {
        return Ok(());
    }
    let (serde_json::Value::Object(w), serde_json::Value::Object(r)) = (&written, &read) else {
        return Err("it is not an object".into());
    };
    if let Some(extra) = r.keys().find(|k| !w.contains_key(*k)) {
        return Err(format!("a field seqasub does not write, `{extra}`"));
    }
    match w.iter().find(|(k, v)| r.get(*k) != Some(*v)) {
        Some((k, _)) => Err(format!("the field `{k}` written another way")),
        None => Err("a field written another way".into()),
    }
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
        let lines = complete.strip_suffix('\n').unwrap_or(complete);
        for (i, line) in lines.split('\n').enumerate() {
            if complete.is_empty() {
                break;
            }
            if line.trim().is_empty() {
                return Err(format!(
                    "line {} of the log is blank: a log holds one event a line, as seqasub writes it",
                    i + 1
                ));
            }
            if line.ends_with('\r') {
                return Err(format!(
                    "line {} of the log ends in CR LF: seqasub ends its lines with LF alone (was the log converted?)",
                    i + 1
                ));
            }
            if events.is_empty() {
                check_version(line)?;
            }
            let event: Event =
                serde_json::from_str(line).map_err(|e| format!("line {} of the log is not a run event: {e}", i + 1))?;
            canonical(line, &event).map_err(|why| {
                format!(
                    "line {} of the log is not as seqasub writes its event ({why}): it was edited",
                    i + 1
                )
            })?;
            events.push(event);
        }
        match events.first() {
            Some(Event::Header { .. }) => Ok(Recording { events }),
            Some(_) => Err("the log does not start with a header event".into()),
            None => Err(
                "the log is empty (the run wrote nothing before it stopped): there is nothing to replay or resume"
                    .into(),
            ),
        }
    }

    /// The header event (a recording always starts with one).
    pub fn header(&self) -> &Event {
        &self.events[0]
    }

    /// Every request of an `execute` the log records, in order: the actions (with their
    /// observation) and the candidates the backend found infeasible (with its reason).
    pub(crate) fn attempts(&self) -> impl Iterator<Item = (usize, &Trajectory, Result<&Observation, &str>)> {
        self.events.iter().filter_map(|e| match e {
            Event::Action {
                step,
                trajectory,
                observation,
                ..
            } => Some((*step, trajectory, Ok(observation))),
            Event::Infeasible {
                step,
                trajectory,
                reason,
                ..
            } => Some((*step, trajectory, Err(reason.as_str()))),
            _ => None,
        })
    }

    /// Where the backend relocated the probe: the step, how many attempts the log holds before
    /// it (a relocation after an `infeasible` comes between two attempts of one step), and where.
    pub(crate) fn relocations(&self) -> impl Iterator<Item = (usize, usize, [f64; 3])> {
        let mut attempts = 0;
        self.events.iter().filter_map(move |e| match e {
            Event::Action { .. } | Event::Infeasible { .. } => {
                attempts += 1;
                None
            }
            Event::Relocated { step, at, .. } => Some((*step, attempts, *at)),
            _ => None,
        })
    }

    /// How many requests the run sent its backend: every attempt, and the goal if it was reached.
    pub fn requests(&self) -> u64 {
        (self.attempts().count() + usize::from(self.goal().is_some())) as u64
    }

    pub(crate) fn goal(&self) -> Option<([f64; 3], [f64; 3])> {
        self.events.iter().find_map(|e| match e {
            Event::Goal { target, reached, .. } => Some((*target, *reached)),
            _ => None,
        })
    }
}

/// A header of another format version is refused by name, before its events are read with this
/// version's types.
fn check_version(first_line: &str) -> Result<(), String> {
    #[derive(Deserialize)]
    struct Versioned {
        event: String,
        version: Option<u32>,
    }
    match serde_json::from_str::<Versioned>(first_line) {
        Ok(Versioned {
            event,
            version: Some(version),
        }) if event == "header" && version != LOG_VERSION => Err(format!(
            "the log is of format version {version}; this seqasub reads version {LOG_VERSION}"
        )),
        _ => Ok(()),
    }
}

/// A list of `(name, number)` pairs as a JSON object in the list's order (a map would sort its
/// keys): a discrete parameter's values in the file's order.
pub mod ordered_map {
    use serde::de::{MapAccess, Visitor};
    use serde::{Deserializer, Serializer};

    /// Write the pairs as an object.
    pub fn serialize<S: Serializer>(pairs: &[(String, f64)], serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_map(pairs.iter().map(|(k, v)| (k, v)))
    }

    /// Read an object into pairs, in its order.
    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vec<(String, f64)>, D::Error> {
        struct Pairs;
        impl<'de> Visitor<'de> for Pairs {
            type Value = Vec<(String, f64)>;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an object of numbers")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut out = Vec::new();
                while let Some(pair) = map.next_entry::<String, f64>()? {
                    // Bounded by the input: a map is as long as the text that holds it.
                    out.push(pair);
                }
                Ok(out)
            }
        }
        deserializer.deserialize_map(Pairs)
    }
}
