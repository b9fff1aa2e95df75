//! The front end's second half: AST to `TaskTree`. Resolves names, checks units, types, values and
//! the shape of the hierarchy, and collects every diagnostic in one pass. Pure: no IO, no geometry.

mod expr;
mod hierarchy;

use crate::diagnostics::{Diagnostic, Problem, Span, UnitHint, suggest};
use crate::syntax::ast::{self, Clause, CostDecl, DirectionDecl, GuardDecl, SelectDecl, StartKind, TermKind};
use crate::tree::*;
use expr::{Dim, DimOrAny, Value};
use std::collections::HashMap;

/// The most particles a file may ask for (memory grows as particles times actions).
pub const MAX_PARTICLES: u64 = 1_000_000;
/// The most candidate actions one lower-level task may have.
pub const MAX_ACTIONS: u64 = 10_000;
/// The largest action budget of a task.
pub const MAX_BUDGET: u64 = 100_000;
/// The longest POMDP horizon at a higher-level task.
pub const MAX_HORIZON: u64 = 16;
/// The most children a `select pomdp` task may have (its state space is 2^children).
pub const MAX_POMDP_CHILDREN: usize = 12;
/// The most tasks a file may declare (the hierarchy checks recurse over the tree).
pub const MAX_TASKS: usize = 1000;
/// The most samplers (`actions N { .. }` blocks) one task may have.
pub const MAX_SAMPLERS: usize = 64;
/// The most quantities (`estimate(..)` components, `T.contact` coordinates) one sampler may read.
pub const MAX_KNOWN: usize = 256;
/// The most world parameters a file may declare (every particle holds one value of each, and the
/// belief's covariance is their square).
pub const MAX_PARAMETERS: usize = 64;
/// The most shapes a world may have (every particle holds its own copy of each).
pub const MAX_SHAPES: usize = 256;
/// The most points a convex hull may list.
pub const MAX_HULL_POINTS: usize = 1000;
/// The most memory the belief of a run may need, by [`TaskTree::belief_bytes`]: 4 GiB.
pub const MAX_BELIEF_BYTES: u64 = 4 << 30;
/// The largest magnitude of a quantity with a unit (SI: m, rad, s, m/s) and of a prior's mean and
/// standard deviation: a workspace bound of a thousand kilometres, far beyond any robot, which
/// keeps every square, sum and distance the engine computes finite. Backends' positions are held
/// to it too.
pub const MAX_COORDINATE: f64 = 1e6;
/// The largest seed (integers above 2^53 cannot be written exactly as numbers).
pub const MAX_SEED: u64 = 1 << 53;

/// Compile source text into a task tree, or every diagnostic found.
pub fn compile(source: &str) -> Result<TaskTree, CompileError> {
    let mut diagnostics = match crate::syntax::parse(source) {
        Ok((file, syntax)) if syntax.is_empty() => match compile_ast(&file) {
            Ok(tree) => return Ok(tree),
            Err(diagnostics) => diagnostics,
        },
        // The items that parsed are still checked, the uses of what the others declared silenced.
        Ok((file, mut syntax)) => {
            if let Err(more) = compile_ast(&file) {
                syntax.extend(more.into_iter().filter(|d| d.code() != "seqasub::internal"));
            }
            syntax.sort_by_key(|d| (d.span.start, d.span.end));
            syntax
        }
        Err(diagnostics) => diagnostics,
    };
    let omitted = diagnostics.len().saturating_sub(MAX_DIAGNOSTICS);
    diagnostics.truncate(MAX_DIAGNOSTICS);
    Err(CompileError {
        diagnostics,
        omitted,
        source: source.to_string(),
        name: DEFAULT_NAME.to_string(),
    })
}

/// The most diagnostics a [`CompileError`] keeps, the first by position; the rest are counted
/// (regression: 100 000 diagnostics took minutes to render).
pub const MAX_DIAGNOSTICS: usize = 100;

/// The name a [`CompileError`] gives its source until told the file's.
const DEFAULT_NAME: &str = "<source>";

