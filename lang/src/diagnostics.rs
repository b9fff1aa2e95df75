//! Every diagnostic the compiler can report, with all of its wording in one place (`Problem::details`),
//! its stable code from one exhaustive match (`Problem::code`), and the renderers at the edge:
//! miette's graphical report for people (feature `fancy`) and a JSON record for editors.
//!
//! Messages follow rustc's style: lowercase, no trailing period, code in backticks, the fix in `help`.

use serde::Serialize;
use std::fmt;

/// A byte range in the source text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub struct Span {
    /// The first byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// The bytes `start..end`.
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
pub(crate) enum Problem {
    Syntax {
        expected: Vec<String>,
        found: String,
        /// The expected word closest to what was found, when one is close.
        suggestion: Option<String>,
        /// What was found is a reserved word where a name was expected.
        reserved: bool,
    },
    TooDeep {
        limit: usize,
    },
    TooLong {
        limit: usize,
    },
    /// A doc comment (`///`) in front of a section, which takes none.
    DocBeforeSection {
        section: String,
    },
    /// An expression, or a `let`, that is too large once the `let`s it uses are written out.
    WrittenOut {
        what: String,
        limit: usize,
    },
    /// A use of a `let` that takes what the file's `let`s write out, all together, over the limit.
    TooManyUses {
        name: String,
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
        /// The known field closest to it, when one is close.
        suggestion: Option<String>,
    },
    DuplicateParameter {
        name: String,
    },
    /// `let NAME`: the name is already a parameter's or another `let`'s.
    LetTaken {
        name: String,
        by: &'static str,
    },
    /// A `let` used before the line that declares it.
    LetBeforeDeclared {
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
        example: String,
    },
    HierarchyCycle {
        path: Vec<String>,
    },
    UnreachableTask {
        name: String,
        root: String,
    },
    NoRoot {
        /// The file's first task, where the diagnostic points (none: the start of the file).
        first_task: Option<String>,
    },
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
    /// `after T` that cannot be arranged: the task itself, an ancestor or a descendant, or a
    /// cycle of waits.
    AfterNotPossible {
        task: String,
        after: String,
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
        range: std::borrow::Cow<'static, str>,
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
        hint: UnitHint,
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
    /// One threshold over parameters of different dimensions.
    MixedDimensions {
        /// `std`, `entropy` or `p`.
        term: &'static str,
        first: (String, String),
        other: (String, String),
        /// How to write the two thresholds apart.
        example: String,
    },
    /// A parameter read outside `estimate(..)` in a sampler's points.
    NeedsEstimate {
        name: String,
        param: String,
    },
    /// `estimate(..)` or `T.contact` where nothing is known of a task's start (`inside`: within
    /// another `estimate(..)`).
    NotKnownHere {
        what: String,
        inside: bool,
    },
    NotPositiveDefinite {
        params: Vec<String>,
    },
    InvalidBounds {
        param: String,
        reason: String,
    },
    DegenerateShape {
        name: String,
        reason: &'static str,
    },
    AssetOutside {
        path: String,
    },
    AssetUnusable {
        path: String,
        reason: String,
    },
    NotAFrame {
        name: String,
        /// What the name is instead: `a solid`, or none.
        found: Option<&'static str>,
        suggestion: Option<String>,
    },
    FrameCycle {
        path: Vec<String>,
    },
    ConstraintRarelyHolds {
        constraint: String,
        held: usize,
        draws: usize,
        needed: usize,
    },
    UnknownValue {
        param: String,
        value: String,
        values: Vec<String>,
        suggestion: Option<String>,
    },
    NotDiscrete {
        /// Where it was used: `when`, `prob(..)`.
        what: &'static str,
        param: String,
    },
    DiscreteInExpression {
        param: String,
        /// Where: "an expression", "a correlation", "a `std` threshold".
        place: &'static str,
    },
    Internal {
        message: String,
    },
}

/// The wording of one diagnostic.
pub(crate) struct Details {
    pub(crate) code: &'static str,
    pub(crate) message: String,
    pub(crate) label: String,
    pub(crate) help: Option<String>,
}

fn did_you_mean(suggestion: &Option<String>) -> Option<String> {
    suggestion.as_ref().map(|s| format!("did you mean `{s}`?"))
}

/// The stable code of a diagnostic. `Code::ALL` lists every code in the order of
/// `docs/language.md`; the assertion below it makes the compiler refuse a code left out of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Code {
    Syntax,
    TooDeep,
    TooLong,
    UnknownParameter,
    UnknownTask,
    UnknownFunction,
    UnknownUnit,
    UnknownField,
    DuplicateParameter,
    LetName,
    DuplicateTask,
    DuplicateShape,
    DuplicateField,
    DuplicateSection,
    DuplicateClause,
    MissingSection,
    MissingField,
    HierarchyCycle,
    UnreachableTask,
    NoRoot,
    MultipleRoots,
    MultipleParents,
    TaskWithoutBody,
    MixedTask,
    ClauseNotAllowed,
    AnchorNotLower,
    AnchorNotBefore,
    AfterNotPossible,
    ThresholdNotLocalized,
    NotPositive,
    NotFinite,
    NotInteger,
    OutOfRange,
    OverLimit,
    DimensionMismatch,
    UnitMismatch,
    TypeMismatch,
    WrongArity,
    NotConstant,
    NotKnownHere,
    NotPositiveDefinite,
    InvalidBounds,
    DegenerateShape,
    AssetOutside,
    AssetUnusable,
    NotAFrame,
    FrameCycle,
    ConstraintRarelyHolds,
    UnknownValue,
    NotDiscrete,
    DiscreteInExpression,
    Internal,
}

