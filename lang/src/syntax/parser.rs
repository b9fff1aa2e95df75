//! Parse text into the AST with pest, and turn pest's errors into diagnostics worded for users.

use super::ast::*;
use crate::diagnostics::{DIRECTION, Diagnostic, Problem, RESERVED, Span, suggest};
use pest::Parser as _;
use pest::iterators::{Pair, Pairs};
use pest::pratt_parser::{Assoc, Op, PrattParser};
use std::sync::OnceLock;

#[derive(pest_derive::Parser)]
#[grammar = "../../grammar/seqasub.pest"]
pub(super) struct HierParser;

/// The deepest nesting of brackets the parser accepts; deeper input is rejected before parsing so
/// that a hostile file cannot exhaust the stack.
pub const MAX_NESTING: usize = 64;

/// The most operators one expression may have (the AST of an expression is walked recursively).
pub const MAX_OPERATORS: usize = 256;

/// The most tasks a file may declare (the hierarchy checks recurse over the tree).
pub const MAX_TASKS: usize = 1000;
/// The most world parameters a file may declare (every particle holds one value of each, and the
/// belief's covariance is their square).
pub const MAX_PARAMETERS: usize = 64;
/// The most shapes a world may have (every particle holds its own copy of each).
pub const MAX_SHAPES: usize = 256;

/// Parse a whole file. `Err` holds a problem that stops everything (nesting or an expression over
/// the limits); otherwise the file holds every item that parsed, and the diagnostics one syntax
/// error for each item that did not (`File::unparsed` says what those declared).
pub fn parse(source: &str) -> Result<(File, Vec<Diagnostic>), Vec<Diagnostic>> {
    if let Some(span) = too_deep(source) {
        return Err(vec![Diagnostic::new(Problem::TooDeep { limit: MAX_NESTING }, span)]);
    }
    if let Some(span) = operator_flood(source) {
        return Err(vec![Diagnostic::new(Problem::TooLong { limit: MAX_OPERATORS }, span)]);
    }
    pest::set_error_detail(true);
    // Item by item first: pest's tree takes about 70 bytes a byte of text, so a file parsed whole
    // would take 600 MB at the 8 MiB limit; one item at a time takes what its largest item does.
    // The items of a file that parses are each a file that parses, and together they are the
    // file (`recover::items` cuts it at the words that begin items, where no token spans the cut).
    let parts = super::recover::items(source);
    let tasks = parts
        .iter()
        .filter(|&&(start, end)| matches!(super::recover::first_word(&source[start..end]), "task" | "root"))
        .count();
    for &(start, end) in &parts {
        let text = &source[start..end];
        if super::recover::first_word(text) != "world" {
            continue;
        }
        let (params, shapes) = super::recover::world_declarations(text);
        for (found, limit, what) in [
            (&params, MAX_PARAMETERS, "the number of parameters"),
            (&shapes, MAX_SHAPES, "the number of shapes"),
        ] {
            if found.len() > limit {
                let (a, b) = found[limit];
                let problem = Problem::OverLimit {
                    what,
                    value: found.len() as f64,
                    limit: limit as u64,
                };
                return Err(vec![Diagnostic::new(problem, Span::new(start + a, start + b))]);
            }
        }
    }
    let mut file = File::default();
    let mut all_parsed = true;
    for &(start, end) in &parts {
        match parse_part(source, &source[start..end], start) {
            Ok(part) => {
                file.extend(part);
                // Over the limit of tasks, the rest is not built: its tree would take about
                // 50 bytes a byte of text only to be refused.
                if tasks > MAX_TASKS && file.tasks.len() > MAX_TASKS {
                    let problem = Problem::OverLimit {
                        what: "the number of tasks",
                        value: tasks as f64,
                        limit: MAX_TASKS as u64,
                    };
                    return Err(vec![Diagnostic::new(problem, file.tasks[MAX_TASKS].name.span)]);
                }
            }
            Err(Fatal(d)) => return Err(vec![*d]),
            Err(Syntax(_)) => {
                all_parsed = false;
                break;
            }
        }
    }
    if all_parsed && (!parts.is_empty() || HierParser::parse(Rule::file, source).is_ok()) {
        return Ok((file, Vec::new()));
    }
    // An item that does not parse alone: the file is parsed whole, in case the cut was wrong
    // (an item's word at the start of a line inside a block), and item by item for its errors.
    match parse_part(source, source, 0) {
        Ok(file) => Ok((file, Vec::new())),
        Err(Fatal(d)) => Err(vec![*d]),
        Err(Syntax(whole)) => Ok(parse_items(source, *whole)),
    }
}

/// Why a part of a file did not parse.
enum PartError {
    /// An expression over the limits: nothing more is parsed.
    Fatal(Box<Diagnostic>),
    /// A syntax error.
    Syntax(Box<Diagnostic>),
}
use PartError::{Fatal, Syntax};

