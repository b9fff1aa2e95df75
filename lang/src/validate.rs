//! `TaskTree::validate`: what the compiler guarantees of a tree, checked again for a tree that
//! did not come straight from it (read from a log, built by hand, deserialised by an embedder).
//! The interpreter calls it before every run, so that a hostile tree is an error, never an index
//! out of range, an infinite recursion or an impossible covariance.

use crate::compile::{
    MAX_ACTIONS, MAX_BUDGET, MAX_COORDINATE, MAX_HORIZON, MAX_HULL_POINTS, MAX_KNOWN, MAX_PARAMETERS, MAX_PARTICLES,
    MAX_POMDP_CHILDREN, MAX_SAMPLERS, MAX_SHAPES, MAX_TASKS, positive_definite,
};
use crate::tree::*;

/// Why a tree is not one the compiler could have produced: the first problem found, in words.
pub type Invalid = String;

fn check(ok: bool, message: impl FnOnce() -> String) -> Result<(), Invalid> {
    if ok { Ok(()) } else { Err(message()) }
}

fn finite(value: f64, what: &str) -> Result<(), Invalid> {
    check(value.is_finite() && value.abs() <= MAX_COORDINATE, || {
        format!("{what} is {value}, not a finite number within {MAX_COORDINATE}")
    })
}

fn point(p: &[f64; 3], what: &str) -> Result<(), Invalid> {
    p.iter().try_for_each(|v| finite(*v, what))
}

fn expr(e: &Expr, params: usize, what: &str) -> Result<(), Invalid> {
    for token in e.to_postfix() {
        match token {
            Token::Const(c) => check(c.is_finite(), || format!("{what} holds the number {c}"))?,
            Token::Param(i) => check(i < params, || format!("{what} uses parameter {i} of {params}"))?,
            _ => {}
        }
    }
    Ok(())
}

fn vec_expr(v: &VecExpr, params: usize, what: &str) -> Result<(), Invalid> {
    v.iter().try_for_each(|e| expr(e, params, what))
}

fn param_list(list: &[ParamId], params: usize, what: &str) -> Result<(), Invalid> {
    check(list.iter().all(|&p| p < params), || {
        format!("{what} names a parameter beyond the {params} of the tree")
    })
}

impl TaskTree {
    /// The discrete parameters' values, the `when` conditions, and that no expression of the
    /// world reads a discrete parameter.
    fn validate_discrete(&self) -> Result<(), Invalid> {
        for p in self.params.iter().filter(|p| p.is_categorical()) {
            let what = format!("discrete parameter `{}`", p.name);
            let k = p.categories.len();
            check((2..=crate::compile::MAX_VALUES).contains(&k), || {
                format!("{what} has {k} values, not 2 to {}", crate::compile::MAX_VALUES)
            })?;
            check(
                p.categories
                    .iter()
                    .all(|c| c.probability.is_finite() && c.probability > 0.0 && c.probability <= 1.0),
                || format!("{what} has a probability outside (0, 1]"),
            )?;
            let sum: f64 = p.categories.iter().map(|c| c.probability).sum();
            check((sum - 1.0).abs() <= 1e-6, || {
                format!("{what}'s probabilities add up to {sum}, not 1")
            })?;
            check(!p.uniform && p.bounds == Some((0.0, (k - 1) as f64)), || {
                format!("{what} is not bounded to the indices of its values")
            })?;
            for (i, c) in p.categories.iter().enumerate() {
                check(p.categories[..i].iter().all(|d| d.name != c.name), || {
                    format!("{what} has the value `{}` twice", c.name)
                })?;
            }
        }
        for c in &self.conditions {
            check(c.shape < self.shapes.len(), || {
                format!("a `when` names shape {} of {}", c.shape, self.shapes.len())
            })?;
            let values = self.params.get(c.param).map_or(0, |p| p.categories.len());
            check(c.value < values, || {
                "a `when` names a parameter that is not discrete, or a value it does not have".into()
            })?;
        }
        let discrete: Vec<ParamId> = (0..self.params.len())
            .filter(|&i| self.params[i].is_categorical())
            .collect();
        if discrete.is_empty() {
            return Ok(());
        }
        let reads = |e: &Expr| e.params().iter().any(|p| discrete.contains(p));
        let frames = self
            .frames
            .iter()
            .flat_map(|f| f.center.iter().chain(f.rotation.exprs_ref()));
        let shapes = self.shapes.iter().flat_map(Shape::exprs);
        let constraints = self.constraints.iter().map(|c| &c.margin);
        check(!frames.chain(shapes).chain(constraints).any(reads), || {
            "an expression of the world reads a discrete parameter".into()
        })
    }

