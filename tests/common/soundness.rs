//! What every input must satisfy, shared by the property and mutation tests: compiling never
//! panics, every diagnostic's span lies inside the source on character boundaries and is not an
//! internal error, rendering never panics; a tree that compiles validates, round-trips through RON
//! and JSON, and runs briefly against the simulator under every policy that accepts it, with a
//! log that reads back.

use seqasub::log::{Event, JsonLines, Recording};
use seqasub::{Interpreter, Policy, RunConfig, RunMetadata, Simulator, TaskTree};

/// Check one source; `Err` says what broke (the caller shows the source). Its mesh files are
/// read below `hierarchies/` (the shipped files' directory).
pub fn check_source(source: &str) -> Result<(), String> {
    let compiled = seqasub::compile(source).and_then(|mut tree| {
        let hierarchies = std::path::Path::new("hierarchies");
        // As every front end loads: meshes attached, then the constraints checked against prior
        // draws.
        let loaded = seqasub::load::attach_meshes(&seqasub::files::Disk, &mut tree, hierarchies)
            .and_then(|()| seqasub::load::check_constraints(&tree));
        match loaded {
            Ok(()) => Ok(tree),
            Err(diagnostics) => Err(seqasub::CompileError::from_diagnostics(diagnostics, source)),
        }
    });
    let tree = match compiled {
        Ok(tree) => tree,
        Err(error) => {
            for d in error.diagnostics() {
                let span = d.span();
                if !(span.start <= span.end && span.end <= source.len()) {
                    return Err(format!("span {span:?} outside {} bytes", source.len()));
                }
                if !(source.is_char_boundary(span.start) && source.is_char_boundary(span.end)) {
                    return Err(format!("span {span:?} not on a char boundary"));
                }
                if d.is_internal() {
                    return Err(format!("internal error: {}", d.message()));
                }
                for (span, _) in d.related() {
                    if span.end > source.len() {
                        return Err(format!("related span {span:?} outside the source"));
                    }
                }
            }
            let _ = error.render(false);
            return Ok(());
        }
    };
    check_tree(&tree, source)
}

/// A compiled tree validates, round-trips, and runs a few steps under every policy it allows.
pub fn check_tree(tree: &TaskTree, source: &str) -> Result<(), String> {
    tree.validate()
        .map_err(|e| format!("a compiled tree does not validate: {e}"))?;
    let ron = tree.to_ron().map_err(|e| format!("RON: {e}"))?;
    let back = TaskTree::from_ron(&ron).map_err(|e| format!("RON does not read back: {e}"))?;
    if back != *tree {
        return Err("RON does not round-trip".into());
    }
    let json = serde_json::to_string(tree).map_err(|e| format!("JSON: {e}"))?;
    let back: TaskTree = serde_json::from_str(&json).map_err(|e| format!("JSON does not read back: {e}"))?;
    if back != *tree {
        return Err("JSON does not round-trip".into());
    }
    let truth = seqasub::draw_truth(tree, 1);
    for policy in Policy::ALL {
        if policy.check(tree).is_err() {
            continue;
        }
        let mut sim = Simulator::new(tree, &truth, 1);
        let mut log = JsonLines::new(Vec::new());
        let config = RunConfig::new(1, 30)
            .map_err(|e| e.to_string())?
            .with_truth(truth.clone())
            .with_policy(policy)
            .with_max_actions(3);
        let run = Interpreter::new(
            tree,
            &mut sim,
            vec![&mut log],
            config,
            RunMetadata::new("mutant.hier", source),
        )
        .and_then(Interpreter::run);
        if let Err(seqasub::RunError::Internal(message)) = &run {
            return Err(format!("{}: internal error: {message}", policy.name()));
        }
        let text = String::from_utf8(log.into_inner()).map_err(|e| e.to_string())?;
        let recording =
            Recording::parse(&text).map_err(|e| format!("{}: the log does not read back: {e}", policy.name()))?;
        if !matches!(recording.events.first(), Some(Event::Header { .. })) {
            return Err("the log has no header".into());
        }
    }
    Ok(())
}
