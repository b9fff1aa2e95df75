//! `seqasub lsp` through JSON-RPC on its stdin and stdout, as an editor drives it: a broken file
//! gets its diagnostics (the codes and helps of `seqasub check`), the fixed file none; hover,
//! definition, completion and formatting answer; shutdown and exit end the process with 0.

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

/// `seqasub lsp`, its stdin piped.
fn server(stdout: Stdio, stderr: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_seqasub"))
        .arg("lsp")
        .stdin(Stdio::piped())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .expect("start seqasub lsp")
}

struct Client {
    child: Child,
    stdin: ChildStdin,
    messages: Receiver<Value>,
    next_id: i64,
}

impl Client {
    fn start() -> Client {
        let mut child = server(Stdio::piped(), Stdio::inherit());
        let stdin = child.stdin.take().expect("stdin");
        let stdout = child.stdout.take().expect("stdout");
        let (tx, rx) = channel();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            loop {
                let mut length = None;
                loop {
                    let mut line = String::new();
                    if reader.read_line(&mut line).unwrap_or(0) == 0 {
                        return;
                    }
                    let line = line.trim_end();
                    if line.is_empty() {
                        break;
                    }
                    if let Some(v) = line.strip_prefix("Content-Length: ") {
                        length = v.parse::<usize>().ok();
                    }
                }
                let Some(n) = length else { return };
                let mut body = vec![0; n];
                if reader.read_exact(&mut body).is_err() {
                    return;
                }
                let Ok(value) = serde_json::from_slice::<Value>(&body) else {
                    return;
                };
                if tx.send(value).is_err() {
                    return;
                }
            }
        });
        Client {
            child,
            stdin,
            messages: rx,
            next_id: 1,
        }
    }

    fn send(&mut self, message: Value) {
        let body = message.to_string();
        write!(self.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("write");
        self.stdin.flush().expect("flush");
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(json!({ "jsonrpc": "2.0", "method": method, "params": params }));
    }

    /// A request's result (the messages before its response are skipped).
    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        self.send(json!({ "jsonrpc": "2.0", "id": id, "method": method, "params": params }));
        loop {
            let m = self.next();
            if m["id"] == json!(id) {
                assert!(m.get("error").is_none(), "{method}: {m}");
                return m["result"].clone();
            }
        }
    }

    fn next(&mut self) -> Value {
        self.messages
            .recv_timeout(Duration::from_secs(30))
            .expect("the server answers within 30 s")
    }

    /// The next diagnostics published for a document.
    fn diagnostics(&mut self, uri: &str) -> Vec<Value> {
        loop {
            let m = self.next();
            if m["method"] == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri {
                return m["params"]["diagnostics"].as_array().cloned().unwrap_or_default();
            }
        }
    }
}

/// The LSP position of the first `needle` in `text`, `into` characters into it.
fn at(text: &str, needle: &str, into: usize) -> Value {
    let i = text.find(needle).unwrap_or_else(|| panic!("`{needle}` in the text")) + into;
    let line = text[..i].matches('\n').count();
    let column = text[..i].rsplit('\n').next().map_or(0, |l| l.encode_utf16().count());
    json!({ "line": line, "character": column })
}

