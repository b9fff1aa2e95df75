//! Random hierarchy *trees*, not only token mutations: random shapes of task trees (any number of
//! roots, children that exist or not, cycles, a task under two parents), random clause mixes
//! (actions and children together, missing `localizes`, POMDP selection, goals anywhere, every
//! start and motion), and anchors on any task, the task itself, its parent or its child. Every
//! file must compile or give sound diagnostics; every tree that compiles must validate, round-trip
//! and run (`common::soundness`). Regression: a root with actions and children, anchored on its own
//! child, panicked in the compiler; token mutations never produced it.

mod common;

use proptest::prelude::*;

#[derive(Clone, Debug)]
struct TaskSpec {
    root: bool,
    children: Vec<usize>,
    actions: Option<(usize, u8, u8)>,
    localizes: Vec<usize>,
    select: u8,
    goal: bool,
    until: Vec<(u8, usize)>,
    cost: u8,
}

fn task() -> impl Strategy<Value = TaskSpec> {
    (
        prop::bool::weighted(0.3),
        prop::collection::vec(0usize..9, 0..4),
        prop::option::weighted(0.6, (0usize..9, 0u8..6, 0u8..4)),
        prop::collection::vec(0usize..4, 0..3),
        0u8..4,
        prop::bool::weighted(0.3),
        prop::collection::vec((0u8..5, 0usize..4), 0..3),
        0u8..6,
    )
        .prop_map(
            |(root, children, actions, localizes, select, goal, until, cost)| TaskSpec {
                root,
                children,
                actions,
                localizes,
                select,
                goal,
                until,
                cost,
            },
        )
}

const PARAMS: [&str; 3] = ["z", "w", "a"];

fn name(i: usize) -> String {
    if i < 8 { format!("T{i}") } else { "Missing".into() }
}

fn param(i: usize) -> &'static str {
    PARAMS.get(i).copied().unwrap_or("nope")
}

fn render(tasks: &[TaskSpec], boxes: usize) -> String {
    let mut s = String::from(
        "world {\n  param z ~ normal(0.65 m, 0.1 m) in [0.3 m, 1 m]\n  param w ~ normal(0.8 m, 0.1 m) in [0.4 m, 1.2 m]\n  param a ~ normal(0 deg, 5 deg)\n",
    );
    for b in 0..boxes {
        s.push_str(&format!(
            "  box b{b} {{ center [{b} * 10 cm, 0, z - 2 cm]  size [w, 1 m, 4 cm]  yaw a }}\n"
        ));
    }
    s.push_str(
        "  floor at 0 m\n}\nprobe { ball 1 cm  noise 2 mm  miss 0.01  home [0, 0, 1.3 m] }\nbelief { particles 40 }\n",
    );
    for (i, t) in tasks.iter().enumerate() {
        s.push_str(&format!("{}task {} {{\n", if t.root { "root " } else { "" }, name(i)));
        if !t.children.is_empty() {
            let names: Vec<String> = t.children.iter().map(|&c| name(c)).collect();
            s.push_str(&format!("  children {}\n", names.join(", ")));
        }
        if let Some((anchor, start, motion)) = t.actions {
            let start = match start {
                0 => format!("at {}.contact", name(anchor)),
                1 => "uniform([-10 cm, -10 cm, 1.2 m], [10 cm, 10 cm, 1.2 m])".into(),
                2 => "linspace([-10 cm, 0, 1.2 m], [10 cm, 0, 1.2 m])".into(),
                3 => "grid([-10 cm, -10 cm, 1.2 m], [10 cm, 10 cm, 1.2 m], [2, 2, 1])".into(),
                4 => format!("at {}.contact", name(i)),
                _ => "linspace([0, 0, 1.2 m], [0, 0, 1.2 m])".into(),
            };
            let motion = match motion {
                0 => "move down until contact within 1.2 m",
                1 => "move heading linspace(0 deg, 360 deg) until release within 1.5 m",
                2 => "move cone(down, 20 deg) until contact within 1.2 m",
                _ => "move heading uniform(0 deg, 90 deg) until contact within 1 m",
            };
            s.push_str(&format!("  actions 4 {{\n    start {start}\n    {motion}\n  }}\n"));
        }
        if !t.localizes.is_empty() {
            let names: Vec<&str> = t.localizes.iter().map(|&p| param(p)).collect();
            s.push_str(&format!("  localizes {}\n", names.join(", ")));
        }
        match t.select {
            1 => s.push_str("  select pomdp(horizon 3)\n"),
            2 => s.push_str("  select greedy\n"),
            _ => {}
        }
        let terms: Vec<String> = t
            .until
            .iter()
            .map(|&(kind, p)| match kind {
                0 => format!("std({}) < 5 mm", param(p)),
                1 => format!("entropy({}) < -3", param(p)),
                2 => format!("p({} +- 1 cm) > 0.9", param(p)),
                3 => "budget 3".into(),
                _ => "gain < 0.01".into(),
            })
            .collect();
        if !terms.is_empty() {
            s.push_str(&format!("  until {}\n", terms.join(" or ")));
        }
        match t.cost {
            1 => s.push_str("  cost path_length\n"),
            2 => s.push_str("  cost time\n"),
            3 => s.push_str("  cost expected_actions\n"),
            4 => s.push_str("  cost constant 2\n"),
            _ => {}
        }
        if t.goal {
            s.push_str("  goal reach [0, 0, z + 10 cm]\n");
        }
        s.push_str("}\n");
    }
    s
}

