//! Protocol version 2 against the reference bridge as a child process, one test per message: the
//! handshake (versions, capabilities, the probe, `at`), `infeasible` (on the first candidate, on
//! every candidate, on the goal), the observation's new fields (each fault is an error naming the
//! step), ids that continue across `--resume`, and the goal's error. A version 1 bridge still runs
//! and replays.

mod common;

use common::{events, seqasub, stderr, stdout};

const BRIDGE: &str = env!("CARGO_BIN_EXE_seqasub-table-bridge");
const FILE: &str = "hierarchies/peg_in_hole.hier";

fn bridge(extra: &str) -> String {
    format!("{BRIDGE} --table 0.01,-0.02,0.72,0.85,1.15 --seed 3 {extra}")
}

fn temp(name: &str) -> String {
    std::env::temp_dir()
        .join(format!("seqasub-protocol-{}-{name}", std::process::id()))
        .to_string_lossy()
        .into_owned()
}

/// `seqasub run FILE` against the bridge with `extra` flags, a log at `log`, JSON out.
fn run(extra: &str, log: &str, more: &[&str]) -> std::process::Output {
    let cmd = bridge(extra);
    let mut args = vec![
        "run",
        FILE,
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--seed",
        "3",
        "--timeout",
        "5",
        "--log",
        log,
        "--format",
        "json",
    ];
    args.extend_from_slice(more);
    seqasub(&args)
}

fn of_kind<'a>(events: &'a [serde_json::Value], kind: &str) -> Vec<&'a serde_json::Value> {
    events.iter().filter(|e| e["event"] == kind).collect()
}

fn report(o: &std::process::Output) -> serde_json::Value {
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("{e}\n{}", stderr(o)))
}

#[test]
fn a_version_1_bridge_and_a_version_2_bridge_localise_the_same_table() {
    let (log1, log2) = (temp("v1.jsonl"), temp("v2.jsonl"));
    let v1 = run("--protocol 1", &log1, &[]);
    let v2 = run("", &log2, &[]);
    assert_eq!(v1.status.code(), Some(0), "{}", stderr(&v1));
    assert_eq!(v2.status.code(), Some(0), "{}", stderr(&v2));
    // The same observations: the same posterior.
    assert_eq!(report(&v1)["posterior"], report(&v2)["posterior"]);
    // Version 2's observations carry their outcome, logged; version 1's do not.
    let outcomes = |log: &str| -> Vec<serde_json::Value> {
        of_kind(&events(log), "action")
            .iter()
            .map(|a| a["observation"]["outcome"].clone())
            .collect()
    };
    assert!(outcomes(&log1).iter().all(serde_json::Value::is_null));
    let v2_outcomes = outcomes(&log2);
    assert_eq!(v2_outcomes.first().and_then(|o| o.as_str()), Some("contact"));
    assert!(v2_outcomes[1..].iter().all(|o| o == "released"), "{v2_outcomes:?}");
    for log in [&log1, &log2] {
        let replay = seqasub(&["replay", log]);
        assert_eq!(replay.status.code(), Some(0), "{}", stderr(&replay));
        let _ = std::fs::remove_file(log);
    }
}

