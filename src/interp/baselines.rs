//! The policies SeqASUB is compared with (the paper's Section IV), run by the same interpreter
//! against the same backends, beliefs and logs. `docs/experiments.md` describes each for users.
//!
//! - `flat` (Javdani et al., ICRA 2013): one adaptive-submodular problem over motion-level
//!   trajectories. The hierarchy is ignored; its action sets are replaced by as many guarded
//!   motions as all its lower-level tasks have together, half downward from sampled starts above
//!   the prior's extent of the world's boxes, half horizontal at sampled heights within the prior's
//!   range of box tops, from sampled points outside that extent towards sampled points inside it
//!   (the paper's Fig. 2, right). The choice is greedy in information gain (over every parameter
//!   any task localises) per expected cost; the budget is the sum of the tasks' budgets; it stops
//!   when every task's localisation threshold holds.
//! - `dual-execution` (in the spirit of Toussaint et al., IROS 2014): one trajectory optimised for
//!   the prior mean (the first lower-level task's candidate with the least cost to the goal in the
//!   mean world), executed until contact (the next best if it misses), the contact kept for
//!   `DUAL_HOLD_STEPS` short re-touches, then the goal. The moment of release is a fixed heuristic,
//!   not optimised.
//! - `pomdp-qmdp` (the paper's full-POMDP baseline for the hand-table problem): at every decision
//!   the actions are the lower-level tasks' unexecuted candidates plus `QMDP_MACROS` macro actions,
//!   each the QMDP policy of one particle drawn from the belief (go straight to that particle's
//!   goal, guarded), and `stop` (go to the estimated goal). One-step look-ahead: an action's value
//!   is its expected path length plus, for every outcome (particles grouped by predicted
//!   observation in bins of one sigma), the QMDP value of the posterior at the outcome's end point:
//!   the cheapest of going to the estimated goal or to a macro action's goal, costed as path plus
//!   `QMDP_GOAL_WEIGHT` times the expected goal error. The cheapest action runs; `stop` ends it.
//! - `random`: the hierarchy as written, with a uniform choice among the eligible children and the
//!   unexecuted candidates (same terminations): a floor.

use super::{ActionSet, DEFAULT_MIN_GAIN, Interpreter, RunError, TaskReport};
use crate::belief::Belief;
use crate::gain::Sensor;
use crate::log::{CandidateScore, Event};
use crate::motion::Motion;
use crate::trajectory::distance;
use crate::world::{Shared, World};
use rand::RngExt;
use seqasub_lang::tree::{CostModel, Guard, TaskId, TaskKind, TaskTree, eval_vec};
use serde::{Deserialize, Serialize};

/// Re-touches that keep the contact in `dual-execution`.
pub const DUAL_HOLD_STEPS: usize = 3;
/// How far a re-touch backs off from the contact point (m); it moves twice that.
pub const DUAL_BACKOFF: f64 = 0.01;
/// Macro actions (particles' QMDP policies) per `pomdp-qmdp` decision.
pub const QMDP_MACROS: usize = 10;
/// Metres of path that one metre of expected goal error costs in the `pomdp-qmdp` values.
pub const QMDP_GOAL_WEIGHT: f64 = 10.0;
/// Room around the prior's extent of the world where `flat` starts its motions (m).
pub const FLAT_MARGIN: f64 = 0.1;

/// How a run chooses its actions. Every policy runs in the same interpreter with the same
/// belief, likelihood, backends and log; they differ in the choice only.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Policy {
    /// SeqASUB as the file says.
    #[default]
    Hierarchical,
    /// One adaptive-submodular problem over motion-level trajectories (Javdani et al. 2013).
    Flat,
    /// Macro actions of particles' QMDP policies, chosen by one-step look-ahead.
    PomdpQmdp,
    /// Seek contact on the prior mean's trajectory, hold it a fixed time, go to the goal.
    DualExecution,
    /// Uniform choice among eligible actions.
    Random,
}

impl Policy {
    /// Every policy, SeqASUB first.
    pub const ALL: [Policy; 5] = [
        Policy::Hierarchical,
        Policy::Flat,
        Policy::PomdpQmdp,
        Policy::DualExecution,
        Policy::Random,
    ];

