//! The sensor model of `probe { press .. release offset .. contact offset .. }`: a pressed ball
//! releases sqrt(r^2 - (r - press)^2) past an edge, the offsets move releases and contacts (an
//! early contact even from past the motion's geometric end), offsets that are parameters are
//! estimated with the world (hierarchies/calibrate_release.hier over 20 truths through the
//! binary), and a press too deep or an offset without a length is refused.

mod common;

use common::{seqasub, stderr, stdout};
use seqasub::kernels::{Segment, World, point, vector};
use seqasub::tree::Guard;

/// A 40 x 30 cm plate with its top at 0.75 m, a 1 cm ball, and the probe's sensor lines.
fn plate(sensor: &str) -> seqasub::tree::TaskTree {
    let source = format!(
        r#"
        world {{
          param b ~ normal(5 mm, 3 mm) in [0 mm, 2 cm]
          param c ~ normal(0 mm, 3 mm)
          box plate {{ center [0, 0, 0.74 m]  size [40 cm, 30 cm, 2 cm] }}
        }}
        probe {{ ball 1 cm  noise 1 mm  {sensor}  home [0, 0, 1 m] }}
        root task R {{ children T  goal reach [0, 0, 0.8 m] }}
        task T {{ localizes b  until budget 1
          actions 1 {{ start at [0, 0, 0.76 m]  move heading 0 deg until release within 40 cm }} }}
        "#
    );
    seqasub::compile(&source).unwrap_or_else(|e| panic!("{}", e.render(false)))
}

fn slide_east(max_length: f64) -> Segment {
    Segment {
        start: point([0.0, 0.0, 0.76]),
        direction: vector([1.0, 0.0, 0.0]),
        max_length,
        guard: Guard::Release,
    }
}

#[test]
fn a_pressed_ball_releases_past_the_edge_by_its_reach_plus_the_offset() {
    // The ball's centre crosses the plate's edge after 20 cm.
    let geometric = World::new(&plate(""), &[0.0, 0.0]).observe(0.01, &slide_east(0.4));
    let geometric = geometric.expect("a release").distance;
    assert!((geometric - 0.2).abs() < 1e-9, "{geometric}");
    // Pressed 2 mm, a 1 cm ball touches the edge until its centre is sqrt(1 - 0.64) cm = 6 mm past.
    let tree = plate("press 2 mm");
    assert!((tree.probe.release_reach() - 0.006).abs() < 1e-12);
    let pressed = World::new(&tree, &[0.0, 0.0])
        .observe(0.01, &slide_east(0.4))
        .expect("a release");
    assert!((pressed.distance - 0.206).abs() < 1e-9, "{}", pressed.distance);
    // The release offset, a parameter: 4 mm more in the world where b = 4 mm.
    let tree = plate("press 2 mm  release offset b");
    let offset = World::new(&tree, &[0.004, 0.0])
        .observe(0.01, &slide_east(0.4))
        .expect("a release");
    assert!((offset.distance - 0.210).abs() < 1e-9, "{}", offset.distance);
    // A release the shift puts beyond the motion is none.
    assert!(
        World::new(&tree, &[0.004, 0.0])
            .observe(0.01, &slide_east(0.208))
            .is_none()
    );
    // The contact offset does not move a release.
    let tree = plate("contact offset c");
    let release = World::new(&tree, &[0.0, 0.003])
        .observe(0.01, &slide_east(0.4))
        .expect("a release");
    assert!((release.distance - 0.2).abs() < 1e-9, "{}", release.distance);
}

#[test]
fn a_contact_offset_moves_touches_even_from_past_the_motions_end() {
    let tree = plate("contact offset c");
    // Down from 0.9 m: the ball touches the top at 0.76 m, 14 cm down.
    let down = |max_length| Segment {
        start: point([0.0, 0.0, 0.9]),
        direction: vector([0.0, 0.0, -1.0]),
        max_length,
        guard: Guard::Contact,
    };
    let late = World::new(&tree, &[0.0, 0.002])
        .observe(0.01, &down(0.3))
        .expect("a touch");
    assert!((late.distance - 0.142).abs() < 1e-9, "{}", late.distance);
    // A guard that fires 3 mm early reports, at 13.7 cm, a touch the geometry puts at 14 cm,
    // beyond a 13.8 cm motion.
    let early = World::new(&tree, &[0.0, -0.003]);
    assert!(early.geometry(0.01, &down(0.138)).is_none());
    let touch = early.observe(0.01, &down(0.138)).expect("the early touch");
    assert!((touch.distance - 0.137).abs() < 1e-9, "{}", touch.distance);
    // And one 3 mm late, at 14.3 cm, lies beyond a 14.2 cm motion: none.
    assert!(World::new(&tree, &[0.0, 0.003]).observe(0.01, &down(0.142)).is_none());
}

