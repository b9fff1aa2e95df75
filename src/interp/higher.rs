//! Higher-level tasks: choosing among children.
//!
//! Greedy (eq. 15): the eligible child with the largest `Delta(T) / E[c(T)]`. `Delta(T)` is the
//! entropy reduction over the parent's parameters if the child succeeds: the Gaussian approximation
//! of the belief with the child's parameters known to their target spread (the child's `std`
//! threshold, else half its `p(... +- tol)` tolerance, else ten times the entropy resolution) and
//! the others conditioned on them (the Schur complement). `E[c(T)]` follows the child's cost model:
//! `unit` 1 (eq. 17), `expected_actions` (N + 1) / 2 (eq. 16), `constant c` c, `path_length` the
//! distance to its first start plus half its maximum motion, `time` that over its speed, and for a
//! higher-level child without a cost clause the sum of its children's.
//!
//! POMDP (Section III-C.1): states are the sets of children that succeeded; choosing child `i`
//! succeeds with probability `1 - epsilon_i` (the `pomdp(epsilon ...)` option, else one minus the
//! child's `p(...) > q` level, else `DEFAULT_EPSILON`; for a higher-level child,
//! `1 - prod(1 - epsilon)` of its children) and otherwise leaves the state unchanged, at the
//! child's expected cost. Value iteration over the file's horizon minimises the expected cost to
//! reach the state where every child succeeded; a state short of it at the horizon costs
//! `MISSING_PENALTY` times the sum of all children's costs per missing child.

use super::{Interpreter, RunError};
use crate::belief::gaussian_entropy;
use crate::log::{ChildScore, Event};
use crate::trajectory::{distance, known_values};
use nalgebra::DMatrix;
use rand::RngExt;
use seqasub_lang::tree::{CostModel, Selection, StartSpec, TaskId, TaskKind, Termination, eval_vec};

pub const DEFAULT_EPSILON: f64 = 0.05;
pub const MISSING_PENALTY: f64 = 10.0;

impl Interpreter<'_, '_> {
    pub(super) fn execute_higher(&mut self, task: TaskId, depth: usize) -> Result<(bool, String, usize), RunError> {
        let tree = self.tree;
        let t = &tree.tasks[task];
        let TaskKind::Higher {
            children,
            select,
            requires,
            after,
            ..
        } = &t.kind
        else {
            return Err(RunError::Internal("not a higher-level task".into()));
        };
        let budget = t.budget();
        let has_localisation = t.has_localisation();
        let mut ran = vec![false; children.len()];
        let mut runs = 0usize;
        let reason = loop {
            if let Some(reason) = self.localised(&t.until) {
                return Ok((true, reason, runs));
            }
            if budget.is_some_and(|b| runs >= b) {
                break format!("budget of {runs} subtask{} spent", if runs == 1 { "" } else { "s" });
            }
            let succeeded: Vec<bool> = children
                .iter()
                .map(|&c| self.planner.outcome[c] == Some(true))
                .collect();
            let eligible: Vec<bool> = (0..children.len())
                .map(|k| {
                    !ran[k]
                        && requires[k].iter().all(|&r| succeeded[r])
                        && after.get(k).is_none_or(|a| a.iter().all(|&r| ran[r]))
                })
                .collect();
            if !eligible.iter().any(|e| *e) {
                break if ran.iter().all(|r| *r) {
                    "every child ran".to_string()
                } else {
                    "no child is eligible (a precondition failed)".to_string()
                };
            }
            let started = std::time::Instant::now();
            let costs: Vec<f64> = children.iter().map(|&c| self.task_expected_cost(c)).collect();
            let (scores, mut chosen, mut strategy) = match select {
                Selection::Greedy => {
                    let mut scores = Vec::new();
                    for (k, &c) in children.iter().enumerate() {
                        let gain = self.task_gain(&t.localizes, c);
                        scores.push(ChildScore {
                            child: tree.tasks[c].name.clone(),
                            eligible: eligible[k],
                            gain,
                            expected_cost: costs[k],
                            score: Some(gain / costs[k].max(1e-12)),
                        });
                    }
                    let chosen = (0..children.len())
                        .filter(|&k| eligible[k])
                        .max_by(|&a, &b| by_score(&scores[a], &scores[b]).then(b.cmp(&a)))
                        .unwrap_or(0);
                    (scores, chosen, "greedy".to_string())
                }
                Selection::Pomdp { horizon, epsilon } => {
                    let eps: Vec<f64> = children
                        .iter()
                        .map(|&c| epsilon.unwrap_or_else(|| self.task_epsilon(c)))
                        .collect();
                    let state: usize = (0..children.len()).filter(|&k| succeeded[k]).map(|k| 1 << k).sum();
                    let q = q_values(&costs, &eps, requires, after, &ran, state, *horizon as usize);
                    let mut scores = Vec::new();
                    for (k, &c) in children.iter().enumerate() {
                        scores.push(ChildScore {
                            child: tree.tasks[c].name.clone(),
                            eligible: eligible[k],
                            gain: self.task_gain(&t.localizes, c),
                            expected_cost: costs[k],
                            score: q[k].map(|v| -v),
                        });
                    }
                    let chosen = (0..children.len())
                        .filter(|&k| eligible[k])
                        .max_by(|&a, &b| by_score(&scores[a], &scores[b]).then(b.cmp(&a)))
                        .unwrap_or(0);
                    (scores, chosen, format!("pomdp(horizon {horizon})"))
                }
            };
            if self.options.policy == super::Policy::Random {
                let open: Vec<usize> = (0..children.len()).filter(|&k| eligible[k]).collect();
                chosen = open[self.planner.policy_rng.random_range(0..open.len())];
                strategy = "random".to_string();
            }
            self.ledger.plan_time += started.elapsed();
            self.ledger.decisions += 1;
            let child = children[chosen];
            self.emit(Event::Choice {
                task: t.name.clone(),
                strategy,
                scores,
                chosen: tree.tasks[child].name.clone(),
            })?;
            ran[chosen] = true;
            runs += 1;
            self.execute(child, depth + 1)?;
        };
        let all = children.iter().all(|&c| self.planner.outcome[c] == Some(true));
        let succeeded = if has_localisation {
            self.localised(&t.until).is_some()
        } else {
            all
        };
        Ok((succeeded, reason, runs))
    }