    /// The name on the command line and in logs (`pomdp-qmdp`).
    pub fn name(self) -> &'static str {
        match self {
            Policy::Hierarchical => "hierarchical",
            Policy::Flat => "flat",
            Policy::PomdpQmdp => "pomdp-qmdp",
            Policy::DualExecution => "dual-execution",
            Policy::Random => "random",
        }
    }

    /// Parse a policy's name, with a suggestion for a near miss.
    pub fn parse(text: &str) -> Result<Policy, String> {
        let text = text.trim();
        if let Some(p) = Policy::ALL.iter().find(|p| p.name() == text) {
            return Ok(*p);
        }
        let names: Vec<&str> = Policy::ALL.iter().map(|p| p.name()).collect();
        let hint = seqasub_lang::diagnostics::suggest(text, names.iter().copied())
            .map_or(String::new(), |s| format!(" (did you mean `{s}`?)"));
        Err(format!(
            "`{text}` is not a policy{hint}; the policies are {}",
            names.join(", ")
        ))
    }

    /// Whether this policy can run on the tree, and if not, why.
    pub fn check(self, tree: &TaskTree) -> Result<(), String> {
        let goal = tree.tasks[tree.root].goal().is_some();
        let cannot = |why: String| Err(format!("policy `{}` cannot run on this file: {why}", self.name()));
        match self {
            Policy::Hierarchical | Policy::Random => Ok(()),
            Policy::Flat => {
                if tree.shapes.iter().any(|s| s.is_solid()) {
                    Ok(())
                } else {
                    cannot("it samples its motions around the world's solids, and the world has none".into())
                }
            }
            Policy::DualExecution => {
                if !goal {
                    return cannot("the root task has no goal to go to".into());
                }
                if first_seeking_task(tree).is_none() {
                    return cannot(
                        "it needs a lower-level task whose motions seek contact from starts of their own".into(),
                    );
                }
                Ok(())
            }
            Policy::PomdpQmdp => {
                if !goal {
                    return cannot("the root task has no goal, and its values are costs to the goal".into());
                }
                for t in &tree.tasks {
                    if let Some(&task) = t.anchors().first() {
                        return cannot(format!(
                            "task `{}` starts at `{}`'s contact, an action set that only the hierarchy defines \
                             (the QMDP baseline is the paper's hand-table comparison)",
                            t.name, tree.tasks[task].name
                        ));
                    }
                }
                Ok(())
            }
        }
    }
}

impl std::fmt::Display for Policy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Policy {
    type Err = String;
    fn from_str(s: &str) -> Result<Policy, String> {
        Policy::parse(s)
    }
}

/// The lower-level tasks, in the tree's order.
fn lower_tasks(tree: &TaskTree) -> Vec<TaskId> {
    (0..tree.tasks.len())
        .filter(|&t| matches!(tree.tasks[t].kind, TaskKind::Lower { .. }))
        .collect()
}

/// The first lower-level task whose motions seek contact from starts of their own.
fn first_seeking_task(tree: &TaskTree) -> Option<TaskId> {
    lower_tasks(tree).into_iter().find(|&t| match &tree.tasks[t].kind {
        TaskKind::Lower { samplers, .. } => {
            samplers.iter().all(|s| s.guard == Guard::Contact) && tree.tasks[t].anchors().is_empty()
        }
        TaskKind::Higher { .. } => false,
    })
}

/// The extent of the world's boxes over a belief's particles: footprint `[x_lo, y_lo]`,
/// `[x_hi, y_hi]`, and the range of the tops.
struct Extent {
    low: [f64; 2],
    high: [f64; 2],
    top: [f64; 2],
    bottom: f64,
}

fn extent(tree: &TaskTree, belief: &Belief) -> Option<Extent> {
    let mut e = Extent {
        low: [f64::INFINITY; 2],
        high: [f64::NEG_INFINITY; 2],
        top: [f64::INFINITY, f64::NEG_INFINITY],
        bottom: f64::INFINITY,
    };
    let (shared, mut world) = (Shared::new(tree), World::default());
    for i in 0..belief.len() {
        world.rebuild_with(tree, belief.particle(i), &shared);
        for solid in &world.solids {
            let (low, high) = solid.aabb();
            e.low[0] = e.low[0].min(low[0]);
            e.low[1] = e.low[1].min(low[1]);
            e.high[0] = e.high[0].max(high[0]);
            e.high[1] = e.high[1].max(high[1]);
            e.top[0] = e.top[0].min(high[2]);
            e.top[1] = e.top[1].max(high[2]);
            e.bottom = e.bottom.min(world.floor.unwrap_or(low[2]));
        }
    }
    e.low[0].is_finite().then_some(e)
}