#[test]
fn the_handshake_refuses_a_missing_guard_and_another_probe_before_any_motion() {
    for (flags, words) in [
        ("--capabilities contact", "does not announce the `release` capability"),
        (
            "--announce-radius 0.0106",
            "the bridge's probe has a radius of 10.60 mm, the hierarchy's 10.00 mm",
        ),
        ("--protocol 3", "speaks protocol version 3"),
        // peg_in_hole.hier's ball does not press, and adds no offset to a release.
        (
            "--announce-press 0.002",
            "the bridge's probe has a press of 2.00 mm, the hierarchy's 0.00 mm: more than 0.1 mm apart",
        ),
        (
            "--announce-release-offset 0.003",
            "the bridge's probe has a release offset of 3.00 mm, the hierarchy's 0.00 mm",
        ),
    ] {
        let log = temp("handshake.jsonl");
        let o = run(flags, &log, &[]);
        assert_eq!(o.status.code(), Some(1), "{flags}: {}", stderr(&o));
        assert!(stderr(&o).contains("the handshake failed"), "{flags}: {}", stderr(&o));
        assert!(stderr(&o).contains(words), "{flags}: {}", stderr(&o));
        // The header was written before the handshake, and nothing moved.
        let logged = events(&log);
        assert_eq!(
            logged.first().map(|e| e["event"].clone()),
            Some("header".into()),
            "{flags}"
        );
        assert!(of_kind(&logged, "action").is_empty(), "{flags}");
        // The log resumes with a bridge that fits, to the uninterrupted run's result.
        let cmd = bridge("");
        let resumed = seqasub(&[
            "run",
            FILE,
            "--backend",
            "process",
            "--cmd",
            &cmd,
            "--resume",
            &log,
            "--format",
            "json",
        ]);
        assert_eq!(resumed.status.code(), Some(0), "{flags}: {}", stderr(&resumed));
        let fresh = run("", &temp("fresh.jsonl"), &[]);
        assert_eq!(report(&resumed)["posterior"], report(&fresh)["posterior"], "{flags}");
        let _ = std::fs::remove_file(&log);
        let _ = std::fs::remove_file(temp("fresh.jsonl"));
    }
    // Within half a millimetre is the same ball.
    let log = temp("near.jsonl");
    let o = run("--announce-radius 0.0104", &log, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let _ = std::fs::remove_file(&log);
}

/// `--allow-probe-mismatch` runs against a bridge whose probe differs, and says so: on stderr at
/// the handshake, and in the report's warnings, every mismatch.
#[test]
fn an_allowed_probe_mismatch_runs_with_a_warning() {
    let log = temp("allowed.jsonl");
    let o = run(
        "--announce-press 0.002 --announce-contact-offset -0.001",
        &log,
        &["--allow-probe-mismatch"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning: the bridge's probe has a press of 2.00 mm"),
        "{}",
        stderr(&o)
    );
    let warnings = report(&o)["warnings"].clone();
    let warnings: Vec<&str> = warnings
        .as_array()
        .expect("warnings")
        .iter()
        .filter_map(|w| w.as_str())
        .collect();
    for words in [
        "the bridge's probe has a press of 2.00 mm, the hierarchy's 0.00 mm: more than 0.1 mm apart, let pass by --allow-probe-mismatch",
        "the bridge's probe has a contact offset of -1.00 mm, the hierarchy's 0.00 mm",
    ] {
        assert!(warnings.iter().any(|w| w.contains(words)), "{words}: {warnings:?}");
    }
    // A bridge whose probe matches (it states the press, 0, and no offsets): no warning.
    let o = run("", &log, &["--allow-probe-mismatch"]);
    assert!(
        report(&o)["warnings"].as_array().is_some_and(Vec::is_empty),
        "{}",
        stdout(&o)
    );
    let _ = std::fs::remove_file(&log);
}

#[test]
fn an_infeasible_first_candidate_is_logged_dropped_and_replayed() {
    let log = temp("first.jsonl");
    let o = run("--infeasible 1", &log, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r = report(&o);
    assert_eq!(r["succeeded"], true, "{r}");
    let logged = events(&log);
    let refused = of_kind(&logged, "infeasible");
    assert_eq!(refused.len(), 1);
    assert_eq!(refused[0]["step"], 1);
    assert!(
        refused[0]["reason"]
            .as_str()
            .is_some_and(|r| r.contains("outside this robot's reach"))
    );
    // Step 1 is the next best candidate, not the refused one.
    let actions = of_kind(&logged, "action");
    assert_eq!(actions[0]["step"], 1);
    assert_ne!(actions[0]["index"], refused[0]["index"]);
    // Replay reproduces the refusal: identical.
    let replay = seqasub(&["replay", &log]);
    assert_eq!(replay.status.code(), Some(0), "{}", stderr(&replay));
    let again = seqasub(&["run", FILE, "--backend", "replay", "--replay", &log, "--format", "json"]);
    assert_eq!(stdout(&again), stdout(&o), "{}", stderr(&again));
    let _ = std::fs::remove_file(&log);
}

/// An `infeasible` reply that says where the robot is (it moved before it refused): the next
/// transfer starts there, the log says so (`relocated`), and replay reproduces the run.
#[test]
fn an_infeasible_reply_with_at_moves_the_next_transfer() {
    let log = temp("moved.jsonl");
    let o = run("--infeasible 1 --infeasible-at 0.3,0,1.1", &log, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let logged = events(&log);
    assert_eq!(of_kind(&logged, "infeasible").len(), 1);
    let relocated = of_kind(&logged, "relocated");
    assert_eq!(relocated.len(), 1, "{relocated:?}");
    assert_eq!(relocated[0]["step"], 1);
    assert_eq!(relocated[0]["at"], serde_json::json!([0.3, 0.0, 1.1]));
    let actions = of_kind(&logged, "action");
    assert_eq!(actions[0]["trajectory"]["from"], serde_json::json!([0.3, 0.0, 1.1]));
    let again = seqasub(&["run", FILE, "--backend", "replay", "--replay", &log, "--format", "json"]);
    assert_eq!(stdout(&again), stdout(&o), "{}", stderr(&again));
    // A position outside the workspace is a protocol error naming the step.
    let o = run("--infeasible 1 --infeasible-at 0,0,1e9", &log, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("step 1"), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("not a position within the workspace"),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_file(&log);
}

/// A bridge's `force_limit`: an observation above it ends the run as a fault at its step (a
/// protective stop), the log keeping every step before; below it, the run goes on and the
/// narration shows the force.
#[test]
fn a_force_above_the_bridges_limit_is_a_protective_stop() {
    let log = temp("force.jsonl");
    let o = run("--force 80 --force-limit 50", &log, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o)
            .contains("the contact force was 80.0 N, above the bridge's force limit of 50.0 N: a protective stop"),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("step 1"), "{}", stderr(&o));
    assert_eq!(of_kind(&events(&log), "action").len(), 0);
    let o = run("--force 20 --force-limit 50", &log, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let cmd = bridge("--force 20 --force-limit 50");
    let text = seqasub(&["run", FILE, "--backend", "process", "--cmd", &cmd, "--seed", "3"]);
    assert!(stdout(&text).contains(", force 20.0 N, ESS"), "{}", stdout(&text));
    // A limit that is not a positive number is refused at the handshake.
    let o = run("--force-limit -1", &log, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("a force limit of -1 N"), "{}", stderr(&o));
    let _ = std::fs::remove_file(&log);
}

#[test]
fn a_task_whose_every_candidate_is_infeasible_fails_and_an_infeasible_goal_fails_the_run() {
    let log = temp("all.jsonl");
    let o = run("--infeasible all", &log, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r = report(&o);
    assert_eq!(r["succeeded"], false);
    assert_eq!(r["primitive_actions"], 0);
    let detect_z = r["tasks"]
        .as_array()
        .and_then(|t| t.iter().find(|t| t["task"] == "Detect_Z"))
        .expect("Detect_Z");
    assert_eq!(detect_z["succeeded"], false);
    assert_eq!(
        detect_z["reason"],
        "every candidate action was infeasible for the robot, 10 refused"
    );
    assert_eq!(of_kind(&events(&log), "infeasible").len(), 10);

    let o = run("--infeasible-goal", &log, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let text = stderr(&o);
    assert!(text.contains("the goal motion is infeasible for the robot"), "{text}");
    assert!(
        !text.contains("step"),
        "a goal error names the goal motion, not a step: {text}"
    );
    // Every action before the goal is logged.
    assert_eq!(of_kind(&events(&log), "action").len(), 5);
    let _ = std::fs::remove_file(&log);
}

#[test]
fn each_bad_observation_field_is_an_error_naming_the_step() {
    let cases = [
        (
            "--bad-normal-after 1",
            "the normal [0.0, 0.0, 2.0] is not a unit vector",
        ),
        (
            "--negative-force-after 1",
            "contact force -1 N is not a finite, non-negative number",
        ),
        (
            "--unfired-distance-after 1",
            "a distance was given, but the guard did not fire",
        ),
        (
            "--wrong-outcome-after 1",
            "the outcome `none` contradicts the rest of the observation",
        ),
        (
            "--far-contact-after 1",
            "the contact point [0.0, 0.0, 1000000000.0] is not within",
        ),
    ];
    for (flags, words) in cases {
        let log = temp("bad.jsonl");
        let o = run(flags, &log, &[]);
        assert_eq!(o.status.code(), Some(1), "{flags}: {}", stderr(&o));
        let text = stderr(&o);
        assert!(
            text.contains("backend failed at step 2: impossible observation"),
            "{flags}: {text}"
        );
        assert!(text.contains(words), "{flags}: {text}");
        assert_eq!(
            of_kind(&events(&log), "action").len(),
            1,
            "{flags}: the step before is logged"
        );
        let _ = std::fs::remove_file(&log);
    }
}

#[test]
fn ids_continue_across_a_resume_and_the_transfer_starts_where_the_bridge_says() {
    let log = temp("resume.jsonl");
    let o = run("--die-after 3", &log, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(of_kind(&events(&log), "action").len(), 3);
    // The resumed bridge refuses request id 4 and says the probe is at [0.1, 0.2, 1.0]: ids
    // continue (the first new request is 4, at step 4), and step 4's transfer starts there.
    let cmd = bridge("--infeasible 4 --at 0.1,0.2,1.0");
    let resumed = seqasub(&[
        "run",
        FILE,
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--resume",
        &log,
        "--format",
        "json",
    ]);
    assert_eq!(resumed.status.code(), Some(0), "{}", stderr(&resumed));
    let logged = events(&log);
    let refused = of_kind(&logged, "infeasible");
    assert_eq!(refused.len(), 1, "the first new request was id 4");
    assert_eq!(refused[0]["step"], 4);
    let relocated = of_kind(&logged, "relocated");
    assert_eq!(relocated.len(), 1);
    assert_eq!(relocated[0]["at"], serde_json::json!([0.1, 0.2, 1.0]));
    assert_eq!(refused[0]["trajectory"]["from"], serde_json::json!([0.1, 0.2, 1.0]));
    let replay = seqasub(&["replay", &log]);
    assert_eq!(replay.status.code(), Some(0), "{}", stderr(&replay));
    let _ = std::fs::remove_file(&log);
}

#[test]
fn the_goal_error_is_the_estimates_and_reached_is_reported_beside_it() {
    let log = temp("goal.jsonl");
    // A ball that comes to rest 1 cm above the goal point.
    let o = run(
        "--reached-offset 0.01",
        &log,
        &["--truth", "x=0.01,y=-0.02,z=0.72,w=0.85,l=1.15"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r = report(&o);
    let error = r["goal_error_m"].as_f64().expect("a goal error");
    assert!(error < 0.005, "the estimate's goal error {error}");
    let goal = r["goal"].as_array().expect("goal");
    let reached = r["reached"].as_array().expect("reached");
    let dz = reached[2].as_f64().expect("z") - goal[2].as_f64().expect("z");
    assert!((dz - 0.01).abs() < 1e-9, "reached is the bridge's: {dz}");
    let _ = std::fs::remove_file(&log);
}
