//! The world's pass: its `let`s, parameters and priors, correlations, and shapes, each solid's
//! fields checked against the table of words and its values lowered.

use super::*;

impl<'a> Compiler<'a> {
    /// At most `MAX_PARAMETERS` parameters and `MAX_SHAPES` shapes, checked before any is compiled.
    pub(super) fn world_within_limits(&mut self, world: &ast::World) -> bool {
        let shape_span = |shape: &ast::ShapeDecl| match shape {
            ast::ShapeDecl::Solid { span, .. } | ast::ShapeDecl::Floor { span, .. } => *span,
        };
        let over = self.over_limit("the number of parameters", world.params.len(), MAX_PARAMETERS, || {
            world.params[MAX_PARAMETERS].name.span
        }) || self.over_limit("the number of shapes", world.shapes.len(), MAX_SHAPES, || {
            shape_span(&world.shapes[MAX_SHAPES])
        }) || self.over_limit("the number of frames", world.frames.len(), MAX_SHAPES, || {
            world.frames[MAX_SHAPES].span
        }) || self.over_limit("the number of constraints", world.constraints.len(), MAX_SHAPES, || {
            world.constraints[MAX_SHAPES].span
        });
        !over
    }

    // ------------------------------------------------------------ world

    #[allow(clippy::type_complexity)]
    pub(super) fn world(
        &mut self,
        world: &'a ast::World,
        lets: &'a [ast::LetDecl],
    ) -> (
        Option<Vec<Param>>,
        Option<Vec<Vec<f64>>>,
        Option<(Vec<Frame>, Vec<Shape>, Vec<Condition>)>,
    ) {
        // Register names first, so that shapes may use any parameter.
        for decl in &world.params {
            if self.param_index.contains_key(decl.name.name.as_str()) {
                self.diagnostics.push(
                    Diagnostic::new(
                        Problem::DuplicateParameter {
                            name: decl.name.name.clone(),
                        },
                        decl.name.span,
                    )
                    .with_related(
                        world
                            .params
                            .iter()
                            .find(|p| p.name.name == decl.name.name)
                            .map_or(decl.span, |p| p.name.span),
                        "first declared here",
                    ),
                );
                continue;
            }
            self.param_index.insert(decl.name.name.as_str(), self.param_names.len());
            self.param_names.push(decl.name.name.clone());
            self.param_dims.push(Dimension::Dimensionless);
            self.param_failed.push(false);
            self.param_values.push(match &decl.prior {
                ast::PriorDecl::Categorical { values, .. } => values.iter().map(|(v, _)| v.name.clone()).collect(),
                _ => Vec::new(),
            });
        }
        // The dimension of each parameter comes from its prior.
        let mut params = Vec::new();
        let mut ok = true;
        let mut seen = std::collections::HashSet::new();
        for decl in &world.params {
            if !seen.insert(decl.name.name.as_str()) {
                continue;
            }
            match self.param(decl) {
                Some(p) => {
                    let index = params.len();
                    self.param_dims[index] = p.dimension;

                    params.push(p);
                }
                None => {
                    ok = false;
                    let index = params.len();
                    self.param_failed[index] = true;
                    params.push(Param {
                        name: decl.name.name.clone(),
                        doc: None,
                        dimension: Dimension::Dimensionless,
                        mean: 0.0,
                        std: 1.0,
                        bounds: None,
                        uniform: false,
                        categories: Vec::new(),
                    });
                }
            }
        }
        let covariance = self.covariance(world, &params);
        // The `let`s, after the parameters they may use and before everything that may use them.
        self.lets(lets);
        let (frames, placed) = self.frames(world);
        let shapes = self.shapes(world, &placed);
        let conditions = self.conditions(world);
        let shapes = match (frames, shapes, conditions) {
            (Some(frames), Some(shapes), Some(conditions)) => Some((frames, shapes, conditions)),
            _ => None,
        };
        (ok.then_some(params), covariance, shapes)
    }

    /// Lower every `let`, in the file's order: each may use the parameters and the `let`s above
    /// it. A name already taken, or used before its `let`, is `seqasub::let_name`.
    pub(super) fn lets(&mut self, lets: &'a [ast::LetDecl]) {
        self.let_names = lets.iter().map(|l| l.name.name.as_str()).collect();
        let mut declared: HashMap<&'a str, Span> = HashMap::new();
        for decl in lets {
            let name = decl.name.name.as_str();
            if self.param_index.contains_key(name) {
                self.report(
                    Problem::LetTaken {
                        name: name.to_string(),
                        by: "a parameter",
                    },
                    decl.name.span,
                );
                self.lets.insert(name, None);
                continue;
            }
            if let Some(first) = declared.get(name) {
                let first = *first;
                self.diagnostics.push(
                    Diagnostic::new(
                        Problem::LetTaken {
                            name: name.to_string(),
                            by: "declared by another `let`",
                        },
                        decl.name.span,
                    )
                    .with_related(first, "first declared here"),
                );
                continue;
            }
            declared.insert(name, decl.name.span);
            let mut value = self.lower(&decl.value);
            if let Some(v) = &value {
                let widest = expr::widest_tokens(v);
                if widest > MAX_EXPR_TOKENS {
                    self.report(
                        Problem::WrittenOut {
                            what: format!("`{name}`"),
                            limit: MAX_EXPR_TOKENS,
                        },
                        decl.name.span,
                    );
                    value = None;
                }
            }
            self.lets.insert(name, value);
        }
    }