/// The `flat` baseline's motions (module doc).
fn flat_candidates(tree: &TaskTree, belief: &Belief, count: usize, rng: &mut impl RngExt) -> Vec<Motion> {
    let Some(e) = extent(tree, belief) else {
        return Vec::new();
    };
    let speed = tree.probe.speed;
    let uniform = |rng: &mut dyn FnMut(f64, f64) -> f64, a: f64, b: f64| if b > a { rng(a, b) } else { a };
    let mut draw = |a: f64, b: f64| rng.random_range(a..b);
    let high = tree.probe.home[2].max(e.top[1] + FLAT_MARGIN);
    let down = count.div_ceil(2);
    let mut out = Vec::with_capacity(count);
    for _ in 0..down {
        let x = uniform(&mut draw, e.low[0], e.high[0]);
        let y = uniform(&mut draw, e.low[1], e.high[1]);
        out.push(Motion {
            start: [x, y, high],
            direction: [0.0, 0.0, -1.0],
            max_length: (high - e.bottom).max(FLAT_MARGIN),
            guard: Guard::Contact,
            speed,
            noise: None,
            miss: None,
            on_surface: false,
        });
    }
    let centre = [(e.low[0] + e.high[0]) / 2.0, (e.low[1] + e.high[1]) / 2.0];
    let reach = 0.5 * ((e.high[0] - e.low[0]).powi(2) + (e.high[1] - e.low[1]).powi(2)).sqrt() + FLAT_MARGIN;
    for _ in down..count {
        let z = uniform(&mut draw, e.top[0], e.top[1]);
        let heading = draw(0.0, std::f64::consts::TAU);
        let start = [centre[0] + reach * heading.cos(), centre[1] + reach * heading.sin(), z];
        let target = [
            uniform(&mut draw, e.low[0], e.high[0]),
            uniform(&mut draw, e.low[1], e.high[1]),
        ];
        let (dx, dy) = (target[0] - start[0], target[1] - start[1]);
        let norm = (dx * dx + dy * dy).sqrt().max(1e-12);
        out.push(Motion {
            start,
            direction: [dx / norm, dy / norm, 0.0],
            max_length: 2.0 * reach,
            guard: Guard::Contact,
            speed,
            noise: None,
            miss: None,
            on_surface: false,
        });
    }
    out
}

impl Interpreter<'_, '_> {
    /// Whether every lower-level task's localisation threshold holds.
    fn all_localised(&self, tasks: &[TaskId]) -> Option<String> {
        let mut held = Vec::new();
        for &t in tasks {
            let task = &self.tree.tasks[t];
            if task.has_localisation() {
                held.push(self.localised(&task.until)?);
            }
        }
        (!held.is_empty()).then(|| held.join("; "))
    }

    /// Record a baseline's single pseudo-task.
    fn close(&mut self, name: &str, succeeded: bool, reason: String, actions: usize) -> Result<(), RunError> {
        self.ledger.reports.push(TaskReport {
            task: name.to_string(),
            succeeded,
            reason: reason.clone(),
            actions,
        });
        self.emit(Event::TaskLeft {
            task: name.to_string(),
            succeeded,
            reason,
            actions,
        })?;
        self.snapshot(name);
        Ok(())
    }

    /// The totals of the lower-level tasks' action sets: candidates and budget.
    fn totals(&self, tasks: &[TaskId]) -> (usize, usize) {
        let mut count = 0;
        let mut budget = 0;
        for &t in tasks {
            let task = &self.tree.tasks[t];
            if matches!(task.kind, TaskKind::Lower { .. }) {
                let n = task.candidate_count();
                count += n;
                budget += task.budget().unwrap_or(n).min(n);
            }
        }
        (count, budget)
    }

    pub(super) fn execute_flat(&mut self) -> Result<(), RunError> {
        const NAME: &str = "Flat";
        let tree = self.tree;
        let tasks = lower_tasks(tree);
        let (count, budget) = self.totals(&tasks);
        let mut localizes: Vec<usize> = tasks.iter().flat_map(|&t| tree.tasks[t].localizes.clone()).collect();
        localizes.sort_unstable();
        localizes.dedup();
        let first = tree.tasks[tasks[0]].cost;
        let cost = if tasks.iter().all(|&t| tree.tasks[t].cost == first) {
            first
        } else {
            CostModel::Unit
        };
        let candidates = flat_candidates(tree, &self.assimilation.belief, count, &mut self.rng);
        self.ledger.task_order.push(NAME.to_string());
        self.emit(Event::TaskEntered {
            task: NAME.to_string(),
            depth: 0,
            candidates: Some(candidates.len()),
        })?;
        let localised = |me: &Self| me.all_localised(&tasks);
        let (done, reason) = self.greedy_actions(
            ActionSet {
                task: None,
                name: NAME,
                candidates: &candidates,
                localizes: &localizes,
                cost,
                budget: Some(budget),
                min_gain: DEFAULT_MIN_GAIN,
            },
            &localised,
        )?;
        let succeeded = localised(self).is_some();
        self.close(NAME, succeeded, reason, done)
    }

