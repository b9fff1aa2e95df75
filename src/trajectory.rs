//! Action sets: a lower-level task's sampler drawn into candidate guarded motions (Algorithm 1,
//! step 5), and the cost of a motion under a task's cost model.

use crate::motion::Motion;
use crate::tree::{CostModel, DirectionSpec, Sampler, StartSpec};
use rand::RngExt;

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

/// Draw the task's candidate actions. `anchor` is the anchor task's last contact point, required
/// when the sampler starts there.
pub fn sample(
    sampler: &Sampler,
    anchor: Option<[f64; 3]>,
    default_speed: f64,
    rng: &mut impl RngExt,
) -> Result<Vec<Motion>, String> {
    let n = sampler.count;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let start = match &sampler.start {
            StartSpec::Fixed(p) => *p,
            StartSpec::Uniform { low, high } => {
                let mut p = [0.0; 3];
                for k in 0..3 {
                    p[k] = if high[k] > low[k] {
                        rng.random_range(low[k]..high[k])
                    } else {
                        low[k]
                    };
                }
                p
            }
            StartSpec::Linspace { from, to } => {
                let t = if n > 1 { i as f64 / (n - 1) as f64 } else { 0.0 };
                [
                    lerp(from[0], to[0], t),
                    lerp(from[1], to[1], t),
                    lerp(from[2], to[2], t),
                ]
            }
            StartSpec::Grid { low, high, counts } => {
                let total = counts.iter().map(|c| *c as usize).product::<usize>().max(1);
                let mut j = i % total;
                let mut p = [0.0; 3];
                for k in 0..3 {
                    let c = counts[k] as usize;
                    let index = j % c;
                    j /= c;
                    let t = if c > 1 { index as f64 / (c - 1) as f64 } else { 0.5 };
                    p[k] = lerp(low[k], high[k], t);
                }
                p
            }
            StartSpec::Anchored { .. } => anchor.ok_or("the anchor task has no contact point to start from")?,
        };
        let direction = match &sampler.direction {
            DirectionSpec::Fixed(v) => *v,
            DirectionSpec::Heading(a) => [a.cos(), a.sin(), 0.0],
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
        };
        out.push(Motion {
            start,
            direction,
            max_length: sampler.max_length,
            guard: sampler.guard,
            speed: sampler.speed.unwrap_or(default_speed),
            noise: sampler.noise,
            miss: sampler.miss,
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
