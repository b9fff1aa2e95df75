//! What a file declares, for editors: every parameter, `let`, frame, shape and task with the span of its
//! name and its doc comment ([`symbols`]); the words of the language are in `crate::words`.
//! Items that do not parse declare nothing here (their syntax errors say why).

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
    /// `frame NAME { .. }` in a world.
    Frame,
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
            SymbolKind::Frame => "frame",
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

/// Every parameter, `let`, frame, shape and task the file declares, in the file's order of
/// sections (worlds' parameters, frames and shapes, then `let`s, then tasks). A file with syntax errors gives the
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
        for f in &world.frames {
            out.push(Symbol {
                name: f.name.name.clone(),
                kind: SymbolKind::Frame,
                span: f.name.span,
                doc: f.doc.clone(),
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
}
