//! The tasks' pass: each task's own clauses (`localizes`, `select`, `cost`, `until`, `goal`) and
//! samplers (starts, directions, guards), lowered before the hierarchy as a whole is checked
//! (`hierarchy.rs`).

use super::*;

impl<'a> Compiler<'a> {
    pub(super) fn tasks(&mut self, decls: &'a [ast::TaskDecl]) -> Option<(Vec<Task>, TaskId)> {
        if self.over_limit("the number of tasks", decls.len(), MAX_TASKS, || {
            decls[MAX_TASKS].name.span
        }) {
            return None;
        }
        let mut pending = Vec::new();
        let mut index: HashMap<&str, usize> = HashMap::new();
        for decl in decls {
            if let Some(&first) = index.get(decl.name.name.as_str()) {
                let first_span = decls[first_decl(decls, first, &pending)].name.span;
                self.diagnostics.push(
                    Diagnostic::new(
                        Problem::DuplicateTask {
                            name: decl.name.name.clone(),
                        },
                        decl.name.span,
                    )
                    .with_related(first_span, "first declared here"),
                );
                continue;
            }
            index.insert(decl.name.name.as_str(), pending.len());
            pending.push(self.task(decl));
        }
        hierarchy::check(self, pending, &index)
    }

    pub(super) fn task(&mut self, decl: &'a ast::TaskDecl) -> Pending<'a> {
        let mut p = Pending {
            decl,
            localizes: None,
            until: Vec::new(),
            cost: None,
            children: None,
            select: None,
            goal: None,
            samplers: Vec::new(),
            has_actions: false,
            sensor: (None, None),
            after: Vec::new(),
        };
        let mut seen: HashMap<&'static str, Span> = HashMap::new();
        for clause in &decl.clauses {
            if let Some(first) = seen.get(clause.name())
                && !matches!(clause, Clause::Actions { .. })
            {
                let first = *first;
                self.diagnostics.push(
                    Diagnostic::new(Problem::DuplicateClause { clause: clause.name() }, clause.keyword())
                        .with_related(first, "first given here"),
                );
                continue;
            }
            seen.insert(clause.name(), clause.keyword());
            match clause {
                Clause::Children { names, .. } => p.children = Some(names.iter().collect()),
                Clause::Localizes { names, .. } => {
                    let mut ids = Vec::new();
                    for name in names {
                        if let Some(id) = self.param_ref(name)
                            && !ids.contains(&id)
                        {
                            ids.push(id);
                        }
                    }
                    p.localizes = Some(ids);
                }
                Clause::Select { selection, .. } => p.select = self.selection(selection),
                Clause::Goal { target, .. } => p.goal = self.vec3(target, "the goal", Dim::LENGTH),
                Clause::Cost { model, .. } => p.cost = self.cost(model),
                Clause::Until { terms, .. } => {
                    for term in terms {
                        if let Some(t) = self.term(term) {
                            p.until.push(t);
                        }
                    }
                }
                Clause::Actions {
                    keyword,
                    count,
                    start,
                    motion,
                } => {
                    p.has_actions = true;
                    if p.samplers.len() == MAX_SAMPLERS {
                        self.report(
                            Problem::OverLimit {
                                what: "the number of samplers of a task",
                                value: (MAX_SAMPLERS + 1) as f64,
                                limit: MAX_SAMPLERS as u64,
                            },
                            *keyword,
                        );
                        continue;
                    }
                    let sampler = self.sampler(&decl.name.name, *keyword, count, start, motion);
                    p.samplers.push(sampler);
                }
                Clause::Sensor { fields, .. } => p.sensor = self.task_sensor(fields),
                Clause::After { names, .. } => p.after = names.iter().collect(),
            }
        }
        let total: usize = p.samplers.iter().flatten().map(|(s, _)| s.count).sum();
        if total as u64 > MAX_ACTIONS {
            self.report(
                Problem::OverLimit {
                    what: "the number of candidate actions of a task (all its samplers')",
                    value: total as f64,
                    limit: MAX_ACTIONS,
                },
                decl.name.span,
            );
        }
        p
    }

    pub(super) fn selection(&mut self, selection: &'a SelectDecl) -> Option<Selection> {
        match selection {
            SelectDecl::Greedy => Some(Selection::Greedy),
            SelectDecl::Pomdp { options } => {
                let fields = self.fields("pomdp", options, &["horizon", "epsilon"]);
                let horizon = match fields.get("horizon") {
                    Some(e) => self.count(e, "the horizon", MAX_HORIZON).map(|h| h as u32),
                    None => Some(4),
                };
                let epsilon = match fields.get("epsilon") {
                    Some(e) => self
                        .in_range(e, "epsilon", Dim::NONE, (0.0, 1.0, "(0, 1)"), false, false)
                        .map(Some),
                    None => Some(None),
                };
                Some(Selection::Pomdp {
                    horizon: horizon?,
                    epsilon: epsilon?,
                })
            }
        }
    }

    pub(super) fn cost(&mut self, model: &'a CostDecl) -> Option<CostModel> {
        Some(match model {
            CostDecl::Unit => CostModel::Unit,
            CostDecl::PathLength => CostModel::PathLength,
            CostDecl::Time => CostModel::Time,
            CostDecl::ExpectedActions => CostModel::ExpectedActions,
            CostDecl::Constant(e) => CostModel::Constant(self.positive(e, "a constant cost", Dim::NONE)?),
        })
    }

    pub(super) fn params_of(&mut self, names: &[ast::Ident]) -> Option<Vec<(ParamId, Span)>> {
        let mut out = Vec::new();
        let mut ok = true;
        for name in names {
            match self.param_ref(name) {
                // A parameter whose declaration failed has no dimension to check against.
                Some(id) if self.param_failed[id] => ok = false,
                Some(id) => out.push((id, name.span)),
                None => ok = false,
            }
        }
        ok.then_some(out)
    }

    /// A probability to exceed (`p(..) > Q`, `prob(..) > Q`), in (0, 1).
    fn probability_threshold(&mut self, e: &ast::Expr) -> Option<f64> {
        self.in_range(
            e,
            "a probability threshold",
            Dim::NONE,
            (0.0, 1.0, "(0, 1)"),
            false,
            false,
        )
    }

    /// The listed parameters, if none is discrete: a spread or an entropy of a value's index
    /// would mean nothing (`prob(kind) > P` is the discrete parameter's threshold).
    pub(super) fn continuous(
        &mut self,
        params: Vec<(ParamId, Span)>,
        place: &'static str,
    ) -> Option<Vec<(ParamId, Span)>> {
        let mut ok = true;
        for (id, span) in &params {
            if self.param_values.get(*id).is_some_and(|v| !v.is_empty()) {
                let param = self.param_names.get(*id).cloned().unwrap_or_default();
                self.report(Problem::DiscreteInExpression { param, place }, *span);
                ok = false;
            }
        }
        ok.then_some(params)
    }

    /// The one dimension shared by the listed parameters, for a threshold's unit.
    pub(super) fn shared_dim(&mut self, params: &[(ParamId, Span)], term: &'static str) -> Option<Dim> {
        let (first_id, _) = *params.first()?;
        let first = Dim::from_dimension(self.param_dims[first_id]);
        for (id, span) in params {
            let d = Dim::from_dimension(self.param_dims[*id]);
            if d != first {
                let name = |i: usize| self.param_names.get(i).cloned().unwrap_or_default();
                let group = |dim: Dim| {
                    params
                        .iter()
                        .filter(|(p, _)| Dim::from_dimension(self.param_dims[*p]) == dim)
                        .map(|(p, _)| name(*p))
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                let threshold = |dim: Dim| match dim {
                    Dim::LENGTH => "3 mm",
                    Dim::ANGLE => "1 deg",
                    _ => "0.1",
                };
                let example = match term {
                    "p" => format!(
                        "p({} +- {}) > 0.95 and p({} +- {}) > 0.95",
                        group(first),
                        threshold(first),
                        group(d),
                        threshold(d)
                    ),
                    _ => format!(
                        "{term}({}) < {} and {term}({}) < {}",
                        group(first),
                        threshold(first),
                        group(d),
                        threshold(d)
                    ),
                };
                return self.fail(
                    Problem::MixedDimensions {
                        term,
                        first: (name(first_id), first.to_string()),
                        other: (name(*id), d.to_string()),
                        example: example.to_string(),
                    },
                    *span,
                );
            }
        }
        Some(first)
    }

    pub(super) fn term(&mut self, term: &'a ast::TermDecl) -> Option<(Termination, Vec<(ParamId, Span)>)> {
        match &term.kind {
            TermKind::Std { params, below } => {
                let params = self.params_of(params)?;
                let params = self.continuous(params, "a `std` threshold")?;
                let dim = self.shared_dim(&params, "std")?;
                let below = self.positive(below, "a standard-deviation threshold", dim)?;
                Some((
                    Termination::Std {
                        params: params.iter().map(|p| p.0).collect(),
                        below,
                    },
                    params,
                ))
            }
            TermKind::StdOf { expr, text, below } => {
                let what = "the expression of `std(..)`";
                let (x, d) = match self.lower(expr)? {
                    Value::Scalar(x, d) => (x, d),
                    Value::Vector(items) => {
                        return self.fail(
                            Problem::TypeMismatch {
                                what,
                                expected: "a number".into(),
                                found: format!("a {}-vector", items.len()),
                            },
                            expr.span,
                        );
                    }
                };
                let dimension = match d {
                    DimOrAny::Is(Dim::LENGTH) => Dimension::Length,
                    DimOrAny::Is(Dim::ANGLE) => Dimension::Angle,
                    DimOrAny::Is(Dim::NONE) => Dimension::Dimensionless,
                    other => {
                        return self.fail(
                            Problem::UnitMismatch {
                                what,
                                expected: "a length, an angle or a plain number".into(),
                                hint: UnitHint::Plain,
                                found: other.describe(),
                            },
                            expr.span,
                        );
                    }
                };
                self.check_folded(&x, what, Dim::from_dimension(dimension), expr.span)?;
                if x.as_const().is_some() {
                    return self.fail(
                        Problem::TypeMismatch {
                            what,
                            expected: "an expression of the world's parameters".into(),
                            found: "a constant, whose spread is always 0".into(),
                        },
                        expr.span,
                    );
                }
                let below = self.positive(below, "a standard-deviation threshold", Dim::from_dimension(dimension))?;
                let params = x.params().into_iter().map(|p| (p, expr.span)).collect();
                Some((
                    Termination::StdOf {
                        text: text.clone(),
                        expr: x,
                        dimension,
                        below,
                    },
                    params,
                ))
            }
            TermKind::Entropy { params, below } => {
                let params = self.params_of(params)?;
                let params = self.continuous(params, "an `entropy` threshold")?;
                let below = self.constant(below, "an entropy threshold (nats)", Dim::NONE)?;
                Some((
                    Termination::Entropy {
                        params: params.iter().map(|p| p.0).collect(),
                        below,
                    },
                    params,
                ))
            }
            TermKind::Mass {
                params,
                tolerance,
                above,
            } => {
                let params = self.params_of(params)?;
                let params = self.continuous(params, "a `p(.. +- ..)` threshold")?;
                let dim = self.shared_dim(&params, "p")?;
                let tolerance = self.positive(tolerance, "a tolerance", dim);
                let above = self.probability_threshold(above);
                Some((
                    Termination::Mass {
                        params: params.iter().map(|p| p.0).collect(),
                        tolerance: tolerance?,
                        above: above?,
                    },
                    params,
                ))
            }
            TermKind::Mode { param, above } => {
                let found = self.params_of(std::slice::from_ref(param))?;
                let (id, span) = *found.first()?;
                if self.param_values.get(id).is_none_or(|v| v.is_empty()) {
                    return self.fail(
                        Problem::NotDiscrete {
                            what: "`prob(..)`",
                            param: param.name.clone(),
                        },
                        span,
                    );
                }
                let above = self.probability_threshold(above)?;
                Some((Termination::Mode { param: id, above }, found))
            }
            TermKind::Budget(e) => Some((
                Termination::Budget(self.count(e, "a budget", MAX_BUDGET)? as u32),
                Vec::new(),
            )),
            TermKind::All(terms) | TermKind::Any(terms) => {
                let (mut out, mut spans, mut ok) = (Vec::new(), Vec::new(), true);
                for t in terms {
                    let clause = match t.kind {
                        TermKind::Budget(_) => Some("budget"),
                        TermKind::Gain(_) => Some("gain"),
                        _ => None,
                    };
                    if let Some(clause) = clause {
                        self.report(
                            Problem::ClauseNotAllowed {
                                clause,
                                reason: "a budget or a gain threshold ends a task by itself: give it after `or`, outside `and` and parentheses",
                            },
                            t.span,
                        );
                        ok = false;
                        continue;
                    }
                    match self.term(t) {
                        Some((term, params)) => {
                            out.push(term);
                            spans.extend(params);
                        }
                        None => ok = false,
                    }
                }
                let term = match term.kind {
                    TermKind::All(_) => Termination::All(out),
                    _ => Termination::Any(out),
                };
                ok.then_some((term, spans))
            }
            TermKind::Gain(e) => {
                let v = self.in_range(
                    e,
                    "a gain threshold (nats)",
                    Dim::NONE,
                    (0.0, f64::INFINITY, "[0, inf)"),
                    true,
                    false,
                )?;
                Some((Termination::Gain(v), Vec::new()))
            }
        }
    }

    pub(super) fn sampler(
        &mut self,
        task: &str,
        keyword: Span,
        count: &'a ast::Expr,
        starts: &'a [ast::StartDecl],
        motions: &'a [ast::MotionDecl],
    ) -> Option<PendingSampler> {
        let count = self
            .count(count, "the number of actions", MAX_ACTIONS)
            .map(|n| n as usize);
        for extra in starts.iter().skip(1) {
            self.report(
                Problem::DuplicateField {
                    section: "actions",
                    field: "start".into(),
                },
                extra.keyword,
            );
        }
        for extra in motions.iter().skip(1) {
            self.report(
                Problem::DuplicateField {
                    section: "actions",
                    field: "move".into(),
                },
                extra.keyword,
            );
        }
        let owner = format!("the sampler of `{task}`");
        let Some(start) = starts.first() else {
            return self.fail(
                Problem::MissingField {
                    owner,
                    field: "start",
                    example: "start at [0, 0, 1.2 m]".into(),
                },
                keyword,
            );
        };
        let Some(motion) = motions.first() else {
            return self.fail(
                Problem::MissingField {
                    owner,
                    field: "move",
                    example: "move down until contact within 1 m".into(),
                },
                keyword,
            );
        };
        // Grid counts, lengths and speeds are known before the run; the points and a `toward`
        // target may read what is known when the task starts.
        let grid = match &start.kind {
            StartKind::Grid(_, _, counts) => self.grid_counts(counts),
            _ => Some([1; 3]),
        };
        let max_length = self.positive(&motion.max_length, "the maximum length of a motion", Dim::LENGTH);
        let speed = match &motion.speed {
            Some(e) => self.positive(e, "a motion's speed", Dim::SPEED).map(Some),
            None => Some(None),
        };
        let plain_direction = match &motion.direction {
            DirectionDecl::Toward(_) | DirectionDecl::Heading(_) => None,
            other => Some(self.direction(other)),
        };
        self.plan = Some(Plan::default());
        let start_spec = self.start(&start.kind, grid);
        let direction = match (&motion.direction, plain_direction) {
            (_, Some(direction)) => direction,
            (DirectionDecl::Toward(target), None) => self
                .vec3(target, "the point a motion heads toward", Dim::LENGTH)
                .map(DirectionSpec::Toward),
            // A heading may read what is known at the start: `heading estimate(theta) + 90 deg`.
            (DirectionDecl::Heading(e), None) => self.scalar(e, "a heading", Dim::ANGLE).map(|a| match a {
                Expr::Const(v) => DirectionSpec::Heading(v),
                a => DirectionSpec::HeadingKnown(a),
            }),
            (_, None) => None,
        };
        let plan = self.plan.take().unwrap_or_default();
        let guard = match motion.guard {
            GuardDecl::Contact => Guard::Contact,
            GuardDecl::Release => Guard::Release,
        };
        Some((
            Sampler {
                count: count?,
                known: plan.known,
                start: start_spec?,
                direction: direction?,
                guard,
                max_length: max_length?,
                speed: speed?,
                noise: None,
                miss: None,
            },
            plan.anchors,
        ))
    }

    /// The start of a sampler, its points lowered with `self.plan` active.
    pub(super) fn start(&mut self, kind: &'a StartKind, grid: Option<[u32; 3]>) -> Option<StartSpec> {
        match kind {
            StartKind::Fixed(e) => self.vec3(e, "a start point", Dim::LENGTH).map(StartSpec::Fixed),
            StartKind::Uniform(a, b) => {
                let low = self.vec3(a, "a corner of the start box", Dim::LENGTH);
                let high = self.vec3(b, "a corner of the start box", Dim::LENGTH);
                let (low, high) = (low?, high?);
                if let Some(axis) =
                    (0..3).find(|&i| matches!((low[i].as_const(), high[i].as_const()), (Some(l), Some(h)) if l > h))
                {
                    return self.fail(
                        Problem::OutOfRange {
                            what: "the upper corner of the start box",
                            value: high[axis].as_const().unwrap_or(f64::NAN),
                            range: "at or above the lower corner in x, y and z".into(),
                        },
                        b.span,
                    );
                }
                Some(StartSpec::Uniform { low, high })
            }
            StartKind::Linspace(a, b) => {
                let from = self.vec3(a, "an end of the start segment", Dim::LENGTH);
                let to = self.vec3(b, "an end of the start segment", Dim::LENGTH);
                Some(StartSpec::Linspace { from: from?, to: to? })
            }
            StartKind::Grid(a, b, _) => {
                let low = self.vec3(a, "a corner of the start grid", Dim::LENGTH);
                let high = self.vec3(b, "a corner of the start grid", Dim::LENGTH);
                Some(StartSpec::Grid {
                    low: low?,
                    high: high?,
                    counts: grid?,
                })
            }
        }
    }

    /// The counts per axis of a start grid.
    pub(super) fn grid_counts(&mut self, counts: &'a ast::Expr) -> Option<[u32; 3]> {
        let n = self.const_vec3(counts, "the grid's counts", Dim::NONE)?;
        let mut grid = [1u32; 3];
        for i in 0..3 {
            if n[i].fract() != 0.0 {
                return self.fail(
                    Problem::NotInteger {
                        what: "a grid count",
                        value: n[i],
                    },
                    counts.span,
                );
            }
            if n[i] < 1.0 {
                return self.fail(
                    Problem::NotPositive {
                        what: "a grid count",
                        value: n[i],
                    },
                    counts.span,
                );
            }
            if n[i] > MAX_ACTIONS as f64 {
                return self.fail(
                    Problem::OverLimit {
                        what: "a grid count",
                        value: n[i],
                        limit: MAX_ACTIONS,
                    },
                    counts.span,
                );
            }
            grid[i] = n[i] as u32;
        }
        Some(grid)
    }

    pub(super) fn direction(&mut self, decl: &'a DirectionDecl) -> Option<DirectionSpec> {
        match decl {
            DirectionDecl::Down => Some(DirectionSpec::Fixed([0.0, 0.0, -1.0])),
            // Lowered by `sampler`, with what the task knows when it starts.
            DirectionDecl::Toward(_) | DirectionDecl::Heading(_) => None,
            DirectionDecl::Up => Some(DirectionSpec::Fixed([0.0, 0.0, 1.0])),
            DirectionDecl::Vector(e) => {
                // A word that is neither a direction nor a name in scope: a misspelt direction.
                if let ast::ExprKind::Name(word) = &e.kind
                    && !self.param_index.contains_key(word.name.as_str())
                    && !self.let_names.contains(word.name.as_str())
                    && !self.unparsed.names.contains(&word.name)
                {
                    let suggestion = suggest(&word.name, crate::diagnostics::DIRECTION_WORDS);
                    return self.fail(
                        Problem::Syntax {
                            expected: vec![crate::diagnostics::DIRECTION.into()],
                            found: format!("`{}`", word.name),
                            suggestion,
                            reserved: false,
                        },
                        word.span,
                    );
                }
                let v = self.const_vec3(e, "a direction", Dim::NONE)?;
                let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                if norm <= 0.0 {
                    return self.fail(
                        Problem::NotPositive {
                            what: "the length of a direction",
                            value: norm,
                        },
                        e.span,
                    );
                }
                Some(DirectionSpec::Fixed([v[0] / norm, v[1] / norm, v[2] / norm]))
            }
            DirectionDecl::HeadingUniform(a, b) | DirectionDecl::HeadingLinspace(a, b) => {
                let low = self.constant(a, "a heading", Dim::ANGLE);
                let high = self.constant(b, "a heading", Dim::ANGLE);
                let (low, high) = (low?, high?);
                if high <= low {
                    return self.fail(
                        Problem::OutOfRange {
                            what: "the upper heading",
                            value: high,
                            range: "above the lower heading".into(),
                        },
                        b.span,
                    );
                }
                Some(if matches!(decl, DirectionDecl::HeadingUniform(..)) {
                    DirectionSpec::HeadingUniform { low, high }
                } else {
                    DirectionSpec::HeadingLinspace { low, high }
                })
            }
            DirectionDecl::Cone { axis, half_angle } => {
                let axis = match self.direction(axis)? {
                    DirectionSpec::Fixed(v) => v,
                    _ => return None,
                };
                let half_angle = self.in_range(
                    half_angle,
                    "a cone's half angle",
                    Dim::ANGLE,
                    (0.0, std::f64::consts::PI, "[0 deg, 180 deg]"),
                    true,
                    true,
                )?;
                Some(DirectionSpec::Cone { axis, half_angle })
            }
        }
    }
}
