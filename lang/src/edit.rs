//! Changes to a compiled tree that a run asks for on its command line: a parameter's prior replaced
//! by a calibration's posterior (`seqasub run --priors-from`), or a parameter fixed to a known value
//! (`--set`). Both are recorded in a run log's header as [`Overrides`], so that a replay or a resume
//! rebuilds the same tree from the same text.

use crate::tree::{Expr, ParamId, TaskKind, TaskTree};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A normal prior (SI units), as a calibration run's posterior gives it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Normal {
    /// The mean.
    pub mean: f64,
    /// The standard deviation.
    pub std: f64,
}

/// Priors replaced and parameters fixed, by name, applied to a compiled tree by
/// [`Overrides::apply`]: first the priors, then the fixed values.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Overrides {
    /// Parameters whose prior becomes `normal(mean, std)`, their bounds kept.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub priors: BTreeMap<String, Normal>,
    /// Parameters fixed to a value: every expression reading one reads the value instead, and the
    /// parameter leaves the world (the belief no longer estimates it).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub set: BTreeMap<String, f64>,
}

impl Overrides {
    /// Whether nothing is changed.
    pub fn is_empty(&self) -> bool {
        self.priors.is_empty() && self.set.is_empty()
    }

    /// The tree with the overrides applied; an error names the parameter at fault. A name in both
    /// `priors` and `set` is fixed.
    pub fn apply(&self, tree: &TaskTree) -> Result<TaskTree, String> {
        let mut tree = tree.clone();
        for (name, prior) in &self.priors {
            if self.set.contains_key(name) {
                continue;
            }
            let id = known(&tree, name)?;
            tree.set_prior(id, prior.mean, prior.std)?;
        }
        for (name, value) in &self.set {
            let id = known(&tree, name)?;
            tree.fix(id, *value)?;
        }
        // What `set_prior` and `fix` check keeps a valid tree valid: a positive standard deviation
        // and a mean within the bounds; a covariance scaled on its diagonal or cut by a row and a
        // column stays positive definite; a finite constant in place of a parameter.
        Ok(tree)
    }
}

fn known(tree: &TaskTree, name: &str) -> Result<ParamId, String> {
    tree.param_by_name(name).ok_or_else(|| {
        let names: Vec<&str> = tree.params.iter().map(|p| p.name.as_str()).collect();
        format!(
            "`{name}` is not a parameter of this world (its parameters are {})",
            if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            }
        )
    })
}

impl Expr {
    /// Replace every parameter reference by what `f` makes of it.
    fn map_params(&mut self, f: &impl Fn(ParamId) -> Expr) {
        match self {
            Expr::Const(_) => {}
            Expr::Param(i) => *self = f(*i),
            Expr::Neg(a) | Expr::Abs(a) | Expr::Sqrt(a) | Expr::Sin(a) | Expr::Cos(a) => a.map_params(f),
            Expr::Add(a, b)
            | Expr::Sub(a, b)
            | Expr::Mul(a, b)
            | Expr::Div(a, b)
            | Expr::Min(a, b)
            | Expr::Max(a, b) => {
                a.map_params(f);
                b.map_params(f);
            }
        }
    }
}

impl TaskTree {
    /// Replace parameter `id`'s prior by `normal(mean, std)`, keeping its bounds and its
    /// correlations with the other parameters.
    pub fn set_prior(&mut self, id: ParamId, mean: f64, std: f64) -> Result<(), String> {
        let Some(p) = self.params.get(id) else {
            return Err(format!("no parameter {id}"));
        };
        let name = p.name.clone();
        if p.is_categorical() {
            return Err(format!(
                "`{name}` is a discrete parameter: a normal prior cannot replace its values"
            ));
        }
        if !(mean.is_finite() && std.is_finite() && std > 0.0) {
            return Err(format!(
                "the prior given for `{name}` is normal({mean}, {std}): its mean must be finite and its standard deviation positive"
            ));
        }
        if let Some((lo, hi)) = p.bounds
            && !(lo..=hi).contains(&mean)
        {
            return Err(format!(
                "the prior given for `{name}` has its mean {mean} outside the bounds [{lo}, {hi}] the file gives it"
            ));
        }
        let old = p.std;
        for j in 0..self.params.len() {
            let scale = if j == id { (std / old) * (std / old) } else { std / old };
            self.covariance[id][j] *= scale;
            if j != id {
                self.covariance[j][id] *= scale;
            }
        }
        let p = &mut self.params[id];
        p.mean = mean;
        p.std = std;
        // A uniform prior becomes the calibration's normal, truncated to the uniform's range.
        p.uniform = false;
        Ok(())
    }