    pub(super) fn param(&mut self, decl: &ast::ParamDecl) -> Option<Param> {
        let (first, second, uniform) = match &decl.prior {
            ast::PriorDecl::Categorical { values, span } => return self.categorical_param(decl, values, *span),
            ast::PriorDecl::Normal { mean, std } => (mean, std, false),
            ast::PriorDecl::Uniform { low, high } => (low, high, true),
        };
        let bounds = decl.bounds.iter().flat_map(|(a, b, _)| [a, b]);
        for e in [first, second].into_iter().chain(bounds) {
            if let Some(name) = expr::first_name(e) {
                return self.fail(
                    Problem::NotConstant {
                        what: "a prior",
                        param: name.name.clone(),
                    },
                    name.span,
                );
            }
        }
        let mean = self.lower(first);
        let std = self.lower(second);
        let (mean, std) = (mean?, std?);
        let (Value::Scalar(mean_expr, mean_dim), Value::Scalar(std_expr, std_dim)) = (mean, std) else {
            return self.fail(
                Problem::TypeMismatch {
                    what: "a prior's mean and standard deviation",
                    expected: "numbers".into(),
                    found: "a vector".into(),
                },
                first.span.to(second.span),
            );
        };
        let dim = match (mean_dim, std_dim) {
            (DimOrAny::Is(a), DimOrAny::Is(b)) if a != b => {
                return self.fail(
                    Problem::DimensionMismatch {
                        op: "compare",
                        left: a.to_string(),
                        right: b.to_string(),
                    },
                    first.span.to(second.span),
                );
            }
            (DimOrAny::Is(a), _) | (_, DimOrAny::Is(a)) => a,
            _ => Dim::NONE,
        };
        let dimension = match dim {
            Dim::LENGTH => Dimension::Length,
            Dim::ANGLE => Dimension::Angle,
            Dim::NONE => Dimension::Dimensionless,
            other => {
                return self.fail(
                    Problem::UnitMismatch {
                        what: "a parameter",
                        expected: "a length, an angle or a plain number".into(),
                        hint: UnitHint::Length,
                        found: other.to_string(),
                    },
                    first.span,
                );
            }
        };
        let _ = (mean_expr, std_expr);
        if uniform {
            return self.uniform_param(decl, (first, second), dim, dimension);
        }
        let mean = self.constant(first, "a prior's mean", dim);
        let std = self.positive(second, "a prior's standard deviation", dim);
        let (mean, std) = (mean?, std?);
        // The covariance squares the spread: a plain-number prior is held to the bound too (with a
        // unit, `constant` did it already).
        if dim == Dim::NONE {
            self.bounded(mean, "a prior's mean", first.span)?;
            self.bounded(std, "a prior's standard deviation", second.span)?;
        }
        let bounds = match &decl.bounds {
            None => None,
            Some((low, high, span)) => {
                let low = self.constant(low, "a lower bound", dim);
                let high = self.constant(high, "an upper bound", dim);
                let (low, high) = (low?, high?);
                if low >= high {
                    return self.fail(
                        Problem::InvalidBounds {
                            param: decl.name.name.clone(),
                            reason: format!("the low end {low} is not below the high end {high}"),
                        },
                        *span,
                    );
                }
                if mean < low || mean > high {
                    return self.fail(
                        Problem::InvalidBounds {
                            param: decl.name.name.clone(),
                            reason: format!("the mean {mean} lies outside [{low}, {high}]"),
                        },
                        *span,
                    );
                }
                Some((low, high))
            }
        };
        Some(Param {
            name: decl.name.name.clone(),
            doc: decl.doc.clone(),
            dimension,
            mean,
            std,
            bounds,
            uniform: false,
            categories: Vec::new(),
        })
    }

