//! `seqasub bench`: time the kernels of a run on one hierarchy file, as medians over repeats after
//! a warm-up: (a) predicting the observations of `M` candidate actions for `N` particles, (b) the
//! information gain of all `M` candidates, (a + b) one selection step as a run takes it, prediction
//! and gain fused per candidate (`step_s`; timed first, before (a) and (b) hold their `N x M`
//! matrix, so that `step_peak_rss_bytes` is the step's peak memory), (c) one belief update (reweighting by an observation,
//! then systematic resampling; the Metropolis moves that follow in a run are part of (d)), and
//! (d) one whole simulated run of the file. `--particles` and `--actions` override the particle
//! count and the action count of the largest lower-level task.

use super::Format;
use super::source;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::backend::sim::Simulator;
use seqasub::kernels::Belief;
use seqasub::kernels::Sensor;
use seqasub::kernels::World;
use seqasub::kernels::draw;
use seqasub::kernels::{gains, predict, score_candidates};
use seqasub::seed::{STREAM_NOISE, derive_seed};
use seqasub::tree::{TaskKind, TaskTree};
use seqasub::{Interpreter, RunConfig, RunMetadata};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// The most memory the bench's prediction matrix (particles x actions x 8 bytes) may take: 2 GiB.
const MAX_BENCH_BYTES: u64 = 2 << 30;
/// The most repetitions of each measurement.
const MAX_REPEAT: usize = 1000;

#[derive(clap::Args)]
pub struct BenchArgs {
    /// The `.hier` file
    pub file: PathBuf,
    /// Number of particles (default: the file's)
    #[arg(long)]
    pub particles: Option<usize>,
    /// Number of candidate actions of the largest lower-level task, drawn from its first sampler (default: the file's, from all its samplers)
    #[arg(long)]
    pub actions: Option<usize>,
    /// Timed repeats of each kernel, after one warm-up
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Worker threads (default: every core)
    #[arg(long)]
    pub jobs: Option<usize>,
    /// `text` prints a table; `json` one document
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Time the kernels only, not a whole run (`run_s` is then null)
    #[arg(long)]
    pub no_run: bool,
}

