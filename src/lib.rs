//! `seqasub`: touch-based localisation with sequential adaptive submodularity over an action
//! hierarchy. The pipeline is text -> AST (`syntax`) -> task tree (`compile`, `tree`) -> interpreter
//! <-> backend -> log and report; see `ARCHITECTURE.md`.

pub mod compile;
pub mod diagnostics;
pub mod syntax;
pub mod tree;

pub use compile::compile;
pub use tree::TaskTree;
pub mod backend;
pub mod belief;
pub mod experiment;
pub mod gain;
pub mod interp;
pub mod log;
pub mod math;
pub mod trajectory;
pub mod world;
