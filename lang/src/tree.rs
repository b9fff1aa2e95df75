//! The compiled task tree: the typed, serialisable program the interpreter runs. Every quantity is
//! in SI units (metres, radians, seconds); expressions over world parameters are kept as small
//! expression trees (`Expr`), everything else is a number. This type is a file format (RON and JSON):
//! change it deliberately.
//!
//! Its enums are deliberately not `#[non_exhaustive]`: the interpreter matches them exhaustively, so
//! a new shape, start or termination term is a compile error wherever it is not yet handled.

use serde::{Deserialize, Serialize};
use std::any::Any;
use std::sync::{Arc, OnceLock};

/// Index of a world parameter in `TaskTree::params`.
pub type ParamId = usize;
/// Index of a task in `TaskTree::tasks`.
pub type TaskId = usize;

/// A compiled hierarchy file: the uncertain world, the probe, the belief settings and the tasks.
/// Written with each parameter and task index beside its name (`crate::names`).
#[derive(Clone, Debug, PartialEq)]
pub struct TaskTree {
    /// The world's uncertain parameters, in declaration order (`ParamId` indexes them).
    pub params: Vec<Param>,
    /// The prior covariance (row-major, `params.len()` squared), from the standard deviations and
    /// the correlations.
    pub covariance: Vec<Vec<f64>>,
    /// The world's constraints (`where w > l + 1 cm`): the prior is truncated to where every one
    /// holds.
    pub constraints: Vec<Constraint>,
    /// The world's frames (`frame tray { .. }`), each after the frame it stands in.
    pub frames: Vec<Frame>,
    /// The world's shapes, built from the parameters.
    pub shapes: Vec<Shape>,
    /// The shapes that exist only where a discrete parameter has one value (`when kind == mug
    /// { .. }`); a shape named in none exists in every world.
    pub conditions: Vec<Condition>,
    /// The probe and its sensor.
    pub probe: Probe,
    /// How the belief is represented and updated.
    pub belief: BeliefSettings,
    /// Every task of the hierarchy (`TaskId` indexes them).
    pub tasks: Vec<Task>,
    /// The root task.
    pub root: TaskId,
}

/// The fields of [`TaskTree`] as serde writes and reads them; `TaskTree`'s own impls put its
/// names in scope around them.
#[derive(Serialize, Deserialize)]
#[serde(remote = "TaskTree")]
struct TreeFields {
    params: Vec<Param>,
    covariance: Vec<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    constraints: Vec<Constraint>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    frames: Vec<Frame>,
    shapes: Vec<Shape>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    conditions: Vec<Condition>,
    probe: Probe,
    belief: BeliefSettings,
    tasks: Vec<Task>,
    #[serde(with = "crate::names::task")]
    root: TaskId,
}

impl Serialize for TaskTree {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let _names = crate::names::WriteScope::enter(self.names());
        TreeFields::serialize(self, serializer)
    }
}

impl<'de> Deserialize<'de> for TaskTree {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<TaskTree, D::Error> {
        let names = crate::names::ReadScope::enter();
        let tree = TreeFields::deserialize(deserializer)?;
        names.check(&tree.names()).map_err(serde::de::Error::custom)?;
        Ok(tree)
    }
}

impl TaskTree {
    /// A value for parameter `index` as a person writes it (`--truth z=70cm`, Python's
    /// `truth={"z": "70 cm"}`): a number in SI units, or with a unit of the parameter's dimension
    /// (`m`, `cm`, `mm`, `deg`, `rad`), within the workspace bound. `Err` says what is wrong,
    /// to follow "value `TEXT` for `NAME`".
    ///
    /// A discrete parameter's value is one of its values' names (`--truth kind=mug`); the result
    /// is its index.
    pub fn parse_value(&self, index: usize, text: &str) -> Result<f64, String> {
        if let Some(p) = self.params.get(index).filter(|p| p.is_categorical()) {
            let text = text.trim();
            return p.category_index(text).map(|i| i as f64).ok_or_else(|| {
                let names: Vec<String> = p.categories.iter().map(|c| format!("`{}`", c.name)).collect();
                format!("is not one of its values ({})", names.join(", "))
            });
        }
        let words = |d: Dimension| match d {
            Dimension::Length => "a length (m, cm, mm)",
            Dimension::Angle => "an angle (deg, rad)",
            Dimension::Dimensionless => "a plain number",
        };
        let (value, unit) = parse_dimensioned(text).ok_or("is not a number (SI, or with m, cm, mm, deg, rad)")?;
        let dimension = self.params.get(index).map_or(Dimension::Dimensionless, |p| p.dimension);
        let name = self.params.get(index).map_or("", |p| p.name.as_str());
        if let Some(unit) = unit
            && unit != dimension
        {
            return Err(format!("is {}, but `{name}` is {}", words(unit), words(dimension)));
        }
        if value.abs() > MAX_COORDINATE {
            return Err(format!(
                "is beyond the workspace bound of {} (SI units)",
                MAX_COORDINATE
            ));
        }
        Ok(value)
    }
    /// Whether shape `index` exists in the world of `params`: it is under no `when`, or the
    /// discrete parameter has the value its `when` names.
    pub fn exists(&self, index: usize, params: &[f64]) -> bool {
        self.conditions
            .iter()
            .filter(|c| c.shape == index)
            .all(|c| params.get(c.param).is_some_and(|v| *v == c.value as f64))
    }

    /// The value of discrete parameter `param` in `params`, as an index into its values (`None`
    /// for a continuous parameter or a value that is not one of them).
    pub fn category(&self, param: ParamId, params: &[f64]) -> Option<usize> {
        let p = self.params.get(param)?;
        let v = *params.get(param)?;
        (v >= 0.0 && v.fract() == 0.0 && (v as usize) < p.categories.len()).then_some(v as usize)
    }

    /// The parameters the world of `params` reads: those of the shapes that exist in it and of the
    /// frames they stand in, and every discrete parameter a `when` reads. A parameter used only
    /// by solids under another value is not among them: its posterior there is its prior.
    pub fn params_in_world(&self, params: &[f64]) -> Vec<ParamId> {
        let mut used = vec![false; self.params.len()];
        let mut mark = |e: &Expr| {
            for i in e.params() {
                if let Some(u) = used.get_mut(i) {
                    *u = true;
                }
            }
        };
        for (index, shape) in self.shapes.iter().enumerate() {
            if !self.exists(index, params) {
                continue;
            }
            shape.exprs().into_iter().for_each(&mut mark);
            let mut frame = shape.frame();
            let mut steps = 0;
            while let Some(f) = frame.and_then(|i| self.frames.get(i)) {
                f.center.iter().for_each(&mut mark);
                f.rotation.exprs().into_iter().for_each(&mut mark);
                frame = f.parent;
                steps += 1;
                if steps > self.frames.len() {
                    break;
                }
            }
        }
        for c in &self.conditions {
            if let Some(u) = used.get_mut(c.param) {
                *u = true;
            }
        }
        (0..self.params.len()).filter(|&i| used[i]).collect()
    }

    /// Whether a shape is the same in every particle's world: it exists in every world, and its
    /// own fields and every frame it stands in are constants.
    pub fn is_fixed(&self, shape: &Shape) -> bool {
        if let Some(index) = self.shapes.iter().position(|s| std::ptr::eq(s, shape))
            && self.conditions.iter().any(|c| c.shape == index)
        {
            return false;
        }
        let mut frame = shape.frame();
        let mut steps = 0;
        while let Some(f) = frame.and_then(|i| self.frames.get(i)) {
            let fixed = |e: &Expr| e.as_const().is_some();
            if !(f.center.iter().all(fixed) && f.rotation.exprs().into_iter().all(fixed)) {
                return false;
            }
            frame = f.parent;
            steps += 1;
            if steps > self.frames.len() {
                return false;
            }
        }
        shape.is_fixed()
    }

