//! The shipped object hierarchies localise what they claim to, over seeds 1-20, through the
//! binary (`seqasub run --format json`): the shelf's six parameters within 5 mm in at least 19
//! runs; the mug's position within 5 mm and its handle's angle within 3 deg in at least 19; the
//! bracket's position within 5 mm and every angle within 2 deg, and its goal within 1 cm, in at
//! least 18; the yawed box's position within 3 mm and its yaw within 1 deg in at least 19, its
//! touches aimed with `estimate(..)` from four samplers of one task; a capsule lying on its side
//! (`tests/data/ok/capsule.hier`) within 3 mm along its axis and in height in at least 18, and
//! every goal within 1 cm; the part in the tilted tray (frames) within 3 mm and 2 deg in at least 19,
//! with no run claiming success outside that; which object (`hierarchies/which_object.hier`: a mug,
//! a can or a bracket mesh), over seeds 1-50 with the truth drawn from the prior, the kind right and
//! the position within 3 mm (and the bracket's yaw within 2 deg) in at least 48, no run claiming
//! success with the wrong kind. Mesh files that are missing or that changed since a log was written are
//! refused.

mod common;

use common::{seqasub, stderr, stdout};

/// How many of seeds 1-20 put every listed parameter within its tolerance (metres, or degrees
/// for the names in `angles`), and the largest goal error.
fn accurate_runs(file: &str, tolerances: &[(&str, f64)], angles: &[&str]) -> (usize, f64) {
    let (good, worst_goal, _) = accurate_and_confident(file, tolerances, angles);
    (good, worst_goal)
}

/// `accurate_runs`, and how many runs reported success with some parameter outside its
/// tolerance (confidently wrong).
fn accurate_and_confident(file: &str, tolerances: &[(&str, f64)], angles: &[&str]) -> (usize, f64, usize) {
    let mut good = 0;
    let mut wrong = 0;
    let mut worst_goal = 0.0f64;
    for seed in 1..=20 {
        let o = seqasub(&["run", file, "--seed", &seed.to_string(), "--format", "json"]);
        let report: serde_json::Value =
            serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{file} seed {seed}: {e}\n{}", stderr(&o)));
        let mut ok = true;
        for (name, tolerance) in tolerances {
            let truth = report["truth"][name].as_f64().expect("a true value");
            let mean = report["posterior"][name]["mean"].as_f64().expect("an estimate");
            let error = if angles.contains(name) {
                (mean - truth).abs().to_degrees()
            } else {
                (mean - truth).abs()
            };
            ok &= error <= *tolerance;
        }
        good += usize::from(ok);
        wrong += usize::from(!ok && report["succeeded"].as_bool() == Some(true));
        worst_goal = worst_goal.max(report["goal_error_m"].as_f64().expect("a goal error"));
    }
    (good, worst_goal, wrong)
}

/// A part in a tilted tray, both placed with frames (`box part in tray { .. yaw t }`): the tray's
/// height, tilt and the part's place and yaw in its plane.
#[test]
fn the_part_in_the_tilted_tray() {
    let within = [
        ("z", 0.003),
        ("a", 2.0),
        ("b", 2.0),
        ("u", 0.003),
        ("v", 0.003),
        ("t", 2.0),
    ];
    let (good, _, wrong) = accurate_and_confident("hierarchies/tray.hier", &within, &["a", "b", "t"]);
    assert!(good >= 19, "{good} of 20 runs within 3 mm and 2 deg");
    assert_eq!(wrong, 0, "runs that claimed success outside the tolerance");
}

/// Which object, and where: the kind is right and every parameter its world reads (x and y; psi
/// only for the bracket) within 3 mm / 2 deg in at least 48 of 50 runs whose truth is drawn from
/// the prior, and no run claims success with the wrong kind.
#[test]
fn which_object_and_where() {
    let file = "hierarchies/which_object.hier";
    let (mut good, mut wrong_kind_success, mut kinds) = (0, 0, std::collections::BTreeMap::new());
    let mut misses = Vec::new();
    for seed in 1..=50 {
        let o = seqasub(&["run", file, "--seed", &seed.to_string(), "--format", "json"]);
        let report: serde_json::Value =
            serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{file} seed {seed}: {e}\n{}", stderr(&o)));
        let truth = report["truth"]["kind"]
            .as_str()
            .expect("the true kind, by name")
            .to_string();
        let mode = report["posterior"]["kind"]["mode"]
            .as_str()
            .expect("the most probable kind");
        // The report writes the values in the file's order (read from the text: serde_json's map
        // would sort them).
        let text = stdout(&o);
        let at = |v: &str| text.find(&format!("\"{v}\":")).expect("a probability of every value");
        assert!(
            at("mug") < at("can") && at("can") < at("bracket"),
            "the values in the file's order"
        );
        *kinds.entry(truth.clone()).or_insert(0) += 1;
        let mut ok = mode == truth;
        let mut read = vec![("x", 0.003, false), ("y", 0.003, false)];
        if truth == "bracket" {
            read.push(("psi", 2.0, true));
        }
        for (name, tolerance, angle) in read {
            let t = report["truth"][name].as_f64().expect("a true value");
            let m = report["posterior"][name]["mean"].as_f64().expect("an estimate");
            let error = if angle {
                (m - t).abs().to_degrees()
            } else {
                (m - t).abs()
            };
            ok &= error <= tolerance;
        }
        good += usize::from(ok);
        if !ok {
            misses.push(seed);
        }
        wrong_kind_success += usize::from(mode != truth && report["succeeded"].as_bool() == Some(true));
    }
    assert!(kinds.len() == 3, "the prior drew every kind over 50 seeds: {kinds:?}");
    assert!(
        good >= 48,
        "{good} of 50 runs right and within tolerance (missed: {misses:?})"
    );
    assert_eq!(wrong_kind_success, 0, "runs that claimed success with the wrong kind");
}

