//! `seqasub fmt`: one canonical layout of a file that parses. The text is cut into tokens (every
//! comment and doc comment among them) and written again with canonical spaces and line breaks;
//! the parse tree says where a clause starts, which braces open a block and which `-` is unary.
//! Only spaces and line breaks change (and `5mm` becomes `5 mm`), so the file compiles to the same
//! tree; the layout depends on the tokens and the tree alone, not on the old layout (but for blank
//! lines, kept at most one, and line breaks inside brackets), so formatting is idempotent.
//!
//! The layout: items at column 0 with a blank line between them; `world`, `probe`, `belief`,
//! tasks, `actions` and `when` blocks one clause a line, indented by two spaces; the keys of `probe` and
//! `belief` fields padded so that their values align; a solid's fields and a task's `sensor` on
//! one line, two spaces apart, unless that line would pass 100 columns; trailing comments of
//! neighbouring lines aligned.

use super::parser::{HierParser, Rule};
use pest::Parser as _;
use pest::iterators::Pair;
use std::collections::{HashMap, HashSet};

/// The widest line a solid's fields or a `sensor` are kept on.
const WIDTH: usize = 100;

/// The longest key of a `probe` or `belief` field whose value is aligned with the others'.
const ALIGNED_KEY: usize = 9;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Word,
    Number,
    Text,
    Doc,
    Comment,
    Punct,
}

#[derive(Clone, Debug)]
struct Token {
    start: usize,
    end: usize,
    kind: Kind,
    text: String,
    /// Line breaks between the previous token and this one in the old text.
    breaks: usize,
}

/// Cut the text into tokens. The text parsed, so every character outside comments and quoted
/// paths is a word, a number or punctuation.
fn tokens(source: &str) -> Vec<Token> {
    let bytes = source.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut out = Vec::new();
    let mut i = 0;
    let mut breaks = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if b == b'\n' {
            breaks += 1;
            i += 1;
            continue;
        }
        if b.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        let kind = if b == b'/' && bytes.get(i + 1) == Some(&b'/') {
            let doc = bytes.get(i + 2) == Some(&b'/');
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            if doc { Kind::Doc } else { Kind::Comment }
        } else if b == b'"' {
            i += 1;
            while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                i += 1;
            }
            i = (i + 1).min(bytes.len());
            Kind::Text
        } else if b.is_ascii_digit() {
            while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
                i += 1;
            }
            // An exponent: `e`, an optional sign, digits.
            if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
                let mut j = i + 1;
                if j < bytes.len() && (bytes[j] == b'+' || bytes[j] == b'-') {
                    j += 1;
                }
                if j < bytes.len() && bytes[j].is_ascii_digit() {
                    while j < bytes.len() && bytes[j].is_ascii_digit() {
                        j += 1;
                    }
                    i = j;
                }
            }
            Kind::Number
        } else if word(b) {
            while i < bytes.len() && word(bytes[i]) {
                i += 1;
            }
            Kind::Word
        } else if (b == b'+' && bytes.get(i + 1) == Some(&b'-'))
            || ((b == b'<' || b == b'>' || b == b'=') && bytes.get(i + 1) == Some(&b'='))
        {
            // `+-`, `<=`, `>=` and `==` are one token each.
            i += 2;
            Kind::Punct
        } else {
            // One character (the parse guarantees ASCII punctuation here).
            i += source[i..].chars().next().map_or(1, char::len_utf8);
            Kind::Punct
        };
        let text = source[start..i].trim_end().to_string();
        out.push(Token {
            start,
            end: i,
            kind,
            text,
            breaks,
        });
        breaks = 0;
    }
    out
}

/// What the parse tree says of the tokens, by the offset where a token starts.
#[derive(Default)]
struct Shape {
    /// Tokens that start an item or a clause: a new line.
    clause: HashSet<usize>,
    /// Tokens that start a top-level item: a blank line before.
    item: HashSet<usize>,
    /// The spans of `world`, `probe`, `belief`, tasks and `actions`.
    block_spans: Vec<(usize, usize)>,
    /// The spans of solids and `sensor`s.
    inline_spans: Vec<(usize, usize)>,
    /// Braces that open (and close) a block of one clause a line.
    block: HashSet<usize>,
    /// Braces of a solid's fields or a `sensor`: the offsets of the open and close brace.
    inline: Vec<(usize, usize)>,
    /// Tokens that start a field inside such braces.
    field: HashSet<usize>,
    /// A `-` that negates.
    unary: HashSet<usize>,
    /// A `(` that opens a call's or a keyword's arguments: no space before.
    call: HashSet<usize>,
    /// Ranges read as one token (`cm/s`, `release offset`), with the text to write.
    merge: Vec<(usize, usize, String)>,
    /// The spaces after the token that ends here (a key of `probe` or `belief`, to align values).
    pad: HashMap<usize, usize>,
}