    pub(super) fn execute_dual(&mut self) -> Result<(), RunError> {
        let tree = self.tree;
        let task = first_seeking_task(tree).ok_or_else(|| RunError::Internal("dual-execution: no task".into()))?;
        let t = &tree.tasks[task];
        self.ledger.task_order.push(t.name.clone());
        self.emit(Event::TaskEntered {
            task: t.name.clone(),
            depth: 0,
            candidates: Some(t.candidate_count()),
        })?;
        let candidates = self.draw(task)?.map_err(RunError::Internal)?;
        let order = self.timed(|me| {
            let mean = me.assimilation.belief.mean();
            let world = World::new(tree, &mean);
            let goal = tree.tasks[tree.root]
                .goal()
                .map_or(me.planner.probe, |g| eval_vec(g, &mean));
            let mut scored: Vec<(f64, usize)> = candidates
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    let travel = world
                        .observe(tree.probe.radius, &c.segment())
                        .map_or(c.max_length, |e| e.distance);
                    let end = along(c, travel);
                    (distance(me.planner.probe, c.start) + travel + distance(end, goal), i)
                })
                .collect();
            scored.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            scored
        });
        let budget = t.budget().unwrap_or(candidates.len()).min(candidates.len());
        let mut done = 0;
        let mut contact: Option<Motion> = None;
        let mut withheld = 0;
        for &(cost, index) in &order {
            if done >= budget || self.capped() {
                break;
            }
            let c = candidates[index];
            // Held to the safety of every policy: a start or transfer the belief finds unsafe is
            // passed over.
            let mut only = vec![true; candidates.len()];
            only[index] = false;
            if !self.safe_candidates(&candidates, &only)[index] {
                withheld += 1;
                continue;
            }
            let preds = self.predict_one(&c);
            let top = vec![CandidateScore {
                index,
                gain: 0.0,
                cost,
                score: -cost,
            }];
            // An infeasible candidate counts against the budget here: the order is tried once.
            let safety = super::Safety {
                planned: None,
                withheld: std::mem::take(&mut withheld),
            };
            let observation = self.perform(Some(task), &t.name, index, c, t.cost, &preds, top, None, safety)?;
            done += 1;
            if observation.is_some_and(|o| o.fired) {
                contact = Some(c);
                break;
            }
        }
        let mut held = 0;
        if let Some(c) = contact {
            while held < DUAL_HOLD_STEPS && done < budget && !self.capped() {
                let start = along(
                    &Motion {
                        start: self.planner.probe,
                        ..c
                    },
                    -DUAL_BACKOFF,
                );
                // Backed off along the motion that touched: a start on the path the probe has just
                // swept, held (as a start read from a contact is) only to lie in no solid.
                let touch = Motion {
                    start,
                    max_length: 2.0 * DUAL_BACKOFF,
                    on_surface: true,
                    ..c
                };
                let preds = self.predict_one(&touch);
                let performed = self.perform(
                    Some(task),
                    &t.name,
                    candidates.len() + held,
                    touch,
                    t.cost,
                    &preds,
                    Vec::new(),
                    None,
                    Default::default(),
                )?;
                held += 1;
                done += 1;
                if performed.is_none() {
                    break;
                }
            }
        }
        let reason = match contact {
            Some(_) => format!("contact kept for {held} re-touch{}", if held == 1 { "" } else { "es" }),
            None => "no motion made contact".to_string(),
        };
        // Success is judged against every task of the file, as for the other baselines.
        let succeeded = self.all_localised(&lower_tasks(tree)).is_some();
        self.planner.outcome[task] = Some(succeeded);
        self.close(&t.name.clone(), succeeded, reason, done)
    }

    /// The predicted observation of one candidate for every particle.
    pub(super) fn predict_one(&self, c: &Motion) -> Vec<f64> {
        let mut preds = super::predict(self.tree, &self.assimilation.belief, std::slice::from_ref(c), &[false]);
        preds.pop().unwrap_or_default()
    }

    pub(super) fn execute_qmdp(&mut self) -> Result<(), RunError> {
        const NAME: &str = "QMDP";
        const MACRO: &str = "Macro";
        let tree = self.tree;
        let tasks = lower_tasks(tree);
        let (_, budget) = self.totals(&tasks);
        let mut pool: Vec<(TaskId, Motion)> = Vec::new();
        for &t in &tasks {
            let drawn = self.draw(t)?.map_err(RunError::Internal)?;
            pool.extend(drawn.into_iter().map(|c| (t, c)));
        }
        let goal = tree.tasks[tree.root]
            .goal()
            .cloned()
            .ok_or_else(|| RunError::Internal("pomdp-qmdp: the root has no goal".into()))?;
        self.ledger.task_order.push(NAME.to_string());
        self.emit(Event::TaskEntered {
            task: NAME.to_string(),
            depth: 0,
            candidates: Some(pool.len()),
        })?;
        let mut executed = vec![false; pool.len()];
        let mut done = 0;
        let reason = loop {
            if done >= budget || self.capped() {
                break format!("budget of {done} actions spent");
            }
            let (choice, stop_value) = self.timed(|me| me.qmdp_choice(&pool, &executed, &goal));
            let Some((index, c, preds, value)) = choice else {
                break format!("stopping is cheapest (expected cost to go {stop_value:.3})");
            };
            let top = vec![CandidateScore {
                index,
                gain: 0.0,
                cost: value,
                score: -value,
            }];
            let (task, name, model) = match pool.get(index) {
                Some(&(t, _)) if !executed[index] => (Some(t), tree.tasks[t].name.as_str(), tree.tasks[t].cost),
                _ => (None, MACRO, CostModel::PathLength),
            };
            if index < pool.len() {
                executed[index] = true;
            }
            // An infeasible action counts against the budget, so that a macro action the robot
            // refuses cannot be chosen forever.
            self.perform(task, name, index, c, model, &preds, top, None, Default::default())?;
            done += 1;
        };
        let succeeded = self.all_localised(&tasks).is_some();
        self.close(NAME, succeeded, reason, done)
    }

    /// One `pomdp-qmdp` decision: the cheapest action by one-step look-ahead (index into the pool,
    /// or past it for a macro action; its predictions and value), or `None` when stopping is
    /// cheapest; and the value of stopping.
    #[allow(clippy::type_complexity)]
    fn qmdp_choice(
        &mut self,
        pool: &[(TaskId, Motion)],
        executed: &[bool],
        goal: &seqasub_lang::tree::VecExpr,
    ) -> (Option<(usize, Motion, Vec<f64>, f64)>, f64) {
        use rayon::prelude::*;
        let tree = self.tree;
        let n = self.assimilation.belief.len();
        let goals: Vec<[f64; 3]> = (0..n)
            .map(|i| eval_vec(goal, self.assimilation.belief.particle(i)))
            .collect();
        // Macro actions: particles at evenly spaced quantiles of the weight, from a random offset.
        let offset: f64 = self.planner.policy_rng.random::<f64>();
        let mut targets: Vec<[f64; 3]> = Vec::new();
        let mut cumulative = 0.0;
        let mut j = 0;
        for k in 0..QMDP_MACROS {
            let u = (k as f64 + offset) / QMDP_MACROS as f64;
            while j + 1 < n && cumulative + self.assimilation.belief.weights[j] < u {
                cumulative += self.assimilation.belief.weights[j];
                j += 1;
            }
            targets.push(goals[j]);
        }
        let mut actions: Vec<Motion> = pool.iter().map(|(_, c)| *c).collect();
        // The pool's candidates are held to the safety of every policy; a macro action starts
        // where the probe is.
        let safe = self.safe_candidates(&actions, executed);
        let mut mask: Vec<bool> = executed.iter().zip(&safe).map(|(e, s)| *e || !s).collect();
        for g in &targets {
            let length = distance(self.planner.probe, *g);
            if length > 1e-3 {
                actions.push(Motion {
                    start: self.planner.probe,
                    direction: [
                        (g[0] - self.planner.probe[0]) / length,
                        (g[1] - self.planner.probe[1]) / length,
                        (g[2] - self.planner.probe[2]) / length,
                    ],
                    max_length: length,
                    guard: Guard::Contact,
                    speed: tree.probe.speed,
                    noise: None,
                    miss: None,
                    // It starts where the probe is, perhaps resting on what it last touched:
                    // held only to lie in no solid.
                    on_surface: true,
                });
                mask.push(false);
            }
        }
        let weights = self.assimilation.belief.weights.clone();
        let estimate = weighted_goal(&weights, &goals);
        let stop = qmdp_value(&weights, &goals, &targets, estimate, self.planner.probe, true);
        let preds = super::predict(tree, &self.assimilation.belief, &actions, &mask);
        let probe = self.planner.probe;
        let values: Vec<Option<f64>> = (0..actions.len())
            .into_par_iter()
            .map(|a| {
                (!mask[a]).then(|| {
                    let c = &actions[a];
                    let sensor = Sensor::of(&tree.probe, c);
                    distance(probe, c.start) + lookahead(&weights, &preds[a], &goals, &targets, c, &sensor)
                })
            })
            .collect();
        let best = (0..actions.len())
            .filter_map(|a| values[a].map(|v| (v, a)))
            .min_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        match best {
            Some((v, a)) if v < stop => {
                let mut preds = preds;
                (Some((a, actions[a], std::mem::take(&mut preds[a]), v)), stop)
            }
            _ => (None, stop),
        }
    }
}

