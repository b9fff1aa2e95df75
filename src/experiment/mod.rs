//! `seqasub experiment`: many simulated runs of one file under several policies, written as CSV,
//! a summary table and SVG figures (the paper's Section IV). `docs/experiments.md` is the user's
//! description of every file and column.
//!
//! Run `k` (1-based) of an experiment with seed `s` uses the run seed `run_seed(s, k)`: its truth,
//! its particles, its sampled action sets and its sensor noise all come from that seed, exactly as
//! `seqasub run FILE --seed <run seed> --policy P` would draw them, so every policy faces the same
//! truths and `runs.csv`'s `seed` column reproduces any run on its own. Runs are independent, so
//! the results do not depend on `--jobs`; a shard `i/n` runs a contiguous slice of the runs, and
//! merging the shards' rows (sorted by policy and run) gives the unsharded rows. Every output
//! file is rendered from the rows alone (`Results::write`), so merged and unsharded outputs are
//! byte-identical.

pub mod across;
mod figures;
mod index;
mod stats;
mod svg;

use crate::backend::sim::Simulator;
use crate::interp::{Interpreter, Policy, RunConfig, RunMetadata, draw_truth};
use crate::log::{Event, Observer};
use crate::seed::{STREAM_NOISE, derive_seed};
use seqasub_lang::tree::{TaskTree, Termination};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// Version of the experiment directory's layout (`manifest.json`).
pub const EXPERIMENT_VERSION: u32 = 2;
/// The stream of an experiment's seed from which run `k`'s seed is derived.
const STREAM_RUNS: u64 = 0x5eed_0000;

/// The seed of run `k` (1-based) of an experiment with seed `seed`.
pub fn run_seed(seed: u64, run: usize) -> u64 {
    derive_seed(seed, STREAM_RUNS + run as u64)
}

/// What an experiment runs; kept in `manifest.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub version: u32,
    pub file: String,
    pub file_hash: String,
    /// The hierarchy file's text (figures need the tree; `merge` recompiles it).
    pub source: String,
    pub policies: Vec<Policy>,
    pub runs: usize,
    pub seed: u64,
    pub particles: usize,
    /// The cap on primitive actions per run (`--budget`), if any.
    pub budget: Option<usize>,
    /// A run succeeds when its goal error is at most this (m).
    pub tolerance_m: f64,
    /// Whether planning times were measured (`--no-timing` writes zeros).
    pub timing: bool,
    /// `[i, n]`: this directory holds shard `i` of `n` (1-based); absent for a whole experiment.
    pub shard: Option<[usize; 2]>,
}

impl Manifest {
    /// The runs (1-based) of this manifest's shard.
    pub fn run_range(&self) -> std::ops::Range<usize> {
        match self.shard {
            Some([i, n]) => shard_range(self.runs, i, n),
            None => 1..self.runs + 1,
        }
    }
}

/// Runs `[from, to)` of shard `i` of `n` (1-based) of `runs` runs: contiguous, sizes differing by
/// at most one.
pub fn shard_range(runs: usize, i: usize, n: usize) -> std::ops::Range<usize> {
    let from = (i - 1) * runs / n;
    let to = i * runs / n;
    from + 1..to + 1
}

#[derive(Clone, Debug, PartialEq)]
pub struct RunRow {
    pub policy: Policy,
    pub run: usize,
    pub seed: u64,
    pub primitive_actions: usize,
    /// The actions' costs plus the goal motion's (`RunReport::goal_cost`).
    pub total_cost: f64,
    pub goal_error_m: f64,
    /// The goal error is at most the manifest's tolerance.
    pub succeeded: bool,
    pub plan_time_s: f64,
    /// The run called itself localised (`RunReport::succeeded`: every threshold met, consistent);
    /// with `succeeded` false, a confident wrong answer.
    pub localised: bool,
    /// Contacts that were not a guard's (`RunReport::collisions`).
    pub collisions: usize,
}

