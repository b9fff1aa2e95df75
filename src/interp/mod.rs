//! Algorithm 1 (SeqASUB): execute a task tree against a backend.
//!
//! A lower-level task draws its action set when it starts, then repeatedly picks the unexecuted
//! action with the largest information gain (over the parameters it localises) per expected cost
//! (eq. 13), executes it, and updates the belief, until a termination term holds, its actions run
//! out, or no action gains more than the task's `gain` threshold (`DEFAULT_MIN_GAIN` if none).
//! A higher-level task picks among its eligible children greedily (eq. 15) or with a small POMDP
//! (Section III-C.1, `higher.rs`); each child runs at most once. The root then reaches its goal in
//! the estimated world (the posterior mean).
//!
//! Each observation is assimilated by adaptive tempering with resample-move (`rejuvenate.rs`).
//! Unexplained observations: when less than `CONSISTENT_MASS` of the belief predicts some
//! observation of the history within `EXPLAINED_SIGMA` sigma (or its kind, event or none), the run
//! logs a `recovery` event, draws a fresh set from the prior and anneals it into the whole history
//! (`recover`); the run goes on either way and the event says whether the new set explains it.

mod baselines;
mod higher;
mod mixture;
mod rejuvenate;

pub use baselines::Policy;

use crate::backend::{Backend, BackendError, Observation, Trajectory};
use crate::belief::Belief;
use crate::gain::{Prepared, Sensor, centred_values};
use crate::log::{BeliefSummary, CandidateScore, Event, Observer};
use crate::motion::Motion;
use crate::seed::{STREAM_PLANNER, STREAM_POLICY, STREAM_TRUTH, derive_seed};
use crate::trajectory::{action_cost, distance, draw};
use crate::world::{Risk, Segment, TRANSFER_RISK, TransferPlan, TransferPlanner, WorldSet, transfer_length, travelled};
use nalgebra::DMatrix;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use seqasub_lang::tree::{CostModel, TaskId, TaskKind, TaskTree, Termination, eval_vec};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A task stops when its best action gains less than this (nats), unless it sets `gain < ...`.
pub const DEFAULT_MIN_GAIN: f64 = 1e-4;
/// An observation is explained when some particle predicts it within this many sigma.
pub const EXPLAINED_SIGMA: f64 = 5.0;
/// How many candidates each action event lists.
const TOP_CANDIDATES: usize = 3;
/// How many of the last motions' paths the transfer planner holds the belief's worlds to
/// (`Planner::swept`).
const SWEPT: usize = 32;

/// How to run a tree, validated: a seed, a particle count in `1..=MAX_PARTICLES`, the policy,
/// the truth when it is known, and optional caps. Built with [`RunConfig::new`] (or
/// [`RunConfig::for_tree`], the file's own settings) and the `with_*` methods.
#[derive(Clone, Debug, PartialEq)]
pub struct RunConfig {
    seed: u64,
    particles: usize,
    truth: Option<Vec<f64>>,
    policy: Policy,
    max_actions: Option<usize>,
    snapshots: bool,
    step_snapshots: bool,
    selections: bool,
    final_belief: bool,
}

impl RunConfig {
    /// A run with this seed and this many particles; `Err` when the count is 0 or above
    /// [`MAX_PARTICLES`](seqasub_lang::MAX_PARTICLES).
    pub fn new(seed: u64, particles: usize) -> Result<RunConfig, RunError> {
        if particles == 0 || particles as u64 > seqasub_lang::MAX_PARTICLES {
            return Err(RunError::Config(format!(
                "the particle count must lie in 1..={}, found {particles}",
                seqasub_lang::MAX_PARTICLES
            )));
        }
        Ok(RunConfig {
            seed,
            particles,
            truth: None,
            policy: Policy::Hierarchical,
            max_actions: None,
            snapshots: false,
            step_snapshots: false,
            selections: false,
            final_belief: false,
        })
    }

    /// The file's own settings: its `belief { particles, seed }` (seed 0 when it has none).
    pub fn for_tree(tree: &TaskTree) -> RunConfig {
        RunConfig {
            seed: tree.belief.seed.unwrap_or(0),
            particles: tree.belief.particles.max(1),
            truth: None,
            policy: Policy::Hierarchical,
            max_actions: None,
            snapshots: false,
            step_snapshots: false,
            selections: false,
            final_belief: false,
        }
    }

    /// Another seed.
    pub fn with_seed(mut self, seed: u64) -> RunConfig {
        self.seed = seed;
        self
    }

    /// The true parameters, when known (a simulation): they enter the report's errors and the log's
    /// header only. Their count is checked against the tree when the run starts.
    pub fn with_truth(mut self, truth: Vec<f64>) -> RunConfig {
        self.truth = Some(truth);
        self
    }

    /// How actions are chosen: SeqASUB ([`Policy::Hierarchical`], the default) or a baseline.
    pub fn with_policy(mut self, policy: Policy) -> RunConfig {
        self.policy = policy;
        self
    }

    /// A cap on the run's primitive actions (every policy stops there), besides the file's budgets.
    pub fn with_max_actions(mut self, max_actions: usize) -> RunConfig {
        self.max_actions = Some(max_actions);
        self
    }

    /// Keep a few hypotheses at the start and after every lower-level task
    /// ([`RunReport::snapshots`]).
    pub fn with_snapshots(mut self, snapshots: bool) -> RunConfig {
        self.snapshots = snapshots;
        self
    }

    /// Keep the whole final belief: every particle and its weight ([`RunReport::belief`]; the
    /// Python package's `Run.particles`).
    pub fn with_final_belief(mut self, final_belief: bool) -> RunConfig {
        self.final_belief = final_belief;
        self
    }

    /// Keep a few hypotheses after every primitive action too (labelled `step N`; the viewer's).
    pub fn with_step_snapshots(mut self, step_snapshots: bool) -> RunConfig {
        self.step_snapshots = step_snapshots;
        self
    }

    /// Keep the inputs of every greedy selection step: the whole belief, the candidates and which
    /// of them had run ([`RunReport::selections`]; for tests that check the gain against the exact
    /// reference at every step of a run).
    pub fn with_selections(mut self, selections: bool) -> RunConfig {
        self.selections = selections;
        self
    }

    /// The run's seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The particle count.
    pub fn particles(&self) -> usize {
        self.particles
    }

    /// The policy.
    pub fn policy(&self) -> Policy {
        self.policy
    }

    /// The truth, when given.
    pub fn truth(&self) -> Option<&[f64]> {
        self.truth.as_deref()
    }
}

/// Where a run's tree came from, for the log's header: the file's name, its text (kept so that a
/// replay can recompile it) and the text's fingerprint.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunMetadata {
    /// The file's name as given.
    pub file: String,
    /// [`fingerprint`](crate::log::fingerprint) of the text.
    pub file_hash: String,
    /// The hierarchy file's text.
    pub source: String,
    /// The priors replaced and parameters fixed on the command line, already applied to the tree
    /// (recorded so that a replay rebuilds the same tree from `source`).
    pub overrides: seqasub_lang::Overrides,
}

impl RunMetadata {
    /// The metadata of a file's text.
    pub fn new(file: impl Into<String>, source: impl Into<String>) -> RunMetadata {
        let source = source.into();
        RunMetadata {
            file: file.into(),
            file_hash: crate::log::fingerprint(&source),
            source,
            overrides: seqasub_lang::Overrides::default(),
        }
    }
}

/// Hypotheses of the belief at one moment of a run, for plots: `SNAPSHOT_PARTICLES` particles
/// taken at evenly spaced quantiles of the weight (no randomness, so a run is unchanged by it).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Snapshot {
    /// `start`, or the name of the task that just ended.
    pub label: String,
    /// Primitive actions executed so far.
    pub step: usize,
    /// The hypotheses, each a parameter vector.
    pub particles: Vec<Vec<f64>>,
}

/// How many hypotheses a snapshot keeps.
pub const SNAPSHOT_PARTICLES: usize = 40;

/// How one task ended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskReport {
    /// The task's name.
    pub task: String,
    /// Whether it reached its localisation threshold (or, without one, did its work).
    pub succeeded: bool,
    /// Why it ended, in words (`std(z) < 5 mm`, `budget of 8 actions spent`).
    pub reason: String,
    /// Primitive actions it executed (its descendants' included).
    pub actions: usize,
}

/// A parameter's posterior: the belief's weighted mean and standard deviation, as JSON
/// `{"mean": .., "std": ..}`; for a discrete parameter its values' probabilities, as JSON
/// `{"mode": "mug", "probabilities": {"mug": 0.98, "can": 0.02}}` (in the file's order).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "EstimateForm", into = "EstimateForm")]
pub struct Estimate {
    /// The weighted mean (SI units); for a discrete parameter the index of its most probable
    /// value.
    pub mean: f64,
    /// The weighted standard deviation (SI units); for a discrete parameter the probability
    /// that it is not its most probable value.
    pub std: f64,
    /// A discrete parameter's values and their probabilities, in the file's order.
    pub values: Option<Vec<(String, f64)>>,
}

impl Estimate {
    /// A discrete parameter's estimate from its values' probabilities.
    pub fn discrete(values: Vec<(String, f64)>) -> Estimate {
        let (mode, p) = values
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |a, (i, v)| if v.1 > a.1 { (i, v.1) } else { a });
        Estimate {
            mean: mode as f64,
            std: (1.0 - p).max(0.0),
            values: Some(values),
        }
    }

    /// A discrete parameter's most probable value.
    pub fn mode(&self) -> Option<&str> {
        self.values.as_ref()?.get(self.mean as usize).map(|v| v.0.as_str())
    }
}

/// `Estimate` as JSON.
#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum EstimateForm {
    Discrete {
        mode: String,
        #[serde(with = "crate::log::ordered_map")]
        probabilities: Vec<(String, f64)>,
    },
    Continuous {
        mean: f64,
        std: f64,
    },
}

