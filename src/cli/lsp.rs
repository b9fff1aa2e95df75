//! `seqasub lsp`: a language server over stdio (`lsp-server` for the transport, `lsp-types` for
//! the messages). It keeps each open document's text (full synchronisation) and answers from it:
//! diagnostics on open and change (the codes, messages and helps of `seqasub check`, meshes read
//! below the document's directory), hover (a parameter's prior, unit and doc comment; a task's
//! kind, what it localises and its cost model; a shape's or a `let`'s doc), go to definition of
//! tasks, parameters, shapes and `let`s, completion (the language's words, the parameters and
//! `let`s; only tasks after `children` and in `T.contact`), and formatting through `seqasub fmt`.

use lsp_server::{Connection, Message, Notification, Request, RequestId, Response};
use lsp_types::notification::Notification as _;
use lsp_types::request::Request as _;
use lsp_types::{
    CompletionItem, CompletionItemKind, CompletionOptions, CompletionResponse, Diagnostic, DiagnosticSeverity, Hover,
    HoverContents, HoverProviderCapability, InitializeParams, Location, MarkupContent, MarkupKind, NumberOrString,
    OneOf, Position, PublishDiagnosticsParams, Range, ServerCapabilities, TextDocumentSyncCapability,
    TextDocumentSyncKind, TextEdit, Uri,
};
use seqasub::tree::{CostModel, Dimension, TaskKind, TaskTree};
use seqasub_lang::outline::{Symbol, SymbolKind, symbols};
use std::collections::HashMap;
use std::process::ExitCode;

/// The most bytes of a document the server reads (the limit of a `.hier` file).
const MAX_DOCUMENT: usize = 8 << 20;

/// One open document.
struct Document {
    text: String,
    /// The last tree the text compiled to (hover keeps working while the text is broken).
    tree: Option<TaskTree>,
}

pub fn lsp() -> ExitCode {
    let (connection, threads) = Connection::stdio();
    let result = serve(&connection);
    drop(connection);
    let joined = threads.join();
    match (result, joined) {
        (Ok(()), Ok(())) => ExitCode::SUCCESS,
        (Err(e), _) => {
            eprintln!("error: seqasub lsp: {e}");
            ExitCode::from(1)
        }
        (_, Err(e)) => {
            eprintln!("error: seqasub lsp: {e}");
            ExitCode::from(1)
        }
    }
}

fn capabilities() -> ServerCapabilities {
    ServerCapabilities {
        text_document_sync: Some(TextDocumentSyncCapability::Kind(TextDocumentSyncKind::FULL)),
        hover_provider: Some(HoverProviderCapability::Simple(true)),
        definition_provider: Some(OneOf::Left(true)),
        completion_provider: Some(CompletionOptions {
            trigger_characters: Some(vec![".".into(), " ".into()]),
            ..CompletionOptions::default()
        }),
        document_formatting_provider: Some(OneOf::Left(true)),
        ..ServerCapabilities::default()
    }
}

fn serve(connection: &Connection) -> Result<(), String> {
    let caps = serde_json::to_value(capabilities()).map_err(|e| e.to_string())?;
    let params = connection.initialize(caps).map_err(|e| e.to_string())?;
    // The client's settings are not needed; reading them checks that they are an initialize's.
    let _: InitializeParams = serde_json::from_value(params).map_err(|e| format!("the initialize request: {e}"))?;
    let mut documents: HashMap<String, Document> = HashMap::new();
    for message in &connection.receiver {
        match message {
            Message::Request(request) => {
                if connection.handle_shutdown(&request).map_err(|e| e.to_string())? {
                    return Ok(());
                }
                let response = answer(&documents, request);
                connection
                    .sender
                    .send(Message::Response(response))
                    .map_err(|e| e.to_string())?;
            }
            Message::Notification(n) => {
                if let Some(uri) = update(&mut documents, n)
                    && let Some(doc) = documents.get_mut(&uri)
                {
                    let diagnostics = diagnose(&uri, doc);
                    let params = PublishDiagnosticsParams {
                        uri: uri.parse::<Uri>().map_err(|e| e.to_string())?,
                        diagnostics,
                        version: None,
                    };
                    let note =
                        Notification::new(lsp_types::notification::PublishDiagnostics::METHOD.to_string(), params);
                    connection
                        .sender
                        .send(Message::Notification(note))
                        .map_err(|e| e.to_string())?;
                }
            }
            Message::Response(_) => {}
        }
    }
    Ok(())
}