impl RunRow {
    /// The run reported success with the goal farther than the tolerance from the truth's.
    pub fn confidently_wrong(&self) -> bool {
        self.localised && !self.succeeded
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct StepRow {
    pub policy: Policy,
    pub run: usize,
    pub seed: u64,
    pub step: usize,
    pub task: String,
    pub cost: f64,
    pub entropy: f64,
    pub uncertainty_reduction: f64,
    pub probe: [f64; 3],
}

/// One parameter's truth and estimate after one step.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamRow {
    pub policy: Policy,
    pub run: usize,
    pub seed: u64,
    pub step: usize,
    pub param: String,
    pub truth: f64,
    pub mean: f64,
    pub std: f64,
}

/// A few hypotheses of the first run of every policy, at the start and after every subtask.
#[derive(Clone, Debug, PartialEq)]
pub struct HypothesisRow {
    pub policy: Policy,
    pub run: usize,
    pub stage: usize,
    pub label: String,
    pub step: usize,
    pub particle: usize,
    pub values: Vec<f64>,
}

/// Everything an experiment directory holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Results {
    pub manifest: Manifest,
    pub runs: Vec<RunRow>,
    pub steps: Vec<StepRow>,
    pub params: Vec<ParamRow>,
    pub hypotheses: Vec<HypothesisRow>,
}

/// One failed run: which, and why.
#[derive(Debug)]
pub struct RunFailure {
    pub policy: Policy,
    pub run: usize,
    pub seed: u64,
    pub message: String,
}

/// Every parameter's target spread: the smallest any task's term asks of it
/// (`Termination::target_spread`: a `std` threshold, half a `p(... +- tol)` tolerance, a share of
/// a `std(EXPR)` threshold); its prior standard deviation if none does.
pub fn target_std(tree: &TaskTree) -> Vec<f64> {
    let mut target: Vec<f64> = tree.params.iter().map(|p| p.std).collect();
    let means: Vec<f64> = tree.params.iter().map(|p| p.mean).collect();
    for t in &tree.tasks {
        for term in t.until.iter().flat_map(Termination::leaves) {
            for p in 0..target.len() {
                if let Some(spread) = term.target_spread(p, &means) {
                    target[p] = target[p].min(spread);
                }
            }
        }
    }
    target
}

/// Relative uncertainty reduction: over the parameters, the mean of
/// `(H0_p - Ht_p) / (H0_p - H*_p)` clipped to [0, 1], with `H_p` the Gaussian entropy of parameter
/// `p`'s marginal, `1/2 ln(2 pi e (std^2 + r^2))` (`r` the entropy resolution), at the prior (`0`),
/// now (`t`) and at its target spread (`*`, `target_std`). It is 0 at the prior and 1 exactly when
/// every parameter is as certain as the file asks; a parameter localised beyond its target
/// cannot make up for another that is not. A parameter whose target is not below its prior
/// spread counts as 1.
pub fn relative_reduction(prior: &[f64], now: &[f64], target: &[f64], resolution: &[f64]) -> f64 {
    let h = |s: f64, r: f64| 0.5 * (s * s + r * r).ln();
    let d = prior.len();
    if d == 0 {
        return 0.0;
    }
    let mut sum = 0.0;
    for p in 0..d {
        let (h0, ht, hs) = (
            h(prior[p], resolution[p]),
            h(now[p], resolution[p]),
            h(target[p], resolution[p]),
        );
        sum += if h0 - hs <= 0.0 {
            1.0
        } else {
            ((h0 - ht) / (h0 - hs)).clamp(0.0, 1.0)
        };
    }
    sum / d as f64
}

/// Collects one run's rows from its events.
struct Collector<'t> {
    tree: &'t TaskTree,
    policy: Policy,
    run: usize,
    seed: u64,
    truth: Vec<f64>,
    target: Vec<f64>,
    resolution: Vec<f64>,
    prior_std: Vec<f64>,
    steps: Vec<StepRow>,
    params: Vec<ParamRow>,
}

impl Collector<'_> {
    fn belief(&mut self, step: usize, task: &str, cost: f64, summary: &crate::log::BeliefSummary, probe: [f64; 3]) {
        self.steps.push(StepRow {
            policy: self.policy,
            run: self.run,
            seed: self.seed,
            step,
            task: task.to_string(),
            cost,
            entropy: summary.entropy,
            uncertainty_reduction: relative_reduction(&self.prior_std, &summary.std, &self.target, &self.resolution),
            probe,
        });
        for (i, p) in self.tree.params.iter().enumerate() {
            // A discrete parameter's row is its most probable value's index and the probability
            // that it is not that value (as a report's `Estimate` has them).
            let (mean, std) = match summary.probabilities.get(i).filter(|q| !q.is_empty()) {
                Some(q) => {
                    let e = crate::interp::Estimate::discrete(q.iter().map(|&q| (String::new(), q)).collect());
                    (e.mean, e.std)
                }
                None => (summary.mean[i], summary.std[i]),
            };
            self.params.push(ParamRow {
                policy: self.policy,
                run: self.run,
                seed: self.seed,
                step,
                param: p.name.clone(),
                truth: self.truth[i],
                mean,
                std,
            });
        }
    }
}

