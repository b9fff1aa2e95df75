//! `cargo bench --bench run`: the median time of whole simulated runs of every shipped hierarchy
//! (`hierarchies/*.hier`, their meshes attached), the truth at the prior mean, over
//! `SEQASUB_BENCH_REPEATS` seeds (15), release build, rayon's threads (`RAYON_NUM_THREADS`, the
//! machine's cores by default). A plain harness: it prints medians and needs no extra dependency.
//! `SEQASUB_BENCH_FILTER=peg` keeps the files whose name contains `peg`.

use seqasub::backend::sim::Simulator;
use seqasub::seed::{STREAM_NOISE, derive_seed};
use seqasub::{Interpreter, RunConfig, RunMetadata};
use std::time::Instant;

// This bench uses the module's loader only, not its fixtures.
#[allow(dead_code)]
mod common;

fn main() {
    let repeats: usize = std::env::var("SEQASUB_BENCH_REPEATS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(15);
    let filter = std::env::var("SEQASUB_BENCH_FILTER").unwrap_or_default();
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir("hierarchies")
        .expect("the hierarchies directory")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "hier"))
        .filter(|p| p.to_string_lossy().contains(filter.as_str()))
        .collect();
    files.sort();
    for path in &files {
        let file = &*path.to_string_lossy();
        let tree = common::compile_with_meshes(path);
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
