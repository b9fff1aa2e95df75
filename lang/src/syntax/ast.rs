//! The abstract syntax tree of a `.hier` file, as written: every node keeps its source span, and no
//! name is resolved, no unit converted and no check made. The compiler (`crate::compile`) does that.

use crate::diagnostics::Span;

/// A name as written, with where it was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// A binary operator of the expression language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
}

impl BinaryOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
        }
    }
}

/// An expression with its span.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// A number as written (`text`), with its unit if any.
    Number {
        text: String,
        unit: Option<Ident>,
    },
    /// A reference to a parameter.
    Name(Ident),
    Neg(Box<Expr>),
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    Call(Ident, Vec<Expr>),
    Vector(Vec<Expr>),
    /// A quoted text (a solid's `file`), without its quotes.
    Text(String),
    /// Where a task last touched: `Detect_Z.contact`.
    Contact(Ident),
}

/// A `key value` field of a section (probe, belief, box, pomdp options).
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub key: Ident,
    pub value: Expr,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct File {
    pub worlds: Vec<World>,
    pub probes: Vec<Section>,
    pub beliefs: Vec<Section>,
    pub tasks: Vec<TaskDecl>,
    pub lets: Vec<LetDecl>,
    /// What the items that did not parse declared (their syntax errors are reported).
    pub unparsed: Unparsed,
}

impl File {
    /// Add the items of a later part of the same file.
    pub fn extend(&mut self, part: File) {
        self.worlds.extend(part.worlds);
        self.probes.extend(part.probes);
        self.beliefs.extend(part.beliefs);
        self.tasks.extend(part.tasks);
        self.lets.extend(part.lets);
    }
}

/// What items that did not parse declared, read from their words, so that the compiler does not
/// report them missing or their uses unknown.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Unparsed {
    /// Some item did not parse: a section or the root may be in it, so none is reported missing.
    pub any: bool,
    /// The parameters and `let`s such items declared.
    pub names: Vec<String>,
    /// The tasks that did not parse.
    pub tasks: Vec<String>,
}

/// `let NAME = EXPR` at the top level.
#[derive(Clone, Debug, PartialEq)]
pub struct LetDecl {
    pub doc: Option<String>,
    pub name: Ident,
    pub value: Expr,
    pub span: Span,
}

/// A `probe { ... }` or `belief { ... }` section.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    pub keyword: Span,
    pub fields: Vec<Field>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct World {
    pub keyword: Span,
    pub params: Vec<ParamDecl>,
    pub correlations: Vec<CorrelationDecl>,
    pub constraints: Vec<ConstraintDecl>,
    pub frames: Vec<FrameDecl>,
    pub shapes: Vec<ShapeDecl>,
    /// Each `when PARAM == VALUE { .. }` block, with the indices in `shapes` of its solids.
    pub whens: Vec<WhenDecl>,
}

/// `when PARAM == VALUE { SOLID* }`: the solids exist only where the discrete parameter has the
/// value.
#[derive(Clone, Debug, PartialEq)]
pub struct WhenDecl {
    pub param: Ident,
    pub value: Ident,
    /// The indices in `World::shapes` of the solids it holds.
    pub shapes: Vec<usize>,
    pub span: Span,
}

/// `frame NAME [in FRAME] { center VEC roll A pitch A yaw A }`.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameDecl {
    pub doc: Option<String>,
    pub name: Ident,
    /// The frame it stands in.
    pub within: Option<Ident>,
    pub fields: Vec<Field>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ParamDecl {
    pub doc: Option<String>,
    pub name: Ident,
    pub prior: PriorDecl,
    pub bounds: Option<(Expr, Expr, Span)>,
    pub span: Span,
}

/// A parameter's prior as written.
#[derive(Clone, Debug, PartialEq)]
pub enum PriorDecl {
    /// `normal(MEAN, STD)`.
    Normal { mean: Expr, std: Expr },
    /// `uniform(LOW, HIGH)`.
    Uniform { low: Expr, high: Expr },
    /// `categorical(NAME = P, ..)`, with the span of the whole call.
    Categorical { values: Vec<(Ident, Expr)>, span: Span },
}

#[derive(Clone, Debug, PartialEq)]
pub struct CorrelationDecl {
    pub first: Ident,
    pub second: Ident,
    pub value: Expr,
    pub span: Span,
}

/// A constraint between parameters: `where LEFT > RIGHT` (or `<`, `>=`, `<=`).
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintDecl {
    pub left: Expr,
    /// `>` or `>=`: the left side is the larger (else the right).
    pub greater: bool,
    /// `>` or `<` rather than `>=` or `<=`.
    pub strict: bool,
    pub right: Expr,
    /// As written on one line: comments left out, runs of spaces made one.
    pub text: String,
    pub span: Span,
}

/// The kinds of solid the language knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolidKind {
    Box,
    Cylinder,
    Capsule,
    Sphere,
    Convex,
    Mesh,
}

