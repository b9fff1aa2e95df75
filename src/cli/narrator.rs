//! The text narrator of `seqasub run`: one line (or two) per event, one function per kind of event.

use seqasub::Observer;
use seqasub::log::{BeliefSummary, CandidateScore, ChildScore, Event};
use seqasub::{Observation, TaskTree};
use seqasub_lang::diagnostics::one_line;
use std::collections::BTreeMap;

/// Tells a person what is happening, one line per event.
pub struct Narrator {
    names: Vec<String>,
    angles: Vec<bool>,
    /// Each discrete parameter's value names (empty for a continuous one).
    values: Vec<Vec<String>>,
    quiet: bool,
}

fn fmt_point(p: &[f64; 3]) -> String {
    format!("[{:.3}, {:.3}, {:.3}]", p[0], p[1], p[2])
}

impl Narrator {
    /// A narrator of runs of `tree`; `quiet` says nothing.
    pub fn new(tree: &TaskTree, quiet: bool) -> Narrator {
        Narrator {
            names: tree.params.iter().map(|p| p.name.clone()).collect(),
            angles: tree
                .params
                .iter()
                .map(|p| p.dimension == seqasub::tree::Dimension::Angle)
                .collect(),
            values: tree
                .params
                .iter()
                .map(|p| p.categories.iter().map(|c| c.name.clone()).collect())
                .collect(),
            quiet,
        }
    }

    /// Every parameter's spread in its unit; a discrete parameter's values' probabilities
    /// (`kind: mug 0.40, can 0.35`) when the summary has them.
    fn stds(&self, std: &[f64], probabilities: &[Vec<f64>]) -> String {
        (self.names.iter().zip(&self.angles).zip(std).enumerate())
            .map(|(i, ((n, angle), s))| {
                let values = self.values.get(i).filter(|v| !v.is_empty());
                if let Some(values) = values {
                    let p = probabilities.get(i).map_or(&[][..], Vec::as_slice);
                    let shown: Vec<String> = values.iter().zip(p).map(|(v, q)| format!("{v} {q:.2}")).collect();
                    format!("{n}: {}", shown.join(" "))
                } else if *angle {
                    format!("{n} {:.2} deg", s.to_degrees())
                } else {
                    format!("{n} {:.1} mm", s * 1000.0)
                }
            })
            .collect::<Vec<_>>()
            .join(", ")
    }

    fn header(
        &self,
        file: &str,
        seed: u64,
        particles: usize,
        truth: &Option<BTreeMap<String, f64>>,
        prior: &BeliefSummary,
    ) {
        println!("seqasub run {file} (seed {seed}, {particles} particles)");
        if let Some(truth) = truth {
            let shown = |k: &str, v: f64| {
                let values = self.names.iter().position(|n| n == k).and_then(|i| self.values.get(i));
                match values
                    .filter(|v| !v.is_empty())
                    .and_then(|values| values.get(v as usize))
                {
                    Some(name) if v >= 0.0 && v.fract() == 0.0 => format!("{k}={name}"),
                    _ => format!("{k}={v:.4}"),
                }
            };
            let t: Vec<String> = truth.iter().map(|(k, v)| shown(k, *v)).collect();
            println!("  truth: {}", t.join(", "));
        }
        println!("  prior std: {}", self.stds(&prior.std, &prior.probabilities));
    }

    fn task_entered(&self, task: &str, depth: usize, candidates: Option<usize>) {
        let indent = "  ".repeat(depth + 1);
        match candidates {
            Some(n) => println!("{indent}> {task} ({n} candidate actions)"),
            None => println!("{indent}> {task}"),
        }
    }

