//! The belief against an exact posterior where the posterior has two modes
//! (`tests/data/multimodal/two_modes.hier`): a ball of unknown `x` is touched along lines parallel
//! to y at x = 5 mm, so that the distance to contact depends on |x - 5 mm| only and `x` and its
//! mirror `10 mm - x` explain every touch equally; only the prior tells the modes apart.
//!
//! The exact posterior is this test's own: importance sampling from the prior with 10^6 draws and
//! a likelihood written here from the geometry (contact where the probe's centre is
//! `radius + ball` from the ball's, a Gaussian on the distance). The run's reported mean and std
//! must match it, which they cannot if the particles lost either mode.

mod common;

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

const PRIOR_STD: f64 = 0.02;
const CONTACT: f64 = 0.05 + 0.01;
const NOISE: f64 = 0.001;

/// Mean and std of the exact posterior of `x` given the logged touches.
fn exact_posterior(touches: &[([f64; 3], Option<f64>)]) -> (f64, f64, f64) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let prior = Normal::new(0.0, PRIOR_STD).expect("a normal");
    let draws: Vec<f64> = (0..1_000_000).map(|_| prior.sample(&mut rng)).collect();
    let log_likelihood: Vec<f64> = draws
        .iter()
        .map(|&x| {
            touches
                .iter()
                .map(|&(start, distance)| {
                    let off = x - start[0];
                    let reach = CONTACT * CONTACT - off * off;
                    match (distance, reach > 0.0) {
                        (Some(d), true) => {
                            let predicted = -reach.sqrt() - start[1];
                            -0.5 * ((d - predicted) / NOISE).powi(2)
                        }
                        (None, false) => 0.0,
                        _ => f64::NEG_INFINITY,
                    }
                })
                .sum()
        })
        .collect();
    let top = log_likelihood.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let weights: Vec<f64> = log_likelihood.iter().map(|l| (l - top).exp()).collect();
    let total: f64 = weights.iter().sum();
    let mean = draws.iter().zip(&weights).map(|(x, w)| x * w).sum::<f64>() / total;
    let var = draws
        .iter()
        .zip(&weights)
        .map(|(x, w)| w * (x - mean).powi(2))
        .sum::<f64>()
        / total;
    let upper = draws
        .iter()
        .zip(&weights)
        .filter(|(x, _)| **x > 0.005)
        .map(|(_, w)| w)
        .sum::<f64>()
        / total;
    (mean, var.sqrt(), upper)
}

