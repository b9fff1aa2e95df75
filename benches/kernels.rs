//! `cargo bench --bench kernels`: divan benchmarks of the kernels `seqasub bench` times, on
//! `peg_in_hole.hier`'s `Detect_E` (100 slides from a contact at the prior mean's table top): the
//! predictions, the information gain and the fused selection step of every candidate, one belief
//! update with resampling, and single observations. Regressions show up as changed medians.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::Motion;
use seqasub::kernels::Belief;
use seqasub::kernels::Sensor;
use seqasub::kernels::World;
use seqasub::kernels::draw;
use seqasub::kernels::{gains, predict, score_candidates};
use seqasub::tree::{TaskKind, TaskTree};

fn main() {
    divan::main();
}

struct Fixture {
    tree: TaskTree,
    belief: Belief,
    candidates: Vec<Motion>,
    params: Vec<usize>,
    task: usize,
}

fn fixture(particles: usize) -> Fixture {
    let text = std::fs::read_to_string("hierarchies/peg_in_hole.hier").expect("read the hierarchy");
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
    let params = tree.tasks[task].localizes.clone();
    Fixture {
        tree,
        belief,
        candidates,
        params,
        task,
    }
}

const PARTICLES: [usize; 2] = [1000, 10000];

#[divan::bench(args = PARTICLES, sample_count = 20)]
fn predict_100_candidates(bencher: divan::Bencher, particles: usize) {
    let f = fixture(particles);
    let executed = vec![false; f.candidates.len()];
    bencher.bench(|| predict(&f.tree, &f.belief, &f.candidates, &executed));
}

#[divan::bench(args = PARTICLES, sample_count = 20)]
fn gain_100_candidates(bencher: divan::Bencher, particles: usize) {
    let f = fixture(particles);
    let executed = vec![false; f.candidates.len()];
    let predictions = predict(&f.tree, &f.belief, &f.candidates, &executed);
    bencher.bench(|| {
        gains(
            &f.belief,
            &f.params,
            &f.candidates,
            &executed,
            &predictions,
            f.tree.probe.noise,
            f.tree.probe.miss,
        )
    });
}

#[divan::bench(args = PARTICLES, sample_count = 20)]
fn selection_step_100_candidates(bencher: divan::Bencher, particles: usize) {
    let f = fixture(particles);
    let executed = vec![false; f.candidates.len()];
    let cost = f.tree.tasks[f.task].cost;
    bencher.bench(|| {
        score_candidates(
            &f.tree,
            &f.belief,
            &f.params,
            &f.candidates,
            &executed,
            f.tree.probe.home,
            None,
            cost,
        )
    });
}

#[divan::bench(args = PARTICLES, sample_count = 20)]
fn update_and_resample(bencher: divan::Bencher, particles: usize) {
    let f = fixture(particles);
    let c = f.candidates[0];
    let executed = vec![true; f.candidates.len()];
    let mut only = executed.clone();
    only[0] = false;
    let predictions = predict(&f.tree, &f.belief, &f.candidates, &only);
    let sensor = Sensor::new(&f.tree.probe, c.max_length);
    let log_likelihood: Vec<f64> = predictions[0].iter().map(|p| sensor.log_likelihood(0.4, *p)).collect();
    bencher.bench(|| {
        let mut b = f.belief.clone();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        b.update(&log_likelihood);
        b.resample_systematic(&mut rng)
    });
}

#[divan::bench(sample_count = 50)]
fn observe_one_slide(bencher: divan::Bencher) {
    let f = fixture(1);
    let world = World::new(&f.tree, f.belief.particle(0));
    let segment = f.candidates[0].segment();
    bencher.bench(|| world.observe(f.tree.probe.radius, divan::black_box(&segment)));
}