/// Apply a document notification; the document whose diagnostics are now due, if any.
fn update(documents: &mut HashMap<String, Document>, n: Notification) -> Option<String> {
    use lsp_types::notification::{DidChangeTextDocument, DidCloseTextDocument, DidOpenTextDocument};
    let set = |documents: &mut HashMap<String, Document>, uri: &Uri, text: String| {
        let text = if text.len() > MAX_DOCUMENT { String::new() } else { text };
        let tree = documents.remove(uri.as_str()).and_then(|d| d.tree);
        documents.insert(uri.as_str().to_string(), Document { text, tree });
        Some(uri.as_str().to_string())
    };
    match n.method.as_str() {
        DidOpenTextDocument::METHOD => {
            let p: lsp_types::DidOpenTextDocumentParams = serde_json::from_value(n.params).ok()?;
            set(documents, &p.text_document.uri, p.text_document.text)
        }
        DidChangeTextDocument::METHOD => {
            let p: lsp_types::DidChangeTextDocumentParams = serde_json::from_value(n.params).ok()?;
            // Full synchronisation: the last change is the whole text.
            let text = p.content_changes.into_iter().last()?.text;
            set(documents, &p.text_document.uri, text)
        }
        DidCloseTextDocument::METHOD => {
            let p: lsp_types::DidCloseTextDocumentParams = serde_json::from_value(n.params).ok()?;
            documents.remove(p.text_document.uri.as_str());
            None
        }
        _ => None,
    }
}

/// The document's diagnostics, as `seqasub check` reports them (its meshes read below the
/// document's directory when it is a file).
fn diagnose(uri: &str, doc: &mut Document) -> Vec<Diagnostic> {
    let found = match seqasub::compile(&doc.text) {
        Ok(mut tree) => {
            let meshes = match file_path(uri) {
                Some(path) => super::source::load_meshes(&mut tree, &path).err().unwrap_or_default(),
                None => Vec::new(),
            };
            doc.tree = Some(tree);
            meshes
        }
        Err(error) => error.into_diagnostics(),
    };
    found.iter().map(|d| to_lsp(&doc.text, d)).collect()
}

fn to_lsp(text: &str, d: &seqasub_lang::Diagnostic) -> Diagnostic {
    let span = d.span();
    let mut message = d.message();
    if let Some(help) = d.help() {
        message.push_str("\nhelp: ");
        message.push_str(&help);
    }
    Diagnostic {
        range: Range::new(position(text, span.start), position(text, span.end)),
        severity: Some(DiagnosticSeverity::ERROR),
        code: Some(NumberOrString::String(d.code().to_string())),
        source: Some("seqasub".into()),
        message,
        ..Diagnostic::default()
    }
}

/// A `file://` URI's path.
fn file_path(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file://")?;
    let mut bytes = Vec::new();
    let raw = rest.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' && i + 2 < raw.len() {
            let hex = std::str::from_utf8(&raw[i + 1..i + 3]).ok()?;
            bytes.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            bytes.push(raw[i]);
            i += 1;
        }
    }
    Some(std::path::PathBuf::from(String::from_utf8(bytes).ok()?))
}

/// The LSP position (line, UTF-16 column) of a byte offset.
fn position(text: &str, offset: usize) -> Position {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count();
    let column: usize = before.rsplit('\n').next().map_or(0, |l| l.encode_utf16().count());
    Position::new(line as u32, column as u32)
}

/// The byte offset of an LSP position (clamped to its line and the text).
fn offset(text: &str, p: Position) -> usize {
    let mut start = 0;
    for _ in 0..p.line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let mut units = 0u32;
    for (i, c) in text[start..line_end].char_indices() {
        if units >= p.character {
            return start + i;
        }
        units += c.len_utf16() as u32;
    }
    line_end
}

