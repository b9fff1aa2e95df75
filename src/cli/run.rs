//! `seqasub run`: execute a hierarchy against a backend and narrate it.

use super::Format;
use super::narrator::{Heartbeat, Narrator};
use super::source;
use seqasub::backend::Backend;
#[cfg(all(feature = "process", unix))]
use seqasub::backend::process::Process;
use seqasub::backend::replay::{Replay, Resume};
use seqasub::backend::sim::Simulator;
use seqasub::diagnostics::suggest;
use seqasub::files::Disk;
use seqasub::log::{Event, JsonLines, Observer, Recording};
use seqasub::reopen::{self, Recorded};
use seqasub::seed::{STREAM_NOISE, derive_seed};
use seqasub::tree::TaskTree;
use seqasub::{Interpreter, Policy, RunConfig, RunMetadata, RunReport, draw_truth};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct RunArgs {
    /// The `.hier` file
    pub file: PathBuf,
    /// The contact backend
    #[arg(long, value_enum, default_value_t = BackendKind::Sim)]
    pub backend: BackendKind,
    /// The true world for the simulator, e.g. `w=0.8,l=1.2,z=70cm`; missing parameters are drawn from the prior
    #[arg(long)]
    pub truth: Option<String>,
    /// Seed of the run (overrides the file's `seed`; default 0)
    #[arg(long)]
    pub seed: Option<u64>,
    /// Number of particles (overrides the file's `particles`)
    #[arg(long)]
    pub particles: Option<usize>,
    /// How actions are chosen: hierarchical (SeqASUB), or a baseline: flat, pomdp-qmdp,
    /// dual-execution, random (docs/experiments.md)
    #[arg(long)]
    pub policy: Option<Policy>,
    /// Write the run log (JSON Lines, one event per line) to this file
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// `text` narrates the run; `json` prints one JSON document at the end
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Print only the final summary (text format), without the notes of truths drawn from the
    /// prior (warnings stay)
    #[arg(long)]
    pub quiet: bool,
    /// The run log to replay, with `--backend replay`
    #[arg(long)]
    pub replay: Option<PathBuf>,
    /// The bridge command of `--backend process`, run with `sh -c` (see docs/protocol.md)
    #[arg(long)]
    pub cmd: Option<String>,
    /// Seconds to wait for each reply of the bridge (more than 0, at most 86400)
    #[arg(long, default_value_t = 30.0)]
    pub timeout: f64,
    /// Continue an interrupted run: replay the steps of this log (verifying them), then go on with
    /// the backend, appending to the same log
    #[arg(long, conflicts_with_all = ["log", "replay"])]
    pub resume: Option<PathBuf>,
    /// Take priors from a calibration run's JSON report (`seqasub run CAL.hier --format json`):
    /// each parameter of FILE named in its `posterior` gets the prior normal(mean, std), its
    /// bounds kept (docs/calibration.md)
    #[arg(long, value_name = "CALIBRATION.json")]
    pub priors_from: Option<PathBuf>,
    /// Fix a parameter to a known value, e.g. `--set c=0` or `--set b=4mm,c=0` (repeatable): the
    /// belief no longer estimates it, and the simulator's world has it
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Run against a bridge whose probe (radius, press, offsets, where its handshake states them)
    /// differs from the hierarchy's, with a warning, instead of refusing it
    #[arg(long)]
    pub allow_probe_mismatch: bool,
    /// Refuse a `--priors-from` calibration that did not succeed, missed its thresholds, was
    /// inconsistent or collided, instead of warning
    #[arg(long, requires = "priors_from")]
    pub strict: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BackendKind {
    /// The geometric simulator
    Sim,
    /// Serve the observations of a recorded run log (`--replay LOG`)
    Replay,
    /// An external bridge process speaking the JSON Lines protocol (`--cmd`)
    Process,
}

/// Parse `--truth` into a full parameter vector; missing names are drawn from the prior.
pub fn parse_truth(tree: &TaskTree, text: Option<&str>, seed: u64) -> Result<(Vec<f64>, Vec<String>), String> {
    let mut given: BTreeMap<usize, f64> = BTreeMap::new();
    for item in text.unwrap_or("").split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let Some((name, value)) = item.split_once('=') else {
            return Err(format!("error: `--truth` entry `{item}` is not `name=value`"));
        };
        let name = name.trim();
        let index = param_named(tree, name, "--truth")?;
        let value = quantity(tree, index, value, "--truth")?;
        if given.insert(index, value).is_some() {
            return Err(format!("error: `--truth` gives `{name}` twice"));
        }
    }
    let mut truth = draw_truth(tree, seed);
    let mut notes = Vec::new();
    for (i, p) in tree.params.iter().enumerate() {
        match given.get(&i) {
            Some(v) => {
                truth[i] = *v;
                if let Some((lo, hi)) = p.bounds
                    && (*v < lo || *v > hi)
                {
                    notes.push(format!(
                        "warning: the truth `{}={v}` lies outside the prior's bounds [{lo}, {hi}]",
                        p.name
                    ));
                }
            }
            None => notes.push(format!(
                "note: `{}` not given in --truth; drawn from the prior: {}={}",
                p.name,
                p.name,
                tree.show_value(i, &truth)
            )),
        }
    }
    tree.check_constraints(&truth).map_err(|why| format!("error: {why}"))?;
    Ok((truth, notes))
}