    /// `uniform(LOW, HIGH) [in [A, B]]`: uniform over the ends, cut to the bounds if given; its
    /// mean and standard deviation are the uniform's, `(lo + hi) / 2` and `(hi - lo) / sqrt(12)`.
    pub(super) fn uniform_param(
        &mut self,
        decl: &ast::ParamDecl,
        (first, second): (&ast::Expr, &ast::Expr),
        dim: Dim,
        dimension: Dimension,
    ) -> Option<Param> {
        let low = self.constant(first, "a uniform prior's low end", dim);
        let high = self.constant(second, "a uniform prior's high end", dim);
        let (mut low, mut high) = (low?, high?);
        if dim == Dim::NONE {
            self.bounded(low, "a uniform prior's low end", first.span)?;
            self.bounded(high, "a uniform prior's high end", second.span)?;
        }
        if low >= high {
            return self.fail(
                Problem::InvalidBounds {
                    param: decl.name.name.clone(),
                    reason: format!("the uniform prior's low end {low} is not below its high end {high}"),
                },
                first.span.to(second.span),
            );
        }
        if let Some((a, b, span)) = &decl.bounds {
            let a = self.constant(a, "a lower bound", dim);
            let b = self.constant(b, "an upper bound", dim);
            let (a, b) = (a?, b?);
            if a.max(low) >= b.min(high) {
                return self.fail(
                    Problem::InvalidBounds {
                        param: decl.name.name.clone(),
                        reason: format!("[{a}, {b}] leaves nothing of uniform({low}, {high})"),
                    },
                    *span,
                );
            }
            (low, high) = (a.max(low), b.min(high));
        }
        Some(Param {
            name: decl.name.name.clone(),
            doc: decl.doc.clone(),
            dimension,
            mean: 0.5 * (low + high),
            std: (high - low) / 12f64.sqrt(),
            bounds: Some((low, high)),
            uniform: true,
            categories: Vec::new(),
        })
    }

    /// `categorical(NAME = P, ..)`: distinct value names, each probability in (0, 1], adding up
    /// to one (within 1e-6; they are then scaled to add up exactly). Its value is an index into
    /// them: `mean` and `std` are the index's under the prior, `bounds` `(0, K - 1)`.
    pub(super) fn categorical_param(
        &mut self,
        decl: &ast::ParamDecl,
        values: &[(ast::Ident, ast::Expr)],
        span: Span,
    ) -> Option<Param> {
        if let Some((_, _, bounds)) = &decl.bounds {
            return self.fail(
                Problem::DiscreteInExpression {
                    param: decl.name.name.clone(),
                    place: "truncation bounds",
                },
                *bounds,
            );
        }
        if self.over_limit(
            "the number of a discrete parameter's values",
            values.len(),
            MAX_VALUES,
            || span,
        ) {
            return None;
        }
        let mut categories: Vec<Category> = Vec::new();
        let mut ok = true;
        let mut seen: HashMap<&str, Span> = HashMap::new();
        for (name, p) in values {
            if let Some(first) = seen.get(name.name.as_str()) {
                let problem = Problem::DuplicateField {
                    section: "categorical",
                    field: name.name.clone(),
                };
                self.report_again(problem, name.span, *first, "first given here");
                ok = false;
                continue;
            }
            seen.insert(name.name.as_str(), name.span);
            match self.in_range(p, "a value's probability", Dim::NONE, (0.0, 1.0, "(0, 1]"), false, true) {
                Some(probability) => categories.push(Category {
                    name: name.name.clone(),
                    probability,
                }),
                None => ok = false,
            }
        }
        if !ok {
            return None;
        }
        if categories.len() < 2 {
            return self.fail(
                Problem::OutOfRange {
                    what: "the number of a categorical prior's values",
                    value: categories.len() as f64,
                    range: "[2, 64]".into(),
                },
                span,
            );
        }
        let sum: f64 = categories.iter().map(|c| c.probability).sum();
        if (sum - 1.0).abs() > 1e-6 {
            return self.fail(
                Problem::OutOfRange {
                    what: "the probabilities of a categorical prior, added up,",
                    value: sum,
                    range: "[0.999999, 1.000001]".into(),
                },
                span,
            );
        }
        for c in &mut categories {
            c.probability /= sum;
        }
        let mean: f64 = categories
            .iter()
            .enumerate()
            .map(|(i, c)| i as f64 * c.probability)
            .sum();
        let variance: f64 = categories
            .iter()
            .enumerate()
            .map(|(i, c)| c.probability * (i as f64 - mean).powi(2))
            .sum();
        Some(Param {
            name: decl.name.name.clone(),
            doc: decl.doc.clone(),
            dimension: Dimension::Dimensionless,
            mean,
            // A single value has no spread; the covariance still needs a positive one.
            std: variance.sqrt().max(0.5),
            bounds: Some((0.0, (categories.len() - 1) as f64)),
            uniform: false,
            categories,
        })
    }

    /// The `when PARAM == VALUE { .. }` blocks' conditions on their solids.
    pub(super) fn conditions(&mut self, world: &ast::World) -> Option<Vec<Condition>> {
        let mut out = Vec::new();
        let mut ok = true;
        for when in &world.whens {
            let Some(param) = self.param_ref(&when.param) else {
                ok = false;
                continue;
            };
            let values = self.param_values.get(param).cloned().unwrap_or_default();
            if values.is_empty() {
                if !self.param_failed.get(param).copied().unwrap_or(false) {
                    self.report(
                        Problem::NotDiscrete {
                            what: "`when`",
                            param: when.param.name.clone(),
                        },
                        when.param.span,
                    );
                }
                ok = false;
                continue;
            }
            let Some(value) = values.iter().position(|v| *v == when.value.name) else {
                let suggestion = suggest(&when.value.name, values.iter().map(String::as_str));
                self.report(
                    Problem::UnknownValue {
                        param: when.param.name.clone(),
                        value: when.value.name.clone(),
                        values: values.iter().map(|v| format!("`{v}`")).collect(),
                        suggestion,
                    },
                    when.value.span,
                );
                ok = false;
                continue;
            };
            out.extend(when.shapes.iter().map(|&shape| Condition { shape, param, value }));
        }
        ok.then_some(out)
    }

