//! Typing and lowering of expressions: units to SI, dimension checks, constant folding. An
//! expression that does not depend on a world parameter becomes `Expr::Const`.

use super::Compiler;
use crate::diagnostics::{Problem, Span, UnitHint, suggest};
use crate::syntax::ast::{self, BinaryOp, ExprKind};
use crate::tree::{Dimension, Expr, Known, MAX_EXPR_TOKENS};
use std::fmt;

/// A physical dimension as exponents of length, angle and time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dim {
    pub length: i8,
    pub angle: i8,
    pub time: i8,
}

impl Dim {
    pub const NONE: Dim = Dim {
        length: 0,
        angle: 0,
        time: 0,
    };
    pub const LENGTH: Dim = Dim {
        length: 1,
        angle: 0,
        time: 0,
    };
    pub const ANGLE: Dim = Dim {
        length: 0,
        angle: 1,
        time: 0,
    };
    pub const TIME: Dim = Dim {
        length: 0,
        angle: 0,
        time: 1,
    };
    pub const SPEED: Dim = Dim {
        length: 1,
        angle: 0,
        time: -1,
    };

    fn mul(self, other: Dim) -> Dim {
        Dim {
            length: self.length.saturating_add(other.length),
            angle: self.angle.saturating_add(other.angle),
            time: self.time.saturating_add(other.time),
        }
    }

    fn div(self, other: Dim) -> Dim {
        Dim {
            length: self.length.saturating_sub(other.length),
            angle: self.angle.saturating_sub(other.angle),
            time: self.time.saturating_sub(other.time),
        }
    }

    /// Which unit help a place expecting this dimension gets.
    pub fn hint(self) -> UnitHint {
        match self {
            Dim::LENGTH => UnitHint::Length,
            Dim::ANGLE => UnitHint::Angle,
            Dim::SPEED => UnitHint::Speed,
            Dim::TIME => UnitHint::Duration,
            _ => UnitHint::Plain,
        }
    }

    pub fn from_dimension(d: Dimension) -> Dim {
        match d {
            Dimension::Dimensionless => Dim::NONE,
            Dimension::Length => Dim::LENGTH,
            Dimension::Angle => Dim::ANGLE,
        }
    }
}

impl fmt::Display for Dim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Dim::NONE => f.write_str("a plain number"),
            Dim::LENGTH => f.write_str("a length"),
            Dim::ANGLE => f.write_str("an angle"),
            Dim::TIME => f.write_str("a duration"),
            Dim::SPEED => f.write_str("a speed"),
            d => {
                let mut parts = Vec::new();
                for (name, exponent) in [("m", d.length), ("rad", d.angle), ("s", d.time)] {
                    match exponent {
                        0 => {}
                        1 => parts.push(name.to_string()),
                        e => parts.push(format!("{name}^{e}")),
                    }
                }
                write!(f, "a quantity in {}", parts.join(" "))
            }
        }
    }
}

/// A dimension, or `Any` for a bare `0`, which fits every dimension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DimOrAny {
    Any,
    Is(Dim),
}

impl DimOrAny {
    pub fn fits(self, expected: Dim) -> bool {
        match self {
            DimOrAny::Any => true,
            DimOrAny::Is(d) => d == expected,
        }
    }

    pub fn describe(self) -> String {
        match self {
            DimOrAny::Any => "zero".into(),
            DimOrAny::Is(d) => d.to_string(),
        }
    }
}

/// A lowered expression: a scalar or a vector, each component with its dimension.
#[derive(Clone, Debug)]
pub enum Value {
    Scalar(Expr, DimOrAny),
    Vector(Vec<(Expr, DimOrAny)>),
}

use crate::words::{FUNCTIONS, UNITS, UnitDimension};

/// The dimension a unit of the language's table measures.
fn unit_dim(dimension: UnitDimension) -> Dim {
    match dimension {
        UnitDimension::Length => Dim::LENGTH,
        UnitDimension::Angle => Dim::ANGLE,
        UnitDimension::Duration => Dim::TIME,
        UnitDimension::Speed => Dim::SPEED,
    }
}