    /// The first of the world's constraints that `params` violates.
    pub fn violated(&self, params: &[f64]) -> Option<&Constraint> {
        self.constraints.iter().find(|c| !c.holds(params))
    }

    /// Whether a truth meets the world's constraints; `Err` names the first it violates and the
    /// values it reads ("the truth (w=0.05, l=0.06) violates the world's constraint `where w > l`").
    /// A discrete parameter's value must be one of its values' indices.
    pub fn check_constraints(&self, truth: &[f64]) -> Result<(), String> {
        if let Some((i, p)) = self
            .params
            .iter()
            .enumerate()
            .find(|(i, p)| p.is_categorical() && self.category(*i, truth).is_none())
        {
            return Err(format!(
                "the truth gives the discrete parameter `{}` the value {}, not the index of one of its {} values",
                p.name,
                truth.get(i).copied().unwrap_or(f64::NAN),
                p.categories.len()
            ));
        }
        let Some(c) = self.violated(truth) else {
            return Ok(());
        };
        let values: Vec<String> = c
            .margin
            .params()
            .into_iter()
            .filter_map(|i| Some(format!("{}={}", self.params.get(i)?.name, truth.get(i)?)))
            .collect();
        Err(format!(
            "the truth ({}) violates the world's constraint `{}`",
            values.join(", "),
            c.text
        ))
    }

    /// Parameter `index`'s value in `params` as a person reads it: a discrete parameter's value
    /// by name, a number to four places otherwise.
    pub fn show_value(&self, index: usize, params: &[f64]) -> String {
        match self.category(index, params) {
            Some(k) if self.params[index].is_categorical() => self.params[index].categories[k].name.clone(),
            _ => params.get(index).map_or_else(String::new, |v| format!("{v:.4}")),
        }
    }

    /// The parameter and task names, for writing and checking the indices beside them.
    fn names(&self) -> crate::names::Names {
        crate::names::Names {
            params: self.params.iter().map(|p| p.name.clone()).collect(),
            tasks: self.tasks.iter().map(|t| t.name.clone()).collect(),
        }
    }
}

/// The physical dimension of a world parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Dimension {
    /// A plain number.
    Dimensionless,
    /// Metres.
    Length,
    /// Radians.
    Angle,
}

/// One uncertain world parameter and its prior: a truncated normal, or a uniform.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Param {
    /// The name the file gives it.
    pub name: String,
    /// Its `///` documentation comment.
    pub doc: Option<String>,
    /// Its dimension.
    pub dimension: Dimension,
    /// The prior mean (SI units).
    pub mean: f64,
    /// The prior standard deviation (SI units).
    pub std: f64,
    /// Truncation bounds `(low, high)`.
    pub bounds: Option<(f64, f64)>,
    /// A uniform prior over `bounds` (`uniform(LOW, HIGH)`): `mean` and `std` are its own, and it
    /// is correlated with nothing.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub uniform: bool,
    /// A discrete parameter's values (`categorical(mug = 0.5, can = 0.5)`), empty for a
    /// continuous one. Its value in a parameter vector is the index of one of them; `mean` and
    /// `std` are the index's under the prior, `bounds` `(0, K - 1)`, and it is correlated with
    /// nothing.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub categories: Vec<Category>,
}

impl Param {
    /// Whether it is a discrete parameter (`categorical(..)`).
    pub fn is_categorical(&self) -> bool {
        !self.categories.is_empty()
    }

    /// The index of the value named `name`.
    pub fn category_index(&self, name: &str) -> Option<usize> {
        self.categories.iter().position(|c| c.name == name)
    }
}

/// A value of a discrete parameter (`categorical(mug = 0.5, ..)`) and its prior probability.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Category {
    /// The value's name.
    pub name: String,
    /// Its prior probability, in (0, 1]; a parameter's add up to one.
    pub probability: f64,
}

/// A shape that exists only where a discrete parameter has one value: `when kind == mug { .. }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Condition {
    /// The index of the shape in `TaskTree::shapes`.
    pub shape: usize,
    /// The discrete parameter.
    #[serde(with = "crate::names::param")]
    pub param: ParamId,
    /// The index of the value in the parameter's `categories`.
    pub value: usize,
}

/// How many flat segments make a cylinder container's side wall (`cylinder cup { .. wall 3 mm }`):
/// their outer faces touch the circle of its radius, so its outer surface is within
/// `1 / cos(pi / 24) - 1` (0.86 %) of the radius outside the true cylinder's.
pub const CYLINDER_WALL_SEGMENTS: usize = 24;

/// Index of a frame in `TaskTree::frames`.
pub type FrameId = usize;

/// A frame of the world (`frame tray { center [x, y, 0.76 m] roll a }`): a pose that solids and
/// frames stand in, their centres and angles given in its coordinates. Its own `center` and
/// angles are in the coordinates of `parent`, or of the world.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// The name the file gives it.
    pub name: String,
    /// Its `///` documentation comment.
    pub doc: Option<String>,
    /// Its origin (m).
    pub center: VecExpr,
    /// Its orientation.
    pub rotation: Orientation,
    /// The frame it stands in, always earlier in `TaskTree::frames`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parent: Option<FrameId>,
}

/// A constraint between the parameters (`where w > l + 1 cm`): it holds where `margin` is
/// positive (or zero, when `strict` is false).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Constraint {
    /// As the file writes it, on one line: `where w > l + 1 cm`.
    pub text: String,
    /// The larger side minus the smaller (SI units).
    pub margin: Expr,
    /// `>` or `<` rather than `>=` or `<=`.
    pub strict: bool,
    /// Where it is in the source (byte offsets), for diagnostics found after compiling.
    pub at: (usize, usize),
}

impl Constraint {
    /// Whether it holds for one assignment of the parameters (a NaN margin does not).
    #[inline]
    pub fn holds(&self, params: &[f64]) -> bool {
        let m = self.margin.eval(params);
        if self.strict { m > 0.0 } else { m >= 0.0 }
    }
}

/// An expression over world parameters, evaluated per particle. In files (RON, JSON) it is written
/// flat, as its postfix [`Token`]s (`[Param(0), Const(0.02), Sub]` for `z - 2 cm`), so that no
/// reader's recursion limit is reached by an expression the language allows; a file's expression
/// has at most [`MAX_EXPR_TOKENS`] tokens.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number (SI units).
    Const(f64),
    /// A world parameter's value.
    Param(ParamId),
    /// `-a`.
    Neg(Box<Expr>),
    /// `a + b`.
    Add(Box<Expr>, Box<Expr>),
    /// `a - b`.
    Sub(Box<Expr>, Box<Expr>),
    /// `a * b`.
    Mul(Box<Expr>, Box<Expr>),
    /// `a / b`.
    Div(Box<Expr>, Box<Expr>),
    /// `min(a, b)`.
    Min(Box<Expr>, Box<Expr>),
    /// `max(a, b)`.
    Max(Box<Expr>, Box<Expr>),
    /// `abs(a)`.
    Abs(Box<Expr>),
    /// `sqrt(a)`.
    Sqrt(Box<Expr>),
    /// `sin(a)`, `a` in radians.
    Sin(Box<Expr>),
    /// `cos(a)`, `a` in radians.
    Cos(Box<Expr>),
}

