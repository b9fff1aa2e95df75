//! `seqasub check` and `seqasub parse`.

use super::source::{self, SourceError};
use super::{Emit, Format};
use seqasub::tree::{TaskKind, TaskTree};
use std::path::PathBuf;
use std::process::ExitCode;

/// A one-line summary of a valid tree.
pub fn summary(tree: &TaskTree) -> String {
    let lower: Vec<usize> = tree
        .tasks
        .iter()
        .filter_map(|t| match &t.kind {
            TaskKind::Lower { sampler, .. } => Some(sampler.count),
            TaskKind::Higher { .. } => None,
        })
        .collect();
    format!(
        "{} parameters, {} tasks under `{}` ({} lower-level, {} candidate actions), {} particles",
        tree.params.len(),
        tree.tasks.len(),
        tree.tasks[tree.root].name,
        lower.len(),
        lower.iter().sum::<usize>(),
        tree.belief.particles
    )
}

pub fn check(files: &[PathBuf], format: Format) -> ExitCode {
    let mut worst = 0u8;
    let mut records = Vec::new();
    for path in files {
        let name = path.display().to_string();
        match source::load(path) {
            Ok((_, tree)) => match format {
                Format::Text => println!("ok: {name}: {}", summary(&tree)),
                Format::Json => records.push(serde_json::json!({ "file": name, "ok": true, "diagnostics": [] })),
            },
            Err(error) => {
                let code = match (&error, format) {
                    (
                        SourceError::Diagnostics {
                            name,
                            text,
                            diagnostics,
                        },
                        Format::Json,
                    ) => {
                        let list: Vec<_> = diagnostics.iter().map(|d| d.to_json(name, text)).collect();
                        records.push(serde_json::json!({ "file": name, "ok": false, "diagnostics": list }));
                        1
                    }
                    (SourceError::Io(message), Format::Json) => {
                        eprintln!("{message}");
                        records.push(serde_json::json!({ "file": name, "ok": false, "error": message }));
                        2
                    }
                    (error, Format::Text) => source::report(error),
                };
                worst = worst.max(code);
            }
        }
    }
    if format == Format::Json {
        println!("{}", serde_json::to_string_pretty(&records).unwrap_or_default());
    }
    ExitCode::from(worst)
}

pub fn parse(path: &std::path::Path, emit: Emit) -> ExitCode {
    match source::load(path) {
        Ok((_, tree)) => {
            match emit {
                Emit::Ron => println!("{}", tree.to_ron()),
                Emit::Json => println!(
                    "{}",
                    serde_json::to_string_pretty(&tree).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
                ),
            }
            ExitCode::SUCCESS
        }
        Err(error) => ExitCode::from(source::report(&error)),
    }
}