/// A file that did not compile: every diagnostic, sorted by position, with the source they point
/// into. `Display` prints one `NAME:LINE:COLUMN: error[CODE]: MESSAGE` line per diagnostic (and its
/// help); with the `fancy` feature it is a `miette::Diagnostic` whose related diagnostics draw the
/// source, so `?` into a `miette::Result` shows everything.
#[derive(Clone, Debug, PartialEq)]
pub struct CompileError {
    diagnostics: Vec<Diagnostic>,
    omitted: usize,
    source: String,
    name: String,
}

impl CompileError {
    /// The error of these diagnostics in `source` (a mesh loader's, after the compiler's
    /// succeeded), sorted by position and kept to `MAX_DIAGNOSTICS`.
    pub fn from_diagnostics(mut diagnostics: Vec<Diagnostic>, source: &str) -> CompileError {
        diagnostics.sort_by_key(|d| (d.span().start, d.span().end));
        let omitted = diagnostics.len().saturating_sub(MAX_DIAGNOSTICS);
        diagnostics.truncate(MAX_DIAGNOSTICS);
        CompileError {
            diagnostics,
            omitted,
            source: source.to_string(),
            name: DEFAULT_NAME.to_string(),
        }
    }

    /// Name the source (a file's path) in the rendered positions.
    pub fn with_name(mut self, name: impl Into<String>) -> CompileError {
        self.name = name.into();
        self
    }

    /// Every diagnostic, in the order of their positions (never empty).
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diagnostics
    }

    /// How many diagnostics were found beyond the [`MAX_DIAGNOSTICS`] kept.
    pub fn omitted(&self) -> usize {
        self.omitted
    }

    /// The diagnostics, owned.
    pub fn into_diagnostics(self) -> Vec<Diagnostic> {
        self.diagnostics
    }

    /// The source text the spans point into.
    pub fn source_text(&self) -> &str {
        &self.source
    }

    /// The name of the source (`<source>` unless [`with_name`](Self::with_name) was called).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The diagnostics drawn with their source, as `seqasub check` prints them.
    #[cfg(feature = "fancy")]
    pub fn render(&self, colour: bool) -> String {
        crate::diagnostics::render(&self.diagnostics, &self.name, &self.source, colour)
    }
}

impl std::fmt::Display for CompileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, d) in self.diagnostics.iter().enumerate() {
            if i > 0 {
                f.write_str("\n")?;
            }
            let (line, column) = crate::diagnostics::line_column(&self.source, d.span().start);
            write!(f, "{}:{line}:{column}: {d}", self.name)?;
            if let Some(help) = d.help() {
                write!(f, "\n  help: {help}")?;
            }
        }
        if self.omitted > 0 {
            write!(f, "\n{}: and {} more", self.name, self.omitted)?;
        }
        Ok(())
    }
}

impl std::error::Error for CompileError {}

#[cfg(feature = "fancy")]
impl miette::Diagnostic for CompileError {
    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(&self.source)
    }

    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn miette::Diagnostic> + 'a>> {
        Some(Box::new(self.diagnostics.iter().map(|d| d as &dyn miette::Diagnostic)))
    }
}

/// Compile a parsed file.
pub(crate) fn compile_ast(file: &ast::File) -> Result<TaskTree, Vec<Diagnostic>> {
    let mut compiler = Compiler::default();
    let tree = compiler.file(file);
    let mut diagnostics = compiler.diagnostics;
    diagnostics.sort_by_key(|d| (d.span.start, d.span.end));
    match tree {
        Some(tree) if diagnostics.is_empty() => Ok(tree),
        _ if diagnostics.is_empty() => Err(vec![Diagnostic::new(
            Problem::Internal {
                message: "compilation failed without a diagnostic".into(),
            },
            Span::default(),
        )]),
        _ => Err(diagnostics),
    }
}

