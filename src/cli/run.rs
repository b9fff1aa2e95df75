//! `seqasub run`: execute a hierarchy against a backend and narrate it.

use super::Format;
use super::source;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use seqasub::backend::sim::Simulator;
use seqasub::belief::Belief;
use seqasub::diagnostics::suggest;
use seqasub::interp::{Interpreter, RunOptions, RunReport, STREAM_NOISE, STREAM_TRUTH, derive_seed};
use seqasub::log::{Event, JsonLines, Observer};
use seqasub::tree::TaskTree;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct RunArgs {
    /// The `.hier` file
    pub file: PathBuf,
    /// The contact backend
    #[arg(long, value_enum, default_value_t = BackendKind::Sim)]
    pub backend: BackendKind,
    /// The true world for the simulator, e.g. `w=0.8,l=1.2,z=70cm`; missing parameters are drawn from the prior
    #[arg(long)]
    pub truth: Option<String>,
    /// Seed of the run (overrides the file's `seed`; default 0)
    #[arg(long)]
    pub seed: Option<u64>,
    /// Number of particles (overrides the file's `particles`)
    #[arg(long)]
    pub particles: Option<usize>,
    /// Write the run log (JSON Lines, one event per line) to this file
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// `text` narrates the run; `json` prints one JSON document at the end
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Print only the final summary (text format)
    #[arg(long)]
    pub quiet: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BackendKind {
    /// The geometric simulator
    Sim,
}

/// Parse `--truth` into a full parameter vector; missing names are drawn from the prior.
pub fn parse_truth(tree: &TaskTree, text: Option<&str>, seed: u64) -> Result<(Vec<f64>, Vec<String>), String> {
    let mut given: BTreeMap<usize, f64> = BTreeMap::new();
    for item in text.unwrap_or("").split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let Some((name, value)) = item.split_once('=') else {
            return Err(format!("error: `--truth` entry `{item}` is not `name=value`"));
        };
        let name = name.trim();
        let Some(index) = tree.param_by_name(name) else {
            let known: Vec<&str> = tree.params.iter().map(|p| p.name.as_str()).collect();
            let hint =
                suggest(name, known.iter().copied()).map_or(String::new(), |s| format!(" (did you mean `{s}`?)"));
            return Err(format!(
                "error: `--truth` names `{name}`, which is not a parameter{hint}; the parameters are {}",
                known.join(", ")
            ));
        };
        let value = parse_quantity(value.trim()).ok_or_else(|| {
            format!(
                "error: `--truth` value `{}` for `{name}` is not a number (SI, or with m, cm, mm, deg, rad)",
                value.trim()
            )
        })?;
        if given.insert(index, value).is_some() {
            return Err(format!("error: `--truth` gives `{name}` twice"));
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, STREAM_TRUTH));
    let drawn = Belief::from_prior(tree, 1, &mut rng);
    let mut truth = drawn.particle(0).to_vec();
    let mut notes = Vec::new();
    for (i, p) in tree.params.iter().enumerate() {
        match given.get(&i) {
            Some(v) => {
                truth[i] = *v;
                if let Some((lo, hi)) = p.bounds
                    && (*v < lo || *v > hi)
                {
                    notes.push(format!(
                        "warning: the truth `{}={v}` lies outside the prior's bounds [{lo}, {hi}]",
                        p.name
                    ));
                }
            }
            None => notes.push(format!(
                "note: `{}` not given in --truth; drawn from the prior: {}={:.4}",
                p.name, p.name, truth[i]
            )),
        }
    }
    Ok((truth, notes))
}

fn parse_quantity(text: &str) -> Option<f64> {
    let split = text.find(|c: char| c.is_ascii_alphabetic()).unwrap_or(text.len());
    let (number, unit) = text.split_at(split);
    let value: f64 = number.trim().parse().ok()?;
    let factor = match unit.trim() {
        "" | "m" | "rad" => 1.0,
        "cm" => 0.01,
        "mm" => 0.001,
        "deg" => std::f64::consts::PI / 180.0,
        _ => return None,
    };
    let v = value * factor;
    v.is_finite().then_some(v)
}

/// Tells a person what is happening, one line per event.
struct Narrator {
    names: Vec<String>,
    angles: Vec<bool>,
    quiet: bool,
}

fn fmt_point(p: &[f64; 3]) -> String {
    format!("[{:.3}, {:.3}, {:.3}]", p[0], p[1], p[2])
}