#[derive(serde::Serialize)]
struct Timings {
    file: String,
    particles: usize,
    actions: usize,
    jobs: usize,
    repeat: usize,
    predict_s: f64,
    gain_s: f64,
    /// One selection step as the interpreter takes it: prediction and gain of every candidate,
    /// fused per candidate.
    step_s: f64,
    update_s: f64,
    run_s: Option<f64>,
    primitive_actions: usize,
    /// Peak resident memory of the whole bench (the N x M matrix of (a) and (b) included).
    peak_rss_bytes: Option<u64>,
    /// Peak resident memory once the fused step was timed, before (a) and (b) (Linux; the
    /// process's baseline, the belief and its worlds included).
    step_peak_rss_bytes: Option<u64>,
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn time(repeat: usize, mut f: impl FnMut()) -> f64 {
    f();
    median(
        (0..repeat)
            .map(|_| {
                let start = Instant::now();
                f();
                start.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

/// Peak resident memory of this process, from `/proc/self/status` (Linux).
fn peak_rss() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

pub fn bench(args: &BenchArgs) -> ExitCode {
    let (_, mut tree) = match source::load(&args.file) {
        Ok(loaded) => loaded,
        Err(error) => return ExitCode::from(source::report(&error)),
    };
    let particles = args.particles.unwrap_or(tree.belief.particles);
    if let Err(message) = source::check_particles(particles) {
        eprintln!("{message}");
        return ExitCode::from(2);
    }
    if args.repeat == 0 || args.repeat > MAX_REPEAT || args.jobs.is_some_and(|j| j == 0 || j > super::MAX_JOBS) {
        eprintln!(
            "error: `--repeat` must be between 1 and {MAX_REPEAT}, and `--jobs` between 1 and {}",
            super::MAX_JOBS
        );
        return ExitCode::from(2);
    }
    let largest = tree
        .tasks
        .iter()
        .enumerate()
        .filter_map(|(i, t)| match &t.kind {
            TaskKind::Lower { .. } => Some((t.candidate_count(), i)),
            TaskKind::Higher { .. } => None,
        })
        .max_by_key(|(count, i)| (*count, std::cmp::Reverse(*i)))
        .map(|(_, i)| i);
    let Some(largest) = largest else {
        eprintln!("error: `{}` has no lower-level task to time", args.file.display());
        return ExitCode::from(1);
    };
    if let Some(m) = args.actions {
        if m == 0 || m as u64 > seqasub_lang::MAX_ACTIONS {
            eprintln!(
                "error: `--actions {m}` must be between 1 and {}",
                seqasub_lang::MAX_ACTIONS
            );
            return ExitCode::from(2);
        }
        // The first sampler alone, drawn `m` times.
        if let TaskKind::Lower { samplers, .. } = &mut tree.tasks[largest].kind {
            samplers.truncate(1);
            if let Some(first) = samplers.first_mut() {
                first.count = m;
            }
        }
    }
    tree.belief.particles = particles;
    // Part (a) holds every candidate's predictions for every particle at once.
    let candidates = tree.tasks[largest].candidate_count();
    let matrix = particles as u64 * candidates as u64 * 8;
    let belief = tree.belief_bytes(particles);
    if matrix > MAX_BENCH_BYTES || belief > seqasub_lang::MAX_BELIEF_BYTES {
        eprintln!(
            "error: {particles} particles and {candidates} actions need about {} MiB for the predictions and {} MiB for the belief; the bench allows {} MiB and {} MiB",
            matrix >> 20,
            belief >> 20,
            MAX_BENCH_BYTES >> 20,
            seqasub_lang::MAX_BELIEF_BYTES >> 20
        );
        return ExitCode::from(2);
    }
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(jobs).build() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: cannot start {jobs} threads: {e}");
            return ExitCode::from(1);
        }
    };
    let timings = pool.install(|| measure(&tree, largest, particles, jobs, args));
    match timings {
        Ok(t) => {
            match args.format {
                Format::Json => println!("{}", serde_json::to_string_pretty(&t).unwrap_or_default()),
                Format::Text => {
                    println!(
                        "seqasub bench {} ({} particles, {} actions, {} threads, median of {})",
                        t.file, t.particles, t.actions, t.jobs, t.repeat
                    );
                    println!("  predict  {:>10.3} ms", t.predict_s * 1e3);
                    println!("  gain     {:>10.3} ms", t.gain_s * 1e3);
                    println!(
                        "  step     {:>10.3} ms  (prediction and gain fused, as a run selects)",
                        t.step_s * 1e3
                    );
                    println!("  update   {:>10.3} ms", t.update_s * 1e3);
                    if let Some(run) = t.run_s {
                        println!(
                            "  run      {:>10.3} ms  ({} primitive actions)",
                            run * 1e3,
                            t.primitive_actions
                        );
                    }
                    if let Some(rss) = t.peak_rss_bytes {
                        println!("  peak RSS {:>10.1} MiB", rss as f64 / (1024.0 * 1024.0));
                    }
                    if let Some(rss) = t.step_peak_rss_bytes {
                        println!(
                            "  step RSS {:>10.1} MiB  (peak by the end of the step, timed first: no N x M matrix)",
                            rss as f64 / (1024.0 * 1024.0)
                        );
                    }
                }
            }
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(1)
        }
    }
}

fn measure(
    tree: &TaskTree,
    largest: usize,
    particles: usize,
    jobs: usize,
    args: &BenchArgs,
) -> Result<Timings, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let belief = Belief::from_prior(tree, particles, &mut rng);
    let mean: Vec<f64> = tree.params.iter().map(|p| p.mean).collect();
    let mean_world = World::new(tree, &mean);
    // The estimates are the prior's; a contact point read by the task is where its anchor's
    // first candidate touches the prior-mean world.
    let estimate = |e: &seqasub::tree::Expr| belief.estimate(e);
    let mut touched: Vec<Option<[f64; 3]>> = vec![None; tree.tasks.len()];
    for anchor in tree.tasks[largest].anchors() {
        let (first, _) = draw(tree, anchor, &estimate, &|_| None, &mut rng)?;
        touched[anchor] = first.first().map(|c| {
            let s = c.segment();
            let d = mean_world
                .observe(tree.probe.radius, &s)
                .map_or(c.max_length, |e| e.distance);
            [0, 1, 2].map(|k| c.start[k] + c.direction[k] * d)
        });
    }
    let (candidates, _) = draw(
        tree,
        largest,
        &estimate,
        &|a| touched.get(a).copied().flatten(),
        &mut rng,
    )?;
    let executed = vec![false; candidates.len()];
    let params = &tree.tasks[largest].localizes;
    // Which kernel is being timed, on a terminal only (stderr; nothing on a pipe).
    let kernels = if args.no_run { 4 } else { 5 };
    let bar = if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        indicatif::ProgressBar::new(kernels)
    } else {
        indicatif::ProgressBar::hidden()
    };
    if let Ok(style) = indicatif::ProgressStyle::with_template("  [{bar:20}] {pos}/{len} timing {msg} ({elapsed})") {
        bar.set_style(style.progress_chars("#> "));
    }
    // The fused step first, before anything holds an N x M matrix: the peak memory so far is
    // the step's (with the process's baseline, the belief and its worlds).
    bar.set_message("the fused step");
    let step_s = time(args.repeat, || {
        std::hint::black_box(score_candidates(
            tree,
            &belief,
            params,
            &candidates,
            &executed,
            tree.probe.home,
            None,
            tree.tasks[largest].cost,
        ));
    });
    let step_peak_rss_bytes = peak_rss();
    bar.inc(1);
    bar.set_message("predict");
    let predict_s = time(args.repeat, || {
        std::hint::black_box(predict(tree, &belief, &candidates, &executed));
    });
    let predictions = predict(tree, &belief, &candidates, &executed);
    bar.inc(1);
    bar.set_message("gain");
    let gain_s = time(args.repeat, || {
        std::hint::black_box(gains(
            &belief,
            params,
            &candidates,
            &executed,
            &predictions,
            tree.probe.noise,
            tree.probe.miss,
        ));
    });
    bar.inc(1);
    let c = candidates[0];
    let s = c.segment();
    let observed = mean_world.predict(tree.probe.radius, &s);
    let sensor = Sensor::new(&tree.probe, c.max_length);
    let log_likelihood: Vec<f64> = predictions[0]
        .iter()
        .map(|p| sensor.log_likelihood(observed, *p))
        .collect();
    // The run holds its own predictions: free these first, so the peak is the run's.
    drop(predictions);
    bar.set_message("update");
    let update_s = time(args.repeat, || {
        let mut b = belief.clone();
        let mut r = ChaCha8Rng::seed_from_u64(2);
        b.update(&log_likelihood);
        std::hint::black_box(b.resample_systematic(&mut r));
    });
    bar.inc(1);
    bar.set_message("a whole run");
    let mut actions = 0;
    let run_s = (!args.no_run).then(|| {
        time(args.repeat, || {
            let mut backend = Simulator::new(tree, &mean, derive_seed(0, STREAM_NOISE));
            let Ok(config) = RunConfig::new(0, particles) else {
                return;
            };
            let config = config.with_truth(mean.clone());
            if let Ok(report) = Interpreter::new(tree, &mut backend, Vec::new(), config, RunMetadata::default())
                .and_then(Interpreter::run)
            {
                actions = report.primitive_actions;
            }
        })
    });
    bar.finish_and_clear();
    Ok(Timings {
        file: args.file.display().to_string(),
        particles,
        actions: candidates.len(),
        jobs,
        repeat: args.repeat,
        predict_s,
        gain_s,
        step_s,
        update_s,
        run_s,
        primitive_actions: actions,
        peak_rss_bytes: peak_rss(),
        step_peak_rss_bytes,
    })
}