    /// `Delta(T)`: the entropy reduction over `params` if `child` localises its parameters. A
    /// discrete parameter counts apart, by its values' own entropy (`discrete_gain`); the rest by
    /// the Gaussian approximation.
    fn task_gain(&self, params: &[usize], child: TaskId) -> f64 {
        let belief = &self.assimilation.belief;
        let is_discrete = |p: usize| belief.categories.get(p).is_some_and(|c| !c.is_empty());
        if params.iter().any(|&p| is_discrete(p)) {
            let continuous: Vec<usize> = params.iter().copied().filter(|&p| !is_discrete(p)).collect();
            let discrete: f64 = params
                .iter()
                .filter(|&&p| is_discrete(p) && self.tree.tasks[child].localizes.contains(&p))
                .map(|&p| self.discrete_gain(child, p))
                .sum();
            return discrete + self.continuous_gain(&continuous, child);
        }
        self.continuous_gain(params, child)
    }

    /// A discrete parameter's share of `Delta(T)`: its values' entropy `-sum p ln p` now, less
    /// its entropy once `child` holds its `prob(..) > Q` (the most probable value at `Q`, the rest
    /// spread evenly; `Q` 0.99 without such a term), at least 0.
    fn discrete_gain(&self, child: TaskId, param: usize) -> f64 {
        let probabilities = self.assimilation.belief.probabilities(param);
        let k = probabilities.len();
        if k < 2 {
            return 0.0;
        }
        let now: f64 = probabilities.iter().filter(|&&q| q > 0.0).map(|q| -q * q.ln()).sum();
        let mut q = 0.0f64;
        for term in self.tree.tasks[child].until.iter().flat_map(Termination::leaves) {
            if let Termination::Mode { param: p, above } = term
                && *p == param
            {
                q = q.max(*above);
            }
        }
        let q = if q > 0.0 { q } else { 0.99 };
        let rest = (1.0 - q) / (k - 1) as f64;
        let then = -q * q.ln() - if rest > 0.0 { (1.0 - q) * rest.ln() } else { 0.0 };
        (now - then).max(0.0)
    }