impl Observer for Narrator {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        if self.quiet {
            return Ok(());
        }
        let stds = |std: &[f64]| {
            (self.names.iter().zip(&self.angles).zip(std))
                .map(|((n, angle), s)| {
                    if *angle {
                        format!("{n} {:.2} deg", s.to_degrees())
                    } else {
                        format!("{n} {:.1} mm", s * 1000.0)
                    }
                })
                .collect::<Vec<_>>()
                .join(", ")
        };
        match event {
            Event::Header {
                file,
                seed,
                particles,
                truth,
                prior,
                ..
            } => {
                println!("seqasub run {file} (seed {seed}, {particles} particles)");
                if let Some(truth) = truth {
                    let t: Vec<String> = truth.iter().map(|(k, v)| format!("{k}={v:.4}")).collect();
                    println!("  truth: {}", t.join(", "));
                }
                println!("  prior std: {}", stds(&prior.std));
            }
            Event::TaskEntered {
                task,
                depth,
                candidates,
            } => {
                let indent = "  ".repeat(*depth + 1);
                match candidates {
                    Some(n) => println!("{indent}> {task} ({n} candidate actions)"),
                    None => println!("{indent}> {task}"),
                }
            }
            Event::Choice {
                task,
                strategy,
                scores,
                chosen,
            } => {
                let s: Vec<String> = scores
                    .iter()
                    .map(|c| {
                        if c.eligible {
                            format!("{} gain {:.2} / cost {:.1}", c.child, c.gain, c.expected_cost)
                        } else {
                            format!("{} (waiting)", c.child)
                        }
                    })
                    .collect();
                println!("    {task} [{strategy}]: {} -> {chosen}", s.join("; "));
            }
            Event::Action {
                step,
                task,
                index,
                observation,
                top,
                belief,
                ..
            } => {
                let seen = match observation.distance {
                    Some(d) if observation.fired => format!("fired at {:.1} mm", d * 1000.0),
                    _ => "no event".to_string(),
                };
                let score = top.first().map_or(String::new(), |c| {
                    format!("gain {:.3} nats, score {:.3}", c.gain, c.score)
                });
                println!("      #{step} {task}[{index}] {score}: {seen}, ESS {:.0}", belief.ess);
                println!("         std: {}", stds(&belief.std));
            }
            Event::Resampled {
                ess_before, acceptance, ..
            } => {
                println!(
                    "         resampled (ESS was {ess_before:.1}; {:.0} % of moves accepted)",
                    acceptance * 100.0
                )
            }
            Event::Recovery {
                step,
                reason,
                explained_after,
            } => {
                println!(
                    "      ! step {step}: {reason}; redrew the particles around the estimate ({})",
                    if *explained_after {
                        "they explain every observation"
                    } else {
                        "still unexplained"
                    }
                );
            }
            Event::TaskLeft {
                task,
                succeeded,
                reason,
                actions,
            } => {
                println!(
                    "    < {task}: {} after {actions} ({reason})",
                    if *succeeded { "succeeded" } else { "FAILED" }
                );
            }
            Event::Goal { target, error_m, .. } => match error_m {
                Some(e) => println!("  goal {}: error {:.1} mm", fmt_point(target), e * 1000.0),
                None => println!("  goal {}", fmt_point(target)),
            },
        }
        Ok(())
    }
}

pub fn run(args: &RunArgs) -> ExitCode {
    let (text, tree) = match source::load(&args.file) {
        Ok(loaded) => loaded,
        Err(error) => return ExitCode::from(source::report(&error)),
    };
    let seed = args.seed.or(tree.belief.seed).unwrap_or(0);
    let particles = args.particles.unwrap_or(tree.belief.particles);
    if particles == 0 || particles as u64 > seqasub::compile::MAX_PARTICLES {
        eprintln!(
            "error: `--particles {particles}` must be between 1 and {}",
            seqasub::compile::MAX_PARTICLES
        );
        return ExitCode::from(2);
    }
    let (truth, notes) = match parse_truth(&tree, args.truth.as_deref(), seed) {
        Ok(t) => t,
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::from(2);
        }
    };
    for note in &notes {
        eprintln!("{note}");
    }
    let log = match &args.log {
        Some(path) => match std::fs::File::create(path) {
            Ok(file) => Some(JsonLines::new(std::io::BufWriter::new(file))),
            Err(e) => {
                eprintln!("error: cannot create the log `{}`: {e}", path.display());
                return ExitCode::from(2);
            }
        },
        None => None,
    };
    match execute(args, &text, &tree, seed, particles, truth, log) {
        Ok(report) => {
            match args.format {
                Format::Json => println!("{}", serde_json::to_string_pretty(&report).unwrap_or_default()),
                Format::Text => print_summary(&report),
            }
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("{message}");
            ExitCode::from(1)
        }
    }
}

fn execute(
    args: &RunArgs,
    text: &str,
    tree: &TaskTree,
    seed: u64,
    particles: usize,
    truth: Vec<f64>,
    mut log: Option<JsonLines<std::io::BufWriter<std::fs::File>>>,
) -> Result<RunReport, String> {
    let mut backend = match args.backend {
        BackendKind::Sim => Simulator::new(tree, &truth, derive_seed(seed, STREAM_NOISE)),
    };
    let mut narrator = Narrator {
        names: tree.params.iter().map(|p| p.name.clone()).collect(),
        angles: tree
            .params
            .iter()
            .map(|p| p.dimension == seqasub::tree::Dimension::Angle)
            .collect(),
        quiet: args.quiet || args.format == Format::Json,
    };
    let mut observers: Vec<&mut dyn Observer> = vec![&mut narrator];
    if let Some(log) = log.as_mut() {
        observers.push(log);
    }
    let options = RunOptions {
        seed,
        particles,
        file: args.file.display().to_string(),
        file_hash: seqasub::log::fingerprint(text),
        truth: Some(truth),
    };
    Interpreter::new(tree, &mut backend, observers, options)
        .run()
        .map_err(|e| format!("error: {e}"))
}

fn print_summary(report: &RunReport) {
    let error = report
        .goal_error_m
        .map_or("unknown".to_string(), |e| format!("{:.1} mm", e * 1000.0));
    println!(
        "{}: {} primitive actions, cost {:.3}, path {:.2} m, goal error {error}",
        if report.succeeded { "localised" } else { "NOT localised" },
        report.primitive_actions,
        report.total_cost,
        report.path_length_m
    );
    for (name, estimate) in &report.posterior {
        let truth = report
            .truth
            .as_ref()
            .and_then(|t| t.get(name))
            .map_or(String::new(), |t| format!(" (truth {t:.4})"));
        println!("  {name} = {:.4} +- {:.4}{truth}", estimate.mean, estimate.std);
    }
}
