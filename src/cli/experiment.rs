//! `seqasub experiment`: compare policies over many simulated runs (see `docs/experiments.md`).

use crate::cli::source;
use seqasub::Policy;
use seqasub::experiment::{self, Plan, Results};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct ExperimentArgs {
    #[command(subcommand)]
    pub command: Option<ExperimentCommand>,
    #[command(flatten)]
    pub run: RunExperiment,
}

#[derive(clap::Subcommand)]
pub enum ExperimentCommand {
    /// Combine the directories of `--shard` runs into one experiment (equal to the unsharded one)
    #[command(
        after_help = "Example:\n  seqasub experiment hierarchies/peg_in_hole.hier --out part1 --shard 1/2\n  seqasub experiment hierarchies/peg_in_hole.hier --out part2 --shard 2/2\n  seqasub experiment merge part1 part2 --out results"
    )]
    Merge {
        /// The shard directories
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Where to write the merged experiment
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(clap::Args)]
pub struct RunExperiment {
    /// The `.hier` file
    #[arg(required = true)]
    pub file: Option<PathBuf>,
    /// Comma-separated policies: hierarchical, flat, pomdp-qmdp, dual-execution, random
    /// [default: every policy that can run on the file]
    #[arg(long, value_delimiter = ',')]
    pub policies: Vec<Policy>,
    /// Ground truths drawn from the prior; every policy meets the same ones
    #[arg(long, default_value_t = 20)]
    pub runs: usize,
    /// Seed of the experiment; run k's seed is derived from it and k (runs.csv's `seed` column)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Directory for the CSV files, summary.md, the SVG figures and index.html (the summary and the figures on one page)
    #[arg(long, required = true)]
    pub out: Option<PathBuf>,
    /// Threads (runs in parallel); results do not depend on it [default: the machine's cores]
    #[arg(long)]
    pub jobs: Option<usize>,
    /// At most this many primitive actions per run, for every policy [default: the file's budgets]
    #[arg(long)]
    pub budget: Option<usize>,
    /// Particles per run [default: the file's `particles`]
    #[arg(long)]
    pub particles: Option<usize>,
    /// A run succeeds when its goal error is at most this (e.g. `1cm`, `5mm`, `0.01`)
    #[arg(long, default_value = "1cm")]
    pub tolerance: String,
    /// Run only shard i of n (1-based), a contiguous slice of the runs; combine with `merge`
    #[arg(long)]
    pub shard: Option<String>,
    /// Do not measure planning times (they are the one output that differs between identical runs)
    #[arg(long)]
    pub no_timing: bool,
}

/// The most runs one experiment takes (its rows are held in memory until written).
const MAX_RUNS: usize = 100_000;

fn parse_shard(text: &str) -> Result<[usize; 2], String> {
    let bad = || format!("error: `--shard {text}` must be `i/n` with 1 <= i <= n, e.g. `2/4`");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if i == 0 || n == 0 || i > n {
        return Err(bad());
    }
    Ok([i, n])
}

pub fn experiment(args: &ExperimentArgs) -> ExitCode {
    match &args.command {
        Some(ExperimentCommand::Merge { dirs, out }) => merge(dirs, out),
        None => run(&args.run),
    }
}