impl Code {
    /// Every code, in the order of the variants.
    pub(crate) const ALL: [Code; 52] = [
        Code::Syntax,
        Code::TooDeep,
        Code::TooLong,
        Code::UnknownParameter,
        Code::UnknownTask,
        Code::UnknownFunction,
        Code::UnknownUnit,
        Code::UnknownField,
        Code::DuplicateParameter,
        Code::LetName,
        Code::DuplicateTask,
        Code::DuplicateShape,
        Code::DuplicateField,
        Code::DuplicateSection,
        Code::DuplicateClause,
        Code::MissingSection,
        Code::MissingField,
        Code::HierarchyCycle,
        Code::UnreachableTask,
        Code::NoRoot,
        Code::MultipleRoots,
        Code::MultipleParents,
        Code::TaskWithoutBody,
        Code::MixedTask,
        Code::ClauseNotAllowed,
        Code::AnchorNotLower,
        Code::AnchorNotBefore,
        Code::AfterNotPossible,
        Code::ThresholdNotLocalized,
        Code::NotPositive,
        Code::NotFinite,
        Code::NotInteger,
        Code::OutOfRange,
        Code::OverLimit,
        Code::DimensionMismatch,
        Code::UnitMismatch,
        Code::TypeMismatch,
        Code::WrongArity,
        Code::NotConstant,
        Code::NotKnownHere,
        Code::NotPositiveDefinite,
        Code::InvalidBounds,
        Code::DegenerateShape,
        Code::AssetOutside,
        Code::AssetUnusable,
        Code::NotAFrame,
        Code::FrameCycle,
        Code::ConstraintRarelyHolds,
        Code::UnknownValue,
        Code::NotDiscrete,
        Code::DiscreteInExpression,
        Code::Internal,
    ];

    /// The code as users see it (`seqasub::unknown_task`).
    pub(crate) const fn as_str(self) -> &'static str {
        match self {
            Code::Syntax => "seqasub::syntax",
            Code::TooDeep => "seqasub::too_deep",
            Code::TooLong => "seqasub::too_long",
            Code::UnknownParameter => "seqasub::unknown_parameter",
            Code::UnknownTask => "seqasub::unknown_task",
            Code::UnknownFunction => "seqasub::unknown_function",
            Code::UnknownUnit => "seqasub::unknown_unit",
            Code::UnknownField => "seqasub::unknown_field",
            Code::DuplicateParameter => "seqasub::duplicate_parameter",
            Code::LetName => "seqasub::let_name",
            Code::DuplicateTask => "seqasub::duplicate_task",
            Code::DuplicateShape => "seqasub::duplicate_shape",
            Code::DuplicateField => "seqasub::duplicate_field",
            Code::DuplicateSection => "seqasub::duplicate_section",
            Code::DuplicateClause => "seqasub::duplicate_clause",
            Code::MissingSection => "seqasub::missing_section",
            Code::MissingField => "seqasub::missing_field",
            Code::HierarchyCycle => "seqasub::hierarchy_cycle",
            Code::UnreachableTask => "seqasub::unreachable_task",
            Code::NoRoot => "seqasub::no_root",
            Code::MultipleRoots => "seqasub::multiple_roots",
            Code::MultipleParents => "seqasub::multiple_parents",
            Code::TaskWithoutBody => "seqasub::task_without_body",
            Code::MixedTask => "seqasub::mixed_task",
            Code::ClauseNotAllowed => "seqasub::clause_not_allowed",
            Code::AnchorNotLower => "seqasub::anchor_not_lower",
            Code::AnchorNotBefore => "seqasub::anchor_not_before",
            Code::AfterNotPossible => "seqasub::after_not_possible",
            Code::ThresholdNotLocalized => "seqasub::threshold_not_localized",
            Code::NotPositive => "seqasub::not_positive",
            Code::NotFinite => "seqasub::not_finite",
            Code::NotInteger => "seqasub::not_integer",
            Code::OutOfRange => "seqasub::out_of_range",
            Code::OverLimit => "seqasub::over_limit",
            Code::DimensionMismatch => "seqasub::dimension_mismatch",
            Code::UnitMismatch => "seqasub::unit_mismatch",
            Code::TypeMismatch => "seqasub::type_mismatch",
            Code::WrongArity => "seqasub::wrong_arity",
            Code::NotConstant => "seqasub::not_constant",
            Code::NotKnownHere => "seqasub::not_known_here",
            Code::NotPositiveDefinite => "seqasub::not_positive_definite",
            Code::InvalidBounds => "seqasub::invalid_bounds",
            Code::DegenerateShape => "seqasub::degenerate_shape",
            Code::AssetOutside => "seqasub::asset_outside",
            Code::AssetUnusable => "seqasub::asset_unusable",
            Code::NotAFrame => "seqasub::not_a_frame",
            Code::FrameCycle => "seqasub::frame_cycle",
            Code::ConstraintRarelyHolds => "seqasub::constraint_rarely_holds",
            Code::UnknownValue => "seqasub::unknown_value",
            Code::NotDiscrete => "seqasub::not_discrete",
            Code::DiscreteInExpression => "seqasub::discrete_in_expression",
            Code::Internal => "seqasub::internal",
        }
    }

    /// The one-line explanation of the code, as `docs/language.md` gives it.
    pub(crate) const fn explanation(self) -> &'static str {
        match self {
            Code::Syntax => "the text does not follow the grammar",
            Code::TooDeep => "brackets or parentheses nest deeper than the compiler accepts",
            Code::TooLong => {
                "an expression with more operators than the compiler accepts, in the text or once its `let`s are written out"
            }
            Code::UnknownParameter => "a name that is not a declared world parameter",
            Code::UnknownTask => "a name that is not a declared task",
            Code::UnknownFunction => "a call of a function the expression language does not have",
            Code::UnknownUnit => "a unit that is not one of m, cm, mm, deg, rad, s, m/s, cm/s, mm/s",
            Code::UnknownField => "a field that the section does not have",
            Code::DuplicateParameter => "two parameters with the same name",
            Code::LetName => "a `let` whose name is taken, or used before it is declared",
            Code::DuplicateTask => "two tasks with the same name",
            Code::DuplicateShape => "two shapes with the same name",
            Code::DuplicateField => "a field given twice in one section",
            Code::DuplicateSection => "a `world`, `probe` or `belief` section given twice",
            Code::DuplicateClause => "a clause given twice in one task",
            Code::MissingSection => "a required section (`world`, `probe`) is absent",
            Code::MissingField => "a required field or clause is absent",
            Code::HierarchyCycle => "a task is its own descendant",
            Code::UnreachableTask => "a task that the root never reaches",
            Code::NoRoot => "no task is marked `root`",
            Code::MultipleRoots => "more than one task is marked `root`",
            Code::MultipleParents => "a task listed as a child of two tasks",
            Code::TaskWithoutBody => "a task with neither `children` nor `actions`",
            Code::MixedTask => "a task with both `children` and `actions`",
            Code::ClauseNotAllowed => "a clause that this kind of task cannot have",
            Code::AnchorNotLower => "an anchor names a task that makes no contact of its own",
            Code::AnchorNotBefore => "an anchor names a task that is not guaranteed to run first",
            Code::AfterNotPossible => {
                "`after T` naming the task itself, one that holds it or is below it, or closing a cycle of waits"
            }
            Code::ThresholdNotLocalized => "a termination threshold on a parameter the task does not localise",
            Code::NotPositive => "a quantity that must be positive is zero or negative",
            Code::NotFinite => "a number that is infinite or not a number",
            Code::NotInteger => "a count that is not a whole number",
            Code::OutOfRange => "a value outside its allowed range",
            Code::OverLimit => "a count above the documented limit",
            Code::DimensionMismatch => "an operation on quantities of different dimensions",
            Code::UnitMismatch => "a quantity of the wrong dimension for its place",
            Code::TypeMismatch => "a vector where a number is needed, or the reverse",
            Code::WrongArity => "a function called with the wrong number of arguments",
            Code::NotConstant => "an uncertain parameter where a known value is needed",
            Code::NotKnownHere => "`estimate(..)` or `T.contact` outside a sampler's starts, `toward` and `heading`",
            Code::NotPositiveDefinite => "correlations that do not form a valid covariance",
            Code::InvalidBounds => "truncation bounds that are empty or exclude the mean",
            Code::DegenerateShape => "a convex hull with no volume (fewer than four points, or all in one plane)",
            Code::AssetOutside => "a mesh file outside the hierarchy file's directory (an absolute path or `..`)",
            Code::AssetUnusable => {
                "a mesh file that is missing, unreadable, too large, not OBJ or STL, or has no volume"
            }
            Code::NotAFrame => "`in NAME` where NAME is not a declared frame (a solid, or no name at all)",
            Code::FrameCycle => "frames that stand in one another in a cycle",
            Code::ConstraintRarelyHolds => {
                "a `where` constraint that fewer than 1 % of 10 000 draws from the prior meet"
            }
            Code::UnknownValue => "`when P == V` naming a value that the discrete parameter does not have",
            Code::NotDiscrete => "`when` or `prob(..)` on a parameter whose prior is not `categorical(..)`",
            Code::DiscreteInExpression => {
                "a discrete parameter where a number is needed: an expression, a correlation, bounds, a `std` or `entropy` threshold"
            }
            Code::Internal => "a bug in seqasub; please report it",
        }
    }
}

