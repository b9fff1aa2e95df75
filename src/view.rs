//! One self-contained HTML page of a run (scripts, styles and data inline; no network), for
//! `seqasub view LOG` and the Python package's `seqasub.view`. The log is run again against its
//! own observations (as `replay` does) to recover what it does not record: a weighted sample of
//! the hypotheses after every step and the geometry of every selection's candidates. The page
//! gives the run's verdict (localised or not, consistent, each unmet threshold), draws the world
//! in 3D (three.js, inlined: the true solids and meshes, the hypotheses, the probe's path with
//! flights dashed, contacts, releases and blocked slides apart), and from above and from the
//! side, a step slider (arrow keys, `#step=N`), each parameter's mean and standard deviation
//! against the step, and the task tree's states with the higher-level scores.

use crate::interp::{RunReport, Selection};
use crate::log::Event;
use crate::reopen::Reopened;
use seqasub_lang::tree::{Dimension, TaskKind, TaskTree};
use serde::Serialize;
use std::collections::BTreeMap;

/// Hypotheses drawn per step (a systematic sample of the weighted set).
const HYPOTHESES: usize = 24;
/// Candidates shown per step, best first.
const CANDIDATES: usize = 8;

/// The page's data, written into it as one JSON object.
#[derive(Serialize)]
struct Page {
    file: String,
    seed: u64,
    particles: usize,
    backend: String,
    policy: String,
    params: Vec<ParamView>,
    truth: Option<Vec<f64>>,
    /// The true world's outlines, from above and from the side, when the log knows it.
    truth_shapes: Option<Shapes>,
    floor: Option<f64>,
    /// The probe ball's radius (m).
    probe_radius: f64,
    /// The surfaces the 3D scene draws, each once; solids refer to them by index.
    surfaces: Vec<SurfaceView>,
    /// The run's verdict, from the replay's report (absent when the log does not replay).
    verdict: Option<Verdict>,
    tasks: Vec<TaskView>,
    steps: Vec<StepView>,
    goal: Option<GoalView>,
    /// What the replay could not show, in words (empty when it replayed).
    notice: Option<String>,
}

#[derive(Serialize)]
struct ParamView {
    name: String,
    /// Display unit and the factor from SI to it.
    unit: &'static str,
    scale: f64,
    /// A discrete parameter's value names (empty for a continuous one).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    values: Vec<String>,
}

#[derive(Serialize, Default)]
struct Shapes {
    /// Per solid, its outline on x-y.
    top: Vec<Vec<[f32; 2]>>,
    /// Per solid, its outline on x-z.
    side: Vec<Vec<[f32; 2]>>,
    /// Per solid, its surface (an index into `Page::surfaces`) and placement, for the 3D scene.
    solids: Vec<Placed>,
}

/// A solid of the 3D scene: which surface, and the rows `[A | b]` of `world = A local + b`,
/// flattened.
#[derive(Serialize)]
struct Placed {
    s: usize,
    m: [f32; 12],
}

/// Triangles in a solid's own frame: `v` the vertices' coordinates (x, y, z, x, ...), `t` the
/// triangles' vertex indices.
#[derive(Serialize)]
struct SurfaceView {
    v: Vec<f32>,
    t: Vec<u32>,
}

/// Every surface drawn, each once, by its shape key.
#[derive(Default)]
struct Surfaces {
    index: BTreeMap<crate::world::ShapeKey, usize>,
    list: Vec<SurfaceView>,
}

impl Surfaces {
    fn place(&mut self, solid: &crate::world::Solid) -> Placed {
        let key = solid.shape_key();
        let s = match self.index.get(&key) {
            Some(&s) => s,
            None => {
                let surface = solid.surface();
                self.list.push(SurfaceView {
                    v: surface.vertices.iter().flatten().map(|&x| x as f32).collect(),
                    t: surface.triangles.iter().flatten().copied().collect(),
                });
                self.index.insert(key, self.list.len() - 1);
                self.list.len() - 1
            }
        };
        let a = solid.placement();
        Placed {
            s,
            // To the micrometre (and a millionth of the rotation's entries): enough to draw, and
            // short in the page.
            m: std::array::from_fn(|k| ((a[k / 4][k % 4] * 1e6).round() / 1e6) as f32),
        }
    }
}

