//! Safe motions under uncertainty (docs/language.md#safety): over every shipped hierarchy, at
//! prior and at tail truths, no transfer runs into an object in the simulator's world and no run
//! ends for want of a safe candidate; every motion executed was planned safe, and the log says
//! how many candidates were withheld. A truth the belief has wrongly excluded is the one way to a
//! collision, and the run lists it (`collisions`) and goes on.

mod common;

use common::{hier_files, seqasub, stderr, stdout};
use seqasub::tree::TaskTree;
use seqasub::{Event, Interpreter, Observer, RunConfig, RunMetadata, RunReport, Simulator, TRANSFER_RISK, draw_truth};

/// A shipped file, its meshes attached.
fn load(path: &std::path::Path) -> TaskTree {
    match seqasub::load::load(&seqasub::files::Disk, path) {
        Ok(loaded) => loaded.tree,
        Err(e) => panic!("{e}"),
    }
}

/// The actions' planned risks and withheld counts.
#[derive(Default)]
struct Actions(Vec<(usize, seqasub::Risk, usize)>);

impl Observer for Actions {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        if let Event::Action {
            step, risk, withheld, ..
        } = event
        {
            self.0.push((*step, *risk, *withheld));
        }
        Ok(())
    }
}

/// The tail truths of a tree: each parameter at -3 and +3 prior standard deviations (within its
/// bounds), the others drawn from the prior.
fn tails(tree: &TaskTree) -> Vec<(usize, f64)> {
    let mut out = Vec::new();
    for (p, param) in tree.params.iter().enumerate() {
        for k in [-3.0, 3.0] {
            let v = param.mean + k * param.std;
            if !param.bounds.is_some_and(|(lo, hi)| v < lo || v > hi) {
                out.push((p, v));
            }
        }
    }
    out
}

fn run(tree: &TaskTree, truth: Vec<f64>, seed: u64) -> Result<(RunReport, Actions), String> {
    let noise = seqasub::seed::derive_seed(seed, seqasub::seed::STREAM_NOISE);
    let mut backend = Simulator::new(tree, &truth, noise);
    let config = RunConfig::for_tree(tree).with_seed(seed).with_truth(truth);
    let mut actions = Actions::default();
    let report = Interpreter::new(tree, &mut backend, vec![&mut actions], config, RunMetadata::default())
        .and_then(Interpreter::run)
        .map_err(|e| e.to_string())?;
    Ok((report, actions))
}

/// 20 seeds from the prior and 20 at tail truths (seed `s` at the tail `s` modulo their number)
/// on every shipped file: every run ends, without a collision, with no task ended because no
/// safe candidate was left, and every action it executed was planned within `TRANSFER_RISK`.
#[test]
fn no_shipped_hierarchy_collides_or_runs_out_of_safe_motions() {
    let mut faults = Vec::new();
    let (mut runs, mut withheld) = (0, 0);
    for path in hier_files("hierarchies") {
        let tree = load(&path);
        let tails = tails(&tree);
        for seed in 1..=40u64 {
            let mut truth = draw_truth(&tree, seed);
            let at = if seed > 20 && !tails.is_empty() {
                let (p, v) = tails[seed as usize % tails.len()];
                truth[p] = v;
                format!("{}={v:.4}", tree.params[p].name)
            } else {
                "a prior truth".to_string()
            };
            let name = format!("{} seed {seed} ({at})", path.display());
            runs += 1;
            let (report, actions) = match run(&tree, truth, seed) {
                Ok(r) => r,
                Err(e) => {
                    faults.push(format!("{name}: the run failed: {e}"));
                    continue;
                }
            };
            if !report.collisions.is_empty() {
                faults.push(format!("{name}: collisions {:?}", report.collisions));
            }
            for t in &report.tasks {
                if t.reason.contains("no safe candidate") {
                    faults.push(format!("{name}: task {} ended: {}", t.task, t.reason));
                }
            }
            for (step, risk, n) in &actions.0 {
                withheld += n;
                if !risk.is_safe() {
                    faults.push(format!("{name}: step {step} was planned at risk {risk:?}"));
                }
            }
        }
    }
    eprintln!("{runs} runs, {withheld} candidates withheld over their steps");
    assert!(faults.is_empty(), "{faults:#?}");
    const { assert!(TRANSFER_RISK <= 1e-3) };
    // The shipped files do put starts where the box may be (anywhere.hier's grid).
    assert!(withheld > 0);
}