/// Mostly well-formed trees: each task after the first hangs under an earlier one, so the
/// hierarchy is a tree; tasks with children have no actions, leaves localise a length and end on
/// it; the root (task 0) has the goal. Anchors still name any task, so some anchors are bad.
fn mostly_valid() -> impl Strategy<Value = Vec<TaskSpec>> {
    prop::collection::vec((task(), any::<usize>()), 1..8).prop_map(|specs| {
        let n = specs.len();
        let parents: Vec<Option<usize>> = (0..n).map(|k| (k > 0).then(|| specs[k].1 % k)).collect();
        let mut tasks: Vec<TaskSpec> = specs.into_iter().map(|(t, _)| t).collect();
        for k in 0..n {
            let children: Vec<usize> = (0..n).filter(|&c| parents[c] == Some(k)).collect();
            let t = &mut tasks[k];
            t.root = k == 0;
            t.goal = k == 0;
            if children.is_empty() {
                let (anchor, start, motion) = t.actions.unwrap_or((0, 2, 0));
                t.actions = Some((anchor, if start == 4 { 1 } else { start }, motion));
                let p = t.localizes.first().copied().unwrap_or(0) % 2;
                t.localizes = vec![p];
                t.until.retain(|(kind, _)| *kind != 1);
                for term in &mut t.until {
                    term.1 = p;
                }
                t.select = 0;
            } else {
                t.actions = None;
                t.localizes.clear();
                t.until.retain(|(kind, _)| *kind == 3);
            }
            t.children = children;
        }
        tasks
    })
}

#[test]
fn random_hierarchies_compile_soundly_and_run() {
    use proptest::test_runner::{Config, RngSeed, TestRunner};
    use std::sync::atomic::{AtomicUsize, Ordering};
    let compiled = AtomicUsize::new(0);
    let cases = 160;
    let mut runner = TestRunner::new(Config {
        cases,
        rng_seed: RngSeed::Fixed(1),
        ..Config::default()
    });
    let strategy = (
        prop_oneof![prop::collection::vec(task(), 1..8), mostly_valid()],
        0usize..3,
    );
    let result = runner.run(&strategy, |(tasks, boxes)| {
        let source = render(&tasks, boxes);
        if seqasub::compile(&source).is_ok() {
            compiled.fetch_add(1, Ordering::Relaxed);
        }
        if let Err(problem) = common::soundness::check_source(&source) {
            panic!("{problem}\n--- source\n{source}");
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    // The run half of the property is not vacuous: a good share of the files compile.
    let compiled = compiled.load(Ordering::Relaxed);
    assert!(
        compiled >= cases as usize / 8,
        "only {compiled} of {cases} random files compiled"
    );
}

/// Some random files must compile, or the run half of the property is vacuous.
#[test]
fn the_generator_produces_valid_files_too() {
    let tasks = vec![
        TaskSpec {
            root: true,
            children: vec![1],
            actions: None,
            localizes: vec![],
            select: 0,
            goal: true,
            until: vec![],
            cost: 0,
        },
        TaskSpec {
            root: false,
            children: vec![],
            actions: Some((0, 2, 0)),
            localizes: vec![0],
            select: 0,
            goal: false,
            until: vec![(0, 0)],
            cost: 0,
        },
    ];
    let source = render(&tasks, 1);
    assert!(seqasub::compile(&source).is_ok(), "{source}");
    common::soundness::check_source(&source).expect("sound");
}

/// The written tree names each parameter and task beside its index, reads back to the same tree,
/// and a name that does not match its index is refused; bare indices are read too, and a
/// sampler's points (which index its known quantities, not parameters) stay bare.
#[test]
fn written_trees_name_their_indices_and_names_are_checked() {
    let text = std::fs::read_to_string("tests/data/ok/known_at_start.hier").expect("the file");
    let tree = seqasub::compile(&text).expect("compiles");
    let ron = tree.to_ron().expect("RON");
    assert!(ron.contains(r#"localizes: [(1, "x"), (2, "y")]"#), "{ron}");
    assert!(ron.contains(r#"children: [(1, "Top"), (2, "Sides")]"#), "{ron}");
    assert!(ron.contains(r#"Param((0, "z"))"#), "{ron}");
    assert!(ron.contains(r#"task: (1, "Top")"#), "{ron}");
    assert!(ron.contains(r#"root: (0, "Root")"#), "{ron}");
    assert!(ron.contains("to: ([Param(2)], [Param(3)], [Const(0.76)])"), "{ron}");
    assert_eq!(seqasub::TaskTree::from_ron(&ron).expect("reads back"), tree);
    let json = serde_json::to_string(&tree).expect("JSON");
    assert!(json.contains(r#""localizes":[[1,"x"],[2,"y"]]"#), "{json}");
    assert_eq!(
        serde_json::from_str::<seqasub::TaskTree>(&json).expect("reads back"),
        tree
    );

    let renamed = ron.replacen(r#"localizes: [(1, "x")"#, r#"localizes: [(1, "y")"#, 1);
    let error = seqasub::TaskTree::from_ron(&renamed).expect_err("a wrong name");
    assert!(
        error
            .to_string()
            .contains("parameter 1 is named `y` here, but the tree's parameter 1 is `x`"),
        "{error}"
    );
    let wrong_task = ron.replacen(r#"(1, "Top")"#, r#"(1, "Sides")"#, 1);
    assert!(seqasub::TaskTree::from_ron(&wrong_task).is_err());
    let bare = ron
        .replace(r#"(0, "z")"#, "0")
        .replace(r#"(1, "x")"#, "1")
        .replace(r#"(2, "y")"#, "2");
    assert_eq!(seqasub::TaskTree::from_ron(&bare).expect("bare indices"), tree);
}