/// Parse the file item by item (`recover::items`): each that parses is kept, each that does not
/// gives its first syntax error. After `MAX_ITEM_ERRORS` errors the rest is only read for what
/// it declares (the diagnostics are cut at `MAX_DIAGNOSTICS` anyway). Linear in the file: each
/// byte is parsed at most twice.
fn parse_items(source: &str, whole: Diagnostic) -> (File, Vec<Diagnostic>) {
    let mut file = File::default();
    let mut diagnostics = Vec::new();
    for (start, end) in super::recover::items(source) {
        let text = &source[start..end];
        if diagnostics.len() >= MAX_ITEM_ERRORS {
            super::recover::note_unparsed(text, &mut file.unparsed);
            continue;
        }
        match parse_part(source, text, start) {
            Ok(part) => file.extend(part),
            Err(Fatal(d)) | Err(Syntax(d)) => {
                diagnostics.push(*d);
                super::recover::note_unparsed(text, &mut file.unparsed);
            }
        }
    }
    if diagnostics.is_empty() {
        // Every item parsed alone but not together (text the cut does not see as an item): the
        // error of the whole file stands, and nothing of it is checked further.
        file = File::default();
        file.unparsed.any = true;
        diagnostics.push(whole);
    }
    (file, diagnostics)
}

/// The most items with a syntax error reported in one file.
const MAX_ITEM_ERRORS: usize = 100;

/// Parse `text`, which starts at byte `offset` of `source`, into a file of its items (spans in
/// `source`'s offsets).
fn parse_part(source: &str, text: &str, offset: usize) -> Result<File, PartError> {
    match HierParser::parse(Rule::file, text) {
        Ok(mut pairs) => match pairs.next() {
            Some(file) => {
                let _at = Offset::set(offset);
                for pair in file.clone().into_inner().flatten() {
                    if pair.as_rule() == Rule::expr && pair.clone().into_inner().count() > 2 * MAX_OPERATORS + 1 {
                        let problem = Problem::TooLong { limit: MAX_OPERATORS };
                        return Err(Fatal(Box::new(Diagnostic::new(problem, span(&pair)))));
                    }
                }
                if let Some(mut glued) = glued_words(text, &file) {
                    glued.span = Span::new(glued.span.start + offset, glued.span.end + offset);
                    return Err(Syntax(Box::new(glued)));
                }
                Ok(build_file(file))
            }
            None => Err(Syntax(Box::new(internal(
                "the parser returned no tree",
                Span::default(),
            )))),
        },
        Err(error) => Err(Syntax(Box::new(syntax_diagnostic(source, &error, offset)))),
    }
}

thread_local! {
    /// Where the text being built into the AST starts in its file: added to every span.
    static OFFSET: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// The offset of the part being built, set for as long as the guard lives.
struct Offset(usize);

impl Offset {
    fn set(offset: usize) -> Offset {
        Offset(OFFSET.with(|o| o.replace(offset)))
    }

    fn get() -> usize {
        OFFSET.with(std::cell::Cell::get)
    }
}

impl Drop for Offset {
    fn drop(&mut self) {
        OFFSET.with(|o| o.set(self.0));
    }
}

fn internal(message: &str, span: Span) -> Diagnostic {
    Diagnostic::new(
        Problem::Internal {
            message: message.to_string(),
        },
        span,
    )
}

fn too_deep(source: &str) -> Option<Span> {
    let mut depth = 0usize;
    let mut in_comment = false;
    for (offset, c) in source.char_indices() {
        match c {
            '\n' => in_comment = false,
            '/' if source[offset..].starts_with("//") => in_comment = true,
            '(' | '[' | '{' if !in_comment => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(Span::new(offset, offset + 1));
                }
            }
            ')' | ']' | '}' if !in_comment => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    None
}

/// Operator characters allowed between two separators before the file is refused unparsed. A
/// number counts at most three (`-` of a sign and an exponent, `/` of a unit), so an expression
/// the parser accepts (at most `MAX_OPERATORS` operators) stays far below this.
const OPERATOR_RUN: usize = 8 * MAX_OPERATORS;

/// A run of operator characters (`+ - * /`) outside comments and without a bracket, brace or comma
/// between them longer than `OPERATOR_RUN`: an expression far over the limit, refused before pest
/// builds its tree (regression: a 50 MB expression took a minute and gigabytes to reject).
fn operator_flood(source: &str) -> Option<Span> {
    let mut count = 0usize;
    let mut run_start = 0usize;
    let mut in_comment = false;
    for (offset, c) in source.char_indices() {
        match c {
            '\n' => in_comment = false,
            _ if in_comment => {}
            '/' if source[offset..].starts_with("//") => in_comment = true,
            '(' | ')' | '[' | ']' | '{' | '}' | ',' | ';' => {
                count = 0;
                run_start = offset + 1;
            }
            '+' | '-' | '*' | '/' => {
                count += 1;
                if count > OPERATOR_RUN {
                    return Some(Span::new(run_start, offset + 1));
                }
            }
            _ => {}
        }
    }
    None
}

/// Words run together: pest matches a keyword literal as a prefix, so `roottaskR{childrenT}` read
/// as `root task R { children T }`. Every run of letters, digits and `_` outside comments must be
/// one token: inside one name, number, unit or field word, a number directly followed by its unit
/// (`5mm`), or a keyword touching no other token. The first run that is not is reported.
fn glued_words(source: &str, file: &Pair<Rule>) -> Option<Diagnostic> {
    let mut leaves: Vec<(usize, usize, Rule)> = file
        .clone()
        .into_inner()
        .flatten()
        .filter(|p| {
            matches!(
                p.as_rule(),
                Rule::ident
                    | Rule::number
                    | Rule::unit
                    | Rule::shape_key
                    | Rule::solid_kind
                    | Rule::text
                    | Rule::probe_key
                    | Rule::field_word
                    | Rule::sensor_kw
                    | Rule::let_kw
                    | Rule::toward_kw
                    | Rule::after_kw
                    | Rule::frame_kw
                    | Rule::categorical_kw
                    | Rule::when_kw
                    | Rule::prob_kw
                    | Rule::pomdp_key
            )
        })
        .map(|p| (p.as_span().start(), p.as_span().end(), p.as_rule()))
        .collect();
    leaves.sort();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let bytes = source.as_bytes();
    let (mut i, mut in_comment, mut next) = (0, false, 0);
    while i < bytes.len() {
        if in_comment {
            in_comment = bytes[i] != b'\n';
            i += 1;
            continue;
        }
        if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'/') {
            in_comment = true;
            continue;
        }
        if !word(bytes[i]) {
            i += 1;
            continue;
        }
        let start = i;
        while i < bytes.len() && word(bytes[i]) {
            i += 1;
        }
        // Leaves are sorted and do not overlap, and runs come left to right: skip the leaves that
        // end before this run once, so that the whole scan is linear.
        while next < leaves.len() && leaves[next].1 <= start {
            next += 1;
        }
        let inside: Vec<&(usize, usize, Rule)> = leaves[next..].iter().take_while(|(s, _, _)| *s < i).collect();
        let fine = match inside.as_slice() {
            [] => is_keyword(&source[start..i]),
            [(s, e, _)] => *s <= start && *e >= i,
            [(s, m, Rule::number), (m2, e, Rule::unit)] => *s <= start && m == m2 && *e >= i,
            _ => false,
        };
        if !fine {
            let problem = Problem::Syntax {
                expected: vec!["a space between these words".into()],
                found: format!("`{}`", &source[start..i]),
                suggestion: None,
                reserved: false,
            };
            return Some(Diagnostic::new(problem, Span::new(start, i)));
        }
    }
    None
}

