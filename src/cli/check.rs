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
            TaskKind::Lower { .. } => Some(t.candidate_count()),
            TaskKind::Higher { .. } => None,
        })
        .collect();
    let count = |n: usize, what: &str| format!("{n} {what}{}", if n == 1 { "" } else { "s" });
    format!(
        "{}, {} under `{}` ({} lower-level, {}), {}",
        count(tree.params.len(), "parameter"),
        count(tree.tasks.len(), "task"),
        tree.tasks[tree.root].name,
        lower.len(),
        count(lower.iter().sum::<usize>(), "candidate action"),
        count(tree.belief.particles, "particle")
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
                            omitted,
                        },
                        Format::Json,
                    ) => {
                        let list: Vec<_> = diagnostics.iter().map(|d| d.to_json(name, text)).collect();
                        records.push(
                            serde_json::json!({ "file": name, "ok": false, "diagnostics": list, "omitted": omitted }),
                        );
                        1
                    }
                    (SourceError::File(e), Format::Json) => {
                        let message = format!("error: {e}");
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
            let text = match emit {
                Emit::Ron => tree.to_ron().map_err(|e| e.to_string()),
                Emit::Json => serde_json::to_string_pretty(&tree).map_err(|e| e.to_string()),
            };
            match text {
                Ok(text) => {
                    println!("{text}");
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!(
                        "internal error: the compiled tree cannot be written: {e}; this is a bug in seqasub, please report it"
                    );
                    ExitCode::from(1)
                }
            }
        }
        Err(error) => ExitCode::from(source::report(&error)),
    }
}

/// `seqasub fmt`: each file in the canonical layout, written in place and named on stdout
/// (`reformatted FILE`) when it changed (or, with `check`, only listed when it would change);
/// `-` reads stdin and writes stdout.
pub fn fmt(files: &[PathBuf], check: bool) -> ExitCode {
    let mut worst = 0u8;
    for path in files {
        let stdin = path.as_os_str() == "-";
        let name = if stdin {
            "<stdin>".to_string()
        } else {
            path.display().to_string()
        };
        let read = if stdin {
            source::read_stdin()
        } else {
            source::read(path)
        };
        let text = match read {
            Ok(text) => text,
            Err(message) => {
                eprintln!("{message}");
                worst = 2;
                continue;
            }
        };
        let formatted = match seqasub::format(&text) {
            Ok(f) => f,
            Err(error) => {
                let error = error.with_name(&name);
                let code = source::report(&SourceError::Diagnostics {
                    name: name.clone(),
                    text: text.clone(),
                    diagnostics: error.diagnostics().to_vec(),
                    omitted: error.omitted(),
                });
                worst = worst.max(code);
                continue;
            }
        };
        if stdin {
            print!("{formatted}");
        } else if formatted != text {
            if check {
                println!("{name}");
                worst = worst.max(1);
            } else if let Err(e) = std::fs::write(path, &formatted) {
                eprintln!("error: cannot write `{name}`: {e}");
                worst = 2;
            } else {
                println!("reformatted {name}");
            }
        }
    }
    ExitCode::from(worst)
}
