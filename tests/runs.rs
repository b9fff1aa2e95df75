//! Golden whole runs: for every shipped hierarchy and seeds 1-3, `seqasub run FILE --seed k --format
//! json --log LOG` must print exactly `tests/data/runs/STEM.seedK.json` and write exactly
//! `tests/data/runs/STEM.seedK.jsonl`, byte for byte. They are the regression net of any change
//! that should not change behaviour (a refactoring, a faster kernel): such a change leaves them
//! alone. A change that means to alter runs regenerates them with
//! `UPDATE_GOLDEN=1 cargo test --release --test runs` and the diff is reviewed in the commit.

mod common;

use common::{seqasub, stderr, stdout};
use std::path::Path;

const SEEDS: [u64; 3] = [1, 2, 3];

fn update() -> bool {
    std::env::var_os("UPDATE_GOLDEN").is_some()
}

/// Compare with the golden file or rewrite it; a failure message names the first differing line.
fn compare(golden: &Path, actual: &str) -> Option<String> {
    if update() {
        std::fs::write(golden, actual).expect("write golden run");
        return None;
    }
    let expected = match std::fs::read_to_string(golden) {
        Ok(text) => text,
        Err(e) => return Some(format!("{}: {e} (regenerate with UPDATE_GOLDEN=1)", golden.display())),
    };
    if expected == actual {
        return None;
    }
    let line = expected
        .lines()
        .zip(actual.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| expected.lines().count().min(actual.lines().count()));
    Some(format!(
        "{} differs from the run at line {}:\n--- expected\n{}\n--- actual\n{}",
        golden.display(),
        line + 1,
        expected.lines().nth(line).unwrap_or("<end of file>"),
        actual.lines().nth(line).unwrap_or("<end of file>"),
    ))
}

#[test]
fn shipped_runs_match_their_golden_logs_and_reports() {
    let dir = Path::new("tests/data/runs");
    std::fs::create_dir_all(dir).expect("create tests/data/runs");
    let scratch = std::env::temp_dir().join(format!("seqasub-runs-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("temp dir");
    let files = common::hier_files("hierarchies");
    assert!(files.len() >= 4, "the shipped hierarchies are missing");
    let mut failures = Vec::new();
    let mut compared = 0;
    for file in &files {
        let stem = file.file_stem().and_then(|s| s.to_str()).expect("file name");
        let path = file.to_string_lossy().replace('\\', "/");
        for seed in SEEDS {
            let log = scratch.join(format!("{stem}.seed{seed}.jsonl"));
            let _ = std::fs::remove_file(&log);
            let seed_text = seed.to_string();
            let log_text = log.to_string_lossy().into_owned();
            let o = seqasub(&[
                "run", &path, "--seed", &seed_text, "--format", "json", "--log", &log_text,
            ]);
            assert_eq!(o.status.code(), Some(0), "{path} seed {seed}: {}", stderr(&o));
            let written = std::fs::read_to_string(&log).expect("the run wrote its log");
            failures.extend(compare(&dir.join(format!("{stem}.seed{seed}.json")), &stdout(&o)));
            failures.extend(compare(&dir.join(format!("{stem}.seed{seed}.jsonl")), &written));
            compared += 2;
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
    assert_eq!(compared, files.len() * SEEDS.len() * 2);
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}
