//! Properties of the belief: weights stay normalised, the effective sample size stays in [1, N],
//! a broader set has a larger entropy, resampling keeps the particle count and equal weights.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::kernels::Belief;

fn tree() -> seqasub::TaskTree {
    let text = std::fs::read_to_string("hierarchies/peg_in_hole.hier").expect("read");
    seqasub::compile(&text).expect("compiles")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: RngSeed::Fixed(1), ..ProptestConfig::default() })]

    #[test]
    fn weights_sum_to_one_and_ess_is_bounded(seed in 0u64..1000, n in 1usize..300, scale in 0.0f64..1e6) {
        let tree = tree();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut belief = Belief::from_prior(&tree, n, &mut rng);
        let log_likelihood: Vec<f64> = (0..n).map(|i| -scale * (belief.particle(i)[0] - 0.8).powi(2)).collect();
        belief.update(&log_likelihood);
        let sum: f64 = belief.weights.iter().sum();
        prop_assert!((sum - 1.0).abs() < 1e-9, "sum {}", sum);
        prop_assert!(belief.weights.iter().all(|w| w.is_finite() && *w >= 0.0));
        let ess = belief.ess();
        prop_assert!((1.0..=n as f64).contains(&ess), "ess {}", ess);
    }

    #[test]
    fn a_broader_set_has_a_larger_entropy(seed in 0u64..1000, factor in 1.05f64..10.0) {
        let tree = tree();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let belief = Belief::from_prior(&tree, 200, &mut rng);
        let mut broader = belief.clone();
        let mean = belief.mean();
        for i in 0..broader.len() {
            for k in 0..broader.dim {
                broader.particles[i * broader.dim + k] = mean[k] + factor * (belief.particle(i)[k] - mean[k]);
            }
        }
        for params in [vec![0], vec![1, 2], vec![0, 1, 2, 3, 4]] {
            prop_assert!(broader.entropy(&params) > belief.entropy(&params));
        }
    }

    #[test]
    fn resampling_keeps_the_count_and_equalises_the_weights(seed in 0u64..1000, n in 1usize..200) {
        let tree = tree();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut belief = Belief::from_prior(&tree, n, &mut rng);
        let log_likelihood: Vec<f64> = (0..n).map(|i| -(i as f64)).collect();
        belief.update(&log_likelihood);
        let parents = belief.resample_systematic(&mut rng);
        prop_assert_eq!(parents.len(), n);
        prop_assert_eq!(belief.particles.len(), n * belief.dim);
        prop_assert!(belief.weights.iter().all(|w| (w - 1.0 / n as f64).abs() < 1e-12));
        prop_assert!(parents.windows(2).all(|p| p[0] <= p[1]), "systematic resampling is ordered");
    }
}

#[test]
fn an_impossible_update_falls_back_to_uniform_weights_not_nan() {
    let tree = tree();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut belief = Belief::from_prior(&tree, 50, &mut rng);
    belief.update(&vec![f64::NEG_INFINITY; 50]);
    assert!(belief.weights.iter().all(|w| (w - 0.02).abs() < 1e-12));
}

#[test]
fn prior_draws_respect_the_truncation_bounds() {
    let tree = tree();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let belief = Belief::from_prior(&tree, 5000, &mut rng);
    for i in 0..belief.len() {
        assert!(belief.in_bounds(belief.particle(i)));
    }
}

/// A uniform prior's particles cover its range evenly (each quarter about a quarter of them,
/// none outside), its mean and spread are the uniform's, and `in [..]` cuts it.
#[test]
fn uniform_priors_are_drawn_uniformly_over_their_range() {
    use rand::SeedableRng;
    let source = std::fs::read_to_string("tests/data/ok/uniform.hier").expect("the file");
    let tree = seqasub::compile(&source).expect("it compiles");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let n = 20_000;
    let belief = seqasub::kernels::Belief::from_prior(&tree, n, &mut rng);
    for (name, lo, hi) in [("z", 0.5, 0.9), ("theta", -10f64.to_radians(), 20f64.to_radians())] {
        let i = tree.param_by_name(name).expect("a parameter");
        let values: Vec<f64> = (0..n).map(|k| belief.particle(k)[i]).collect();
        assert!(
            values.iter().all(|v| (lo..=hi).contains(v)),
            "{name} outside [{lo}, {hi}]"
        );
        let mean = values.iter().sum::<f64>() / n as f64;
        let var = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n as f64;
        let width = hi - lo;
        assert!((mean - 0.5 * (lo + hi)).abs() < 0.01 * width, "{name}: mean {mean}");
        assert!(
            (var.sqrt() - width / 12f64.sqrt()).abs() < 0.01 * width,
            "{name}: std {}",
            var.sqrt()
        );
        for q in 0..4 {
            let (a, b) = (lo + width * q as f64 / 4.0, lo + width * (q + 1) as f64 / 4.0);
            let share = values.iter().filter(|v| (a..b).contains(*v)).count() as f64 / n as f64;
            assert!((share - 0.25).abs() < 0.015, "{name}: quarter {q} holds {share}");
        }
    }
}
