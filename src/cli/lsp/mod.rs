//! `seqasub lsp`: a language server over stdio (`lsp-server`'s message types read and written by
//! `wire.rs`, which bounds every size; `lsp-types` for the messages' contents). It keeps each open document's text (full synchronisation) and answers from it:
//! diagnostics on open and change (the codes, messages and helps of `seqasub check`, meshes read
//! below the document's directory), hover (a parameter's prior, unit and doc comment; a task's
//! kind, what it localises and its cost model; a shape's or a `let`'s doc), go to definition of
//! tasks, parameters, shapes and `let`s, completion (the language's words, the parameters and
//! `let`s; only tasks after `children` and in `T.contact`), and formatting through `seqasub fmt`.

mod wire;

use lsp_server::{Message, Notification, Request, RequestId, Response};
use lsp_types::notification::{Exit, Notification as _};
use lsp_types::request::Request as _;
use lsp_types::request::{Initialize, Shutdown};
use lsp_types::{
    CompletionItem, CompletionItemKind, CompletionOptions, CompletionResponse, Diagnostic, DiagnosticSeverity, Hover,
    HoverContents, HoverProviderCapability, InitializeParams, Location, MarkupContent, MarkupKind, NumberOrString,
    OneOf, Position, PublishDiagnosticsParams, Range, ServerCapabilities, TextDocumentSyncCapability,
    TextDocumentSyncKind, TextEdit, Uri,
};
use seqasub::tree::{CostModel, Dimension, TaskKind, TaskTree};
use seqasub_lang::outline::{Symbol, SymbolKind, symbols};
use std::collections::HashMap;
use std::io::{BufRead, Write};
use std::process::ExitCode;
use wire::Incoming;

/// The most bytes of a document the server reads (the limit of a `.hier` file).
const MAX_DOCUMENT: usize = 8 << 20;

/// One open document.
struct Document {
    text: String,
    /// The last tree the text compiled to.
    tree: Option<TaskTree>,
    /// Whether `tree` is the current text's: while the text has errors, hover reads the
    /// declarations as they are written now instead of the stale tree.
    fresh: bool,
}