    /// Check that this tree is one the compiler could have produced: every index in range, the
    /// hierarchy a tree below `root`, the covariance a positive-definite square of the
    /// parameters' count, every number finite, every limit of the language kept.
    pub fn validate(&self) -> Result<(), Invalid> {
        let n = self.params.len();
        check(n <= MAX_PARAMETERS, || {
            format!("{n} parameters, over the limit of {MAX_PARAMETERS}")
        })?;
        for p in &self.params {
            let what = format!("parameter `{}`", p.name);
            finite(p.mean, &format!("the mean of {what}"))?;
            finite(p.std, &format!("the standard deviation of {what}"))?;
            check(p.std > 0.0, || {
                format!("the standard deviation of {what} is not positive")
            })?;
            check(!p.uniform || p.bounds.is_some(), || {
                format!("{what} is uniform without bounds")
            })?;
            if let Some((low, high)) = p.bounds {
                check(low < high && low <= p.mean && p.mean <= high, || {
                    format!("the bounds of {what} are empty or exclude its mean")
                })?;
            }
        }
        check(
            self.covariance.len() == n && self.covariance.iter().all(|row| row.len() == n),
            || format!("the covariance is not {n} x {n}"),
        )?;
        for i in 0..n {
            for j in 0..n {
                // Symmetric up to rounding: the compiler multiplies the two standard deviations
                // in either order (found by the mutation test: 0.2 x 4 cm x 44 cm).
                let (v, w) = (self.covariance[i][j], self.covariance[j][i]);
                check(v.is_finite() && (v - w).abs() <= 1e-12 * v.abs().max(w.abs()), || {
                    "the covariance is not a finite symmetric matrix".into()
                })?;
            }
        }
        check(n == 0 || positive_definite(&self.covariance), || {
            "the covariance is not positive definite".into()
        })?;
        for (i, p) in self
            .params
            .iter()
            .enumerate()
            .filter(|(_, p)| p.uniform || p.is_categorical())
        {
            check((0..n).all(|j| j == i || self.covariance[i][j] == 0.0), || {
                format!("parameter `{}` is uniform or discrete and correlated", p.name)
            })?;
        }
        self.validate_discrete()?;
        self.validate_world(n)?;
        self.validate_tasks(n)
    }