fn run(args: &RunExperiment) -> ExitCode {
    let (Some(file), Some(out)) = (&args.file, &args.out) else {
        eprintln!("error: `seqasub experiment` needs a FILE and `--out DIR`");
        return ExitCode::from(2);
    };
    let (text, tree) = match source::load(file) {
        Ok(loaded) => loaded,
        Err(error) => return ExitCode::from(source::report(&error)),
    };
    let usage = |message: String| {
        eprintln!("{message}");
        ExitCode::from(2)
    };
    if args.runs == 0 || args.runs > MAX_RUNS {
        return usage(format!(
            "error: `--runs {}` must be between 1 and {MAX_RUNS}",
            args.runs
        ));
    }
    let shard = match args.shard.as_deref().map(parse_shard).transpose() {
        Ok(s) => s,
        Err(message) => return usage(message),
    };
    if let Some([_, n]) = shard
        && n > args.runs
    {
        return usage(format!(
            "error: `--shard .../{n}` splits {} runs into more shards than runs",
            args.runs
        ));
    }
    if args.jobs.is_some_and(|j| j == 0 || j > super::MAX_JOBS) {
        return usage(format!("error: `--jobs` must be between 1 and {}", super::MAX_JOBS));
    }
    if args.budget == Some(0) {
        return usage("error: `--budget` must be at least 1".into());
    }
    if let Some(n) = args.particles
        && let Err(message) = source::check_particles(n)
    {
        return usage(message);
    }
    let tolerance = match source::parse_quantity(&args.tolerance) {
        Some(t) if t > 0.0 && t.is_finite() => t,
        _ => {
            return usage(format!(
                "error: `--tolerance {}` must be a positive length (e.g. `1cm`, `5mm`, `0.01`)",
                args.tolerance
            ));
        }
    };
    let policies = if args.policies.is_empty() {
        let mut chosen = Vec::new();
        for p in Policy::ALL {
            match p.check(&tree) {
                Ok(()) => chosen.push(p),
                Err(why) => eprintln!("note: leaving out {p}: {why}"),
            }
        }
        chosen
    } else {
        let mut seen = Vec::new();
        for p in &args.policies {
            if seen.contains(p) {
                return usage(format!("error: `--policies` lists `{p}` twice"));
            }
            if let Err(why) = p.check(&tree) {
                return usage(format!("error: {why}"));
            }
            seen.push(*p);
        }
        seen
    };
    let plan = Plan {
        file: file.display().to_string(),
        source: text,
        policies,
        runs: args.runs,
        seed: args.seed,
        particles: args.particles,
        budget: args.budget,
        tolerance_m: tolerance,
        timing: !args.no_timing,
        shard,
    };
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    // Runs done, their rate and the time left, on a terminal only (indicatif draws nothing on a
    // pipe).
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(0)
    } else {
        indicatif::ProgressBar::hidden()
    };
    if let Ok(style) = indicatif::ProgressStyle::with_template("[{bar:30}] {pos}/{len} runs, {per_sec}, {eta} left") {
        bar.set_style(style.progress_chars("#> "));
    }
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
        if done == total {
            bar.finish_and_clear();
        }
    };
    let (results, failures) = match experiment::run(&tree, &plan, jobs, &progress) {
        Ok(r) => r,
        Err(message) => return usage(format!("error: {message}")),
    };
    let code = finish(&results, &tree, out);
    for f in &failures {
        eprintln!(
            "error: run {} (seed {}) of policy {} failed: {}",
            f.run, f.seed, f.policy, f.message
        );
    }
    if !failures.is_empty() {
        eprintln!(
            "error: {} of {} runs failed; the others are in `{}`",
            failures.len(),
            failures.len() + results.runs.len(),
            out.display()
        );
        return ExitCode::from(1);
    }
    code
}

/// Write the directory and print the summary.
fn finish(results: &Results, tree: &seqasub::TaskTree, out: &std::path::Path) -> ExitCode {
    match write_files(results, tree, out) {
        Ok(files) => {
            print!("{}", results.summary(tree));
            eprintln!("wrote {} to `{}`", files.join(", "), out.display());
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

fn merge(dirs: &[PathBuf], out: &std::path::Path) -> ExitCode {
    let mut parts = Vec::new();
    for dir in dirs {
        match Results::read(dir, |path| {
            source::read_limited(path, source::MAX_LOG_BYTES, "an experiment's file")
        }) {
            Ok(r) => parts.push((dir.display().to_string(), r)),
            Err(message) => {
                eprintln!("error: {message}");
                return ExitCode::from(2);
            }
        }
    }
    let merged = match experiment::merge(parts) {
        Ok(m) => m,
        Err(message) => {
            eprintln!("error: cannot merge: {message}");
            return ExitCode::from(1);
        }
    };
    let tree = match seqasub::compile(&merged.manifest.source) {
        Ok(mut t) => {
            // The figures draw the meshes: read them below the directory of the file the
            // manifests name.
            if let Err(found) = source::load_meshes(&mut t, std::path::Path::new(&merged.manifest.file)) {
                let name = format!("{} (recorded in the manifests)", merged.manifest.file);
                eprint!(
                    "{}",
                    seqasub::diagnostics::render(&found, &name, &merged.manifest.source, source::colour())
                );
                return ExitCode::from(1);
            }
            t
        }
        Err(_) => {
            eprintln!(
                "error: the hierarchy recorded in the manifests (`{}`) no longer compiles with this seqasub",
                merged.manifest.file
            );
            return ExitCode::from(1);
        }
    };
    finish(&merged, &tree, out)
}

/// Write an experiment's files into `dir` (created if needed); their names.
pub fn write_files(results: &Results, tree: &seqasub::TaskTree, dir: &std::path::Path) -> Result<Vec<String>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    let mut written = Vec::new();
    for (name, text) in results.files(tree)? {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write `{}`: {e}", path.display()))?;
        written.push(name.to_string());
    }
    Ok(written)
}
