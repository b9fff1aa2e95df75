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
    let n = pending.len();
    let mut ok = c.diagnostics.is_empty();

    // One root.
    let roots: Vec<usize> = (0..n).filter(|&i| pending[i].decl.is_root.is_some()).collect();
    let root = match roots.first() {
        Some(&r) => r,
        None => {
            let span = pending.first().map_or(Span::default(), |p| p.decl.name.span);
            c.report(Problem::NoRoot, span);
            return None;
        }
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
        ok = false;
    }

    // Kinds.
    for p in &pending {
        match (&p.children, p.has_actions) {
            (Some(_), true) => {
                c.report(
                    Problem::MixedTask {
                        name: p.decl.name.name.clone(),
                    },
                    p.decl.name.span,
                );
                ok = false;
            }
            (None, false) => {
                c.report(
                    Problem::TaskWithoutBody {
                        name: p.decl.name.name.clone(),
                    },
                    p.decl.name.span,
                );
                ok = false;
            }
            _ => {}
        }
    }

    // Children and parents.
    let mut children: Vec<Vec<(usize, Span)>> = vec![Vec::new(); n];
    let mut parent: Vec<Option<usize>> = vec![None; n];
    // Every edge as written, for the cycle check (a second parent is reported, but may close a cycle).
    let mut edges: Vec<Vec<(usize, Span)>> = vec![Vec::new(); n];
    for (i, p) in pending.iter().enumerate() {
        let Some(names) = &p.children else { continue };
        for name in names {
            let Some(&child) = index.get(name.name.as_str()) else {
                let suggestion = suggest(&name.name, index.keys().copied());
                c.report(
                    Problem::UnknownTask {
                        name: name.name.clone(),
                        suggestion,
                    },
                    name.span,
                );
                ok = false;
                continue;
            };
            if children[i].iter().any(|(existing, _)| *existing == child) {
                c.report(
                    Problem::DuplicateField {
                        section: "children",
                        field: name.name.clone(),
                    },
                    name.span,
                );
                ok = false;
                continue;
            }
            edges[i].push((child, name.span));
            match parent[child] {
                Some(first) if first != i => {
                    c.report(
                        Problem::MultipleParents {
                            name: name.name.clone(),
                            first_parent: pending[first].decl.name.name.clone(),
                            second_parent: p.decl.name.name.clone(),
                        },
                        name.span,
                    );
                    ok = false;
                    continue;
                }
                _ => parent[child] = Some(i),
            }
            children[i].push((child, name.span));
        }
    }

    // Cycles.
    let mut in_cycle = vec![false; n];
    let mut reported: BTreeSet<Vec<usize>> = BTreeSet::new();
    let mut colour = vec![0u8; n];
    for start in std::iter::once(root).chain(0..n) {
        if colour[start] == 0 {
            let mut path = vec![start];
            find_cycles(
                c,
                &pending,
                &edges,
                &mut path,
                &mut colour,
                &mut in_cycle,
                &mut reported,
            );
        }
    }
    if !reported.is_empty() {
        ok = false;
    }

    // Reachability.
    let mut reached = vec![false; n];
    let mut stack = vec![root];
    while let Some(t) = stack.pop() {
        if std::mem::replace(&mut reached[t], true) {
            continue;
        }
        stack.extend(children[t].iter().map(|(ch, _)| *ch));
    }
    for i in 0..n {
        if !reached[i] && !in_cycle[i] && pending[i].decl.is_root.is_none() {
            c.report(
                Problem::UnreachableTask {
                    name: pending[i].decl.name.name.clone(),
                    root: pending[root].decl.name.name.clone(),
                },
                pending[i].decl.name.span,
            );
            ok = false;
        }
    }
    // A root listed as a child closes a cycle or hangs below an unreachable task: both reported.
    if !reported.is_empty() || parent[root].is_some() {
        return None;
    }

    // Clauses that depend on the task's place.
    for (i, p) in pending.iter().enumerate() {
        let clause_span = |name: &str| {
            p.decl
                .clauses
                .iter()
                .find(|cl| cl.name() == name)
                .map(|cl| cl.keyword())
        };
        if i != root
            && let Some(span) = clause_span("goal")
        {
            c.report(
                Problem::ClauseNotAllowed {
                    clause: "goal",
                    reason: "only the root task has a goal",
                },
                span,
            );
            ok = false;
        }
        if i == root && clause_span("goal").is_none() {
            c.report(
                Problem::MissingField {
                    owner: format!("the root task `{}`", p.decl.name.name),
                    field: "goal",
                    example: "goal reach [x, y, z + 12 cm]",
                },
                p.decl.name.span,
            );
            ok = false;
        }
        if p.has_actions && p.children.is_none() {
            if let Some(span) = clause_span("select") {
                c.report(
                    Problem::ClauseNotAllowed {
                        clause: "select",
                        reason: "a lower-level task chooses its actions greedily (eq. 13)",
                    },
                    span,
                );
                ok = false;
            }
            if clause_span("localizes").is_none() {
                c.report(
                    Problem::MissingField {
                        owner: format!("the lower-level task `{}`", p.decl.name.name),
                        field: "localizes",
                        example: "localizes z",
                    },
                    p.decl.name.span,
                );
                ok = false;
            }
        }
        if let Some(Selection::Pomdp { .. }) = p.select
            && children[i].len() > MAX_POMDP_CHILDREN
        {
            c.report(
                Problem::OverLimit {
                    what: "the number of children of a `select pomdp` task",
                    value: children[i].len() as f64,
                    limit: MAX_POMDP_CHILDREN as u64,
                },
                clause_span("select").unwrap_or(p.decl.name.span),
            );
            ok = false;
        }
    }

    // Localised parameters, bottom-up.
    let mut localizes: Vec<Option<Vec<ParamId>>> = vec![None; n];
    fn localised(
        i: usize,
        pending: &[Pending],
        children: &[Vec<(usize, Span)>],
        memo: &mut Vec<Option<Vec<ParamId>>>,
    ) -> Vec<ParamId> {
        if let Some(l) = &memo[i] {
            return l.clone();
        }
        let l = match &pending[i].localizes {
            Some(l) => l.clone(),
            None => {
                let mut all = Vec::new();
                for (child, _) in &children[i] {
                    for p in localised(*child, pending, children, memo) {
                        if !all.contains(&p) {
                            all.push(p);
                        }
                    }
                }
                all.sort();
                all
            }
        };
        memo[i] = Some(l.clone());
        l
    }
    for i in 0..n {
        let l = localised(i, &pending, &children, &mut localizes);
        for (_, params) in &pending[i].until {
            for (param, span) in params {
                if !l.contains(param) {
                    c.report(
                        Problem::ThresholdNotLocalized {
                            param: c.param_names[*param].clone(),
                            task: pending[i].decl.name.name.clone(),
                        },
                        *span,
                    );
                    ok = false;
                }
            }
        }
    }

    // Anchors: the anchored task's branch waits for the anchor's branch at their lowest common ancestor.
    let ancestors = |mut t: usize| {
        let mut chain = vec![t];
        while let Some(p) = parent[t] {
            chain.push(p);
            t = p;
        }
        chain
    };
    let mut requires: Vec<Vec<Vec<usize>>> = children.iter().map(|ch| vec![Vec::new(); ch.len()]).collect();
    let mut anchors: Vec<Option<usize>> = vec![None; n];
    for (t, p) in pending.iter().enumerate() {
        let Some((_, Some(name))) = &p.sampler else {
            continue;
        };
        let Some(&a) = index.get(name.name.as_str()) else {
            let suggestion = suggest(&name.name, index.keys().copied());
            c.report(
                Problem::UnknownTask {
                    name: name.name.clone(),
                    suggestion,
                },
                name.span,
            );
            ok = false;
            continue;
        };
        if !pending[a].has_actions {
            c.report(
                Problem::AnchorNotLower {
                    anchor: name.name.clone(),
                },
                name.span,
            );
            ok = false;
            continue;
        }
        if a == t {
            c.report(
                Problem::AnchorNotBefore {
                    task: p.decl.name.name.clone(),
                    anchor: name.name.clone(),
                    reason: "a task cannot start at its own contact".into(),
                },
                name.span,
            );
            ok = false;
            continue;
        }
        if !reached[t] || !reached[a] {
            continue;
        }
        let chain_t = ancestors(t);
        let chain_a = ancestors(a);
        let Some(lca_pos) = chain_t.iter().position(|x| chain_a.contains(x)) else {
            continue;
        };
        let lca = chain_t[lca_pos];
        let branch_t = chain_t[lca_pos - 1];
        let Some(pos_a) = chain_a.iter().position(|x| *x == lca) else {
            continue;
        };
        let branch_a = chain_a[pos_a - 1];
        let index_t = children[lca].iter().position(|(ch, _)| *ch == branch_t);
        let index_a = children[lca].iter().position(|(ch, _)| *ch == branch_a);
        if let (Some(it), Some(ia)) = (index_t, index_a)
            && !requires[lca][it].contains(&ia)
        {
            requires[lca][it].push(ia);
        }
        anchors[t] = Some(a);
    }
    for lca in 0..n {
        if let Some(cycle) = requires_cycle(&requires[lca]) {
            let names: Vec<String> = cycle
                .iter()
                .map(|&k| pending[children[lca][k].0].decl.name.name.clone())
                .collect();
            let span = children[lca][cycle[0]].1;
            c.report(
                Problem::AnchorNotBefore {
                    task: names[0].clone(),
                    anchor: names.get(1).cloned().unwrap_or_default(),
                    reason: format!("the branches {} each wait for the other", names.join(" and ")),
                },
                span,
            );
            ok = false;
        }
        for r in &mut requires[lca] {
            r.sort();
        }
    }

    if !ok {
        return None;
    }

    let mut tasks = Vec::with_capacity(n);
    for (i, p) in pending.into_iter().enumerate() {
        let until = p.until.into_iter().map(|(t, _)| t).collect();
        let localizes = localizes[i].clone().unwrap_or_default();
        let kind = if p.has_actions {
            let (mut sampler, _) = p.sampler?;
            if let StartSpec::Anchored { task } = &mut sampler.start {
                *task = anchors[i]?;
            }
            TaskKind::Lower { sampler, goal: p.goal }
        } else {
            TaskKind::Higher {
                children: children[i].iter().map(|(ch, _)| *ch).collect(),
                select: p.select.unwrap_or(Selection::Greedy),
                requires: requires[i].clone(),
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
    Some((tasks, root))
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