#[test]
fn an_editor_gets_diagnostics_hover_definition_completion_and_formatting() {
    let good = std::fs::read_to_string("hierarchies/peg_in_hole.hier").expect("read");
    let broken = good.replacen("until std(z) < 5 mm", "until std(h) < 5 mm", 1);
    assert_ne!(good, broken);
    let dir = std::env::temp_dir().join(format!("seqasub-lsp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let uri = format!("file://{}/peg.hier", dir.display());
    let mut c = Client::start();
    let init = c.request(
        "initialize",
        json!({ "processId": null, "rootUri": null, "capabilities": {} }),
    );
    let caps = &init["capabilities"];
    for cap in [
        "hoverProvider",
        "definitionProvider",
        "completionProvider",
        "documentFormattingProvider",
    ] {
        assert!(!caps[cap].is_null(), "{cap}: {init}");
    }
    c.notify("initialized", json!({}));

    // A broken file: the same diagnostic `seqasub check` gives, with its code, range and help.
    c.notify(
        "textDocument/didOpen",
        json!({ "textDocument": { "uri": uri, "languageId": "seqasub", "version": 1, "text": broken } }),
    );
    let d = c.diagnostics(&uri);
    assert_eq!(d.len(), 1, "{d:#?}");
    assert_eq!(d[0]["code"], "seqasub::unknown_parameter", "{d:#?}");
    assert_eq!(d[0]["range"]["start"], at(&broken, "std(h)", 4), "{d:#?}");
    assert_eq!(d[0]["source"], "seqasub");
    let message = d[0]["message"].as_str().expect("message");
    assert!(message.contains("help:"), "{message}");

    // Fixed: no diagnostics.
    c.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": uri, "version": 2 }, "contentChanges": [{ "text": good }] }),
    );
    assert!(c.diagnostics(&uri).is_empty());

    let doc = json!({ "uri": uri });
    // Hover on a use of a parameter: its prior, its unit and its doc comment.
    let h = c.request(
        "textDocument/hover",
        json!({ "textDocument": doc, "position": at(&good, "std(z)", 4) }),
    );
    let text = h["contents"]["value"].as_str().expect("markdown");
    assert!(text.contains("normal(0.7 m, 0.1 m) in [0.3 m, 1.1 m]"), "{text}");
    assert!(text.contains("Height of the table's top surface."), "{text}");
    // Hover on a task: its kind, what it localises, its cost model.
    let h = c.request(
        "textDocument/hover",
        json!({ "textDocument": doc, "position": at(&good, "children Detect_Z, Detect_E", 20) }),
    );
    let text = h["contents"]["value"].as_str().expect("markdown");
    assert!(text.contains("lower-level task, 100 candidate actions"), "{text}");
    assert!(text.contains("localizes x, y, w, l"), "{text}");
    assert!(text.contains("cost expected_actions"), "{text}");

    // Definition of an anchor's task and of a shape's parameter.
    let def = c.request(
        "textDocument/definition",
        json!({ "textDocument": doc, "position": at(&good, "at Detect_Z.contact", 5) }),
    );
    assert_eq!(def["uri"], uri);
    assert_eq!(def["range"]["start"], at(&good, "task Detect_Z", 5), "{def}");
    let def = c.request(
        "textDocument/definition",
        json!({ "textDocument": doc, "position": at(&good, "size [w, l", 7) }),
    );
    assert_eq!(def["range"]["start"], at(&good, "param w", 6), "{def}");

    // Completion: tasks after `children`, keywords and parameters elsewhere.
    let line_end = |needle: &str| {
        let p = at(&good, needle, needle.len());
        json!({ "textDocument": doc, "position": p })
    };
    let items = c.request("textDocument/completion", line_end("children Detect_Z, "));
    let labels: Vec<&str> = items
        .as_array()
        .expect("items")
        .iter()
        .filter_map(|i| i["label"].as_str())
        .collect();
    assert!(labels.contains(&"Detect_E") && labels.contains(&"Root"), "{labels:?}");
    assert!(!labels.contains(&"w"), "only tasks after `children`: {labels:?}");
    let items = c.request("textDocument/completion", line_end("  goal reach [x, y, "));
    let labels: Vec<&str> = items
        .as_array()
        .expect("items")
        .iter()
        .filter_map(|i| i["label"].as_str())
        .collect();
    for want in ["z", "w", "until", "linspace", "estimate"] {
        assert!(labels.contains(&want), "{want} in {labels:?}");
    }

    // Formatting: a badly spaced file gets one edit, the canonical layout.
    let messy = good.replace("  particles 1000", "particles     1000");
    c.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": uri, "version": 3 }, "contentChanges": [{ "text": messy }] }),
    );
    assert!(c.diagnostics(&uri).is_empty());
    let edits = c.request(
        "textDocument/formatting",
        json!({ "textDocument": doc, "options": { "tabSize": 2, "insertSpaces": true } }),
    );
    let edits = edits.as_array().expect("edits");
    assert_eq!(edits.len(), 1);
    assert_eq!(
        edits[0]["newText"],
        good.as_str(),
        "the shipped file is in the canonical layout"
    );

    // An unknown request is an error, not a crash; then shutdown and exit.
    c.send(json!({ "jsonrpc": "2.0", "id": 99, "method": "textDocument/rename", "params": {} }));
    loop {
        let m = c.next();
        if m["id"] == 99 {
            assert_eq!(m["error"]["code"], -32601, "{m}");
            break;
        }
    }
    assert_eq!(c.request("shutdown", Value::Null), Value::Null);
    c.notify("exit", Value::Null);
    let status = c.child.wait().expect("the server exits");
    assert!(status.success(), "{status}");
}

#[test]
fn garbage_on_stdin_ends_the_server_with_an_error_not_a_panic() {
    let mut child = server(Stdio::null(), Stdio::piped());
    let mut stdin = child.stdin.take().expect("stdin");
    stdin.write_all(b"Content-Length: 5\r\n\r\nhello").expect("write");
    drop(stdin);
    let out = child.wait_with_output().expect("exit");
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("error: seqasub lsp"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}
