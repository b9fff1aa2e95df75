//! `editors/vscode/`: the VS Code extension's manifest, and its TextMate grammar run by
//! `vscode-textmate` with `vscode-oniguruma` (VS Code's own tokeniser, from npm) over every shipped
//! `.hier` file: no token with a scope the grammar does not define, no comment text outside a
//! comment scope, no keyword unscoped, no unit after a number without the unit scope
//! (`editors/vscode/test/tokenize.js`). The tokeniser needs Node and the two packages
//! (`SEQASUB_NODE_MODULES`, their `node_modules`), so it is `#[ignore]`d: cargo reports it as
//! ignored where they may be missing, never as passed. `-- --ignored` runs it, and missing, they
//! fail it; `.ci/run` installs them and runs it.

use std::process::Command;

#[test]
fn the_extension_declares_the_language_its_grammar_and_the_server() {
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("editors/vscode/package.json").expect("package.json"))
            .expect("JSON");
    let language = &manifest["contributes"]["languages"][0];
    assert_eq!(language["id"], "seqasub");
    assert!(
        language["extensions"]
            .as_array()
            .expect("extensions")
            .contains(&".hier".into())
    );
    let grammar = &manifest["contributes"]["grammars"][0];
    let path = format!("editors/vscode/{}", grammar["path"].as_str().expect("a path"));
    let grammar_json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("the grammar")).expect("JSON");
    assert_eq!(grammar_json["scopeName"], grammar["scopeName"]);
    let configuration = format!("editors/vscode/{}", language["configuration"].as_str().expect("a path"));
    let _: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(configuration).expect("configuration")).expect("JSON");
    let main = std::fs::read_to_string("editors/vscode/extension.js").expect("extension.js");
    assert!(main.contains(r#"args: ["lsp"]"#), "the extension starts `seqasub lsp`");
}

#[test]
#[ignore = "needs node and vscode-textmate: SEQASUB_NODE_MODULES=DIR cargo test --release --test editor_grammar -- --ignored"]
fn the_grammar_scopes_every_shipped_hierarchy() {
    let node = Command::new("node")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(node, "no node on the path");
    let modules = std::env::var_os("SEQASUB_NODE_MODULES")
        .expect("SEQASUB_NODE_MODULES names the node_modules of vscode-textmate and vscode-oniguruma");
    let mut files: Vec<String> = std::fs::read_dir("hierarchies")
        .expect("hierarchies")
        .filter_map(|e| e.ok())
        .map(|e| e.path().display().to_string())
        .filter(|p| p.ends_with(".hier"))
        .collect();
    files.sort();
    assert!(files.len() >= 10, "{files:?}");
    let o = Command::new("node")
        .env("NODE_PATH", modules)
        .arg("editors/vscode/test/tokenize.js")
        .arg("editors/vscode/syntaxes/seqasub.tmLanguage.json")
        .arg(seqasub_lang::words::all().join(","))
        .args(&files)
        .output()
        .expect("run node");
    let out = String::from_utf8_lossy(&o.stdout);
    eprintln!("{out}{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "{out}");
    assert!(out.contains(&format!("{} files", files.len())), "{out}");
}