pub fn lsp() -> ExitCode {
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    match serve(&mut stdin.lock(), &mut stdout.lock()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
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

/// A refused message: an error answer when it was a request whose id could be read, else a
/// line on stderr (which editors show in the server's log) and a message to the user.
fn refuse(output: &mut impl Write, id: Option<RequestId>, why: String) -> Result<(), String> {
    eprintln!("seqasub lsp: ignored {why}");
    let message = match id {
        Some(id) => Message::Response(Response::new_err(id, lsp_server::ErrorCode::InvalidRequest as i32, why)),
        None => Message::Notification(Notification::new(
            lsp_types::notification::ShowMessage::METHOD.to_string(),
            lsp_types::ShowMessageParams {
                typ: lsp_types::MessageType::ERROR,
                message: format!("seqasub lsp ignored {why}"),
            },
        )),
    };
    wire::write(output, message).map_err(|e| e.to_string())
}

/// One session: the initialize handshake, then requests and notifications until `exit`. The
/// exit is clean (`Ok`) only after a `shutdown`, as the protocol asks.
fn serve(input: &mut impl BufRead, output: &mut impl Write) -> Result<(), String> {
    let send = |output: &mut _, m: Message| wire::write(output, m).map_err(|e| e.to_string());
    loop {
        match wire::read(input).map_err(|e| e.to_string())? {
            Incoming::End => return Err("the client closed the connection before `initialize`".into()),
            Incoming::Refused { id, why } => refuse(output, id, why)?,
            Incoming::Message(Message::Request(r)) if r.method == Initialize::METHOD => {
                // The client's settings are not needed; reading them checks that they are an
                // initialize's.
                match serde_json::from_value::<InitializeParams>(r.params) {
                    Ok(_) => {
                        let result = lsp_types::InitializeResult {
                            capabilities: capabilities(),
                            server_info: Some(lsp_types::ServerInfo {
                                name: "seqasub".into(),
                                version: Some(env!("CARGO_PKG_VERSION").into()),
                            }),
                        };
                        send(output, Message::Response(Response::new_ok(r.id, result)))?;
                        break;
                    }
                    Err(e) => send(
                        output,
                        Message::Response(invalid(r.id, format!("the initialize request: {e}"))),
                    )?,
                }
            }
            Incoming::Message(Message::Request(r)) => send(
                output,
                Message::Response(Response::new_err(
                    r.id,
                    lsp_server::ErrorCode::ServerNotInitialized as i32,
                    "the server is not initialized".into(),
                )),
            )?,
            Incoming::Message(Message::Notification(n)) if n.method == Exit::METHOD => {
                return Err("`exit` before `initialize`".into());
            }
            Incoming::Message(_) => {}
        }
    }
    let mut documents: HashMap<String, Document> = HashMap::new();
    let mut shut_down = false;
    loop {
        match wire::read(input).map_err(|e| e.to_string())? {
            Incoming::End => return Err("the client closed the connection before `exit`".into()),
            Incoming::Refused { id, why } => refuse(output, id, why)?,
            Incoming::Message(Message::Request(request)) => {
                let response = if request.method == Shutdown::METHOD {
                    shut_down = true;
                    Response::new_ok(request.id, ())
                } else if shut_down {
                    Response::new_err(
                        request.id,
                        lsp_server::ErrorCode::InvalidRequest as i32,
                        "the server is shutting down".into(),
                    )
                } else {
                    answer(&documents, request)
                };
                send(output, Message::Response(response))?;
            }
            Incoming::Message(Message::Notification(n)) if n.method == Exit::METHOD => {
                return if shut_down {
                    Ok(())
                } else {
                    Err("`exit` before `shutdown`".into())
                };
            }
            Incoming::Message(Message::Notification(n)) => {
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
                    send(output, Message::Notification(note))?;
                }
            }
            Incoming::Message(Message::Response(_)) => {}
        }
    }
}

/// Apply a document notification; the document whose diagnostics are now due, if any.
fn update(documents: &mut HashMap<String, Document>, n: Notification) -> Option<String> {
    use lsp_types::notification::{DidChangeTextDocument, DidCloseTextDocument, DidOpenTextDocument};
    let set = |documents: &mut HashMap<String, Document>, uri: &Uri, text: String| {
        let text = if text.len() > MAX_DOCUMENT { String::new() } else { text };
        let tree = documents.remove(uri.as_str()).and_then(|d| d.tree);
        documents.insert(
            uri.as_str().to_string(),
            Document {
                text,
                tree,
                fresh: false,
            },
        );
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
            doc.fresh = true;
            meshes
        }
        Err(error) => {
            doc.fresh = false;
            error.into_diagnostics()
        }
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
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    // The byte after the last character that is not part of a word (which may be several bytes
    // long: `é`).
    let start = text[..at]
        .char_indices()
        .rev()
        .find(|(_, c)| !is_word(*c))
        .map_or(0, |(i, c)| i + c.len_utf8());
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
    let Some(s) = symbol_at(doc, p, &all) else {
        // Not a declared name: a keyword's line of the language reference.
        let (_, word) = word_at(&doc.text, offset(&doc.text, p))?;
        return keyword_doc(word).map(markdown);
    };
    let mut lines = Vec::new();
    // The compiled tree while it is the text's; while the text has errors, the declaration as
    // it is written now (`declared`).
    let tree = doc.tree.as_ref().filter(|_| doc.fresh);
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
                    let prior = if q.is_categorical() {
                        let values: Vec<String> = q
                            .categories
                            .iter()
                            .map(|c| format!("{} = {}", c.name, short(c.probability)))
                            .collect();
                        format!("categorical({})", values.join(", "))
                    } else if q.uniform {
                        format!(
                            "uniform({}, {})",
                            v(q.bounds.map_or(q.mean, |b| b.0)),
                            v(q.bounds.map_or(q.mean, |b| b.1))
                        )
                    } else {
                        format!("normal({}, {})", v(q.mean), v(q.std))
                    };
                    let bounds = match (q.uniform || q.is_categorical(), q.bounds) {
                        (false, Some((lo, hi))) => format!(" in [{}, {}]", v(lo), v(hi)),
                        _ => String::new(),
                    };
                    lines.push(format!("**parameter** `{}` ~ {prior}{bounds}", q.name));
                    lines.push(
                        match q.dimension {
                            _ if q.is_categorical() => "a discrete parameter: one of its values, chosen by `when`",
                            Dimension::Length => "a length",
                            Dimension::Angle => "an angle",
                            Dimension::Dimensionless => "a number",
                        }
                        .to_string(),
                    );
                }
                None => {
                    lines.push(format!("**parameter** `{}`", s.name));
                    lines.extend(declared(&doc.text, s));
                }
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
                None => {
                    lines.push(format!("**task** `{}`", s.name));
                    lines.extend(declared(&doc.text, s));
                }
            }
        }
        SymbolKind::Shape => {
            lines.push(format!("**{}** `{}`", s.detail.unwrap_or("shape"), s.name));
            lines.extend(declared(&doc.text, s));
        }
        SymbolKind::Frame => {
            lines.push(format!("**frame** `{}`", s.name));
            if let Some(t) = tree
                && let Some(i) = t.frames.iter().position(|f| f.name == s.name)
            {
                if let Some(p) = t.frames[i].parent {
                    lines.push(format!("stands in `{}`", t.frames[p].name));
                }
                let held: Vec<String> = t
                    .shapes
                    .iter()
                    .filter(|shape| shape.frame() == Some(i))
                    .filter_map(|shape| shape.name().map(|n| format!("`{n}`")))
                    .chain(
                        t.frames
                            .iter()
                            .filter(|f| f.parent == Some(i))
                            .map(|f| format!("`{}`", f.name)),
                    )
                    .collect();
                if !held.is_empty() {
                    lines.push(format!("holds {}", held.join(", ")));
                }
            }
        }
        SymbolKind::Let => {
            lines.push(format!("**let** `{}`", s.name));
            lines.extend(declared(&doc.text, s));
        }
    }
    if let Some(doc) = &s.doc {
        lines.push(doc.clone());
    }
    Some(markdown(lines.join("\n\n")))
}