    fn validate_world(&self, n: usize) -> Result<(), Invalid> {
        check(self.shapes.len() <= MAX_SHAPES, || {
            format!("{} shapes, over the limit of {MAX_SHAPES}", self.shapes.len())
        })?;
        check(self.constraints.len() <= MAX_SHAPES, || {
            format!("{} constraints, over the limit of {MAX_SHAPES}", self.constraints.len())
        })?;
        for c in &self.constraints {
            expr(&c.margin, n, &format!("the constraint `{}`", c.text))?;
        }
        check(self.frames.len() <= MAX_SHAPES, || {
            format!("{} frames, over the limit of {MAX_SHAPES}", self.frames.len())
        })?;
        for (i, f) in self.frames.iter().enumerate() {
            let what = format!("frame `{}`", f.name);
            vec_expr(&f.center, n, &what)?;
            orientation(&f.rotation, n, &what)?;
            check(f.parent.is_none_or(|p| p < i), || {
                format!("{what} stands in a frame that is not before it")
            })?;
        }
        for shape in &self.shapes {
            check(shape.frame().is_none_or(|k| k < self.frames.len()), || {
                format!(
                    "solid `{}` stands in a frame beyond the {} of the tree",
                    shape.name().unwrap_or(""),
                    self.frames.len()
                )
            })?;
        }
        for shape in &self.shapes {
            match shape {
                Shape::Box {
                    name,
                    center,
                    size,
                    rotation,
                    wall,
                    ..
                } => {
                    let what = format!("box `{name}`");
                    vec_expr(center, n, &what)?;
                    vec_expr(size, n, &what)?;
                    orientation(rotation, n, &what)?;
                    wall.iter().try_for_each(|e| expr(e, n, &what))?;
                }
                Shape::Cylinder {
                    name,
                    center,
                    radius,
                    height,
                    rotation,
                    wall,
                    ..
                } => {
                    let what = format!("cylinder `{name}`");
                    vec_expr(center, n, &what)?;
                    expr(radius, n, &what)?;
                    expr(height, n, &what)?;
                    orientation(rotation, n, &what)?;
                    wall.iter().try_for_each(|e| expr(e, n, &what))?;
                }
                Shape::Capsule {
                    name,
                    center,
                    radius,
                    length,
                    rotation,
                    ..
                } => {
                    let what = format!("capsule `{name}`");
                    vec_expr(center, n, &what)?;
                    expr(radius, n, &what)?;
                    expr(length, n, &what)?;
                    orientation(rotation, n, &what)?;
                }
                Shape::Sphere {
                    name, center, radius, ..
                } => {
                    let what = format!("sphere `{name}`");
                    vec_expr(center, n, &what)?;
                    expr(radius, n, &what)?;
                }
                Shape::Convex {
                    name,
                    center,
                    points,
                    rotation,
                    ..
                } => {
                    let what = format!("convex hull `{name}`");
                    vec_expr(center, n, &what)?;
                    check((4..=MAX_HULL_POINTS).contains(&points.len()), || {
                        format!("{what} has {} points, outside 4..={MAX_HULL_POINTS}", points.len())
                    })?;
                    for p in points {
                        vec_expr(p, n, &what)?;
                    }
                    orientation(rotation, n, &what)?;
                }
                Shape::Mesh {
                    name,
                    file,
                    scale,
                    center,
                    rotation,
                    ..
                } => {
                    let what = format!("mesh `{name}`");
                    vec_expr(center, n, &what)?;
                    expr(scale, n, &what)?;
                    orientation(rotation, n, &what)?;
                    let mesh = file.mesh.as_ref().ok_or_else(|| {
                        format!(
                            "{what}: its file `{}` was not loaded (seqasub::mesh::load_assets)",
                            file.path
                        )
                    })?;
                    let count = mesh.vertices.len();
                    check(mesh.triangles.iter().flatten().all(|&i| (i as usize) < count), || {
                        format!("{what}: a triangle refers to a vertex it does not have")
                    })?;
                    check(mesh.vertices.iter().flatten().all(|v| v.is_finite()), || {
                        format!("{what}: a vertex is not finite")
                    })?;
                }
                Shape::Floor { height, .. } => expr(height, n, "the floor")?,
            }
        }
        let probe = &self.probe;
        for (value, what) in [
            (probe.radius, "the ball's radius"),
            (probe.noise, "the sensor noise"),
            (probe.speed, "the speed"),
        ] {
            finite(value, what)?;
            check(value > 0.0, || format!("{what} is not positive"))?;
        }
        check((0.0..0.5).contains(&probe.miss), || {
            "the misfire probability is not in [0, 0.5)".into()
        })?;
        point(&probe.home, "the probe's home")?;
        check((0.0..probe.radius).contains(&probe.press), || {
            format!("the press {} is not in [0, the ball's radius)", probe.press)
        })?;
        finite(probe.clearance, "the clearance")?;
        check((0.0..=1.0).contains(&probe.clearance), || {
            format!("the clearance {} m is not in [0, 1 m]", probe.clearance)
        })?;
        expr(&probe.release_offset, n, "the release offset")?;
        expr(&probe.contact_offset, n, "the contact offset")?;
        let belief = &self.belief;
        check(
            belief.particles >= 1 && belief.particles as u64 <= MAX_PARTICLES,
            || format!("{} particles, not in 1..={MAX_PARTICLES}", belief.particles),
        )?;
        check(belief.resample_ess > 0.0 && belief.resample_ess <= 1.0, || {
            "the resampling threshold is not in (0, 1]".into()
        })?;
        check((0.0..=2.0).contains(&belief.jitter), || {
            "the jitter is not in [0, 2]".into()
        })
    }