#[derive(Default)]
pub(crate) struct Compiler<'a> {
    diagnostics: Vec<Diagnostic>,
    param_index: HashMap<&'a str, usize>,
    param_names: Vec<String>,
    param_dims: Vec<Dimension>,
    /// Parameters whose declaration had an error: references to them report nothing more.
    param_failed: Vec<bool>,
    /// Every `let`'s name, declared or not yet.
    let_names: std::collections::HashSet<&'a str>,
    /// The `let`s lowered so far (`None`: it had an error, and its uses report nothing more).
    lets: HashMap<&'a str, Option<expr::Value>>,
    /// While a sampler's starts and `toward` target are lowered: what they read when the task
    /// starts (`estimate(..)`, `T.contact`).
    plan: Option<Plan>,
    /// What the items that did not parse declared: their uses are not reported again.
    unparsed: ast::Unparsed,
}

/// The quantities a sampler reads when its task starts, collected while its points are lowered.
#[derive(Default)]
struct Plan {
    known: Vec<Known>,
    /// The slot of each `T.contact` coordinate and the task it names, resolved with the hierarchy.
    anchors: Vec<(usize, ast::Ident)>,
    /// Inside `estimate(..)`, where the world parameters may be read.
    in_estimate: bool,
}

/// A sampler after its own clauses are lowered, with the `T.contact` names it reads.
type PendingSampler = (Sampler, Vec<(usize, ast::Ident)>);

/// A task after its own clauses are lowered, before the hierarchy is checked.
struct Pending<'a> {
    decl: &'a ast::TaskDecl,
    localizes: Option<Vec<ParamId>>,
    until: Vec<(Termination, Vec<(ParamId, Span)>)>,
    cost: Option<CostModel>,
    children: Option<Vec<&'a ast::Ident>>,
    select: Option<Selection>,
    goal: Option<VecExpr>,
    /// One entry per `actions` block, `None` where it had an error.
    samplers: Vec<Option<PendingSampler>>,
    has_actions: bool,
    /// The task's own sensor noise and miss probability (`sensor { .. }`), each else the probe's.
    sensor: (Option<f64>, Option<f64>),
}

use crate::words::{BELIEF_FIELDS, PROBE_FIELDS, SENSOR_FIELDS};

impl<'a> Compiler<'a> {
    fn report(&mut self, problem: Problem, span: Span) {
        self.diagnostics.push(Diagnostic::new(problem, span));
    }

    fn fail<T>(&mut self, problem: Problem, span: Span) -> Option<T> {
        self.report(problem, span);
        None
    }

    fn file(&mut self, file: &'a ast::File) -> Option<TaskTree> {
        let start = Span::new(0, 0);
        self.unparsed = file.unparsed.clone();
        for extra in file.worlds.iter().skip(1) {
            self.report(Problem::DuplicateSection { section: "world" }, extra.keyword);
        }
        for extra in file.probes.iter().skip(1) {
            self.report(Problem::DuplicateSection { section: "probe" }, extra.keyword);
        }
        for extra in file.beliefs.iter().skip(1) {
            self.report(Problem::DuplicateSection { section: "belief" }, extra.keyword);
        }
        let world = file.worlds.first();
        if world.is_none() && !file.unparsed.any {
            self.report(
                Problem::MissingSection {
                    section: "world",
                    example: "world { param z ~ normal(0.7 m, 10 cm) floor at 0 m }",
                },
                start,
            );
        }
        if let Some(w) = world
            && !self.world_within_limits(w)
        {
            return None;
        }
        let (params, covariance, shapes) = match world {
            Some(w) => self.world(w, &file.lets),
            None => {
                self.lets(&file.lets);
                (Some(Vec::new()), Some(Vec::new()), Some(Vec::new()))
            }
        };
        let lets_ok = self.lets.values().all(Option::is_some);
        let probe = match file.probes.first() {
            Some(p) => self.probe(p),
            None if file.unparsed.any => None,
            None => {
                self.report(
                    Problem::MissingSection {
                        section: "probe",
                        example: "probe { ball 1 cm noise 2 mm home [0, 0, 1.3 m] }",
                    },
                    start,
                );
                None
            }
        };
        let belief = self.belief(file.beliefs.first());
        let tasks = self.tasks(&file.tasks);
        if !lets_ok {
            return None;
        }
        let tree = TaskTree {
            params: params?,
            covariance: covariance?,
            shapes: shapes?,
            probe: probe?,
            belief: belief?,
            tasks: tasks.as_ref()?.0.clone(),
            root: tasks?.1,
        };
        let bytes = tree.belief_bytes(tree.belief.particles);
        if bytes > MAX_BELIEF_BYTES {
            let span = file.beliefs.first().map_or(start, |b| b.keyword);
            return self.fail(
                Problem::OverLimit {
                    what: "the belief's memory in MiB (particles times parameters and shapes)",
                    value: (bytes >> 20) as f64,
                    limit: MAX_BELIEF_BYTES >> 20,
                },
                span,
            );
        }
        Some(tree)
    }