/// Whether a whole word is one of the grammar's keywords, or `p` (the probability term's word,
/// the one word literal of the grammar that is not reserved).
fn is_keyword(text: &str) -> bool {
    text == "p"
        || HierParser::parse(Rule::keyword, text)
            .is_ok_and(|mut pairs| pairs.next().is_some_and(|p| p.as_str() == text))
}

/// The words quoted in the descriptions of the expected rules ("a start (`at`, `uniform`, ...)").
fn rule_literals(expected: &[String]) -> Vec<&str> {
    let mut out = Vec::new();
    for description in expected.iter().filter(|w| !w.starts_with('`')) {
        for (k, quoted) in description.split('`').enumerate() {
            if k % 2 == 1 && !quoted.is_empty() && quoted.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                out.push(quoted);
            }
        }
    }
    out
}

/// A grammar rule in the words of a user; the lists of solid kinds and of the sections' fields
/// come from the language's table of words (`crate::words`).
fn rule_words(rule: Rule) -> Option<String> {
    use crate::words::{BELIEF_FIELDS, PROBE_FIELDS, SOLIDS, listed};
    let fixed = match rule {
        Rule::EOI => "end of file",
        Rule::item | Rule::file => "a top-level item (`world`, `probe`, `belief`, `root`, `task` or `let`)",
        Rule::let_decl | Rule::let_kw => "a `let` (`let NAME = EXPR`)",
        Rule::world_item | Rule::param | Rule::shape | Rule::correlate | Rule::constraint => {
            "a parameter, correlation, constraint, frame or shape"
        }
        Rule::compare => "a comparison (`>`, `<`, `>=`, `<=`)",
        Rule::frame_decl | Rule::frame_kw => "a frame",
        Rule::placement => "`in` and a frame's name",
        Rule::solid_shape | Rule::solid_kind => {
            let kinds = SOLIDS.iter().map(|k| k.word).chain(["floor"]);
            return Some(format!("a shape ({})", listed(kinds)));
        }
        Rule::shape_field | Rule::shape_key => {
            "a shape field (`center`, `size`, `radius`, `roll`, `pitch`, `yaw`, ...)"
        }
        Rule::text => "a quoted file path",
        Rule::probe_field | Rule::probe_key | Rule::offset_key => {
            return Some(format!("a probe field ({})", listed(PROBE_FIELDS.iter().copied())));
        }
        Rule::belief_field | Rule::belief_key | Rule::resample_key => {
            return Some(format!("a belief field ({})", listed(BELIEF_FIELDS.iter().copied())));
        }
        Rule::task_field => "a task clause",
        Rule::ident | Rule::ident_list | Rule::name => "a name",
        Rule::expr | Rule::operand | Rule::quantity | Rule::number | Rule::call | Rule::vector => "an expression",
        Rule::infix | Rule::add | Rule::sub | Rule::mul | Rule::div => "an operator",
        Rule::unit => "a unit",
        Rule::direction | Rule::dir_vector | Rule::dir_toward | Rule::toward_kw => DIRECTION,
        Rule::guard => "`until contact` or `until release`",
        Rule::guard_contact => "`contact`",
        Rule::guard_release => "`release`",
        Rule::select_greedy => "`greedy`",
        Rule::dir_down => "`down`",
        Rule::dir_up => "`up`",
        Rule::start => "a start (`at`, `uniform`, `linspace`, `grid`)",
        Rule::term => "a termination term (`std`, `entropy`, `p`, `budget`, `gain`)",
        Rule::condition | Rule::conjunction => "a termination condition (terms joined by `and`, `or`, in parentheses)",
        Rule::doc | Rule::docs => "a doc comment",
        Rule::keyword => return None,
        _ => return None,
    };
    Some(fixed.to_string())
}

