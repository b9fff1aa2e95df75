//! Loading a hierarchy with its meshes and opening a log, as every front end does through
//! `seqasub::load` and `seqasub::reopen`: the files a hierarchy names stay below its directory
//! (links resolved) and are regular files; an in-memory file set gives the disk's tree; a log
//! whose hash or source was edited is refused by `replay` and `--resume` alike.
//! `python/tests/test_seqasub.py` holds Python to the same messages.

mod common;

use common::{seqasub, stderr};
use seqasub::files::{Disk, Files, InMemory};
use std::path::{Path, PathBuf};

const TETRAHEDRON: &str = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

/// A hierarchy naming the mesh `assets/part.obj`.
const WITH_MESH: &str = "world {\n  param z ~ normal(0.7 m, 10 cm)\n  mesh part { file \"assets/part.obj\" center [0, 0, z] }\n}\nprobe { ball 1 cm noise 2 mm home [0, 0, 1.3 m] }\nroot task Only { localizes z actions 3 { start at [0, 0, 1.2 m] move down until contact within 1.3 m } goal reach [0, 0, z] }\n";

/// A fresh directory for one test, holding `case/h.hier` (which names `assets/part.obj`) and
/// `elsewhere/part.obj`, a mesh outside the case's directory.
fn case(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("loading").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("case/assets")).expect("make the case");
    std::fs::create_dir_all(dir.join("elsewhere")).expect("make the case");
    std::fs::write(dir.join("case/h.hier"), WITH_MESH).expect("write the hierarchy");
    std::fs::write(dir.join("elsewhere/part.obj"), TETRAHEDRON).expect("write the mesh");
    dir
}

fn link(target: &Path, at: &Path) {
    std::os::unix::fs::symlink(target, at).expect("make a symbolic link");
}

/// `seqasub check --format json` of the case: its exit code and its diagnostics' codes and
/// messages, one a line (the rendered text wraps long messages at the terminal's width).
fn check(dir: &Path) -> (Option<i32>, String) {
    let hier = dir.join("case/h.hier");
    let o = seqasub(&["check", "--format", "json", hier.to_str().expect("a UTF-8 path")]);
    let records: serde_json::Value = serde_json::from_slice(&o.stdout).expect("check's JSON");
    let mut lines = String::new();
    for d in records[0]["diagnostics"].as_array().expect("a diagnostics list") {
        lines.push_str(&format!(
            "{}: {}\n",
            d["code"].as_str().unwrap_or(""),
            d["message"].as_str().unwrap_or("")
        ));
    }
    (o.status.code(), lines)
}

#[test]
fn a_mesh_linked_out_of_the_hierarchys_directory_is_refused() {
    let dir = case("outside");
    link(&dir.join("elsewhere/part.obj"), &dir.join("case/assets/part.obj"));
    let (code, message) = check(&dir);
    assert_eq!(code, Some(1), "{message}");
    assert!(message.contains("seqasub::asset_unusable"), "{message}");
    assert!(
        message.contains("is a link to") && message.contains("outside the hierarchy file's directory"),
        "{message}"
    );
    // The same file below the directory is used: the check can pass.
    std::fs::remove_file(dir.join("case/assets/part.obj")).expect("remove the link");
    std::fs::copy(dir.join("elsewhere/part.obj"), dir.join("case/assets/part.obj")).expect("copy the mesh");
    let (code, message) = check(&dir);
    assert_eq!(code, Some(0), "{message}");
    // A link that stays inside is followed.
    std::fs::rename(dir.join("case/assets/part.obj"), dir.join("case/real.obj")).expect("move the mesh");
    link(Path::new("../real.obj"), &dir.join("case/assets/part.obj"));
    let (code, message) = check(&dir);
    assert_eq!(code, Some(0), "{message}");
}

#[test]
fn a_mesh_linked_to_a_device_or_a_pipe_is_refused_without_reading_it() {
    let dir = case("device");
    link(Path::new("/dev/zero"), &dir.join("case/assets/part.obj"));
    let (code, message) = check(&dir);
    assert_eq!(code, Some(1), "{message}");
    assert!(message.contains("is a link to `/dev/zero`"), "{message}");
    // Inside the directory, but not a regular file: a named pipe, which would block a reader.
    std::fs::remove_file(dir.join("case/assets/part.obj")).expect("remove the link");
    let fifo = dir.join("case/assets/part.obj");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let (code, message) = check(&dir);
        assert_eq!(code, Some(1), "{message}");
        assert!(
            message.ends_with("case/assets/part.obj` is not a regular file\n"),
            "{message}"
        );
    } else {
        panic!("mkfifo is missing: the named-pipe case cannot run");
    }
}

