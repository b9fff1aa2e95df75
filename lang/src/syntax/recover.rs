//! Recovery after a syntax error: the file is cut at its top-level items (`world`, `probe`,
//! `belief`, each task, each `let`), so that each item is parsed on its own, one error reported per
//! item that does not parse, and the compiler still checks every item that does. What an item that
//! did not parse declared (its parameters, its task's name) is read from its words, so that the
//! compiler does not report uses of them as unknown.

use super::ast::Unparsed;

/// The words that begin a top-level item.
const ITEM_WORDS: &[&str] = &["world", "probe", "belief", "root", "task", "let"];

/// The byte ranges of the top-level items of a file, in order, covering every byte that is not
/// whitespace or a comment before the first item. An item keyword begins a new item at brace
/// depth 0, and also deeper when it is the first thing on its line at column 0, so that a task
/// missing its closing brace does not swallow the rest of the file. The `///` lines directly in
/// front of an item belong to it.
pub fn items(source: &str) -> Vec<(usize, usize)> {
    let bytes = source.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut starts: Vec<usize> = Vec::new();
    let mut depth = 0usize;
    let mut i = 0usize;
    let mut line_start = true;
    // Where the doc comments in front of the next token began.
    let mut docs: Option<usize> = None;
    let mut previous_word: &str = "";
    // Text before the first item that is not whitespace or a comment: an item of its own.
    let mut stray: Option<usize> = None;
    while i < bytes.len() {
        let b = bytes[i];
        if b == b'\n' {
            line_start = true;
            i += 1;
            continue;
        }
        if b == b' ' || b == b'\t' || b == b'\r' {
            line_start = false;
            i += 1;
            continue;
        }
        let at_column_0 = line_start;
        line_start = false;
        if b == b'/' && bytes.get(i + 1) == Some(&b'/') {
            let is_doc = bytes.get(i + 2) == Some(&b'/');
            if is_doc && docs.is_none() {
                docs = Some(i);
            }
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if b == b'"' {
            if starts.is_empty() && stray.is_none() {
                stray = Some(docs.unwrap_or(i));
            }
            docs = None;
            i += 1;
            while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                i += 1;
            }
            i += 1;
            continue;
        }
        if word(b) {
            let start = i;
            while i < bytes.len() && word(bytes[i]) {
                i += 1;
            }
            let w = &source[start..i];
            let begins = ITEM_WORDS.contains(&w)
                && !(w == "task" && previous_word == "root")
                && (depth == 0 || (at_column_0 && w != "let"));
            if begins {
                depth = 0;
                starts.push(docs.unwrap_or(start));
            } else if starts.is_empty() && stray.is_none() {
                stray = Some(docs.unwrap_or(start));
            }
            docs = None;
            previous_word = w;
            continue;
        }
        match b {
            b'{' => depth += 1,
            b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        if starts.is_empty() && stray.is_none() {
            stray = Some(docs.unwrap_or(i));
        }
        docs = None;
        previous_word = "";
        // One byte of a multi-byte character at a time is fine: none of them is ASCII.
        i += 1;
    }
    let mut all: Vec<usize> = stray.into_iter().chain(starts).collect();
    all.dedup();
    let mut out = Vec::with_capacity(all.len());
    for (k, &start) in all.iter().enumerate() {
        let end = all.get(k + 1).copied().unwrap_or(source.len());
        if start < end {
            out.push((start, end));
        }
    }
    out
}

/// A byte range, start and end.
pub type Range = (usize, usize);

/// The parameters and the shapes a `world` item's text declares, each as the byte range of its
/// first word, read from the words at the world's own brace level: `param NAME ~`, `floor at`,
/// and a solid's kind followed by `NAME {`. Read without parsing, so that a world of a hundred
/// thousand boxes is refused over the limits before pest builds its tree.
pub fn world_declarations(text: &str) -> (Vec<Range>, Vec<Range>) {
    let bytes = text.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    // The tokens at depth 1: words with their range, and the punctuation `{` and `~`.
    let mut tokens: Vec<Range> = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if b == b'/' && bytes.get(i + 1) == Some(&b'/') {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if b == b'"' {
            i += 1;
            while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                i += 1;
            }
            i += 1;
            continue;
        }
        if word(b) {
            let start = i;
            while i < bytes.len() && word(bytes[i]) {
                i += 1;
            }
            if depth == 1 {
                tokens.push((start, i));
            }
            continue;
        }
        match b {
            b'{' => {
                if depth == 1 {
                    tokens.push((i, i + 1));
                }
                depth += 1;
            }
            b'}' => depth = depth.saturating_sub(1),
            b'~' if depth == 1 => tokens.push((i, i + 1)),
            _ => {}
        }
        i += 1;
    }
    let at = |k: usize| tokens.get(k).map_or("", |&(a, b)| &text[a..b]);
    let (mut params, mut shapes) = (Vec::new(), Vec::new());
    for k in 0..tokens.len() {
        match at(k) {
            "param" if at(k + 2) == "~" => params.push(tokens[k]),
            "floor" if at(k + 1) == "at" => shapes.push(tokens[k]),
            w if crate::words::solid(w).is_some() && at(k + 2) == "{" => shapes.push(tokens[k]),
            _ => {}
        }
    }
    (params, shapes)
}