impl Observer for Collector<'_> {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        match event {
            Event::Header { prior, .. } => {
                self.prior_std = prior.std.clone();
                let home = self.tree.probe.home;
                self.belief(0, "prior", 0.0, prior, home);
            }
            Event::Action {
                step,
                task,
                observation,
                cost,
                belief,
                ..
            } => self.belief(*step, task, *cost, belief, observation.end),
            _ => {}
        }
        Ok(())
    }
}

/// What to run.
#[derive(Clone, Debug)]
pub struct Plan {
    pub file: String,
    pub source: String,
    pub policies: Vec<Policy>,
    pub runs: usize,
    pub seed: u64,
    pub particles: Option<usize>,
    pub budget: Option<usize>,
    pub tolerance_m: f64,
    pub timing: bool,
    pub shard: Option<[usize; 2]>,
}

/// One run of one policy.
fn run_one(tree: &TaskTree, manifest: &Manifest, policy: Policy, run: usize) -> Result<Results, RunFailure> {
    let seed = run_seed(manifest.seed, run);
    let truth = draw_truth(tree, seed);
    let mut sim = Simulator::new(tree, &truth, derive_seed(seed, STREAM_NOISE));
    let mut collector = Collector {
        tree,
        policy,
        run,
        seed,
        truth: truth.clone(),
        target: target_std(tree),
        resolution: crate::belief::resolution(tree),
        prior_std: Vec::new(),
        steps: Vec::new(),
        params: Vec::new(),
    };
    let failure = |message: String| RunFailure {
        policy,
        run,
        seed,
        message,
    };
    let mut config = RunConfig::new(seed, manifest.particles)
        .map_err(|e| failure(e.to_string()))?
        .with_truth(truth)
        .with_policy(policy)
        .with_snapshots(run == 1);
    if let Some(budget) = manifest.budget {
        config = config.with_max_actions(budget);
    }
    let metadata = RunMetadata {
        file: manifest.file.clone(),
        file_hash: manifest.file_hash.clone(),
        source: manifest.source.clone(),
        overrides: Default::default(),
    };
    let report = Interpreter::new(tree, &mut sim, vec![&mut collector], config, metadata)
        .and_then(Interpreter::run)
        .map_err(|e| failure(e.to_string()))?;
    let mut hypotheses = Vec::new();
    for (stage, snapshot) in report.snapshots.iter().enumerate() {
        for (particle, values) in snapshot.particles.iter().enumerate() {
            hypotheses.push(HypothesisRow {
                policy,
                run,
                stage,
                label: snapshot.label.clone(),
                step: snapshot.step,
                particle,
                values: values.clone(),
            });
        }
    }
    let row = RunRow {
        policy,
        run,
        seed,
        primitive_actions: report.primitive_actions,
        total_cost: report.total_cost + report.goal_cost,
        goal_error_m: report.goal_error_m.unwrap_or(f64::NAN),
        succeeded: report.goal_error_m.is_some_and(|e| e <= manifest.tolerance_m),
        plan_time_s: if manifest.timing { report.plan_time_s } else { 0.0 },
        localised: report.succeeded,
        collisions: report.collisions.len(),
    };
    Ok(Results {
        manifest: manifest.clone(),
        runs: vec![row],
        steps: collector.steps,
        params: collector.params,
        hypotheses,
    })
}