    /// Fix parameter `id` to `value`: every expression reading it reads the constant, and it is
    /// removed from the parameters (the ones after it move down by one), the covariance, every
    /// task's `localizes` and every termination. A termination left with no parameter is an error
    /// (it would hold, or never hold, for no reason the file says).
    pub fn fix(&mut self, id: ParamId, value: f64) -> Result<(), String> {
        let Some(p) = self.params.get(id) else {
            return Err(format!("no parameter {id}"));
        };
        let name = p.name.clone();
        if !value.is_finite() || value.abs() > crate::compile::MAX_COORDINATE {
            return Err(format!(
                "the value given for `{name}` ({value}) is not a finite number within the workspace bound of {}",
                crate::compile::MAX_COORDINATE
            ));
        }
        if p.is_categorical() && !(value >= 0.0 && value.fract() == 0.0 && (value as usize) < p.categories.len()) {
            return Err(format!(
                "the value given for the discrete parameter `{name}` ({value}) is not the index of one of its {} values",
                p.categories.len()
            ));
        }
        let renumber = |i: ParamId| -> Option<ParamId> {
            match i.cmp(&id) {
                std::cmp::Ordering::Less => Some(i),
                std::cmp::Ordering::Equal => None,
                std::cmp::Ordering::Greater => Some(i - 1),
            }
        };
        let substitute = |i: ParamId| match renumber(i) {
            Some(j) => Expr::Param(j),
            None => Expr::Const(value),
        };
        for task in &mut self.tasks {
            for term in &mut task.until {
                for e in term.exprs_mut() {
                    e.map_params(&substitute);
                    if e.params().is_empty() {
                        return Err(format!(
                            "fixing `{name}` leaves a termination of task `{}` with no parameter to measure",
                            task.name
                        ));
                    }
                }
                for leaf in term.leaves_mut() {
                    if let crate::tree::Termination::Mode { param, .. } = leaf {
                        match renumber(*param) {
                            Some(j) => *param = j,
                            None => {
                                return Err(format!(
                                    "fixing `{name}` leaves a termination of task `{}` with no parameter to measure",
                                    task.name
                                ));
                            }
                        }
                    }
                }
                for params in term.params_mut() {
                    *params = params.iter().filter_map(|&i| renumber(i)).collect();
                    if params.is_empty() {
                        return Err(format!(
                            "fixing `{name}` leaves a termination of task `{}` with no parameter to measure",
                            task.name
                        ));
                    }
                }
            }
            task.localizes = task.localizes.iter().filter_map(|&i| renumber(i)).collect();
            let goal = match &mut task.kind {
                TaskKind::Higher { goal, .. } => goal,
                TaskKind::Lower { goal, samplers } => {
                    // A sampler's points read its known quantities; only what they estimate
                    // refers to the parameters.
                    for sampler in samplers {
                        for known in &mut sampler.known {
                            if let crate::tree::Known::Estimate(e) = known {
                                e.map_params(&substitute);
                            }
                        }
                    }
                    goal
                }
            };
            for e in goal.iter_mut().flatten() {
                e.map_params(&substitute);
            }
        }
        for shape in &mut self.shapes {
            shape.map_params(&substitute);
        }
        for frame in &mut self.frames {
            for e in frame.center.iter_mut().chain(frame.rotation.exprs_mut()) {
                e.map_params(&substitute);
            }
        }
        // A constraint left with no parameter either holds (and says nothing more) or rules out
        // the value.
        for c in &mut self.constraints {
            c.margin.map_params(&substitute);
            if c.margin.params().is_empty() && !c.holds(&[]) {
                return Err(format!("the value given for `{name}` ({value}) violates `{}`", c.text));
            }
        }
        self.constraints.retain(|c| !c.margin.params().is_empty());
        self.probe.release_offset.map_params(&substitute);
        self.probe.contact_offset.map_params(&substitute);
        // Fixing a discrete parameter keeps only the solids of its value.
        let absent: Vec<usize> = (0..self.shapes.len())
            .filter(|&s| {
                self.conditions
                    .iter()
                    .any(|c| c.shape == s && c.param == id && c.value as f64 != value)
            })
            .collect();
        let mut index = 0;
        self.shapes.retain(|_| {
            index += 1;
            !absent.contains(&(index - 1))
        });
        self.conditions.retain(|c| c.param != id);
        for c in &mut self.conditions {
            c.shape -= absent.iter().filter(|&&a| a < c.shape).count();
            c.param = renumber(c.param).unwrap_or(c.param);
        }
        self.params.remove(id);
        self.covariance.remove(id);
        for row in &mut self.covariance {
            row.remove(id);
        }
        Ok(())
    }
}

