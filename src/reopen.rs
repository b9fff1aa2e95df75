//! A run log opened to be run again: by `replay` (every event compared), by `run --replay` and
//! `run --resume` (its steps served, then a live backend), and by `view` (the run's hypotheses
//! recovered). Every front end opens a log here, with one set of checks:
//!
//! - the log is at most [`MAX_LOG_BYTES`], JSON Lines of this seqasub's format version, with a
//!   header first;
//! - the header's `file_hash` is the hash of the source it records (an edited hash or source is
//!   refused), and of the hierarchy file given instead, when one is;
//! - the tree compiled from that text, with the header's overrides applied, is the header's tree;
//!   a header without a source has its tree validated;
//! - every mesh is read below the hierarchy's directory and has the hash the header records;
//! - the seed, particle count, policy and truth are usable.

use crate::files::{FileError, Files, MAX_LOG_BYTES};
use crate::interp::{Interpreter, Policy, RunConfig, RunMetadata, RunReport};
use crate::load::{self, LoadError};
use crate::log::{AssetRecord, Event, Recorder, Recording};
use seqasub_lang::TaskTree;
use std::path::Path;

/// Why a log cannot be run again.
#[derive(Clone, Debug)]
pub enum LogError {
    /// The log could not be read (the command line exits 2).
    File(FileError),
    /// The log is not a usable log (not JSON Lines, another format version, no header, an
    /// unusable header): the message as printed, `error: ...` (the command line exits 2).
    Unusable(String),
    /// The log disagrees with itself, with the files, or with its own replay: the message as
    /// printed, `diverged: ...` or `error: ...` (the command line exits 1).
    Diverged(String),
    /// A hierarchy (the file given, or the source the log records) has diagnostics (exit 1).
    Diagnostics(LoadError),
}

impl LogError {
    /// The command line's exit status for it.
    pub fn status(&self) -> u8 {
        match self {
            LogError::File(_) | LogError::Unusable(_) => 2,
            LogError::Diverged(_) => 1,
            LogError::Diagnostics(e) => match e {
                LoadError::File(_) => 2,
                _ => 1,
            },
        }
    }

    /// The text the command line prints to stderr for it.
    pub fn render(&self, colour: bool) -> String {
        match self {
            LogError::File(e) => format!("error: {e}\n"),
            LogError::Unusable(m) | LogError::Diverged(m) => format!("{m}\n"),
            LogError::Diagnostics(e) => e.render(colour),
        }
    }
}

impl std::fmt::Display for LogError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.render(false).trim_end())
    }
}

impl std::error::Error for LogError {}

/// What a log's header says about the run it records.
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded {
    /// The run's seed.
    pub seed: u64,
    /// Its particle count.
    pub particles: usize,
    /// The true parameters, in the tree's order, when the run knew them.
    pub truth: Option<Vec<f64>>,
    /// The hash of the hierarchy's text.
    pub file_hash: String,
    /// How actions were chosen.
    pub policy: Policy,
}

/// A log made ready to run again: its recording, the tree rebuilt and checked against the
/// header, and the run's configuration and metadata.
#[derive(Clone, Debug)]
pub struct Reopened {
    /// The log's events.
    pub recording: Recording,
    /// The tree that ran, its meshes attached.
    pub tree: TaskTree,
    /// What the header records.
    pub header: Recorded,
    /// The recorded run's configuration (seed, particles, policy, truth).
    pub config: RunConfig,
    /// The recorded run's metadata (the file named in the header, its text and overrides).
    pub metadata: RunMetadata,
}

/// What [`Reopened::verify`] found: the replay agreed with every event.
#[derive(Clone, Debug)]
pub struct Verified {
    /// The replayed run's report.
    pub report: RunReport,
    /// How many events the log holds.
    pub events: usize,
    /// How many steps were replayed.
    pub steps: usize,
}

fn unusable(message: impl Into<String>) -> LogError {
    LogError::Unusable(message.into())
}

fn diverged(message: impl Into<String>) -> LogError {
    LogError::Diverged(message.into())
}

/// Read the log at `path` and parse it.
pub fn read_recording(files: &dyn Files, path: &Path) -> Result<Recording, LogError> {
    let text = files
        .read_text(path, MAX_LOG_BYTES, "a run log")
        .map_err(LogError::File)?;
    Recording::parse(&text).map_err(|e| unusable(format!("error: `{}`: {e}", path.display())))
}

