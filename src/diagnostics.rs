//! Every diagnostic the compiler can report, with all of its wording in one place (`Problem::details`),
//! and the renderers at the edge: miette's graphical report for people and a JSON record for editors.
//!
//! Messages follow rustc's style: lowercase, no trailing period, code in backticks, the fix in `help`.

use serde::Serialize;
use std::fmt;

/// A byte range in the source text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

impl From<pest::Span<'_>> for Span {
    fn from(span: pest::Span<'_>) -> Span {
        Span::new(span.start(), span.end())
    }
}

/// What went wrong, with the data its wording needs. One variant per stable code.
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    Syntax {
        expected: Vec<String>,
        found: String,
    },
    TooDeep {
        limit: usize,
    },
    TooLong {
        limit: usize,
    },
    UnknownParameter {
        name: String,
        suggestion: Option<String>,
    },
    UnknownTask {
        name: String,
        suggestion: Option<String>,
    },
    UnknownFunction {
        name: String,
        suggestion: Option<String>,
    },
    UnknownUnit {
        unit: String,
        suggestion: Option<String>,
    },
    UnknownField {
        section: &'static str,
        field: String,
        known: &'static [&'static str],
    },
    DuplicateParameter {
        name: String,
    },
    DuplicateTask {
        name: String,
    },
    DuplicateShape {
        name: String,
    },
    DuplicateField {
        section: &'static str,
        field: String,
    },
    DuplicateSection {
        section: &'static str,
    },
    DuplicateClause {
        clause: &'static str,
    },
    MissingSection {
        section: &'static str,
        example: &'static str,
    },
    MissingField {
        owner: String,
        field: &'static str,
        example: &'static str,
    },
    HierarchyCycle {
        path: Vec<String>,
    },
    UnreachableTask {
        name: String,
        root: String,
    },
    NoRoot,
    MultipleRoots {
        name: String,
        first: String,
    },
    MultipleParents {
        name: String,
        first_parent: String,
        second_parent: String,
    },
    TaskWithoutBody {
        name: String,
    },
    MixedTask {
        name: String,
    },
    ClauseNotAllowed {
        clause: &'static str,
        reason: &'static str,
    },
    AnchorNotLower {
        anchor: String,
    },
    AnchorNotBefore {
        task: String,
        anchor: String,
        reason: String,
    },
    ThresholdNotLocalized {
        param: String,
        task: String,
    },
    NotPositive {
        what: &'static str,
        value: f64,
    },
    NotFinite {
        what: &'static str,
    },
    NotInteger {
        what: &'static str,
        value: f64,
    },
    OutOfRange {
        what: &'static str,
        value: f64,
        range: &'static str,
    },
    OverLimit {
        what: &'static str,
        value: f64,
        limit: u64,
    },
    DimensionMismatch {
        op: &'static str,
        left: String,
        right: String,
    },
    UnitMismatch {
        what: &'static str,
        expected: String,
        found: String,
    },
    TypeMismatch {
        what: &'static str,
        expected: String,
        found: String,
    },
    WrongArity {
        function: String,
        expected: &'static str,
        found: usize,
    },
    NotConstant {
        what: &'static str,
        param: String,
    },
    NotPositiveDefinite {
        params: Vec<String>,
    },
    InvalidBounds {
        param: String,
        reason: String,
    },
    Internal {
        message: String,
    },
}

/// The wording of one diagnostic.
pub struct Details {
    pub code: &'static str,
    pub message: String,
    pub label: String,
    pub help: Option<String>,
}

fn did_you_mean(suggestion: &Option<String>) -> Option<String> {
    suggestion.as_ref().map(|s| format!("did you mean `{s}`?"))
}

