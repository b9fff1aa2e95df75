//! `seqasub`: touch-based localisation with sequential adaptive submodularity over an action
//! hierarchy (SeqASUB), as an engine you can embed.
//!
//! A hierarchy file is compiled by [`compile`] (the pure front end, crate `seqasub-lang`) into a
//! [`TaskTree`]; an [`Interpreter`] runs it against a [`Backend`] (the geometric [`Simulator`],
//! a replayed log, an external bridge process, or one of your own), sends every [`Event`] to its
//! [`Observer`]s, and returns a [`RunReport`]:
//!
//! ```
//! use seqasub::{Interpreter, RunConfig, RunMetadata, Simulator};
//!
//! let source = include_str!("../hierarchies/hand_table.hier");
//! let tree = seqasub::compile(source)?;
//! let truth = vec![0.7]; // the table's height z, in metres
//! let config = RunConfig::new(3, 1000)?.with_truth(truth.clone());
//! let mut sim = Simulator::new(&tree, &truth, 3);
//! let mut log = seqasub::log::Recorder::default();
//! let report = Interpreter::new(&tree, &mut sim, vec![&mut log], config, RunMetadata::new("hand_table.hier", source))?.run()?;
//! assert!(report.goal_error_m.is_some_and(|e| e < 0.01));
//! assert!(matches!(log.0[0], seqasub::Event::Header { .. }));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A backend of your own implements [`Backend`]: it gets each primitive action as a [`Trajectory`]
//! (explicit geometry, never the hierarchy) and answers with an [`Observation`]. Here, a table top
//! at 72 cm that reaches everywhere, against the hand-table hierarchy:
//!
//! ```
//! use seqasub::{Backend, BackendError, GoalReport, Interpreter, Observation, RunConfig, RunMetadata, Trajectory};
//!
//! /// A horizontal surface at `top` under a ball of radius `radius`.
//! struct Surface { top: f64, radius: f64 }
//!
//! impl Backend for Surface {
//!     fn name(&self) -> &str { "surface" }
//!     fn execute(&mut self, step: usize, t: &Trajectory) -> Result<Observation, BackendError> {
//!         if t.direction[2] > -0.999 {
//!             return Err(BackendError::Infeasible(format!("step {step}: only downward motions")));
//!         }
//!         let gap = t.start[2] - (self.top + self.radius);
//!         let fired = gap <= t.max_length;
//!         let travelled = if fired { gap.max(0.0) } else { t.max_length };
//!         Ok(Observation { fired, distance: fired.then_some(travelled), end: t.point_at(travelled), force: None, blocked: false, ..Default::default() })
//!     }
//!     fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
//!         Ok(GoalReport { reached: target })
//!     }
//! }
//!
//! let source = include_str!("../hierarchies/hand_table.hier");
//! let tree = seqasub::compile(source)?;
//! let mut surface = Surface { top: 0.72, radius: tree.probe.radius };
//! let config = RunConfig::for_tree(&tree).with_truth(vec![0.72]);
//! let report = Interpreter::new(&tree, &mut surface, Vec::new(), config, RunMetadata::default())?.run()?;
//! assert!((report.posterior["z"].mean - 0.72).abs() < 0.005);
//! assert!(report.goal_error_m.is_some_and(|e| e < 0.005));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! `examples/custom_backend.rs` runs the peg-in-hole hierarchy against such a backend. The
//! pipeline and its invariants are in `ARCHITECTURE.md`.
#![warn(missing_docs)]

pub mod backend;
#[allow(missing_docs)] // internal: reached only through the hidden `kernels`
mod belief;
mod dispatch;
/// Experiments: many simulated runs of one file under several policies, their CSV rows, summary
/// and SVG figures (`seqasub experiment`, and `seqasub.experiment` in Python). Public for those
/// two front ends; not a stable API.
#[doc(hidden)]
#[allow(missing_docs)]
pub mod experiment;
pub mod files;
#[allow(missing_docs)]
mod gain;
mod interp;
pub mod load;
pub mod log;
#[allow(missing_docs)]
mod math;
pub mod mesh;
mod motion;
pub mod reopen;
pub mod seed;
mod sweep;
mod trajectory;
pub mod view;
#[allow(missing_docs)]
mod world;

pub use backend::{Backend, BackendError, GoalReport, Motion, Observation, Simulator, Trajectory};
pub use interp::{
    CONSISTENCY_P, CollisionReport, DEFAULT_MIN_GAIN, EXPLAINED_SIGMA, Estimate, FinalBelief, Interpreter, Policy,
    RunConfig, RunError, RunMetadata, RunReport, SNAPSHOT_PARTICLES, SURPRISING_TAIL, Selection, Snapshot, TaskReport,
    draw_truth,
};
pub use log::{Event, Observer};
pub use motion::{Collision, Leg};
pub use seqasub_lang::{CompileError, Diagnostic, Span, TaskTree, compile, diagnostics, format, tree};
pub use world::{Risk, TRANSFER_RISK};

/// The kernels of a run, for seqasub's own benchmarks, tests and tools: not a stable interface.
#[doc(hidden)]
pub mod kernels {
    pub use crate::belief::{Belief, resolution};
    pub use crate::gain::{Sensor, centred_values, information_gain, information_gain_exact};
    pub use crate::interp::{gains, predict, score_candidates};
    pub use crate::math::{Point, Vector, point, vector};
    pub use crate::trajectory::{draw, known_values, sample};
    pub use crate::world::{
        Frame, Outcome, ParryMesh, Segment, Shift, Solid, TransferPlan, TransferPlanner, World, WorldSet,
        transfer_path, travelled,
    };
}