fn markdown(value: String) -> Hover {
    Hover {
        contents: HoverContents::Markup(MarkupContent {
            kind: MarkupKind::Markdown,
            value,
        }),
        range: None,
    }
}

/// Longest line of a declaration a hover quotes.
const QUOTED_LINE: usize = 200;

/// A declaration as the text writes it, for a hover while the text does not compile: its line
/// and, for a task, its clauses' lines (children, localizes, cost, ...), in a code block.
fn declared(text: &str, s: &Symbol) -> Option<String> {
    let start = s.span.start.min(text.len());
    if !text.is_char_boundary(start) {
        return None;
    }
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let clip = |line: &str| -> String { line.trim().chars().take(QUOTED_LINE).collect() };
    let mut quoted = vec![clip(&text[line_start..line_end])];
    if s.kind == SymbolKind::Task {
        // The task's own clauses: the lines at depth one of its braces.
        let mut depth = 0usize;
        for line in text[line_start..].lines() {
            let trimmed = line.trim();
            if depth == 1
                && seqasub_lang::words::TASK_CLAUSES
                    .iter()
                    .any(|c| trimmed.split_whitespace().next() == Some(c))
                && !trimmed.starts_with("actions")
            {
                quoted.push(clip(trimmed));
            }
            depth += line.matches('{').count();
            depth = depth.saturating_sub(line.matches('}').count());
            if depth == 0 && line.contains('}') {
                break;
            }
        }
    }
    Some(format!("```hier\n{}\n```", quoted.join("\n")))
}

/// The language reference, whose tables give each keyword's line.
const REFERENCE: &str = include_str!("../../../docs/language.md");