/// Run an experiment (or one shard of it) on `jobs` threads. `progress` is called after every
/// finished run with the number finished and the total. Runs that fail are returned beside the
/// rows of those that did not.
pub fn run(
    tree: &TaskTree,
    plan: &Plan,
    jobs: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(Results, Vec<RunFailure>), String> {
    use rayon::prelude::*;
    for p in &plan.policies {
        p.check(tree)?;
    }
    let manifest = Manifest {
        version: EXPERIMENT_VERSION,
        file: plan.file.clone(),
        file_hash: crate::log::fingerprint(&plan.source),
        source: plan.source.clone(),
        policies: plan.policies.clone(),
        runs: plan.runs,
        seed: plan.seed,
        particles: plan.particles.unwrap_or(tree.belief.particles),
        budget: plan.budget,
        tolerance_m: plan.tolerance_m,
        timing: plan.timing,
        shard: plan.shard,
    };
    let work: Vec<(Policy, usize)> = manifest
        .run_range()
        .flat_map(|k| plan.policies.iter().map(move |p| (*p, k)))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| format!("cannot start {jobs} threads: {e}"))?;
    let finished = std::sync::atomic::AtomicUsize::new(0);
    let outcomes: Vec<Result<Results, RunFailure>> = pool.install(|| {
        work.par_iter()
            .map(|&(policy, k)| {
                let out = run_one(tree, &manifest, policy, k);
                let done = finished.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                progress(done, work.len());
                out
            })
            .collect()
    });
    let mut parts = Vec::new();
    let mut failures = Vec::new();
    for o in outcomes {
        match o {
            Ok(r) => parts.push(r),
            Err(f) => failures.push(f),
        }
    }
    Ok((Results::combine(manifest, parts), failures))
}

impl Results {
    /// Rows of many parts in the canonical order: by policy (the manifest's order), then run.
    fn combine(manifest: Manifest, parts: Vec<Results>) -> Results {
        let rank = |p: Policy| manifest.policies.iter().position(|q| *q == p).unwrap_or(usize::MAX);
        let mut all = Results {
            manifest: manifest.clone(),
            runs: Vec::new(),
            steps: Vec::new(),
            params: Vec::new(),
            hypotheses: Vec::new(),
        };
        for part in parts {
            all.runs.extend(part.runs);
            all.steps.extend(part.steps);
            all.params.extend(part.params);
            all.hypotheses.extend(part.hypotheses);
        }
        // Stable sorts: within one policy and run the rows keep their order.
        all.runs.sort_by_key(|r| (rank(r.policy), r.run));
        all.steps.sort_by_key(|r| (rank(r.policy), r.run));
        all.params.sort_by_key(|r| (rank(r.policy), r.run));
        all.hypotheses.sort_by_key(|r| (rank(r.policy), r.run));
        all
    }

    /// The files that hold the rows (the manifest and the CSV files): what [`Results::read`]
    /// reads back, and all a shard needs to send for [`merge`].
    pub fn data_files(&self, tree: &TaskTree) -> Result<Vec<(&'static str, String)>, String> {
        Ok(vec![
            (
                "manifest.json",
                serde_json::to_string_pretty(&self.manifest).map_err(|e| e.to_string())? + "\n",
            ),
            ("runs.csv", self.runs_csv()),
            ("steps.csv", self.steps_csv()),
            ("params.csv", self.params_csv()),
            ("hypotheses.csv", self.hypotheses_csv(tree)),
        ])
    }

    /// Every file of the experiment directory, by name, in the order they are listed (the
    /// library writes nothing: the front ends do).
    pub fn files(&self, tree: &TaskTree) -> Result<Vec<(&'static str, String)>, String> {
        let mut files = self.data_files(tree)?;
        files.push(("summary.md", self.summary(tree)));
        let figures = figures::all(self, tree);
        files.push((
            "index.html",
            index::page(
                &format!("Experiment: {}", self.manifest.file),
                &self.summary(tree),
                &figures,
            ),
        ));
        files.extend(figures);
        Ok(files)
    }