fn fold1(a: Expr, f: fn(f64) -> f64, make: fn(Box<Expr>) -> Expr) -> Expr {
    match a {
        Expr::Const(x) => Expr::Const(f(x)),
        a => make(Box::new(a)),
    }
}

fn fold2(a: Expr, b: Expr, f: fn(f64, f64) -> f64, make: fn(Box<Expr>, Box<Expr>) -> Expr) -> Expr {
    match (a, b) {
        (Expr::Const(x), Expr::Const(y)) => Expr::Const(f(x, y)),
        (a, b) => make(Box::new(a), Box::new(b)),
    }
}

/// The first name an expression refers to, as written.
/// The postfix tokens of each component of a value, each counted up to one over
/// `MAX_EXPR_TOKENS`.
fn component_tokens(value: &Value) -> impl Iterator<Item = usize> + '_ {
    let cap = MAX_EXPR_TOKENS + 1;
    let (scalar, items) = match value {
        Value::Scalar(x, _) => (Some(x), &[][..]),
        Value::Vector(items) => (None, &items[..]),
    };
    scalar
        .into_iter()
        .chain(items.iter().map(|(x, _)| x))
        .map(move |x| x.tokens_up_to(cap))
}

/// The tokens a value adds where it is written out: all its components.
fn value_tokens(value: &Value) -> usize {
    component_tokens(value).sum()
}

/// The tokens of a value's largest component, the one that must fit in `MAX_EXPR_TOKENS`.
pub(super) fn widest_tokens(value: &Value) -> usize {
    component_tokens(value).max().unwrap_or(0)
}

pub fn first_name(e: &ast::Expr) -> Option<&ast::Ident> {
    match &e.kind {
        ExprKind::Number { .. } | ExprKind::Text(_) | ExprKind::Contact(_) => None,
        ExprKind::Name(ident) => Some(ident),
        ExprKind::Neg(a) => first_name(a),
        ExprKind::Binary(_, a, b) => first_name(a).or_else(|| first_name(b)),
        ExprKind::Call(_, args) | ExprKind::Vector(args) => args.iter().find_map(first_name),
    }
}

/// The first parameter an expression depends on.
pub fn first_param(e: &Expr) -> Option<usize> {
    match e {
        Expr::Const(_) => None,
        Expr::Param(i) => Some(*i),
        Expr::Neg(a) | Expr::Abs(a) | Expr::Sqrt(a) | Expr::Sin(a) | Expr::Cos(a) => first_param(a),
        Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) | Expr::Min(a, b) | Expr::Max(a, b) => {
            first_param(a).or_else(|| first_param(b))
        }
    }
}

