//! Integration tests that drive the `seqasub` binary.

mod common;

use common::{seqasub, stderr, stdout};
use std::process::{Command, Output};

#[test]
fn check_accepts_every_shipped_hierarchy() {
    let o = seqasub(&[
        "check",
        "hierarchies/hand_table.hier",
        "hierarchies/peg_in_hole.hier",
        "hierarchies/peg_in_hole_pomdp.hier",
        "hierarchies/box_on_table.hier",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().filter(|l| l.starts_with("ok: ")).count(), 4);
}

#[test]
fn check_reports_all_diagnostics_and_exits_1() {
    let o = seqasub(&[
        "check",
        "hierarchies/hand_table.hier",
        "tests/data/err/many_errors.hier",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    for code in [
        "seqasub::not_positive",
        "seqasub::dimension_mismatch",
        "seqasub::unknown_field",
        "seqasub::unknown_task",
        "seqasub::unknown_unit",
    ] {
        assert!(err.contains(code), "missing {code} in {err}");
    }
    assert!(err.contains("tests/data/err/many_errors.hier:3:25"), "{err}");
    assert!(stdout(&o).contains("ok: hierarchies/hand_table.hier"));
}

#[test]
fn check_json_gives_machine_readable_diagnostics() {
    let o = seqasub(&["check", "--format", "json", "tests/data/err/unknown_task_child.hier"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let d = &v[0]["diagnostics"][0];
    assert_eq!(d["code"], "seqasub::unknown_task");
    assert_eq!(d["file"], "tests/data/err/unknown_task_child.hier");
    assert_eq!(d["line"], 7);
    assert!(d["column"].as_u64().is_some() && d["span"]["start"].as_u64().is_some());
    assert_eq!(d["help"], "did you mean `Detect_Z`?");
}

#[test]
fn io_errors_exit_2_with_a_clear_message() {
    let dir = std::env::temp_dir().join(format!("seqasub-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let binary = dir.join("binary.hier");
    std::fs::write(&binary, [0x77, 0x6f, 0xff, 0xfe]).expect("write");
    let cases = [
        ("no/such/file.hier".to_string(), "no such file"),
        (dir.display().to_string(), "is a directory"),
        (binary.display().to_string(), "not UTF-8"),
    ];
    for (path, message) in cases {
        let o = seqasub(&["check", &path]);
        assert_eq!(o.status.code(), Some(2), "{path}");
        assert!(stderr(&o).contains(message), "{path}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
    let o = seqasub(&["check"]);
    assert_eq!(o.status.code(), Some(2), "usage error");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn parse_emits_ron_and_json() {
    let ron = seqasub(&["parse", "hierarchies/peg_in_hole.hier"]);
    assert_eq!(ron.status.code(), Some(0));
    let tree = seqasub::TaskTree::from_ron(&stdout(&ron)).expect("valid RON");
    assert_eq!(tree.params.len(), 5);
    let json = seqasub(&["parse", "hierarchies/peg_in_hole.hier", "--emit", "json"]);
    let back: seqasub::TaskTree = serde_json::from_str(&stdout(&json)).expect("valid JSON tree");
    assert_eq!(back, tree);
    let bad = seqasub(&["parse", "tests/data/err/no_root.hier"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(stderr(&bad).contains("seqasub::no_root"));
}

#[test]
fn every_command_has_help_with_an_example() {
    for command in ["check", "fmt", "parse", "run", "replay"] {
        let o = seqasub(&[command, "--help"]);
        assert_eq!(o.status.code(), Some(0));
        assert!(stdout(&o).contains("Examples:"), "{command}");
    }
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("not JSON ({e}): {}\n{}", stdout(o), stderr(o)))
}

#[test]
fn run_json_has_the_documented_fields() {
    let o = seqasub(&["run", "hierarchies/peg_in_hole.hier", "--seed", "3", "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert!(v["goal_error_m"].as_f64().is_some_and(|e| (0.0..0.05).contains(&e)));
    assert!(v["primitive_actions"].as_u64().is_some_and(|n| n >= 2));
    assert!(v["total_cost"].as_f64().is_some());
    assert_eq!(v["task_order"], serde_json::json!(["Root", "Detect_Z", "Detect_E"]));
    assert!(v["succeeded"].is_boolean());
    assert_eq!(v["seed"], 3);
    for name in ["w", "l", "x", "y", "z"] {
        assert!(v["truth"][name].as_f64().is_some(), "truth {name}");
        assert!(v["posterior"][name]["mean"].as_f64().is_some() && v["posterior"][name]["std"].as_f64().is_some());
    }
    // The missing truth was drawn and said so.
    assert!(stderr(&o).contains("drawn from the prior"));
}

#[test]
fn run_is_deterministic_and_the_log_is_json_lines() {
    let dir = std::env::temp_dir().join(format!("seqasub-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let (a, b) = (dir.join("a.jsonl"), dir.join("b.jsonl"));
    let mut outputs = Vec::new();
    for log in [&a, &b] {
        let o = seqasub(&[
            "run",
            "hierarchies/hand_table.hier",
            "--truth",
            "z=72cm",
            "--seed",
            "9",
            "--format",
            "json",
            "--log",
            &log.display().to_string(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        outputs.push(stdout(&o));
    }
    assert_eq!(outputs[0], outputs[1]);
    let (la, lb) = (std::fs::read(&a).expect("log a"), std::fs::read(&b).expect("log b"));
    assert_eq!(la, lb, "byte-identical logs");
    let text = String::from_utf8(la).expect("utf8");
    let events = common::json_lines(&text);
    assert_eq!(events[0]["event"], "header");
    assert_eq!(events[0]["truth"]["z"], 0.72);
    assert!(
        events
            .iter()
            .any(|e| e["event"] == "action" && e["trajectory"]["max_length"].is_number())
    );
    assert_eq!(events.last().expect("events")["event"], "goal");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn run_rejects_bad_truth_and_bad_files_clearly() {
    let o = seqasub(&["run", "hierarchies/peg_in_hole.hier", "--truth", "ww=0.8"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("`ww`") && stderr(&o).contains("did you mean `w`?") && stderr(&o).contains("w, l, x, y, z"),
        "{}",
        stderr(&o)
    );
    let o = seqasub(&["run", "hierarchies/peg_in_hole.hier", "--truth", "w=wide"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not a number"));
    // A truth the world's constraints rule out (`where l > w + 1 cm`).
    let o = seqasub(&["run", "tests/data/ok/where.hier", "--truth", "w=7cm,l=7.5cm,x=0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("violates the world's constraint `where l > w + 1 cm`") && stderr(&o).contains("l=0.075"),
        "{}",
        stderr(&o)
    );
    // A discrete parameter's value is one of its names.
    let o = seqasub(&["run", "hierarchies/which_object.hier", "--truth", "kind=cup"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("value `cup` for `kind` is not one of its values (`mug`, `can`, `bracket`)"),
        "{}",
        stderr(&o)
    );
    let o = seqasub(&[
        "run",
        "hierarchies/which_object.hier",
        "--truth",
        "kind=can,x=1cm",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("a JSON report");
    assert_eq!(report["truth"]["kind"], "can");
    assert_eq!(report["posterior"]["kind"]["mode"], "can");
    assert!(
        report["posterior"]["kind"]["probabilities"]["can"]
            .as_f64()
            .is_some_and(|p| p > 0.99)
    );
    assert!(stderr(&o).contains("drawn from the prior: y="), "{}", stderr(&o));
    let o = seqasub(&["run", "tests/data/err/where_rarely_holds.hier"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("seqasub::constraint_rarely_holds"),
        "{}",
        stderr(&o)
    );
    let o = seqasub(&["run", "tests/data/err/many_errors.hier"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("seqasub::unknown_unit"));
    let o = seqasub(&["run", "missing.hier"]);
    assert_eq!(o.status.code(), Some(2));
    let o = seqasub(&["run", "hierarchies/hand_table.hier", "--particles", "0"]);
    assert_eq!(o.status.code(), Some(2));
    let o = seqasub(&["run", "hierarchies/hand_table.hier", "--log", "/no/such/dir/log.jsonl"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cannot create the log `/no/such/dir/log.jsonl`"));
}

#[test]
fn run_text_narrates_the_hierarchy() {
    let o = seqasub(&["run", "hierarchies/peg_in_hole.hier", "--seed", "1"]);
    assert_eq!(o.status.code(), Some(0));
    let out = stdout(&o);
    for needle in ["> Detect_Z", "> Detect_E", "< Detect_E", "goal", "std:"] {
        assert!(out.contains(needle), "missing {needle:?} in\n{out}");
    }
    let quiet = seqasub(&["run", "hierarchies/peg_in_hole.hier", "--seed", "1", "--quiet"]);
    assert!(stdout(&quiet).lines().count() < 10);
    // Without `--quiet` every value drawn from the prior is noted; with it, none is.
    assert!(stderr(&o).contains("not given in --truth; drawn from the prior"));
    assert!(!stderr(&quiet).contains("drawn from the prior"), "{}", stderr(&quiet));
}

#[test]
fn quiet_keeps_the_warning_of_a_truth_outside_the_bounds() {
    let o = seqasub(&["run", "hierarchies/hand_table.hier", "--truth", "z=1.5m", "--quiet"]);
    assert!(stderr(&o).contains("lies outside the prior's bounds"), "{}", stderr(&o));
}

#[test]
fn a_logged_run_replays_to_the_same_output_and_divergence_is_named() {
    let dir = std::env::temp_dir().join(format!("seqasub-replay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let log = dir.join("a.jsonl");
    let log_arg = log.display().to_string();
    let recorded = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--seed",
        "4",
        "--format",
        "json",
        "--log",
        &log_arg,
    ]);
    assert_eq!(recorded.status.code(), Some(0), "{}", stderr(&recorded));
    let replayed = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "replay",
        "--replay",
        &log_arg,
        "--format",
        "json",
    ]);
    assert_eq!(replayed.status.code(), Some(0), "{}", stderr(&replayed));
    assert_eq!(stdout(&recorded), stdout(&replayed), "replay gives the same JSON");
    let check = seqasub(&["replay", &log_arg]);
    assert_eq!(check.status.code(), Some(0), "{}", stderr(&check));
    assert!(stdout(&check).starts_with("identical:"));
    let with_file = seqasub(&["replay", &log_arg, "--file", "hierarchies/peg_in_hole.hier"]);
    assert_eq!(with_file.status.code(), Some(0), "{}", stderr(&with_file));

    // A log that ends early: the step and what the interpreter asked for are named.
    let text = std::fs::read_to_string(&log).expect("log");
    let short = dir.join("short.jsonl");
    std::fs::write(&short, text.lines().take(6).collect::<Vec<_>>().join("\n")).expect("write");
    let o = seqasub(&["replay", &short.display().to_string()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("diverged at step 2") && stderr(&o).contains("the log ends after step 1"),
        "{}",
        stderr(&o)
    );
    // Another seed chooses other trajectories.
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "replay",
        "--replay",
        &log_arg,
        "--seed",
        "5",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("replay diverged at step 1: the log holds"),
        "{}",
        stderr(&o)
    );
    // Another file.
    let o = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--backend",
        "replay",
        "--replay",
        &log_arg,
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("hash"));
    let o = seqasub(&["replay", &log_arg, "--file", "hierarchies/hand_table.hier"]);
    assert_eq!(o.status.code(), Some(1));
    // Not a log.
    let o = seqasub(&["replay", "hierarchies/hand_table.hier"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("line 1 of the log is not a run event"),
        "{}",
        stderr(&o)
    );
    let o = seqasub(&["run", "hierarchies/peg_in_hole.hier", "--backend", "replay"]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

const BRIDGE: &str = env!("CARGO_BIN_EXE_seqasub-table-bridge");

fn bridge(extra: &str) -> String {
    format!("{BRIDGE} --table 0.01,-0.02,0.72,0.85,1.15 --seed 3 {extra}")
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("seqasub-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    dir
}

#[test]
fn a_run_through_the_reference_bridge_replays_cleanly() {
    let dir = temp_dir("bridge");
    let log = dir.join("p.jsonl").display().to_string();
    let cmd = bridge("");
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--log",
        &log,
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    // The bridge's table is [x, y, z] = [0.01, -0.02, 0.72]: the goal is its centre.
    let goal: Vec<f64> = v["goal"]
        .as_array()
        .expect("goal")
        .iter()
        .map(|g| g.as_f64().expect("number"))
        .collect();
    for (g, t) in goal.iter().zip([0.01, -0.02, 0.72]) {
        assert!((g - t).abs() < 0.01, "goal {goal:?}");
    }
    let check = seqasub(&["replay", &log]);
    assert_eq!(check.status.code(), Some(0), "{}", stderr(&check));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_bridge_fault_is_a_clear_error_with_the_log_intact() {
    let dir = temp_dir("faults");
    let cases = [
        ("--die-after 3", "the bridge exited (exit status 3) during step 4"),
        ("--hang-after 2", "did not reply within 1.0 s during step 3"),
        ("--garbage-after 1", "not JSON during step 2"),
        ("--off-protocol-after 1", "not a protocol message during step 2"),
        (
            "--wrong-id-after 2",
            "replied to request id 103 during step 3 (request id 3), but seqasub waits for id 3",
        ),
        ("--negative-after 2", "impossible observation: distance -0.1"),
        (
            "--protocol 99",
            "the handshake failed: the bridge speaks protocol version 99; this seqasub speaks versions 1 and 2",
        ),
    ];
    // Each fault from a bridge of protocol version 2 (the reference bridge's default) and of
    // version 1.
    let versions = cases
        .iter()
        .flat_map(|&(fault, message)| {
            let v1 = (!fault.starts_with("--protocol")).then(|| (format!("{fault} --protocol 1"), message));
            std::iter::once((fault.to_string(), message)).chain(v1)
        })
        .collect::<Vec<_>>();
    for (fault, message) in versions {
        let fault = fault.as_str();
        let log = dir.join("f.jsonl");
        let _ = std::fs::remove_file(&log);
        let cmd = bridge(fault);
        let log_arg = log.display().to_string();
        let o = seqasub(&[
            "run",
            "hierarchies/peg_in_hole.hier",
            "--backend",
            "process",
            "--cmd",
            &cmd,
            "--timeout",
            "1",
            "--log",
            &log_arg,
            "--quiet",
        ]);
        assert_eq!(o.status.code(), Some(1), "{fault}: {}", stderr(&o));
        assert!(stderr(&o).contains(message), "{fault}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        for line in text.lines() {
            let _: serde_json::Value = serde_json::from_str(line).expect("the log up to the fault is valid");
        }
        if fault != "--protocol 99" {
            let steps = text.lines().filter(|l| l.contains("\"event\":\"action\"")).count();
            let expected_steps = fault
                .trim_end_matches(" --protocol 1")
                .rsplit(' ')
                .next()
                .and_then(|k| k.parse::<usize>().ok())
                .expect("k");
            assert_eq!(
                steps, expected_steps,
                "{fault}: the actions before the fault are logged"
            );
        }
    }
    // The bridge's stderr is passed through, marked.
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        &bridge("--die-after 1"),
        "--quiet",
    ]);
    assert!(stderr(&o).contains("[bridge] dying as asked"), "{}", stderr(&o));
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        "no-such-bridge-command-here",
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("command not found"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_killed_run_resumes_to_the_uninterrupted_result() {
    let dir = temp_dir("resume");
    let cmd = bridge("--delay-ms 100");
    let full = dir.join("full.jsonl").display().to_string();
    let uninterrupted = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--log",
        &full,
        "--format",
        "json",
    ]);
    assert_eq!(uninterrupted.status.code(), Some(0), "{}", stderr(&uninterrupted));
    let total_steps = std::fs::read_to_string(&full)
        .expect("log")
        .lines()
        .filter(|l| l.contains("\"event\":\"action\""))
        .count();
    // Kill after a step chosen from the clock, somewhere inside the run.
    let kill_after = 1
        + (std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos() as usize)
            % (total_steps - 1));
    let partial = dir.join("partial.jsonl");
    let partial_arg = partial.display().to_string();
    let mut child = Command::new(env!("CARGO_BIN_EXE_seqasub"))
        .args([
            "run",
            "hierarchies/peg_in_hole.hier",
            "--backend",
            "process",
            "--cmd",
            &cmd,
            "--log",
            &partial_arg,
            "--quiet",
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    let start = std::time::Instant::now();
    loop {
        let steps = std::fs::read_to_string(&partial)
            .unwrap_or_default()
            .lines()
            .filter(|l| l.contains("\"event\":\"action\""))
            .count();
        if steps >= kill_after || start.elapsed().as_secs() > 60 {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().expect("SIGKILL");
    let _ = child.wait();
    let resumed = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--resume",
        &partial_arg,
        "--format",
        "json",
    ]);
    assert_eq!(
        resumed.status.code(),
        Some(0),
        "killed after step {kill_after}: {}",
        stderr(&resumed)
    );
    assert_eq!(
        stdout(&resumed),
        stdout(&uninterrupted),
        "killed after step {kill_after}"
    );
    assert_eq!(
        std::fs::read(&partial).expect("partial"),
        std::fs::read(&full).expect("full"),
        "the completed log equals the uninterrupted one"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_log_cut_mid_line_resumes_with_the_simulator() {
    let dir = temp_dir("cut");
    let full = dir.join("full.jsonl").display().to_string();
    let args = ["run", "hierarchies/peg_in_hole.hier", "--seed", "8", "--format", "json"];
    let uninterrupted = seqasub(&[&args[..], &["--log", &full]].concat());
    assert_eq!(uninterrupted.status.code(), Some(0));
    let bytes = std::fs::read(&full).expect("log");
    let cut = dir.join("cut.jsonl");
    std::fs::write(&cut, &bytes[..bytes.len() * 3 / 5]).expect("write");
    let cut_arg = cut.display().to_string();
    let resumed = seqasub(&[&args[..4], &["--format", "json", "--resume", &cut_arg]].concat());
    assert_eq!(resumed.status.code(), Some(0), "{}", stderr(&resumed));
    assert_eq!(stdout(&resumed), stdout(&uninterrupted));
    assert_eq!(std::fs::read(&cut).expect("cut"), bytes);
    // Resuming a complete log replays it to the same result and appends nothing.
    let again = seqasub(&[&args[..4], &["--format", "json", "--resume", &cut_arg]].concat());
    assert_eq!(stdout(&again), stdout(&uninterrupted));
    assert_eq!(std::fs::read(&cut).expect("cut"), bytes);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn replay_recompiles_the_source_recorded_in_the_log() {
    let dir = temp_dir("source");
    let log = dir.join("h.jsonl");
    let log_arg = log.display().to_string();
    let o = seqasub(&["run", "hierarchies/hand_table.hier", "--log", &log_arg, "--quiet"]);
    assert_eq!(o.status.code(), Some(0));
    let text = std::fs::read_to_string(&log).expect("log");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut header: serde_json::Value = serde_json::from_str(&lines[0]).expect("header");
    assert!(header["source"].as_str().is_some_and(|s| s.contains("task Detect_Z")));
    header["source"] = serde_json::Value::String(
        header["source"]
            .as_str()
            .expect("source")
            .replace("noise 2 mm", "noise 3 mm"),
    );
    // With the hash left as it was, the log is refused as altered before anything is compiled.
    lines[0] = header.to_string();
    let altered = dir.join("altered.jsonl");
    std::fs::write(&altered, lines.join("\n") + "\n").expect("write");
    let o = seqasub(&["replay", &altered.display().to_string()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("the log was altered"), "{}", stderr(&o));
    // With the hash of the edited source, the source is recompiled and its tree compared.
    let hash = seqasub::log::fingerprint(header["source"].as_str().expect("source"));
    header["file_hash"] = serde_json::Value::String(hash);
    lines[0] = header.to_string();
    let edited = dir.join("edited.jsonl");
    std::fs::write(&edited, lines.join("\n") + "\n").expect("write");
    let o = seqasub(&["replay", &edited.display().to_string()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("compiles to another tree"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bench_reports_every_timing_as_json() {
    let o = seqasub(&[
        "bench",
        "hierarchies/hand_table.hier",
        "--repeat",
        "1",
        "--particles",
        "200",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    for key in ["predict_s", "gain_s", "update_s", "run_s"] {
        assert!(v[key].as_f64().is_some_and(|t| t >= 0.0), "{key}");
    }
    assert_eq!(v["particles"], 200);
    assert_eq!(v["actions"], 10);
    assert!(v["jobs"].as_u64().is_some_and(|j| j >= 1));
    assert!(v.get("peak_rss_bytes").is_some());
    // The step's own peak, measured before the bench's N x M matrix exists, is below the whole's.
    if let (Some(step), Some(whole)) = (v["step_peak_rss_bytes"].as_u64(), v["peak_rss_bytes"].as_u64()) {
        assert!(step > 0 && step <= whole, "{step} {whole}");
    }
    let o = seqasub(&[
        "bench",
        "hierarchies/peg_in_hole.hier",
        "--repeat",
        "1",
        "--particles",
        "100",
        "--actions",
        "7",
        "--jobs",
        "1",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        json(&o)["actions"],
        7,
        "--actions overrides the largest lower-level task"
    );
    let o = seqasub(&["bench", "hierarchies/peg_in_hole.hier", "--actions", "0"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn results_are_identical_on_any_thread_count() {
    let dir = temp_dir("threads");
    let mut outputs = Vec::new();
    for threads in ["1", "2", "3"] {
        let log = dir.join(format!("t{threads}.jsonl"));
        let o = Command::new(env!("CARGO_BIN_EXE_seqasub"))
            .args([
                "run",
                "hierarchies/peg_in_hole.hier",
                "--seed",
                "11",
                "--format",
                "json",
                "--log",
                &log.display().to_string(),
            ])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .expect("run");
        assert_eq!(o.status.code(), Some(0));
        outputs.push((stdout(&o), std::fs::read(&log).expect("log")));
    }
    assert!(
        outputs.windows(2).all(|w| w[0] == w[1]),
        "JSON and logs differ between thread counts"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Regression: `--backend process` without `--cmd` exited 1 (a failed run) instead of 2 (usage).
#[test]
fn run_usage_errors_exit_2() {
    for (args, words) in [
        (
            vec!["run", "hierarchies/peg_in_hole.hier", "--backend", "process", "--quiet"],
            "needs `--cmd",
        ),
        (
            vec![
                "run",
                "hierarchies/peg_in_hole.hier",
                "--backend",
                "process",
                "--cmd",
                "true",
                "--timeout",
                "0",
                "--quiet",
            ],
            "must be a positive number of seconds",
        ),
        (
            vec!["run", "hierarchies/peg_in_hole.hier", "--backend", "replay", "--quiet"],
            "needs `--replay LOG`",
        ),
        (
            vec!["run", "hierarchies/peg_in_hole.hier", "--particles", "0", "--quiet"],
            "particles",
        ),
    ] {
        common::refused(&args, 2, words);
    }
}

/// `and` needs every part, `or` one, and parentheses group: one touch of hand_table's table makes
/// `std(z) < 3 mm` hold but not `p(z +- 1 mm) > 0.99` (a 2 mm sensor), so the `and` runs to its
/// budget while the `or` stops after one action; a group inside an `and` holds when one part does.
#[test]
fn compound_terminations_hold_as_written() {
    let shipped = std::fs::read_to_string("hierarchies/hand_table.hier").expect("the file");
    let dir = temp_dir("until");
    let actions = |until: &str| {
        let text = shipped.replace("until std(z) < 3 mm or budget 10", until);
        assert_ne!(text, shipped);
        let path = dir.join("until.hier");
        std::fs::write(&path, text).expect("write");
        let path = path.display().to_string();
        let o = seqasub(&["run", &path, "--truth", "z=0.7", "--format", "json"]);
        assert_eq!(o.status.code(), Some(0), "{until}: {}", stderr(&o));
        let v = json(&o);
        (
            v["primitive_actions"].as_u64().expect("a count"),
            v["tasks"][0]["reason"].clone(),
        )
    };
    let (n, reason) = actions("until (std(z) < 3 mm and p(z +- 1 mm) > 0.99) or budget 4");
    assert_eq!(n, 4, "the `and` waits for both: {reason}");
    let (n, reason) = actions("until std(z) < 3 mm or p(z +- 1 mm) > 0.99 or budget 4");
    assert_eq!(n, 1, "{reason}");
    assert_eq!(reason, "std(z) < 3 mm");
    let (n, reason) = actions("until std(z) < 3 mm and (p(z +- 1 mm) > 0.99 or entropy(z) < 0) or budget 4");
    assert_eq!(n, 1, "{reason}");
    assert_eq!(reason, "std(z) < 3 mm and entropy(z) < 0");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A task's samplers read what is known when it starts: `estimate(..)` is the posterior mean then
/// (the belief after the last action before the task), `T.contact` where `T` last touched. The
/// values and the candidates they give are logged as a `drawn` event, and the candidates are the
/// union of the samplers', in order.
#[test]
fn starts_read_the_estimate_and_the_contact_when_the_task_starts() {
    let dir = temp_dir("known");
    let log = dir.join("run.jsonl");
    let o = seqasub(&[
        "run",
        "tests/data/ok/known_at_start.hier",
        "--seed",
        "2",
        "--log",
        &log.display().to_string(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let events = common::events(&log);
    let drawn = events
        .iter()
        .position(|e| e["event"] == "drawn")
        .expect("a drawn event");
    assert_eq!(events[drawn]["task"], "Sides");
    assert_eq!(
        events.iter().filter(|e| e["event"] == "drawn").count(),
        1,
        "`Top` reads nothing at its start and is not logged"
    );
    // The last action before `Sides` started: its belief and its contact.
    let before = events[..drawn]
        .iter()
        .rev()
        .find(|e| e["event"] == "action")
        .expect("an action before");
    assert_eq!(before["task"], "Top");
    // `Top`'s second opinion, when it had one, is the belief `Sides` read.
    let second = events[..drawn].iter().rev().find(|e| e["event"] == "second_opinion");
    let mean: Vec<f64> = second
        .map_or(&before["belief"]["mean"], |e| &e["mean"])
        .as_array()
        .expect("mean")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    let end: Vec<f64> = before["observation"]["end"]
        .as_array()
        .expect("end")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    let (z, x, y) = (mean[0], mean[1], mean[2]);
    let known = &events[drawn]["known"];
    let values = |i: usize| -> Vec<f64> {
        known[i]
            .as_array()
            .expect("values")
            .iter()
            .map(|v| v.as_f64().expect("a number"))
            .collect()
    };
    let close = |a: &[f64], b: &[f64]| a.len() == b.len() && a.iter().zip(b).all(|(p, q)| (p - q).abs() < 1e-9);
    // estimate([x - 12 cm, y - 3 cm, 0]) and estimate([x - 12 cm, y + 3 cm, height]): the
    // constants are not read.
    assert!(close(&values(0), &[x - 0.12, y - 0.03, x - 0.12, y + 0.03]), "{known}");
    assert!(
        close(
            &values(1),
            &[
                x + 0.12,
                y - 0.03,
                z + 0.04,
                x + 0.12,
                y + 0.03,
                z + 0.06,
                x,
                y,
                z + 0.05
            ]
        ),
        "{known}"
    );
    assert!(close(&values(2), &end), "{known}");
    let starts = events[drawn]["starts"].as_array().expect("starts");
    let directions = events[drawn]["directions"].as_array().expect("directions");
    assert_eq!(starts.len(), 4 + 4 + 2, "the union of the samplers' candidates");
    let point = |v: &serde_json::Value| -> [f64; 3] { [0, 1, 2].map(|k| v[k].as_f64().expect("a number")) };
    // The linspace's first and last starts, at the table height of the `let`.
    assert!(close(&point(&starts[0]), &[x - 0.12, y - 0.03, 0.76]));
    assert!(close(&point(&starts[3]), &[x - 0.12, y + 0.03, 0.76]));
    // The uniform box's starts head toward the estimated centre.
    for i in 4..8 {
        let (s, d) = (point(&starts[i]), point(&directions[i]));
        assert!(s[0] >= x + 0.12 - 1e-12 && s[0] <= x + 0.12 + 1e-12 && s[2] >= z + 0.04 && s[2] <= z + 0.06);
        let to = [x - s[0], y - s[1], z + 0.05 - s[2]];
        let norm = (to[0] * to[0] + to[1] * to[1] + to[2] * to[2]).sqrt();
        assert!(close(&d, &[to[0] / norm, to[1] / norm, to[2] / norm]), "{d:?}");
    }
    // `Top.contact + [0, 0, 5 mm]`.
    for i in 8..10 {
        assert!(close(&point(&starts[i]), &[end[0], end[1], end[2] + 0.005]));
    }
    // The run replays: the candidates are drawn again from the same belief.
    let r = seqasub(&["replay", &log.display().to_string()]);
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The diagnostics of `seqasub check --format json` on a file.
fn diagnostics_of(path: &std::path::Path) -> Vec<serde_json::Value> {
    let o = seqasub(&["check", "--format", "json", &path.display().to_string()]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    let v = json(&o);
    v[0]["diagnostics"].as_array().expect("diagnostics").clone()
}

/// Every misspelling a new user made gets the right suggestion, the error names what was really
/// found, and a file with one syntax error in each of three tasks reports three.
#[test]
fn misspellings_get_the_right_suggestion() {
    let dir = temp_dir("misspelt");
    let cases: &[(&str, &str, &str, &str, &str)] = &[
        // file, text, misspelt, what the message names, the help
        (
            "hand_table",
            "  noise 2 mm ",
            "  nosie 2 mm ",
            "`nosie`",
            "did you mean `noise`?",
        ),
        (
            "hand_table",
            "or budget 10",
            "or budgt 10",
            "found `budgt`",
            "did you mean `budget`?",
        ),
        (
            "hand_table",
            "size [1.6 m",
            "size [1.6 m * cosine(0)",
            "`cosine`",
            "did you mean `cos`?",
        ),
        (
            "hand_table",
            "move down until",
            "move downward until",
            "found `downward`",
            "did you mean `down`?",
        ),
        (
            "hand_table",
            "goal reach",
            "goal press",
            "expected `reach`, found `press`",
            "",
        ),
        (
            "hand_table",
            "until contact within",
            "until contacts within",
            "found `contacts`",
            "did you mean `contact`?",
        ),
        (
            "hand_table",
            "select greedy",
            "select greedi",
            "found `greedi`",
            "did you mean `greedy`?",
        ),
        (
            "hand_table",
            "  children Detect_Z",
            "  chidren Detect_Z",
            "found `chidren`",
            "did you mean `children`?",
        ),
        (
            "hand_table",
            "box table",
            "bx table",
            "found `bx`",
            "did you mean `box`?",
        ),
        (
            "hand_table",
            "particles 1000",
            "particle 1000",
            "`particle`",
            "did you mean `particles`?",
        ),
        (
            "hand_table",
            "cost path_length",
            "cost path_lenght",
            "found `path_lenght`",
            "did you mean `path_length`?",
        ),
        (
            "peg_in_hole",
            "until release",
            "until relase",
            "found `relase`",
            "did you mean `release`?",
        ),
        (
            "peg_in_hole",
            "  localizes x, y, w, l\n",
            "",
            "has no `localizes`",
            "add `localizes x, y, w, l`",
        ),
        (
            "bracket_6dof",
            "until std(roll, pitch) < 0.8 deg",
            "until std(x, psi) < 3 mm",
            "over `x` (a length) and `psi` (an angle)",
            "`std(x) < 3 mm and std(psi) < 1 deg`",
        ),
    ];
    for (file, text, misspelt, message, help) in cases {
        let shipped = std::fs::read_to_string(format!("hierarchies/{file}.hier")).expect("the file");
        let bad = shipped.replacen(text, misspelt, 1);
        assert_ne!(bad, shipped, "{text}");
        let path = dir.join("bad.hier");
        std::fs::write(&path, bad).expect("write");
        let d = diagnostics_of(&path);
        assert_eq!(d.len(), 1, "{misspelt}: {d:#?}");
        let got = d[0]["message"].as_str().unwrap_or_default();
        assert!(got.contains(message), "{misspelt}: {got}");
        let got_help = d[0]["help"].as_str().unwrap_or_default();
        assert!(got_help.contains(help), "{misspelt}: {got_help}");
    }
    // British spelling is the same word.
    let shipped = std::fs::read_to_string("hierarchies/hand_table.hier").expect("the file");
    let path = dir.join("british.hier");
    std::fs::write(&path, shipped.replace("localizes z", "localises z")).expect("write");
    let o = seqasub(&["check", &path.display().to_string()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));

    let d = diagnostics_of(std::path::Path::new("tests/data/err/one_error_per_task.hier"));
    let lines: Vec<u64> = d.iter().map(|d| d["line"].as_u64().expect("a line")).collect();
    assert_eq!(lines, [16, 22, 26], "one error in each task: {d:#?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `heading` reads the estimate when the task starts: touches across a yawed box's face, square to
/// the yaw as believed then.
#[test]
fn a_heading_reads_the_estimate_when_the_task_starts() {
    let shipped = std::fs::read_to_string("hierarchies/yawed_box.hier").expect("the file");
    let text = shipped.replacen(
        "move [1, 0, 0] until contact within 16 cm",
        "move heading estimate(theta) until contact within 16 cm",
        1,
    );
    assert_ne!(text, shipped);
    let dir = temp_dir("heading");
    let (path, log) = (dir.join("heading.hier"), dir.join("run.jsonl"));
    std::fs::write(&path, text).expect("write");
    let o = seqasub(&[
        "run",
        &path.display().to_string(),
        "--seed",
        "4",
        "--log",
        &log.display().to_string(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let events = common::events(&log);
    let header = &events[0];
    let theta = header["param_names"]
        .as_array()
        .expect("names")
        .iter()
        .position(|n| n == "theta")
        .expect("theta");
    let mean = header["prior"]["mean"][theta].as_f64().expect("the prior mean");
    let drawn = events.iter().find(|e| e["event"] == "drawn").expect("drawn");
    // The first sampler's six candidates head along the estimated yaw; the others as written.
    let last = drawn["known"][0].as_array().expect("values").len() - 1;
    assert!((drawn["known"][0][last].as_f64().expect("a value") - mean).abs() < 1e-12);
    for i in 0..6 {
        let d = &drawn["directions"][i];
        let (x, y) = (d[0].as_f64().expect("x"), d[1].as_f64().expect("y"));
        assert!((x - mean.cos()).abs() < 1e-12 && (y - mean.sin()).abs() < 1e-12, "{d}");
    }
    assert_eq!(drawn["directions"][6], serde_json::json!([-1.0, 0.0, 0.0]));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A bridge that cannot start is reported at its handshake, before any task is planned or
/// narrated, not after the first selection.
#[test]
fn a_bridge_that_cannot_start_is_reported_before_the_run_begins() {
    let o = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--backend",
        "process",
        "--cmd",
        "/nonexistent/bridge",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("backend failed before the first motion") && stderr(&o).contains("during the handshake"),
        "{}",
        stderr(&o)
    );
    assert!(!stdout(&o).contains("> Root"), "no task was narrated: {}", stdout(&o));
}