impl Expr {
    /// The value of the expression for one assignment of the parameters.
    #[inline]
    pub fn eval(&self, params: &[f64]) -> f64 {
        // The leaves where the caller is (most of a world's fields are a constant or a
        // parameter); the walk of a larger expression out of line.
        match self {
            Expr::Const(c) => *c,
            Expr::Param(i) => params.get(*i).copied().unwrap_or(f64::NAN),
            _ => self.eval_tree(params),
        }
    }

    #[inline(never)]
    fn eval_tree(&self, params: &[f64]) -> f64 {
        match self {
            Expr::Const(c) => *c,
            Expr::Param(i) => params.get(*i).copied().unwrap_or(f64::NAN),
            Expr::Neg(a) => -a.eval(params),
            Expr::Add(a, b) => a.eval(params) + b.eval(params),
            Expr::Sub(a, b) => a.eval(params) - b.eval(params),
            Expr::Mul(a, b) => a.eval(params) * b.eval(params),
            Expr::Div(a, b) => a.eval(params) / b.eval(params),
            Expr::Min(a, b) => a.eval(params).min(b.eval(params)),
            Expr::Max(a, b) => a.eval(params).max(b.eval(params)),
            Expr::Abs(a) => a.eval(params).abs(),
            Expr::Sqrt(a) => a.eval(params).sqrt(),
            Expr::Sin(a) => a.eval(params).sin(),
            Expr::Cos(a) => a.eval(params).cos(),
        }
    }

    /// The parameters the expression reads, each once, in the order it first reads them.
    pub fn params(&self) -> Vec<ParamId> {
        // The postfix form reads the operands left to right, as a recursive walk does.
        let mut out = Vec::new();
        for token in self.to_postfix() {
            if let Token::Param(i) = token
                && !out.contains(&i)
            {
                out.push(i);
            }
        }
        out
    }

    /// The constant 0.
    pub fn zero() -> Expr {
        Expr::Const(0.0)
    }

    /// The constant value, if the expression does not depend on any parameter.
    pub fn as_const(&self) -> Option<f64> {
        match self {
            Expr::Const(c) => Some(*c),
            _ => None,
        }
    }
}

/// The largest magnitude of a quantity with a unit (SI: m, rad, s, m/s) and of a prior's mean and
/// standard deviation: a workspace bound of a thousand kilometres, far beyond any robot, which
/// keeps every square, sum and distance the engine computes finite. Backends' positions are held
/// to it too.
pub const MAX_COORDINATE: f64 = 1e6;

/// The most tokens an expression read from a file may have: far above what the language's
/// limits let the compiler produce (256 operators), and small enough that evaluating and dropping
/// the tree it builds stays well within a thread's stack.
pub const MAX_EXPR_TOKENS: usize = 4096;

/// One step of an expression in postfix order: a value pushed, or an operation on the values
/// before it. How [`Expr`] is written to files.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Token {
    /// Push a number.
    Const(f64),
    /// Push a parameter's value.
    Param(#[serde(with = "crate::names::param")] ParamId),
    /// Negate the top value.
    Neg,
    /// Add the top two values.
    Add,
    /// Subtract the top value from the one below it.
    Sub,
    /// Multiply the top two values.
    Mul,
    /// Divide the value below the top by the top.
    Div,
    /// The smaller of the top two values.
    Min,
    /// The larger of the top two values.
    Max,
    /// The absolute value of the top value.
    Abs,
    /// The square root of the top value.
    Sqrt,
    /// The sine of the top value.
    Sin,
    /// The cosine of the top value.
    Cos,
}

impl Expr {
    /// How many postfix tokens the expression is written as, counted up to `cap`: a result of
    /// `cap` means "at least `cap`", and measuring costs at most `cap` steps however large the
    /// expression is.
    pub fn tokens_up_to(&self, cap: usize) -> usize {
        let mut count = 0;
        let mut stack = vec![self];
        while let Some(e) = stack.pop() {
            if count >= cap {
                return cap;
            }
            count += 1;
            match e {
                Expr::Const(_) | Expr::Param(_) => {}
                Expr::Neg(a) | Expr::Abs(a) | Expr::Sqrt(a) | Expr::Sin(a) | Expr::Cos(a) => stack.push(a),
                Expr::Add(a, b)
                | Expr::Sub(a, b)
                | Expr::Mul(a, b)
                | Expr::Div(a, b)
                | Expr::Min(a, b)
                | Expr::Max(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
            }
        }
        count.min(cap)
    }

    /// The expression in postfix order.
    pub fn to_postfix(&self) -> Vec<Token> {
        fn walk(e: &Expr, out: &mut Vec<Token>) {
            let binary = |a: &Expr, b: &Expr, token: Token, out: &mut Vec<Token>| {
                walk(a, out);
                walk(b, out);
                out.push(token);
            };
            match e {
                Expr::Const(c) => out.push(Token::Const(*c)),
                Expr::Param(i) => out.push(Token::Param(*i)),
                Expr::Add(a, b) => binary(a, b, Token::Add, out),
                Expr::Sub(a, b) => binary(a, b, Token::Sub, out),
                Expr::Mul(a, b) => binary(a, b, Token::Mul, out),
                Expr::Div(a, b) => binary(a, b, Token::Div, out),
                Expr::Min(a, b) => binary(a, b, Token::Min, out),
                Expr::Max(a, b) => binary(a, b, Token::Max, out),
                Expr::Neg(a) | Expr::Abs(a) | Expr::Sqrt(a) | Expr::Sin(a) | Expr::Cos(a) => {
                    walk(a, out);
                    out.push(match e {
                        Expr::Neg(_) => Token::Neg,
                        Expr::Abs(_) => Token::Abs,
                        Expr::Sqrt(_) => Token::Sqrt,
                        Expr::Sin(_) => Token::Sin,
                        _ => Token::Cos,
                    });
                }
            }
        }
        let mut out = Vec::new();
        walk(self, &mut out);
        out
    }

    /// The expression of a postfix sequence, or why the sequence is not one (an operation short of
    /// operands, values left over, too many tokens).
    pub fn from_postfix(tokens: &[Token]) -> Result<Expr, String> {
        if tokens.len() > MAX_EXPR_TOKENS {
            return Err(format!(
                "an expression of {} tokens, over the limit of {MAX_EXPR_TOKENS}",
                tokens.len()
            ));
        }
        let mut stack: Vec<Expr> = Vec::new();
        for (k, token) in tokens.iter().enumerate() {
            let short = || format!("token {} (`{token:?}`) lacks an operand", k + 1);
            let unary = |stack: &mut Vec<Expr>, make: fn(Box<Expr>) -> Expr| -> Result<(), String> {
                let a = stack.pop().ok_or_else(short)?;
                stack.push(make(Box::new(a)));
                Ok(())
            };
            let binary = |stack: &mut Vec<Expr>, make: fn(Box<Expr>, Box<Expr>) -> Expr| -> Result<(), String> {
                let b = stack.pop().ok_or_else(short)?;
                let a = stack.pop().ok_or_else(short)?;
                stack.push(make(Box::new(a), Box::new(b)));
                Ok(())
            };
            match *token {
                Token::Const(c) => stack.push(Expr::Const(c)),
                Token::Param(i) => stack.push(Expr::Param(i)),
                Token::Neg => unary(&mut stack, Expr::Neg)?,
                Token::Abs => unary(&mut stack, Expr::Abs)?,
                Token::Sqrt => unary(&mut stack, Expr::Sqrt)?,
                Token::Sin => unary(&mut stack, Expr::Sin)?,
                Token::Cos => unary(&mut stack, Expr::Cos)?,
                Token::Add => binary(&mut stack, Expr::Add)?,
                Token::Sub => binary(&mut stack, Expr::Sub)?,
                Token::Mul => binary(&mut stack, Expr::Mul)?,
                Token::Div => binary(&mut stack, Expr::Div)?,
                Token::Min => binary(&mut stack, Expr::Min)?,
                Token::Max => binary(&mut stack, Expr::Max)?,
            }
        }
        match (stack.pop(), stack.is_empty()) {
            (Some(e), true) => Ok(e),
            (None, _) => Err("an empty expression".into()),
            (Some(_), false) => Err(format!("an expression that leaves {} values", stack.len() + 1)),
        }
    }
}

impl Serialize for Expr {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.to_postfix().serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for Expr {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Expr, D::Error> {
        struct Tokens;
        impl<'de> serde::de::Visitor<'de> for Tokens {
            type Value = Vec<Token>;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                write!(f, "an expression as a list of at most {MAX_EXPR_TOKENS} postfix tokens")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<Token>, A::Error> {
                let mut tokens = Vec::new();
                while let Some(token) = seq.next_element()? {
                    if tokens.len() == MAX_EXPR_TOKENS {
                        return Err(serde::de::Error::custom(format!(
                            "an expression of more than {MAX_EXPR_TOKENS} tokens"
                        )));
                    }
                    tokens.push(token);
                }
                Ok(tokens)
            }
        }
        let tokens = deserializer.deserialize_seq(Tokens)?;
        Expr::from_postfix(&tokens).map_err(serde::de::Error::custom)
    }
}

/// A 3-vector of expressions.
pub type VecExpr = [Expr; 3];

/// The value of a vector expression for one assignment of the parameters.
#[inline]
pub fn eval_vec(v: &VecExpr, params: &[f64]) -> [f64; 3] {
    [v[0].eval(params), v[1].eval(params), v[2].eval(params)]
}

/// The orientation of a solid about its centre: intrinsic z-y'-x'' angles (rad), the rotation
/// `R = Rz(yaw) Ry(pitch) Rx(roll)` taking the solid's own frame to the world's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Orientation {
    /// The rotation about the solid's x axis, applied first (rad).
    pub roll: Expr,
    /// The rotation about its y axis (rad).
    pub pitch: Expr,
    /// The rotation about the vertical, applied last (rad).
    pub yaw: Expr,
}

impl Orientation {
    fn exprs(&self) -> [&Expr; 3] {
        [&self.roll, &self.pitch, &self.yaw]
    }

