//! Hostile inputs that once crashed seqasub, hung it or let it grow without bound, each made into
//! a test: fake bridges (small `sh` scripts speaking just enough of the protocol), extreme flags.
//! Every one must end with a clear message and a non-zero exit, in bounded time.

mod common;

use common::{refused, seqasub, stderr};
use std::time::{Duration, Instant};

/// A bridge that shakes hands, then answers every `execute` with `observation` (its `id` filled in)
/// and every `goal` with `reached`, both JSON objects without the `type` and `id` fields.
fn bridge(observation: &str, reached: &str) -> String {
    format!(
        r#"read l; printf '{{"type":"hello","protocol":1,"bridge":"fake","capabilities":["contact","release"]}}\n'; while read l; do id=$(printf '%s' "$l" | sed 's/.*"id":\([0-9]*\).*/\1/'); case "$l" in *execute*) printf '{{"type":"observation","id":%s,{observation}}}\n' "$id";; *goal*) printf '{{"type":"reached","id":%s,{reached}}}\n' "$id";; *) exit 0;; esac; done"#
    )
}

/// Run `hand_table.hier` against this bridge command; the run must fail (exit 1) within the time
/// and say `words`.
fn fails_with(cmd: &str, words: &str, within: Duration) {
    let start = Instant::now();
    let o = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--backend",
        "process",
        "--cmd",
        cmd,
        "--timeout",
        "5",
        "--quiet",
    ]);
    let took = start.elapsed();
    assert_eq!(o.status.code(), Some(1), "{cmd}: {}", stderr(&o));
    assert!(
        stderr(&o).contains(words),
        "{cmd}: expected `{words}` in {}",
        stderr(&o)
    );
    assert!(took < within, "{cmd}: took {took:?}");
}

const TOUCH: &str = r#""fired":true,"distance":0.5,"end":[0,0,0.7]"#;
const HOME: &str = r#""reached":[0,0,0.8]"#;

