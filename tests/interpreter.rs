//! The interpreter through its public surface: a file and a seed in, a run out. Acceptance runs of
//! the paper's two problems, determinism, recovery from an unexplained observation, and the fast
//! information gain against the exact reference.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::backend::sim::Simulator;
use seqasub::backend::{Backend, BackendError, GoalReport, Observation, Trajectory};
use seqasub::kernels::Belief;
use seqasub::kernels::{Segment, World};
use seqasub::kernels::{Sensor, centred_values, information_gain, information_gain_exact};
use seqasub::log::{Event, JsonLines, Observer, Recorder};
use seqasub::seed::{STREAM_NOISE, derive_seed};
use seqasub::tree::{TaskKind, TaskTree};
use seqasub::{Interpreter, RunConfig, RunMetadata, RunReport};

fn load(path: &str) -> TaskTree {
    let text = std::fs::read_to_string(path).expect("read");
    seqasub::compile(&text).unwrap_or_else(|d| panic!("{path}: {d:?}"))
}

fn truth_from_prior(tree: &TaskTree, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, seqasub::seed::STREAM_TRUTH));
    Belief::from_prior(tree, 1, &mut rng).particle(0).to_vec()
}

fn run_with(tree: &TaskTree, seed: u64, truth: Vec<f64>, observers: Vec<&mut dyn Observer>) -> RunReport {
    let mut backend = Simulator::new(tree, &truth, derive_seed(seed, STREAM_NOISE));
    let config = RunConfig::for_tree(tree).with_seed(seed).with_truth(truth);
    Interpreter::new(tree, &mut backend, observers, config, RunMetadata::new("test", ""))
        .and_then(Interpreter::run)
        .expect("run")
}

fn run(tree: &TaskTree, seed: u64) -> RunReport {
    let truth = truth_from_prior(tree, seed);
    run_with(tree, seed, truth, Vec::new())
}

#[test]
fn hand_table_reaches_the_goal_within_a_centimetre_in_every_run() {
    let tree = load("hierarchies/hand_table.hier");
    for seed in 1..=20 {
        let r = run(&tree, seed);
        let error = r.goal_error_m.expect("error");
        assert!(error < 0.01, "seed {seed}: goal error {error}");
        assert_eq!(r.task_order, ["Root", "Detect_Z"]);
    }
}

fn peg_in_hole_acceptance(path: &str) {
    let tree = load(path);
    let mut good = 0;
    let mut actions = 0;
    let mut failures = Vec::new();
    for seed in 1..=20 {
        let r = run(&tree, seed);
        assert_eq!(r.task_order, ["Root", "Detect_Z", "Detect_E"], "seed {seed}");
        let truth = r.truth.as_ref().expect("truth");
        let params_ok = truth
            .iter()
            .all(|(k, t)| t.number().is_some_and(|t| (r.posterior[k].mean - t).abs() < 0.01));
        let goal_ok = r.goal_error_m.expect("error") < 0.01;
        if params_ok && goal_ok {
            good += 1;
        } else {
            failures.push(seed);
        }
        actions += r.primitive_actions;
    }
    assert!(
        good >= 19,
        "{path}: only {good} of 20 runs within 1 cm (failed seeds {failures:?})"
    );
    let mean = actions as f64 / 20.0;
    assert!(mean <= 10.0, "{path}: {mean} primitive actions on average");
}

#[test]
fn peg_in_hole_localises_the_table_in_19_of_20_runs() {
    peg_in_hole_acceptance("hierarchies/peg_in_hole.hier");
}

#[test]
fn peg_in_hole_with_a_pomdp_root_localises_the_table_in_19_of_20_runs() {
    peg_in_hole_acceptance("hierarchies/peg_in_hole_pomdp.hier");
}