impl crate::tree::Shape {
    fn map_params(&mut self, f: &impl Fn(ParamId) -> Expr) {
        use crate::tree::Shape;
        let mut exprs: Vec<&mut Expr> = Vec::new();
        match self {
            Shape::Box {
                center,
                size,
                rotation,
                wall,
                ..
            } => {
                exprs.extend(center.iter_mut());
                exprs.extend(size.iter_mut());
                exprs.extend(rotation.exprs_mut());
                exprs.extend(wall.as_mut());
            }
            Shape::Cylinder {
                center,
                radius,
                height,
                rotation,
                wall,
                ..
            } => {
                exprs.extend(center.iter_mut());
                exprs.extend([radius, height]);
                exprs.extend(rotation.exprs_mut());
                exprs.extend(wall.as_mut());
            }
            Shape::Capsule {
                center,
                radius,
                length,
                rotation,
                ..
            } => {
                exprs.extend(center.iter_mut());
                exprs.extend([radius, length]);
                exprs.extend(rotation.exprs_mut());
            }
            Shape::Sphere { center, radius, .. } => {
                exprs.extend(center.iter_mut());
                exprs.push(radius);
            }
            Shape::Convex {
                center,
                points,
                rotation,
                ..
            } => {
                exprs.extend(center.iter_mut());
                exprs.extend(points.iter_mut().flatten());
                exprs.extend(rotation.exprs_mut());
            }
            Shape::Mesh {
                scale,
                center,
                rotation,
                ..
            } => {
                exprs.push(scale);
                exprs.extend(center.iter_mut());
                exprs.extend(rotation.exprs_mut());
            }
            Shape::Floor { height, .. } => exprs.push(height),
        }
        for e in exprs {
            e.map_params(f);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree() -> TaskTree {
        crate::compile(include_str!("../../hierarchies/peg_in_hole.hier")).expect("the shipped file compiles")
    }

    #[test]
    fn a_fixed_parameter_reads_as_its_value_everywhere() {
        let tree = tree();
        let w = tree.param_by_name("w").expect("w");
        let value = 0.9;
        let overrides = Overrides {
            set: BTreeMap::from([("w".to_string(), value)]),
            ..Overrides::default()
        };
        let fixed = overrides.apply(&tree).expect("fixing w");
        fixed.validate().expect("a valid tree");
        assert_eq!(fixed.params.len(), tree.params.len() - 1);
        assert!(fixed.param_by_name("w").is_none());
        assert_eq!(fixed.covariance.len(), fixed.params.len());
        assert!(fixed.covariance.iter().all(|row| row.len() == fixed.params.len()));
        // The world of any assignment equals the original world with w = value.
        let full: Vec<f64> = tree
            .params
            .iter()
            .enumerate()
            .map(|(i, p)| if i == w { value } else { p.mean + 0.01 })
            .collect();
        let rest: Vec<f64> = full
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != w)
            .map(|(_, v)| *v)
            .collect();
        for (a, b) in tree.shapes.iter().zip(&fixed.shapes) {
            let (
                crate::tree::Shape::Box {
                    center: ca, size: sa, ..
                },
                crate::tree::Shape::Box {
                    center: cb, size: sb, ..
                },
            ) = (a, b)
            else {
                continue;
            };
            for k in 0..3 {
                assert_eq!(ca[k].eval(&full), cb[k].eval(&rest));
                assert_eq!(sa[k].eval(&full), sb[k].eval(&rest));
            }
        }
        for (a, b) in tree.tasks.iter().zip(&fixed.tasks) {
            assert!(b.localizes.iter().all(|&i| i < fixed.params.len()));
            if let (Some(ga), Some(gb)) = (a.goal(), b.goal()) {
                for k in 0..3 {
                    assert_eq!(ga[k].eval(&full), gb[k].eval(&rest));
                }
            }
        }
    }

    #[test]
    fn a_replaced_prior_keeps_its_bounds_and_correlations() {
        let mut tree = tree();
        let n = tree.params.len();
        // Correlate the first two parameters, then replace the first's prior.
        let (s0, s1) = (tree.params[0].std, tree.params[1].std);
        tree.covariance[0][1] = 0.5 * s0 * s1;
        tree.covariance[1][0] = 0.5 * s0 * s1;
        let bounds = tree.params[0].bounds;
        let mean = bounds.map_or(tree.params[0].mean, |(lo, hi)| 0.5 * (lo + hi));
        tree.set_prior(0, mean, s0 / 4.0).expect("a valid prior");
        assert_eq!(tree.params[0].bounds, bounds);
        assert_eq!(tree.params[0].std, s0 / 4.0);
        assert!((tree.covariance[0][0] - s0 * s0 / 16.0).abs() < 1e-15);
        let rho = tree.covariance[0][1] / (tree.params[0].std * s1);
        assert!((rho - 0.5).abs() < 1e-12, "correlation {rho}");
        assert_eq!(tree.covariance[0][1], tree.covariance[1][0]);
        assert_eq!(tree.covariance.len(), n);
        assert!(tree.set_prior(0, mean, 0.0).is_err());
        if let Some((lo, _)) = bounds {
            let err = tree.set_prior(0, lo - 1.0, s0).expect_err("a mean outside the bounds");
            assert!(err.contains("outside the bounds"), "{err}");
        }
    }

    #[test]
    fn fixing_every_measured_parameter_is_an_error() {
        let tree = tree();
        let mut set = BTreeMap::new();
        for p in &tree.params {
            set.insert(p.name.clone(), p.mean);
        }
        let err = Overrides {
            set,
            ..Overrides::default()
        }
        .apply(&tree)
        .expect_err("nothing left to localise");
        assert!(err.contains("no parameter to measure"), "{err}");
        let err = Overrides {
            set: BTreeMap::from([("nope".to_string(), 1.0)]),
            ..Overrides::default()
        }
        .apply(&tree)
        .expect_err("an unknown name");
        assert!(err.contains("`nope` is not a parameter"), "{err}");
    }
}