    /// The three angles' expressions.
    pub fn exprs_ref(&self) -> [&Expr; 3] {
        self.exprs()
    }

    /// The three angles' expressions, to rewrite (`edit.rs`).
    pub(crate) fn exprs_mut(&mut self) -> [&mut Expr; 3] {
        [&mut self.roll, &mut self.pitch, &mut self.yaw]
    }

    /// No rotation.
    pub fn upright() -> Orientation {
        Orientation {
            roll: Expr::Const(0.0),
            pitch: Expr::Const(0.0),
            yaw: Expr::Const(0.0),
        }
    }

    /// Whether the solid may tilt: `roll` or `pitch` is not the constant 0 (a solid that only
    /// yaws keeps its top faces horizontal).
    pub fn tilts(&self) -> bool {
        !matches!((&self.roll, &self.pitch), (Expr::Const(r), Expr::Const(p)) if *r == 0.0 && *p == 0.0)
    }

    /// The three angles for one assignment of the parameters.
    #[inline]
    pub fn eval(&self, params: &[f64]) -> [f64; 3] {
        [self.roll.eval(params), self.pitch.eval(params), self.yaw.eval(params)]
    }
}

/// A shape of the world, its geometry given by expressions over the parameters. A solid's `center`
/// is the origin of its own frame, which `rotation` turns about it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Shape {
    /// A box with its centre and full extents along its own axes.
    Box {
        /// The name the file gives it.
        name: String,
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The centre (m).
        center: VecExpr,
        /// The full extents along its own axes (m).
        size: VecExpr,
        /// Its orientation.
        rotation: Orientation,
        /// A container open at its top (its own +z face): walls and a bottom of this thickness (m).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        wall: Option<Expr>,
        /// The frame it stands in: its centre and angles are in the frame's coordinates.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        frame: Option<FrameId>,
    },
    /// A capped cylinder whose axis is its own z axis, centred on `center`.
    Cylinder {
        /// The name the file gives it.
        name: String,
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The centre of its axis (m).
        center: VecExpr,
        /// The radius (m).
        radius: Expr,
        /// The full height along its axis (m).
        height: Expr,
        /// Its orientation.
        rotation: Orientation,
        /// A container open at its top (its own +z face): a side wall and a bottom of this
        /// thickness (m).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        wall: Option<Expr>,
        /// The frame it stands in: its centre and angles are in the frame's coordinates.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        frame: Option<FrameId>,
    },
    /// A capsule: the points within `radius` of a segment of `length` along its own z axis,
    /// centred on `center` (a cylinder with a hemisphere on each end).
    Capsule {
        /// The name the file gives it.
        name: String,
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The centre of its axis (m).
        center: VecExpr,
        /// The radius of its side and caps (m).
        radius: Expr,
        /// The distance between its caps' centres (m).
        length: Expr,
        /// Its orientation.
        rotation: Orientation,
        /// The frame it stands in: its centre and angles are in the frame's coordinates.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        frame: Option<FrameId>,
    },
    /// A sphere.
    Sphere {
        /// The name the file gives it.
        name: String,
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The centre (m).
        center: VecExpr,
        /// The radius (m).
        radius: Expr,
        /// The frame it stands in: its centre and angles are in the frame's coordinates.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        frame: Option<FrameId>,
    },
    /// The convex hull of points given in the solid's own frame.
    Convex {
        /// The name the file gives it.
        name: String,
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// Where the frame's origin is in the world (m).
        center: VecExpr,
        /// The points, in the solid's frame (m); at least four, not all in one plane.
        points: Vec<VecExpr>,
        /// Its orientation.
        rotation: Orientation,
        /// The frame it stands in: its centre and angles are in the frame's coordinates.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        frame: Option<FrameId>,
    },
    /// A triangle mesh read from a file (OBJ or STL), in the solid's own frame, scaled.
    Mesh {
        /// The name the file gives it.
        name: String,
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The mesh file.
        file: Asset,
        /// A uniform scale of the file's coordinates (the file's unit in metres: 0.001 for mm).
        scale: Expr,
        /// Where the mesh's origin is in the world (m).
        center: VecExpr,
        /// Its orientation.
        rotation: Orientation,
        /// The frame it stands in: its centre and angles are in the frame's coordinates.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        frame: Option<FrameId>,
    },
    /// The ground plane `z = height`, infinite and below everything.
    Floor {
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The plane's height (m).
        height: Expr,
    },
}

impl Shape {
    /// Whether every field of the shape is a constant: it is the same in every particle's world.
    pub fn is_fixed(&self) -> bool {
        self.exprs().into_iter().all(|e| e.as_const().is_some())
    }