/// Open the log at `log` and rebuild what ran it: from the source its header records, or from
/// the hierarchy at `file` when one is given (its hash must be the recorded one). Meshes are read
/// below the hierarchy's directory (`file`'s, or the one the header names).
pub fn open(files: &dyn Files, log: &Path, file: Option<&Path>) -> Result<Reopened, LogError> {
    let recording = read_recording(files, log)?;
    let Event::Header {
        tree: recorded_tree,
        file_hash,
        file: recorded_file,
        source: recorded_source,
        assets: recorded_assets,
        overrides,
        ..
    } = recording.header()
    else {
        return Err(unusable(format!("error: `{}` has no header", log.display())));
    };
    // The hash must be the recorded source's: a log whose hash was edited, or whose source was,
    // is refused rather than replayed as "identical".
    if !recorded_source.is_empty() && crate::log::fingerprint(recorded_source) != *file_hash {
        return Err(diverged(format!(
            "diverged: the log's file hash {file_hash} is not the hash of the hierarchy it records ({}); the log was altered",
            crate::log::fingerprint(recorded_source)
        )));
    }
    let with_overrides = |compiled: &TaskTree| {
        overrides
            .apply(compiled)
            .map_err(|message| diverged(format!("error: the log's `overrides`: {message}")))
    };
    let same_tree = |tree: &TaskTree| {
        if tree == &**recorded_tree {
            Ok(())
        } else {
            Err(diverged(
                "diverged: the hierarchy recorded in the log compiles to another tree with this seqasub",
            ))
        }
    };
    let recorded_name = format!("{recorded_file} (recorded in the log)");
    let recorded_directory = load::directory_of(Path::new(recorded_file));
    let (tree, source) = match file {
        Some(path) => {
            let loaded = load::load(files, path).map_err(LogError::Diagnostics)?;
            let hash = crate::log::fingerprint(&loaded.text);
            if &hash != file_hash {
                return Err(diverged(format!(
                    "diverged: the log was recorded from a file with hash {file_hash}, `{}` has hash {hash}",
                    path.display()
                )));
            }
            let tree = with_overrides(&loaded.tree)?;
            if !recorded_source.is_empty() {
                same_tree(&tree)?;
            }
            (tree, loaded.text)
        }
        // The source the header records, compiled and its meshes read below the directory of
        // the file it names, as `load` does; with the header's overrides, it must give the
        // header's tree.
        None if !recorded_source.is_empty() => {
            let compiled = load::compile_at(files, recorded_source, &recorded_name, recorded_directory)
                .map_err(LogError::Diagnostics)?;
            let tree = with_overrides(&compiled)?;
            same_tree(&tree)?;
            (tree, recorded_source.clone())
        }
        None => {
            // No source: the header's tree alone, from wherever it came; it must be one the
            // compiler could have made.
            let mut tree = (**recorded_tree).clone();
            tree.validate()
                .map_err(|e| diverged(format!("error: the log's header: the task tree is not valid: {e}")))?;
            load::attach_meshes(files, &mut tree, recorded_directory).map_err(|diagnostics| {
                LogError::Diagnostics(LoadError::Diagnostics {
                    name: recorded_name.clone(),
                    text: String::new(),
                    omitted: 0,
                    diagnostics,
                })
            })?;
            (tree, String::new())
        }
    };
    same_assets(recorded_assets, &tree)?;
    let header = recorded(&recording, &tree)?;
    let mut config = RunConfig::new(header.seed, header.particles)
        .map_err(|e| unusable(format!("error: the log's header: {e}")))?
        .with_policy(header.policy);
    if let Some(truth) = header.truth.clone() {
        config = config.with_truth(truth);
    }
    let metadata = RunMetadata {
        file: recorded_file.clone(),
        file_hash: header.file_hash.clone(),
        source,
        overrides: overrides.clone(),
    };
    Ok(Reopened {
        recording,
        tree,
        header,
        config,
        metadata,
    })
}