#[test]
fn the_greedy_root_prefers_detect_z_by_gain_over_cost() {
    let tree = load("hierarchies/peg_in_hole.hier");
    let mut recorder = Recorder::default();
    run_with(&tree, 3, truth_from_prior(&tree, 3), vec![&mut recorder]);
    let first = recorder.0.iter().find_map(|e| match e {
        Event::Choice {
            task, scores, chosen, ..
        } if task == "Root" => Some((scores.clone(), chosen.clone())),
        _ => None,
    });
    let (scores, chosen) = first.expect("a choice at the root");
    assert_eq!(chosen, "Detect_Z");
    assert_eq!(scores[0].expected_cost, 1.0, "eq. 17");
    assert_eq!(scores[1].expected_cost, 50.5, "eq. 16: (100 + 1) / 2");
    assert!(!scores[1].eligible, "Detect_E waits for Detect_Z's contact");
    // Eq. 15 alone already prefers Detect_Z: Detect_E gains more, but costs 50.5 times as much.
    assert!(scores[1].gain > scores[0].gain, "{scores:?}");
    assert!(
        scores[0].score.expect("a greedy score") > scores[1].gain / scores[1].expected_cost,
        "{scores:?}"
    );
}

#[test]
fn same_file_seed_and_truth_give_identical_logs() {
    let tree = load("hierarchies/peg_in_hole.hier");
    let mut logs = Vec::new();
    for _ in 0..2 {
        let mut bytes = Vec::new();
        {
            let mut log = JsonLines::new(&mut bytes);
            let report = run_with(&tree, 5, truth_from_prior(&tree, 5), vec![&mut log]);
            bytes_push_report(&report);
        }
        logs.push(bytes);
    }
    assert!(!logs[0].is_empty());
    assert_eq!(logs[0], logs[1]);
    let text = String::from_utf8(logs[0].clone()).expect("utf8");
    for line in text.lines() {
        let _: Event = serde_json::from_str(line).expect("every line is an event");
    }
    assert!(text.lines().next().is_some_and(|l| l.contains("\"event\":\"header\"")));
}

fn bytes_push_report(report: &RunReport) {
    assert!(report.primitive_actions > 0);
}

/// A backend that reports a contact where no hypothesis puts one.
struct Liar {
    inner: Simulator,
    lie_at: usize,
}

impl Backend for Liar {
    fn name(&self) -> &str {
        "liar"
    }
    fn execute(&mut self, step: usize, t: &Trajectory) -> Result<Observation, BackendError> {
        let mut o = self.inner.execute(step, t)?;
        if step == self.lie_at {
            o.fired = true;
            o.distance = Some(t.max_length * 0.999);
        }
        Ok(o)
    }
    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        self.inner.reach(target)
    }
}

#[test]
fn an_unexplained_observation_is_reported_and_recovered_from() {
    let tree = load("hierarchies/hand_table.hier");
    let truth = vec![0.7];
    let mut backend = Liar {
        inner: Simulator::new(&tree, &truth, 1),
        lie_at: 1,
    };
    let mut recorder = Recorder::default();
    let config = RunConfig::new(1, 500).expect("a valid config").with_truth(truth);
    let report = Interpreter::new(
        &tree,
        &mut backend,
        vec![&mut recorder],
        config,
        RunMetadata::new("t", ""),
    )
    .and_then(Interpreter::run)
    .expect("the run goes on");
    assert!(report.recoveries >= 1);
    assert!(recorder.0.iter().any(|e| matches!(e, Event::Recovery { step: 1, .. })));
    for e in &recorder.0 {
        if let Event::Action { belief, .. } = e {
            assert!(
                belief.mean.iter().chain(&belief.std).all(|v| v.is_finite()),
                "no NaN after a lie"
            );
            assert!(belief.ess >= 1.0);
        }
    }
    assert!(report.goal.iter().all(|v| v.is_finite()));
}

/// The candidate segments of a lower-level task, with anchored starts at `anchor`.
fn segments(tree: &TaskTree, task: &str, anchor: [f64; 3]) -> Vec<Segment> {
    let id = tree.task_by_name(task).expect("task");
    assert!(matches!(tree.tasks[id].kind, TaskKind::Lower { .. }), "lower");
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mean: Vec<f64> = tree.params.iter().map(|p| p.mean).collect();
    let (drawn, _) = seqasub::kernels::draw(tree, id, &|e| e.eval(&mean), &|_| Some(anchor), &mut rng).expect("sample");
    drawn.into_iter().map(|c| c.segment()).collect()
}

