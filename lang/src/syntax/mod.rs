//! The front end's first half: text to AST. Pure: takes a string, returns the tree or diagnostics;
//! no files, no clocks, no randomness, no geometry.

pub mod ast;
mod format;
mod parser;
mod recover;

pub use format::format;
pub use parser::{MAX_NESTING, MAX_OPERATORS, MAX_PARAMETERS, MAX_SHAPES, MAX_TASKS, parse};