/// The parameter `name` names, or an error for `flag` listing the parameters.
fn param_named(tree: &TaskTree, name: &str, flag: &str) -> Result<usize, String> {
    tree.param_by_name(name).ok_or_else(|| {
        let known: Vec<&str> = tree.params.iter().map(|p| p.name.as_str()).collect();
        let hint = suggest(name, known.iter().copied()).map_or(String::new(), |s| format!(" (did you mean `{s}`?)"));
        format!(
            "error: `{flag}` names `{name}`, which is not a parameter{hint}; the parameters are {}",
            if known.is_empty() {
                "none".to_string()
            } else {
                known.join(", ")
            }
        )
    })
}

/// A value given on the command line for parameter `index`: SI, or with a unit of its dimension,
/// within the workspace bound.
fn quantity(tree: &TaskTree, index: usize, text: &str, flag: &str) -> Result<f64, String> {
    let name = tree.params[index].name.as_str();
    let text = text.trim();
    tree.parse_value(index, text)
        .map_err(|why| format!("error: `{flag}` value `{text}` for `{name}` {why}"))
}

/// The overrides `--priors-from` and `--set` ask for, checked against the tree, with a note per
/// replaced prior for stderr, and a warning when the calibration did not meet what it set out to
/// (`calibration_problems`; with `strict`, an error).
pub fn parse_overrides(
    tree: &TaskTree,
    priors_from: Option<&std::path::Path>,
    set: &[String],
    strict: bool,
) -> Result<(seqasub_lang::Overrides, Vec<String>), String> {
    let mut overrides = seqasub_lang::Overrides::default();
    let mut notes = Vec::new();
    for item in set
        .iter()
        .flat_map(|s| s.split(','))
        .map(str::trim)
        .filter(|s| !s.is_empty())
    {
        let Some((name, value)) = item.split_once('=') else {
            return Err(format!("error: `--set` entry `{item}` is not `name=value`"));
        };
        let name = name.trim();
        let index = param_named(tree, name, "--set")?;
        let value = quantity(tree, index, value, "--set")?;
        if overrides.set.insert(name.to_string(), value).is_some() {
            return Err(format!("error: `--set` gives `{name}` twice"));
        }
    }
    if let Some(path) = priors_from {
        let shown = path.display();
        let text = source::read_limited(path, source::MAX_LOG_BYTES, "a calibration report")?;
        let report: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
            format!("error: `--priors-from {shown}` is not JSON ({e}); it takes the report of `seqasub run CAL.hier --format json`")
        })?;
        let Some(posterior) = report.get("posterior").and_then(|p| p.as_object()) else {
            return Err(format!(
                "error: `--priors-from {shown}` has no `posterior` object; it takes the report of `seqasub run CAL.hier --format json`"
            ));
        };
        let problems = calibration_problems(&report);
        if !problems.is_empty() {
            let what = format!("`--priors-from {shown}`: the calibration {}", problems.join("; "));
            if strict {
                return Err(format!("error: {what} (`--strict` refuses it)"));
            }
            notes.push(format!(
                "warning: {what}; its priors are used all the same (`--strict` refuses them)"
            ));
        }
        let mut unused = Vec::new();
        for (name, estimate) in posterior {
            // A discrete parameter's posterior (`{"mode": .., "probabilities": ..}`) is no normal
            // prior: the file's keeps.
            if estimate.get("probabilities").is_some()
                || tree
                    .param_by_name(name)
                    .is_some_and(|i| tree.params[i].is_categorical())
            {
                notes.push(format!(
                    "note: `{name}` is a discrete parameter; its prior from the file is kept (`--priors-from` gives normal priors)"
                ));
                continue;
            }
            let number = |field: &str| estimate.get(field).and_then(serde_json::Value::as_f64);
            let (Some(mean), Some(std)) = (number("mean"), number("std")) else {
                return Err(format!(
                    "error: `--priors-from {shown}`: the posterior of `{name}` is not `{{\"mean\": .., \"std\": ..}}`"
                ));
            };
            let Some(id) = tree.param_by_name(name) else {
                unused.push(name.as_str());
                continue;
            };
            if overrides.set.contains_key(name) {
                notes.push(format!(
                    "note: `{name}` is fixed by `--set`; its prior from `{shown}` is not used"
                ));
                continue;
            }
            let p = &tree.params[id];
            notes.push(format!(
                "note: prior of `{name}` from `{shown}`: normal({mean:.6}, {std:.6}) (the file's: normal({:.6}, {:.6}))",
                p.mean, p.std
            ));
            overrides
                .priors
                .insert(name.clone(), seqasub_lang::edit::Normal { mean, std });
        }
        if overrides.priors.is_empty() && posterior.keys().all(|n| !overrides.set.contains_key(n)) {
            let known: Vec<&str> = tree.params.iter().map(|p| p.name.as_str()).collect();
            return Err(format!(
                "error: `--priors-from {shown}`: none of its parameters ({}) is a parameter of this file ({})",
                unused.join(", "),
                known.join(", ")
            ));
        }
        if !unused.is_empty() {
            notes.push(format!(
                "note: `{shown}` also estimates {}, not parameters of this file; ignored",
                unused.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    Ok((overrides, notes))
}

/// What a calibration report (`seqasub run CAL.hier --format json`) says it did not meet, in
/// words: a run that did not succeed, with the thresholds it missed (its warnings that name a
/// task), observations no world explains, and collisions.
fn calibration_problems(report: &serde_json::Value) -> Vec<String> {
    let mut out = Vec::new();
    let warnings: Vec<&str> = report
        .get("warnings")
        .and_then(serde_json::Value::as_array)
        .map(|w| w.iter().filter_map(serde_json::Value::as_str).collect())
        .unwrap_or_default();
    if report.get("succeeded") == Some(&serde_json::Value::Bool(false)) {
        out.push("run did not succeed".to_string());
    }
    if report.get("thresholds_met") == Some(&serde_json::Value::Bool(false)) {
        let unmet: Vec<&str> = warnings.iter().copied().filter(|w| w.starts_with("task `")).collect();
        out.push(if unmet.is_empty() {
            "did not meet its localisation thresholds".to_string()
        } else {
            format!("did not meet its localisation thresholds ({})", unmet.join("; "))
        });
    }
    if report.get("consistent") == Some(&serde_json::Value::Bool(false)) {
        let p = report.get("consistency_p").and_then(serde_json::Value::as_f64);
        out.push(match p {
            Some(p) => format!("was inconsistent: no world it held explains its observations (p = {p:.1e})"),
            None => "was inconsistent: no world it held explains its observations".to_string(),
        });
    }
    if let Some(n) = report
        .get("collisions")
        .and_then(serde_json::Value::as_array)
        .map(Vec::len)
        .filter(|n| *n > 0)
    {
        out.push(format!("ran into an object {n} time{}", if n == 1 { "" } else { "s" }));
    }
    out
}

/// Open a log to append to, first cutting a partial last line (a crash mid-write).
fn open_for_append(path: &std::path::Path) -> std::io::Result<std::fs::File> {
    let bytes = std::fs::read(path)?;
    let keep = bytes.iter().rposition(|b| *b == b'\n').map_or(0, |i| i + 1);
    let file = std::fs::OpenOptions::new().write(true).open(path)?;
    file.set_len(keep as u64)?;
    drop(file);
    std::fs::OpenOptions::new().append(true).open(path)
}

/// The log of a resumed run: the events already in the log are checked against the resumed
/// run's and not written again; the rest are appended.
struct Resumed {
    expected: Vec<Event>,
    seen: usize,
    out: JsonLines<std::io::BufWriter<std::fs::File>>,
}

impl Resumed {
    fn new(recording: &Recording, file: std::fs::File) -> Resumed {
        Resumed {
            expected: recording.events.clone(),
            seen: 0,
            out: JsonLines::new(std::io::BufWriter::new(file)),
        }
    }
}

impl Observer for Resumed {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        let index = self.seen;
        self.seen += 1;
        match self.expected.get(index) {
            Some(recorded) if index == 0 || recorded == event => Ok(()),
            Some(_) => Err(std::io::Error::other(format!(
                "the resumed run differs from the log at event {}",
                index + 1
            ))),
            None => self.out.event(event),
        }
    }
}

/// Why `seqasub run` stops early: the message for stderr (empty when it was printed already) and
/// the exit status (2 usage and IO, 1 the input's problems or a failed run).
struct Failure {
    message: String,
    status: u8,
}

impl Failure {
    fn usage(message: impl Into<String>) -> Failure {
        Failure {
            message: message.into(),
            status: 2,
        }
    }

    fn fault(message: impl Into<String>) -> Failure {
        Failure {
            message: message.into(),
            status: 1,
        }
    }
}

/// Everything a run needs, read and checked before anything runs.
struct Plan {
    text: String,
    tree: TaskTree,
    file_hash: String,
    /// The log replayed or resumed, with what its header says.
    replay: Option<(Recorded, Recording)>,
    policy: Policy,
    seed: u64,
    particles: usize,
    truth: Option<Vec<f64>>,
    overrides: seqasub_lang::Overrides,
}

pub fn run(args: &RunArgs) -> ExitCode {
    match plan(args).and_then(|plan| execute(args, plan)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            if !failure.message.is_empty() {
                eprintln!("{}", failure.message);
            }
            ExitCode::from(failure.status)
        }
    }
}