impl Problem {
    /// Every code with its one-line explanation, in the order of `docs/language.md`.
    pub const CODES: &'static [(&'static str, &'static str)] = &[
        ("seqasub::syntax", "the text does not follow the grammar"),
        (
            "seqasub::too_deep",
            "brackets or parentheses nest deeper than the compiler accepts",
        ),
        (
            "seqasub::unknown_parameter",
            "a name that is not a declared world parameter",
        ),
        ("seqasub::unknown_task", "a name that is not a declared task"),
        (
            "seqasub::unknown_function",
            "a call of a function the expression language does not have",
        ),
        (
            "seqasub::unknown_unit",
            "a unit that is not one of m, cm, mm, deg, rad, s, m/s, cm/s, mm/s",
        ),
        ("seqasub::unknown_field", "a field that the section does not have"),
        ("seqasub::duplicate_parameter", "two parameters with the same name"),
        ("seqasub::duplicate_task", "two tasks with the same name"),
        ("seqasub::duplicate_shape", "two shapes with the same name"),
        ("seqasub::duplicate_field", "a field given twice in one section"),
        (
            "seqasub::duplicate_section",
            "a `world`, `probe` or `belief` section given twice",
        ),
        ("seqasub::duplicate_clause", "a clause given twice in one task"),
        (
            "seqasub::missing_section",
            "a required section (`world`, `probe`) is absent",
        ),
        ("seqasub::missing_field", "a required field or clause is absent"),
        ("seqasub::hierarchy_cycle", "a task is its own descendant"),
        ("seqasub::unreachable_task", "a task that the root never reaches"),
        ("seqasub::no_root", "no task is marked `root`"),
        ("seqasub::multiple_roots", "more than one task is marked `root`"),
        ("seqasub::multiple_parents", "a task listed as a child of two tasks"),
        (
            "seqasub::task_without_body",
            "a task with neither `children` nor `actions`",
        ),
        ("seqasub::mixed_task", "a task with both `children` and `actions`"),
        (
            "seqasub::clause_not_allowed",
            "a clause that this kind of task cannot have",
        ),
        (
            "seqasub::anchor_not_lower",
            "an anchor names a task that makes no contact of its own",
        ),
        (
            "seqasub::anchor_not_before",
            "an anchor names a task that is not guaranteed to run first",
        ),
        (
            "seqasub::threshold_not_localized",
            "a termination threshold on a parameter the task does not localise",
        ),
        (
            "seqasub::not_positive",
            "a quantity that must be positive is zero or negative",
        ),
        ("seqasub::not_finite", "a number that is infinite or not a number"),
        ("seqasub::not_integer", "a count that is not a whole number"),
        ("seqasub::out_of_range", "a value outside its allowed range"),
        ("seqasub::over_limit", "a count above the documented limit"),
        (
            "seqasub::dimension_mismatch",
            "an operation on quantities of different dimensions",
        ),
        (
            "seqasub::unit_mismatch",
            "a quantity of the wrong dimension for its place",
        ),
        (
            "seqasub::type_mismatch",
            "a vector where a number is needed, or the reverse",
        ),
        (
            "seqasub::wrong_arity",
            "a function called with the wrong number of arguments",
        ),
        (
            "seqasub::not_constant",
            "an uncertain parameter where a known value is needed",
        ),
        (
            "seqasub::not_positive_definite",
            "correlations that do not form a valid covariance",
        ),
        (
            "seqasub::invalid_bounds",
            "truncation bounds that are empty or exclude the mean",
        ),
        ("seqasub::internal", "a bug in seqasub; please report it"),
    ];

    pub fn details(&self) -> Details {
        let d = |code: &'static str, message: String, label: String, help: Option<String>| Details {
            code,
            message,
            label,
            help,
        };
        match self {
            Problem::Syntax { expected, found } => {
                let list = match expected.len() {
                    0 => "something else".to_string(),
                    1 => expected[0].clone(),
                    n => format!("{} or {}", expected[..n - 1].join(", "), expected[n - 1]),
                };
                d(
                    "seqasub::syntax",
                    format!("expected {list}, found {found}"),
                    format!("expected {list} here"),
                    None,
                )
            }
            Problem::TooDeep { limit } => d(
                "seqasub::too_deep",
                format!("brackets nest more than {limit} levels deep"),
                "this bracket is too deep".into(),
                Some("split the expression; no hierarchy file needs this depth".into()),
            ),
            Problem::TooLong { limit } => d(
                "seqasub::too_long",
                format!("this expression has more than {limit} operators"),
                "too long".into(),
                Some("split it; no hierarchy file needs an expression this long".into()),
            ),
            Problem::UnknownParameter { name, suggestion } => d(
                "seqasub::unknown_parameter",
                format!("unknown parameter `{name}`"),
                "not a parameter of the world".into(),
                did_you_mean(suggestion).or_else(|| Some("declare it in `world { param ... }`".into())),
            ),
            Problem::UnknownTask { name, suggestion } => d(
                "seqasub::unknown_task",
                format!("unknown task `{name}`"),
                "no task has this name".into(),
                did_you_mean(suggestion).or_else(|| Some(format!("declare it with `task {name} {{ ... }}`"))),
            ),
            Problem::UnknownFunction { name, suggestion } => d(
                "seqasub::unknown_function",
                format!("unknown function `{name}`"),
                "not a function of the expression language".into(),
                did_you_mean(suggestion)
                    .or_else(|| Some("the functions are `min`, `max`, `abs`, `sqrt`, `sin` and `cos`".into())),
            ),
            Problem::UnknownUnit { unit, suggestion } => d(
                "seqasub::unknown_unit",
                format!("unknown unit `{unit}`"),
                "not a unit seqasub knows".into(),
                did_you_mean(suggestion).or_else(|| {
                    Some("the units are `m`, `cm`, `mm`, `deg`, `rad`, `s`, `m/s`, `cm/s` and `mm/s`".into())
                }),
            ),
            Problem::UnknownField { section, field, known } => d(
                "seqasub::unknown_field",
                format!("`{section}` has no field `{field}`"),
                "unknown field".into(),
                Some(format!(
                    "the fields of `{section}` are {}",
                    known.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ")
                )),
            ),
            Problem::DuplicateParameter { name } => d(
                "seqasub::duplicate_parameter",
                format!("parameter `{name}` is declared twice"),
                "declared again here".into(),
                Some("rename one of them".into()),
            ),
            Problem::DuplicateTask { name } => d(
                "seqasub::duplicate_task",
                format!("task `{name}` is declared twice"),
                "declared again here".into(),
                Some("rename one of them".into()),
            ),
            Problem::DuplicateShape { name } => d(
                "seqasub::duplicate_shape",
                format!("shape `{name}` is declared twice"),
                "declared again here".into(),
                Some("rename one of them".into()),
            ),
            Problem::DuplicateField { section, field } => d(
                "seqasub::duplicate_field",
                format!("`{field}` is given twice in `{section}`"),
                "given again here".into(),
                Some("keep one of them".into()),
            ),
            Problem::DuplicateSection { section } => d(
                "seqasub::duplicate_section",
                format!("the file has two `{section}` sections"),
                "second section".into(),
                Some(format!("merge them into one `{section} {{ ... }}`")),
            ),
            Problem::DuplicateClause { clause } => d(
                "seqasub::duplicate_clause",
                format!("`{clause}` is given twice in one task"),
                "given again here".into(),
                Some("keep one of them; join termination terms with `or`".into()),
            ),
            Problem::MissingSection { section, example } => d(
                "seqasub::missing_section",
                format!("the file has no `{section}` section"),
                "the file starts here".into(),
                Some(format!("add a section such as `{example}`")),
            ),
            Problem::MissingField { owner, field, example } => d(
                "seqasub::missing_field",
                format!("{owner} has no `{field}`"),
                format!("`{field}` is missing here"),
                Some(format!("add `{example}`")),
            ),
            Problem::HierarchyCycle { path } => d(
                "seqasub::hierarchy_cycle",
                format!("the hierarchy has a cycle: {}", path.join(" -> ")),
                "this child closes the cycle".into(),
                Some("a task cannot be its own descendant; remove one of these children".into()),
            ),
            Problem::UnreachableTask { name, root } => d(
                "seqasub::unreachable_task",
                format!("task `{name}` is never reached from the root `{root}`"),
                "no task lists this one as a child".into(),
                Some(format!(
                    "list `{name}` under `children` of a task below `{root}`, or delete it"
                )),
            ),
            Problem::NoRoot => d(
                "seqasub::no_root",
                "no task is marked as the root".into(),
                "the file starts here".into(),
                Some("mark the top of the hierarchy with `root task Name { ... }`".into()),
            ),
            Problem::MultipleRoots { name, first } => d(
                "seqasub::multiple_roots",
                format!("task `{name}` is a second root (the first is `{first}`)"),
                "second root".into(),
                Some("a hierarchy has one root; remove `root` from one of them".into()),
            ),
            Problem::MultipleParents {
                name,
                first_parent,
                second_parent,
            } => d(
                "seqasub::multiple_parents",
                format!("task `{name}` is a child of both `{first_parent}` and `{second_parent}`"),
                "listed a second time here".into(),
                Some("a hierarchy is a tree: declare a copy of the task under another name".into()),
            ),
            Problem::TaskWithoutBody { name } => d(
                "seqasub::task_without_body",
                format!("task `{name}` has neither children nor actions"),
                "this task has nothing to do".into(),
                Some(
                    "give a lower-level task `actions N { start ... move ... }` or a higher-level one `children A, B`"
                        .into(),
                ),
            ),
            Problem::MixedTask { name } => d(
                "seqasub::mixed_task",
                format!("task `{name}` has both children and actions"),
                "a task is either higher-level or lower-level".into(),
                Some("move the actions into a child task of their own".into()),
            ),
            Problem::ClauseNotAllowed { clause, reason } => d(
                "seqasub::clause_not_allowed",
                format!("`{clause}` is not allowed here: {reason}"),
                "not allowed here".into(),
                None,
            ),
            Problem::AnchorNotLower { anchor } => d(
                "seqasub::anchor_not_lower",
                format!("task `{anchor}` makes no contact of its own to anchor on"),
                "a higher-level task".into(),
                Some("anchor on one of its lower-level descendants instead".into()),
            ),
            Problem::AnchorNotBefore { task, anchor, reason } => d(
                "seqasub::anchor_not_before",
                format!("`{task}` starts at the contact of `{anchor}`, which is not guaranteed to run first"),
                reason.clone(),
                Some("anchor on a task in another branch of the hierarchy, so that its branch runs first".into()),
            ),
            Problem::ThresholdNotLocalized { param, task } => d(
                "seqasub::threshold_not_localized",
                format!("task `{task}` has a threshold on `{param}`, which it does not localise"),
                "not in the task's `localizes`".into(),
                Some(format!("add `{param}` to `localizes`, or drop it from the threshold")),
            ),
            Problem::NotPositive { what, value } => d(
                "seqasub::not_positive",
                format!("{what} must be positive, found {value}"),
                "not positive".into(),
                None,
            ),
            Problem::NotFinite { what } => d(
                "seqasub::not_finite",
                format!("{what} is not a finite number"),
                "infinite or not a number".into(),
                Some("check for a division by zero or a literal too large for a 64-bit float".into()),
            ),
            Problem::NotInteger { what, value } => d(
                "seqasub::not_integer",
                format!("{what} must be a whole number, found {value}"),
                "not a whole number".into(),
                None,
            ),
            Problem::OutOfRange { what, value, range } => d(
                "seqasub::out_of_range",
                format!("{what} must lie in {range}, found {value}"),
                "out of range".into(),
                None,
            ),
            Problem::OverLimit { what, value, limit } => d(
                "seqasub::over_limit",
                format!("{what} is {value}, over the limit of {limit}"),
                "too large".into(),
                Some("the limit keeps a run within memory; see `docs/language.md`, section Limits".into()),
            ),
            Problem::DimensionMismatch { op, left, right } => d(
                "seqasub::dimension_mismatch",
                format!("cannot {op} {left} and {right}"),
                format!("{left} {} {right}", if *op == "compare" { "vs" } else { "with" }),
                Some("both sides must have the same dimension; check the units".into()),
            ),
            Problem::UnitMismatch { what, expected, found } => d(
                "seqasub::unit_mismatch",
                format!("{what} must be {expected}, found {found}"),
                format!("this is {found}"),
                Some(unit_help(expected)),
            ),
            Problem::TypeMismatch { what, expected, found } => d(
                "seqasub::type_mismatch",
                format!("{what} must be {expected}, found {found}"),
                format!("expected {expected}"),
                None,
            ),
            Problem::WrongArity {
                function,
                expected,
                found,
            } => d(
                "seqasub::wrong_arity",
                format!("`{function}` takes {expected}, found {found}"),
                "wrong number of arguments".into(),
                None,
            ),
            Problem::NotConstant { what, param } => d(
                "seqasub::not_constant",
                format!("{what} must be known before the run, but it depends on parameter `{param}`"),
                "depends on an uncertain parameter".into(),
                Some("only shapes and the goal may depend on world parameters".into()),
            ),
            Problem::NotPositiveDefinite { params } => d(
                "seqasub::not_positive_definite",
                format!(
                    "the correlations between {} do not form a positive-definite covariance",
                    params.join(", ")
                ),
                "part of an impossible correlation structure".into(),
                Some("correlations must be consistent with each other; make them smaller in magnitude".into()),
            ),
            Problem::InvalidBounds { param, reason } => d(
                "seqasub::invalid_bounds",
                format!("the bounds of `{param}` are invalid: {reason}"),
                "invalid bounds".into(),
                Some("write `in [low, high]` with low < mean < high".into()),
            ),
            Problem::Internal { message } => d(
                "seqasub::internal",
                format!("internal error: {message}"),
                "while compiling this".into(),
                Some("this is a bug in seqasub, not in your file; please report it with the file".into()),
            ),
        }
    }
}

