//! What a file declares, for editors: every parameter, `let`, shape and task with the span of its
//! name and its doc comment ([`symbols`]), and the words of the language ([`KEYWORDS`]). Items
//! that do not parse declare nothing here (their syntax errors say why).

use crate::diagnostics::Span;
use crate::syntax::ast::ShapeDecl;

/// What kind of name a [`Symbol`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolKind {
    /// `param NAME ~ ...` in a world.
    Parameter,
    /// `let NAME = ...` at the top level.
    Let,
    /// A solid of a world (`box NAME { .. }`, ...).
    Shape,
    /// `task NAME { .. }` (or `root task`).
    Task,
}

impl SymbolKind {
    /// The kind in words.
    pub fn word(self) -> &'static str {
        match self {
            SymbolKind::Parameter => "parameter",
            SymbolKind::Let => "let",
            SymbolKind::Shape => "shape",
            SymbolKind::Task => "task",
        }
    }
}

/// A name a file declares.
#[derive(Clone, Debug, PartialEq)]
pub struct Symbol {
    /// The name.
    pub name: String,
    /// What it names.
    pub kind: SymbolKind,
    /// Where its name is written in the declaration.
    pub span: Span,
    /// Its `///` doc comment.
    pub doc: Option<String>,
    /// For a shape, its kind as written (`box`, `mesh`, ...).
    pub detail: Option<&'static str>,
}

/// Every parameter, `let`, shape and task the file declares, in the file's order of sections
/// (worlds' parameters and shapes, then `let`s, then tasks). A file with syntax errors gives the
/// declarations of the items that parse.
pub fn symbols(source: &str) -> Vec<Symbol> {
    let file = match crate::syntax::parse(source) {
        Ok((file, _)) => file,
        Err(_) => return Vec::new(),
    };
    let mut out = Vec::new();
    for world in &file.worlds {
        for p in &world.params {
            out.push(Symbol {
                name: p.name.name.clone(),
                kind: SymbolKind::Parameter,
                span: p.name.span,
                doc: p.doc.clone(),
                detail: None,
            });
        }
        for s in &world.shapes {
            if let ShapeDecl::Solid { kind, doc, name, .. } = s {
                out.push(Symbol {
                    name: name.name.clone(),
                    kind: SymbolKind::Shape,
                    span: name.span,
                    doc: doc.clone(),
                    detail: Some(kind.word()),
                });
            }
        }
    }
    for l in &file.lets {
        out.push(Symbol {
            name: l.name.name.clone(),
            kind: SymbolKind::Let,
            span: l.name.span,
            doc: l.doc.clone(),
            detail: None,
        });
    }
    for t in &file.tasks {
        out.push(Symbol {
            name: t.name.name.clone(),
            kind: SymbolKind::Task,
            span: t.name.span,
            doc: t.doc.clone(),
            detail: None,
        });
    }
    out
}

/// The language's words, for completion: items, sections' fields, clauses, shapes, functions,
/// directions, guards and units.
pub const KEYWORDS: &[&str] = &[
    "world",
    "probe",
    "belief",
    "root",
    "task",
    "let",
    "param",
    "correlate",
    "floor",
    "box",
    "cylinder",
    "capsule",
    "sphere",
    "convex",
    "mesh",
    "center",
    "size",
    "radius",
    "height",
    "length",
    "points",
    "file",
    "scale",
    "roll",
    "pitch",
    "yaw",
    "normal",
    "uniform",
    "in",
    "ball",
    "noise",
    "miss",
    "home",
    "speed",
    "press",
    "reach",
    "release",
    "contact",
    "offset",
    "particles",
    "resample",
    "when",
    "ess",
    "jitter",
    "seed",
    "children",
    "select",
    "greedy",
    "pomdp",
    "horizon",
    "goal",
    "localizes",
    "actions",
    "start",
    "at",
    "grid",
    "linspace",
    "move",
    "down",
    "up",
    "heading",
    "toward",
    "cone",
    "until",
    "within",
    "cost",
    "unit",
    "path_length",
    "expected_actions",
    "time",
    "constant",
    "sensor",
    "std",
    "entropy",
    "budget",
    "gain",
    "and",
    "or",
    "estimate",
    "min",
    "max",
    "abs",
    "sqrt",
    "sin",
    "cos",
    "m",
    "cm",
    "mm",
    "deg",
    "rad",
    "s",
];

#[cfg(test)]
mod tests {
    #[test]
    fn symbols_name_their_declarations() {
        let source = include_str!("../../hierarchies/peg_in_hole.hier");
        let symbols = super::symbols(source);
        let find = |n: &str| symbols.iter().find(|s| s.name == n).expect(n);
        let w = find("w");
        assert_eq!(w.kind, super::SymbolKind::Parameter);
        assert_eq!(&source[w.span.start..w.span.end], "w");
        assert_eq!(w.doc.as_deref(), Some("Table width along x."));
        let table = find("table");
        assert_eq!((table.kind, table.detail), (super::SymbolKind::Shape, Some("box")));
        let e = find("Detect_E");
        assert_eq!(e.kind, super::SymbolKind::Task);
        assert_eq!(&source[e.span.start..e.span.end], "Detect_E");
        assert!(source[..e.span.start].ends_with("task "), "the declaration, not a use");
    }

    #[test]
    fn every_keyword_is_a_word_of_the_grammar_or_a_unit() {
        let grammar = include_str!("../../grammar/seqasub.pest");
        for k in super::KEYWORDS {
            assert!(
                grammar.contains(&format!("\"{k}\""))
                    || [
                        "estimate", "min", "max", "abs", "sqrt", "sin", "cos", "m", "cm", "mm", "deg", "rad", "s",
                        "and", "or"
                    ]
                    .contains(k),
                "`{k}` is not in the grammar"
            );
        }
    }
}
