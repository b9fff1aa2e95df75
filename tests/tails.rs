//! Truths in the prior's tails: for every shipped hierarchy, each parameter in turn at -3, -2.5,
//! +2.5 and +3 prior standard deviations (the others drawn from the prior), and two corners, a few
//! seeds each, on the built-in simulator. A run is *honest* when every parameter's estimate is
//! within its tolerance (1 cm, 1 deg, or 0.01 for a number) or within 4 posterior standard
//! deviations of the truth, and it ran into nothing: it may be unsure, but it is not confidently
//! wrong. `peg_in_hole.hier` is held to more: every run within 1 cm of every parameter, and none
//! that reports success otherwise.
//!
//! The rates are the measured ones (see each file's floor); the closing notes of the tail issue
//! give the wider tables (20 seeds a truth) from `seqasub run --truth`.

use seqasub::tree::{Dimension, TaskTree};
use seqasub::{Interpreter, RunConfig, RunMetadata, RunReport, Simulator, draw_truth};

/// A shipped file, its meshes attached.
fn load(path: &str) -> TaskTree {
    match seqasub::load::load(&seqasub::files::Disk, std::path::Path::new(path)) {
        Ok(loaded) => loaded.tree,
        Err(e) => panic!("{e}"),
    }
}

/// A truth: which parameters sit where (in prior standard deviations from the prior mean).
type Tail = Vec<(usize, f64)>;

fn tails(tree: &TaskTree) -> Vec<Tail> {
    let mut out: Vec<Tail> = Vec::new();
    for p in 0..tree.params.len() {
        for k in [-3.0, -2.5, 2.5, 3.0] {
            out.push(vec![(p, k)]);
        }
    }
    if tree.params.len() >= 2 {
        out.push(vec![(0, 2.5), (1, 2.5)]);
        out.push(vec![(0, -2.5), (1, -2.5)]);
    }
    out
}

fn tolerance(d: Dimension) -> f64 {
    match d {
        Dimension::Length => 0.01,
        Dimension::Angle => 1f64.to_radians(),
        _ => 0.01,
    }
}

struct Outcome {
    errors: Vec<f64>,
    honest: bool,
    report: RunReport,
}

/// One run at a tail truth; `None` when the truth lies outside the prior's bounds.
fn run(tree: &TaskTree, tail: &Tail, seed: u64) -> Option<Result<Outcome, String>> {
    let mut truth = draw_truth(tree, seed);
    for &(p, k) in tail {
        let param = &tree.params[p];
        let v = param.mean + k * param.std;
        if param.bounds.is_some_and(|(lo, hi)| v < lo || v > hi) {
            return None;
        }
        truth[p] = v;
    }
    // The noise's own stream, as `seqasub run --seed` seeds it: the simulator seeds step k's
    // noise with derive_seed(its seed, k), so the raw seed would draw step 2's noise from the
    // truth's stream (`STREAM_TRUTH` is 2).
    let noise = seqasub::seed::derive_seed(seed, seqasub::seed::STREAM_NOISE);
    let mut backend = Simulator::new(tree, &truth, noise);
    let config = RunConfig::for_tree(tree).with_seed(seed).with_truth(truth.clone());
    let report =
        match Interpreter::new(tree, &mut backend, vec![], config, RunMetadata::default()).and_then(Interpreter::run) {
            Ok(r) => r,
            Err(e) => return Some(Err(format!("{e}"))),
        };
    let mut errors = Vec::new();
    let mut honest = true;
    for (p, param) in tree.params.iter().enumerate() {
        let estimate = &report.posterior[&param.name];
        let error = (estimate.mean - truth[p]).abs();
        errors.push(error);
        if error > tolerance(param.dimension).max(4.0 * estimate.std) {
            honest = false;
        }
    }
    // A run that ran into an object is not honest, however close its estimates.
    honest &= report.collisions.is_empty();
    Some(Ok(Outcome { errors, honest, report }))
}