fn start_of(pair: &Pair<Rule>) -> usize {
    pair.as_span().start()
}

/// The offset of the first non-space byte at or after `at`, skipping comments too.
fn first_token_at(source: &str, mut at: usize) -> usize {
    let bytes = source.as_bytes();
    while at < bytes.len() {
        if bytes[at].is_ascii_whitespace() {
            at += 1;
        } else if bytes[at] == b'/' && bytes.get(at + 1) == Some(&b'/') && bytes.get(at + 2) != Some(&b'/') {
            while at < bytes.len() && bytes[at] != b'\n' {
                at += 1;
            }
        } else {
            break;
        }
    }
    at
}

/// The tokens of a span (tokens are in order: found by bisection).
fn within(toks: &[Token], (start, end): (usize, usize)) -> &[Token] {
    let first = toks.partition_point(|t| t.start < start);
    let last = toks.partition_point(|t| t.start < end);
    &toks[first..last.max(first)]
}

/// The first `{` and the last `}` among the tokens of a span (not in its doc comments).
fn braces(toks: &[Token], span: (usize, usize)) -> Option<(usize, usize)> {
    let inside = within(toks, span);
    let open = inside.iter().find(|t| t.kind == Kind::Punct && t.text == "{")?.start;
    let close = inside
        .iter()
        .rev()
        .find(|t| t.kind == Kind::Punct && t.text == "}")?
        .start;
    Some((open, close))
}

fn describe(source: &str, pair: Pair<Rule>, shape: &mut Shape) {
    let rule = pair.as_rule();
    let start = first_token_at(source, start_of(&pair));
    match rule {
        Rule::world | Rule::probe | Rule::belief | Rule::task | Rule::let_decl => {
            shape.clause.insert(start);
            shape.item.insert(start);
        }
        Rule::param
        | Rule::correlate
        | Rule::constraint
        | Rule::frame_decl
        | Rule::when_block
        | Rule::when_shape
        | Rule::shape
        | Rule::children
        | Rule::after
        | Rule::select
        | Rule::goal
        | Rule::localizes
        | Rule::actions
        | Rule::cost
        | Rule::until
        | Rule::sensor
        | Rule::start
        | Rule::motion
        | Rule::belief_field => {
            shape.clause.insert(start);
        }
        Rule::shape_field => {
            shape.field.insert(start);
        }
        Rule::neg => {
            shape.unary.insert(start);
        }
        Rule::unit => {
            let span = pair.as_span();
            shape.merge.push((span.start(), span.end(), span.as_str().to_string()));
        }
        Rule::offset_key => {
            let span = pair.as_span();
            let words: Vec<&str> = span.as_str().split_whitespace().collect();
            shape.merge.push((span.start(), span.end(), words.join(" ")));
        }
        Rule::call => {
            // The ident, then its `(`.
            if let Some(ident) = pair.clone().into_inner().next() {
                let after = ident.as_span().end();
                shape.call.insert(first_token_at(source, after));
            }
        }
        _ => {}
    }
    let span = (pair.as_span().start(), pair.as_span().end());
    match rule {
        Rule::world | Rule::probe | Rule::belief | Rule::task | Rule::actions | Rule::when_block => {
            shape.block_spans.push(span)
        }
        Rule::solid_shape | Rule::frame_decl | Rule::sensor => shape.inline_spans.push(span),
        _ => {}
    }
    // The fields of `probe` and `belief` (and of a `sensor`, one line): keys padded in a block.
    if matches!(rule, Rule::probe | Rule::belief) {
        let keys: Vec<(usize, usize, usize)> = pair
            .clone()
            .into_inner()
            .filter(|p| matches!(p.as_rule(), Rule::probe_field | Rule::belief_field))
            .filter_map(|field| field.into_inner().next())
            .map(|key| {
                let words: Vec<&str> = key.as_str().split_whitespace().collect();
                (start_of(&key), key.as_span().end(), words.join(" ").len())
            })
            .collect();
        // Keys of several words (`release offset`, `resample when ess <`) take no part.
        let short = |w: usize| w <= ALIGNED_KEY;
        let widest = keys.iter().map(|(_, _, w)| *w).filter(|w| short(*w)).max().unwrap_or(0);
        for (at, end, width) in keys {
            shape.clause.insert(at);
            if short(width) {
                shape.pad.insert(end, widest - width);
            }
        }
    }
    if rule == Rule::sensor {
        for field in pair.clone().into_inner().filter(|p| p.as_rule() == Rule::probe_field) {
            shape.field.insert(start_of(&field));
        }
    }
    // Keywords whose arguments follow in parentheses: `normal(`, `std(`, `pomdp(`, ...
    if matches!(
        rule,
        Rule::normal_prior
            | Rule::uniform_prior
            | Rule::categorical_prior
            | Rule::term_mode
            | Rule::start_uniform
            | Rule::start_linspace
            | Rule::start_grid
            | Rule::angle_uniform
            | Rule::angle_linspace
            | Rule::dir_cone
            | Rule::term_std
            | Rule::term_entropy
            | Rule::term_prob
            | Rule::select_pomdp
    ) && let Some(paren) = source[start..pair.as_span().end()].find('(')
    {
        shape.call.insert(start + paren);
    }
    for inner in pair.into_inner() {
        describe(source, inner, shape);
    }
}

