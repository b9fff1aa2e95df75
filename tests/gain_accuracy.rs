//! The information gain the planner computes (`kernels::gains`, binned and windowed) against the
//! exact `O(N^2)` reference, at every selection step of whole runs, not only the first: the
//! accuracy ARCHITECTURE.md and `gain.rs` state is what this test checks.

use seqasub::kernels::{Sensor, centred_values, gains, information_gain_exact, predict};
use seqasub::tree::TaskTree;
use seqasub::{Interpreter, RunConfig, RunMetadata, Simulator, draw_truth};

fn load(path: &str) -> TaskTree {
    let text = std::fs::read_to_string(path).expect("read");
    seqasub::compile(&text).unwrap_or_else(|d| panic!("{path}: {d:?}"))
}

/// The worst errors of one comparison.
#[derive(Default, Debug)]
struct Worst {
    /// Largest `|fast - exact|`, nats, over every candidate.
    absolute: f64,
    /// Largest `|fast - exact| / exact` over candidates whose exact gain is at least `LOW_GAIN`.
    relative: f64,
    /// The same over candidates whose exact gain is below `LOW_GAIN` (and above 1e-3 nats).
    relative_low: f64,
    compared: usize,
    selections: usize,
    /// Selections whose chosen candidate's exact gain is below the exact best's minus the bound.
    wrong_choices: usize,
}

/// Gains below this (nats) are "low": far from the chosen candidates' (2-6 nats).
const LOW_GAIN: f64 = 0.5;

fn compare(path: &str, seeds: std::ops::Range<u64>, worst: &mut Worst) {
    let tree = load(path);
    for seed in seeds {
        let truth = draw_truth(&tree, seed);
        let mut backend = Simulator::new(&tree, &truth, seed);
        let config = RunConfig::for_tree(&tree)
            .with_seed(seed)
            .with_truth(truth)
            .with_selections(true);
        let report = Interpreter::new(&tree, &mut backend, vec![], config, RunMetadata::default())
            .and_then(Interpreter::run)
            .expect("the run completes");
        assert!(!report.selections.is_empty(), "{path}: no selection was recorded");
        for s in &report.selections {
            worst.selections += 1;
            let predictions = predict(&tree, &s.belief, &s.candidates, &s.executed);
            let sigma = s.candidates[0].noise.unwrap_or(tree.probe.noise);
            let miss = s.candidates[0].miss.unwrap_or(tree.probe.miss);
            let fast = gains(
                &s.belief,
                &s.localizes,
                &s.candidates,
                &s.executed,
                &predictions,
                sigma,
                miss,
            );
            let values = centred_values(&s.belief.weights, &s.belief.particles, s.belief.dim, &s.localizes);
            let resolution: Vec<f64> = s.localizes.iter().map(|&p| s.belief.resolution[p]).collect();
            let mut exact = vec![None; s.candidates.len()];
            for (a, g) in fast.iter().enumerate() {
                let Some(g) = g else { continue };
                let sensor = Sensor::of(&tree.probe, &s.candidates[a]);
                let e = information_gain_exact(
                    &s.belief.weights,
                    &values,
                    s.localizes.len(),
                    &resolution,
                    &predictions[a],
                    &sensor,
                );
                exact[a] = Some(e);
                let error = (g - e).abs();
                worst.absolute = worst.absolute.max(error);
                if e >= LOW_GAIN {
                    worst.relative = worst.relative.max(error / e);
                } else if e > 1e-3 {
                    worst.relative_low = worst.relative_low.max(error / e);
                }
                worst.compared += 1;
            }
            let best = exact.iter().flatten().copied().fold(f64::NEG_INFINITY, f64::max);
            if let Some(chosen) = exact[s.chosen]
                && chosen < best - ABSOLUTE_BOUND
            {
                worst.wrong_choices += 1;
            }
        }
    }
}

/// The bounds this test holds the planner's gain to, at every selection of the runs below: within
/// `ABSOLUTE_BOUND` nats of the exact gain for every candidate, and within `RELATIVE_BOUND` of it
/// for candidates that gain at least `LOW_GAIN`. Measured over seeds 1-12 of the three files
/// (`GAIN_SEEDS=12`, 6 790 candidates at 160 selections): at most 0.0089 nats and 1.2 %; below
/// `LOW_GAIN` the relative error reaches 74 % (of gains of a few hundredths of a nat), so only the
/// absolute bound is stated there.
const ABSOLUTE_BOUND: f64 = 0.012;
const RELATIVE_BOUND: f64 = 0.015;

#[test]
fn the_gain_is_within_its_stated_accuracy_at_every_step_of_a_run() {
    let mut worst = Worst::default();
    let wide = std::env::var("GAIN_SEEDS").ok().and_then(|v| v.parse::<u64>().ok());
    for (path, seeds) in [
        ("hierarchies/peg_in_hole.hier", 1..3),
        ("hierarchies/hand_table.hier", 1..3),
        ("hierarchies/yawed_box.hier", 1..2),
    ] {
        let t = std::time::Instant::now();
        let mut here = Worst::default();
        compare(path, wide.map_or(seeds, |n| 1..n + 1), &mut here);
        eprintln!("{path}: {here:?} in {:?}", t.elapsed());
        worst.absolute = worst.absolute.max(here.absolute);
        worst.relative = worst.relative.max(here.relative);
        worst.relative_low = worst.relative_low.max(here.relative_low);
        worst.compared += here.compared;
        worst.selections += here.selections;
        worst.wrong_choices += here.wrong_choices;
    }
    eprintln!("{worst:?}");
    assert!(worst.compared > 500, "too few comparisons: {worst:?}");
    assert!(worst.absolute <= ABSOLUTE_BOUND, "{worst:?}");
    assert!(worst.relative <= RELATIVE_BOUND, "{worst:?}");
    assert_eq!(worst.wrong_choices, 0, "{worst:?}");
}