/// Read the file and the log, and settle the policy, seed, particles and truth.
fn plan(args: &RunArgs) -> Result<Plan, Failure> {
    let source_log = match (args.backend, &args.replay, &args.resume) {
        (BackendKind::Replay, Some(path), _) | (_, _, Some(path)) => Some(path),
        (BackendKind::Replay, None, _) => {
            return Err(Failure::usage(
                "error: `--backend replay` needs `--replay LOG`, the run log to replay",
            ));
        }
        (_, Some(_), _) => return Err(Failure::usage("error: `--replay LOG` needs `--backend replay`")),
        _ => None,
    };
    let (text, tree, file_hash, overrides, replay) = match source_log {
        // A log replayed or resumed: the same checks as `seqasub replay --file`, and the priors
        // replaced and parameters fixed are the log's.
        Some(log) => {
            if args.priors_from.is_some() || !args.set.is_empty() {
                return Err(Failure::usage(
                    "error: `--priors-from` and `--set` cannot be given when replaying or resuming: the log's header records them",
                ));
            }
            if args.truth.is_some() {
                return Err(Failure::usage(
                    "error: `--truth` cannot be given when replaying or resuming: the truth is the log's",
                ));
            }
            let reopened = reopen::open(&Disk, log, Some(&args.file)).map_err(|e| Failure {
                message: e.render(source::colour()).trim_end().to_string(),
                status: e.status(),
            })?;
            let overrides = reopened.metadata.overrides.clone();
            (
                reopened.metadata.source,
                reopened.tree,
                reopened.header.file_hash.clone(),
                overrides,
                Some((reopened.header, reopened.recording)),
            )
        }
        None => {
            let (text, tree) = source::load(&args.file).map_err(|error| Failure {
                status: source::report(&error),
                message: String::new(),
            })?;
            let (overrides, notes) =
                parse_overrides(&tree, args.priors_from.as_deref(), &args.set, args.strict).map_err(Failure::usage)?;
            for note in &notes {
                eprintln!("{note}");
            }
            // The tree is changed before anything reads its parameters.
            let tree = if overrides.is_empty() {
                tree
            } else {
                let context = match &args.priors_from {
                    Some(path) => format!("`--priors-from {}` / `--set`", path.display()),
                    None => "`--set`".to_string(),
                };
                overrides
                    .apply(&tree)
                    .map_err(|m| Failure::usage(format!("error: {context}: {m}")))?
            };
            let file_hash = seqasub::log::fingerprint(&text);
            (text, tree, file_hash, overrides, None)
        }
    };
    let recorded_policy = replay.as_ref().map(|(h, _)| h.policy);
    if let (Some(asked), Some(logged)) = (args.policy, recorded_policy)
        && asked != logged
    {
        return Err(Failure::usage(format!(
            "error: `--policy {asked}` differs from the log's policy `{logged}`"
        )));
    }
    let policy = args.policy.or(recorded_policy).unwrap_or_default();
    policy
        .check(&tree)
        .map_err(|message| Failure::usage(format!("error: {message}")))?;
    let recorded_seed = replay.as_ref().map(|(h, _)| h.seed);
    let seed = args.seed.or(recorded_seed).or(tree.belief.seed).unwrap_or(0);
    let particles = args
        .particles
        .or(replay.as_ref().map(|(h, _)| h.particles))
        .unwrap_or(tree.belief.particles);
    source::check_particles(particles).map_err(Failure::usage)?;
    let truth = match &replay {
        Some((header, _)) => header.truth.clone(),
        None if args.backend == BackendKind::Process && args.truth.is_none() => None,
        None => {
            let (truth, notes) = parse_truth(&tree, args.truth.as_deref(), seed).map_err(Failure::usage)?;
            // `--quiet` keeps the warnings and drops the notes of values drawn from the prior.
            for note in notes.iter().filter(|n| !(args.quiet && n.starts_with("note:"))) {
                eprintln!("{note}");
            }
            Some(truth)
        }
    };
    Ok(Plan {
        text,
        tree,
        file_hash,
        replay,
        policy,
        seed,
        particles,
        truth,
        overrides,
    })
}

