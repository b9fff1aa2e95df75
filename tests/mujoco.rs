//! The MuJoCo bridges as child processes: contact from a physics engine seqasub did not write,
//! on a floating ball (`examples/bridges/mujoco_table.py`) and on an arm driven through its
//! joints (`examples/bridges/mujoco_arm.py`). `.ci/run` installs `mujoco` into a virtual environment
//! and sets `SEQASUB_PYTHON` to its interpreter, then runs these tests. They are `#[ignore]`d, so
//! that where Python with `mujoco` may be missing cargo reports them as ignored, never as passed:
//! `SEQASUB_PYTHON=PY cargo test --release --test mujoco -- --ignored` runs them (with `python3`
//! when `SEQASUB_PYTHON` is unset), and a Python without `mujoco` then fails them.

mod common;

use common::{seqasub, stderr, stdout};

const BRIDGE: &str = "examples/bridges/mujoco_table.py";

/// The Python that runs the bridge: `SEQASUB_PYTHON`, else `python3`. These tests are ignored
/// unless asked for (`-- --ignored`), and asked for, a Python without `mujoco` fails them.
fn python() -> String {
    let python = std::env::var("SEQASUB_PYTHON")
        .ok()
        .filter(|p| !p.is_empty())
        .unwrap_or_else(|| "python3".to_string());
    let probe = std::process::Command::new(&python)
        .args(["-c", "import mujoco, numpy; print(mujoco.__version__)"])
        .output();
    match probe {
        Ok(o) if o.status.success() => python,
        Ok(o) => panic!(
            "{python} cannot import mujoco (pip install mujoco, then SEQASUB_PYTHON=that python): {}",
            String::from_utf8_lossy(&o.stderr)
        ),
        Err(e) => panic!("{python} does not run: {e}"),
    }
}

fn temp(name: &str) -> String {
    std::env::temp_dir()
        .join(format!("seqasub-mujoco-{}-{name}", std::process::id()))
        .to_string_lossy()
        .into_owned()
}

/// Issue 13's table on MuJoCo: without calibration the table comes out about 12 mm too large;
/// after `calibrate_release.hier` and `--priors-from`, unbiased, with honest spreads.
#[test]
#[ignore = "needs Python with mujoco: SEQASUB_PYTHON=PY cargo test --release --test mujoco -- --ignored"]
fn calibration_removes_the_bias_mujoco_shows() {
    let python = python();
    let calibration = temp("cal.json");
    let (plain, calibrated) = common::calibration::experiment(
        |table, thickness, seed| {
            format!("{python} {BRIDGE} --table={table} --thickness {thickness} --press 0.002 --seed {seed}")
        },
        &calibration,
    );
    common::calibration::check("MuJoCo", &plain, &calibrated);
    assert_eq!(calibrated.consistent, calibrated.runs, "{calibrated:?}");
    let _ = std::fs::remove_file(&calibration);
}

/// The bridge speaks protocol version 2: its observations carry MuJoCo's outcome, contact point,
/// normal and force; motions outside its workspace are `infeasible` and the run goes on with the
/// next best; a ball of another size is refused at the handshake; the log replays.
#[test]
#[ignore = "needs Python with mujoco: SEQASUB_PYTHON=PY cargo test --release --test mujoco -- --ignored"]
fn the_mujoco_bridge_speaks_version_2() {
    let python = python();
    let table = "--table=0.01,-0.02,0.72,0.85,1.15";
    let log = temp("v2.jsonl");
    // Detect_Z's starts are within 10 cm of the origin: a workspace that ends at x = 0.05 m
    // refuses some of them, and every slide towards +x beyond it.
    // peg_in_hole.hier's ball does not press: the bridge's must not either, or the handshake
    // refuses the mismatch.
    let cmd = format!("{python} {BRIDGE} {table} --seed 4 --press 0 --workspace=-2,0.05,-2,2,0,2");
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--seed",
        "4",
        "--log",
        &log,
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let events = common::events(&log);
    let refused = events.iter().filter(|e| e["event"] == "infeasible").count();
    assert!(refused > 0, "no motion was infeasible");
    let first = events.iter().find(|e| e["event"] == "action").expect("an action");
    let observation = &first["observation"];
    assert_eq!(observation["outcome"], "contact");
    let normal: Vec<f64> = observation["normal"]
        .as_array()
        .expect("a normal")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    assert!((normal[2] - 1.0).abs() < 1e-6, "the table top's normal {normal:?}");
    assert!(observation["force"].as_f64().is_some_and(|f| f >= 0.0));
    let report: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("a report");
    assert!(report["goal_error_m"].is_null(), "no truth given");
    let replay = seqasub(&["replay", &log]);
    assert_eq!(replay.status.code(), Some(0), "{}", stderr(&replay));
    let _ = std::fs::remove_file(&log);

    let cmd = format!("{python} {BRIDGE} {table} --radius 0.012");
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("the bridge's probe has a radius of 12.00 mm"),
        "{}",
        stderr(&o)
    );
}