/// One line of output: its indentation (in levels), its code and a trailing comment.
struct Line {
    indent: usize,
    code: String,
    comment: Option<String>,
}

/// The spaces between two tokens on one line.
fn gap(prev: &Token, next: &Token, shape: &Shape) -> &'static str {
    let p = prev.text.as_str();
    let n = next.text.as_str();
    if p == "{" || n == "}" {
        return " ";
    }
    if shape.field.contains(&next.start) {
        return "  ";
    }
    if matches!(p, "(" | "[" | ".") || matches!(n, ")" | "]" | "," | ".") {
        return "";
    }
    if p == "-" && shape.unary.contains(&prev.start) {
        return "";
    }
    if n == "(" && shape.call.contains(&next.start) {
        return "";
    }
    " "
}

/// The file in its canonical layout; `None` when it does not parse (its diagnostics come from
/// the parser).
pub fn format(source: &str) -> Option<String> {
    let file = HierParser::parse(Rule::file, source).ok()?.next()?;
    let mut shape = Shape::default();
    describe(source, file, &mut shape);
    // Tokens read as one (`cm/s`, `release offset`), in one pass.
    shape.merge.sort_by_key(|m| m.0);
    let mut toks: Vec<Token> = Vec::new();
    let mut merges = shape.merge.iter().peekable();
    for tok in tokens(source) {
        while merges.peek().is_some_and(|m| m.1 <= tok.start) {
            merges.next();
        }
        match (merges.peek(), toks.last_mut()) {
            (Some(m), _) if m.0 == tok.start => {
                let mut first = tok;
                first.text = m.2.clone();
                toks.push(first);
            }
            (Some(m), Some(last)) if m.0 < tok.start && tok.end <= m.1 && last.start == m.0 => last.end = tok.end,
            _ => toks.push(tok),
        }
    }
    for span in std::mem::take(&mut shape.block_spans) {
        if let Some((open, close)) = braces(&toks, span) {
            shape.block.insert(open);
            shape.block.insert(close);
        }
    }
    for span in std::mem::take(&mut shape.inline_spans) {
        if let Some(pair) = braces(&toks, span) {
            shape.inline.push(pair);
        }
    }
    // Each solid's fields and `sensor` on one line, unless it holds a comment or is too wide.
    let mut inline_open: HashMap<usize, bool> = HashMap::new();
    let mut inline_close: HashMap<usize, bool> = HashMap::new();
    for &(open, close) in &shape.inline {
        let inside: Vec<&Token> = within(&toks, (open, close + 1)).iter().collect();
        let comment = inside.iter().any(|t| matches!(t.kind, Kind::Comment | Kind::Doc));
        let mut width = 0;
        for (k, t) in inside.iter().enumerate() {
            width += t.text.len() + if k == 0 { 0 } else { gap(inside[k - 1], t, &shape).len() };
        }
        // The words before the brace (`box handle `, `box part in tray `, `sensor `), from the
        // one that starts the clause, and two levels of indentation.
        let mut lead = 0;
        for t in toks[..toks.partition_point(|t| t.start < open)].iter().rev().take(8) {
            if matches!(t.kind, Kind::Comment | Kind::Doc) || t.text == "{" || t.text == "}" {
                break;
            }
            lead += t.text.len() + 1;
            if shape.clause.contains(&t.start) {
                break;
            }
        }
        let one_line = !comment && 4 + lead + width <= WIDTH;
        inline_open.insert(open, one_line);
        inline_close.insert(close, one_line);
    }

    let mut lines: Vec<Line> = Vec::new();
    let mut current: Option<Line> = None;
    let mut depth = 0usize;
    let mut brackets = 0usize;
    // Fields of a solid written one a line: one level deeper while inside.
    let mut open_lines = 0usize;
    let mut previous: Option<&Token> = None;
    for tok in &toks {
        let at = tok.start;
        let is_comment = matches!(tok.kind, Kind::Comment | Kind::Doc);
        let closes_block = tok.text == "}" && (shape.block.contains(&at) || inline_close.get(&at) == Some(&false));
        if closes_block {
            depth = depth.saturating_sub(1);
        }
        let after_open = previous.is_some_and(|p| {
            p.text == "{" && (shape.block.contains(&p.start) || inline_open.get(&p.start) == Some(&false))
        });
        let in_open_shape = open_lines > 0 && shape.field.contains(&at);
        let new_line = previous.is_none()
            || previous.is_some_and(|p| matches!(p.kind, Kind::Comment | Kind::Doc))
            || (is_comment && tok.breaks > 0)
            || shape.clause.contains(&at)
            || closes_block
            || after_open
            || in_open_shape;
        let continuation = !new_line && brackets > 0 && tok.breaks > 0;
        if is_comment && !new_line {
            // A trailing comment.
            if let Some(line) = current.as_mut() {
                line.comment = Some(tok.text.clone());
            }
            previous = Some(tok);
            continue;
        }
        if new_line || continuation {
            if let Some(line) = current.take() {
                lines.push(line);
            }
            let top_item = shape.item.contains(&at) && depth == 0;
            let comment_above =
                previous.is_some_and(|p| matches!(p.kind, Kind::Comment | Kind::Doc)) && tok.breaks == 1;
            let blank =
                !lines.is_empty() && !after_open && !closes_block && (tok.breaks >= 2 || (top_item && !comment_above));
            if blank && lines.last().is_some_and(|l| !l.code.is_empty() || l.comment.is_some()) {
                lines.push(Line {
                    indent: 0,
                    code: String::new(),
                    comment: None,
                });
            }
            let indent = if continuation { depth + 2 } else { depth };
            current = Some(Line {
                indent,
                code: String::new(),
                comment: None,
            });
        } else if let (Some(line), Some(p)) = (current.as_mut(), previous) {
            line.code.push_str(gap(p, tok, &shape));
        }
        let line = current.get_or_insert(Line {
            indent: depth,
            code: String::new(),
            comment: None,
        });
        if is_comment {
            line.comment = Some(tok.text.clone());
        } else {
            line.code.push_str(&tok.text);
            if let Some(&pad) = shape.pad.get(&tok.end) {
                line.code.push_str(&" ".repeat(pad));
            }
        }
        match tok.text.as_str() {
            "{" if shape.block.contains(&at) => depth += 1,
            "{" if inline_open.get(&at) == Some(&false) => {
                depth += 1;
                open_lines += 1;
            }
            "}" if inline_close.get(&at) == Some(&false) => open_lines = open_lines.saturating_sub(1),
            "(" | "[" => brackets += 1,
            ")" | "]" => brackets = brackets.saturating_sub(1),
            _ => {}
        }
        previous = Some(tok);
    }
    if let Some(line) = current.take() {
        lines.push(line);
    }
    Some(render(&mut lines))
}