/// The run log being written: a new file, or a resumed log.
enum Log {
    Fresh(JsonLines<std::io::BufWriter<std::fs::File>>),
    Resumed(Resumed),
}

impl Observer for Log {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        match self {
            Log::Fresh(log) => log.event(event),
            Log::Resumed(log) => log.event(event),
        }
    }
}

impl Log {
    /// After the run: a resumed log holds no event the run did not make again (as `replay`
    /// checks; regression: a duplicated last line was accepted).
    fn finish(&self) -> Result<(), Failure> {
        match self {
            Log::Resumed(r) if r.seen < r.expected.len() => Err(Failure::fault(format!(
                "diverged: the log has {} events, the resumed run {}",
                r.expected.len(),
                r.seen
            ))),
            _ => Ok(()),
        }
    }
}

/// The run log: a new file (`--log`), the resumed log appended to (`--resume`), or none.
fn open_log(args: &RunArgs, plan: &Plan) -> Result<Option<Log>, Failure> {
    match (&args.log, &args.resume) {
        (Some(path), _) => match std::fs::File::create(path) {
            Ok(file) => Ok(Some(Log::Fresh(JsonLines::new(std::io::BufWriter::new(file))))),
            Err(e) => Err(Failure::usage(format!(
                "error: cannot create the log `{}`: {e}",
                path.display()
            ))),
        },
        (None, Some(path)) => match (open_for_append(path), &plan.replay) {
            (Ok(file), Some((_, recording))) => Ok(Some(Log::Resumed(Resumed::new(recording, file)))),
            (Err(e), _) => Err(Failure::usage(format!(
                "error: cannot append to the log `{}`: {e}",
                path.display()
            ))),
            _ => Ok(None),
        },
        (None, None) => Ok(None),
    }
}