/// What the run concluded: localised (every threshold met and consistent) or not, and why not.
#[derive(Serialize)]
struct Verdict {
    localised: bool,
    thresholds_met: bool,
    consistent: bool,
    consistency_p: f64,
    modes: usize,
    /// The report's warnings: each unmet threshold (with its value), each inconsistency.
    warnings: Vec<String>,
}

#[derive(Serialize)]
struct TaskView {
    name: String,
    depth: usize,
    kind: &'static str,
    localizes: Vec<String>,
}

#[derive(Serialize, Default)]
struct StepView {
    step: usize,
    /// The belief after the step (the prior at step 0).
    mean: Vec<f64>,
    std: Vec<f64>,
    /// Each discrete parameter's values' probabilities (empty without discrete parameters).
    probabilities: Vec<Vec<f64>>,
    hypotheses: Vec<Shapes>,
    action: Option<ActionView>,
    candidates: Vec<CandidateView>,
    /// Every task's state once the step is done: waiting, running, succeeded, failed.
    states: Vec<&'static str>,
    /// The higher-level choices made since the step before.
    choices: Vec<ChoiceView>,
    /// The assimilation's and the checks' events of the step, in words.
    notes: Vec<String>,
}

#[derive(Serialize)]
struct ActionView {
    task: String,
    index: usize,
    /// The transfer's path, then the guarded motion from its start to where it ended.
    path: Vec<[f64; 3]>,
    start: [f64; 3],
    end: [f64; 3],
    fired: bool,
    guard: &'static str,
    /// A slide that ran into something rather than losing its support.
    blocked: bool,
    /// Where the contact was, when the backend says.
    contact: Option<[f64; 3]>,
    distance: Option<f64>,
    tail: f64,
}

#[derive(Serialize)]
struct CandidateView {
    index: usize,
    gain: f64,
    score: f64,
    start: [f64; 3],
    end: [f64; 3],
    chosen: bool,
}

#[derive(Serialize)]
struct ChoiceView {
    task: String,
    strategy: String,
    chosen: String,
    scores: Vec<(String, bool, f64, f64, Option<f64>)>,
}

#[derive(Serialize)]
struct GoalView {
    target: [f64; 3],
    error_m: Option<f64>,
}

/// A page of a run: its HTML, how many steps it shows, the hierarchy file it ran, and why it
/// shows no hypotheses when it does not.
#[derive(Clone, Debug)]
pub struct Viewed {
    /// The whole page.
    pub html: String,
    /// The primitive actions it shows.
    pub steps: usize,
    /// The hierarchy file the log names.
    pub file: String,
    /// Why the hypotheses and candidates are not shown (the log does not replay identically
    /// with this seqasub, or could not be run again).
    pub notice: Option<String>,
}

/// The page of a reopened log ([`crate::reopen::open`]); `Err` only when its data cannot be
/// written as JSON.
pub fn page_of(rebuilt: &Reopened) -> Result<Viewed, String> {
    let config = rebuilt.config.clone().with_step_snapshots(true).with_selections(true);
    let (events, result) = rebuilt.rerun(config);
    let recorded = &rebuilt.recording.events;
    // The page shows the log's own events; the replay adds the hypotheses and candidates, and
    // only where it agrees with the log.
    let agrees = rebuilt.agrees(&events);
    let (report, notice) = match result {
        Ok(report) if agrees => (Some(report), None),
        Ok(_) => (
            None,
            Some(
                "the log does not replay identically with this seqasub: hypotheses and candidates are not shown".into(),
            ),
        ),
        Err(e) => (
            None,
            Some(format!(
                "the log could not be run again ({e}): hypotheses and candidates are not shown"
            )),
        ),
    };
    let page = page(&rebuilt.tree, recorded, report.as_ref(), notice);
    let json = serde_json::to_string(&page).map_err(|e| format!("the page's data: {e}"))?;
    Ok(Viewed {
        html: render(&json, &page.file),
        steps: page.steps.len().saturating_sub(1),
        file: page.file.clone(),
        notice: page.notice.clone(),
    })
}

