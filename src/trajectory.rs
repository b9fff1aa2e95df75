//! Action sets: a lower-level task's sampler drawn into candidate guarded motions (Algorithm 1,
//! step 5), and the cost of a motion under a task's cost model.

use crate::motion::Motion;
use rand::RngExt;
use seqasub_lang::MAX_COORDINATE;
use seqasub_lang::tree::{
    CostModel, DirectionSpec, Expr, Known, Sampler, StartSpec, TaskId, TaskTree, VecExpr, eval_vec,
};

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

/// The values of a sampler's known quantities (`estimate(..)`, `T.contact`) when its task
/// starts: `estimate` gives an expression's posterior mean, `contact` where a task last touched.
/// An error names the task that has not touched anything yet.
pub fn known_values(
    tree: &TaskTree,
    sampler: &Sampler,
    estimate: impl Fn(&Expr) -> f64,
    contact: impl Fn(TaskId) -> Option<[f64; 3]>,
) -> Result<Vec<f64>, String> {
    sampler
        .known
        .iter()
        .map(|k| match k {
            Known::Estimate(e) => Ok(estimate(e)),
            Known::Contact { task, axis } => contact(*task).map(|p| p[*axis % 3]).ok_or_else(|| {
                let name = tree.tasks.get(*task).map_or("?", |t| t.name.as_str());
                format!("task `{name}` has no contact point to start from")
            }),
        })
        .collect()
}

/// A lower-level task's candidates, drawn from all its samplers in order with what is known now
/// ([`known_values`]), and the values each sampler read. An error says why the task cannot start.
pub fn draw(
    tree: &TaskTree,
    task: TaskId,
    estimate: &dyn Fn(&Expr) -> f64,
    contact: &dyn Fn(TaskId) -> Option<[f64; 3]>,
    rng: &mut impl RngExt,
) -> Result<(Vec<Motion>, Vec<Vec<f64>>), String> {
    let t = tree.tasks.get(task).ok_or("no such task")?;
    let mut candidates = Vec::with_capacity(t.candidate_count());
    let mut known = Vec::with_capacity(t.samplers().len());
    for sampler in t.samplers() {
        let values = known_values(tree, sampler, estimate, contact)?;
        candidates.extend(sample(sampler, &values, tree.probe.speed, rng)?);
        known.push(values);
    }
    Ok((candidates, known))
}

/// Whether a sampler's starts are meant to lie on a surface: they are read from where a task
/// touched (`start at T.contact`, or a point computed from one), or its motions are slides
/// (`until release`), which start on the surface they slide on.
pub fn starts_on_surface(sampler: &Sampler) -> bool {
    sampler.guard == seqasub_lang::tree::Guard::Release
        || sampler.start.points().iter().any(|p| {
            p.iter().any(|e| {
                e.to_postfix().iter().any(|t| {
                    matches!(t, seqasub_lang::tree::Token::Param(i)
                    if matches!(sampler.known.get(*i), Some(Known::Contact { .. })))
                })
            })
        })
}

/// A sampler's point for the values of its known quantities; an error when it is not a finite
/// point within the workspace bound.
fn point(p: &VecExpr, known: &[f64], what: &str) -> Result<[f64; 3], String> {
    let v = eval_vec(p, known);
    if v.iter().any(|c| !c.is_finite() || c.abs() > MAX_COORDINATE) {
        return Err(format!(
            "{what} is [{}, {}, {}] m when the task starts, not a point in the workspace",
            v[0], v[1], v[2]
        ));
    }
    Ok(v)
}