fn unit_help(expected: &str) -> String {
    if expected.contains("length") {
        "write a length with a unit, e.g. `5 mm`, `2 cm` or `1.2 m`".into()
    } else if expected.contains("angle") {
        "write an angle with a unit, e.g. `30 deg` or `0.5 rad`".into()
    } else if expected.contains("speed") {
        "write a speed with a unit, e.g. `5 cm/s`".into()
    } else {
        "write a plain number without a unit".into()
    }
}

/// One diagnostic: a problem at a place, with optional secondary places.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    pub problem: Problem,
    pub span: Span,
    pub related: Vec<(Span, String)>,
}

impl Diagnostic {
    pub fn new(problem: Problem, span: Span) -> Diagnostic {
        Diagnostic {
            problem,
            span,
            related: Vec::new(),
        }
    }

    pub fn with_related(mut self, span: Span, label: impl Into<String>) -> Diagnostic {
        self.related.push((span, label.into()));
        self
    }

    pub fn code(&self) -> &'static str {
        self.problem.details().code
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(source.len());
    let before = &source[..floor_char_boundary(source, offset)];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

fn floor_char_boundary(source: &str, mut offset: usize) -> usize {
    while offset > 0 && !source.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

/// A diagnostic as a JSON record for editors.
#[derive(Serialize)]
pub struct JsonDiagnostic<'a> {
    pub code: &'static str,
    pub message: String,
    pub file: &'a str,
    pub line: usize,
    pub column: usize,
    pub span: Span,
    pub label: String,
    pub help: Option<String>,
}

impl Diagnostic {
    pub fn to_json<'a>(&self, file: &'a str, source: &str) -> JsonDiagnostic<'a> {
        let details = self.problem.details();
        let (line, column) = line_column(source, self.span.start);
        JsonDiagnostic {
            code: details.code,
            message: details.message,
            file,
            line,
            column,
            span: self.span,
            label: details.label,
            help: details.help,
        }
    }
}