/// The page's HTML: the template with the data in place. `</` in the JSON is escaped so that no
/// string of the log can close the script element.
fn render(json: &str, title: &str) -> String {
    let safe = json.replace("</", "<\\/");
    let title: String = title
        .chars()
        .map(|c| match c {
            '<' => "&lt;".to_string(),
            '>' => "&gt;".to_string(),
            '&' => "&amp;".to_string(),
            '"' => "&quot;".to_string(),
            c if c.is_control() => "?".to_string(),
            c => c.to_string(),
        })
        .collect();
    fill(
        include_str!("view.html"),
        &[("{{TITLE}}", &title), ("{{THREE}}", THREE), ("{{DATA}}", &safe)],
    )
}

/// three.js as the page inlines it: the part of the library the page uses, bundled from npm by
/// `src/viewer/bundle.sh` (MIT licence, `src/viewer/LICENSE-three`).
const THREE: &str = include_str!("viewer/three.bundle.js");

/// `template` with each placeholder replaced once, in one pass: a value that contains another
/// placeholder's text is never replaced again.
fn fill(template: &str, values: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(template.len() + values.iter().map(|(_, v)| v.len()).sum::<usize>());
    let mut rest = template;
    loop {
        let next = values
            .iter()
            .filter_map(|(key, value)| rest.find(key).map(|at| (at, *key, *value)))
            .min_by_key(|(at, _, _)| *at);
        match next {
            Some((at, key, value)) => {
                out.push_str(&rest[..at]);
                out.push_str(value);
                rest = &rest[at + key.len()..];
            }
            None => {
                out.push_str(rest);
                return out;
            }
        }
    }
}

fn unit(d: Dimension) -> (&'static str, f64) {
    match d {
        Dimension::Length => ("mm", 1000.0),
        Dimension::Angle => ("deg", 180.0 / std::f64::consts::PI),
        Dimension::Dimensionless => ("", 1.0),
    }
}

fn shapes(tree: &TaskTree, params: &[f64], surfaces: &mut Surfaces) -> Shapes {
    let world = crate::world::World::new(tree, params);
    let outline = |axes: [usize; 2]| -> Vec<Vec<[f32; 2]>> {
        world
            .solids
            .iter()
            .map(|s| s.outline_on(axes).iter().map(|p| [p[0] as f32, p[1] as f32]).collect())
            .collect()
    };
    Shapes {
        top: outline([0, 1]),
        side: outline([0, 2]),
        solids: world.solids.iter().map(|s| surfaces.place(s)).collect(),
    }
}

/// Every task's depth, in the tree's order.
fn depths(tree: &TaskTree) -> Vec<usize> {
    let mut depth = vec![0; tree.tasks.len()];
    let mut stack = vec![(tree.root, 0)];
    let mut seen = vec![false; tree.tasks.len()];
    while let Some((t, d)) = stack.pop() {
        if t >= depth.len() || seen[t] {
            continue;
        }
        seen[t] = true;
        depth[t] = d;
        if let TaskKind::Higher { children, .. } = &tree.tasks[t].kind {
            for &c in children.iter().rev() {
                stack.push((c, d + 1));
            }
        }
    }
    depth
}

/// The tasks in depth-first order from the root (the order the page lists them in).
fn preorder(tree: &TaskTree) -> Vec<usize> {
    let mut order = Vec::new();
    let mut stack = vec![tree.root];
    let mut seen = vec![false; tree.tasks.len()];
    while let Some(t) = stack.pop() {
        if t >= seen.len() || seen[t] {
            continue;
        }
        seen[t] = true;
        order.push(t);
        if let TaskKind::Higher { children, .. } = &tree.tasks[t].kind {
            for &c in children.iter().rev() {
                stack.push(c);
            }
        }
    }
    order
}