/// The diagnostic of pest's error in a part of `source` that starts at byte `base`: at the
/// farthest place the parser tried (after `goal`, where `reach` was expected, not at `goal`), the
/// whole word found there, and the expected word closest to it.
fn syntax_diagnostic(source: &str, error: &pest::error::Error<Rule>, base: usize) -> Diagnostic {
    let located = match error.location {
        pest::error::InputLocation::Pos(p) => p,
        pest::error::InputLocation::Span((s, _)) => s,
    };
    let farthest = error.parse_attempts().map_or(located, |a| a.max_position.max(located));
    let mut offset = (base + farthest).min(source.len());
    // The start of the word the position is in.
    let bytes = source.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    // Just after a reserved word the parser looked past (`param down ~`), that word.
    for reserved in RESERVED {
        if offset >= base + reserved.len()
            && source[..offset].ends_with(reserved)
            && (offset == bytes.len() || !word(bytes[offset]))
        {
            offset -= 1;
        }
    }
    while offset > base && offset < bytes.len() && word(bytes[offset]) && word(bytes[offset - 1]) {
        offset -= 1;
    }
    let mut expected: Vec<String> = Vec::new();
    fn push(expected: &mut Vec<String>, word: String) {
        if !expected.contains(&word) {
            expected.push(word);
        }
    }
    if let Some(attempts) = error.parse_attempts() {
        for token in attempts.expected_tokens() {
            let token = token.to_string();
            // Literal tokens only: ranges print as `a..z` and built-in rules as `BUILTIN_RULE`.
            let noise = ["BUILTIN_RULE", "//", "///", "_", "e", "E", "."];
            let is_range = token.len() == 4 && token.contains("..");
            if !(token.trim().is_empty() || noise.contains(&token.as_str()) || is_range) {
                push(&mut expected, format!("`{token}`"));
            }
        }
        for stack in attempts.call_stacks() {
            let rule = stack.deepest.get_rule().copied().or(stack.parent);
            if let Some(words) = rule.and_then(rule_words) {
                push(&mut expected, words);
            }
        }
    }
    if expected.is_empty()
        && let pest::error::ErrorVariant::ParsingError { positives, .. } = &error.variant
    {
        for rule in positives {
            if let Some(words) = rule_words(*rule) {
                push(&mut expected, words);
            }
        }
    }
    // A literal already named by a rule's words (`ball` in "a probe field (`ball`, ...)"), or an
    // operator when something else could come, is noise.
    let words: Vec<String> = expected.iter().filter(|w| !w.starts_with('`')).cloned().collect();
    let operators = ["`*`", "`+`", "`/`", "`-`"];
    let has_other = expected.iter().any(|w| !operators.contains(&w.as_str()));
    expected.retain(|w| {
        let named_by_rule = w.starts_with('`') && words.iter().any(|rule| rule.contains(w.as_str()));
        let stray_operator = has_other && operators.contains(&w.as_str()) && words.iter().all(|r| r != "an operator");
        !(named_by_rule || stray_operator)
    });
    expected.sort();
    // `/// ...` in front of a section: only parameters, shapes, tasks and `let`s take docs.
    let word_here = token_at(source, offset);
    if matches!(word_here, "world" | "probe" | "belief")
        && let Some(line) = source[..offset].trim_end().rsplit('\n').next()
        && line.trim_start().starts_with("///")
    {
        let line_start = source[..offset].trim_end().len() - line.len();
        let doc = line_start + (line.len() - line.trim_start().len());
        return Diagnostic::new(
            Problem::DocBeforeSection {
                section: word_here.to_string(),
            },
            Span::new(doc, doc + 3),
        );
    }
    let found = found_words(source, offset);
    let end = source[offset..]
        .char_indices()
        .nth(1)
        .map_or(source.len(), |(i, _)| offset + i)
        .max(offset);
    let end = if found.starts_with('`') {
        offset + token_at(source, offset).len()
    } else {
        end
    };
    let literals: Vec<&str> = expected
        .iter()
        .filter_map(|w| w.strip_prefix('`')?.strip_suffix('`'))
        .filter(|w| w.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == ' '))
        .collect();
    let reserved = RESERVED.contains(&token_at(source, offset)) && expected.iter().any(|w| w == "a name");
    let suggestion = if found.starts_with('`') && !reserved {
        suggest(
            token_at(source, offset),
            literals.iter().copied().chain(rule_literals(&expected)),
        )
    } else {
        None
    };
    Diagnostic::new(
        Problem::Syntax {
            expected,
            found,
            suggestion,
            reserved,
        },
        Span::new(offset, end.min(source.len())),
    )
}

