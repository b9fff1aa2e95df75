//! The front end never panics and every diagnostic's span lies inside the source: on arbitrary
//! strings, and on the shipped files with tokens deleted, duplicated and swapped.

mod common;

use common::tokens;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

fn shipped() -> Vec<String> {
    common::hier_files("hierarchies")
        .iter()
        .map(|p| std::fs::read_to_string(p).expect("read"))
        .collect()
}

fn assert_sound(source: &str) {
    if let Err(error) = seqasub::compile(source) {
        let diagnostics = error.diagnostics();
        assert!(!diagnostics.is_empty());
        for d in error.diagnostics() {
            assert!(
                d.span().start <= d.span().end && d.span().end <= source.len(),
                "span {:?} outside {} bytes",
                d.span(),
                source.len()
            );
            assert!(
                source.is_char_boundary(d.span().start) && source.is_char_boundary(d.span().end),
                "span not on a char boundary"
            );
            assert_ne!(d.code(), "seqasub::internal", "internal error on {source:?}");
            for (span, _) in d.related() {
                assert!(span.end <= source.len());
            }
        }
        // Rendering must not panic either.
        let _ = seqasub::diagnostics::render(error.diagnostics(), "case.hier", source, false);
    }
}

#[derive(Clone, Debug)]
enum Mutation {
    Delete(usize),
    Duplicate(usize),
    Swap(usize, usize),
    Insert(usize, &'static str),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let inserts = prop::sample::select(vec![
        "{", "}", "(", ")", "[", "]", ",", "-", "0", "1e999", "deg", "root", "task", "x", "/", "\u{e9}", "\n", "0 / 0",
    ]);
    prop_oneof![
        any::<usize>().prop_map(Mutation::Delete),
        any::<usize>().prop_map(Mutation::Duplicate),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap(a, b)),
        (any::<usize>(), inserts).prop_map(|(a, s)| Mutation::Insert(a, s)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: RngSeed::Fixed(1), ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_strings_never_panic(source in "\\PC{0,200}") {
        assert_sound(&source);
    }

    #[test]
    fn grammar_shaped_strings_never_panic(source in "[a-z_ {}()\\[\\],.~+*/<>=0-9-]{0,300}") {
        assert_sound(&source);
    }

    #[test]
    fn mutated_files_never_panic(file in 0usize..4, mutations in prop::collection::vec(mutation(), 1..6)) {
        let files = shipped();
        let mut toks = tokens(&files[file % files.len()]);
        for m in mutations {
            let n = toks.len().max(1);
            match m {
                Mutation::Delete(i) => { if !toks.is_empty() { toks.remove(i % n); } }
                Mutation::Duplicate(i) => { if !toks.is_empty() { let t = toks[i % n].clone(); toks.insert(i % n, t); } }
                Mutation::Swap(a, b) => { if !toks.is_empty() { toks.swap(a % n, b % n); } }
                Mutation::Insert(i, s) => toks.insert(i % (toks.len() + 1), s.to_string()),
            }
        }
        assert_sound(&toks.concat());
    }
}

#[test]
fn deep_nesting_is_a_diagnostic_not_a_stack_overflow() {
    let source = format!(
        "world {{ param z ~ normal({}1 m{}, 1 cm) }}",
        "(".repeat(100_000),
        ")".repeat(100_000)
    );
    let error = seqasub::compile(&source).expect_err("too deep");
    let diagnostics = error.diagnostics();
    assert_eq!(diagnostics[0].code(), "seqasub::too_deep");
}

#[test]
fn a_long_chain_of_tasks_is_bounded() {
    let mut source =
        String::from("world { param z ~ normal(0.7 m, 1 cm) }\nprobe { ball 1 cm noise 1 mm home [0, 0, 1 m] }\n");
    source.push_str("root task T0 { children T1 goal reach [0, 0, z] }\n");
    for i in 1..5000 {
        source.push_str(&format!("task T{i} {{ children T{} }}\n", i + 1));
    }
    let error = seqasub::compile(&source).expect_err("too many tasks");
    let diagnostics = error.diagnostics();
    assert!(diagnostics.iter().any(|d| d.code() == "seqasub::over_limit"));
}

#[test]
fn long_flat_expressions_do_not_overflow() {
    for body in [
        "1 m + ".repeat(50_000) + "1 m",
        "-".repeat(50_000) + "1 m",
        "1 * ".repeat(50_000) + "1 m",
    ] {
        let source = format!("world {{ param z ~ normal({body}, 1 cm) }}");
        assert_sound(&source);
    }
}