// `Code::ALL` holds every variant, in order: the last variant's index is its length minus one, and
// each entry sits at its own index.
const _: () = {
    assert!(Code::Internal as usize + 1 == Code::ALL.len());
    let mut i = 0;
    while i < Code::ALL.len() {
        assert!(Code::ALL[i] as usize == i);
        i += 1;
    }
};

/// Every diagnostic code with its one-line explanation, in the order of `docs/language.md`.
pub fn codes() -> impl Iterator<Item = (&'static str, &'static str)> {
    Code::ALL.iter().map(|c| (c.as_str(), c.explanation()))
}

impl Problem {
    /// The stable code of this problem: one arm per variant, so a new problem needs a code.
    pub(crate) fn code(&self) -> Code {
        match self {
            Problem::Syntax { .. } | Problem::DocBeforeSection { .. } => Code::Syntax,
            Problem::TooDeep { .. } => Code::TooDeep,
            Problem::TooLong { .. } | Problem::WrittenOut { .. } | Problem::TooManyUses { .. } => Code::TooLong,
            Problem::UnknownParameter { .. } => Code::UnknownParameter,
            Problem::UnknownTask { .. } => Code::UnknownTask,
            Problem::UnknownFunction { .. } => Code::UnknownFunction,
            Problem::UnknownUnit { .. } => Code::UnknownUnit,
            Problem::UnknownField { .. } => Code::UnknownField,
            Problem::DuplicateParameter { .. } => Code::DuplicateParameter,
            Problem::LetTaken { .. } | Problem::LetBeforeDeclared { .. } => Code::LetName,
            Problem::DuplicateTask { .. } => Code::DuplicateTask,
            Problem::DuplicateShape { .. } => Code::DuplicateShape,
            Problem::DuplicateField { .. } => Code::DuplicateField,
            Problem::DuplicateSection { .. } => Code::DuplicateSection,
            Problem::DuplicateClause { .. } => Code::DuplicateClause,
            Problem::MissingSection { .. } => Code::MissingSection,
            Problem::MissingField { .. } => Code::MissingField,
            Problem::HierarchyCycle { .. } => Code::HierarchyCycle,
            Problem::UnreachableTask { .. } => Code::UnreachableTask,
            Problem::NoRoot { .. } => Code::NoRoot,
            Problem::MultipleRoots { .. } => Code::MultipleRoots,
            Problem::MultipleParents { .. } => Code::MultipleParents,
            Problem::TaskWithoutBody { .. } => Code::TaskWithoutBody,
            Problem::MixedTask { .. } => Code::MixedTask,
            Problem::ClauseNotAllowed { .. } => Code::ClauseNotAllowed,
            Problem::AnchorNotLower { .. } => Code::AnchorNotLower,
            Problem::AnchorNotBefore { .. } => Code::AnchorNotBefore,
            Problem::AfterNotPossible { .. } => Code::AfterNotPossible,
            Problem::ThresholdNotLocalized { .. } => Code::ThresholdNotLocalized,
            Problem::NotPositive { .. } => Code::NotPositive,
            Problem::NotFinite { .. } => Code::NotFinite,
            Problem::NotInteger { .. } => Code::NotInteger,
            Problem::OutOfRange { .. } => Code::OutOfRange,
            Problem::OverLimit { .. } => Code::OverLimit,
            Problem::DimensionMismatch { .. } => Code::DimensionMismatch,
            Problem::UnitMismatch { .. } => Code::UnitMismatch,
            Problem::TypeMismatch { .. } => Code::TypeMismatch,
            Problem::WrongArity { .. } => Code::WrongArity,
            Problem::NotConstant { .. } | Problem::NeedsEstimate { .. } => Code::NotConstant,
            Problem::MixedDimensions { .. } => Code::UnitMismatch,
            Problem::NotKnownHere { .. } => Code::NotKnownHere,
            Problem::NotPositiveDefinite { .. } => Code::NotPositiveDefinite,
            Problem::InvalidBounds { .. } => Code::InvalidBounds,
            Problem::DegenerateShape { .. } => Code::DegenerateShape,
            Problem::AssetOutside { .. } => Code::AssetOutside,
            Problem::AssetUnusable { .. } => Code::AssetUnusable,
            Problem::NotAFrame { .. } => Code::NotAFrame,
            Problem::FrameCycle { .. } => Code::FrameCycle,
            Problem::ConstraintRarelyHolds { .. } => Code::ConstraintRarelyHolds,
            Problem::UnknownValue { .. } => Code::UnknownValue,
            Problem::NotDiscrete { .. } => Code::NotDiscrete,
            Problem::DiscreteInExpression { .. } => Code::DiscreteInExpression,
            Problem::Internal { .. } => Code::Internal,
        }
    }