/// The backend that answers the run's new steps: a missing or bad option is a usage error (2), a
/// bridge that cannot be started a failed run (1).
fn live_backend(args: &RunArgs, plan: &Plan) -> Result<Box<dyn Backend>, Failure> {
    match (args.backend, &plan.replay) {
        (BackendKind::Replay, Some((_, recording))) if args.resume.is_none() => Ok(Box::new(Replay::new(recording))),
        (BackendKind::Replay, _) => Err(Failure::usage(
            "error: `--resume` goes on with a live backend: `sim` or `process`",
        )),
        (BackendKind::Process, _) => match &args.cmd {
            Some(_) if !(args.timeout > 0.0 && args.timeout <= MAX_TIMEOUT_S) => Err(Failure::usage(format!(
                "error: `--timeout {}` must be a positive number of seconds, at most {MAX_TIMEOUT_S} (a day)",
                args.timeout
            ))),
            Some(cmd) => process_backend(cmd, args, plan),
            None => Err(Failure::usage(
                "error: `--backend process` needs `--cmd \"...\"`, the bridge command",
            )),
        },
        (BackendKind::Sim, _) => match &plan.truth {
            Some(t) => Ok(Box::new(Simulator::new(
                &plan.tree,
                t,
                derive_seed(plan.seed, STREAM_NOISE),
            ))),
            None => Err(Failure::usage(
                "error: the simulator needs a truth, and the log has none",
            )),
        },
    }
}