fn is_word(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The identifier at a byte offset, with its start.
fn word_at(text: &str, at: usize) -> Option<(usize, &str)> {
    let at = at.min(text.len());
    let start = text[..at].rfind(|c: char| !is_word(c)).map_or(0, |i| i + 1);
    let end = text[at..].find(|c: char| !is_word(c)).map_or(text.len(), |i| at + i);
    (start < end).then(|| (start, &text[start..end]))
}

fn answer(documents: &HashMap<String, Document>, request: Request) -> Response {
    use lsp_types::request::{Completion, Formatting, GotoDefinition, HoverRequest};
    let id = request.id.clone();
    let result = match request.method.as_str() {
        HoverRequest::METHOD => serde_json::from_value::<lsp_types::HoverParams>(request.params)
            .map_err(|e| e.to_string())
            .map(|p| {
                let d = &p.text_document_position_params;
                documents
                    .get(d.text_document.uri.as_str())
                    .and_then(|doc| hover(doc, d.position))
            })
            .and_then(|v| serde_json::to_value(v).map_err(|e| e.to_string())),
        GotoDefinition::METHOD => serde_json::from_value::<lsp_types::GotoDefinitionParams>(request.params)
            .map_err(|e| e.to_string())
            .map(|p| {
                let d = &p.text_document_position_params;
                documents
                    .get(d.text_document.uri.as_str())
                    .and_then(|doc| definition(doc, d.position))
                    .map(|range| Location::new(d.text_document.uri.clone(), range))
            })
            .and_then(|v| serde_json::to_value(v).map_err(|e| e.to_string())),
        Completion::METHOD => serde_json::from_value::<lsp_types::CompletionParams>(request.params)
            .map_err(|e| e.to_string())
            .map(|p| {
                let d = &p.text_document_position;
                documents
                    .get(d.text_document.uri.as_str())
                    .map(|doc| CompletionResponse::Array(complete(doc, d.position)))
            })
            .and_then(|v| serde_json::to_value(v).map_err(|e| e.to_string())),
        Formatting::METHOD => serde_json::from_value::<lsp_types::DocumentFormattingParams>(request.params)
            .map_err(|e| e.to_string())
            .map(|p| documents.get(p.text_document.uri.as_str()).and_then(format))
            .and_then(|v| serde_json::to_value(v).map_err(|e| e.to_string())),
        other => {
            return Response::new_err(
                id,
                lsp_server::ErrorCode::MethodNotFound as i32,
                format!("seqasub lsp does not answer `{other}`"),
            );
        }
    };
    match result {
        Ok(value) => Response::new_ok(id, value),
        Err(message) => invalid(id, message),
    }
}

fn invalid(id: RequestId, message: String) -> Response {
    Response::new_err(id, lsp_server::ErrorCode::InvalidParams as i32, message)
}

/// The declaration named by the word at a position.
fn symbol_at<'d>(doc: &Document, p: Position, all: &'d [Symbol]) -> Option<&'d Symbol> {
    let (_, word) = word_at(&doc.text, offset(&doc.text, p))?;
    all.iter().find(|s| s.name == word)
}

