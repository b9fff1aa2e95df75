//! `seqasub-lang`: the hierarchy language of seqasub, from text to a typed task tree.
//!
//! The front end is pure: [`compile`] takes a `&str` and returns a [`TaskTree`] or every
//! [`Diagnostic`] it found. Nothing here reads files, looks at a clock, draws a random number or
//! computes geometry; this crate's dependencies (pest, serde, ron, and miette behind the `fancy`
//! feature) do not let it.
//!
//! ```
//! let source = include_str!("../../hierarchies/hand_table.hier");
//! let tree = seqasub_lang::compile(source)?;
//! assert_eq!(tree.params[0].name, "z");
//!
//! // A mistake: every diagnostic comes back at once, each with a stable code and a span.
//! let broken = source.replace("std(z)", "std(h)");
//! let error = seqasub_lang::compile(&broken).unwrap_err().with_name("hand_table.hier");
//! let first = &error.diagnostics()[0];
//! assert_eq!(first.code(), "seqasub::unknown_parameter");
//! assert_eq!(&broken[first.span().start..first.span().end], "h");
//! assert!(error.to_string().starts_with("hand_table.hier:"));
//! # Ok::<(), seqasub_lang::CompileError>(())
//! ```
#![warn(missing_docs)]

mod compile;
pub mod diagnostics;
pub mod edit;
mod names;
pub mod outline;
mod syntax;
pub mod tree;
mod validate;
pub mod words;

pub use compile::{
    CompileError, MAX_ACTIONS, MAX_BELIEF_BYTES, MAX_BUDGET, MAX_COORDINATE, MAX_DIAGNOSTICS, MAX_HORIZON, MAX_KNOWN,
    MAX_PARAMETERS, MAX_PARTICLES, MAX_POMDP_CHILDREN, MAX_SAMPLERS, MAX_SEED, MAX_SHAPES, MAX_TASKS, compile,
};
pub use diagnostics::{Diagnostic, Span};
pub use edit::Overrides;
pub use syntax::{MAX_NESTING, MAX_OPERATORS};
pub use tree::TaskTree;

/// A file in the canonical layout of `seqasub fmt` (every comment kept, the same tree when
/// compiled, formatting its output changes nothing), or the syntax errors that stop it. A file
/// with only semantic errors is formatted.
pub fn format(source: &str) -> Result<String, CompileError> {
    let syntax = match syntax::parse(source) {
        Ok((_, diagnostics)) => diagnostics,
        Err(diagnostics) => diagnostics,
    };
    if !syntax.is_empty() {
        return Err(CompileError::from_diagnostics(syntax, source));
    }
    let internal = |why: &str| CompileError::from_diagnostics(vec![Diagnostic::internal(why)], source);
    let out = syntax::format(source).ok_or_else(|| internal("the file parses, but its layout could not be read"))?;
    checked_layout(source, &out).map_err(|why| internal(&why))?;
    Ok(out)
}

/// The guard on every layout `format` returns: the new text differs from the old in spaces and
/// line breaks only, and it parses. Should the layout ever break either, the file is refused and
/// kept, never rewritten into one that means something else or does not parse.
fn checked_layout(source: &str, out: &str) -> Result<(), String> {
    let visible = |t: &str| t.chars().filter(|c| !c.is_whitespace()).collect::<String>();
    if visible(source) != visible(out) {
        return Err("the layout would change more than spaces and line breaks; the file was left as it is".into());
    }
    let ok = match syntax::parse(out) {
        Ok((_, diagnostics)) => diagnostics.is_empty(),
        Err(_) => false,
    };
    if !ok {
        return Err("the layout would not parse; the file was left as it is".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::checked_layout;

    #[test]
    fn a_layout_that_changes_more_than_spaces_or_does_not_parse_is_refused() {
        let source = "world { param z ~ normal(1 m, 1 cm) }\n";
        assert!(checked_layout(source, "world {\n  param z ~ normal(1 m, 1 cm)\n}\n").is_ok());
        let lost_comment = checked_layout("world { param z ~ normal(1 m, 1 cm) } // c\n", source);
        assert!(lost_comment.is_err_and(|e| e.contains("more than spaces")));
        // Spaces that matter: `release offset` split into two words no longer parses.
        let probe = "probe { ball 1 cm  release offset 2 mm }\n";
        assert!(checked_layout(probe, probe).is_ok());
        let split = "probe { ball 1 cm  release\noffset 2 mm }\n";
        assert!(checked_layout(probe, split).is_err_and(|e| e.contains("would not parse")));
    }
}
