//! `cargo bench --bench run`: the median time of whole simulated runs of the shipped problems
//! (release build, one thread). A plain harness: it prints medians and needs no extra dependency.

use seqasub::backend::sim::Simulator;
use seqasub::seed::{STREAM_NOISE, derive_seed};
use seqasub::{Interpreter, RunConfig, RunMetadata};
use std::time::Instant;

fn main() {
    let repeats: usize = std::env::var("SEQASUB_BENCH_REPEATS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(15);
    for file in [
        "hierarchies/hand_table.hier",
        "hierarchies/peg_in_hole.hier",
        "hierarchies/peg_in_hole_pomdp.hier",
    ] {
        let text = std::fs::read_to_string(file).expect("read");
        let tree = seqasub::compile(&text).expect("compile");
        let mut times = Vec::new();
        let mut actions = 0;
        for seed in 0..repeats as u64 {
            let truth: Vec<f64> = tree.params.iter().map(|p| p.mean).collect();
            let mut backend = Simulator::new(&tree, &truth, derive_seed(seed, STREAM_NOISE));
            let config = RunConfig::for_tree(&tree).with_seed(seed).with_truth(truth);
            let start = Instant::now();
            let report = Interpreter::new(&tree, &mut backend, Vec::new(), config, RunMetadata::new(file, ""))
                .and_then(Interpreter::run)
                .expect("run");
            times.push(start.elapsed().as_secs_f64());
            actions += report.primitive_actions;
        }
        times.sort_by(f64::total_cmp);
        println!(
            "{file}: median {:.1} ms, min {:.1} ms, max {:.1} ms over {repeats} seeds ({:.1} actions per run)",
            times[times.len() / 2] * 1e3,
            times[0] * 1e3,
            times[times.len() - 1] * 1e3,
            actions as f64 / repeats as f64
        );
    }
}