    pub fn runs_csv(&self) -> String {
        let mut s = String::from(
            "policy,run,seed,primitive_actions,total_cost,goal_error_m,succeeded,plan_time_s,localised,collisions\n",
        );
        for r in &self.runs {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{},{}",
                r.policy,
                r.run,
                r.seed,
                r.primitive_actions,
                r.total_cost,
                r.goal_error_m,
                r.succeeded,
                r.plan_time_s,
                r.localised,
                r.collisions
            );
        }
        s
    }

    pub fn steps_csv(&self) -> String {
        let mut s =
            String::from("policy,run,seed,step,task,cost,entropy,uncertainty_reduction,probe_x,probe_y,probe_z\n");
        for r in &self.steps {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{},{},{}",
                r.policy,
                r.run,
                r.seed,
                r.step,
                r.task,
                r.cost,
                r.entropy,
                r.uncertainty_reduction,
                r.probe[0],
                r.probe[1],
                r.probe[2]
            );
        }
        s
    }

    pub fn params_csv(&self) -> String {
        let mut s = String::from("policy,run,seed,step,param,truth,mean,std\n");
        for r in &self.params {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{}",
                r.policy, r.run, r.seed, r.step, r.param, r.truth, r.mean, r.std
            );
        }
        s
    }

    pub fn hypotheses_csv(&self, tree: &TaskTree) -> String {
        let mut s = String::from("policy,run,stage,label,step,particle");
        for p in &tree.params {
            let _ = write!(s, ",{}", p.name);
        }
        s.push('\n');
        for r in &self.hypotheses {
            let _ = write!(
                s,
                "{},{},{},{},{},{}",
                r.policy, r.run, r.stage, r.label, r.step, r.particle
            );
            for v in &r.values {
                let _ = write!(s, ",{v}");
            }
            s.push('\n');
        }
        s
    }

    /// The summary table (Markdown): per policy, means with 95% confidence intervals.
    pub fn summary(&self, tree: &TaskTree) -> String {
        let m = &self.manifest;
        let mut s = String::new();
        let _ = writeln!(s, "# Experiment: {}\n", m.file);
        let _ = writeln!(
            s,
            "{} runs per policy, seed {}, {} particles, {}; success: goal error at most {} mm. \
             Means with 95% confidence intervals (Student's t; Wilson for the success rate).\n",
            m.runs,
            m.seed,
            m.particles,
            m.budget.map_or("the file's budgets".to_string(), |b| format!(
                "at most {b} primitive actions"
            )),
            m.tolerance_m * 1000.0
        );
        let _ = writeln!(
            s,
            "| policy | runs | primitive actions | total cost | goal error (mm) | success rate | plan time per action (ms) | plan time per run (s) |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        for &p in &m.policies {
            let rows: Vec<&RunRow> = self.runs.iter().filter(|r| r.policy == p).collect();
            if rows.is_empty() {
                let _ = writeln!(s, "| {p} | 0 | | | | | | |");
                continue;
            }
            let col = |f: &dyn Fn(&RunRow) -> f64| {
                let values: Vec<f64> = rows.iter().map(|r| f(r)).filter(|v| v.is_finite()).collect();
                stats::mean_ci(&values).map_or("n/a".to_string(), |(mean, half)| stats::format_ci(mean, half))
            };
            let successes = rows.iter().filter(|r| r.succeeded).count();
            let (lo, hi) = stats::wilson(successes, rows.len());
            let timing = |text: String| if m.timing { text } else { "not measured".to_string() };
            let _ = writeln!(
                s,
                "| {p} | {} | {} | {} | {} | {:.0}% [{:.0}, {:.0}] | {} | {} |",
                rows.len(),
                col(&|r| r.primitive_actions as f64),
                col(&|r| r.total_cost),
                col(&|r| r.goal_error_m * 1000.0),
                100.0 * successes as f64 / rows.len() as f64,
                100.0 * lo,
                100.0 * hi,
                timing(col(&|r| 1000.0 * r.plan_time_s / (r.primitive_actions.max(1) as f64))),
                timing(col(&|r| r.plan_time_s)),
            );
        }
        let targets: Vec<String> = tree
            .params
            .iter()
            .zip(target_std(tree))
            .map(|(p, t)| match p.dimension {
                seqasub_lang::tree::Dimension::Length => format!("{} {} mm", p.name, t * 1000.0),
                seqasub_lang::tree::Dimension::Angle => format!("{} {} deg", p.name, t.to_degrees()),
                _ => format!("{} {t}", p.name),
            })
            .collect();
        let _ = writeln!(
            s,
            "\nRelative uncertainty reduction after k primitive actions: per parameter (H0 - Ht) / (H0 - H*) of its \
             marginal, clipped to [0, 1], averaged over the parameters (targets: {}); mean over runs, 95% CI; \
             a finished run keeps its last value:\n",
            targets.join(", ")
        );
        let curves = figures::uncertainty_curves(self);
        let marks: Vec<usize> = [1usize, 2, 4, 8, 16, 32]
            .into_iter()
            .filter(|k| curves.iter().any(|(_, c)| c.len() > *k))
            .collect();
        let _ = write!(s, "| policy |");
        for k in &marks {
            let _ = write!(s, " k = {k} |");
        }
        let _ = write!(s, "\n|---|");
        for _ in &marks {
            let _ = write!(s, "---|");
        }
        s.push('\n');
        for (p, curve) in &curves {
            let _ = write!(s, "| {p} |");
            for &k in &marks {
                let (mean, lo, hi) = curve[k.min(curve.len() - 1)];
                let _ = write!(s, " {mean:.2} [{lo:.2}, {hi:.2}] |");
            }
            s.push('\n');
        }
        s.push('\n');
        s
    }

    /// Read an experiment directory back, each of its files through `read_file`.
    pub fn read(dir: &Path, read_file: impl Fn(&Path) -> Result<String, String>) -> Result<Results, String> {
        let read = |name: &str| {
            let path = dir.join(name);
            read_file(&path).map_err(|e| e.trim_start_matches("error: ").to_string())
        };
        let manifest: Manifest = serde_json::from_str(&read("manifest.json")?).map_err(|e| {
            format!(
                "`{}`: not an experiment manifest: {e}",
                dir.join("manifest.json").display()
            )
        })?;
        if manifest.version != EXPERIMENT_VERSION {
            return Err(format!(
                "`{}`: experiment version {} (this seqasub writes {EXPERIMENT_VERSION})",
                dir.display(),
                manifest.version
            ));
        }
        let mut out = Results {
            manifest,
            runs: Vec::new(),
            steps: Vec::new(),
            params: Vec::new(),
            hypotheses: Vec::new(),
        };
        for (line, f) in rows(dir, "runs.csv", &read("runs.csv")?, 10)? {
            out.runs.push(RunRow {
                policy: f.policy(0, line)?,
                run: f.num(1, line)?,
                seed: f.num(2, line)?,
                primitive_actions: f.num(3, line)?,
                total_cost: f.num(4, line)?,
                goal_error_m: f.num(5, line)?,
                succeeded: f.num(6, line)?,
                plan_time_s: f.num(7, line)?,
                localised: f.num(8, line)?,
                collisions: f.num(9, line)?,
            });
        }
        for (line, f) in rows(dir, "steps.csv", &read("steps.csv")?, 11)? {
            out.steps.push(StepRow {
                policy: f.policy(0, line)?,
                run: f.num(1, line)?,
                seed: f.num(2, line)?,
                step: f.num(3, line)?,
                task: f.0[4].to_string(),
                cost: f.num(5, line)?,
                entropy: f.num(6, line)?,
                uncertainty_reduction: f.num(7, line)?,
                probe: [f.num(8, line)?, f.num(9, line)?, f.num(10, line)?],
            });
        }
        for (line, f) in rows(dir, "params.csv", &read("params.csv")?, 8)? {
            out.params.push(ParamRow {
                policy: f.policy(0, line)?,
                run: f.num(1, line)?,
                seed: f.num(2, line)?,
                step: f.num(3, line)?,
                param: f.0[4].to_string(),
                truth: f.num(5, line)?,
                mean: f.num(6, line)?,
                std: f.num(7, line)?,
            });
        }
        let text = read("hypotheses.csv")?;
        let width = text.lines().next().map_or(6, |h| h.split(',').count());
        for (line, f) in rows(dir, "hypotheses.csv", &text, width)? {
            let mut values = Vec::new();
            for k in 6..width {
                values.push(f.num(k, line)?);
            }
            out.hypotheses.push(HypothesisRow {
                policy: f.policy(0, line)?,
                run: f.num(1, line)?,
                stage: f.num(2, line)?,
                label: f.0[3].to_string(),
                step: f.num(4, line)?,
                particle: f.num(5, line)?,
                values,
            });
        }
        Ok(out)
    }
}