/// The longest `--timeout` (s): a day.
const MAX_TIMEOUT_S: f64 = 86_400.0;

#[cfg(all(feature = "process", unix))]
fn process_backend(cmd: &str, args: &RunArgs, plan: &Plan) -> Result<Box<dyn Backend>, Failure> {
    use seqasub::backend::process::Handshake;
    use seqasub::backend::protocol::{GuardName, ProbeInfo};
    // The guards the hierarchy's motions use (a flat or POMDP baseline's own motions are contacts).
    let mut guards = vec![GuardName::Contact];
    let release = plan
        .tree
        .tasks
        .iter()
        .any(|t| t.samplers().iter().any(|s| s.guard == seqasub::tree::Guard::Release));
    if release
        && matches!(
            plan.policy,
            Policy::Hierarchical | Policy::Random | Policy::PomdpQmdp | Policy::DualExecution
        )
    {
        guards.push(GuardName::Release);
    }
    // An offset the hierarchy estimates (a parameter's expression) is not stated.
    let constant = |e: &seqasub::tree::Expr| {
        let fixed = !e
            .to_postfix()
            .iter()
            .any(|t| matches!(t, seqasub::tree::Token::Param(_)));
        fixed.then(|| e.eval(&[]))
    };
    let handshake = Handshake {
        probe: ProbeInfo {
            radius: plan.tree.probe.radius,
            press: Some(plan.tree.probe.press),
            release_offset: constant(&plan.tree.probe.release_offset),
            contact_offset: constant(&plan.tree.probe.contact_offset),
        },
        allow_probe_mismatch: args.allow_probe_mismatch,
        guards,
        // Ids continue across a resume: the log's requests come first.
        first_id: plan.replay.as_ref().map_or(0, |(_, r)| r.requests()) + 1,
    };
    Process::spawn(cmd, std::time::Duration::from_secs_f64(args.timeout), handshake)
        .map(|p| Box::new(p) as Box<dyn Backend>)
        .map_err(|e| Failure::fault(format!("error: {e}")))
}