/// The point `travel` along a candidate's motion.
fn along(c: &Motion, travel: f64) -> [f64; 3] {
    [
        c.start[0] + c.direction[0] * travel,
        c.start[1] + c.direction[1] * travel,
        c.start[2] + c.direction[2] * travel,
    ]
}

fn weighted_goal(weights: &[f64], goals: &[[f64; 3]]) -> [f64; 3] {
    let mut g = [0.0; 3];
    for (w, p) in weights.iter().zip(goals) {
        for k in 0..3 {
            g[k] += w * p[k];
        }
    }
    g
}

/// The QMDP value of a belief (normalised `weights`) with the probe at `at`: the cheapest target
/// among the estimate and the macro actions' goals, costed as path plus `QMDP_GOAL_WEIGHT` times
/// the expected goal error. With `only_estimate`, the value of stopping now.
fn qmdp_value(
    weights: &[f64],
    goals: &[[f64; 3]],
    targets: &[[f64; 3]],
    estimate: [f64; 3],
    at: [f64; 3],
    only_estimate: bool,
) -> f64 {
    let cost = |t: [f64; 3]| {
        let error: f64 = weights.iter().zip(goals).map(|(w, g)| w * distance(t, *g)).sum();
        distance(at, t) + QMDP_GOAL_WEIGHT * error
    };
    let mut best = cost(estimate);
    if !only_estimate {
        for t in targets {
            best = best.min(cost(*t));
        }
    }
    best
}