    /// Every expression of the shape's own fields (not of the frame it stands in).
    pub fn exprs(&self) -> Vec<&Expr> {
        let mut out: Vec<&Expr> = Vec::new();
        match self {
            Shape::Box {
                center,
                size,
                rotation,
                wall,
                ..
            } => {
                out.extend(center.iter().chain(size.iter()).chain(rotation.exprs()));
                out.extend(wall);
            }
            Shape::Cylinder {
                center,
                radius,
                height,
                rotation,
                wall,
                ..
            } => {
                out.extend(center.iter().chain([radius, height]).chain(rotation.exprs()));
                out.extend(wall);
            }
            Shape::Capsule {
                center,
                radius,
                length,
                rotation,
                ..
            } => out.extend(center.iter().chain([radius, length]).chain(rotation.exprs())),
            Shape::Sphere { center, radius, .. } => out.extend(center.iter().chain([radius])),
            Shape::Convex {
                center,
                points,
                rotation,
                ..
            } => out.extend(center.iter().chain(points.iter().flatten()).chain(rotation.exprs())),
            Shape::Mesh {
                scale,
                center,
                rotation,
                ..
            } => out.extend([scale].into_iter().chain(center.iter()).chain(rotation.exprs())),
            Shape::Floor { height, .. } => out.push(height),
        }
        out
    }
}

/// A file a shape refers to, as the `.hier` file writes it. The front end never reads it: a
/// loader (the command line, or `seqasub::mesh::load_assets`) reads it and attaches the triangles.
/// Two assets are equal when the file writes the same path at the same place, loaded or not (a
/// tree read back from a log has no triangles); a run log holds the files' contents to the hashes
/// in its header instead.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Asset {
    /// The path as written, relative to the `.hier` file's directory, with `/` separators.
    pub path: String,
    /// Where the quoted path is in the source (byte offsets), for diagnostics about the file.
    pub at: (usize, usize),
    /// The triangles, once a loader has read the file (never serialised).
    #[serde(skip)]
    pub mesh: Option<Arc<MeshData>>,
}

impl PartialEq for Asset {
    fn eq(&self, other: &Asset) -> bool {
        self.path == other.path && self.at == other.at
    }
}

/// A loaded triangle mesh: vertices, triangles (indices into them) and the file's hash.
pub struct MeshData {
    /// The vertices, in the file's coordinates.
    pub vertices: Vec<[f64; 3]>,
    /// The triangles, as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
    /// A hash of the file's bytes (what a run log records and a replay checks).
    pub hash: String,
    /// What the engine derives from the mesh once (its bounding-volume hierarchy).
    derived: OnceLock<Arc<dyn Any + Send + Sync>>,
}

impl MeshData {
    /// A mesh of these vertices and triangles, from a file with this hash.
    pub fn new(vertices: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>, hash: String) -> MeshData {
        MeshData {
            vertices,
            triangles,
            hash,
            derived: OnceLock::new(),
        }
    }

    /// What `make` derives from this mesh, made once and shared by every later caller (the
    /// engine keeps its BVH here; `None` if a value of another type was stored first).
    pub fn derived<T: Any + Send + Sync>(&self, make: impl FnOnce(&MeshData) -> T) -> Option<Arc<T>> {
        let value = self.derived.get_or_init(|| Arc::new(make(self)));
        Arc::clone(value).downcast::<T>().ok()
    }
}

impl PartialEq for MeshData {
    fn eq(&self, other: &MeshData) -> bool {
        self.hash == other.hash && self.vertices == other.vertices && self.triangles == other.triangles
    }
}

impl std::fmt::Debug for MeshData {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MeshData")
            .field("vertices", &self.vertices.len())
            .field("triangles", &self.triangles.len())
            .field("hash", &self.hash)
            .finish()
    }
}

impl Shape {
    /// The name the file gives the shape (`None` for the floor).
    pub fn name(&self) -> Option<&str> {
        match self {
            Shape::Box { name, .. }
            | Shape::Cylinder { name, .. }
            | Shape::Capsule { name, .. }
            | Shape::Sphere { name, .. }
            | Shape::Convex { name, .. }
            | Shape::Mesh { name, .. } => Some(name),
            Shape::Floor { .. } => None,
        }
    }

    /// The frame the shape stands in (`None` for the world's, and for the floor).
    pub fn frame(&self) -> Option<FrameId> {
        match self {
            Shape::Box { frame, .. }
            | Shape::Cylinder { frame, .. }
            | Shape::Capsule { frame, .. }
            | Shape::Sphere { frame, .. }
            | Shape::Convex { frame, .. }
            | Shape::Mesh { frame, .. } => *frame,
            Shape::Floor { .. } => None,
        }
    }

    /// The shape standing in `frame` (the floor stands in none).
    pub fn in_frame(mut self, within: Option<FrameId>) -> Shape {
        match &mut self {
            Shape::Box { frame, .. }
            | Shape::Cylinder { frame, .. }
            | Shape::Capsule { frame, .. }
            | Shape::Sphere { frame, .. }
            | Shape::Convex { frame, .. }
            | Shape::Mesh { frame, .. } => *frame = within,
            Shape::Floor { .. } => {}
        }
        self
    }

    /// Whether the shape is a solid object (not the floor).
    pub fn is_solid(&self) -> bool {
        !matches!(self, Shape::Floor { .. })
    }
}

/// The probe: a ball on the robot, its sensor and where it starts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Probe {
    /// Radius of the probe ball (m).
    pub radius: f64,
    /// Standard deviation of the distance observation (m).
    pub noise: f64,
    /// Probability that the guard misfires: an event where none should be, or none where one should.
    pub miss: f64,
    /// How far the ball presses into a surface it slides on (m): it keeps touching an edge until
    /// its centre is `release_reach` past it (0: the release fires as the centre crosses the edge).
    #[serde(default)]
    pub press: f64,
    /// Added to every release's distance, past the loss of support (m; may depend on the
    /// parameters, which calibrates it).
    #[serde(default = "Expr::zero")]
    pub release_offset: Expr,
    /// Added to every contact's distance (m; may depend on the parameters).
    #[serde(default = "Expr::zero")]
    pub contact_offset: Expr,
    /// Where the probe's centre starts (m).
    pub home: [f64; 3],
    /// Default speed of motions (m/s).
    pub speed: f64,
    /// How far a transfer keeps the ball from every solid, and a touch's start must lie from
    /// them, in the worlds that hold nearly all the belief's weight (m).
    #[serde(default = "Probe::default_clearance")]
    pub clearance: f64,
}

impl Probe {
    /// The clearance when a file gives none: 1 cm.
    pub const DEFAULT_CLEARANCE: f64 = 0.01;

    fn default_clearance() -> f64 {
        Probe::DEFAULT_CLEARANCE
    }

    /// How far past an edge a ball pressed `press` into the surface still touches it:
    /// sqrt(r^2 - (r - press)^2).
    pub fn release_reach(&self) -> f64 {
        let r = self.radius;
        (r * r - (r - self.press) * (r - self.press)).max(0.0).sqrt()
    }
}

/// How the belief is represented and updated.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BeliefSettings {
    /// How many particles (weighted hypotheses) the belief keeps.
    pub particles: usize,
    /// Resample when the effective sample size falls below this fraction of the particle count.
    pub resample_ess: f64,
    /// Regularisation: the jitter after resampling is drawn from `jitter^2` times the weighted covariance.
    pub jitter: f64,
    /// The file's seed, used when the command line gives none.
    pub seed: Option<u64>,
}