#[test]
fn without_press_or_offsets_the_sensor_is_the_geometry() {
    let tree = plate("");
    let w = World::new(&tree, &[0.003, 0.002]);
    assert_eq!(w.observe(0.01, &slide_east(0.4)), w.geometry(0.01, &slide_east(0.4)));
}

/// The calibration hierarchy estimates its offsets: over 20 truths drawn from its prior, every
/// estimate within 2 mm, and the errors in units of the posterior's spread neither overconfident
/// nor wildly underconfident.
#[test]
fn calibration_recovers_the_sensor_offsets() {
    let mut z = Vec::new();
    for seed in 1..=20 {
        let o = seqasub(&[
            "run",
            "hierarchies/calibrate_release.hier",
            "--seed",
            &seed.to_string(),
            "--format",
            "json",
        ]);
        let report: serde_json::Value =
            serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("seed {seed}: {e}\n{}", stderr(&o)));
        for name in ["b", "c"] {
            let truth = report["truth"][name].as_f64().expect("a true value");
            let mean = report["posterior"][name]["mean"].as_f64().expect("an estimate");
            let std = report["posterior"][name]["std"].as_f64().expect("a spread");
            assert!(
                (mean - truth).abs() < 0.002,
                "seed {seed}: {name} {mean} against {truth}"
            );
            z.push((mean - truth) / std);
        }
    }
    let n = z.len() as f64;
    let spread = (z.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
    assert!(
        (0.5..=2.0).contains(&spread),
        "root mean square z-score {spread} over {z:?}"
    );
}

