//! The benches' shared fixtures, over particles drawn from the prior, seed 1:
//! `peg_in_hole.hier`'s `Detect_E` (slides from a contact at the prior mean's table top), and
//! `bracket_6dof.hier`'s `Base_Top` (downward touches on a mesh posed in six degrees of freedom).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::Motion;
use seqasub::kernels::{Belief, draw, score_candidates};
use seqasub::tree::{TaskKind, TaskTree};

pub struct Fixture {
    pub tree: TaskTree,
    pub belief: Belief,
    pub candidates: Vec<Motion>,
    pub params: Vec<usize>,
    pub task: usize,
}

impl Fixture {
    /// The fixture of `task`'s candidates, which localise its parameters.
    fn of(tree: TaskTree, task: usize, belief: Belief, candidates: Vec<Motion>) -> Fixture {
        let params = tree.tasks[task].localizes.clone();
        Fixture {
            tree,
            belief,
            candidates,
            params,
            task,
        }
    }

    /// The fused selection step (prediction, gain and expected cost of every candidate, none
    /// executed yet), from the probe's home.
    pub fn step(&self) -> Vec<Option<(f64, f64)>> {
        let executed = vec![false; self.candidates.len()];
        score_candidates(
            &self.tree,
            &self.belief,
            &self.params,
            &self.candidates,
            &executed,
            self.tree.probe.home,
            None,
            self.tree.tasks[self.task].cost,
        )
    }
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
    Fixture::of(tree, task, belief, candidates)
}

/// `particles` from `bracket_6dof.hier`'s prior, with its mesh read, and `Base_Top`'s candidates,
/// `actions` of them drawn from its sampler (as `seqasub bench --actions` does).
// `benches/plain.rs` shares this module but times the peg-in-hole fixture only.
#[allow(dead_code)]
pub fn bracket_fixture(particles: usize, actions: usize) -> Fixture {
    let mut tree = compile_with_meshes(std::path::Path::new("hierarchies/bracket_6dof.hier"));
    let task = tree.task_by_name("Base_Top").expect("Base_Top");
    // Its first sampler alone, drawn `actions` times.
    match &mut tree.tasks[task].kind {
        TaskKind::Lower { samplers, .. } => {
            samplers.truncate(1);
            samplers.first_mut().expect("Base_Top has a sampler").count = actions;
        }
        TaskKind::Higher { .. } => panic!("Base_Top is a lower-level task"),
    }
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let belief = Belief::from_prior(&tree, particles, &mut rng);
    let (candidates, _) = draw(&tree, task, &|e| belief.estimate(e), &|_| None, &mut rng).expect("candidates");
    assert_eq!(candidates.len(), actions, "Base_Top's candidates");
    Fixture::of(tree, task, belief, candidates)
}

/// The hierarchy at `path`, compiled, with its meshes read from beside it.
// Not used by `benches/plain.rs`.
#[allow(dead_code)]
pub fn compile_with_meshes(path: &std::path::Path) -> TaskTree {
    match seqasub::load::load(&seqasub::files::Disk, path) {
        Ok(loaded) => loaded.tree,
        Err(e) => panic!("{e}"),
    }
}
