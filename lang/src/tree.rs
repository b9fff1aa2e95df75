//! The compiled task tree: the typed, serialisable program the interpreter runs. Every quantity is
//! in SI units (metres, radians, seconds); expressions over world parameters are kept as small
//! expression trees (`Expr`), everything else is a number. This type is a file format (RON and JSON):
//! change it deliberately.
//!
//! Its enums are deliberately not `#[non_exhaustive]`: the interpreter matches them exhaustively, so
//! a new shape, start or termination term is a compile error wherever it is not yet handled.

use serde::{Deserialize, Serialize};

/// Index of a world parameter in `TaskTree::params`.
pub type ParamId = usize;
/// Index of a task in `TaskTree::tasks`.
pub type TaskId = usize;

/// A compiled hierarchy file: the uncertain world, the probe, the belief settings and the tasks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskTree {
    /// The world's uncertain parameters, in declaration order (`ParamId` indexes them).
    pub params: Vec<Param>,
    /// The prior covariance (row-major, `params.len()` squared), from the standard deviations and
    /// the correlations.
    pub covariance: Vec<Vec<f64>>,
    /// The world's shapes, built from the parameters.
    pub shapes: Vec<Shape>,
    /// The probe and its sensor.
    pub probe: Probe,
    /// How the belief is represented and updated.
    pub belief: BeliefSettings,
    /// Every task of the hierarchy (`TaskId` indexes them).
    pub tasks: Vec<Task>,
    /// The root task.
    pub root: TaskId,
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

/// One uncertain world parameter and its (truncated normal) prior.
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
}

/// An expression over world parameters, evaluated per particle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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

/// The value of a vector expression for one assignment of the parameters.
pub fn eval_vec(v: &VecExpr, params: &[f64]) -> [f64; 3] {
    [v[0].eval(params), v[1].eval(params), v[2].eval(params)]
}

/// A shape of the world, its geometry given by expressions over the parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Shape {
    /// A box with its centre, full extents and yaw (rotation about +z, radians).
    Box {
        /// The name the file gives it.
        name: String,
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The centre (m).
        center: VecExpr,
        /// The full extents along its own axes (m).
        size: VecExpr,
        /// The rotation about +z (rad).
        yaw: Expr,
    },
    /// The ground plane `z = height`, infinite and below everything.
    Floor {
        /// Its `///` documentation comment.
        doc: Option<String>,
        /// The plane's height (m).
        height: Expr,
    },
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
    /// Where the probe's centre starts (m).
    pub home: [f64; 3],
    /// Default speed of motions (m/s).
    pub speed: f64,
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
        children: Vec<TaskId>,
        /// How a child is chosen.
        select: Selection,
        /// For each child (same order as `children`), the indices into `children` of the siblings
        /// that must have succeeded before it is eligible (from anchored starts).
        requires: Vec<Vec<usize>>,
        /// Where to go when the task is done (the root's goal ends the run).
        goal: Option<VecExpr>,
    },
    /// A task that executes guarded motions drawn from its sampler.
    Lower {
        /// How its candidate actions are drawn.
        sampler: Sampler,
        /// Where to go when the task is done (the root's goal ends the run).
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
        params: Vec<ParamId>,
        /// The threshold (SI units).
        below: f64,
    },
    /// The Gaussian entropy of the listed parameters is below `below` (nats).
    Entropy {
        /// The parameters.
        params: Vec<ParamId>,
        /// The threshold (nats).
        below: f64,
    },
    /// The posterior mass within `tolerance` of the estimate (in every listed parameter) exceeds `above`.
    Mass {
        /// The parameters.
        params: Vec<ParamId>,
        /// The half-width around the estimate (SI units).
        tolerance: f64,
        /// The mass to exceed, in (0, 1).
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
    /// Where each motion starts.
    pub start: StartSpec,
    /// Which way each motion goes.
    pub direction: DirectionSpec,
    /// What stops a motion.
    pub guard: Guard,
    /// The longest motion (m).
    pub max_length: f64,
    /// The motions' speed (m/s), else the probe's.
    pub speed: Option<f64>,
}

/// Where a sampler's motions start (m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum StartSpec {
    /// Every motion from one point.
    Fixed([f64; 3]),
    /// Uniformly in a box.
    Uniform {
        /// The box's lowest corner.
        low: [f64; 3],
        /// The box's highest corner.
        high: [f64; 3],
    },
    /// Evenly spaced on a segment, both ends included.
    Linspace {
        /// The first start.
        from: [f64; 3],
        /// The last start.
        to: [f64; 3],
    },
    /// On a grid over a box, `counts` points per axis.
    Grid {
        /// The box's lowest corner.
        low: [f64; 3],
        /// The box's highest corner.
        high: [f64; 3],
        /// Points per axis.
        counts: [u32; 3],
    },
    /// The probe position at the last contact of another (lower-level) task.
    Anchored {
        /// The anchor task.
        task: TaskId,
    },
}

/// Which way a sampler's motions go.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum DirectionSpec {
    /// A fixed unit vector.
    Fixed([f64; 3]),
    /// A fixed horizontal heading (radians from +x towards +y).
    Heading(f64),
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
    /// The task with this name.
    pub fn task_by_name(&self, name: &str) -> Option<TaskId> {
        self.tasks.iter().position(|t| t.name == name)
    }

    /// The parameter with this name.
    pub fn param_by_name(&self, name: &str) -> Option<ParamId> {
        self.params.iter().position(|p| p.name == name)
    }

    /// The tree as pretty RON (`seqasub parse --emit ron`).
    pub fn to_ron(&self) -> String {
        let config = ron::ser::PrettyConfig::new()
            .indentor("  ".to_string())
            .struct_names(false);
        ron::ser::to_string_pretty(self, config).unwrap_or_else(|e| format!("// RON serialisation failed: {e}"))
    }

    /// Read a tree written by [`to_ron`](Self::to_ron).
    pub fn from_ron(text: &str) -> Result<TaskTree, ron::error::SpannedError> {
        ron::from_str(text)
    }
}