fn compare_gains(tree: &TaskTree, task: &str, belief: &Belief, anchor: [f64; 3]) {
    let id = tree.task_by_name(task).expect("task");
    let params = &tree.tasks[id].localizes;
    let values = centred_values(&belief.weights, &belief.particles, belief.dim, params);
    let resolution: Vec<f64> = params.iter().map(|&p| belief.resolution[p]).collect();
    let worlds: Vec<World> = (0..belief.len())
        .map(|i| World::new(tree, belief.particle(i)))
        .collect();
    let mut largest: f64 = 0.0;
    for (a, s) in segments(tree, task, anchor).iter().enumerate().step_by(7) {
        let predicted: Vec<f64> = worlds.iter().map(|w| w.predict(tree.probe.radius, s)).collect();
        let sensor = Sensor::new(&tree.probe, s.max_length);
        let fast = information_gain(&belief.weights, &values, params.len(), &resolution, &predicted, &sensor);
        let exact = information_gain_exact(&belief.weights, &values, params.len(), &resolution, &predicted, &sensor);
        let tolerance = (0.01 * exact.abs()).max(1e-3);
        assert!(
            (fast - exact).abs() <= tolerance,
            "{task}[{a}]: fast {fast} vs exact {exact}"
        );
        largest = largest.max(exact);
    }
    assert!(
        largest > 0.1,
        "{task}: the comparison is vacuous (largest gain {largest})"
    );
}

#[test]
fn fast_information_gain_is_within_one_percent_of_the_exact_reference() {
    let tree = load("hierarchies/peg_in_hole.hier");
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let mut belief = Belief::from_prior(&tree, 400, &mut rng);
    let contact = [0.02, -0.01, 0.71];
    compare_gains(&tree, "Detect_Z", &belief, contact);
    compare_gains(&tree, "Detect_E", &belief, contact);
    // After a contact, the weights are far from uniform.
    let z = tree.param_by_name("z").expect("z");
    let log_likelihood: Vec<f64> = (0..belief.len())
        .map(|i| -0.5 * ((belief.particle(i)[z] - 0.70) / 0.01).powi(2))
        .collect();
    belief.update(&log_likelihood);
    compare_gains(&tree, "Detect_E", &belief, contact);
    let hand = load("hierarchies/hand_table.hier");
    let belief = Belief::from_prior(&hand, 400, &mut rng);
    compare_gains(&hand, "Detect_Z", &belief, contact);
    // A thousand particles after a sharp height measurement: few carry the weight.
    let mut belief = Belief::from_prior(&tree, 1000, &mut rng);
    let log_likelihood: Vec<f64> = (0..belief.len())
        .map(|i| -0.5 * ((belief.particle(i)[z] - 0.70) / 0.003).powi(2))
        .collect();
    belief.update(&log_likelihood);
    compare_gains(&tree, "Detect_E", &belief, contact);
}

/// Regression: the old `RunOptions::default()` had 0 particles, and a run then "succeeded" with no
/// action. A `RunConfig` cannot hold 0 particles, and a truth of the wrong length is refused
/// before the backend moves.
#[test]
fn a_run_config_is_validated() {
    assert!(matches!(RunConfig::new(1, 0), Err(seqasub::RunError::Config(_))));
    assert!(RunConfig::new(1, seqasub_lang::MAX_PARTICLES as usize + 1).is_err());
    let tree = load("hierarchies/peg_in_hole.hier");
    let mut backend = Simulator::new(&tree, &[0.8, 1.2, 0.0, 0.0, 0.7], 1);
    let mut recorder = Recorder::default();
    let config = RunConfig::new(1, 100).expect("valid").with_truth(vec![0.7]);
    let result = Interpreter::new(&tree, &mut backend, vec![&mut recorder], config, RunMetadata::default())
        .and_then(Interpreter::run);
    match result {
        Err(seqasub::RunError::Config(message)) => assert!(message.contains("1 values"), "{message}"),
        other => panic!("expected a configuration error, got {other:?}"),
    }
    assert!(recorder.0.is_empty(), "nothing ran");
}

