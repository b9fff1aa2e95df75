//! Every log seqasub writes can be read back, replayed and resumed: for every shipped hierarchy and
//! every `tests/data/ok` file, under every policy that can run on it, the run's log replays as
//! identical, and a log cut at several points (after the header, in the middle, before the last
//! event, inside a line) resumes to the same log and the same report as the uninterrupted run.
//!
//! Regression: logs of `select pomdp` tasks held `"score": null` for a waiting child (an infinity),
//! which the reader refused, so they could be neither replayed nor resumed.

mod common;

use common::{seqasub, stderr, stdout};
use seqasub::Policy;
use std::path::Path;

fn text(path: &Path) -> String {
    path.to_string_lossy().replace('\\', "/")
}

/// The points at which a log of these lines is cut, as byte lengths of the kept prefix.
fn cuts(log: &str) -> Vec<usize> {
    let ends: Vec<usize> = log.match_indices('\n').map(|(i, _)| i + 1).collect();
    let mut out = vec![ends[0], ends[ends.len() / 2], ends[ends.len() - 2]];
    // Inside the line after the middle one: the writer was killed while writing it.
    let middle = ends[ends.len() / 2];
    out.push(middle + (ends[ends.len() / 2 + 1] - middle) / 2);
    out.dedup();
    out
}

#[test]
fn every_log_replays_and_resumes_from_any_cut() {
    let scratch = std::env::temp_dir().join(format!("seqasub-logs-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("temp dir");
    let mut runs = 0;
    let mut pomdp_logs = 0;
    let mut failures = Vec::new();
    for file in [common::hier_files("hierarchies"), common::hier_files("tests/data/ok")].concat() {
        let source = std::fs::read_to_string(&file).expect("read");
        let tree = seqasub::compile(&source).expect("the ok files compile");
        let stem = file.file_stem().and_then(|s| s.to_str()).expect("name").to_string();
        for policy in Policy::ALL {
            if policy.check(&tree).is_err() {
                continue;
            }
            let name = format!("{stem}.{}", policy.name());
            let log = scratch.join(format!("{name}.jsonl"));
            let (log_text, file_text) = (text(&log), text(&file));
            let args = [
                "run",
                &file_text,
                "--seed",
                "2",
                "--policy",
                policy.name(),
                "--format",
                "json",
            ];
            let o = seqasub(&[&args[..], &["--log", &log_text]].concat());
            if o.status.code() != Some(0) {
                failures.push(format!("{name}: run failed: {}", stderr(&o)));
                continue;
            }
            runs += 1;
            let report = stdout(&o);
            let written = std::fs::read_to_string(&log).expect("log written");
            pomdp_logs += usize::from(written.contains("\"score\":null"));
            let replayed = seqasub(&["replay", &log_text]);
            if replayed.status.code() != Some(0) {
                failures.push(format!("{name}: replay: {}", stderr(&replayed)));
            }
            for cut in cuts(&written) {
                let partial = scratch.join(format!("{name}.cut{cut}.jsonl"));
                std::fs::write(&partial, &written[..cut]).expect("write the cut log");
                let partial_text = text(&partial);
                let resumed = seqasub(&[
                    "run",
                    &file_text,
                    "--format",
                    "json",
                    "--policy",
                    policy.name(),
                    "--resume",
                    &partial_text,
                ]);
                if resumed.status.code() != Some(0) {
                    failures.push(format!("{name} cut at byte {cut}: resume failed: {}", stderr(&resumed)));
                    continue;
                }
                if stdout(&resumed) != report {
                    failures.push(format!("{name} cut at byte {cut}: the resumed report differs"));
                }
                let completed = std::fs::read_to_string(&partial).expect("resumed log");
                if completed != written {
                    failures.push(format!("{name} cut at byte {cut}: the resumed log differs"));
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(runs >= 20, "only {runs} runs");
    assert!(
        pomdp_logs >= 2,
        "the POMDP files' logs (with waiting children) were not exercised"
    );
}