/// One task of the hierarchy: a lower-level task executes guarded motions, a higher-level one
/// chooses among its children.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Task {
    /// The name the file gives it.
    pub name: String,
    /// Its `///` documentation comment.
    pub doc: Option<String>,
    /// The parameters this task localises (for a higher-level task without `localizes`, the union of
    /// its children's).
    #[serde(with = "crate::names::params")]
    pub localizes: Vec<ParamId>,
    /// The task ends when any of these holds.
    pub until: Vec<Termination>,
    /// How its actions (or, for a higher-level task, the task itself) are charged.
    pub cost: CostModel,
    /// Lower or higher level, with what each needs.
    pub kind: TaskKind,
}

/// What a task does.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TaskKind {
    /// A task that chooses among its children.
    Higher {
        /// The child tasks.
        #[serde(with = "crate::names::tasks")]
        children: Vec<TaskId>,
        /// How a child is chosen.
        select: Selection,
        /// For each child (same order as `children`), the indices into `children` of the siblings
        /// that must have succeeded before it is eligible (from anchored starts).
        requires: Vec<Vec<usize>>,
        /// For each child, the siblings that must have ended (run, whether or not they
        /// succeeded) before it is eligible (from `after`); empty when no child waits so.
        #[serde(default, skip_serializing_if = "no_waits")]
        after: Vec<Vec<usize>>,
        /// Where to go when the task is done (the root's goal ends the run).
        goal: Option<VecExpr>,
    },
    /// A task that executes guarded motions drawn from its samplers.
    Lower {
        /// How its candidate actions are drawn: the union of every sampler's, in order (one
        /// `actions N { .. }` block each).
        samplers: Vec<Sampler>,
        /// Where to go when the task is done (the root's goal ends the run).
        goal: Option<VecExpr>,
    },
}

/// Whether no child waits for another to end (`TaskKind::Higher::after`).
fn no_waits(after: &[Vec<usize>]) -> bool {
    after.iter().all(Vec::is_empty)
}

impl Task {
    /// The smallest `budget` term, if any.
    pub fn budget(&self) -> Option<usize> {
        self.until
            .iter()
            .filter_map(|u| {
                if let Termination::Budget(b) = u {
                    Some(*b as usize)
                } else {
                    None
                }
            })
            .min()
    }

    /// Whether any term is a localisation threshold (`std`, `entropy`, `p`).
    pub fn has_localisation(&self) -> bool {
        self.until.iter().any(Termination::is_localisation)
    }

    /// The samplers of a lower-level task (none for a higher-level one).
    pub fn samplers(&self) -> &[Sampler] {
        match &self.kind {
            TaskKind::Lower { samplers, .. } => samplers,
            TaskKind::Higher { .. } => &[],
        }
    }

    /// How many candidate actions a lower-level task draws when it starts (all its samplers').
    pub fn candidate_count(&self) -> usize {
        self.samplers().iter().map(|s| s.count).sum()
    }

    /// The tasks whose contact points this task's samplers read (`T.contact`), without repeats.
    pub fn anchors(&self) -> Vec<TaskId> {
        let mut out = Vec::new();
        for sampler in self.samplers() {
            for known in &sampler.known {
                if let Known::Contact { task, .. } = known
                    && !out.contains(task)
                {
                    out.push(*task);
                }
            }
        }
        out
    }

    /// The task's goal, if it has one.
    pub fn goal(&self) -> Option<&VecExpr> {
        match &self.kind {
            TaskKind::Higher { goal, .. } | TaskKind::Lower { goal, .. } => goal.as_ref(),
        }
    }
}

/// How a higher-level task chooses among its children.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Selection {
    /// Eq. 15: the child with the largest expected gain over expected cost.
    Greedy,
    /// Section III-C.1: value iteration over which children have succeeded.
    Pomdp {
        /// The planning horizon (decisions).
        horizon: u32,
        /// The convergence threshold of value iteration, if given.
        epsilon: Option<f64>,
    },
}

/// One term of a task's `until`: the task ends when any term holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Termination {
    /// Every listed parameter's standard deviation is below `below`.
    Std {
        /// The parameters.
        #[serde(with = "crate::names::params")]
        params: Vec<ParamId>,
        /// The threshold (SI units).
        below: f64,
    },
    /// The standard deviation of an expression of the parameters is below `below`:
    /// `std(z + h / 2) < 2 mm`.
    StdOf {
        /// The expression as the file writes it, for messages.
        text: String,
        /// The expression.
        expr: Expr,
        /// Its dimension (a length, an angle or a plain number).
        dimension: Dimension,
        /// The threshold (SI units).
        below: f64,
    },
    /// The Gaussian entropy of the listed parameters is below `below` (nats).
    Entropy {
        /// The parameters.
        #[serde(with = "crate::names::params")]
        params: Vec<ParamId>,
        /// The threshold (nats).
        below: f64,
    },
    /// The posterior mass within `tolerance` of the estimate (in every listed parameter) exceeds `above`.
    Mass {
        /// The parameters.
        #[serde(with = "crate::names::params")]
        params: Vec<ParamId>,
        /// The half-width around the estimate (SI units).
        tolerance: f64,
        /// The mass to exceed, in (0, 1).
        above: f64,
    },
    /// At most this many actions.
    /// The most probable value of a discrete parameter has a probability above `above`:
    /// `prob(kind) > 0.95`.
    Mode {
        /// The discrete parameter.
        #[serde(with = "crate::names::param")]
        param: ParamId,
        /// The probability to exceed, in (0, 1).
        above: f64,
    },
    /// At most this many actions.
    Budget(u32),
    /// The best remaining action gains less than this (nats).
    Gain(f64),
    /// Every one of these localisation terms holds (`a and b`).
    All(Vec<Termination>),
    /// One of these localisation terms holds (`(a or b)` inside an `and`).
    Any(Vec<Termination>),
}

impl Termination {
    /// Whether meeting this term means the task localised its parameters.
    pub fn is_localisation(&self) -> bool {
        matches!(
            self,
            Termination::Std { .. }
                | Termination::StdOf { .. }
                | Termination::Entropy { .. }
                | Termination::Mode { .. }
                | Termination::Mass { .. }
                | Termination::All(_)
                | Termination::Any(_)
        )
    }

    /// The simple terms of this one, itself if it is one, in order (an `and` or a group's).
    pub fn leaves(&self) -> Vec<&Termination> {
        match self {
            Termination::All(terms) | Termination::Any(terms) => terms.iter().flat_map(Termination::leaves).collect(),
            other => vec![other],
        }
    }

    /// This term and the terms inside it that are not groups, to rewrite.
    pub fn leaves_mut(&mut self) -> Vec<&mut Termination> {
        match self {
            Termination::All(terms) | Termination::Any(terms) => {
                terms.iter_mut().flat_map(Termination::leaves_mut).collect()
            }
            other => vec![other],
        }
    }

    /// The parameter lists of this term and the terms inside it.
    pub fn params_mut(&mut self) -> Vec<&mut Vec<ParamId>> {
        match self {
            Termination::Std { params, .. }
            | Termination::Entropy { params, .. }
            | Termination::Mass { params, .. } => {
                vec![params]
            }
            Termination::StdOf { .. } | Termination::Mode { .. } | Termination::Budget(_) | Termination::Gain(_) => {
                Vec::new()
            }
            Termination::All(terms) | Termination::Any(terms) => {
                terms.iter_mut().flat_map(Termination::params_mut).collect()
            }
        }
    }

