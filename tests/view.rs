//! `seqasub view`: the page of a run, checked in a real browser. Headless Chromium (Debian's
//! `chromium`; `SEQASUB_CHROMIUM` names another) loads the page of a shipped run at 1280x800,
//! with WebGL through SwiftShader: any console message fails the test (the page logs none unless
//! something broke), the page must report it rendered the step its address asks for, that its
//! 3D scene drew (WebGL), and that its charts end within the window; screenshots at two steps
//! must not be blank and must differ, the 3D scene's part of them too. The browser tests are `#[ignore]`d, so that where there may be no browser cargo
//! reports them as ignored, never as passed: `cargo test --release --test view -- --ignored` runs
//! them, and a missing browser then fails them. `.ci/run` installs Chromium and runs them.

mod common;

use common::{seqasub, stderr, stdout};
use std::path::{Path, PathBuf};
use std::process::Command;

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("seqasub-view-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// The browser: `SEQASUB_CHROMIUM`, else the first of Chromium's usual names on the path. The
/// browser tests are ignored unless asked for (`-- --ignored`), and asked for, a missing browser
/// fails them.
fn chromium() -> PathBuf {
    if let Some(p) = std::env::var_os("SEQASUB_CHROMIUM") {
        return PathBuf::from(p);
    }
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        if let Ok(o) = Command::new("sh").args(["-c", &format!("command -v {name}")]).output()
            && o.status.success()
        {
            let path = String::from_utf8_lossy(&o.stdout).trim().to_string();
            if !path.is_empty() {
                return PathBuf::from(path);
            }
        }
    }
    panic!("no Chromium: install Debian's `chromium`, or set SEQASUB_CHROMIUM to a browser")
}

/// Run a hierarchy with a log and write its page.
fn page(dir: &Path, hier: &str, extra: &[&str]) -> PathBuf {
    let stem = Path::new(hier)
        .file_stem()
        .expect("a name")
        .to_string_lossy()
        .into_owned();
    let log = dir.join(format!("{stem}.jsonl"));
    let mut args = vec![
        "run",
        hier,
        "--seed",
        "1",
        "--quiet",
        "--log",
        log.to_str().expect("utf-8"),
    ];
    args.extend_from_slice(extra);
    let o = seqasub(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let html = dir.join(format!("{stem}.html"));
    let o = seqasub(&[
        "view",
        log.to_str().expect("utf-8"),
        "-o",
        html.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("wrote"), "{}", stdout(&o));
    html
}

fn headless(browser: &Path) -> Command {
    let mut c = Command::new(browser);
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--hide-scrollbars",
        "--no-first-run",
        "--enable-logging=stderr",
        "--v=0",
        // WebGL without a GPU: ANGLE on SwiftShader, which Chromium offers only when asked.
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--window-size=1280,800",
    ]);
    c
}

