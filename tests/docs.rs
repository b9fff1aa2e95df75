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