const ARM: &str = "examples/bridges/mujoco_arm.py";

/// `seqasub run FILE` against the bridge `cmd`, quiet, logging to `log`.
fn run_logged(file: &str, cmd: &str, log: &str) -> std::process::Output {
    seqasub(&[
        "run",
        file,
        "--backend",
        "process",
        "--cmd",
        cmd,
        "--log",
        log,
        "--quiet",
    ])
}

/// Issue 35: an arm (three servo-driven joints with limits, the ball on its forearm) calibrated on
/// the plate, then `oblique_table.hier`, whose every slide crosses an edge at 45 degrees: the mean
/// error of `w` and `l` over 12 truths at most 1.5 mm, every run consistent, the goal within 1 cm,
/// no collision (a transfer that runs into anything is a protective stop: the run fails).
///
/// The calibration is `calibrate_release.hier` with four times the slides and `std(b) < 0.35 mm`:
/// the release offset grows the outline on both sides, so its error counts twice in `w` and `l`,
/// and the file's own 0.7 mm would leave them 1.4 mm apart from run to run on its own.
#[test]
#[ignore = "needs Python with mujoco: SEQASUB_PYTHON=PY cargo test --release --test mujoco -- --ignored"]
fn on_the_arm_a_calibration_removes_the_bias_of_45_degree_slides() {
    let python = python();
    let source = std::fs::read_to_string("hierarchies/calibrate_release.hier").expect("the calibration file");
    let finer = source
        .replace("actions 12 {", "actions 48 {")
        .replace("linspace(0 deg, 330 deg)", "linspace(0 deg, 360 deg)")
        .replace(
            "until std(b) < 0.7 mm or budget 12",
            "until std(b) < 0.35 mm or budget 48",
        );
    assert_ne!(finer, source);
    assert_eq!(finer.matches("48").count(), source.matches("48").count() + 2, "{finer}");
    let calibration_file = temp("arm-calibration.hier");
    std::fs::write(&calibration_file, finer).expect("write the calibration file");
    let cmd = format!("{python} {ARM} --table=0,0,0.75,0.4,0.3 --thickness 0.02 --seed 99");
    let report = common::calibration::run_json(&[
        "run",
        &calibration_file,
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--format",
        "json",
    ]);
    assert_eq!(report["thresholds_met"], true, "the calibration: {report}");
    let b_std = report["posterior"]["b"]["std"].as_f64().expect("std(b)");
    assert!(b_std < 0.00035, "{report}");
    let calibration = temp("arm-cal.json");
    std::fs::write(&calibration, report.to_string()).expect("write the calibration");

    let file = "hierarchies/oblique_table.hier";
    let tree = seqasub::compile(&std::fs::read_to_string(file).expect("the file")).expect("it compiles");
    let names = ["w", "l", "x", "y", "z"];
    let mut runs = Vec::new();
    for seed in 1..=12u64 {
        let truth = seqasub::draw_truth(&tree, seed);
        let value = |n: &str| truth[tree.param_by_name(n).expect("a parameter")];
        let table = format!(
            "{},{},{},{},{}",
            value("x"),
            value("y"),
            value("z"),
            value("w"),
            value("l")
        );
        let given: Vec<String> = names.iter().map(|n| format!("{n}={}", value(n))).collect();
        let given = format!("{},b=0,c=0", given.join(","));
        let cmd = format!("{python} {ARM} --table={table} --thickness 0.04 --seed {seed}");
        let seed_text = seed.to_string();
        let log = temp(&format!("arm-oblique-{seed}.jsonl"));
        let report = common::calibration::run_json(&[
            "run",
            file,
            "--log",
            &log,
            "--backend",
            "process",
            "--cmd",
            &cmd,
            "--priors-from",
            &calibration,
            "--truth",
            &given,
            "--seed",
            &seed_text,
            "--format",
            "json",
        ]);
        assert_eq!(report["succeeded"], true, "seed {seed}: {report}");
        // Every slide heads at 45 degrees to the table's edges.
        for e in common::events(&log) {
            let t = &e["trajectory"];
            if e["event"] == "action" && t["guard"] == "Release" {
                let d = |k: usize| t["direction"][k].as_f64().expect("a direction");
                let heading = d(1).atan2(d(0)).to_degrees();
                let off = (heading - 45.0).rem_euclid(90.0);
                assert!(off.min(90.0 - off) < 1e-6, "seed {seed}: a slide at {heading} degrees");
            }
        }
        let _ = std::fs::remove_file(&log);
        runs.push((truth, report));
    }
    let table = common::calibration::summarise(&tree, &names, &runs);
    eprintln!(
        "the arm, 45-degree slides, calibrated (b {:.2} +- {:.2} mm):\n{}",
        report["posterior"]["b"]["mean"].as_f64().unwrap_or(f64::NAN) * 1000.0,
        b_std * 1000.0,
        table.render("arm, calibrated")
    );
    for name in ["w", "l"] {
        let error = table.column(name).mean_error;
        assert!(
            error.abs() <= 0.0015,
            "the mean error of {name} is {error} m: {table:?}"
        );
    }
    assert_eq!(table.consistent, table.runs, "{table:?}");
    assert_eq!(table.goal_within_1cm, table.runs, "{table:?}");
    let _ = std::fs::remove_file(&calibration);
    let _ = std::fs::remove_file(&calibration_file);
}