fn token_at(source: &str, offset: usize) -> &str {
    let rest = &source[offset..];
    let word_len = rest
        .char_indices()
        .find(|(_, c)| !(c.is_alphanumeric() || *c == '_' || *c == '.'))
        .map_or(rest.len(), |(i, _)| i);
    if word_len > 0 {
        &rest[..word_len]
    } else {
        rest.chars().next().map_or("", |c| &rest[..c.len_utf8()])
    }
}

fn found_words(source: &str, offset: usize) -> String {
    if offset >= source.len() {
        return "end of file".to_string();
    }
    let token = token_at(source, offset);
    match token.chars().next() {
        Some('\n') | Some('\r') => "end of line".to_string(),
        _ => format!("`{}`", token.escape_debug()),
    }
}

// ---------------------------------------------------------------- building the AST

fn span(pair: &Pair<Rule>) -> Span {
    let at = Offset::get();
    Span::new(pair.as_span().start() + at, pair.as_span().end() + at)
}

fn ident(pair: Pair<Rule>) -> Ident {
    Ident {
        name: pair.as_str().to_string(),
        span: span(&pair),
    }
}

fn docs(pair: Pair<Rule>) -> Option<String> {
    let lines: Vec<String> = pair
        .into_inner()
        .map(|d| d.as_str().trim_start_matches("///").trim().to_string())
        .collect();
    if lines.is_empty() { None } else { Some(lines.join("\n")) }
}

/// The next child, which the grammar guarantees to exist.
fn next<'i>(pairs: &mut Pairs<'i, Rule>) -> Pair<'i, Rule> {
    pairs.next().expect("the grammar guarantees this child")
}

fn build_file(file: Pair<Rule>) -> File {
    let mut out = File::default();
    for item in file.into_inner() {
        match item.as_rule() {
            Rule::world => out.worlds.push(build_world(item)),
            Rule::probe => out.probes.push(build_section(item)),
            Rule::belief => out.beliefs.push(build_section(item)),
            Rule::task => out.tasks.push(build_task(item)),
            Rule::let_decl => {
                let item_span = span(&item);
                let mut inner = item.into_inner();
                let doc = docs(next(&mut inner));
                let _keyword = next(&mut inner);
                let name = ident(next(&mut inner));
                let value = build_expr(next(&mut inner));
                out.lets.push(LetDecl {
                    doc,
                    name,
                    value,
                    span: item_span,
                });
            }
            _ => {}
        }
    }
    out
}

fn keyword_span(pair: &Pair<Rule>, keyword: &str) -> Span {
    let start = pair.as_span().start() + Offset::get();
    Span::new(start, start + keyword.len())
}

/// Source as written on one line: comments left out, runs of spaces made one.
fn one_line(source: &str) -> String {
    source
        .lines()
        .map(|line| line.split("//").next().unwrap_or(""))
        .flat_map(str::split_whitespace)
        .collect::<Vec<_>>()
        .join(" ")
}

/// A solid's or a frame's `in FRAME`, if written, and its fields.
fn placed_fields(inner: Pairs<Rule>) -> (Option<Ident>, Vec<Field>) {
    let mut within = None;
    let mut fields = Vec::new();
    for p in inner {
        if p.as_rule() == Rule::placement {
            within = p.into_inner().next().map(ident);
        } else {
            fields.push(build_field(p));
        }
    }
    (within, fields)
}

