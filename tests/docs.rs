//! Every ```hier block of `docs/language.md` compiles, and every diagnostic code is documented.

#[test]
fn the_examples_in_the_language_reference_compile() {
    let text = std::fs::read_to_string("docs/language.md").expect("docs/language.md");
    let mut blocks = 0;
    for (i, block) in text.split("```hier\n").skip(1).enumerate() {
        let code = block.split("```").next().expect("closed block");
        if let Err(d) = seqasub::compile(code) {
            panic!(
                "example {} does not compile:\n{}",
                i + 1,
                seqasub::diagnostics::render(d.diagnostics(), "example.hier", code, false)
            );
        }
        blocks += 1;
    }
    assert!(blocks >= 4, "the reference has only {blocks} examples");
}

#[test]
fn every_diagnostic_code_is_in_the_reference() {
    let text = std::fs::read_to_string("docs/language.md").expect("docs/language.md");
    // The reference's table of codes is the compiler's list, row for row.
    let rows: Vec<String> = seqasub::diagnostics::codes()
        .map(|(code, explanation)| format!("| `{code}` | {explanation} |"))
        .collect();
    let table: Vec<&str> = text.lines().filter(|l| l.starts_with("| `seqasub::")).collect();
    assert_eq!(
        table, rows,
        "docs/language.md's table of codes differs from the compiler's"
    );
}

/// The first cell of every row of the first table after the line `heading`, its backticks kept.
fn first_cells(text: &str, heading: &str) -> Vec<String> {
    let after = text
        .split_once(&format!("\n{heading}\n"))
        .unwrap_or_else(|| panic!("docs/language.md has no `{heading}`"))
        .1;
    after
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .filter_map(|l| l.split('|').nth(1).map(|c| c.trim().to_string()))
        .collect()
}

/// A field as a table row shows it (`` `release offset B` ``): its words before the first
/// placeholder (a capital or a bracket).
fn field_word(cell: &str) -> String {
    let inner = cell.trim_matches('`');
    inner
        .split(' ')
        .take_while(|w| !w.starts_with(|c: char| c.is_ascii_uppercase() || c == '['))
        .collect::<Vec<_>>()
        .join(" ")
}

/// docs/language.md's tables of the probe's and the belief's fields, of units and of the solids'
/// syntax are the language's table of words (`seqasub_lang::words`), entry for entry.
#[test]
fn the_references_tables_are_the_table_of_words() {
    use seqasub_lang::words;
    let text = std::fs::read_to_string("docs/language.md").expect("docs/language.md");
    for (heading, fields) in [
        ("## `probe`", words::PROBE_FIELDS),
        ("## `belief`", words::BELIEF_FIELDS),
    ] {
        let documented: Vec<String> = first_cells(&text, heading).iter().map(|c| field_word(c)).collect();
        assert_eq!(documented, fields, "the fields under {heading}");
    }
    let units: Vec<String> = first_cells(
        &text,
        "A number may carry a unit; the tree holds every quantity in SI units.",
    )
    .iter()
    .flat_map(|c| {
        c.split(", ")
            .map(|u| u.trim_matches('`').to_string())
            .collect::<Vec<_>>()
    })
    .collect();
    let table: Vec<&str> = words::UNITS.iter().map(|u| u.word).collect();
    assert_eq!(units, table, "the units' table");
    // The syntax of every solid: `KIND NAME { FIELD ... }`, its field words in the table's order.
    for kind in words::SOLIDS {
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{} NAME", kind.word)))
            .unwrap_or_else(|| panic!("docs/language.md has no syntax line for `{}`", kind.word));
        let body = line.split_once('{').map_or("", |(_, b)| b);
        let fields: Vec<&str> = body
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .filter(|w| !w.is_empty() && w.chars().all(|c| c.is_ascii_lowercase()))
            .collect();
        assert_eq!(fields, kind.fields, "the fields of `{}` in its syntax line", kind.word);
    }
}