/// The lines as text: padded keys already in the code, trailing comments of neighbouring lines
/// of one indentation aligned two columns after the longest code among them.
fn render(lines: &mut [Line]) -> String {
    let mut k = 0;
    while k < lines.len() {
        let trailing = |l: &Line| !l.code.is_empty() && l.comment.is_some();
        if !trailing(&lines[k]) {
            k += 1;
            continue;
        }
        let indent = lines[k].indent;
        let mut end = k;
        while end < lines.len() && trailing(&lines[end]) && lines[end].indent == indent {
            end += 1;
        }
        let column = lines[k..end].iter().map(|l| l.code.trim_end().len()).max().unwrap_or(0) + 2;
        for line in &mut lines[k..end] {
            let code = line.code.trim_end().to_string();
            let pad = column - code.len();
            line.code = format!("{code}{}", " ".repeat(pad));
        }
        k = end;
    }
    let mut out = String::new();
    for line in lines.iter() {
        let indent = "  ".repeat(line.indent);
        match (&line.code, &line.comment) {
            (code, None) if code.is_empty() => {}
            (code, None) => {
                out.push_str(&indent);
                out.push_str(code.trim_end());
            }
            (code, Some(comment)) if code.is_empty() => {
                out.push_str(&indent);
                out.push_str(comment);
            }
            (code, Some(comment)) => {
                out.push_str(&indent);
                out.push_str(code);
                out.push_str(comment);
            }
        }
        out.push('\n');
    }
    out
}