/// The baselines are held to the same safety as SeqASUB: on `anywhere.hier` (a box anywhere
/// within 8 cm, in any yaw) the random policy and dual-execution pick among the safe candidates
/// only (its starts on a fixed grid lie inside the box in some of the belief's worlds, and
/// without the safety check 8 of random's first 8 seeds ran into the box), and pomdp-qmdp does on
/// hand_table.hier: no collision, and every executed action's start and transfer risk within
/// `TRANSFER_RISK` in the log.
#[test]
fn every_policy_is_held_to_the_safe_candidates() {
    let dir = std::env::temp_dir().join(format!("seqasub-policies-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    // pomdp-qmdp cannot run on anywhere.hier (its slides start at a contact): hand_table.hier,
    // the paper's problem for it, where it starts its macro actions from the table it touched.
    let runs = [
        ("random", "hierarchies/anywhere.hier", 1..=8u64),
        ("dual-execution", "hierarchies/anywhere.hier", 1..=8),
        ("pomdp-qmdp", "hierarchies/hand_table.hier", 1..=4),
    ];
    for (policy, file, seeds) in runs {
        for seed in seeds {
            let log = dir
                .join(format!("{policy}-{seed}.jsonl"))
                .to_string_lossy()
                .into_owned();
            let o = seqasub(&[
                "run",
                file,
                "--policy",
                policy,
                "--seed",
                &seed.to_string(),
                "--format",
                "json",
                "--log",
                &log,
            ]);
            assert!(o.status.success(), "{policy} seed {seed}: {}", stderr(&o));
            let report: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("a JSON report");
            assert_eq!(
                report["collisions"],
                serde_json::json!([]),
                "{policy} seed {seed}: {report}"
            );
            let mut actions = 0;
            for e in common::events(&log) {
                if e["event"] == "action" {
                    actions += 1;
                    let risk = &e["risk"];
                    let start = risk["start"].as_f64().expect("a start risk");
                    let transfer = risk["transfer"].as_f64().expect("a transfer risk");
                    assert!(
                        start <= 1e-3 && transfer <= 1e-3,
                        "{policy} seed {seed}: step {} executed with risk {risk}",
                        e["step"]
                    );
                }
            }
            assert!(actions > 0, "{policy} seed {seed}: no action");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A truth that no particle holds (the box 10 cm from where a 1 mm prior puts it, in the
/// straight transfer's way): the run lists the collision, with its step, leg and place, warns of
/// it, logs it with the action, and goes on.
#[test]
fn a_collision_is_listed_and_the_run_goes_on() {
    let dir = std::env::temp_dir().join(format!("seqasub-safety-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let file = dir.join("wrong.hier");
    std::fs::write(
        &file,
        r#"
world {
  param x ~ normal(0 m, 1 mm)
  box table { center [0, 0, 0.73 m]  size [1 m, 1 m, 4 cm] }
  box wall { center [x, 0, 0.85 m]  size [4 cm, 40 cm, 20 cm] }
  floor at 0 m
}
probe { ball 5 mm  noise 1 mm  home [-0.3 m, 0, 0.8 m] }
root task Root { children Touch  goal reach [x, 0, 1.0 m] }
task Touch {
  localizes x
  actions 1 { start at [0.3 m, 0, 0.8 m]  move [-1, 0, 0] until contact within 40 cm }
  until budget 1
}
"#,
    )
    .expect("the file");
    let log = dir.join("wrong.jsonl");
    let (file_s, log_s) = (file.to_string_lossy().to_string(), log.to_string_lossy().to_string());
    // Where the planner believes the wall is (x = 0), a straight transfer from the home would
    // cross it: the plan lifts over it. The truth has it at x = 0.3 m, under the descent to the
    // start, which runs into its top (0.95 m): the simulator counts a contact deeper than its
    // tolerance (min(3 noise, radius / 2), 2.5 mm here), with the ball's centre 2.5 mm above it.
    let o = seqasub(&[
        "run", &file_s, "--truth", "x=0.3", "--seed", "1", "--format", "json", "--log", &log_s,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("a JSON report");
    let collisions = report["collisions"].as_array().expect("collisions");
    assert_eq!(collisions.len(), 1, "{report}");
    assert_eq!(collisions[0]["step"], 1);
    assert_eq!(collisions[0]["leg"], "descent", "{report}");
    let at: Vec<f64> = collisions[0]["at"]
        .as_array()
        .expect("a point")
        .iter()
        .filter_map(|c| c.as_f64())
        .collect();
    assert!((at[0] - 0.3).abs() < 1e-9 && (at[2] - 0.9525).abs() < 1e-4, "{at:?}");
    assert_eq!(report["primitive_actions"], 1, "the run went on: {report}");
    let warnings = report["warnings"].as_array().expect("warnings");
    assert!(
        warnings.iter().any(|w| w
            .as_str()
            .is_some_and(|w| w.starts_with("step 1: the descent") && w.contains("ran into an object"))),
        "{warnings:?}"
    );
    let events = common::events(&log);
    let action = events.iter().find(|e| e["event"] == "action").expect("an action");
    assert_eq!(action["observation"]["collision"]["leg"], "descent", "{action}");
    // The narration says so.
    let o = seqasub(&["run", &file_s, "--truth", "x=0.3", "--seed", "1"]);
    assert!(
        stdout(&o).contains("COLLISION: the descent ran into an object"),
        "{}",
        stdout(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