    pub(super) fn covariance(&mut self, world: &'a ast::World, params: &[Param]) -> Option<Vec<Vec<f64>>> {
        let n = params.len();
        let mut correlation = vec![vec![0.0; n]; n];
        for (i, row) in correlation.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        let mut given: HashMap<(usize, usize), Span> = HashMap::new();
        let mut ok = true;
        for decl in &world.correlations {
            let a = self.param_ref(&decl.first);
            let b = self.param_ref(&decl.second);
            let rho = self.in_range(
                &decl.value,
                "a correlation",
                Dim::NONE,
                (-1.0, 1.0, "(-1, 1)"),
                false,
                false,
            );
            let (Some(a), Some(b), Some(rho)) = (a, b, rho) else {
                ok = false;
                continue;
            };
            if let Some(discrete) = [(a, &decl.first), (b, &decl.second)]
                .into_iter()
                .find(|(i, _)| params.get(*i).is_some_and(|p| p.is_categorical()))
            {
                ok = false;
                self.report(
                    Problem::DiscreteInExpression {
                        param: discrete.1.name.clone(),
                        place: "a correlation",
                    },
                    discrete.1.span,
                );
                continue;
            }
            if let Some(uniform) = [(a, &decl.first), (b, &decl.second)]
                .into_iter()
                .find(|(i, _)| params.get(*i).is_some_and(|p| p.uniform))
            {
                ok = false;
                self.report(
                    Problem::ClauseNotAllowed {
                        clause: "correlate",
                        reason: "a correlation couples normal priors, and this parameter's prior is uniform",
                    },
                    uniform.1.span,
                );
                continue;
            }
            if a == b {
                ok = false;
                self.report(
                    Problem::OutOfRange {
                        what: "a correlation of a parameter with itself",
                        value: rho,
                        range: "other parameters only".into(),
                    },
                    decl.second.span,
                );
                continue;
            }
            let key = (a.min(b), a.max(b));
            if let Some(first) = given.get(&key) {
                ok = false;
                let first = *first;
                self.diagnostics.push(
                    Diagnostic::new(
                        Problem::DuplicateField {
                            section: "world",
                            field: format!("correlate {}, {}", decl.first.name, decl.second.name),
                        },
                        decl.span,
                    )
                    .with_related(first, "first given here"),
                );
                continue;
            }
            given.insert(key, decl.span);
            correlation[a][b] = rho;
            correlation[b][a] = rho;
        }
        let covariance: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| correlation[i][j] * params[i].std * params[j].std)
                    .collect()
            })
            .collect();
        if ok && !given.is_empty() && !positive_definite(&correlation) {
            let mut involved: Vec<usize> = given.keys().flat_map(|(a, b)| [*a, *b]).collect();
            involved.sort();
            involved.dedup();
            let span = world.correlations.first().map_or(world.keyword, |c| c.span);
            let span = world.correlations.iter().fold(span, |s, c| s.to(c.span));
            self.report(
                Problem::NotPositiveDefinite {
                    params: involved.iter().map(|&i| format!("`{}`", params[i].name)).collect(),
                },
                span,
            );
            return None;
        }
        // What compiles must run: the validator factorises the covariance too. A spread so small
        // that its square is not a normal number fails there (regression: `normal(0.7 m, 1e-300
        // cm)` compiled, and `run` refused its own tree with no diagnostic).
        if ok && !positive_definite(&covariance) {
            let smallest = (0..n).min_by(|&a, &b| params[a].std.total_cmp(&params[b].std));
            let span = smallest
                .and_then(|i| world.params.get(i))
                .map_or(world.keyword, |d| match &d.prior {
                    ast::PriorDecl::Normal { std, .. } => std.span,
                    _ => d.span,
                });
            self.report(
                Problem::OutOfRange {
                    what: "a prior's standard deviation",
                    value: smallest.map_or(0.0, |i| params[i].std),
                    range: "about [1e-150, 1e6] in SI units (the square of a smaller one is not a normal number)"
                        .into(),
                },
                span,
            );
            return None;
        }
        ok.then_some(covariance)
    }

    pub(super) fn param_ref(&mut self, ident: &ast::Ident) -> Option<ParamId> {
        match self.param_index.get(ident.name.as_str()) {
            Some(&i) => Some(i),
            // Declared in an item that did not parse: reported there.
            None if self.unparsed.names.contains(&ident.name) => None,
            None => {
                let suggestion = suggest(&ident.name, self.param_index.keys().copied());
                self.fail(
                    Problem::UnknownParameter {
                        name: ident.name.clone(),
                        suggestion,
                    },
                    ident.span,
                )
            }
        }
    }

    pub(super) fn shapes(&mut self, world: &'a ast::World, frames: &Placed<'a>) -> Option<Vec<Shape>> {
        let mut shapes = Vec::new();
        let mut ok = true;
        let mut names: HashMap<&str, Span> = frames.spans.clone();
        // Each shape's `when`, as written: solids of one name may stand under different values of
        // one discrete parameter (`when kind == mug { cylinder body .. }`, `when kind == can {
        // cylinder body .. }`), since no world has two of them.
        let mut under: Vec<Option<(&str, &str)>> = vec![None; world.shapes.len()];
        for when in &world.whens {
            for &i in &when.shapes {
                if let Some(u) = under.get_mut(i) {
                    *u = Some((when.param.name.as_str(), when.value.name.as_str()));
                }
            }
        }
        let mut named: HashMap<&str, Vec<Option<(&str, &str)>>> = HashMap::new();
        for (index, decl) in world.shapes.iter().enumerate() {
            match decl {
                ast::ShapeDecl::Floor { doc, height, .. } => {
                    match self.scalar(height, "the floor's height", Dim::LENGTH) {
                        Some(height) => shapes.push(Shape::Floor {
                            doc: doc.clone(),
                            height,
                        }),
                        None => ok = false,
                    }
                }
                ast::ShapeDecl::Solid {
                    kind,
                    doc,
                    name,
                    within,
                    fields,
                    ..
                } => {
                    let mine = under.get(index).copied().flatten();
                    let exclusive = |other: &Option<(&str, &str)>| match (mine, other) {
                        (Some((p, v)), Some((q, w))) => p == *q && v != *w,
                        _ => false,
                    };
                    let others = named.entry(name.name.as_str()).or_default();
                    let apart = !others.is_empty() && others.iter().all(exclusive);
                    others.push(mine);
                    if let Some(first) = names.get(name.name.as_str())
                        && !apart
                    {
                        let problem = Problem::DuplicateShape {
                            name: name.name.clone(),
                        };
                        self.report_again(problem, name.span, *first, "first declared here");
                        ok = false;
                        continue;
                    }
                    names.insert(name.name.as_str(), name.span);
                    let frame = match within {
                        Some(f) => match self.placement(f, world, frames) {
                            Some(i) => Some(i),
                            None => {
                                ok = false;
                                continue;
                            }
                        },
                        None => None,
                    };
                    match self.solid(*kind, doc, name, fields) {
                        Some(shape) => shapes.push(shape.in_frame(frame)),
                        None => ok = false,
                    }
                }
            }
        }
        ok.then_some(shapes)
    }

    /// One solid: its fields checked for its kind, its required fields present, its sizes positive
    /// where they are known, its hull not flat.
    pub(super) fn solid(
        &mut self,
        kind: ast::SolidKind,
        doc: &Option<String>,
        name: &ast::Ident,
        fields: &'a [ast::Field],
    ) -> Option<Shape> {
        use ast::SolidKind as K;
        let word = kind.word();
        let Some(words) = crate::words::solid(word) else {
            return self.fail(
                Problem::Internal {
                    message: format!("the solid kind `{word}` is not in the table of words"),
                },
                name.span,
            );
        };
        let (known, required) = (words.fields, words.required);
        let fields = self.fields(word, fields, known);
        let mut ok = true;
        for (field, example) in required {
            if !fields.contains_key(field) {
                self.report(
                    Problem::MissingField {
                        owner: format!("{word} `{}`", name.name),
                        field,
                        example: example.to_string(),
                    },
                    name.span,
                );
                ok = false;
            }
        }
        let center = match fields.get("center") {
            Some(e) => self.vec3(e, "a solid's centre", Dim::LENGTH),
            None => Some([Expr::Const(0.0), Expr::Const(0.0), Expr::Const(0.0)]),
        };
        let angle = |this: &mut Self, field: &str, what: &'static str| match fields.get(field) {
            Some(e) => this.scalar(e, what, Dim::ANGLE),
            None => Some(Expr::Const(0.0)),
        };
        let roll = angle(self, "roll", "a solid's roll");
        let pitch = angle(self, "pitch", "a solid's pitch");
        let yaw = angle(self, "yaw", "a solid's yaw");
        let rotation = match (roll, pitch, yaw) {
            (Some(roll), Some(pitch), Some(yaw)) => Some(Orientation { roll, pitch, yaw }),
            _ => None,
        };
        let length = |this: &mut Self, field: &str, what: &'static str| {
            let e = fields.get(field)?;
            let value = this.scalar(e, what, Dim::LENGTH)?;
            if let Expr::Const(v) = value
                && v <= 0.0
            {
                return this.fail(Problem::NotPositive { what, value: v }, e.span);
            }
            Some(value)
        };
        let name_text = name.name.clone();
        let shape = match kind {
            K::Box => {
                let size = fields.get("size").and_then(|e| {
                    let size = self.vec3(e, "a box's size", Dim::LENGTH)?;
                    for component in &size {
                        if let Expr::Const(v) = component
                            && *v <= 0.0
                        {
                            return self.fail(
                                Problem::NotPositive {
                                    what: "a box's size",
                                    value: *v,
                                },
                                e.span,
                            );
                        }
                    }
                    Some(size)
                });
                let wall = self.wall(
                    &fields,
                    "a box's wall",
                    size.as_ref().map(|s| {
                        let mut sizes: Vec<f64> = s.iter().filter_map(Expr::as_const).collect();
                        // The wall takes both sides of each horizontal extent, and one of the height.
                        if let [x, y, z] = sizes[..] {
                            sizes = vec![x / 2.0, y / 2.0, z];
                        } else {
                            sizes.clear();
                        }
                        sizes
                    }),
                );
                Shape::Box {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    size: size?,
                    rotation: rotation?,
                    wall: wall?,
                    frame: None,
                }
            }
            K::Cylinder => {
                let radius = length(self, "radius", "a cylinder's radius");
                let height = length(self, "height", "a cylinder's height");
                let known = [radius.as_ref(), height.as_ref()]
                    .into_iter()
                    .map(|e| e.and_then(Expr::as_const))
                    .collect::<Option<Vec<f64>>>();
                let wall = self.wall(&fields, "a cylinder's wall", known);
                Shape::Cylinder {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    radius: radius?,
                    height: height?,
                    rotation: rotation?,
                    wall: wall?,
                    frame: None,
                }
            }
            K::Capsule => {
                let radius = length(self, "radius", "a capsule's radius");
                let between = length(self, "length", "a capsule's length");
                Shape::Capsule {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    radius: radius?,
                    length: between?,
                    rotation: rotation?,
                    frame: None,
                }
            }
            K::Sphere => {
                let radius = length(self, "radius", "a sphere's radius");
                Shape::Sphere {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    radius: radius?,
                    frame: None,
                }
            }
            K::Mesh => {
                let file = fields.get("file").and_then(|e| self.asset(e));
                let scale = match fields.get("scale") {
                    Some(e) => self.scalar(e, "a mesh's scale", Dim::NONE).and_then(|v| match v {
                        Expr::Const(c) if c <= 0.0 => self.fail(
                            Problem::NotPositive {
                                what: "a mesh's scale",
                                value: c,
                            },
                            e.span,
                        ),
                        v => Some(v),
                    }),
                    None => Some(Expr::Const(1.0)),
                };
                Shape::Mesh {
                    name: name_text,
                    doc: doc.clone(),
                    file: file?,
                    scale: scale?,
                    center: center?,
                    rotation: rotation?,
                    frame: None,
                }
            }
            K::Convex => {
                let points = fields.get("points").and_then(|e| self.hull_points(e, name));
                Shape::Convex {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    points: points?,
                    rotation: rotation?,
                    frame: None,
                }
            }
        };
        ok.then_some(shape)
    }

    /// A container's `wall T`, if written: a positive length, and, where the solid's sizes are
    /// known, thinner than each of `within` (half a box's width and length, its height; a
    /// cylinder's radius and height). `Some(None)` when there is none.
    fn wall(
        &mut self,
        fields: &HashMap<&'static str, &'a ast::Expr>,
        what: &'static str,
        within: Option<Vec<f64>>,
    ) -> Option<Option<Expr>> {
        let Some(e) = fields.get("wall") else {
            return Some(None);
        };
        let value = self.scalar(e, what, Dim::LENGTH)?;
        if let Expr::Const(t) = value {
            if t <= 0.0 {
                return self.fail(Problem::NotPositive { what, value: t }, e.span);
            }
            if let Some(least) = within.and_then(|w| w.into_iter().reduce(f64::min))
                && t >= least
            {
                return self.fail(
                    Problem::OutOfRange {
                        what,
                        value: t,
                        range: format!("(0, {least}) m, so that the container is hollow").into(),
                    },
                    e.span,
                );
            }
        }
        Some(Some(value))
    }

    /// A mesh's `file "PATH"`: a quoted relative path that stays below the `.hier` file's
    /// directory. The file is not read here.
    pub(super) fn asset(&mut self, e: &'a ast::Expr) -> Option<Asset> {
        let ast::ExprKind::Text(path) = &e.kind else {
            return self.fail(
                Problem::TypeMismatch {
                    what: "a mesh's file",
                    expected: "a quoted path".into(),
                    found: "an expression".into(),
                },
                e.span,
            );
        };
        let outside = path.is_empty()
            || path.starts_with('/')
            || path.starts_with('\\')
            || path.as_bytes().get(1) == Some(&b':')
            || path.split(['/', '\\']).any(|part| part == "..");
        if outside {
            return self.fail(Problem::AssetOutside { path: path.clone() }, e.span);
        }
        Some(Asset {
            path: path.clone(),
            at: (e.span.start, e.span.end),
            mesh: None,
        })
    }

    /// A convex hull's `points [[x, y, z], ...]`: at least four, at most `MAX_HULL_POINTS`, and,
    /// when they are known numbers, not all in one plane.
    pub(super) fn hull_points(&mut self, e: &'a ast::Expr, name: &ast::Ident) -> Option<Vec<VecExpr>> {
        let ast::ExprKind::Vector(items) = &e.kind else {
            return self.fail(
                Problem::TypeMismatch {
                    what: "a convex hull's points",
                    expected: "a list of points `[[x, y, z], ...]`".into(),
                    found: "one value".into(),
                },
                e.span,
            );
        };
        if self.over_limit(
            "the number of a convex hull's points",
            items.len(),
            MAX_HULL_POINTS,
            || e.span,
        ) {
            return None;
        }
        let mut points = Vec::with_capacity(items.len());
        let mut ok = true;
        for item in items {
            match self.vec3(item, "a convex hull's point", Dim::LENGTH) {
                Some(p) => points.push(p),
                None => ok = false,
            }
        }
        if !ok {
            return None;
        }
        let known: Option<Vec<[f64; 3]>> = points
            .iter()
            .map(|p| match p {
                [Expr::Const(x), Expr::Const(y), Expr::Const(z)] => Some([*x, *y, *z]),
                _ => None,
            })
            .collect();
        let reason = if points.len() < 4 {
            Some("it has fewer than four points")
        } else if known.is_some_and(|k| !spans_volume(&k)) {
            Some("its points all lie in one plane")
        } else {
            None
        };
        if let Some(reason) = reason {
            return self.fail(
                Problem::DegenerateShape {
                    name: name.name.clone(),
                    reason,
                },
                e.span,
            );
        }
        Some(points)
    }
}

