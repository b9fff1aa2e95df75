//! `seqasub lsp` through JSON-RPC on its stdin and stdout, as an editor drives it: a broken file
//! gets its diagnostics (the codes and helps of `seqasub check`), the fixed file none; hover,
//! definition, completion and formatting answer; shutdown and exit end the process with 0; and a
//! random-edit fuzz (`SEQASUB_LSP_FUZZ_SECONDS`) finds no panic, error answer or runaway memory.

mod common;

use common::mutate::{Draws, INSERTS, corpus, mutant};
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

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
    /// A server, initialised, with one document open.
    fn opened(uri: &str, text: &str) -> Client {
        let mut c = Client::start();
        c.request(
            "initialize",
            json!({ "processId": null, "rootUri": null, "capabilities": {} }),
        );
        c.notify("initialized", json!({}));
        c.notify(
            "textDocument/didOpen",
            json!({ "textDocument": { "uri": uri, "languageId": "seqasub", "version": 1, "text": text } }),
        );
        c
    }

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
    assert_eq!(
        labels,
        ["Detect_E"],
        "after `children`, only the other tasks not yet listed (not the root itself)"
    );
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

/// Regression (issue 33): hover and definition right after a multi-byte character (the end of
/// `// café`) panicked the server, and `Content-Length: 99999999999999` aborted it allocating.
/// Positions count UTF-16 units; a message over the size limit is answered with an error and the
/// session goes on.
#[test]
fn multi_byte_text_and_oversized_messages_are_answered() {
    let text = std::fs::read_to_string("tests/data/trust/lsp_multibyte.hier").expect("read");
    let uri = "file:///tmp/seqasub-lsp-multibyte.hier";
    let mut c = Client::opened(uri, &text);
    c.diagnostics(uri);
    let doc = json!({ "uri": uri });
    // Every position of the file's lines, one UTF-16 unit past each end too.
    for (line, l) in text.lines().enumerate() {
        for character in 0..=l.encode_utf16().count() + 1 {
            let position = json!({ "line": line, "character": character });
            for method in [
                "textDocument/hover",
                "textDocument/definition",
                "textDocument/completion",
            ] {
                c.request(method, json!({ "textDocument": doc, "position": position }));
            }
        }
    }
    // After the crab (two UTF-16 units), `z` is still found as the parameter.
    let hover = c.request(
        "textDocument/hover",
        json!({ "textDocument": doc, "position": at(&text, "\u{1f980} z", 5) }),
    );
    let shown = hover["contents"]["value"].as_str().unwrap_or_default();
    assert!(shown.contains("**parameter** `z`"), "{hover}");

    // A request over the limit is answered by its id, with an error, without being read whole.
    let body = format!(
        r#"{{"jsonrpc":"2.0","id":4242,"method":"textDocument/hover","params":"{}"}}"#,
        " ".repeat(65 << 20)
    );
    write!(c.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("write");
    c.stdin.flush().expect("flush");
    loop {
        let m = c.next();
        if m["id"] == 4242 {
            assert_eq!(m["error"]["code"], -32600, "{m}");
            let message = m["error"]["message"].as_str().unwrap_or_default();
            assert!(message.contains("over the limit of 64 MiB"), "{m}");
            break;
        }
    }
    // Garbage is refused and the session goes on.
    write!(c.stdin, "Content-Length: 5\r\n\r\nhello").expect("write");
    c.stdin.flush().expect("flush");
    assert_eq!(c.request("shutdown", Value::Null), Value::Null);
    c.notify("exit", Value::Null);
    assert!(c.child.wait().expect("exit").success());

    // A size no machine has, then the input ends: a clean error, not an abort.
    let mut child = server(Stdio::null(), Stdio::piped());
    let mut stdin = child.stdin.take().expect("stdin");
    let init = r#"{"jsonrpc":"2.0","id":1,"method":"initialize","params":{"processId":null,"rootUri":null,"capabilities":{}}}"#;
    write!(stdin, "Content-Length: {}\r\n\r\n{init}", init.len()).expect("write");
    stdin
        .write_all(b"Content-Length: 99999999999999\r\n\r\n{\"id\":2}")
        .expect("write");
    drop(stdin);
    let out = child.wait_with_output().expect("exit");
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("error: seqasub lsp"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// A random-edit fuzz of the server: for `SEQASUB_LSP_FUZZ_SECONDS` (3 by default; `.ci/run`
/// gives it 60), the document becomes a mutant of a corpus file (`common::mutate`, multi-byte text
/// and `let` chains among the insertions) or has a troublemaker inserted at a random character,
/// and hover, definition, completion and formatting are asked at random positions, some past the
/// ends of lines and of the text. Every request must be answered without an error, the server must
/// not panic, and its peak memory must stay under 512 MiB. Step `k` is a function of `k` alone:
/// a failure names it, and `SEQASUB_LSP_FUZZ_START=k` starts there.
#[test]
fn random_edits_never_break_the_language_server() {
    let seconds: u64 = std::env::var("SEQASUB_LSP_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let start: u64 = std::env::var("SEQASUB_LSP_FUZZ_START")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let files = corpus();
    let uri = "file:///tmp/seqasub-lsp-fuzz/fuzz.hier";
    let doc = json!({ "uri": uri });
    let mut c = Client::start();
    c.request(
        "initialize",
        json!({ "processId": null, "rootUri": null, "capabilities": {} }),
    );
    c.notify("initialized", json!({}));
    let mut text = files[0].clone();
    c.notify(
        "textDocument/didOpen",
        json!({ "textDocument": { "uri": uri, "languageId": "seqasub", "version": 1, "text": text } }),
    );
    let deadline = Instant::now() + Duration::from_secs(seconds);
    let (mut steps, mut requests) = (0u64, 0u64);
    let mut k = start;
    while Instant::now() < deadline {
        let mut rng = Draws::new(k.wrapping_mul(7919));
        if rng.below(3) == 0 {
            let boundaries: Vec<usize> = (0..=text.len()).filter(|&i| text.is_char_boundary(i)).collect();
            let at = boundaries[rng.below(boundaries.len())];
            text.insert_str(at, INSERTS[rng.below(INSERTS.len())]);
        } else {
            text = mutant(&files, k);
        }
        c.notify(
            "textDocument/didChange",
            json!({ "textDocument": { "uri": uri, "version": k + 1 }, "contentChanges": [{ "text": text }] }),
        );
        let lines = text.lines().count() + 2;
        for _ in 0..4 {
            let method = [
                "textDocument/hover",
                "textDocument/definition",
                "textDocument/completion",
                "textDocument/formatting",
            ][rng.below(4)];
            let position = json!({ "line": rng.below(lines), "character": rng.below(160) });
            let params = if method == "textDocument/formatting" {
                json!({ "textDocument": doc, "options": { "tabSize": 2, "insertSpaces": true } })
            } else {
                json!({ "textDocument": doc, "position": position })
            };
            let id = c.next_id;
            c.next_id += 1;
            c.send(json!({ "jsonrpc": "2.0", "id": id, "method": method, "params": params }));
            loop {
                let m = c.messages.recv_timeout(Duration::from_secs(30)).unwrap_or_else(|_| {
                    panic!(
                        "step {k} (SEQASUB_LSP_FUZZ_START={k}): no answer to {method} at {position}\n--- text\n{text}"
                    )
                });
                if m["id"] == json!(id) {
                    assert!(
                        m.get("error").is_none(),
                        "step {k} (SEQASUB_LSP_FUZZ_START={k}): {method} at {position}: {m}\n--- text\n{text}"
                    );
                    break;
                }
            }
            requests += 1;
        }
        steps += 1;
        k += 1;
    }
    let peak = common::peak_memory_kb(c.child.id()).map(|kb| kb * 1024);
    assert_eq!(c.request("shutdown", Value::Null), Value::Null);
    c.notify("exit", Value::Null);
    let status = c.child.wait().expect("the server exits");
    assert!(status.success(), "{status} after step {k}");
    eprintln!("{steps} edits and {requests} requests in {seconds} s, peak memory {peak:?} bytes");
    assert!(steps >= 20, "only {steps} edits were made");
    if let Some(peak) = peak {
        assert!(peak < 512 << 20, "the server peaked at {} MiB", peak >> 20);
    }
}

/// Frames in an editor: hover says what a frame holds, definition goes to it from `in NAME`, and
/// completion after `box NAME in ` offers the frames; `after ` offers the tasks.
#[test]
fn an_editor_knows_frames_and_waits() {
    let text = std::fs::read_to_string("hierarchies/tray.hier").expect("read");
    let dir = std::env::temp_dir().join(format!("seqasub-lsp-frames-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let uri = format!("file://{}/tray.hier", dir.display());
    let mut c = Client::opened(&uri, &text);
    assert!(c.diagnostics(&uri).is_empty());
    let doc = json!({ "uri": uri });
    let h = c.request(
        "textDocument/hover",
        json!({ "textDocument": doc, "position": at(&text, "\n  box part in tray", 15) }),
    );
    let shown = h["contents"]["value"].as_str().expect("markdown");
    assert!(
        shown.contains("**frame** `tray`") && shown.contains("holds `base`, `part`"),
        "{shown}"
    );
    let def = c.request(
        "textDocument/definition",
        json!({ "textDocument": doc, "position": at(&text, "\n  box part in tray", 15) }),
    );
    assert_eq!(def["range"]["start"], at(&text, "frame tray", 6), "{def}");
    let labels = |items: serde_json::Value| -> Vec<String> {
        items
            .as_array()
            .expect("items")
            .iter()
            .filter_map(|i| i["label"].as_str().map(str::to_string))
            .collect()
    };
    let found = labels(c.request(
        "textDocument/completion",
        json!({ "textDocument": doc, "position": at(&text, "\n  box part in ", 15) }),
    ));
    assert_eq!(found, ["tray"], "frames after `in`");
    let found = labels(c.request(
        "textDocument/completion",
        json!({ "textDocument": doc, "position": at(&text, "\n  after ", 9) }),
    ));
    assert!(
        found.contains(&"Find_Tray".to_string()) && !found.contains(&"z".to_string()),
        "{found:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A discrete parameter: its hover gives its values and their probabilities, and completion after
/// `when kind == ` offers its values.
#[test]
fn an_editor_knows_discrete_parameters() {
    let text = std::fs::read_to_string("hierarchies/which_object.hier").expect("read");
    let dir = std::env::temp_dir().join(format!("seqasub-lsp-discrete-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("assets")).expect("dir");
    std::fs::copy("hierarchies/assets/bracket.obj", dir.join("assets/bracket.obj")).expect("the mesh");
    let uri = format!("file://{}/which_object.hier", dir.display());
    let mut c = Client::opened(&uri, &text);
    assert!(c.diagnostics(&uri).is_empty());
    let doc = json!({ "uri": uri });
    let h = c.request(
        "textDocument/hover",
        json!({ "textDocument": doc, "position": at(&text, "when kind == mug", 6) }),
    );
    let shown = h["contents"]["value"].as_str().expect("markdown");
    assert!(
        shown.contains("categorical(mug = 0.4, can = 0.35, bracket = 0.25)") && shown.contains("discrete"),
        "{shown}"
    );
    let found: Vec<String> = c
        .request(
            "textDocument/completion",
            json!({ "textDocument": doc, "position": at(&text, "when kind == ", 13) }),
        )
        .as_array()
        .expect("items")
        .iter()
        .filter_map(|i| i["label"].as_str().map(str::to_string))
        .collect();
    assert_eq!(found, ["mug", "can", "bracket"], "the values after `when kind ==`");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The words an editor offers depend on where the cursor is, and hover keeps reading the file
/// while it has errors: a declaration as it is written now, a keyword's line of the reference.
#[test]
fn completion_goes_by_position_and_hover_reads_a_file_with_errors() {
    let text = std::fs::read_to_string("hierarchies/peg_in_hole.hier").expect("read");
    let uri = "untitled:position.hier";
    let mut c = Client::opened(uri, &text);
    assert!(c.diagnostics(uri).is_empty());
    let doc = json!({ "uri": uri });
    let labels = |c: &mut Client, text: &str, needle: &str, into: usize| -> Vec<String> {
        c.request(
            "textDocument/completion",
            json!({ "textDocument": doc, "position": at(text, needle, into) }),
        )
        .as_array()
        .expect("items")
        .iter()
        .filter_map(|i| i["label"].as_str().map(str::to_string))
        .collect()
    };
    // At the start of a line of `probe { }`: its fields, and nothing else.
    let probe = labels(&mut c, &text, "  noise", 2);
    assert!(
        probe.contains(&"ball".to_string()) && probe.contains(&"clearance".to_string()),
        "{probe:?}"
    );
    assert!(
        !probe.iter().any(|l| l == "particles" || l == "children" || l == "z"),
        "{probe:?}"
    );
    // In `belief { }`, the belief's; in a task, its clauses; at the top, the items.
    let belief = labels(&mut c, &text, "  particles", 2);
    assert!(
        belief.contains(&"jitter".to_string()) && !belief.contains(&"ball".to_string()),
        "{belief:?}"
    );
    let task = labels(&mut c, &text, "  localizes z", 2);
    assert!(
        task.contains(&"until".to_string()) && !task.contains(&"ball".to_string()),
        "{task:?}"
    );
    let top = labels(&mut c, &text, "task Detect_Z", 0);
    assert!(
        top.contains(&"probe".to_string()) && !top.contains(&"until".to_string()),
        "{top:?}"
    );

    // Keywords: their line of docs/language.md.
    let hover = |c: &mut Client, text: &str, needle: &str, into: usize| -> String {
        let h = c.request(
            "textDocument/hover",
            json!({ "textDocument": doc, "position": at(text, needle, into) }),
        );
        h["contents"]["value"].as_str().unwrap_or("").to_string()
    };
    let shown = hover(&mut c, &text, "  noise", 3);
    assert!(shown.starts_with("`noise S`: standard deviation"), "{shown}");
    let shown = hover(&mut c, &text, "cost expected_actions", 8);
    assert!(
        shown.contains("expected_actions") && shown.contains("eq. 16"),
        "{shown}"
    );

    // With an error in the file, the prior as it is written now, not the last compiled one's.
    let broken = text
        .replace("param z ~ normal(", "param z ~ normal(1 + ")
        .replace("until std(z) < 5 mm", "until std(q) < 5 mm");
    c.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": uri, "version": 2 }, "contentChanges": [{ "text": broken }] }),
    );
    assert!(!c.diagnostics(uri).is_empty(), "the edit has an error");
    let shown = hover(&mut c, &broken, "param z", 6);
    assert!(
        shown.contains("param z ~ normal(1 + "),
        "the declaration as written: {shown}"
    );
    let shown = hover(&mut c, &broken, "task Detect_Z", 6);
    assert!(
        shown.contains("localizes z") && shown.contains("until std(q) < 5 mm"),
        "{shown}"
    );
}