impl From<EstimateForm> for Estimate {
    fn from(form: EstimateForm) -> Estimate {
        match form {
            EstimateForm::Continuous { mean, std } => Estimate {
                mean,
                std,
                values: None,
            },
            EstimateForm::Discrete { mode, probabilities } => {
                let index = probabilities.iter().position(|v| v.0 == mode).unwrap_or(0);
                let p = probabilities.get(index).map_or(0.0, |v| v.1);
                Estimate {
                    mean: index as f64,
                    std: (1.0 - p).max(0.0),
                    values: Some(probabilities),
                }
            }
        }
    }
}

impl From<Estimate> for EstimateForm {
    fn from(e: Estimate) -> EstimateForm {
        match e.values {
            None => EstimateForm::Continuous {
                mean: e.mean,
                std: e.std,
            },
            Some(probabilities) => EstimateForm::Discrete {
                mode: probabilities
                    .get(e.mean as usize)
                    .map_or_else(String::new, |v| v.0.clone()),
                probabilities,
            },
        }
    }
}

/// A parameter's true value in a report: a number (SI units), or a discrete parameter's value
/// by name.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum TrueValue {
    Number(f64),
    Named(String),
}

impl TrueValue {
    /// The number, or `None` for a named value.
    pub fn number(&self) -> Option<f64> {
        match self {
            TrueValue::Number(v) => Some(*v),
            TrueValue::Named(_) => None,
        }
    }
}

impl std::fmt::Display for TrueValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TrueValue::Number(v) => write!(f, "{v:.4}"),
            TrueValue::Named(name) => write!(f, "{name}"),
        }
    }
}

/// The outcome of a run; its JSON form is `seqasub run --format json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunReport {
    /// The run's seed.
    pub seed: u64,
    /// The particle count.
    pub particles: usize,
    /// The goal, in the estimated world (the posterior mean).
    pub goal: [f64; 3],
    /// Distance from the goal as commanded (in the estimated world) to the goal in the true
    /// world, when the truth is known.
    pub goal_error_m: Option<f64>,
    /// Where the backend reports the probe ended after the goal motion (m).
    #[serde(default)]
    pub reached: [f64; 3],
    /// Guarded motions executed.
    pub primitive_actions: usize,
    /// The actions' costs under their tasks' cost models.
    pub total_cost: f64,
    /// The goal motion's cost when the last action's model measures motion (`path_length`, `time`),
    /// else 0: under count-based models the goal motion is not an action.
    #[serde(default)]
    pub goal_cost: f64,
    /// Length of every transfer and guarded motion, and of the goal motion (m).
    pub path_length_m: f64,
    /// The tasks in the order they started.
    pub task_order: Vec<String>,
    /// Every localisation threshold holds at the end (`thresholds_met`) and the run is
    /// `consistent`.
    pub succeeded: bool,
    /// Every localisation threshold of the file (each task's `std`, `entropy`, `p` terms) holds
    /// on the final belief.
    #[serde(default)]
    pub thresholds_met: bool,
    /// The observations are plausible under the model: Fisher's combination of their
    /// posterior-predictive tail probabilities is at least [`CONSISTENCY_P`], and no recovery was
    /// needed.
    #[serde(default)]
    pub consistent: bool,
    /// Fisher's combined tail probability of the run's observations.
    #[serde(default)]
    pub consistency_p: f64,
    /// What a user should know: an inconsistency (naming the surprising steps and recoveries), an
    /// unmet threshold.
    #[serde(default)]
    pub warnings: Vec<String>,
    /// The true parameters, when known (a discrete parameter's by its value's name).
    pub truth: Option<BTreeMap<String, TrueValue>>,
    /// Every parameter's posterior at the end.
    pub posterior: BTreeMap<String, Estimate>,
    /// Every task that ran, in the order they ended.
    pub tasks: Vec<TaskReport>,
    /// Observations that needed resampling.
    pub resamplings: usize,
    /// Times the set was re-filtered from the prior (`recovery` events; kept or not).
    pub recoveries: usize,
    /// The mode census of the final belief over the parameters the localisation thresholds
    /// name (every parameter when none does): how many separated modes hold more than 1 % of
    /// the weight. A threshold does not hold on a belief with more than one.
    pub modes: usize,
    /// Every contact that was not a guard's: a transfer that ran into an object in the world the
    /// backend reports (the simulator's truth). A safe run has none.
    #[serde(default)]
    pub collisions: Vec<CollisionReport>,
    /// Wall-clock seconds spent choosing actions and subtasks (not in the JSON: it is the one
    /// quantity that differs between identical runs).
    #[serde(skip)]
    pub plan_time_s: f64,
    /// How many choices were made (actions, subtasks, and the final choices to stop).
    #[serde(skip)]
    pub decisions: usize,
    /// Hypotheses at the start and after each lower-level task, when asked for
    /// ([`RunConfig::with_snapshots`]).
    #[serde(skip)]
    pub snapshots: Vec<Snapshot>,
    /// Every greedy selection step's inputs, when asked for ([`RunConfig::with_selections`]).
    #[serde(skip)]
    pub selections: Vec<Selection>,
    /// The final belief, when asked for ([`RunConfig::with_final_belief`]).
    #[serde(skip)]
    pub belief: Option<FinalBelief>,
}

/// The final belief of a run: every particle (a parameter vector, in the tree's order, a discrete
/// parameter's as its value's index) and its normalised weight.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FinalBelief {
    /// The parameters per particle.
    pub dim: usize,
    /// The particles, row after row (`len() == weights.len() * dim`).
    pub particles: Vec<f64>,
    /// The weights, adding up to 1.
    pub weights: Vec<f64>,
}

/// The inputs of one greedy selection step: the belief it scored against, the task's parameters,
/// the candidates and which had run, and the candidate chosen.
#[derive(Clone, Debug, PartialEq)]
pub struct Selection {
    /// The task.
    pub task: String,
    /// Primitive actions executed before it.
    pub step: usize,
    /// The belief the candidates were scored against.
    pub belief: Belief,
    /// The parameters the gain is over.
    pub localizes: Vec<usize>,
    /// The task's candidate actions.
    pub candidates: Vec<Motion>,
    /// Which candidates had run (they were not scored).
    pub executed: Vec<bool>,
    /// The candidate chosen.
    pub chosen: usize,
}

/// The consistency check of a run's observations. Each observation's posterior-predictive tail
/// probability (`Sensor::tail_probability`, under the belief before it) is uniform when the model
/// is right; Fisher's method combines them (`-2 sum ln p` is chi-squared with `2n` degrees of
/// freedom). A run is consistent when the combined probability is at least `CONSISTENCY_P` and
/// the belief never had to be redrawn from the prior.
struct Consistency {
    consistent: bool,
    p_value: f64,
    warnings: Vec<String>,
}

/// The combined tail probability below which a run's observations are called jointly
/// implausible: one run in a thousand of a right model is flagged.
pub const CONSISTENCY_P: f64 = 1e-3;
/// An observation this improbable is named in an inconsistent run's warnings.
pub const SURPRISING_TAIL: f64 = 1e-3;

/// Why a run stopped before its end.
#[derive(Debug)]
#[non_exhaustive]
pub enum RunError {
    /// The backend failed at this step (counted from 1).
    Backend {
        /// The step.
        step: usize,
        /// What went wrong.
        error: BackendError,
    },
    /// The backend could not get ready before the first motion (a bridge that did not start, or
    /// refused the hierarchy at its handshake).
    Connect(BackendError),
    /// The backend failed during the goal motion (an infeasible goal among the reasons).
    Goal(BackendError),
    /// An observer (the log file, a callback) failed to take an event.
    Log(std::io::Error),
    /// The configuration does not fit the tree (a truth of the wrong length, ...).
    Config(String),
    /// The chosen policy cannot run on this tree, and why.
    Policy(String),
    /// A bug in seqasub: please report it.
    Internal(String),
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Backend { step, error } => write!(f, "backend failed at step {step}: {error}"),
            RunError::Goal(BackendError::Infeasible(reason)) => {
                write!(f, "the goal motion is infeasible for the robot: {reason}")
            }
            RunError::Goal(error) => write!(f, "backend failed during the goal motion: {error}"),
            RunError::Connect(error) => write!(f, "backend failed before the first motion: {error}"),
            RunError::Log(e) => write!(f, "run log: {e}"),
            RunError::Config(m) | RunError::Policy(m) => f.write_str(m),
            RunError::Internal(m) => write!(f, "internal error: {m}; this is a bug in seqasub, please report it"),
        }
    }
}

impl std::error::Error for RunError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RunError::Backend { error, .. } | RunError::Goal(error) | RunError::Connect(error) => Some(error),
            RunError::Log(e) => Some(e),
            _ => None,
        }
    }
}

/// The simulated truth of a run with this seed: one draw from the prior (`seqasub run` without
/// `--truth`, and every run of `seqasub experiment`).
pub fn draw_truth(tree: &TaskTree, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, STREAM_TRUTH));
    Belief::from_prior(tree, 1, &mut rng).particle(0).to_vec()
}

struct Executed {
    segment: Segment,
    observed: f64,
    /// The motion's sensor (its task's noise and miss probability, else the probe's).
    sensor: Sensor,
    /// `Sensor::log_likelihood`'s logarithms for this observation, taken once: of `1 - miss`,
    /// of the Gaussian's normaliser, and of the likelihood where a world predicts no event.
    log_hit: f64,
    log_norm: f64,
    log_none: f64,
    /// An upper bound of `log_likelihood_of` over every prediction, at least 0: the Metropolis
    /// moves' early rejection (`rejuvenate::Posterior::log_target_above`).
    log_most: f64,
}

impl Executed {
    fn new(segment: Segment, observed: f64, sensor: Sensor) -> Executed {
        let log_hit = (1.0 - sensor.miss).ln();
        let log_norm = (sensor.sigma * (2.0 * std::f64::consts::PI).sqrt()).ln();
        let log_none = sensor.log_likelihood(observed, f64::INFINITY);
        // The Gaussian's peak, a world that predicts no event, and the probabilities (at most 1)
        // of the kinds of outcome.
        let peak = if observed.is_finite() { log_hit - log_norm } else { 0.0 };
        // (`f64::max` passes over a NaN.)
        let log_most = peak.max(log_none).max(0.0);
        Executed {
            segment,
            observed,
            sensor,
            log_hit,
            log_norm,
            log_none,
            log_most,
        }
    }