fn page(tree: &TaskTree, events: &[Event], report: Option<&RunReport>, notice: Option<String>) -> Page {
    let (file, seed, particles, backend, policy, truth, prior) = match events.first() {
        Some(Event::Header {
            file,
            seed,
            particles,
            backend,
            policy,
            truth,
            prior,
            ..
        }) => (
            file.clone(),
            *seed,
            *particles,
            backend.clone(),
            policy.clone(),
            truth.clone(),
            prior.clone(),
        ),
        _ => Default::default(),
    };
    let truth: Option<Vec<f64>> = truth.and_then(|t| tree.params.iter().map(|p| t.get(&p.name).copied()).collect());
    let order = preorder(tree);
    let depth = depths(tree);
    let position: BTreeMap<&str, usize> = order
        .iter()
        .enumerate()
        .map(|(k, &t)| (tree.tasks[t].name.as_str(), k))
        .collect();
    let tasks = order
        .iter()
        .map(|&t| {
            let task = &tree.tasks[t];
            TaskView {
                name: task.name.clone(),
                depth: depth[t],
                kind: if matches!(task.kind, TaskKind::Higher { .. }) {
                    "higher"
                } else {
                    "lower"
                },
                localizes: task.localizes.iter().map(|&p| tree.params[p].name.clone()).collect(),
            }
        })
        .collect();
    // Hypotheses per step: the last snapshot taken at that step (a task's end comes after its
    // last action's), and the selection that chose each step's action.
    let mut hypotheses: BTreeMap<usize, &crate::interp::Snapshot> = BTreeMap::new();
    let mut selections: BTreeMap<usize, &Selection> = BTreeMap::new();
    if let Some(r) = report {
        for s in &r.snapshots {
            hypotheses.insert(s.step, s);
        }
        for s in &r.selections {
            // The last selection at a step is the one whose choice ran (an infeasible candidate
            // is dropped and the next selection made at the same step).
            selections.insert(s.step + 1, s);
        }
    }
    let mut surfaces = Surfaces::default();
    let mut sample = |step: usize| -> Vec<Shapes> {
        hypotheses
            .get(&step)
            .map(|s| {
                let every = (s.particles.len() / HYPOTHESES).max(1);
                s.particles
                    .iter()
                    .step_by(every)
                    .take(HYPOTHESES)
                    .map(|p| shapes(tree, p, &mut surfaces))
                    .collect()
            })
            .unwrap_or_default()
    };
    let mut states = vec!["waiting"; order.len()];
    let mut steps = vec![StepView {
        step: 0,
        mean: prior.mean.clone(),
        std: prior.std.clone(),
        probabilities: prior.probabilities.clone(),
        hypotheses: sample(0),
        states: states.clone(),
        ..StepView::default()
    }];
    let mut pending_choices = Vec::new();
    let mut goal = None;
    let set_state = |states: &mut Vec<&'static str>, task: &str, state: &'static str| {
        if let Some(&k) = position.get(task) {
            states[k] = state;
        }
    };
    for event in events.iter().skip(1) {
        match event {
            Event::TaskEntered { task, .. } => set_state(&mut states, task, "running"),
            Event::TaskLeft { task, succeeded, .. } => {
                set_state(&mut states, task, if *succeeded { "succeeded" } else { "failed" });
                if let Some(last) = steps.last_mut() {
                    last.states = states.clone();
                }
            }
            Event::Choice {
                task,
                strategy,
                scores,
                chosen,
            } => pending_choices.push(ChoiceView {
                task: task.clone(),
                strategy: strategy.clone(),
                chosen: chosen.clone(),
                scores: scores
                    .iter()
                    .map(|c| (c.child.clone(), c.eligible, c.gain, c.expected_cost, c.score))
                    .collect(),
            }),
            Event::Action {
                step,
                task,
                index,
                trajectory,
                observation,
                tail,
                top,
                belief,
                ..
            } => {
                let mut path = trajectory.transfer_path();
                path.push(observation.end);
                let candidates = selections
                    .get(step)
                    .map(|s| {
                        top.iter()
                            .take(CANDIDATES)
                            .filter_map(|c| {
                                let m = s.candidates.get(c.index)?;
                                Some(CandidateView {
                                    index: c.index,
                                    gain: c.gain,
                                    score: c.score,
                                    start: m.start,
                                    end: m.point_at(m.max_length),
                                    chosen: c.index == *index,
                                })
                            })
                            .collect()
                    })
                    .unwrap_or_default();
                steps.push(StepView {
                    step: *step,
                    mean: belief.mean.clone(),
                    std: belief.std.clone(),
                    probabilities: belief.probabilities.clone(),
                    hypotheses: sample(*step),
                    action: Some(ActionView {
                        task: task.clone(),
                        index: *index,
                        path,
                        start: trajectory.start,
                        end: observation.end,
                        fired: observation.fired,
                        guard: match trajectory.guard {
                            seqasub_lang::tree::Guard::Contact => "contact",
                            seqasub_lang::tree::Guard::Release => "release",
                        },
                        blocked: observation.blocked,
                        contact: observation.contact_point,
                        distance: observation.distance,
                        tail: *tail,
                    }),
                    candidates,
                    states: states.clone(),
                    choices: std::mem::take(&mut pending_choices),
                    notes: Vec::new(),
                });
            }
            Event::Assimilated {
                stages,
                lowest_ess,
                sweeps,
                ..
            } => note(
                &mut steps,
                format!("assimilated in {stages} stages (lowest ESS {lowest_ess:.0}), {sweeps} Metropolis sweeps"),
            ),
            Event::Recovery { reason, kept, .. } => note(
                &mut steps,
                format!(
                    "re-filtered from the prior ({reason}): kept the {} set",
                    if *kept { "new" } else { "old" }
                ),
            ),
            Event::SecondOpinion {
                task,
                share,
                mean,
                std_after,
                ..
            } => {
                note(
                    &mut steps,
                    format!(
                        "{task}: a second opinion from the prior holds {:.0} % of the merged set",
                        share * 100.0
                    ),
                );
                if let Some(last) = steps.last_mut() {
                    last.mean = mean.clone();
                    last.std = std_after.clone();
                }
            }
            Event::Infeasible {
                task, index, reason, ..
            } => note(
                &mut steps,
                format!("{task}[{index}] was infeasible for the robot: {reason}"),
            ),
            Event::Goal { target, error_m, .. } => {
                goal = Some(GoalView {
                    target: *target,
                    error_m: *error_m,
                })
            }
            _ => {}
        }
    }
    if let Some(last) = steps.last_mut() {
        last.states = states.clone();
        last.choices.extend(pending_choices);
    }
    Page {
        file,
        seed,
        particles,
        backend,
        policy,
        params: tree
            .params
            .iter()
            .map(|p| {
                let (unit, scale) = unit(p.dimension);
                ParamView {
                    name: p.name.clone(),
                    unit,
                    scale,
                    values: p.categories.iter().map(|c| c.name.clone()).collect(),
                }
            })
            .collect(),
        truth_shapes: truth.as_ref().map(|t| shapes(tree, t, &mut surfaces)),
        truth,
        floor: crate::world::World::new(tree, &prior.mean).floor,
        probe_radius: tree.probe.radius,
        surfaces: surfaces.list,
        verdict: report.map(|r| Verdict {
            localised: r.thresholds_met && r.consistent,
            thresholds_met: r.thresholds_met,
            consistent: r.consistent,
            consistency_p: r.consistency_p,
            modes: r.modes,
            warnings: r.warnings.clone(),
        }),
        tasks,
        steps,
        goal,
        notice,
    }
}

fn note(steps: &mut [StepView], text: String) {
    if let Some(last) = steps.last_mut() {
        last.notes.push(text);
    }
}