    /// The spread this simple term asks of one parameter, if it measures it: a `std` term's
    /// threshold, half a `p(.. +- tol)` term's tolerance; for `std(EXPR)` over `k` parameters,
    /// the threshold shared evenly among them, `below / (sqrt(k) |d EXPR / d param|)`, the slope
    /// taken at `at` (the prior means: the expression's linear part there).
    pub fn target_spread(&self, param: ParamId, at: &[f64]) -> Option<f64> {
        match self {
            Termination::Std { params, below } if params.contains(&param) => Some(*below),
            Termination::Mass { params, tolerance, .. } if params.contains(&param) => Some(tolerance / 2.0),
            Termination::StdOf { expr, below, .. } => {
                let params = expr.params();
                if !params.contains(&param) {
                    return None;
                }
                let mut point = at.to_vec();
                let x = *point.get(param)?;
                let h = 1e-6 * x.abs().max(1e-3);
                point[param] = x + h;
                let up = expr.eval(&point);
                point[param] = x - h;
                let down = expr.eval(&point);
                let slope = ((up - down) / (2.0 * h)).abs();
                let target = below / ((params.len() as f64).sqrt() * slope);
                (target.is_finite() && target > 0.0).then_some(target)
            }
            _ => None,
        }
    }

    /// The expressions of this term and the terms inside it (`std(EXPR)`'s).
    pub fn exprs_mut(&mut self) -> Vec<&mut Expr> {
        match self {
            Termination::StdOf { expr, .. } => vec![expr],
            Termination::All(terms) | Termination::Any(terms) => {
                terms.iter_mut().flat_map(Termination::exprs_mut).collect()
            }
            _ => Vec::new(),
        }
    }

    /// The parameters this term measures: its list, or those its expression reads, in order.
    pub fn measured(&self) -> Vec<ParamId> {
        match self {
            Termination::Std { params, .. }
            | Termination::Entropy { params, .. }
            | Termination::Mass { params, .. } => params.clone(),
            Termination::StdOf { expr, .. } => expr.params(),
            Termination::Mode { param, .. } => vec![*param],
            Termination::Budget(_) | Termination::Gain(_) => Vec::new(),
            Termination::All(terms) | Termination::Any(terms) => {
                let mut out: Vec<ParamId> = Vec::new();
                for p in terms.iter().flat_map(Termination::measured) {
                    if !out.contains(&p) {
                        out.push(p);
                    }
                }
                out
            }
        }
    }
}

/// How an action, or a task as a whole, is charged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum CostModel {
    /// 1 per action; the task is expected to take one action (eq. 17).
    Unit,
    /// Transfer plus guarded motion length (m).
    PathLength,
    /// Path length over speed (s).
    Time,
    /// A constant per action; also the task's expected cost.
    Constant(f64),
    /// 1 per action; the task is expected to take (N + 1) / 2 actions (eq. 16).
    ExpectedActions,
    /// A higher-level task without a `cost` clause: the sum of its children's expected costs.
    SumOfChildren,
}

/// How a lower-level task's candidate actions are drawn when it starts (Algorithm 1, step 5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sampler {
    /// How many candidates.
    pub count: usize,
    /// The quantities read when the task starts (`estimate(..)`, `T.contact`): in the start's
    /// points and a `toward` target, `Expr::Param(k)` is the k-th of them, not a world parameter.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub known: Vec<Known>,
    /// Where each motion starts.
    #[serde(serialize_with = "crate::names::bare_value")]
    pub start: StartSpec,
    /// Which way each motion goes.
    #[serde(serialize_with = "crate::names::bare_value")]
    pub direction: DirectionSpec,
    /// What stops a motion.
    pub guard: Guard,
    /// The longest motion (m).
    pub max_length: f64,
    /// The motions' speed (m/s), else the probe's.
    pub speed: Option<f64>,
    /// The sensor noise of this task's motions (m), else the probe's (`sensor { noise .. }`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<f64>,
    /// The miss probability of this task's motions, else the probe's (`sensor { miss .. }`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub miss: Option<f64>,
}

/// A quantity a sampler reads when its task starts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Known {
    /// The posterior mean of an expression of the world parameters (`estimate(..)`).
    Estimate(Expr),
    /// One coordinate (0 = x, 1 = y, 2 = z) of the probe's position at the last contact of a
    /// lower-level task (`T.contact`).
    Contact {
        /// The task that touched.
        #[serde(with = "crate::names::task")]
        task: TaskId,
        /// The coordinate.
        axis: usize,
    },
}

/// Where a sampler's motions start (m). The points are expressions of the sampler's
/// [`Known`] quantities, constants when it reads none.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum StartSpec {
    /// Every motion from one point.
    Fixed(VecExpr),
    /// Uniformly in a box.
    Uniform {
        /// The box's lowest corner.
        low: VecExpr,
        /// The box's highest corner.
        high: VecExpr,
    },
    /// Evenly spaced on a segment, both ends included.
    Linspace {
        /// The first start.
        from: VecExpr,
        /// The last start.
        to: VecExpr,
    },
    /// On a grid over a box, `counts` points per axis.
    Grid {
        /// The box's lowest corner.
        low: VecExpr,
        /// The box's highest corner.
        high: VecExpr,
        /// Points per axis.
        counts: [u32; 3],
    },
}

impl StartSpec {
    /// The points that define the starts.
    pub fn points(&self) -> Vec<&VecExpr> {
        match self {
            StartSpec::Fixed(p) => vec![p],
            StartSpec::Uniform { low, high } | StartSpec::Grid { low, high, .. } => vec![low, high],
            StartSpec::Linspace { from, to } => vec![from, to],
        }
    }

    /// The points that define the starts, to rewrite.
    pub fn points_mut(&mut self) -> Vec<&mut VecExpr> {
        match self {
            StartSpec::Fixed(p) => vec![p],
            StartSpec::Uniform { low, high } | StartSpec::Grid { low, high, .. } => vec![low, high],
            StartSpec::Linspace { from, to } => vec![from, to],
        }
    }
}

/// Which way a sampler's motions go.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum DirectionSpec {
    /// A fixed unit vector.
    Fixed([f64; 3]),
    /// A fixed horizontal heading (radians from +x towards +y).
    Heading(f64),
    /// A horizontal heading read when the task starts, an expression of the sampler's [`Known`]
    /// quantities (radians): `heading estimate(theta) + 90 deg`.
    HeadingKnown(Expr),
    /// Horizontal headings drawn uniformly in `[low, high)` (radians).
    HeadingUniform {
        /// The smallest heading.
        low: f64,
        /// The bound above the headings.
        high: f64,
    },
    /// Evenly spaced headings in `[low, high)`.
    HeadingLinspace {
        /// The first heading.
        low: f64,
        /// The bound above the headings.
        high: f64,
    },
    /// Uniform in a cone of `half_angle` around a unit `axis`.
    Cone {
        /// The cone's unit axis.
        axis: [f64; 3],
        /// The half angle (rad).
        half_angle: f64,
    },
    /// From each start straight toward a point (an expression of the sampler's [`Known`]
    /// quantities): `move toward estimate([bx, by, z])`.
    Toward(VecExpr),
}

/// What stops a guarded motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Guard {
    /// The probe touches something.
    Contact,
    /// The probe loses the support it slides on.
    Release,
}

