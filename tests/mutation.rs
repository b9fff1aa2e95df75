//! A stable, time-bounded mutation test: the shipped hierarchies and every test file, mutated by
//! deleting, duplicating, swapping and inserting tokens, must never panic the compiler, give a
//! span outside the source or an internal error, and every mutant that compiles must validate,
//! round-trip and run with a log that reads back (`common::soundness`).
//!
//! It runs for `SEQASUB_MUTATION_SECONDS` seconds (3 by default; `.ci/run` gives it 60). Mutant `k`
//! is a function of `k` alone (`seqasub::seed::derive_seed`), so a failure names `k` and the mutated source, and
//! `SEQASUB_MUTATION_START=k` replays it first.

mod common;

use common::mutate::{corpus, mutant};
use std::time::{Duration, Instant};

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