/// The DOM of a page after its scripts ran, failing on any console message.
fn dom(browser: &Path, url: &str) -> String {
    let o = headless(browser)
        .arg("--dump-dom")
        .arg(url)
        .output()
        .expect("run chromium");
    let err = String::from_utf8_lossy(&o.stderr);
    // Chromium's own performance notes on SwiftShader ("GL Driver Message (OpenGL, Performance,
    // ...): GPU stall due to ReadPixels", from compositing a software-rendered canvas) reach the
    // console too; they say nothing about the page, every other message fails the test.
    let console: Vec<&str> = err
        .lines()
        .filter(|l| l.contains(":CONSOLE") && !(l.contains("GL Driver Message (OpenGL, Performance")))
        .collect();
    assert!(console.is_empty(), "{url}: console messages: {console:#?}");
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Load the page at a step: it must say it rendered that step, its 3D scene with WebGL, and
/// its charts within the 800 pixels of the window.
fn load(browser: &Path, html: &Path, step: usize) -> String {
    let dom = dom(browser, &format!("file://{}#step={step}", html.display()));
    let status = dom
        .lines()
        .find(|l| l.contains(r#"id="status""#))
        .unwrap_or("no status");
    assert!(
        status.contains(&format!(r#"data-ok="1" data-step="{step}" data-webgl="1""#)),
        "{} did not render step {step} with WebGL: {status}",
        html.display(),
    );
    let bottom: f64 = status
        .split(r#"data-bottom=""#)
        .nth(1)
        .and_then(|b| b.split('"').next())
        .and_then(|b| b.parse().ok())
        .unwrap_or_else(|| panic!("no data-bottom in {status}"));
    assert!(
        bottom <= 800.0,
        "{}: the charts end at {bottom} px, below the 1280x800 window",
        html.display()
    );
    dom
}

/// A screenshot's pixels (RGBA).
fn screenshot(browser: &Path, html: &Path, step: usize, out: &Path) -> Vec<u8> {
    let url = format!("file://{}#step={step}", html.display());
    let o = headless(browser)
        .arg(format!("--screenshot={}", out.display()))
        .arg(&url)
        .output()
        .expect("run chromium");
    assert!(out.exists(), "no screenshot: {}", String::from_utf8_lossy(&o.stderr));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(out).expect("open")));
    let mut reader = decoder.read_info().expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size().expect("a screenshot's size fits in memory")];
    let info = reader.next_frame(&mut buf).expect("a frame");
    buf.truncate(info.buffer_size());
    let rgba: Vec<u8> = match info.color_type {
        png::ColorType::Rgba => buf,
        png::ColorType::Rgb => buf.chunks(3).flat_map(|c| [c[0], c[1], c[2], 255]).collect(),
        other => panic!("unexpected PNG colour type {other:?}"),
    };
    rgba
}

/// The pixels of a screenshot (1280 wide) in columns `x` and rows `y`: the 3D scene's part.
fn crop(rgba: &[u8], x: std::ops::Range<usize>, y: std::ops::Range<usize>) -> Vec<u8> {
    let mut out = Vec::new();
    for row in y {
        let at = (row * 1280 + x.start) * 4;
        out.extend_from_slice(&rgba[at..at + x.len() * 4]);
    }
    out
}

/// The fraction of pixels that are not (near) white.
fn inked(rgba: &[u8]) -> f64 {
    let n = rgba.len() / 4;
    let ink = rgba
        .chunks(4)
        .filter(|p| p[0] < 235 || p[1] < 235 || p[2] < 235)
        .count();
    ink as f64 / n as f64
}

#[test]
#[ignore = "needs Chromium: cargo test --release --test view -- --ignored"]
fn the_page_of_a_shipped_run_renders_in_a_real_browser() {
    let browser = chromium();
    let dir = temp_dir("peg");
    let html = page(&dir, "hierarchies/peg_in_hole.hier", &[]);
    for step in [0, 1, 3, 5] {
        load(&browser, &html, step);
    }
    let first = screenshot(&browser, &html, 1, &dir.join("step1.png"));
    let last = screenshot(&browser, &html, 5, &dir.join("step5.png"));
    assert!(inked(&first) > 0.05, "step 1 is blank ({:.3} inked)", inked(&first));
    assert!(inked(&last) > 0.05, "step 5 is blank ({:.3} inked)", inked(&last));
    assert_eq!(first.len(), last.len(), "the screenshots have one size");
    let differing = first.chunks(4).zip(last.chunks(4)).filter(|(a, b)| a != b).count();
    assert!(
        differing as f64 > 0.005 * (first.len() / 4) as f64,
        "steps 1 and 5 look the same ({differing} pixels differ)"
    );
    // The 3D scene (the window's left part, below the header): drawn, and redrawn per step.
    let (a, b) = (crop(&first, 40..560, 140..470), crop(&last, 40..560, 140..470));
    assert!(
        inked(&a) > 0.05,
        "the 3D scene is blank at step 1 ({:.3} inked)",
        inked(&a)
    );
    let differing = a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p != q).count();
    assert!(
        differing as f64 > 0.01 * (a.len() / 4) as f64,
        "the 3D scene looks the same at steps 1 and 5 ({differing} pixels differ)"
    );
}

#[test]
#[ignore = "needs Chromium: cargo test --release --test view -- --ignored"]
fn pages_of_objects_and_baselines_render_without_errors() {
    let browser = chromium();
    let dir = temp_dir("others");
    for (hier, extra, step) in [
        ("hierarchies/bracket_6dof.hier", &[][..], 6),
        ("hierarchies/box_on_table.hier", &[][..], 4),
        ("hierarchies/hand_table.hier", &["--policy", "pomdp-qmdp"][..], 1),
        ("hierarchies/mug.hier", &["--policy", "flat"][..], 2),
    ] {
        let html = page(&dir, hier, extra);
        load(&browser, &html, step);
    }
}

/// hand_table with a threshold one action cannot reach: its run stops short, NOT localised.
fn short_of_its_threshold(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string("hierarchies/hand_table.hier").expect("hand_table");
    let short = text.replace("until std(z) < 3 mm or budget 10", "until std(z) < 0.01 mm or budget 1");
    assert_ne!(short, text, "hand_table's threshold is where the test expects it");
    let file = dir.join("short.hier");
    std::fs::write(&file, short).expect("write");
    file
}

/// The text of a page's data script, as written (`</` escaped).
fn data_text(text: &str) -> &str {
    let data = text
        .split(r#"<script id="data" type="application/json">"#)
        .nth(1)
        .expect("the data");
    &data[..data.find("</script>").expect("its end")]
}

/// The data of a page (the JSON in its data script).
fn data_of(html: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(html).expect("the page");
    serde_json::from_str(&data_text(&text).replace("<\\/", "</")).expect("JSON")
}

#[test]
fn a_run_short_of_its_threshold_is_not_localised_in_the_header() {
    let dir = temp_dir("short");
    let file = short_of_its_threshold(&dir);
    let html = page(&dir, file.to_str().expect("utf-8"), &[]);
    let verdict = &data_of(&html)["verdict"];
    assert_eq!(verdict["localised"], false, "{verdict}");
    assert_eq!(verdict["thresholds_met"], false, "{verdict}");
    let warnings = verdict["warnings"].as_array().expect("warnings");
    assert!(
        warnings.iter().any(|w| {
            let w = w.as_str().unwrap_or_default();
            w.contains("Detect_Z") && w.contains("the threshold 0.01 mm")
        }),
        "the unmet threshold and by how much: {warnings:?}"
    );
}

#[test]
#[ignore = "needs Chromium: cargo test --release --test view -- --ignored"]
fn the_header_says_not_localised_and_why() {
    let browser = chromium();
    let dir = temp_dir("short-browser");
    let file = short_of_its_threshold(&dir);
    let html = page(&dir, file.to_str().expect("utf-8"), &[]);
    let shown = load(&browser, &html, 1);
    assert!(shown.contains(">NOT localised, consistent</span>"), "the verdict");
    assert!(
        shown.contains("task `Detect_Z`: its localisation threshold does not hold"),
        "why"
    );
}

/// A discrete parameter's chart is each value's probability against the step, and the step's
/// notes give the probabilities.
#[test]
#[ignore = "needs Chromium: cargo test --release --test view -- --ignored"]
fn the_page_of_a_discrete_parameter_shows_its_probabilities() {
    let browser = chromium();
    let dir = temp_dir("discrete");
    let html = page(&dir, "hierarchies/which_object.hier", &["--truth", "kind=can"]);
    let shown = load(&browser, &html, 2);
    for value in ["mug", "can", "bracket"] {
        assert!(
            shown.contains(&format!("data-value=\"{value}\"")),
            "a line for `{value}`"
        );
    }
    assert!(shown.contains("can (truth)"), "the true value is marked");
    assert!(shown.contains("kind: mug "), "the step's probabilities in its notes");
}

#[test]
fn a_page_is_self_contained_and_its_data_cannot_close_the_script() {
    let dir = temp_dir("contained");
    let html = page(&dir, "hierarchies/hand_table.hier", &[]);
    let text = std::fs::read_to_string(&html).expect("the page");
    for remote in ["http://", "https://", "src=\"", "<link", "import("] {
        // The SVG and XHTML namespaces (the page's and three.js's createElementNS) are the only
        // addresses the page names; they are never fetched.
        let outside = text.matches(remote).count()
            - (text.matches("http://www.w3.org/2000/svg").count()
                + text.matches("http://www.w3.org/1999/xhtml").count())
                * usize::from(remote == "http://");
        assert_eq!(outside, 0, "the page refers to `{remote}`");
    }
    assert!(!text.contains("{{"), "a placeholder is left in the page");
    assert!(text.contains("var THREE="), "three.js is inlined");
    assert!(!data_text(&text).contains("</"), "the data may not contain `</`");
    let value = data_of(&html);
    let steps = value["steps"].as_array().expect("steps");
    assert_eq!(steps.len(), 2, "the prior and hand_table's one action");
    assert!(!steps[1]["hypotheses"].as_array().expect("hypotheses").is_empty());
    assert_eq!(value["notice"], serde_json::Value::Null);
    // The 3D scene's data: every solid names a surface, every triangle its surface's vertices.
    let surfaces = value["surfaces"].as_array().expect("surfaces");
    assert!(!surfaces.is_empty());
    for s in surfaces {
        let vertices = s["v"].as_array().expect("v").len();
        assert_eq!(vertices % 3, 0);
        let t = s["t"].as_array().expect("t");
        assert!(!t.is_empty() && t.len() % 3 == 0);
        assert!(
            t.iter()
                .all(|i| (i.as_u64().expect("an index") as usize) < vertices / 3)
        );
    }
    let solids = steps
        .iter()
        .flat_map(|s| s["hypotheses"].as_array().expect("hypotheses"))
        .chain(std::iter::once(&value["truth_shapes"]))
        .flat_map(|h| h["solids"].as_array().expect("solids"));
    for p in solids {
        assert!((p["s"].as_u64().expect("s") as usize) < surfaces.len());
        assert_eq!(p["m"].as_array().expect("m").len(), 12);
    }
    // The verdict in the header is the report's.
    assert_eq!(value["verdict"]["localised"], true, "{}", value["verdict"]);
    assert_eq!(value["verdict"]["consistent"], true);
    assert_eq!(value["verdict"]["warnings"].as_array().map(Vec::len), Some(0));
}

#[test]
fn a_log_that_cannot_be_read_is_refused() {
    let dir = temp_dir("bad");
    let missing = dir.join("missing.jsonl");
    let o = seqasub(&["view", missing.to_str().expect("utf-8")]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("missing.jsonl"), "{}", stderr(&o));
    let garbage = dir.join("garbage.jsonl");
    std::fs::write(&garbage, "not a log\n").expect("write");
    let o = seqasub(&["view", garbage.to_str().expect("utf-8")]);
    assert_ne!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!dir.join("garbage.html").exists(), "no page for a bad log");
}

#[test]
fn an_experiments_index_shows_its_summary_and_figures() {
    let dir = temp_dir("experiment");
    let out = dir.join("exp");
    let o = seqasub(&[
        "experiment",
        "hierarchies/hand_table.hier",
        "--runs",
        "2",
        "--policies",
        "hierarchical,flat",
        "--no-timing",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // The progress bar is for terminals: nothing of it reaches a pipe.
    assert!(
        !stderr(&o).contains(" runs,") && !stderr(&o).contains("[#"),
        "{}",
        stderr(&o)
    );
    let index = std::fs::read_to_string(out.join("index.html")).expect("index.html");
    assert!(
        index.contains("<h1>Experiment: hierarchies/hand_table.hier</h1>"),
        "{index}"
    );
    assert!(index.contains("<th>policy</th>"), "the summary's table");
    for figure in ["uncertainty.svg", "typical_runs.svg"] {
        assert!(index.contains(&format!(">{figure}</a>")), "{figure} is shown");
    }
    assert_eq!(index.matches("<svg").count(), index.matches("</svg>").count());
}

#[test]
#[ignore = "needs Chromium: cargo test --release --test view -- --ignored"]
fn an_experiments_index_loads_in_a_real_browser() {
    let browser = chromium();
    let out = temp_dir("experiment-browser").join("exp");
    let o = seqasub(&[
        "experiment",
        "hierarchies/hand_table.hier",
        "--runs",
        "2",
        "--no-timing",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let page = dom(&browser, &format!("file://{}", out.join("index.html").display()));
    assert!(page.contains("<table>"), "the page loaded");
}

#[test]
fn logs_of_a_bridge_and_of_a_replay_are_viewed_with_their_hypotheses() {
    let dir = temp_dir("process");
    let log = dir.join("bridge.jsonl");
    let bridge = format!(
        "{} --table=0.01,-0.02,0.72,0.85,1.15",
        env!("CARGO_BIN_EXE_seqasub-table-bridge")
    );
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "process",
        "--cmd",
        &bridge,
        "--quiet",
        "--log",
        log.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let replayed = dir.join("replayed.jsonl");
    let o = seqasub(&[
        "run",
        "hierarchies/peg_in_hole.hier",
        "--backend",
        "replay",
        "--replay",
        log.to_str().expect("utf-8"),
        "--quiet",
        "--log",
        replayed.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for (log, backend) in [(&log, "process"), (&replayed, "replay")] {
        let html = log.with_extension("html");
        let o = seqasub(&["view", log.to_str().expect("utf-8")]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let value = data_of(&html);
        assert_eq!(value["backend"], backend);
        assert_eq!(value["notice"], serde_json::Value::Null, "it replays");
        let steps = value["steps"].as_array().expect("steps");
        assert!(steps.len() > 3);
        assert!(
            steps
                .iter()
                .all(|s| !s["hypotheses"].as_array().expect("hypotheses").is_empty())
        );
    }
}
