//! The architecture's invariants that a crate boundary alone does not state: what each library
//! crate may depend on, and that the engine's library code does no file IO but through
//! `src/files.rs` (the command line writes files too). See ARCHITECTURE.md.

use std::path::Path;
use std::process::Command;

/// The crates in the normal-dependency tree of a package, as `cargo tree` prints them.
fn dependencies(args: &[&str]) -> Vec<String> {
    let output = Command::new(env!("CARGO"))
        .args([
            "tree",
            "--offline",
            "--edges",
            "normal",
            "--prefix",
            "none",
            "--format",
            "{p}",
        ])
        .args(args)
        .output()
        .expect("run cargo tree");
    assert!(
        output.status.success(),
        "cargo tree {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| line.split_whitespace().next().map(str::to_string))
        .collect()
}

fn assert_absent(crates: &[String], forbidden: &[&str], what: &str) {
    let found: Vec<&&str> = forbidden.iter().filter(|f| crates.iter().any(|c| c == **f)).collect();
    assert!(found.is_empty(), "{what} depends on {found:?}");
}

#[test]
fn the_language_crate_cannot_reach_geometry_randomness_or_the_command_line() {
    let crates = dependencies(&["-p", "seqasub-lang"]);
    assert!(crates.iter().any(|c| c == "pest"), "the tree was not read: {crates:?}");
    assert_absent(
        &crates,
        &[
            "parry3d-f64",
            "rand",
            "rand_chacha",
            "rayon",
            "clap",
            "nalgebra",
            "miette",
            "serde_json",
        ],
        "seqasub-lang",
    );
}

#[test]
fn the_engine_without_default_features_has_no_command_line() {
    let crates = dependencies(&["-p", "seqasub", "--no-default-features"]);
    assert!(
        crates.iter().any(|c| c == "parry3d-f64"),
        "the tree was not read: {crates:?}"
    );
    assert_absent(&crates, &["clap", "miette"], "seqasub --no-default-features");
    // The check can fail: with its default features the same package does have them.
    let full = dependencies(&["-p", "seqasub"]);
    assert!(
        full.iter().any(|c| c == "clap") && full.iter().any(|c| c == "miette"),
        "{full:?}"
    );
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("list a source directory") {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The library reads files in one module, `src/files.rs` (`Disk`, under the limits and the rules
/// for the files a hierarchy names); everything else reaches files through its `Files` trait.
#[test]
fn only_the_command_line_and_the_file_access_module_touch_files() {
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    rust_files(Path::new("lang/src"), &mut files);
    let library: Vec<_> = files
        .into_iter()
        .filter(|p| {
            !p.starts_with("src/cli")
                && !p.starts_with("src/bin")
                && !p.ends_with("src/main.rs")
                && !p.ends_with("src/files.rs")
        })
        .collect();
    assert!(library.len() > 20, "the library's sources were not found");
    for path in library {
        let text = std::fs::read_to_string(&path).expect("read a source file");
        for needle in ["std::fs", "fs::File", "File::open", "File::create", "OpenOptions"] {
            assert!(!text.contains(needle), "{} uses `{needle}`", path.display());
        }
    }
}

/// The modules of a crate's library that each module names (`crate::x`, outside comments),
/// from the top-level modules' files below `dir` (the command line and binaries left out).
fn module_references(dir: &Path) -> std::collections::BTreeMap<String, std::collections::BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(dir, &mut files);
    let mut graph: std::collections::BTreeMap<String, std::collections::BTreeSet<String>> = Default::default();
    for path in files {
        let relative = path.strip_prefix(dir).expect("below the directory");
        let first = relative
            .components()
            .next()
            .and_then(|c| c.as_os_str().to_str())
            .expect("a module's file");
        let module = first.trim_end_matches(".rs").to_string();
        if matches!(module.as_str(), "cli" | "bin" | "main" | "lib") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("read a source file");
        let named = graph.entry(module.clone()).or_default();
        for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
            for (at, _) in line.match_indices("crate::") {
                let rest = &line[at + "crate::".len()..];
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if name != module && !name.is_empty() {
                    named.insert(name);
                }
            }
        }
    }
    graph
}

/// Every module names only modules of lower layers: no import runs back up, none goes through
/// the crate root's re-exports (the root is a facade for users), and so there is no circle.
fn assert_layered(dir: &str, layers: &[&[&str]]) {
    let layer_of = |m: &str| layers.iter().position(|l| l.contains(&m));
    let graph = module_references(Path::new(dir));
    assert!(
        graph.len() >= layers.iter().map(|l| l.len()).sum::<usize>() - 1,
        "{dir}: modules not found"
    );
    let mut wrong = Vec::new();
    for (module, named) in &graph {
        let Some(layer) = layer_of(module) else {
            wrong.push(format!("`{module}` is in no layer: add it to the test's table"));
            continue;
        };
        for other in named {
            match layer_of(other) {
                Some(l) if l < layer => {}
                Some(_) => wrong.push(format!("`{module}` names `crate::{other}`, which is not below it")),
                None => wrong.push(format!(
                    "`{module}` names `crate::{other}`, not a module: a re-export of the crate root"
                )),
            }
        }
    }
    assert!(wrong.is_empty(), "{dir}:\n{}", wrong.join("\n"));
}

#[test]
fn the_engines_modules_are_layered() {
    assert_layered(
        "src",
        &[
            &["math", "seed", "dispatch", "files"],
            &["belief", "sweep"],
            &["world"],
            &["motion"],
            &["log", "gain", "trajectory"],
            &["mesh", "backend"],
            &["load", "interp"],
            &["reopen", "experiment"],
            &["view"],
        ],
    );
}

#[test]
fn the_language_crates_modules_are_layered() {
    assert_layered(
        "lang/src",
        &[
            &["names", "words"],
            &["tree"],
            &["diagnostics"],
            &["syntax"],
            &["compile", "outline"],
            &["validate", "edit"],
        ],
    );
}
