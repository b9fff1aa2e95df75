//! `seqasub replay LOG`: re-check a run log on its own. The hierarchy is recompiled from the source
//! recorded in the log's header (and must give the recorded tree), or from `--file`, whose hash must
//! match; the interpreter runs against the recorded observations and every event it emits must
//! equal the recorded one.

use super::run::{read_recording, recorded};
use super::source;
use seqasub::backend::replay::Replay;
use seqasub::log::{Event, Recorder};
use seqasub::{Interpreter, RunConfig, RunMetadata};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct ReplayArgs {
    /// The run log (JSON Lines) to re-check
    pub log: PathBuf,
    /// Compile this hierarchy file instead of using the tree in the log's header
    #[arg(long)]
    pub file: Option<PathBuf>,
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

/// The tree's meshes are the files the log recorded: the same paths with the same hashes.
pub fn same_assets(recorded: &[seqasub::log::AssetRecord], tree: &seqasub::TaskTree) -> Result<(), String> {
    let now = seqasub::log::AssetRecord::of(tree);
    for (was, is) in recorded.iter().zip(&now) {
        if was != is {
            return Err(format!(
                "diverged: the log was recorded with the mesh `{}` of hash {}, now `{}` has hash {}",
                was.path, was.hash, is.path, is.hash
            ));
        }
    }
    if recorded.len() != now.len() {
        return Err(format!(
            "diverged: the log was recorded with {} mesh files, the hierarchy now has {}",
            recorded.len(),
            now.len()
        ));
    }
    Ok(())
}

/// A log made ready to run again: its recording, the tree rebuilt (and checked against the
/// header), and the run's configuration and metadata.
pub struct Rebuilt {
    pub recording: seqasub::log::Recording,
    pub tree: seqasub::TaskTree,
    pub config: RunConfig,
    pub metadata: RunMetadata,
}

/// Read a log and rebuild what ran it (`file` instead of the recorded source when given); every
/// refusal is printed, with the exit code to end on.
pub fn rebuild(log: &std::path::Path, file_arg: Option<&std::path::Path>) -> Result<Rebuilt, ExitCode> {
    let recording = match read_recording(log) {
        Ok(r) => r,
        Err(message) => {
            eprintln!("{message}");
            return Err(ExitCode::from(2));
        }
    };
    let Event::Header {
        tree,
        file_hash,
        file,
        source: recorded_source,
        assets: recorded_assets,
        overrides,
        ..
    } = recording.header()
    else {
        eprintln!("error: `{}` has no header", log.display());
        return Err(ExitCode::from(2));
    };
    // The hash must be the recorded source's: a log whose hash was edited, or whose source was,
    // is refused rather than replayed as "identical".
    if !recorded_source.is_empty() && seqasub::log::fingerprint(recorded_source) != *file_hash {
        eprintln!(
            "diverged: the log's file hash {file_hash} is not the hash of the hierarchy it records ({}); the log was altered",
            seqasub::log::fingerprint(recorded_source)
        );
        return Err(ExitCode::from(1));
    }
    let tree = match file_arg {
        Some(path) => match source::load(path) {
            Ok((text, compiled)) => {
                let hash = seqasub::log::fingerprint(&text);
                if &hash != file_hash {
                    eprintln!(
                        "diverged: the log was recorded from a file with hash {file_hash}, `{}` has hash {hash}",
                        path.display()
                    );
                    return Err(ExitCode::from(1));
                }
                match overrides.apply(&compiled) {
                    Ok(tree) => tree,
                    Err(message) => {
                        eprintln!("error: the log's `overrides`: {message}");
                        return Err(ExitCode::from(1));
                    }
                }
            }
            Err(error) => return Err(ExitCode::from(source::report(&error))),
        },
        // Recompile the source recorded in the header, with the header's overrides; it must give
        // the recorded tree.
        None if !recorded_source.is_empty() => match seqasub::compile(recorded_source).map(|c| overrides.apply(&c)) {
            Ok(Ok(compiled)) if compiled == **tree => compiled,
            Ok(Err(message)) => {
                eprintln!("error: the log's `overrides`: {message}");
                return Err(ExitCode::from(1));
            }
            Ok(_) => {
                eprintln!("diverged: the hierarchy recorded in the log compiles to another tree with this seqasub");
                return Err(ExitCode::from(1));
            }
            Err(diagnostics) => {
                let name = format!("{file} (recorded in the log)");
                eprint!(
                    "{}",
                    seqasub::diagnostics::render(diagnostics.diagnostics(), &name, recorded_source, source::colour())
                );
                return Err(ExitCode::from(1));
            }
        },
        None => (**tree).clone(),
    };
    let mut tree = tree;
    // Meshes: read below the hierarchy's directory (the file given, or the one the log names),
    // and hold them to the hashes the log recorded.
    if file_arg.is_none()
        && let Err(found) = source::load_meshes(&mut tree, std::path::Path::new(file))
    {
        let name = format!("{file} (recorded in the log)");
        eprint!(
            "{}",
            seqasub::diagnostics::render(&found, &name, recorded_source, source::colour())
        );
        return Err(ExitCode::from(1));
    }
    if let Err(message) = same_assets(recorded_assets, &tree) {
        eprintln!("{message}");
        return Err(ExitCode::from(1));
    }
    let header = match recorded(&recording, &tree) {
        Ok(h) => h,
        Err(message) => {
            eprintln!("{message}");
            return Err(ExitCode::from(2));
        }
    };
    let mut config = match RunConfig::new(header.seed, header.particles) {
        Ok(config) => config.with_policy(header.policy),
        Err(e) => {
            eprintln!("error: the log's header: {e}");
            return Err(ExitCode::from(2));
        }
    };
    if let Some(truth) = header.truth.clone() {
        config = config.with_truth(truth);
    }
    let metadata = RunMetadata {
        file: file.clone(),
        file_hash: header.file_hash.clone(),
        source: recorded_source.clone(),
        overrides: overrides.clone(),
    };
    Ok(Rebuilt {
        recording: recording.clone(),
        tree,
        config,
        metadata,
    })
}

/// Run a rebuilt log again against its own observations: the events replayed and the report, or
/// why the run could not be.
pub fn rerun(rebuilt: &Rebuilt, config: RunConfig) -> (Vec<Event>, Result<seqasub::RunReport, String>) {
    let mut backend = Replay::new(&rebuilt.recording);
    let mut events = Recorder::default();
    // A tree taken from the log (no source recorded) is validated here before anything runs.
    let result = Interpreter::new(
        &rebuilt.tree,
        &mut backend,
        vec![&mut events],
        config,
        rebuilt.metadata.clone(),
    )
    .map_err(|e| format!("error: the log's header: {e}"))
    .and_then(|interpreter| interpreter.run().map_err(|e| format!("diverged: {e}")));
    (events.0, result)
}

pub fn replay(args: &ReplayArgs) -> ExitCode {
    let rebuilt = match rebuild(&args.log, args.file.as_deref()) {
        Ok(r) => r,
        Err(code) => return code,
    };
    let steps = Replay::new(&rebuilt.recording).len();
    let (events, result) = rerun(&rebuilt, rebuilt.config.clone());
    let recording = &rebuilt.recording;
    let replayed: Vec<Event> = events.iter().map(comparable).collect();
    let original: Vec<Event> = recording.events.iter().map(comparable).collect();
    if let Some(k) = (0..replayed.len().min(original.len())).find(|&k| replayed[k] != original[k]) {
        let json = |e: &Event| serde_json::to_string(e).unwrap_or_default();
        eprintln!(
            "diverged at event {} of the log:\n  log:    {}\n  replay: {}",
            k + 1,
            json(&original[k]),
            json(&replayed[k])
        );
        return ExitCode::from(1);
    }
    if let Err(e) = result {
        eprintln!("{e}");
        return ExitCode::from(1);
    }
    if replayed.len() != original.len() {
        eprintln!(
            "diverged: the log has {} events, the replay {}",
            original.len(),
            replayed.len()
        );
        return ExitCode::from(1);
    }
    println!(
        "identical: {} events, {steps} step{} replayed from `{}`",
        original.len(),
        if steps == 1 { "" } else { "s" },
        args.log.display()
    );
    ExitCode::SUCCESS
}