    fn choice(&self, task: &str, strategy: &str, scores: &[ChildScore], chosen: &str) {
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

    fn action(
        &self,
        step: usize,
        task: &str,
        index: usize,
        observation: &Observation,
        tail: f64,
        top: &[CandidateScore],
        belief: &BeliefSummary,
        withheld: usize,
    ) {
        let seen = match observation.distance {
            Some(d) if observation.fired => format!("fired at {:.1} mm", d * 1000.0),
            _ => "no event".to_string(),
        };
        let seen = match observation.force {
            Some(f) => format!("{seen}, force {f:.1} N"),
            None => seen,
        };
        let score = top.first().map_or(String::new(), |c| {
            format!("gain {:.3} nats, score {:.3}", c.gain, c.score)
        });
        let withheld = match withheld {
            0 => String::new(),
            n => format!(" ({n} withheld as unsafe)"),
        };
        println!(
            "      #{step} {task}[{index}] {score}{withheld}: {seen}, ESS {:.0}",
            belief.ess
        );
        if let Some(c) = &observation.collision {
            println!(
                "         COLLISION: {} ran into an object at [{:.4}, {:.4}, {:.4}] m",
                c.leg, c.at[0], c.at[1], c.at[2]
            );
        }
        if tail < seqasub::SURPRISING_TAIL {
            println!("         surprising: tail probability {tail:.1e} under the belief before it");
        }
        println!("         std: {}", self.stds(&belief.std, &belief.probabilities));
    }

    fn assimilated(
        &self,
        stages: usize,
        lowest_ess: f64,
        sweeps: usize,
        acceptance: f64,
        distinct: usize,
        truncated: bool,
    ) {
        println!(
            "         assimilated in {stages} stage{} (lowest ESS {lowest_ess:.0}), {sweeps} Metropolis sweep{} ({:.0} % accepted), {distinct} distinct particles{}",
            if stages == 1 { "" } else { "s" },
            if sweeps == 1 { "" } else { "s" },
            acceptance * 100.0,
            if truncated {
                "; the stage cap forced the last stage"
            } else {
                ""
            }
        )
    }

    fn second_opinion(
        &self,
        reason: &str,
        share: f64,
        mean_gap: f64,
        std_before: &[f64],
        std_after: &[f64],
        stages: usize,
    ) {
        let why = if reason.is_empty() {
            String::new()
        } else {
            format!(" ({})", one_line(reason))
        };
        println!(
            "      ? second opinion{why}: re-filtered from the prior in {stages} stages; it holds {:.0} % of the merged set, its means {mean_gap:.1} std from the belief's",
            share * 100.0
        );
        if std_before != std_after {
            println!("         std: {}", self.stds(std_after, &[]));
        }
    }

    fn recovery(&self, r: Refiltered<'_>) {
        let evidence = |e: Option<f64>| e.map_or("-inf".to_string(), |e| format!("{e:.1}"));
        let verdict = if r.kept {
            format!(
                "kept the new set (log evidence {} -> {} nats; the observation's tail under it {:.1e})",
                evidence(r.evidence_before),
                evidence(r.evidence_after),
                r.tail_after
            )
        } else {
            format!(
                "kept the old set (log evidence {} against {} nats)",
                evidence(r.evidence_before),
                evidence(r.evidence_after)
            )
        };
        println!(
            "      ! step {}: {}; re-filtered from the prior in {} stages, {} sweeps: {verdict}{}",
            r.step,
            r.reason,
            r.stages,
            r.sweeps,
            if r.explained_after {
                ""
            } else {
                "; some observation is still unexplained"
            }
        );
    }

    fn task_left(&self, task: &str, succeeded: bool, reason: &str, actions: usize) {
        println!(
            "    < {task}: {} after {actions} ({})",
            if succeeded { "succeeded" } else { "FAILED" },
            one_line(reason)
        );
    }

    fn goal(&self, target: &[f64; 3], error_m: Option<f64>) {
        match error_m {
            Some(e) => println!("  goal {}: error {:.1} mm", fmt_point(target), e * 1000.0),
            None => println!("  goal {}", fmt_point(target)),
        }
    }
}

impl Observer for Narrator {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        if self.quiet {
            return Ok(());
        }
        match event {
            Event::Header {
                file,
                seed,
                particles,
                truth,
                prior,
                ..
            } => self.header(file, *seed, *particles, truth, prior),
            Event::TaskEntered {
                task,
                depth,
                candidates,
            } => self.task_entered(task, *depth, *candidates),
            Event::Choice {
                task,
                strategy,
                scores,
                chosen,
            } => self.choice(task, strategy, scores, chosen),
            Event::Action {
                step,
                task,
                index,
                observation,
                tail,
                top,
                belief,
                withheld,
                ..
            } => self.action(*step, task, *index, observation, *tail, top, belief, *withheld),
            Event::Assimilated {
                stages,
                lowest_ess,
                sweeps,
                acceptance,
                distinct,
                truncated,
                ..
            } => self.assimilated(*stages, *lowest_ess, *sweeps, *acceptance, *distinct, *truncated),
            Event::SecondOpinion {
                reason,
                share,
                mean_gap,
                std_before,
                std_after,
                stages,
                ..
            } => self.second_opinion(reason, *share, *mean_gap, std_before, std_after, *stages),
            Event::Recovery {
                step,
                reason,
                explained_after,
                kept,
                evidence_before,
                evidence_after,
                tail_after,
                stages,
                sweeps,
            } => self.recovery(Refiltered {
                step: *step,
                reason,
                explained_after: *explained_after,
                kept: *kept,
                evidence_before: *evidence_before,
                evidence_after: *evidence_after,
                tail_after: *tail_after,
                stages: *stages,
                sweeps: *sweeps,
            }),
            Event::TaskLeft {
                task,
                succeeded,
                reason,
                actions,
            } => self.task_left(task, *succeeded, reason, *actions),
            Event::Goal { target, error_m, .. } => self.goal(target, *error_m),
            Event::Infeasible {
                step,
                task,
                index,
                reason,
                ..
            } => println!(
                "      - {task}[{index}] infeasible for the robot at step {step}: {}; trying the next best",
                one_line(reason)
            ),
            Event::Drawn { known, starts, .. } => println!(
                "      drew {} candidates from {} sampler{}, aimed with {} values known at the start",
                starts.len(),
                known.len(),
                if known.len() == 1 { "" } else { "s" },
                known.iter().map(Vec::len).sum::<usize>()
            ),
            Event::Relocated { step, at, .. } => println!(
                "      @ before step {step} the backend says the probe is at [{:.3}, {:.3}, {:.3}]",
                at[0], at[1], at[2]
            ),
            // An event this narrator does not know yet (the log keeps it): nothing to say.
            _ => {}
        }
        Ok(())
    }
}

