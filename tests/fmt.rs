//! `seqasub fmt`: on every `.hier` file of the repository and every example of the language
//! reference, the layout is idempotent, keeps every comment, and compiles to the same tree (or to
//! the same diagnostics); the shipped hierarchies and the reference's examples are formatted; the
//! command line writes in place, `--check` lists what would change, and a syntax error is
//! reported.

mod common;

use common::{seqasub, stderr, stdout};
use std::path::PathBuf;

/// Every `.hier` file under the repository's hierarchies, tests and examples, and every
/// ```hier block of `docs/language.md`, with a name.
fn sources() -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut dirs = vec![
        PathBuf::from("hierarchies"),
        PathBuf::from("tests"),
        PathBuf::from("examples"),
    ];
    while let Some(dir) = dirs.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
        paths.sort();
        for path in paths {
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "hier") {
                let text = std::fs::read_to_string(&path).expect("a readable file");
                out.push((path.display().to_string(), text));
            }
        }
    }
    for (name, code) in reference_examples() {
        out.push((name, code));
    }
    out
}

fn reference_examples() -> Vec<(String, String)> {
    let text = std::fs::read_to_string("docs/language.md").expect("docs/language.md");
    text.split("```hier\n")
        .skip(1)
        .enumerate()
        .map(|(i, block)| {
            let code = block.split("```").next().expect("a closed block");
            (format!("docs/language.md example {}", i + 1), code.to_string())
        })
        .collect()
}

/// The comments and doc comments of a text, in order, each trimmed.
fn comments(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_text = false;
    for line in text.lines() {
        let bytes = line.as_bytes();
        let mut k = 0;
        while k < bytes.len() {
            match bytes[k] {
                b'"' => in_text = !in_text,
                b'/' if !in_text && bytes.get(k + 1) == Some(&b'/') => {
                    out.push(line[k..].trim_end().to_string());
                    break;
                }
                _ => {}
            }
            k += 1;
        }
        in_text = false;
    }
    out
}

/// A tree without the source positions of its mesh paths (kept for the loader's diagnostics).
fn without_positions(mut tree: seqasub::TaskTree) -> seqasub::TaskTree {
    for asset in tree.assets_mut() {
        asset.at = (0, 0);
    }
    tree
}

fn codes(error: &seqasub::CompileError) -> Vec<String> {
    error.diagnostics().iter().map(|d| d.code().to_string()).collect()
}

#[test]
fn the_layout_is_idempotent_keeps_comments_and_compiles_to_the_same_tree() {
    let mut formatted = 0;
    for (name, text) in sources() {
        let Ok(once) = seqasub::format(&text) else {
            // A syntax error: nothing to format, and the compiler says why.
            assert!(
                seqasub::compile(&text).is_err(),
                "{name}: fmt refused a file that compiles"
            );
            continue;
        };
        formatted += 1;
        let twice = seqasub::format(&once).unwrap_or_else(|e| panic!("{name}: its layout does not parse: {e}"));
        assert_eq!(once, twice, "{name}: formatting twice changes the text");
        assert_eq!(
            comments(&text),
            comments(&once),
            "{name}: a comment was lost or changed"
        );
        match (seqasub::compile(&text), seqasub::compile(&once)) {
            (Ok(a), Ok(b)) => assert_eq!(
                without_positions(a),
                without_positions(b),
                "{name}: the layout compiles to another tree"
            ),
            (Err(a), Err(b)) => assert_eq!(codes(&a), codes(&b), "{name}: other diagnostics"),
            (a, b) => panic!("{name}: compiled {} before and {} after", a.is_ok(), b.is_ok()),
        }
        assert!(once.lines().all(|l| l.trim_end() == l), "{name}: trailing spaces");
    }
    assert!(formatted >= 60, "only {formatted} files formatted");
}

