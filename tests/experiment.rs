//! `seqasub experiment`: outputs, determinism across `--jobs`, shards and merge, figures, errors;
//! and the comparison the paper makes, on a small scale.

mod common;

use common::{seqasub, stderr};
use std::path::{Path, PathBuf};
use std::process::Output;

/// A fresh directory under the target directory.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

const FILES: [&str; 11] = [
    "manifest.json",
    "runs.csv",
    "steps.csv",
    "params.csv",
    "hypotheses.csv",
    "summary.md",
    "uncertainty.svg",
    "typical_runs.svg",
    "truths.svg",
    "topview.svg",
    "sideview.svg",
];

const POLICIES: &str = "hierarchical,flat,pomdp-qmdp,dual-execution,random";

/// A small hand-table experiment with every policy.
fn small(out: &Path, extra: &[&str]) -> Output {
    let out = out.to_str().expect("utf-8 path");
    let mut args = vec![
        "experiment",
        "hierarchies/hand_table.hier",
        "--policies",
        POLICIES,
        "--runs",
        "4",
        "--seed",
        "7",
        "--particles",
        "200",
        "--no-timing",
        "--out",
        out,
    ];
    args.extend_from_slice(extra);
    seqasub(&args)
}

fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(name).display()))
}

fn assert_same_files(a: &Path, b: &Path) {
    for f in FILES {
        assert_eq!(
            read(a, f),
            read(b, f),
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

fn csv(text: &str) -> (String, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default().to_string();
    let rows = lines.map(|l| l.split(',').map(str::to_string).collect()).collect();
    (header, rows)
}

#[test]
fn outputs_have_their_headers_and_one_row_per_run_and_step() {
    let dir = scratch("exp_rows");
    let o = small(&dir, &["--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let (header, runs) = csv(&read(&dir, "runs.csv"));
    assert_eq!(
        header,
        "policy,run,seed,primitive_actions,total_cost,goal_error_m,succeeded,plan_time_s,localised,collisions"
    );
    assert_eq!(runs.len(), 5 * 4);
    let (header, steps) = csv(&read(&dir, "steps.csv"));
    assert_eq!(
        header,
        "policy,run,seed,step,task,cost,entropy,uncertainty_reduction,probe_x,probe_y,probe_z"
    );
    let actions: usize = runs.iter().map(|r| r[3].parse::<usize>().expect("actions")).sum();
    assert_eq!(
        steps.len(),
        actions + runs.len(),
        "one row per action plus step 0 per run"
    );
    for s in steps.iter().filter(|s| s[3] == "0") {
        assert_eq!(s[4], "prior");
        assert_eq!(s[7], "0", "the reduction is 0 at step 0");
    }
    for s in &steps {
        let r: f64 = s[7].parse().expect("reduction");
        assert!((0.0..=1.0).contains(&r), "{r}");
    }
    let (_, params) = csv(&read(&dir, "params.csv"));
    assert_eq!(params.len(), steps.len(), "hand-table has one parameter");
    // Every policy reaches the goal on the hand-table problem.
    for r in &runs {
        assert_eq!(r[6], "true", "run {} of {} missed the goal by {} m", r[1], r[0], r[5]);
    }
    let summary = read(&dir, "summary.md");
    for p in POLICIES.split(',') {
        assert!(summary.contains(&format!("| {p} | 4 |")), "{summary}");
    }
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("| policy |"),
        "the table is printed"
    );
}

#[test]
fn results_are_identical_for_any_jobs() {
    let one = scratch("exp_jobs1");
    let two = scratch("exp_jobs2");
    assert_eq!(small(&one, &["--jobs", "1"]).status.code(), Some(0));
    assert_eq!(small(&two, &["--jobs", "2"]).status.code(), Some(0));
    assert_same_files(&one, &two);
}

#[test]
fn shards_merge_into_the_whole_experiment() {
    let whole = scratch("exp_whole");
    assert_eq!(small(&whole, &["--jobs", "2"]).status.code(), Some(0));
    let parts: Vec<PathBuf> = (1..=3).map(|i| scratch(&format!("exp_shard{i}"))).collect();
    for (i, dir) in parts.iter().enumerate() {
        let shard = format!("{}/3", i + 1);
        let o = small(dir, &["--shard", &shard]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let shard_runs: Vec<usize> = parts.iter().map(|d| csv(&read(d, "runs.csv")).1.len()).collect();
    assert_eq!(shard_runs.iter().sum::<usize>(), 20, "{shard_runs:?}");
    let merged = scratch("exp_merged");
    let mut args = vec!["experiment", "merge"];
    let names: Vec<&str> = parts.iter().rev().map(|p| p.to_str().expect("path")).collect();
    args.extend(names.iter().copied());
    args.extend(["--out", merged.to_str().expect("path")]);
    let o = seqasub(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_same_files(&whole, &merged);

    // A missing shard is named.
    let o = seqasub(&[
        "experiment",
        "merge",
        parts[0].to_str().expect("path"),
        parts[2].to_str().expect("path"),
        "--out",
        scratch("exp_incomplete").to_str().expect("path"),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("run 2 is in none of the directories"),
        "{}",
        stderr(&o)
    );

    // A shard of another experiment (here another seed) is refused, naming it and what differs.
    let other = scratch("exp_other_seed");
    let o = seqasub(&[
        "experiment",
        "hierarchies/hand_table.hier",
        "--policies",
        POLICIES,
        "--runs",
        "4",
        "--seed",
        "8",
        "--particles",
        "200",
        "--no-timing",
        "--shard",
        "2/3",
        "--out",
        other.to_str().expect("path"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let o = seqasub(&[
        "experiment",
        "merge",
        parts[0].to_str().expect("path"),
        other.to_str().expect("path"),
        parts[2].to_str().expect("path"),
        "--out",
        scratch("exp_mixed").to_str().expect("path"),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("exp_other_seed` comes from another experiment") && err.contains("its seed differs"),
        "{err}"
    );
}

#[test]
fn figures_are_well_formed_svg_with_their_series() {
    let dir = scratch("exp_svg");
    assert_eq!(small(&dir, &[]).status.code(), Some(0));
    for f in [
        "uncertainty.svg",
        "typical_runs.svg",
        "truths.svg",
        "topview.svg",
        "sideview.svg",
    ] {
        let text = read(&dir, f);
        let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg", "{f}");
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(str::to_string))
            .collect();
        let paths = doc.descendants().filter(|n| n.has_tag_name("path")).count();
        assert!(paths > 0, "{f} draws nothing");
        assert!(texts.len() > 5, "{f} has no title, axes or legend: {texts:?}");
        if f == "uncertainty.svg" || f == "typical_runs.svg" {
            for p in POLICIES.split(',') {
                assert!(texts.iter().any(|t| t == p), "{f} has no series for {p}: {texts:?}");
            }
            assert!(
                texts
                    .iter()
                    .any(|t| t.contains("primitive actions") || t.contains("time step"))
            );
        }
    }
    // hand-table: ten runs would be drawn; four here, one legend entry each.
    let truths = read(&dir, "truths.svg");
    assert_eq!(truths.matches("run ").count(), 4, "{truths}");
}

#[test]
fn a_run_seed_reproduces_the_run_on_its_own() {
    let dir = scratch("exp_seed");
    assert_eq!(small(&dir, &[]).status.code(), Some(0));
    let (_, runs) = csv(&read(&dir, "runs.csv"));
    for r in runs.iter().filter(|r| r[1] == "2") {
        let o = seqasub(&[
            "run",
            "hierarchies/hand_table.hier",
            "--seed",
            &r[2],
            "--policy",
            &r[0],
            "--particles",
            "200",
            "--format",
            "json",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let report: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
        assert_eq!(report["primitive_actions"].to_string(), r[3], "{}", r[0]);
        let total = report["total_cost"].as_f64().expect("cost") + report["goal_cost"].as_f64().expect("goal cost");
        assert_eq!(total.to_string(), r[4], "{}", r[0]);
        assert_eq!(
            report["goal_error_m"].as_f64().expect("error").to_string(),
            r[5],
            "{}",
            r[0]
        );
    }
}

#[test]
fn every_policy_logs_runs_that_replay_identically() {
    let dir = scratch("exp_replay");
    for policy in POLICIES.split(',') {
        let log = dir.join(format!("{policy}.jsonl"));
        let log = log.to_str().expect("path");
        let o = seqasub(&[
            "run",
            "hierarchies/hand_table.hier",
            "--policy",
            policy,
            "--seed",
            "5",
            "--particles",
            "300",
            "--log",
            log,
            "--quiet",
        ]);
        assert_eq!(o.status.code(), Some(0), "{policy}: {}", stderr(&o));
        let header = std::fs::read_to_string(log).expect("log");
        assert!(
            header
                .lines()
                .next()
                .unwrap_or_default()
                .contains(&format!("\"policy\":\"{policy}\"")),
            "the header names the policy"
        );
        let o = seqasub(&["replay", log]);
        assert_eq!(o.status.code(), Some(0), "{policy}: {}", stderr(&o));
    }
}

#[test]
fn bad_requests_are_refused_with_the_reason() {
    let out = scratch("exp_bad");
    let out = out.to_str().expect("path");
    let o = seqasub(&[
        "experiment",
        "hierarchies/peg_in_hole.hier",
        "--policies",
        "hierarchical,pomdp-qmdp",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("policy `pomdp-qmdp` cannot run on this file: task `Detect_E`"),
        "{}",
        stderr(&o)
    );
    let o = seqasub(&[
        "experiment",
        "hierarchies/hand_table.hier",
        "--policies",
        "hierarchial",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("did you mean `hierarchical`?"), "{}", stderr(&o));
    for shard in ["0/2", "3/2", "1", "a/b"] {
        let o = seqasub(&[
            "experiment",
            "hierarchies/hand_table.hier",
            "--shard",
            shard,
            "--out",
            out,
        ]);
        assert_eq!(o.status.code(), Some(2), "{shard}");
        assert!(stderr(&o).contains("`--shard"), "{}", stderr(&o));
    }
    let o = seqasub(&["experiment", "merge", "/nonexistent/dir", "--out", out]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("/nonexistent/dir"), "{}", stderr(&o));
    let o = seqasub(&["run", "hierarchies/peg_in_hole.hier", "--policy", "pomdp-qmdp"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cannot run on this file"), "{}", stderr(&o));
}

/// The paper's Fig. 4 on a small scale: with the hierarchy, the uncertainty is gone within eight
/// primitive actions; without it (`flat`), far from it. (The full comparison is the 20-run command
/// in README.)
#[test]
fn the_hierarchy_localises_faster_than_the_flat_baseline_on_peg_in_hole() {
    let dir = scratch("exp_peg");
    let o = seqasub(&[
        "experiment",
        "hierarchies/peg_in_hole.hier",
        "--policies",
        "hierarchical,flat",
        "--runs",
        "8",
        "--no-timing",
        "--out",
        dir.to_str().expect("path"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let (_, steps) = csv(&read(&dir, "steps.csv"));
    let at = |policy: &str, k: usize| -> f64 {
        let mut total = 0.0;
        for run in 1..=8 {
            let last = steps
                .iter()
                .filter(|s| s[0] == policy && s[1] == run.to_string())
                .rfind(|s| s[3].parse::<usize>().expect("step") <= k)
                .expect("rows");
            total += last[7].parse::<f64>().expect("reduction");
        }
        total / 8.0
    };
    let (hierarchical, flat) = (at("hierarchical", 8), at("flat", 8));
    assert!(
        hierarchical >= 0.9,
        "hierarchical reaches {hierarchical} after 8 actions"
    );
    assert!(
        flat < hierarchical - 0.1,
        "flat reaches {flat}, hierarchical {hierarchical}"
    );
}

/// Several files: each file's directory is the experiment of that file alone, byte for byte, and
/// the summary's rows are what each directory's runs.csv says (counted here from the CSV).
#[test]
fn several_files_give_a_directory_each_and_one_summary_across_them() {
    let dir = scratch("exp_several");
    let out = dir.join("all");
    let common = [
        "--policies",
        "hierarchical",
        "--runs",
        "3",
        "--seed",
        "4",
        "--particles",
        "300",
        "--no-timing",
    ];
    let mut args = vec![
        "experiment",
        "hierarchies/hand_table.hier",
        "hierarchies/yawed_box.hier",
        "--out",
        out.to_str().expect("utf-8"),
    ];
    args.extend_from_slice(&common);
    let o = seqasub(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let alone = dir.join("alone");
    let mut args = vec![
        "experiment",
        "hierarchies/yawed_box.hier",
        "--out",
        alone.to_str().expect("utf-8"),
    ];
    args.extend_from_slice(&common);
    let o = seqasub(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_same_files(&out.join("yawed_box"), &alone);
    for f in FILES {
        assert!(out.join("hand_table").join(f).exists(), "hand_table/{f}");
    }
    let summary = read(&out, "summary.md");
    assert!(summary.starts_with("# Experiments over 2 files"), "{summary}");
    assert!(
        read(&out, "index.html").contains("<svg"),
        "the figure on the index page"
    );
    assert!(read(&out, "error_against_touches.svg").contains("hand_table/"));
    let (header, rows) = csv(&read(&out, "files.csv"));
    assert!(
        header.starts_with("file,policy,runs,failed,successes,confidently_wrong,"),
        "{header}"
    );
    assert_eq!(rows.len(), 2, "a row per file (one policy)");
    for (row, name) in rows.iter().zip(["hand_table", "yawed_box"]) {
        assert_eq!(row[0], format!("{name}/"));
        let (_, runs) = csv(&read(&out.join(name), "runs.csv"));
        let successes = runs.iter().filter(|r| r[6] == "true").count();
        let wrong = runs.iter().filter(|r| r[8] == "true" && r[6] == "false").count();
        let mut touches: Vec<f64> = runs.iter().map(|r| r[3].parse().expect("touches")).collect();
        touches.sort_by(f64::total_cmp);
        assert_eq!(row[2], "3");
        assert_eq!(row[4], successes.to_string(), "{name}: successes");
        assert_eq!(row[5], wrong.to_string(), "{name}: confident wrong answers");
        assert_eq!(row[9].parse::<f64>().expect("median touches"), touches[1], "{name}");
        assert!(
            summary.contains(&format!("| `{name}/` | hierarchical | 3 | {successes}/3 | {wrong} |")),
            "{summary}"
        );
    }
    // An angle error for the yawed box's theta, none for the table's height.
    assert_eq!(rows[0][8], "", "hand_table has no angle");
    assert!(
        rows[1][8].parse::<f64>().is_ok(),
        "yawed_box's angle error: {:?}",
        rows[1]
    );
}

#[test]
fn several_files_of_one_name_are_numbered_and_shards_take_one_file() {
    let dir = scratch("exp_same_name");
    let out = dir.join("all");
    let o = seqasub(&[
        "experiment",
        "hierarchies/hand_table.hier",
        "hierarchies/hand_table.hier",
        "--runs",
        "2",
        "--policies",
        "hierarchical",
        "--particles",
        "200",
        "--no-timing",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        read(&out.join("hand_table"), "runs.csv"),
        read(&out.join("hand_table-2"), "runs.csv")
    );
    let o = seqasub(&[
        "experiment",
        "hierarchies/hand_table.hier",
        "hierarchies/yawed_box.hier",
        "--shard",
        "1/2",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("`--shard` splits one file's runs, and 2 files are given"),
        "{}",
        stderr(&o)
    );
}