/// Says on a terminal that a run is still working: a spinner on stderr once a step (a selection,
/// an assimilation, a bridge's motion) has gone a second without an event, cleared at the next
/// event before anything else is printed. Off a terminal it draws nothing, unless
/// `SEQASUB_PROGRESS=1` asks for a plain line every two quiet seconds instead.
pub struct Heartbeat {
    state: std::sync::Arc<HeartbeatState>,
    thread: Option<std::thread::JoinHandle<()>>,
}

struct HeartbeatState {
    started: std::time::Instant,
    /// Milliseconds since `started` of the last event.
    last_event_ms: std::sync::atomic::AtomicU64,
    /// Primitive actions executed so far.
    steps: std::sync::atomic::AtomicUsize,
    done: std::sync::atomic::AtomicBool,
    /// The spinner, while one is shown.
    spinner: std::sync::Mutex<Option<indicatif::ProgressBar>>,
}

/// Seconds without an event before the spinner appears on a terminal.
const SPINNER_SECONDS: u64 = 1;
/// Seconds without an event between the plain lines of `SEQASUB_PROGRESS=1`.
const QUIET_SECONDS: u64 = 2;

impl Heartbeat {
    /// Start watching (see [`Heartbeat`]).
    pub fn start() -> Heartbeat {
        use std::io::IsTerminal;
        use std::sync::atomic::Ordering;
        let state = std::sync::Arc::new(HeartbeatState {
            started: std::time::Instant::now(),
            last_event_ms: std::sync::atomic::AtomicU64::new(0),
            steps: std::sync::atomic::AtomicUsize::new(0),
            done: std::sync::atomic::AtomicBool::new(false),
            spinner: std::sync::Mutex::new(None),
        });
        let terminal = std::io::stderr().is_terminal();
        let plain = !terminal && std::env::var_os("SEQASUB_PROGRESS").is_some_and(|v| v == "1");
        let thread = (terminal || plain).then(|| {
            let state = state.clone();
            std::thread::spawn(move || {
                let mut said_at = 0u64;
                while !state.done.load(Ordering::Relaxed) {
                    std::thread::sleep(std::time::Duration::from_millis(100));
                    let now = state.started.elapsed().as_millis() as u64;
                    let quiet_ms = now.saturating_sub(state.last_event_ms.load(Ordering::Relaxed));
                    let step = state.steps.load(Ordering::Relaxed) + 1;
                    if terminal && quiet_ms >= 1000 * SPINNER_SECONDS {
                        let Ok(mut spinner) = state.spinner.lock() else { return };
                        if spinner.is_none() {
                            let bar = indicatif::ProgressBar::new_spinner();
                            if let Ok(style) = indicatif::ProgressStyle::with_template("  {spinner} {msg} {elapsed}") {
                                bar.set_style(style);
                            }
                            bar.set_message(format!("working on step {step}"));
                            bar.enable_steady_tick(std::time::Duration::from_millis(120));
                            *spinner = Some(bar);
                        }
                    } else if plain
                        && quiet_ms / 1000 >= QUIET_SECONDS
                        && now.saturating_sub(said_at) >= 1000 * QUIET_SECONDS
                    {
                        said_at = now;
                        eprintln!(
                            "  ... still working on step {step} ({} s since the last event)",
                            quiet_ms / 1000
                        );
                    }
                }
            })
        });
        Heartbeat { state, thread }
    }

    /// Clear the spinner, if one is shown.
    fn clear(&self) {
        if let Ok(mut spinner) = self.state.spinner.lock()
            && let Some(bar) = spinner.take()
        {
            bar.finish_and_clear();
        }
    }
}

impl Observer for Heartbeat {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        use std::sync::atomic::Ordering;
        let now = self.state.started.elapsed().as_millis() as u64;
        self.state.last_event_ms.store(now, Ordering::Relaxed);
        if let Event::Action { step, .. } = event {
            self.state.steps.store(*step, Ordering::Relaxed);
        }
        self.clear();
        Ok(())
    }
}

impl Drop for Heartbeat {
    fn drop(&mut self) {
        self.state.done.store(true, std::sync::atomic::Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
        self.clear();
    }
}

/// A `recovery` event's fields, for its line of narration.
struct Refiltered<'e> {
    step: usize,
    reason: &'e str,
    explained_after: bool,
    kept: bool,
    evidence_before: Option<f64>,
    evidence_after: Option<f64>,
    tail_after: f64,
    stages: usize,
    sweeps: usize,
}