/// The arm refuses what its joints cannot do, before it moves: `peg_in_hole.hier`'s 1.5 m slides
/// off a table of 0.8 x 1.2 m reach past the arm's 1.1 m. Each refusal is an `infeasible` reply naming the point and the reason; the run goes on
/// with the next best candidate and ends without an error.
#[test]
#[ignore = "needs Python with mujoco: SEQASUB_PYTHON=PY cargo test --release --test mujoco -- --ignored"]
fn the_arm_refuses_what_its_joints_cannot_reach() {
    let python = python();
    let log = temp("arm-reach.jsonl");
    let cmd = format!("{python} {ARM} --table=0,0,0.7,0.8,1.2 --thickness 0.04 --press 0 --base=-0.6,0,0.9");
    let o = run_logged("hierarchies/peg_in_hole.hier", &cmd, &log);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let events = common::events(&log);
    let reasons: Vec<String> = events
        .iter()
        .filter(|e| e["event"] == "infeasible")
        .map(|e| e["reason"].as_str().unwrap_or_default().to_string())
        .collect();
    assert!(
        reasons
            .iter()
            .any(|r| r.starts_with("no joint solution") && r.contains("out of reach")),
        "{reasons:?}"
    );
    let actions = events.iter().filter(|e| e["event"] == "action").count();
    assert!(actions > 0, "no motion was feasible");
    let _ = std::fs::remove_file(&log);
}

/// A real arm stops when it runs into something: against a plate 5 cm higher than
/// `calibrate_release.hier` knows it, the arm's way down onto the goal meets the plate 6 cm
/// early, and the bridge's protective stop ends the run with an error naming the goal motion and
/// where it hit; the log keeps every action before it.
#[test]
#[ignore = "needs Python with mujoco: SEQASUB_PYTHON=PY cargo test --release --test mujoco -- --ignored"]
fn the_arm_stops_when_it_runs_into_what_the_belief_does_not_hold() {
    let python = python();
    let log = temp("arm-stop.jsonl");
    let cmd = format!("{python} {ARM} --table=0,0,0.8,0.4,0.3 --thickness 0.05");
    let o = run_logged("hierarchies/calibrate_release.hier", &cmd, &log);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("during the goal motion")
            && stderr(&o).contains("ran into table at [")
            && stderr(&o).contains("a protective stop"),
        "{}",
        stderr(&o)
    );
    let actions = common::events(&log).iter().filter(|e| e["event"] == "action").count();
    assert!(actions > 0, "the log lost the actions before the stop");
    let _ = std::fs::remove_file(&log);
}
