//! `cargo bench --bench kernels`: divan benchmarks of the kernels `seqasub bench` times, on
//! `peg_in_hole.hier`'s `Detect_E` (100 slides from a contact at the prior mean's table top): the
//! predictions, the information gain and the fused selection step of every candidate, one belief
//! update with resampling, and single observations; and on `bracket_6dof.hier`'s `Base_Top` (200
//! downward touches on a mesh in six degrees of freedom), the selection step of issue 18's mesh
//! target (N = 10 000, M = 200) and one touch of the mesh, by seqasub's sweep and by parry's shape
//! cast. Regressions show up as changed medians.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::kernels::Sensor;
use seqasub::kernels::{Segment, Solid, World};
use seqasub::kernels::{gains, predict};

mod common;

use common::{bracket_fixture, fixture};

fn main() {
    divan::main();
}

const PARTICLES: [usize; 2] = [1000, 10000];

#[divan::bench(args = PARTICLES, sample_count = 20)]
fn predict_100_candidates(bencher: divan::Bencher, particles: usize) {
    let f = fixture(particles, None);
    let executed = vec![false; f.candidates.len()];
    bencher.bench(|| predict(&f.tree, &f.belief, &f.candidates, &executed));
}

#[divan::bench(args = PARTICLES, sample_count = 20)]
fn gain_100_candidates(bencher: divan::Bencher, particles: usize) {
    let f = fixture(particles, None);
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
    let f = fixture(particles, None);
    bencher.bench(|| f.step());
}

#[divan::bench(args = PARTICLES, sample_count = 20)]
fn update_and_resample(bencher: divan::Bencher, particles: usize) {
    let f = fixture(particles, None);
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
    let f = fixture(1, None);
    let world = World::new(&f.tree, f.belief.particle(0));
    let segment = f.candidates[0].segment();
    bencher.bench(|| world.observe(f.tree.probe.radius, divan::black_box(&segment)));
}

#[divan::bench(args = PARTICLES, sample_count = 10)]
fn bracket_selection_step_200_candidates(bencher: divan::Bencher, particles: usize) {
    let f = bracket_fixture(particles, 200);
    bencher.bench(|| f.step());
}

/// The bracket's mesh in the first particle's pose, and the first candidate's downward touch.
fn bracket_touch() -> (Solid, Segment, f64) {
    let f = bracket_fixture(1, 200);
    let world = World::new(&f.tree, f.belief.particle(0));
    let mesh = world
        .view()
        .solids
        .iter()
        .find(|s| matches!(s, Solid::Mesh { .. }))
        .cloned()
        .expect("the bracket is in the world");
    (mesh, f.candidates[0].segment(), f.tree.probe.radius)
}

#[divan::bench(sample_count = 50)]
fn touch_the_mesh_by_the_sweep(bencher: divan::Bencher) {
    let (mesh, segment, radius) = bracket_touch();
    assert!(
        mesh.contact(radius, &segment).is_some(),
        "the touch reaches the bracket"
    );
    bencher.bench(|| mesh.contact(radius, divan::black_box(&segment)));
}

#[divan::bench(sample_count = 50)]
fn touch_the_mesh_by_parry(bencher: divan::Bencher) {
    let (mesh, segment, radius) = bracket_touch();
    bencher.bench(|| mesh.contact_parry(radius, divan::black_box(&segment)));
}
