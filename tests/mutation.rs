//! A stable, time-bounded mutation test: the shipped hierarchies and every test file, mutated by
//! deleting, duplicating, swapping and inserting tokens, must never panic the compiler, give a
//! span outside the source or an internal error, and every mutant that compiles must validate,
//! round-trip and run with a log that reads back (`common::soundness`).
//!
//! It runs for `SEQASUB_MUTATION_SECONDS` seconds (3 by default; `.ci/run` gives it 60). Mutant `k`
//! is a function of `k` alone (`seqasub::seed::derive_seed`), so a failure names `k` and the mutated source, and
//! `SEQASUB_MUTATION_START=k` replays it first.

mod common;

use std::time::{Duration, Instant};

/// What the insertions draw from: punctuation, keywords, extreme numbers, multi-byte text
/// (accented, four-byte, a bidirectional override) and the pieces of `let` chains (with the
/// `let_doubling` and `let_uses` files in the corpus, mutants that double a `let` again or use it
/// once more).
const INSERTS: [&str; 31] = [
    "{",
    "}",
    "(",
    ")",
    "[",
    "]",
    ",",
    "-",
    "0",
    "1e999",
    "deg",
    "root",
    "task",
    "children",
    "at",
    ".contact",
    "x",
    "/",
    "\u{e9}",
    "\n",
    "0 / 0",
    "1e300 m",
    "// caf\u{e9}\n",
    "\u{1f980}",
    "\u{202e}",
    "\"caf\u{e9}\"",
    "\nlet ",
    " = ",
    " + ",
    "a10",
    "z",
];

/// Draws of mutant `k`: the `i`-th is `derive_seed(k, i)`, so a mutant is a function of `k` alone.
struct Draws {
    mutant: u64,
    drawn: u64,
}

impl Draws {
    fn below(&mut self, n: usize) -> usize {
        self.drawn += 1;
        (seqasub::seed::derive_seed(self.mutant, self.drawn) % n.max(1) as u64) as usize
    }
}

fn corpus() -> Vec<String> {
    ["hierarchies", "tests/data/ok", "tests/data/err", "tests/data/trust"]
        .iter()
        .flat_map(|dir| common::hier_files(dir))
        .filter(|p| std::fs::metadata(p).is_ok_and(|m| m.len() < 20_000))
        .map(|p| std::fs::read_to_string(p).expect("read"))
        .collect()
}

fn mutant(files: &[String], k: u64) -> String {
    let mut rng = Draws { mutant: k, drawn: 0 };
    let mut toks = common::tokens(&files[rng.below(files.len())]);
    for _ in 0..1 + rng.below(4) {
        let n = toks.len();
        if n == 0 {
            toks.push(INSERTS[rng.below(INSERTS.len())].to_string());
            continue;
        }
        match rng.below(4) {
            0 => {
                toks.remove(rng.below(n));
            }
            1 => {
                let i = rng.below(n);
                let t = toks[i].clone();
                toks.insert(i, t);
            }
            2 => {
                let (a, b) = (rng.below(n), rng.below(n));
                toks.swap(a, b);
            }
            _ => {
                let i = rng.below(n + 1);
                toks.insert(i, INSERTS[rng.below(INSERTS.len())].to_string());
            }
        }
    }
    toks.concat()
}

#[test]
fn mutants_of_every_file_are_sound_for_a_bounded_time() {
    let seconds: u64 = std::env::var("SEQASUB_MUTATION_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let start: u64 = std::env::var("SEQASUB_MUTATION_START")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let files = corpus();
    assert!(files.len() > 60, "the corpus was not found");
    let deadline = Instant::now() + Duration::from_secs(seconds);
    let (mut tried, mut compiled) = (0u64, 0u64);
    let mut k = start;
    while Instant::now() < deadline {
        let source = mutant(&files, k);
        compiled += u64::from(seqasub::compile(&source).is_ok());
        if let Err(problem) = common::soundness::check_source(&source) {
            panic!("mutant {k} (SEQASUB_MUTATION_START={k}): {problem}\n--- source\n{source}");
        }
        tried += 1;
        k += 1;
    }
    eprintln!("{tried} mutants in {seconds} s, {compiled} compiled and ran");
    assert!(tried >= 50, "only {tried} mutants were tried");
    assert!(compiled >= 1, "no mutant compiled, so none ran");
}