    /// Log-likelihood of this observation where a world predicts `predicted`: the same bits as
    /// `Sensor::log_likelihood`, without its logarithms (the Metropolis moves' innermost call).
    #[inline]
    fn log_likelihood_of(&self, predicted: f64) -> f64 {
        if !predicted.is_finite() {
            self.log_none
        } else if self.observed.is_finite() {
            let z = (self.observed - predicted) / self.sensor.sigma;
            self.log_hit - 0.5 * z * z - self.log_norm
        } else {
            self.sensor.log_likelihood(self.observed, predicted)
        }
    }
}

/// Algorithm 1 over one task tree and one backend (see the module's documentation): built with
/// [`Interpreter::new`], consumed by [`Interpreter::run`].
pub struct Interpreter<'a, 'o> {
    tree: &'a TaskTree,
    backend: &'a mut dyn Backend,
    observers: Vec<&'o mut dyn Observer>,
    options: RunConfig,
    metadata: RunMetadata,
    /// The planner's stream: action sets, resampling and the Metropolis sweeps' seeds, in the
    /// order the run needs them (one stream, so a run is a function of its seed).
    rng: ChaCha8Rng,
    /// Events held back until the current action's event is out.
    deferred: Option<Vec<Event>>,
    planner: Planner,
    assimilation: Assimilation,
    ledger: Ledger,
    /// The mode censuses of the belief they were last taken of (`Interpreter::modes`).
    census: std::sync::Mutex<Census>,
}

/// The mode censuses taken of one belief: a census fits a mixture to the whole set, and a step's
/// threshold checks, warnings and summary ask for it several times over the same particles.
#[derive(Default)]
struct Census {
    particles: Vec<f64>,
    weights: Vec<f64>,
    /// The parameters asked about, and the count.
    counts: Vec<(Vec<usize>, usize)>,
}

/// Where backing out along a motion from `start` along `direction` ends, for a probe that
/// stopped at `end`: `start` itself when `end` lies on the motion's line (the simulator's), else
/// the point of that line shifted as `end` lies off it. A robot that stops pressing after a slide
/// ends a millimetre or two above the line, and backing out to `start` itself would run it back
/// into the surface it slid on.
fn retraced(start: [f64; 3], direction: [f64; 3], end: [f64; 3]) -> [f64; 3] {
    let along: f64 = (0..3).map(|k| (end[k] - start[k]) * direction[k]).sum();
    let back = [0, 1, 2].map(|k| end[k] - along * direction[k]);
    if distance(back, start) <= 1e-9 { start } else { back }
}

/// What the choice of the next action depends on besides the belief: where the probe is, the
/// anchors' contacts, which tasks have run.
struct Planner {
    probe: [f64; 3],
    /// Where the last guarded motion started (a transfer may back out to it).
    last_start: Option<[f64; 3]>,
    /// The last `SWEPT` motions' paths, start to end: the probe has been there, so a world with a
    /// solid across one is not the true one (`TransferPlanner::possible`).
    swept: Vec<([f64; 3], [f64; 3])>,
    /// Each task's last contact point, for starts anchored on it.
    last_contact: Vec<Option<[f64; 3]>>,
    /// Each task's outcome once it has run.
    outcome: Vec<Option<bool>>,
    /// The `random` policy's choices and the `pomdp-qmdp` macro actions' particles.
    policy_rng: ChaCha8Rng,
}

impl Planner {
    /// Where a task last touched, once it has.
    fn contact(&self, task: TaskId) -> Option<[f64; 3]> {
        self.last_contact.get(task).copied().flatten()
    }
}

/// The belief and what its updates need: the history of observations, the prior's density, and
/// the state of the tempering and of the Metropolis proposal.
struct Assimilation {
    belief: Belief,
    history: Vec<Executed>,
    prior_mean: Vec<f64>,
    prior_precision: DMatrix<f64>,
    /// While annealing, the history from `temper_from` on counts with the exponent `temper_last`.
    temper_last: f64,
    temper_from: usize,
    /// The step of the last recovery.
    recovered_at: Option<usize>,
    /// The Metropolis proposal's scale (times the weighted covariance's square root), adapted to the
    /// acceptance rate; starts at the file's `jitter`.
    proposal_scale: f64,
    /// The Metropolis moves target the posterior of `history[..horizon]` (all of it, except
    /// while re-filtering the history before an observation).
    horizon: usize,
    /// The log marginal likelihood of the history under the set (nats), summed over the
    /// tempering stages: it falls when the set loses a mode.
    log_evidence: f64,
    /// The history's length at the last second opinion (`Interpreter::second_opinion`).
    second_opinion_at: Option<usize>,
    /// Why the sequential filter may have lost part of the posterior since the last second
    /// opinion (`rejuvenate::DOUBT_TAIL` and the other signs), if it may have.
    doubt: Option<String>,
    /// Every particle's predicted observation of the first `predicted.len()` steps of the
    /// history (`[step][particle]`), for the current set: the Metropolis moves, the tempering and
    /// the consistency checks read a particle's past from here instead of re-observing it, and
    /// only a moved particle is observed again (`rejuvenate.rs`).
    predicted: Vec<Vec<f64>>,
}

/// The run's accounts, from which its report is made.
struct Ledger {
    step: usize,
    total_cost: f64,
    path_length: f64,
    task_order: Vec<String>,
    reports: Vec<TaskReport>,
    resamplings: usize,
    recoveries: usize,
    plan_time: std::time::Duration,
    decisions: usize,
    snapshots: Vec<Snapshot>,
    selections: Vec<Selection>,
    /// The cost model of the last action executed.
    last_model: Option<CostModel>,
    /// Each action's step and the posterior-predictive tail probability of its observation.
    tails: Vec<(usize, f64)>,
    /// The steps at which the re-filtered set was kept (`recover`), with why and whether it
    /// explains every observation.
    recovered: Vec<(usize, String, bool)>,
    /// The run's collisions so far.
    collisions: Vec<CollisionReport>,
}

impl<'a, 'o> Interpreter<'a, 'o> {
    /// An interpreter of `tree` against `backend`, every event going to each of `observers`. The
    /// initial particles are drawn here, from the planner's stream of `config`'s seed. `Err` when
    /// the configuration does not fit the tree: a truth of another length, or a belief whose
    /// memory (`TaskTree::belief_bytes`) exceeds `MAX_BELIEF_BYTES`.
    pub fn new(
        tree: &'a TaskTree,
        backend: &'a mut dyn Backend,
        observers: Vec<&'o mut dyn Observer>,
        options: RunConfig,
        metadata: RunMetadata,
    ) -> Result<Interpreter<'a, 'o>, RunError> {
        tree.validate()
            .map_err(|e| RunError::Config(format!("the task tree is not valid: {e}")))?;
        if let Some(truth) = &options.truth {
            if truth.len() != tree.params.len() {
                return Err(RunError::Config(format!(
                    "the truth has {} values, the tree {} parameters",
                    truth.len(),
                    tree.params.len()
                )));
            }
            if let Some(v) = truth
                .iter()
                .find(|v| !(v.is_finite() && v.abs() <= seqasub_lang::MAX_COORDINATE))
            {
                return Err(RunError::Config(format!(
                    "the truth holds {v}, not a finite number within the workspace bound of {}",
                    seqasub_lang::MAX_COORDINATE
                )));
            }
            tree.check_constraints(truth).map_err(RunError::Config)?;
        }
        let bytes = tree.belief_bytes(options.particles);
        if bytes > seqasub_lang::MAX_BELIEF_BYTES {
            return Err(RunError::Config(format!(
                "{} particles of this world need about {} MiB, over the limit of {} MiB",
                options.particles,
                bytes >> 20,
                seqasub_lang::MAX_BELIEF_BYTES >> 20
            )));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(options.seed, STREAM_PLANNER));
        let belief = Belief::from_prior(tree, options.particles, &mut rng);
        let d = tree.params.len();
        let prior_cov = DMatrix::from_fn(d, d, |i, j| tree.covariance[i][j]);
        let mut prior_precision = prior_cov.try_inverse().unwrap_or_else(|| DMatrix::zeros(d, d));
        // A uniform prior is flat over its bounds (which the Metropolis moves keep): no quadratic
        // term; a discrete parameter's prior is its value's probability (`Posterior::log_prior`).
        // Neither is correlated with anything, so its row and column stand alone.
        for i in (0..d).filter(|&i| tree.params[i].uniform || tree.params[i].is_categorical()) {
            for j in 0..d {
                prior_precision[(i, j)] = 0.0;
                prior_precision[(j, i)] = 0.0;
            }
        }
        Ok(Interpreter {
            tree,
            backend,
            observers,
            deferred: None,
            rng,
            planner: Planner {
                probe: tree.probe.home,
                last_start: None,
                swept: Vec::new(),
                last_contact: vec![None; tree.tasks.len()],
                outcome: vec![None; tree.tasks.len()],
                policy_rng: ChaCha8Rng::seed_from_u64(derive_seed(options.seed, STREAM_POLICY)),
            },
            assimilation: Assimilation {
                belief,
                history: Vec::new(),
                prior_mean: tree.params.iter().map(|p| p.mean).collect(),
                prior_precision,
                temper_last: 1.0,
                temper_from: 0,
                recovered_at: None,
                proposal_scale: tree.belief.jitter,
                horizon: 0,
                log_evidence: 0.0,
                second_opinion_at: None,
                doubt: None,
                predicted: Vec::new(),
            },
            census: std::sync::Mutex::new(Census::default()),
            ledger: Ledger {
                step: 0,
                total_cost: 0.0,
                path_length: 0.0,
                task_order: Vec::new(),
                reports: Vec::new(),
                resamplings: 0,
                recoveries: 0,
                plan_time: std::time::Duration::ZERO,
                decisions: 0,
                snapshots: Vec::new(),
                selections: Vec::new(),
                last_model: None,
                tails: Vec::new(),
                recovered: Vec::new(),
                collisions: Vec::new(),
            },
            options,
            metadata,
        })
    }