    fn validate_tasks(&self, n: usize) -> Result<(), Invalid> {
        let count = self.tasks.len();
        check((1..=MAX_TASKS).contains(&count), || {
            format!("{count} tasks, not in 1..={MAX_TASKS}")
        })?;
        check(self.root < count, || {
            format!("the root is task {}, of {count}", self.root)
        })?;
        // A tree below the root: every task reached once, so running it cannot recurse forever.
        let mut reached = vec![false; count];
        let mut stack = vec![self.root];
        while let Some(t) = stack.pop() {
            check(!std::mem::replace(&mut reached[t], true), || {
                format!("task `{}` is reached twice from the root", self.tasks[t].name)
            })?;
            if let TaskKind::Higher { children, .. } = &self.tasks[t].kind {
                for &c in children {
                    check(c < count && c != self.root, || {
                        format!(
                            "task `{}` has a child {c} that is not a task below the root",
                            self.tasks[t].name
                        )
                    })?;
                    stack.push(c);
                }
            }
        }
        for task in &self.tasks {
            let what = format!("task `{}`", task.name);
            param_list(&task.localizes, n, &what)?;
            let nested = |t: &Termination| matches!(t, Termination::All(_) | Termination::Any(_));
            for group in task.until.iter().filter(|t| nested(t)) {
                let (Termination::All(inner) | Termination::Any(inner)) = group else {
                    continue;
                };
                check(!inner.is_empty(), || format!("{what} has an empty `and` or group"))?;
                for t in inner {
                    check(t.is_localisation(), || {
                        format!("{what} has a budget or gain threshold inside an `and` or a group")
                    })?;
                }
            }
            for term in task.until.iter().flat_map(Termination::leaves) {
                match term {
                    Termination::Std { params, below } | Termination::Entropy { params, below } => {
                        param_list(params, n, &what)?;
                        check(below.is_finite(), || {
                            format!("{what} has a threshold that is not finite")
                        })?;
                    }
                    Termination::StdOf { expr: e, below, .. } => {
                        expr(e, n, &what)?;
                        check(!e.params().is_empty(), || {
                            format!("{what} has a `std(..)` of an expression that reads no parameter")
                        })?;
                        check(below.is_finite() && *below > 0.0, || {
                            format!("{what} has a threshold that is not a positive number")
                        })?;
                    }
                    Termination::Mass {
                        params,
                        tolerance,
                        above,
                    } => {
                        param_list(params, n, &what)?;
                        check(
                            tolerance.is_finite() && *tolerance > 0.0 && *above > 0.0 && *above < 1.0,
                            || format!("{what} has an invalid mass threshold"),
                        )?;
                    }
                    Termination::Mode { param, above } => {
                        check(self.params.get(*param).is_some_and(|p| p.is_categorical()), || {
                            format!("{what} has a `prob(..)` of a parameter that is not discrete")
                        })?;
                        check(*above > 0.0 && *above < 1.0, || {
                            format!("{what} has a probability threshold outside (0, 1)")
                        })?;
                    }
                    Termination::Budget(b) => {
                        check(*b as u64 <= MAX_BUDGET, || format!("{what}'s budget is over the limit"))?
                    }
                    Termination::Gain(g) => check(g.is_finite(), || format!("{what}'s gain threshold is not finite"))?,
                    Termination::All(_) | Termination::Any(_) => {}
                }
            }
            if let CostModel::Constant(c) = task.cost {
                check(c.is_finite() && c > 0.0, || {
                    format!("{what}'s constant cost is not positive")
                })?;
            }
            match &task.kind {
                TaskKind::Higher {
                    children,
                    select,
                    requires,
                    after,
                    goal,
                } => {
                    check(after.is_empty() || after.len() == children.len(), || {
                        format!("{what} has {} waits for {} children", after.len(), children.len())
                    })?;
                    check(after.iter().flatten().all(|&r| r < children.len()), || {
                        format!("{what} waits for a child it does not have")
                    })?;
                    check(requires.len() == children.len(), || {
                        format!(
                            "{what} has {} preconditions for {} children",
                            requires.len(),
                            children.len()
                        )
                    })?;
                    check(requires.iter().flatten().all(|&r| r < children.len()), || {
                        format!("{what} has a precondition on a child it does not have")
                    })?;
                    if let Selection::Pomdp { horizon, .. } = select {
                        check(
                            *horizon as u64 <= MAX_HORIZON && children.len() <= MAX_POMDP_CHILDREN,
                            || format!("{what}'s POMDP is over the limits"),
                        )?;
                    }
                    if let Some(goal) = goal {
                        vec_expr(goal, n, &what)?;
                    }
                }
                TaskKind::Lower { samplers, goal } => {
                    check(!samplers.is_empty() && samplers.len() <= MAX_SAMPLERS, || {
                        format!("{what} has {} samplers, not in 1..={MAX_SAMPLERS}", samplers.len())
                    })?;
                    let total: usize = samplers.iter().map(|s| s.count).sum();
                    check(total as u64 <= MAX_ACTIONS, || {
                        format!("{what} has {total} candidate actions, over {MAX_ACTIONS}")
                    })?;
                    for sampler in samplers {
                        self.validate_sampler(sampler, &what)?;
                    }
                    if let Some(goal) = goal {
                        vec_expr(goal, n, &what)?;
                    }
                }
            }
        }
        Ok(())
    }

