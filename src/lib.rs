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
//! let report = Interpreter::new(&tree, &mut sim, vec![&mut log], config, RunMetadata::new("hand_table.hier", source)).run()?;
//! assert!(report.goal_error_m.is_some_and(|e| e < 0.01));
//! assert!(matches!(log.0[0], seqasub::Event::Header { .. }));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A backend of your own implements [`Backend`]: it gets each primitive action as a [`Trajectory`]
//! (explicit geometry, never the hierarchy) and answers with an [`Observation`]:
//!
//! ```
//! use seqasub::{Backend, BackendError, GoalReport, Observation, Trajectory};
//!
//! /// A floor at height 0: every downward motion touches it, nothing else does.
//! struct Floor { radius: f64 }
//!
//! impl Backend for Floor {
//!     fn name(&self) -> &str { "floor" }
//!     fn execute(&mut self, _step: usize, t: &Trajectory) -> Result<Observation, BackendError> {
//!         let falling = -t.direction[2];
//!         let gap = t.start[2] - self.radius;
//!         let fired = falling > 0.0 && gap / falling <= t.max_length;
//!         let distance = fired.then(|| (gap / falling).max(0.0));
//!         let end = t.point_at(distance.unwrap_or(t.max_length));
//!         Ok(Observation { fired, distance, end, force: None })
//!     }
//!     fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
//!         Ok(GoalReport { reached: target })
//!     }
//! }
//!
//! let mut floor = Floor { radius: 0.01 };
//! let trajectory = Trajectory {
//!     from: [0.0, 0.0, 1.0], start: [0.0, 0.0, 0.5], direction: [0.0, 0.0, -1.0],
//!     max_length: 1.0, guard: seqasub::tree::Guard::Contact, speed: 0.1,
//! };
//! let o = floor.execute(1, &trajectory)?;
//! assert_eq!(o.distance, Some(0.49));
//! # Ok::<(), BackendError>(())
//! ```
//!
//! `examples/custom_backend.rs` runs the peg-in-hole hierarchy against such a backend. The
//! pipeline and its invariants are in `ARCHITECTURE.md`.
#![warn(missing_docs)]

pub mod backend;
#[allow(missing_docs)] // internal: reached only through the hidden `kernels`
mod belief;
#[allow(missing_docs)]
mod gain;
mod interp;
pub mod log;
#[allow(missing_docs)]
mod math;
mod motion;
pub mod seed;
mod trajectory;
#[allow(missing_docs)]
mod world;

pub use backend::{Backend, BackendError, GoalReport, Motion, Observation, Simulator, Trajectory};
pub use interp::{
    DEFAULT_MIN_GAIN, EXPLAINED_SIGMA, Estimate, Interpreter, Policy, RunConfig, RunError, RunMetadata, RunReport,
    SNAPSHOT_PARTICLES, Snapshot, TaskReport, draw_truth,
};
pub use log::{Event, Observer};
pub use seqasub_lang::{CompileError, Diagnostic, Span, TaskTree, compile, diagnostics, tree};

/// The kernels of a run, for seqasub's own benchmarks, tests and tools: not a stable interface.
#[doc(hidden)]
pub mod kernels {
    pub use crate::belief::{Belief, resolution};
    pub use crate::gain::{Sensor, centred_values, information_gain, information_gain_exact};
    pub use crate::interp::{gains, predict, score_candidates};
    pub use crate::math::{Point, Vector, point, vector};
    pub use crate::trajectory::sample;
    pub use crate::world::{Segment, World, WorldBox};
}