    /// `Delta(T)` over continuous parameters: the Gaussian entropy reduction if `child` localises
    /// its parameters.
    fn continuous_gain(&self, params: &[usize], child: TaskId) -> f64 {
        let c = &self.tree.tasks[child];
        let k = params.len();
        if k == 0 {
            return 0.0;
        }
        let cov = self.assimilation.belief.covariance(params);
        let resolution: Vec<f64> = params.iter().map(|&p| self.assimilation.belief.resolution[p]).collect();
        let before = gaussian_entropy(&cov, &resolution);
        let known: Vec<usize> = (0..k).filter(|&a| c.localizes.contains(&params[a])).collect();
        let other: Vec<usize> = (0..k).filter(|&a| !known.contains(&a)).collect();
        if known.is_empty() {
            return 0.0;
        }
        let sub =
            |rows: &[usize], cols: &[usize]| DMatrix::from_fn(rows.len(), cols.len(), |i, j| cov[(rows[i], cols[j])]);
        let ridge = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            known.len(),
            known.iter().map(|&a| resolution[a] * resolution[a]),
        ));
        let cc_inv = (sub(&known, &known) + ridge)
            .try_inverse()
            .unwrap_or_else(|| DMatrix::zeros(known.len(), known.len()));
        let conditional = sub(&other, &other) - sub(&other, &known) * cc_inv * sub(&known, &other);
        let mut after = DMatrix::zeros(k, k);
        for (i, &a) in other.iter().enumerate() {
            for (j, &b) in other.iter().enumerate() {
                after[(a, b)] = conditional[(i, j)];
            }
        }
        for &a in &known {
            let target = self.target_std(child, params[a]);
            after[(a, a)] = target * target;
        }
        (before - gaussian_entropy(&after, &resolution)).max(0.0)
    }

    /// The spread a task aims for on one parameter.
    fn target_std(&self, task: TaskId, param: usize) -> f64 {
        let t = &self.tree.tasks[task];
        let mut target: Option<f64> = None;
        let prior_means: Vec<f64> = self.tree.params.iter().map(|p| p.mean).collect();
        for u in t.until.iter().flat_map(Termination::leaves) {
            let candidate = u.target_spread(param, &prior_means);
            if let Some(v) = candidate {
                target = Some(target.map_or(v, |t: f64| t.min(v)));
            }
        }
        if let TaskKind::Higher { children, .. } = &t.kind {
            for &c in children {
                if self.tree.tasks[c].localizes.contains(&param) {
                    let v = self.target_std(c, param);
                    target = Some(target.map_or(v, |t: f64| t.min(v)));
                }
            }
        }
        target.unwrap_or(10.0 * self.assimilation.belief.resolution[param])
    }

    /// `E[c(T)]` of a task as its parent sees it.
    fn task_expected_cost(&self, task: TaskId) -> f64 {
        let t = &self.tree.tasks[task];
        match (&t.kind, t.cost) {
            (_, CostModel::Unit) => 1.0,
            (_, CostModel::Constant(c)) => c,
            (TaskKind::Lower { .. }, CostModel::ExpectedActions) => (t.candidate_count() as f64 + 1.0) / 2.0,
            (TaskKind::Higher { children, .. }, CostModel::ExpectedActions) => (children.len() as f64 + 1.0) / 2.0,
            (TaskKind::Lower { samplers, .. }, model @ (CostModel::PathLength | CostModel::Time)) => {
                // Each sampler's path from here to the middle of its starts, weighted by its
                // share of the candidates; a start not known yet counts as no transfer.
                let belief = &self.assimilation.belief;
                let total = t.candidate_count().max(1) as f64;
                samplers
                    .iter()
                    .map(|sampler| {
                        let start =
                            known_values(self.tree, sampler, |e| belief.estimate(e), |a| self.planner.contact(a))
                                .ok()
                                .map(|known| {
                                    // A segment of starts is entered at its first end.
                                    let points = match &sampler.start {
                                        StartSpec::Linspace { from, .. } => vec![from],
                                        other => other.points(),
                                    };
                                    let points: Vec<[f64; 3]> = points.iter().map(|p| eval_vec(p, &known)).collect();
                                    let n = points.len() as f64;
                                    let mut mid = [0.0; 3];
                                    for p in &points {
                                        for k in 0..3 {
                                            mid[k] += p[k] / n;
                                        }
                                    }
                                    mid
                                });
                        let length = start.map_or(0.0, |s| distance(self.planner.probe, s)) + sampler.max_length / 2.0;
                        let cost = if model == CostModel::Time {
                            length / sampler.speed.unwrap_or(self.tree.probe.speed)
                        } else {
                            length
                        };
                        cost * sampler.count as f64 / total
                    })
                    .sum()
            }
            (TaskKind::Higher { children, .. }, CostModel::SumOfChildren | CostModel::PathLength | CostModel::Time) => {
                children.iter().map(|&c| self.task_expected_cost(c)).sum()
            }
            (TaskKind::Lower { .. }, CostModel::SumOfChildren) => 1.0,
        }
    }

    /// A task's failure probability for a parent's POMDP.
    fn task_epsilon(&self, task: TaskId) -> f64 {
        let t = &self.tree.tasks[task];
        if let TaskKind::Higher { children, .. } = &t.kind {
            return 1.0 - children.iter().map(|&c| 1.0 - self.task_epsilon(c)).product::<f64>();
        }
        t.until
            .iter()
            .find_map(|u| {
                if let Termination::Mass { above, .. } = u {
                    Some(1.0 - above)
                } else {
                    None
                }
            })
            .unwrap_or(DEFAULT_EPSILON)
    }
}

