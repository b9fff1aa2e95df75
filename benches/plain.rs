//! `cargo bench --bench plain`: seqasub's fused selection step against a plain kernel that does
//! the same essential work, measured in one run so that their ratio is (issue 18).
//!
//! The plain kernel is what a reviewer could write in an afternoon for `peg_in_hole.hier`'s
//! `Detect_E`: the table of every particle as structure-of-arrays `f64` columns; per candidate (in
//! parallel over candidates, rayon's default threads), a closed-form exit of the slide from the
//! table's top rectangle per particle, then the weighted first and second moments of the task's
//! parameters binned by outcome (one bin per sensor sigma, one for "no event"), and each bin's
//! Gaussian entropy. No windowed posterior, no misfire term, no cost: it is a floor on the work a
//! selection step needs, not a replacement for it (its gains are cruder than seqasub's, whose
//! accuracy `tests/gain_accuracy.rs` checks against the exact reference).
//!
//! Both sides see the same particles (drawn from the prior, seed 1) and the same candidates
//! (`Detect_E`'s headings, sliding from the prior-mean table's centre).

use rayon::prelude::*;

mod common;

use common::{Fixture, fixture};

fn main() {
    // A check that the two do comparable work (not a test of either's accuracy): the plain
    // kernel's best candidate is among seqasub's best.
    let f = fixture(2000, Some(50));
    let ours: Vec<f64> = f.step().iter().map(|g| g.map_or(0.0, |g| g.0)).collect();
    let theirs = plain_step(&plain(&f, detect_e_params(&f)));
    let best = |g: &[f64]| (0..g.len()).max_by(|&a, &b| g[a].total_cmp(&g[b])).unwrap_or(0);
    let (top, at_theirs) = (ours[best(&ours)], ours[best(&theirs)]);
    eprintln!("best gain: seqasub {top:.3} nats; seqasub's gain of the plain kernel's best {at_theirs:.3}");
    assert!(
        at_theirs >= 0.9 * top,
        "the plain kernel ranks differently: {ours:?} against {theirs:?}"
    );
    divan::main();
}

/// The plain kernel's inputs: the table's columns, the task's parameters centred, the headings.
struct Plain<const K: usize> {
    weights: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    half_w: Vec<f64>,
    half_l: Vec<f64>,
    /// The task's parameters, centred on their weighted mean, one column each.
    values: [Vec<f64>; K],
    resolution: [f64; K],
    start: [f64; 2],
    headings: Vec<[f64; 2]>,
    max_length: f64,
    sigma: f64,
}

fn plain<const K: usize>(f: &Fixture, params: [usize; K]) -> Plain<K> {
    let b = &f.belief;
    let n = b.len();
    let column = |name: &str| -> Vec<f64> {
        let p = f.tree.param_by_name(name).expect("parameter");
        (0..n).map(|i| b.particle(i)[p]).collect()
    };
    let values = params.map(|p| {
        let mean: f64 = (0..n).map(|i| b.weights[i] * b.particle(i)[p]).sum();
        (0..n).map(|i| b.particle(i)[p] - mean).collect()
    });
    Plain {
        weights: b.weights.clone(),
        x: column("x"),
        y: column("y"),
        half_w: column("w").iter().map(|w| w / 2.0).collect(),
        half_l: column("l").iter().map(|l| l / 2.0).collect(),
        values,
        resolution: params.map(|p| b.resolution[p]),
        start: [f.candidates[0].start[0], f.candidates[0].start[1]],
        headings: f.candidates.iter().map(|c| [c.direction[0], c.direction[1]]).collect(),
        max_length: f.candidates[0].max_length,
        sigma: f.tree.probe.noise,
    }
}

/// `1/2 ln((2 pi e)^K det(cov + diag(r^2)))` from binned moments `[w, w v (K), w v v^T (K x K)]`.
fn entropy<const K: usize>(m: &[f64], resolution: &[f64; K]) -> f64 {
    let w = m[0];
    let mut c = [[0.0; K]; K];
    for a in 0..K {
        for b in 0..=a {
            let v = m[1 + K + a * K + b] / w - (m[1 + a] / w) * (m[1 + b] / w);
            c[a][b] = v;
        }
        c[a][a] = c[a][a].max(0.0) + resolution[a] * resolution[a];
    }
    let mut log_det = 0.0;
    for a in 0..K {
        for b in 0..=a {
            let mut s = c[a][b];
            for k in 0..b {
                s -= c[a][k] * c[b][k];
            }
            if a == b {
                let d = s.max(1e-300);
                log_det += d.ln();
                c[a][a] = d.sqrt();
            } else {
                c[a][b] = s / c[b][b];
            }
        }
    }
    0.5 * (K as f64 * (2.0 * std::f64::consts::PI * std::f64::consts::E).ln() + log_det)
}