#[cfg(not(all(feature = "process", unix)))]
fn process_backend(_cmd: &str, _args: &RunArgs, _plan: &Plan) -> Result<Box<dyn Backend>, Failure> {
    Err(Failure::usage(
        "error: this seqasub was built without the `process` backend (it needs Unix and the `process` feature)",
    ))
}

/// Run the plan against its backend, narrate it, log it, and print the report.
fn execute(args: &RunArgs, plan: Plan) -> Result<(), Failure> {
    // The backend first: a bridge that fails its handshake leaves no (empty) log behind.
    let live = live_backend(args, &plan)?;
    let mut log = open_log(args, &plan)?;
    let mut backend: Box<dyn Backend> = match (&args.resume, &plan.replay) {
        (Some(_), Some((_, recording))) => Box::new(Resume::new(recording, live)),
        _ => live,
    };
    let mut narrator = Narrator::new(&plan.tree, args.quiet || args.format == Format::Json);
    let mut heartbeat = Heartbeat::start();
    // The heartbeat first: it clears its spinner before the narrator prints.
    let mut observers: Vec<&mut dyn Observer> = vec![&mut heartbeat, &mut narrator];
    if let Some(log) = log.as_mut() {
        observers.push(log);
    }
    let mut config = RunConfig::new(plan.seed, plan.particles)
        .map_err(|e| Failure::usage(format!("error: {e}")))?
        .with_policy(plan.policy);
    if let Some(truth) = plan.truth {
        config = config.with_truth(truth);
    }
    let metadata = RunMetadata {
        file: args.file.display().to_string(),
        file_hash: plan.file_hash,
        source: plan.text,
        overrides: plan.overrides,
    };
    // A configuration that does not fit the tree (too many particles for this world) is a usage
    // error; anything after the run started is a failed run.
    let interpreter = Interpreter::new(&plan.tree, backend.as_mut(), observers, config, metadata)
        .map_err(|e| Failure::usage(format!("error: {e}")))?;
    let report = interpreter.run().map_err(|e| Failure::fault(format!("error: {e}")))?;
    if let Some(log) = &log {
        log.finish()?;
    }
    match args.format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&report).unwrap_or_default()),
        Format::Text => print_summary(&report),
    }
    Ok(())
}

fn print_summary(report: &RunReport) {
    let error = report
        .goal_error_m
        .map_or("unknown".to_string(), |e| format!("{:.1} mm", e * 1000.0));
    let goal = if report.goal_cost > 0.0 {
        format!(" (+ {:.3} for the goal motion)", report.goal_cost)
    } else {
        String::new()
    };
    let verdict = match (report.thresholds_met, report.consistent) {
        (true, true) => "localised",
        (true, false) => "INCONSISTENT (thresholds met)",
        (false, _) => "NOT localised",
    };
    println!(
        "{verdict}: {} primitive action{}, cost {:.3}{goal}, path {:.2} m, goal error {error}",
        report.primitive_actions,
        if report.primitive_actions == 1 { "" } else { "s" },
        report.total_cost,
        report.path_length_m
    );
    for (name, estimate) in &report.posterior {
        let truth = report
            .truth
            .as_ref()
            .and_then(|t| t.get(name))
            .map_or(String::new(), |t| format!(" (truth {t})"));
        match &estimate.values {
            Some(values) => {
                let shown: Vec<String> = values.iter().map(|(v, p)| format!("{v} {p:.3}")).collect();
                println!(
                    "  {name} = {} ({}){truth}",
                    estimate.mode().unwrap_or("?"),
                    shown.join(", ")
                );
            }
            None => println!("  {name} = {:.4} +- {:.4}{truth}", estimate.mean, estimate.std),
        }
    }
    for warning in &report.warnings {
        println!("  warning: {warning}");
    }
}