impl SolidKind {
    /// The kind as written.
    pub fn word(self) -> &'static str {
        match self {
            SolidKind::Box => "box",
            SolidKind::Cylinder => "cylinder",
            SolidKind::Capsule => "capsule",
            SolidKind::Sphere => "sphere",
            SolidKind::Convex => "convex",
            SolidKind::Mesh => "mesh",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum ShapeDecl {
    Solid {
        kind: SolidKind,
        doc: Option<String>,
        name: Ident,
        /// The frame it stands in (`box part in tray { .. }`).
        within: Option<Ident>,
        fields: Vec<Field>,
        span: Span,
    },
    Floor {
        doc: Option<String>,
        height: Expr,
        span: Span,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct TaskDecl {
    pub doc: Option<String>,
    pub is_root: Option<Span>,
    pub name: Ident,
    pub clauses: Vec<Clause>,
    pub span: Span,
}

/// One clause of a task, with the span of its keyword (`Clause::keyword`).
#[derive(Clone, Debug, PartialEq)]
pub enum Clause {
    Children {
        keyword: Span,
        names: Vec<Ident>,
    },
    Select {
        keyword: Span,
        selection: SelectDecl,
    },
    Goal {
        keyword: Span,
        target: Expr,
    },
    Localizes {
        keyword: Span,
        names: Vec<Ident>,
    },
    Actions {
        keyword: Span,
        count: Expr,
        start: Vec<StartDecl>,
        motion: Vec<MotionDecl>,
    },
    Cost {
        keyword: Span,
        model: CostDecl,
    },
    Until {
        keyword: Span,
        terms: Vec<TermDecl>,
    },
    Sensor {
        keyword: Span,
        fields: Vec<Field>,
    },
    After {
        keyword: Span,
        names: Vec<Ident>,
    },
}

impl Clause {
    pub fn keyword(&self) -> Span {
        match self {
            Clause::Children { keyword, .. }
            | Clause::Select { keyword, .. }
            | Clause::Goal { keyword, .. }
            | Clause::Localizes { keyword, .. }
            | Clause::Actions { keyword, .. }
            | Clause::Cost { keyword, .. }
            | Clause::Until { keyword, .. }
            | Clause::Sensor { keyword, .. }
            | Clause::After { keyword, .. } => *keyword,
        }
    }

    /// The clause's keyword as written, for messages.
    pub fn name(&self) -> &'static str {
        match self {
            Clause::Children { .. } => "children",
            Clause::Select { .. } => "select",
            Clause::Goal { .. } => "goal",
            Clause::Localizes { .. } => "localizes",
            Clause::Actions { .. } => "actions",
            Clause::Cost { .. } => "cost",
            Clause::Until { .. } => "until",
            Clause::Sensor { .. } => "sensor",
            Clause::After { .. } => "after",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum SelectDecl {
    Greedy,
    Pomdp { options: Vec<Field> },
}

#[derive(Clone, Debug, PartialEq)]
pub struct StartDecl {
    pub keyword: Span,
    pub kind: StartKind,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StartKind {
    Fixed(Expr),
    Uniform(Expr, Expr),
    Linspace(Expr, Expr),
    Grid(Expr, Expr, Expr),
}

#[derive(Clone, Debug, PartialEq)]
pub struct MotionDecl {
    pub keyword: Span,
    pub direction: DirectionDecl,
    pub guard: GuardDecl,
    pub guard_span: Span,
    pub max_length: Expr,
    pub speed: Option<Expr>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum DirectionDecl {
    Down,
    Up,
    Heading(Expr),
    HeadingUniform(Expr, Expr),
    HeadingLinspace(Expr, Expr),
    Cone { axis: Box<DirectionDecl>, half_angle: Expr },
    Toward(Expr),
    Vector(Expr),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GuardDecl {
    Contact,
    Release,
}

#[derive(Clone, Debug, PartialEq)]
pub enum CostDecl {
    Unit,
    PathLength,
    Time,
    Constant(Expr),
    ExpectedActions,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TermDecl {
    pub span: Span,
    pub kind: TermKind,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TermKind {
    Std {
        params: Vec<Ident>,
        below: Expr,
    },
    /// `std(EXPR) < X`: the spread of an expression of the parameters.
    StdOf {
        expr: Expr,
        /// The expression as written, its spaces collapsed (comments left out).
        text: String,
        below: Expr,
    },
    Entropy {
        params: Vec<Ident>,
        below: Expr,
    },
    Mass {
        params: Vec<Ident>,
        tolerance: Expr,
        above: Expr,
    },
    /// `prob(kind) > P`: the most probable value of a discrete parameter has more than `P`.
    Mode {
        param: Ident,
        above: Expr,
    },
    Budget(Expr),
    Gain(Expr),
    /// `a and b and ...`.
    All(Vec<TermDecl>),
    /// `(a or b ...)` inside an `and`.
    Any(Vec<TermDecl>),
}