    fn validate_sampler(&self, sampler: &Sampler, what: &str) -> Result<(), Invalid> {
        check(sampler.count >= 1 && sampler.count as u64 <= MAX_ACTIONS, || {
            format!(
                "{what} has {} candidate actions in a sampler, not in 1..={MAX_ACTIONS}",
                sampler.count
            )
        })?;
        finite(sampler.max_length, &format!("{what}'s motion length"))?;
        check(sampler.max_length > 0.0, || {
            format!("{what}'s motion length is not positive")
        })?;
        if let Some(noise) = sampler.noise {
            finite(noise, &format!("{what}'s sensor noise"))?;
            check(noise > 0.0, || format!("{what}'s sensor noise is not positive"))?;
        }
        if let Some(miss) = sampler.miss {
            check((0.0..0.5).contains(&miss), || {
                format!("{what}'s miss probability {miss} is not in [0, 0.5)")
            })?;
        }
        if let Some(speed) = sampler.speed {
            finite(speed, &format!("{what}'s speed"))?;
            check(speed > 0.0, || format!("{what}'s speed is not positive"))?;
        }
        check(sampler.known.len() <= MAX_KNOWN, || {
            format!(
                "{what} reads {} quantities at its start, over {MAX_KNOWN}",
                sampler.known.len()
            )
        })?;
        for known in &sampler.known {
            match known {
                Known::Estimate(e) => expr(e, self.params.len(), what)?,
                Known::Contact { task, axis } => check(
                    *axis < 3
                        && self
                            .tasks
                            .get(*task)
                            .is_some_and(|t| matches!(t.kind, TaskKind::Lower { .. })),
                    || format!("{what} reads the contact of task {task}, not a lower-level task"),
                )?,
            }
        }
        let slots = sampler.known.len();
        for p in sampler.start.points() {
            vec_expr(p, slots, what)?;
            for e in p {
                if let Some(v) = e.as_const() {
                    finite(v, what)?;
                }
            }
        }
        if let StartSpec::Grid { counts, .. } = &sampler.start {
            check(counts.iter().all(|&c| c >= 1), || format!("{what} has an empty grid"))?;
        }
        let unit = |d: &[f64; 3]| {
            let norm = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            d.iter().all(|v| v.is_finite()) && (norm - 1.0).abs() < 1e-6
        };
        match &sampler.direction {
            DirectionSpec::Fixed(d) => check(unit(d), || format!("{what}'s direction is not a unit vector"))?,
            DirectionSpec::Cone { axis, half_angle } => check(unit(axis) && half_angle.is_finite(), || {
                format!("{what}'s cone is not a unit axis and a finite angle")
            })?,
            DirectionSpec::Heading(a) => finite(*a, what)?,
            DirectionSpec::HeadingUniform { low, high } | DirectionSpec::HeadingLinspace { low, high } => {
                finite(*low, what)?;
                finite(*high, what)?;
                check(low < high, || format!("{what}'s headings are an empty range"))?;
            }
            DirectionSpec::Toward(target) => vec_expr(target, slots, what)?,
            DirectionSpec::HeadingKnown(a) => expr(a, slots, what)?,
        }
        Ok(())
    }
}

fn orientation(o: &Orientation, n: usize, what: &str) -> Result<(), Invalid> {
    expr(&o.roll, n, what)?;
    expr(&o.pitch, n, what)?;
    expr(&o.yaw, n, what)
}