#[test]
fn a_press_as_deep_as_the_ball_and_an_offset_in_seconds_are_refused() {
    let o = seqasub(&["check", "tests/data/err/sensor_fields.hier"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let text = stderr(&o);
    assert!(text.contains("the press"), "{text}");
    assert!(text.contains("the release offset"), "{text}");
}

/// The reference bridge's ball presses 2 mm into the table, so it loses the edge 6 mm after its
/// centre crosses it. Read with today's release (`peg_in_hole.hier` as shipped), the table comes
/// out too large in every run; with `press 2 mm` in the file, the bias is gone.
#[test]
fn press_removes_the_bias_a_pressed_ball_gives_the_table() {
    const BRIDGE: &str = env!("CARGO_BIN_EXE_seqasub-table-bridge");
    let shipped = std::fs::read_to_string("hierarchies/peg_in_hole.hier").expect("the shipped file");
    assert!(shipped.contains("  miss  0.01\n"));
    let pressed = shipped.replace("  miss  0.01\n", "  miss  0.01\n  press 2 mm\n");
    let path = std::env::temp_dir().join(format!("seqasub-press-{}.hier", std::process::id()));
    std::fs::write(&path, pressed).expect("write the pressed file");
    let path = path.to_string_lossy().into_owned();
    let (w, l) = (0.85, 1.15);
    let bias = |file: &str| {
        let mut sum = [0.0; 2];
        let seeds = 8;
        for seed in 1..=seeds {
            let cmd = format!("{BRIDGE} --table 0.01,-0.02,0.72,{w},{l} --press 0.002 --seed {seed}");
            // The shipped file's ball does not press: a mismatch with this bridge's, allowed here.
            let o = seqasub(&[
                "run",
                file,
                "--backend",
                "process",
                "--cmd",
                &cmd,
                "--seed",
                &seed.to_string(),
                "--format",
                "json",
                "--allow-probe-mismatch",
            ]);
            let report: serde_json::Value =
                serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{file} seed {seed}: {e}\n{}", stderr(&o)));
            sum[0] += report["posterior"]["w"]["mean"].as_f64().expect("w") - w;
            sum[1] += report["posterior"]["l"]["mean"].as_f64().expect("l") - l;
        }
        sum.map(|s| s / f64::from(seeds))
    };
    let today = bias("hierarchies/peg_in_hole.hier");
    let with_press = bias(&path);
    let _ = std::fs::remove_file(&path);
    assert!(
        today.iter().all(|b| *b > 0.006),
        "the shipped release model: mean bias of w, l {today:?}"
    );
    assert!(
        with_press.iter().all(|b| b.abs() < 0.003),
        "with press 2 mm: mean bias of w, l {with_press:?}"
    );
}

/// A unique path in the temporary directory for this test process.
fn temp(name: &str) -> String {
    std::env::temp_dir()
        .join(format!("seqasub-sensor-{}-{name}", std::process::id()))
        .to_string_lossy()
        .into_owned()
}

/// `--priors-from` copies a calibration's posterior into the priors of the parameters it names,
/// `--set` fixes one; the log records both, so that `replay` is identical and a cut log resumes to
/// the same report.
#[test]
fn priors_from_a_calibration_and_set_are_applied_recorded_and_replayed() {
    let cal = seqasub(&[
        "run",
        "hierarchies/calibrate_release.hier",
        "--truth",
        "b=6mm,c=-1mm",
        "--format",
        "json",
    ]);
    assert_eq!(cal.status.code(), Some(0), "{}", stderr(&cal));
    let cal_path = temp("cal.json");
    std::fs::write(&cal_path, stdout(&cal)).expect("write the calibration");
    let calibrated: serde_json::Value = serde_json::from_str(&stdout(&cal)).expect("a report");
    let log = temp("calibrated.jsonl");
    let truth = "w=0.85,l=1.1,x=0.02,y=-0.03,z=0.72,b=6mm,c=-1mm";
    let file = "hierarchies/peg_in_hole_sensor.hier";
    let o = seqasub(&[
        "run",
        file,
        "--priors-from",
        &cal_path,
        "--truth",
        truth,
        "--format",
        "json",
        "--log",
        &log,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("note: prior of `b` from"), "{}", stderr(&o));
    let report = stdout(&o);
    // The header's tree carries the calibration's priors, its bounds kept.
    let text = std::fs::read_to_string(&log).expect("the log");
    let header: serde_json::Value = serde_json::from_str(text.lines().next().expect("a header")).expect("JSON");
    for name in ["b", "c"] {
        let mean = calibrated["posterior"][name]["mean"].as_f64().expect("a mean");
        assert_eq!(header["overrides"]["priors"][name]["mean"].as_f64(), Some(mean));
        let params = header["tree"]["params"].as_array().expect("params");
        let p = params.iter().find(|p| p["name"] == name).expect("the parameter");
        assert_eq!(p["mean"].as_f64(), Some(mean));
        assert_eq!(p["std"], calibrated["posterior"][name]["std"]);
        assert!(p["bounds"].is_array(), "bounds kept: {p}");
    }
    let replay = seqasub(&["replay", &log]);
    assert_eq!(replay.status.code(), Some(0), "{}", stderr(&replay));
    assert!(stdout(&replay).starts_with("identical"), "{}", stdout(&replay));
    let again = seqasub(&["run", file, "--backend", "replay", "--replay", &log, "--format", "json"]);
    assert_eq!(stdout(&again), report, "{}", stderr(&again));
    // Cut after the third line and resume: the same report.
    let cut: String = text.lines().take(3).map(|l| format!("{l}\n")).collect();
    std::fs::write(&log, cut).expect("cut the log");
    let resumed = seqasub(&["run", file, "--resume", &log, "--format", "json"]);
    assert_eq!(resumed.status.code(), Some(0), "{}", stderr(&resumed));
    assert_eq!(stdout(&resumed), report);
    assert_eq!(std::fs::read_to_string(&log).expect("the log"), text);
    // Giving them again on a replay or resume is refused: the log's are used.
    common::refused(
        &["run", file, "--resume", &log, "--set", "c=0"],
        2,
        "cannot be given when replaying or resuming",
    );

    // `--set` removes the parameter: the report no longer estimates it.
    let o = seqasub(&[
        "run",
        file,
        "--set",
        "b=6mm",
        "--set",
        "c=-1mm",
        "--truth",
        "w=0.85,l=1.1,x=0.02,y=-0.03,z=0.72",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let fixed: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("a report");
    assert!(fixed["posterior"].get("b").is_none() && fixed["posterior"].get("c").is_none());
    assert!((fixed["posterior"]["w"]["mean"].as_f64().expect("w") - 0.85).abs() < 0.005);
    for path in [&cal_path, &log] {
        let _ = std::fs::remove_file(path);
    }
}

#[test]
fn bad_priors_and_set_values_are_refused_with_the_value_at_fault() {
    let file = "hierarchies/peg_in_hole_sensor.hier";
    common::refused(
        &["run", file, "--set", "q=1"],
        2,
        "`--set` names `q`, which is not a parameter",
    );
    common::refused(&["run", file, "--set", "b"], 2, "`--set` entry `b` is not `name=value`");
    common::refused(
        &["run", file, "--set", "b=fast"],
        2,
        "`--set` value `fast` for `b` is not a number",
    );
    common::refused(&["run", file, "--set", "b=1mm,b=2mm"], 2, "`--set` gives `b` twice");
    // A value's unit must be of the parameter's dimension, on `--truth` too.
    common::refused(
        &["run", file, "--set", "b=2deg"],
        2,
        "`--set` value `2deg` for `b` is an angle (deg, rad), but `b` is a length (m, cm, mm)",
    );
    common::refused(
        &["run", "hierarchies/bracket_6dof.hier", "--truth", "psi=5cm"],
        2,
        "`--truth` value `5cm` for `psi` is a length (m, cm, mm), but `psi` is an angle (deg, rad)",
    );
    common::refused(
        &["run", "hierarchies/calibrate_release.hier", "--set", "b=1mm,c=0"],
        2,
        "no parameter to measure",
    );
    let write = |name: &str, text: &str| {
        let path = temp(name);
        std::fs::write(&path, text).expect("write");
        path
    };
    let cases = [
        ("not-json", "{", "is not JSON"),
        ("no-posterior", "{\"seed\": 1}", "has no `posterior` object"),
        (
            "bad-estimate",
            "{\"posterior\": {\"b\": {\"mean\": 1}}}",
            "the posterior of `b` is not",
        ),
        (
            "no-match",
            "{\"posterior\": {\"q\": {\"mean\": 1, \"std\": 1}}}",
            "none of its parameters (q)",
        ),
        (
            "zero-std",
            "{\"posterior\": {\"b\": {\"mean\": 0.005, \"std\": 0}}}",
            "standard deviation positive",
        ),
        (
            "outside",
            "{\"posterior\": {\"b\": {\"mean\": 0.5, \"std\": 0.001}}}",
            "outside the bounds",
        ),
    ];
    for (name, text, words) in cases {
        let path = write(name, text);
        common::refused(&["run", file, "--priors-from", &path], 2, words);
        let _ = std::fs::remove_file(&path);
    }
    common::refused(
        &["run", file, "--priors-from", "/nonexistent/cal.json"],
        2,
        "/nonexistent/cal.json",
    );
}

/// `--priors-from` checks the calibration it takes: a run that missed its threshold (the
/// simulator's seed 1 of `calibrate_release.hier` ends with std(c) 0.70 mm, above its 0.7 mm) is
/// used with a warning that names the threshold, and `--strict` refuses it; an inconsistent run
/// and one that collided are named too; a calibration that succeeded passes silently.
#[test]
fn priors_from_warns_of_a_calibration_that_did_not_meet_what_it_set_out_to() {
    let calibration = |seed: &str| {
        let o = seqasub(&[
            "run",
            "hierarchies/calibrate_release.hier",
            "--seed",
            seed,
            "--format",
            "json",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        stdout(&o)
    };
    let file = "hierarchies/peg_in_hole_sensor.hier";
    let missed = calibration("1");
    let report: serde_json::Value = serde_json::from_str(&missed).expect("a report");
    assert_eq!(
        (report["succeeded"].clone(), report["thresholds_met"].clone()),
        (false.into(), false.into())
    );
    let path = temp("missed.json");
    std::fs::write(&path, &missed).expect("write the calibration");
    let o = seqasub(&["run", file, "--priors-from", &path, "--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let words = format!(
        "warning: `--priors-from {path}`: the calibration run did not succeed; did not meet its localisation thresholds (task `Contact`: its localisation threshold does not hold at the end (std(c) is "
    );
    assert!(stderr(&o).contains(&words), "{}", stderr(&o));
    assert!(
        stderr(&o).contains(" mm, the threshold 0.7 mm)); its priors are used all the same"),
        "{}",
        stderr(&o)
    );
    common::refused(
        &["run", file, "--priors-from", &path, "--strict"],
        2,
        "the calibration run did not succeed",
    );
    // Inconsistent, and collided: each named.
    let mut edited = report.clone();
    edited["consistent"] = false.into();
    edited["consistency_p"] = 1e-5.into();
    edited["collisions"] = serde_json::json!([{"step": 3, "leg": "descent", "at": [0.0, 0.0, 0.8]}]);
    std::fs::write(&path, edited.to_string()).expect("write the calibration");
    let o = seqasub(&["run", file, "--priors-from", &path, "--quiet"]);
    for words in [
        "was inconsistent: no world it held explains its observations (p = 1.0e-5)",
        "ran into an object 1 time",
    ] {
        assert!(stderr(&o).contains(words), "{words}: {}", stderr(&o));
    }
    // A calibration that met its thresholds: no warning, and `--strict` takes it.
    let met = calibration("3");
    std::fs::write(&path, &met).expect("write the calibration");
    let o = seqasub(&["run", file, "--priors-from", &path, "--strict", "--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
    let _ = std::fs::remove_file(&path);
}

/// `sensor { noise .. }` in a task: its motions carry the noise (in the log too), the simulator
/// draws with it, and the likelihood and gain use it. One touch of hand_table's table with a
/// 2 cm sensor leaves the height about 2 cm uncertain (prior 10 cm: 1/sqrt(1/10^2 + 1/2^2) = 1.96
/// cm); with the probe's 2 mm, about 2 mm.
#[test]
fn a_tasks_sensor_overrides_the_probes_noise_in_the_likelihood_and_the_simulator() {
    use seqasub::{Backend, Simulator, Trajectory};
    let shipped = std::fs::read_to_string("hierarchies/hand_table.hier").expect("the shipped file");
    let one_touch = shipped.replace("until std(z) < 3 mm or budget 10", "until budget 1");
    assert_ne!(one_touch, shipped);
    let noisy = one_touch.replace("  localizes z\n", "  localizes z\n  sensor { noise 2 cm }\n");
    assert_ne!(noisy, one_touch);
    let tree = seqasub::compile(&noisy).unwrap_or_else(|e| panic!("{}", e.render(false)));
    let task = &tree.tasks[tree.task_by_name("Detect_Z").expect("the task")];
    let sampler = &task.samplers()[0];
    assert_eq!((sampler.noise, sampler.miss), (Some(0.02), None));

    // The simulator: the spread of 400 observations of one motion is the task's noise.
    let truth = [0.7];
    let mut sim = Simulator::new(&tree, &truth, 5);
    let motion = seqasub::Motion {
        start: [0.0, 0.0, 1.2],
        direction: [0.0, 0.0, -1.0],
        max_length: 1.2,
        guard: Guard::Contact,
        speed: 0.1,
        noise: Some(0.02),
        miss: None,
        on_surface: false,
    };
    let trajectory = Trajectory::new([0.0, 0.0, 1.2], &motion);
    let values: Vec<f64> = (1..=400)
        .map(|step| {
            sim.execute(step, &trajectory)
                .expect("a touch")
                .distance
                .expect("a distance")
        })
        .collect();
    let mean = values.iter().sum::<f64>() / 400.0;
    let spread = (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / 399.0).sqrt();
    assert!((0.0175..0.0225).contains(&spread), "the simulator's spread {spread}");
    assert!((mean - 0.49).abs() < 0.004, "the mean distance {mean}");

    // The belief: one touch, through the binary, over ten seeds.
    let run = |text: &str, seed: u64| {
        let path = temp(&format!("noise-{seed}-{}.hier", text.len()));
        std::fs::write(&path, text).expect("write the file");
        let log = format!("{path}.jsonl");
        let o = seqasub(&[
            "run",
            &path,
            "--truth",
            "z=0.7",
            "--seed",
            &seed.to_string(),
            "--format",
            "json",
            "--log",
            &log,
        ]);
        let report: serde_json::Value =
            serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("seed {seed}: {e}\n{}", stderr(&o)));
        // The trajectories of the log's actions.
        let logged: Vec<serde_json::Value> = std::fs::read_to_string(&log)
            .expect("the log")
            .lines()
            .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
            .filter_map(|e| e.get("trajectory").cloned())
            .collect();
        assert!(!logged.is_empty(), "seed {seed}: no action logged");
        let _ = std::fs::remove_file(&path);
        let _ = std::fs::remove_file(&log);
        (report["posterior"]["z"]["std"].as_f64().expect("a spread"), logged)
    };
    for seed in 1..=10 {
        let (wide, log) = run(&noisy, seed);
        assert!(
            (0.016..0.024).contains(&wide),
            "seed {seed}: std {wide} with a 2 cm sensor"
        );
        assert!(
            log.iter().all(|t| t["noise"] == 0.02),
            "the log's trajectory carries the noise: {log:?}"
        );
        let (narrow, log) = run(&one_touch, seed);
        assert!(narrow < 0.003, "seed {seed}: std {narrow} with the probe's 2 mm");
        assert!(log.iter().all(|t| t.get("noise").is_none()), "{log:?}");
    }
}

/// The consistency check, both ways. Against the reference bridge with an ideal sensor, every run
/// of a table measured by side touches and edge slides is consistent; with a contact sensor
/// that reports 1 cm late (which no table explains: the touches put both edges nearer the
/// centre than the slides do), the runs are reported inconsistent, not succeeded, with a warning
/// naming a step, and the text summary says so. A truth outside the prior's bounds is flagged too.
#[test]
fn runs_whose_observations_no_world_explains_are_reported_inconsistent() {
    const BRIDGE: &str = env!("CARGO_BIN_EXE_seqasub-table-bridge");
    let file = "tests/data/sensor/sides_and_edges.hier";
    let report = |offset: f64, seed: u64| {
        let cmd = format!("{BRIDGE} --table 0.01,-0.02,0.72,0.85,1.15 --contact-offset {offset} --seed {seed}");
        let o = seqasub(&[
            "run",
            file,
            "--backend",
            "process",
            "--cmd",
            &cmd,
            "--seed",
            &seed.to_string(),
            "--format",
            "json",
        ]);
        let r: serde_json::Value =
            serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("seed {seed}: {e}\n{}", stderr(&o)));
        r
    };
    let mut flagged = 0;
    for seed in 1..=10 {
        let ideal = report(0.0, seed);
        assert_eq!(ideal["consistent"], true, "seed {seed}, an ideal sensor: {ideal}");
        assert_eq!(ideal["succeeded"], true, "seed {seed}: {ideal}");
        assert!(ideal["warnings"].as_array().is_some_and(Vec::is_empty), "{ideal}");
        let biased = report(0.01, seed);
        assert_eq!(biased["thresholds_met"], true, "seed {seed}: {biased}");
        if biased["consistent"] == false {
            flagged += 1;
            assert_eq!(biased["succeeded"], false);
            assert!(
                biased["consistency_p"]
                    .as_f64()
                    .is_some_and(|p| p < seqasub::CONSISTENCY_P)
            );
            let warnings = biased["warnings"].as_array().expect("warnings");
            assert!(
                warnings
                    .iter()
                    .any(|w| w.as_str().is_some_and(|w| w.starts_with("step "))),
                "seed {seed}: no step named in {warnings:?}"
            );
        }
    }
    assert!(
        flagged >= 8,
        "only {flagged} of 10 runs with a 1 cm contact bias were flagged"
    );

    // The narration.
    let cmd = format!("{BRIDGE} --table 0.01,-0.02,0.72,0.85,1.15 --contact-offset 0.01 --seed 1");
    let o = seqasub(&["run", file, "--backend", "process", "--cmd", &cmd, "--seed", "1"]);
    let text = stdout(&o);
    assert!(text.contains("INCONSISTENT (thresholds met)"), "{text}");
    assert!(
        text.contains("warning: the observations are jointly implausible"),
        "{text}"
    );
    assert!(text.contains("surprising: tail probability"), "{text}");

    // A table wider than the prior's bounds allow: localised, but not consistent.
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--truth",
        "w=1.9,l=1.2,x=0,y=0,z=0.7",
        "--seed",
        "2",
        "--format",
        "json",
    ]);
    let outside: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("a report");
    assert_eq!(outside["consistent"], false, "{outside}");
    assert_eq!(outside["succeeded"], false);
}

/// Issue 13's calibration table against the reference bridge with a ball pressed 2 mm
/// (`seqasub-table-bridge --press 0.002`): `tests/common/calibration.rs`; the same experiment
/// against MuJoCo is in `tests/mujoco.rs`.
#[test]
fn calibration_removes_the_bias_of_a_pressed_ball_on_the_reference_bridge() {
    const BRIDGE: &str = env!("CARGO_BIN_EXE_seqasub-table-bridge");
    let calibration = temp("reference-cal.json");
    let (plain, calibrated) = common::calibration::experiment(
        |table, thickness, seed| {
            format!("{BRIDGE} --table={table} --thickness {thickness} --press 0.002 --seed {seed}")
        },
        &calibration,
    );
    common::calibration::check("the reference bridge", &plain, &calibrated);
    let _ = std::fs::remove_file(&calibration);
}