/// Q-values (expected cost to go, lower is better) of every child at `state`, by value iteration
/// over `horizon` steps; `None` for children that cannot be chosen. The model's state is which
/// children have succeeded; a child that waits for another to end (`after`) is available where
/// that one has succeeded in the model or has already run (ended) now.
pub fn q_values(
    costs: &[f64],
    eps: &[f64],
    requires: &[Vec<usize>],
    after: &[Vec<usize>],
    ran: &[bool],
    state: usize,
    horizon: usize,
) -> Vec<Option<f64>> {
    let k = costs.len();
    let full = (1usize << k) - 1;
    let penalty = MISSING_PENALTY * costs.iter().sum::<f64>().max(1.0);
    let available = |s: usize, a: usize| {
        s & (1 << a) == 0
            && !ran[a]
            && requires[a].iter().all(|&r| s & (1 << r) != 0)
            && after
                .get(a)
                .is_none_or(|w| w.iter().all(|&r| ran[r] || s & (1 << r) != 0))
    };
    // V_0: the penalty per missing child.
    let mut value: Vec<f64> = (0..=full)
        .map(|s| penalty * (k - (s as u32).count_ones() as usize) as f64)
        .collect();
    let q = |value: &[f64], s: usize, a: usize| costs[a] + (1.0 - eps[a]) * value[s | (1 << a)] + eps[a] * value[s];
    for _ in 1..horizon {
        let next: Vec<f64> = (0..=full)
            .map(|s| {
                if s == full {
                    return 0.0;
                }
                (0..k)
                    .filter(|&a| available(s, a))
                    .map(|a| q(&value, s, a))
                    .fold(value[s], f64::min)
            })
            .collect();
        value = next;
    }
    (0..k)
        .map(|a| available(state, a).then(|| q(&value, state, a)))
        .collect()
}

/// Orders two children's scores; a child without one (it cannot be chosen now) is below every
/// child with one.
fn by_score(a: &ChildScore, b: &ChildScore) -> std::cmp::Ordering {
    match (a.score, b.score) {
        (Some(x), Some(y)) => x.total_cmp(&y),
        (x, y) => x.is_some().cmp(&y.is_some()),
    }
}

#[cfg(test)]
mod tests {
    use super::q_values;

    #[test]
    fn the_pomdp_picks_the_cheap_child_first_and_respects_preconditions() {
        let costs = [1.0, 50.5];
        let eps = [0.05, 0.05];
        let free = [vec![], vec![]];
        let q = q_values(&costs, &eps, &free, &[], &[false, false], 0, 2);
        assert!(q[0].expect("Z") < q[1].expect("E"));
        let anchored = [vec![], vec![0]];
        let q = q_values(&costs, &eps, &anchored, &[], &[false, false], 0, 2);
        assert!(q[1].is_none(), "E waits for Z");
        let q = q_values(&costs, &eps, &anchored, &[], &[true, false], 1, 2);
        assert!(q[1].is_some() && q[0].is_none());
    }

    /// A child that waits for a sibling to end (`after`) is not available before it runs, and is
    /// once it has run, whether or not it succeeded.
    #[test]
    fn the_pomdp_waits_for_a_sibling_to_end() {
        let costs = [1.0, 1.0];
        let eps = [0.05, 0.05];
        let free = [vec![], vec![]];
        let after = [vec![], vec![0]];
        let q = q_values(&costs, &eps, &free, &after, &[false, false], 0, 3);
        assert!(q[0].is_some() && q[1].is_none(), "{q:?}");
        // The first child ran and failed (its bit is not in the state): the second is open.
        let q = q_values(&costs, &eps, &free, &after, &[true, false], 0, 3);
        assert!(q[0].is_none() && q[1].is_some(), "{q:?}");
    }
}