/// The tree's meshes are the files the log recorded: the same paths with the same hashes.
fn same_assets(recorded: &[AssetRecord], tree: &TaskTree) -> Result<(), LogError> {
    let now = AssetRecord::of(tree);
    for (was, is) in recorded.iter().zip(&now) {
        if was != is {
            return Err(diverged(format!(
                "diverged: the log was recorded with the mesh `{}` of hash {}, now `{}` has hash {}",
                was.path, was.hash, is.path, is.hash
            )));
        }
    }
    if recorded.len() != now.len() {
        return Err(diverged(format!(
            "diverged: the log was recorded with {} mesh files, the hierarchy now has {}",
            recorded.len(),
            now.len()
        )));
    }
    Ok(())
}

/// The seed, particles, truth and policy of a log's header, the truth ordered as `tree`'s
/// parameters.
fn recorded(recording: &Recording, tree: &TaskTree) -> Result<Recorded, LogError> {
    let Event::Header {
        seed,
        particles,
        truth,
        file_hash,
        policy,
        ..
    } = recording.header()
    else {
        return Err(unusable("error: the log has no header"));
    };
    let policy = Policy::parse(policy).map_err(|e| unusable(format!("error: the log's header: {e}")))?;
    let truth = match truth {
        Some(map) => {
            let mut values = Vec::new();
            for p in &tree.params {
                let v = map
                    .get(&p.name)
                    .ok_or_else(|| unusable(format!("error: the log's truth has no value for `{}`", p.name)))?;
                values.push(*v);
            }
            Some(values)
        }
        None => None,
    };
    Ok(Recorded {
        seed: *seed,
        particles: *particles,
        truth,
        file_hash: file_hash.clone(),
        policy,
    })
}

/// The header without what may legitimately differ between a run and its replay.
fn comparable(event: &Event) -> Event {
    match event.clone() {
        Event::Header {
            version,
            file_hash,
            seed,
            particles,
            param_names,
            truth,
            prior,
            tree,
            source,
            policy,
            assets,
            overrides,
            ..
        } => Event::Header {
            overrides,
            assets,
            policy,
            version,
            file_hash,
            file: String::new(),
            source,
            seed,
            particles,
            backend: String::new(),
            param_names,
            truth,
            prior,
            tree,
        },
        other => other,
    }
}

impl Reopened {
    /// How many steps the log records.
    pub fn steps(&self) -> usize {
        crate::backend::replay::Replay::new(&self.recording).len()
    }

    /// Run the log again against its own observations with `config`: the events replayed and
    /// the report, or why the run could not be.
    pub fn rerun(&self, config: RunConfig) -> (Vec<Event>, Result<RunReport, String>) {
        let mut backend = crate::backend::replay::Replay::new(&self.recording);
        let mut events = Recorder::default();
        let result = Interpreter::new(
            &self.tree,
            &mut backend,
            vec![&mut events],
            config,
            self.metadata.clone(),
        )
        .map_err(|e| format!("error: the log's header: {e}"))
        .and_then(|interpreter| interpreter.run().map_err(|e| format!("diverged: {e}")));
        (events.0, result)
    }

    /// Whether the replayed events equal the logged ones, the header's file and backend aside.
    pub fn agrees(&self, events: &[Event]) -> bool {
        events.len() == self.recording.events.len()
            && events
                .iter()
                .zip(&self.recording.events)
                .all(|(a, b)| comparable(a) == comparable(b))
    }

    /// Run the log again with its own configuration and hold every event to the logged one.
    pub fn verify(&self) -> Result<Verified, LogError> {
        let (events, result) = self.rerun(self.config.clone());
        let replayed: Vec<Event> = events.iter().map(comparable).collect();
        let original: Vec<Event> = self.recording.events.iter().map(comparable).collect();
        if let Some(k) = (0..replayed.len().min(original.len())).find(|&k| replayed[k] != original[k]) {
            let json = |e: &Event| serde_json::to_string(e).unwrap_or_default();
            return Err(diverged(format!(
                "diverged at event {} of the log:\n  log:    {}\n  replay: {}",
                k + 1,
                json(&original[k]),
                json(&replayed[k])
            )));
        }
        let report = result.map_err(diverged)?;
        if replayed.len() != original.len() {
            return Err(diverged(format!(
                "diverged: the log has {} events, the replay {}",
                original.len(),
                replayed.len()
            )));
        }
        Ok(Verified {
            report,
            events: original.len(),
            steps: self.steps(),
        })
    }
}