    fn emit(&mut self, event: Event) -> Result<(), RunError> {
        if let Some(deferred) = &mut self.deferred {
            deferred.push(event);
            return Ok(());
        }
        for o in &mut self.observers {
            o.event(&event).map_err(RunError::Log)?;
        }
        Ok(())
    }

    fn summary(&self) -> BeliefSummary {
        let all: Vec<usize> = (0..self.assimilation.belief.dim).collect();
        BeliefSummary {
            mean: self.assimilation.belief.mean(),
            std: self.assimilation.belief.std(),
            entropy: self.assimilation.belief.entropy(&all),
            ess: self.assimilation.belief.ess(),
            probabilities: if self.assimilation.belief.discrete().is_empty() {
                Vec::new()
            } else {
                all.iter().map(|&p| self.assimilation.belief.probabilities(p)).collect()
            },
        }
    }

    fn names(&self) -> Vec<String> {
        self.tree.params.iter().map(|p| p.name.clone()).collect()
    }

    fn named(&self, values: &[f64]) -> BTreeMap<String, f64> {
        self.names().into_iter().zip(values.iter().copied()).collect()
    }

    /// Run the whole tree, then reach the goal. The log's header is the first event; an error
    /// leaves every event before it with the observers.
    pub fn run(mut self) -> Result<RunReport, RunError> {
        let truth = self.options.truth.as_ref().map(|t| self.named(t));
        let header = Event::Header {
            version: crate::log::LOG_VERSION,
            file_hash: self.metadata.file_hash.clone(),
            source: self.metadata.source.clone(),
            file: self.metadata.file.clone(),
            seed: self.options.seed,
            particles: self.options.particles,
            backend: self.backend.name().to_string(),
            param_names: self.names(),
            truth: truth.clone(),
            prior: self.summary(),
            tree: Box::new(self.tree.clone()),
            policy: self.options.policy.name().to_string(),
            assets: crate::log::AssetRecord::of(self.tree),
            overrides: self.metadata.overrides.clone(),
        };
        self.emit(header)?;
        self.options.policy.check(self.tree).map_err(RunError::Policy)?;
        // A bridge's handshake before any task is planned: a bridge that cannot start, or
        // refuses the hierarchy, is reported at once (the log holds the header, to resume from).
        self.backend.connect().map_err(RunError::Connect)?;
        self.snapshot("start");
        let root = self.tree.root;
        match self.options.policy {
            Policy::Hierarchical | Policy::Random => {
                self.execute(root, 0)?;
            }
            Policy::Flat => self.execute_flat()?,
            Policy::DualExecution => self.execute_dual()?,
            Policy::PomdpQmdp => self.execute_qmdp()?,
        }
        let estimate = self.assimilation.belief.mean();
        let goal = self.tree.tasks[root]
            .goal()
            .map(|g| eval_vec(g, &estimate))
            .unwrap_or(self.planner.probe);
        let reached = self.backend.reach(goal).map_err(RunError::Goal)?.reached;
        if !within_workspace(&reached) {
            return Err(RunError::Goal(BackendError::ImpossibleObservation(format!(
                "the goal motion reached {reached:?}, not within {} m of the origin on every axis",
                seqasub_lang::MAX_COORDINATE
            ))));
        }
        // The goal's error is the estimate's: the goal as commanded (in the estimated world)
        // against the goal in the true world. Where the probe ended (`reached`) is reported
        // beside it: a ball resting on a surface cannot reach a point on it.
        let goal_error = self
            .options
            .truth
            .as_ref()
            .and_then(|t| self.tree.tasks[root].goal().map(|g| distance(goal, eval_vec(g, t))));
        // The goal motion costs what the last action's cost model charges for motion.
        let goal_cost = match self.ledger.last_model {
            Some(model @ (CostModel::PathLength | CostModel::Time)) => {
                action_cost(model, 0.0, distance(self.planner.probe, reached), self.tree.probe.speed)
            }
            _ => 0.0,
        };
        self.ledger.path_length += distance(self.planner.probe, reached);
        self.planner.probe = reached;
        self.planner.last_start = None;
        self.emit(Event::Goal {
            target: goal,
            reached,
            error_m: goal_error,
        })?;
        let (thresholds_met, unmet) = self.thresholds();
        let consistency = self.consistency();
        let mut warnings = self.backend.warnings();
        warnings.extend(consistency.warnings.clone());
        warnings.extend(unmet);
        for c in &self.ledger.collisions {
            warnings.push(format!(
                "step {}: {} to the motion's start ran into an object at [{:.4}, {:.4}, {:.4}] m",
                c.step, c.leg, c.at[0], c.at[1], c.at[2]
            ));
        }
        let std = self.assimilation.belief.std();
        let posterior = self
            .tree
            .params
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let estimate = if p.is_categorical() {
                    let probabilities = self.assimilation.belief.probabilities(i);
                    Estimate::discrete(
                        p.categories
                            .iter()
                            .zip(probabilities)
                            .map(|(c, q)| (c.name.clone(), q))
                            .collect(),
                    )
                } else {
                    Estimate {
                        mean: estimate[i],
                        std: std[i],
                        values: None,
                    }
                };
                (p.name.clone(), estimate)
            })
            .collect();
        let truth = self.options.truth.as_ref().map(|t| {
            self.tree
                .params
                .iter()
                .zip(t)
                .enumerate()
                .map(|(i, (p, &v))| {
                    let value = match self.tree.category(i, t) {
                        Some(k) if p.is_categorical() => TrueValue::Named(p.categories[k].name.clone()),
                        _ => TrueValue::Number(v),
                    };
                    (p.name.clone(), value)
                })
                .collect()
        });
        Ok(RunReport {
            seed: self.options.seed,
            particles: self.options.particles,
            goal,
            goal_error_m: goal_error,
            reached,
            primitive_actions: self.ledger.step,
            total_cost: self.ledger.total_cost,
            goal_cost,
            path_length_m: self.ledger.path_length,
            task_order: self.ledger.task_order.clone(),
            succeeded: thresholds_met && consistency.consistent,
            thresholds_met,
            consistent: consistency.consistent,
            consistency_p: consistency.p_value,
            warnings,
            truth,
            posterior,
            tasks: self.ledger.reports.clone(),
            resamplings: self.ledger.resamplings,
            recoveries: self.ledger.recoveries,
            modes: self.modes(&self.threshold_params()),
            collisions: self.ledger.collisions.clone(),
            plan_time_s: self.ledger.plan_time.as_secs_f64(),
            decisions: self.ledger.decisions,
            snapshots: std::mem::take(&mut self.ledger.snapshots),
            selections: std::mem::take(&mut self.ledger.selections),
            belief: self.options.final_belief.then(|| FinalBelief {
                dim: self.assimilation.belief.dim,
                particles: self.assimilation.belief.particles.clone(),
                weights: self.assimilation.belief.weights.clone(),
            }),
        })
    }

    /// Whether every localisation threshold of the file (each task's `std`, `entropy` or `p`
    /// terms) holds on the final belief, and a warning for each task whose threshold does not.
    fn thresholds(&self) -> (bool, Vec<String>) {
        let mut unmet = Vec::new();
        for t in &self.tree.tasks {
            if t.has_localisation() && self.localised(&t.until).is_none() {
                // The largest standard deviation of the first `std` term says by how much.
                let std = self.assimilation.belief.std();
                let by = t
                    .until
                    .iter()
                    .flat_map(Termination::leaves)
                    .find_map(|term| match term {
                        Termination::Std { params, below } => {
                            let worst = params.iter().copied().max_by(|a, b| std[*a].total_cmp(&std[*b]))?;
                            if std[worst] < *below
                                && let Some(note) = self.several_modes(params)
                            {
                                return Some(note);
                            }
                            Some(format!(
                                " (std({}) is {}, the threshold {})",
                                self.tree.params[worst].name,
                                self.quantity(&[worst], std[worst]),
                                self.quantity(&[worst], *below)
                            ))
                        }
                        Termination::StdOf {
                            text,
                            expr,
                            dimension,
                            below,
                        } => {
                            let std = self.assimilation.belief.std_of(expr);
                            if std < *below
                                && let Some(note) = self.several_modes(&expr.params())
                            {
                                return Some(note);
                            }
                            Some(format!(
                                " (std({text}) is {}, the threshold {})",
                                quantity(*dimension, std),
                                quantity(*dimension, *below)
                            ))
                        }
                        _ => None,
                    });
                unmet.push(format!(
                    "task `{}`: its localisation threshold does not hold at the end{}",
                    t.name,
                    by.unwrap_or_default()
                ));
            }
        }
        (unmet.is_empty(), unmet)
    }

    /// The run's consistency check (see [`Consistency`]).
    fn consistency(&self) -> Consistency {
        let tails: Vec<f64> = self.ledger.tails.iter().map(|(_, t)| *t).collect();
        let (_, p_value) = crate::gain::fisher_combined(&tails);
        let jointly = p_value >= CONSISTENCY_P;
        let mut warnings = Vec::new();
        if !jointly {
            warnings.push(format!(
                "the observations are jointly implausible under the model: Fisher's combined tail probability {p_value:.2e} over {} observations, below {CONSISTENCY_P}",
                tails.len()
            ));
            for (step, tail) in &self.ledger.tails {
                if *tail < SURPRISING_TAIL {
                    warnings.push(format!(
                        "step {step}: its observation had a tail probability of {tail:.2e} under the belief"
                    ));
                }
            }
        }
        for (step, reason, explained) in &self.ledger.recovered {
            warnings.push(format!(
                "step {step}: the particle set was re-filtered from the prior, because {reason}{}",
                if *explained {
                    ""
                } else {
                    ", and the new set does not explain every observation either"
                }
            ));
        }
        Consistency {
            consistent: jointly && self.ledger.recovered.iter().all(|(_, _, explained)| *explained),
            p_value,
            warnings,
        }
    }

    /// Keep a few hypotheses for plots (when asked for).
    fn snapshot(&mut self, label: &str) {
        if !self.options.snapshots && !self.options.step_snapshots {
            return;
        }
        let n = self.assimilation.belief.len();
        let mut particles = Vec::with_capacity(SNAPSHOT_PARTICLES);
        let mut cumulative = 0.0;
        let mut j = 0;
        for k in 0..SNAPSHOT_PARTICLES {
            let u = (k as f64 + 0.5) / SNAPSHOT_PARTICLES as f64;
            while j + 1 < n && cumulative + self.assimilation.belief.weights[j] < u {
                cumulative += self.assimilation.belief.weights[j];
                j += 1;
            }
            particles.push(self.assimilation.belief.particle(j).to_vec());
        }
        self.ledger.snapshots.push(Snapshot {
            label: label.to_string(),
            step: self.ledger.step,
            particles,
        });
    }

    /// Time one decision.
    fn timed<T>(&mut self, choose: impl FnOnce(&mut Self) -> T) -> T {
        let start = std::time::Instant::now();
        let out = choose(self);
        self.ledger.plan_time += start.elapsed();
        self.ledger.decisions += 1;
        out
    }

    /// Why a task ends when every candidate left is unsafe.
    /// The plan and risk of each of `candidates` that `skip` leaves open (`plan_candidates`
    /// against the belief now; `None` for the others), for the choices that do not score.
    fn plan_open(&mut self, candidates: &[Motion], skip: &[bool]) -> Vec<Option<Planned>> {
        self.timed(|me| {
            let belief = &me.assimilation.belief;
            let planner = TransferPlanner::new(me.tree, &belief.weights, |i| belief.particle(i));
            let open: Vec<usize> = (0..candidates.len()).filter(|&i| !skip[i]).collect();
            plan_candidates(&planner, candidates, &open, &me.planner.whereabouts())
        })
    }

    /// Which of `candidates` may be offered now, those `skip` says not aside: their start and
    /// transfer safe under the belief (`plan_one`, choosing), as the greedy and random choices
    /// hold theirs. The baselines ask it of theirs.
    pub(super) fn safe_candidates(&mut self, candidates: &[Motion], skip: &[bool]) -> Vec<bool> {
        let planned = self.plan_open(candidates, skip);
        planned.iter().map(|p| p.is_some_and(|p| p.risk.is_safe())).collect()
    }

    fn nothing_safe(&self, withheld: usize) -> String {
        let clearance = self.tree.probe.clearance;
        format!(
            "no safe candidate left: {withheld} withheld, their start or every transfer to it within {} of \
             a solid in more than {} % of the belief",
            if clearance > 0.0 {
                format!("the {} mm clearance", clearance * 1e3)
            } else {
                "touching distance".to_string()
            },
            crate::world::TRANSFER_RISK * 100.0
        )
    }

    /// Whether the run's cap on primitive actions (`RunConfig::with_max_actions`) is reached.
    fn capped(&self) -> bool {
        self.options.max_actions.is_some_and(|m| self.ledger.step >= m)
    }

    fn execute(&mut self, task: TaskId, depth: usize) -> Result<bool, RunError> {
        let t = &self.tree.tasks[task];
        self.ledger.task_order.push(t.name.clone());
        let candidates = match &t.kind {
            TaskKind::Lower { .. } => Some(t.candidate_count()),
            TaskKind::Higher { .. } => None,
        };
        self.emit(Event::TaskEntered {
            task: t.name.clone(),
            depth,
            candidates,
        })?;
        let (succeeded, reason, actions) = match &t.kind {
            TaskKind::Lower { .. } => self.execute_lower(task)?,
            TaskKind::Higher { .. } => self.execute_higher(task, depth)?,
        };
        self.planner.outcome[task] = Some(succeeded);
        let name = self.tree.tasks[task].name.clone();
        self.ledger.reports.push(TaskReport {
            task: name.clone(),
            succeeded,
            reason: reason.clone(),
            actions,
        });
        self.emit(Event::TaskLeft {
            task: name.clone(),
            succeeded,
            reason,
            actions,
        })?;
        if matches!(self.tree.tasks[task].kind, TaskKind::Lower { .. }) {
            self.snapshot(&name);
        }
        Ok(succeeded)
    }

    /// Draw a lower-level task's candidates from all its samplers, in order, with what is known
    /// now (the belief's estimates, the tasks' last contacts); a task whose samplers read any
    /// is logged as `drawn`. The inner error says why the task cannot start.
    pub(super) fn draw(&mut self, task: TaskId) -> Result<Result<Vec<Motion>, String>, RunError> {
        let (belief, planner) = (&self.assimilation.belief, &self.planner);
        let drawn = draw(
            self.tree,
            task,
            &|e| belief.estimate(e),
            &|a| planner.contact(a),
            &mut self.rng,
        );
        let (candidates, known) = match drawn {
            Ok(d) => d,
            Err(message) => return Ok(Err(message)),
        };
        if known.iter().any(|k| !k.is_empty()) {
            self.emit(Event::Drawn {
                task: self.tree.tasks[task].name.clone(),
                known,
                starts: candidates.iter().map(|c| c.start).collect(),
                directions: candidates.iter().map(|c| c.direction).collect(),
            })?;
        }
        Ok(Ok(candidates))
    }

    /// With `when` blocks, the weights of the particles whose world reads every one of `params`
    /// (`TaskTree::params_in_world`), the others' zero: a parameter used only under one value of
    /// a discrete parameter is localised among the worlds that have it. Empty when those worlds
    /// hold at most `mixture::MODE_MASS` of the weight (the parameter is absent, and a threshold
    /// on it holds); `None` without `when` blocks (every world reads every parameter).
    fn weights_reading(&self, params: &[usize]) -> Option<Vec<f64>> {
        if self.tree.conditions.is_empty() {
            return None;
        }
        let belief = &self.assimilation.belief;
        let discrete = belief.discrete();
        let mut reads: std::collections::HashMap<Vec<u64>, bool> = std::collections::HashMap::new();
        let weights: Vec<f64> = (0..belief.len())
            .map(|i| {
                let x = belief.particle(i);
                let key: Vec<u64> = discrete.iter().map(|&k| x[k].to_bits()).collect();
                let read = *reads.entry(key).or_insert_with(|| {
                    let used = self.tree.params_in_world(x);
                    params.iter().all(|p| used.contains(p))
                });
                if read { belief.weights[i] } else { 0.0 }
            })
            .collect();
        let total: f64 = weights.iter().sum();
        if total <= mixture::MODE_MASS {
            return Some(Vec::new());
        }
        Some(weights.into_iter().map(|w| w / total).collect())
    }

    /// The spread of `f` over the particles under `weights` (adding up to one); `None` for no
    /// weights (an absent parameter, whose threshold holds).
    fn weighted_std(&self, weights: &[f64], f: impl Fn(&[f64]) -> f64) -> Option<f64> {
        if weights.is_empty() {
            return None;
        }
        let belief = &self.assimilation.belief;
        let values: Vec<f64> = (0..belief.len()).map(|i| f(belief.particle(i))).collect();
        let mean: f64 = weights.iter().zip(&values).map(|(w, v)| w * v).sum();
        let variance: f64 = weights
            .iter()
            .zip(&values)
            .map(|(w, v)| w * (v - mean) * (v - mean))
            .sum();
        Some(variance.max(0.0).sqrt())
    }

    /// A threshold in the unit of the parameters it is about (mm for lengths, degrees for angles).
    fn quantity(&self, params: &[usize], value: f64) -> String {
        let dimension = params
            .first()
            .map_or(seqasub_lang::tree::Dimension::Dimensionless, |&p| {
                self.tree.params[p].dimension
            });
        quantity(dimension, value)
    }

    /// Every parameter a localisation threshold of the file names, in order (every parameter
    /// when none does).
    fn threshold_params(&self) -> Vec<usize> {
        let mut params: Vec<usize> = Vec::new();
        for t in &self.tree.tasks {
            for term in t.until.iter().flat_map(Termination::leaves) {
                params.extend(term.measured());
            }
        }
        params.sort_unstable();
        params.dedup();
        if params.is_empty() {
            (0..self.tree.params.len()).collect()
        } else {
            params
        }
    }

    /// The mode census of the belief over `params` (`mixture::modes`): how many
    /// separated modes hold more than 1 % of its weight.
    /// " (the belief has N separated modes over a, b)" when it has more than one over `params`.
    fn several_modes(&self, params: &[usize]) -> Option<String> {
        let modes = self.modes(params);
        (modes > 1).then(|| {
            let names: Vec<&str> = params.iter().map(|&p| self.tree.params[p].name.as_str()).collect();
            format!(" (the belief has {modes} separated modes over {})", names.join(", "))
        })
    }

    fn modes(&self, params: &[usize]) -> usize {
        let belief = &self.assimilation.belief;
        let Ok(mut cache) = self.census.lock() else {
            return mixture::census(belief, params);
        };
        // The same particles and weights, to the bit: the same census.
        if cache.particles != belief.particles || cache.weights != belief.weights {
            cache.particles.clone_from(&belief.particles);
            cache.weights.clone_from(&belief.weights);
            cache.counts.clear();
        }
        if let Some((_, count)) = cache.counts.iter().find(|(p, _)| p == params) {
            return *count;
        }
        let count = mixture::census(belief, params);
        cache.counts.push((params.to_vec(), count));
        count
    }

    /// The first localisation term that holds, described.
    fn localised(&self, until: &[Termination]) -> Option<String> {
        until.iter().find_map(|term| self.holds(term))
    }

    /// Why a localisation term holds on the current belief, or `None` (budget and gain terms
    /// never hold here; `and` holds when every part does, a group when one does).
    fn holds(&self, term: &Termination) -> Option<String> {
        let names = |ps: &[usize]| {
            ps.iter()
                .map(|&p| self.tree.params[p].name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        // A localisation term holds only on a belief with one mode over its parameters: the
        // spread of a multimodal belief can pass a threshold its modes do not.
        let single = |params: &[usize]| self.modes(params) <= 1;
        match term {
            Termination::Std { params, below } => {
                let std = self.assimilation.belief.std();
                let spread = |p: usize| match self.weights_reading(&[p]) {
                    None => Some(std[p]),
                    Some(w) => self.weighted_std(&w, |x| x[p]),
                };
                (params.iter().all(|&p| spread(p).is_none_or(|s| s < *below)) && single(params))
                    .then(|| format!("std({}) < {}", names(params), self.quantity(params, *below)))
            }
            Termination::StdOf {
                text,
                expr,
                dimension,
                below,
            } => {
                let std = match self.weights_reading(&expr.params()) {
                    None => Some(self.assimilation.belief.std_of(expr)),
                    Some(w) => self.weighted_std(&w, |x| expr.eval(x)),
                };
                (std.is_none_or(|s| s < *below) && single(&expr.params()))
                    .then(|| format!("std({text}) < {}", quantity(*dimension, *below)))
            }
            Termination::Entropy { params, below } => (self.assimilation.belief.entropy(params) < *below
                && single(params))
            .then(|| format!("entropy({}) < {}", names(params), below)),
            Termination::Mass {
                params,
                tolerance,
                above,
            } => {
                let belief = &self.assimilation.belief;
                let within = |i: usize, mean: &[f64]| {
                    params
                        .iter()
                        .all(|&p| (belief.particle(i)[p] - mean[p]).abs() <= *tolerance)
                };
                let mass: f64 = match self.weights_reading(params) {
                    None => {
                        let mean = belief.mean();
                        (0..belief.len())
                            .filter(|&i| within(i, &mean))
                            .map(|i| belief.weights[i])
                            .sum()
                    }
                    // Absent from every world that carries weight: nothing to localise.
                    Some(w) if w.is_empty() => 1.0,
                    Some(w) => {
                        let mean: Vec<f64> = (0..belief.dim)
                            .map(|p| (0..belief.len()).map(|i| w[i] * belief.particle(i)[p]).sum())
                            .collect();
                        (0..belief.len()).filter(|&i| within(i, &mean)).map(|i| w[i]).sum()
                    }
                };
                (mass > *above && single(params)).then(|| {
                    format!(
                        "p({} +- {}) > {}",
                        names(params),
                        self.quantity(params, *tolerance),
                        above
                    )
                })
            }
            Termination::All(terms) => {
                let reasons: Option<Vec<String>> = terms.iter().map(|t| self.holds(t)).collect();
                reasons.map(|r| r.join(" and "))
            }
            Termination::Any(terms) => terms.iter().find_map(|t| self.holds(t)),
            Termination::Mode { param, above } => {
                let probabilities = self.assimilation.belief.probabilities(*param);
                let (best, p) = probabilities
                    .iter()
                    .copied()
                    .enumerate()
                    .fold((0, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
                let p_name = &self.tree.params[*param];
                let value = p_name.categories.get(best).map_or("?", |c| c.name.as_str());
                (p > *above).then(|| format!("prob({}) > {above} ({value}: {p:.3})", p_name.name))
            }
            Termination::Budget(_) | Termination::Gain(_) => None,
        }
    }

    fn execute_lower(&mut self, task: TaskId) -> Result<(bool, String, usize), RunError> {
        let tree = self.tree;
        let t = &tree.tasks[task];
        let candidates = match self.draw(task)? {
            Ok(c) => c,
            Err(message) => return Ok((false, message, 0)),
        };
        let has_localisation = t.has_localisation();
        let until = t.until.clone();
        let localised = |me: &Self| me.localised(&until);
        let (done, reason) = self.greedy_actions(
            ActionSet {
                task: Some(task),
                name: &t.name,
                candidates: &candidates,
                localizes: &t.localizes,
                cost: t.cost,
                budget: t.budget(),
                min_gain: min_gain(&t.until),
            },
            &localised,
        )?;
        if let Some(reason) = localised(self) {
            return Ok((true, reason, done));
        }
        let succeeded = !has_localisation && done > 0;
        Ok((succeeded, reason, done))
    }

    /// Choose and execute actions from one action set until `localised` says why to stop, the
    /// set's budget or the run's cap is spent, every candidate ran, or no candidate gains more than
    /// the set's `min_gain`. The choice is greedy in gain over expected cost (eq. 13), or uniform
    /// under the `random` policy. Returns the actions executed and why the loop ended.
    fn greedy_actions(
        &mut self,
        set: ActionSet<'_>,
        localised: &dyn Fn(&Self) -> Option<String>,
    ) -> Result<(usize, String), RunError> {
        let candidates = set.candidates;
        let mut executed = vec![false; candidates.len()];
        let mut done = 0usize;
        let mut refused = 0usize;
        let mut withheld;
        let random = self.options.policy == Policy::Random;
        let reason = loop {
            if localised(self).is_some() {
                // Before trusting a small spread, ask an independent set (it may widen it).
                self.second_opinion(set.name)?;
                if let Some(reason) = localised(self) {
                    break reason;
                }
            }
            if set.budget.is_some_and(|b| done >= b) {
                break format!("budget of {done} action{} spent", if done == 1 { "" } else { "s" });
            }
            if self.capped() {
                break format!("the run's cap of {} primitive actions reached", self.ledger.step);
            }
            if executed.iter().all(|e| *e) {
                break "every candidate action executed".to_string();
            }
            let (chosen, preds, scores, worlds) = if random {
                // Among the safe candidates left, one at random.
                let planned = self.plan_open(candidates, &executed);
                withheld = unsafe_count(&planned);
                let open: Vec<usize> = (0..candidates.len())
                    .filter(|&i| planned[i].is_some_and(|p| p.risk.is_safe()))
                    .collect();
                if open.is_empty() {
                    break self.nothing_safe(withheld);
                }
                let index = open[self.planner.policy_rng.random_range(0..open.len())];
                (index, self.predict_one(&candidates[index]), Vec::new(), None)
            } else {
                let (scores, worlds, planned) = self.timed(|me| {
                    let belief = &me.assimilation.belief;
                    // The particles' worlds once for the step: the scores, the chosen candidate's
                    // predictions and its transfer's plan.
                    let worlds = WorldSet::new(me.tree, belief.len(), |i| belief.particle(i));
                    let (scored, planned) = score_in(
                        me.tree,
                        &worlds,
                        belief,
                        set.localizes,
                        candidates,
                        &executed,
                        &me.planner.whereabouts(),
                        set.cost,
                    );
                    let mut scores: Vec<CandidateScore> = scored
                        .into_iter()
                        .enumerate()
                        .filter_map(|(index, s)| {
                            s.map(|(gain, cost)| CandidateScore {
                                index,
                                gain,
                                cost,
                                score: gain / cost.max(1e-12),
                            })
                        })
                        .collect();
                    scores.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.index.cmp(&b.index)));
                    (scores, worlds, planned)
                });
                withheld = unsafe_count(&planned);
                let Some(best) = scores.first().cloned() else {
                    break self.nothing_safe(withheld);
                };
                if self.options.selections {
                    self.ledger.selections.push(Selection {
                        task: set.name.to_string(),
                        step: self.ledger.step,
                        belief: self.assimilation.belief.clone(),
                        localizes: set.localizes.to_vec(),
                        candidates: candidates.to_vec(),
                        executed: executed.clone(),
                        chosen: best.index,
                    });
                }
                if best.gain < set.min_gain {
                    break format!("no action gains more than {} nats", set.min_gain);
                }
                // The chosen candidate's predictions again, for its observation's likelihood.
                let segment = candidates[best.index].segment();
                let radius = self.tree.probe.radius;
                let pred = worlds.predict(radius, &segment);
                (best.index, pred, scores, Some((worlds, planned[best.index])))
            };
            executed[chosen] = true;
            let top = scores.into_iter().take(TOP_CANDIDATES).collect();
            let c = candidates[chosen];
            // A candidate the robot cannot do is dropped; the next best is tried, no step spent.
            let (worlds, planned) = match &worlds {
                Some((w, p)) => (Some(w), *p),
                None => (None, None),
            };
            let safety = Safety { planned, withheld };
            match self.perform(set.task, set.name, chosen, c, set.cost, &preds, top, worlds, safety)? {
                Some(_) => done += 1,
                None => refused += 1,
            }
        };
        let reason = match (refused, done) {
            (0, _) => reason,
            (r, 0) if executed.iter().all(|e| *e) => {
                format!("every candidate action was infeasible for the robot, {r} refused")
            }
            (r, _) => format!("{reason} ({r} candidate{} infeasible)", if r == 1 { "" } else { "s" }),
        };
        Ok((done, reason))
    }

    /// Execute one candidate (its predicted observation per particle given), charge its cost
    /// under `model`, assimilate the observation, and log the action; `worlds`, if given, are the
    /// current particles' (to plan the transfer in without building them again).
    #[allow(clippy::too_many_arguments)]
    fn perform(
        &mut self,
        task: Option<TaskId>,
        name: &str,
        index: usize,
        c: Motion,
        model: CostModel,
        pred: &[f64],
        top: Vec<CandidateScore>,
        worlds: Option<&WorldSet>,
        safety: Safety,
    ) -> Result<Option<Observation>, RunError> {
        let step = self.ledger.step + 1;
        let failed = |error| RunError::Backend { step, error };
        // A backend that knows where the probe is (a bridge's `at`) moves the transfer's start.
        if let Some(at) = self.backend.position(step).map_err(failed)? {
            if !within_workspace(&at) {
                return Err(failed(BackendError::ImpossibleObservation(format!(
                    "the backend says the probe is at {at:?}, not within {} m of the origin on every axis",
                    seqasub_lang::MAX_COORDINATE
                ))));
            }
            if at != self.planner.probe {
                self.emit(Event::Relocated {
                    step,
                    from: self.planner.probe,
                    at,
                })?;
                self.planner.probe = at;
            }
        }
        // The plan scored at the choice, unless the probe has moved since (a bridge's `at`).
        let planned = match safety.planned {
            Some(p) if p.from == self.planner.probe => p,
            _ => {
                let belief = &self.assimilation.belief;
                let transfers = match worlds {
                    Some(worlds) => TransferPlanner::over(self.tree, worlds, &belief.weights),
                    None => TransferPlanner::new(self.tree, &belief.weights, |i| belief.particle(i)),
                };
                let at = self.planner.whereabouts();
                plan_one(&transfers, &c, &at, &transfers.possible(at.probe, &at.swept), false)
            }
        };
        let trajectory = Trajectory::planned(self.planner.probe, &c, planned.plan);
        let observation = match self.backend.execute(step, &trajectory) {
            Ok(observation) => observation,
            Err(BackendError::Infeasible(reason)) => {
                self.emit(Event::Infeasible {
                    step,
                    task: name.to_string(),
                    index,
                    trajectory,
                    reason,
                })?;
                return Ok(None);
            }
            Err(error) => return Err(failed(error)),
        };
        self.ledger.step = step;
        validate(&observation, &trajectory).map_err(failed)?;
        if let Some(collision) = observation.collision {
            self.ledger.collisions.push(CollisionReport {
                step,
                leg: collision.leg,
                at: collision.at,
            });
        }
        let transfer = trajectory.transfer_length();
        let travelled = distance(c.start, observation.end);
        let cost = action_cost(model, transfer, travelled, c.speed);
        self.ledger.last_model = Some(model);
        self.ledger.total_cost += cost;
        self.ledger.path_length += transfer + travelled;
        self.planner.probe = observation.end;
        self.planner.last_start = Some(retraced(c.start, c.direction, observation.end));
        if self.planner.swept.len() == SWEPT {
            self.planner.swept.remove(0);
        }
        self.planner.swept.push((c.start, observation.end));
        if let Some(task) = task
            && observation.fired
            && c.guard == seqasub_lang::tree::Guard::Contact
        {
            self.planner.last_contact[task] = Some(observation.end);
        }
        let sensor = Sensor::of(&self.tree.probe, &c);
        let observed = observation.value();
        // How surprising the observation is under the belief before it (the consistency check).
        let mut tail = sensor.tail_probability(observed, pred, &self.assimilation.belief.weights);
        let log_likelihood: Vec<f64> = pred.iter().map(|p| sensor.log_likelihood(observed, *p)).collect();
        self.assimilation
            .history
            .push(Executed::new(c.segment(), observed, sensor));
        // `pred` is this motion's prediction for every particle of the set: the new step's
        // column of the cache, when the cache holds every step before it.
        let a = &mut self.assimilation;
        if a.predicted.len() + 1 == a.history.len() && pred.len() == a.belief.len() {
            a.predicted.push(pred.to_vec());
        }
        // Events of the assimilation (resamplings, a recovery) follow the action's own event.
        self.deferred = Some(Vec::new());
        let assimilated = self.assimilate(log_likelihood, tail);
        let pending = self.deferred.take().unwrap_or_default();
        if let Some(refiltered) = assimilated? {
            // The set that surprised was replaced: the observation is scored under the one kept.
            tail = refiltered;
        }
        self.ledger.tails.push((self.ledger.step, tail));
        let summary = self.summary();
        let event = Event::Action {
            step: self.ledger.step,
            task: name.to_string(),
            index,
            trajectory,
            observation,
            cost,
            tail,
            top,
            risk: planned.risk,
            withheld: safety.withheld,
            belief: summary,
        };
        self.emit(event)?;
        for e in pending {
            self.emit(e)?;
        }
        if self.options.step_snapshots {
            self.snapshot(&format!("step {}", self.ledger.step));
        }
        Ok(Some(observation))
    }
}

/// A collision of a run (`RunReport::collisions`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CollisionReport {
    /// The step whose transfer it was.
    pub step: usize,
    /// Which leg of the transfer.
    pub leg: crate::motion::Leg,
    /// Where the probe's centre was when it touched (m).
    pub at: [f64; 3],
}