#[test]
fn dev_zero_is_refused_as_a_hierarchy_and_as_a_log_by_size() {
    let o = seqasub(&["check", "/dev/zero"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o).trim_end(),
        "error: `/dev/zero` is larger than 8 MiB, the most seqasub reads as a hierarchy file"
    );
    let o = seqasub(&["replay", "/dev/zero"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o).trim_end(),
        "error: `/dev/zero` is larger than 256 MiB, the most seqasub reads as a run log"
    );
}

#[test]
fn an_in_memory_file_set_compiles_to_the_disks_tree() {
    let hier = Path::new("hierarchies/bracket_6dof.hier");
    let disk = seqasub::load::load(&Disk, hier).expect("the shipped file loads");
    let mut files = InMemory::new();
    for path in [hier, Path::new("hierarchies/assets/bracket.obj")] {
        let bytes = Disk.read(path, 1 << 24, "a test file").expect("read the shipped file");
        files.insert(path, bytes);
    }
    let memory = seqasub::load::load(&files, hier).expect("the same files load from memory");
    assert_eq!(memory.text, disk.text);
    assert_eq!(memory.tree, disk.tree);
    // Equal trees compare mesh paths; the meshes' hashes say the triangles are the same file.
    let hashes = |t: &seqasub::TaskTree| seqasub::log::AssetRecord::of(t);
    assert_eq!(hashes(&memory.tree), hashes(&disk.tree));
    assert_eq!(hashes(&disk.tree).len(), 1, "the file has one mesh");
    // Without the mesh, the memory set gives the disk's diagnostic for a missing file.
    let only = InMemory::new().with(hier, disk.text.clone());
    match seqasub::load::load(&only, hier) {
        Err(seqasub::load::LoadError::Diagnostics { diagnostics, .. }) => assert_eq!(
            diagnostics[0].message(),
            "cannot use the mesh file `assets/bracket.obj`: cannot read `hierarchies/assets/bracket.obj`: no such file"
        ),
        other => panic!("expected the mesh's diagnostic, found {other:?}"),
    }
}

/// A log of `hand_table.hier` with its header changed by `edit`.
fn edited_log(name: &str, edit: impl Fn(&mut serde_json::Value)) -> String {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("loading");
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    common::tampered_log(&dir.join(format!("{name}.jsonl")), edit)
}

#[test]
fn replay_and_resume_refuse_a_log_whose_hash_or_source_was_edited() {
    let hash = edited_log("edited_hash", |h| {
        h["file_hash"] = serde_json::json!("0123456789abcdef")
    });
    let source = edited_log("edited_source", |h| {
        let text = h["source"]
            .as_str()
            .expect("a recorded source")
            .replace("home", "home ");
        h["source"] = serde_json::json!(text);
    });
    for log in [&hash, &source] {
        let replayed = seqasub(&["replay", log]);
        let resumed = seqasub(&["run", "hierarchies/hand_table.hier", "--resume", log]);
        for o in [&replayed, &resumed] {
            assert_eq!(o.status.code(), Some(1), "{log}: {}", stderr(o));
            assert!(stderr(o).contains("the log was altered"), "{log}: {}", stderr(o));
        }
        assert_eq!(stderr(&replayed), stderr(&resumed), "one check, one message");
    }
}

/// Regression: `--resume` accepted a log whose last line was duplicated (exit 0), which `replay`
/// refused; both now hold the log's events to the run's.
#[test]
fn replay_and_resume_refuse_a_log_with_a_duplicated_last_line() {
    let log = edited_log("duplicated_last_line", |_| {});
    let mut text = std::fs::read_to_string(&log).expect("the log");
    let last = text.lines().last().expect("a last line").to_string();
    text.push_str(&last);
    text.push('\n');
    std::fs::write(&log, &text).expect("write the log");
    let events = text.lines().count();
    let replayed = seqasub(&["replay", &log]);
    assert_eq!(replayed.status.code(), Some(1), "{}", stderr(&replayed));
    assert!(
        stderr(&replayed).contains(&format!(
            "diverged: the log has {events} events, the replay {}",
            events - 1
        )),
        "{}",
        stderr(&replayed)
    );
    let resumed = seqasub(&["run", "hierarchies/hand_table.hier", "--resume", &log, "--quiet"]);
    assert_eq!(resumed.status.code(), Some(1), "{}", stderr(&resumed));
    assert!(
        stderr(&resumed).contains(&format!(
            "diverged: the log has {events} events, the resumed run {}",
            events - 1
        )),
        "{}",
        stderr(&resumed)
    );
    // The log is left as it was: nothing appended.
    assert_eq!(std::fs::read_to_string(&log).expect("the log"), text);
}