/// A diagnostic bound to its source, in miette's terms.
struct Report<'a> {
    details: Details,
    diagnostic: &'a Diagnostic,
    source: miette::NamedSource<String>,
}

impl fmt::Debug for Report<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.details.message)
    }
}

impl fmt::Display for Report<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.details.message)
    }
}

impl std::error::Error for Report<'_> {}

impl miette::Diagnostic for Report<'_> {
    fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        Some(Box::new(self.details.code))
    }

    fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        self.details.help.as_ref().map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(&self.source)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let len = self.source.inner().len();
        let clamp = |span: Span| {
            let start = span.start.min(len);
            let end = span.end.clamp(start, len);
            (start, end - start)
        };
        let mut labels = vec![miette::LabeledSpan::new_primary_with_span(
            Some(self.details.label.clone()),
            clamp(self.diagnostic.span),
        )];
        for (span, label) in &self.diagnostic.related {
            labels.push(miette::LabeledSpan::new_with_span(Some(label.clone()), clamp(*span)));
        }
        Some(Box::new(labels.into_iter()))
    }
}

/// Render diagnostics as a person reads them: plain (no colour, for golden files and pipes) or
/// in colour for a terminal.
pub fn render(diagnostics: &[Diagnostic], file_name: &str, source: &str, colour: bool) -> String {
    let theme = if colour {
        miette::GraphicalTheme::unicode()
    } else {
        miette::GraphicalTheme::unicode_nocolor()
    };
    let handler = miette::GraphicalReportHandler::new_themed(theme).with_width(100);
    let mut out = String::new();
    for diagnostic in diagnostics {
        let report = Report {
            details: diagnostic.problem.details(),
            diagnostic,
            source: miette::NamedSource::new(file_name, source.to_string()),
        };
        if handler.render_report(&mut out, &report).is_err() {
            out.push_str(&report.details.message);
        }
        out.push('\n');
    }
    out
}

/// The nearest known name by edit distance: at most a third of the name's length in edits
/// (at least one), so that `Detect_z` suggests `Detect_Z` but `foo` suggests nothing.
pub fn suggest<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let limit = (name.chars().count() / 3).max(1);
    known
        .into_iter()
        .map(|k| (levenshtein(&name.to_lowercase(), &k.to_lowercase()), k))
        .filter(|(distance, _)| *distance <= limit)
        .min_by_key(|(distance, k)| (*distance, k.to_string()))
        .map(|(_, k)| k.to_string())
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut current = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous[j] + usize::from(ca != *cb);
            current.push(substitution.min(previous[j + 1] + 1).min(current[j] + 1));
        }
        previous = current;
    }
    previous[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_follow_the_threshold() {
        assert_eq!(suggest("Detect_z", ["Detect_Z", "Detect_E"]), Some("Detect_Z".into()));
        assert_eq!(suggest("foo", ["Detect_Z", "z"]), None);
        assert_eq!(suggest("hieght", ["height", "width"]), Some("height".into()));
    }

    #[test]
    fn line_column_counts_from_one() {
        assert_eq!(line_column("ab\ncd", 0), (1, 1));
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("ab", 99), (1, 3));
    }
}