/// One lower-level action set and how to choose from it.
struct ActionSet<'s> {
    /// The task whose contact point the actions set (`None` for a baseline's own set).
    task: Option<TaskId>,
    name: &'s str,
    candidates: &'s [Motion],
    localizes: &'s [usize],
    cost: CostModel,
    budget: Option<usize>,
    min_gain: f64,
}

/// A task's `gain < ...` threshold, else `DEFAULT_MIN_GAIN`.
fn min_gain(until: &[Termination]) -> f64 {
    until
        .iter()
        .find_map(|u| if let Termination::Gain(g) = u { Some(*g) } else { None })
        .unwrap_or(DEFAULT_MIN_GAIN)
}

/// The predicted observation of every unexecuted candidate for every particle
/// (`[candidate][particle]`, `INFINITY` for no event; empty for executed candidates), computed in
/// parallel over candidates; each value depends on its particle and candidate only, so the result
/// is the same on any thread count.
pub fn predict(tree: &TaskTree, belief: &Belief, candidates: &[Motion], executed: &[bool]) -> Vec<Vec<f64>> {
    use rayon::prelude::*;
    let radius = tree.probe.radius;
    let segments: Vec<Segment> = candidates.iter().map(Motion::segment).collect();
    // The worlds once per particle, then one column per candidate: the result is the only large
    // allocation (candidates x particles).
    let worlds = WorldSet::new(tree, belief.len(), |i| belief.particle(i));
    segments
        .par_iter()
        .zip(executed)
        .map(|(s, done)| if *done { Vec::new() } else { worlds.predict(radius, s) })
        .collect()
}

