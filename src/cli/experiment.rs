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
    /// The `.hier` files. One: its experiment in `--out`. Several: each file's experiment in a
    /// directory of its own under `--out` (named after the file), and one summary across them
    #[arg(required = true)]
    pub file: Vec<PathBuf>,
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

/// What every file of one command shares, checked once.
struct Settings {
    shard: Option<[usize; 2]>,
    tolerance: f64,
    jobs: usize,
}

fn usage(message: String) -> ExitCode {
    eprintln!("{message}");
    ExitCode::from(2)
}

fn settings(args: &RunExperiment) -> Result<Settings, ExitCode> {
    if args.runs == 0 || args.runs > MAX_RUNS {
        return Err(usage(format!(
            "error: `--runs {}` must be between 1 and {MAX_RUNS}",
            args.runs
        )));
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose().map_err(usage)?;
    if let Some([_, n]) = shard
        && n > args.runs
    {
        return Err(usage(format!(
            "error: `--shard .../{n}` splits {} runs into more shards than runs",
            args.runs
        )));
    }
    if shard.is_some() && args.file.len() > 1 {
        return Err(usage(format!(
            "error: `--shard` splits one file's runs, and {} files are given: run each file's shards on its own",
            args.file.len()
        )));
    }
    if args.jobs.is_some_and(|j| j == 0 || j > super::MAX_JOBS) {
        return Err(usage(format!(
            "error: `--jobs` must be between 1 and {}",
            super::MAX_JOBS
        )));
    }
    if args.budget == Some(0) {
        return Err(usage("error: `--budget` must be at least 1".into()));
    }
    if let Some(n) = args.particles {
        source::check_particles(n).map_err(usage)?;
    }
    let tolerance = match source::parse_quantity(&args.tolerance) {
        Some(t) if t > 0.0 && t.is_finite() => t,
        _ => {
            return Err(usage(format!(
                "error: `--tolerance {}` must be a positive length (e.g. `1cm`, `5mm`, `0.01`)",
                args.tolerance
            )));
        }
    };
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    Ok(Settings { shard, tolerance, jobs })
}

/// One file's experiment, run: its rows, its tree and the runs that failed.
type Ran = (Results, seqasub::TaskTree, Vec<experiment::RunFailure>);

fn experiment_of(args: &RunExperiment, file: &std::path::Path, settings: &Settings) -> Result<Ran, ExitCode> {
    let (text, tree) = source::load(file).map_err(|error| ExitCode::from(source::report(&error)))?;
    let several = args.file.len() > 1;
    let policies = if args.policies.is_empty() {
        let mut chosen = Vec::new();
        for p in Policy::ALL {
            match p.check(&tree) {
                Ok(()) => chosen.push(p),
                Err(why) if several => eprintln!("note: {}: leaving out {p}: {why}", file.display()),
                Err(why) => eprintln!("note: leaving out {p}: {why}"),
            }
        }
        chosen
    } else {
        let mut seen = Vec::new();
        for p in &args.policies {
            if seen.contains(p) {
                return Err(usage(format!("error: `--policies` lists `{p}` twice")));
            }
            if let Err(why) = p.check(&tree) {
                return Err(usage(if several {
                    format!("error: {}: {why}", file.display())
                } else {
                    format!("error: {why}")
                }));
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
        tolerance_m: settings.tolerance,
        timing: !args.no_timing,
        shard: settings.shard,
    };
    // Runs done, their rate and the time left, on a terminal only (indicatif draws nothing on a
    // pipe).
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(0)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let prefix = if several {
        format!("{} ", file.display())
    } else {
        String::new()
    };
    if let Ok(style) = indicatif::ProgressStyle::with_template(&format!(
        "{prefix}[{{bar:30}}] {{pos}}/{{len}} runs, {{per_sec}}, {{eta}} left"
    )) {
        bar.set_style(style.progress_chars("#> "));
    }
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
        if done == total {
            bar.finish_and_clear();
        }
    };
    let (results, failures) = experiment::run(&tree, &plan, settings.jobs, &progress)
        .map_err(|message| usage(format!("error: {message}")))?;
    Ok((results, tree, failures))
}

/// Print each failed run; whether any did.
fn report_failures(file: Option<&std::path::Path>, failures: &[experiment::RunFailure]) -> bool {
    let of = file.map_or(String::new(), |f| format!(" of `{}`", f.display()));
    for f in failures {
        eprintln!(
            "error: run {} (seed {}){of} of policy {} failed: {}",
            f.run, f.seed, f.policy, f.message
        );
    }
    !failures.is_empty()
}

fn run(args: &RunExperiment) -> ExitCode {
    let Some(out) = &args.out else {
        eprintln!("error: `seqasub experiment` needs a FILE and `--out DIR`");
        return ExitCode::from(2);
    };
    let settings = match settings(args) {
        Ok(s) => s,
        Err(code) => return code,
    };
    match args.file.as_slice() {
        [] => {
            eprintln!("error: `seqasub experiment` needs a FILE and `--out DIR`");
            ExitCode::from(2)
        }
        [file] => {
            let (results, tree, failures) = match experiment_of(args, file, &settings) {
                Ok(ran) => ran,
                Err(code) => return code,
            };
            let code = finish(&results, &tree, out);
            if report_failures(None, &failures) {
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
        files => several(args, files, &settings, out),
    }
}

/// Several files: each file's experiment in `out/NAME` (the file's stem, numbered when two
/// share one), then the summary across them in `out`.
fn several(args: &RunExperiment, files: &[PathBuf], settings: &Settings, out: &std::path::Path) -> ExitCode {
    let mut names: Vec<String> = Vec::new();
    for file in files {
        let stem = file
            .file_stem()
            .map_or("file".to_string(), |s| s.to_string_lossy().into_owned());
        let mut name = stem.clone();
        let mut k = 1;
        while names.contains(&name) {
            k += 1;
            name = format!("{stem}-{k}");
        }
        names.push(name);
    }
    let mut ran = Vec::new();
    let mut any_failed = false;
    for (file, name) in files.iter().zip(&names) {
        let (results, tree, failures) = match experiment_of(args, file, settings) {
            Ok(r) => r,
            Err(code) => return code,
        };
        if let Err(message) = write_files(&results, &tree, &out.join(name)) {
            eprintln!("error: {message}");
            return ExitCode::from(2);
        }
        any_failed |= report_failures(Some(file), &failures);
        ran.push((name.clone(), results, tree, failures.len()));
    }
    let parts: Vec<experiment::across::Part> = ran
        .iter()
        .map(|(name, results, tree, failed)| experiment::across::Part {
            name: format!("{name}/"),
            results,
            tree,
            failed: *failed,
        })
        .collect();
    let files = experiment::across::files(&parts);
    let summary = files
        .iter()
        .find(|(name, _)| *name == "summary.md")
        .map(|(_, text)| text.clone());
    let written = match write_named(out, files) {
        Ok(written) => written,
        Err(message) => {
            eprintln!("error: {message}");
            return ExitCode::from(2);
        }
    };
    print!("{}", summary.unwrap_or_default());
    eprintln!(
        "wrote {} and a directory per file ({}) to `{}`",
        written.join(", "),
        names.join(", "),
        out.display()
    );
    if any_failed {
        eprintln!("error: some runs failed; the others are in `{}`", out.display());
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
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
    write_named(dir, results.files(tree)?)
}

/// Write `files` (name, text) into `dir` (created if needed); their names.
fn write_named(dir: &std::path::Path, files: Vec<(&'static str, String)>) -> Result<Vec<String>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    let mut written = Vec::new();
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write `{}`: {e}", path.display()))?;
        written.push(name.to_string());
    }
    Ok(written)
}