impl Compiler<'_> {
    /// Lower a part of an expression, reporting it if it folds to a number that is not finite
    /// (an overflow, a division by zero). The whole expression is checked by the caller of
    /// `lower`, which can name it (`check_folded`, `require_constant`).
    fn lower_part(&mut self, e: &ast::Expr) -> Option<Value> {
        let value = self.lower(e)?;
        let finite = |x: &Expr| !matches!(x, Expr::Const(v) if !v.is_finite());
        let ok = match &value {
            Value::Scalar(x, _) => finite(x),
            Value::Vector(items) => items.iter().all(|(x, _)| finite(x)),
        };
        if !ok {
            return self.fail(
                Problem::NotFinite {
                    what: "this expression",
                },
                e.span,
            );
        }
        Some(value)
    }

    /// Lower an expression; `None` when a diagnostic was reported.
    pub(super) fn lower(&mut self, e: &ast::Expr) -> Option<Value> {
        match &e.kind {
            ExprKind::Text(_) => self.fail(
                Problem::TypeMismatch {
                    what: "this field",
                    expected: "a number or a vector".into(),
                    found: "a quoted text".into(),
                },
                e.span,
            ),
            ExprKind::Number { text, unit } => {
                let value: f64 = match text.parse() {
                    Ok(v) => v,
                    Err(_) => {
                        return self.fail(Problem::NotFinite { what: "this number" }, e.span);
                    }
                };
                if !value.is_finite() {
                    return self.fail(Problem::NotFinite { what: "this number" }, e.span);
                }
                match unit {
                    None if value == 0.0 => Some(Value::Scalar(Expr::Const(0.0), DimOrAny::Any)),
                    None => Some(Value::Scalar(Expr::Const(value), DimOrAny::Is(Dim::NONE))),
                    Some(unit) => match crate::words::unit_named(&unit.name) {
                        Some(u) => Some(Value::Scalar(
                            Expr::Const(value * u.factor),
                            DimOrAny::Is(unit_dim(u.dimension)),
                        )),
                        None => {
                            let suggestion = suggest(&unit.name, UNITS.iter().map(|u| u.word));
                            self.fail(
                                Problem::UnknownUnit {
                                    unit: unit.name.clone(),
                                    suggestion,
                                },
                                unit.span,
                            )
                        }
                    },
                }
            }
            ExprKind::Name(ident) => {
                let outside_estimate = self.plan.as_ref().is_some_and(|p| !p.in_estimate);
                if let Some(value) = self.lets.get(ident.name.as_str()) {
                    let value = value.as_ref()?;
                    // A `let` is written out where it is used: the file's uses together may add
                    // at most `MAX_INLINED` tokens, so that a chain of `let`s each using the one
                    // before twice cannot build an expression of 2^n terms.
                    let size = value_tokens(value);
                    if self.inlined > super::MAX_INLINED {
                        return None;
                    }
                    self.inlined += size;
                    if self.inlined > super::MAX_INLINED {
                        return self.fail(
                            Problem::TooManyUses {
                                name: ident.name.clone(),
                                limit: super::MAX_INLINED,
                            },
                            ident.span,
                        );
                    }
                    let value = value.clone();
                    let depends = match &value {
                        Value::Scalar(x, _) => first_param(x),
                        Value::Vector(items) => items.iter().find_map(|(x, _)| first_param(x)),
                    };
                    if outside_estimate && let Some(param) = depends {
                        let param = self.param_names.get(param).cloned().unwrap_or_default();
                        return self.fail(
                            Problem::NeedsEstimate {
                                name: ident.name.clone(),
                                param,
                            },
                            ident.span,
                        );
                    }
                    return Some(value);
                }
                if self.let_names.contains(ident.name.as_str()) && !self.param_index.contains_key(ident.name.as_str()) {
                    return self.fail(
                        Problem::LetBeforeDeclared {
                            name: ident.name.clone(),
                        },
                        ident.span,
                    );
                }
                let index = self.param_ref(ident)?;
                if self.param_failed.get(index).copied().unwrap_or(false) {
                    return None;
                }
                if self.param_values.get(index).is_some_and(|v| !v.is_empty()) {
                    return self.fail(
                        Problem::DiscreteInExpression {
                            param: ident.name.clone(),
                            place: "an expression",
                        },
                        ident.span,
                    );
                }
                if outside_estimate {
                    return self.fail(
                        Problem::NeedsEstimate {
                            name: ident.name.clone(),
                            param: ident.name.clone(),
                        },
                        ident.span,
                    );
                }
                Some(Value::Scalar(
                    Expr::Param(index),
                    DimOrAny::Is(Dim::from_dimension(self.param_dims[index])),
                ))
            }
            ExprKind::Neg(inner) => match self.lower_part(inner)? {
                Value::Scalar(x, d) => Some(Value::Scalar(fold1(x, |v| -v, Expr::Neg), d)),
                Value::Vector(items) => Some(Value::Vector(
                    items
                        .into_iter()
                        .map(|(x, d)| (fold1(x, |v| -v, Expr::Neg), d))
                        .collect(),
                )),
            },
            ExprKind::Binary(op, left, right) => {
                let l = self.lower_part(left);
                let r = self.lower_part(right);
                let (l, r) = (l?, r?);
                match (l, r) {
                    (Value::Scalar(a, da), Value::Scalar(b, db)) => {
                        let (expr, dim) = self.binary(*op, a, da, b, db, e.span)?;
                        Some(Value::Scalar(expr, dim))
                    }
                    (Value::Vector(a), Value::Vector(b)) if matches!(op, BinaryOp::Add | BinaryOp::Sub) => {
                        if a.len() != b.len() {
                            return self.fail(
                                Problem::TypeMismatch {
                                    what: "both sides of a vector sum",
                                    expected: format!("{}-vectors", a.len()),
                                    found: format!("a {}-vector", b.len()),
                                },
                                right.span,
                            );
                        }
                        let mut out = Vec::new();
                        for ((x, dx), (y, dy)) in a.into_iter().zip(b) {
                            out.push(self.binary(*op, x, dx, y, dy, e.span)?);
                        }
                        Some(Value::Vector(out))
                    }
                    (Value::Vector(v), Value::Scalar(s, ds)) if matches!(op, BinaryOp::Mul | BinaryOp::Div) => {
                        let mut out = Vec::new();
                        for (x, dx) in v {
                            out.push(self.binary(*op, x, dx, s.clone(), ds, e.span)?);
                        }
                        Some(Value::Vector(out))
                    }
                    (Value::Scalar(s, ds), Value::Vector(v)) if *op == BinaryOp::Mul => {
                        let mut out = Vec::new();
                        for (x, dx) in v {
                            out.push(self.binary(*op, s.clone(), ds, x, dx, e.span)?);
                        }
                        Some(Value::Vector(out))
                    }
                    (a, _) => {
                        let (what, at) = if matches!(a, Value::Vector(_)) {
                            ("the right-hand side", right.span)
                        } else {
                            ("the left-hand side", left.span)
                        };
                        let _ = at;
                        self.fail(
                            Problem::TypeMismatch {
                                what,
                                expected: format!("of the same kind for `{}`", op.symbol()),
                                found: "a vector and a number".into(),
                            },
                            e.span,
                        )
                    }
                }
            }
            ExprKind::Vector(items) => {
                let mut out = Vec::new();
                let mut ok = true;
                for item in items {
                    match self.lower_part(item) {
                        Some(Value::Scalar(x, d)) => out.push((x, d)),
                        Some(Value::Vector(_)) => {
                            ok = false;
                            self.report(
                                Problem::TypeMismatch {
                                    what: "a vector component",
                                    expected: "a number".into(),
                                    found: "a vector".into(),
                                },
                                item.span,
                            );
                        }
                        None => ok = false,
                    }
                }
                ok.then_some(Value::Vector(out))
            }
            ExprKind::Call(function, args) if function.name == "estimate" => self.estimate(args, e.span),
            ExprKind::Call(function, args) => self.call(function, args, e.span),
            ExprKind::Contact(task) => {
                let Some(plan) = self.plan.as_mut().filter(|p| !p.in_estimate) else {
                    let inside = self.plan.is_some();
                    return self.fail(
                        Problem::NotKnownHere {
                            what: format!("`{}.contact`", task.name),
                            inside,
                        },
                        e.span,
                    );
                };
                let mut out = Vec::new();
                for axis in 0..3 {
                    let slot = plan.known.len();
                    plan.known.push(Known::Contact { task: usize::MAX, axis });
                    plan.anchors.push((slot, task.clone()));
                    out.push((Expr::Param(slot), DimOrAny::Is(Dim::LENGTH)));
                }
                self.within_known(e.span)?;
                Some(Value::Vector(out))
            }
        }
    }

    /// `estimate(EXPR)`: the posterior mean of an expression of the parameters when the task
    /// starts, a slot of the sampler's known quantities per component that is not a constant.
    fn estimate(&mut self, args: &[ast::Expr], span: Span) -> Option<Value> {
        match &mut self.plan {
            Some(plan) if !plan.in_estimate => plan.in_estimate = true,
            other => {
                let inside = other.is_some();
                return self.fail(
                    Problem::NotKnownHere {
                        what: "`estimate(..)`".into(),
                        inside,
                    },
                    span,
                );
            }
        }
        let value = if args.len() == 1 {
            self.lower_part(&args[0])
        } else {
            self.report(
                Problem::WrongArity {
                    function: "estimate".into(),
                    expected: "one argument",
                    found: args.len(),
                },
                span,
            );
            None
        };
        let plan = self.plan.as_mut()?;
        plan.in_estimate = false;
        let mut slot = |x: Expr| match x {
            Expr::Const(_) => x,
            x => {
                plan.known.push(Known::Estimate(x));
                Expr::Param(plan.known.len() - 1)
            }
        };
        let out = match value? {
            Value::Scalar(x, d) => Value::Scalar(slot(x), d),
            Value::Vector(items) => Value::Vector(items.into_iter().map(|(x, d)| (slot(x), d)).collect()),
        };
        self.within_known(span)?;
        Some(out)
    }

    /// A sampler reads at most `MAX_KNOWN` quantities.
    fn within_known(&mut self, span: Span) -> Option<()> {
        let n = self.plan.as_ref().map_or(0, |p| p.known.len());
        if n > super::MAX_KNOWN {
            return self.fail(
                Problem::OverLimit {
                    what: "the quantities a sampler reads when its task starts",
                    value: n as f64,
                    limit: super::MAX_KNOWN as u64,
                },
                span,
            );
        }
        Some(())
    }

    fn binary(
        &mut self,
        op: BinaryOp,
        a: Expr,
        da: DimOrAny,
        b: Expr,
        db: DimOrAny,
        span: Span,
    ) -> Option<(Expr, DimOrAny)> {
        match op {
            BinaryOp::Add | BinaryOp::Sub => {
                let dim = match (da, db) {
                    (DimOrAny::Any, d) | (d, DimOrAny::Any) => d,
                    (DimOrAny::Is(x), DimOrAny::Is(y)) if x == y => da,
                    (DimOrAny::Is(x), DimOrAny::Is(y)) => {
                        let verb = if op == BinaryOp::Add { "add" } else { "subtract" };
                        return self.fail(
                            Problem::DimensionMismatch {
                                op: verb,
                                left: x.to_string(),
                                right: y.to_string(),
                            },
                            span,
                        );
                    }
                };
                let expr = if op == BinaryOp::Add {
                    fold2(a, b, |x, y| x + y, Expr::Add)
                } else {
                    fold2(a, b, |x, y| x - y, Expr::Sub)
                };
                Some((expr, dim))
            }
            BinaryOp::Mul | BinaryOp::Div => {
                let dim = match (da, db) {
                    (DimOrAny::Any, _) | (_, DimOrAny::Any) => DimOrAny::Any,
                    (DimOrAny::Is(x), DimOrAny::Is(y)) => {
                        DimOrAny::Is(if op == BinaryOp::Mul { x.mul(y) } else { x.div(y) })
                    }
                };
                let expr = if op == BinaryOp::Mul {
                    fold2(a, b, |x, y| x * y, Expr::Mul)
                } else {
                    fold2(a, b, |x, y| x / y, Expr::Div)
                };
                Some((expr, dim))
            }
        }
    }

    fn call(&mut self, function: &ast::Ident, args: &[ast::Expr], span: Span) -> Option<Value> {
        let name = function.name.as_str();
        if !FUNCTIONS.contains(&name) {
            let suggestion = suggest(name, FUNCTIONS.iter().copied().chain(["estimate"]));
            return self.fail(
                Problem::UnknownFunction {
                    name: name.to_string(),
                    suggestion,
                },
                function.span,
            );
        }
        let binary = matches!(name, "min" | "max");
        let expected_arity = if binary { 2 } else { 1 };
        if args.len() != expected_arity {
            return self.fail(
                Problem::WrongArity {
                    function: name.to_string(),
                    expected: if binary { "two arguments" } else { "one argument" },
                    found: args.len(),
                },
                span,
            );
        }
        let mut lowered = Vec::new();
        for arg in args {
            match self.lower_part(arg)? {
                Value::Scalar(x, d) => lowered.push((x, d, arg.span)),
                Value::Vector(_) => {
                    return self.fail(
                        Problem::TypeMismatch {
                            what: "an argument of a function",
                            expected: "a number".into(),
                            found: "a vector".into(),
                        },
                        arg.span,
                    );
                }
            }
        }
        let (a, da, a_span) = lowered.remove(0);
        match name {
            "min" | "max" => {
                let (b, db, _) = lowered.remove(0);
                let dim = match (da, db) {
                    (DimOrAny::Any, d) | (d, DimOrAny::Any) => d,
                    (DimOrAny::Is(x), DimOrAny::Is(y)) if x == y => da,
                    (DimOrAny::Is(x), DimOrAny::Is(y)) => {
                        return self.fail(
                            Problem::DimensionMismatch {
                                op: "compare",
                                left: x.to_string(),
                                right: y.to_string(),
                            },
                            span,
                        );
                    }
                };
                let expr = if name == "min" {
                    fold2(a, b, f64::min, Expr::Min)
                } else {
                    fold2(a, b, f64::max, Expr::Max)
                };
                Some(Value::Scalar(expr, dim))
            }
            "abs" => Some(Value::Scalar(fold1(a, f64::abs, Expr::Abs), da)),
            "sqrt" => {
                let dim = match da {
                    DimOrAny::Any => DimOrAny::Any,
                    DimOrAny::Is(d) if d.length % 2 == 0 && d.angle % 2 == 0 && d.time % 2 == 0 => DimOrAny::Is(Dim {
                        length: d.length / 2,
                        angle: d.angle / 2,
                        time: d.time / 2,
                    }),
                    DimOrAny::Is(d) => {
                        return self.fail(
                            Problem::UnitMismatch {
                                what: "the argument of `sqrt`",
                                expected: "a plain number or a squared quantity".into(),
                                hint: UnitHint::Plain,
                                found: d.to_string(),
                            },
                            a_span,
                        );
                    }
                };
                Some(Value::Scalar(fold1(a, f64::sqrt, Expr::Sqrt), dim))
            }
            _ => {
                if !(da.fits(Dim::ANGLE) || da.fits(Dim::NONE)) {
                    return self.fail(
                        Problem::UnitMismatch {
                            what: "the argument of a trigonometric function",
                            expected: "an angle".into(),
                            hint: UnitHint::Angle,
                            found: da.describe(),
                        },
                        a_span,
                    );
                }
                let expr = if name == "sin" {
                    fold1(a, f64::sin, Expr::Sin)
                } else {
                    fold1(a, f64::cos, Expr::Cos)
                };
                Some(Value::Scalar(expr, DimOrAny::Is(Dim::NONE)))
            }
        }
    }

    /// A scalar of the expected dimension (a parameter expression allowed).
    pub(super) fn scalar(&mut self, e: &ast::Expr, what: &'static str, dim: Dim) -> Option<Expr> {
        match self.lower(e)? {
            Value::Scalar(x, d) => {
                if !d.fits(dim) {
                    return self.fail(
                        Problem::UnitMismatch {
                            what,
                            expected: dim.to_string(),
                            hint: dim.hint(),
                            found: d.describe(),
                        },
                        e.span,
                    );
                }
                self.check_folded(&x, what, dim, e.span)?;
                Some(x)
            }
            Value::Vector(items) => self.fail(
                Problem::TypeMismatch {
                    what,
                    expected: "a number".into(),
                    found: format!("a {}-vector", items.len()),
                },
                e.span,
            ),
        }
    }

    /// A scalar known before the run, finite, and within the workspace bound when it has a unit.
    pub(super) fn constant(&mut self, e: &ast::Expr, what: &'static str, dim: Dim) -> Option<f64> {
        let x = self.scalar(e, what, dim)?;
        let v = self.require_constant(&x, what, e.span)?;
        if dim != Dim::NONE {
            return self.bounded(v, what, e.span);
        }
        Some(v)
    }

    /// A value within `MAX_COORDINATE` (SI units): larger ones would overflow the squares and
    /// distances computed from them.
    pub(super) fn bounded(&mut self, v: f64, what: &'static str, span: Span) -> Option<f64> {
        if v.abs() > super::MAX_COORDINATE {
            return self.fail(
                Problem::OutOfRange {
                    what,
                    value: v,
                    range: "[-1e6, 1e6] in SI units (m, rad, s), the workspace bound".into(),
                },
                span,
            );
        }
        Some(v)
    }

    /// A lowered quantity that folded to a number must be finite, and within the workspace bound
    /// when it has a unit (regression: `1e200 m * 1e200` and `home [0, 0, 1e250 m]` leaked
    /// infinities into the outputs).
    pub(super) fn check_folded(&mut self, x: &Expr, what: &'static str, dim: Dim, span: Span) -> Option<()> {
        let tokens = x.tokens_up_to(MAX_EXPR_TOKENS + 1);
        if tokens > MAX_EXPR_TOKENS {
            return self.fail(
                Problem::WrittenOut {
                    what: "this expression".into(),
                    limit: MAX_EXPR_TOKENS,
                },
                span,
            );
        }
        if let Expr::Const(v) = x {
            if !v.is_finite() {
                return self.fail(Problem::NotFinite { what }, span);
            }
            if dim != Dim::NONE {
                self.bounded(*v, what, span)?;
            }
        }
        Some(())
    }

    fn require_constant(&mut self, x: &Expr, what: &'static str, span: Span) -> Option<f64> {
        match x {
            Expr::Const(v) if v.is_finite() => Some(*v),
            Expr::Const(_) => self.fail(Problem::NotFinite { what }, span),
            other => {
                let param = first_param(other)
                    .and_then(|i| self.param_names.get(i).cloned())
                    .unwrap_or_default();
                self.fail(Problem::NotConstant { what, param }, span)
            }
        }
    }

    pub(super) fn positive(&mut self, e: &ast::Expr, what: &'static str, dim: Dim) -> Option<f64> {
        let v = self.constant(e, what, dim)?;
        if v <= 0.0 {
            return self.fail(Problem::NotPositive { what, value: v }, e.span);
        }
        Some(v)
    }

    /// A constant in a range given as `(low, high, low_inclusive, high_inclusive, words)`.
    pub(super) fn in_range(
        &mut self,
        e: &ast::Expr,
        what: &'static str,
        dim: Dim,
        (low, high, range): (f64, f64, &'static str),
        low_inclusive: bool,
        high_inclusive: bool,
    ) -> Option<f64> {
        let v = self.constant(e, what, dim)?;
        let above = if low_inclusive { v >= low } else { v > low };
        let below = if high_inclusive { v <= high } else { v < high };
        if !(above && below) {
            return self.fail(
                Problem::OutOfRange {
                    what,
                    value: v,
                    range: range.into(),
                },
                e.span,
            );
        }
        Some(v)
    }

    /// A whole number of at least one and at most `limit`.
    pub(super) fn count(&mut self, e: &ast::Expr, what: &'static str, limit: u64) -> Option<u64> {
        let v = self.constant(e, what, Dim::NONE)?;
        if v.fract() != 0.0 {
            return self.fail(Problem::NotInteger { what, value: v }, e.span);
        }
        if v < 1.0 {
            return self.fail(Problem::NotPositive { what, value: v }, e.span);
        }
        if v > limit as f64 {
            return self.fail(Problem::OverLimit { what, value: v, limit }, e.span);
        }
        Some(v as u64)
    }

    /// A 3-vector whose components have the given dimension (parameter expressions allowed).
    pub(super) fn vec3(&mut self, e: &ast::Expr, what: &'static str, dim: Dim) -> Option<[Expr; 3]> {
        match self.lower(e)? {
            Value::Vector(items) if items.len() == 3 => {
                let mut out = Vec::new();
                for (x, d) in items {
                    if !d.fits(dim) {
                        return self.fail(
                            Problem::UnitMismatch {
                                what,
                                expected: format!("{dim} in every component"),
                                hint: dim.hint(),
                                found: format!("{} in one", d.describe()),
                            },
                            e.span,
                        );
                    }
                    self.check_folded(&x, what, dim, e.span)?;
                    out.push(x);
                }
                let [a, b, c]: [Expr; 3] = out.try_into().ok()?;
                Some([a, b, c])
            }
            Value::Vector(items) => self.fail(
                Problem::TypeMismatch {
                    what,
                    expected: "a 3-vector `[x, y, z]`".into(),
                    found: format!("a {}-vector", items.len()),
                },
                e.span,
            ),
            Value::Scalar(..) => self.fail(
                Problem::TypeMismatch {
                    what,
                    expected: "a 3-vector `[x, y, z]`".into(),
                    found: "a number".into(),
                },
                e.span,
            ),
        }
    }

    /// A 3-vector known before the run.
    pub(super) fn const_vec3(&mut self, e: &ast::Expr, what: &'static str, dim: Dim) -> Option<[f64; 3]> {
        let v = self.vec3(e, what, dim)?;
        let mut out = [0.0; 3];
        for (slot, x) in out.iter_mut().zip(&v) {
            *slot = self.require_constant(x, what, e.span)?;
        }
        Some(out)
    }
}