/// How far a motion goes in a world that predicts `p`: to its event, or all of it.
#[inline(always)]
fn travel_of(c: &Motion, p: f64) -> f64 {
    travelled(p).unwrap_or(c.max_length)
}

/// One selection step: the information gain over `params` and the expected cost (from `probe`, where the last motion started at `retreat`,
/// under `model`) of every unexecuted candidate (`None` for executed ones). Each candidate's
/// predictions are computed, used and dropped by one thread, so memory stays `O(N)` per thread
/// and the values are those of `predict` then `gains`, on any thread count.
pub fn score_candidates(
    tree: &TaskTree,
    belief: &Belief,
    params: &[usize],
    candidates: &[Motion],
    executed: &[bool],
    probe: [f64; 3],
    retreat: Option<[f64; 3]>,
    model: CostModel,
) -> Vec<Option<(f64, f64)>> {
    let worlds = WorldSet::new(tree, belief.len(), |i| belief.particle(i));
    let at = Whereabouts {
        probe,
        retreat,
        swept: retreat.map(|r| (r, probe)).into_iter().collect(),
    };
    score_in(tree, &worlds, belief, params, candidates, executed, &at, model).0
}

/// A candidate's information gain and expected cost.
type GainCost = (f64, f64);

/// `score_candidates` in the worlds of the belief's particles, built by the caller.
#[allow(clippy::too_many_arguments)]
fn score_in(
    tree: &TaskTree,
    worlds: &WorldSet,
    belief: &Belief,
    params: &[usize],
    candidates: &[Motion],
    executed: &[bool],
    at: &Whereabouts,
    model: CostModel,
) -> (Vec<Option<GainCost>>, Vec<Option<Planned>>) {
    use rayon::prelude::*;
    let radius = tree.probe.radius;
    let (values, resolution) = gain_inputs(belief, params);
    let prepared = Prepared::new(&belief.weights, &values, resolution.len(), &resolution);
    let unexecuted: Vec<usize> = (0..candidates.len()).filter(|&a| !executed[a]).collect();
    let planner = TransferPlanner::over(tree, worlds, &belief.weights);
    let planned = plan_candidates(&planner, candidates, &unexecuted, at);
    // Only the safe candidates are scored (and offered).
    let open: Vec<usize> = unexecuted
        .into_iter()
        .filter(|&a| planned[a].is_some_and(|p| p.risk.is_safe()))
        .collect();
    let counts_length = matches!(model, CostModel::PathLength | CostModel::Time);
    let transfers: Vec<f64> = planned
        .iter()
        .map(|p| match p {
            Some(p) if counts_length => p.length,
            _ => 0.0,
        })
        .collect();
    // Candidates go in blocks, and each block's predictions are made particle block by particle
    // block, so that a block of worlds is read from cache once per candidate of the block instead
    // of from memory. The block sizes change the order of work only, never a value.
    let block = (open.len() / (4 * rayon::current_num_threads())).clamp(1, CANDIDATE_BLOCK);
    let scored: Vec<Vec<(usize, f64, f64)>> = open
        .par_chunks(block)
        .map_init(Vec::new, |predictions: &mut Vec<f64>, chunk| {
            // A thread's buffer of a block's predictions, kept between blocks (every value is
            // written before it is read).
            let n = worlds.len();
            // One column per candidate (of length 1 when there are no particles: chunks of 0
            // are not allowed).
            let column_len = n.max(1);
            let segments: Vec<Segment> = chunk.iter().map(|&a| candidates[a].segment()).collect();
            predictions.resize(chunk.len() * column_len, 0.0);
            for offset in (0..n).step_by(PARTICLE_BLOCK) {
                let end = (offset + PARTICLE_BLOCK).min(n);
                for (column, segment) in predictions.chunks_exact_mut(column_len).zip(&segments) {
                    worlds.predict_into(radius, segment, offset, &mut column[offset..end]);
                }
            }
            chunk
                .iter()
                .zip(predictions.chunks_exact(column_len))
                .map(|(&a, column)| {
                    let column = &column[..n];
                    let c = &candidates[a];
                    let sensor = Sensor::of(&tree.probe, c);
                    // The expected travel taken in the gain's pass over the predictions.
                    let (gain, travel) = prepared.gain_and_weighted(column, &sensor, |p| travel_of(c, p));
                    (a, gain, action_cost(model, transfers[a], travel, c.speed))
                })
                .collect()
        })
        .collect();
    let mut out = vec![None; candidates.len()];
    for (a, gain, cost) in scored.into_iter().flatten() {
        out[a] = Some((gain, cost));
    }
    (out, planned)
}