fn build_world(pair: Pair<Rule>) -> World {
    let mut world = World {
        keyword: keyword_span(&pair, "world"),
        params: Vec::new(),
        correlations: Vec::new(),
        constraints: Vec::new(),
        frames: Vec::new(),
        shapes: Vec::new(),
        whens: Vec::new(),
    };
    for item in pair.into_inner() {
        let item_span = span(&item);
        match item.as_rule() {
            Rule::param => {
                let mut inner = item.into_inner();
                let doc = docs(next(&mut inner));
                let name = ident(next(&mut inner));
                let kind = next(&mut next(&mut inner).into_inner());
                let kind_span = span(&kind);
                let prior = match kind.as_rule() {
                    Rule::categorical_prior => PriorDecl::Categorical {
                        values: kind
                            .into_inner()
                            .filter(|p| p.as_rule() == Rule::category)
                            .map(|c| {
                                let mut c = c.into_inner();
                                let name = ident(next(&mut c));
                                (name, build_expr(next(&mut c)))
                            })
                            .collect(),
                        span: kind_span,
                    },
                    rule => {
                        let mut prior = kind.into_inner();
                        let (a, b) = (build_expr(next(&mut prior)), build_expr(next(&mut prior)));
                        if rule == Rule::uniform_prior {
                            PriorDecl::Uniform { low: a, high: b }
                        } else {
                            PriorDecl::Normal { mean: a, std: b }
                        }
                    }
                };
                let bounds = inner.next().map(|b| {
                    let bounds_span = span(&b);
                    let mut b = b.into_inner();
                    (build_expr(next(&mut b)), build_expr(next(&mut b)), bounds_span)
                });
                world.params.push(ParamDecl {
                    doc,
                    name,
                    prior,
                    bounds,
                    span: item_span,
                });
            }
            Rule::when_block => {
                let mut inner = item.into_inner();
                let _keyword = next(&mut inner);
                let param = ident(next(&mut inner));
                let value = ident(next(&mut inner));
                let mut shapes = Vec::new();
                for solid in inner {
                    let mut parts = solid.into_inner();
                    let doc = docs(next(&mut parts));
                    shapes.push(world.shapes.len());
                    world.shapes.push(build_solid(doc, next(&mut parts)));
                }
                world.whens.push(WhenDecl {
                    param,
                    value,
                    shapes,
                    span: item_span,
                });
            }
            Rule::correlate => {
                let mut inner = item.into_inner();
                world.correlations.push(CorrelationDecl {
                    first: ident(next(&mut inner)),
                    second: ident(next(&mut inner)),
                    value: build_expr(next(&mut inner)),
                    span: item_span,
                });
            }
            Rule::constraint => {
                let text = one_line(item.as_str());
                let mut inner = item.into_inner();
                let left = build_expr(next(&mut inner));
                let op = next(&mut inner).as_str();
                let right = build_expr(next(&mut inner));
                world.constraints.push(ConstraintDecl {
                    left,
                    greater: op.starts_with('>'),
                    strict: !op.ends_with('='),
                    span: Span::new(item_span.start, right.span.end),
                    right,
                    text,
                });
            }
            Rule::frame_decl => {
                let mut inner = item.into_inner();
                let doc = docs(next(&mut inner));
                let _keyword = next(&mut inner);
                let name = ident(next(&mut inner));
                let (within, fields) = placed_fields(inner);
                world.frames.push(FrameDecl {
                    doc,
                    name,
                    within,
                    fields,
                    span: item_span,
                });
            }
            Rule::shape => {
                let mut inner = item.into_inner();
                let doc = docs(next(&mut inner));
                let body = next(&mut inner);
                let body_span = span(&body);
                match body.as_rule() {
                    Rule::solid_shape => world.shapes.push(build_solid(doc, body)),
                    _ => {
                        let height = build_expr(next(&mut body.into_inner()));
                        world.shapes.push(ShapeDecl::Floor {
                            doc,
                            height,
                            span: body_span,
                        });
                    }
                }
            }
            _ => {}
        }
    }
    world
}

/// A `solid_shape` pair as a shape, with the documentation before it.
fn build_solid(doc: Option<String>, body: Pair<Rule>) -> ShapeDecl {
    let body_span = span(&body);
    let mut inner = body.into_inner();
    let kind = match next(&mut inner).as_str() {
        "cylinder" => SolidKind::Cylinder,
        "capsule" => SolidKind::Capsule,
        "sphere" => SolidKind::Sphere,
        "convex" => SolidKind::Convex,
        "mesh" => SolidKind::Mesh,
        _ => SolidKind::Box,
    };
    let name = ident(next(&mut inner));
    let (within, fields) = placed_fields(inner);
    ShapeDecl::Solid {
        kind,
        doc,
        name,
        within,
        fields,
        span: body_span,
    }
}

fn build_field(pair: Pair<Rule>) -> Field {
    let mut inner = pair.into_inner();
    let key = next(&mut inner);
    let key = Ident {
        name: key.as_str().split_whitespace().collect::<Vec<_>>().join(" "),
        span: span(&key),
    };
    let value = next(&mut inner);
    let value = if value.as_rule() == Rule::text {
        let quoted = value.as_str();
        Expr {
            kind: ExprKind::Text(quoted[1..quoted.len() - 1].to_string()),
            span: span(&value),
        }
    } else {
        build_expr(value)
    };
    Field { key, value }
}

fn build_section(pair: Pair<Rule>) -> Section {
    let keyword = if pair.as_rule() == Rule::probe {
        "probe"
    } else {
        "belief"
    };
    Section {
        keyword: keyword_span(&pair, keyword),
        fields: pair.into_inner().map(build_field).collect(),
    }
}

fn build_task(pair: Pair<Rule>) -> TaskDecl {
    let task_span = span(&pair);
    let mut inner = pair.into_inner().peekable();
    let doc = docs(next_peek(&mut inner));
    let is_root = match inner.peek() {
        Some(p) if p.as_rule() == Rule::root_kw => Some(span(&next_peek(&mut inner))),
        _ => None,
    };
    let name = ident(next_peek(&mut inner));
    let clauses = inner.map(build_clause).collect();
    TaskDecl {
        doc,
        is_root,
        name,
        clauses,
        span: task_span,
    }
}

fn next_peek<'i>(pairs: &mut std::iter::Peekable<Pairs<'i, Rule>>) -> Pair<'i, Rule> {
    pairs.next().expect("the grammar guarantees this child")
}

fn idents(pair: Pair<Rule>) -> Vec<Ident> {
    pair.into_inner().map(ident).collect()
}