    pub(crate) fn details(&self) -> Details {
        let code = self.code().as_str();
        let d = |message: String, label: String, help: Option<String>| Details {
            code,
            message,
            label,
            help,
        };
        match self {
            Problem::Syntax {
                expected,
                found,
                suggestion,
                reserved,
            } => {
                let list = match expected.len() {
                    0 => "something else".to_string(),
                    1 => expected[0].clone(),
                    n => format!("{} or {}", expected[..n - 1].join(", "), expected[n - 1]),
                };
                let help = if *reserved {
                    let word = found.trim_matches('`');
                    Some(format!(
                        "`{word}` is reserved (`move {word}` reads it as a direction): choose another name, such as `{word}_z`"
                    ))
                } else {
                    did_you_mean(suggestion)
                };
                d(format!("expected {list}, found {found}"), format!("expected {list} here"), help)
            }
            Problem::TooDeep { limit } => d(
                format!("brackets nest more than {limit} levels deep"),
                "this bracket is too deep".into(),
                Some("split the expression; no hierarchy file needs this depth".into()),
            ),
            Problem::TooLong { limit } => d(
                format!("this expression has more than {limit} operators"),
                "too long".into(),
                Some("split it; no hierarchy file needs an expression this long".into()),
            ),
            Problem::WrittenOut { what, limit } => d(
                format!("{what} would be more than {limit} tokens once the `let`s are written out"),
                "too large once written out".into(),
                Some("a `let` is copied wherever it is used: use each one fewer times, or write the expression more simply".into()),
            ),
            Problem::DocBeforeSection { section } => d(
                format!("a doc comment cannot stand before `{section}`"),
                "this `///`".into(),
                Some("doc comments document parameters, shapes, tasks and `let`s; write `//` for a plain comment".into()),
            ),
            Problem::TooManyUses { name, limit } => d(
                format!("writing `{name}` out here takes the file's `let`s over {limit} tokens in all"),
                "one use too many".into(),
                Some("a `let` is copied wherever it is used: use the large ones fewer times".into()),
            ),
            Problem::UnknownParameter { name, suggestion } => d(
                format!("unknown parameter `{name}`"),
                "not a parameter of the world".into(),
                did_you_mean(suggestion).or_else(|| Some("declare it in `world { param ... }`".into())),
            ),
            Problem::UnknownTask { name, suggestion } => d(
                format!("unknown task `{name}`"),
                "no task has this name".into(),
                did_you_mean(suggestion).or_else(|| Some(format!("declare it with `task {name} {{ ... }}`"))),
            ),
            Problem::UnknownFunction { name, suggestion } => d(
                format!("unknown function `{name}`"),
                "not a function of the expression language".into(),
                did_you_mean(suggestion)
                    .or_else(|| Some("the functions are `min`, `max`, `abs`, `sqrt`, `sin` and `cos`".into())),
            ),
            Problem::UnknownUnit { unit, suggestion } => d(
                format!("unknown unit `{unit}`"),
                "not a unit seqasub knows".into(),
                did_you_mean(suggestion).or_else(|| {
                    Some("the units are `m`, `cm`, `mm`, `deg`, `rad`, `s`, `m/s`, `cm/s` and `mm/s`".into())
                }),
            ),
            Problem::UnknownField {
                section,
                field,
                known,
                suggestion,
            } => d(
                format!("`{section}` has no field `{field}`"),
                "unknown field".into(),
                did_you_mean(suggestion).or_else(|| {
                    Some(format!(
                        "the fields of `{section}` are {}",
                        known.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ")
                    ))
                }),
            ),
            Problem::LetTaken { name, by } => d(
                format!("`let {name}`: `{name}` is already {by}"),
                "taken".into(),
                Some("give the `let` a name of its own".into()),
            ),
            Problem::LetBeforeDeclared { name } => d(
                format!("`{name}` is used before its `let`"),
                "not declared yet".into(),
                Some(format!("move `let {name} = ...` above the `let` that uses it")),
            ),
            Problem::DuplicateParameter { name } => d(
                format!("parameter `{name}` is declared twice"),
                "declared again here".into(),
                Some("rename one of them".into()),
            ),
            Problem::DuplicateTask { name } => d(
                format!("task `{name}` is declared twice"),
                "declared again here".into(),
                Some("rename one of them".into()),
            ),
            Problem::DuplicateShape { name } => d(
                format!("shape `{name}` is declared twice"),
                "declared again here".into(),
                Some("rename one of them".into()),
            ),
            Problem::DuplicateField { section, field } => d(
                format!("`{field}` is given twice in `{section}`"),
                "given again here".into(),
                Some("keep one of them".into()),
            ),
            Problem::DuplicateSection { section } => d(
                format!("the file has two `{section}` sections"),
                "second section".into(),
                Some(format!("merge them into one `{section} {{ ... }}`")),
            ),
            Problem::DuplicateClause { clause } => d(
                format!("`{clause}` is given twice in one task"),
                "given again here".into(),
                Some("keep one of them; join termination terms with `or`".into()),
            ),
            Problem::MissingSection { section, example } => d(
                format!("the file has no `{section}` section"),
                "the file starts here".into(),
                Some(format!("add a section such as `{example}`")),
            ),
            Problem::MissingField { owner, field, example } => d(
                format!("{owner} has no `{field}`"),
                format!("`{field}` is missing here"),
                Some(format!("add `{example}`")),
            ),
            Problem::HierarchyCycle { path } => d(
                format!("the hierarchy has a cycle: {}", path.join(" -> ")),
                "this child closes the cycle".into(),
                Some("a task cannot be its own descendant; remove one of these children".into()),
            ),
            Problem::UnreachableTask { name, root } => d(
                format!("task `{name}` is never reached from the root `{root}`"),
                "no task lists this one as a child".into(),
                Some(format!(
                    "list `{name}` under `children` of a task below `{root}`, or delete it"
                )),
            ),
            Problem::NoRoot { first_task } => d(
                "no task is marked as the root".into(),
                match first_task {
                    Some(_) => "the first task of the file".into(),
                    None => "the file starts here".into(),
                },
                Some(match first_task {
                    Some(name) => {
                        format!("mark the top of the hierarchy with `root`, e.g. `root task {name} {{ ... }}`")
                    }
                    None => "mark the top of the hierarchy with `root task Name { ... }`".into(),
                }),
            ),
            Problem::MultipleRoots { name, first } => d(
                format!("task `{name}` is a second root (the first is `{first}`)"),
                "second root".into(),
                Some("a hierarchy has one root; remove `root` from one of them".into()),
            ),
            Problem::MultipleParents {
                name,
                first_parent,
                second_parent,
            } => d(
                format!("task `{name}` is a child of both `{first_parent}` and `{second_parent}`"),
                "listed a second time here".into(),
                Some("a hierarchy is a tree: declare a copy of the task under another name".into()),
            ),
            Problem::TaskWithoutBody { name } => d(
                format!("task `{name}` has neither children nor actions"),
                "this task has nothing to do".into(),
                Some(
                    "give a lower-level task `actions N { start ... move ... }` or a higher-level one `children A, B`"
                        .into(),
                ),
            ),
            Problem::MixedTask { name } => d(
                format!("task `{name}` has both children and actions"),
                "a task is either higher-level or lower-level".into(),
                Some("move the actions into a child task of their own".into()),
            ),
            Problem::ClauseNotAllowed { clause, reason } => d(
                format!("`{clause}` is not allowed here: {reason}"),
                "not allowed here".into(),
                None,
            ),
            Problem::AnchorNotLower { anchor } => d(
                format!("task `{anchor}` makes no contact of its own to anchor on"),
                "a higher-level task".into(),
                Some("anchor on one of its lower-level descendants instead".into()),
            ),
            Problem::AnchorNotBefore { task, anchor, reason } => d(
                format!("`{task}` starts at the contact of `{anchor}`, which is not guaranteed to run first"),
                reason.clone(),
                Some("anchor on a task in another branch of the hierarchy, so that its branch runs first".into()),
            ),
            Problem::AfterNotPossible { task, after, reason } => d(
                format!("`{task}` waits for `{after}` to end, which cannot be arranged"),
                reason.clone(),
                Some("wait for a task in another branch of the hierarchy; the parent chooses that branch first".into()),
            ),
            Problem::ThresholdNotLocalized { param, task } => d(
                format!("task `{task}` has a threshold on `{param}`, which it does not localise"),
                "not in the task's `localizes`".into(),
                Some(format!("add `{param}` to `localizes`, or drop it from the threshold")),
            ),
            Problem::NotPositive { what, value } => d(
                format!("{what} must be positive, found {value}"),
                "not positive".into(),
                None,
            ),
            Problem::NotFinite { what } => d(
                format!("{what} is not a finite number"),
                "infinite or not a number".into(),
                Some("check for a division by zero or a literal too large for a 64-bit float".into()),
            ),
            Problem::NotInteger { what, value } => d(
                format!("{what} must be a whole number, found {value}"),
                "not a whole number".into(),
                None,
            ),
            Problem::OutOfRange { what, value, range } => d(
                format!("{what} must lie in {range}, found {}", shown(*value)),
                "out of range".into(),
                None,
            ),
            Problem::OverLimit { what, value, limit } => d(
                format!("{what} is {value}, over the limit of {limit}"),
                "too large".into(),
                Some("the limit keeps a run within memory; see `docs/language.md`, section Limits".into()),
            ),
            Problem::DimensionMismatch { op, left, right } => d(
                format!("cannot {op} {left} and {right}"),
                format!("{left} {} {right}", if *op == "compare" { "vs" } else { "with" }),
                Some("both sides must have the same dimension; check the units".into()),
            ),
            Problem::UnitMismatch {
                what,
                expected,
                found,
                hint,
            } => d(
                format!("{what} must be {expected}, found {found}"),
                format!("this is {found}"),
                Some(unit_help(*hint)),
            ),
            Problem::TypeMismatch { what, expected, found } => d(
                format!("{what} must be {expected}, found {found}"),
                format!("expected {expected}"),
                None,
            ),
            Problem::WrongArity {
                function,
                expected,
                found,
            } => d(
                format!("`{function}` takes {expected}, found {found}"),
                "wrong number of arguments".into(),
                None,
            ),
            Problem::NotConstant { what, param } => d(
                format!("{what} must be known before the run, but it depends on parameter `{param}`"),
                "depends on an uncertain parameter".into(),
                Some("only shapes and the goal may depend on world parameters".into()),
            ),
            Problem::MixedDimensions {
                term,
                first,
                other,
                example,
            } => d(
                format!(
                    "one `{term}` threshold over `{}` ({}) and `{}` ({})",
                    first.0, first.1, other.0, other.1
                ),
                format!("{} here", other.1),
                Some(format!("give each dimension its own threshold: `{example}`")),
            ),
            Problem::NeedsEstimate { name, param } => d(
                if name == param {
                    format!("a sampler's point reads the uncertain parameter `{param}`")
                } else {
                    format!("a sampler's point reads `{name}`, which depends on the uncertain parameter `{param}`")
                },
                "unknown until the run ends".into(),
                Some(format!(
                    "to aim at what is believed when the task starts, write `estimate({name})` (its posterior mean)"
                )),
            ),
            Problem::NotKnownHere { what, inside } if *inside => d(
                format!("{what} cannot be used inside `estimate(..)`"),
                "already a known quantity".into(),
                Some("`estimate(..)` takes an expression of the world parameters; write it beside, not inside".into()),
            ),
            Problem::NotKnownHere { what, .. } => d(
                format!("{what} is known only when a task starts"),
                "not known here".into(),
                Some("use it in a sampler's `start`, in `move toward ..` or in `move heading ..`".into()),
            ),
            Problem::NotPositiveDefinite { params } => d(
                format!(
                    "the correlations between {} do not form a positive-definite covariance",
                    params.join(", ")
                ),
                "part of an impossible correlation structure".into(),
                Some("correlations must be consistent with each other; make them smaller in magnitude".into()),
            ),
            Problem::InvalidBounds { param, reason } => d(
                format!("the bounds of `{param}` are invalid: {reason}"),
                "invalid bounds".into(),
                Some("write `in [low, high]` with low < high and a normal's mean between them; a `uniform(low, high)` needs low < high too".into()),
            ),
            Problem::DegenerateShape { name, reason } => d(
                format!("the convex hull `{name}` has no volume: {reason}"),
                "no volume".into(),
                Some("give at least four points that are not all in one plane".into()),
            ),
            Problem::AssetOutside { path } => d(
                format!("the mesh file `{path}` is outside the hierarchy's directory"),
                "not below this file's directory".into(),
                Some("give a relative path without `..`, e.g. `assets/bracket.obj`, next to the .hier file".into()),
            ),
            Problem::AssetUnusable { path, reason } => d(
                format!("cannot use the mesh file `{path}`: {reason}"),
                "this file".into(),
                Some("meshes are OBJ or STL (ASCII or binary) files of at most 16 MiB and 200 000 triangles".into()),
            ),
            Problem::NotAFrame {
                name,
                found,
                suggestion,
            } => d(
                match found {
                    Some(what) => format!("`{name}` is {what}, not a frame"),
                    None => format!("unknown frame `{name}`"),
                },
                match found {
                    Some(_) => "a solid or a frame stands in a frame".into(),
                    None => "no frame has this name".into(),
                },
                did_you_mean(suggestion).or_else(|| {
                    Some(match found {
                        Some(_) => format!(
                            "a solid holds no others: give `{name}`'s pose a frame (`frame NAME {{ center [x, y, z]  yaw a }}`) and stand both in it"
                        ),
                        None => format!("declare it in the world with `frame {name} {{ center [x, y, z]  yaw a }}`"),
                    })
                }),
            ),
            Problem::FrameCycle { path } => d(
                format!("frames stand in one another in a cycle: {}", path.join(" in ")),
                "this placement closes the cycle".into(),
                Some("a frame cannot stand in itself or in a frame that stands in it".into()),
            ),
            Problem::ConstraintRarelyHolds {
                constraint,
                held,
                draws,
                needed,
            } => d(
                format!(
                    "`{constraint}` holds in {held} of {draws} draws from the prior; at least {needed} are needed"
                ),
                if *held == 0 {
                    "no prior draw meets this".into()
                } else {
                    "too few prior draws meet this".into()
                },
                Some(
                    "the prior is truncated to the constraint by rejection: widen the priors or move their means \
                     to where it holds"
                        .into(),
                ),
            ),
            Problem::UnknownValue {
                param,
                value,
                values,
                suggestion,
            } => d(
                format!("`{param}` has no value `{value}`"),
                "not one of its values".into(),
                did_you_mean(suggestion).or_else(|| Some(format!("its values are {}", values.join(", ")))),
            ),
            Problem::NotDiscrete { what, param } => d(
                format!("{what} needs a discrete parameter, and `{param}` is continuous"),
                "not `categorical(..)`".into(),
                Some(format!(
                    "a discrete parameter's prior names its values: `param {param} ~ categorical(a = 0.5, b = 0.5)`"
                )),
            ),
            Problem::DiscreteInExpression { param, place } => d(
                format!("the discrete parameter `{param}` cannot stand in {place}"),
                "its values are names, not numbers".into(),
                Some(format!(
                    "choose solids by its value with `when {param} == VALUE {{ .. }}`, and end a task on it with `prob({param}) > 0.95`"
                )),
            ),
            Problem::Internal { message } => d(
                format!("internal error: {message}"),
                "while compiling this".into(),
                Some("this is a bug in seqasub, not in your file; please report it with the file".into()),
            ),
        }
    }
}

