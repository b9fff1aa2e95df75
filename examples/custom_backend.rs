//! A backend written by a user: a table of known size and place, with a contact sensor that fires
//! 1.5 mm late, run against `hierarchies/peg_in_hole.hier`. seqasub never sees this geometry: it
//! sends trajectories and reads observations, exactly as it would from a robot.
//!
//! ```sh
//! cargo run --release --example custom_backend
//! ```

use seqasub::tree::Guard;
use seqasub::{Backend, BackendError, GoalReport, Interpreter, Observation, RunConfig, RunMetadata, Trajectory};

/// An axis-aligned table top at height `top`, its centre at (`x`, `y`), `width` along x and
/// `length` along y, above a floor at 0, touched by a ball of radius `radius`.
struct Table {
    x: f64,
    y: f64,
    top: f64,
    width: f64,
    length: f64,
    radius: f64,
    /// What the sensor adds to every distance it reports (m): a guard that fires late.
    offset: f64,
}

impl Table {
    /// Horizontal distance from (px, py) to the table's outline (0 on or inside it).
    fn outside_by(&self, px: f64, py: f64) -> f64 {
        let dx = ((px - self.x).abs() - self.width / 2.0).max(0.0);
        let dy = ((py - self.y).abs() - self.length / 2.0).max(0.0);
        dx.hypot(dy)
    }

    /// How far a straight downward motion goes before the ball touches the table (its top or a
    /// rounded edge) or the floor.
    fn fall(&self, t: &Trajectory) -> f64 {
        let d = self.outside_by(t.start[0], t.start[1]);
        let surface = if d <= self.radius {
            self.top + (self.radius * self.radius - d * d).sqrt()
        } else {
            self.radius
        };
        t.start[2] - surface
    }

    /// How far a horizontal slide on the top goes before the ball's centre leaves the outline.
    fn slide(&self, t: &Trajectory) -> f64 {
        let exit = |p: f64, centre: f64, half: f64, v: f64| {
            if v > 1e-12 {
                (centre + half - p) / v
            } else if v < -1e-12 {
                (centre - half - p) / v
            } else {
                f64::INFINITY
            }
        };
        let along_x = exit(t.start[0], self.x, self.width / 2.0, t.direction[0]);
        let along_y = exit(t.start[1], self.y, self.length / 2.0, t.direction[1]);
        along_x.min(along_y).max(0.0)
    }
}

impl Backend for Table {
    fn name(&self) -> &str {
        "my-table"
    }

    fn execute(&mut self, step: usize, t: &Trajectory) -> Result<Observation, BackendError> {
        let travel = match t.guard {
            Guard::Contact if t.direction[2] < -0.999 => self.fall(t),
            Guard::Release if t.direction[2].abs() < 1e-9 => self.slide(t),
            _ => {
                return Err(BackendError::Infeasible(format!(
                    "step {step}: this table only moves straight down or slides horizontally"
                )));
            }
        };
        if travel > t.max_length {
            return Ok(Observation {
                fired: false,
                distance: None,
                end: t.point_at(t.max_length),
                force: None,
                blocked: false,
                ..Observation::default()
            });
        }
        let reported = (travel + self.offset).min(t.max_length);
        Ok(Observation {
            fired: true,
            distance: Some(reported),
            end: t.point_at(travel),
            force: None,
            // Nothing stands on this table to block a slide.
            blocked: false,
            ..Observation::default()
        })
    }

    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        Ok(GoalReport { reached: target })
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = "hierarchies/peg_in_hole.hier";
    let source = std::fs::read_to_string(path)?;
    let tree = seqasub::compile(&source).map_err(|e| e.with_name(path))?;
    let mut table = Table {
        x: 0.03,
        y: -0.05,
        top: 0.74,
        width: 0.86,
        length: 1.12,
        radius: tree.probe.radius,
        offset: 0.0015,
    };
    // The truth in the tree's parameter order (w, l, x, y, z), for the report's errors only.
    let truth = vec![table.width, table.length, table.x, table.y, table.top];
    let config = RunConfig::for_tree(&tree).with_seed(4).with_truth(truth.clone());
    let report = Interpreter::new(&tree, &mut table, Vec::new(), config, RunMetadata::new(path, &source))?.run()?;
    println!(
        "{} after {} primitive actions ({})",
        if report.succeeded { "localised" } else { "NOT localised" },
        report.primitive_actions,
        report.task_order.join(" -> ")
    );
    println!("parameter   estimate      truth    error");
    for (name, value) in tree.params.iter().map(|p| p.name.as_str()).zip(&truth) {
        let estimate = &report.posterior[name];
        println!(
            "  {name}  {:>8.1} mm ± {:>3.1}  {:>7.1} mm  {:>+5.1} mm",
            estimate.mean * 1e3,
            estimate.std * 1e3,
            value * 1e3,
            (estimate.mean - value) * 1e3
        );
    }
    println!(
        "goal (the table's centre on its top): error {:.1} mm",
        report.goal_error_m.unwrap_or(f64::NAN) * 1e3
    );
    Ok(())
}