/// `after T`: the waiting task is not chosen before `T` has ended, and is chosen once `T` ended,
/// even when `T` failed (a budget of one touch that cannot meet a 1 um threshold).
#[test]
fn a_task_after_another_waits_for_it_to_end_whether_or_not_it_succeeded() {
    let text = std::fs::read_to_string("tests/data/ok/after.hier").expect("read");
    for (source, top_succeeds) in [
        (text.clone(), true),
        (
            text.replace("until std(z) < 2 mm or budget 2", "until std(z) < 0.001 mm or budget 1"),
            false,
        ),
    ] {
        let tree = seqasub::compile(&source).expect("compiles");
        for seed in 1..=5 {
            let mut recorder = Recorder(Vec::new());
            let r = run_with(&tree, seed, truth_from_prior(&tree, seed), vec![&mut recorder]);
            assert_eq!(r.task_order, ["Root", "Top", "Side"], "seed {seed}");
            let first = recorder
                .0
                .iter()
                .find_map(|e| match e {
                    Event::Choice { scores, chosen, .. } => Some((scores.clone(), chosen.clone())),
                    _ => None,
                })
                .expect("a choice");
            assert_eq!(first.1, "Top");
            let side = first.0.iter().find(|s| s.child == "Side").expect("Side scored");
            assert!(!side.eligible, "Side is not eligible before Top ended");
            let top_outcome = recorder.0.iter().find_map(|e| match e {
                Event::TaskLeft { task, succeeded, .. } if task == "Top" => Some(*succeeded),
                _ => None,
            });
            assert_eq!(top_outcome, Some(top_succeeds), "seed {seed}");
        }
    }
}

/// The control of the test above: without `after`, the greedy parent chooses `Side` first in
/// some of the same seeds, so the order there is the clause's doing.
#[test]
fn without_after_the_side_task_may_go_first() {
    let text = std::fs::read_to_string("tests/data/ok/after.hier").expect("read");
    let tree = seqasub::compile(&text.replace("  after Top\n", "")).expect("compiles");
    let side_first = (1..=5)
        .filter(|&seed| run(&tree, seed).task_order == ["Root", "Side", "Top"])
        .count();
    assert!(side_first > 0, "Side never went first without `after`");
}

/// `where`: the prior is truncated to the constraints. Drawn by the belief, it matches rejection
/// sampling written here from the priors alone; every run keeps its estimate inside them and
/// localises the block.
#[test]
fn a_constrained_prior_is_the_truncated_prior_and_runs_stay_inside_it() {
    use rand_distr::{Distribution, Normal};
    let tree = load("tests/data/ok/where.hier");
    let (w, l, x) = (0, 1, 2);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let belief = Belief::from_prior(&tree, 20_000, &mut rng);
    let holds = |p: &[f64]| p[l] > p[w] + 0.01 && p[x] + p[l] / 2.0 <= 0.10;
    assert!((0..belief.len()).all(|i| holds(belief.particle(i))));
    // The reference: independent normal draws, kept where both constraints hold.
    let mut reference = ChaCha8Rng::seed_from_u64(12);
    let (nw, nl, nx) = (
        Normal::new(0.06, 0.01).expect("normal"),
        Normal::new(0.08, 0.01).expect("normal"),
        Normal::new(0.0, 0.02).expect("normal"),
    );
    let kept: Vec<[f64; 3]> = (0..200_000)
        .map(|_| {
            [
                nw.sample(&mut reference),
                nl.sample(&mut reference),
                nx.sample(&mut reference),
            ]
        })
        .filter(|p| holds(p))
        .collect();
    let mean_of = |n: usize, get: &dyn Fn(usize) -> f64| (0..n).map(get).sum::<f64>() / n as f64;
    for k in [w, l, x] {
        let ours = mean_of(belief.len(), &|i| belief.particle(i)[k]);
        let exact = mean_of(kept.len(), &|i| kept[i][k]);
        // The truncation moves w down and l up by about 2.5 mm; 20 000 draws know a mean to 0.1 mm.
        assert!((ours - exact).abs() < 3e-4, "parameter {k}: {ours} against {exact}");
    }
    let prior_l = 0.08;
    assert!(
        mean_of(kept.len(), &|i| kept[i][l]) > prior_l + 0.002,
        "the constraint must matter here"
    );
    let mut localised = 0;
    for seed in 1..=10 {
        let r = run(&tree, seed);
        let mean: Vec<f64> = ["w", "l", "x"].iter().map(|k| r.posterior[*k].mean).collect();
        assert!(
            tree.violated(&mean).is_none(),
            "seed {seed}: the estimate {mean:?} leaves the constraints"
        );
        let truth = r.truth.as_ref().expect("truth");
        if truth
            .iter()
            .all(|(k, t)| t.number().is_some_and(|t| (r.posterior[k].mean - t).abs() < 0.003))
        {
            localised += 1;
        }
    }
    assert!(localised >= 9, "{localised} of 10 runs localised the block to 3 mm");
    // A truth the constraints rule out is a configuration error, naming the constraint.
    let outside = vec![0.07, 0.075, 0.0];
    let mut backend = Simulator::new(&tree, &outside, 1);
    let config = RunConfig::for_tree(&tree).with_seed(1).with_truth(outside);
    let refused = Interpreter::new(&tree, &mut backend, Vec::new(), config, RunMetadata::new("test", ""));
    let why = refused.err().map(|e| e.to_string()).unwrap_or_default();
    assert!(
        why.contains("violates the world's constraint `where l > w + 1 cm`"),
        "{why}"
    );
}

