//! Checks of the hierarchy as a whole: one root, a tree (no cycles, one parent each, everything
//! reachable), the kind of each task, anchored starts whose anchor is guaranteed to run first, and
//! thresholds over localised parameters. Lowers the pending tasks into `Task`s.

use super::{Compiler, MAX_POMDP_CHILDREN, Pending};
use crate::diagnostics::{Diagnostic, Problem, Span, suggest};
use crate::tree::*;
use std::collections::{BTreeSet, HashMap};

pub(super) fn check(
    c: &mut Compiler,
    pending: Vec<Pending>,
    index: &HashMap<&str, usize>,
) -> Option<(Vec<Task>, TaskId)> {
    let ok = c.diagnostics.is_empty();
    // Without a root the checks that need one are skipped, the others still run: a file without
    // `root` shows every other problem too.
    let (root, single) = find_root(c, &pending);
    let ok = ok && single && root.is_some();
    let n = pending.len();
    let mut h = Hierarchy {
        c,
        pending,
        index,
        root,
        ok,
        children: vec![Vec::new(); n],
        parent: vec![None; n],
        edges: vec![Vec::new(); n],
        in_cycle: vec![false; n],
        cycles: BTreeSet::new(),
        reached: vec![false; n],
        localizes: vec![None; n],
        requires: Vec::new(),
        after: Vec::new(),
    };
    h.check_kinds();
    h.link_children();
    h.find_cycles();
    h.check_reachable();
    // A root listed as a child closes a cycle or hangs below an unreachable task: both reported.
    if !h.cycles.is_empty() || h.root.is_some_and(|r| h.parent[r].is_some()) {
        return None;
    }
    h.check_placed_clauses();
    h.check_thresholds();
    h.resolve_anchors();
    h.resolve_after();
    h.check_anchor_order();
    if !h.ok {
        return None;
    }
    h.lower()
}

/// The first root (and whether it is the only one), or `NoRoot` reported; every further root is
/// reported against the first.
fn find_root(c: &mut Compiler, pending: &[Pending]) -> (Option<usize>, bool) {
    let roots: Vec<usize> = (0..pending.len())
        .filter(|&i| pending[i].decl.is_root.is_some())
        .collect();
    let Some(&root) = roots.first() else {
        if c.unparsed.any {
            return (None, false);
        }
        let span = pending.first().map_or(Span::default(), |p| p.decl.name.span);
        let first_task = pending.first().map(|p| p.decl.name.name.clone());
        c.report(Problem::NoRoot { first_task }, span);
        return (None, false);
    };
    for &extra in &roots[1..] {
        let span = pending[extra].decl.is_root.unwrap_or(pending[extra].decl.name.span);
        c.diagnostics.push(
            Diagnostic::new(
                Problem::MultipleRoots {
                    name: pending[extra].decl.name.name.clone(),
                    first: pending[root].decl.name.name.clone(),
                },
                span,
            )
            .with_related(pending[root].decl.name.span, "first root"),
        );
    }
    (Some(root), roots.len() == 1)
}

/// The hierarchy as the passes learn it, one entry per task (in declaration order). Each pass is
/// a method named for what it checks; each reports into the compiler and clears `ok` on an error.
struct Hierarchy<'c, 'a, 'p, 'i> {
    c: &'c mut Compiler<'a>,
    pending: Vec<Pending<'p>>,
    index: &'i HashMap<&'i str, usize>,
    /// The root, when the file has one.
    root: Option<usize>,
    /// No error so far (in this pass or before it).
    ok: bool,
    /// The children as accepted (a second parent's listing is left out), with their spans.
    children: Vec<Vec<(usize, Span)>>,
    parent: Vec<Option<usize>>,
    /// Every edge as written, for the cycle check (a second parent is reported, but may close a cycle).
    edges: Vec<Vec<(usize, Span)>>,
    in_cycle: Vec<bool>,
    /// Each cycle reported, as its sorted tasks.
    cycles: BTreeSet<Vec<usize>>,
    reached: Vec<bool>,
    /// The parameters each task localises (its own, or its children's union), once computed.
    localizes: Vec<Option<Vec<ParamId>>>,
    /// For each task, for each child, the siblings that child waits for to succeed (anchors).
    requires: Vec<Vec<Vec<usize>>>,
    /// For each task, for each child, the siblings that child waits for to end (`after`).
    after: Vec<Vec<Vec<usize>>>,
}