/// A candidate's transfer as it would be flown from `from`, its length, and how safe it and the
/// candidate's start are in the belief's worlds.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Planned {
    from: [f64; 3],
    plan: TransferPlan,
    length: f64,
    risk: Risk,
}

/// What `perform` knows of a candidate's safety from its choice: the plan scored, and how many
/// candidates were withheld as unsafe at that step.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Safety {
    planned: Option<Planned>,
    withheld: usize,
}

/// Where the probe is and has been, for planning its next transfer.
pub(crate) struct Whereabouts {
    probe: [f64; 3],
    /// Where the last motion started.
    retreat: Option<[f64; 3]>,
    /// The paths of the last motions (`Planner::swept`).
    swept: Vec<([f64; 3], [f64; 3])>,
}

impl Planner {
    fn whereabouts(&self) -> Whereabouts {
        Whereabouts {
            probe: self.probe,
            retreat: self.last_start,
            swept: self.swept.clone(),
        }
    }
}

/// `candidate`'s transfer from where the probe is, and its risk among the `possible` worlds.
/// A candidate only being chosen among (`choosing`) whose start is not safe is withheld whatever
/// its transfer, which is not planned (its risk NaN); one about to be executed always is.
fn plan_one(planner: &TransferPlanner, c: &Motion, at: &Whereabouts, possible: &[bool], choosing: bool) -> Planned {
    let start = planner.start_risk(c.start, c.on_surface, possible);
    let (plan, transfer) = if !choosing || start <= TRANSFER_RISK {
        planner.plan(at.probe, c.start, at.retreat, c.on_surface, possible)
    } else {
        (TransferPlan::default(), f64::NAN)
    };
    Planned {
        from: at.probe,
        plan,
        length: transfer_length(at.probe, c.start, plan),
        risk: Risk { start, transfer },
    }
}