#[test]
fn the_shelf_finds_both_surfaces() {
    let within = [
        ("x", 0.005),
        ("y", 0.005),
        ("z", 0.005),
        ("h", 0.005),
        ("u", 0.005),
        ("v", 0.005),
    ];
    let (good, _) = accurate_runs("hierarchies/shelf.hier", &within, &[]);
    assert!(good >= 19, "{good} of 20 runs within 5 mm");
}

#[test]
fn the_mug_and_its_handle() {
    let within = [("x", 0.005), ("y", 0.005), ("phi", 3.0)];
    let (good, _) = accurate_runs("hierarchies/mug.hier", &within, &["phi"]);
    assert!(good >= 19, "{good} of 20 runs within 5 mm and 3 deg");
}

#[test]
fn a_capsule_on_its_side_by_its_rounded_ends() {
    let within = [("x", 0.003), ("z", 0.003)];
    let (good, worst_goal) = accurate_runs("tests/data/ok/capsule.hier", &within, &[]);
    // FIXME: seed 17 ends 7.4 mm off along the axis with a reported std of 2.1 mm, after two
    // touches (one on a rounded end): the belief's overconfidence on a curved, non-Gaussian
    // posterior, not the capsule's geometry (which `tests/geometry.rs` holds to parry).
    assert!(good >= 18, "{good} of 20 runs within 3 mm");
    assert!(worst_goal < 0.01, "a goal {worst_goal} m off");
}

#[test]
fn the_yawed_box_by_its_sides() {
    let within = [("x", 0.003), ("y", 0.003), ("theta", 1.0)];
    let (good, _) = accurate_runs("hierarchies/yawed_box.hier", &within, &["theta"]);
    assert!(good >= 19, "{good} of 20 runs within 3 mm and 1 deg");
}

#[test]
fn the_bracket_in_six_degrees_of_freedom() {
    let within = [
        ("x", 0.005),
        ("y", 0.005),
        ("z", 0.005),
        ("roll", 2.0),
        ("pitch", 2.0),
        ("psi", 2.0),
    ];
    let (good, goal) = accurate_runs("hierarchies/bracket_6dof.hier", &within, &["roll", "pitch", "psi"]);
    assert!(good >= 18, "{good} of 20 runs within 5 mm and 2 deg");
    assert!(goal <= 0.01, "a goal {goal} m off");
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("assets")).expect("a scratch directory");
    dir
}

#[test]
fn a_missing_or_changed_mesh_file_is_refused() {
    let dir = scratch("mesh_files");
    let hier = dir.join("bracket.hier");
    let source = std::fs::read_to_string("hierarchies/bracket_6dof.hier").expect("the shipped file");
    std::fs::write(&hier, &source).expect("write");
    let hier = hier.to_str().expect("a path");
    // Missing: a diagnostic on the path, exit 1, for `check` and `run` alike.
    for command in ["check", "run"] {
        let o = seqasub(&[command, hier]);
        assert_eq!(o.status.code(), Some(1), "{command}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.contains("seqasub::asset_unusable") && e.contains("no such file"),
            "{e}"
        );
        assert!(
            e.contains("\"assets/bracket.obj\""),
            "the diagnostic shows the path: {e}"
        );
    }
    // Present: the run logs the file's hash.
    let mesh = dir.join("assets/bracket.obj");
    std::fs::copy("hierarchies/assets/bracket.obj", &mesh).expect("copy the mesh");
    let log = dir.join("run.jsonl");
    let log = log.to_str().expect("a path");
    let o = seqasub(&["run", hier, "--seed", "2", "--log", log]);
    assert!(o.status.success(), "{}", stderr(&o));
    let header = std::fs::read_to_string(log).expect("the log");
    assert!(
        header
            .lines()
            .next()
            .is_some_and(|l| l.contains("\"assets\":[{\"path\":\"assets/bracket.obj\""))
    );
    let o = seqasub(&["replay", log, "--file", hier]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Changed: replay and resume refuse it.
    let mut text = std::fs::read_to_string(&mesh).expect("the mesh");
    text.push_str("# edited\n");
    std::fs::write(&mesh, text).expect("edit the mesh");
    let o = seqasub(&["replay", log, "--file", hier]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("diverged: the log was recorded with the mesh `assets/bracket.obj`"),
        "{}",
        stderr(&o)
    );
    let o = seqasub(&["run", hier, "--resume", log]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("mesh `assets/bracket.obj`"), "{}", stderr(&o));
}