#[test]
fn the_fake_bridge_itself_completes_a_run() {
    let o = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--backend",
        "process",
        "--cmd",
        &bridge(TOUCH, HOME),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// Regression: a bridge writing without a line break grew seqasub by about 1 GB/s.
#[test]
fn a_bridge_line_without_end_is_cut_at_one_mebibyte() {
    let cmd = r#"read l; yes x | tr -d '\n'"#;
    fails_with(cmd, "longer than 1 MiB during the handshake", Duration::from_secs(20));
}

#[test]
fn a_bridge_flooding_stderr_without_line_breaks_is_cut_and_times_out() {
    let cmd = r#"read l; yes x | tr -d '\n' >&2"#;
    fails_with(
        cmd,
        "did not reply within 5.0 s during the handshake",
        Duration::from_secs(30),
    );
}

#[test]
fn impossible_observations_are_refused() {
    for (observation, words) in [
        (
            r#""fired":false,"distance":0.3,"end":[0,0,0.9]"#,
            "a distance was given, but the guard did not fire",
        ),
        (
            r#""fired":true,"distance":0.5,"end":[0,0,0.7],"force":-1"#,
            "contact force -1 N is not a finite, non-negative number",
        ),
        (
            r#""fired":true,"distance":0.5,"end":[0,0,1e300]"#,
            "not within 1000000 m of the origin",
        ),
        (
            r#""fired":true,"distance":0.5,"end":[0,0,0.7],"blocked":true"#,
            "`blocked` is only for a slide (`until release`) whose guard fired",
        ),
    ] {
        fails_with(&bridge(observation, HOME), words, Duration::from_secs(20));
    }
}

/// Regression: `reached: [1e300, ...]` was accepted, and the report's path length became `null`.
#[test]
fn a_goal_reached_outside_the_workspace_is_refused() {
    fails_with(
        &bridge(TOUCH, r#""reached":[1e300,0,0]"#),
        "the goal motion reached",
        Duration::from_secs(20),
    );
}

/// Regression: `--timeout 1e20` panicked converting to a `Duration`.
#[test]
fn an_enormous_timeout_is_a_usage_error() {
    for timeout in ["1e20", "inf", "-1", "NaN", "0"] {
        let flag = format!("--timeout={timeout}");
        let args = [
            "run",
            "hierarchies/hand_table.hier",
            "--backend",
            "process",
            "--cmd",
            "true",
            &flag,
        ];
        refused(&args, 2, "at most 86400");
    }
}

/// A scratch file for one test.
fn scratch(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("seqasub-trust-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write scratch file");
    path.to_string_lossy().into_owned()
}

const PROBE_AND_ROOT: &str = "probe { ball 1 cm  noise 2 mm  home [0, 0, 1.3 m] }\nroot task R {\n  localizes z\n  actions 3 {\n    start linspace([0, 0, 1.2 m], [0.1 m, 0, 1.2 m])\n    move down until contact within 1.2 m\n  }\n  goal reach [0, 0, z]\n}\n";

/// Regression: `/dev/zero` was read until memory ran out, and a file of any size was read whole.
#[test]
fn files_over_the_size_limit_are_refused_before_they_are_read() {
    refused(&["check", "/dev/zero"], 2, "is larger than");
    refused(&["replay", "/dev/zero"], 2, "is larger than");
    let big = scratch("big.hier", &" ".repeat((8 << 20) + 1));
    let o = seqasub(&["check", &big]);
    let _ = std::fs::remove_file(&big);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("larger than 8 MiB"), "{}", stderr(&o));
}

/// Regression: 100 000 diagnostics took 268 s to render (each re-rendered the whole source).
#[test]
fn diagnostics_are_capped_and_counted() {
    let children: Vec<String> = (0..100_000).map(|i| format!("K{i}")).collect();
    let text = format!(
        "world {{ param z ~ normal(0.65 m, 0.1 m) }}\nprobe {{ ball 1 cm noise 2 mm home [0, 0, 1 m] }}\nroot task R {{ children {}\n goal reach [0, 0, z] }}\n",
        children.join(", ")
    );
    let path = scratch("many.hier", &text);
    let start = Instant::now();
    let o = seqasub(&["check", &path]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("has 100000 problems (the first 100 are shown)"),
        "{}",
        stderr(&o)
    );
    assert_eq!(stderr(&o).matches("seqasub::unknown_task").count(), 100);
    assert!(start.elapsed() < Duration::from_secs(60), "took {:?}", start.elapsed());
    let o = seqasub(&["check", "--format", "json", &path]);
    let records: serde_json::Value = serde_json::from_str(&common::stdout(&o)).expect("json");
    assert_eq!(records[0]["omitted"], 99_900);
    assert_eq!(records[0]["diagnostics"].as_array().map(Vec::len), Some(100));
    let _ = std::fs::remove_file(&path);
}

/// Regression: a 50 MB one-line expression took 58 s and 2.4 GB before the operator limit refused
/// it; it is now refused before parsing.
#[test]
fn an_operator_flood_is_refused_before_parsing() {
    let text = format!("world {{ param z ~ normal({}1 m, 1 m) }}\n", "1 m + ".repeat(1 << 20));
    let path = scratch("flood.hier", &text);
    let start = Instant::now();
    let o = seqasub(&["check", &path]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("seqasub::too_long"), "{}", stderr(&o));
    assert!(start.elapsed() < Duration::from_secs(20), "took {:?}", start.elapsed());
}

/// Regression (issue 33): 22 `let`s, each using the one before twice, compiled into 2^22 terms
/// (1 GB, and an abort at 26); a run's log of that tree was refused by `replay`. The compiled size
/// is bounded now, at the `let` that crosses it (goldens `err/let_doubling`, `err/let_uses`), and
/// a chain right at the bound compiles, runs and replays.
#[test]
fn let_chains_are_bounded_and_what_compiles_replays() {
    for (file, words) in [
        (
            "tests/data/err/let_doubling.hier",
            "`a11` would be more than 4096 tokens",
        ),
        ("tests/data/err/let_uses.hier", "over 262144 tokens in all"),
    ] {
        let o = refused(&["check", file], 1, "seqasub::too_long");
        assert!(stderr(&o).contains(words), "{}", stderr(&o));
    }
    let log = scratch("let_chain.jsonl", "");
    let _ = std::fs::remove_file(&log);
    let o = seqasub(&[
        "run",
        "tests/data/trust/let_chain.hier",
        "--truth",
        "z=0.71",
        "--log",
        &log,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = seqasub(&["replay", &log]);
    let _ = std::fs::remove_file(&log);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(common::stdout(&o).contains("identical"), "{}", common::stdout(&o));
}

/// A file whose world holds `z` and then `world`, with `belief` and the probe and root after it.
fn file_with(world: &str, belief: &str) -> String {
    format!("world {{\n  param z ~ normal(0.65 m, 0.1 m)\n{world}}}\n{belief}{PROBE_AND_ROOT}")
}

/// `n` small boxes, one line each.
fn boxes(n: usize) -> String {
    (0..n)
        .map(|i| format!("  box b{i} {{ center [{i} m, 0, z]  size [1 cm, 1 cm, 1 cm] }}\n"))
        .collect()
}

/// `check` refuses this file (exit 1) and says `words`.
fn check_refuses(name: &str, text: &str, words: &str) {
    refused(&["check", &scratch(name, text)], 1, words);
}

/// Regression: 20 000 parameters in a 700 KB file exhausted 4 GB; shapes had no limit either, and
/// a million particles of a world of many boxes was accepted.
#[test]
fn parameters_shapes_and_the_belief_memory_are_limited() {
    let params: String = (0..65).map(|i| format!("  param p{i} ~ normal(0 m, 1 m)\n")).collect();
    check_refuses(
        "params.hier",
        &file_with(&params, ""),
        "the number of parameters is 66, over the limit of 64",
    );
    check_refuses(
        "shapes.hier",
        &file_with(&boxes(257), ""),
        "the number of shapes is 257, over the limit of 256",
    );
    check_refuses(
        "memory.hier",
        &file_with(&boxes(100), "belief { particles 1000000 }\n"),
        "the belief's memory in MiB",
    );
    // The same through `--particles`: a usage error before anything is allocated.
    let path = scratch("memory2.hier", &file_with(&boxes(100), ""));
    refused(
        &["run", &path, "--particles", "1000000", "--quiet"],
        2,
        "over the limit of 4096 MiB",
    );
}

/// Regression: `bench --particles 1000000 --actions 10000`, within the documented limits,
/// allocated 80 GB.
#[test]
fn bench_refuses_sizes_beyond_its_memory_budget() {
    let args = [
        "bench",
        "hierarchies/peg_in_hole.hier",
        "--particles",
        "1000000",
        "--actions",
        "10000",
    ];
    refused(&args, 2, "the bench allows 2048 MiB");
}

/// Regression: `--truth z=7e-1` was refused (the `e` read as a unit).
#[test]
fn a_truth_in_exponent_notation_is_a_number() {
    let o = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--truth",
        "z=7e-1",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_str(&common::stdout(&o)).expect("json");
    assert_eq!(report["truth"]["z"], 0.7);
}

/// A log of `hand_table.hier`, its header changed by `edit`, written to a scratch file.
fn tampered_log(name: &str, edit: impl Fn(&mut serde_json::Value)) -> String {
    let path = scratch(&format!("{name}.jsonl"), "");
    common::tampered_log(std::path::Path::new(&path), edit)
}

/// Regression: `replay` trusted the header's tree when the log kept no source (`"root": 99`
/// panicked in the interpreter, an empty covariance in the belief), never checked the file hash
/// against the recorded source, and accepted any format version.
#[test]
fn tampered_logs_are_refused_without_a_panic() {
    let without_source = |edit: fn(&mut serde_json::Value)| {
        move |h: &mut serde_json::Value| {
            h["source"] = serde_json::json!("");
            edit(h);
        }
    };
    for (name, log, status, words) in [
        (
            "root",
            tampered_log("root", without_source(|h| h["tree"]["root"] = serde_json::json!(99))),
            1,
            "the root is task 99",
        ),
        (
            "covariance",
            tampered_log(
                "covariance",
                without_source(|h| h["tree"]["covariance"] = serde_json::json!([])),
            ),
            1,
            "the covariance is not 1 x 1",
        ),
        (
            "cycle",
            tampered_log(
                "cycle",
                without_source(|h| {
                    h["tree"]["tasks"][0]["kind"]["Higher"]["children"] =
                        serde_json::json!([[1, "Detect_Z"], [0, "Root"]])
                }),
            ),
            1,
            "not a task below the root",
        ),
        (
            "hash",
            tampered_log("hash", |h| h["file_hash"] = serde_json::json!("0123456789abcdef")),
            1,
            "the log was altered",
        ),
        (
            "version",
            tampered_log("version", |h| h["version"] = serde_json::json!(99)),
            2,
            "format version 99",
        ),
    ] {
        let o = refused(&["replay", &log], status, words);
        assert!(!stderr(&o).contains("panicked"), "{name}: {}", stderr(&o));
    }
}

/// Regression: a bridge that failed its handshake left an empty log, which `--resume` refused.
/// Since protocol version 2 the header is written before the handshake: the log holds it alone,
/// and resumes once the bridge works.
#[test]
fn a_failed_handshake_leaves_a_log_that_resumes() {
    let log = scratch("handshake.jsonl", "");
    std::fs::remove_file(&log).expect("start without the log");
    let o = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--backend",
        "process",
        "--cmd",
        "exit 3",
        "--log",
        &log,
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("the handshake"), "{}", stderr(&o));
    let text = std::fs::read_to_string(&log).expect("a log was written");
    assert!(
        !text.contains("\"event\":\"action\""),
        "no action before the handshake: {text}"
    );
    assert!(text.starts_with("{\"event\":\"header\""));
    let cmd = format!("{} --table 0,0,0.7,1.6,1.6", env!("CARGO_BIN_EXE_seqasub-table-bridge"));
    let resumed = seqasub(&[
        "run",
        "hierarchies/hand_table.hier",
        "--backend",
        "process",
        "--cmd",
        &cmd,
        "--resume",
        &log,
        "--quiet",
    ]);
    assert_eq!(resumed.status.code(), Some(0), "{}", stderr(&resumed));
    assert!(
        common::stdout(&resumed).starts_with("localised"),
        "{}",
        common::stdout(&resumed)
    );
    let empty = scratch("empty.jsonl", "");
    let args = ["run", "hierarchies/hand_table.hier", "--resume", &empty, "--quiet"];
    refused(&args, 2, "there is nothing to replay or resume");
}

/// Regression: a run whose steps take long (a million particles, a slow robot) was silent for
/// minutes. With `SEQASUB_PROGRESS=1` (what a terminal gets by itself) it says it is still working.
#[test]
fn a_long_step_shows_signs_of_life() {
    let cmd = format!(
        "{} --delay-ms 2500 --table 0,0,0.7,1.6,1.6",
        env!("CARGO_BIN_EXE_seqasub-table-bridge")
    );
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_seqasub"))
        .args([
            "run",
            "hierarchies/hand_table.hier",
            "--backend",
            "process",
            "--cmd",
            &cmd,
            "--quiet",
        ])
        .env("SEQASUB_PROGRESS", "1")
        .output()
        .expect("run seqasub");
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("still working on step 1"), "{}", stderr(&o));
}

/// Regression: `--truth z=1e300` ran, and the report's goal error was `null`.
#[test]
fn a_truth_beyond_the_workspace_is_refused() {
    let args = [
        "run",
        "hierarchies/hand_table.hier",
        "--truth",
        "z=1e300",
        "--format",
        "json",
    ];
    refused(&args, 2, "`1e300` for `z` is beyond the workspace bound");
}

/// `--jobs` and `--repeat` are bounded: a million threads are not started.
#[test]
fn thread_and_repeat_counts_are_bounded() {
    for args in [
        vec!["bench", "hierarchies/hand_table.hier", "--jobs", "100000"],
        vec!["bench", "hierarchies/hand_table.hier", "--repeat", "100000000"],
        vec![
            "experiment",
            "hierarchies/hand_table.hier",
            "--jobs",
            "100000",
            "--out",
            "/nonexistent/x",
        ],
    ] {
        refused(&args, 2, "between 1 and");
    }
}

/// Regression (issue 33): a bridge's `infeasible` reason, its `error` message and the excerpt of
/// a line that is not the protocol reached the terminal raw (`tests/data/trust/hostile_bridge.sh`).
/// They are shown cleaned, each on one line; the log keeps the reason's exact characters.
#[test]
fn a_bridge_cannot_write_to_the_terminal() {
    let infeasible = "sh tests/data/trust/hostile_bridge.sh infeasible".to_string();
    let error = "sh tests/data/trust/hostile_bridge.sh error".to_string();
    let garbage = "sh tests/data/trust/hostile_bridge.sh garbage".to_string();
    let log = scratch("hostile.jsonl", "");
    for (cmd, words) in [
        (&infeasible, "infeasible for the robot"),
        (&error, "the bridge reported an error"),
        (&garbage, "not JSON"),
    ] {
        let _ = std::fs::remove_file(&log);
        let o = seqasub(&[
            "run",
            "hierarchies/hand_table.hier",
            "--backend",
            "process",
            "--cmd",
            cmd,
            "--timeout",
            "5",
            "--log",
            &log,
        ]);
        let shown = format!("{}{}", common::stdout(&o), stderr(&o));
        assert!(shown.contains(words), "{cmd}: expected `{words}` in {shown}");
        for bad in ['\u{1b}', '\u{7}', '\u{202e}', '\0'] {
            assert!(!shown.contains(bad), "{cmd}: {bad:?} reached the terminal: {shown:?}");
        }
        assert!(
            !shown.lines().any(|l| l.starts_with("localised: 1 primitive action")),
            "{cmd}: the bridge wrote a line of its own: {shown}"
        );
        if cmd == &infeasible {
            let text = std::fs::read_to_string(&log).expect("the log");
            assert!(text.contains(r"\u001b[2J"), "the log keeps the exact reason");
            assert!(
                text.contains('\u{202e}') || text.contains(r"\u202e"),
                "the log keeps the override"
            );
        }
    }
    let _ = std::fs::remove_file(&log);
}

/// Regression (issue 33): refusing an 8 MiB file of 70 000 tasks took about 600 MB (pest's tree
/// of the whole file, then the AST of every task), and a world of 128 000 boxes as much. The file
/// is parsed item by item, the parser stops at the task over the limit, and a world's parameters
/// and shapes are counted before it is parsed: the peak stays within ten times the file's size.
/// The peak is read from `/proc` while the process runs (Linux; elsewhere only the refusal is
/// checked).
#[test]
fn refusing_a_file_far_over_the_limits_takes_little_memory() {
    let head = std::fs::read_to_string("tests/data/trust/many_tasks.hier").expect("read");
    let last = head.lines().last().expect("a task line").to_string();
    let mut tasks = head.clone();
    let mut k = 1;
    while tasks.len() + last.len() + 8 < 8 << 20 {
        tasks.push_str(&last.replacen("T0", &format!("T{k}"), 1));
        tasks.push('\n');
        k += 1;
    }
    let (mut params, mut shapes) = (String::new(), String::new());
    for i in 0.. {
        if shapes.len() + 2000 > 8 << 20 {
            break;
        }
        shapes.push_str(&format!(
            "  box b{i} {{ center [{i} m, 0, z]  size [1 cm, 1 cm, 1 cm] }}\n"
        ));
        if params.len() + 2000 < 8 << 20 {
            params.push_str(&format!("  param p{i} ~ normal(0 m, 1 cm)\n"));
        }
    }
    for (name, text, words) in [
        ("tasks", tasks, "the number of tasks"),
        ("shapes", file_with(&shapes, ""), "the number of shapes"),
        ("params", file_with(&params, ""), "the number of parameters"),
    ] {
        let path = scratch(&format!("many_{name}.hier"), &text);
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_seqasub"))
            .args(["check", &path])
            .env("NO_COLOR", "1")
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("start seqasub");
        let mut peak_kb = 0u64;
        while child.try_wait().expect("wait").is_none() {
            peak_kb = peak_kb.max(common::peak_memory_kb(child.id()).unwrap_or(0));
            std::thread::sleep(Duration::from_millis(2));
        }
        let out = child.wait_with_output().expect("exit");
        let _ = std::fs::remove_file(&path);
        assert_eq!(out.status.code(), Some(1), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(words), "{name}: {err}");
        let limit_kb = 10 * text.len() as u64 / 1024;
        assert!(
            peak_kb < limit_kb,
            "{name}: peak {peak_kb} KB, over ten times the file ({limit_kb} KB)"
        );
    }
}

/// Regression (issue 33): a last-digit edit of a logged distance, a blank line, CR LF line ends
/// and an extra field all passed `replay`. Each is refused now, at its line (docs/protocol.md,
/// "What `replay` guarantees").
#[test]
fn a_log_edited_in_any_way_replay_can_see_is_refused() {
    let log = scratch("edited_base.jsonl", "");
    let _ = std::fs::remove_file(&log);
    let o = seqasub(&["run", "hierarchies/hand_table.hier", "--log", &log, "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&log).expect("the log");
    let o = seqasub(&["replay", &log]);
    assert!(
        o.status.success() && common::stdout(&o).contains("identical"),
        "{}",
        stderr(&o)
    );
    let lines: Vec<&str> = text.lines().collect();
    let action = lines
        .iter()
        .position(|l| l.contains("\"distance\":"))
        .expect("an action");
    let at = lines[action].find("\"distance\":").expect("distance") + "\"distance\":".len();
    let digits = lines[action][at..]
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .expect("the number's end");
    let last = at + digits - 1;
    let mut edited_digit = lines[action].to_string();
    let d = edited_digit.as_bytes()[last];
    let digit = (b'0' + (d - b'0' + 1) % 10) as char;
    edited_digit.replace_range(last..=last, &digit.to_string());
    let with = |k: usize, line: String| {
        let mut all: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        all[k] = line;
        all.join("\n") + "\n"
    };
    let extra = lines[action].strip_suffix('}').expect("an object").to_string() + ",\"extra\":1}";
    for (name, edited, words) in [
        ("digit", with(action, edited_digit.clone()), "diverged at event"),
        ("blank", with(action, format!("\n{}", lines[action])), "is blank"),
        ("crlf", text.replace('\n', "\r\n"), "ends in CR LF"),
        ("extra", with(action, extra), "a field seqasub does not write, `extra`"),
    ] {
        assert_ne!(edited, text, "{name}");
        let path = scratch(&format!("edited_{name}.jsonl"), &edited);
        let o = seqasub(&["replay", &path]);
        let _ = std::fs::remove_file(&path);
        assert_ne!(o.status.code(), Some(0), "{name}: {}", common::stdout(&o));
        assert!(
            stderr(&o).contains(words),
            "{name}: expected `{words}` in {}",
            stderr(&o)
        );
    }
    let _ = std::fs::remove_file(&log);
}