/// `plan_one` of each of the candidates `open` (`None` for the others), planned once per
/// distinct start.
fn plan_candidates(
    planner: &TransferPlanner,
    candidates: &[Motion],
    open: &[usize],
    at: &Whereabouts,
) -> Vec<Option<Planned>> {
    let mut out = vec![None; candidates.len()];
    let possible = planner.possible(at.probe, &at.swept);
    let mut planned: Vec<(([f64; 3], bool), Planned)> = Vec::new();
    for &a in open {
        let c = &candidates[a];
        let key = (c.start, c.on_surface);
        out[a] = Some(match planned.iter().find(|(k, _)| *k == key) {
            Some((_, p)) => *p,
            None => {
                let p = plan_one(planner, c, at, &possible, true);
                if planned.len() < 64 {
                    planned.push((key, p));
                }
                p
            }
        });
    }
    out
}

/// How many of the planned candidates are unsafe.
fn unsafe_count(planned: &[Option<Planned>]) -> usize {
    planned.iter().flatten().filter(|p| !p.risk.is_safe()).count()
}

/// What the gain of any candidate over `params` needs from the belief: the parameters centred on
/// their weighted mean, and their entropy resolutions.
///
/// A discrete parameter of `K` values enters as the indicators of its first `K - 1` values (the
/// last is one minus their sum): their Gaussian entropy is `1/2 ln prod_v p_v` plus a constant,
/// the same for every pair of values told apart, where the index itself would count telling the
/// first from the last as more than telling neighbours apart. Their resolution is
/// `RESOLUTION_FRACTION` of each indicator's prior spread.
fn gain_inputs(belief: &Belief, params: &[usize]) -> (Vec<f64>, Vec<f64>) {
    if params
        .iter()
        .all(|&p| belief.categories.get(p).is_none_or(Vec::is_empty))
    {
        let values = centred_values(&belief.weights, &belief.particles, belief.dim, params);
        let resolution = params.iter().map(|&p| belief.resolution[p]).collect();
        return (values, resolution);
    }
    // Columns: (parameter, None) for a continuous one, (parameter, Some(v)) for value v's indicator.
    let mut columns: Vec<(usize, Option<usize>)> = Vec::new();
    let mut resolution = Vec::new();
    for &p in params {
        match belief.categories.get(p).filter(|c| !c.is_empty()) {
            None => {
                columns.push((p, None));
                resolution.push(belief.resolution[p]);
            }
            Some(probabilities) => {
                for (v, q) in probabilities.iter().enumerate().take(probabilities.len() - 1) {
                    columns.push((p, Some(v)));
                    resolution.push((q * (1.0 - q)).sqrt() * crate::belief::RESOLUTION_FRACTION);
                }
            }
        }
    }
    let k = columns.len();
    let n = belief.len();
    let mut raw = Vec::with_capacity(n * k);
    for i in 0..n {
        let x = belief.particle(i);
        raw.extend(columns.iter().map(|&(p, v)| match v {
            None => x[p],
            Some(v) => f64::from(x[p] == v as f64),
        }));
    }
    let all: Vec<usize> = (0..k).collect();
    (centred_values(&belief.weights, &raw, k, &all), resolution)
}

/// Candidates per block of a selection step (`score_candidates`).
const CANDIDATE_BLOCK: usize = 16;
/// Particles per block of a selection step's predictions.
const PARTICLE_BLOCK: usize = 512;

/// The information gain over `params` of every unexecuted candidate (`None` for executed ones),
/// in parallel over candidates; each gain is computed by one thread, so the result is the same on
/// any thread count.
pub fn gains(
    belief: &Belief,
    params: &[usize],
    candidates: &[Motion],
    executed: &[bool],
    predictions: &[Vec<f64>],
    sigma: f64,
    miss: f64,
) -> Vec<Option<f64>> {
    use rayon::prelude::*;
    let (values, resolution) = gain_inputs(belief, params);
    let prepared = Prepared::new(&belief.weights, &values, resolution.len(), &resolution);
    (0..candidates.len())
        .into_par_iter()
        .map(|a| {
            (!executed[a]).then(|| {
                let sensor = Sensor {
                    sigma,
                    miss,
                    max_length: candidates[a].max_length,
                };
                prepared.gain(&predictions[a], &sensor)
            })
        })
        .collect()
}

/// Whether some particle predicts the observation within `EXPLAINED_SIGMA` sigma (or its kind).
fn explains(predictions: &[f64], observed: f64, sigma: f64) -> bool {
    predictions.iter().any(|p| match (observed.is_finite(), p.is_finite()) {
        (true, true) => (observed - p).abs() <= EXPLAINED_SIGMA * sigma,
        (false, false) => true,
        _ => false,
    })
}

/// Whether a point is finite and within `MAX_COORDINATE` of the origin on every axis, so that
/// every distance computed from it is finite.
fn within_workspace(p: &[f64; 3]) -> bool {
    p.iter()
        .all(|v| v.is_finite() && v.abs() <= seqasub_lang::MAX_COORDINATE)
}

/// A backend's observation must be physically possible.
fn validate(o: &Observation, t: &Trajectory) -> Result<(), BackendError> {
    let impossible = |message: String| Err(BackendError::ImpossibleObservation(message));
    if let Some(d) = o.distance
        && (!d.is_finite() || d < 0.0 || d > t.max_length * (1.0 + 1e-9) + 1e-9)
    {
        return impossible(format!("distance {d} outside [0, {}]", t.max_length));
    }
    if o.fired && o.distance.is_none() {
        return impossible("the guard fired but no distance was given".into());
    }
    if !o.fired && o.distance.is_some() {
        return impossible("a distance was given, but the guard did not fire".into());
    }
    if o.blocked && !(o.fired && t.guard == seqasub_lang::tree::Guard::Release) {
        return impossible("`blocked` is only for a slide (`until release`) whose guard fired".into());
    }
    if let Some(f) = o.force
        && !(f.is_finite() && f >= 0.0)
    {
        return impossible(format!("contact force {f} N is not a finite, non-negative number"));
    }
    if !within_workspace(&o.end) {
        return impossible(format!(
            "the probe's end position {:?} is not within {} m of the origin on every axis",
            o.end,
            seqasub_lang::MAX_COORDINATE
        ));
    }
    if let Some(outcome) = o.outcome {
        use crate::motion::Outcome;
        use seqasub_lang::tree::Guard;
        let expected = match (o.fired, t.guard, o.blocked) {
            (false, _, _) => Outcome::None,
            (true, Guard::Contact, _) => Outcome::Contact,
            (true, Guard::Release, false) => Outcome::Released,
            (true, Guard::Release, true) => Outcome::Blocked,
        };
        if outcome != expected {
            let name = |o: Outcome| match o {
                Outcome::Contact => "contact",
                Outcome::Released => "released",
                Outcome::Blocked => "blocked",
                Outcome::None => "none",
            };
            return impossible(format!(
                "the outcome `{}` contradicts the rest of the observation (`fired: {}`{} on a `{}` motion: `{}`)",
                name(outcome),
                o.fired,
                if o.blocked { ", `blocked: true`" } else { "" },
                match t.guard {
                    Guard::Contact => "contact",
                    Guard::Release => "release",
                },
                name(expected)
            ));
        }
    }
    if let Some(p) = o.contact_point {
        if !o.fired {
            return impossible("a contact point was given, but the guard did not fire".into());
        }
        if !within_workspace(&p) {
            return impossible(format!(
                "the contact point {p:?} is not within {} m of the origin on every axis",
                seqasub_lang::MAX_COORDINATE
            ));
        }
    }
    if let Some(n) = o.normal {
        let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if !(norm.is_finite() && (norm - 1.0).abs() <= 1e-3) {
            return impossible(format!("the normal {n:?} is not a unit vector (its length is {norm})"));
        }
        if !o.fired {
            return impossible("a normal was given, but the guard did not fire".into());
        }
    }
    Ok(())
}

/// A value in the unit of its dimension, as messages write it: mm for lengths, degrees for
/// angles, at most four decimals.
fn quantity(dimension: seqasub_lang::tree::Dimension, value: f64) -> String {
    let short = |v: f64| {
        let text = format!("{v:.4}");
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    match dimension {
        seqasub_lang::tree::Dimension::Length => format!("{} mm", short(value * 1000.0)),
        seqasub_lang::tree::Dimension::Angle => format!("{} deg", short(value.to_degrees())),
        seqasub_lang::tree::Dimension::Dimensionless => short(value),
    }
}