/// The gain counts the information about a discrete parameter: of two touches, one on a plate both
/// kinds share and one where only the block stands, a task that localises `kind` alone chooses
/// the second first, whichever kind is true, and then knows it.
#[test]
fn the_gain_chooses_the_touch_that_tells_the_kinds_apart() {
    let text = r#"
world {
  param kind ~ categorical(block = 0.5, post = 0.5)
  param x ~ normal(0 m, 2 mm)
  box plate { center [x - 5 cm, 0, 0.7 m]  size [6 cm, 6 cm, 2 cm] }
  when kind == block { box body { center [x + 5 cm, 0, 0.72 m]  size [6 cm, 6 cm, 6 cm] } }
  when kind == post { cylinder body { center [x + 12 cm, 0, 0.72 m]  radius 1 cm  height 6 cm } }
  floor at 0 m
}
probe { ball 5 mm  noise 1 mm  home [0, 0, 1 m] }
root task Which {
  localizes kind
  actions 2 {
    start linspace([-5 cm, 0, 0.9 m], [5 cm, 0, 0.9 m])
    move down until contact within 40 cm
  }
  until prob(kind) > 0.99 or budget 2
  goal reach [0, 0, 1 m]
}
"#;
    let tree = seqasub::compile(text).unwrap_or_else(|d| panic!("{d:?}"));
    for (kind, seed) in [(0.0, 1), (1.0, 2)] {
        let mut recorder = Recorder::default();
        let r = run_with(&tree, seed, vec![kind, 0.0], vec![&mut recorder]);
        let first = recorder.0.iter().find_map(|e| match e {
            Event::Action { index, .. } => Some(*index),
            _ => None,
        });
        assert_eq!(
            first,
            Some(1),
            "kind {kind}: the touch over the block's place comes first"
        );
        let estimate = &r.posterior["kind"];
        assert_eq!(
            estimate.mean, kind,
            "kind {kind}: the most probable value is the true one"
        );
        assert!(estimate.std < 0.01, "kind {kind}: {estimate:?}");
    }
}

/// A parent scores a child that localises a discrete parameter by its values' own entropy: the
/// entropy of the belief's probabilities now less that of the child's `prob(kind) > 0.99` (the
/// most probable value at 0.99, the rest even). At the prior of which_object.hier that is
/// H(0.4, 0.35, 0.25) - H(0.99, 0.005, 0.005), within what 1500 prior draws move it.
#[test]
fn a_parent_scores_a_discrete_child_by_its_values_entropy() {
    let path = std::path::Path::new("hierarchies/which_object.hier");
    let tree = seqasub::load::load(&seqasub::files::Disk, path)
        .expect("the file and its mesh")
        .tree;
    let mut recorder = Recorder::default();
    let truth = truth_from_prior(&tree, 4);
    run_with(&tree, 4, truth, vec![&mut recorder]);
    let gain = recorder
        .0
        .iter()
        .find_map(|e| match e {
            Event::Choice { task, scores, .. } if task == "Find" => {
                scores.iter().find(|s| s.child == "Which").map(|s| s.gain)
            }
            _ => None,
        })
        .expect("the root's first choice");
    let h = |p: &[f64]| -> f64 { p.iter().map(|q| -q * q.ln()).sum() };
    let expected = h(&[0.4, 0.35, 0.25]) - h(&[0.99, 0.005, 0.005]);
    assert!((gain - expected).abs() < 0.02, "gain {gain}, expected {expected}");
}
