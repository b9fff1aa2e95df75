//! The benches' shared fixture: `peg_in_hole.hier`'s `Detect_E` (slides from a contact at the
//! prior mean's table top) over particles drawn from the prior, seed 1.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::Motion;
use seqasub::kernels::{Belief, draw};
use seqasub::tree::{TaskKind, TaskTree};

pub struct Fixture {
    pub tree: TaskTree,
    pub belief: Belief,
    pub candidates: Vec<Motion>,
    pub params: Vec<usize>,
    pub task: usize,
}

/// `particles` from the prior and `Detect_E`'s candidates, `actions` of them (`None`: the file's
/// 100).
pub fn fixture(particles: usize, actions: Option<usize>) -> Fixture {
    let text = std::fs::read_to_string("hierarchies/peg_in_hole.hier").expect("read the hierarchy");
    let text = match actions {
        Some(m) => text.replace("actions 100 {", &format!("actions {m} {{")),
        None => text,
    };
    let tree = seqasub::compile(&text).expect("compile");
    let task = tree.task_by_name("Detect_E").expect("Detect_E");
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let belief = Belief::from_prior(&tree, particles, &mut rng);
    assert!(
        matches!(tree.tasks[task].kind, TaskKind::Lower { .. }),
        "Detect_E is a lower-level task"
    );
    // Detect_E starts where Detect_Z touched: on the prior-mean table top.
    let z = tree.params[tree.param_by_name("z").expect("z")].mean;
    let touched = [0.0, 0.0, z + tree.probe.radius];
    let (candidates, _) = draw(&tree, task, &|e| belief.estimate(e), &|_| Some(touched), &mut rng).expect("candidates");
    if let Some(m) = actions {
        assert_eq!(candidates.len(), m, "Detect_E's candidates");
    }
    let params = tree.tasks[task].localizes.clone();
    Fixture {
        tree,
        belief,
        candidates,
        params,
        task,
    }
}