/// What a motion's direction may be, in the words of a syntax error.
pub(crate) const DIRECTION: &str = "a direction (`down`, `up`, `heading ...`, `cone(...)`, `toward POINT` or a vector)";

/// The words that begin a direction, for a misspelt one's suggestion.
pub(crate) const DIRECTION_WORDS: [&str; 5] = ["down", "up", "heading", "cone", "toward"];

/// The words that cannot be names (the grammar's `reserved`): `move down` reads them as directions.
pub(crate) const RESERVED: [&str; 2] = ["down", "up"];

/// What kind of quantity a place expects: it picks the help of a unit mismatch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum UnitHint {
    Length,
    Angle,
    Speed,
    Duration,
    Plain,
}

fn unit_help(hint: UnitHint) -> String {
    match hint {
        UnitHint::Length => "write a length with a unit, e.g. `5 mm`, `2 cm` or `1.2 m`",
        UnitHint::Angle => "write an angle with a unit, e.g. `30 deg` or `0.5 rad`",
        UnitHint::Speed => "write a speed with a unit, e.g. `5 cm/s`",
        UnitHint::Duration => "write a duration with a unit, e.g. `2 s`",
        UnitHint::Plain => "write a plain number without a unit",
    }
    .into()
}

/// One diagnostic: a problem at a place in the source, with optional secondary places.
///
/// Its wording comes from one place (`Problem::details`); [`Display`](fmt::Display) gives
/// `error[CODE]: MESSAGE` and, without the source at hand, no position. [`CompileError`]
/// (which keeps the source) renders positions, and `render` (feature `fancy`) draws the source
/// with the spans underlined.
///
/// [`CompileError`]: crate::CompileError
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    pub(crate) problem: Problem,
    pub(crate) span: Span,
    pub(crate) related: Vec<(Span, String)>,
}