impl Hierarchy<'_, '_, '_, '_> {
    fn name(&self, task: usize) -> String {
        self.pending[task].decl.name.name.clone()
    }

    fn report(&mut self, problem: Problem, span: Span) {
        self.c.report(problem, span);
        self.ok = false;
    }

    fn unknown_task(&mut self, name: &crate::syntax::ast::Ident) {
        // A task that did not parse: its error is reported.
        if self.c.unparsed.tasks.contains(&name.name) {
            self.ok = false;
            return;
        }
        let suggestion = suggest(&name.name, self.index.keys().copied());
        self.report(
            Problem::UnknownTask {
                name: name.name.clone(),
                suggestion,
            },
            name.span,
        );
    }

    /// A task is either higher-level (children) or lower-level (actions), never both or neither.
    fn check_kinds(&mut self) {
        for i in 0..self.pending.len() {
            let name = self.name(i);
            let span = self.pending[i].decl.name.span;
            match (&self.pending[i].children, self.pending[i].has_actions) {
                (Some(_), true) => self.report(Problem::MixedTask { name }, span),
                (None, false) => self.report(Problem::TaskWithoutBody { name }, span),
                _ => {}
            }
        }
    }

    /// Resolve `children` lists: unknown names, a child listed twice, a child with two parents.
    fn link_children(&mut self) {
        for i in 0..self.pending.len() {
            let Some(names) = self.pending[i].children.clone() else {
                continue;
            };
            for name in &names {
                let Some(&child) = self.index.get(name.name.as_str()) else {
                    self.unknown_task(name);
                    continue;
                };
                if self.children[i].iter().any(|(existing, _)| *existing == child) {
                    self.report(
                        Problem::DuplicateField {
                            section: "children",
                            field: name.name.clone(),
                        },
                        name.span,
                    );
                    continue;
                }
                self.edges[i].push((child, name.span));
                match self.parent[child] {
                    Some(first) if first != i => {
                        let problem = Problem::MultipleParents {
                            name: name.name.clone(),
                            first_parent: self.name(first),
                            second_parent: self.name(i),
                        };
                        self.report(problem, name.span);
                        continue;
                    }
                    _ => self.parent[child] = Some(i),
                }
                self.children[i].push((child, name.span));
            }
        }
    }

    /// Every cycle of the written edges, each reported once, from the root first.
    fn find_cycles(&mut self) {
        let n = self.pending.len();
        let mut colour = vec![0u8; n];
        for start in self.root.into_iter().chain(0..n) {
            if colour[start] == 0 {
                let mut path = vec![start];
                find_cycles(
                    self.c,
                    &self.pending,
                    &self.edges,
                    &mut path,
                    &mut colour,
                    &mut self.in_cycle,
                    &mut self.cycles,
                );
            }
        }
        if !self.cycles.is_empty() {
            self.ok = false;
        }
    }

    /// Every task not in a cycle is reached from the root.
    fn check_reachable(&mut self) {
        let Some(root) = self.root else { return };
        let mut stack = vec![root];
        while let Some(t) = stack.pop() {
            if std::mem::replace(&mut self.reached[t], true) {
                continue;
            }
            stack.extend(self.children[t].iter().map(|(ch, _)| *ch));
        }
        // A task whose parent did not parse looks unreachable: nothing to say until it parses.
        if self.c.unparsed.any {
            self.ok = false;
            return;
        }
        for i in 0..self.pending.len() {
            if !self.reached[i] && !self.in_cycle[i] && self.pending[i].decl.is_root.is_none() {
                let problem = Problem::UnreachableTask {
                    name: self.name(i),
                    root: self.name(root),
                };
                self.report(problem, self.pending[i].decl.name.span);
            }
        }
    }