impl Compiler<'_> {
    /// Lower every `where LEFT > RIGHT`: the two sides of one dimension, their difference an
    /// expression of the parameters (a constant constraint says nothing about them).
    pub(super) fn constraints(&mut self, world: &ast::World) -> Option<Vec<Constraint>> {
        let mut out = Vec::new();
        let mut ok = true;
        for decl in &world.constraints {
            let (larger, smaller) = if decl.greater {
                (&decl.left, &decl.right)
            } else {
                (&decl.right, &decl.left)
            };
            let difference = ast::Expr {
                kind: ast::ExprKind::Binary(ast::BinaryOp::Sub, Box::new(larger.clone()), Box::new(smaller.clone())),
                span: decl.left.span.to(decl.right.span),
            };
            match self.constraint(decl, &difference) {
                Some(margin) => out.push(Constraint {
                    text: decl.text.clone(),
                    margin,
                    strict: decl.strict,
                    at: (decl.span.start, decl.span.end),
                }),
                None => ok = false,
            }
        }
        ok.then_some(out)
    }

    fn constraint(&mut self, decl: &ast::ConstraintDecl, difference: &ast::Expr) -> Option<Expr> {
        let what = "a constraint's sides";
        let (x, d) = match self.lower(difference)? {
            Value::Scalar(x, d) => (x, d),
            Value::Vector(items) => {
                return self.fail(
                    Problem::TypeMismatch {
                        what,
                        expected: "numbers".into(),
                        found: format!("a {}-vector", items.len()),
                    },
                    difference.span,
                );
            }
        };
        let dim = match d {
            DimOrAny::Is(d) => d,
            DimOrAny::Any => Dim::NONE,
        };
        self.check_folded(&x, what, dim, difference.span)?;
        if x.as_const().is_some() {
            return self.fail(
                Problem::TypeMismatch {
                    what: "a constraint",
                    expected: "a comparison of expressions of the world's parameters".into(),
                    found: "a comparison of constants, which says nothing about them".into(),
                },
                decl.span,
            );
        }
        Some(x)
    }
}

