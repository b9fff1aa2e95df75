//! The calibration experiment of issue 13, against any bridge: 20 truths drawn from
//! `peg_in_hole.hier`'s prior (seeds 1-20), each localised twice, once with the shipped ideal
//! sensor model (`peg_in_hole.hier`) and once with `peg_in_hole_sensor.hier` and the priors of a
//! calibration run on a known plate (`calibrate_release.hier`, `--priors-from`). The bridge is a
//! command line made from the table (`x,y,z,w,l`), its thickness and a seed.

use super::{seqasub, stderr, stdout};

/// One parameter's errors over the truths.
#[derive(Debug)]
pub struct Column {
    pub name: &'static str,
    /// Mean error (m).
    pub mean_error: f64,
    /// Standard deviation of the z-scores (error / posterior std).
    pub z_sd: f64,
}

/// What the experiment measured for one sensor model.
#[derive(Debug)]
pub struct Table {
    pub columns: Vec<Column>,
    /// Runs whose goal error is under 1 cm.
    pub goal_within_1cm: usize,
    /// Runs reported consistent.
    pub consistent: usize,
    pub runs: usize,
}

impl Table {
    pub fn column(&self, name: &str) -> &Column {
        self.columns
            .iter()
            .find(|c| c.name == name)
            .expect("a parameter of the table")
    }

    /// The table as Markdown rows, for a test's output and the docs.
    pub fn render(&self, label: &str) -> String {
        let cells: Vec<String> = self
            .columns
            .iter()
            .map(|c| format!("{} {:+.2} mm (z sd {:.2})", c.name, c.mean_error * 1000.0, c.z_sd))
            .collect();
        format!(
            "| {label} | {} | {}/{} | {}/{} |",
            cells.join(", "),
            self.goal_within_1cm,
            self.runs,
            self.consistent,
            self.runs
        )
    }
}

pub fn run_json(args: &[&str]) -> serde_json::Value {
    let o = seqasub(args);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{args:?}: {e}\n{}", stderr(&o)))
}

/// Run the experiment against `bridge(table, thickness, seed)`; returns (uncalibrated, calibrated).
pub fn experiment(bridge: impl Fn(&str, f64, u64) -> String, calibration: &str) -> (Table, Table) {
    // The calibration: the plate of calibrate_release.hier, 40 x 30 cm, 2 cm thick, its top at 0.75 m.
    let cmd = bridge("0,0,0.75,0.4,0.3", 0.02, 99);
    let cal = seqasub(&[
        "run",
        "hierarchies/calibrate_release.hier",
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--format",
        "json",
    ]);
    assert_eq!(cal.status.code(), Some(0), "the calibration: {}", stderr(&cal));
    std::fs::write(calibration, stdout(&cal)).expect("write the calibration");
    let tree = seqasub::compile(&std::fs::read_to_string("hierarchies/peg_in_hole.hier").expect("the file"))
        .expect("it compiles");
    let names: Vec<&'static str> = vec!["w", "l", "x", "y", "z"];
    let mut plain = Vec::new();
    let mut calibrated = Vec::new();
    for seed in 1..=20u64 {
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
        let given = given.join(",");
        let cmd = bridge(&table, 0.04, seed);
        let seed_text = seed.to_string();
        let common = [
            "--backend",
            "process",
            "--cmd",
            &cmd,
            "--seed",
            &seed_text,
            "--format",
            "json",
        ];
        // The shipped file assumes a ball that does not press: against this bridge's pressed one,
        // a mismatch its handshake refuses unless allowed, and then warns of.
        let mut args = vec![
            "run",
            "hierarchies/peg_in_hole.hier",
            "--truth",
            &given,
            "--allow-probe-mismatch",
        ];
        args.extend_from_slice(&common);
        let report = run_json(&args);
        let warned = report["warnings"].as_array().is_some_and(|w| {
            w.iter().any(|w| {
                w.as_str()
                    .is_some_and(|w| w.starts_with("the bridge's probe has a press of 2.00 mm"))
            })
        });
        assert!(warned, "seed {seed}: no warning of the press: {report}");
        plain.push((truth.clone(), report));
        let with_sensor = format!("{given},b=0,c=0");
        let mut args = vec![
            "run",
            "hierarchies/peg_in_hole_sensor.hier",
            "--priors-from",
            calibration,
            "--truth",
            &with_sensor,
        ];
        args.extend_from_slice(&common);
        calibrated.push((truth, run_json(&args)));
    }
    (summarise(&tree, &names, &plain), summarise(&tree, &names, &calibrated))
}

/// The table of `runs` (each a truth and its report) for the parameters `names` of `tree`.
pub fn summarise(
    tree: &seqasub::tree::TaskTree,
    names: &[&'static str],
    runs: &[(Vec<f64>, serde_json::Value)],
) -> Table {
    let columns = names
        .iter()
        .map(|&name| {
            let i = tree.param_by_name(name).expect("a parameter");
            let errors: Vec<(f64, f64)> = runs
                .iter()
                .map(|(truth, r)| {
                    let mean = r["posterior"][name]["mean"].as_f64().expect("a mean");
                    let std = r["posterior"][name]["std"].as_f64().expect("a std");
                    (mean - truth[i], std)
                })
                .collect();
            let n = errors.len() as f64;
            let mean_error = errors.iter().map(|(e, _)| e).sum::<f64>() / n;
            let z: Vec<f64> = errors.iter().map(|(e, s)| e / s).collect();
            let z_mean = z.iter().sum::<f64>() / n;
            let z_sd = (z.iter().map(|v| (v - z_mean) * (v - z_mean)).sum::<f64>() / (n - 1.0)).sqrt();
            Column { name, mean_error, z_sd }
        })
        .collect();
    Table {
        columns,
        goal_within_1cm: runs
            .iter()
            .filter(|(_, r)| r["goal_error_m"].as_f64().is_some_and(|e| e < 0.01))
            .count(),
        consistent: runs.iter().filter(|(_, r)| r["consistent"] == true).count(),
        runs: runs.len(),
    }
}

/// What issue 13 asks of the experiment: without calibration the table comes out too large; after
/// it, the mean error of `w` and `l` within 2 mm, every z-score's spread in [0.6, 1.6], the goal
/// within 1 cm in at least 19 of 20.
pub fn check(bridge: &str, plain: &Table, calibrated: &Table) {
    eprintln!(
        "{bridge}:\n{}\n{}",
        plain.render("uncalibrated"),
        calibrated.render("calibrated")
    );
    for name in ["w", "l"] {
        let bias = plain.column(name).mean_error;
        assert!(
            bias > 0.006,
            "{bridge}: uncalibrated, the mean error of {name} is {bias} m"
        );
        let error = calibrated.column(name).mean_error;
        assert!(
            error.abs() <= 0.002,
            "{bridge}: calibrated, the mean error of {name} is {error} m"
        );
    }
    for c in &calibrated.columns {
        assert!(
            (0.6..=1.6).contains(&c.z_sd),
            "{bridge}: calibrated, the z-scores of {} spread {}",
            c.name,
            c.z_sd
        );
    }
    assert!(calibrated.goal_within_1cm >= 19, "{bridge}: {calibrated:?}");
}