impl Diagnostic {
    /// A failure of seqasub itself, at no place of the source.
    pub(crate) fn internal(message: &str) -> Diagnostic {
        Diagnostic::new(
            Problem::Internal {
                message: message.to_string(),
            },
            Span::default(),
        )
    }

    pub(crate) fn new(problem: Problem, span: Span) -> Diagnostic {
        Diagnostic {
            problem,
            span,
            related: Vec::new(),
        }
    }

    /// The diagnostic of a mesh file that a loader could not use, on the span of its path
    /// (`seqasub::asset_unusable`): missing, unreadable, oversized or degenerate, as `reason` says.
    pub fn asset_unusable(asset: &crate::tree::Asset, reason: impl Into<String>) -> Diagnostic {
        Diagnostic::new(
            Problem::AssetUnusable {
                path: asset.path.clone(),
                reason: reason.into(),
            },
            Span::new(asset.at.0, asset.at.1),
        )
    }

    /// The diagnostic of a constraint that too few prior draws meet, on its span
    /// (`seqasub::constraint_rarely_holds`); the engine draws, as the front end has no random
    /// numbers.
    pub fn constraint_rarely_holds(
        constraint: &crate::tree::Constraint,
        held: usize,
        draws: usize,
        needed: usize,
    ) -> Diagnostic {
        Diagnostic::new(
            Problem::ConstraintRarelyHolds {
                constraint: constraint.text.clone(),
                held,
                draws,
                needed,
            },
            Span::new(constraint.at.0, constraint.at.1),
        )
    }