    /// At most `MAX_PARAMETERS` parameters and `MAX_SHAPES` shapes, checked before any is compiled.
    fn world_within_limits(&mut self, world: &ast::World) -> bool {
        let over = |count: usize, limit: usize| count > limit;
        if over(world.params.len(), MAX_PARAMETERS) {
            self.report(
                Problem::OverLimit {
                    what: "the number of parameters",
                    value: world.params.len() as f64,
                    limit: MAX_PARAMETERS as u64,
                },
                world.params[MAX_PARAMETERS].name.span,
            );
            return false;
        }
        if over(world.shapes.len(), MAX_SHAPES) {
            let span = match &world.shapes[MAX_SHAPES] {
                ast::ShapeDecl::Solid { span, .. } | ast::ShapeDecl::Floor { span, .. } => *span,
            };
            self.report(
                Problem::OverLimit {
                    what: "the number of shapes",
                    value: world.shapes.len() as f64,
                    limit: MAX_SHAPES as u64,
                },
                span,
            );
            return false;
        }
        true
    }

    // ------------------------------------------------------------ world

    #[allow(clippy::type_complexity)]
    fn world(
        &mut self,
        world: &'a ast::World,
        lets: &'a [ast::LetDecl],
    ) -> (Option<Vec<Param>>, Option<Vec<Vec<f64>>>, Option<Vec<Shape>>) {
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
                    });
                }
            }
        }
        let covariance = self.covariance(world, &params);
        // The `let`s, after the parameters they may use and before everything that may use them.
        self.lets(lets);
        let shapes = self.shapes(world);
        (ok.then_some(params), covariance, shapes)
    }

    /// Lower every `let`, in the file's order: each may use the parameters and the `let`s above
    /// it. A name already taken, or used before its `let`, is `seqasub::let_name`.
    fn lets(&mut self, lets: &'a [ast::LetDecl]) {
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
            let value = self.lower(&decl.value);
            self.lets.insert(name, value);
        }
    }

    fn param(&mut self, decl: &ast::ParamDecl) -> Option<Param> {
        let bounds = decl.bounds.iter().flat_map(|(a, b, _)| [a, b]);
        for e in [&decl.mean, &decl.std].into_iter().chain(bounds) {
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
        let mean = self.lower(&decl.mean);
        let std = self.lower(&decl.std);
        let (mean, std) = (mean?, std?);
        let (Value::Scalar(mean_expr, mean_dim), Value::Scalar(std_expr, std_dim)) = (mean, std) else {
            return self.fail(
                Problem::TypeMismatch {
                    what: "a prior's mean and standard deviation",
                    expected: "numbers".into(),
                    found: "a vector".into(),
                },
                decl.mean.span.to(decl.std.span),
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
                    decl.mean.span.to(decl.std.span),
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
                    decl.mean.span,
                );
            }
        };
        let _ = (mean_expr, std_expr);
        if decl.uniform {
            return self.uniform_param(decl, dim, dimension);
        }
        let mean = self.constant(&decl.mean, "a prior's mean", dim);
        let std = self.positive(&decl.std, "a prior's standard deviation", dim);
        let (mean, std) = (mean?, std?);
        // The covariance squares the spread: a plain-number prior is held to the bound too (with a
        // unit, `constant` did it already).
        if dim == Dim::NONE {
            self.bounded(mean, "a prior's mean", decl.mean.span)?;
            self.bounded(std, "a prior's standard deviation", decl.std.span)?;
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
        })
    }

    /// `uniform(LOW, HIGH) [in [A, B]]`: uniform over the ends, cut to the bounds if given; its
    /// mean and standard deviation are the uniform's, `(lo + hi) / 2` and `(hi - lo) / sqrt(12)`.
    fn uniform_param(&mut self, decl: &ast::ParamDecl, dim: Dim, dimension: Dimension) -> Option<Param> {
        let low = self.constant(&decl.mean, "a uniform prior's low end", dim);
        let high = self.constant(&decl.std, "a uniform prior's high end", dim);
        let (mut low, mut high) = (low?, high?);
        if dim == Dim::NONE {
            self.bounded(low, "a uniform prior's low end", decl.mean.span)?;
            self.bounded(high, "a uniform prior's high end", decl.std.span)?;
        }
        if low >= high {
            return self.fail(
                Problem::InvalidBounds {
                    param: decl.name.name.clone(),
                    reason: format!("the uniform prior's low end {low} is not below its high end {high}"),
                },
                decl.mean.span.to(decl.std.span),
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
        })
    }

    fn covariance(&mut self, world: &'a ast::World, params: &[Param]) -> Option<Vec<Vec<f64>>> {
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
                        range: "other parameters only",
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

    fn shapes(&mut self, world: &'a ast::World) -> Option<Vec<Shape>> {
        let mut shapes = Vec::new();
        let mut ok = true;
        let mut names: HashMap<&str, Span> = HashMap::new();
        for decl in &world.shapes {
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
                    fields,
                    ..
                } => {
                    if let Some(first) = names.get(name.name.as_str()) {
                        let first = *first;
                        self.diagnostics.push(
                            Diagnostic::new(
                                Problem::DuplicateShape {
                                    name: name.name.clone(),
                                },
                                name.span,
                            )
                            .with_related(first, "first declared here"),
                        );
                        ok = false;
                        continue;
                    }
                    names.insert(name.name.as_str(), name.span);
                    match self.solid(*kind, doc, name, fields) {
                        Some(shape) => shapes.push(shape),
                        None => ok = false,
                    }
                }
            }
        }
        ok.then_some(shapes)
    }

    /// One solid: its fields checked for its kind, its required fields present, its sizes positive
    /// where they are known, its hull not flat.
    fn solid(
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
                Shape::Box {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    size: size?,
                    rotation: rotation?,
                }
            }
            K::Cylinder => {
                let radius = length(self, "radius", "a cylinder's radius");
                let height = length(self, "height", "a cylinder's height");
                Shape::Cylinder {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    radius: radius?,
                    height: height?,
                    rotation: rotation?,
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
                }
            }
            K::Sphere => {
                let radius = length(self, "radius", "a sphere's radius");
                Shape::Sphere {
                    name: name_text,
                    doc: doc.clone(),
                    center: center?,
                    radius: radius?,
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
                }
            }
        };
        ok.then_some(shape)
    }

    /// A mesh's `file "PATH"`: a quoted relative path that stays below the `.hier` file's
    /// directory. The file is not read here.
    fn asset(&mut self, e: &'a ast::Expr) -> Option<Asset> {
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
    fn hull_points(&mut self, e: &'a ast::Expr, name: &ast::Ident) -> Option<Vec<VecExpr>> {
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
        if items.len() > MAX_HULL_POINTS {
            return self.fail(
                Problem::OverLimit {
                    what: "the number of a convex hull's points",
                    value: items.len() as f64,
                    limit: MAX_HULL_POINTS as u64,
                },
                e.span,
            );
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

    /// Check a section's fields for unknown and duplicate keys; return the first of each.
    fn fields(
        &mut self,
        section: &'static str,
        fields: &'a [ast::Field],
        known: &'static [&'static str],
    ) -> HashMap<&'static str, &'a ast::Expr> {
        let mut out: HashMap<&'static str, &'a ast::Expr> = HashMap::new();
        let mut spans: HashMap<&'static str, Span> = HashMap::new();
        // A misspelt field stands for the field it is close to when that one is not given, so
        // that it is not reported missing too and its value is still checked.
        let given: Vec<&str> = fields.iter().map(|f| f.key.name.as_str()).collect();
        let mut standing_in: Vec<(&'static str, &'a ast::Expr)> = Vec::new();
        for field in fields {
            let Some(key) = known.iter().find(|k| **k == field.key.name) else {
                let suggestion = suggest(&field.key.name, known.iter().copied());
                if let Some(close) = known.iter().find(|k| Some(**k) == suggestion.as_deref())
                    && !given.contains(close)
                {
                    standing_in.push((close, &field.value));
                }
                self.report(
                    Problem::UnknownField {
                        section,
                        field: field.key.name.clone(),
                        known,
                        suggestion,
                    },
                    field.key.span,
                );
                continue;
            };
            if let Some(first) = spans.get(key) {
                let first = *first;
                self.diagnostics.push(
                    Diagnostic::new(
                        Problem::DuplicateField {
                            section,
                            field: field.key.name.clone(),
                        },
                        field.key.span,
                    )
                    .with_related(first, "first given here"),
                );
                continue;
            }
            spans.insert(key, field.key.span);
            out.insert(key, &field.value);
        }
        for (key, value) in standing_in {
            out.entry(key).or_insert(value);
        }
        out
    }

    // ------------------------------------------------------------ probe and belief

    fn probe(&mut self, section: &'a ast::Section) -> Option<Probe> {
        let fields = self.fields("probe", &section.fields, PROBE_FIELDS);
        let mut missing = false;
        for (field, example) in [
            ("ball", "ball 1 cm"),
            ("noise", "noise 2 mm"),
            ("home", "home [0, 0, 1.3 m]"),
        ] {
            if !fields.contains_key(field) {
                self.report(
                    Problem::MissingField {
                        owner: "the probe".into(),
                        field,
                        example: example.to_string(),
                    },
                    section.keyword,
                );
                missing = true;
            }
        }
        let radius = fields
            .get("ball")
            .and_then(|e| self.positive(e, "the probe's radius", Dim::LENGTH));
        let noise = fields
            .get("noise")
            .and_then(|e| self.positive(e, "the sensor noise", Dim::LENGTH));
        let miss = match fields.get("miss") {
            Some(e) => self.miss(e),
            None => Some(0.01),
        };
        let home = fields
            .get("home")
            .and_then(|e| self.const_vec3(e, "the probe's home", Dim::LENGTH));
        let speed = match fields.get("speed") {
            Some(e) => self.positive(e, "the probe's speed", Dim::SPEED),
            None => Some(0.1),
        };
        let press = match fields.get("press") {
            Some(e) => match (self.constant(e, "the press", Dim::LENGTH), radius) {
                (Some(d), Some(r)) if !(0.0..r).contains(&d) => self.fail(
                    Problem::OutOfRange {
                        what: "the press",
                        value: d,
                        range: "[0, the ball's radius)",
                    },
                    e.span,
                ),
                (d, _) => d,
            },
            None => Some(0.0),
        };
        let mut offset = |key: &str, what: &'static str| match fields.get(key) {
            Some(e) => self.scalar(e, what, Dim::LENGTH),
            None => Some(Expr::Const(0.0)),
        };
        let release_offset = offset("release offset", "the release offset");
        let contact_offset = offset("contact offset", "the contact offset");
        if missing {
            return None;
        }
        Some(Probe {
            radius: radius?,
            noise: noise?,
            miss: miss?,
            press: press?,
            release_offset: release_offset?,
            contact_offset: contact_offset?,
            home: home?,
            speed: speed?,
        })
    }

    /// A miss probability, in [0, 0.5).
    fn miss(&mut self, e: &'a ast::Expr) -> Option<f64> {
        self.in_range(
            e,
            "the miss probability",
            Dim::NONE,
            (0.0, 0.5, "[0, 0.5)"),
            true,
            false,
        )
    }

    /// A task's `sensor { noise .. miss .. }`: each given one checked as the probe's is.
    fn task_sensor(&mut self, fields: &'a [ast::Field]) -> (Option<f64>, Option<f64>) {
        let fields = self.fields("sensor", fields, SENSOR_FIELDS);
        let noise = fields
            .get("noise")
            .and_then(|e| self.positive(e, "the sensor noise", Dim::LENGTH));
        let miss = fields.get("miss").and_then(|e| self.miss(e));
        (noise, miss)
    }

    fn belief(&mut self, section: Option<&'a ast::Section>) -> Option<BeliefSettings> {
        let fields = match section {
            Some(s) => self.fields("belief", &s.fields, BELIEF_FIELDS),
            None => HashMap::new(),
        };
        let particles = match fields.get("particles") {
            Some(e) => self.count(e, "the particle count", MAX_PARTICLES).map(|n| n as usize),
            None => Some(1000),
        };
        let resample_ess = match fields.get("resample when ess <") {
            Some(e) => self.in_range(
                e,
                "the resampling threshold",
                Dim::NONE,
                (0.0, 1.0, "(0, 1]"),
                false,
                true,
            ),
            None => Some(0.5),
        };
        let jitter = match fields.get("jitter") {
            Some(e) => self.in_range(e, "the jitter", Dim::NONE, (0.0, 2.0, "[0, 2]"), true, true),
            None => Some(1.0),
        };
        let seed = match fields.get("seed") {
            Some(e) => {
                let v = self.constant(e, "the seed", Dim::NONE);
                match v {
                    Some(v) if v.fract() != 0.0 => self.fail(
                        Problem::NotInteger {
                            what: "the seed",
                            value: v,
                        },
                        e.span,
                    ),
                    Some(v) if v < 0.0 => self.fail(
                        Problem::OutOfRange {
                            what: "the seed",
                            value: v,
                            range: "[0, 2^53]",
                        },
                        e.span,
                    ),
                    Some(v) if v > MAX_SEED as f64 => self.fail(
                        Problem::OverLimit {
                            what: "the seed",
                            value: v,
                            limit: MAX_SEED,
                        },
                        e.span,
                    ),
                    Some(v) => Some(Some(v as u64)),
                    None => None,
                }
            }
            None => Some(None),
        };
        Some(BeliefSettings {
            particles: particles?,
            resample_ess: resample_ess?,
            jitter: jitter?,
            seed: seed?,
        })
    }

    // ------------------------------------------------------------ tasks

    fn tasks(&mut self, decls: &'a [ast::TaskDecl]) -> Option<(Vec<Task>, TaskId)> {
        if decls.len() > MAX_TASKS {
            let span = decls[MAX_TASKS].name.span;
            return self.fail(
                Problem::OverLimit {
                    what: "the number of tasks",
                    value: decls.len() as f64,
                    limit: MAX_TASKS as u64,
                },
                span,
            );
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

    fn task(&mut self, decl: &'a ast::TaskDecl) -> Pending<'a> {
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

    fn selection(&mut self, selection: &'a SelectDecl) -> Option<Selection> {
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

    fn cost(&mut self, model: &'a CostDecl) -> Option<CostModel> {
        Some(match model {
            CostDecl::Unit => CostModel::Unit,
            CostDecl::PathLength => CostModel::PathLength,
            CostDecl::Time => CostModel::Time,
            CostDecl::ExpectedActions => CostModel::ExpectedActions,
            CostDecl::Constant(e) => CostModel::Constant(self.positive(e, "a constant cost", Dim::NONE)?),
        })
    }

    fn params_of(&mut self, names: &[ast::Ident]) -> Option<Vec<(ParamId, Span)>> {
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

    /// The one dimension shared by the listed parameters, for a threshold's unit.
    fn shared_dim(&mut self, params: &[(ParamId, Span)], term: &'static str) -> Option<Dim> {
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

    fn term(&mut self, term: &'a ast::TermDecl) -> Option<(Termination, Vec<(ParamId, Span)>)> {
        match &term.kind {
            TermKind::Std { params, below } => {
                let params = self.params_of(params)?;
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
            TermKind::Entropy { params, below } => {
                let params = self.params_of(params)?;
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
                let dim = self.shared_dim(&params, "p")?;
                let tolerance = self.positive(tolerance, "a tolerance", dim);
                let above = self.in_range(
                    above,
                    "a probability threshold",
                    Dim::NONE,
                    (0.0, 1.0, "(0, 1)"),
                    false,
                    false,
                );
                Some((
                    Termination::Mass {
                        params: params.iter().map(|p| p.0).collect(),
                        tolerance: tolerance?,
                        above: above?,
                    },
                    params,
                ))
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

    fn sampler(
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
    fn start(&mut self, kind: &'a StartKind, grid: Option<[u32; 3]>) -> Option<StartSpec> {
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
                            range: "at or above the lower corner in x, y and z",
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
    fn grid_counts(&mut self, counts: &'a ast::Expr) -> Option<[u32; 3]> {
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

    fn direction(&mut self, decl: &'a DirectionDecl) -> Option<DirectionSpec> {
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
                            range: "above the lower heading",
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

/// The declaration index of the first task with pending index `first`.
fn first_decl(decls: &[ast::TaskDecl], first: usize, pending: &[Pending]) -> usize {
    let name = &pending[first].decl.name.name;
    decls.iter().position(|d| &d.name.name == name).unwrap_or(0)
}

/// Whether a symmetric matrix is positive definite: its Cholesky factorisation (of the lower
/// triangle) exists with positive, finite pivots. The front end stays free of a linear-algebra
/// crate; `tests` checks this against nalgebra's factorisation.
pub(crate) fn positive_definite(matrix: &[Vec<f64>]) -> bool {
    let n = matrix.len();
    let mut lower = vec![vec![0.0; n]; n];
    for j in 0..n {
        let pivot = matrix[j][j] - (0..j).map(|k| lower[j][k] * lower[j][k]).sum::<f64>();
        if !(pivot > 0.0 && pivot.is_finite()) {
            return false;
        }
        lower[j][j] = pivot.sqrt();
        for i in j + 1..n {
            let dot: f64 = (0..j).map(|k| lower[i][k] * lower[j][k]).sum();
            lower[i][j] = (matrix[i][j] - dot) / lower[j][j];
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::positive_definite;

    /// A small deterministic generator of test matrices (no `rand` in this crate).
    fn numbers(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
    }

    #[test]
    fn positive_definiteness_agrees_with_nalgebra_cholesky() {
        let mut next = numbers(7);
        let mut both = [0usize; 2];
        for case in 0..2000 {
            let n = 1 + case % 6;
            // Correlation-like matrices: unit diagonal, symmetric off-diagonal entries in (-1, 1),
            // shrunk so that both outcomes occur.
            let scale = 0.3 + 0.7 * (case % 5) as f64 / 4.0;
            let mut m = vec![vec![0.0; n]; n];
            for i in 0..n {
                m[i][i] = 1.0;
                for j in 0..i {
                    let v = next() * scale;
                    m[i][j] = v;
                    m[j][i] = v;
                }
            }
            let reference = nalgebra::linalg::Cholesky::new(nalgebra::DMatrix::from_fn(n, n, |i, j| m[i][j])).is_some();
            assert_eq!(positive_definite(&m), reference, "case {case}: {m:?}");
            both[usize::from(reference)] += 1;
        }
        assert!(both[0] > 100 && both[1] > 100, "both outcomes tested: {both:?}");
    }

    #[test]
    fn a_compile_error_displays_every_diagnostic_with_its_position() {
        let error = super::compile("world {\n  param z ~ normal(1 m, 1 s)\n}\n")
            .expect_err("a unit mismatch")
            .with_name("f.hier");
        let text = error.to_string();
        assert!(
            text.contains("f.hier:2:20: error[seqasub::dimension_mismatch]: cannot compare a length and a duration"),
            "{text}"
        );
        assert!(text.contains("\n  help: "), "{text}");
        assert_eq!(
            text.lines().filter(|l| l.starts_with("f.hier:")).count(),
            error.diagnostics().len()
        );
    }
}