    /// Clauses that depend on the task's place: the root's goal (and only the root's), a
    /// lower-level task's `localizes` (and no `select`), a POMDP's number of children.
    fn check_placed_clauses(&mut self) {
        for i in 0..self.pending.len() {
            let p = &self.pending[i];
            let clause_span = |name: &str| {
                p.decl
                    .clauses
                    .iter()
                    .find(|cl| cl.name() == name)
                    .map(|cl| cl.keyword())
            };
            let (goal, select, localizes) = (clause_span("goal"), clause_span("select"), clause_span("localizes"));
            let sensor = clause_span("sensor");
            let (lower, pomdp, span) = (
                p.has_actions && p.children.is_none(),
                matches!(p.select, Some(Selection::Pomdp { .. })),
                p.decl.name.span,
            );
            let name = self.name(i);
            // The parameters its thresholds measure, else the world's first.
            let mut measured: Vec<String> = Vec::new();
            for (_, params) in &p.until {
                for (id, _) in params {
                    let name = self.c.param_names.get(*id).cloned().unwrap_or_default();
                    if !measured.contains(&name) {
                        measured.push(name);
                    }
                }
            }
            if measured.is_empty() {
                measured.extend(self.c.param_names.first().cloned());
            }
            let example = if measured.is_empty() {
                "localizes z".to_string()
            } else {
                format!("localizes {}", measured.join(", "))
            };
            if !lower && let Some(span) = sensor {
                let problem = Problem::ClauseNotAllowed {
                    clause: "sensor",
                    reason: "a sensor belongs to a lower-level task's motions (give it to each child that needs it)",
                };
                self.report(problem, span);
            }
            if self.root.is_some_and(|r| r != i)
                && let Some(span) = goal
            {
                let problem = Problem::ClauseNotAllowed {
                    clause: "goal",
                    reason: "only the root task has a goal",
                };
                self.report(problem, span);
            }
            if self.root == Some(i) && goal.is_none() {
                let problem = Problem::MissingField {
                    owner: format!("the root task `{name}`"),
                    field: "goal",
                    example: "goal reach [x, y, z + 12 cm]".into(),
                };
                self.report(problem, span);
            }
            if lower {
                if let Some(span) = select {
                    let problem = Problem::ClauseNotAllowed {
                        clause: "select",
                        reason: "a lower-level task chooses its actions greedily (eq. 13)",
                    };
                    self.report(problem, span);
                }
                if localizes.is_none() {
                    let problem = Problem::MissingField {
                        owner: format!("the lower-level task `{name}`"),
                        field: "localizes",
                        example,
                    };
                    self.report(problem, span);
                }
            }
            if pomdp && self.children[i].len() > MAX_POMDP_CHILDREN {
                let problem = Problem::OverLimit {
                    what: "the number of children of a `select pomdp` task",
                    value: self.children[i].len() as f64,
                    limit: MAX_POMDP_CHILDREN as u64,
                };
                self.report(problem, select.unwrap_or(span));
            }
        }
    }

    /// The parameters task `i` localises: its own `localizes`, else its children's union (sorted).
    fn localised(&mut self, i: usize) -> Vec<ParamId> {
        if let Some(l) = &self.localizes[i] {
            return l.clone();
        }
        let l = match &self.pending[i].localizes {
            Some(l) => l.clone(),
            None => {
                let mut all = Vec::new();
                for k in 0..self.children[i].len() {
                    for p in self.localised(self.children[i][k].0) {
                        if !all.contains(&p) {
                            all.push(p);
                        }
                    }
                }
                all.sort();
                all
            }
        };
        self.localizes[i] = Some(l.clone());
        l
    }