/// The fields of one CSV line, with the file's name for errors.
struct Fields<'a>(Vec<&'a str>, String);

impl Fields<'_> {
    fn num<T: std::str::FromStr>(&self, k: usize, line: usize) -> Result<T, String> {
        self.0[k].parse().map_err(|_| {
            format!(
                "{} line {line}: column {} `{}` is not a number",
                self.1,
                k + 1,
                self.0[k]
            )
        })
    }

    fn policy(&self, k: usize, line: usize) -> Result<Policy, String> {
        Policy::parse(self.0[k]).map_err(|e| format!("{} line {line}: {e}", self.1))
    }
}

/// The data lines of a CSV file (after its header), each with its line number, checked to have
/// `width` fields.
fn rows<'a>(dir: &Path, name: &str, text: &'a str, width: usize) -> Result<Vec<(usize, Fields<'a>)>, String> {
    let file = dir.join(name).display().to_string();
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != width {
            return Err(format!(
                "{file} line {}: {} fields, the header has {width}",
                i + 1,
                fields.len()
            ));
        }
        out.push((i + 1, Fields(fields, file.clone())));
    }
    Ok(out)
}

/// Merge shard directories (each named, for messages) into one experiment: they must come from
/// the same experiment (file, policies, runs, seed, particles, budget, tolerance, timing) and
/// cover every run exactly once.
pub fn merge(parts: Vec<(String, Results)>) -> Result<Results, String> {
    let Some((first_name, first)) = parts.first() else {
        return Err("no directories to merge".into());
    };
    let mut manifest = first.manifest.clone();
    manifest.shard = None;
    let mut covered = vec![0usize; manifest.runs + 1];
    for (name, part) in &parts {
        let m = &part.manifest;
        let differ: Vec<&str> = [
            ("file", m.file_hash != manifest.file_hash || m.source != manifest.source),
            ("policies", m.policies != manifest.policies),
            ("runs", m.runs != manifest.runs),
            ("seed", m.seed != manifest.seed),
            ("particles", m.particles != manifest.particles),
            ("budget", m.budget != manifest.budget),
            ("tolerance", m.tolerance_m != manifest.tolerance_m),
            ("timing", m.timing != manifest.timing),
            ("version", m.version != manifest.version),
        ]
        .into_iter()
        .filter_map(|(field, d)| d.then_some(field))
        .collect();
        if !differ.is_empty() {
            return Err(format!(
                "`{name}` comes from another experiment than `{first_name}`: its {} {}",
                differ.join(", "),
                if differ.len() == 1 { "differs" } else { "differ" }
            ));
        }
        for run in m.run_range() {
            if run < covered.len() {
                covered[run] += 1;
            }
        }
    }
    let twice: Vec<String> = (1..=manifest.runs)
        .filter(|&r| covered[r] > 1)
        .map(|r| r.to_string())
        .collect();
    let runs = |list: &[String]| {
        if list.len() == 1 {
            format!("run {} is", list[0])
        } else {
            format!("runs {} are", list.join(", "))
        }
    };
    if !twice.is_empty() {
        return Err(format!("{} in more than one directory", runs(&twice)));
    }
    let missing: Vec<String> = (1..=manifest.runs)
        .filter(|&r| covered[r] == 0)
        .map(|r| r.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "{} in none of the directories (a shard is missing)",
            runs(&missing)
        ));
    }
    Ok(Results::combine(manifest, parts.into_iter().map(|(_, r)| r).collect()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_reduction_is_zero_at_the_prior_one_at_the_targets_and_clipped() {
        let prior = [0.1, 0.1];
        let target = [0.005, 0.005];
        let r = [0.001, 0.001];
        assert_eq!(relative_reduction(&prior, &prior, &target, &r), 0.0);
        assert!((relative_reduction(&prior, &target, &target, &r) - 1.0).abs() < 1e-12);
        // One parameter far past its target does not make up for the other.
        let half = relative_reduction(&prior, &[0.0001, 0.1], &target, &r);
        assert!((half - 0.5).abs() < 1e-12, "{half}");
        // Broader than the prior counts as no reduction.
        assert_eq!(relative_reduction(&prior, &[0.2, 0.2], &target, &r), 0.0);
    }

    #[test]
    fn shards_partition_the_runs() {
        for runs in [1, 4, 7, 20] {
            for n in 1..=5 {
                let all: Vec<usize> = (1..=n).flat_map(|i| shard_range(runs, i, n)).collect();
                assert_eq!(all, (1..=runs).collect::<Vec<_>>(), "{runs} runs in {n} shards");
            }
        }
    }
}
