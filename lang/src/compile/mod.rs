//! The front end's second half: AST to `TaskTree`. Resolves names, checks units, types, values and
//! the shape of the hierarchy, and collects every diagnostic in one pass. Pure: no IO, no geometry.
//!
//! The passes, each a file of methods on one `Compiler`: `world.rs` (lets, parameters, priors,
//! correlations, shapes), `sections.rs` (`probe`, `sensor`, `belief`), `tasks.rs` (each task's
//! clauses and samplers), `hierarchy.rs` (the hierarchy as a whole), with `expr.rs` lowering
//! expressions and units for all of them. This file holds the limits, `CompileError`, the
//! `Compiler`, its reporting and the shared field check, and runs the passes in order (`file`).

mod expr;
mod hierarchy;
mod sections;
mod tasks;
mod world;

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
pub use crate::syntax::{MAX_PARAMETERS, MAX_SHAPES, MAX_TASKS};
/// The most samplers (`actions N { .. }` blocks) one task may have.
pub const MAX_SAMPLERS: usize = 64;
/// The most quantities (`estimate(..)` components, `T.contact` coordinates) one sampler may read.
pub const MAX_KNOWN: usize = 256;
/// The most tokens the `let`s of a file may add where they are used, all uses together: every
/// use writes the `let`'s expression out, so this bounds what a file's `let`s can make the
/// compiled tree (and a run's log) weigh, whatever the file's own size.
pub const MAX_INLINED: usize = 1 << 18;
/// The most points a convex hull may list.
pub const MAX_HULL_POINTS: usize = 1000;
/// The most values a discrete parameter (`categorical(..)`) has.
pub const MAX_VALUES: usize = 64;
/// The most memory the belief of a run may need, by [`TaskTree::belief_bytes`]: 4 GiB.
pub const MAX_BELIEF_BYTES: u64 = 4 << 30;
pub use crate::tree::MAX_COORDINATE;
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
    /// Each parameter's value names (`categorical(..)`), empty for a continuous one.
    param_values: Vec<Vec<String>>,
    /// Every `let`'s name, declared or not yet.
    let_names: std::collections::HashSet<&'a str>,
    /// The `let`s lowered so far (`None`: it had an error, and its uses report nothing more).
    lets: HashMap<&'a str, Option<expr::Value>>,
    /// The tokens that uses of `let`s have written out so far (at most `MAX_INLINED`).
    inlined: usize,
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
    /// The tasks it waits for (`after T, U`), as written.
    after: Vec<&'a ast::Ident>,
}

use crate::words::{BELIEF_FIELDS, PROBE_FIELDS, SENSOR_FIELDS};

impl<'a> Compiler<'a> {
    fn report(&mut self, problem: Problem, span: Span) {
        self.diagnostics.push(Diagnostic::new(problem, span));
    }

    /// Whether `count` is over `limit`, reported (`seqasub::over_limit`, at `span()`) when it is.
    fn over_limit(&mut self, what: &'static str, count: usize, limit: usize, span: impl FnOnce() -> Span) -> bool {
        if count <= limit {
            return false;
        }
        let problem = Problem::OverLimit {
            what,
            value: count as f64,
            limit: limit as u64,
        };
        self.report(problem, span());
        true
    }

    /// A second declaration of something, with where the first one was.
    fn report_again(&mut self, problem: Problem, span: Span, first: Span, label: &str) {
        self.diagnostics
            .push(Diagnostic::new(problem, span).with_related(first, label));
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
                (
                    Some(Vec::new()),
                    Some(Vec::new()),
                    Some((Vec::new(), Vec::new(), Vec::new())),
                )
            }
        };
        let constraints = match world {
            Some(w) => self.constraints(w),
            None => Some(Vec::new()),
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
            constraints: constraints?,
            frames: shapes.as_ref()?.0.clone(),
            shapes: shapes.as_ref()?.1.clone(),
            conditions: shapes?.2,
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