    pub(crate) fn with_related(mut self, span: Span, label: impl Into<String>) -> Diagnostic {
        self.related.push((span, label.into()));
        self
    }

    /// The stable code, e.g. `seqasub::unknown_task` (see [`codes`]).
    pub fn code(&self) -> &'static str {
        self.problem.code().as_str()
    }

    /// The message, in rustc's style: lowercase, no trailing period.
    pub fn message(&self) -> String {
        self.problem.details().message
    }

    /// The label of the primary span, readable on its own.
    pub fn label(&self) -> String {
        self.problem.details().label
    }

    /// How to fix it, when there is something to say.
    pub fn help(&self) -> Option<String> {
        self.problem.details().help
    }

    /// The bytes of the source at fault.
    pub fn span(&self) -> Span {
        self.span
    }

    /// Secondary places, each with its label (the first declaration of a duplicate, ...).
    pub fn related(&self) -> &[(Span, String)] {
        &self.related
    }

    /// Whether this reports a bug in seqasub rather than a mistake in the file.
    pub fn is_internal(&self) -> bool {
        self.problem.code() == Code::Internal
    }

    /// The diagnostic as a JSON-ready record for editors, positions computed in `source`.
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

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let details = self.problem.details();
        write!(f, "error[{}]: {}", details.code, details.message)
    }
}

impl std::error::Error for Diagnostic {}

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

/// A diagnostic as a JSON record for editors (`seqasub check --format json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JsonDiagnostic<'a> {
    /// The stable code.
    pub code: &'static str,
    /// The message.
    pub message: String,
    /// The file's name as given.
    pub file: &'a str,
    /// 1-based line of the span's start.
    pub line: usize,
    /// 1-based column, in characters, of the span's start.
    pub column: usize,
    /// The span in bytes.
    pub span: Span,
    /// The primary label.
    pub label: String,
    /// How to fix it.
    pub help: Option<String>,
}

#[cfg(feature = "fancy")]
mod fancy {
    //! miette's view of a diagnostic: codes, help and labelled spans.
    use super::{Diagnostic, Span};
    use std::fmt;

    fn clamp(span: Span, len: usize) -> (usize, usize) {
        let start = span.start.min(len);
        let end = span.end.clamp(start, len);
        (start, end - start)
    }

    /// The primary label and the related ones, clamped to a source of `len` bytes.
    pub(super) fn labels(diagnostic: &Diagnostic, len: usize) -> Vec<miette::LabeledSpan> {
        let mut labels = vec![miette::LabeledSpan::new_primary_with_span(
            Some(super::printable(&diagnostic.label())),
            clamp(diagnostic.span, len),
        )];
        for (span, label) in &diagnostic.related {
            labels.push(miette::LabeledSpan::new_with_span(
                Some(super::printable(label)),
                clamp(*span, len),
            ));
        }
        labels
    }

    /// A diagnostic on its own has no source: miette draws it with the source of the report it is
    /// related to (a [`CompileError`](crate::CompileError)).
    impl miette::Diagnostic for Diagnostic {
        fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
            Some(Box::new(self.code()))
        }

        fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
            self.help().map(|h| Box::new(h) as Box<dyn fmt::Display>)
        }

        fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
            Some(Box::new(labels(self, usize::MAX).into_iter()))
        }
    }

    /// A diagnostic bound to its source, in miette's terms.
    pub(super) struct Report<'a> {
        pub(super) message: String,
        pub(super) diagnostic: &'a Diagnostic,
        pub(super) source: &'a miette::NamedSource<String>,
    }

    impl fmt::Debug for Report<'_> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&self.message)
        }
    }

    impl fmt::Display for Report<'_> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&self.message)
        }
    }

    impl std::error::Error for Report<'_> {}

    impl miette::Diagnostic for Report<'_> {
        fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
            Some(Box::new(self.diagnostic.code()))
        }

        fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
            self.diagnostic
                .help()
                .map(|h| Box::new(super::printable(&h)) as Box<dyn fmt::Display>)
        }

        fn source_code(&self) -> Option<&dyn miette::SourceCode> {
            Some(self.source)
        }

        fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
            Some(Box::new(labels(self.diagnostic, self.source.inner().len()).into_iter()))
        }
    }
}

/// Lines longer than this many characters are not drawn by miette (it cannot draw a label past
/// column 65 535, and a terminal cannot show such a line): a diagnostic near one is rendered as a
/// cut excerpt instead.
pub const MAX_DRAWN_LINE: usize = 1000;

#[cfg(feature = "fancy")]
/// How many characters of a long line the cut excerpt shows on each side of the span.
const EXCERPT_CONTEXT: usize = 40;

/// Render diagnostics as a person reads them, with the source drawn and the spans underlined:
/// plain (no colour, for golden files and pipes) or in colour for a terminal. Control characters
/// and bidirectional overrides in the source and the messages are shown as `?`, and a diagnostic
/// near a line longer than [`MAX_DRAWN_LINE`] characters is shown as an excerpt of that line.
#[cfg(feature = "fancy")]
pub fn render(diagnostics: &[Diagnostic], file_name: &str, source: &str, colour: bool) -> String {
    let theme = if colour {
        miette::GraphicalTheme::unicode()
    } else {
        miette::GraphicalTheme::unicode_nocolor()
    };
    let handler = miette::GraphicalReportHandler::new_themed(theme).with_width(100);
    let clean = printable_source(source);
    let file_name = printable(file_name);
    let named = miette::NamedSource::new(&file_name, clean.clone());
    let mut out = String::new();
    for diagnostic in diagnostics {
        if near_long_line(&clean, diagnostic) {
            out.push_str(&excerpt(diagnostic, &file_name, &clean));
            out.push('\n');
            continue;
        }
        let report = fancy::Report {
            message: printable(&diagnostic.message()),
            diagnostic,
            source: &named,
        };
        if handler.render_report(&mut out, &report).is_err() {
            out.push_str(&report.message);
        }
        out.push('\n');
    }
    out
}

/// Whether a character would act on a terminal instead of being shown: C0 and C1 controls other
/// than tab and line feed, delete, and the bidirectional overrides and isolates.
fn unprintable(c: char) -> bool {
    (c.is_control() && c != '\n' && c != '\t' && c != '\r')
        || matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
}

/// The text with every unprintable character as `?`.
pub fn printable(text: &str) -> String {
    text.chars().map(|c| if unprintable(c) { '?' } else { c }).collect()
}