/// The first word of an item's text, after its whitespace and comments (`""` when it has none).
pub fn first_word(text: &str) -> &str {
    let mut rest = text;
    loop {
        rest = rest.trim_start();
        if rest.starts_with("//") {
            rest = rest.find('\n').map_or("", |i| &rest[i..]);
            continue;
        }
        let end = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        return &rest[..end];
    }
}

/// Record what an item that did not parse declares, read from its words: the names after
/// `param` and `let`, the tasks after `task`. A misspelt keyword
/// (`wrld { param z ... }`) still declares its parameters this way.
pub fn note_unparsed(text: &str, unparsed: &mut Unparsed) {
    let words: Vec<&str> = text
        .lines()
        .map(|line| line.split("//").next().unwrap_or(""))
        .flat_map(|line| line.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')))
        .filter(|w| !w.is_empty())
        .collect();
    unparsed.any = true;
    for pair in words.windows(2) {
        match pair[0] {
            "param" | "let" => unparsed.names.push(pair[1].to_string()),
            "task" => unparsed.tasks.push(pair[1].to_string()),
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::items;

    fn cut(source: &str) -> Vec<&str> {
        items(source).into_iter().map(|(s, e)| source[s..e].trim()).collect()
    }

    #[test]
    fn a_file_is_cut_at_its_items_with_their_docs() {
        let source = "// a comment\nworld { param z ~ normal(0, 1) }\n/// The root.\nroot task R { children A }\ntask A { x }\nlet a = 1\n";
        assert_eq!(
            cut(source),
            [
                "world { param z ~ normal(0, 1) }",
                "/// The root.\nroot task R { children A }",
                "task A { x }",
                "let a = 1"
            ]
        );
    }

    #[test]
    fn a_missing_brace_does_not_swallow_the_next_item_at_column_0() {
        let source = "task A { actions 1 { start at [0, 0, 1]\n  move down\ntask B { children C }\n  task C";
        assert_eq!(
            cut(source),
            [
                "task A { actions 1 { start at [0, 0, 1]\n  move down",
                "task B { children C }",
                "task C"
            ]
        );
        // Inside an item, an item word that is not at column 0 is a word of the item.
        assert_eq!(
            cut("task A { children B
  task C }"),
            ["task A { children B
  task C }"]
        );
    }

    #[test]
    fn text_before_the_first_item_is_an_item_of_its_own() {
        assert_eq!(cut("garbage here\nprobe { }"), ["garbage here", "probe { }"]);
        assert_eq!(cut("  \n// only a comment\n"), Vec::<&str>::new());
    }
}