/// Draw one sampler's candidate actions, `known` the values of its known quantities
/// ([`known_values`]).
pub fn sample(
    sampler: &Sampler,
    known: &[f64],
    default_speed: f64,
    rng: &mut impl RngExt,
) -> Result<Vec<Motion>, String> {
    let n = sampler.count;
    let mut out = Vec::with_capacity(n);
    let corners = match &sampler.start {
        StartSpec::Fixed(p) => {
            let p = point(p, known, "the start")?;
            (p, p)
        }
        StartSpec::Uniform { low, high } | StartSpec::Grid { low, high, .. } => (
            point(low, known, "a corner of the starts")?,
            point(high, known, "a corner of the starts")?,
        ),
        StartSpec::Linspace { from, to } => (
            point(from, known, "an end of the starts")?,
            point(to, known, "an end of the starts")?,
        ),
    };
    let target = match &sampler.direction {
        DirectionSpec::Toward(t) => Some(point(t, known, "the point the motions head toward")?),
        _ => None,
    };
    let heading = match &sampler.direction {
        DirectionSpec::HeadingKnown(a) => {
            let a = a.eval(known);
            if !a.is_finite() {
                return Err(format!("the heading is {a} rad when the task starts, not an angle"));
            }
            Some(a)
        }
        _ => None,
    };
    let (a, b) = corners;
    let on_surface = starts_on_surface(sampler);
    for i in 0..n {
        let start = match &sampler.start {
            StartSpec::Fixed(_) => a,
            StartSpec::Uniform { .. } => {
                // Between the two corners (read when the task starts, they may come in either order).
                let mut p = [0.0; 3];
                for k in 0..3 {
                    let (lo, hi) = (a[k].min(b[k]), a[k].max(b[k]));
                    p[k] = if hi > lo { rng.random_range(lo..hi) } else { lo };
                }
                p
            }
            StartSpec::Linspace { .. } => {
                let t = if n > 1 { i as f64 / (n - 1) as f64 } else { 0.0 };
                [lerp(a[0], b[0], t), lerp(a[1], b[1], t), lerp(a[2], b[2], t)]
            }
            StartSpec::Grid { counts, .. } => {
                let total = counts.iter().map(|c| *c as usize).product::<usize>().max(1);
                let mut j = i % total;
                let mut p = [0.0; 3];
                for k in 0..3 {
                    let c = counts[k] as usize;
                    let index = j % c;
                    j /= c;
                    let t = if c > 1 { index as f64 / (c - 1) as f64 } else { 0.5 };
                    p[k] = lerp(a[k], b[k], t);
                }
                p
            }
        };
        let direction = match &sampler.direction {
            DirectionSpec::Fixed(v) => *v,
            DirectionSpec::Heading(a) => [a.cos(), a.sin(), 0.0],
            DirectionSpec::HeadingKnown(_) => {
                let a = heading.unwrap_or(0.0);
                [a.cos(), a.sin(), 0.0]
            }
            DirectionSpec::HeadingUniform { low, high } => {
                let a = rng.random_range(*low..*high);
                [a.cos(), a.sin(), 0.0]
            }
            DirectionSpec::HeadingLinspace { low, high } => {
                let a = lerp(*low, *high, i as f64 / n as f64);
                [a.cos(), a.sin(), 0.0]
            }
            DirectionSpec::Cone { axis, half_angle } => {
                let cos_theta = rng.random_range(half_angle.cos()..=1.0);
                let phi = rng.random_range(0.0..std::f64::consts::TAU);
                cone_direction(*axis, cos_theta, phi)
            }
            DirectionSpec::Toward(_) => {
                let t = target.unwrap_or(start);
                let d = [t[0] - start[0], t[1] - start[1], t[2] - start[2]];
                let norm = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                // Closer than a micrometre: no way to tell which way "toward" is.
                if norm < 1e-6 {
                    return Err(format!(
                        "a motion starts at the point it heads toward, [{}, {}, {}] m",
                        t[0], t[1], t[2]
                    ));
                }
                [d[0] / norm, d[1] / norm, d[2] / norm]
            }
        };
        out.push(Motion {
            start,
            direction,
            max_length: sampler.max_length,
            guard: sampler.guard,
            speed: sampler.speed.unwrap_or(default_speed),
            noise: sampler.noise,
            miss: sampler.miss,
            on_surface,
        });
    }
    Ok(out)
}

/// The direction at polar angle `acos(cos_theta)` and azimuth `phi` around a unit axis.
fn cone_direction(axis: [f64; 3], cos_theta: f64, phi: f64) -> [f64; 3] {
    let a = crate::math::vector(axis);
    let helper = if a.x.abs() < 0.9 {
        crate::math::Vector::x()
    } else {
        crate::math::Vector::y()
    };
    let u = a.cross(&helper).normalize();
    let v = a.cross(&u);
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    let d = a * cos_theta + (u * phi.cos() + v * phi.sin()) * sin_theta;
    [d.x, d.y, d.z]
}

pub fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The cost of one action under a lower-level task's model, given the path travelled.
pub fn action_cost(model: CostModel, transfer: f64, travelled: f64, speed: f64) -> f64 {
    match model {
        CostModel::Unit | CostModel::ExpectedActions | CostModel::SumOfChildren => 1.0,
        CostModel::Constant(c) => c,
        CostModel::PathLength => transfer + travelled,
        CostModel::Time => (transfer + travelled) / speed,
    }
}