/// Text from outside (a bridge's reason or error, a line it printed) as one line a terminal shows
/// as it is: every unprintable character, and every line break and tab, as `?`, so that it can
/// neither act on the terminal nor pass for a line of seqasub's own.
pub fn one_line(text: &str) -> String {
    text.chars()
        .map(|c| if unprintable(c) || c.is_control() { '?' } else { c })
        .collect()
}

#[cfg(feature = "fancy")]
/// The source with every unprintable character replaced by as many `?` as it has bytes, and a
/// carriage return not followed by a line feed too: every byte offset, so every span, stays valid.
fn printable_source(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    let mut chars = source.chars().peekable();
    while let Some(c) = chars.next() {
        let lone_return = c == '\r' && chars.peek() != Some(&'\n');
        if unprintable(c) || lone_return {
            out.extend(std::iter::repeat_n('?', c.len_utf8()));
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(feature = "fancy")]
/// The byte range of the line holding `offset`.
fn line_at(source: &str, offset: usize) -> (usize, usize) {
    let offset = floor_char_boundary(source, offset.min(source.len()));
    let start = source[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = source[offset..].find('\n').map_or(source.len(), |i| offset + i);
    (start, end)
}

#[cfg(feature = "fancy")]
/// Whether a line that miette would draw for this diagnostic (a labelled line, or the line before
/// or after it) is longer than [`MAX_DRAWN_LINE`] characters.
fn near_long_line(source: &str, diagnostic: &Diagnostic) -> bool {
    let spans = std::iter::once(diagnostic.span).chain(diagnostic.related.iter().map(|(s, _)| *s));
    let long = |(start, end): (usize, usize)| source[start..end].chars().count() > MAX_DRAWN_LINE;
    spans.into_iter().any(|span| {
        let (start, end) = line_at(source, span.start);
        let (_, last_end) = line_at(source, span.end.max(span.start));
        let before = start.checked_sub(1).map(|b| line_at(source, b));
        let after = (last_end < source.len()).then(|| line_at(source, last_end + 1));
        long((start, end)) || long((start, last_end)) || before.is_some_and(long) || after.is_some_and(long)
    })
}

#[cfg(feature = "fancy")]
/// A diagnostic with an excerpt of its line, cut around the span, in place of miette's drawing.
fn excerpt(diagnostic: &Diagnostic, file_name: &str, source: &str) -> String {
    let span = diagnostic.span;
    let (line, column) = line_column(source, span.start);
    let (line_start, line_end) = line_at(source, span.start);
    let text = &source[line_start..line_end];
    let chars: Vec<char> = text.chars().collect();
    let at = column - 1;
    let span_chars = source[floor_char_boundary(source, span.start.min(line_end))
        ..floor_char_boundary(source, span.end.clamp(span.start, line_end))]
        .chars()
        .count()
        .clamp(1, 2 * EXCERPT_CONTEXT);
    let from = at.saturating_sub(EXCERPT_CONTEXT);
    let to = (at + span_chars + EXCERPT_CONTEXT).min(chars.len());
    let cut_left = if from > 0 { "…" } else { "" };
    let cut_right = if to < chars.len() { "…" } else { "" };
    let shown: String = chars[from..to].iter().collect();
    let pad = " ".repeat(at - from + cut_left.chars().count());
    let mut out = format!(
        "{}\n\n  × {}\n   ╭─[{file_name}:{line}:{column}]\n   │ {cut_left}{shown}{cut_right}\n   │ {pad}{} {}\n   ╰────\n",
        diagnostic.code(),
        printable(&diagnostic.message()),
        "^".repeat(span_chars),
        printable(&diagnostic.label()),
    );
    out.push_str(&format!(
        "  note: line {line} is {} characters long; it is shown cut around the problem\n",
        chars.len()
    ));
    if let Some(help) = diagnostic.help() {
        out.push_str(&format!("  help: {}\n", printable(&help)));
    }
    out
}

/// The nearest known name by edit distance: at most a third of the name's length in edits
/// (at least one), so that `Detect_z` suggests `Detect_Z` but `foo` suggests nothing.
pub fn suggest<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let limit = (name.chars().count() / 3).max(1);
    let name = name.to_lowercase();
    // A word of three letters or more that begins the other (`downward` for `down`, `cosine` for
    // `cos`) is close whatever the distance, after every word within it.
    let prefix = |k: &str| k.len() >= 3 && name.len() >= 3 && (name.starts_with(k) || k.starts_with(name.as_str()));
    known
        .into_iter()
        .filter(|k| *k != name)
        .map(|k| {
            let lower = k.to_lowercase();
            let distance = levenshtein(&name, &lower);
            let rank = if distance <= limit {
                Some(distance)
            } else if prefix(&lower) {
                Some(limit + 1)
            } else {
                None
            };
            (rank, k)
        })
        .filter_map(|(rank, k)| rank.map(|r| (r, k)))
        .min_by_key(|(rank, k)| (*rank, k.to_string()))
        .map(|(_, k)| k.to_string())
}

/// The edit distance between two words, a swap of two neighbouring letters one edit (`nosie` is
/// one from `noise`): the optimal string alignment distance.
fn levenshtein(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    // Rows i - 2, i - 1 and i of the distance table.
    let mut before: Vec<usize> = Vec::new();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut current = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (previous[j - 1] + cost).min(previous[j] + 1).min(current[j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(before[j - 2] + 1);
            }
            current[j] = d;
        }
        before = std::mem::replace(&mut previous, current);
    }
    previous[b.len()]
}

/// A number as a message shows it: as Rust writes it, or in scientific notation when it is very
/// small or very large (`1e-302`, not three hundred zeros).
fn shown(value: f64) -> String {
    if value != 0.0 && value.is_finite() && !(1e-6..1e15).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_distance_counts_a_swap_as_one_edit() {
        assert_eq!(levenshtein("nosie", "noise"), 1);
        assert_eq!(levenshtein("budgt", "budget"), 1);
        assert_eq!(levenshtein("kitten", "sitting"), 3);
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("abc", ""), 3);
        assert_eq!(suggest("downward", ["down", "up", "heading"]), Some("down".into()));
        assert_eq!(suggest("cosine", ["min", "cos", "sin"]), Some("cos".into()));
        assert_eq!(suggest("nosie", ["ball", "noise", "miss"]), Some("noise".into()));
        assert_eq!(suggest("xyz", ["ball", "noise"]), None);
    }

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