fn build_clause(pair: Pair<Rule>) -> Clause {
    let rule = pair.as_rule();
    let word = pair
        .as_str()
        .split(|c: char| !c.is_alphanumeric() && c != '_')
        .next()
        .unwrap_or("");
    let keyword = keyword_span(&pair, word);
    let mut inner = pair.into_inner();
    match rule {
        Rule::children => Clause::Children {
            keyword,
            names: idents(next(&mut inner)),
        },
        Rule::after => {
            let _keyword = next(&mut inner);
            Clause::After {
                keyword,
                names: idents(next(&mut inner)),
            }
        }
        Rule::localizes => Clause::Localizes {
            keyword,
            names: idents(next(&mut inner)),
        },
        Rule::goal => Clause::Goal {
            keyword,
            target: build_expr(next(&mut inner)),
        },
        Rule::select => {
            let choice = next(&mut inner);
            let selection = match choice.as_rule() {
                Rule::select_greedy => SelectDecl::Greedy,
                _ => SelectDecl::Pomdp {
                    options: choice.into_inner().map(build_field).collect(),
                },
            };
            Clause::Select { keyword, selection }
        }
        Rule::actions => {
            let count = build_expr(next(&mut inner));
            let mut start = Vec::new();
            let mut motion = Vec::new();
            for field in inner {
                match field.as_rule() {
                    Rule::start => start.push(build_start(field)),
                    _ => motion.push(build_motion(field)),
                }
            }
            Clause::Actions {
                keyword,
                count,
                start,
                motion,
            }
        }
        Rule::cost => {
            let model = next(&mut inner);
            let model = match model.as_rule() {
                Rule::cost_unit => CostDecl::Unit,
                Rule::cost_path => CostDecl::PathLength,
                Rule::cost_time => CostDecl::Time,
                Rule::cost_expected => CostDecl::ExpectedActions,
                _ => CostDecl::Constant(build_expr(next(&mut model.into_inner()))),
            };
            Clause::Cost { keyword, model }
        }
        Rule::sensor => Clause::Sensor {
            keyword,
            fields: inner
                .filter(|p| p.as_rule() == Rule::probe_field)
                .map(build_field)
                .collect(),
        },
        _ => Clause::Until {
            keyword,
            terms: build_condition(next(&mut inner)),
        },
    }
}

fn build_start(pair: Pair<Rule>) -> StartDecl {
    let keyword = keyword_span(&pair, "start");
    let spec = next(&mut pair.into_inner());
    let rule = spec.as_rule();
    let mut inner = spec.into_inner();
    let kind = match rule {
        Rule::start_fixed => StartKind::Fixed(build_expr(next(&mut inner))),
        Rule::start_uniform => StartKind::Uniform(build_expr(next(&mut inner)), build_expr(next(&mut inner))),
        Rule::start_linspace => StartKind::Linspace(build_expr(next(&mut inner)), build_expr(next(&mut inner))),
        _ => StartKind::Grid(
            build_expr(next(&mut inner)),
            build_expr(next(&mut inner)),
            build_expr(next(&mut inner)),
        ),
    };
    StartDecl { keyword, kind }
}

fn build_direction(pair: Pair<Rule>) -> DirectionDecl {
    let pair = if pair.as_rule() == Rule::direction {
        next(&mut pair.into_inner())
    } else {
        pair
    };
    let rule = pair.as_rule();
    match rule {
        Rule::dir_down => DirectionDecl::Down,
        Rule::dir_up => DirectionDecl::Up,
        Rule::dir_vector | Rule::expr => {
            let expr = if rule == Rule::expr {
                pair
            } else {
                next(&mut pair.into_inner())
            };
            DirectionDecl::Vector(build_expr(expr))
        }
        Rule::dir_toward => {
            let mut inner = pair.into_inner();
            let _keyword = next(&mut inner);
            DirectionDecl::Toward(build_expr(next(&mut inner)))
        }
        Rule::dir_heading => {
            let angle = next(&mut pair.into_inner());
            match angle.as_rule() {
                Rule::angle_uniform => {
                    let mut a = angle.into_inner();
                    DirectionDecl::HeadingUniform(build_expr(next(&mut a)), build_expr(next(&mut a)))
                }
                Rule::angle_linspace => {
                    let mut a = angle.into_inner();
                    DirectionDecl::HeadingLinspace(build_expr(next(&mut a)), build_expr(next(&mut a)))
                }
                _ => DirectionDecl::Heading(build_expr(angle)),
            }
        }
        _ => {
            let mut inner = pair.into_inner();
            let axis = build_direction(next(&mut inner));
            DirectionDecl::Cone {
                axis: Box::new(axis),
                half_angle: build_expr(next(&mut inner)),
            }
        }
    }
}

fn build_motion(pair: Pair<Rule>) -> MotionDecl {
    let keyword = keyword_span(&pair, "move");
    let mut inner = pair.into_inner();
    let direction = build_direction(next(&mut inner));
    let guard_pair = next(&mut inner);
    let guard_span = span(&guard_pair);
    let guard = match next(&mut guard_pair.into_inner()).as_rule() {
        Rule::guard_contact => GuardDecl::Contact,
        _ => GuardDecl::Release,
    };
    let max_length = build_expr(next(&mut inner));
    let speed = inner.next().map(|s| build_expr(next(&mut s.into_inner())));
    MotionDecl {
        keyword,
        direction,
        guard,
        guard_span,
        max_length,
        speed,
    }
}