/// The expected travel plus cost-to-go of one action: particles grouped by predicted observation
/// (bins of one sigma; no contact is one group), each group's posterior valued at its end point.
fn lookahead(
    weights: &[f64],
    preds: &[f64],
    goals: &[[f64; 3]],
    targets: &[[f64; 3]],
    c: &Motion,
    sensor: &Sensor,
) -> f64 {
    let mut groups: std::collections::BTreeMap<i64, (f64, f64)> = std::collections::BTreeMap::new();
    for (w, p) in weights.iter().zip(preds) {
        let key = if p.is_finite() {
            (p / sensor.sigma).floor() as i64
        } else {
            i64::MAX
        };
        let entry = groups.entry(key).or_insert((0.0, 0.0));
        entry.0 += w;
        entry.1 += w * if p.is_finite() { *p } else { 0.0 };
    }
    let mut total = 0.0;
    let mut posterior = vec![0.0; weights.len()];
    for (key, (mass, sum)) in groups {
        if mass <= 0.0 {
            continue;
        }
        let observed = if key == i64::MAX { f64::INFINITY } else { sum / mass };
        let mut norm = 0.0;
        for i in 0..weights.len() {
            posterior[i] = weights[i] * sensor.likelihood(observed, preds[i]);
            norm += posterior[i];
        }
        if norm <= 0.0 {
            continue;
        }
        posterior.iter_mut().for_each(|p| *p /= norm);
        let travel = if observed.is_finite() { observed } else { c.max_length };
        let end = along(c, travel);
        let estimate = weighted_goal(&posterior, goals);
        total += mass * (travel + qmdp_value(&posterior, goals, targets, estimate, end, false));
    }
    total
}
