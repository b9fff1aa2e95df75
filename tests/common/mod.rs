//! Helpers shared by the integration tests that drive the binaries.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Run `seqasub` with these arguments, without colour.
pub fn seqasub(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_seqasub"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("run seqasub")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The events of a JSON Lines text, each line parsed (a line that is not JSON fails the test).
pub fn json_lines(text: &str) -> Vec<serde_json::Value> {
    text.lines()
        .map(|l| serde_json::from_str(l).expect("every logged line is JSON"))
        .collect()
}

/// The events of a run log (none when there is no log to read).
pub fn events(log: impl AsRef<std::path::Path>) -> Vec<serde_json::Value> {
    json_lines(&std::fs::read_to_string(log).unwrap_or_default())
}
/// A process's peak resident memory so far, in KiB, from `/proc` (Linux; `None` elsewhere or
/// once it has exited).
pub fn peak_memory_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

pub mod calibration;
pub mod mutate;
pub mod soundness;

/// The `.hier` files of a directory, sorted.
pub fn hier_files(dir: &str) -> Vec<std::path::PathBuf> {
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot list {dir}: {e}"))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "hier"))
        .collect();
    files.sort();
    files
}

/// A source split into tokens for mutation: runs of word characters (with `.`), runs of spaces,
/// and single other characters.
pub fn tokens(source: &str) -> Vec<String> {
    let word = |c: char| c.is_alphanumeric() || c == '_' || c == '.';
    let mut out: Vec<String> = Vec::new();
    for c in source.chars() {
        match out.last_mut() {
            Some(last) if word(c) && last.chars().all(word) => last.push(c),
            Some(last) if c == ' ' && last.chars().all(|l| l == ' ') => last.push(c),
            _ => out.push(c.to_string()),
        }
    }
    out
}

/// `seqasub ARGS` must exit with `status` and say `words` on stderr; its output, for more checks.
pub fn refused(args: &[&str], status: i32, words: &str) -> Output {
    let o = seqasub(args);
    assert_eq!(o.status.code(), Some(status), "{args:?}: {}", stderr(&o));
    assert!(
        stderr(&o).contains(words),
        "{args:?}: expected `{words}` in {}",
        stderr(&o)
    );
    o
}

/// A log of `hand_table.hier` (seed 3) written to `path`, with its header changed by `edit`; the
/// path, as a string.
pub fn tampered_log(path: &std::path::Path, edit: impl Fn(&mut serde_json::Value)) -> String {
    let log = path.to_string_lossy().into_owned();
    let o = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--seed",
        "3",
        "--quiet",
        "--log",
        &log,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(path).expect("the log");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut header: serde_json::Value = serde_json::from_str(&lines[0]).expect("the header");
    edit(&mut header);
    lines[0] = header.to_string();
    std::fs::write(path, lines.join("\n") + "\n").expect("write the log");
    log
}