    /// A termination threshold names only parameters its task localises.
    fn check_thresholds(&mut self) {
        for i in 0..self.pending.len() {
            // A lower-level task without `localizes` is reported missing it, with these
            // thresholds' parameters as the help.
            let p = &self.pending[i];
            if p.has_actions && p.children.is_none() && p.localizes.is_none() {
                continue;
            }
            let l = self.localised(i);
            let outside: Vec<(ParamId, Span)> = self.pending[i]
                .until
                .iter()
                .flat_map(|(_, params)| params.iter().copied())
                .filter(|(param, _)| !l.contains(param))
                .collect();
            for (param, span) in outside {
                let problem = Problem::ThresholdNotLocalized {
                    param: self.c.param_names[param].clone(),
                    task: self.name(i),
                };
                self.report(problem, span);
            }
        }
    }

    fn ancestors(&self, mut t: usize) -> Vec<usize> {
        let mut chain = vec![t];
        while let Some(p) = self.parent[t] {
            chain.push(p);
            t = p;
        }
        chain
    }

    /// Contact points read by samplers (`T.contact`): the anchor is a known lower-level task
    /// other than the task itself, and the reading task's branch waits for the anchor's branch
    /// at their lowest common ancestor. Each sampler's `Known::Contact` slots get the anchor's id.
    fn resolve_anchors(&mut self) {
        self.requires = self.children.iter().map(|ch| vec![Vec::new(); ch.len()]).collect();
        for t in 0..self.pending.len() {
            // One resolution per place a name is written (its three coordinates share it).
            let mut names: Vec<crate::syntax::ast::Ident> = Vec::new();
            for (_, anchors) in self.pending[t].samplers.iter().flatten() {
                for (_, name) in anchors {
                    if !names.iter().any(|n| n.span == name.span) {
                        names.push(name.clone());
                    }
                }
            }
            for name in names {
                let Some(a) = self.resolve_anchor(t, &name) else {
                    continue;
                };
                for (sampler, anchors) in self.pending[t].samplers.iter_mut().flatten() {
                    for (slot, written) in anchors.iter() {
                        if written.span == name.span
                            && let Some(Known::Contact { task, .. }) = sampler.known.get_mut(*slot)
                        {
                            *task = a;
                        }
                    }
                }
            }
        }
    }

    /// The task an anchor name of task `t` refers to, its branch's wait recorded; `None` when it
    /// was reported (or cannot be placed because of another error).
    fn resolve_anchor(&mut self, t: usize, name: &crate::syntax::ast::Ident) -> Option<usize> {
        let Some(&a) = self.index.get(name.name.as_str()) else {
            self.unknown_task(name);
            return None;
        };
        if !self.pending[a].has_actions {
            self.report(
                Problem::AnchorNotLower {
                    anchor: name.name.clone(),
                },
                name.span,
            );
            return None;
        }
        if a == t {
            let problem = Problem::AnchorNotBefore {
                task: self.name(t),
                anchor: name.name.clone(),
                reason: "a task cannot start at its own contact".into(),
            };
            self.report(problem, name.span);
            return None;
        }
        if !self.reached[t] || !self.reached[a] {
            return None;
        }
        // One task contains the other: it has actions and children, a mixed task already
        // reported (regression: this underflowed the index of the branch below the ancestor).
        let (lca, it, ia) = self.branches(t, a).ok()?;
        if !self.requires[lca][it].contains(&ia) {
            self.requires[lca][it].push(ia);
        }
        Some(a)
    }