/// A condition's disjuncts: each conjunction of one term is that term, of several an `All`; a
/// group of disjuncts met at the top level is flattened into them.
fn build_condition(pair: Pair<Rule>) -> Vec<TermDecl> {
    let mut out = Vec::new();
    for conjunction in pair.into_inner() {
        let conjunction_span = span(&conjunction);
        let mut atoms: Vec<TermDecl> = conjunction.into_inner().map(build_condition_atom).collect();
        if atoms.len() == 1 {
            match atoms.pop() {
                Some(TermDecl {
                    kind: TermKind::Any(inner),
                    ..
                }) => out.extend(inner),
                Some(atom) => out.push(atom),
                None => {}
            }
        } else {
            out.push(TermDecl {
                span: conjunction_span,
                kind: TermKind::All(atoms),
            });
        }
    }
    out
}

/// A term, or a parenthesised condition (a group of several disjuncts is an `Any`).
fn build_condition_atom(pair: Pair<Rule>) -> TermDecl {
    if pair.as_rule() != Rule::condition {
        return build_term(pair);
    }
    let group_span = span(&pair);
    let mut disjuncts = build_condition(pair);
    if disjuncts.len() == 1
        && let Some(only) = disjuncts.pop()
    {
        return only;
    }
    TermDecl {
        span: group_span,
        kind: TermKind::Any(disjuncts),
    }
}

fn build_term(pair: Pair<Rule>) -> TermDecl {
    let term_span = span(&pair);
    let rule = pair.as_rule();
    let mut inner = pair.into_inner();
    let kind = match rule {
        Rule::term_std => {
            let what = next(&mut inner);
            let below = build_expr(next(&mut inner));
            if what.as_rule() == Rule::ident_list {
                TermKind::Std {
                    params: idents(what),
                    below,
                }
            } else {
                let text = one_line(what.as_str());
                TermKind::StdOf {
                    expr: build_expr(what),
                    text,
                    below,
                }
            }
        }
        Rule::term_entropy => TermKind::Entropy {
            params: idents(next(&mut inner)),
            below: build_expr(next(&mut inner)),
        },
        Rule::term_prob => TermKind::Mass {
            params: idents(next(&mut inner)),
            tolerance: build_expr(next(&mut inner)),
            above: build_expr(next(&mut inner)),
        },
        Rule::term_mode => {
            let _keyword = next(&mut inner);
            TermKind::Mode {
                param: ident(next(&mut inner)),
                above: build_expr(next(&mut inner)),
            }
        }
        Rule::term_budget => TermKind::Budget(build_expr(next(&mut inner))),
        _ => TermKind::Gain(build_expr(next(&mut inner))),
    };
    TermDecl { span: term_span, kind }
}

fn pratt() -> &'static PrattParser<Rule> {
    static PRATT: OnceLock<PrattParser<Rule>> = OnceLock::new();
    PRATT.get_or_init(|| {
        PrattParser::new()
            .op(Op::infix(Rule::add, Assoc::Left) | Op::infix(Rule::sub, Assoc::Left))
            .op(Op::infix(Rule::mul, Assoc::Left) | Op::infix(Rule::div, Assoc::Left))
            .op(Op::prefix(Rule::neg))
    })
}

fn build_expr(pair: Pair<Rule>) -> Expr {
    pratt()
        .map_primary(build_operand)
        .map_prefix(|op, rhs| Expr {
            span: span(&op).to(rhs.span),
            kind: ExprKind::Neg(Box::new(rhs)),
        })
        .map_infix(|lhs, op, rhs| {
            let op = match op.as_rule() {
                Rule::add => BinaryOp::Add,
                Rule::sub => BinaryOp::Sub,
                Rule::mul => BinaryOp::Mul,
                _ => BinaryOp::Div,
            };
            Expr {
                span: lhs.span.to(rhs.span),
                kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)),
            }
        })
        .parse(pair.into_inner())
}

fn build_operand(pair: Pair<Rule>) -> Expr {
    let pair_span = span(&pair);
    match pair.as_rule() {
        Rule::expr => build_expr(pair),
        Rule::quantity => {
            let mut inner = pair.into_inner();
            let number = next(&mut inner);
            let unit = inner.next().map(ident);
            Expr {
                kind: ExprKind::Number {
                    text: number.as_str().to_string(),
                    unit,
                },
                span: pair_span,
            }
        }
        Rule::name => Expr {
            kind: ExprKind::Name(ident(next(&mut pair.into_inner()))),
            span: pair_span,
        },
        Rule::vector => Expr {
            kind: ExprKind::Vector(pair.into_inner().map(build_expr).collect()),
            span: pair_span,
        },
        Rule::contact_ref => Expr {
            kind: ExprKind::Contact(ident(next(&mut pair.into_inner()))),
            span: pair_span,
        },
        _ => {
            let mut inner = pair.into_inner();
            let function = ident(next(&mut inner));
            Expr {
                kind: ExprKind::Call(function, inner.map(build_expr).collect()),
                span: pair_span,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `RESERVED` is the grammar's `reserved` rule: those words are no names, keywords are.
    #[test]
    fn the_reserved_words_are_the_grammars() {
        let is_name =
            |w: &str| HierParser::parse(Rule::ident, w).is_ok_and(|mut p| p.next().is_some_and(|p| p.as_str() == w));
        for word in RESERVED {
            assert!(!is_name(word), "{word}");
        }
        for word in [
            "yaw", "time", "size", "gain", "contact", "until", "world", "downward", "upper",
        ] {
            assert!(is_name(word), "{word}");
        }
    }
}