/// A keyword's row of the language reference's tables: the form it is written in, and what it
/// means (`noise S`: standard deviation of the measured distance).
fn keyword_doc(word: &str) -> Option<String> {
    if !seqasub_lang::words::all().contains(&word) {
        return None;
    }
    REFERENCE.lines().filter(|l| l.starts_with("| `")).find_map(|row| {
        let cells: Vec<&str> = row.trim().trim_matches('|').split(" | ").map(str::trim).collect();
        let (first, rest) = cells.split_first()?;
        // The forms the first cell writes in backticks, each named by its first word.
        let form = first
            .split('`')
            .skip(1)
            .step_by(2)
            .find(|form| form.split(|c: char| !is_word(c)).next() == Some(word))?;
        Some(format!("`{form}`: {}", rest.join(" | ")))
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
    // `KIND NAME in F` names a frame.
    let words: Vec<&str> = before.split_whitespace().collect();
    if before.ends_with(' ') && words.len() == 3 && words[2] == "in" && words[0] != "param" {
        return all
            .iter()
            .filter(|s| s.kind == SymbolKind::Frame)
            .map(|s| item(&s.name, CompletionItemKind::MODULE, Some("frame".into())))
            .collect();
    }
    // `when kind == V` names one of the discrete parameter's values.
    if words.len() == 3 && words[0] == "when" && words[2] == "==" && before.ends_with(' ') {
        let param = doc
            .tree
            .as_ref()
            .and_then(|t| t.params.iter().find(|q| q.name == words[1]));
        return param
            .map(|q| {
                q.categories
                    .iter()
                    .map(|c| {
                        item(
                            &c.name,
                            CompletionItemKind::ENUM_MEMBER,
                            Some(format!("p = {}", short(c.probability))),
                        )
                    })
                    .collect()
            })
            .unwrap_or_default();
    }
    let blocks = open_blocks(&doc.text, at);
    let header = |b: &str| b.split_whitespace().next().unwrap_or("").to_string();
    let inner = blocks.last().map(|b| header(b)).unwrap_or_default();
    // The task being edited: `task NAME {` or `root task NAME {` among the open blocks.
    let editing = blocks.iter().find_map(|b| {
        let mut w = b.split_whitespace().skip_while(|w| *w == "root");
        (w.next() == Some("task")).then(|| w.next().unwrap_or("").to_string())
    });
    // `children A, B`, `after A` and `start at T.contact` name tasks: other tasks than the one
    // being edited (and the root, which is nobody's child), each once.
    if before.starts_with("children")
        || before.starts_with("after")
        || before.ends_with("at ")
        || before.contains(" at ") && !before.contains('.')
    {
        let listed: Vec<&str> = before
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|w| !w.is_empty())
            .collect();
        let root = root_task(&doc.text);
        return all
            .iter()
            .filter(|s| s.kind == SymbolKind::Task)
            .filter(|s| editing.as_deref() != Some(s.name.as_str()))
            .filter(|s| !(before.starts_with("children") && root.as_deref() == Some(s.name.as_str())))
            .filter(|s| !listed.contains(&s.name.as_str()))
            .map(|s| item(&s.name, CompletionItemKind::CLASS, Some("task".into())))
            .collect();
    }
    // At the start of a clause, the words the enclosing block takes there.
    let clause_start = words.is_empty() || words.len() == 1 && !before.ends_with(' ');
    if clause_start {
        use seqasub_lang::words;
        let field = |label: &str| item(label, CompletionItemKind::FIELD, Some(format!("{inner} field")));
        let fields: Option<Vec<&str>> = match inner.as_str() {
            "" => Some(words::ITEMS.to_vec()),
            "probe" => Some(words::PROBE_FIELDS.to_vec()),
            "belief" => Some(words::BELIEF_FIELDS.to_vec()),
            "sensor" => Some(words::SENSOR_FIELDS.to_vec()),
            "frame" => Some(words::FRAME_FIELDS.to_vec()),
            "world" | "when" => Some(
                words::WORLD_ITEMS
                    .iter()
                    .copied()
                    .chain(words::SOLIDS.iter().map(|k| k.word))
                    .collect(),
            ),
            "task" | "root" => Some(words::TASK_CLAUSES.to_vec()),
            "actions" => Some(vec!["start", "move"]),
            kind => words::solid(kind).map(|k| k.fields.to_vec()),
        };
        if let Some(fields) = fields {
            return fields.into_iter().map(field).collect();
        }
    }
    let mut items: Vec<CompletionItem> = seqasub_lang::words::all()
        .into_iter()
        .map(|k| item(k, CompletionItemKind::KEYWORD, None))
        .collect();
    for s in &all {
        match s.kind {
            SymbolKind::Parameter => items.push(item(&s.name, CompletionItemKind::VARIABLE, Some("parameter".into()))),
            SymbolKind::Let => items.push(item(&s.name, CompletionItemKind::CONSTANT, Some("let".into()))),
            SymbolKind::Task | SymbolKind::Shape | SymbolKind::Frame => {}
        }
    }
    items
}

/// The headers of the blocks open at byte `at` (`probe`, `task Detect_Z`, `actions 10`, `box
/// table`, ...), outermost first: the text before each unmatched `{` back to the line's start or
/// the previous brace, comments and strings skipped.
fn open_blocks(text: &str, at: usize) -> Vec<String> {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let mut stack: Vec<String> = Vec::new();
    let mut header_start = 0usize;
    let bytes = &text.as_bytes()[..at];
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'\n' => header_start = i + 1,
            b'{' => {
                stack.push(text[header_start..i].trim().to_string());
                header_start = i + 1;
            }
            b'}' => {
                stack.pop();
                header_start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    stack
}

/// The name of the task declared `root task NAME`, if any.
fn root_task(text: &str) -> Option<String> {
    text.lines().find_map(|l| {
        let mut w = l.split_whitespace();
        (w.next() == Some("root") && w.next() == Some("task"))
            .then(|| w.next().map(|n| n.trim_end_matches('{').to_string()))?
    })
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
        // Regression (issue 33): a word right after a multi-byte character panicked.
        let text = "// caf\u{e9}\nz\u{1f980}x \u{e9}t\u{e9}";
        for at in 0..=text.len() + 2 {
            let _ = word_at(text, at);
            let p = position(text, at);
            let o = offset(text, p);
            assert!(text.is_char_boundary(o) && o <= text.len(), "{at}");
        }
        assert_eq!(word_at(text, text.len()), None);
        let x = text.find('x').expect("x");
        assert_eq!(word_at(text, x), Some((x, "x")));
        // The crab is two UTF-16 units: the column of `x` counts it twice.
        assert_eq!(position(text, x), Position::new(1, 3));
        assert_eq!(offset(text, Position::new(1, 3)), x);
        assert_eq!(
            offset(text, Position::new(1, 2)),
            x,
            "inside the surrogate pair: the next character"
        );
        assert_eq!(file_path("file:///a%20b/c.hier"), Some("/a b/c.hier".into()));
    }
}