#[test]
fn the_belief_keeps_both_modes_of_a_mirror_symmetric_touch() {
    let dir = std::env::temp_dir().join(format!("seqasub-multimodal-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let mut checked = 0;
    for truth in [-0.02, 0.02, 0.035] {
        for seed in [1, 2, 3] {
            let log = dir.join(format!("{truth}-{seed}.jsonl"));
            let o = common::seqasub(&[
                "run",
                "tests/data/multimodal/two_modes.hier",
                "--truth",
                &format!("x={truth}"),
                "--seed",
                &seed.to_string(),
                "--log",
                &log.display().to_string(),
                "--format",
                "json",
            ]);
            assert!(o.status.success(), "{}", common::stderr(&o));
            let report: serde_json::Value = serde_json::from_str(&common::stdout(&o)).expect("a JSON report");
            let touches: Vec<([f64; 3], Option<f64>)> = common::events(&log)
                .iter()
                .filter(|e| e["event"] == "action")
                .map(|e| {
                    let s = &e["trajectory"]["start"];
                    let start = [0, 1, 2].map(|k| s[k].as_f64().expect("a start"));
                    let o = &e["observation"];
                    (
                        start,
                        o["fired"]
                            .as_bool()
                            .unwrap_or(false)
                            .then(|| o["distance"].as_f64())
                            .flatten(),
                    )
                })
                .collect();
            assert!(!touches.is_empty());
            let (mean, std, upper) = exact_posterior(&touches);
            let got = &report["posterior"]["x"];
            let (got_mean, got_std) = (got["mean"].as_f64().expect("mean"), got["std"].as_f64().expect("std"));
            let what = format!(
                "truth {truth}, seed {seed}: seqasub {got_mean:.5} +- {got_std:.5}, exact {mean:.5} +- {std:.5} \
                 ({upper:.2} of the weight above the mirror)"
            );
            eprintln!("{what}");
            // Both modes carry weight in the exact posterior: the check is about keeping them.
            assert!((0.2..0.8).contains(&upper), "{what}");
            assert!((0.9..1.1).contains(&(got_std / std)), "{what}");
            assert!((got_mean - mean).abs() < 0.15 * std, "{what}");
            // And the census sees them.
            assert_eq!(report["modes"], 2, "{what}");
            checked += 1;
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(checked, 9);
}

/// `two_modes_threshold.hier`: after the touches, a task asks for std(x) < 1.5 cm, which the two
/// modes' spread (about 1 cm) passes. The census does not: over three seeds the run reports two
/// modes, the threshold unmet with the census as the reason, and does not call itself localised.
#[test]
fn a_belief_with_two_modes_is_not_localised() {
    for seed in ["1", "2", "3"] {
        let o = common::seqasub(&[
            "run",
            "tests/data/multimodal/two_modes_threshold.hier",
            "--truth",
            "x=0.02",
            "--seed",
            seed,
            "--format",
            "json",
        ]);
        let report: serde_json::Value = serde_json::from_str(&common::stdout(&o)).expect("a JSON report");
        assert_eq!(report["modes"], 2, "seed {seed}: {report}");
        assert!(
            report["posterior"]["x"]["std"].as_f64().expect("std") < 0.015,
            "seed {seed}: {report}"
        );
        assert_eq!(report["thresholds_met"], false, "seed {seed}: {report}");
        assert_eq!(report["succeeded"], false, "seed {seed}: {report}");
        let warnings = report["warnings"].to_string();
        assert!(warnings.contains("2 separated modes over x"), "seed {seed}: {warnings}");
    }
}

/// box_on_table.hier over 200 truths from the prior: the box's yaw and position can be explained
/// by two poses, the second mode a few nats below the first. Every parameter's z-score
/// (`(mean - truth) / std`) must have a std within [0.85, 1.15] (calibrated: neither
/// over-confident nor timid), and no run that reports success may have any parameter more than 5
/// of its std from the truth (a lost mode put the truth 8-14 std away). Runs that report success
/// with the goal more than 1 cm off are counted and printed: the file's threshold, std(bx, by)
/// under 5 mm, lets a calibrated belief be 2-3 std off now and then, and an exact posterior
/// (importance sampling around the run's) gives those runs the same spread.
#[test]
fn box_on_table_is_calibrated_over_200_truths() {
    use seqasub::{Interpreter, RunConfig, RunMetadata, Simulator, draw_truth};
    let tree = match seqasub::load::load(
        &seqasub::files::Disk,
        std::path::Path::new("hierarchies/box_on_table.hier"),
    ) {
        Ok(l) => l.tree,
        Err(e) => panic!("{e}"),
    };
    let runs = 200u64;
    let mut z: Vec<Vec<f64>> = vec![Vec::new(); tree.params.len()];
    let mut far = Vec::new();
    let mut wrong = Vec::new();
    for seed in 1..=runs {
        let truth = draw_truth(&tree, seed);
        // The noise's own stream, as `seqasub run --seed` takes it: the simulator seeds step k's
        // noise with derive_seed(its seed, k), so a raw `seed` would draw step 2's noise from
        // the truth's stream.
        let noise = seqasub::seed::derive_seed(seed, seqasub::seed::STREAM_NOISE);
        let mut backend = Simulator::new(&tree, &truth, noise);
        let config = RunConfig::for_tree(&tree).with_seed(seed).with_truth(truth.clone());
        let report = Interpreter::new(&tree, &mut backend, vec![], config, RunMetadata::default())
            .and_then(Interpreter::run)
            .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        let mut worst: f64 = 0.0;
        for (p, param) in tree.params.iter().enumerate() {
            let e = &report.posterior[&param.name];
            let score = (e.mean - truth[p]) / e.std;
            worst = worst.max(score.abs());
            z[p].push(score);
        }
        if report.succeeded {
            if worst > 5.0 {
                wrong.push((seed, worst));
            }
            if report.goal_error_m.is_some_and(|g| g > 0.01) {
                far.push((seed, report.goal_error_m));
            }
        }
    }
    let spread: Vec<(String, f64)> = tree
        .params
        .iter()
        .enumerate()
        .map(|(p, param)| {
            let n = z[p].len() as f64;
            let mean = z[p].iter().sum::<f64>() / n;
            (
                param.name.clone(),
                (z[p].iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt(),
            )
        })
        .collect();
    eprintln!("z-score std: {spread:?}");
    for (name, std) in &spread {
        assert!((0.85..=1.15).contains(std), "{name}: z-score std {std:.2}");
    }
    eprintln!("runs reporting success with the goal more than 1 cm off: {far:?}");
    assert!(
        wrong.is_empty(),
        "runs reporting success more than 5 std from the truth: {wrong:?}"
    );
}