/// The world's frames by name, as compiled: each name's index in `TaskTree::frames` (none for a
/// frame that failed), and where each name is declared.
#[derive(Default)]
pub(super) struct Placed<'a> {
    index: HashMap<&'a str, Option<FrameId>>,
    spans: HashMap<&'a str, Span>,
}

impl<'a> Compiler<'a> {
    /// The world's frames, ordered so that each comes after the frame it stands in: their names
    /// checked (unique among frames and solids), their placements resolved (`in` a solid or an
    /// unknown name is `seqasub::not_a_frame`, a cycle `seqasub::frame_cycle`), their fields
    /// lowered.
    pub(super) fn frames(&mut self, world: &'a ast::World) -> (Option<Vec<Frame>>, Placed<'a>) {
        let mut placed = Placed::default();
        let mut ok = true;
        let decls = &world.frames;
        let mut unique = Vec::new();
        for (i, decl) in decls.iter().enumerate() {
            if let Some(first) = placed.spans.get(decl.name.name.as_str()) {
                let first = *first;
                self.diagnostics.push(
                    Diagnostic::new(
                        Problem::DuplicateShape {
                            name: decl.name.name.clone(),
                        },
                        decl.name.span,
                    )
                    .with_related(first, "first declared here"),
                );
                ok = false;
                continue;
            }
            placed.spans.insert(decl.name.name.as_str(), decl.name.span);
            unique.push(i);
        }
        let by_name: HashMap<&str, usize> = unique.iter().map(|&i| (decls[i].name.name.as_str(), i)).collect();
        // Each frame's parent, by declaration index.
        let mut parent: HashMap<usize, Option<usize>> = HashMap::new();
        for &i in &unique {
            let p = match &decls[i].within {
                None => None,
                Some(f) => match by_name.get(f.name.as_str()) {
                    Some(&j) => Some(j),
                    None => {
                        self.not_a_frame(f, world, by_name.keys().copied());
                        ok = false;
                        continue;
                    }
                },
            };
            parent.insert(i, p);
        }
        // Cycles: follow each frame's parents; one that comes back to a frame already on its
        // path closes a cycle (reported once, at the placement that closes it).
        let mut in_cycle: std::collections::HashSet<usize> = std::collections::HashSet::new();
        for &i in &unique {
            let mut path = vec![i];
            let mut at = i;
            while let Some(Some(p)) = parent.get(&at) {
                if let Some(k) = path.iter().position(|q| q == p) {
                    let cycle: Vec<usize> = path[k..].to_vec();
                    if cycle.iter().all(|c| !in_cycle.contains(c)) {
                        let mut names: Vec<String> = cycle.iter().map(|&c| decls[c].name.name.clone()).collect();
                        names.push(decls[*p].name.name.clone());
                        let closing = decls[at].within.as_ref().map_or(decls[at].name.span, |w| w.span);
                        self.report(Problem::FrameCycle { path: names }, closing);
                        ok = false;
                    }
                    in_cycle.extend(cycle);
                    break;
                }
                path.push(*p);
                at = *p;
            }
        }
        // The order: a frame once the frame it stands in has its place, else in the file's order.
        let mut index: HashMap<usize, FrameId> = HashMap::new();
        let mut order = Vec::new();
        loop {
            let before = order.len();
            for &i in &unique {
                if index.contains_key(&i) || in_cycle.contains(&i) {
                    continue;
                }
                match parent.get(&i) {
                    Some(None) => {}
                    Some(Some(p)) if index.contains_key(p) => {}
                    _ => continue,
                }
                index.insert(i, order.len());
                order.push(i);
            }
            if order.len() == before {
                break;
            }
        }
        let mut frames = Vec::new();
        for &i in &order {
            let decl = &decls[i];
            let fields = self.fields("frame", &decl.fields, crate::words::FRAME_FIELDS);
            let center = match fields.get("center") {
                Some(e) => self.vec3(e, "a frame's centre", Dim::LENGTH),
                None => Some([Expr::Const(0.0), Expr::Const(0.0), Expr::Const(0.0)]),
            };
            let mut angle = |field: &str, what: &'static str| match fields.get(field) {
                Some(e) => self.scalar(e, what, Dim::ANGLE),
                None => Some(Expr::Const(0.0)),
            };
            let (roll, pitch, yaw) = (
                angle("roll", "a frame's roll"),
                angle("pitch", "a frame's pitch"),
                angle("yaw", "a frame's yaw"),
            );
            match (center, roll, pitch, yaw) {
                (Some(center), Some(roll), Some(pitch), Some(yaw)) => frames.push(Frame {
                    name: decl.name.name.clone(),
                    doc: decl.doc.clone(),
                    center,
                    rotation: Orientation { roll, pitch, yaw },
                    parent: parent.get(&i).copied().flatten().and_then(|p| index.get(&p).copied()),
                }),
                _ => ok = false,
            }
        }
        for &i in &unique {
            placed.index.insert(decls[i].name.name.as_str(), index.get(&i).copied());
        }
        (ok.then_some(frames), placed)
    }

    /// The frame a solid stands in (`in NAME`), or its diagnostic.
    fn placement(&mut self, name: &ast::Ident, world: &ast::World, frames: &Placed<'a>) -> Option<FrameId> {
        match frames.index.get(name.name.as_str()) {
            Some(Some(i)) => Some(*i),
            // A frame that failed has its own diagnostic.
            Some(None) => None,
            None => {
                self.not_a_frame(name, world, frames.index.keys().copied());
                None
            }
        }
    }

    /// `in NAME` where NAME is a solid, or nothing declared.
    fn not_a_frame<'k>(&mut self, name: &ast::Ident, world: &ast::World, frames: impl Iterator<Item = &'k str>) {
        let solid = world
            .shapes
            .iter()
            .any(|s| matches!(s, ast::ShapeDecl::Solid { name: n, .. } if n.name == name.name));
        let suggestion = if solid { None } else { suggest(&name.name, frames) };
        self.report(
            Problem::NotAFrame {
                name: name.name.clone(),
                found: solid.then_some("a solid"),
                suggestion,
            },
            name.span,
        );
    }
}