impl TaskTree {
    /// An estimate of the memory (bytes) a run of this tree with `particles` particles needs: the
    /// particles and their copies while resampling (16 bytes per parameter), every particle's own
    /// world (80 bytes per shape), and the weights and per-thread predictions (about 300 bytes).
    pub fn belief_bytes(&self, particles: usize) -> u64 {
        // A posed solid is at most 192 bytes in a particle's world; a convex hull whose points
        // depend on the parameters is built per particle (about 200 bytes a point).
        let hulls: u64 = self
            .shapes
            .iter()
            .map(|s| match s {
                Shape::Convex { points, .. } if points.iter().flatten().any(|e| !matches!(e, Expr::Const(_))) => {
                    200 * points.len() as u64
                }
                _ => 0,
            })
            .sum();
        // A container is several solids: a box's five, a cylinder's bottom and side segments.
        let solids: u64 = self
            .shapes
            .iter()
            .map(|s| match s {
                Shape::Box { wall: Some(_), .. } => 5,
                Shape::Cylinder { wall: Some(_), .. } => 1 + CYLINDER_WALL_SEGMENTS as u64,
                _ => 1,
            })
            .sum();
        let per_particle = 16 * self.params.len() as u64 + 192 * solids + hulls + 300;
        particles as u64 * per_particle
    }

    /// The files the shapes refer to (meshes), in the order of the shapes.
    pub fn assets(&self) -> impl Iterator<Item = &Asset> {
        self.shapes.iter().filter_map(|s| match s {
            Shape::Mesh { file, .. } => Some(file),
            _ => None,
        })
    }

    /// The files the shapes refer to, for a loader to attach their meshes.
    pub fn assets_mut(&mut self) -> impl Iterator<Item = &mut Asset> {
        self.shapes.iter_mut().filter_map(|s| match s {
            Shape::Mesh { file, .. } => Some(file),
            _ => None,
        })
    }

    /// The task with this name.
    pub fn task_by_name(&self, name: &str) -> Option<TaskId> {
        self.tasks.iter().position(|t| t.name == name)
    }

    /// The parameter with this name.
    pub fn param_by_name(&self, name: &str) -> Option<ParamId> {
        self.params.iter().position(|p| p.name == name)
    }

    /// The tree as pretty RON (`seqasub parse --emit ron`). A compiled tree always serialises;
    /// an error names what could not be written.
    pub fn to_ron(&self) -> Result<String, ron::Error> {
        let config = ron::ser::PrettyConfig::new()
            .indentor("  ".to_string())
            .struct_names(false)
            .compact_arrays(true);
        ron::ser::to_string_pretty(self, config)
    }

    /// Read a tree written by [`to_ron`](Self::to_ron).
    pub fn from_ron(text: &str) -> Result<TaskTree, ron::error::SpannedError> {
        ron::from_str(text)
    }
}

/// Whether points span a volume: some four of them are not in one plane (relative to the points'
/// extent, so that the answer does not depend on the unit).
pub fn spans_volume(points: &[[f64; 3]]) -> bool {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let Some(&o) = points.first() else { return false };
    let extent = points
        .iter()
        .map(|p| dot(sub(*p, o), sub(*p, o)).sqrt())
        .fold(0.0, f64::max);
    if extent <= 0.0 {
        return false;
    }
    // The point farthest from the first, then the one farthest from their line, then the one
    // farthest from their plane.
    let far = |score: &dyn Fn([f64; 3]) -> f64| {
        points
            .iter()
            .copied()
            .max_by(|a, b| score(*a).total_cmp(&score(*b)))
            .unwrap_or(o)
    };
    let a = far(&|p| dot(sub(p, o), sub(p, o)));
    let line = sub(a, o);
    let b = far(&|p| {
        let c = cross(line, sub(p, o));
        dot(c, c)
    });
    let normal = cross(line, sub(b, o));
    let area = dot(normal, normal).sqrt();
    if area <= 1e-12 * extent * extent {
        return false;
    }
    let height = points
        .iter()
        .map(|p| (dot(normal, sub(*p, o)) / area).abs())
        .fold(0.0, f64::max);
    height > 1e-9 * extent
}

/// The length of the number at the start of `text`: digits and a point, then an exponent (`e`, an
/// optional sign, digits) only if digits follow it, so that `7e-1` is a number and `7 m` is not an
/// exponent (regression: `--truth z=7e-1` read the `e` as a unit).
fn number_length(text: &str) -> usize {
    let bytes = text.as_bytes();
    let mut i = usize::from(matches!(bytes.first(), Some(b'+' | b'-')));
    while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
        i += 1;
    }
    if i < bytes.len() && matches!(bytes[i], b'e' | b'E') {
        let mut j = i + 1;
        if j < bytes.len() && matches!(bytes[j], b'+' | b'-') {
            j += 1;
        }
        if j < bytes.len() && bytes[j].is_ascii_digit() {
            while j < bytes.len() && bytes[j].is_ascii_digit() {
                j += 1;
            }
            i = j;
        }
    }
    i
}

/// A length or an angle as a person writes it (SI, or with `m`, `cm`, `mm`, `deg`, `rad`), in SI
/// units, with the dimension its unit says (`None` for a bare number).
pub fn parse_dimensioned(text: &str) -> Option<(f64, Option<Dimension>)> {
    use crate::words::UnitDimension;
    let text = text.trim();
    let (number, unit) = text.split_at(number_length(text));
    let value: f64 = number.trim().parse().ok()?;
    let (factor, dimension) = match unit.trim() {
        "" => (1.0, None),
        word => {
            let unit = crate::words::unit_named(word)?;
            let dimension = match unit.dimension {
                UnitDimension::Length => Dimension::Length,
                UnitDimension::Angle => Dimension::Angle,
                _ => return None,
            };
            (unit.factor, Some(dimension))
        }
    };
    let v = value * factor;
    v.is_finite().then_some((v, dimension))
}

#[cfg(test)]
mod tests {
    use super::{Expr, MAX_EXPR_TOKENS, Token};

    #[test]
    fn postfix_round_trips_and_malformed_sequences_are_refused() {
        let e = Expr::Sub(
            Box::new(Expr::Max(Box::new(Expr::Param(0)), Box::new(Expr::Const(0.5)))),
            Box::new(Expr::Cos(Box::new(Expr::Neg(Box::new(Expr::Param(1)))))),
        );
        let tokens = e.to_postfix();
        assert_eq!(tokens.len(), 7);
        assert_eq!(e.tokens_up_to(100), 7);
        assert_eq!(e.tokens_up_to(7), 7);
        assert_eq!(e.tokens_up_to(3), 3);
        assert_eq!(Expr::from_postfix(&tokens), Ok(e.clone()));
        let ron = ron::to_string(&e).expect("write");
        assert_eq!(ron::from_str::<Expr>(&ron).expect("read"), e);
        for bad in [
            vec![],
            vec![Token::Add],
            vec![Token::Const(1.0), Token::Const(2.0)],
            vec![Token::Param(0), Token::Sub],
        ] {
            assert!(Expr::from_postfix(&bad).is_err(), "{bad:?}");
        }
        let long = vec![Token::Const(1.0); MAX_EXPR_TOKENS + 1];
        assert!(Expr::from_postfix(&long).is_err());
        let text = format!("[{}]", vec!["Const(1.0)"; MAX_EXPR_TOKENS + 1].join(","));
        let error = ron::from_str::<Expr>(&text).expect_err("too long");
        assert!(error.to_string().contains("more than 4096 tokens"), "{error}");
    }
}