/// Every tail truth of a file with these seeds: (runs, honest runs, failures described).
fn survey(path: &str, seeds: std::ops::Range<u64>) -> (usize, usize, Vec<String>, Vec<Outcome>) {
    let tree = load(path);
    let (mut runs, mut honest, mut failures, mut outcomes) = (0, 0, Vec::new(), Vec::new());
    for tail in tails(&tree) {
        let name: Vec<String> = tail
            .iter()
            .map(|(p, k)| format!("{}{:+}sd", tree.params[*p].name, k))
            .collect();
        for seed in seeds.clone() {
            let Some(result) = run(&tree, &tail, seed) else {
                continue;
            };
            runs += 1;
            match result {
                Ok(o) if o.honest => {
                    honest += 1;
                    outcomes.push(o);
                }
                Ok(o) => {
                    let worst = (0..o.errors.len())
                        .max_by(|a, b| o.errors[*a].total_cmp(&o.errors[*b]))
                        .unwrap_or(0);
                    let param = &tree.params[worst];
                    failures.push(format!(
                        "{} seed {seed}: {} off by {:.4} at std {:.4}{}",
                        name.join(","),
                        param.name,
                        o.errors[worst],
                        o.report.posterior[&param.name].std,
                        if o.report.succeeded { " (reported success)" } else { "" }
                    ));
                    outcomes.push(o);
                }
                Err(e) => failures.push(format!("{} seed {seed}: the run failed: {e}", name.join(","))),
            }
        }
    }
    eprintln!("{path}: {honest} of {runs} honest");
    for f in &failures {
        eprintln!("  {f}");
    }
    (runs, honest, failures, outcomes)
}

#[test]
fn peg_in_hole_localises_truths_in_the_tails() {
    let (runs, honest, failures, outcomes) = survey("hierarchies/peg_in_hole.hier", 1..4);
    assert_eq!(runs, 66);
    assert_eq!(honest, runs, "{failures:#?}");
    for o in &outcomes {
        let within = o.errors.iter().all(|e| *e <= 0.01);
        assert!(within, "every parameter within 1 cm: {:?}", o.errors);
    }
}

/// The other shipped files, each held to the honest rate measured over these seeds (the runs are
/// a function of their seeds, so the rates are exact; the floors leave one run of slack where a
/// run falls short). Measured: yawed_box 15 of 16 (its corner truth, x and y both at -2.5 sd,
/// the prior's bounds: a region of about 4e-5 of the prior in which the belief holds no particle,
/// so a transfer that keeps the clearance in every sampled world runs into the true box, and the
/// run, which goes on, lists the collision), every other file all (box_on_table 52 of 52).
#[test]
fn every_shipped_hierarchy_is_honest_in_the_tails() {
    let mut short = Vec::new();
    for (path, seeds, floor) in [
        ("hierarchies/box_on_table.hier", 1..3, 1.0),
        ("hierarchies/bracket_6dof.hier", 1..2, 1.0),
        ("hierarchies/calibrate_release.hier", 1..3, 1.0),
        ("hierarchies/hand_table.hier", 1..4, 1.0),
        ("hierarchies/mug.hier", 1..3, 1.0),
        ("hierarchies/peg_in_hole_pomdp.hier", 1..3, 1.0),
        ("hierarchies/peg_in_hole_sensor.hier", 1..3, 1.0),
        ("hierarchies/shelf.hier", 1..3, 1.0),
        ("hierarchies/yawed_box.hier", 1..3, 0.9),
    ] {
        let t = std::time::Instant::now();
        let (runs, honest, failures, _) = survey(path, seeds);
        eprintln!("  ({:?})", t.elapsed());
        if (honest as f64) < floor * runs as f64 {
            short.push(format!(
                "{path}: {honest} of {runs} honest, below {floor}: {failures:#?}"
            ));
        }
    }
    assert!(short.is_empty(), "{short:#?}");
}
