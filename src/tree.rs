//! The compiled task tree: the typed, serialisable program the interpreter runs. Every quantity is
//! in SI units (metres, radians, seconds); expressions over world parameters are kept as small
//! expression trees (`Expr`), everything else is a number. This type is a file format (RON and JSON):
//! change it deliberately.

use serde::{Deserialize, Serialize};

/// Index of a world parameter in `TaskTree::params`.
pub type ParamId = usize;
/// Index of a task in `TaskTree::tasks`.
pub type TaskId = usize;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskTree {
    pub params: Vec<Param>,
    /// The prior covariance (row-major, `params.len()` squared), from the standard deviations and
    /// the correlations.
    pub covariance: Vec<Vec<f64>>,
    pub shapes: Vec<Shape>,
    pub probe: Probe,
    pub belief: BeliefSettings,
    pub tasks: Vec<Task>,
    pub root: TaskId,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Dimension {
    Dimensionless,
    Length,
    Angle,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Param {
    pub name: String,
    pub doc: Option<String>,
    pub dimension: Dimension,
    pub mean: f64,
    pub std: f64,
    /// Truncation bounds `(low, high)`.
    pub bounds: Option<(f64, f64)>,
}

/// An expression over world parameters, evaluated per particle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Expr {
    Const(f64),
    Param(ParamId),
    Neg(Box<Expr>),
    Add(Box<Expr>, Box<Expr>),
    Sub(Box<Expr>, Box<Expr>),
    Mul(Box<Expr>, Box<Expr>),
    Div(Box<Expr>, Box<Expr>),
    Min(Box<Expr>, Box<Expr>),
    Max(Box<Expr>, Box<Expr>),
    Abs(Box<Expr>),
    Sqrt(Box<Expr>),
    Sin(Box<Expr>),
    Cos(Box<Expr>),
}

impl Expr {
    /// The value of the expression for one assignment of the parameters.
    pub fn eval(&self, params: &[f64]) -> f64 {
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

    /// The constant value, if the expression does not depend on any parameter.
    pub fn as_const(&self) -> Option<f64> {
        match self {
            Expr::Const(c) => Some(*c),
            _ => None,
        }
    }
}

/// A 3-vector of expressions.
pub type VecExpr = [Expr; 3];

pub fn eval_vec(v: &VecExpr, params: &[f64]) -> [f64; 3] {
    [v[0].eval(params), v[1].eval(params), v[2].eval(params)]
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Shape {
    /// A box with its centre, full extents and yaw (rotation about +z, radians).
    Box {
        name: String,
        doc: Option<String>,
        center: VecExpr,
        size: VecExpr,
        yaw: Expr,
    },
    /// The ground plane `z = height`, infinite and below everything.
    Floor { doc: Option<String>, height: Expr },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Probe {
    /// Radius of the probe ball (m).
    pub radius: f64,
    /// Standard deviation of the distance observation (m).
    pub noise: f64,
    /// Probability that the guard misfires: an event where none should be, or none where one should.
    pub miss: f64,
    pub home: [f64; 3],
    /// Default speed of motions (m/s).
    pub speed: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BeliefSettings {
    pub particles: usize,
    /// Resample when the effective sample size falls below this fraction of the particle count.
    pub resample_ess: f64,
    /// Regularisation: the jitter after resampling is drawn from `jitter^2` times the weighted covariance.
    pub jitter: f64,
    pub seed: Option<u64>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Task {
    pub name: String,
    pub doc: Option<String>,
    /// The parameters this task localises (for a higher-level task without `localizes`, the union of
    /// its children's).
    pub localizes: Vec<ParamId>,
    /// The task ends when any of these holds.
    pub until: Vec<Termination>,
    pub cost: CostModel,
    pub kind: TaskKind,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TaskKind {
    Higher {
        children: Vec<TaskId>,
        select: Selection,
        /// For each child (same order as `children`), the indices into `children` of the siblings
        /// that must have succeeded before it is eligible (from anchored starts).
        requires: Vec<Vec<usize>>,
        goal: Option<VecExpr>,
    },
    Lower {
        sampler: Sampler,
        goal: Option<VecExpr>,
    },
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

    pub fn goal(&self) -> Option<&VecExpr> {
        match &self.kind {
            TaskKind::Higher { goal, .. } | TaskKind::Lower { goal, .. } => goal.as_ref(),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Selection {
    /// Eq. 15: the child with the largest expected gain over expected cost.
    Greedy,
    /// Section III-C.1: value iteration over which children have succeeded.
    Pomdp { horizon: u32, epsilon: Option<f64> },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Termination {
    /// Every listed parameter's standard deviation is below `below`.
    Std { params: Vec<ParamId>, below: f64 },
    /// The Gaussian entropy of the listed parameters is below `below` (nats).
    Entropy { params: Vec<ParamId>, below: f64 },
    /// The posterior mass within `tolerance` of the estimate (in every listed parameter) exceeds `above`.
    Mass {
        params: Vec<ParamId>,
        tolerance: f64,
        above: f64,
    },
    /// At most this many actions.
    Budget(u32),
    /// The best remaining action gains less than this (nats).
    Gain(f64),
}

impl Termination {
    /// Whether meeting this term means the task localised its parameters.
    pub fn is_localisation(&self) -> bool {
        matches!(
            self,
            Termination::Std { .. } | Termination::Entropy { .. } | Termination::Mass { .. }
        )
    }
}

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

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sampler {
    pub count: usize,
    pub start: StartSpec,
    pub direction: DirectionSpec,
    pub guard: Guard,
    pub max_length: f64,
    pub speed: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum StartSpec {
    Fixed([f64; 3]),
    Uniform {
        low: [f64; 3],
        high: [f64; 3],
    },
    Linspace {
        from: [f64; 3],
        to: [f64; 3],
    },
    Grid {
        low: [f64; 3],
        high: [f64; 3],
        counts: [u32; 3],
    },
    /// The probe position at the last contact of another (lower-level) task.
    Anchored {
        task: TaskId,
    },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum DirectionSpec {
    /// A fixed unit vector.
    Fixed([f64; 3]),
    /// A fixed horizontal heading (radians from +x towards +y).
    Heading(f64),
    HeadingUniform {
        low: f64,
        high: f64,
    },
    /// Evenly spaced headings in `[low, high)`.
    HeadingLinspace {
        low: f64,
        high: f64,
    },
    /// Uniform in a cone of `half_angle` around a unit `axis`.
    Cone {
        axis: [f64; 3],
        half_angle: f64,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Guard {
    Contact,
    Release,
}

impl TaskTree {
    pub fn task_by_name(&self, name: &str) -> Option<TaskId> {
        self.tasks.iter().position(|t| t.name == name)
    }

    pub fn param_by_name(&self, name: &str) -> Option<ParamId> {
        self.params.iter().position(|p| p.name == name)
    }

    pub fn to_ron(&self) -> String {
        let config = ron::ser::PrettyConfig::new()
            .indentor("  ".to_string())
            .struct_names(false);
        ron::ser::to_string_pretty(self, config).unwrap_or_else(|e| format!("// RON serialisation failed: {e}"))
    }

    pub fn from_ron(text: &str) -> Result<TaskTree, ron::error::SpannedError> {
        ron::from_str(text)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}