/// Every candidate's gain, the plain way.
fn plain_step<const K: usize>(p: &Plain<K>) -> Vec<f64> {
    let n = p.weights.len();
    let stride = 1 + K + K * K;
    let bins = (p.max_length / p.sigma) as usize + 2;
    let mut all = vec![0.0; stride];
    for i in 0..n {
        accumulate::<K>(&mut all, p, i);
    }
    let prior = entropy::<K>(&all, &p.resolution);
    p.headings
        .par_iter()
        .map_init(
            || vec![0.0; bins * stride],
            |moments, &[dx, dy]| {
                moments.iter_mut().for_each(|m| *m = 0.0);
                let inv = 1.0 / p.sigma;
                for i in 0..n {
                    // Where the slide leaves the rectangle [x +- w/2] x [y +- l/2] (from inside).
                    let tx = if dx > 0.0 {
                        (p.x[i] + p.half_w[i] - p.start[0]) / dx
                    } else if dx < 0.0 {
                        (p.x[i] - p.half_w[i] - p.start[0]) / dx
                    } else {
                        f64::INFINITY
                    };
                    let ty = if dy > 0.0 {
                        (p.y[i] + p.half_l[i] - p.start[1]) / dy
                    } else if dy < 0.0 {
                        (p.y[i] - p.half_l[i] - p.start[1]) / dy
                    } else {
                        f64::INFINITY
                    };
                    let t = tx.min(ty).max(0.0);
                    let bin = if t < p.max_length { (t * inv) as usize } else { bins - 1 };
                    accumulate::<K>(&mut moments[bin * stride..(bin + 1) * stride], p, i);
                }
                let total = all[0];
                let mut expected = 0.0;
                for m in moments.chunks_exact(stride) {
                    if m[0] > 0.0 {
                        expected += m[0] / total * entropy::<K>(m, &p.resolution);
                    }
                }
                prior - expected
            },
        )
        .collect()
}

#[inline(always)]
fn accumulate<const K: usize>(m: &mut [f64], p: &Plain<K>, i: usize) {
    let w = p.weights[i];
    let v: [f64; K] = std::array::from_fn(|a| p.values[a][i]);
    m[0] += w;
    for a in 0..K {
        let wa = w * v[a];
        m[1 + a] += wa;
        for b in 0..=a {
            m[1 + K + a * K + b] += wa * v[b];
        }
    }
}

fn detect_e_params(f: &Fixture) -> [usize; 4] {
    let p = |n: &str| f.tree.param_by_name(n).expect("parameter");
    [p("x"), p("y"), p("w"), p("l")]
}

fn all_params(f: &Fixture) -> [usize; 5] {
    let p = |n: &str| f.tree.param_by_name(n).expect("parameter");
    [p("w"), p("l"), p("x"), p("y"), p("z")]
}

/// The size: N = 100 000 particles, M = 1 000 candidates.
mod n100k_m1000 {
    use super::*;

    #[divan::bench(sample_count = 3)]
    fn seqasub(bencher: divan::Bencher) {
        let f = fixture(100_000, Some(1000));
        bencher.bench(|| f.step());
    }

    /// The plain kernel over `Detect_E`'s four parameters, as seqasub's step.
    #[divan::bench(sample_count = 3)]
    fn plain_4_params(bencher: divan::Bencher) {
        let f = fixture(100_000, Some(1000));
        let p = plain(&f, detect_e_params(&f));
        bencher.bench(|| plain_step(&p));
    }

    /// The plain kernel over all five parameters, as the issue states it.
    #[divan::bench(sample_count = 3)]
    fn plain_5_params(bencher: divan::Bencher) {
        let f = fixture(100_000, Some(1000));
        let p = plain(&f, all_params(&f));
        bencher.bench(|| plain_step(&p));
    }
}

/// A run's size: N = 1 000 particles, M = 100 candidates.
mod n1000_m100 {
    use super::*;

    #[divan::bench(sample_count = 30)]
    fn seqasub(bencher: divan::Bencher) {
        let f = fixture(1000, Some(100));
        bencher.bench(|| f.step());
    }

    #[divan::bench(sample_count = 30)]
    fn plain_4_params(bencher: divan::Bencher) {
        let f = fixture(1000, Some(100));
        let p = plain(&f, detect_e_params(&f));
        bencher.bench(|| plain_step(&p));
    }
}