#[test]
fn the_shipped_hierarchies_and_the_reference_examples_are_formatted() {
    for (name, text) in sources() {
        if name.starts_with("hierarchies/") || name.starts_with("docs/") {
            let once = seqasub::format(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(once == text, "{name} is not formatted: run `seqasub fmt` on it\n{once}");
        }
    }
}

#[test]
fn the_layout_puts_one_clause_a_line_and_aligns_fields() {
    let text = "world{param z~normal(0.7m,5cm) in[0.3 m,1.2 m] box t{center[0,0,z-1 cm]size[1 m,1 m,2 cm]} floor at 0 m}\n\
                probe{ball 1 cm noise 2 mm // the sensor\nhome[0,0,1.2 m] release offset 1 mm}\n\
                root task R{localizes z actions 3{start linspace([0,0,1.1 m],[0.1 m,0,1.1 m]) move down until contact within 1 m}\n\
                until std(z)<3 mm or(budget 5) goal reach[0,0,-z+12 cm]}\n";
    let expected = "\
world {
  param z ~ normal(0.7 m, 5 cm) in [0.3 m, 1.2 m]
  box t { center [0, 0, z - 1 cm]  size [1 m, 1 m, 2 cm] }
  floor at 0 m
}

probe {
  ball  1 cm
  noise 2 mm  // the sensor
  home  [0, 0, 1.2 m]
  release offset 1 mm
}

root task R {
  localizes z
  actions 3 {
    start linspace([0, 0, 1.1 m], [0.1 m, 0, 1.1 m])
    move down until contact within 1 m
  }
  until std(z) < 3 mm or (budget 5)
  goal reach [0, 0, -z + 12 cm]
}
";
    match seqasub::format(text) {
        Ok(out) => assert_eq!(out, expected, "\n{out}"),
        // `or (budget 5)`: a budget in parentheses is refused by the compiler, not the parser.
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn fmt_writes_in_place_and_check_lists_what_would_change() {
    let dir = std::env::temp_dir().join(format!("seqasub-fmt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let shipped = std::fs::read_to_string("hierarchies/hand_table.hier").expect("the file");
    let messy = dir.join("messy.hier");
    let tidy = dir.join("tidy.hier");
    std::fs::write(
        &messy,
        shipped
            .replace("  ball  1 cm", "ball    1cm")
            .replace("select greedy\n", "select greedy "),
    )
    .expect("write");
    std::fs::write(&tidy, &shipped).expect("write");
    assert_ne!(std::fs::read_to_string(&messy).expect("read"), shipped);
    let (m, t) = (messy.display().to_string(), tidy.display().to_string());

    let o = seqasub(&["fmt", "--check", &m, &t]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(stdout(&o).trim(), m, "only the messy file is listed");
    assert_ne!(
        std::fs::read_to_string(&messy).expect("read"),
        shipped,
        "--check changes nothing"
    );

    let o = seqasub(&["fmt", &m, &t]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&messy).expect("read"), shipped);
    assert_eq!(
        stdout(&o).trim(),
        format!("reformatted {m}"),
        "the changed file is named, the tidy one not"
    );
    let o = seqasub(&["fmt", "--check", &m, &t]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));

    let broken = dir.join("broken.hier");
    std::fs::write(&broken, shipped.replace("goal reach", "goal press")).expect("write");
    let o = seqasub(&["fmt", &broken.display().to_string()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("found `press`"), "{}", stderr(&o));
    let o = seqasub(&["fmt", &dir.join("missing.hier").display().to_string()]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Regression (issue 33): on a file with semantic errors, `fmt` wrote one with a syntax error.
/// Mutants of every file (`common::mutate`) that parse are formatted for `SEQASUB_FMT_FUZZ_SECONDS`
/// (3 by default): the result must parse, and formatting it again must change nothing.
#[test]
fn formatting_never_turns_a_file_that_parses_into_one_that_does_not() {
    let seconds: u64 = std::env::var("SEQASUB_FMT_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let files = common::mutate::corpus();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(seconds);
    let (mut tried, mut formatted) = (0u64, 0u64);
    let mut k = 1;
    while std::time::Instant::now() < deadline {
        let mut source = common::mutate::mutant(&files, k);
        // Half the mutants also get troublemakers at random characters, not only between tokens.
        let mut draws = common::mutate::Draws::new(k ^ 0x5eed);
        if draws.below(2) == 0 {
            for _ in 0..1 + draws.below(3) {
                let boundaries: Vec<usize> = (0..=source.len()).filter(|&i| source.is_char_boundary(i)).collect();
                let at = boundaries[draws.below(boundaries.len())];
                let insert = common::mutate::INSERTS[draws.below(common::mutate::INSERTS.len())];
                source.insert_str(at, insert);
            }
        }
        let out = match seqasub::format(&source) {
            Ok(out) => out,
            Err(e) => {
                // A syntax error is the file's; the layout's guard refusing a file that parses
                // (`seqasub::internal`) is a bug of the layout.
                let internal = e.diagnostics().iter().find(|d| d.code() == "seqasub::internal");
                assert!(
                    internal.is_none(),
                    "mutant {k}: {}\n--- source\n{source}",
                    internal.map(|d| d.message()).unwrap_or_default()
                );
                tried += 1;
                k += 1;
                continue;
            }
        };
        {
            formatted += 1;
            match seqasub::format(&out) {
                Ok(again) => assert_eq!(
                    again, out,
                    "mutant {k}: formatting twice changed it\n--- source\n{source}"
                ),
                Err(e) => panic!(
                    "mutant {k}: the formatted file does not parse: {}\n--- source\n{source}\n--- formatted\n{out}",
                    e.into_diagnostics().first().map(|d| d.message()).unwrap_or_default()
                ),
            }
        }
        tried += 1;
        k += 1;
    }
    eprintln!("{tried} mutants, {formatted} formatted");
    assert!(formatted >= 20, "only {formatted} mutants parsed");
}