    /// Where tasks `t` and `a` part: their lowest common ancestor and the indices, among its
    /// children, of the branches holding each; `Err(true)` when `t` contains `a`, `Err(false)`
    /// when `a` contains `t` (or either is not placed below the root).
    fn branches(&self, t: usize, a: usize) -> Result<(usize, usize, usize), bool> {
        let chain_t = self.ancestors(t);
        let chain_a = self.ancestors(a);
        let lca_pos = chain_t.iter().position(|x| chain_a.contains(x)).ok_or(false)?;
        let lca = chain_t[lca_pos];
        let pos_a = chain_a.iter().position(|x| *x == lca).ok_or(false)?;
        if pos_a == 0 {
            return Err(false);
        }
        if lca_pos == 0 {
            return Err(true);
        }
        let branch_t = chain_t[lca_pos - 1];
        let branch_a = chain_a[pos_a - 1];
        let index_t = self.children[lca].iter().position(|(ch, _)| *ch == branch_t);
        let index_a = self.children[lca].iter().position(|(ch, _)| *ch == branch_a);
        match (index_t, index_a) {
            (Some(it), Some(ia)) => Ok((lca, it, ia)),
            _ => Err(false),
        }
    }

    /// `after T`: the waiting task's branch is not chosen until `T`'s branch has ended, at their
    /// lowest common ancestor. `T` is any task placed in the hierarchy other than the task, its
    /// ancestors and its descendants.
    fn resolve_after(&mut self) {
        self.after = self.children.iter().map(|ch| vec![Vec::new(); ch.len()]).collect();
        for t in 0..self.pending.len() {
            let names: Vec<crate::syntax::ast::Ident> = self.pending[t].after.iter().map(|&n| n.clone()).collect();
            for name in names {
                let Some(&a) = self.index.get(name.name.as_str()) else {
                    self.unknown_task(&name);
                    continue;
                };
                if !self.reached[t] || !self.reached[a] {
                    continue;
                }
                let reason = match self.branches(t, a) {
                    Ok((lca, it, ia)) => {
                        if !self.after[lca][it].contains(&ia) {
                            self.after[lca][it].push(ia);
                        }
                        continue;
                    }
                    Err(_) if a == t => "a task cannot wait for itself".to_string(),
                    Err(true) => format!("`{}` is below `{}`, so it runs only inside it", name.name, self.name(t)),
                    Err(false) => format!("`{}` holds `{}`, so it ends only after it", name.name, self.name(t)),
                };
                let problem = Problem::AfterNotPossible {
                    task: self.name(t),
                    after: name.name.clone(),
                    reason,
                };
                self.report(problem, name.span);
            }
        }
    }

    /// No two branches wait for each other.
    fn check_anchor_order(&mut self) {
        for lca in 0..self.pending.len() {
            // Both kinds of wait order the branches: a cycle through either is a deadlock.
            let waits: Vec<Vec<usize>> = (0..self.requires[lca].len())
                .map(|k| {
                    let mut w = self.requires[lca][k].clone();
                    w.extend(self.after.get(lca).and_then(|a| a.get(k)).into_iter().flatten());
                    w
                })
                .collect();
            if let Some(cycle) = requires_cycle(&waits) {
                let names: Vec<String> = cycle.iter().map(|&k| self.name(self.children[lca][k].0)).collect();
                let span = self.children[lca][cycle[0]].1;
                let reason = format!("the branches {} each wait for the other", names.join(" and "));
                let (task, other) = (names[0].clone(), names.get(1).cloned().unwrap_or_default());
                // Each branch of the cycle waits for the next (the last for the first).
                let anchors_only =
                    (0..cycle.len()).all(|i| self.requires[lca][cycle[i]].contains(&cycle[(i + 1) % cycle.len()]));
                let problem = if anchors_only {
                    Problem::AnchorNotBefore {
                        task,
                        anchor: other,
                        reason,
                    }
                } else {
                    Problem::AfterNotPossible {
                        task,
                        after: other,
                        reason,
                    }
                };
                self.report(problem, span);
            }
            for r in self.requires[lca].iter_mut().chain(self.after[lca].iter_mut()) {
                r.sort();
            }
        }
    }

