//! The MuJoCo bridge (`examples/bridges/mujoco_table.py`) as a child process: contact from a
//! physics engine seqasub did not write. `.ci/run` installs `mujoco` into a virtual environment
//! and sets `SEQASUB_PYTHON` to its interpreter; then every test here must pass. Without it, the
//! tests look for `python3` with `mujoco` importable, and are skipped with a loud message where
//! there is none.

mod common;

use common::{seqasub, stderr, stdout};

const BRIDGE: &str = "examples/bridges/mujoco_table.py";

/// The Python that runs the bridge, or `None` (with the reason printed) to skip.
fn python() -> Option<String> {
    let (python, required) = match std::env::var("SEQASUB_PYTHON") {
        Ok(p) if !p.is_empty() => (p, true),
        _ => ("python3".to_string(), false),
    };
    let probe = std::process::Command::new(&python)
        .args(["-c", "import mujoco, numpy; print(mujoco.__version__)"])
        .output();
    match probe {
        Ok(o) if o.status.success() => Some(python),
        Ok(o) if required => panic!(
            "SEQASUB_PYTHON={python} cannot import mujoco: {}",
            String::from_utf8_lossy(&o.stderr)
        ),
        Err(e) if required => panic!("SEQASUB_PYTHON={python} does not run: {e}"),
        _ => {
            eprintln!(
                "\n*** SKIPPED: the MuJoCo bridge tests need Python with `mujoco` (pip install mujoco); \
                 .ci/run installs it into a virtual environment and sets SEQASUB_PYTHON ***\n"
            );
            None
        }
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
fn calibration_removes_the_bias_mujoco_shows() {
    let Some(python) = python() else { return };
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
fn the_mujoco_bridge_speaks_version_2() {
    let Some(python) = python() else { return };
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