fn hover(doc: &Document, p: Position) -> Option<Hover> {
    let all = symbols(&doc.text);
    let s = symbol_at(doc, p, &all)?;
    let mut lines = Vec::new();
    let tree = doc.tree.as_ref();
    match s.kind {
        SymbolKind::Parameter => {
            let param = tree.and_then(|t| t.params.iter().find(|q| q.name == s.name));
            match param {
                Some(q) => {
                    let (unit, scale) = match q.dimension {
                        Dimension::Length => (" m", 1.0),
                        Dimension::Angle => (" deg", 180.0 / std::f64::consts::PI),
                        Dimension::Dimensionless => ("", 1.0),
                    };
                    let v = |x: f64| format!("{}{unit}", short(x * scale));
                    let prior = if q.uniform {
                        format!(
                            "uniform({}, {})",
                            v(q.bounds.map_or(q.mean, |b| b.0)),
                            v(q.bounds.map_or(q.mean, |b| b.1))
                        )
                    } else {
                        format!("normal({}, {})", v(q.mean), v(q.std))
                    };
                    let bounds = match (q.uniform, q.bounds) {
                        (false, Some((lo, hi))) => format!(" in [{}, {}]", v(lo), v(hi)),
                        _ => String::new(),
                    };
                    lines.push(format!("**parameter** `{}` ~ {prior}{bounds}", q.name));
                    lines.push(
                        match q.dimension {
                            Dimension::Length => "a length",
                            Dimension::Angle => "an angle",
                            Dimension::Dimensionless => "a number",
                        }
                        .to_string(),
                    );
                }
                None => lines.push(format!("**parameter** `{}`", s.name)),
            }
        }
        SymbolKind::Task => {
            let task = tree.and_then(|t| t.tasks.iter().position(|q| q.name == s.name).map(|i| (t, i)));
            match task {
                Some((t, i)) => {
                    let q = &t.tasks[i];
                    let kind = match &q.kind {
                        TaskKind::Higher { children, .. } => format!(
                            "higher-level task over {}",
                            children
                                .iter()
                                .map(|&c| format!("`{}`", t.tasks[c].name))
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                        TaskKind::Lower { .. } => {
                            format!("lower-level task, {} candidate actions", q.candidate_count())
                        }
                    };
                    let root = if t.root == i { "root " } else { "" };
                    lines.push(format!("**{root}task** `{}`: {kind}", q.name));
                    if !q.localizes.is_empty() {
                        lines.push(format!(
                            "localizes {}",
                            q.localizes
                                .iter()
                                .map(|&p| t.params[p].name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ));
                    }
                    {
                        lines.push(format!(
                            "cost {}",
                            match q.cost {
                                CostModel::Unit => "unit",
                                CostModel::PathLength => "path_length",
                                CostModel::ExpectedActions => "expected_actions",
                                CostModel::Time => "time",
                                CostModel::Constant(_) => "constant",
                                CostModel::SumOfChildren => "the sum of its children's",
                            }
                        ));
                    }
                }
                None => lines.push(format!("**task** `{}`", s.name)),
            }
        }
        SymbolKind::Shape => lines.push(format!("**{}** `{}`", s.detail.unwrap_or("shape"), s.name)),
        SymbolKind::Let => lines.push(format!("**let** `{}`", s.name)),
    }
    if let Some(doc) = &s.doc {
        lines.push(doc.clone());
    }
    Some(Hover {
        contents: HoverContents::Markup(MarkupContent {
            kind: MarkupKind::Markdown,
            value: lines.join("\n\n"),
        }),
        range: None,
    })
}

/// A number without trailing zeros.
fn short(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" {
        "0".into()
    } else {
        s.to_string()
    }
}

fn definition(doc: &Document, p: Position) -> Option<Range> {
    let all = symbols(&doc.text);
    let s = symbol_at(doc, p, &all)?;
    Some(Range::new(
        position(&doc.text, s.span.start),
        position(&doc.text, s.span.end),
    ))
}

fn complete(doc: &Document, p: Position) -> Vec<CompletionItem> {
    let at = offset(&doc.text, p);
    let line_start = doc.text[..at].rfind('\n').map_or(0, |i| i + 1);
    let before = doc.text[line_start..at].trim_start();
    let all = symbols(&doc.text);
    let item = |label: &str, kind: CompletionItemKind, detail: Option<String>| CompletionItem {
        label: label.to_string(),
        kind: Some(kind),
        detail,
        ..CompletionItem::default()
    };
    let tasks = || {
        all.iter()
            .filter(|s| s.kind == SymbolKind::Task)
            .map(|s| item(&s.name, CompletionItemKind::CLASS, Some("task".into())))
            .collect::<Vec<_>>()
    };
    // `children A, B` and `start at T.contact` name tasks.
    if before.starts_with("children") || before.ends_with("at ") || before.contains(" at ") && !before.contains('.') {
        return tasks();
    }
    let mut items: Vec<CompletionItem> = seqasub_lang::words::all()
        .into_iter()
        .map(|k| item(k, CompletionItemKind::KEYWORD, None))
        .collect();
    for s in &all {
        match s.kind {
            SymbolKind::Parameter => items.push(item(&s.name, CompletionItemKind::VARIABLE, Some("parameter".into()))),
            SymbolKind::Let => items.push(item(&s.name, CompletionItemKind::CONSTANT, Some("let".into()))),
            SymbolKind::Task | SymbolKind::Shape => {}
        }
    }
    items
}

fn format(doc: &Document) -> Option<Vec<TextEdit>> {
    let formatted = seqasub_lang::format(&doc.text).ok()?;
    if formatted == doc.text {
        return Some(Vec::new());
    }
    let end = position(&doc.text, doc.text.len());
    Some(vec![TextEdit::new(Range::new(Position::new(0, 0), end), formatted)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_utf16_units_and_round_trip() {
        let text = "a\nb°c d\n";
        let p = position(text, text.find('c').expect("c"));
        assert_eq!(p, Position::new(1, 2));
        assert_eq!(offset(text, p), text.find('c').expect("c"));
        assert_eq!(offset(text, Position::new(9, 9)), text.len());
        assert_eq!(word_at("task Detect_E {", 7), Some((5, "Detect_E")));
        assert_eq!(file_path("file:///a%20b/c.hier"), Some("/a b/c.hier".into()));
    }
}