    /// The checked hierarchy as the tree's tasks.
    fn lower(self) -> Option<(Vec<Task>, TaskId)> {
        let mut tasks = Vec::with_capacity(self.pending.len());
        for (i, p) in self.pending.into_iter().enumerate() {
            let until = p.until.into_iter().map(|(t, _)| t).collect();
            let localizes = self.localizes[i].clone().unwrap_or_default();
            let kind = if p.has_actions {
                let mut samplers = Vec::with_capacity(p.samplers.len());
                for pending in p.samplers {
                    let (mut sampler, _) = pending?;
                    // An anchor that did not resolve was reported.
                    if sampler
                        .known
                        .iter()
                        .any(|k| matches!(k, Known::Contact { task, .. } if *task == usize::MAX))
                    {
                        return None;
                    }
                    (sampler.noise, sampler.miss) = p.sensor;
                    samplers.push(sampler);
                }
                TaskKind::Lower { samplers, goal: p.goal }
            } else {
                TaskKind::Higher {
                    children: self.children[i].iter().map(|(ch, _)| *ch).collect(),
                    select: p.select.unwrap_or(Selection::Greedy),
                    requires: self.requires[i].clone(),
                    // No wait at all is written as none (the tree's file leaves it out).
                    after: if self.after[i].iter().all(Vec::is_empty) {
                        Vec::new()
                    } else {
                        self.after[i].clone()
                    },
                    goal: p.goal,
                }
            };
            let default_cost = if p.has_actions {
                CostModel::Unit
            } else {
                CostModel::SumOfChildren
            };
            tasks.push(Task {
                name: p.decl.name.name.clone(),
                doc: p.decl.doc.clone(),
                localizes,
                until,
                cost: p.cost.unwrap_or(default_cost),
                kind,
            });
        }
        Some((tasks, self.root?))
    }
}

/// Depth-first search with colours (0 new, 1 on the path, 2 done): each back edge closes a cycle.
/// Linear in the number of tasks and edges, whatever the shape of the file.
fn find_cycles(
    c: &mut Compiler,
    pending: &[Pending],
    edges: &[Vec<(usize, Span)>],
    path: &mut Vec<usize>,
    colour: &mut [u8],
    in_cycle: &mut [bool],
    reported: &mut BTreeSet<Vec<usize>>,
) {
    let Some(&current) = path.last() else { return };
    colour[current] = 1;
    for &(child, span) in &edges[current] {
        match colour[child] {
            1 => {
                let pos = path.iter().position(|&p| p == child).unwrap_or(0);
                let cycle: Vec<usize> = path[pos..].to_vec();
                let mut key = cycle.clone();
                key.sort();
                if reported.insert(key) {
                    for &t in &cycle {
                        in_cycle[t] = true;
                    }
                    let mut names: Vec<String> = cycle.iter().map(|&t| pending[t].decl.name.name.clone()).collect();
                    names.push(pending[child].decl.name.name.clone());
                    c.report(Problem::HierarchyCycle { path: names }, span);
                }
            }
            0 => {
                path.push(child);
                find_cycles(c, pending, edges, path, colour, in_cycle, reported);
                path.pop();
            }
            _ => {}
        }
    }
    colour[current] = 2;
}

/// A cycle in the precondition graph of one task's children, if any.
fn requires_cycle(requires: &[Vec<usize>]) -> Option<Vec<usize>> {
    fn visit(k: usize, requires: &[Vec<usize>], state: &mut [u8], path: &mut Vec<usize>) -> Option<Vec<usize>> {
        state[k] = 1;
        path.push(k);
        for &r in &requires[k] {
            if state[r] == 1 {
                let pos = path.iter().position(|&p| p == r).unwrap_or(0);
                return Some(path[pos..].to_vec());
            }
            if state[r] == 0
                && let Some(cycle) = visit(r, requires, state, path)
            {
                return Some(cycle);
            }
        }
        path.pop();
        state[k] = 2;
        None
    }
    let mut state = vec![0u8; requires.len()];
    for k in 0..requires.len() {
        if state[k] == 0 {
            let mut path = Vec::new();
            if let Some(cycle) = visit(k, requires, &mut state, &mut path) {
                return Some(cycle);
            }
        }
    }
    None
}
